//! A single wheelset held by a primary suspension to a frame that runs along the
//! track at the prescribed speed: the classic single-wheelset stability and curving
//! model (Shabana, Sections 1.3–1.5 and Chapter 6; Wickens 1965).
//!
//! Coordinates are trajectory coordinates relative to the track frame at the
//! wheelset's arc length s (x along the track, y to the left, z normal to the plane
//! of the rails): lateral displacement y, yaw ψ and the wheel angular velocity Ω about
//! the axle. The contact ([`ContactModel`]) is one of
//! - conical wheels on knife-edge rails: vertical displacement and roll φ follow from
//!   the contact constraints, φ = γ y_r/(e − r0 γ), y_r = y − alignment;
//! - real profiles, constraint formulation (CCF): φ, z and every contact quantity
//!   come from the precomputed contact table of the profiles at y_r, and yaw moves
//!   each contact point along the rail by s·r·ψ·tan δ (first order of the exact
//!   locus of [`crate::contact::search`]);
//! - real profiles, elastic formulation (ECF): z and φ are degrees of freedom
//!   (states Z, VZ, ROLL, VROLL); the online search gives every contact point at
//!   (y_r, z, φ, ψ), each carrying the Hertz force K δ^(3/2) with Hunt–Crossley damping
//!   (Shabana Section 5.2), so contact may be lost and flange and tread may touch at
//!   once; the equations of y, z and φ are then explicit in the forces.
//!
//! Equations (per wheel i = L, R: normal force Nᵢ along the rail normal nᵢ, creep
//! forces Fxᵢ, Fyᵢ along the contact tangents t1, t2ᵢ, spin moment Mzᵢ about nᵢ,
//! contact point pᵢ relative to the wheelset centre):
//! - lateral:  m ÿ = Σ Fᵢ·ŷ + (m + m_f)(g sin θ − V²κ cos θ) − 2k_y y − 2c_y ẏ
//! - vertical: 0 = Σ Fᵢ·ẑ − (m + m_f)(g cos θ + V²κ sin θ)
//! - roll:     I_x φ̈ − I_y Ω ω_z = Σ (pᵢ × Fᵢ + Mzᵢ nᵢ)·x̂,   φ̈ = (dφ/dy) ÿ
//! - yaw:      I_z (ψ̈ + V²κ′) + I_y Ω (φ̇ + φ̇_t) = Σ (pᵢ × Fᵢ + Mzᵢ nᵢ)·ẑ − 2k_x b² ψ − 2c_x b² ψ̇
//! - spin:     I_y Ω̇ = T + Σ (pᵢ × Fᵢ)·ŷ′
//!
//! - station:  ṡ = V; κ(s), κ′(s) and the cant θ(s) come from the track at s
//!
//! with φ̇_t = −V h′/(G cos θ) the roll rate of the track frame (cant ramps, cross
//! level), m_f = W_frame/g the frame's share of mass (its forces reach the axle through
//! the suspension, quasi-statically), ω_z = ψ̇ + Vκ (the track frame turns at Vκ), θ the cant angle
//! asin(h/G) (G = 2e in the FMU), ŷ′ the axle direction. The lateral, vertical and roll equations are
//! solved together for ÿ, N_L, N_R: the normal forces carry the load transfer and
//! the gravitational stiffness. Creepages come from the velocity of the wheel's
//! material point at the contact, v = v_c + ω × pᵢ, and the angular velocity about
//! the normal, both divided by the rolling speed (Shabana Section 5.4):
//! ξx = v·t1/V, ξy = v·t2/V, φ_spin = ω·n/V; creep forces follow Kalker's linear
//! law chosen ([`crate::creep::Law`]: Kalker linear, Shen–Hedrick–Elkins, Polach,
//! FASTSIM) on the contact ellipse (fixed at the static load for conical wheels,
//! Hertz's at the current normal force from the profiles' curvatures otherwise); since
//! the normal forces depend on the creep forces, the law and the solve for N are
//! iterated to a fixed point.
//! Simplifications, first order in the small displacements: the contact points lie
//! on the rails below the yawed axle (the further shift r0·γ·ψ of a cone's contact
//! point along the rail is neglected),
//! the frame follows the centreline and its forces act at the axle (no roll moment
//! from the height of its centre of gravity).

use crate::contact::elastic_table::ElasticTable;
use crate::contact::hertz::{HertzContact, Material};
use crate::contact::knife_edge::{ConicalKnifeEdge, WheelContact};
use crate::contact::search::{wheelset_minima, ContactPoint, Pose, SearchOptions, WheelPoints};
use crate::contact::table::flange_tip;
use crate::contact::{ContactTable, Setup, WheelRailPair};
use crate::creep::{CreepForce, Creepage, KalkerCoefficients, Law, Patch};
use crate::profile::Profile;
use crate::solver::OdeSystem;
use crate::track::irregularity::Irregularities;
use crate::track::TrackCursor;
pub use crate::track::{Track, TrackLocal};
use nalgebra::{SVector, Vector3};
use std::cell::Cell;
use std::sync::Arc;

/// Index of each state in the state vector.
pub const Y: usize = 0;
pub const VY: usize = 1;
pub const YAW: usize = 2;
pub const YAW_RATE: usize = 3;
pub const OMEGA: usize = 4;
/// Arc length of the wheelset along the track, ṡ = V.
pub const S: usize = 5;
/// Vertical displacement, roll and their rates: degrees of freedom of the elastic
/// contact only (constant zero otherwise).
pub const Z: usize = 6;
pub const VZ: usize = 7;
pub const ROLL: usize = 8;
pub const VROLL: usize = 9;
pub const N_STATES: usize = 10;
/// The states of the rigid contacts (conical, CCF): the first six.
pub const N_RIGID: usize = 6;
pub type RigidState = SVector<f64, N_RIGID>;
pub type State = SVector<f64, N_STATES>;

/// Below this speed the creepages are normalised by it instead of the speed, so that
/// they stay finite at standstill (creep forces then act as viscous damping).
pub const MIN_ROLLING_SPEED: f64 = 0.1;

