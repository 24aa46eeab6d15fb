//! The circular helix r(t) = (a cos t, a sin t, c t), by arc length s = t √(a² + c²):
//! κ = a/(a² + c²), τ = c/(a² + c²) (do Carmo, *Differential Geometry of Curves and
//! Surfaces*, Section 1-5).

use super::curve::{CurveDerivatives, SpaceCurve};
use nalgebra::Vector3;

/// A helix about the z axis of radius a > 0 and pitch 2πc (c > 0 right-handed,
/// c < 0 left-handed), parameterised by arc length s \[m\] from (a, 0, 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Helix {
    radius: f64,
    rise: f64,
}

impl Helix {
    /// Radius a \[m\] and rise c [m per radian] of r(t) = (a cos t, a sin t, c t).
    pub fn new(radius: f64, rise: f64) -> Self {
        assert!(radius > 0.0 && radius.is_finite() && rise.is_finite(), "helix {radius} {rise}");
        Helix { radius, rise }
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }

    pub fn rise(&self) -> f64 {
        self.rise
    }

    /// Arc length per radian, √(a² + c²) \[m\].
    fn speed(&self) -> f64 {
        self.radius.hypot(self.rise)
    }
}

impl SpaceCurve for Helix {
    fn derivatives(&self, s: f64) -> CurveDerivatives {
        let (a, c, w) = (self.radius, self.rise, self.speed());
        let t = s / w;
        let (sin, cos) = t.sin_cos();
        CurveDerivatives {
            r: Vector3::new(a * cos, a * sin, c * t),
            r_s: Vector3::new(-a * sin, a * cos, c) / w,
            r_ss: Vector3::new(-a * cos, -a * sin, 0.0) / (w * w),
            r_sss: Vector3::new(a * sin, -a * cos, 0.0) / (w * w * w),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::curve::check_curve;
    use super::*;

    #[test]
    fn curvature_and_torsion_closed_forms() {
        for &(a, c) in &[(2.0, 0.5), (0.3, 1.7), (1.0, -0.8)] {
            let helix = Helix::new(a, c);
            let w2: f64 = a * a + c * c;
            for &s in &[0.0, 1.3, -4.1, 20.0] {
                let f = helix.frenet(s);
                assert!((f.curvature - a / w2).abs() < 1e-15 * a / w2, "{a} {c} {s}");
                assert!((f.torsion - c / w2).abs() < 1e-15 * (c / w2).abs(), "{a} {c} {s}");
                // The normal points horizontally at the axis; the binormal is
                // (c sin t, −c cos t, a)/√(a² + c²).
                let t = s / w2.sqrt();
                assert!((f.n - Vector3::new(-t.cos(), -t.sin(), 0.0)).norm() < 1e-14);
                let b = Vector3::new(c * t.sin(), -c * t.cos(), a) / w2.sqrt();
                assert!((f.b - b).norm() < 1e-14);
                // Arc length: unit speed, and the height grows at c/√(a² + c²).
                assert!((helix.derivatives(s).r_s.norm() - 1.0).abs() < 1e-15);
                assert!((helix.position(s).z - c * s / w2.sqrt()).abs() < 1e-13);
                check_curve(&helix, s, 1e-3, 1e-6);
            }
        }
    }
}
