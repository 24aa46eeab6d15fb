//! FASTSIM: J.J. Kalker, "A fast algorithm for the simplified theory of rolling
//! contact", Vehicle System Dynamics 11 (1982) 1–13.
//!
//! Simplified theory (Kalker 1982, Section 2): the surface displacement is the traction
//! times a flexibility, u = L p, and the traction bound is μ times a parabolic pressure
//! p(x, y) = (2N/(πab)) (1 − x²/a² − y²/b²), which carries the normal force N. With the
//! body rolling in +x, material passes the patch from the leading edge x = a(y) to the
//! trailing edge x = −a(y), and where it adheres the slip vanishes:
//!   ∂px/∂x = ξ/L1 − φ y/L3,  ∂py/∂x = η/L2 + φ x/L3,  p = 0 at the leading edge,
//! with ξ, η, φ the longitudinal, lateral and spin creepages. Where |p| would exceed the
//! bound μ p it is cut back to the bound along its direction (Kalker 1982, Section 3:
//! the algorithm).
//!
//! Flexibilities (Kalker 1982, Section 2, so that small creepages reproduce Kalker's
//! linear theory): L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G), L3 = π a √(a/b)/(4 C23 G).
//! Kalker's algorithm uses one weighted flexibility
//!   L = (L1 |ξ| + L2 |η| + L3 |φ| c)/√(ξ² + η² + c² φ²),  c = √(ab)
//! ([`Flexibility::Weighted`], the default); [`Flexibility::Separate`] keeps the three
//! (each creepage with its own L), which matches the linear law for combined creepages.
//!
//! Discretisation: `ny` strips of equal width across the patch, each divided into `nx`
//! equal elements along x. The traction is computed at the element centres, marching
//! from the leading edge, and integrated by the midpoint rule (exact for the linear
//! traction of the adhesion area; centres keep the bound positive, whereas a node on the
//! trailing edge, where the bound vanishes, would cut a 1/nx share off the linear
//! range); the pressure is scaled so that its discrete integral is N exactly, so that
//! full slip gives |F| = μN.
//! The force is that of the rail on the wheel, with the linear limit
//! Fx = −f11 ξ, Fy = −f22 η − f23 φ.
//!
//! The spin moment Mz = ∫∫ (x py − y px) dA of the simplified theory is returned; its
//! linear limit is not Kalker's (f23 η − f33 φ): the simplified theory gives
//! (3π/32) G a² b C22 η (weighted: with L = L2) and −8a²b³φ/(15 L3).

use super::{CreepForce, Creepage, KalkerCoefficients, Patch};

/// How the three flexibilities enter the algorithm.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Flexibility {
    /// Kalker's (1982) single flexibility weighted by the creepages.
    #[default]
    Weighted,
    /// L1, L2, L3 for ξ, η, φ respectively.
    Separate,
}

/// The discretisation and flexibility option of FASTSIM.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FastsimParams {
    /// Elements per strip along the rolling direction (at least 2).
    pub nx: usize,
    /// Strips across the rolling direction (at least 1).
    pub ny: usize,
    pub flexibility: Flexibility,
}

impl Default for FastsimParams {
    fn default() -> Self {
        FastsimParams { nx: 20, ny: 20, flexibility: Flexibility::Weighted }
    }
}

/// Result of one FASTSIM solution.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FastsimResult {
    pub force: CreepForce,
    /// Fraction of the discretised area in slip (elements whose traction is on the
    /// traction bound), 0 … 1.
    pub slip_fraction: f64,
}

/// One element of the optional per-cell map.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cell {
    /// Centre of the element [m].
    pub x: f64,
    pub y: f64,
    /// Traction at the element's centre [Pa].
    pub px: f64,
    pub py: f64,
    /// Whether the element slips.
    pub slip: bool,
}

/// The per-cell adhesion/slip map: `ny` strips of `nx` elements, strip by strip from
/// y = −b, each from the leading edge.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SlipMap {
    pub nx: usize,
    pub ny: usize,
    pub cells: Vec<Cell>,
}

