//! The wheel/rail contact of one wheelset as a force element, constraint formulation
//! (CCF) with the embedding technique (Shabana Sections 4.9, 5.4 and 6.4).
//!
//! The contact constraints fix the wheelset's vertical displacement and roll as
//! functions of its lateral displacement relative to the rails, z = z(y_r) and
//! φ = φ(y_r), y_r = y − a(s) (the contact geometry functions of the contact table,
//! or the closed form of conical wheels on knife-edge rails). Irregularities move the
//! rails: alignment a, vertical v and cross level c (roll −c/G) at the wheelset's
//! station, so z = z(y_r) + v(s), φ = φ(y_r) − c(s)/G. The embedding keeps y, the spin
//! θ and the yaw ψ as the wheelset's coordinates; with q̈ = B p̈ + γ (γ the dependent
//! accelerations at p̈ = 0), the wheelset's equations in y, z, φ, θ, ψ become five
//! equations in ÿ, θ̈, ψ̈ and the two normal forces N_L, N_R, the constraint forces
//! that the creep law needs (friction limit, Hertz ellipse). The creep forces depend
//! on N and N on them (load transfer): a fixed point, reached in a few passes.
//!
//! Per wheel the contact point lies on its rail below the yawed axle, moved along the
//! rail by s·r·ψ·tan δ (the first order of the exact locus of
//! [`crate::contact::search`]); on a rail profile the normal is the rail's (no x
//! component), on a knife edge the yawed cone's. Creepages are the velocity of the
//! wheel's material point at the contact over the rolling speed, v = ṙ + ω × ρ
//! (absolute: the rails are fixed in space), and the spin ω·n over the speed.
//!
//! The elastic contact (ECF, Shabana Section 5.3) keeps z and φ as the wheelset's own
//! coordinates: at every evaluation the contact points of its pose relative to the
//! rails come from the ECF table (zero yaw, moved along the rails as above) or the
//! online search ([`crate::contact::search::wheelset_minima`]), every penetrating
//! point carries Hertz's force K δ^(3/2) with Hunt–Crossley damping (1 + 3/2 α δ̇)
//! and the creep force of its own ellipse; wheels may separate. The nominal
//! configuration (z = 0) has the centred wheelset sunk by the Hertz approach of its
//! static load, so that it is the loaded equilibrium as in CCF.

use crate::contact::hertz::HertzContact;
use crate::contact::knife_edge::WheelContact;
use crate::contact::search::{wheelset_minima, Pose, WheelPoints};
use crate::creep::{CreepForce, Creepage, KalkerCoefficients};
use crate::dynamics::wheelset::{ContactModel, CreepModel, PointLoad, ProfileContact, WheelForces, MIN_ROLLING_SPEED};
use crate::multibody::body::{Coords, Mat6, Motion, Wrench, PITCH, ROLL, S, Y, YAW, Z};
use crate::solver::SmallLu;
use crate::track::irregularity::Irregularities;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use std::sync::Arc;

/// The wheel/rail contact of one wheelset.
#[derive(Clone, Debug)]
pub struct WheelRail {
    /// Index of the wheelset's body.
    pub body: usize,
    pub contact: ContactModel,
    pub creep: CreepModel,
    pub mu: f64,
    pub irregularities: Option<Arc<Irregularities>>,
    /// Distance between the rail-head centres, for the cross level's roll [m].
    pub rail_distance: f64,
    /// Vertical displacement of the centred wheelset in the contact geometry: the
    /// nominal configuration has the centred wheelset at z = 0.
    z_centred: f64,
    /// Hertz approach of the centred wheelset under its static load (ECF) [m]: the
    /// nominal configuration sinks by it.
    approach: f64,
    /// The static load per wheel that the approach carries [N].
    static_load: f64,
}

/// The constraint geometry of one wheel at zero yaw, relative to the wheelset centre
/// in the rails' frame.
#[derive(Clone, Copy, Debug, Default)]
struct Wheel {
    contact: WheelContact,
    lateral: f64,
    height: f64,
    /// Hertz ellipse (a, b, approach) under a unit load; None for a fixed ellipse.
    unit: Option<(f64, f64, f64)>,
    kalker: Option<KalkerCoefficients>,
    points: usize,
    wheel_y: f64,
}

