//! The `RailVehicle` FMU: a full vehicle from a vehicle file (the Manchester benchmark
//! passenger vehicle by default) on the multibody engine [`crate::multibody`]. The
//! adapter only declares the variables and maps them onto the engine.
//!
//! Variables of repeated parts are declared once with their index as a prefix
//! (`wheelset[i].left.N`), for the four wheelsets and two bogies the FMU reports;
//! a vehicle with fewer reports zeros for the others, and a vehicle with more is
//! refused.

use crate::contact::hertz::Material;
use crate::creep::Law;
use crate::multibody::augmented::Augmented;
use crate::multibody::body::{Coords, Role, PITCH, ROLL, S, Y, YAW, Z};
use crate::multibody::criteria::{nadal, prudhomme, SlidingMean};
use crate::multibody::file::{ContactEntry, VehicleFile};
use crate::multibody::setup::{self, Options};
use crate::multibody::statics;
use crate::multibody::{Evaluation, Inputs, Vehicle};
use crate::solver::{Implicit, Method, Settings};
use crate::track::irregularity::Source;
use crate::track::{Layout, Preprocessor, Track, TrackLocal};
use nalgebra::{DVector, Dyn, Vector3};
use railfmu_fmi::{Context, Declarations, DefaultExperiment, Model, ModelInfo, Quantity as Q, StateReader, StateWriter, StepOutcome, Value, Values, Variable};
use std::collections::VecDeque;
use std::path::Path;
use std::sync::Arc;

/// Wheelsets and bogies the FMU declares outputs for.
pub const WHEELSETS: usize = 4;
pub const BOGIES: usize = 2;
/// Joints whose forces the FMU reports.
pub const JOINTS: usize = 4;
/// Relative tolerance when the master sets none.
const DEFAULT_TOLERANCE: f64 = 1e-5;
/// The vehicle file shipped in the resources.
const DEFAULT_VEHICLE: &str = "vehicles/manchester.json";
/// Station spacing of the recorded irregularity inputs [m], and the most samples kept.
const DELAY_SPACING: f64 = 0.05;
const MAX_DELAY_SAMPLES: usize = 8192;
/// Length of a uniform track (the irregularities repeat beyond it) [m].
const UNIFORM_TRACK_LENGTH: f64 = 10_000.0;
/// Window and sample spacing of the EN 14363 sliding mean of Y/Q [m].
const YQ_WINDOW: f64 = 2.0;
const YQ_SPACING: f64 = 0.02;
/// The most internal steps one fmi2DoStep may take before it ends with fmi2Discard.
const MAX_STEPS_PER_CALL: f64 = 1e6;

/// Per-wheel output value references.
#[derive(Clone, Copy, Debug, Default)]
struct WheelRefs {
    n: u32,
    y: u32,
    q: u32,
    fx: u32,
    yq: u32,
    angle: u32,
    r: u32,
    flange_n: u32,
    points: u32,
    cx: u32,
    cy: u32,
    cspin: u32,
    dqq: u32,
    nadal: u32,
    yq_2m: u32,
    rail_dy: u32,
    rail_dz: u32,
}

#[derive(Clone, Copy, Debug, Default)]
struct WheelsetRefs {
    torque: u32,
    y: u32,
    yaw: u32,
    roll: u32,
    omega: u32,
    sum_y: u32,
    prudhomme_limit: u32,
    prudhomme_margin: u32,
    side: [WheelRefs; 2],
}

/// Every value reference of the model.
#[derive(Clone, Debug, Default)]
struct Refs {
    speed: u32,
    pantograph_force: u32,
    irregularity_lateral: u32,
    irregularity_vertical: u32,
    coupler: [u32; 2],
    vehicle_file: u32,
    longitudinal: u32,
    formulation: u32,
    track_file: u32,
    track_radius: u32,
    superelevation: u32,
    irregularities: u32,
    wheel_profile: u32,
    rail_profile: u32,
    inclination: u32,
    gauge: u32,
    flange_back: u32,
    wheel_radius: u32,
    conicity: u32,
    creep_law: u32,
    contact_formulation: u32,
    mu: u32,
    young: u32,
    poisson: u32,
    init_y: u32,
    init_yaw: u32,
    init_s: u32,
    limit_y: u32,
    lift_time: u32,
    max_step: u32,
    method: u32,
    wheelsets: [WheelsetRefs; WHEELSETS],
    nadal_margin: u32,
    prudhomme_margin: u32,
    yq_2m: u32,
    bogie_acc_y: [u32; BOGIES],
    joint_force: [u32; JOINTS],
    carbody_acc_y: [u32; 3],
    carbody_acc_z: [u32; 3],
    carbody_y: u32,
    carbody_z: u32,
    carbody_roll: u32,
    carbody_pitch: u32,
    carbody_yaw: u32,
    base_z: u32,
    base_vz: u32,
    vehicle_s: u32,
    vehicle_speed: u32,
    position: [u32; 3],
    flange_angle: u32,
    wheelset_count: u32,
    /// contact.a, contact.b, creep.f11, f22, f23, f33 of the centred, statically loaded wheelset 1.
    creep_coefficients: [u32; 6],
}

