//! Hertz's theory of normal contact between two elastic bodies of revolution-like
//! surfaces, from the principal curvatures of both at the contact point.
//!
//! With A, B the sums of the principal relative curvatures (A ≤ B, the semi-axis a
//! lying along the direction of A) and cos θ = (B − A)/(A + B), the eccentricity
//! e = √(1 − b²/a²) solves (Johnson, *Contact Mechanics*, Eq. 4.39)
//!   B/A = [E(e)/(1 − e²) − K(e)] / [K(e) − E(e)],
//! and the semi-axes are a = m·c, b = n·c with c = (3πN(k1 + k2)/(4(A + B)))^(1/3),
//! kᵢ = (1 − νᵢ²)/(π Eᵢ), m = (2E(e)/(π(1 − e²)))^(1/3), n = m·√(1 − e²)
//! (Shabana, *Mathematical Foundation of Railroad Vehicle Systems*, Section 5.3;
//! the classical m, n table follows).
//!
//! Force–penetration law ([`HertzContact`]): the approach δ = r c² (A + B) with
//! r = 2K(e)/(π m) (Timoshenko & Goodier §140) and c ∝ N^(1/3) give
//!   N = K_H δ^(3/2),  K_H = 4 / (3π (k1 + k2) r^(3/2) √(A + B)),
//! computed from the same elliptic integrals, not fitted; for a sphere of radius R on a
//! plane, r = 1 and A + B = 1/R give the classical K_H = (4/3) E* √R with
//! 1/E* = π (k1 + k2) (Johnson, *Contact Mechanics*, Eq. 4.23).

use crate::math::elliptic::complete_elliptic;
use std::f64::consts::PI;

/// Elastic constants of one body.
#[derive(Clone, Copy, Debug)]
pub struct Material {
    pub young: f64,
    pub poisson: f64,
}

impl Material {
    /// k = (1 − ν²)/(π E).
    pub fn k(&self) -> f64 {
        (1.0 - self.poisson * self.poisson) / (PI * self.young)
    }
    pub fn shear_modulus(&self) -> f64 {
        self.young / (2.0 * (1.0 + self.poisson))
    }
}

/// The contact ellipse.
#[derive(Clone, Copy, Debug)]
pub struct Ellipse {
    /// Semi-axis along the rolling direction [m].
    pub a: f64,
    /// Semi-axis across the rolling direction [m].
    pub b: f64,
    /// Mutual approach of the bodies [m].
    pub approach: f64,
    /// Maximum contact pressure 3N/(2πab) [Pa].
    pub max_pressure: f64,
}

pub struct Hertz;

/// Energy dissipation added to the elastic Hertz force.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum ContactDamping {
    /// Purely elastic: N = K_H δ^(3/2).
    #[default]
    None,
    /// Hunt & Crossley (1975): N = K_H δ^(3/2) (1 + (3/2) α δ̇), α [s/m], clipped at
    /// zero (the bodies never pull each other). The damping term carries the same
    /// δ^(3/2) as the elastic one, so the force is continuous at first contact (no jump
    /// of c·δ̇ as with a linear dashpot) and the hysteresis loop matches a coefficient
    /// of restitution e ≈ 1 − α v for an impact at speed v, which is what α is fitted
    /// to. Preferred here over a linear dashpot, which also gives a tensile force at
    /// the end of a restitution phase.
    HuntCrossley { alpha: f64 },
    /// Linear dashpot: N = K_H δ^(3/2) + c δ̇, c [N·s/m], clipped at zero. For
    /// comparison with models that specify a viscous contact damping.
    Linear { c: f64 },
}

impl ContactDamping {
    /// Hunt & Crossley's α from a coefficient of restitution e at impact speed v [m/s]:
    /// α = (1 − e)/v (Hunt & Crossley 1975, e = 1 − α v for α v ≪ 1).
    pub fn hunt_crossley_from_restitution(e: f64, impact_speed: f64) -> Self {
        ContactDamping::HuntCrossley { alpha: (1.0 - e) / impact_speed }
    }
}

/// A Hertz contact with fixed curvatures and materials: the force–penetration law,
/// its inverse, the ellipse and the pressure at any load without solving for the
/// eccentricity again.
#[derive(Clone, Copy, Debug)]
pub struct HertzContact {
    /// m, n, r of the contact's angle θ.
    m: f64,
    n: f64,
    r: f64,
    /// A + B [1/m].
    sum: f64,
    /// k1 + k2 [1/Pa].
    ks: f64,
    /// Whether the major axis lies across the rolling direction (A along x ≤ B).
    major_along_x: bool,
    /// K_H [N/m^(3/2)].
    stiffness: f64,
}

