//! A rotational spring–damper between two bodies: the secondary yaw stiffness of a
//! bogie, an anti-roll bar.

use super::spring_damper::Deflection;
use crate::multibody::body::{Motion, Wrench};
use nalgebra::{Matrix3, Vector3};

/// Torsion springs and dampers about body a's axes on the relative rotation of b,
/// the rotation vector θ of A_aᵀ A_b (exact for finite angles) and its rate
/// A_aᵀ (ω_b − ω_a): the moment on b is A_a (M₀ − K θ − C θ̇), its reaction on a.
#[derive(Clone, Debug)]
pub struct RotationalSpring {
    /// Stiffness and damping about x (roll), y (pitch), z (yaw) [N·m/rad, N·m·s/rad].
    pub stiffness: Vector3<f64>,
    pub damping: Vector3<f64>,
    pub preload: Vector3<f64>,
}

/// The rotation vector θ·n of a rotation matrix, θ = atan2(|v|, (tr R − 1)/2) with
/// v = ½ (R − Rᵀ)^∨ = sin θ · n: robust where R is the identity to rounding (the
/// arccosine of the trace, which nalgebra's `scaled_axis` takes, is NaN there once
/// rounding puts (tr R − 1)/2 above 1, as two bodies pitched alike on a grade do).
fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    let v = Vector3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]) * 0.5;
    let s = v.norm();
    if s == 0.0 {
        return Vector3::zeros();
    }
    v * (s.atan2(0.5 * (r.trace() - 1.0)) / s)
}

impl RotationalSpring {
    pub fn evaluate(&self, a: &Motion, b: &Motion) -> (Wrench, Wrench, Deflection) {
        let at = a.rotation.transpose();
        let angle = rotation_vector(&(at * b.rotation));
        let rate = at * (b.omega - a.omega);
        let local = self.preload - self.stiffness.component_mul(&angle) - self.damping.component_mul(&rate);
        let moment = a.rotation * local;
        let wb = Wrench { force: Vector3::zeros(), moment };
        let wa = Wrench { force: Vector3::zeros(), moment: -moment };
        (wa, wb, Deflection { deflection: angle, force: local })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    /// The rotation vector of a rotation about any axis by any angle up to π, and of
    /// a rotation matrix that is the identity but for rounding.
    #[test]
    fn rotation_vector_inverts_the_axis_angle_map() {
        for (axis, angle) in [(Vector3::new(1.0, 2.0, -0.5), 1e-9), (Vector3::new(0.0, 0.3, 1.0), 0.02), (Vector3::new(-1.0, 0.1, 0.2), 2.5)] {
            let v = axis.normalize() * angle;
            let back = rotation_vector(&Rotation3::new(v).into_inner());
            assert!((back - v).norm() < 1e-12 * (1.0 + angle), "{back} vs {v}");
        }
        // Two rotations of 0.02 rad about y, one by its matrix and one composed.
        let a = Rotation3::new(Vector3::new(0.0, 0.02, 0.0)).into_inner();
        let b = Rotation3::new(Vector3::new(0.0, 0.01, 0.0)).into_inner() * Rotation3::new(Vector3::new(0.0, 0.01, 0.0)).into_inner();
        let near = a.transpose() * b;
        assert!(rotation_vector(&near).iter().all(|x| x.is_finite() && x.abs() < 1e-15));
    }
}
