//! The torus of tube radius r about a centre circle of radius R in the xy plane,
//! r(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)
//! (do Carmo Section 3-3): with the outward normal, principal curvatures 1/r round
//! the tube and cos v/(R + r cos v) along the parallels, K = cos v/(r(R + r cos v)).

use super::surface::{Surface, SurfaceDerivatives};
use nalgebra::Vector3;

/// Torus with centre-circle radius R and tube radius r < R \[m\]; u is the angle about
/// the z axis, v the angle round the tube from the outer equator \[rad\]. The normal
/// r_u × r_v points out of the tube.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torus {
    centre_radius: f64,
    tube_radius: f64,
}

impl Torus {
    /// Centre-circle radius R and tube radius r, 0 < r < R \[m\].
    pub fn new(centre_radius: f64, tube_radius: f64) -> Self {
        assert!(tube_radius > 0.0 && centre_radius > tube_radius && centre_radius.is_finite(), "torus radii R = {centre_radius}, r = {tube_radius}");
        Torus { centre_radius, tube_radius }
    }

    pub fn centre_radius(&self) -> f64 {
        self.centre_radius
    }

    pub fn tube_radius(&self) -> f64 {
        self.tube_radius
    }
}

impl Surface for Torus {
    fn derivatives(&self, u: f64, v: f64) -> SurfaceDerivatives {
        let (big, r) = (self.centre_radius, self.tube_radius);
        let (su, cu) = u.sin_cos();
        let (sv, cv) = v.sin_cos();
        let rho = big + r * cv;
        SurfaceDerivatives {
            r: Vector3::new(rho * cu, rho * su, r * sv),
            r_u: Vector3::new(-rho * su, rho * cu, 0.0),
            r_v: Vector3::new(-r * sv * cu, -r * sv * su, r * cv),
            r_uu: Vector3::new(-rho * cu, -rho * su, 0.0),
            r_uv: Vector3::new(r * sv * su, -r * sv * cu, 0.0),
            r_vv: Vector3::new(-r * cv * cu, -r * cv * su, -r * sv),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::surface::check_surface;
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn equators_and_gaussian_curvature() {
        let (big, r): (f64, f64) = (3.0, 1.0);
        let torus = Torus::new(big, r);
        // Outer equator: 1/r round the tube, 1/(R + r) along it; convex.
        let c = torus.curvature(0.4, 0.0);
        assert!((c.k1 - 1.0 / (big + r)).abs() < 1e-15 && (c.k2 - 1.0 / r).abs() < 1e-15);
        // Inner equator: 1/r and −1/(R − r); a saddle.
        let c = torus.curvature(0.4, PI);
        assert!((c.k1 + 1.0 / (big - r)).abs() < 1e-14 && (c.k2 - 1.0 / r).abs() < 1e-14);
        assert!(c.gaussian < 0.0);
        // Top circle: flat along the parallel.
        let c = torus.curvature(0.4, PI / 2.0);
        assert!(c.k1.abs() < 1e-15 && (c.k2 - 1.0 / r).abs() < 1e-15);
        for &(u, v) in &[(0.0f64, 0.3f64), (1.0, 2.0), (-2.5, -1.0), (2.0, 4.0)] {
            let k: f64 = v.cos() / (r * (big + r * v.cos()));
            assert!((torus.gaussian_curvature(u, v) - k).abs() < 1e-14, "({u}, {v})");
            let c = torus.curvature(u, v);
            assert!((c.gaussian - k).abs() < 1e-14);
            let mut expect = [1.0 / r, v.cos() / (big + r * v.cos())];
            expect.sort_by(f64::total_cmp);
            assert!((c.k1 - expect[0]).abs() < 1e-14 && (c.k2 - expect[1]).abs() < 1e-14);
            // The tube circle is the principal direction of 1/r.
            let tube = Vector3::new(-v.sin() * u.cos(), -v.sin() * u.sin(), v.cos());
            let d_tube = if expect[1] == 1.0 / r { c.d2 } else { c.d1 };
            assert!(d_tube.cross(&tube).norm() < 1e-14);
            // Outward: from the tube's centre circle to the point.
            let centre = big * Vector3::new(u.cos(), u.sin(), 0.0);
            assert!((c.normal - (torus.position(u, v) - centre) / r).norm() < 1e-14);
            check_surface(&torus, u, v, 1e-4, 1e-7);
        }
    }
}
