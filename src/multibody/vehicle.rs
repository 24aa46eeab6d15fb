//! The assembled vehicle: bodies, force elements and the wheel/rail contacts, the
//! layout of its coordinates and its equations of motion by the embedding technique
//! (Shabana Section 6.4): the independent coordinates p are each body's trajectory
//! coordinates less those fixed by a constraint, the arc lengths prescribed by the
//! forward motion (s_i = S + x_i, ṡ_i = V, s̈_i = 0) and a wheelset's vertical
//! displacement and roll, which its contact constraints give.
//!
//! Each body's equations M_i(q_i) q̈_i = Q_i are coupled to the others only through
//! the forces, which depend on positions and velocities: at each evaluation every
//! element computes its wrenches, then each body solves its own small system (a
//! wheelset together with its normal forces, see [`super::element::wheel_rail`]).
//! The state is x = (p, ṗ, S).

use super::body::{Body, Coords, Mat6, Motion, Role, Wrench, PITCH, ROLL, S, Y, YAW, Z};
use super::element::{ContactOutputs, Element, ElementState, WheelRail};
use crate::solver::SmallLu;
use crate::track::{Track, TrackCursor};
use nalgebra::{DVector, Vector3};
use std::cell::RefCell;

/// Below this speed the running resistance fades out linearly [m/s], so that it stays
/// continuous through standstill.
const MIN_RESISTANCE_SPEED: f64 = 0.1;

/// The coordinates of every body: the arc length free or prescribed, z and roll of a
/// wheelset on constraint contact dependent, every other one free; and their number.
/// A guided body's arc length is always prescribed and its other coordinates held.
fn layout(contact_of: &[Option<usize>], wheelsets: &[WheelRail], free_longitudinal: bool, guided: &[bool]) -> (Vec<[Coordinate; 6]>, usize) {
    let constrained: Vec<bool> = contact_of.iter().map(|c| c.is_some_and(|k| !wheelsets[k].is_elastic())).collect();
    let mut n_free = 0;
    let coordinates = (0..constrained.len())
        .map(|b| {
            std::array::from_fn(|i| match i {
                S if !free_longitudinal || guided[b] => Coordinate::Prescribed,
                _ if guided[b] => Coordinate::Guided,
                Z | ROLL if constrained[b] => Coordinate::Dependent,
                _ => {
                    n_free += 1;
                    Coordinate::Free(n_free - 1)
                }
            })
        })
        .collect();
    (coordinates, n_free)
}

/// How a trajectory coordinate of a body is determined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coordinate {
    /// An independent coordinate: index into p.
    Free(usize),
    /// The arc length of the prescribed forward motion.
    Prescribed,
    /// Fixed by the wheel/rail contact constraints.
    Dependent,
    /// Held at the nominal configuration: a body guided along the track centreline
    /// (the frame over the single wheelset), zero with its rate and acceleration.
    Guided,
}

/// A guided body whose weight and inertial force reach another body's centre of
/// gravity quasi-statically, as through a stiff suspension: m (g − a) on `to`, with
/// a the acceleration of the guided body's centre of gravity following the track.
#[derive(Clone, Copy, Debug)]
pub struct Carried {
    pub body: usize,
    pub to: usize,
}

/// Where a vertical force acts on a body (the pantograph on the roof).
#[derive(Clone, Debug)]
pub struct Attachment {
    pub body: usize,
    /// Body-fixed point from the centre of gravity [m].
    pub arm: Vector3<f64>,
}

/// The inputs of the equations, held over a step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Prescribed forward speed [m/s].
    pub speed: f64,
    /// Torque about the axle on each wheelset (traction positive) [N·m].
    pub torques: Vec<f64>,
    /// Force of the pantograph on its base, pressing the roof down [N].
    pub pantograph_force: f64,
    /// Sum of the couplers' longitudinal forces on the carbody, positive forwards [N].
    pub couplers: f64,
    /// Offsets of the rails under each wheelset besides the irregularities: lateral,
    /// vertical [m] and roll [rad] (an external track model, delayed irregularity inputs).
    pub rails: Vec<[f64; 3]>,
}