/// The dependent coordinates of the wheelset and what the embedding needs of them.
#[derive(Clone, Copy, Debug)]
pub struct Constraint {
    pub z: f64,
    pub roll: f64,
    pub z_rate: f64,
    pub roll_rate: f64,
    /// ∂z/∂y, ∂φ/∂y and ∂z/∂s, ∂φ/∂s.
    pub z_per_y: f64,
    pub roll_per_y: f64,
    pub z_per_s: f64,
    pub roll_per_s: f64,
    /// z̈ and φ̈ at ÿ = s̈ = 0.
    pub z_bias: f64,
    pub roll_bias: f64,
    /// Lateral displacement relative to the rails [m].
    pub y_rail: f64,
    rails_roll: f64,
    left: Wheel,
    right: Wheel,
}

/// What the contact of a wheelset reports.
#[derive(Clone, Copy, Debug, Default)]
pub struct ContactOutputs {
    pub left: WheelForces,
    pub right: WheelForces,
    /// Lateral displacement of the wheelset relative to the rails [m].
    pub y_rail: f64,
}

impl ContactOutputs {
    /// Whether each wheel (left, right) is lifting: its normal force not positive. The
    /// constraint contact lets a wheel pull on its rail for a moment (a flange impact
    /// unloads the other wheel); a wheel that keeps lifting derails.
    pub fn lifting(&self) -> [bool; 2] {
        [!(self.left.normal > 0.0), !(self.right.normal > 0.0)]
    }
}

/// Geometry and creepage of one contact, global components.
#[derive(Clone, Copy, Debug)]
struct Point {
    /// Global to the wheelset's track frame, for the reported forces.
    to_track: Matrix3<f64>,
    arm: Vector3<f64>,
    n: Vector3<f64>,
    t1: Vector3<f64>,
    t2: Vector3<f64>,
    creepage: Creepage,
}

/// The position along the rail of a contact point under yaw ψ, at `lateral` from the
/// wheelset centre: below the yawed axle, moved by s·r·ψ·tan δ on a profile (the
/// first order of the exact locus of [`crate::contact::search`]).
fn along_rail(lateral: f64, w: &WheelContact, side: f64, yaw: f64) -> f64 {
    let (spsi, cpsi) = yaw.sin_cos();
    -lateral * spsi / cpsi + side * w.radius * yaw * w.sin_angle / w.cos_angle
}

impl Point {
    /// A contact point at `local` from the wheelset centre with normal n and rolling
    /// direction t1, all in the rails' frame (the track frame of the wheelset's
    /// station rolled by the rails' roll); the creepages of the wheelset moving as m.
    fn new(m: &Motion, rails_roll: f64, local: &Vector3<f64>, n: &Vector3<f64>, t1: &Vector3<f64>, inv_speed: f64) -> Point {
        let a = m.frame.rotation;
        let (sr, cr) = rails_roll.sin_cos();
        let rails = Matrix3::new(1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr);
        let to_global = a * rails;
        let (arm, n, t1) = (to_global * local, to_global * n, to_global * t1);
        let t2 = n.cross(&t1);
        let slip = m.velocity + m.omega.cross(&arm);
        let creepage = Creepage { x: slip.dot(&t1) * inv_speed, y: slip.dot(&t2) * inv_speed, spin: m.omega.dot(&n) * inv_speed };
        Point { to_track: a.transpose(), arm, n, t1, t2, creepage }
    }
}

impl WheelRail {
    pub fn new(
        body: usize,
        contact: ContactModel,
        creep: CreepModel,
        mu: f64,
        irregularities: Option<Arc<Irregularities>>,
        rail_distance: f64,
    ) -> Result<Self, String> {
        let mut w = WheelRail { body, contact, creep, mu, irregularities, rail_distance, z_centred: 0.0, approach: 0.0, static_load: 0.0 };
        w.z_centred = w.geometry(0.0).ok_or("no wheel/rail contact of the centred wheelset")?.2[0];
        Ok(w)
    }

    /// The rails' lateral and vertical offsets and roll at station s, their rates d/ds
    /// and second derivatives: the irregularities (smooth between their samples, see
    /// [`Irregularities::sample_smooth`]) plus `offset` (held over a step).
    fn rails(&self, s: f64, offset: &[f64; 3]) -> [[f64; 3]; 3] {
        match &self.irregularities {
            Some(irr) => {
                let (d, rate, curve) = irr.sample_smooth(s);
                let g = self.rail_distance;
                let pick = |i: &crate::track::irregularity::Irregularity| [i.alignment, i.vertical, -i.cross_level / g];
                let value = pick(&d);
                [[value[0] + offset[0], value[1] + offset[1], value[2] + offset[2]], pick(&rate), pick(&curve)]
            }
            None => [*offset, [0.0; 3], [0.0; 3]],
        }
    }

