//! The `Wheelset` FMU: declaration of its variables and their mapping onto
//! [`crate::dynamics::wheelset`].

use crate::contact::hertz::{Hertz, Material};
use crate::contact::knife_edge::ConicalKnifeEdge;
use crate::contact::Setup;
use crate::creep::{KalkerLinear, Law};
use crate::dynamics::wheelset::{
    self as ws, ContactModel, CreepModel, Inputs, Params, ProfileContact, State, Track, TrackLocal, WheelForces, WheelsetForces, N_STATES,
};
use crate::profile::{self, Kind, Profile};
use crate::track::irregularity::Source;
use crate::track::{Layout, Preprocessor, TrackCursor};

/// Length covered by synthetic irregularities on a uniform track; the record repeats
/// beyond it (its period is at least this long).
const UNIFORM_TRACK_LENGTH: f64 = 10_000.0;
use crate::solver::{Implicit, Method, Settings, StepFailure};
use railfmu_fmi::{Context, DefaultExperiment, Model, ModelInfo, Quantity as Q, StateReader, StateWriter, StepOutcome, Values, Variable};
use std::cell::Cell;
use std::path::Path;
use std::sync::Arc;

use crate::constants::GRAVITY;
use crate::track::curving;
/// The most internal steps of solver.max_step one fmi2DoStep takes (about 2 s of
/// computing on tangent track).
const MAX_STEPS_PER_CALL: f64 = 1e6;
/// Relative tolerance when the master sets none.
const DEFAULT_TOLERANCE: f64 = 1e-6;

/// Value references, in declaration order.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum V {
    Speed,
    TractionTorque,
    Alignment,
    Conicity,
    WheelRadius,
    SemiDistance,
    Mass,
    Ixx,
    Iyy,
    Izz,
    Load,
    Kx,
    Ky,
    Cx,
    Cy,
    SemiSpacing,
    CreepScale,
    CreepSaturation,
    YoungModulus,
    Poisson,
    Mu,
    RailHeadRadius,
    TrackRadius,
    Superelevation,
    InitY,
    InitYaw,
    LimitY,
    MaxStep,
    ContactA,
    ContactB,
    F11,
    F22,
    F23,
    BalanceSpeed,
    OutY,
    OutYaw,
    OutVy,
    OutYawRate,
    OutRoll,
    OutOmega,
    LeftN,
    LeftY,
    LeftQ,
    LeftFx,
    LeftYQ,
    LeftR,
    LeftCx,
    LeftCy,
    LeftCspin,
    RightN,
    RightY,
    RightQ,
    RightFx,
    RightYQ,
    RightR,
    RightCx,
    RightCy,
    RightCspin,
    SumY,
    TractionForce,
    Distance,
    CantDeficiency,
    TrackFile,
    TrackS,
    TrackCurvature,
    TrackSuperelevation,
    TrackGrade,
    PosX,
    PosY,
    PosZ,
    TrackIrregularities,
    WheelProfile,
    RailProfile,
    RailInclination,
    TrackGauge,
    FlangeBack,
    ContactFormulation,
    CreepLaw,
    LeftAngle,
    LeftPenetration,
    LeftA,
    LeftB,
    LeftPoints,
    LeftFlangeN,
    RightAngle,
    RightPenetration,
    RightA,
    RightB,
    RightPoints,
    RightFlangeN,
    LiftTime,
    SolverMethod,
}

impl From<V> for u32 {
    fn from(v: V) -> u32 {
        v as u32
    }
}

/// Per-wheel output value references: N, Y, Q, Fx, YQ, r, creepage x, y, spin.
const LEFT: [V; 9] = [V::LeftN, V::LeftY, V::LeftQ, V::LeftFx, V::LeftYQ, V::LeftR, V::LeftCx, V::LeftCy, V::LeftCspin];
const RIGHT: [V; 9] = [V::RightN, V::RightY, V::RightQ, V::RightFx, V::RightYQ, V::RightR, V::RightCx, V::RightCy, V::RightCspin];
/// Per-wheel contact outputs: contact angle, penetration, a, b, points, flange N.
const LEFT_CONTACT: [V; 6] = [V::LeftAngle, V::LeftPenetration, V::LeftA, V::LeftB, V::LeftPoints, V::LeftFlangeN];
const RIGHT_CONTACT: [V; 6] = [V::RightAngle, V::RightPenetration, V::RightA, V::RightB, V::RightPoints, V::RightFlangeN];

/// The inputs that the contact forces depend on at a given state: the speed (the
/// creepages) and the alignment (the position relative to the rails). The traction
/// torque enters only the spin acceleration, so that it reaches the forces through
/// the state: it is no direct feedthrough (FMI 2.0 §2.2.8), and the forces of the
/// step stay the outputs whatever torque is set after it.
const FORCE_INPUTS: [V; 2] = [V::Speed, V::Alignment];

fn same_forces(a: &Inputs, b: &Inputs) -> bool {
    a.speed == b.speed && a.alignment == b.alignment
}

fn contact_variables(side: &'static str, vr: &[V; 6]) -> Vec<Variable> {
    let name = |s: &str| format!("wheelset[1].{side}.{s}");
    let deps = FORCE_INPUTS;
    let out = |v: V, n: &'static str, q: Q, d: &'static str| Variable::real(v, name(n), 0.0).output().quantity(q).describe(d).depends_on(&deps);
    vec![
        out(
            vr[0],
            "contact_angle",
            Q::Angle,
            "Contact angle of the main contact point in the track's cross-section, positive when the normal force on the wheel points towards the track centre",
        ),
        out(vr[1], "penetration", Q::Length, "Normal penetration of the main contact point (ECF), or the Hertz approach under its load (CCF)"),
        out(vr[2], "a", Q::Length, "Contact ellipse semi-axis along the rolling direction (main point)"),
        out(vr[3], "b", Q::Length, "Contact ellipse semi-axis across the rolling direction (main point)"),
        Variable::integer(vr[4], name("points"), 1).output().describe("Number of contact points of the wheel").depends_on(&deps),
        out(vr[5], "flange.N", Q::Force, "Normal force on a second (flange) contact point, when there is one (ECF)"),
    ]
}

