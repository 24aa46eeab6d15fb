//! A rigid body in trajectory coordinates (Shabana Sections 2.5, 3.6 and 6.2).
//!
//! Each body has its own body track coordinate system: the track frame A(s) at the
//! body's arc length s, with origin R(s) on the centreline. The body's six
//! coordinates are q = (s, y, z, φ, θ, ψ): the arc length, the lateral and vertical
//! displacements of its centre of gravity in that frame (the nominal height h above
//! the rails included: u = (0, y, h + z)), and roll, pitch and yaw relative to it,
//! A_r = R_z(ψ) R_x(φ) R_y(θ) (for a wheelset θ is the spin angle about the axle).
//!
//! r = R(s) + A(s) u,                      A_b = A(s) A_r(φ, θ, ψ)
//! ṙ = A [(x̂ + w × u) ṡ + u̇],              ω = A (w ṡ + ω_r)
//! with w the Darboux vector of the track frame (A′ = A w̃) and
//! ω_r = ψ̇ ẑ + φ̇ R_z x̂ + θ̇ R_z R_x ŷ. Lagrange's equations in these coordinates are
//! M(q) q̈ = Q_e + Q_v with M = m Lᵀ L + Hᵀ Ī H (L = ∂ṙ/∂q̇, H = ∂ω/∂q̇) and the
//! quadratic velocity vector Q_v = −m Lᵀ c_r − Hᵀ (Ī c_ω + ω × Ī ω), c_r and c_ω the
//! accelerations at q̈ = 0: the centripetal and Coriolis terms of the moving frame
//! (curvature, its rate in spirals, the roll rate of cant ramps, grade) exactly.
//! Everything is computed in the components of the body's own track frame; forces
//! from other bodies arrive in global components and are turned into it.

use crate::track::Frame;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Indices of the six trajectory coordinates.
pub const S: usize = 0;
pub const Y: usize = 1;
pub const Z: usize = 2;
pub const ROLL: usize = 3;
pub const PITCH: usize = 4;
pub const YAW: usize = 5;
pub const COORDINATE_NAMES: [&str; 6] = ["s", "y", "z", "roll", "pitch", "yaw"];

pub type Coords = SVector<f64, 6>;
pub type Mat6 = SMatrix<f64, 6, 6>;
pub type Jacobian = SMatrix<f64, 3, 6>;

/// What a body is in the vehicle: names its outputs and its modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Carbody,
    Bogie,
    /// A wheelset: its pitch coordinate is the spin angle about the axle.
    Wheelset,
}

/// A rigid body with its nominal place in the vehicle.
#[derive(Clone, Debug)]
pub struct Body {
    pub name: String,
    pub role: Role,
    pub mass: f64,
    /// Inertia tensor about the centre of gravity in body axes [kg·m²].
    pub inertia: Matrix3<f64>,
    /// Longitudinal position of the centre of gravity ahead of the vehicle's reference
    /// point, along the track [m].
    pub x: f64,
    /// Height of the centre of gravity above the plane of the rails, nominal [m].
    pub height: f64,
}

/// A force and a moment about a body's centre of gravity, global components.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
}

impl Wrench {
    /// Adds a force acting at the point `arm` from the centre of gravity.
    pub fn add_at(&mut self, arm: &Vector3<f64>, force: &Vector3<f64>) {
        self.force += force;
        self.moment += arm.cross(force);
    }
}

/// Where a body is and how it moves at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    pub frame: Frame,
    /// Centre of gravity, orientation A_b, velocity and angular velocity (global).
    pub position: Vector3<f64>,
    pub rotation: Matrix3<f64>,
    pub velocity: Vector3<f64>,
    pub omega: Vector3<f64>,
    /// ∂ṙ/∂q̇ and ∂ω/∂q̇ in track components.
    pub l: Jacobian,
    pub h: Jacobian,
    /// Accelerations at q̈ = 0 in track components.
    pub acc_bias: Vector3<f64>,
    pub alpha_bias: Vector3<f64>,
    /// ω in track components.
    omega_track: Vector3<f64>,
    /// Inertia tensor in track components, A_r I A_rᵀ.
    inertia_track: Matrix3<f64>,
}