/// Physical parameters, in SI units.
#[derive(Clone, Debug)]
pub struct Params {
    pub contact: ContactModel,
    pub mass: f64,
    pub ixx: f64,
    pub iyy: f64,
    pub izz: f64,
    /// Weight of the frame's share carried by the axle (excluding the wheelset) [N].
    /// Its mass load/g moves with the track: in curves and on cant its gravity and
    /// centrifugal force reach the wheelset through the suspension, quasi-statically.
    pub frame_load: f64,
    /// Primary suspension per axlebox.
    pub kx: f64,
    pub ky: f64,
    pub cx: f64,
    pub cy: f64,
    /// Lateral semi-spacing b of the axleboxes [m].
    pub semi_spacing: f64,
    pub creep: CreepModel,
    pub mu: f64,
    pub track: Track,
    /// Irregularities along the track (alignment shifts the rails, cross level adds to
    /// the superelevation; vertical and gauge do not act on this model).
    pub irregularities: Option<Arc<Irregularities>>,
    /// Distance G between the rail-head centres, for the cant angle asin(h/G) [m]
    /// (a layout's preprocessor uses the same).
    pub rail_distance: f64,
    pub gravity: f64,
}

/// The wheel/rail contact of the wheelset.
#[derive(Clone, Debug)]
pub enum ContactModel {
    /// Conical wheels on knife-edge rails (closed form).
    Conical(ConicalKnifeEdge),
    /// Real profiles, constraint formulation: the contact table.
    Table(Arc<ProfileContact>),
    /// Real profiles, elastic formulation: the online search at every evaluation.
    Elastic(Arc<ProfileContact>),
}

impl ContactModel {
    /// The contact of real profiles in the formulation named as the FMUs'
    /// `contact.formulation` parameter: CCF (the contact table), ECF (elastic, the ECF
    /// table every 0.05 mm and 0.1 mrad, ±2 mrad about the constraint roll, and the
    /// online search beyond it) or ECF-online (elastic, always the online search).
    pub fn for_profiles(formulation: &str, mut pc: ProfileContact) -> Result<Self, String> {
        Ok(match formulation.trim().to_ascii_uppercase().as_str() {
            "CCF" => ContactModel::Table(Arc::new(pc)),
            "ECF" => {
                pc.elastic = ElasticTable::build(&pc.pair, &pc.table, 5e-5, 1e-4, &pc.options);
                ContactModel::Elastic(Arc::new(pc))
            }
            "ECF-ONLINE" => ContactModel::Elastic(Arc::new(pc)),
            other => return Err(format!("contact.formulation must be CCF, ECF or ECF-online, got '{other}'")),
        })
    }
}

/// The profiles of a wheelset and what their contact needs.
#[derive(Debug)]
pub struct ProfileContact {
    pub pair: WheelRailPair,
    /// The CCF table (also the initial state of the elastic contact).
    pub table: ContactTable,
    /// The ECF table, the elastic contact's fast path (None: always the online search).
    pub elastic: Option<ElasticTable>,
    pub options: SearchOptions,
    pub material: Material,
    /// Hunt–Crossley damping factor α [s/m] of the elastic contact.
    pub damping: f64,
    /// Lateral coordinates of the flange tips of the left and right wheel profiles.
    pub flange_tips: (Option<f64>, Option<f64>),
}

impl ProfileContact {
    /// The contact of real profiles placed by `setup`: the pair and its CCF table over
    /// ±`limit` of lateral displacement (every 0.05 mm), with Hertz's unit ellipses and
    /// Kalker's coefficients per row; no ECF table. Hunt–Crossley α = 1 s/m: a few per
    /// cent of critical damping of the wheel on its contact stiffness, as measured
    /// wheel/rail contact damping is light.
    pub fn build(wheel: Profile, rail: &Profile, setup: Setup, limit: f64, material: Material) -> Result<Self, String> {
        let pair = WheelRailPair::symmetric(wheel, rail, setup).map_err(|e| format!("wheel/rail profiles: {e}"))?;
        let options = SearchOptions::default();
        let (table, _) = ContactTable::build_within(&pair, -limit, limit, 5e-5, &options)
            .map_err(|e| format!("wheel/rail profiles {} on {}: {e}", pair.left.wheel.name(), rail.name()))?;
        let table = table.with_material(material, material);
        let flange_tips = (flange_tip(&pair.left.wheel), flange_tip(&pair.right.wheel));
        Ok(ProfileContact { pair, table, elastic: None, options, material, damping: 1.0, flange_tips })
    }
}

impl ContactModel {
    /// Nominal rolling radius (mean of the two wheels).
    pub fn radius(&self) -> f64 {
        match self {
            ContactModel::Conical(c) => c.radius,
            ContactModel::Table(p) | ContactModel::Elastic(p) => p.pair.reference_height(),
        }
    }

    /// Lateral semi-distance of the nominal contact points [m].
    pub fn semi_distance(&self) -> f64 {
        match self {
            ContactModel::Conical(c) => c.semi_distance,
            ContactModel::Table(p) | ContactModel::Elastic(p) => p.pair.left.datum,
        }
    }
}

/// The creep-force law and the contact ellipse it works on.
#[derive(Clone, Debug)]
pub struct CreepModel {
    pub law: Law,
    /// Shear modulus G times the factor on Kalker's coefficients [Pa] (all the laws'
    /// coefficients scale with G).
    pub shear_modulus: f64,
    pub poisson: f64,
    /// For conical wheels, the ellipse fixed at the static load (a, b) [m]; None takes
    /// Hertz's at the current normal force.
    pub fixed_ellipse: Option<(f64, f64)>,
    /// Kalker's coefficients of the fixed ellipse.
    fixed_kalker: KalkerCoefficients,
}

impl CreepModel {
    pub fn new(law: Law, shear_modulus: f64, poisson: f64, fixed_ellipse: Option<(f64, f64)>) -> Self {
        let (a, b) = fixed_ellipse.unwrap_or((1.0, 1.0));
        CreepModel { law, shear_modulus, poisson, fixed_ellipse, fixed_kalker: KalkerCoefficients::new(a, b, poisson) }
    }

    /// Kalker's coefficients of the fixed ellipse.
    pub fn fixed_kalker(&self) -> KalkerCoefficients {
        self.fixed_kalker
    }

