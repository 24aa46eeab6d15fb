//! The clothoid (Euler spiral), the transition curve between tangent and circular
//! track: curvature linear in arc length, κ(s) = s/A², heading θ(s) = s²/(2A²), and
//!   x(s) = ∫₀ˢ cos θ = k C(s/k),  y(s) = ∫₀ˢ sin θ = k S(s/k),  k = A√π,
//! with C, S the Fresnel integrals ([`fresnel`](mod@super::fresnel)).
//! A clothoid that reaches radius R after length L has A² = R L.

use super::curve::{CurveDerivatives, SpaceCurve};
use super::fresnel::fresnel;
use nalgebra::Vector3;
use std::f64::consts::PI;

/// A clothoid in the xy plane from the origin, heading along +x at s = 0 and turning
/// left (anticlockwise seen from +z) for s > 0; s is arc length \[m\]. For s < 0 it is
/// the point-symmetric branch, turning right. The Frenet curvature is |s|/A²; the
/// signed curvature of the plane curve is [`Clothoid::signed_curvature`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clothoid {
    parameter: f64,
}

impl Clothoid {
    /// Clothoid parameter A > 0 \[m\].
    pub fn new(parameter: f64) -> Self {
        assert!(parameter > 0.0 && parameter.is_finite(), "clothoid parameter {parameter}");
        Clothoid { parameter }
    }

    /// The transition that reaches `radius` R after `length` L: A = √(R L).
    pub fn from_radius_and_length(radius: f64, length: f64) -> Self {
        Self::new((radius * length).sqrt())
    }

    /// A \[m\].
    pub fn parameter(&self) -> f64 {
        self.parameter
    }

    /// s/A² [1/m], positive where the curve turns left.
    pub fn signed_curvature(&self, s: f64) -> f64 {
        s / (self.parameter * self.parameter)
    }

    /// Heading θ(s) = s²/(2A²) of the tangent from +x \[rad\].
    pub fn heading(&self, s: f64) -> f64 {
        s * s / (2.0 * self.parameter * self.parameter)
    }
}

impl SpaceCurve for Clothoid {
    /// r′ = (cos θ, sin θ, 0), r″ = θ′ (−sin θ, cos θ, 0),
    /// r‴ = θ″ (−sin θ, cos θ, 0) − θ′² (cos θ, sin θ, 0), θ′ = s/A², θ″ = 1/A².
    fn derivatives(&self, s: f64) -> CurveDerivatives {
        let a2 = self.parameter * self.parameter;
        let k = self.parameter * PI.sqrt();
        let (c, si) = fresnel(s / k);
        let (sin, cos) = self.heading(s).sin_cos();
        let tangent = Vector3::new(cos, sin, 0.0);
        let left = Vector3::new(-sin, cos, 0.0);
        let kappa = s / a2;
        CurveDerivatives { r: Vector3::new(k * c, k * si, 0.0), r_s: tangent, r_ss: kappa * left, r_sss: left / a2 - kappa * kappa * tangent }
    }
}

#[cfg(test)]
mod tests {
    use super::super::curve::check_curve;
    use super::*;

    #[test]
    fn curvature_linear_in_arc_length() {
        // A 100 m transition into a 300 m curve: A² = 30000 m².
        let clothoid = Clothoid::from_radius_and_length(300.0, 100.0);
        for &s in &[-80.0, -5.0, 0.0, 1.0, 60.0, 100.0, 400.0] {
            let f = clothoid.frenet(s);
            let kappa = s.abs() / 30000.0;
            assert!((f.curvature - kappa).abs() < 1e-15 * kappa.max(1e-3), "{s}");
            assert!(f.torsion == 0.0);
            if s != 0.0 {
                // Turns left for s > 0, right for s < 0.
                assert!((f.b - s.signum() * Vector3::z()).norm() < 1e-15);
            } else {
                assert!(f.is_straight());
            }
            check_curve(&clothoid, s, 1e-2, 1e-6);
        }
        assert!((clothoid.frenet(100.0).curvature - 1.0 / 300.0).abs() < 1e-16);
        assert!((clothoid.heading(100.0) - 100.0 / 600.0).abs() < 1e-16);
    }

    #[test]
    fn position_against_the_series_and_the_limit_point() {
        // x = s Σ (−1)ᵏ q²ᵏ/((2k)! 4ᵏ (4k + 1)), y = s Σ (−1)ᵏ q²ᵏ⁺¹/((2k + 1)! 2²ᵏ⁺¹ (4k + 3)),
        // q = (s/A)²: x = s − s⁵/(40A⁴) + …, y = s³/(6A²) − s⁷/(336A⁶) + …
        let a: f64 = 150.0;
        let clothoid = Clothoid::new(a);
        for &s in &[1.0, 25.0, 70.0, -40.0] {
            let q = (s / a).powi(2);
            let x = s * (1.0 - q * q / 40.0 + q.powi(4) / 3456.0 - q.powi(6) / 599040.0 + q.powi(8) / 175472640.0);
            let y = s * q / 6.0 * (1.0 - q * q / 56.0 + q.powi(4) / 7040.0 - q.powi(6) / 1612800.0);
            let r = clothoid.position(s);
            assert!((r.x - x).abs() < 1e-12 * a && (r.y - y).abs() < 1e-12 * a, "{s} {r:?}");
            assert!(r.z == 0.0);
        }
        // The spiral winds onto (A√π/2, A√π/2) (C(∞) = S(∞) = ½), within the radius
        // A²/s of its osculating circle.
        let s = 1e5;
        let end = a * PI.sqrt() / 2.0;
        let r = clothoid.position(s);
        assert!((r - Vector3::new(end, end, 0.0)).norm() <= a * a / s * (1.0 + 1e-6));
    }

    #[test]
    fn tangent_is_the_heading() {
        let clothoid = Clothoid::new(80.0);
        let s = 55.0;
        let t = clothoid.frenet(s).t;
        let theta = s * s / (2.0 * 6400.0);
        assert!((t - Vector3::new(theta.cos(), theta.sin(), 0.0)).norm() < 1e-15);
        assert!((clothoid.signed_curvature(-s) + s / 6400.0).abs() < 1e-18);
    }
}