impl Inputs {
    /// At rest at `speed`, no torque or force, rails where the track puts them.
    pub fn rolling(speed: f64, wheelsets: usize) -> Self {
        Inputs { speed, torques: vec![0.0; wheelsets], pantograph_force: 0.0, couplers: 0.0, rails: vec![[0.0; 3]; wheelsets] }
    }
}

/// A vehicle ready to run on a track.
#[derive(Clone, Debug)]
pub struct Vehicle {
    pub name: String,
    pub bodies: Vec<Body>,
    pub elements: Vec<Element>,
    /// One contact per wheelset, in the order of the wheelsets along the vehicle.
    pub wheelsets: Vec<WheelRail>,
    pub pantograph: Option<Attachment>,
    pub track: Track,
    pub gravity: f64,
    /// Height of the carbody floor above the rails [m].
    pub floor_height: f64,
    /// Running resistance F = a + b v + c v² (Davis) on a body, against its motion along
    /// the track: (body, [a, b, c]).
    pub resistance: Option<(usize, [f64; 3])>,
    /// The body carrying each wheelset's traction motor, which takes the torque's
    /// reaction (None: no reaction in the vehicle).
    pub motors: Vec<Option<usize>>,
    /// Joints, which only the augmented formulation expresses (the embedding's
    /// prescribed stations hold their bodies instead: at rest on tangent track, where
    /// the preloads are found, the same).
    pub joints: Vec<super::joint::Joint>,
    /// Guided bodies whose loads reach another body quasi-statically.
    pub carried: Vec<Carried>,
    free_longitudinal: bool,
    /// Bodies guided along the track (see [`Coordinate::Guided`]).
    guided: Vec<bool>,
    coordinates: Vec<[Coordinate; 6]>,
    /// The contact of each body, if it is a wheelset.
    contact_of: Vec<Option<usize>>,
    n_free: usize,
    cursors: RefCell<Vec<TrackCursor>>,
}

/// Everything known at one evaluation.
#[derive(Clone, Debug)]
pub struct Evaluation {
    pub dx: DVector<f64>,
    /// Each body's coordinates, their rates and accelerations.
    pub q: Vec<Coords>,
    pub qd: Vec<Coords>,
    pub qdd: Vec<Coords>,
    pub motions: Vec<Motion>,
    pub elements: Vec<ElementState>,
    pub contacts: Vec<ContactOutputs>,
    /// The force in each joint, tension positive [N] (the augmented formulation's
    /// multipliers; zero in the embedding).
    pub joints: Vec<f64>,
}

impl Vehicle {
    /// Lays out the coordinates: the forward motion prescribed, a wheelset's z and
    /// roll dependent, every other coordinate free.
    pub fn new(
        name: String,
        bodies: Vec<Body>,
        elements: Vec<Element>,
        wheelsets: Vec<WheelRail>,
        pantograph: Option<Attachment>,
        track: Track,
        gravity: f64,
    ) -> Result<Self, String> {
        let mut contact_of = vec![None; bodies.len()];
        for (k, w) in wheelsets.iter().enumerate() {
            let slot = contact_of.get_mut(w.body).ok_or("a wheelset's contact names no body")?;
            if slot.is_some() || bodies[w.body].role != Role::Wheelset {
                return Err(format!("body '{}' carries a wheel/rail contact but is not a single wheelset", bodies[w.body].name));
            }
            *slot = Some(k);
        }
        let guided = vec![false; bodies.len()];
        let (coordinates, n_free) = layout(&contact_of, &wheelsets, false, &guided);
        let cursors = RefCell::new(vec![TrackCursor::default(); bodies.len()]);
        Ok(Vehicle {
            name,
            bodies,
            elements,
            wheelsets,
            pantograph,
            track,
            gravity,
            floor_height: 1.2,
            resistance: None,
            motors: vec![],
            joints: vec![],
            carried: vec![],
            free_longitudinal: false,
            guided,
            coordinates,
            contact_of,
            n_free,
            cursors,
        })
    }