    /// The contact ellipse of a wheel at normal force n: fixed, or Hertz's of the unit
    /// ellipse `unit` (a, b, approach), whose semi-axes grow as N^(1/3). `root` carries
    /// N^(1/3) from one fixed-point pass to the next: Newton's steps from it are
    /// cheaper than a cube root each time, as N changes little.
    pub fn ellipse(&self, unit: Option<(f64, f64, f64)>, n: f64, root: &mut f64) -> (f64, f64) {
        match (self.fixed_ellipse, unit) {
            (Some(ab), _) => ab,
            (None, Some((a, b, _))) => {
                let k = cube_root(n.max(1.0), root);
                (a * k, b * k)
            }
            (None, None) => (0.0, 0.0),
        }
    }

    /// The creep force of the law on an ellipse (a, b) at normal force n, friction μ
    /// and rolling speed `speed`; none without an ellipse.
    pub fn force(&self, (a, b): (f64, f64), k: &KalkerCoefficients, n: f64, mu: f64, creepage: &Creepage, speed: f64) -> CreepForce {
        let patch = Patch { a, b, normal_force: n.max(0.0), mu, shear_modulus: self.shear_modulus, poisson: self.poisson, speed };
        if a > 0.0 && b > 0.0 {
            self.law.forces_with(&patch, k, creepage)
        } else {
            CreepForce::default()
        }
    }
}

/// Inputs, held constant over a communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    pub speed: f64,
    pub torque: f64,
    /// Lateral alignment of the track under the wheelset [m].
    pub alignment: f64,
}

/// Contact quantities of one wheel.
#[derive(Clone, Copy, Debug, Default)]
pub struct WheelForces {
    pub geometry: WheelContact,
    /// Normal penetration of the main contact point [m] (the Hertz approach in CCF).
    pub penetration: f64,
    /// Contact ellipse semi-axes of the main point [m].
    pub a: f64,
    pub b: f64,
    /// Number of contact points, and the normal force of a second (flange) point.
    pub points: usize,
    pub flange_normal: f64,
    /// Canonical wheel-profile coordinate of the main point [m].
    pub wheel_y: f64,
    pub creepage: Creepage,
    pub creep: CreepForce,
    /// Normal force [N].
    pub normal: f64,
    /// Lateral and vertical force of the rail on the wheel in the track frame [N].
    pub lateral: f64,
    pub vertical: f64,
}

/// What one penetrating point of an elastic contact carries.
#[derive(Clone, Copy, Debug)]
pub struct PointLoad {
    pub normal: f64,
    pub penetration: f64,
    /// Contact ellipse semi-axes (a, b) [m].
    pub ellipse: (f64, f64),
    pub creepage: Creepage,
    pub creep: CreepForce,
    /// The point's whole force on the wheel and its moment about the wheelset centre.
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
}

impl WheelForces {
    /// A wheel on the elastic contact: the sums over its penetrating points (each
    /// point's load from `load`), with the geometry, approach, ellipse and creepages of
    /// the point that carries most and the normal force of the other (the flange's); a
    /// lifted wheel reports its nearest point's geometry. Also the total force and
    /// moment, in the frame of `load`'s vectors (`lateral` and `vertical` are left to
    /// the caller, who knows the track frame).
    pub fn elastic(pts: &WheelPoints, mut load: impl FnMut(&ContactPoint) -> PointLoad) -> (WheelForces, Vector3<f64>, Vector3<f64>) {
        let mut out = WheelForces::default();
        let (mut main, mut force, mut moment) = (0.0, Vector3::zeros(), Vector3::zeros());
        let geometry = |cp: &ContactPoint| WheelContact { radius: cp.radius, sin_angle: cp.sin_angle, cos_angle: cp.cos_angle };
        for cp in pts.as_slice().iter().filter(|c| c.gap < 0.0) {
            let p = load(cp);
            force += p.force;
            moment += p.moment;
            out.creep.fx += p.creep.fx;
            out.creep.fy += p.creep.fy;
            if p.normal > main {
                out.flange_normal = main;
                main = p.normal;
                out.geometry = geometry(cp);
                out.penetration = p.penetration;
                (out.a, out.b) = p.ellipse;
                out.creepage = p.creepage;
                out.wheel_y = cp.wheel_y;
            } else {
                out.flange_normal = p.normal;
            }
            out.normal += p.normal;
            out.points += 1;
        }
        if out.points == 0 {
            if let Some(cp) = pts.lowest() {
                out.geometry = geometry(cp);
                out.wheel_y = cp.wheel_y;
            }
        }
        (out, force, moment)
    }
}

/// Everything the outputs need at one instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct WheelsetForces {
    pub left: WheelForces,
    pub right: WheelForces,
    pub contact: WheelsetContactSummary,
    pub acceleration: f64,
}

#[derive(Clone, Copy, Debug, Default)]
pub struct WheelsetContactSummary {
    pub sin_roll: f64,
}

/// n^(1/3) (n > 0) by Newton's iteration k ← k − (k³ − n)/(3k²) from `root`, the
/// root of a nearby n (a cube root from scratch when `root` is not positive), which
/// it becomes: along a fixed point N changes little, and two or three Newton steps
/// cost less than `cbrt` (and far less than `powf`).
fn cube_root(n: f64, root: &mut f64) -> f64 {
    let mut k = if *root > 0.0 { *root } else { n.cbrt() };
    for _ in 0..20 {
        let step = (k * k * k - n) / (3.0 * k * k);
        k -= step;
        if step.abs() <= 1e-15 * k {
            break;
        }
    }
    *root = k;
    k
}

/// The wheelset's equations with fixed parameters and inputs.
pub struct Wheelset<'a> {
    pub params: &'a Params,
    pub inputs: Inputs,
    /// Where the last track query landed (queries follow the state's s).
    pub cursor: Cell<TrackCursor>,
    /// The last evaluation (state, derivatives, forces): a repeated evaluation at the
    /// same state is free, and the last Newton iterate's serves the step's check.
    last: Cell<Option<(State, State, WheelsetForces)>>,
    /// Normal forces of the last rigid evaluation: the fixed point of the next one
    /// starts there (evaluations within a step are at nearby states, and a step starts
    /// afresh, so a communication step stays a function of its initial state).
    normal_guess: Cell<Option<(f64, f64)>>,
}

impl<'a> Wheelset<'a> {
    pub fn new(params: &'a Params, inputs: Inputs) -> Self {
        Wheelset { params, inputs, cursor: Cell::new(TrackCursor::default()), last: Cell::new(None), normal_guess: Cell::new(None) }
    }