/// The variables and their references, declared once.
fn declare() -> (Vec<Variable>, Refs) {
    let mut d = Declarations::default();
    let mut r = Refs::default();
    let real = |name: String, start: f64| move |vr: u32| Variable::real(vr, name, start);
    r.speed = d.add(|vr| {
        Variable::real(vr, "speed", 30.0).input().quantity(Q::Velocity).min(0.0).max(150.0).describe("Prescribed forward speed of the vehicle along the track")
    });
    for i in 0..WHEELSETS {
        r.wheelsets[i].torque = d.add(|vr| {
            Variable::real(vr, format!("traction_torque[{}]", i + 1), 0.0)
                .input()
                .quantity(Q::Torque)
                .min(-1e6)
                .max(1e6)
                .describe("Traction (positive) or braking torque on the axle of the wheelset")
        });
    }
    r.pantograph_force = d.add(|vr| {
        Variable::real(vr, "pantograph.force", 0.0)
            .input()
            .quantity(Q::Force)
            .min(-1e5)
            .max(1e5)
            .describe("Force of the pantograph on its base, pressing the roof down (the PantographCatenary FMU's pantograph.base_force)")
    });
    r.irregularity_lateral = d.add(|vr| Variable::real(vr, "track.irregularity.lateral", 0.0).input().quantity(Q::Length).min(-0.1).max(0.1).describe("Lateral alignment of the track at the leading wheelset, positive to the left; every other wheelset meets it when it reaches the same station (added to track.irregularities)"));
    r.irregularity_vertical = d.add(|vr| {
        Variable::real(vr, "track.irregularity.vertical", 0.0)
            .input()
            .quantity(Q::Length)
            .min(-0.1)
            .max(0.1)
            .describe("Vertical alignment of the track at the leading wheelset, positive upwards, delayed to the others as the lateral one")
    });
    for (k, end) in ["front", "rear"].into_iter().enumerate() {
        r.coupler[k] = d.add(|vr| {
            Variable::real(vr, format!("coupler.{end}.force"), 0.0)
                .input()
                .quantity(Q::Force)
                .min(-2e6)
                .max(2e6)
                .describe("Longitudinal force of the coupler on the carbody, positive forwards (with longitudinal = free)")
        });
    }
    for i in 0..WHEELSETS {
        for (k, side) in ["left", "right"].into_iter().enumerate() {
            r.wheelsets[i].side[k].rail_dy = d.add(|vr| {
                Variable::real(vr, format!("wheelset[{}].{side}.rail.dy", i + 1), 0.0)
                    .input()
                    .quantity(Q::Length)
                    .min(-0.1)
                    .max(0.1)
                    .describe("Lateral displacement of the rail under the wheel from an external track model, positive to the left")
            });
            r.wheelsets[i].side[k].rail_dz = d.add(|vr| {
                Variable::real(vr, format!("wheelset[{}].{side}.rail.dz", i + 1), 0.0)
                    .input()
                    .quantity(Q::Length)
                    .min(-0.1)
                    .max(0.1)
                    .describe("Vertical displacement of the rail under the wheel from an external track model, positive upwards")
            });
        }
    }
    let text = |name: &'static str, start: &'static str, doc: &'static str| move |vr: u32| Variable::string(vr, name, start).parameter().describe(doc);
    let par = |name: &'static str, start: f64, q: Q, doc: &'static str| move |vr: u32| Variable::real(vr, name, start).parameter().quantity(q).describe(doc);
    r.vehicle_file = d.add(text("vehicle.file", DEFAULT_VEHICLE, "Vehicle file (JSON): an absolute path or a file in the FMU's resources (vehicles/manchester.json, the Manchester benchmark vehicle 1; vehicles/two_axle_wagon.json)"));
    r.longitudinal = d.add(text("longitudinal", "prescribed", "Forward motion: prescribed (every body at the input speed) or free (every body's arc length a degree of freedom, driven by traction_torque through the creep forces, against running resistance, grade and the couplers; speed is then the initial speed)"));
    r.formulation = d.add(text("formulation", "embedding", "Equations of motion: embedding (trajectory coordinates less those the contact constraints fix, Shabana 6.4) or augmented (absolute coordinates with Euler parameters, the prescribed motion and the contact as constraints with Lagrange multipliers and Baumgarte stabilisation, the saddle-point system solved by its Schur complement on the multipliers; with longitudinal = free each body's station is the foot of its centre of gravity on the track)"));
    r.track_file = d.add(text("track.file", "", "Track layout file (CSV s,curvature,superelevation,grade): an absolute path or a file in the FMU's resources; when set, track.radius and track.superelevation are ignored"));
    r.track_radius = d.add(par("track.radius", 0.0, Q::Length, "Curve radius, positive for a left-hand curve; 0 is tangent track"));
    r.superelevation = d.add(|vr| par("track.superelevation", 0.0, Q::Length, "Height of the right rail over the left rail")(vr).min(-0.3).max(0.3));
    r.irregularities = d.add(text("track.irregularities", "", "Track irregularities: a CSV file s,alignment,vertical,cross_level,gauge (absolute or in the resources), or a spectrum FRA1..FRA6, ERRI-low, ERRI-high with options :seed=N:lmin=L:lmax=L:runin=L [m] (a synthetic record fades in over runin, default 50 m, from the leading wheelset's start); alignment, vertical and cross level act on the wheelsets"));
    r.wheel_profile = d.add(text(
        "wheel.profile",
        "",
        "Wheel profile: empty for the vehicle file's, 'conical' (cones of wheel.conicity on knife-edge rails), a built-in profile (S1002) or a profile file",
    ));
    r.rail_profile = d.add(text("rail.profile", "", "Rail profile: empty for the vehicle file's, a built-in profile (UIC60) or a profile file"));
    r.inclination =
        d.add(|vr| par("rail.inclination", -1.0, Q::Ratio, "Rail inclination as a slope (0.025 = 1:40); -1 takes the vehicle file's")(vr).min(-1.0).max(0.1));
    r.gauge = d.add(|vr| par("track.gauge", -1.0, Q::Length, "Track gauge; -1 takes the vehicle file's")(vr).min(-1.0).max(2.0));
    r.flange_back =
        d.add(|vr| par("wheelset.flange_back", -1.0, Q::Length, "Distance between the flange backs; -1 takes the vehicle file's")(vr).min(-1.0).max(2.0));
    r.wheel_radius = d.add(|vr| par("wheel.radius", -1.0, Q::Length, "Nominal rolling radius; -1 takes the vehicle file's")(vr).min(-1.0).max(1.5));
    r.conicity = d.add(|vr| par("wheel.conicity", 0.05, Q::Ratio, "Conicity of conical wheels (wheel.profile = conical)")(vr).min(0.0).max(1.0));
    r.contact_formulation = d.add(text("contact.formulation", "CCF", "Wheel/rail contact of real profiles: CCF (constraint: the contact table over y, z and roll of each wheelset fixed by it), ECF (elastic: z and roll free, Hertz penetration of every contact point with Hunt-Crossley damping, separation allowed; the ECF table over y and roll, the online search beyond it) or ECF-online (elastic, always the online search)"));
    r.creep_law = d.add(text("creep.law", "polach", "Creep force law: linear (Kalker), she (Shen-Hedrick-Elkins), polach, fastsim"));
    r.mu = d.add(|vr| par("friction.mu", 0.36, Q::Ratio, "Coefficient of friction")(vr).min(0.0).max(2.0));
    r.young = d.add(|vr| par("material.E", 2.1e11, Q::Pressure, "Young's modulus of wheel and rail steel")(vr).min(1e9).max(1e13));
    r.poisson = d.add(|vr| par("material.nu", 0.28, Q::Ratio, "Poisson's ratio of wheel and rail steel")(vr).min(0.0).max(0.5));
    r.init_y =
        d.add(|vr| par("init.y", 0.0, Q::Length, "Initial lateral displacement of every wheelset and bogie (a disturbed start)")(vr).min(-0.02).max(0.02));
    r.init_yaw = d.add(|vr| par("init.yaw", 0.0, Q::Angle, "Initial yaw of every wheelset")(vr).min(-0.05).max(0.05));
    r.init_s = d.add(|vr| par("init.s", 20.0, Q::Length, "Initial station of the vehicle's reference point along the track")(vr).min(0.0).max(1e7));
    r.limit_y = d.add(|vr| {
        par(
            "limit.y",
            0.015,
            Q::Length,
            "Half range of the contact table in lateral displacement; beyond it the flange climbs and the step ends with fmi2Discard",
        )(vr)
        .min(0.002)
        .max(0.05)
    });
    r.lift_time = d.add(|vr| {
        par(
            "limit.lift_time",
            0.05,
            Q::Time,
            "A wheel whose normal force stays non-positive (lifting) for longer than this ends the step with fmi2Discard (derailment)",
        )(vr)
        .min(1e-4)
        .max(10.0)
    });
    r.max_step = d.add(|vr| par("solver.max_step", 0.01, Q::Time, "Largest internal integration step")(vr).min(1e-6).max(1.0));
    r.method = d.add(text("solver.method", "BDF2", "Implicit integrator: BDF2 (variable-step, one implicit stage per step: one evaluation of the equations per step once Newton's rate is known) or TR-BDF2 (two stages per step, L-stable)"));
    let calc = |name: &'static str, q: Q, doc: &'static str| move |vr: u32| Variable::real(vr, name, 0.0).calculated_parameter().quantity(q).describe(doc);
    r.flange_angle = d.add(calc(
        "derailment.flange_angle",
        Q::Angle,
        "Flange angle of the wheel profile on its rail (largest contact angle of the contact table), for Nadal's limit",
    ));
    for (k, (name, q, doc)) in [
        ("contact.a", Q::Length, "Contact ellipse semi-axis along the rolling direction of the centred wheelset 1 under its static load"),
        ("contact.b", Q::Length, "Contact ellipse semi-axis across the rolling direction, as contact.a"),
        ("creep.f11", Q::CreepCoefficient, "Kalker's longitudinal creep coefficient G a b C11 of that ellipse"),
        ("creep.f22", Q::CreepCoefficient, "Kalker's lateral creep coefficient G a b C22"),
        ("creep.f23", Q::CreepMomentCoefficient, "Kalker's lateral/spin creep coefficient G (ab)^1.5 C23"),
        ("creep.f33", Q::CreepMomentCoefficient, "Kalker's spin creep coefficient G (ab)^2 C33 [N m^2]"),
    ]
    .into_iter()
    .enumerate()
    {
        r.creep_coefficients[k] = d.add(calc(name, q, doc));
    }
    r.wheelset_count = d.add(|vr| {
        Variable::integer(vr, "vehicle.wheelsets", 0)
            .calculated_parameter()
            .describe("Number of wheelsets of the vehicle (outputs of further wheelsets stay zero)")
    });
    for i in 0..WHEELSETS {
        let n = i + 1;
        let deps = [
            r.speed,
            r.wheelsets[i].torque,
            r.irregularity_lateral,
            r.irregularity_vertical,
            r.wheelsets[i].side[0].rail_dy,
            r.wheelsets[i].side[0].rail_dz,
            r.wheelsets[i].side[1].rail_dy,
            r.wheelsets[i].side[1].rail_dz,
        ];
        let state =
            |name: String, q: Q, doc: &'static str| move |vr: u32| Variable::real(vr, name, 0.0).output().quantity(q).describe(doc).depends_on::<u32>(&[]);
        let w = &mut r.wheelsets[i];
        w.y = d.add(state(format!("wheelset[{n}].y"), Q::Length, "Lateral displacement relative to the track centreline, positive to the left"));
        w.yaw = d.add(state(format!("wheelset[{n}].yaw"), Q::Angle, "Yaw angle relative to the track (the angle of attack)"));
        w.roll = d.add(|vr| {
            Variable::real(vr, format!("wheelset[{n}].roll"), 0.0)
                .output()
                .quantity(Q::Angle)
                .describe("Roll angle relative to the track plane, positive left side up")
                .depends_on(&deps)
        });
        w.omega = d.add(state(format!("wheelset[{n}].omega"), Q::AngularVelocity, "Angular velocity of the wheels about the axle (for a traction model)"));
        let out = |name: String, q: Q, doc: &'static str| move |vr: u32| Variable::real(vr, name, 0.0).output().quantity(q).describe(doc).depends_on(&deps);
        w.sum_y =
            d.add(out(format!("wheelset[{n}].sumY"), Q::Force, "Sum of the lateral rail forces on the wheelset (the track-shifting force, opposite sign)"));
        w.prudhomme_limit = d.add(calc_owned(
            format!("wheelset[{n}].prudhomme_limit"),
            Q::Force,
            "Prud'homme's limit of the track-shifting force, 10 kN + P0/3 with P0 the static axle load",
        ));
        w.prudhomme_margin = d.add(out(format!("wheelset[{n}].prudhomme_margin"), Q::Force, "Prud'homme's limit minus |sumY|"));
        for (k, side) in ["left", "right"].into_iter().enumerate() {
            let name = |s: &str| format!("wheelset[{n}].{side}.{s}");
            let wr = &mut w.side[k];
            wr.n = d.add(out(name("N"), Q::Force, "Normal force of the rail on the wheel"));
            wr.y = d.add(out(name("Y"), Q::Force, "Lateral force of the rail on the wheel, track frame, positive to the left"));
            wr.q = d.add(out(name("Q"), Q::Force, "Vertical force of the rail on the wheel, track frame, positive upwards (wheel load)"));
            wr.fx = d.add(out(name("Fx"), Q::Force, "Longitudinal creep force of the rail on the wheel, positive forwards"));
            wr.yq = d.add(out(name("YQ"), Q::Ratio, "Derailment quotient Y/Q, positive when the wheel pushes its rail outwards"));
            wr.angle =
                d.add(out(name("contact_angle"), Q::Angle, "Contact angle, positive when the normal force on the wheel points towards the track centre"));
            wr.r = d.add(out(name("r"), Q::Length, "Rolling radius at the contact point"));
            wr.flange_n = d.add(out(
                name("flange.N"),
                Q::Force,
                "Normal force of a second (flange) contact point (zero with the constraint contact, which keeps one point per wheel)",
            ));
            wr.points = d.add(|vr| {
                Variable::integer(vr, name("points"), 1).output().describe("Number of contact points of the wheel within 0.1 mm of touching").depends_on(&deps)
            });
            wr.cx = d.add(out(name("creepage.x"), Q::Ratio, "Longitudinal creepage"));
            wr.cy = d.add(out(name("creepage.y"), Q::Ratio, "Lateral creepage"));
            wr.cspin = d.add(out(name("creepage.spin"), Q::Spin, "Spin creepage"));
            wr.dqq = d.add(out(name("dQQ"), Q::Ratio, "Wheel unloading (Q0 - Q)/Q0, Q0 the static wheel load"));
            wr.nadal = d.add(out(name("nadal_limit"), Q::Ratio, "Nadal's limit (tan d - mu)/(1 + mu tan d) at the current contact angle d"));
            wr.yq_2m = d.add(|vr| {
                Variable::real(vr, name("YQ_2m"), 0.0)
                    .output()
                    .quantity(Q::Ratio)
                    .describe("Y/Q as its sliding mean over the last 2 m travelled (EN 14363)")
                    .depends_on::<u32>(&[])
            });
        }
    }
    let all_inputs: Vec<u32> = d.variables().iter().filter(|v| v.causality == railfmu_fmi::Causality::Input).map(|v| v.value_reference).collect();
    let contact_inputs: Vec<u32> = all_inputs.iter().copied().filter(|&v| v != r.pantograph_force).collect();
    r.nadal_margin = d.add(|vr| {
        Variable::real(vr, "derailment.nadal_margin", 0.0)
            .output()
            .quantity(Q::Ratio)
            .describe("Smallest margin of any wheel to Nadal's limit at the flange angle, limit - Y/Q (negative: flange climb possible)")
            .depends_on(&contact_inputs)
    });
    r.yq_2m = d.add(|vr| {
        Variable::real(vr, "derailment.YQ_2m", 0.0)
            .output()
            .quantity(Q::Ratio)
            .describe("Largest 2 m sliding mean of Y/Q of any wheel (EN 14363: at most 0.8 on curves of radius 250 m and more)")
            .depends_on::<u32>(&[])
    });
    r.prudhomme_margin = d.add(|vr| {
        Variable::real(vr, "derailment.prudhomme_margin", 0.0)
            .output()
            .quantity(Q::Force)
            .describe("Smallest margin of any wheelset to Prud'homme's limit")
            .depends_on(&contact_inputs)
    });
    for j in 0..BOGIES {
        r.bogie_acc_y[j] = d.add(|vr| {
            Variable::real(vr, format!("bogie[{}].acc_y", j + 1), 0.0)
                .output()
                .quantity(Q::Acceleration)
                .describe("Lateral acceleration of the bogie frame's centre of gravity in the track frame (the instability criterion)")
                .depends_on(&all_inputs)
        });
    }
    for k in 0..JOINTS {
        r.joint_force[k] = d.add(|vr| {
            Variable::real(vr, format!("joint[{}].force", k + 1), 0.0)
                .output()
                .quantity(Q::Force)
                .describe(
                    "Force in the vehicle file's joint (a traction rod), tension positive; formulation = augmented (zero where the vehicle has fewer joints)",
                )
                .depends_on(&all_inputs)
        });
    }
    for (k, place) in ["front", "centre", "rear"].into_iter().enumerate() {
        r.carbody_acc_y[k] = d.add(|vr| {
            Variable::real(vr, format!("carbody.acc_y.{place}"), 0.0)
                .output()
                .quantity(Q::Acceleration)
                .describe("Lateral acceleration of the carbody floor (over the front bogie, at the centre, over the rear bogie) in the track frame")
                .depends_on(&all_inputs)
        });
        r.carbody_acc_z[k] = d.add(|vr| {
            Variable::real(vr, format!("carbody.acc_z.{place}"), 0.0)
                .output()
                .quantity(Q::Acceleration)
                .describe("Vertical acceleration of the carbody floor in the track frame")
                .depends_on(&all_inputs)
        });
    }
    let state =
        |name: &'static str, q: Q, doc: &'static str| move |vr: u32| Variable::real(vr, name, 0.0).output().quantity(q).describe(doc).depends_on::<u32>(&[]);
    r.carbody_y = d.add(state("carbody.y", Q::Length, "Lateral displacement of the carbody's centre of gravity relative to the track"));
    r.carbody_z = d.add(state("carbody.z", Q::Length, "Vertical displacement of the carbody's centre of gravity from its static position"));
    r.carbody_roll = d.add(state("carbody.roll", Q::Angle, "Roll of the carbody relative to the track"));
    r.carbody_pitch = d.add(state("carbody.pitch", Q::Angle, "Pitch of the carbody relative to the track"));
    r.carbody_yaw = d.add(state("carbody.yaw", Q::Angle, "Yaw of the carbody relative to the track"));
    r.base_z = d.add(state(
        "pantograph.base_z",
        Q::Length,
        "Vertical displacement of the pantograph base on the roof from its static position, track frame (for the PantographCatenary FMU)",
    ));
    r.base_vz = d.add(|vr| {
        Variable::real(vr, "pantograph.base_vz", 0.0)
            .output()
            .quantity(Q::Velocity)
            .describe("Vertical velocity of the pantograph base, track frame")
            .depends_on(&[r.speed])
    });
    r.vehicle_s = d.add(state("vehicle.s", Q::Length, "Station of the vehicle's reference point along the track"));
    r.vehicle_speed =
        d.add(|vr| Variable::real(vr, "vehicle.speed", 0.0).output().quantity(Q::Velocity).describe("Forward speed of the vehicle").depends_on(&[r.speed]));
    for (k, c) in ["x", "y", "z"].into_iter().enumerate() {
        r.position[k] = d.add(|vr| {
            real(format!("vehicle.position.{c}"), 0.0)(vr)
                .output()
                .quantity(Q::Length)
                .describe("Global position of the carbody's centre of gravity (origin at s = 0, x along the initial track direction, z up)")
                .depends_on::<u32>(&[])
        });
    }
    (d.into_variables(), r)
}

