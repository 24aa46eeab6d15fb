//! The straight line r(s) = p + s d, |d| = 1: tangent track.

use super::curve::{CurveDerivatives, SpaceCurve};
use nalgebra::Vector3;

/// A straight line through `origin` along the unit vector `direction`, parameterised
/// by arc length s \[m\]. Its Frenet frame has κ = τ = 0 and zero n and b
/// (see [`super::Frenet`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    origin: Vector3<f64>,
    direction: Vector3<f64>,
}

impl Line {
    /// The line through `origin` along `direction` (normalised here; must not be zero).
    pub fn new(origin: Vector3<f64>, direction: Vector3<f64>) -> Self {
        let norm = direction.norm();
        assert!(norm > 0.0 && norm.is_finite(), "line direction {direction:?}");
        Line { origin, direction: direction / norm }
    }

    pub fn origin(&self) -> Vector3<f64> {
        self.origin
    }

    /// Unit direction.
    pub fn direction(&self) -> Vector3<f64> {
        self.direction
    }
}

impl SpaceCurve for Line {
    fn derivatives(&self, s: f64) -> CurveDerivatives {
        CurveDerivatives { r: self.origin + s * self.direction, r_s: self.direction, r_ss: Vector3::zeros(), r_sss: Vector3::zeros() }
    }
}

#[cfg(test)]
mod tests {
    use super::super::curve::check_curve;
    use super::*;

    #[test]
    fn straight_with_unit_speed() {
        let line = Line::new(Vector3::new(1.0, -2.0, 0.5), Vector3::new(3.0, 0.0, 4.0));
        let p = line.position(10.0);
        assert!((p - Vector3::new(7.0, -2.0, 8.5)).norm() < 1e-14);
        let f = line.frenet(3.0);
        assert!(f.is_straight() && f.curvature == 0.0 && f.torsion == 0.0);
        assert!((f.t - Vector3::new(0.6, 0.0, 0.8)).norm() < 1e-15);
        assert!(f.n == Vector3::zeros() && f.b == Vector3::zeros());
        check_curve(&line, -4.0, 1e-3, 1e-10);
    }
}
