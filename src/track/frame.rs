//! The track a vehicle runs on and its moving frame: the track frame A(s) at arc
//! length s, its origin R(s) on the centreline, and how the frame turns along the
//! track, the Darboux vector w(s) with A′ = A w̃ (Shabana Sections 2.5 and 3.6: the
//! body track coordinate system whose motion brings the centrifugal, Coriolis and
//! cant-ramp terms into the equations of motion of every body).

use super::{Preprocessor, TrackCursor, TrackPoint};
use nalgebra::{Matrix3, Vector3};
use std::sync::Arc;

/// The track geometry the vehicle runs on.
#[derive(Clone, Debug)]
pub enum Track {
    /// The same curvature and cant everywhere (tangent track or an endless curve).
    Uniform(TrackLocal),
    /// A preprocessed layout; the cant angle is asin(h/G) with G its rail distance.
    Layout(Arc<Preprocessor>),
}

/// The track at the wheelset's station.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackLocal {
    /// Curvature κ [1/m], positive for a left-hand curve, and its rate dκ/ds [1/m²].
    pub curvature: f64,
    pub curvature_rate: f64,
    /// Sine and cosine of the cant angle θ, positive when the right rail is higher.
    pub sin_cant: f64,
    pub cos_cant: f64,
    /// Superelevation h [m] (height of the right rail over the left) and dh/ds.
    pub superelevation: f64,
    pub superelevation_rate: f64,
}

impl TrackLocal {
    pub fn uniform(curvature: f64, superelevation: f64, rail_distance: f64) -> Self {
        let sin_cant = superelevation / rail_distance;
        TrackLocal { curvature, curvature_rate: 0.0, sin_cant, cos_cant: (1.0 - sin_cant * sin_cant).sqrt(), superelevation, superelevation_rate: 0.0 }
    }
}

/// The track frame at one station and its rate of turn along the track.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Centreline point R(s) [m].
    pub origin: Vector3<f64>,
    /// A(s): columns are the track's x (tangent), y (left, in the plane of the rails)
    /// and z axes in the global frame.
    pub rotation: Matrix3<f64>,
    /// Darboux vector w = (A^T A′)^∨ in track components [1/m]: the frame's angular
    /// velocity per metre of arc length (w₃ ≈ κ, w₁ = roll rate of cant ramps).
    pub darboux: Vector3<f64>,
    /// dw/ds [1/m²].
    pub darboux_rate: Vector3<f64>,
}

/// Euler angles ψ (yaw), θ (pitch), φ (roll) of A = R_z(ψ) R_y(θ) R_x(φ) and their
/// first and second derivatives with respect to s.
fn darboux(angles: [f64; 3], d1: [f64; 3], d2: [f64; 3]) -> (Vector3<f64>, Vector3<f64>) {
    let [_, t, p] = angles;
    let [dy, dt, dp] = d1;
    let [ddy, ddt, ddp] = d2;
    let (st, ct) = t.sin_cos();
    let (sp, cp) = p.sin_cos();
    // Angular velocity of R_z R_y R_x in its own (rotated) frame.
    let w = Vector3::new(dp - dy * st, dt * cp + dy * ct * sp, -dt * sp + dy * ct * cp);
    let w_s = Vector3::new(
        ddp - ddy * st - dy * ct * dt,
        ddt * cp - dt * sp * dp + ddy * ct * sp - dy * st * dt * sp + dy * ct * cp * dp,
        -ddt * sp - dt * cp * dp + ddy * ct * cp - dy * st * dt * cp - dy * ct * sp * dp,
    );
    (w, w_s)
}

impl Track {
    /// The track at station s; `cursor` makes sequential queries O(1).
    pub fn local(&self, s: f64, cursor: &mut TrackCursor) -> TrackLocal {
        match self {
            Track::Uniform(l) => *l,
            Track::Layout(track) => {
                let (v, rate) = track.values_with(cursor, s);
                let sin_cant = v[1] / track.rail_distance();
                TrackLocal {
                    curvature: v[0],
                    curvature_rate: rate[0],
                    sin_cant,
                    cos_cant: (1.0 - sin_cant * sin_cant).sqrt(),
                    superelevation: v[1],
                    superelevation_rate: rate[1],
                }
            }
        }
    }

    /// The full track geometry at station s (for outputs): a uniform track starts at
    /// the origin along x, a circle of curvature κ with constant cant.
    pub fn point(&self, s: f64, cursor: &mut TrackCursor) -> TrackPoint {
        match self {
            Track::Uniform(l) => {
                let k = l.curvature;
                let yaw = k * s;
                let position = if k == 0.0 { Vector3::new(s, 0.0, 0.0) } else { Vector3::new(yaw.sin() / k, (1.0 - yaw.cos()) / k, 0.0) };
                let roll = -l.sin_cant.asin();
                let frame = nalgebra::Rotation3::from_euler_angles(roll, 0.0, yaw).into_inner();
                let superelevation = l.superelevation;
                TrackPoint { s, position, frame, yaw, pitch: 0.0, roll, curvature: k, superelevation, grade: 0.0 }
            }
            Track::Layout(track) => track.at_with(cursor, s),
        }
    }