fn calc_owned(name: String, q: Q, doc: &'static str) -> impl FnOnce(u32) -> Variable {
    move |vr: u32| Variable::real(vr, name, 0.0).calculated_parameter().quantity(q).describe(doc)
}

/// Irregularity inputs recorded along the track at the leading wheelset, so that each
/// following wheelset meets them at the same station.
#[derive(Clone, Debug, Default)]
struct DelayLine {
    samples: VecDeque<[f64; 3]>,
}

impl DelayLine {
    fn record(&mut self, s: f64, lateral: f64, vertical: f64, keep: f64) {
        match self.samples.back() {
            Some(last) if s - last[0] < DELAY_SPACING => {}
            _ => self.samples.push_back([s, lateral, vertical]),
        }
        while self.samples.len() > MAX_DELAY_SAMPLES || self.samples.front().is_some_and(|f| f[0] < s - keep) && self.samples.len() > 2 {
            self.samples.pop_front();
        }
    }

    /// The recorded (lateral, vertical) at station s, linear between samples; zero
    /// before the first.
    fn at(&self, s: f64) -> (f64, f64) {
        let i = self.samples.partition_point(|p| p[0] <= s);
        match (i.checked_sub(1).and_then(|k| self.samples.get(k)), self.samples.get(i)) {
            (Some(a), Some(b)) => {
                let t = (s - a[0]) / (b[0] - a[0]);
                (a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]))
            }
            (Some(a), None) => (a[1], a[2]),
            _ => (0.0, 0.0),
        }
    }
}

