//! Joints: algebraic constraints between two bodies, which the augmented formulation
//! writes with Lagrange multipliers (Shabana Sections 2.6 and 6.3) and the embedding
//! cannot express in its trajectory coordinates.
//!
//! A distance joint (a traction rod: a pinned link of fixed length) keeps the points
//! P_a on body a and P_b on body b at their nominal distance L:
//! C = |d| − L = 0, d = (R_a + A_a ρ_a) − (R_b + A_b ρ_b). With e = d/|d| and the arms
//! ρ̄ = A ρ in global components, Ċ = e·ḋ and
//! C̈ = e·(R̈_a + ω̇_a × ρ̄_a − R̈_b − ω̇_b × ρ̄_b) + e·(ω_a × (ω_a × ρ̄_a) − ω_b × (ω_b × ρ̄_b))
//!     + (|ḋ|² − (e·ḋ)²)/|d|,
//! so the constraint's Jacobian rows are (eᵀ, (ρ̄_a × e)ᵀ) on a and the negatives on b,
//! and its multiplier is the force along the rod. The rod holds body b along the track:
//! the augmented formulation drops b's prescribed station in its favour.

use super::body::Motion;
use nalgebra::Vector3;

/// A distance joint between two bodies.
#[derive(Clone, Debug)]
pub struct Joint {
    pub name: String,
    pub a: usize,
    pub b: usize,
    /// The end points from each body's centre of gravity, body axes [m].
    pub arm_a: Vector3<f64>,
    pub arm_b: Vector3<f64>,
    /// Nominal length [m].
    pub length: f64,
}

/// What the augmented formulation needs of a joint at one instant.
#[derive(Clone, Copy, Debug)]
pub struct JointTerms {
    /// Unit vector from P_b to P_a.
    pub e: Vector3<f64>,
    /// ρ̄ × e of each end: the rows of the angular accelerations.
    pub moment_a: Vector3<f64>,
    pub moment_b: Vector3<f64>,
    /// C, Ċ and the part of C̈ without accelerations.
    pub violation: f64,
    pub rate: f64,
    pub bias: f64,
}

impl Joint {
    /// The constraint's terms for the bodies moving as `ma` and `mb`.
    pub fn terms(&self, ma: &Motion, mb: &Motion) -> JointTerms {
        let (pa, va, arm_a) = ma.point(&self.arm_a);
        let (pb, vb, arm_b) = mb.point(&self.arm_b);
        let d = pa - pb;
        let dd = va - vb;
        let dist = d.norm();
        let e = d / dist;
        let rate = e.dot(&dd);
        let centripetal = ma.omega.cross(&ma.omega.cross(&arm_a)) - mb.omega.cross(&mb.omega.cross(&arm_b));
        let bias = e.dot(&centripetal) + (dd.norm_squared() - rate * rate) / dist;
        JointTerms { e, moment_a: arm_a.cross(&e), moment_b: arm_b.cross(&e), violation: dist - self.length, rate, bias }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::multibody::body::{Body, Coords, Role};
    use crate::track::{Track, TrackCursor, TrackLocal};
    use nalgebra::Matrix3;

    /// Along a motion with constant coordinate rates the constraint's value changes at
    /// Ċ, and Ċ at the bias plus the Jacobian rows times the bodies' accelerations
    /// (by central differences), on a curved, canted track with both bodies rolling,
    /// yawing and pitching.
    #[test]
    fn rate_and_bias_are_the_derivatives_of_the_distance() {
        let track = Track::Uniform(TrackLocal::uniform(1.0 / 300.0, 0.1, 1.5));
        let body = |x: f64, h: f64| Body { name: "b".into(), role: Role::Bogie, mass: 1000.0, inertia: Matrix3::identity() * 500.0, x, height: h };
        let (ba, bb) = (body(0.0, 1.8), body(-2.0, 0.6));
        let joint = Joint { name: "rod".into(), a: 0, b: 1, arm_a: Vector3::new(-1.0, 0.2, -1.2), arm_b: Vector3::new(0.3, 0.2, 0.0), length: 0.0 };
        let qa = Coords::from_column_slice(&[10.0, 0.01, -0.02, 0.03, 0.01, -0.02]);
        let qb = Coords::from_column_slice(&[8.0, -0.02, 0.01, -0.01, 0.04, 0.03]);
        let qda = Coords::from_column_slice(&[20.0, 0.3, -0.1, 0.2, 0.1, -0.3]);
        let qdb = Coords::from_column_slice(&[20.0, -0.2, 0.2, 0.1, -0.4, 0.2]);
        let mut c = TrackCursor::default();
        let at = |t: f64, c: &mut TrackCursor| {
            let (qa, qb) = (qa + qda * t, qb + qdb * t);
            let ma = ba.motion(&track.frame(qa[0], c), &qa, &qda);
            let mb = bb.motion(&track.frame(qb[0], c), &qb, &qdb);
            (joint.terms(&ma, &mb), ma, mb)
        };
        let (t0, ma, mb) = at(0.0, &mut c);
        let h = 1e-5;
        let (tp, ..) = at(h, &mut c);
        let (tn, ..) = at(-h, &mut c);
        let rate = (tp.violation - tn.violation) / (2.0 * h);
        assert!((rate - t0.rate).abs() < 1e-7 * (1.0 + t0.rate.abs()), "{rate} vs {}", t0.rate);
        // The accelerations of the motion at q̈ = 0, and C̈ from the rows and the bias.
        let (acc_a, alpha_a) = ba.accelerations(&ma, &Coords::zeros());
        let (acc_b, alpha_b) = bb.accelerations(&mb, &Coords::zeros());
        let second = t0.e.dot(&(acc_a - acc_b)) + t0.moment_a.dot(&alpha_a) - t0.moment_b.dot(&alpha_b) + t0.bias;
        let numeric = (tp.rate - tn.rate) / (2.0 * h);
        assert!((numeric - second).abs() < 1e-5 * (1.0 + numeric.abs()), "{numeric} vs {second}");
    }
}