    /// The track frame at station s with its Darboux vector, from the Euler angles as
    /// field variables of s (Shabana Section 3.6): ψ′ = κ, θ = −atan g so
    /// θ′ = −g′/(1+g²), θ″ = 2g g′²/(1+g²)², φ = −asin(h/G) so φ′ = −h′/(G cos φ),
    /// φ″ = φ′² tan φ (h″ = g″ = 0 inside a layout segment, whose ramps are linear).
    pub fn frame(&self, s: f64, cursor: &mut TrackCursor) -> Frame {
        let p = self.point(s, cursor);
        let (d1, d2) = match self {
            Track::Uniform(l) => ([l.curvature, 0.0, 0.0], [0.0; 3]),
            Track::Layout(track) => {
                let ([_, _, g], [dk, dh, dg]) = track.values_with(cursor, s);
                let q = 1.0 + g * g;
                let dp = -dh / (track.rail_distance() * p.roll.cos());
                ([p.curvature, -dg / q, dp], [dk, 2.0 * g * dg * dg / (q * q), dp * dp * p.roll.tan()])
            }
        };
        let (darboux, darboux_rate) = darboux([p.yaw, p.pitch, p.roll], d1, d2);
        Frame { origin: p.position, rotation: p.frame, darboux, darboux_rate }
    }
}

impl Track {
    /// The stations in (a, b] where the frame's Darboux vector jumps (the ends of cant
    /// ramps and grade changes: the layout's superelevation and grade are linear
    /// between stations), with the jump w(s⁺) − w(s⁻).
    pub fn kinks(&self, a: f64, b: f64) -> Vec<(f64, Vector3<f64>)> {
        let Track::Layout(pre) = self else { return vec![] };
        let mut c = TrackCursor::default();
        pre.layout()
            .stations_in(a, b)
            .filter_map(|s| {
                let e = 1e-7 * (1.0 + s.abs());
                let jump = self.frame(s + e, &mut c).darboux - self.frame(s - e, &mut c).darboux;
                (jump.norm() > 1e-12).then_some((s, jump))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::{Layout, LayoutRow};

    fn skew_vee(m: &Matrix3<f64>) -> Vector3<f64> {
        Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)]) * 0.5
    }

    /// The Darboux vector and its rate agree with central differences of the frame
    /// itself, on a layout with a spiral, a cant ramp and a grade change, so that
    /// every term of the Euler-angle formulas is exercised.
    #[test]
    fn darboux_vector_is_the_frames_rate_of_turn() {
        let rows = vec![
            LayoutRow { s: 0.0, curvature: 0.0, superelevation: 0.0, grade: 0.0 },
            LayoutRow { s: 50.0, curvature: 0.0, superelevation: 0.0, grade: 0.01 },
            LayoutRow { s: 150.0, curvature: 1.0 / 300.0, superelevation: 0.15, grade: 0.03 },
            LayoutRow { s: 400.0, curvature: 1.0 / 300.0, superelevation: 0.15, grade: 0.03 },
        ];
        let pre = Preprocessor::new(Layout::new(rows).unwrap(), 1.5, 400.0, 0.5).unwrap();
        let track = Track::Layout(Arc::new(pre));
        let mut c = TrackCursor::default();
        for s in [20.0, 75.0, 110.0, 137.0, 300.0] {
            let f = track.frame(s, &mut c);
            let h = 1e-4;
            let (a, b) = (track.frame(s + h, &mut c), track.frame(s - h, &mut c));
            let w = skew_vee(&(f.rotation.transpose() * (a.rotation - b.rotation) / (2.0 * h)));
            assert!((w - f.darboux).norm() < 1e-8, "s = {s}: {w} vs {}", f.darboux);
            let dw = (a.darboux - b.darboux) / (2.0 * h);
            assert!((dw - f.darboux_rate).norm() < 1e-8 * (1.0 + dw.norm() * 1e4), "s = {s}: {dw} vs {}", f.darboux_rate);
            // The frame's x axis is the centreline's tangent (s is the arc length).
            let t = (a.origin - b.origin) / (2.0 * h);
            assert!((t - f.rotation.column(0)).norm() < 1e-6, "s = {s}");
        }
    }

    #[test]
    fn uniform_curve_turns_about_the_global_vertical() {
        let track = Track::Uniform(TrackLocal::uniform(1.0 / 1200.0, 0.15, 1.5));
        let f = track.frame(100.0, &mut TrackCursor::default());
        // A · w is the global angular velocity per metre: κ about the global z.
        let global = f.rotation * f.darboux;
        assert!((global - Vector3::new(0.0, 0.0, 1.0 / 1200.0)).norm() < 1e-15);
        assert_eq!(f.darboux_rate, Vector3::zeros());
    }
}