/// What the FMU derives from its parameters at initialization.
#[derive(Clone)]
struct Derived {
    vehicle: Vehicle,
    /// The forward motion free (else prescribed).
    free: bool,
    /// The augmented formulation, when chosen (else the embedding).
    augmented: Option<Augmented>,
    /// Static wheel loads Q0 (left, right) and axle loads of each wheelset [N].
    static_loads: Vec<[f64; 2]>,
    flange_angle: f64,
    /// Ellipse (a, b) of the centred wheelset 1 under its static load and Kalker's coefficients.
    ellipse: (f64, f64),
    kalker: crate::creep::KalkerLinear,
    limit_y: f64,
    lift_time: f64,
    max_step: f64,
    method: Method,
    /// The wheelset leading in the direction of travel.
    leading: usize,
    /// The parameter values it was derived from.
    from: Vec<Value>,
}

impl Derived {
    /// The equations' evaluation in the chosen formulation.
    fn evaluate(&self, x: &DVector<f64>, inputs: &Inputs) -> Result<Evaluation, String> {
        match &self.augmented {
            Some(a) => a.evaluate(&self.vehicle, x, inputs),
            None => self.vehicle.evaluate(x, inputs),
        }
    }

    /// The station of the vehicle's reference point.
    fn station(&self, x: &DVector<f64>) -> f64 {
        match &self.augmented {
            Some(_) => x[x.len() - 1],
            None => self.vehicle.station(x),
        }
    }

    fn state_len(&self) -> usize {
        match &self.augmented {
            Some(_) => Augmented::len(&self.vehicle),
            None => 2 * self.vehicle.n_free() + 1,
        }
    }

    /// Absolute error scales of the state (× rtol).
    fn scale(&self) -> DVector<f64> {
        let v = &self.vehicle;
        if self.augmented.is_some() {
            return Augmented::scale(v);
        }
        let n = v.n_free();
        // 0.1 mm and 0.1 mrad, 10 mm/s and 10 mrad/s (× rtol); the station 1 m.
        let mut s = DVector::from_element(2 * n + 1, 1e-4);
        for k in n..2 * n {
            s[k] = 1e-2;
        }
        s[2 * n] = 1.0;
        for (b, body) in v.bodies.iter().enumerate() {
            if let (Role::Wheelset, crate::multibody::Coordinate::Free(k)) = (body.role, v.coordinates(b)[PITCH]) {
                // The spin angle grows without bound and acts on nothing: a loose scale.
                s[k] = 1e3;
                s[n + k] = 1.0;
            }
        }
        s
    }
}

/// The equations as the integrator sees them, in the chosen formulation. The latest
/// evaluation is kept: the one at the last Newton iterate of a step serves the step's
/// check and the outputs, within the Newton tolerance of the accepted state, which
/// saves an evaluation per step.
struct System<'a> {
    derived: &'a Derived,
    inputs: &'a Inputs,
    latest: std::cell::RefCell<Option<(DVector<f64>, Evaluation)>>,
}

impl crate::solver::OdeSystem<Dyn> for System<'_> {
    fn rhs(&self, x: &DVector<f64>) -> DVector<f64> {
        match self.derived.evaluate(x, self.inputs) {
            Ok(e) => {
                let dx = e.dx.clone();
                *self.latest.borrow_mut() = Some((x.clone(), e));
                dx
            }
            Err(_) => {
                *self.latest.borrow_mut() = None;
                DVector::from_element(x.len(), f64::NAN)
            }
        }
    }

    fn second_order(&self) -> Option<usize> {
        self.derived.augmented.is_none().then(|| self.derived.vehicle.n_free())
    }
}

/// The RailVehicle FMU.
#[derive(Clone)]
pub struct RailVehicle {
    refs: Refs,
    derived: Option<Derived>,
    x: DVector<f64>,
    solver: Option<Implicit<Dyn>>,
    last_inputs: Inputs,
    jacobian_speed: f64,
    delay: DelayLine,
    /// The EN 14363 sliding mean of Y/Q of each wheel (left, right per wheelset).
    yq_means: Vec<SlidingMean>,
    /// Station at which each wheel began to lift, while it lifts.
    lift_start: Vec<Option<f64>>,
    /// The evaluation at `x` for these inputs (derived: the check of the last accepted
    /// state made it, and the outputs need the same).
    /// The evaluation the outputs come from, with its inputs and the state it was made
    /// at (the last Newton iterate of the step: serialized, so that a restored state
    /// reports the same outputs bit for bit).
    last: Option<(Inputs, DVector<f64>, Evaluation)>,
}