    /// Whether the contact still holds: the wheelset within its contact table (beyond
    /// it a flange climbs past its tip). A wheel whose normal force is not positive is
    /// lifting: see [`ContactOutputs::lifting`].
    pub fn check(&self, name: &str, out: &ContactOutputs) -> Result<(), String> {
        if let ContactModel::Table(pc) | ContactModel::Elastic(pc) = &self.contact {
            let (lo, hi) = pc.table.domain();
            let y = out.y_rail;
            if y < lo || y > hi {
                return Err(format!(
                    "derailment of {name}: at y = {:.2} mm relative to the rails the {} flange climbs past its tip (the contact table ends at {:.2} mm)",
                    y * 1e3,
                    if y > 0.0 { "left" } else { "right" },
                    if y > 0.0 { hi } else { lo } * 1e3
                ));
            }
        }
        Ok(())
    }

    /// The contact ellipse (a, b) of the centred wheelset's wheels under normal force
    /// `normal`: fixed for conical wheels, Hertz's otherwise.
    pub fn centred_ellipse(&self, normal: f64) -> Option<(f64, f64)> {
        let (left, ..) = self.geometry(0.0)?;
        Some(self.creep.ellipse(left.unit, normal, &mut 0.0))
    }

    /// The largest contact angle of the wheel profile on its rail [rad]: the flange
    /// angle of Nadal's limit (the cone angle for conical wheels).
    pub fn flange_angle(&self) -> f64 {
        match &self.contact {
            ContactModel::Conical(c) => c.conicity.atan(),
            ContactModel::Table(pc) | ContactModel::Elastic(pc) => {
                pc.table.rows().iter().map(|r| r.left.sin_angle.atan2(r.left.cos_angle).max(r.right.sin_angle.atan2(r.right.cos_angle))).fold(0.0, f64::max)
            }
        }
    }

    /// The constraint contact at the lateral displacement relative to the rails: the
    /// two wheels and the vertical displacement and roll with their first and second
    /// derivatives in y, [z, φ, z′, φ′, z″, φ″].
    fn geometry(&self, y_r: f64) -> Option<(Wheel, Wheel, [f64; 6])> {
        match &self.contact {
            ContactModel::Conical(c) => {
                let g = c.evaluate(y_r)?;
                let e = c.semi_distance;
                let wheel =
                    |w: WheelContact, s: f64| Wheel { contact: w, lateral: s * e - y_r, height: -c.radius, unit: None, kalker: None, points: 1, wheel_y: 0.0 };
                // sin φ = k y: φ′ = k/cos φ, φ″ = k² sin φ / cos³ φ.
                let k = g.roll_per_y * g.cos_roll;
                let roll2 = k * k * g.sin_roll / g.cos_roll.powi(3);
                Some((wheel(g.left, 1.0), wheel(g.right, -1.0), [0.0, g.sin_roll.asin(), 0.0, g.roll_per_y, 0.0, roll2]))
            }
            ContactModel::Table(pc) | ContactModel::Elastic(pc) => {
                // Beyond the table the contact of its last row holds: the equations stay
                // finite, and the vehicle's check ends the step with a message.
                let (lo, hi) = pc.table.domain();
                let sample = pc.table.at(y_r.clamp(lo, hi))?;
                let row = &sample.row;
                let h = pc.pair.reference_height() + row.pose.z;
                let wheel = |p: &crate::contact::ContactPoint, points: u8, unit, kalker| Wheel {
                    contact: WheelContact { radius: p.radius, sin_angle: p.sin_angle, cos_angle: p.cos_angle },
                    lateral: p.position.y - y_r,
                    height: p.position.z - h,
                    unit: Some(unit),
                    kalker: Some(kalker),
                    points: points as usize,
                    wheel_y: p.wheel_y,
                };
                let left = wheel(&row.left, row.left_points, sample.unit_left, sample.kalker_left);
                let right = wheel(&row.right, row.right_points, sample.unit_right, sample.kalker_right);
                let inside = if y_r > lo && y_r < hi { 1.0 } else { 0.0 };
                let d = [sample.z_per_y, sample.roll_per_y, sample.z_per_y2, sample.roll_per_y2].map(|x| x * inside);
                Some((left, right, [row.pose.z, row.pose.roll, d[0], d[1], d[2], d[3]]))
            }
        }
    }

    /// Nominal height of the wheelset centre above the rails [m].
    pub fn centre_height(&self) -> f64 {
        self.contact.radius()
    }