fn wheel_variables(side: &'static str, vr: &[V; 9]) -> Vec<Variable> {
    let name = |s: &str| format!("wheelset[1].{side}.{s}");
    let deps = FORCE_INPUTS;
    let out = |v: V, n: &'static str, q: Q, d: &'static str| Variable::real(v, name(n), 0.0).output().quantity(q).describe(d).depends_on(&deps);
    vec![
        out(vr[0], "N", Q::Force, "Normal force of the rail on the wheel"),
        out(vr[1], "Y", Q::Force, "Lateral force of the rail on the wheel, track frame, positive to the left"),
        out(vr[2], "Q", Q::Force, "Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)"),
        out(vr[3], "Fx", Q::Force, "Longitudinal creep force of the rail on the wheel, positive forwards"),
        out(vr[4], "YQ", Q::Ratio, "Derailment quotient Y/Q, positive when the wheel pushes its rail outwards"),
        out(vr[5], "r", Q::Length, "Rolling radius at the contact point"),
        out(vr[6], "creepage.x", Q::Ratio, "Longitudinal creepage"),
        out(vr[7], "creepage.y", Q::Ratio, "Lateral creepage"),
        out(vr[8], "creepage.spin", Q::Spin, "Spin creepage"),
    ]
}

fn variables() -> Vec<Variable> {
    use V::*;
    let p = |v: V, name: &'static str, start: f64, q: Q, d: &'static str| Variable::real(v, name, start).parameter().quantity(q).describe(d);
    let calc = |v: V, name: &'static str, q: Q, d: &'static str| Variable::real(v, name, 0.0).calculated_parameter().quantity(q).describe(d);
    let state_out = |v: V, name: &'static str, q: Q, d: &'static str| Variable::real(v, name, 0.0).output().quantity(q).describe(d).depends_on::<V>(&[]);
    let mut vars = vec![
        Variable::real(Speed, "speed", 30.0).input().quantity(Q::Velocity).min(0.0).max(200.0).describe("Forward speed of the frame along the track"),
        Variable::real(TractionTorque, "traction_torque", 0.0).input().quantity(Q::Torque).describe("Traction (positive) or braking torque on the axle").min(-1e6).max(1e6),
        Variable::real(Alignment, "track.irregularity.lateral", 0.0).input().quantity(Q::Length).min(-0.1).max(0.1).describe("Lateral alignment of the track under the wheelset, positive to the left (added to that of track.irregularities)"),
        p(Conicity, "wheel.conicity", 0.05, Q::Ratio, "Conicity γ of the wheel treads").min(0.0).max(1.0),
        p(WheelRadius, "wheel.radius", 0.46, Q::Length, "Nominal rolling radius r0").min(0.1).max(2.0),
        p(SemiDistance, "contact.semi_distance", 0.75, Q::Length, "Lateral semi-distance e between the contact points").min(0.3).max(1.5),
        p(Mass, "wheelset.mass", 1813.0, Q::Mass, "Wheelset mass").min(1.0).max(1e5),
        p(Ixx, "wheelset.Ixx", 1120.0, Q::MomentOfInertia, "Roll moment of inertia").min(1e-3).max(1e5),
        p(Iyy, "wheelset.Iyy", 112.0, Q::MomentOfInertia, "Spin (axle) moment of inertia").min(1e-3).max(1e5),
        p(Izz, "wheelset.Izz", 1120.0, Q::MomentOfInertia, "Yaw moment of inertia").min(1e-3).max(1e5),
        p(Load, "wheelset.load", 91_307.0, Q::Force, "Weight of the frame's share carried by the axle, without the wheelset (Manchester vehicle 1: a quarter carbody and half a bogie frame); in curves its gravity and centrifugal force act on the axle").min(0.0).max(1e6),
        p(Kx, "primary.kx", 31.391e6, Q::TranslationalStiffness, "Longitudinal primary stiffness per axlebox").min(0.0).max(1e10),
        p(Ky, "primary.ky", 3.884e6, Q::TranslationalStiffness, "Lateral primary stiffness per axlebox").min(0.0).max(1e10),
        p(Cx, "primary.cx", 15e3, Q::TranslationalDamping, "Longitudinal primary damping per axlebox").min(0.0).max(1e8),
        p(Cy, "primary.cy", 2e3, Q::TranslationalDamping, "Lateral primary damping per axlebox").min(0.0).max(1e8),
        p(SemiSpacing, "primary.semi_spacing", 1.0, Q::Length, "Lateral semi-spacing b of the axleboxes").min(0.0).max(2.0),
        p(CreepScale, "creep.scale", 1.0, Q::Ratio, "Factor on Kalker's creep coefficients").min(0.0).max(2.0),
        Variable::boolean(CreepSaturation, "creep.saturation", true).parameter().describe("Saturate the creep forces at the friction limit (Shen-Hedrick-Elkins)"),
        p(YoungModulus, "material.E", 2.1e11, Q::Pressure, "Young's modulus of wheel and rail steel").min(1e9).max(1e12),
        p(Poisson, "material.nu", 0.28, Q::Ratio, "Poisson's ratio of wheel and rail steel").min(0.0).max(0.5),
        p(Mu, "friction.mu", 0.36, Q::Ratio, "Coefficient of friction").min(0.0).max(2.0),
        p(RailHeadRadius, "rail.head_radius", 0.3, Q::Length, "Transverse radius of the rail head at the contact (for the Hertz ellipse)").min(0.01).max(10.0),
        p(TrackRadius, "track.radius", 0.0, Q::Length, "Curve radius, positive for a left-hand curve; 0 is tangent track").min(-1e6).max(1e6),
        p(Superelevation, "track.superelevation", 0.0, Q::Length, "Height of the right rail over the left rail").min(-0.3).max(0.3),
        p(InitY, "init.y", 0.0, Q::Length, "Initial lateral displacement").min(-0.05).max(0.05),
        p(InitYaw, "init.yaw", 0.0, Q::Angle, "Initial yaw angle").min(-0.1).max(0.1),
        p(LimitY, "limit.y", 0.02, Q::Length, "Lateral displacement beyond which the model ends the step with fmi2Discard (flange climb in reality)").min(1e-4).max(0.1),
        p(MaxStep, "solver.max_step", 0.01, Q::Time, "Largest internal integration step").min(1e-6).max(1.0),
        calc(ContactA, "contact.a", Q::Length, "Hertz semi-axis along the rolling direction at the static wheel load"),
        calc(ContactB, "contact.b", Q::Length, "Hertz semi-axis across the rolling direction at the static wheel load"),
        calc(F11, "creep.f11", Q::CreepCoefficient, "Kalker longitudinal creep coefficient f11 = G a b C11"),
        calc(F22, "creep.f22", Q::CreepCoefficient, "Kalker lateral creep coefficient f22 = G a b C22"),
        calc(F23, "creep.f23", Q::CreepMomentCoefficient, "Kalker lateral/spin creep coefficient f23 = G (ab)^1.5 C23"),
        Variable::real(BalanceSpeed, "track.balance_speed", 0.0).output().quantity(Q::Velocity).describe("Balance speed sqrt(g R h / G) of the track at the wheelset, G = 2e (0 on tangent track or against the cant)").depends_on::<V>(&[]),
        state_out(OutY, "wheelset[1].y", Q::Length, "Lateral displacement relative to the track centreline, positive to the left"),
        state_out(OutYaw, "wheelset[1].yaw", Q::Angle, "Yaw angle relative to the track"),
        state_out(OutVy, "wheelset[1].vy", Q::Velocity, "Lateral velocity"),
        state_out(OutYawRate, "wheelset[1].yaw_rate", Q::AngularVelocity, "Yaw rate relative to the track"),
        Variable::real(OutRoll, "wheelset[1].roll", 0.0).output().quantity(Q::Angle).describe("Roll angle relative to the track plane, positive left side up").depends_on(&[Alignment]),
        state_out(OutOmega, "wheelset[1].omega", Q::AngularVelocity, "Angular velocity of the wheels about the axle"),
    ];
    vars.extend(wheel_variables("left", &LEFT));
    vars.extend(wheel_variables("right", &RIGHT));
    vars.push(
        Variable::real(SumY, "wheelset[1].sumY", 0.0)
            .output()
            .quantity(Q::Force)
            .describe("Sum of the lateral rail forces on the wheelset (opposite of the track-shifting force)")
            .depends_on(&FORCE_INPUTS),
    );
    vars.push(
        Variable::real(TractionForce, "wheelset[1].traction_force", 0.0)
            .output()
            .quantity(Q::Force)
            .describe("Sum of the longitudinal creep forces: the tractive effort passed to the frame")
            .depends_on(&FORCE_INPUTS),
    );
    vars.push(state_out(Distance, "distance", Q::Length, "Distance travelled along the track").initially_depends_on::<V>(&[]));
    vars.push(
        Variable::real(CantDeficiency, "track.cant_deficiency", 0.0)
            .output()
            .quantity(Q::Length)
            .describe("Cant deficiency G V^2/(g R) - h in the direction of the curve (negative: cant excess), G = 2e")
            .depends_on(&[Speed])
            .initially_depends_on(&[Speed, TrackRadius, Superelevation, SemiDistance, TrackFile]),
    );
    vars.push(
        Variable::string(TrackFile, "track.file", "")
            .parameter()
            .describe("Track layout file (CSV s,curvature,superelevation,grade, or the same as JSON when named *.json): an absolute path or a file in the FMU's resources (tangent.csv, curve_R1200.csv, s_curve.csv); when set, track.radius and track.superelevation are ignored"),
    );
    let track_out = |v: V, name: &'static str, q: Q, d: &'static str| Variable::real(v, name, 0.0).output().quantity(q).describe(d).depends_on::<V>(&[]);
    vars.push(track_out(TrackS, "track.s", Q::Length, "Station (arc length) of the wheelset along the track"));
    vars.push(track_out(TrackCurvature, "track.curvature", Q::Curvature, "Track curvature at the wheelset, positive for a left-hand curve"));
    // `track.superelevation` is the parameter of the uniform track, so the output at the
    // wheelset's station carries another name.
    vars.push(track_out(
        TrackSuperelevation,
        "track.local_superelevation",
        Q::Length,
        "Superelevation at the wheelset (right rail over left), from track.file or the uniform curve",
    ));
    vars.push(track_out(TrackGrade, "track.grade", Q::Ratio, "Grade at the wheelset (rise over run)"));
    for (v, name) in [(PosX, "wheelset[1].position.x"), (PosY, "wheelset[1].position.y"), (PosZ, "wheelset[1].position.z")] {
        vars.push(
            Variable::real(v, name, 0.0)
                .output()
                .quantity(Q::Length)
                .describe("Global position of the wheelset centre (origin at s = 0, x along the initial track direction, z up)")
                .depends_on::<V>(&[]),
        );
    }
    vars.push(
        Variable::string(TrackIrregularities, "track.irregularities", "")
            .parameter()
            .describe("Track irregularities: a CSV file s,alignment,vertical,cross_level,gauge (absolute or in the resources), or a spectrum FRA1..FRA6, ERRI-low, ERRI-high with options :seed=N:lmin=L:lmax=L:runin=L [m] (a synthetic record fades in over runin, default 50 m, from the leading wheelset's start); alignment and cross level act on this model, and the input track.irregularity.lateral adds to the alignment"),
    );
    let text = |v: V, name: &'static str, start: &str, d: &'static str| Variable::string(v, name, start).parameter().describe(d);
    vars.push(text(WheelProfile, "wheel.profile", "conical", "Wheel profile: 'conical' (cones of wheel.conicity on knife-edge rails, closed form), a built-in profile (S1002, conical:<gamma>) or a profile file (SIMPACK .prw, MiniProf .whl, two-column y,z in mm), absolute or in the FMU's resources"));
    vars.push(text(
        RailProfile,
        "rail.profile",
        "UIC60",
        "Rail profile for real wheel profiles: a built-in profile (UIC60 alias 60E1) or a profile file (SIMPACK .prr, MiniProf .ban, two-column y,z in mm)",
    ));
    vars.push(
        p(RailInclination, "rail.inclination", 0.025, Q::Ratio, "Rail inclination towards the track centre, as a slope (0.025 = 1:40, 0.05 = 1:20)")
            .min(-0.1)
            .max(0.1),
    );
    vars.push(p(TrackGauge, "track.gauge", 1.435, Q::Length, "Track gauge, measured 14 mm below the top of the rails").min(0.5).max(2.0));
    vars.push(
        p(FlangeBack, "wheelset.flange_back", 1.360, Q::Length, "Distance between the flange backs of the wheelset (the tread datum lies 70 mm outside each)")
            .min(0.5)
            .max(2.0),
    );
    vars.push(text(ContactFormulation, "contact.formulation", "CCF", "Contact formulation for real profiles: CCF (constraint: contact table over y, no separation), ECF (elastic: Hertz penetration of every contact point, separation allowed; contact table over y and roll, online search beyond it) or ECF-online (elastic, always the online search)"));
    vars.push(text(
        CreepLaw,
        "creep.law",
        "she",
        "Creep force law: linear (Kalker), she (Shen-Hedrick-Elkins), polach, fastsim; creep.saturation = false forces linear",
    ));
    vars.extend(contact_variables("left", &LEFT_CONTACT));
    vars.extend(contact_variables("right", &RIGHT_CONTACT));
    vars.push(
        p(LiftTime, "limit.lift_time", 0.05, Q::Time, "ECF: a wheel without contact for longer than this ends the step with fmi2Discard (derailment)")
            .min(1e-4)
            .max(10.0),
    );
    vars.push(text(
        SolverMethod,
        "solver.method",
        "TR-BDF2",
        "Implicit integrator: TR-BDF2 (two stages per step, L-stable) or BDF2 (variable-step, one implicit stage per step)",
    ));
    // Outputs that at t = 0 are set from exactly these parameters.
    for v in vars.iter_mut() {
        match v.value_reference {
            x if x == OutY as u32 => *v = v.clone().initially_depends_on(&[InitY]),
            x if x == OutYaw as u32 => *v = v.clone().initially_depends_on(&[InitYaw]),
            x if x == OutVy as u32 || x == OutYawRate as u32 => *v = v.clone().initially_depends_on::<V>(&[]),
            x if x == OutOmega as u32 => *v = v.clone().initially_depends_on(&[Speed, WheelRadius]),
            _ => {}
        }
    }
    vars
}