impl HertzContact {
    /// Curvatures as in [`Hertz::ellipse`]: `a_x` along the rolling direction, `b_y`
    /// across it (sums of both bodies' principal curvatures, ≥ 0, not both zero).
    pub fn new(a_x: f64, b_y: f64, wheel: Material, rail: Material) -> Self {
        let (small, large) = if a_x <= b_y { (a_x, b_y) } else { (b_y, a_x) };
        let sum = small + large;
        let theta = ((large - small) / sum).acos();
        let (m, n, r) = Hertz::coefficients_with_approach(theta);
        let ks = wheel.k() + rail.k();
        let stiffness = 4.0 / (3.0 * PI * ks * r.powf(1.5) * sum.sqrt());
        HertzContact { m, n, r, sum, ks, major_along_x: a_x <= b_y, stiffness }
    }

    /// K_H of N = K_H δ^(3/2) [N/m^(3/2)].
    pub fn stiffness(&self) -> f64 {
        self.stiffness
    }

    /// The elastic normal force N = K_H δ^(3/2) at penetration δ [m] (zero for δ ≤ 0).
    pub fn force(&self, delta: f64) -> f64 {
        if delta <= 0.0 {
            0.0
        } else {
            self.stiffness * delta * delta.sqrt()
        }
    }

    /// The normal force with damping at penetration δ and penetration rate δ̇ [m/s]
    /// (δ̇ > 0 while the bodies approach); zero out of contact and never negative.
    pub fn force_damped(&self, delta: f64, rate: f64, damping: ContactDamping) -> f64 {
        let elastic = self.force(delta);
        if elastic == 0.0 {
            return 0.0;
        }
        let n = match damping {
            ContactDamping::None => elastic,
            ContactDamping::HuntCrossley { alpha } => elastic * (1.0 + 1.5 * alpha * rate),
            ContactDamping::Linear { c } => elastic + c * rate,
        };
        n.max(0.0)
    }

    /// The penetration δ = (N / K_H)^(2/3) under normal force N (zero for N ≤ 0).
    pub fn penetration(&self, normal_force: f64) -> f64 {
        if normal_force <= 0.0 {
            0.0
        } else {
            (normal_force / self.stiffness).powf(2.0 / 3.0)
        }
    }

    /// The contact ellipse under normal force N, identical to [`Hertz::ellipse`].
    pub fn ellipse(&self, normal_force: f64) -> Ellipse {
        let c = (3.0 * PI * normal_force * self.ks / (4.0 * self.sum)).cbrt();
        let (major, minor) = (self.m * c, self.n * c);
        let (a, b) = if self.major_along_x { (major, minor) } else { (minor, major) };
        let max_pressure = if normal_force > 0.0 { 3.0 * normal_force / (2.0 * PI * a * b) } else { 0.0 };
        Ellipse { a, b, approach: self.r * c * c * self.sum, max_pressure }
    }

    /// Hertz's maximum pressure p0 = 3N/(2πab) [Pa] under normal force N.
    pub fn max_pressure(&self, normal_force: f64) -> f64 {
        self.ellipse(normal_force).max_pressure
    }
}

impl Hertz {
    /// The Hertz coefficients (m, n) for the angle θ, cos θ = (B − A)/(A + B), A ≤ B.
    pub fn coefficients(theta: f64) -> (f64, f64) {
        let (m, n, _) = Self::coefficients_with_approach(theta);
        (m, n)
    }