    /// The dependent coordinates z, φ, their rates and their accelerations at
    /// ÿ = s̈ = 0, at lateral displacement y and station s moving at ẏ, ṡ, with the
    /// rails offset by `offset` (lateral, vertical, roll) besides the irregularities.
    pub fn constraint(&self, y: f64, yd: f64, s: f64, sd: f64, offset: &[f64; 3]) -> Option<Constraint> {
        let [d, rate, curve] = self.rails(s, offset);
        let y_rail = y - d[0];
        let (left, right, g) = self.geometry(y_rail)?;
        // z = z(y_r) + v(s), φ = φ(y_r) + φ_rails(s), y_r = y − a(s):
        // ż = z′ (ẏ − a′ṡ) + v′ṡ, and at ÿ = s̈ = 0 z̈ = z″ (ẏ − a′ṡ)² − z′ a″ ṡ² + v″ ṡ².
        let rel = yd - rate[0] * sd;
        let sd2 = sd * sd;
        Some(Constraint {
            z: g[0] - self.z_centred + d[1],
            roll: g[1] + d[2],
            z_rate: g[2] * rel + rate[1] * sd,
            roll_rate: g[3] * rel + rate[2] * sd,
            z_per_y: g[2],
            roll_per_y: g[3],
            z_per_s: -g[2] * rate[0] + rate[1],
            roll_per_s: -g[3] * rate[0] + rate[2],
            z_bias: g[4] * rel * rel - g[2] * curve[0] * sd2 + curve[1] * sd2,
            roll_bias: g[5] * rel * rel - g[3] * curve[0] * sd2 + curve[2] * sd2,
            y_rail,
            rails_roll: d[2],
            left,
            right,
        })
    }

    /// The contact point of one wheel (side +1 left, −1 right) of the wheelset moving
    /// as `m` at yaw ψ.
    fn point(&self, g: &Wheel, side: f64, m: &Motion, c: &Constraint, yaw: f64, inv_speed: f64) -> Point {
        let w = &g.contact;
        let (spsi, cpsi) = yaw.sin_cos();
        let profile = g.unit.is_some();
        let (n, t1) = if profile {
            (Vector3::new(0.0, -side * w.sin_angle, w.cos_angle), Vector3::x())
        } else {
            (Vector3::new(side * spsi * w.sin_angle, -side * cpsi * w.sin_angle, w.cos_angle), Vector3::new(cpsi, spsi, 0.0))
        };
        let x = if profile { along_rail(g.lateral, w, side, yaw) } else { -g.lateral * spsi / cpsi };
        let local = Vector3::new(x, g.lateral, g.height);
        Point::new(m, c.rails_roll, &local, &n, &t1, inv_speed)
    }

    /// Both contact points of the wheelset moving as `m` at yaw ψ, with what the creep
    /// law needs of them.
    pub fn patches(&self, m: &Motion, c: &Constraint, yaw: f64) -> Patches {
        let speed = m.velocity.dot(&m.frame.rotation.column(0)).abs();
        let inv_speed = 1.0 / speed.max(MIN_ROLLING_SPEED);
        let fixed = self.creep.fixed_kalker();
        Patches {
            points: [self.point(&c.left, 1.0, m, c, yaw, inv_speed), self.point(&c.right, -1.0, m, c, yaw, inv_speed)],
            speed: speed.max(MIN_ROLLING_SPEED),
            kalker: [c.left.kalker.unwrap_or(fixed), c.right.kalker.unwrap_or(fixed)],
            roots: [0.0; 2],
        }
    }

    /// The creep forces of both wheels under normal forces n, their ellipses and their
    /// wrenches on the wheelset (global, about its centre).
    fn creep(&self, c: &Constraint, p: &mut Patches, n: [f64; 2]) -> ([CreepForce; 2], [(f64, f64); 2], [Wrench; 2]) {
        let units = [c.left.unit, c.right.unit];
        let mut forces = [CreepForce::default(); 2];
        let mut ellipses = [(0.0, 0.0); 2];
        let mut wrenches = [Wrench::default(); 2];
        for k in 0..2 {
            ellipses[k] = self.creep.ellipse(units[k], n[k], &mut p.roots[k]);
            forces[k] = self.creep.force(ellipses[k], &p.kalker[k], n[k], self.mu, &p.points[k].creepage, p.speed);
            let pt = &p.points[k];
            let force = pt.t1 * forces[k].fx + pt.t2 * forces[k].fy;
            wrenches[k] = Wrench { force, moment: pt.arm.cross(&force) + pt.n * forces[k].mz };
        }
        (forces, ellipses, wrenches)
    }

    /// The wrench on the wheelset of a unit normal force on each wheel.
    pub fn unit_normals(p: &Patches) -> [Wrench; 2] {
        p.points.map(|pt| Wrench { force: pt.n, moment: pt.arm.cross(&pt.n) })
    }