const DOCUMENTATION: &str = include_str!("wheelset.html");

/// The Wheelset FMU.
#[derive(Clone)]
pub struct Wheelset {
    params: Option<Params>,
    x: State,
    solver: Integrator,
    /// Inputs of the last step (the solver's first-same-as-last derivative is theirs).
    last_inputs: Inputs,
    /// Speed at which the solver's Jacobian was last refreshed on purpose.
    jacobian_speed: f64,
    /// The evaluation the outputs come from: its inputs, the state it was made at (the
    /// step's last Newton iterate, within the Newton tolerance of `x`) and its forces.
    /// Serialized, so that a restored state reports the same outputs bit for bit.
    forces: Option<(Inputs, State, WheelsetForces)>,
    y_limit: f64,
    max_step: f64,
    /// ECF: station at which each wheel (left, right) lost contact, and how long a
    /// wheel may run without contact [s].
    lift_start: [Option<f64>; 2],
    lift_time: f64,
    /// The parameter values `params` was derived from: restoring an FMU state with
    /// the same parameters keeps the contact tables instead of rebuilding them.
    derived_from: Vec<railfmu_fmi::Value>,
}

impl Wheelset {
    /// The track the wheelset runs on: the layout file if one is named, else the
    /// uniform curve of `track.radius` and `track.superelevation`.
    fn track_from(values: &Values, resources: &Path, e: f64) -> Result<Track, String> {
        let rail_distance = 2.0 * e;
        let file = values.string(V::TrackFile).trim();
        if file.is_empty() {
            let radius = values.real(V::TrackRadius);
            let h = values.real(V::Superelevation);
            if h.abs() >= rail_distance {
                return Err(format!("track.superelevation {h} m is not smaller than the rail distance {rail_distance} m"));
            }
            if radius != 0.0 && radius.abs() < 10.0 {
                return Err(format!("track.radius {radius} m is below 10 m (use 0 for tangent track)"));
            }
            return Ok(Track::Uniform(TrackLocal::uniform(if radius == 0.0 { 0.0 } else { 1.0 / radius }, h, rail_distance)));
        }
        // A relative name is a file shipped in the FMU's resources folder.
        let path = if Path::new(file).is_absolute() { Path::new(file).to_path_buf() } else { resources.join(file) };
        let layout = Layout::read(&path).map_err(|e| {
            let hint = if Path::new(file).is_absolute() { "" } else { " (a relative name is looked up in the FMU's resources folder)" };
            format!("track.file: {e}{hint}")
        })?;
        // Beyond the last station the layout continues with its last row for 10 km.
        let length = layout.end() + 10_000.0;
        let track = Preprocessor::new(layout, rail_distance, length, 0.5).map_err(|e| format!("track.file {}: {e}", path.display()))?;
        Ok(Track::Layout(Arc::new(track)))
    }