/// Kalker's flexibilities (L1, L2, L3) [m/Pa] of a patch (Kalker 1982, Section 2).
pub fn flexibilities(a: f64, b: f64, shear_modulus: f64, k: &KalkerCoefficients) -> (f64, f64, f64) {
    let l1 = 8.0 * a / (3.0 * k.c11 * shear_modulus);
    let l2 = 8.0 * a / (3.0 * k.c22 * shear_modulus);
    let l3 = std::f64::consts::PI * a * (a / b).sqrt() / (4.0 * k.c23 * shear_modulus);
    (l1, l2, l3)
}

/// FASTSIM with Kalker's coefficients of the patch.
pub fn fastsim(patch: &Patch, c: &Creepage, params: &FastsimParams, map: Option<&mut SlipMap>) -> FastsimResult {
    fastsim_with(patch, &patch.coefficients(), c, params, map)
}

/// [`fastsim`] with the Kalker coefficients supplied.
pub fn fastsim_with(patch: &Patch, k: &KalkerCoefficients, c: &Creepage, params: &FastsimParams, mut map: Option<&mut SlipMap>) -> FastsimResult {
    let (a, b) = (patch.a, patch.b);
    let nx = params.nx.max(2);
    let ny = params.ny.max(1);
    if let Some(m) = map.as_deref_mut() {
        m.nx = nx;
        m.ny = ny;
        m.cells.clear();
        m.cells.reserve(nx * ny);
    }
    if !(a > 0.0 && b > 0.0) {
        return FastsimResult::default();
    }
    let (mut l1, mut l2, mut l3) = flexibilities(a, b, patch.shear_modulus, k);
    if params.flexibility == Flexibility::Weighted {
        let cc = (a * b).sqrt();
        let norm = (c.x * c.x + c.y * c.y + cc * cc * c.spin * c.spin).sqrt();
        let l = if norm > 0.0 { (l1 * c.x.abs() + l2 * c.y.abs() + l3 * cc * c.spin.abs()) / norm } else { l1 };
        (l1, l2, l3) = (l, l, l);
    }
    let (gx, gy, gs) = (c.x / l1, c.y / l2, c.spin / l3);
    let dy = 2.0 * b / ny as f64;
    let inv_nx = 1.0 / nx as f64;
    // Discrete pressure normalisation: the midpoint rule over nx elements integrates
    // a(y)² − x² to (4/3) a(y)³ (1 + 1/(2 nx²)) exactly; the strips sum it likewise.
    let mut sum = 0.0;
    for j in 0..ny {
        let y = -b + (j as f64 + 0.5) * dy;
        let aj = a * (1.0 - (y / b) * (y / b)).sqrt();
        sum += aj * aj * aj;
    }
    let weight = 4.0 / 3.0 * (1.0 + 0.5 * inv_nx * inv_nx) * dy / (a * a);
    // Traction bound μ p = bound_k (a(y)² − x²).
    let bound_k = patch.mu.max(0.0) * patch.normal_force.max(0.0) / (weight * sum * a * a);
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    let (mut slip_area, mut area) = (0.0, 0.0);
    for j in 0..ny {
        let y = -b + (j as f64 + 0.5) * dy;
        let aj2 = a * a * (1.0 - (y / b) * (y / b));
        let aj = aj2.sqrt();
        let dx = 2.0 * aj * inv_nx;
        let step_x = (gx - gs * y) * dx;
        // From the leading edge to the first centre: half a step; the spin term of
        // ∂py/∂x is integrated exactly over each step (x at the step's middle).
        let (mut px, mut py) = (-0.5 * step_x, -(gy + gs * (aj - 0.25 * dx)) * 0.5 * dx);
        let (mut sx, mut sy, mut sm) = (0.0, 0.0, 0.0);
        let mut strip_slip = 0usize;
        for i in 0..nx {
            let x = aj - (i as f64 + 0.5) * dx;
            if i > 0 {
                px -= step_x;
                py -= (gy + gs * (x + 0.5 * dx)) * dx;
            }
            let g = bound_k * (aj2 - x * x);
            let q2 = px * px + py * py;
            let slip = q2 > g * g;
            if slip {
                let s = g / q2.sqrt();
                px *= s;
                py *= s;
                strip_slip += 1;
            }
            sx += px;
            sy += py;
            sm += x * py - y * px;
            if let Some(m) = map.as_deref_mut() {
                m.cells.push(Cell { x, y, px, py, slip });
            }
        }
        let w = dx * dy;
        fx += sx * w;
        fy += sy * w;
        mz += sm * w;
        slip_area += strip_slip as f64 * w;
        area += 2.0 * aj * dy;
    }
    FastsimResult { force: CreepForce { fx, fy, mz }, slip_fraction: if area > 0.0 { slip_area / area } else { 0.0 } }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::creep::KalkerLinear;
    use std::f64::consts::PI;

    fn patch() -> Patch {
        Patch { a: 0.006, b: 0.0045, normal_force: 9.0e4, mu: 0.3, shear_modulus: 8.0e10, poisson: 0.28, speed: 30.0 }
    }

    fn separate(nx: usize, ny: usize) -> FastsimParams {
        FastsimParams { nx, ny, flexibility: Flexibility::Separate }
    }

    #[test]
    fn small_creepage_is_kalkers_linear_law() {
        let p = patch();
        let lin = KalkerLinear::new(p.a, p.b, p.shear_modulus, p.poisson, 1.0);
        for params in [FastsimParams::default(), separate(20, 20)] {
            for c in [Creepage { x: 1e-6, y: 0.0, spin: 0.0 }, Creepage { x: 0.0, y: -1e-6, spin: 0.0 }, Creepage { x: 0.0, y: 0.0, spin: 1e-5 }] {
                let f = fastsim(&p, &c, &params, None).force;
                let l = lin.forces(&c);
                assert!((f.fx - l.fx).abs() <= 0.005 * l.fx.abs() + 1e-9, "{c:?} {params:?}: {} vs {}", f.fx, l.fx);
                assert!((f.fy - l.fy).abs() <= 0.01 * l.fy.abs() + 1e-9, "{c:?} {params:?}: {} vs {}", f.fy, l.fy);
            }
        }
        // Combined creepages with separate flexibilities: the linear law itself.
        let c = Creepage { x: 1e-6, y: -2e-6, spin: 1e-5 };
        let (f, l) = (fastsim(&p, &c, &separate(20, 20), None).force, lin.forces(&c));
        assert!((f.fx - l.fx).abs() < 0.005 * l.fx.abs() && (f.fy - l.fy).abs() < 0.01 * l.fy.abs());
        // The simplified theory's spin moment: −8a²b³φ/(15 L3) for pure spin.
        let (_, _, l3) = flexibilities(p.a, p.b, p.shear_modulus, &p.coefficients());
        let f = fastsim(&p, &Creepage { x: 0.0, y: 0.0, spin: 1e-5 }, &FastsimParams::default(), None).force;
        let want = -8.0 * p.a * p.a * p.b.powi(3) * 1e-5 / (15.0 * l3);
        assert!((f.mz - want).abs() < 0.01 * want.abs(), "{} vs {want}", f.mz);
    }

    #[test]
    fn large_creepage_is_mu_n() {
        let p = patch();
        let mu_n = p.mu * p.normal_force;
        let f = fastsim(&p, &Creepage { x: 0.5, y: 0.0, spin: 0.0 }, &FastsimParams::default(), None);
        assert!((f.force.fx + mu_n).abs() < 1e-9 * mu_n, "{}", f.force.fx);
        assert!((f.slip_fraction - 1.0).abs() < 1e-12);
        let f = fastsim(&p, &Creepage { x: -0.3, y: 0.4, spin: 0.0 }, &separate(7, 13), None).force;
        assert!((f.fx.hypot(f.fy) - mu_n).abs() < 1e-3 * mu_n && f.fx > 0.0 && f.fy < 0.0);
    }

    /// Pure longitudinal creepage in the continuous simplified theory, solved strip by
    /// strip: with t = ξ/(L1 μ k), k = 2N/(π a³ b), a strip of half-length a(y) adheres
    /// from the leading edge over 2a(y) − t and carries
    ///   μ k (4/3) a(y)³ [1 − (1 − u)³],  u = min(1, t/(2a(y))),
    /// the simplified theory's counterpart of Carter's 1 − (1 − u)² for Hertz pressure;
    /// its slip length is min(t, 2a(y)). Integrated over y by a fine midpoint rule.
    fn simplified_theory(p: &Patch, xi: f64) -> (f64, f64) {
        let (l1, _, _) = flexibilities(p.a, p.b, p.shear_modulus, &p.coefficients());
        let kk = 2.0 * p.normal_force / (PI * p.a.powi(3) * p.b);
        let t = xi / (l1 * p.mu * kk);
        let n = 200_000;
        let dy = 2.0 * p.b / n as f64;
        let (mut f, mut slip) = (0.0, 0.0);
        for j in 0..n {
            let y = -p.b + (j as f64 + 0.5) * dy;
            let aj = p.a * (1.0 - (y / p.b).powi(2)).sqrt();
            let u = (t / (2.0 * aj)).min(1.0);
            f += p.mu * kk * 4.0 / 3.0 * aj.powi(3) * (1.0 - (1.0 - u).powi(3)) * dy;
            slip += t.min(2.0 * aj) * dy;
        }
        (f, slip / (PI * p.a * p.b))
    }

    #[test]
    fn pure_longitudinal_creep_matches_the_strip_solution() {
        let p = patch();
        let mu_n = p.mu * p.normal_force;
        // The reference saturates: ξ well past full slip gives μN.
        assert!((simplified_theory(&p, 0.05).0 - mu_n).abs() < 1e-6 * mu_n);
        for xi in [2e-4, 5e-4, 1e-3, 2e-3, 4e-3] {
            let (want, slip_want) = simplified_theory(&p, xi);
            let c = Creepage { x: xi, y: 0.0, spin: 0.0 };
            let coarse = fastsim(&p, &c, &FastsimParams::default(), None);
            let fine = fastsim(&p, &c, &FastsimParams { nx: 200, ny: 200, ..FastsimParams::default() }, None);
            // 20 × 20: +2.2 % at ξ = 2e-4, where the slip zone is under one element long,
            // then under 0.3 %; 200 × 200: under 1.5e-4 (measured).
            let tol = if xi < 3e-4 { 0.025 } else { 0.004 };
            assert!((-coarse.force.fx - want).abs() < tol * want, "ξ={xi}: 20×20 {} vs {want}", -coarse.force.fx);
            assert!((-fine.force.fx - want).abs() < 3e-4 * want, "ξ={xi}: 200×200 {} vs {want}", -fine.force.fx);
            assert!((coarse.slip_fraction - slip_want).abs() < 0.01, "ξ={xi}: slip {} vs {slip_want}", coarse.slip_fraction);
            assert!((fine.slip_fraction - slip_want).abs() < 0.002, "ξ={xi}: slip {} vs {slip_want}", fine.slip_fraction);
        }
    }

    #[test]
    fn map_and_symmetry() {
        let p = patch();
        let mut map = SlipMap::default();
        let c = Creepage { x: 1e-3, y: 0.0, spin: 0.0 };
        let r = fastsim(&p, &c, &separate(10, 8), Some(&mut map));
        assert_eq!((map.nx, map.ny, map.cells.len()), (10, 8, 80));
        // Without the map the same result.
        assert_eq!(fastsim(&p, &c, &separate(10, 8), None), r);
        // Adhesion at the leading edge, slip at the trailing edge of every strip.
        for j in 0..8 {
            assert!(!map.cells[j * 10].slip && map.cells[j * 10 + 9].slip);
        }
        // Reversed creepage reverses the forces; lateral creepage yields no Fx.
        let m = fastsim(&p, &Creepage { x: -1e-3, y: 0.0, spin: 0.0 }, &separate(10, 8), None);
        assert!((m.force.fx + r.force.fx).abs() < 1e-9 * r.force.fx.abs() && r.force.fy.abs() < 1e-9 * r.force.fx.abs());
        // Spin with the lateral creepage's sign adds to the lateral force.
        let only = fastsim(&p, &Creepage { x: 0.0, y: 1e-3, spin: 0.0 }, &FastsimParams::default(), None).force.fy;
        let both = fastsim(&p, &Creepage { x: 0.0, y: 1e-3, spin: 0.5 }, &FastsimParams::default(), None).force.fy;
        assert!(only < 0.0 && both < only);
    }
}