    /// (m, n, r) with the approach factor r of [`Hertz::ellipse`].
    pub fn coefficients_with_approach(theta: f64) -> (f64, f64, f64) {
        let c = theta.cos().clamp(0.0, 1.0);
        if c < 1e-12 {
            return (1.0, 1.0, 1.0);
        }
        let ratio = (1.0 + c) / (1.0 - c); // B/A
                                           // B/A grows monotonically with e; bisect on g = b/a ∈ (0, 1].
                                           // f(g) = (E/g² − K)/(K − E) with modulus k = √(1 − g²) falls from ∞ to 1 as
                                           // g = b/a rises to 1 (smaller g, more eccentric, gives larger B/A). Newton's
                                           // method on it from Greenwood's b/a ≈ (A/B)^(2/3), kept inside a bracket that
                                           // bisection narrows where a step would leave it: a few elliptic integrals
                                           // instead of fifty bisections (the elastic contact calls this for every
                                           // contact point at every evaluation).
        let f = |g: f64| -> (f64, f64) {
            let k = (1.0 - g * g).sqrt();
            let (kk, ee) = complete_elliptic(k);
            let (p, q) = (ee / (g * g) - kk, kk - ee);
            // dK/dk = E/(k g²) − K/k, dE/dk = (E − K)/k, dk/dg = −g/k.
            let dk = -g / k;
            let dkk = (ee / (k * g * g) - kk / k) * dk;
            let dee = (ee - kk) / k * dk;
            let dp = dee / (g * g) - 2.0 * ee / (g * g * g) - dkk;
            (p / q - ratio, (dp * q - p * (dkk - dee)) / (q * q))
        };
        let (mut lo, mut hi) = (1e-9f64, 1.0f64);
        let mut g = ratio.powf(-2.0 / 3.0).clamp(lo, hi);
        for _ in 0..200 {
            let (r, slope) = f(g);
            if r > 0.0 {
                lo = g;
            } else {
                hi = g;
            }
            let mut next = g - r / slope;
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            let done = (next - g).abs() < 1e-15 || hi - lo < 1e-15;
            g = next;
            if done {
                break;
            }
        }
        let (k, e) = complete_elliptic((1.0 - g * g).sqrt());
        let m = (2.0 * e / (PI * g * g)).cbrt();
        let n = m * g;
        // Approach factor: δ = r · c² (A + B), r = 2K(e)/(π m) (see `ellipse`).
        let r = 2.0 * k / (PI * m);
        (m, n, r)
    }