    /// The track at the wheelset's station s, with the cross level of the
    /// irregularities, and the lateral alignment of the rails there (irregularity plus
    /// the alignment input).
    /// Also the alignment's rate d(alignment)/ds of the irregularities (the input's
    /// is held over a step).
    pub fn track(&self, s: f64) -> (TrackLocal, f64, f64) {
        let mut c = self.cursor.get();
        let mut local = self.params.track.local(s, &mut c);
        self.cursor.set(c);
        let mut alignment = self.inputs.alignment;
        let mut alignment_rate = 0.0;
        if let Some(irr) = &self.params.irregularities {
            let (d, rate) = irr.sample(s);
            alignment += d.alignment;
            alignment_rate = rate.alignment;
            local.superelevation += d.cross_level;
            local.superelevation_rate += rate.cross_level;
            local.sin_cant = local.superelevation / self.params.rail_distance;
            local.cos_cant = (1.0 - local.sin_cant * local.sin_cant).sqrt();
        }
        (local, alignment, alignment_rate)
    }
}

/// The rigid (constraint) contact geometry of one wheel.
#[derive(Clone, Copy, Debug, Default)]
struct RigidWheel {
    contact: WheelContact,
    /// Contact point relative to the wheelset centre at zero yaw: lateral and vertical [m].
    lateral: f64,
    height: f64,
    /// Hertz's ellipse (a, b, approach) under a unit load at the point and Kalker's
    /// coefficients of its shape; None for the fixed ellipse of conical wheels.
    unit: Option<(f64, f64, f64)>,
    kalker: Option<KalkerCoefficients>,
    points: usize,
    wheel_y: f64,
}

/// The rigid contact of both wheels: (left, right, sin φ, cos φ, dφ/dy).
type RigidContact = (RigidWheel, RigidWheel, f64, f64, f64);