    /// A built-in profile or a profile file (a relative name is looked up in the
    /// FMU's resources, as for track.file).
    fn profile(spec: &str, kind: Kind, resources: &Path, name: &str) -> Result<Profile, String> {
        let spec = spec.trim();
        if let Ok(p) = profile::builtin(spec) {
            if p.kind() != kind {
                return Err(format!("{name}: '{spec}' is a built-in {:?} profile, not a {kind:?} profile", p.kind()));
            }
            return Ok(p);
        }
        let path = if Path::new(spec).is_absolute() { Path::new(spec).to_path_buf() } else { resources.join(spec) };
        if !path.exists() {
            return Err(format!(
                "{name}: '{spec}' is neither a built-in profile nor a file{}",
                if Path::new(spec).is_absolute() { "" } else { " in the FMU's resources folder" }
            ));
        }
        Profile::read(&path, Some(kind)).map_err(|e| format!("{name}: {e}"))
    }

    /// The contact of real profiles: the pair, its CCF table, and the Hertz ellipse
    /// (a, b) of the centred wheelset under the static wheel load.
    fn profile_contact(values: &Values, resources: &Path, material: Material, wheel_load: f64) -> Result<(ProfileContact, f64, f64), String> {
        let r = |v: V| values.real(v);
        let wheel = Self::profile(values.string(V::WheelProfile), Kind::Wheel, resources, "wheel.profile")?;
        let rail = Self::profile(values.string(V::RailProfile), Kind::Rail, resources, "rail.profile")?;
        let setup = Setup {
            gauge: r(V::TrackGauge),
            flange_back: r(V::FlangeBack),
            inclination: r(V::RailInclination),
            radius_left: r(V::WheelRadius),
            radius_right: r(V::WheelRadius),
            ..Setup::default()
        };
        let pc = ProfileContact::build(wheel, &rail, setup, r(V::LimitY), material)?;
        let row = pc.table.at(0.0).ok_or("the contact table does not hold the centred wheelset")?.row;
        let (ca, cb) = row.left.curvature.relative();
        let ellipse = Hertz::ellipse(wheel_load / row.left.cos_angle, ca, cb, material, material);
        Ok((pc, ellipse.a, ellipse.b))
    }

