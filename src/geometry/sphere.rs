//! The sphere of radius a about the origin in longitude u and latitude v,
//! r(u, v) = a (cos v cos u, cos v sin u, sin v): every point an umbilic with
//! κ₁ = κ₂ = 1/a, K = 1/a², with the outward normal (do Carmo Section 3-3).

use super::surface::{Surface, SurfaceDerivatives};
use nalgebra::Vector3;

/// Sphere of radius a \[m\]; u longitude \[rad\], v latitude \[rad\] (|v| < π/2: the poles
/// are singular points of the parameterisation). The normal r_u × r_v = r/a points
/// outwards, so both principal curvatures are +1/a.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    radius: f64,
}

impl Sphere {
    pub fn new(radius: f64) -> Self {
        assert!(radius > 0.0 && radius.is_finite(), "sphere radius {radius}");
        Sphere { radius }
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }
}

impl Surface for Sphere {
    fn derivatives(&self, u: f64, v: f64) -> SurfaceDerivatives {
        let a = self.radius;
        let (su, cu) = u.sin_cos();
        let (sv, cv) = v.sin_cos();
        SurfaceDerivatives {
            r: a * Vector3::new(cv * cu, cv * su, sv),
            r_u: a * Vector3::new(-cv * su, cv * cu, 0.0),
            r_v: a * Vector3::new(-sv * cu, -sv * su, cv),
            r_uu: a * Vector3::new(-cv * cu, -cv * su, 0.0),
            r_uv: a * Vector3::new(sv * su, -sv * cu, 0.0),
            r_vv: a * Vector3::new(-cv * cu, -cv * su, -sv),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::surface::check_surface;
    use super::*;

    #[test]
    fn umbilic_with_inverse_radius() {
        let sphere = Sphere::new(2.5);
        for &(u, v) in &[(0.0, 0.0), (0.8, 0.6), (-2.0, -1.2), (3.0, 1.4)] {
            let c = sphere.curvature(u, v);
            assert!((c.k1 - 0.4).abs() < 1e-14 && (c.k2 - 0.4).abs() < 1e-14, "{c:?}");
            assert!((c.gaussian - 0.16).abs() < 1e-14 && (c.mean - 0.4).abs() < 1e-14);
            let r = sphere.position(u, v);
            assert!((r.norm() - 2.5).abs() < 1e-14);
            assert!((c.normal - r / 2.5).norm() < 1e-15);
            // Every direction is principal: K, H the same from the forms.
            assert!((sphere.gaussian_curvature(u, v) - 0.16).abs() < 1e-14);
            assert!((sphere.mean_curvature(u, v) - 0.4).abs() < 1e-14);
            check_surface(&sphere, u, v, 1e-4, 1e-7);
        }
    }
}