impl Wheelset<'_> {
    /// Derivatives and contact forces at state `x`; None when the contact geometry
    /// is undefined or the equations are singular.
    pub fn evaluate(&self, x: &State) -> Option<(State, WheelsetForces)> {
        if let Some((at, dx, f)) = self.last.get() {
            if at == *x {
                return Some((dx, f));
            }
        }
        let out = match &self.params.contact {
            ContactModel::Elastic(pc) => self.evaluate_elastic(x, pc),
            _ => self.evaluate_rigid(x),
        };
        self.last.set(out.map(|(dx, f)| (*x, dx, f)));
        out
    }

    /// The state of the latest successful evaluation and its forces (after a step:
    /// its last Newton iterate, within the Newton tolerance of the accepted state),
    /// taken: a second call before the next evaluation gets None.
    pub fn take_latest(&self) -> Option<(State, WheelsetForces)> {
        self.last.take().map(|(at, _, f)| (at, f))
    }

    /// The constraint contact at the lateral displacement relative to the rails.
    fn rigid_contact(&self, y_r: f64) -> Option<RigidContact> {
        match &self.params.contact {
            ContactModel::Conical(c) => {
                let g = c.evaluate(y_r)?;
                let e = c.semi_distance;
                let wheel = |w: WheelContact, s: f64| RigidWheel {
                    contact: w,
                    lateral: s * e - y_r,
                    height: -c.radius,
                    unit: None,
                    kalker: None,
                    points: 1,
                    wheel_y: 0.0,
                };
                Some((wheel(g.left, 1.0), wheel(g.right, -1.0), g.sin_roll, g.cos_roll, g.roll_per_y))
            }
            ContactModel::Table(pc) => {
                // Beyond the table the contact of its last row holds: the equations stay
                // finite, so the integrator reaches the state there and the model's
                // check ends the step (flange climb or limit.y) with a message.
                let (lo, hi) = pc.table.domain();
                let sample = pc.table.at(y_r.clamp(lo, hi))?;
                let row = &sample.row;
                let h = pc.pair.reference_height() + row.pose.z;
                let wheel = |p: &ContactPoint, points: u8, unit, kalker| RigidWheel {
                    contact: WheelContact { radius: p.radius, sin_angle: p.sin_angle, cos_angle: p.cos_angle },
                    lateral: p.position.y - y_r,
                    height: p.position.z - h,
                    unit: Some(unit),
                    kalker: Some(kalker),
                    points: points as usize,
                    wheel_y: p.wheel_y,
                };
                let (sr, cr) = row.pose.roll.sin_cos();
                let left = wheel(&row.left, row.left_points, sample.unit_left, sample.kalker_left);
                let right = wheel(&row.right, row.right_points, sample.unit_right, sample.kalker_right);
                Some((left, right, sr, cr, sample.roll_per_y))
            }
            ContactModel::Elastic(_) => None,
        }
    }

    fn ellipse(&self, unit: Option<(f64, f64, f64)>, n: f64, root: &mut f64) -> (f64, f64) {
        self.params.creep.ellipse(unit, n, root)
    }

    /// Kalker's coefficients of an ellipse (a, b): fixed by a/b, whatever the load.
    fn coefficients(&self, (a, b): (f64, f64)) -> KalkerCoefficients {
        KalkerCoefficients::new(a, b, self.params.creep.poisson)
    }

    /// The creep force of the law on an ellipse (a, b) at normal force n.
    fn creep_force(&self, ab: (f64, f64), k: &KalkerCoefficients, n: f64, creepage: &Creepage) -> CreepForce {
        self.params.creep.force(ab, k, n, self.params.mu, creepage, self.inputs.speed.max(MIN_ROLLING_SPEED))
    }

    fn evaluate_rigid(&self, x: &State) -> Option<(State, WheelsetForces)> {
        let p = self.params;
        let u = &self.inputs;
        let (tr, alignment, alignment_rate) = self.track(x[S]);
        let y_r = x[Y] - alignment;
        let (gl, gr, sphi, cphi, roll_per_y) = self.rigid_contact(y_r)?;
        let v = u.speed;
        let inv_v_ref = 1.0 / v.max(MIN_ROLLING_SPEED);
        let (y, vy, psi, wpsi, omega) = (x[Y], x[VY], x[YAW], x[YAW_RATE], x[OMEGA]);
        let (spsi, cpsi) = psi.sin_cos();
        let tan_psi = spsi / cpsi;
        // The roll follows the displacement relative to the rails, which move under
        // the wheelset at V·d(alignment)/ds.
        let roll_rate = roll_per_y * (vy - v * alignment_rate);
        let wz = wpsi + v * tr.curvature;
        // Axle direction and angular velocity of the wheelset.
        let axle = Vector3::new(-spsi * cphi, cpsi * cphi, sphi);
        let w = Vector3::new(roll_rate, 0.0, wz) + axle * omega;
        let v_centre = Vector3::new(v * (1.0 - tr.curvature * y), vy, 0.0);
        let t1 = Vector3::new(cpsi, spsi, 0.0);

        // Geometry and creepage of one wheel; side = +1 left, −1 right.
        let wheel = |g: &RigidWheel, side: f64| {
            let c = &g.contact;
            // The normal tilts towards the track centre by the contact angle. A knife
            // edge takes the yawed wheel's normal; a rail profile, straight along the
            // track, has its own normal with no x component (Shabana Section 4.3), and
            // its contact frame runs along the rail.
            let (n, t1) = if g.unit.is_some() {
                (Vector3::new(0.0, -side * c.sin_angle, c.cos_angle), Vector3::x())
            } else {
                (Vector3::new(side * spsi * c.sin_angle, -side * cpsi * c.sin_angle, c.cos_angle), t1)
            };
            let t2 = n.cross(&t1);
            // On the rail, below the yawed axle, moved along the rail by the yaw's shift
            // of the contact locus, s·r·ψ·tan δ (none for knife edges: the edge is fixed).
            let shift = if g.unit.is_some() { side * c.radius * psi * c.sin_angle / c.cos_angle } else { 0.0 };
            let pos = Vector3::new(-g.lateral * tan_psi + shift, g.lateral, g.height);
            let slip = v_centre + w.cross(&pos);
            let creepage = Creepage { x: slip.dot(&t1) * inv_v_ref, y: slip.dot(&t2) * inv_v_ref, spin: w.dot(&n) * inv_v_ref };
            Contact { n, t1, t2, arm: pos.cross(&n), arm_t1: pos.cross(&t1), arm_t2: pos.cross(&t2), creepage }
        };
        let left = wheel(&gl, 1.0);
        let right = wheel(&gr, -1.0);

        let total_mass = p.mass + p.frame_load / p.gravity;
        let fy_spec = p.gravity * tr.sin_cant - v * v * tr.curvature * tr.cos_cant;
        let fz_spec = -p.gravity * tr.cos_cant - v * v * tr.curvature * tr.sin_cant;
        // Unknowns (ÿ, N_L, N_R) of the lateral, vertical and roll equations:
        //   m ÿ − n_Ly N_L − n_Ry N_R = r1
        //         n_Lz N_L + n_Rz N_R = r2
        //   I_x (dφ/dy) ÿ − (p_L×n_L)_x N_L − (p_R×n_R)_x N_R = r3
        let inverse = inverse3([[p.mass, -left.n.y, -right.n.y], [0.0, left.n.z, right.n.z], [p.ixx * roll_per_y, -left.arm.x, -right.arm.x]])?;
        let solve = |r: [f64; 3]| inverse.map(|row| row[0] * r[0] + row[1] * r[1] + row[2] * r[2]);
        // Everything is linear in the creep forces: solve once without them, then add
        // each wheel's forces; the law needs the normal forces (friction limit, ellipse),
        // which depend on the creep forces (load transfer): a fixed point, reached in a
        // few passes since the dependence is weak.
        let base = solve([total_mass * fy_spec - 2.0 * p.ky * y - 2.0 * p.cy * vy, -total_mass * fz_spec, p.iyy * omega * wz]);
        let resultant = |c: &Contact, f: &CreepForce| {
            let force = c.t1 * f.fx + c.t2 * f.fy;
            let moment = c.arm_t1 * f.fx + c.arm_t2 * f.fy + c.n * f.mz;
            (force, moment)
        };
        let n_static = 0.5 * total_mass * p.gravity;
        let (mut nl, mut nr) = self.normal_guess.get().unwrap_or((base[1].max(0.0), base[2].max(0.0)));
        // N^(1/3) of each wheel, computed on first use from the current load.
        let (mut root_l, mut root_r) = (0.0, 0.0);
        let fixed = self.params.creep.fixed_kalker;
        let (kl, kr) = (gl.kalker.unwrap_or(fixed), gr.kalker.unwrap_or(fixed));
        let mut state = ([0.0; 3], CreepForce::default(), CreepForce::default(), (0.0, 0.0), (0.0, 0.0));
        // The iterates converge linearly (by a factor of a few per cent each pass):
        // Aitken's Δ² extrapolation from the first three saves most of the passes.
        let mut history = [(nl, nr); 3];
        for pass in 0..30 {
            let (el, er) = (self.ellipse(gl.unit, nl, &mut root_l), self.ellipse(gr.unit, nr, &mut root_r));
            let (fl, fr) = (self.creep_force(el, &kl, nl, &left.creepage), self.creep_force(er, &kr, nr, &right.creepage));
            let ((force_l, moment_l), (force_r, moment_r)) = (resultant(&left, &fl), resultant(&right, &fr));
            let sl = solve([force_l.y, -force_l.z, moment_l.x]);
            let sr = solve([force_r.y, -force_r.z, moment_r.x]);
            let sol: [f64; 3] = std::array::from_fn(|k| base[k] + sl[k] + sr[k]);
            let change = (sol[1] - nl).abs().max((sol[2] - nr).abs());
            (nl, nr) = (sol[1], sol[2]);
            state = (sol, fl, fr, el, er);
            if change <= 1e-7 * n_static {
                break;
            }
            history = [history[1], history[2], (nl, nr)];
            if pass == 2 {
                let aitken = |x0: f64, x1: f64, x2: f64| {
                    let d = (x2 - x1) - (x1 - x0);
                    if d.abs() > 1e-12 * n_static {
                        x2 - (x2 - x1) * (x2 - x1) / d
                    } else {
                        x2
                    }
                };
                let [(l0, r0), (l1, r1), (l2, r2)] = history;
                (nl, nr) = (aitken(l0, l1, l2), aitken(r0, r1, r2));
            }
        }
        let ([acc, n_l, n_r], fl, fr, el, er) = state;
        self.normal_guess.set(Some((n_l, n_r)));
        let ((creep_l, moment_l), (creep_r, moment_r)) = (resultant(&left, &fl), resultant(&right, &fr));
        let mom = moment_l + moment_r;
        let total_moment = mom + left.arm * n_l + right.arm * n_r;
        let b2 = p.semi_spacing * p.semi_spacing;
        // The track frame turns at Vκ(s): in a spiral it accelerates in yaw by V²κ′. It
        // also rolls at V·dφ_t/ds, φ_t = −asin(h/G), and the spinning axle's gyroscopic
        // moment follows its absolute roll rate. (Creepages need only the relative
        // motion: the frame's roll moves centre and contact point alike.)
        let track_roll_rate = -v * tr.superelevation_rate / (p.rail_distance * tr.cos_cant);
        let yaw_acc = (total_moment.z - 2.0 * p.kx * b2 * psi - 2.0 * p.cx * b2 * wpsi - p.iyy * omega * (roll_rate + track_roll_rate)) / p.izz
            - v * v * tr.curvature_rate;
        let omega_dot = (u.torque + total_moment.dot(&axle)) / p.iyy;
        let dx = in_plane(vy, acc, wpsi, yaw_acc, omega_dot, v);
        let total_l = left.n * n_l + creep_l;
        let total_r = right.n * n_r + creep_r;
        // Hertz's approach d·N^(2/3) from the cube root of the last pass's load.
        let approach = |g: &RigidWheel, n: f64, mut root: f64| match g.unit {
            Some((_, _, d)) if n > 0.0 => {
                let k = cube_root(n, &mut root);
                d * k * k
            }
            _ => 0.0,
        };
        let wheel_forces = |g: &RigidWheel, c: &Contact, f: CreepForce, n: f64, total: Vector3<f64>, e: (f64, f64), root: f64| WheelForces {
            geometry: g.contact,
            penetration: approach(g, n, root),
            a: e.0,
            b: e.1,
            points: g.points,
            flange_normal: 0.0,
            wheel_y: g.wheel_y,
            creepage: c.creepage,
            creep: f,
            normal: n,
            lateral: total.y,
            vertical: total.z,
        };
        let forces = WheelsetForces {
            left: wheel_forces(&gl, &left, fl, n_l, total_l, el, root_l),
            right: wheel_forces(&gr, &right, fr, n_r, total_r, er, root_r),
            contact: WheelsetContactSummary { sin_roll: sphi },
            acceleration: acc,
        };
        Some((dx, forces))
    }

    /// The elastic contact (ECF): every point of the online search carries its own
    /// Hertz force; y, z, φ, ψ and Ω follow explicitly from the forces.
    fn evaluate_elastic(&self, x: &State, pc: &ProfileContact) -> Option<(State, WheelsetForces)> {
        let p = self.params;
        let u = &self.inputs;
        let (tr, alignment, alignment_rate) = self.track(x[S]);
        let v = u.speed;
        let inv_v_ref = 1.0 / v.max(MIN_ROLLING_SPEED);
        let (y, vy, psi, wpsi, omega) = (x[Y], x[VY], x[YAW], x[YAW_RATE], x[OMEGA]);
        let (z, vz, phi, vphi) = (x[Z], x[VZ], x[ROLL], x[VROLL]);
        let y_r = y - alignment;
        let pose = Pose { y: y_r, z, roll: phi, yaw: psi };
        let centre = Vector3::new(0.0, y_r, pc.pair.reference_height() + z);
        let (spsi, cpsi) = psi.sin_cos();
        // The ECF table at zero yaw, turned by the yaw as the CCF table is (the points
        // stay on the rails, and move along them by s·r·ψ·tan δ); the online search
        // where the pose leaves the table.
        let tabled = pc.elastic.as_ref().and_then(|t| t.points(&Pose { yaw: 0.0, ..pose }));
        let (lp, rp) = match tabled {
            Some((mut l, mut r)) => {
                for (pts, s) in [(&mut l, 1.0), (&mut r, -1.0)] {
                    pts.map(|p| {
                        let lateral = p.position.y - centre.y;
                        p.position.x = -lateral * spsi / cpsi + s * p.radius * psi * p.sin_angle / p.cos_angle;
                    });
                }
                (l, r)
            }
            None => wheelset_minima(&pc.pair, &pose, &pc.options),
        };
        let (sphi, cphi) = phi.sin_cos();
        let wz = wpsi + v * tr.curvature;
        let axle = Vector3::new(-spsi * cphi, cpsi * cphi, sphi);
        let w = Vector3::new(vphi, 0.0, wz) + axle * omega;
        // The centre moves at V along the curved track, and laterally and vertically.
        let v_centre = Vector3::new(v * (1.0 - tr.curvature * y), vy, vz);
        let t1 = Vector3::x();
        let material = pc.material;
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        let mut side_forces = |pts: &WheelPoints, s: f64| -> WheelForces {
            let (mut out, total, torque) = WheelForces::elastic(pts, |cp| {
                let delta = cp.penetration();
                // Rate of penetration from the envelope derivatives of the gap.
                let rate = -(vz + cp.dgap_droll * vphi + cp.dgap_dy * (vy - v * alignment_rate)) * cp.cos_angle;
                let (a_c, b_c) = cp.curvature.relative();
                let hertz = HertzContact::new(a_c, b_c, material, material);
                let normal = (hertz.force(delta) * (1.0 + 1.5 * pc.damping * rate)).max(0.0);
                let ellipse = hertz.ellipse(normal.max(1.0));
                let n = cp.normal(s);
                let t2 = n.cross(&t1);
                let arm = cp.position - centre;
                let slip = v_centre + w.cross(&arm);
                let creepage = Creepage { x: slip.dot(&t1) * inv_v_ref, y: slip.dot(&t2) * inv_v_ref, spin: w.dot(&n) * inv_v_ref };
                let f = self.creep_force((ellipse.a, ellipse.b), &self.coefficients((ellipse.a, ellipse.b)), normal, &creepage);
                let fvec = n * normal + t1 * f.fx + t2 * f.fy;
                PointLoad { normal, penetration: delta, ellipse: (ellipse.a, ellipse.b), creepage, creep: f, force: fvec, moment: arm.cross(&fvec) + n * f.mz }
            });
            (out.lateral, out.vertical) = (total.y, total.z);
            force += total;
            moment += torque;
            out
        };
        let left = side_forces(&lp, 1.0);
        let right = side_forces(&rp, -1.0);
        let total_mass = p.mass + p.frame_load / p.gravity;
        let fy_spec = p.gravity * tr.sin_cant - v * v * tr.curvature * tr.cos_cant;
        let fz_spec = -p.gravity * tr.cos_cant - v * v * tr.curvature * tr.sin_cant;
        let b2 = p.semi_spacing * p.semi_spacing;
        let track_roll_rate = -v * tr.superelevation_rate / (p.rail_distance * tr.cos_cant);
        // The frame's weight and centrifugal force reach the axle quasi-statically, as
        // in the rigid case; the wheelset's own inertia carries y, z and φ.
        let acc = (force.y + total_mass * fy_spec - 2.0 * p.ky * y - 2.0 * p.cy * vy) / p.mass;
        let acc_z = (force.z + total_mass * fz_spec) / p.mass;
        let acc_roll = (moment.x + p.iyy * omega * wz) / p.ixx;
        let yaw_acc =
            (moment.z - 2.0 * p.kx * b2 * psi - 2.0 * p.cx * b2 * wpsi - p.iyy * omega * (vphi + track_roll_rate)) / p.izz - v * v * tr.curvature_rate;
        let omega_dot = (u.torque + moment.dot(&axle)) / p.iyy;
        let mut dx = in_plane(vy, acc, wpsi, yaw_acc, omega_dot, v);
        dx[Z] = vz;
        dx[VZ] = acc_z;
        dx[ROLL] = vphi;
        dx[VROLL] = acc_roll;
        let forces = WheelsetForces { left, right, contact: WheelsetContactSummary { sin_roll: sphi }, acceleration: acc };
        Some((dx, forces))
    }
}