    fn params_from(values: &Values, resources: &Path) -> Result<(Params, f64, f64), String> {
        let r = |v: V| values.real(v);
        let conicity = r(V::Conicity);
        let r0 = r(V::WheelRadius);
        let material = Material { young: r(V::YoungModulus), poisson: r(V::Poisson) };
        let mass = r(V::Mass);
        let static_wheel_load = 0.5 * (r(V::Load) + mass * GRAVITY);
        let law = if values.boolean(V::CreepSaturation) { Law::parse(values.string(V::CreepLaw)).map_err(|e| format!("creep.law: {e}"))? } else { Law::Linear };
        let conical = values.string(V::WheelProfile).trim().eq_ignore_ascii_case("conical");
        let (contact, fixed_ellipse, a, b) = if conical {
            // Hertz at the static load: wheel curvature 1/r0 along the rolling direction
            // and none across it (cone); rail straight along, crowned with its head
            // radius across.
            let e = r(V::SemiDistance);
            let ellipse = Hertz::ellipse(static_wheel_load, 0.5 / r0, 0.5 / r(V::RailHeadRadius), material, material);
            (ContactModel::Conical(ConicalKnifeEdge::new(conicity, r0, e)), Some((ellipse.a, ellipse.b)), ellipse.a, ellipse.b)
        } else {
            let (pc, a, b) = Self::profile_contact(values, resources, material, static_wheel_load)?;
            (ContactModel::for_profiles(values.string(V::ContactFormulation), pc)?, None, a, b)
        };
        let e = contact.semi_distance();
        let track = Self::track_from(values, resources, e)?;
        let length = match &track {
            Track::Layout(track) => track.range().1,
            Track::Uniform(_) => UNIFORM_TRACK_LENGTH,
        };
        let source = Source::parse(values.string(V::TrackIrregularities))?;
        let irregularities = match source {
            Source::None => None,
            // The wheelset starts at s = 0: the run-in of a synthetic record begins there.
            s => Some(Arc::new(s.load(Some(resources), length, 0.0).map_err(|e| format!("track.irregularities: {e}"))?)),
        };
        let params = Params {
            contact,
            mass,
            ixx: r(V::Ixx),
            iyy: r(V::Iyy),
            izz: r(V::Izz),
            frame_load: r(V::Load),
            kx: r(V::Kx),
            ky: r(V::Ky),
            cx: r(V::Cx),
            cy: r(V::Cy),
            semi_spacing: r(V::SemiSpacing),
            creep: CreepModel::new(law, material.shear_modulus() * r(V::CreepScale), material.poisson, fixed_ellipse),
            mu: r(V::Mu),
            irregularities,
            rail_distance: 2.0 * e,
            track,
            gravity: GRAVITY,
        };
        Ok((params, a, b))
    }

    /// The values of every parameter (what [`Wheelset::params_from`] depends on).
    fn parameter_values(values: &Values) -> Vec<railfmu_fmi::Value> {
        variables().iter().filter(|v| v.causality == railfmu_fmi::Causality::Parameter).filter_map(|v| values.get(v.value_reference).cloned()).collect()
    }

    fn inputs(values: &Values) -> Inputs {
        Inputs { speed: values.real(V::Speed), torque: values.real(V::TractionTorque), alignment: values.real(V::Alignment) }
    }

    fn rigid_scale() -> ws::RigidState {
        Self::state_scale().fixed_rows::<{ ws::N_RIGID }>(0).into()
    }

    fn state_scale() -> State {
        // Absolute error scales: 1 mm, 10 mm/s, 1 mrad, 10 mrad/s, 0.1 rad/s, 1 m (× rtol).
        // z and φ (elastic contact): 10 µm and 10 µrad, against a Hertz approach of 0.1 mm.
        State::from([1e-3, 1e-2, 1e-3, 1e-2, 1e-1, 1.0, 1e-5, 1e-3, 1e-5, 1e-3])
    }

    /// Whether the model still holds at state `x`; returns the forces there.
    fn check(model: &ws::Wheelset, x: &State, y_limit: f64) -> Result<WheelsetForces, String> {
        Self::check_state(model, x, y_limit)?;
        let (_, f) = model.evaluate(x).ok_or("the contact geometry is undefined")?;
        Self::check_contact(model.params, &f)?;
        Ok(f)
    }

    /// Whether state `x` is inside the model's domain: finite, within limit.y, on the
    /// track and (table contact) inside the constraint contact's range.
    fn check_state(model: &ws::Wheelset, x: &State, y_limit: f64) -> Result<(), String> {
        let params = model.params;
        if !x.iter().all(|v| v.is_finite()) {
            return Err("the state is not finite".into());
        }
        if x[ws::Y].abs() > y_limit {
            return Err(format!("lateral displacement {:.2} mm exceeds limit.y = {:.2} mm", x[ws::Y] * 1e3, y_limit * 1e3));
        }
        if let Track::Layout(track) = &params.track {
            let end = track.range().1;
            if x[ws::S] > end {
                return Err(format!("the wheelset ran past the end of the track file at s = {end:.0} m"));
            }
        }
        let (_, alignment, _) = model.track(x[ws::S]);
        let y_r = x[ws::Y] - alignment;
        if let ContactModel::Table(pc) = &params.contact {
            let (lo, hi) = pc.table.domain();
            if y_r < lo || y_r > hi {
                return Err(format!(
                    "derailment: at y = {:.2} mm relative to the rails the {} flange climbs past its tip (the constraint contact ends at {:.2} mm)",
                    y_r * 1e3,
                    if y_r > 0.0 { "left" } else { "right" },
                    if y_r > 0.0 { hi } else { lo } * 1e3
                ));
            }
        }
        Ok(())
    }