impl Motion {
    /// The global position and velocity of a body-fixed point `local` (body axes,
    /// from the centre of gravity), and its arm A_b·local.
    pub fn point(&self, local: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let arm = self.rotation * local;
        (self.position + arm, self.velocity + self.omega.cross(&arm), arm)
    }

    /// Generalized force L̄ᵀ f̄ + H̄ᵀ τ̄ of a wrench (global components).
    pub fn generalized(&self, w: &Wrench) -> Coords {
        let at = self.frame.rotation.transpose();
        self.transposed(&(at * w.force), &(at * w.moment))
    }

    /// L̄ᵀ f + H̄ᵀ τ (track components) by the columns that [`Body::motion`] fills: L̄ has
    /// the tangent under s and unit columns under y and z, H̄ the Darboux vector under s
    /// and the roll, pitch and yaw axes under theirs (a 6×3 product would spend most of
    /// its work on the zeros).
    fn transposed(&self, f: &Vector3<f64>, tau: &Vector3<f64>) -> Coords {
        let (l, h) = (&self.l, &self.h);
        let dot = |m: &Jacobian, c: usize, v: &Vector3<f64>| m[(0, c)] * v.x + m[(1, c)] * v.y + m[(2, c)] * v.z;
        Coords::new(dot(l, S, f) + dot(h, S, tau), f.y, f.z, dot(h, ROLL, tau), dot(h, PITCH, tau), dot(h, YAW, tau))
    }

    /// The force and moment directions (global) whose products with a wrench give
    /// zᵀ Q of its generalized force Q = [`Self::generalized`]: A L̄ z and A H̄ z. With z
    /// a row of a system's inverse, one component of its solution costs two dot
    /// products per wrench.
    pub fn work_rates(&self, z: &Coords) -> (Vector3<f64>, Vector3<f64>) {
        let a = &self.frame.rotation;
        (a * (self.l * z), a * (self.h * z))
    }
}