impl RailVehicle {
    /// The integrator's work so far (for benchmarks and diagnostics).
    pub fn solver_statistics(&self) -> Option<crate::solver::Statistics> {
        self.solver.as_ref().map(|s| s.statistics())
    }

    fn parameter_values(values: &Values) -> Vec<Value> {
        declare().0.iter().filter(|v| v.causality == railfmu_fmi::Causality::Parameter).filter_map(|v| values.get(v.value_reference).cloned()).collect()
    }

    fn track(&self, values: &Values, resources: &Path, rail_distance: f64) -> Result<Track, String> {
        let r = &self.refs;
        let file = values.string(r.track_file).trim();
        if file.is_empty() {
            let radius = values.real(r.track_radius);
            let h = values.real(r.superelevation);
            if radius != 0.0 && radius.abs() < 10.0 {
                return Err(format!("track.radius {radius} m is below 10 m (use 0 for tangent track)"));
            }
            return Ok(Track::Uniform(TrackLocal::uniform(if radius == 0.0 { 0.0 } else { 1.0 / radius }, h, rail_distance)));
        }
        let path = super::resolve_resource(resources, file);
        let layout = Layout::read(&path).map_err(|e| format!("track.file: {e}"))?;
        let length = layout.end() + 10_000.0;
        let track = Preprocessor::new(layout, rail_distance, length, 0.5).map_err(|e| format!("track.file {}: {e}", path.display()))?;
        Ok(Track::Layout(Arc::new(track)))
    }

    fn derive(&self, values: &Values, resources: &Path) -> Result<Derived, String> {
        let r = &self.refs;
        let name = values.string(r.vehicle_file).trim().to_string();
        let path = super::resolve_resource(resources, if name.is_empty() { DEFAULT_VEHICLE } else { &name });
        let file = VehicleFile::read(&path).map_err(|e| format!("vehicle.file: {e}"))?;
        let mut c: ContactEntry = file.contact.clone();
        let text = |v: u32| values.string(v).trim().to_string();
        if !text(r.wheel_profile).is_empty() {
            c.wheel = text(r.wheel_profile);
        }
        if !text(r.rail_profile).is_empty() {
            c.rail = text(r.rail_profile);
        }
        for (v, slot) in [(r.inclination, &mut c.inclination), (r.gauge, &mut c.gauge), (r.flange_back, &mut c.flange_back), (r.wheel_radius, &mut c.radius)] {
            let x = values.real(v);
            if x != -1.0 {
                *slot = x;
            }
        }
        c.conicity = values.real(r.conicity);
        let rail_distance = 1.5;
        let track = self.track(values, resources, rail_distance)?;
        let length = match &track {
            Track::Layout(t) => t.range().1,
            Track::Uniform(_) => UNIFORM_TRACK_LENGTH,
        };
        let irregularities = Source::parse(values.string(r.irregularities))?;
        let options = Options {
            contact: Some(c),
            law: Law::parse(values.string(r.creep_law)).map_err(|e| format!("creep.law: {e}"))?,
            formulation: values.string(r.contact_formulation).to_string(),
            mu: values.real(r.mu),
            material: Material { young: values.real(r.young), poisson: values.real(r.poisson) },
            limit_y: values.real(r.limit_y),
            track,
            rail_distance,
            ..Options::default()
        };
        let base = path.parent().unwrap_or(resources);
        let mut vehicle = setup::build(&file, base, &options).map_err(|e| format!("vehicle.file {}: {e}", path.display()))?;
        if irregularities != Source::None {
            // A synthetic record's run-in begins where the leading wheelset starts.
            let lead = vehicle.wheelsets.iter().map(|w| vehicle.bodies[w.body].x).fold(f64::NEG_INFINITY, f64::max);
            let record = irregularities.load(Some(resources), length, values.real(r.init_s) + lead).map_err(|e| format!("track.irregularities: {e}"))?;
            let record = Some(Arc::new(record));
            for w in &mut vehicle.wheelsets {
                w.irregularities = record.clone();
            }
        }
        if vehicle.wheelsets.len() > WHEELSETS {
            return Err(format!("vehicle.file {}: {} wheelsets, the RailVehicle FMU reports at most {WHEELSETS}", path.display(), vehicle.wheelsets.len()));
        }
        let e = statics::at_rest_on_tangent(&mut vehicle)?;
        let free = match values.string(r.longitudinal).trim() {
            "prescribed" => false,
            "free" => true,
            other => return Err(format!("longitudinal: '{other}' is neither 'prescribed' nor 'free'")),
        };
        let static_loads = e.contacts.iter().map(|c| [c.left.vertical, c.right.vertical]).collect();
        let first = &vehicle.wheelsets[0];
        let flange_angle = first.flange_angle();
        let normal = e.contacts[0].left.normal;
        let ellipse = first.centred_ellipse(normal).ok_or("no contact of the centred wheelset")?;
        let kalker = crate::creep::KalkerLinear::new(ellipse.0, ellipse.1, first.creep.shear_modulus, first.creep.poisson, 1.0);
        let leading = (0..vehicle.wheelsets.len())
            .max_by(|&a, &b| vehicle.bodies[vehicle.wheelsets[a].body].x.total_cmp(&vehicle.bodies[vehicle.wheelsets[b].body].x))
            .unwrap_or(0);
        if vehicle.joints.len() > JOINTS {
            return Err(format!("vehicle.file {}: {} joints, the RailVehicle FMU reports at most {JOINTS}", path.display(), vehicle.joints.len()));
        }
        let augmented = match values.string(r.formulation).trim() {
            "embedding" if !vehicle.joints.is_empty() => {
                return Err(format!(
                    "vehicle.file {}: the joint '{}' is a constraint that the embedding's trajectory coordinates cannot express: formulation = augmented",
                    path.display(),
                    vehicle.joints[0].name
                ))
            }
            "embedding" => None,
            "augmented" => Some(Augmented),
            other => return Err(format!("formulation: '{other}' is neither 'embedding' nor 'augmented'")),
        };
        Ok(Derived {
            vehicle,
            free,
            augmented,
            static_loads,
            flange_angle,
            ellipse,
            kalker,
            limit_y: values.real(r.limit_y),
            lift_time: values.real(r.lift_time),
            max_step: values.real(r.max_step),
            method: Method::parse(values.string(r.method))?,
            leading,
            from: Self::parameter_values(values),
        })
    }

    /// The inputs of the equations: the torques, the pantograph force, and the rails'
    /// offsets under each wheelset (the delayed irregularity inputs and the external
    /// track model's rail displacements).
    fn inputs(&self, values: &Values, d: &Derived, x: &DVector<f64>) -> Inputs {
        let r = &self.refs;
        let v = &d.vehicle;
        let station = d.station(x);
        let mut inputs = Inputs::rolling(values.real(r.speed), v.wheelsets.len());
        inputs.pantograph_force = values.real(r.pantograph_force);
        inputs.couplers = values.real(r.coupler[0]) + values.real(r.coupler[1]);
        for (k, w) in v.wheelsets.iter().enumerate() {
            let wr = &r.wheelsets[k];
            inputs.torques[k] = values.real(wr.torque);
            let (lateral, vertical) = if k == d.leading {
                (values.real(r.irregularity_lateral), values.real(r.irregularity_vertical))
            } else {
                self.delay.at(station + v.bodies[w.body].x)
            };
            let [l, rr] = wr.side;
            let (dy, dzl, dzr) = (0.5 * (values.real(l.rail_dy) + values.real(rr.rail_dy)), values.real(l.rail_dz), values.real(rr.rail_dz));
            // Rails on the left raised by dz_L, on the right by dz_R: the track rolls by
            // (dz_L − dz_R)/G about its centreline.
            inputs.rails[k] = [lateral + dy, vertical + 0.5 * (dzl + dzr), (dzl - dzr) / w.rail_distance];
        }
        inputs
    }
}