    /// Whether the contact forces `f` are those of wheels on their rails: no contact
    /// beyond a flange tip, and (rigid contact) no wheel lifting off.
    fn check_contact(params: &Params, f: &WheelsetForces) -> Result<(), String> {
        let elastic = matches!(params.contact, ContactModel::Elastic(_));
        if let ContactModel::Elastic(pc) | ContactModel::Table(pc) = &params.contact {
            for (side, w, tip) in [("left", &f.left, pc.flange_tips.0), ("right", &f.right, pc.flange_tips.1)] {
                if let Some(tip) = tip {
                    if w.points > 0 && w.wheel_y < tip + crate::contact::table::TIP_MARGIN {
                        return Err(format!("derailment: the {side} wheel touches beyond its flange tip (flange climb)"));
                    }
                }
            }
        }
        if !elastic {
            for (side, w) in [("left", &f.left), ("right", &f.right)] {
                if !(w.normal > 0.0) {
                    return Err(format!("the {side} wheel lifts off (normal force {:.0} N)", w.normal));
                }
            }
        }
        Ok(())
    }
}

/// Number of values of one wheel's forces in the serialized state.
const WHEEL_FORCE_VALUES: usize = 18;

fn wheel_forces_to_array(w: &WheelForces) -> [f64; WHEEL_FORCE_VALUES] {
    let g = &w.geometry;
    [
        g.radius,
        g.sin_angle,
        g.cos_angle,
        w.penetration,
        w.a,
        w.b,
        w.points as f64,
        w.flange_normal,
        w.wheel_y,
        w.creepage.x,
        w.creepage.y,
        w.creepage.spin,
        w.creep.fx,
        w.creep.fy,
        w.creep.mz,
        w.normal,
        w.lateral,
        w.vertical,
    ]
}

fn wheel_forces_from_array(v: &[f64; WHEEL_FORCE_VALUES]) -> WheelForces {
    use crate::contact::knife_edge::WheelContact;
    use crate::creep::{CreepForce, Creepage};
    WheelForces {
        geometry: WheelContact { radius: v[0], sin_angle: v[1], cos_angle: v[2] },
        penetration: v[3],
        a: v[4],
        b: v[5],
        points: v[6] as usize,
        flange_normal: v[7],
        wheel_y: v[8],
        creepage: Creepage { x: v[9], y: v[10], spin: v[11] },
        creep: CreepForce { fx: v[12], fy: v[13], mz: v[14] },
        normal: v[15],
        lateral: v[16],
        vertical: v[17],
    }
}

/// The integrator in the contact's number of states: six for the rigid contacts,
/// ten (with vertical displacement and roll) for the elastic one.
#[derive(Clone)]
#[allow(clippy::large_enum_variant)] // one per instance, never moved while stepping
enum Integrator {
    Rigid(Implicit<nalgebra::Const<{ ws::N_RIGID }>>),
    Elastic(Implicit<nalgebra::Const<N_STATES>>),
}

impl Integrator {
    fn for_contact(contact: &ContactModel, method: Method, h: f64) -> Self {
        match contact {
            ContactModel::Elastic(_) => Integrator::Elastic(Implicit::new(method, Wheelset::state_scale(), h)),
            _ => Integrator::Rigid(Implicit::new(method, Wheelset::rigid_scale(), h)),
        }
    }

    fn method(&self) -> Method {
        match self {
            Integrator::Rigid(s) => s.method(),
            Integrator::Elastic(s) => s.method(),
        }
    }

    fn inputs_changed(&mut self) {
        match self {
            Integrator::Rigid(s) => s.inputs_changed(),
            Integrator::Elastic(s) => s.inputs_changed(),
        }
    }

    fn forget_jacobian(&mut self) {
        match self {
            Integrator::Rigid(s) => s.forget_jacobian(),
            Integrator::Elastic(s) => s.forget_jacobian(),
        }
    }

    /// Advances the full state x; the rigid integrator works on its first six.
    fn advance(
        &mut self,
        system: &ws::Wheelset,
        x: &mut State,
        time: &mut f64,
        h: f64,
        settings: &Settings,
        check: impl Fn(&State) -> Result<(), String>,
    ) -> Result<(), StepFailure> {
        match self {
            Integrator::Elastic(s) => s.advance(system, x, time, h, settings, check),
            Integrator::Rigid(s) => {
                let mut x6: ws::RigidState = x.fixed_rows::<{ ws::N_RIGID }>(0).into();
                let out = s.advance(&ws::Rigid(system), &mut x6, time, h, settings, |x6| check(&ws::expand(x6)));
                *x = ws::expand(&x6);
                out
            }
        }
    }

    fn write(&self, w: &mut StateWriter) {
        match self {
            Integrator::Rigid(s) => {
                w.bool(false);
                s.write(w)
            }
            Integrator::Elastic(s) => {
                w.bool(true);
                s.write(w)
            }
        }
    }

    fn read(r: &mut StateReader) -> Result<Self, String> {
        Ok(if r.bool()? {
            Integrator::Elastic(Implicit::read(Wheelset::state_scale(), r)?)
        } else {
            Integrator::Rigid(Implicit::read(Wheelset::rigid_scale(), r)?)
        })
    }
}

fn write_wheel(values: &mut Values, vr: &[V; 9], vc: &[V; 6], w: &WheelForces, side: f64) {
    let contact = [w.geometry.sin_angle.asin(), w.penetration, w.a, w.b];
    for (v, x) in vc.iter().zip(contact) {
        values.set_real(*v, x);
    }
    values.put(vc[4].into(), railfmu_fmi::Value::Integer(w.points as i32));
    values.set_real(vc[5], w.flange_normal);
    let yq = if w.vertical != 0.0 { -side * w.lateral / w.vertical } else { 0.0 };
    let entries = [w.normal, w.lateral, w.vertical, w.creep.fx, yq, w.geometry.radius, w.creepage.x, w.creepage.y, w.creepage.spin];
    for (v, x) in vr.iter().zip(entries) {
        values.set_real(*v, x);
    }
}