    /// Makes every body's arc length a degree of freedom (the forward motion driven by
    /// the creep forces of traction and braking, resistance, grade and couplers) or
    /// prescribed by the speed input; returns `x` in the new layout.
    pub fn set_free_longitudinal(&mut self, free: bool, x: &DVector<f64>, speed: f64) -> DVector<f64> {
        let (q, qd) = self.body_states(x, speed);
        let station = self.station(x);
        self.lay_out(free);
        self.state_of(&q, &qd, station)
    }

    /// The layout of the coordinates with the forward motion free or prescribed, no
    /// state to carry over (a restored state is already in it).
    pub fn lay_out(&mut self, free: bool) {
        self.free_longitudinal = free;
        (self.coordinates, self.n_free) = layout(&self.contact_of, &self.wheelsets, free, &self.guided);
    }

    /// Guides body b along the track centreline at the station (no degrees of
    /// freedom of its own); the state is laid out anew.
    pub fn guide(&mut self, b: usize) {
        self.guided[b] = true;
        self.lay_out(self.free_longitudinal);
    }

    pub fn free_longitudinal(&self) -> bool {
        self.free_longitudinal
    }

    /// Each body's coordinates and their rates at state x (the dependent ones zero).
    fn body_states(&self, x: &DVector<f64>, speed: f64) -> (Vec<Coords>, Vec<Coords>) {
        let n = self.n_free;
        let mut q = vec![Coords::zeros(); self.bodies.len()];
        let mut qd = q.clone();
        for (b, body) in self.bodies.iter().enumerate() {
            for (i, c) in self.coordinates[b].iter().enumerate() {
                match *c {
                    Coordinate::Free(k) => (q[b][i], qd[b][i]) = (x[k], x[n + k]),
                    Coordinate::Prescribed => (q[b][i], qd[b][i]) = (x[2 * n] + body.x, speed),
                    Coordinate::Dependent | Coordinate::Guided => {}
                }
            }
        }
        (q, qd)
    }

    /// The state of the current layout holding the bodies' coordinates and rates.
    fn state_of(&self, q: &[Coords], qd: &[Coords], station: f64) -> DVector<f64> {
        let n = self.n_free;
        let mut x = DVector::zeros(2 * n + 1);
        x[2 * n] = station;
        for b in 0..self.bodies.len() {
            for (i, c) in self.coordinates[b].iter().enumerate() {
                if let Coordinate::Free(k) = *c {
                    (x[k], x[n + k]) = (q[b][i], qd[b][i]);
                }
            }
        }
        x
    }

    /// State x with every wheelset on elastic contact seated on its rails at its lateral
    /// displacement and yaw: the z and roll at which each wheel carries its static load
    /// (their rates those of the contact geometry); CCF wheelsets follow their rails
    /// anyway.
    pub fn seat_on_rails(&self, x: &DVector<f64>, speed: f64) -> DVector<f64> {
        let (mut q, mut qd) = self.body_states(x, speed);
        for w in self.wheelsets.iter().filter(|w| w.is_elastic()) {
            let b = w.body;
            if let Some(c) = w.constraint(q[b][Y], qd[b][Y], q[b][S], qd[b][S], &[0.0; 3]) {
                (q[b][Z], q[b][ROLL], qd[b][Z], qd[b][ROLL]) = (c.z - w.approach(), c.roll, c.z_rate, c.roll_rate);
            }
            if let Some((z, roll)) = w.seat(q[b][Y], q[b][YAW], &[0.0; 3]) {
                (q[b][Z], q[b][ROLL]) = (z, roll);
            }
        }
        self.state_of(&q, &qd, self.station(x))
    }

    /// The station of the vehicle's reference point: prescribed, or where the first
    /// body is less its offset.
    pub fn station(&self, x: &DVector<f64>) -> f64 {
        match self.coordinates[0][S] {
            Coordinate::Free(k) => x[k] - self.bodies[0].x,
            _ => x[2 * self.n_free],
        }
    }

    /// The forward speed at state x: the first body's, or the prescribed one.
    pub fn speed(&self, x: &DVector<f64>, prescribed: f64) -> f64 {
        match self.coordinates[0][S] {
            Coordinate::Free(k) => x[self.n_free + k],
            _ => prescribed,
        }
    }

    /// Number of independent coordinates; the state has 2n + 1 entries.
    pub fn n_free(&self) -> usize {
        self.n_free
    }