impl Model for RailVehicle {
    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "RailVehicle",
            description: "Full railway vehicle (carbody, bogies, wheelsets, suspensions from a vehicle file; Manchester benchmark vehicle 1 by default) on real wheel/rail profiles, in trajectory coordinates by the embedding technique (Shabana)",
            version: env!("CARGO_PKG_VERSION"),
            author: "railfmu",
            variables: declare().0,
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, tolerance: DEFAULT_TOLERANCE, step_size: 1e-3 },
            documentation: include_str!("rail_vehicle.html"),
            resources: vec![
                ("vehicles/manchester.json", include_str!("resources/RailVehicle/vehicles/manchester.json")),
                ("vehicles/two_axle_wagon.json", include_str!("resources/RailVehicle/vehicles/two_axle_wagon.json")),
                ("tangent.csv", include_str!("resources/Wheelset/tangent.csv")),
                ("curve_R1200.csv", include_str!("resources/Wheelset/curve_R1200.csv")),
                ("s_curve.csv", include_str!("resources/Wheelset/s_curve.csv")),
            ],
            capabilities: railfmu_fmi::Capabilities::default(),
        }
    }

    fn new() -> Self {
        RailVehicle {
            refs: declare().1,
            derived: None,
            x: DVector::zeros(0),
            solver: None,
            last_inputs: Inputs::default(),
            jacobian_speed: 0.0,
            delay: DelayLine::default(),
            yq_means: vec![],
            lift_start: vec![],
            last: None,
        }
    }

    fn initialize(&mut self, ctx: &Context, values: &mut Values) -> Result<(), String> {
        let d = match self.derived.take() {
            Some(d) if d.from == Self::parameter_values(values) => d,
            _ => self.derive(values, &ctx.resources)?,
        };
        let r = &self.refs;
        values.set_real(r.flange_angle, d.flange_angle);
        let k = &d.kalker;
        for (vr, x) in r.creep_coefficients.iter().zip([d.ellipse.0, d.ellipse.1, k.f11, k.f22, k.f23, k.f33]) {
            values.set_real(*vr, x);
        }
        values.put(r.wheelset_count, Value::Integer(d.vehicle.wheelsets.len() as i32));
        for (k, q) in d.static_loads.iter().enumerate() {
            values.set_real(r.wheelsets[k].prudhomme_limit, prudhomme(q[0] + q[1]));
        }
        let speed = values.real(r.speed);
        let station = values.real(r.init_s);
        self.delay = DelayLine::default();
        let mut d = d;
        // In a curve the run starts from the steady curving position, on irregular
        // track from the quasi-static one.
        let rolling = Inputs::rolling(speed, d.vehicle.wheelsets.len());
        let mut x = statics::curving_start(&mut d.vehicle, station, &rolling, 4, 1.5)?;
        x = d.vehicle.set_free_longitudinal(d.free, &x, speed);
        let v = &d.vehicle;
        for (b, body) in v.bodies.iter().enumerate() {
            let c = v.coordinates(b);
            if let crate::multibody::Coordinate::Free(k) = c[Y] {
                if body.role != Role::Carbody {
                    x[k] += values.real(r.init_y);
                }
            }
            if let (Role::Wheelset, crate::multibody::Coordinate::Free(k)) = (body.role, c[YAW]) {
                x[k] += values.real(r.init_yaw);
            }
        }
        // An elastic wheelset displaced sits on its rails as the contact geometry has it.
        x = v.seat_on_rails(&x, speed);
        if d.augmented.is_some() {
            let e = v.evaluate(&x, &Inputs::rolling(speed, v.wheelsets.len())).map_err(|e| format!("the initial state is not valid: {e}"))?;
            x = Augmented::state_of(v, &e, v.station(&x));
        }
        let inputs = self.inputs(values, &d, &x);
        let e = d.evaluate(&x, &inputs).map_err(|e| format!("the initial state is not valid: {e}"))?;
        v.check(&e).map_err(|e| format!("the initial state is not valid: {e}"))?;
        self.solver = Some(Implicit::new(d.method, d.scale(), 1e-4));
        self.yq_means = vec![SlidingMean::new(YQ_WINDOW, YQ_SPACING); 2 * v.wheelsets.len()];
        self.lift_start = vec![None; 2 * v.wheelsets.len()];
        record_yq(&mut self.yq_means, v, &e);
        self.last = Some((inputs.clone(), x.clone(), e));
        self.x = x;
        self.jacobian_speed = speed;
        self.last_inputs = inputs;
        debug_assert_eq!(self.x.len(), d.state_len());
        self.derived = Some(d);
        Ok(())
    }

    fn do_step(&mut self, ctx: &Context, values: &Values, t: f64, h: f64) -> StepOutcome {
        let Some(d) = self.derived.as_ref() else {
            return StepOutcome::Discard { reached: t, reason: "the model is not initialized".into(), terminal: true };
        };
        if let Some(discard) = super::exceeds_step_budget(t, h, d.max_step, "solver.max_step", MAX_STEPS_PER_CALL) {
            return discard;
        }
        let v = &d.vehicle;
        // The leading wheelset's irregularity inputs, recorded at its station.
        let lead_x = v.bodies[v.wheelsets[d.leading].body].x;
        let length = v.bodies.iter().map(|b| b.x).fold(f64::NEG_INFINITY, f64::max) - v.bodies.iter().map(|b| b.x).fold(f64::INFINITY, f64::min);
        self.delay.record(d.station(&self.x) + lead_x, values.real(self.refs.irregularity_lateral), values.real(self.refs.irregularity_vertical), length + 1.0);
        let inputs = self.inputs(values, d, &self.x);
        let solver = self.solver.as_mut().expect("initialized with the model");
        if inputs != self.last_inputs {
            solver.inputs_changed();
            self.last_inputs = inputs.clone();
        }
        // Creep damping scales with 1/V: a Jacobian taken at another speed is renewed.
        let speed = match (&d.augmented, d.free) {
            (Some(_), true) => self.last.as_ref().map_or(inputs.speed, |(_, _, e)| e.qd[0][S]),
            (Some(_), false) => inputs.speed,
            (None, _) => v.speed(&self.x, inputs.speed),
        };
        if (speed - self.jacobian_speed).abs() > 0.05 * self.jacobian_speed.max(1.0) {
            solver.forget_jacobian();
            self.jacobian_speed = speed;
        }
        let settings = Settings { rtol: ctx.tolerance.unwrap_or(DEFAULT_TOLERANCE), max_step: d.max_step, min_step: (h / MAX_STEPS_PER_CALL).max(1e-10) };
        let system = System { derived: d, inputs: &inputs, latest: Default::default() };
        let mut x = self.x.clone();
        let mut time = t;
        let limit_y = d.limit_y;
        let last = std::cell::RefCell::new(None);
        let means = std::cell::RefCell::new(std::mem::take(&mut self.yq_means));
        let lifts = std::cell::RefCell::new(self.lift_start.clone());
        let lift_distance = d.lift_time * speed.abs().max(crate::dynamics::wheelset::MIN_ROLLING_SPEED);
        let check = |x: &DVector<f64>| -> Result<(), String> {
            let (at, e) = match system.latest.take() {
                Some(l) => l,
                None => (x.clone(), d.evaluate(x, &inputs)?),
            };
            v.check(&e)?;
            for (w, c) in v.wheelsets.iter().zip(&e.contacts) {
                if c.y_rail.abs() > limit_y {
                    return Err(format!(
                        "derailment of {}: lateral displacement {:.2} mm relative to the rails exceeds limit.y",
                        v.bodies[w.body].name,
                        c.y_rail * 1e3
                    ));
                }
            }
            if let Track::Layout(track) = &v.track {
                let end = track.range().1;
                if d.station(x) > end {
                    return Err(format!("the vehicle ran past the end of the track file at s = {end:.0} m"));
                }
            }
            let mut starts = lifts.borrow().clone();
            for (k, (w, c)) in v.wheelsets.iter().zip(&e.contacts).enumerate() {
                let s = e.q[w.body][S];
                for (side, lifting) in c.lifting().into_iter().enumerate() {
                    let slot = &mut starts[2 * k + side];
                    if !lifting {
                        *slot = None;
                    } else if s - *slot.get_or_insert(s) > lift_distance {
                        return Err(format!(
                            "derailment: the {} wheel of {} has been lifting (normal force {:.0} N) for more than limit.lift_time = {} s",
                            ["left", "right"][side],
                            v.bodies[w.body].name,
                            if side == 0 { c.left.normal } else { c.right.normal },
                            d.lift_time
                        ));
                    }
                }
            }
            *lifts.borrow_mut() = starts;
            record_yq(&mut means.borrow_mut(), v, &e);
            *last.borrow_mut() = Some((at, e));
            Ok(())
        };
        // The embedding's relative velocities take the jumps of the track frames' rate
        // of turn where a body crosses them (see Vehicle::cross_kink): the step is
        // split there. The augmented formulation's absolute states need nothing.
        let kinks = if d.augmented.is_none() { v.kink_crossings(&x, speed, h) } else { vec![] };
        let mut outcome = Ok(());
        let mut from = t;
        for (at, body, jump) in kinks.iter().map(|&(dt, b, j)| (t + dt, b, j)).chain(std::iter::once((t + h, usize::MAX, Vector3::zeros()))) {
            if at > from {
                outcome = solver.advance(&system, &mut x, &mut time, at - from, &settings, check);
                if outcome.is_err() {
                    break;
                }
                from = at;
            }
            if body != usize::MAX {
                v.cross_kink(&mut x, body, &jump, speed);
                solver.state_moved();
            }
        }
        self.lift_start = lifts.into_inner();
        self.x = x;
        self.yq_means = means.into_inner();
        self.last = match (&outcome, last.into_inner()) {
            (Ok(()), Some((at, e))) => Some((inputs, at, e)),
            _ => None,
        };
        super::step_outcome(outcome, time)
    }

    fn update_outputs(&self, values: &mut Values) {
        let Some(d) = self.derived.as_ref() else { return };
        let inputs = self.inputs(values, d, &self.x);
        // The outputs are those of the step's last evaluation, at the state it was made
        // at (the last Newton iterate, within the tolerance of the state; serialized):
        // with the same inputs that evaluation itself, with others one at the same
        // state, so that an output changes with an input only where it depends on it.
        match &self.last {
            Some((i, _, e)) if *i == inputs => write_outputs(&self.refs, d, e, &inputs, &self.yq_means, values),
            last => {
                let at = last.as_ref().map_or(&self.x, |(_, at, _)| at);
                if let Ok(e) = d.evaluate(at, &inputs) {
                    write_outputs(&self.refs, d, &e, &inputs, &self.yq_means, values);
                }
            }
        }
    }

    fn write_state(&self, w: &mut StateWriter) {
        w.bool(self.derived.is_some());
        if self.derived.is_none() {
            return;
        }
        w.f64s(self.x.as_slice());
        if let Some(s) = &self.solver {
            s.write(w);
        }
        let i = &self.last_inputs;
        w.f64(i.speed);
        w.f64s(&i.torques);
        w.f64(i.pantograph_force);
        w.f64(i.couplers);
        w.f64s(&i.rails.iter().flatten().copied().collect::<Vec<_>>());
        w.f64(self.jacobian_speed);
        w.f64s(&self.delay.samples.iter().flatten().copied().collect::<Vec<_>>());
        for m in &self.yq_means {
            w.f64s(&m.to_vec());
        }
        w.f64s(&self.lift_start.iter().map(|s| s.unwrap_or(f64::NAN)).collect::<Vec<_>>());
        w.bool(self.last.is_some());
        if let Some((_, at, _)) = &self.last {
            w.f64s(at.as_slice());
        }
    }

    fn read_state(&mut self, r: &mut StateReader, ctx: &Context, values: &Values) -> Result<(), String> {
        if !r.bool()? {
            self.derived = None;
            return Ok(());
        }
        let mut d = match self.derived.take() {
            Some(d) if d.from == Self::parameter_values(values) => d,
            _ => self.derive(values, &ctx.resources)?,
        };
        // A freshly derived vehicle has the prescribed layout that initialization
        // starts from; the state is in the run's.
        if d.vehicle.free_longitudinal() != d.free {
            d.vehicle.lay_out(d.free);
        }
        let v = &d.vehicle;
        let m = v.wheelsets.len();
        let mut x = DVector::zeros(d.state_len());
        r.f64s_into(x.as_mut_slice())?;
        if !x.iter().all(|c| c.is_finite()) {
            return Err("the FMU state holds a state vector that is not finite".into());
        }
        let solver = Implicit::read(d.scale(), r)?;
        if solver.method() != d.method {
            return Err("the FMU state's integrator is not the one its solver.method names".into());
        }
        let speed = r.f64()?;
        let mut torques = vec![0.0; m];
        r.f64s_into(&mut torques)?;
        let pantograph_force = r.f64()?;
        let couplers = r.f64()?;
        let mut rails = vec![0.0; 3 * m];
        r.f64s_into(&mut rails)?;
        let jacobian_speed = r.f64()?;
        // The delay line: its length bounded by what the buffer can hold.
        let count = r.u64()? as usize;
        if !count.is_multiple_of(3) || count / 3 > MAX_DELAY_SAMPLES {
            return Err(format!("the FMU state holds {count} irregularity samples (at most {})", 3 * MAX_DELAY_SAMPLES));
        }
        let mut samples = VecDeque::with_capacity(count / 3);
        for _ in 0..count / 3 {
            samples.push_back([r.f64()?, r.f64()?, r.f64()?]);
        }
        let all = [speed, pantograph_force, couplers, jacobian_speed]
            .into_iter()
            .chain(torques.iter().copied())
            .chain(rails.iter().copied())
            .chain(samples.iter().flatten().copied());
        if !all.into_iter().all(f64::is_finite) {
            return Err("the FMU state holds inputs that are not finite".into());
        }
        self.last_inputs = Inputs { speed, torques, pantograph_force, couplers, rails: rails.chunks(3).map(|c| [c[0], c[1], c[2]]).collect() };
        self.x = x;
        self.solver = Some(solver);
        self.jacobian_speed = jacobian_speed;
        let cap = 3 * SlidingMean::capacity(YQ_WINDOW, YQ_SPACING);
        let mut means = Vec::with_capacity(2 * m);
        for _ in 0..2 * m {
            let count = r.u64()? as usize;
            if count > cap {
                return Err(format!("the FMU state holds {count} numbers of a Y/Q sliding mean (at most {cap})"));
            }
            let mut v = vec![0.0; count];
            for x in v.iter_mut() {
                *x = r.f64()?;
            }
            means.push(SlidingMean::from_slice(YQ_WINDOW, YQ_SPACING, &v).ok_or("the FMU state holds a Y/Q sliding mean that is not one")?);
        }
        self.yq_means = means;
        let mut lifts = vec![0.0; 2 * m];
        r.f64s_into(&mut lifts)?;
        if lifts.iter().any(|s| s.is_infinite()) {
            return Err("the FMU state holds a lift station that is not finite".into());
        }
        self.lift_start = lifts.into_iter().map(|s| (!s.is_nan()).then_some(s)).collect();
        self.delay = DelayLine { samples };
        self.last = None;
        if r.bool()? {
            let mut at = DVector::zeros(d.state_len());
            r.f64s_into(at.as_mut_slice())?;
            if !at.iter().all(|c| c.is_finite()) {
                return Err("the FMU state holds an output state that is not finite".into());
            }
            let e = d.evaluate(&at, &self.last_inputs).map_err(|e| format!("the FMU state's outputs cannot be evaluated: {e}"))?;
            self.last = Some((self.last_inputs.clone(), at, e));
        }
        self.derived = Some(d);
        Ok(())
    }
}

