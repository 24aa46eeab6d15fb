//! The circular cylinder of radius a about the z axis,
//! r(u, v) = (a cos u, a sin u, v): principal curvatures 0 (along the axis) and 1/a
//! (round it), K = 0, H = 1/(2a) with the outward normal (do Carmo Section 3-3).

use super::surface::{Surface, SurfaceDerivatives};
use nalgebra::Vector3;

/// Cylinder of radius a \[m\]; u is the angle from +x \[rad\], v the height \[m\]. The
/// normal r_u × r_v points outwards, so the curvatures are 0 and +1/a.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylinder {
    radius: f64,
}

impl Cylinder {
    pub fn new(radius: f64) -> Self {
        assert!(radius > 0.0 && radius.is_finite(), "cylinder radius {radius}");
        Cylinder { radius }
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }
}

impl Surface for Cylinder {
    fn derivatives(&self, u: f64, v: f64) -> SurfaceDerivatives {
        let a = self.radius;
        let (sin, cos) = u.sin_cos();
        SurfaceDerivatives {
            r: Vector3::new(a * cos, a * sin, v),
            r_u: Vector3::new(-a * sin, a * cos, 0.0),
            r_v: Vector3::z(),
            r_uu: Vector3::new(-a * cos, -a * sin, 0.0),
            r_uv: Vector3::zeros(),
            r_vv: Vector3::zeros(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::surface::check_surface;
    use super::*;

    #[test]
    fn curvatures_zero_and_inverse_radius() {
        let cyl = Cylinder::new(0.3);
        for &(u, v) in &[(0.0, 0.0), (1.2, -0.5), (-2.7, 3.0)] {
            let c = cyl.curvature(u, v);
            assert!(c.k1.abs() < 1e-15 && (c.k2 - 1.0 / 0.3).abs() < 1e-14, "{c:?}");
            assert!(c.gaussian.abs() < 1e-15 && (c.mean - 0.5 / 0.3).abs() < 1e-14);
            assert!((c.normal - Vector3::new(u.cos(), u.sin(), 0.0)).norm() < 1e-15);
            // Straight along the axis, curved round it.
            assert!(c.d1.cross(&Vector3::z()).norm() < 1e-15);
            assert!(c.d2.cross(&Vector3::new(-u.sin(), u.cos(), 0.0)).norm() < 1e-15);
            let ff = cyl.first_fundamental_form(u, v);
            assert!((ff.e - 0.09).abs() < 1e-16 && ff.f == 0.0 && ff.g == 1.0);
            let sf = cyl.second_fundamental_form(u, v);
            assert!((sf.l + 0.3).abs() < 1e-16 && sf.m == 0.0 && sf.n == 0.0);
            check_surface(&cyl, u, v, 1e-4, 1e-7);
        }
    }
}