/// Geometry and creepage of one contact.
struct Contact {
    n: Vector3<f64>,
    /// Rolling and lateral directions of the contact frame.
    t1: Vector3<f64>,
    t2: Vector3<f64>,
    /// pos × n, pos × t1, pos × t2: moments of unit forces along the normal and the
    /// contact tangents about the wheelset centre.
    arm: Vector3<f64>,
    arm_t1: Vector3<f64>,
    arm_t2: Vector3<f64>,
    creepage: Creepage,
}

/// The derivatives of the lateral, yaw, spin and station states (the others zero).
fn in_plane(vy: f64, acc: f64, yaw_rate: f64, yaw_acc: f64, omega_dot: f64, speed: f64) -> State {
    let mut dx = State::zeros();
    dx[Y] = vy;
    dx[VY] = acc;
    dx[YAW] = yaw_rate;
    dx[YAW_RATE] = yaw_acc;
    dx[OMEGA] = omega_dot;
    dx[S] = speed;
    dx
}

/// Inverse of a 3×3 matrix by its adjugate; None when singular.
fn inverse3(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c = |i: usize, j: usize| {
        let (i1, i2, j1, j2) = ((i + 1) % 3, (i + 2) % 3, (j + 1) % 3, (j + 2) % 3);
        m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]
    };
    let det = m[0][0] * c(0, 0) + m[0][1] * c(0, 1) + m[0][2] * c(0, 2);
    if !det.is_finite() || det.abs() < 1e-300 {
        return None;
    }
    // inverse[i][j] = cofactor[j][i] / det (cyclic indices give the signs).
    Some(std::array::from_fn(|i| std::array::from_fn(|j| c(j, i) / det)))
}

