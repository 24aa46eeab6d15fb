//! The augmented formulation of the vehicle (Shabana Sections 2.6 and 6.3): absolute
//! coordinates of every body, its centre of gravity R and its orientation as Euler
//! parameters p (a unit quaternion), with the constraints written as algebraic
//! equations whose reactions are unknowns of the equations of motion.
//!
//! Per body the state is (R, p, Ṙ, ω), ω the absolute angular velocity; the
//! Newton–Euler equations m R̈ = F + Σ reactions and I_g ω̇ + ω × I_g ω = τ + Σ moments
//! hold in global components, and ṗ = ½ (0, ω) ⊗ p. The Euler-parameter constraint
//! pᵀp = 1 is kept by the kinematic stabilisation ṗ += k (1 − pᵀp) p. A wheelset's
//! Euler parameters are those of its axle frame, which turns with the wheelset but
//! for the spin, and the spin angle θ about the axle is a state of its own, as the
//! embedding's pitch coordinate: A_b = A(p) R_y(θ), θ̇ = ωᵀe and ṗ = ½ (0, ω − (ωᵀe) e) ⊗ p
//! with e = A(p) ŷ the axle. Spinning Euler parameters would oscillate at half the
//! spin rate (33 rad/s at 30 m/s), and the error control would hold the step to the
//! spin angle's accuracy, which acts on nothing. The constraints:
//! - the prescribed forward motion (`longitudinal = prescribed`; with `free` each
//!   body's station is the foot of its centre of gravity on the track, found by
//!   Newton's method, and no constraint holds it): each body's centre of gravity stays in the normal
//!   plane of the track at its station s_i = S + x_i, u_x = x̂ᵀ A(s_i)ᵀ (R − R(s_i)) = 0,
//!   with a reaction along the track's tangent, unless a joint holds the body (a
//!   traction rod, [`super::joint`]): then the joint's constraint takes its row;
//! - the constraint contact of each wheelset: its vertical displacement and roll
//!   relative to the track frame, computed from (R, p), equal the contact geometry's
//!   z(y_r) and φ(y_r); the reactions are the two normal forces along the contact
//!   normals, as in the embedding; an elastic contact (ECF) is a force of the
//!   wheelset's own motion instead, as in the embedding.
//!
//! The constraints enter at the acceleration level with Baumgarte's stabilisation,
//! C̈ + 2α Ċ + α² C = 0 (index reduction), and the saddle-point system of all bodies'
//! accelerations and the multipliers is solved by its Schur complement on the
//! multipliers ([`super::saddle`]); the normal forces and the creep law are
//! iterated to their fixed point per wheelset, as the creep forces load only their
//! own wheelset. The trajectory coordinates computed from the absolute ones give the
//! outputs and the contact geometry, so both formulations report the same
//! quantities, and on the same vehicle they give the same response (a test).

use super::body::{Coords, Motion, Role, Wrench, PITCH, ROLL, S, Y, YAW, Z};
use super::element::ContactOutputs;
use super::saddle::Saddle;
use super::vehicle::{Evaluation, Inputs, Vehicle};
use nalgebra::{DVector, Matrix3, Quaternion, UnitQuaternion, Vector3};

/// State entries per body: R, p, Ṙ, ω (then each wheelset's spin angle, then the
/// reference station).
pub const PER_BODY: usize = 13;
/// Baumgarte's rate α [1/s]: constraint violations decay as (1 + αt) e^(−αt), within
/// a few milliseconds, so that a flange impact or the kink of a cant ramp, which the
/// embedding meets at once, the augmented formulation meets nearly at once too.
const BAUMGARTE: f64 = 200.0;
/// Rate of the Euler-parameter normalisation [1/s].
const NORMALISATION: f64 = 10.0;

/// The augmented equations of a vehicle.
#[derive(Clone, Debug, Default)]
pub struct Augmented;

/// A body's absolute position, orientation, velocity, angular velocity
/// and the rate of its Euler parameters.
type BodyState = (Vector3<f64>, UnitQuaternion<f64>, Vector3<f64>, Vector3<f64>, Quaternion<f64>);