    /// The contact ellipse under normal force `n` for the relative curvatures
    /// `a_x` (rolling direction) and `b_y` (lateral direction), both ≥ 0.
    pub fn ellipse(n: f64, a_x: f64, b_y: f64, wheel: Material, rail: Material) -> Ellipse {
        let (small, large) = if a_x <= b_y { (a_x, b_y) } else { (b_y, a_x) };
        let sum = small + large;
        let theta = ((large - small) / sum).acos();
        let (m, nn, r) = Self::coefficients_with_approach(theta);
        let ks = wheel.k() + rail.k();
        let c = (3.0 * PI * n * ks / (4.0 * sum)).cbrt();
        let (major, minor) = (m * c, nn * c);
        // Timoshenko & Goodier §140: δ = 3N(k1 + k2)K(e)/(2a), a the major semi-axis,
        // which is r·c²(A + B); for a sphere on a plane it reduces to δ = a²/R.
        let approach = r * c * c * sum;
        let (a, b) = if a_x <= b_y { (major, minor) } else { (minor, major) };
        Ellipse { a, b, approach, max_pressure: 3.0 * n / (2.0 * PI * a * b) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The safeguarded Newton iteration solves the defining equation of b/a to
    /// rounding over the range of curvature ratios, from nearly circular contacts
    /// (where the equation itself loses digits as K − E → 0) to very elongated ones.
    #[test]
    fn eccentricity_solves_its_equation_at_every_ratio() {
        for i in 1..=80 {
            let ratio = 10f64.powf(i as f64 / 20.0);
            let c = (ratio - 1.0) / (ratio + 1.0);
            let (m, n, _) = Hertz::coefficients_with_approach(c.acos());
            let g = n / m;
            let (k, e) = complete_elliptic((1.0 - g * g).sqrt());
            let got = (e / (g * g) - k) / (k - e);
            assert!((got - ratio).abs() < 1e-9 * ratio, "B/A = {ratio}: b/a = {g} gives {got}");
        }
    }

    #[test]
    fn classical_m_n_table() {
        // Shabana Table 5.1 / Timoshenko & Goodier: θ [deg], m, n.
        let table = [
            (10.0, 6.612, 0.311),
            (20.0, 3.816, 0.412),
            (30.0, 2.731, 0.493),
            (45.0, 1.927, 0.604),
            (60.0, 1.486, 0.717),
            (70.0, 1.285, 0.800),
            (80.0, 1.128, 0.893),
            (90.0, 1.0, 1.0),
        ];
        for (deg, m_ref, n_ref) in table {
            let (m, n) = Hertz::coefficients(f64::to_radians(deg));
            // The table is rounded to four significant figures (three for n at 10°).
            assert!((m - m_ref).abs() <= 0.0006 * m_ref.max(1.0), "θ={deg}: m={m} vs {m_ref}");
            assert!((n - n_ref).abs() <= 0.0006, "θ={deg}: n={n} vs {n_ref}");
        }
    }

    #[test]
    fn sphere_on_flat_matches_hertz_closed_form() {
        // Sphere of radius R on a plane: a = (3NR/(4E*))^(1/3), δ = a²/R.
        let steel = Material { young: 2.1e11, poisson: 0.3 };
        let (r, n): (f64, f64) = (0.05, 1000.0);
        let e_star = 1.0 / (2.0 * (1.0 - 0.09) / 2.1e11);
        let a_ref = (3.0 * n * r / (4.0 * e_star)).cbrt();
        let el = Hertz::ellipse(n, 0.5 / r, 0.5 / r, steel, steel);
        assert!((el.a - a_ref).abs() < 1e-9 * a_ref.max(1.0) && (el.b - a_ref).abs() < 1e-12);
        assert!((el.approach - a_ref * a_ref / r).abs() < 1e-9 * el.approach, "{} {}", el.approach, a_ref * a_ref / r);
    }

    fn steel() -> Material {
        Material { young: 2.1e11, poisson: 0.3 }
    }

    #[test]
    fn sphere_on_plane_force_penetration() {
        // δ = (9N²/(16 R E*²))^(1/3) and N = (4/3) E* √R δ^(3/2).
        let (r, e_star) = (0.05, 2.1e11 / (2.0 * (1.0 - 0.09)));
        let h = HertzContact::new(0.5 / r, 0.5 / r, steel(), steel());
        assert!((h.stiffness() - 4.0 / 3.0 * e_star * r.sqrt()).abs() < 1e-9 * h.stiffness());
        for n in [10.0, 1.0e3, 1.0e5] {
            let delta_ref = (9.0 * n * n / (16.0 * r * e_star * e_star)).cbrt();
            let delta = h.penetration(n);
            assert!((delta - delta_ref).abs() < 1e-9 * delta_ref, "N={n}: δ={delta} vs {delta_ref}");
            assert!((h.force(delta) - n).abs() < 1e-9 * n);
            // p0 = (6 N E*² / (π³ R²))^(1/3).
            let p0_ref = (6.0 * n * e_star * e_star / (PI.powi(3) * r * r)).cbrt();
            assert!((h.max_pressure(n) - p0_ref).abs() < 1e-9 * p0_ref);
        }
        assert_eq!(h.force(-1e-6), 0.0);
        assert_eq!(h.penetration(0.0), 0.0);
    }

    #[test]
    fn force_law_agrees_with_the_ellipse() {
        // A wheel (r0 = 0.46 m) on a rail head (0.3 m), both orders of the curvatures:
        // the law's penetration is the ellipse's approach, and N ∝ δ^(3/2) exactly.
        for (ax, by) in [(0.5 / 0.46, 0.5 / 0.3), (0.5 / 0.3, 0.5 / 0.46), (1.0, 40.0)] {
            let h = HertzContact::new(ax, by, steel(), steel());
            for n in [5.0e3, 8.0e4, 2.0e5] {
                let el = Hertz::ellipse(n, ax, by, steel(), steel());
                let mine = h.ellipse(n);
                assert!((mine.a - el.a).abs() < 1e-12 * el.a && (mine.b - el.b).abs() < 1e-12 * el.b);
                assert!((h.penetration(n) - el.approach).abs() < 1e-9 * el.approach, "{} vs {}", h.penetration(n), el.approach);
                assert!((h.force(el.approach) - n).abs() < 1e-9 * n);
            }
            let (d1, d2) = (h.penetration(1.0e4), h.penetration(8.0e4));
            assert!((d2 / d1 - 4.0).abs() < 1e-9, "8× the load, 4× the approach");
        }
    }

    #[test]
    fn damping() {
        let h = HertzContact::new(2.0, 2.0, steel(), steel());
        let d = 5e-5;
        let n0 = h.force(d);
        let hc = ContactDamping::hunt_crossley_from_restitution(0.8, 1.0);
        let ContactDamping::HuntCrossley { alpha } = hc else { panic!("{hc:?}") };
        assert!((alpha - 0.2).abs() < 1e-15);
        // Approaching at 0.1 m/s: 1 + 1.5 · 0.2 · 0.1 = 1.03.
        assert!((h.force_damped(d, 0.1, hc) - 1.03 * n0).abs() < 1e-9 * n0);
        assert!((h.force_damped(d, -0.1, hc) - 0.97 * n0).abs() < 1e-9 * n0);
        // Never tensile, zero out of contact, elastic without damping.
        assert_eq!(h.force_damped(d, -100.0, hc), 0.0);
        assert_eq!(h.force_damped(-d, 1.0, hc), 0.0);
        assert_eq!(h.force_damped(d, 1.0, ContactDamping::None), n0);
        assert!((h.force_damped(d, 0.01, ContactDamping::Linear { c: 1e5 }) - (n0 + 1e3)).abs() < 1e-6);
    }
}