    pub fn coordinates(&self, body: usize) -> &[Coordinate; 6] {
        &self.coordinates[body]
    }

    /// The contact of a body, if it is a wheelset.
    pub fn contact_of(&self, body: usize) -> Option<usize> {
        self.contact_of[body]
    }

    /// The state at rest in the nominal configuration with the reference point at S,
    /// moving at `speed`, each wheelset spinning at speed/r (rolling).
    pub fn nominal_state(&self, station: f64, speed: f64) -> DVector<f64> {
        let mut q = vec![Coords::zeros(); self.bodies.len()];
        let mut qd = q.clone();
        for (b, body) in self.bodies.iter().enumerate() {
            (q[b][S], qd[b][S]) = (station + body.x, speed);
            if let Some(k) = self.contact_of[b] {
                qd[b][PITCH] = speed / self.wheelsets[k].centre_height();
            }
        }
        self.state_of(&q, &qd, station)
    }

    /// The derivative of the state and every force at state x.
    pub fn evaluate(&self, x: &DVector<f64>, inputs: &Inputs) -> Result<Evaluation, String> {
        let n = self.n_free;
        let station = x[2 * n];
        let nb = self.bodies.len();
        let free_s = self.free_longitudinal;
        let mut q = vec![Coords::zeros(); nb];
        let mut qd = vec![Coords::zeros(); nb];
        let mut constraints = vec![None; nb];
        let mut motions = Vec::with_capacity(nb);
        let mut cursors = self.cursors.borrow_mut();
        for (b, body) in self.bodies.iter().enumerate() {
            for (i, c) in self.coordinates[b].iter().enumerate() {
                match *c {
                    Coordinate::Free(k) => {
                        q[b][i] = x[k];
                        qd[b][i] = x[n + k];
                    }
                    Coordinate::Prescribed => {
                        q[b][i] = station + body.x;
                        qd[b][i] = inputs.speed;
                    }
                    Coordinate::Dependent | Coordinate::Guided => {}
                }
            }
            if let Some(k) = self.contact_of[b].filter(|&k| !self.wheelsets[k].is_elastic()) {
                let offset = inputs.rails.get(k).copied().unwrap_or_default();
                let c = self.wheelsets[k]
                    .constraint(q[b][Y], qd[b][Y], q[b][S], qd[b][S], &offset)
                    .ok_or_else(|| format!("{}: no wheel/rail contact at y = {:.2} mm", body.name, q[b][Y] * 1e3))?;
                (q[b][Z], q[b][ROLL], qd[b][Z], qd[b][ROLL]) = (c.z, c.roll, c.z_rate, c.roll_rate);
                constraints[b] = Some(c);
            }
            let frame = self.track.frame(q[b][S], &mut cursors[b]);
            motions.push(body.motion(&frame, &q[b], &qd[b]));
        }
        drop(cursors);
        let (mut wrenches, states) = self.applied(&motions, inputs);
        let mut contacts = vec![ContactOutputs::default(); self.wheelsets.len()];
        for (k, w) in self.wheelsets.iter().enumerate().filter(|(_, w)| w.is_elastic()) {
            let offset = inputs.rails.get(k).copied().unwrap_or_default();
            let (wrench, out) = w.elastic(&motions[w.body], &q[w.body], &qd[w.body], &offset).ok_or("no elastic contact")?;
            wrenches[w.body].force += wrench.force;
            wrenches[w.body].moment += wrench.moment;
            contacts[k] = out;
        }
        let mut dx = DVector::zeros(2 * n + 1);
        let mut qdd = vec![Coords::zeros(); nb];
        for (b, body) in self.bodies.iter().enumerate() {
            if !self.coordinates[b].iter().any(|c| matches!(c, Coordinate::Free(_))) {
                // Guided or prescribed throughout: no equations of its own.
                continue;
            }
            let m = &motions[b];
            let mass = body.mass_matrix(m);
            let forces = m.generalized(&wrenches[b]) + body.inertia_forces(m);
            qdd[b] = match (self.contact_of[b], &constraints[b]) {
                (Some(k), Some(c)) => {
                    let (a, out) =
                        self.wheelsets[k].solve(m, c, &q[b], &mass, &forces, free_s).ok_or_else(|| format!("{}: singular contact equations", body.name))?;
                    contacts[k] = out;
                    a
                }
                _ => self.solve_free(b, &mass, &forces).ok_or_else(|| format!("{}: singular mass matrix", body.name))?,
            };
            for (i, c) in self.coordinates[b].iter().enumerate() {
                if let Coordinate::Free(k) = *c {
                    dx[k] = qd[b][i];
                    dx[n + k] = qdd[b][i];
                }
            }
        }
        dx[2 * n] = if free_s { 0.0 } else { inputs.speed };
        Ok(Evaluation { dx, q, qd, qdd, motions, elements: states, contacts, joints: vec![0.0; self.joints.len()] })
    }