    /// The normal forces and the creep law at their fixed point: `solve` gives the
    /// normal forces that the wheelset's equations yield with the creep wrenches given
    /// (the load transfer of the creep forces), from `n0`. The iterates converge
    /// linearly; Aitken's Δ² from the first three saves most of the passes.
    pub fn fixed_point(
        &self,
        c: &Constraint,
        p: &mut Patches,
        n0: [f64; 2],
        mut solve: impl FnMut(&[Wrench; 2]) -> Option<[f64; 2]>,
    ) -> Option<ContactOutputs> {
        let scale = n0[0].abs() + n0[1].abs() + 1.0;
        let mut n = n0.map(|x| x.max(0.0));
        let mut history = [n; 3];
        let mut last = None;
        for pass in 0..40 {
            let (f, e, w) = self.creep(c, p, n);
            let next = solve(&w)?;
            let change = (next[0] - n[0]).abs().max((next[1] - n[1]).abs());
            n = next;
            last = Some((f, e));
            if change <= 1e-7 * scale {
                break;
            }
            history = [history[1], history[2], n];
            if pass == 1 {
                let aitken = |x0: f64, x1: f64, x2: f64| {
                    let d = (x2 - x1) - (x1 - x0);
                    if d.abs() > 1e-12 * scale {
                        x2 - (x2 - x1) * (x2 - x1) / d
                    } else {
                        x2
                    }
                };
                n = [0, 1].map(|k| aitken(history[0][k], history[1][k], history[2][k]));
            }
        }
        let (f, e) = last?;
        Some(self.outputs(c, p, f, n, e))
    }

    /// What the contact reports at normal forces n with creep forces f.
    fn outputs(&self, c: &Constraint, p: &Patches, f: [CreepForce; 2], n: [f64; 2], e: [(f64, f64); 2]) -> ContactOutputs {
        let report = |g: &Wheel, pt: &Point, f: CreepForce, n: f64, e: (f64, f64)| {
            let total = pt.to_track * (pt.n * n + pt.t1 * f.fx + pt.t2 * f.fy);
            let penetration = match g.unit {
                Some((_, _, d)) if n > 0.0 => d * n.powf(2.0 / 3.0),
                _ => 0.0,
            };
            WheelForces {
                geometry: g.contact,
                penetration,
                a: e.0,
                b: e.1,
                points: g.points,
                flange_normal: 0.0,
                wheel_y: g.wheel_y,
                creepage: pt.creepage,
                creep: f,
                normal: n,
                lateral: total.y,
                vertical: total.z,
            }
        };
        ContactOutputs { left: report(&c.left, &p.points[0], f[0], n[0], e[0]), right: report(&c.right, &p.points[1], f[1], n[1], e[1]), y_rail: c.y_rail }
    }