impl Model for Wheelset {
    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "Wheelset",
            description: "Single railway wheelset on track with a primary suspension to a frame running at the prescribed speed: hunting, stability and curving (conical wheels, knife-edge rails, Kalker creep)",
            version: env!("CARGO_PKG_VERSION"),
            author: "railfmu",
            variables: variables(),
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, tolerance: DEFAULT_TOLERANCE, step_size: 1e-3 },
            documentation: DOCUMENTATION,
            resources: vec![
                ("tangent.csv", include_str!("resources/Wheelset/tangent.csv")),
                ("curve_R1200.csv", include_str!("resources/Wheelset/curve_R1200.csv")),
                ("s_curve.csv", include_str!("resources/Wheelset/s_curve.csv")),
            ],
            capabilities: railfmu_fmi::Capabilities::default(),
        }
    }

    fn new() -> Self {
        Wheelset {
            params: None,
            x: State::zeros(),
            solver: Integrator::Rigid(Implicit::new(Method::TrBdf2, Self::rigid_scale(), 1e-4)),
            last_inputs: Inputs::default(),
            jacobian_speed: 0.0,
            forces: None,
            y_limit: 0.02,
            max_step: 0.01,
            lift_start: [None; 2],
            lift_time: 0.05,
            derived_from: Vec::new(),
        }
    }

    fn initialize(&mut self, ctx: &Context, values: &mut Values) -> Result<(), String> {
        let (params, a, b) = Self::params_from(values, &ctx.resources)?;
        values.set_real(V::ContactA, a);
        values.set_real(V::ContactB, b);
        let kalker = KalkerLinear::new(a, b, params.creep.shear_modulus, params.creep.poisson, 1.0);
        values.set_real(V::F11, kalker.f11);
        values.set_real(V::F22, kalker.f22);
        values.set_real(V::F23, kalker.f23);
        self.y_limit = values.real(V::LimitY);
        self.max_step = values.real(V::MaxStep);
        self.lift_time = values.real(V::LiftTime);
        self.lift_start = [None; 2];
        let mut x = State::zeros();
        x[ws::Y] = values.real(V::InitY);
        x[ws::YAW] = values.real(V::InitYaw);
        x[ws::OMEGA] = values.real(V::Speed) / params.contact.radius();
        if let ContactModel::Elastic(pc) = &params.contact {
            // Start in static equilibrium: each wheel pressed into its rail until the
            // Hertz forces of its contact points carry the static wheel load.
            let wheel_load = 0.5 * (values.real(V::Load) + params.mass * GRAVITY);
            let op = crate::contact::quasi_static::Operating {
                load: wheel_load,
                speed: values.real(V::Speed).max(ws::MIN_ROLLING_SPEED),
                yaw: x[ws::YAW],
                wheel: pc.material,
                rail: pc.material,
            };
            let (pose, _, _) = crate::contact::quasi_static::loaded_pose(&pc.pair, x[ws::Y], &op, &pc.options)
                .ok_or("no static equilibrium of the elastic contact at init.y (beyond the flange?)")?;
            x[ws::Z] = pose.z;
            x[ws::ROLL] = pose.roll;
        }
        let inputs = Self::inputs(values);
        let forces = Self::check(&ws::Wheelset::new(&params, inputs), &x, self.y_limit).map_err(|e| format!("the initial state is not valid: {e}"))?;
        self.x = x;
        let method = Method::parse(values.string(V::SolverMethod))?;
        self.solver = Integrator::for_contact(&params.contact, method, 1e-4);
        self.last_inputs = inputs;
        self.jacobian_speed = inputs.speed;
        self.forces = Some((inputs, x, forces));
        self.params = Some(params);
        self.derived_from = Self::parameter_values(values);
        Ok(())
    }

    fn do_step(&mut self, ctx: &Context, values: &Values, t: f64, h: f64) -> StepOutcome {
        if let Some(discard) = super::exceeds_step_budget(t, h, self.max_step, "solver.max_step", MAX_STEPS_PER_CALL) {
            return discard;
        }
        let params = self.params.as_ref().expect("initialized before stepping");
        let inputs = Self::inputs(values);
        let settings = Settings { rtol: ctx.tolerance.unwrap_or(DEFAULT_TOLERANCE), max_step: self.max_step, min_step: 1e-10 };
        let system = ws::Wheelset::new(params, inputs);
        let mut x = self.x;
        let mut time = t;
        let y_limit = self.y_limit;
        if inputs != self.last_inputs {
            self.solver.inputs_changed();
            self.last_inputs = inputs;
        }
        // Creep damping scales with 1/V: refresh a Jacobian taken at another speed, so
        // that simplified Newton keeps converging in one or two iterations.
        if (inputs.speed - self.jacobian_speed).abs() > 0.05 * self.jacobian_speed.max(1.0) {
            self.solver.forget_jacobian();
            self.jacobian_speed = inputs.speed;
        }
        let last = Cell::new(None);
        let lift = Cell::new(self.lift_start);
        let lift_distance = self.lift_time * inputs.speed.max(ws::MIN_ROLLING_SPEED);
        let outcome = self.solver.advance(&system, &mut x, &mut time, h, &settings, |x: &State| {
            // The contact is checked with the step's last evaluation, at its last Newton
            // iterate (within the Newton tolerance of x): evaluating x again would cost
            // a fifth of the step.
            Self::check_state(&system, x, y_limit)?;
            let (at, f) = match system.take_latest() {
                Some(latest) => latest,
                None => (*x, system.evaluate(x).ok_or("the contact geometry is undefined")?.1),
            };
            Self::check_contact(params, &f)?;
            // A wheel in the air (ECF) is a derailment once it has flown for longer
            // than a wheel takes to bounce back: limit.lift_time.
            let mut starts = lift.get();
            for (k, (side, w)) in [("left", &f.left), ("right", &f.right)].into_iter().enumerate() {
                if w.points > 0 {
                    starts[k] = None;
                } else {
                    let start = *starts[k].get_or_insert(x[ws::S]);
                    if x[ws::S] - start > lift_distance {
                        return Err(format!(
                            "derailment: the {side} wheel has had no contact for more than limit.lift_time = {} s",
                            lift_distance / inputs.speed.max(ws::MIN_ROLLING_SPEED)
                        ));
                    }
                }
            }
            lift.set(starts);
            last.set(Some((at, f)));
            Ok(())
        });
        self.lift_start = lift.get();
        // The last accepted state's evaluation gives the outputs (when it was reached).
        self.forces = if outcome.is_ok() { last.take().map(|(at, f)| (inputs, at, f)) } else { None };
        self.x = x;
        super::step_outcome(outcome, time)
    }

    fn update_outputs(&self, values: &mut Values) {
        let Some(params) = self.params.as_ref() else { return };
        let x = &self.x;
        values.set_real(V::OutY, x[ws::Y]);
        values.set_real(V::OutYaw, x[ws::YAW]);
        values.set_real(V::OutVy, x[ws::VY]);
        values.set_real(V::OutYawRate, x[ws::YAW_RATE]);
        values.set_real(V::OutOmega, x[ws::OMEGA]);
        values.set_real(V::Distance, x[ws::S]);
        // The track at the wheelset, and the wheelset centre: y to the left in the plane
        // of the rails, the axle r0 above it.
        let p = params.track.point(x[ws::S], &mut TrackCursor::default());
        let rail_distance = 2.0 * params.contact.semi_distance();
        let speed = values.real(V::Speed);
        values.set_real(V::TrackS, x[ws::S]);
        values.set_real(V::TrackCurvature, p.curvature);
        values.set_real(V::TrackSuperelevation, p.superelevation);
        values.set_real(V::TrackGrade, p.grade);
        values.set_real(V::BalanceSpeed, curving::balance_speed(p.curvature, p.superelevation, rail_distance));
        values.set_real(V::CantDeficiency, curving::cant_deficiency(speed, p.curvature, p.superelevation, rail_distance));
        let centre = p.position + p.frame.column(1) * x[ws::Y] + p.frame.column(2) * (params.contact.radius() + x[ws::Z]);
        values.set_real(V::PosX, centre.x);
        values.set_real(V::PosY, centre.y);
        values.set_real(V::PosZ, centre.z);
        let inputs = Self::inputs(values);
        // With the step's inputs its evaluation; with others one at the same state, so
        // that an output changes with an input only where it depends on it.
        let forces = match &self.forces {
            Some((i, _, f)) if same_forces(i, &inputs) => Some(*f),
            last => ws::Wheelset::new(params, inputs).evaluate(last.as_ref().map_or(x, |(_, at, _)| at)).map(|(_, f)| f),
        };
        if let Some(f) = forces {
            values.set_real(V::OutRoll, f.contact.sin_roll.asin());
            write_wheel(values, &LEFT, &LEFT_CONTACT, &f.left, 1.0);
            write_wheel(values, &RIGHT, &RIGHT_CONTACT, &f.right, -1.0);
            values.set_real(V::SumY, f.left.lateral + f.right.lateral);
            values.set_real(V::TractionForce, f.left.creep.fx + f.right.creep.fx);
        }
    }

    fn write_state(&self, w: &mut StateWriter) {
        w.bool(self.params.is_some());
        w.f64s(self.x.as_slice());
        self.solver.write(w);
        let i = &self.last_inputs;
        w.f64s(&[i.speed, i.torque, i.alignment, self.jacobian_speed]);
        for s in self.lift_start {
            w.f64(s.unwrap_or(f64::NAN));
        }
        // The forces of the communication point: the outputs are theirs, and the load
        // fixed point that produced them started from the step's earlier evaluations.
        w.bool(self.forces.is_some());
        let (i, at, f) = self.forces.unwrap_or_default();
        w.f64s(&[i.speed, i.torque, i.alignment, f.contact.sin_roll, f.acceleration]);
        w.f64s(at.as_slice());
        for wf in [&f.left, &f.right] {
            w.f64s(&wheel_forces_to_array(wf));
        }
    }

    fn read_state(&mut self, r: &mut StateReader, ctx: &Context, values: &Values) -> Result<(), String> {
        let initialized = r.bool()?;
        let mut x = [0.0; N_STATES];
        r.f64s_into(&mut x)?;
        if !x.iter().all(|v| v.is_finite()) {
            return Err("the FMU state holds a wheelset state that is not finite".into());
        }
        self.x = State::from(x);
        self.solver = Integrator::read(r)?;
        if initialized && Method::parse(values.string(V::SolverMethod)).ok() != Some(self.solver.method()) {
            return Err("the FMU state's integrator is not the one its solver.method names".into());
        }
        let mut i = [0.0; 4];
        r.f64s_into(&mut i)?;
        self.last_inputs = Inputs { speed: i[0], torque: i[1], alignment: i[2] };
        self.jacobian_speed = i[3];
        for k in 0..2 {
            let s = r.f64()?;
            self.lift_start[k] = (!s.is_nan()).then_some(s);
        }
        self.lift_time = values.real(V::LiftTime);
        let has_forces = r.bool()?;
        let mut head = [0.0; 5];
        r.f64s_into(&mut head)?;
        let mut at = [0.0; N_STATES];
        r.f64s_into(&mut at)?;
        let mut wheels = [[0.0; WHEEL_FORCE_VALUES]; 2];
        for wf in wheels.iter_mut() {
            r.f64s_into(wf)?;
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !(finite(&i) && finite(&head) && finite(&at) && wheels.iter().all(|w| finite(w))) {
            return Err("the FMU state holds inputs or forces that are not finite".into());
        }
        self.forces = has_forces.then(|| {
            let inputs = Inputs { speed: head[0], torque: head[1], alignment: head[2] };
            let forces = WheelsetForces {
                left: wheel_forces_from_array(&wheels[0]),
                right: wheel_forces_from_array(&wheels[1]),
                contact: ws::WheelsetContactSummary { sin_roll: head[3] },
                acceleration: head[4],
            };
            (inputs, State::from(at), forces)
        });
        self.y_limit = values.real(V::LimitY);
        self.max_step = values.real(V::MaxStep);
        // Derived parameters are a function of the restored variables (a state taken
        // before initialization may hold parameters that are not valid yet).
        let same = Self::parameter_values(values) == self.derived_from;
        self.params = match (initialized, self.params.take()) {
            (false, _) => None,
            (true, Some(p)) if same => Some(p),
            (true, _) => {
                self.derived_from = Self::parameter_values(values);
                Some(Self::params_from(values, &ctx.resources)?.0)
            }
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declaration_is_consistent() {
        Wheelset::info().validate().unwrap();
        // The enum lists every variable once, in declaration order (validate checks the order).
        assert_eq!(variables().len(), V::SolverMethod as usize + 1);
    }
}