    /// The wrenches on every body from gravity, the force elements, the pantograph, the
    /// running resistance, the couplers and the traction torques (all but the wheel/rail
    /// contacts), and the elements' states.
    pub fn applied(&self, motions: &[Motion], inputs: &Inputs) -> (Vec<Wrench>, Vec<ElementState>) {
        let mut wrenches: Vec<Wrench> =
            self.bodies.iter().map(|b| Wrench { force: Vector3::new(0.0, 0.0, -b.mass * self.gravity), moment: Vector3::zeros() }).collect();
        let mut states = Vec::with_capacity(self.elements.len());
        for e in &self.elements {
            let (wa, wb, st) = e.evaluate(&motions[e.a], &motions[e.b]);
            for (w, at) in [(wa, e.a), (wb, e.b)] {
                wrenches[at].force += w.force;
                wrenches[at].moment += w.moment;
            }
            states.push(st);
        }
        if let Some(p) = &self.pantograph {
            let m = &motions[p.body];
            let arm = m.rotation * p.arm;
            let down = m.rotation.column(2) * -inputs.pantograph_force;
            wrenches[p.body].add_at(&arm, &down.into_owned());
        }
        if let Some((b, [a0, a1, a2])) = self.resistance {
            let m = &motions[b];
            let tangent = m.frame.rotation.column(0).into_owned();
            let v = m.velocity.dot(&tangent);
            // Against the motion; a vehicle at rest feels none (no static friction).
            let f = (a0 + a1 * v.abs() + a2 * v * v) * v.signum() * (v.abs() / MIN_RESISTANCE_SPEED).min(1.0);
            wrenches[b].force -= tangent * f;
        }
        if let Some(b) = self.bodies.iter().position(|b| b.role == Role::Carbody) {
            let tangent = motions[b].frame.rotation.column(0).into_owned();
            wrenches[b].force += tangent * inputs.couplers;
        }
        for c in &self.carried {
            let (body, m) = (&self.bodies[c.body], &motions[c.body]);
            let acceleration = m.frame.rotation * m.acc_bias;
            wrenches[c.to].force += (Vector3::new(0.0, 0.0, -self.gravity) - acceleration) * body.mass;
        }
        for (k, w) in self.wheelsets.iter().enumerate() {
            let torque = inputs.torques.get(k).copied().unwrap_or(0.0);
            let axle = motions[w.body].rotation.column(1) * torque;
            wrenches[w.body].moment += axle;
            // The motor's stator takes the reaction about the same axis: an internal
            // torque pair, which pitches the bogie frame and shifts load between its
            // axles.
            if let Some(&Some(b)) = self.motors.get(k) {
                wrenches[b].moment -= axle;
            }
        }
        (wrenches, states)
    }

