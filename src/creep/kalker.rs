//! Kalker's linear theory of rolling contact (Kalker 1967, Table E.3; Shabana
//! Section 5.5): creep coefficients C11, C22, C23 as functions of the contact-ellipse
//! ratio and Poisson's ratio, and the linear creep-force law
//!   Fx = −f11 ξx,  Fy = −f22 ξy − f23 φ,  Mz = f23 ξy − f33 φ,
//! with f11 = G a b C11, f22 = G a b C22, f23 = G (ab)^(3/2) C23, f33 = G (ab)² C33
//! (Kalker 1990, *Three-dimensional elastic bodies in rolling contact*, Section 1.7;
//! Shabana, Eq. 5.60). Units: creepages ξx, ξy dimensionless, spin φ [1/m]; forces [N],
//! spin moment [N·m]; the forces are those the rail exerts on the wheel.
//!
//! The table: the C11, C22 and C23 columns were checked entry by entry against an
//! independent transcription of Kalker's table (the `linrol` routine of his FASTSIM
//! distribution, as ported to C++ in a public repository); the one difference, C23 at
//! a/b = 0.8 and ν = 0.25 (1.15 there, 1.25 here), is a slip in that transcription:
//! 1.25 continues the smooth progression 1.03, 1.14 | 1.13, 1.25 | 1.23, 1.36 of the
//! neighbouring rows and columns. C33 follows Kalker's published table; its g → 0 ends
//! agree with Kalker's asymptote C33 → π²/(16(1 − ν) g) for a < b (6.17, 8.22, 12.3
//! against 6.42, 8.28, 11.7 at g = 0.1), which checks the column order.

use super::{CreepForce, Creepage};

/// One row of Kalker's table: C11, C22, C23, C33 for ν = 0, 0.25, 0.5.
struct Row {
    /// a/b for a ≤ b; 2 − b/a for a > b (a monotonic coordinate over the table).
    x: f64,
    c11: [f64; 3],
    c22: [f64; 3],
    c23: [f64; 3],
    c33: [f64; 3],
}

const fn row(x: f64, c11: [f64; 3], c22: [f64; 3], c23: [f64; 3], c33: [f64; 3]) -> Row {
    Row { x, c11, c22, c23, c33 }
}

/// Kalker (1967), Table E.3 (a along the rolling direction).
#[allow(clippy::approx_constant)] // 3.14 is Kalker's C22, not π
const TABLE: [Row; 19] = [
    row(0.1, [2.51, 3.31, 4.85], [2.51, 2.52, 2.53], [0.334, 0.473, 0.731], [6.42, 8.28, 11.7]),
    row(0.2, [2.59, 3.37, 4.81], [2.59, 2.63, 2.66], [0.483, 0.603, 0.809], [3.46, 4.27, 5.66]),
    row(0.3, [2.68, 3.44, 4.80], [2.68, 2.75, 2.81], [0.607, 0.715, 0.889], [2.49, 2.96, 3.72]),
    row(0.4, [2.78, 3.53, 4.82], [2.78, 2.88, 2.98], [0.720, 0.823, 0.977], [2.02, 2.32, 2.77]),
    row(0.5, [2.88, 3.62, 4.83], [2.88, 3.01, 3.14], [0.827, 0.929, 1.07], [1.74, 1.93, 2.22]),
    row(0.6, [2.98, 3.72, 4.91], [2.98, 3.14, 3.31], [0.930, 1.03, 1.18], [1.56, 1.68, 1.86]),
    row(0.7, [3.09, 3.81, 4.97], [3.09, 3.28, 3.48], [1.03, 1.14, 1.29], [1.43, 1.50, 1.60]),
    row(0.8, [3.19, 3.91, 5.05], [3.19, 3.41, 3.65], [1.13, 1.25, 1.40], [1.34, 1.37, 1.42]),
    row(0.9, [3.29, 4.01, 5.12], [3.29, 3.54, 3.82], [1.23, 1.36, 1.51], [1.27, 1.27, 1.27]),
    row(1.0, [3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63], [1.21, 1.19, 1.16]),
    row(2.0 - 0.9, [3.51, 4.22, 5.30], [3.51, 3.81, 4.16], [1.44, 1.59, 1.77], [1.16, 1.11, 1.06]),
    row(2.0 - 0.8, [3.65, 4.36, 5.42], [3.65, 3.99, 4.39], [1.58, 1.75, 1.94], [1.10, 1.04, 0.954]),
    row(2.0 - 0.7, [3.82, 4.54, 5.58], [3.82, 4.21, 4.67], [1.76, 1.95, 2.18], [1.05, 0.965, 0.852]),
    row(2.0 - 0.6, [4.06, 4.78, 5.80], [4.06, 4.50, 5.04], [2.01, 2.23, 2.50], [1.01, 0.892, 0.751]),
    row(2.0 - 0.5, [4.37, 5.10, 6.11], [4.37, 4.90, 5.56], [2.35, 2.62, 2.96], [0.958, 0.819, 0.650]),
    row(2.0 - 0.4, [4.84, 5.57, 6.57], [4.84, 5.48, 6.31], [2.88, 3.24, 3.70], [0.912, 0.747, 0.549]),
    row(2.0 - 0.3, [5.57, 6.34, 7.34], [5.57, 6.40, 7.51], [3.79, 4.32, 5.01], [0.868, 0.674, 0.446]),
    row(2.0 - 0.2, [6.96, 7.78, 8.82], [6.96, 8.14, 9.79], [5.72, 6.63, 7.89], [0.828, 0.601, 0.341]),
    row(2.0 - 0.1, [10.7, 11.7, 12.9], [10.7, 12.8, 16.0], [12.2, 14.6, 18.0], [0.795, 0.526, 0.228]),
];