/// The full state of a rigid-contact state (vertical displacement and roll zero).
pub fn expand(x: &RigidState) -> State {
    let mut full = State::zeros();
    full.fixed_rows_mut::<N_RIGID>(0).copy_from(x);
    full
}

/// The wheelset's equations in the six states of the rigid contacts: the implicit
/// integrator then factorises 6 × 6 instead of 10 × 10 matrices.
pub struct Rigid<'w, 'a>(pub &'w Wheelset<'a>);

impl OdeSystem<nalgebra::Const<N_RIGID>> for Rigid<'_, '_> {
    fn rhs(&self, x: &RigidState) -> RigidState {
        self.0.rhs(&expand(x)).fixed_rows::<N_RIGID>(0).into()
    }
}

impl OdeSystem<nalgebra::Const<N_STATES>> for Wheelset<'_> {
    fn rhs(&self, x: &State) -> State {
        self.evaluate(x).map(|(dx, _)| dx).unwrap_or_else(|| State::repeat(f64::NAN))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> Params {
        Params {
            contact: ContactModel::Conical(ConicalKnifeEdge::new(0.05, 0.46, 0.75)),
            mass: 1813.0,
            ixx: 1120.0,
            iyy: 112.0,
            izz: 1120.0,
            frame_load: 91_307.0,
            kx: 0.0,
            ky: 0.0,
            cx: 0.0,
            cy: 0.0,
            semi_spacing: 1.0,
            // f11 = G a b C11 ≈ 1e7 N on a 6 × 4 mm ellipse.
            creep: CreepModel::new(Law::Linear, 8.2e10, 0.28, Some((6e-3, 4e-3))),
            mu: 0.36,
            track: Track::Uniform(TrackLocal::uniform(0.0, 0.0, 1.5)),
            irregularities: None,
            rail_distance: 1.5,
            gravity: crate::constants::GRAVITY,
        }
    }

    #[test]
    fn centred_wheelset_rolling_freely_is_in_equilibrium() {
        let p = params();
        let ws = Wheelset::new(&p, Inputs { speed: 30.0, torque: 0.0, alignment: 0.0 });
        let mut x = State::zeros();
        x[OMEGA] = 30.0 / 0.46;
        let (dx, f) = ws.evaluate(&x).unwrap();
        assert!(dx.rows(0, OMEGA).norm() < 1e-9, "{dx}");
        assert_eq!(dx[S], 30.0);
        // Only the spin moments brake the axle: with spin creepage ∓sin δ/r on the two
        // cones, Mz = −f33 φ about normals at ∓sin δ to the axle, 2 f33 sin²δ / r.
        let k = crate::creep::KalkerCoefficients::new(6e-3, 4e-3, 0.28);
        let f33 = 8.2e10 * (6e-3f64 * 4e-3).powi(2) * k.c33;
        let sin2 = 0.05f64.atan().sin().powi(2);
        let expected = -2.0 * f33 * sin2 / 0.46 / p.iyy;
        assert!((dx[OMEGA] - expected).abs() < 1e-6 * expected.abs(), "{} vs {expected}", dx[OMEGA]);
        let w = p.frame_load + p.mass * p.gravity;
        assert!((f.left.vertical + f.right.vertical - w).abs() < 1e-6 * w);
        assert!((f.left.vertical - f.right.vertical).abs() < 1e-6);
        assert!((f.left.lateral + f.right.lateral).abs() < 1e-6);
    }

    #[test]
    fn gravitational_stiffness_restores_a_displaced_wheelset() {
        // Creep-free, the lateral force of the tilted normals is restoring: ≈ −2Wγ/e
        // per metre (roll and the load transfer of the shifted contact points
        // contribute about equally; the exact roll adds terms of order r0γ/e).
        let mut p = params();
        p.creep.shear_modulus = 0.0;
        let ws = Wheelset::new(&p, Inputs { speed: 30.0, torque: 0.0, alignment: 0.0 });
        let mut x = State::zeros();
        x[Y] = 1e-4;
        x[OMEGA] = 30.0 / 0.46;
        let (dx, _) = ws.evaluate(&x).unwrap();
        let w = p.frame_load + p.mass * p.gravity;
        let k = -dx[VY] * p.mass / x[Y];
        let expected = 2.0 * w * 0.05 / 0.75;
        assert!((k / expected - 1.0).abs() < 0.05, "k_g = {k}, 2Wγ/e = {expected}");
    }

    #[test]
    fn longitudinal_creepage_has_the_rolling_radius_difference() {
        let p = params();
        let ws = Wheelset::new(&p, Inputs { speed: 30.0, torque: 0.0, alignment: 0.0 });
        let mut x = State::zeros();
        x[Y] = 2e-3;
        x[OMEGA] = 30.0 / 0.46;
        let (_, f) = ws.evaluate(&x).unwrap();
        // ξx = ∓ γe y / r0 to first order (Shabana Eq. 1.13), with the effective
        // conicity γe = γ e/(e − r0 γ) of the rolled wheelset.
        let gamma_e = 0.05 * 0.75 / (0.75 - 0.46 * 0.05);
        let expected = gamma_e * 2e-3 / 0.46;
        assert!((f.left.creepage.x + expected).abs() < 0.01 * expected, "{}", f.left.creepage.x);
        assert!((f.right.creepage.x - expected).abs() < 0.01 * expected, "{}", f.right.creepage.x);
    }
    /// Nadal's limit Y/Q = (tan δ − μ)/(1 + μ tan δ) of a flange at full lateral slip.
    fn nadal(sin_angle: f64, mu: f64) -> f64 {
        let t = sin_angle / (1.0 - sin_angle * sin_angle).sqrt();
        (t - mu) / (1.0 + mu * t)
    }

    #[test]
    fn flange_at_full_lateral_slip_meets_nadal() {
        // The constraint contact of S1002 on UIC60 1:40, the wheelset on its left
        // flange at a large angle of attack, its axle turning so that the flanging
        // wheel has no longitudinal creepage: the lateral creep force saturates at μN
        // up the flange, and the vertical and roll equations, which carry the creep
        // forces, must give the flanging wheel Nadal's Y/Q and the rails the weight.
        let material = Material { young: 2.1e11, poisson: 0.28 };
        let profile = |name: &str| crate::profile::builtin(name).unwrap();
        let pair = WheelRailPair::symmetric(profile("S1002"), &profile("UIC60"), crate::contact::Setup::default()).unwrap();
        let options = SearchOptions::default();
        let (table, _) = ContactTable::build_within(&pair, -0.012, 0.012, 5e-5, &options).unwrap();
        let table = table.with_material(material, material);
        let pc = ProfileContact { pair, table, elastic: None, options, material, damping: 1.0, flange_tips: (None, None) };
        let mut p = params();
        p.contact = ContactModel::Table(Arc::new(pc));
        p.mu = 0.3;
        let w = p.frame_load + p.mass * p.gravity;
        for law in [Law::parse("fastsim").unwrap(), Law::ShenHedrickElkins] {
            p.creep = CreepModel::new(law, material.shear_modulus(), 0.28, None);
            let ws = Wheelset::new(&p, Inputs { speed: 30.0, torque: 0.0, alignment: 0.0 });
            for (y, yaw) in [(0.007, 0.02), (0.008, 0.03), (0.009, 0.04)] {
                let mut x = State::zeros();
                (x[Y], x[YAW]) = (y, yaw);
                // ξx of the left wheel is linear in Ω: two evaluations find its zero.
                let creep_x = |omega: f64, x: &mut State| {
                    x[OMEGA] = omega;
                    ws.evaluate(x).unwrap().1.left.creepage.x
                };
                let (w0, w1) = (30.0 / 0.46, 30.0 / 0.48);
                let (c0, c1) = (creep_x(w0, &mut x), creep_x(w1, &mut x));
                let omega = w0 - c0 * (w1 - w0) / (c1 - c0);
                x[OMEGA] = omega;
                let (_, f) = ws.evaluate(&x).unwrap();
                let l = &f.left;
                assert!(l.creepage.x.abs() < 1e-9, "{}", l.creepage.x);
                assert!(l.geometry.sin_angle > 0.7, "flange contact: sin δ = {}", l.geometry.sin_angle);
                assert!(l.creep.fx.abs() < 0.1 * l.creep.fy.abs(), "Fx = {}, Fy = {}", l.creep.fx, l.creep.fy);
                let ratio = -l.lateral / l.vertical;
                let expected = nadal(l.geometry.sin_angle, p.mu);
                eprintln!("{law:?} y = {y} ψ = {yaw}: Y/Q = {ratio:.4}, Nadal {expected:.4}, Q_L + Q_R − W = {:.3} N", l.vertical + f.right.vertical - w);
                assert!((ratio / expected - 1.0).abs() < 0.02, "{law:?} y = {y}: Y/Q = {ratio}, Nadal {expected}");
                // The normal forces alone would carry less: the creep forces' share.
                assert!(l.normal * l.geometry.cos_angle < 0.8 * l.vertical);
                let total = l.vertical + f.right.vertical;
                assert!((total / w - 1.0).abs() < 1e-3, "Q_L + Q_R = {total}, weight {w}");
            }
        }
    }
}