    /// The instants within `span` from state x at which a body's station crosses a
    /// jump of its track frame's rate of turn (see [`Track::kinks`]), with the body and
    /// the jump; in time order. The stations move at the speed (prescribed) or at the
    /// body's own rate (free).
    pub fn kink_crossings(&self, x: &DVector<f64>, speed: f64, span: f64) -> Vec<(f64, usize, Vector3<f64>)> {
        let n = self.n_free;
        let mut out = vec![];
        for (b, body) in self.bodies.iter().enumerate() {
            let (s, sd) = match self.coordinates[b][S] {
                Coordinate::Free(k) => (x[k], x[n + k]),
                _ => (x[2 * n] + body.x, speed),
            };
            if !(sd > 0.0) {
                continue;
            }
            for (at, jump) in self.track.kinks(s, s + sd * span) {
                out.push(((at - s) / sd, b, jump));
            }
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }

    /// Carries body b across a jump Δw of its track frame's rate of turn: its absolute
    /// velocity and angular velocity stay (a sprung body feels no impulse), so the
    /// velocities relative to the frame take the jump, Δu̇ = −(Δw × u) ṡ and
    /// Δα̇ = −H_r⁻¹ Δw ṡ, in its free coordinates (a wheelset's constrained roll and
    /// vertical motion follow its rails).
    pub fn cross_kink(&self, x: &mut DVector<f64>, b: usize, jump: &Vector3<f64>, speed: f64) {
        let n = self.n_free;
        let c = &self.coordinates[b];
        let get = |x: &DVector<f64>, i: usize| match c[i] {
            Coordinate::Free(k) => x[k],
            _ => 0.0,
        };
        let sd = match c[S] {
            Coordinate::Free(k) => x[n + k],
            _ => speed,
        };
        let u = Vector3::new(0.0, get(x, Y), self.bodies[b].height + get(x, Z));
        let du = -jump.cross(&u) * sd;
        let (roll, yaw) = (get(x, ROLL), get(x, YAW));
        let (sr, cr) = roll.sin_cos();
        let (sy, cy) = yaw.sin_cos();
        let axes = nalgebra::Matrix3::new(cy, -sy * cr, 0.0, sy, cy * cr, 0.0, 0.0, sr, 1.0);
        let da = axes.try_inverse().unwrap_or_default() * (-jump * sd);
        for (i, d) in [(Y, du.y), (Z, du.z), (ROLL, da.x), (PITCH, da.y), (YAW, da.z)] {
            if let Coordinate::Free(k) = c[i] {
                x[n + k] += d;
            }
        }
    }

    /// Whether the vehicle still holds at an evaluation: every contact (flange climb,
    /// wheel lift) and every bump stop within its table.
    pub fn check(&self, e: &Evaluation) -> Result<(), String> {
        if !e.dx.iter().all(|v| v.is_finite()) {
            return Err("the equations gave a non-finite result".into());
        }
        for (w, c) in self.wheelsets.iter().zip(&e.contacts) {
            w.check(&self.bodies[w.body].name, c)?;
        }
        for (el, st) in self.elements.iter().zip(&e.elements) {
            if st.past_table {
                return Err(format!("{} is driven past its force-deflection table ({:.1} mm)", el.name, st.deflection.deflection.norm() * 1e3));
            }
        }
        Ok(())
    }

    /// q̈ of a body without constraints: the rows of its free coordinates, the
    /// prescribed ones at zero acceleration.
    fn solve_free(&self, b: usize, mass: &Mat6, forces: &Coords) -> Option<Coords> {
        let mut a = *mass;
        let mut r = *forces;
        for (i, c) in self.coordinates[b].iter().enumerate() {
            if !matches!(c, Coordinate::Free(_)) {
                a.row_mut(i).fill(0.0);
                a.column_mut(i).fill(0.0);
                a[(i, i)] = 1.0;
                r[i] = 0.0;
            }
        }
        Some(SmallLu::new(a)?.solve(&r))
    }
}

/// The vehicle's first-order equations with fixed inputs, as an integrator sees them
/// (a state where they are undefined gives NaN, which the integrator rejects).
pub struct Equations<'a> {
    pub vehicle: &'a Vehicle,
    pub inputs: &'a Inputs,
}

impl crate::solver::OdeSystem<nalgebra::Dyn> for Equations<'_> {
    fn rhs(&self, x: &DVector<f64>) -> DVector<f64> {
        match self.vehicle.evaluate(x, self.inputs) {
            Ok(e) => e.dx,
            Err(_) => DVector::from_element(x.len(), f64::NAN),
        }
    }

    /// x = (p, ṗ, S): the rates of the free coordinates are the velocities, the
    /// station's the prescribed speed (or zero with a free forward motion).
    fn second_order(&self) -> Option<usize> {
        Some(self.vehicle.n_free())
    }
}