    /// Solves the wheelset's equations in trajectory coordinates (the embedding):
    /// `mass` and `forces` are its mass matrix and its generalized forces without the
    /// contact (suspension, gravity, inertia), `q` its full coordinates; `free_s`
    /// whether its arc length is a degree of freedom (else prescribed, s̈ = 0). Returns
    /// q̈ (the dependent coordinates' included) and the contact forces; None when the
    /// equations are singular.
    pub fn solve(&self, m: &Motion, c: &Constraint, q: &Coords, mass: &Mat6, forces: &Coords, free_s: bool) -> Option<(Coords, ContactOutputs)> {
        let mut p = self.patches(m, c, q[YAW]);
        let [wl, wr] = Self::unit_normals(&p).map(|w| m.generalized(&w));
        // Rows s, y, z, φ, θ, ψ; unknowns s̈, ÿ, θ̈, ψ̈, N_L, N_R, with
        // z̈ = z_y ÿ + z_s s̈ + γ_z and φ̈ alike. A prescribed s has the row s̈ = 0.
        const ROWS: [usize; 6] = [S, Y, Z, ROLL, PITCH, YAW];
        let mut a = SMatrix::<f64, 6, 6>::zeros();
        let mut b0 = SVector::<f64, 6>::zeros();
        for (i, &r) in ROWS.iter().enumerate() {
            if r == S && !free_s {
                a[(i, 0)] = 1.0;
                continue;
            }
            a[(i, 0)] = mass[(r, S)] + mass[(r, Z)] * c.z_per_s + mass[(r, ROLL)] * c.roll_per_s;
            a[(i, 1)] = mass[(r, Y)] + mass[(r, Z)] * c.z_per_y + mass[(r, ROLL)] * c.roll_per_y;
            a[(i, 2)] = mass[(r, PITCH)];
            a[(i, 3)] = mass[(r, YAW)];
            a[(i, 4)] = -wl[r];
            a[(i, 5)] = -wr[r];
            b0[i] = forces[r] - mass[(r, Z)] * c.z_bias - mass[(r, ROLL)] * c.roll_bias;
        }
        let lu = SmallLu::new(a)?;
        let base = lu.solve(&b0);
        let rows = |g: Coords| SVector::<f64, 6>::from_fn(|i, _| if ROWS[i] == S && !free_s { 0.0 } else { g[ROWS[i]] });
        // The fixed point needs only the normal forces of each creep wrench: rows 4 and
        // 5 of A⁻¹ turned into force and moment directions (Motion::work_rates), so that
        // a pass costs four dot products instead of two generalized forces and a solve.
        let directions = [4, 5].map(|k| {
            let z = lu.solve_transpose(&SVector::<f64, 6>::from_fn(|i, _| if i == k { 1.0 } else { 0.0 }));
            // The covector over the coordinates: row i of the system is coordinate ROWS[i].
            let mut y = Coords::zeros();
            for (i, &r) in ROWS.iter().enumerate() {
                y[r] = if r == S && !free_s { 0.0 } else { z[i] };
            }
            m.work_rates(&y)
        });
        let mut creep = Wrench::default();
        let out = self.fixed_point(c, &mut p, [base[4], base[5]], |w| {
            creep = Wrench { force: w[0].force + w[1].force, moment: w[0].moment + w[1].moment };
            let n = |k: usize| base[4 + k] + directions[k].0.dot(&creep.force) + directions[k].1.dot(&creep.moment);
            Some([n(0), n(1)])
        })?;
        let sol = base + lu.solve(&rows(m.generalized(&creep)));
        let mut qdd = Coords::zeros();
        qdd[S] = sol[0];
        qdd[Y] = sol[1];
        qdd[Z] = c.z_per_y * sol[1] + c.z_per_s * sol[0] + c.z_bias;
        qdd[ROLL] = c.roll_per_y * sol[1] + c.roll_per_s * sol[0] + c.roll_bias;
        qdd[PITCH] = sol[2];
        qdd[YAW] = sol[3];
        Some((qdd, out))
    }
}

impl WheelRail {
    /// Whether the contact is elastic (ECF): z and φ are the wheelset's coordinates.
    pub fn is_elastic(&self) -> bool {
        matches!(self.contact, ContactModel::Elastic(_))
    }

    /// The Hertz approach of the nominal configuration [m] (zero in CCF).
    pub fn approach(&self) -> f64 {
        self.approach
    }

    /// The vertical displacement of the contact geometry (the search's pose z) at
    /// which the wheelset's own z is zero: the nominal configuration [m].
    pub fn nominal_pose_z(&self) -> f64 {
        self.z_centred
    }

    /// The pose of the wheelset relative to its rails for the contact search.
    fn pose(&self, q: &Coords, rails: &[f64; 3]) -> Pose {
        Pose { y: q[Y] - rails[0], z: q[Z] + self.z_centred - rails[1], roll: q[ROLL] - rails[2], yaw: q[YAW] }
    }

    /// The contact points of both wheels at `pose`: the ECF table's at zero yaw moved
    /// along the rails under the yaw, the online search where the pose leaves the
    /// table (or always, without one).
    fn elastic_points(pc: &ProfileContact, pose: &Pose) -> (WheelPoints, WheelPoints) {
        match pc.elastic.as_ref().and_then(|t| t.points(&Pose { yaw: 0.0, ..*pose })) {
            Some((mut l, mut r)) => {
                for (pts, side) in [(&mut l, 1.0), (&mut r, -1.0)] {
                    pts.map(|p| {
                        let w = WheelContact { radius: p.radius, sin_angle: p.sin_angle, cos_angle: p.cos_angle };
                        p.position.x = along_rail(p.position.y - pose.y, &w, side, pose.yaw);
                    });
                }
                (l, r)
            }
            None => wheelset_minima(&pc.pair, pose, &pc.options),
        }
    }