impl Body {
    /// Kinematics at coordinates q and velocities q̇ on the track frame at q[S].
    pub fn motion(&self, frame: &Frame, q: &Coords, qd: &Coords) -> Motion {
        let w = frame.darboux;
        let dw = frame.darboux_rate;
        let u = Vector3::new(0.0, q[Y], self.height + q[Z]);
        let ud = Vector3::new(0.0, qd[Y], qd[Z]);
        let sd = qd[S];
        let tangent = Vector3::x() + w.cross(&u);
        let vel = tangent * sd + ud;
        let (sy, cy) = q[YAW].sin_cos();
        let (sr, cr) = q[ROLL].sin_cos();
        let rz = Matrix3::new(cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0);
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr);
        let (sp, cp) = q[PITCH].sin_cos();
        let ry = Matrix3::new(cp, 0.0, sp, 0.0, 1.0, 0.0, -sp, 0.0, cp);
        let e_yaw = Vector3::z();
        let e_roll = Vector3::new(cy, sy, 0.0);
        let rzx = rz * rx;
        let e_pitch = rzx.column(1).into_owned();
        let relative = rzx * ry;
        let omega_r = e_yaw * qd[YAW] + e_roll * qd[ROLL] + e_pitch * qd[PITCH];
        let omega_track = w * sd + omega_r;
        let mut l = Jacobian::zeros();
        l.set_column(S, &tangent);
        l[(1, Y)] = 1.0;
        l[(2, Z)] = 1.0;
        let mut h = Jacobian::zeros();
        h.set_column(S, &w);
        h.set_column(ROLL, &e_roll);
        h.set_column(PITCH, &e_pitch);
        h.set_column(YAW, &e_yaw);
        let acc_bias = w.cross(&vel) * sd + dw.cross(&u) * (sd * sd) + w.cross(&ud) * sd;
        let alpha_bias = w.cross(&omega_r) * sd
            + dw * (sd * sd)
            + e_yaw.cross(&e_roll) * (qd[ROLL] * qd[YAW])
            + (e_yaw * qd[YAW] + e_roll * qd[ROLL]).cross(&e_pitch) * qd[PITCH];
        let a = frame.rotation;
        Motion {
            frame: *frame,
            position: frame.origin + a * u,
            rotation: a * relative,
            velocity: a * vel,
            omega: a * omega_track,
            l,
            h,
            acc_bias,
            alpha_bias,
            omega_track,
            inertia_track: relative * self.inertia * relative.transpose(),
        }
    }

    /// M = m L̄ᵀ L̄ + H̄ᵀ Ī H̄, by the columns of L̄ and H̄ that are not zero (see
    /// [`Motion::transposed`]): L̄ᵀ L̄ couples s with y and z only, H̄ has no y or z
    /// column.
    pub fn mass_matrix(&self, m: &Motion) -> Mat6 {
        const ANGULAR: [usize; 4] = [S, ROLL, PITCH, YAW];
        let mut out = Mat6::zeros();
        let ih = ANGULAR.map(|j| m.inertia_track * m.h.column(j));
        for &i in &ANGULAR {
            let hi = m.h.column(i);
            for (&j, ihj) in ANGULAR.iter().zip(&ih) {
                out[(i, j)] = hi.dot(ihj);
            }
        }
        let t = m.l.column(S);
        out[(S, S)] += self.mass * t.norm_squared();
        for k in [Y, Z] {
            out[(S, k)] = self.mass * t[k];
            out[(k, S)] = self.mass * t[k];
            out[(k, k)] = self.mass;
        }
        out
    }

    /// Q_v = −m L̄ᵀ c_r − H̄ᵀ (Ī c_ω + ω × Ī ω).
    pub fn inertia_forces(&self, m: &Motion) -> Coords {
        let iw = m.inertia_track * m.omega_track;
        -m.transposed(&(m.acc_bias * self.mass), &(m.inertia_track * m.alpha_bias + m.omega_track.cross(&iw)))
    }

    /// The absolute acceleration of the centre of gravity and the angular
    /// acceleration (global) at coordinates' accelerations q̈.
    pub fn accelerations(&self, m: &Motion, qdd: &Coords) -> (Vector3<f64>, Vector3<f64>) {
        let a = m.frame.rotation;
        (a * (m.l * qdd + m.acc_bias), a * (m.h * qdd + m.alpha_bias))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::{Layout, LayoutRow, Preprocessor, Track, TrackCursor};
    use std::sync::Arc;

    fn body() -> Body {
        let inertia = Matrix3::new(1200.0, 30.0, -20.0, 30.0, 1500.0, 10.0, -20.0, 10.0, 2600.0);
        Body { name: "b".into(), role: Role::Bogie, mass: 2615.0, inertia, x: 0.0, height: 0.6 }
    }

    fn track() -> Track {
        let rows = vec![
            LayoutRow { s: 0.0, curvature: 0.0, superelevation: 0.0, grade: 0.0 },
            LayoutRow { s: 40.0, curvature: 1.0 / 250.0, superelevation: 0.15, grade: 0.02 },
            LayoutRow { s: 200.0, curvature: 1.0 / 250.0, superelevation: 0.15, grade: 0.02 },
        ];
        Track::Layout(Arc::new(Preprocessor::new(Layout::new(rows).unwrap(), 1.5, 200.0, 0.5).unwrap()))
    }

    /// The convective terms are the accelerations at q̈ = 0: along a trajectory
    /// q(t) = q0 + q̇0 t (q̈ = 0) the velocity and angular velocity of the body change
    /// at exactly acc_bias and alpha_bias, here in a spiral with a cant ramp and a
    /// grade, and the Jacobians give the velocities.
    #[test]
    fn convective_accelerations_are_the_rates_of_the_velocities_at_zero_acceleration() {
        let track = track();
        let b = body();
        let q0 = Coords::from_column_slice(&[20.0, 0.01, -0.02, 0.03, 0.4, -0.05]);
        let qd = Coords::from_column_slice(&[30.0, 0.2, -0.1, 0.5, 60.0, -0.3]);
        let mut c = TrackCursor::default();
        let at = |t: f64, c: &mut TrackCursor| {
            let q = q0 + qd * t;
            b.motion(&track.frame(q[S], c), &q, &qd)
        };
        let m = at(0.0, &mut c);
        assert!((m.frame.rotation * (m.l * qd) - m.velocity).norm() < 1e-12);
        assert!((m.frame.rotation * (m.h * qd) - m.omega).norm() < 1e-12);
        let h = 1e-5;
        let (p, n) = (at(h, &mut c), at(-h, &mut c));
        let acc = (p.velocity - n.velocity) / (2.0 * h);
        let alpha = (p.omega - n.omega) / (2.0 * h);
        let (a, al) = b.accelerations(&m, &Coords::zeros());
        assert!((acc - a).norm() < 1e-6 * a.norm(), "{acc} vs {a}");
        assert!((alpha - al).norm() < 1e-6 * al.norm(), "{alpha} vs {al}");
        // The positions move at the velocities.
        assert!(((p.position - n.position) / (2.0 * h) - m.velocity).norm() < 1e-6 * m.velocity.norm());
    }

    /// Lagrange's equations: the mass matrix is the Hessian of the kinetic energy in
    /// q̇, and the generalized inertia force equals d/dt ∂T/∂q̇ − ∂T/∂q at q̈ = 0
    /// (both by differences of T = ½ m v² + ½ ωᵀ I_g ω).
    #[test]
    fn mass_matrix_and_quadratic_velocity_vector_follow_from_the_kinetic_energy() {
        let track = track();
        let b = body();
        let q0 = Coords::from_column_slice(&[60.0, 0.01, -0.02, 0.03, 0.4, -0.05]);
        let qd0 = Coords::from_column_slice(&[30.0, 0.2, -0.1, 0.5, 2.0, -0.3]);
        let mut c = TrackCursor::default();
        let energy = |q: &Coords, qd: &Coords, c: &mut TrackCursor| {
            let m = b.motion(&track.frame(q[S], c), q, qd);
            let ig = m.rotation * b.inertia * m.rotation.transpose();
            0.5 * b.mass * m.velocity.norm_squared() + 0.5 * m.omega.dot(&(ig * m.omega))
        };
        let m = b.motion(&track.frame(q0[S], &mut c), &q0, &qd0);
        let mass = b.mass_matrix(&m);
        // ∂T/∂q̇ = M q̇ (T is quadratic in q̇).
        let p_of = |q: &Coords, qd: &Coords, c: &mut TrackCursor| b.mass_matrix(&b.motion(&track.frame(q[S], c), q, qd)) * qd;
        for i in 0..6 {
            let mut e = Coords::zeros();
            e[i] = 1e-3;
            let dt = (energy(&q0, &(qd0 + e), &mut c) - energy(&q0, &(qd0 - e), &mut c)) / 2e-3;
            assert!((dt - (mass * qd0)[i]).abs() < 1e-6 * (1.0 + dt.abs()), "∂T/∂q̇{i}");
        }
        // d/dt (M q̇) along q̈ = 0 minus ∂T/∂q must be −Q_v.
        let h = 1e-6;
        let dp = (p_of(&(q0 + qd0 * h), &qd0, &mut c) - p_of(&(q0 - qd0 * h), &qd0, &mut c)) / (2.0 * h);
        let qv = b.inertia_forces(&m);
        for i in 0..6 {
            let mut e = Coords::zeros();
            e[i] = 1e-6;
            let dtdq = (energy(&(q0 + e), &qd0, &mut c) - energy(&(q0 - e), &qd0, &mut c)) / 2e-6;
            let lagrange = dp[i] - dtdq;
            assert!((lagrange + qv[i]).abs() < 1e-4 * (1.0 + qv.norm()), "coordinate {i}: {lagrange} vs {}", -qv[i]);
        }
    }
}
