//! The circle of radius a in the xy plane, by arc length:
//! r(s) = c + a (cos(s/a), sin(s/a), 0): a circular curve of constant radius.

use super::curve::{CurveDerivatives, SpaceCurve};
use nalgebra::Vector3;

/// A circle about `centre` in the plane z = centre.z, run anticlockwise seen from +z,
/// starting at centre + (a, 0, 0); s is arc length \[m\]. κ = 1/a, τ = 0, the normal
/// points to the centre, the binormal is +z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    centre: Vector3<f64>,
    radius: f64,
}

impl Circle {
    /// `radius` > 0 \[m\].
    pub fn new(centre: Vector3<f64>, radius: f64) -> Self {
        assert!(radius > 0.0 && radius.is_finite(), "circle radius {radius}");
        Circle { centre, radius }
    }

    pub fn centre(&self) -> Vector3<f64> {
        self.centre
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }
}

impl SpaceCurve for Circle {
    fn derivatives(&self, s: f64) -> CurveDerivatives {
        let a = self.radius;
        let (sin, cos) = (s / a).sin_cos();
        CurveDerivatives {
            r: self.centre + a * Vector3::new(cos, sin, 0.0),
            r_s: Vector3::new(-sin, cos, 0.0),
            r_ss: Vector3::new(-cos, -sin, 0.0) / a,
            r_sss: Vector3::new(sin, -cos, 0.0) / (a * a),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::curve::check_curve;
    use super::*;

    #[test]
    fn curvature_is_the_inverse_radius() {
        let centre = Vector3::new(10.0, 20.0, 1.0);
        let circle = Circle::new(centre, 1200.0);
        for &s in &[0.0, 350.0, -1000.0, 5000.0] {
            let f = circle.frenet(s);
            assert!((f.curvature - 1.0 / 1200.0).abs() < 1e-18, "{}", f.curvature);
            assert!(f.torsion.abs() < 1e-20);
            let r = circle.position(s);
            assert!(((r - centre).norm() - 1200.0).abs() < 1e-10);
            assert!((f.n - (centre - r) / 1200.0).norm() < 1e-13);
            assert!((f.b - Vector3::z()).norm() < 1e-15);
            check_curve(&circle, s, 1.0, 1e-6);
        }
        // A quarter of the circumference turns the tangent by 90°.
        let quarter = circle.frenet(0.5 * std::f64::consts::PI * 1200.0);
        assert!((quarter.t + Vector3::x()).norm() < 1e-14);
    }
}