    /// Sinks the nominal configuration of an elastic contact by the Hertz approach
    /// under `load` per wheel (the centred wheelset at rest, bisection on the height),
    /// so that the nominal configuration is the loaded equilibrium.
    pub fn set_static_load(&mut self, load: f64) -> Result<(), String> {
        let ContactModel::Elastic(pc) = &self.contact else { return Ok(()) };
        let touching = self.z_centred + self.approach;
        let vertical = |sink: f64| -> f64 {
            let [l, r] = Self::static_vertical(pc, &Pose { y: 0.0, z: touching - sink, roll: 0.0, yaw: 0.0 });
            l + r
        };
        let (mut lo, mut hi) = (0.0, 1e-4);
        while vertical(hi) < 2.0 * load {
            hi *= 2.0;
            if hi > 0.01 {
                return Err(format!("the elastic contact does not carry the static wheel load of {load:.0} N within 10 mm of approach"));
            }
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if vertical(mid) < 2.0 * load {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        self.approach = 0.5 * (lo + hi);
        self.z_centred = touching - self.approach;
        self.static_load = load;
        Ok(())
    }

    /// The vertical Hertz forces of the left and right wheel at `pose` (no damping, no
    /// creep): what carries the static load.
    fn static_vertical(pc: &ProfileContact, pose: &Pose) -> [f64; 2] {
        let (l, r) = Self::elastic_points(pc, pose);
        [l, r].map(|pts| {
            pts.as_slice()
                .iter()
                .filter(|c| c.gap < 0.0)
                .map(|cp| {
                    let (a, b) = cp.curvature.relative();
                    HertzContact::new(a, b, pc.material, pc.material).force(cp.penetration()) * cp.cos_angle
                })
                .sum()
        })
    }

    /// The vertical displacement and roll (the wheelset's coordinates) at which an
    /// elastic wheelset at lateral displacement y and yaw ψ, rails offset by `rails`,
    /// carries its static load on each wheel: Newton's method on the two vertical
    /// forces from the contact geometry sunk by the static approach. None in CCF or
    /// when it does not converge.
    pub fn seat(&self, y: f64, yaw: f64, rails: &[f64; 3]) -> Option<(f64, f64)> {
        let ContactModel::Elastic(pc) = &self.contact else { return None };
        let (_, _, g) = self.geometry(y - rails[0])?;
        let mut q = Coords::zeros();
        (q[Y], q[Z], q[ROLL], q[YAW]) = (y, g[0] - self.z_centred - self.approach + rails[1], g[1] + rails[2], yaw);
        let target = self.static_load;
        let residual = |q: &Coords| Self::static_vertical(pc, &self.pose(q, rails)).map(|f| f - target);
        for _ in 0..30 {
            let r = residual(&q);
            if r[0].abs().max(r[1].abs()) < 1e-6 * target {
                return Some((q[Z], q[ROLL]));
            }
            let mut jac = nalgebra::Matrix2::zeros();
            for (j, (i, h)) in [(Z, 1e-7), (ROLL, 1e-7)].into_iter().enumerate() {
                let mut qp = q;
                qp[i] += h;
                let rp = residual(&qp);
                jac[(0, j)] = (rp[0] - r[0]) / h;
                jac[(1, j)] = (rp[1] - r[1]) / h;
            }
            let step = jac.try_inverse()? * nalgebra::Vector2::new(r[0], r[1]);
            q[Z] -= step[0].clamp(-1e-4, 1e-4);
            q[ROLL] -= step[1].clamp(-1e-3, 1e-3);
        }
        None
    }

    /// The elastic contact (ECF) of the wheelset moving as `m` with coordinates q and
    /// rates q̇, the rails offset by `offset` besides the irregularities: the wrench of
    /// the rails on the wheelset about its centre (global) and the outputs. Per
    /// penetrating point the normal force is Hertz's K δ^(3/2) (1 + 3/2 α δ̇), Hunt &
    /// Crossley 1975, never pulling, and the creep force is the law's on its own
    /// ellipse; a wheel reports the sum of its points, the geometry of the one that
    /// carries most and the normal force of the other (the flange's).
    pub fn elastic(&self, m: &Motion, q: &Coords, qd: &Coords, offset: &[f64; 3]) -> Option<(Wrench, ContactOutputs)> {
        let ContactModel::Elastic(pc) = &self.contact else { return None };
        let [d, rate, _] = self.rails(q[S], offset);
        let pose = self.pose(q, &d);
        let sd = qd[S];
        // The pose's rates relative to the moving rails.
        let (vy, vz, vroll) = (qd[Y] - rate[0] * sd, qd[Z] - rate[1] * sd, qd[ROLL] - rate[2] * sd);
        let (lp, rp) = Self::elastic_points(pc, &pose);
        let height = pc.pair.reference_height() + pose.z;
        let speed = m.velocity.dot(&m.frame.rotation.column(0)).abs().max(MIN_ROLLING_SPEED);
        let inv_speed = 1.0 / speed;
        let mut wrench = Wrench::default();
        let mut wheel = |pts: &WheelPoints, side: f64| -> WheelForces {
            let (mut out, force, moment) = WheelForces::elastic(pts, |cp| {
                let delta = cp.penetration();
                // The rate of penetration from the envelope derivatives of the gap.
                let delta_rate = -(vz + cp.dgap_droll * vroll + cp.dgap_dy * vy) * cp.cos_angle;
                let (a_c, b_c) = cp.curvature.relative();
                let hertz = HertzContact::new(a_c, b_c, pc.material, pc.material);
                let normal = (hertz.force(delta) * (1.0 + 1.5 * pc.damping * delta_rate)).max(0.0);
                let e = hertz.ellipse(normal.max(1.0));
                let local = cp.position - Vector3::new(0.0, pose.y, height);
                let point = Point::new(m, d[2], &local, &cp.normal(side), &Vector3::x(), inv_speed);
                let kalker = KalkerCoefficients::new(e.a, e.b, self.creep.poisson);
                let f = self.creep.force((e.a, e.b), &kalker, normal, self.mu, &point.creepage, speed);
                let force = point.n * normal + point.t1 * f.fx + point.t2 * f.fy;
                PointLoad {
                    normal,
                    penetration: delta,
                    ellipse: (e.a, e.b),
                    creepage: point.creepage,
                    creep: f,
                    force,
                    moment: point.arm.cross(&force) + point.n * f.mz,
                }
            });
            wrench.force += force;
            wrench.moment += moment;
            let track = m.frame.rotation.transpose() * force;
            (out.lateral, out.vertical) = (track.y, track.z);
            out
        };
        let left = wheel(&lp, 1.0);
        let right = wheel(&rp, -1.0);
        Some((wrench, ContactOutputs { left, right, y_rail: pose.y }))
    }
}

/// The two contact points of a wheelset at one evaluation and the creep law's memory.
#[derive(Clone, Debug)]
pub struct Patches {
    points: [Point; 2],
    speed: f64,
    kalker: [KalkerCoefficients; 2],
    /// N^(1/3) of each wheel from the last pass.
    roots: [f64; 2],
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::hertz::Material;
    use crate::contact::Setup;
    use crate::creep::Law;
    use crate::dynamics::wheelset::ProfileContact;
    use crate::track::irregularity::Source;

    /// The dependent accelerations at ÿ = s̈ = 0 are the rates of the dependent
    /// velocities along such a motion: on S1002/UIC60 with irregularities, across the
    /// tread and near the flange root.
    #[test]
    fn dependent_accelerations_are_the_rates_of_the_dependent_velocities() {
        let steel = Material { young: 2.1e11, poisson: 0.28 };
        let wheel = crate::profile::builtin("S1002").unwrap();
        let rail = crate::profile::builtin("UIC60").unwrap();
        let pc = ProfileContact::build(wheel, &rail, Setup::default(), 0.008, steel).unwrap();
        let irr = Source::parse("ERRI-high:seed=4:runin=0").unwrap().load(None, 500.0, 0.0).unwrap();
        let creep = CreepModel::new(Law::Linear, steel.shear_modulus(), 0.28, None);
        let w = WheelRail::new(0, ContactModel::Table(std::sync::Arc::new(pc)), creep, 0.36, Some(std::sync::Arc::new(irr)), 1.5).unwrap();
        let offset = [1e-4, -2e-4, 1e-4];
        for (y, yd, s) in [(0.3137e-3, 0.02, 40.0371), (-2.1171e-3, -0.05, 41.3113), (5.2213e-3, 0.01, 77.7071)] {
            let sd = 30.0;
            let c = w.constraint(y, yd, s, sd, &offset).unwrap();
            let e = 1e-6;
            let p = w.constraint(y + e * yd, yd, s + e * sd, sd, &offset).unwrap();
            let m = w.constraint(y - e * yd, yd, s - e * sd, sd, &offset).unwrap();
            let (dz, dr) = ((p.z_rate - m.z_rate) / (2.0 * e), (p.roll_rate - m.roll_rate) / (2.0 * e));
            assert!((dz - c.z_bias).abs() < 1e-3 * (dz.abs() + 1e-3), "y = {y}: z̈ {dz} vs {}", c.z_bias);
            assert!((dr - c.roll_bias).abs() < 1e-3 * (dr.abs() + 1e-3), "y = {y}: φ̈ {dr} vs {}", c.roll_bias);
            // And the velocities are the rates of the positions.
            let (vz, vr) = ((p.z - m.z) / (2.0 * e), (p.roll - m.roll) / (2.0 * e));
            assert!((vz - c.z_rate).abs() < 1e-6 * (vz.abs() + 1e-4) && (vr - c.roll_rate).abs() < 1e-6 * (vr.abs() + 1e-4));
        }
    }
}