/// The absolute state of body b in x (for a wheelset p is its axle frame's).
fn body_state(x: &DVector<f64>, b: usize) -> BodyState {
    let o = PER_BODY * b;
    let r = Vector3::new(x[o], x[o + 1], x[o + 2]);
    let raw = Quaternion::new(x[o + 3], x[o + 4], x[o + 5], x[o + 6]);
    let v = Vector3::new(x[o + 7], x[o + 8], x[o + 9]);
    let w = Vector3::new(x[o + 10], x[o + 11], x[o + 12]);
    (r, UnitQuaternion::from_quaternion(raw), v, w, raw)
}

/// The state index of each body's spin angle: Some for the wheelsets, in body order
/// after all bodies' entries.
fn spin_slots(v: &Vehicle) -> Vec<Option<usize>> {
    let mut next = PER_BODY * v.bodies.len();
    v.bodies
        .iter()
        .map(|b| {
            (b.role == Role::Wheelset).then(|| {
                next += 1;
                next - 1
            })
        })
        .collect()
}

/// R_y(θ), the spin about the axle.
fn spin_rotation(theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// The angle axes of A_r = R_z(ψ) R_x(φ) R_y(θ) in track components: columns e_φ, e_θ, e_ψ.
fn angle_axes(roll: f64, yaw: f64) -> Matrix3<f64> {
    let (sr, cr) = roll.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Matrix3::new(cy, -sy * cr, 0.0, sy, cy * cr, 0.0, 0.0, sr, 1.0)
}

impl Augmented {
    /// The number of state entries for a vehicle.
    pub fn len(vehicle: &Vehicle) -> usize {
        PER_BODY * vehicle.bodies.len() + spin_slots(vehicle).iter().flatten().count() + 1
    }

    /// Absolute error scales of the state (× rtol): per body position 0.1 mm, Euler
    /// parameters 1e-4, velocity 10 mm/s, angular velocity 10 mrad/s (a wheelset's 1 rad/s,
    /// its spin included); the spin angles, which act on nothing, 1000 rad as the
    /// embedding's; the station 1 m. The vertical velocity of a wheelset on the
    /// constraint contact follows from its lateral motion, ż = z′ ẏ (the embedding's
    /// dependent coordinate, whose error it does not test), and Baumgarte's term holds
    /// it there: 1 m/s. Tested at 10 mm/s it held the steps of a hunting transient to
    /// a fifth of a millisecond through the third derivative of the contact table's z(y).
    pub fn scale(v: &Vehicle) -> DVector<f64> {
        let mut s = DVector::from_element(Augmented::len(v), 1e-4);
        for (b, body) in v.bodies.iter().enumerate() {
            let o = PER_BODY * b;
            for k in o + 7..o + 13 {
                s[k] = if body.role == Role::Wheelset && k >= o + 10 { 1.0 } else { 1e-2 };
            }
        }
        for w in v.wheelsets.iter().filter(|w| !w.is_elastic()) {
            s[PER_BODY * w.body + 9] = 1.0;
        }
        for k in spin_slots(v).into_iter().flatten() {
            s[k] = 1e3;
        }
        let last = s.len() - 1;
        s[last] = 1.0;
        s
    }

    /// The absolute state of the bodies of an evaluation of the embedding (the same
    /// configuration and motion) at reference station `station`.
    pub fn state_of(v: &Vehicle, e: &Evaluation, station: f64) -> DVector<f64> {
        let mut x = DVector::zeros(Augmented::len(v));
        let spins = spin_slots(v);
        for (b, m) in e.motions.iter().enumerate() {
            let o = PER_BODY * b;
            // A wheelset's axle frame is its orientation less the spin (the pitch).
            let rotation = match spins[b] {
                Some(k) => {
                    x[k] = e.q[b][PITCH];
                    m.rotation * spin_rotation(e.q[b][PITCH]).transpose()
                }
                None => m.rotation,
            };
            let p = UnitQuaternion::from_matrix(&rotation);
            x.fixed_rows_mut::<3>(o).copy_from(&m.position);
            // The state holds (w, i, j, k).
            let c = p.as_ref();
            (x[o + 3], x[o + 4], x[o + 5], x[o + 6]) = (c.w, c.i, c.j, c.k);
            x.fixed_rows_mut::<3>(o + 7).copy_from(&m.velocity);
            x.fixed_rows_mut::<3>(o + 10).copy_from(&m.omega);
        }
        let n = x.len();
        x[n - 1] = station;
        x
    }

    /// The derivative of the state and every force at state x (prescribed forward motion).
    pub fn evaluate(&self, v: &Vehicle, x: &DVector<f64>, inputs: &Inputs) -> Result<Evaluation, String> {
        let nb = v.bodies.len();
        let nw = v.wheelsets.len();
        let station = x[x.len() - 1];
        let speed = inputs.speed;
        let mut q = vec![Coords::zeros(); nb];
        let mut qd = vec![Coords::zeros(); nb];
        let mut motions: Vec<Motion> = Vec::with_capacity(nb);
        let mut offsets = vec![(0.0, 0.0); nb];
        let mut cursor = crate::track::TrackCursor::default();
        let free = v.free_longitudinal();
        let spins = spin_slots(v);
        for (b, body) in v.bodies.iter().enumerate() {
            let (r, p, vel, w, _) = body_state(x, b);
            let mut s = station + body.x;
            let mut frame = v.track.frame(s, &mut cursor);
            if free {
                // The free forward motion: the body's station is the foot of its centre
                // of gravity on the track, u_x = tᵀ(R − R(s)) = 0, by Newton's method
                // from the reference's, ∂u_x/∂s = −(1 + (w × u)_x).
                for _ in 0..8 {
                    let u = frame.rotation.transpose() * (r - frame.origin);
                    if u.x.abs() < 1e-12 {
                        break;
                    }
                    s += u.x / (1.0 + frame.darboux.cross(&u).x);
                    frame = v.track.frame(s, &mut cursor);
                }
            }
            let at = frame.rotation.transpose();
            let mut rot = p.to_rotation_matrix().into_inner();
            if let Some(k) = spins[b] {
                rot *= spin_rotation(x[k]);
            }
            let u = at * (r - frame.origin);
            let rel = at * rot;
            let roll = rel[(2, 1)].clamp(-1.0, 1.0).asin();
            let yaw = (-rel[(0, 1)]).atan2(rel[(1, 1)]);
            let mut pitch = (-rel[(2, 0)]).atan2(rel[(2, 2)]);
            if let Some(k) = spins[b] {
                // Unwrapped about the spin angle, as the embedding's coordinate.
                pitch = x[k] + (pitch - x[k] + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
            }
            let dw = frame.darboux;
            // ṡ from the x row of Aᵀṙ = (x̂ + w × u) ṡ + u̇ (u̇_x = 0 when s is the foot).
            let sd = if free { (at * vel).x / (1.0 + dw.cross(&u).x) } else { speed };
            let ud = at * vel - (Vector3::x() + dw.cross(&u)) * sd;
            let rates = angle_axes(roll, yaw).try_inverse().ok_or_else(|| format!("{}: roll of 90°", body.name))? * (at * w - dw * sd);
            q[b] = Coords::from_column_slice(&[s, u.y, u.z - body.height, roll, pitch, yaw]);
            qd[b] = Coords::from_column_slice(&[sd, ud.y, ud.z, rates.x, rates.y, rates.z]);
            let mut m = body.motion(&frame, &q[b], &qd[b]);
            // The exact absolute motion (the trajectory coordinates leave out u_x).
            (m.position, m.rotation, m.velocity, m.omega) = (r, rot, vel, w);
            offsets[b] = (u.x, ud.x);
            motions.push(m);
        }
        let (mut wrenches, states) = v.applied(&motions, inputs);
        // The elastic contacts are forces of the wheelsets' own motion (their rows of
        // normal forces stay empty); the constraint contacts are solved below.
        let mut contacts = vec![ContactOutputs::default(); nw];
        for (kw, wr) in v.wheelsets.iter().enumerate().filter(|(_, w)| w.is_elastic()) {
            let b = wr.body;
            let offset = inputs.rails.get(kw).copied().unwrap_or_default();
            let (w, out) = wr.elastic(&motions[b], &q[b], &qd[b], &offset).ok_or("no elastic contact")?;
            wrenches[b].force += w.force;
            wrenches[b].moment += w.moment;
            contacts[kw] = out;
        }
        let mut held = vec![None; nb];
        for (j, joint) in v.joints.iter().enumerate() {
            held[joint.b] = Some(j);
        }
        // Unknowns: R̈, ω̇ of every body (6 each), the multiplier of each body's
        // prescribed station, the two normal forces of each wheelset.
        let n = 7 * nb + 2 * nw;
        let mut k = Saddle::new(nb, nb + 2 * nw);
        let mut rhs = vec![0.0; n];
        let mut constraints = Vec::with_capacity(nw);
        let mut patches = Vec::with_capacity(nw);
        let (alpha, beta2) = (2.0 * BAUMGARTE, BAUMGARTE * BAUMGARTE);
        for (b, body) in v.bodies.iter().enumerate() {
            let m = &motions[b];
            let (o, row_s) = (6 * b, 6 * nb + b);
            let ig = m.rotation * body.inertia * m.rotation.transpose();
            for i in 0..3 {
                k.add(o + i, o + i, body.mass);
                for j in 0..3 {
                    k.add(o + 3 + i, o + 3 + j, ig[(i, j)]);
                }
            }
            let w = &wrenches[b];
            let gyro = m.omega.cross(&(ig * m.omega));
            for i in 0..3 {
                rhs[o + i] = w.force[i];
                rhs[o + 3 + i] = w.moment[i] - gyro[i];
            }
            if held[b].is_some() {
                continue;
            }
            if free {
                // No prescribed station: the row's multiplier is zero.
                k.add(row_s, row_s, 1.0);
                continue;
            }
            // The prescribed station: ü_x = x̂ᵀ(AᵀR̈ − c_r) = −2α u̇_x − α² u_x, its reaction along t.
            let t = m.frame.rotation.column(0).into_owned();
            let (ux, uxd) = offsets[b];
            for i in 0..3 {
                k.add(o + i, row_s, -t[i]);
                k.add(row_s, o + i, t[i]);
            }
            rhs[row_s] = m.acc_bias.x - alpha * uxd - beta2 * ux;
        }
        // A joint in the row of the body it holds: C̈ + 2α Ċ + α² C = 0, its multiplier
        // the force along the link (pushing the ends apart).
        for (j, joint) in v.joints.iter().enumerate() {
            let t = joint.terms(&motions[joint.a], &motions[joint.b]);
            let (oa, ob, row) = (6 * joint.a, 6 * joint.b, 6 * nb + joint.b);
            for i in 0..3 {
                for (col, g) in [(oa + i, t.e[i]), (oa + 3 + i, t.moment_a[i]), (ob + i, -t.e[i]), (ob + 3 + i, -t.moment_b[i])] {
                    k.add(col, row, -g);
                    k.add(row, col, g);
                }
            }
            rhs[row] = -t.bias - alpha * t.rate - beta2 * t.violation;
            debug_assert_eq!(held[joint.b], Some(j));
        }
        for (kw, wr) in v.wheelsets.iter().enumerate() {
            let b = wr.body;
            let m = &motions[b];
            let o = 6 * b;
            if wr.is_elastic() {
                // No constraint: its multipliers are zero.
                let row = 7 * nb + 2 * kw;
                k.add(row, row, 1.0);
                k.add(row + 1, row + 1, 1.0);
                constraints.push(None);
                patches.push(None);
                continue;
            }
            let offset = inputs.rails.get(kw).copied().unwrap_or_default();
            let c = wr
                .constraint(q[b][Y], qd[b][Y], q[b][S], qd[b][S], &offset)
                .ok_or_else(|| format!("{}: no wheel/rail contact at y = {:.2} mm", v.bodies[b].name, q[b][Y] * 1e3))?;
            let p = wr.patches(m, &c, q[b][YAW]);
            let (row_z, row_r) = (7 * nb + 2 * kw, 7 * nb + 2 * kw + 1);
            for (j, unit) in super::element::WheelRail::unit_normals(&p).iter().enumerate() {
                for i in 0..3 {
                    k.add(o + i, row_z + j, -unit.force[i]);
                    k.add(o + 3 + i, row_z + j, -unit.moment[i]);
                }
            }
            // z̈ − z_y ÿ − γ_z = −2α(ż − ż_c) − α²(z − z_c), (ÿ, z̈) = rows of AᵀR̈ − c_r.
            let a = m.frame.rotation;
            let gz = a * Vector3::new(0.0, -c.z_per_y, 1.0);
            for i in 0..3 {
                k.add(row_z, o + i, gz[i]);
            }
            rhs[row_z] = gz.dot(&(a * m.acc_bias)) + c.z_bias - alpha * (qd[b][Z] - c.z_rate) - beta2 * (q[b][Z] - c.z);
            // φ̈ = e_rollᵀ-row of H_r⁻¹ (Aᵀω̇ − c_ω); φ̈ − φ_y ÿ − γ_φ likewise.
            let hinv = angle_axes(q[b][ROLL], q[b][YAW]).try_inverse().ok_or("wheelset rolled by 90°")?;
            let gr = a * hinv.row(0).transpose();
            let gy = a * Vector3::new(0.0, -c.roll_per_y, 0.0);
            for i in 0..3 {
                k.add(row_r, o + 3 + i, gr[i]);
                k.add(row_r, o + i, gy[i]);
            }
            rhs[row_r] = (hinv.row(0) * m.alpha_bias)[0] - c.roll_per_y * m.acc_bias.y + c.roll_bias
                - alpha * (qd[b][ROLL] - c.roll_rate)
                - beta2 * (q[b][ROLL] - c.roll);
            constraints.push(Some(c));
            patches.push(Some(p));
        }
        let lu = k.factor()?;
        let solve = |r: &[f64]| lu.solve(r);
        let base = solve(&rhs);
        // Each wheelset's normal forces and creep law to their fixed point; the creep
        // forces load only their own wheelset's equations.
        let mut creep_rhs = rhs.clone();
        for (kw, wr) in v.wheelsets.iter().enumerate() {
            let (Some(c), Some(patch)) = (constraints[kw].as_ref(), patches[kw].as_mut()) else { continue };
            let o = 6 * wr.body;
            let (row_z, row_r) = (7 * nb + 2 * kw, 7 * nb + 2 * kw + 1);
            let mut last = [Wrench::default(); 2];
            contacts[kw] = wr
                .fixed_point(c, patch, [base[row_z], base[row_r]], |w| {
                    let mut r = rhs.clone();
                    for (i, wk) in w.iter().enumerate() {
                        for j in 0..3 {
                            r[o + j] += wk.force[j];
                            r[o + 3 + j] += wk.moment[j];
                        }
                        last[i] = *wk;
                    }
                    let s = solve(&r);
                    Some([s[row_z], s[row_r]])
                })
                .ok_or_else(|| format!("{}: singular contact equations", v.bodies[wr.body].name))?;
            for wk in &last {
                for j in 0..3 {
                    creep_rhs[o + j] += wk.force[j];
                    creep_rhs[o + 3 + j] += wk.moment[j];
                }
            }
        }
        let sol = solve(&creep_rhs);
        let mut dx = DVector::zeros(x.len());
        let mut qdd = vec![Coords::zeros(); nb];
        for b in 0..nb {
            let o = PER_BODY * b;
            let (_, p, vel, w, raw) = body_state(x, b);
            let acc = Vector3::new(sol[6 * b], sol[6 * b + 1], sol[6 * b + 2]);
            let alpha_b = Vector3::new(sol[6 * b + 3], sol[6 * b + 4], sol[6 * b + 5]);
            // The axle frame turns with ω less its spin.
            let frame_w = match spins[b] {
                Some(k) => {
                    let axle = p * Vector3::y();
                    dx[k] = w.dot(&axle);
                    w - axle * dx[k]
                }
                None => w,
            };
            let pd = Quaternion::from_imag(frame_w) * raw * 0.5 + raw * (NORMALISATION * (1.0 - raw.norm_squared()));
            dx.fixed_rows_mut::<3>(o).copy_from(&vel);
            (dx[o + 3], dx[o + 4], dx[o + 5], dx[o + 6]) = (pd.w, pd.i, pd.j, pd.k);
            dx.fixed_rows_mut::<3>(o + 7).copy_from(&acc);
            dx.fixed_rows_mut::<3>(o + 10).copy_from(&alpha_b);
            // The trajectory accelerations, for the outputs.
            let m = &motions[b];
            let at = m.frame.rotation.transpose();
            let u = at * acc - m.acc_bias;
            let ang = angle_axes(q[b][ROLL], q[b][YAW]).try_inverse().unwrap_or_default() * (at * alpha_b - m.alpha_bias);
            qdd[b] = Coords::from_column_slice(&[0.0, u.y, u.z, ang.x, ang.y, ang.z]);
        }
        let last = dx.len() - 1;
        // The reference station follows the first body (its guess, when free).
        dx[last] = qd[0][S];
        // The multiplier pushes the ends apart: tension is its negative.
        let joints = v.joints.iter().map(|j| -sol[6 * nb + j.b]).collect();
        Ok(Evaluation { dx, q, qd, qdd, motions, elements: states, contacts, joints })
    }
}

/// The augmented equations with fixed inputs, as an integrator sees them.
pub struct AugmentedEquations<'a> {
    pub formulation: &'a Augmented,
    pub vehicle: &'a Vehicle,
    pub inputs: &'a Inputs,
}

impl crate::solver::OdeSystem<nalgebra::Dyn> for AugmentedEquations<'_> {
    fn rhs(&self, x: &DVector<f64>) -> DVector<f64> {
        match self.formulation.evaluate(self.vehicle, x, self.inputs) {
            Ok(e) => e.dx,
            Err(_) => DVector::from_element(x.len(), f64::NAN),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::multibody::file::VehicleFile;
    use crate::multibody::setup::{build, Options};
    use crate::track::{Layout, LayoutRow, Preprocessor, Track};
    use std::sync::Arc;

    /// A traction rod between carbody and bogie frame, level with the frame's centre
    /// of gravity, takes over the frame's prescribed station: on level track at speed
    /// it carries nothing and leaves every acceleration as it was; on a constant grade
    /// it holds the frame against its weight component along the track,
    /// m_b g sin(atan 0.02) (the springs undeflected in the nominal configuration).
    #[test]
    fn a_traction_rod_takes_over_the_prescribed_station() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/models/resources/RailVehicle/vehicles/manchester.json");
        let file = VehicleFile::read(&path).unwrap();
        let mut v = build(&file, path.parent().unwrap(), &Options::default()).unwrap();
        let bogie = v.bodies.iter().position(|b| b.name == "bogie1").unwrap();
        let carbody = v.bodies.iter().position(|b| b.name == "carbody").unwrap();
        let (bx, bh, cx, ch) = (v.bodies[bogie].x, v.bodies[bogie].height, v.bodies[carbody].x, v.bodies[carbody].height);
        let joint = crate::multibody::joint::Joint {
            name: "rod".into(),
            a: carbody,
            b: bogie,
            arm_a: Vector3::new(bx + 1.2 - cx, 0.0, bh - ch),
            arm_b: Vector3::zeros(),
            length: 1.2,
        };
        let speed = 30.0;
        let inputs = Inputs::rolling(speed, v.wheelsets.len());
        for grade in [0.0, 0.02] {
            let rows =
                vec![LayoutRow { s: 0.0, curvature: 0.0, superelevation: 0.0, grade }, LayoutRow { s: 3000.0, curvature: 0.0, superelevation: 0.0, grade }];
            v.track = Track::Layout(Arc::new(Preprocessor::new(Layout::new(rows).unwrap(), 1.5, 3000.0, 0.5).unwrap()));
            v.joints.clear();
            let e = v.evaluate(&v.nominal_state(50.0, speed), &inputs).unwrap();
            let xa = Augmented::state_of(&v, &e, 50.0);
            let plain = Augmented.evaluate(&v, &xa, &inputs).unwrap();
            v.joints = vec![joint.clone()];
            let held = Augmented.evaluate(&v, &xa, &inputs).unwrap();
            let expected = v.bodies[bogie].mass * v.gravity * grade.atan().sin();
            assert!((held.joints[0] - expected).abs() < 5e-3 * expected.max(1.0), "grade {grade}: rod force {} N vs {expected} N", held.joints[0]);
            if grade == 0.0 {
                for i in 0..plain.dx.len() {
                    assert!((plain.dx[i] - held.dx[i]).abs() < 1e-6 * (1.0 + plain.dx[i].abs()), "entry {i}: {} vs {}", plain.dx[i], held.dx[i]);
                }
            }
        }
    }

    /// On the same state the two formulations give the same accelerations of every
    /// body and the same normal forces: a vehicle in a vertical curve, a cant ramp and
    /// a spiral, disturbed in every coordinate.
    #[test]
    fn augmented_accelerations_equal_the_embeddings() {
        let ramp = vec![
            LayoutRow { s: 0.0, curvature: 0.0, superelevation: 0.0, grade: 0.0 },
            LayoutRow { s: 100.0, curvature: 0.0, superelevation: 0.0, grade: 0.0 },
            LayoutRow { s: 200.0, curvature: 1.0 / 600.0, superelevation: 0.12, grade: 0.02 },
            LayoutRow { s: 2000.0, curvature: 1.0 / 600.0, superelevation: 0.12, grade: 0.02 },
        ];
        compare_formulations(ramp.clone(), 150.0, "CCF");
        // The elastic contact (the online search: no table to build).
        compare_formulations(ramp, 150.0, "ECF-online");
        // A constant grade from the track's origin, the vehicle near it.
        let grade = vec![
            LayoutRow { s: 0.0, curvature: 0.0, superelevation: 0.0, grade: 0.02 },
            LayoutRow { s: 3000.0, curvature: 0.0, superelevation: 0.0, grade: 0.02 },
        ];
        compare_formulations(grade, 20.0, "CCF");
    }

    fn compare_formulations(rows: Vec<LayoutRow>, station: f64, contact: &str) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/models/resources/RailVehicle/vehicles/manchester.json");
        let file = VehicleFile::read(&path).unwrap();
        let mut v = build(&file, path.parent().unwrap(), &Options { formulation: contact.into(), ..Options::default() }).unwrap();
        let end = rows.last().unwrap().s;
        v.track = Track::Layout(Arc::new(Preprocessor::new(Layout::new(rows).unwrap(), 1.5, end, 0.5).unwrap()));
        let speed = 30.0;
        let mut x = v.nominal_state(station, speed);
        let n = v.n_free();
        // Elastic wheelsets sink 0.1 mm under their loads: disturbed less, they stay on.
        let size = if contact == "CCF" { 2e-4 } else { 2e-5 };
        for k in 0..n {
            x[k] += size * ((k as f64) * 1.7).sin();
            x[n + k] += 1e-2 * ((k as f64) * 2.3).cos();
        }
        let inputs = Inputs::rolling(speed, v.wheelsets.len());
        let e = v.evaluate(&x, &inputs).unwrap();
        let xa = Augmented::state_of(&v, &e, x[2 * n]);
        let aug = Augmented;
        let ea = aug.evaluate(&v, &xa, &inputs).unwrap();
        // The Hertz springs (8e8 N/m) turn the rounding of the coordinates' round trip
        // through the absolute ones into 1e-6 of the accelerations.
        let tol = if contact == "CCF" { 1e-6 } else { 1e-5 };
        for (b, body) in v.bodies.iter().enumerate() {
            let (acc, alpha) = body.accelerations(&e.motions[b], &e.qdd[b]);
            let o = PER_BODY * b;
            let acc_a = Vector3::new(ea.dx[o + 7], ea.dx[o + 8], ea.dx[o + 9]);
            let alpha_a = Vector3::new(ea.dx[o + 10], ea.dx[o + 11], ea.dx[o + 12]);
            assert!((acc - acc_a).norm() < tol * (1.0 + acc.norm()), "{}: R̈ {acc} vs {acc_a}", body.name);
            assert!((alpha - alpha_a).norm() < tol * (1.0 + alpha.norm()), "{}: ω̇ {alpha} vs {alpha_a}", body.name);
            assert!((e.q[b] - ea.q[b]).norm() < 1e-9, "{}: coordinates {} vs {}", body.name, e.q[b], ea.q[b]);
        }
        for (c, ca) in e.contacts.iter().zip(&ea.contacts) {
            assert!((c.left.normal - ca.left.normal).abs() <= tol * c.left.normal, "{contact}: {} vs {}", c.left.normal, ca.left.normal);
            assert!((c.right.normal - ca.right.normal).abs() <= tol * c.right.normal, "{contact}: {} vs {}", c.right.normal, ca.right.normal);
        }
        assert!(e.contacts.iter().all(|c| c.left.normal > 0.0 && c.right.normal > 0.0), "{contact}: a wheel off its rail");
    }
}