/// The acceleration of a body-fixed point in the body's track frame.
fn point_acceleration(e: &Evaluation, v: &Vehicle, b: usize, local: &Vector3<f64>) -> Vector3<f64> {
    let m = &e.motions[b];
    let (acc, alpha) = v.bodies[b].accelerations(m, &e.qdd[b]);
    let arm = m.rotation * local;
    let a = acc + alpha.cross(&arm) + m.omega.cross(&m.omega.cross(&arm));
    m.frame.rotation.transpose() * a
}

/// Adds every wheel's Y/Q at the evaluated state to its sliding mean.
fn record_yq(means: &mut [SlidingMean], v: &Vehicle, e: &Evaluation) {
    for (k, (w, c)) in v.wheelsets.iter().zip(&e.contacts).enumerate() {
        let s = e.q[w.body][S];
        for (side, (f, sign)) in [(&c.left, 1.0), (&c.right, -1.0)].into_iter().enumerate() {
            means[2 * k + side].update(s, yq(f, sign));
        }
    }
}

/// Y/Q, positive when the wheel pushes its rail outwards (side +1 left, −1 right).
fn yq(f: &crate::dynamics::wheelset::WheelForces, sign: f64) -> f64 {
    if f.vertical != 0.0 {
        -sign * f.lateral / f.vertical
    } else {
        0.0
    }
}