/// Kalker's dimensionless creep coefficients at one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KalkerCoefficients {
    pub c11: f64,
    pub c22: f64,
    pub c23: f64,
    pub c33: f64,
}

/// Parabolic interpolation in ν of the reciprocals, through ν = 0, 0.25, 0.5.
fn in_poisson(c: &[f64; 3], nu: f64) -> f64 {
    let (x0, x1, x2) = (0.0, 0.25, 0.5);
    let y = c.map(|v| 1.0 / v);
    let l0 = (nu - x1) * (nu - x2) / ((x0 - x1) * (x0 - x2));
    let l1 = (nu - x0) * (nu - x2) / ((x1 - x0) * (x1 - x2));
    let l2 = (nu - x0) * (nu - x1) / ((x2 - x0) * (x2 - x1));
    1.0 / (l0 * y[0] + l1 * y[1] + l2 * y[2])
}

impl KalkerCoefficients {
    /// C11, C22, C23, C33 for semi-axes a (rolling direction) and b, and Poisson's ratio ν.
    /// Linear in the table coordinate between rows; beyond a/b or b/a = 0.1 the end
    /// rows are used (Kalker's asymptotic expressions are not implemented).
    pub fn new(a: f64, b: f64, nu: f64) -> Self {
        let x = if a <= b { a / b } else { 2.0 - b / a };
        // A vanished patch (a = b = 0, zero load) takes the circle's coefficients,
        // which then multiply ab = 0.
        let x = if x.is_nan() { 1.0 } else { x.clamp(TABLE[0].x, TABLE[TABLE.len() - 1].x) };
        let i = TABLE.iter().rposition(|r| r.x <= x).unwrap().min(TABLE.len() - 2);
        let (r0, r1) = (&TABLE[i], &TABLE[i + 1]);
        let t = (x - r0.x) / (r1.x - r0.x);
        let lerp = |c0: &[f64; 3], c1: &[f64; 3]| {
            let (v0, v1) = (in_poisson(c0, nu), in_poisson(c1, nu));
            v0 + t * (v1 - v0)
        };
        KalkerCoefficients { c11: lerp(&r0.c11, &r1.c11), c22: lerp(&r0.c22, &r1.c22), c23: lerp(&r0.c23, &r1.c23), c33: lerp(&r0.c33, &r1.c33) }
    }
}

/// Kalker's linear creep law with dimensional coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KalkerLinear {
    /// Longitudinal creep coefficient f11 [N].
    pub f11: f64,
    /// Lateral creep coefficient f22 [N].
    pub f22: f64,
    /// Lateral/spin creep coefficient f23 [N·m].
    pub f23: f64,
    /// Spin creep coefficient f33 [N·m²].
    pub f33: f64,
}

impl KalkerLinear {
    /// Coefficients of a contact with semi-axes a, b and shear modulus G, multiplied
    /// by `scale` (the usual reduction factor for real, contaminated rails):
    /// f11 = G a b C11, f22 = G a b C22, f23 = G (ab)^(3/2) C23, f33 = G (ab)² C33.
    pub fn new(a: f64, b: f64, shear_modulus: f64, nu: f64, scale: f64) -> Self {
        let c = KalkerCoefficients::new(a, b, nu);
        let ab = a * b;
        KalkerLinear {
            f11: scale * shear_modulus * ab * c.c11,
            f22: scale * shear_modulus * ab * c.c22,
            f23: scale * shear_modulus * ab.powf(1.5) * c.c23,
            f33: scale * shear_modulus * ab * ab * c.c33,
        }
    }

    /// Kalker's linear law: Fx = −f11 ξx, Fy = −f22 ξy − f23 φ, Mz = f23 ξy − f33 φ.
    pub fn forces(&self, c: &Creepage) -> CreepForce {
        CreepForce { fx: -self.f11 * c.x, fy: -self.f22 * c.y - self.f23 * c.spin, mz: self.f23 * c.y - self.f33 * c.spin }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_points_are_exact() {
        // a/b = 0.5, ν = 0.25 and b/a = 0.5, ν = 0 and ν = 0.5.
        let c = KalkerCoefficients::new(0.5, 1.0, 0.25);
        assert!((c.c11 - 3.62).abs() < 1e-12 && (c.c22 - 3.01).abs() < 1e-12 && (c.c23 - 0.929).abs() < 1e-12);
        let c = KalkerCoefficients::new(1.0, 0.5, 0.0);
        assert!((c.c11 - 4.37).abs() < 1e-12 && (c.c22 - 4.37).abs() < 1e-12 && (c.c23 - 2.35).abs() < 1e-12);
        let c = KalkerCoefficients::new(1.0, 0.1, 0.5);
        assert!((c.c11 - 12.9).abs() < 1e-12 && (c.c22 - 16.0).abs() < 1e-12 && (c.c23 - 18.0).abs() < 1e-12);
        let c = KalkerCoefficients::new(1.0, 1.0, 0.5);
        assert!((c.c11 - 5.20).abs() < 1e-12);
    }

    /// Every tabulated point of every column, by both table branches (a < b, a > b,
    /// and the circle shared by both), against the table as printed.
    #[test]
    #[allow(clippy::approx_constant, clippy::type_complexity)] // 3.14 is Kalker's C22
    fn all_table_points_are_exact() {
        #[rustfmt::skip]
        let printed: [(f64, [f64; 3], [f64; 3], [f64; 3], [f64; 3]); 19] = [
            // a/b (< 1) or −b/a (a > b), then C11, C22, C23, C33 for ν = 0, 0.25, 0.5.
            (0.1, [2.51, 3.31, 4.85], [2.51, 2.52, 2.53], [0.334, 0.473, 0.731], [6.42, 8.28, 11.7]),
            (0.2, [2.59, 3.37, 4.81], [2.59, 2.63, 2.66], [0.483, 0.603, 0.809], [3.46, 4.27, 5.66]),
            (0.3, [2.68, 3.44, 4.80], [2.68, 2.75, 2.81], [0.607, 0.715, 0.889], [2.49, 2.96, 3.72]),
            (0.4, [2.78, 3.53, 4.82], [2.78, 2.88, 2.98], [0.720, 0.823, 0.977], [2.02, 2.32, 2.77]),
            (0.5, [2.88, 3.62, 4.83], [2.88, 3.01, 3.14], [0.827, 0.929, 1.07], [1.74, 1.93, 2.22]),
            (0.6, [2.98, 3.72, 4.91], [2.98, 3.14, 3.31], [0.930, 1.03, 1.18], [1.56, 1.68, 1.86]),
            (0.7, [3.09, 3.81, 4.97], [3.09, 3.28, 3.48], [1.03, 1.14, 1.29], [1.43, 1.50, 1.60]),
            (0.8, [3.19, 3.91, 5.05], [3.19, 3.41, 3.65], [1.13, 1.25, 1.40], [1.34, 1.37, 1.42]),
            (0.9, [3.29, 4.01, 5.12], [3.29, 3.54, 3.82], [1.23, 1.36, 1.51], [1.27, 1.27, 1.27]),
            (1.0, [3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63], [1.21, 1.19, 1.16]),
            (-0.9, [3.51, 4.22, 5.30], [3.51, 3.81, 4.16], [1.44, 1.59, 1.77], [1.16, 1.11, 1.06]),
            (-0.8, [3.65, 4.36, 5.42], [3.65, 3.99, 4.39], [1.58, 1.75, 1.94], [1.10, 1.04, 0.954]),
            (-0.7, [3.82, 4.54, 5.58], [3.82, 4.21, 4.67], [1.76, 1.95, 2.18], [1.05, 0.965, 0.852]),
            (-0.6, [4.06, 4.78, 5.80], [4.06, 4.50, 5.04], [2.01, 2.23, 2.50], [1.01, 0.892, 0.751]),
            (-0.5, [4.37, 5.10, 6.11], [4.37, 4.90, 5.56], [2.35, 2.62, 2.96], [0.958, 0.819, 0.650]),
            (-0.4, [4.84, 5.57, 6.57], [4.84, 5.48, 6.31], [2.88, 3.24, 3.70], [0.912, 0.747, 0.549]),
            (-0.3, [5.57, 6.34, 7.34], [5.57, 6.40, 7.51], [3.79, 4.32, 5.01], [0.868, 0.674, 0.446]),
            (-0.2, [6.96, 7.78, 8.82], [6.96, 8.14, 9.79], [5.72, 6.63, 7.89], [0.828, 0.601, 0.341]),
            (-0.1, [10.7, 11.7, 12.9], [10.7, 12.8, 16.0], [12.2, 14.6, 18.0], [0.795, 0.526, 0.228]),
        ];
        for (g, c11, c22, c23, c33) in printed {
            // a along the rolling direction: a = g, b = 1 for a ≤ b; a = 1, b = |g| otherwise.
            let (a, b) = if g > 0.0 { (g * 0.01, 0.01) } else { (0.01, -g * 0.01) };
            for (k, nu) in [0.0, 0.25, 0.5].into_iter().enumerate() {
                let c = KalkerCoefficients::new(a, b, nu);
                for (got, want, name) in [(c.c11, c11[k], "C11"), (c.c22, c22[k], "C22"), (c.c23, c23[k], "C23"), (c.c33, c33[k], "C33")] {
                    assert!((got - want).abs() < 1e-12 * want, "{name} at g={g}, ν={nu}: {got} vs {want}");
                }
            }
        }
    }

    #[test]
    fn dimensional_coefficients() {
        // f33 = G (ab)² C33 and the others, for a circle (C33 = 1.19 at ν = 0.25).
        let (a, g) = (0.006, 8.0e10);
        let k = KalkerLinear::new(a, a, g, 0.25, 1.0);
        let ab = a * a;
        assert!((k.f11 - g * ab * 4.12).abs() < 1e-9 * k.f11);
        assert!((k.f22 - g * ab * 3.67).abs() < 1e-9 * k.f22);
        assert!((k.f23 - g * ab.powf(1.5) * 1.47).abs() < 1e-9 * k.f23);
        assert!((k.f33 - g * ab * ab * 1.19).abs() < 1e-9 * k.f33);
        let f = k.forces(&Creepage { x: 0.0, y: 0.0, spin: 0.1 });
        assert!((f.mz + 0.1 * k.f33).abs() < 1e-12 * k.f33 && (f.fy + 0.1 * k.f23).abs() < 1e-9 * k.f23);
        // The scale multiplies every coefficient.
        let h = KalkerLinear::new(a, a, g, 0.25, 0.5);
        assert!((h.f33 - 0.5 * k.f33).abs() < 1e-12 * k.f33);
    }

    #[test]
    fn interpolation_lies_between_neighbours() {
        let c = KalkerCoefficients::new(0.75, 1.0, 0.28);
        let lo = KalkerCoefficients::new(0.7, 1.0, 0.28);
        let hi = KalkerCoefficients::new(0.8, 1.0, 0.28);
        assert!(lo.c11 < c.c11 && c.c11 < hi.c11);
        // ν = 0.28 lies between the ν = 0.25 and 0.5 columns.
        let c25 = KalkerCoefficients::new(1.0, 1.0, 0.25);
        let c50 = KalkerCoefficients::new(1.0, 1.0, 0.5);
        let c28 = KalkerCoefficients::new(1.0, 1.0, 0.28);
        assert!(c25.c11 < c28.c11 && c28.c11 < c50.c11);
    }

    #[test]
    fn linear_law_signs() {
        let k = KalkerLinear { f11: 1e7, f22: 8e6, f23: 1e3, f33: 0.0 };
        let f = k.forces(&Creepage { x: 1e-3, y: -2e-3, spin: 0.0 });
        assert_eq!(f.fx, -1e4);
        assert_eq!(f.fy, 1.6e4);
    }
}