fn write_outputs(r: &Refs, d: &Derived, e: &Evaluation, inputs: &Inputs, means: &[SlidingMean], values: &mut Values) {
    let v = &d.vehicle;
    let mu = v.wheelsets.first().map(|w| w.mu).unwrap_or(0.0);
    let flange_limit = nadal(d.flange_angle, mu);
    let (mut nadal_margin, mut prud_margin, mut yq_max) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for (k, (w, c)) in v.wheelsets.iter().zip(&e.contacts).enumerate() {
        let wr = &r.wheelsets[k];
        let q: &Coords = &e.q[w.body];
        values.set_real(wr.y, q[Y]);
        values.set_real(wr.yaw, q[YAW]);
        values.set_real(wr.roll, q[ROLL]);
        values.set_real(wr.omega, e.qd[w.body][PITCH]);
        let sum_y = c.left.lateral + c.right.lateral;
        values.set_real(wr.sum_y, sum_y);
        let limit = prudhomme(d.static_loads[k][0] + d.static_loads[k][1]);
        values.set_real(wr.prudhomme_margin, limit - sum_y.abs());
        prud_margin = prud_margin.min(limit - sum_y.abs());
        for (side, (f, sign)) in [(&c.left, 1.0), (&c.right, -1.0)].into_iter().enumerate() {
            let s = &wr.side[side];
            let yq = yq(f, sign);
            let mean = means.get(2 * k + side).map_or(0.0, SlidingMean::mean);
            values.set_real(s.yq_2m, mean);
            yq_max = yq_max.max(mean);
            let angle = f.geometry.sin_angle.atan2(f.geometry.cos_angle);
            for (vr, x) in [
                (s.n, f.normal),
                (s.y, f.lateral),
                (s.q, f.vertical),
                (s.fx, f.creep.fx),
                (s.yq, yq),
                (s.angle, angle),
                (s.r, f.geometry.radius),
                (s.flange_n, f.flange_normal),
                (s.cx, f.creepage.x),
                (s.cy, f.creepage.y),
                (s.cspin, f.creepage.spin),
                (s.dqq, (d.static_loads[k][side] - f.vertical) / d.static_loads[k][side]),
                (s.nadal, nadal(angle, mu)),
            ] {
                values.set_real(vr, x);
            }
            values.put(s.points, Value::Integer(f.points as i32));
            nadal_margin = nadal_margin.min(flange_limit - yq);
        }
    }
    values.set_real(r.nadal_margin, nadal_margin);
    values.set_real(r.yq_2m, yq_max);
    values.set_real(r.prudhomme_margin, prud_margin);
    for (k, f) in e.joints.iter().take(JOINTS).enumerate() {
        values.set_real(r.joint_force[k], *f);
    }
    let bogies: Vec<usize> = (0..v.bodies.len()).filter(|&b| v.bodies[b].role == Role::Bogie).collect();
    for (j, &b) in bogies.iter().take(BOGIES).enumerate() {
        values.set_real(r.bogie_acc_y[j], point_acceleration(e, v, b, &Vector3::zeros()).y);
    }
    if let Some(c) = v.bodies.iter().position(|b| b.role == Role::Carbody) {
        let body = &v.bodies[c];
        let over = |k: usize| bogies.get(k).map(|&b| v.bodies[b].x).unwrap_or(0.0);
        let (front, rear) = if bogies.len() >= 2 { (over(0).max(over(1)), over(0).min(over(1))) } else { (0.0, 0.0) };
        for (k, x) in [front, body.x, rear].into_iter().enumerate() {
            let a = point_acceleration(e, v, c, &Vector3::new(x - body.x, 0.0, v.floor_height - body.height));
            values.set_real(r.carbody_acc_y[k], a.y);
            values.set_real(r.carbody_acc_z[k], a.z);
        }
        let q = &e.q[c];
        for (vr, x) in [(r.carbody_y, q[Y]), (r.carbody_z, q[Z]), (r.carbody_roll, q[ROLL]), (r.carbody_pitch, q[PITCH]), (r.carbody_yaw, q[YAW])] {
            values.set_real(vr, x);
        }
        let m = &e.motions[c];
        values.set_real(r.position[0], m.position.x);
        values.set_real(r.position[1], m.position.y);
        values.set_real(r.position[2], m.position.z);
    }
    if let Some(p) = &v.pantograph {
        let m = &e.motions[p.body];
        let (pos, vel, _) = m.point(&p.arm);
        let at = m.frame.rotation.transpose();
        let nominal = p.arm.z + v.bodies[p.body].height;
        values.set_real(r.base_z, (at * (pos - m.frame.origin)).z - nominal);
        values.set_real(r.base_vz, (at * vel).z);
    }
    values.set_real(r.vehicle_s, e.q[0][S] - v.bodies[0].x);
    values.set_real(r.vehicle_speed, if v.free_longitudinal() { e.qd[0][S] } else { inputs.speed });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declaration_is_consistent() {
        RailVehicle::info().validate().unwrap();
    }

    #[test]
    fn delay_line_gives_each_station_what_the_leading_wheelset_met_there() {
        let mut d = DelayLine::default();
        for k in 0..100 {
            let s = k as f64 * 0.05;
            d.record(s, s * 1e-3, -s * 1e-3, 3.0);
        }
        let (l, v) = d.at(4.0);
        assert!((l - 4e-3).abs() < 1e-12 && (v + 4e-3).abs() < 1e-12);
        // Older than the vehicle's length (3 m) is dropped.
        assert!(d.samples.front().unwrap()[0] >= 4.95 - 3.0 - 0.05);
        assert_eq!(d.at(-1.0), (0.0, 0.0));
    }
}
