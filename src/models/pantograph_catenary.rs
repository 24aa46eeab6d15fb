//! The `PantographCatenary` FMU: declaration of its variables and their mapping onto
//! [`crate::catenary`] (design, line dynamics, pantograph, statistics).

use crate::catenary::design::{CatenaryDesign, PantographDesign, Preset, Stage, MAX_SPANS, MAX_SPAN_LENGTH};
use crate::catenary::dynamics::{Catenary, ContactLoad, Options};
use crate::catenary::pantograph::{ContactWire, Formulation, Head, Pantograph};
use crate::catenary::statistics::ContactStatistics;
use crate::solver::GeneralizedAlpha;
use railfmu_fmi::{Context, DefaultExperiment, Model, ModelInfo, Quantity as Q, StateReader, StateWriter, StepOutcome, Values, Variability, Variable};
use std::path::Path;

/// Value references, in declaration order.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum V {
    Speed,
    UpliftForce,
    BaseZ,
    Preset,
    Spans,
    SpanLength,
    CwMass,
    CwTension,
    CwEa,
    CwEi,
    MwMass,
    MwTension,
    MwEa,
    MwEi,
    Encumbrance,
    CwHeight,
    Presag,
    Droppers,
    DropperMass,
    DropperStiffness,
    DropperEa,
    ClampContact,
    ClampMessenger,
    SteadyArmMass,
    SteadyArmStiffness,
    MessengerSupportStiffness,
    Alpha,
    Beta,
    ElementLength,
    FirstSpan,
    LastSpan,
    Stages,
    M1,
    K1,
    C1,
    M2,
    K2,
    C2,
    M3,
    K3,
    C3,
    StaticUplift,
    AeroCoefficient,
    ContactStiffness,
    Formulation,
    StartPosition,
    Step,
    LineLength,
    WaveSpeed,
    ContactForce,
    ContactForceFiltered,
    ContactLoss,
    ContactPosition,
    HeadZ,
    Uplift,
    BaseForce,
    StatsMean,
    StatsStd,
    StatsMax,
    StatsMin,
    StatsStatMax,
    StatsStatMin,
    StatsLoss,
    StatsSupportUplift,
    RhoInf,
    Wires,
    CatenaryFile,
    PantographFile,
    PantographCount,
    HeadHalfWidth,
    BaseY,
    ContactLateral,
    ProbePosition,
    ProbeUplift,
}

impl From<V> for u32 {
    fn from(v: V) -> u32 {
        v as u32
    }
}

/// Pantographs the FMU declares variables for: the first under the names without an
/// index (`contact.force`, `pantograph.base_z`, `stats.std`, as with one
/// pantograph), the trailing ones as `pantograph[k].…`, k = 2, 3.
pub const PANTOGRAPHS: usize = 3;

/// Value reference of the first variable of the trailing pantographs; each takes
/// [`PER_PANTOGRAPH`] references from there, in the order of [`Refs`].
const TRAILING_BASE: u32 = V::ProbeUplift as u32 + 1;
const PER_PANTOGRAPH: u32 = 20;

/// The value references of one pantograph's variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Refs {
    /// Its distance behind the first (none for the first).
    offset: Option<u32>,
    uplift_force: u32,
    base_z: u32,
    base_y: u32,
    force: u32,
    force_filtered: u32,
    loss: u32,
    position: u32,
    lateral: u32,
    head_z: u32,
    uplift: u32,
    base_force: u32,
    /// mean, std, max, min, stat_max, stat_min, loss_percent, support_uplift_max.
    stats: [u32; 8],
}

impl Refs {
    /// The references of pantograph `k` (0: the first).
    fn of(k: usize) -> Refs {
        use V::*;
        if k == 0 {
            return Refs {
                offset: None,
                uplift_force: UpliftForce as u32,
                base_z: BaseZ as u32,
                base_y: BaseY as u32,
                force: ContactForce as u32,
                force_filtered: ContactForceFiltered as u32,
                loss: ContactLoss as u32,
                position: ContactPosition as u32,
                lateral: ContactLateral as u32,
                head_z: HeadZ as u32,
                uplift: Uplift as u32,
                base_force: BaseForce as u32,
                stats: [StatsMean, StatsStd, StatsMax, StatsMin, StatsStatMax, StatsStatMin, StatsLoss, StatsSupportUplift].map(|v| v as u32),
            };
        }
        let b = TRAILING_BASE + (k as u32 - 1) * PER_PANTOGRAPH;
        Refs {
            offset: Some(b),
            uplift_force: b + 1,
            base_z: b + 2,
            base_y: b + 3,
            force: b + 4,
            force_filtered: b + 5,
            loss: b + 6,
            position: b + 7,
            lateral: b + 8,
            head_z: b + 9,
            uplift: b + 10,
            base_force: b + 11,
            stats: std::array::from_fn(|i| b + 12 + i as u32),
        }
    }
}

/// A negative start value of a design parameter means "the preset's value".
const FROM_PRESET: f64 = -1.0;
/// The most substeps one fmi2DoStep takes (100 s at the default 2 ms, some 30 s of
/// computing).
const MAX_SUBSTEPS_PER_CALL: f64 = 5e4;

/// `solver.rho_inf` chosen from the contact formulation.
const AUTO_RHO_INF: f64 = -1.0;

/// A contact force beyond this [N] means the integration diverged.
const DIVERGED_FORCE: f64 = 1e5;

/// The shortest substep [s] (the least `solver.step`): below it the generalised-α
/// update, which divides by βh², turns the round-off of the coordinates (up to
/// ε·600 m along the line) into accelerations of metres per second squared.
const MIN_STEP: f64 = 1e-6;

/// Significant bits kept of a substep's ratio to `solver.step` (relative spacing
/// 2⁻²⁸ ≈ 4e-9): masters compute step sizes as differences of communication points
/// (fmpy's 1 ms steps vary in their last bits), and each distinct step size is a
/// factorisation of the line's step matrix; rounded, they meet the same one, and
/// ratios with short binary fractions (1, ½, ¾, ¼) stay exact.
const STEP_RATIO_BITS: u32 = 28;

/// The substeps of a communication step `h` for the largest step `max_step`:
/// `n = ⌈h / max_step⌉` steps (a ratio within 1e-9 of an integer counts as that
/// integer) of `h / n`, rounded to [`STEP_RATIO_BITS`] relative to `max_step`. So
/// multiples of `max_step` take steps of exactly `max_step`, and the `n` substeps
/// cover `h` to within 4e-9 of it.
fn substeps(h: f64, max_step: f64) -> (usize, f64) {
    let ratio = h / max_step;
    let n = (ratio * (1.0 - 1e-9)).ceil().max(1.0);
    let drop = 52 - STEP_RATIO_BITS;
    let r = f64::from_bits(((ratio / n).to_bits() + (1u64 << (drop - 1))) & !((1u64 << drop) - 1));
    (n as usize, max_step * r)
}

/// The inputs at an instant: the FMU ramps them linearly over a communication step,
/// from their values at its start to the values set for it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Inputs {
    speed: f64,
    /// Per pantograph (all declared ones): uplift force, base height, base lateral
    /// position.
    pantographs: [[f64; 3]; PANTOGRAPHS],
}

impl Inputs {
    fn of(values: &Values) -> Inputs {
        Inputs {
            speed: values.real(V::Speed),
            pantographs: std::array::from_fn(|k| {
                let r = Refs::of(k);
                [r.uplift_force, r.base_z, r.base_y].map(|vr| values.real(vr))
            }),
        }
    }

    fn uplift_force(&self, k: usize) -> f64 {
        self.pantographs[k][0]
    }
    fn base_z(&self, k: usize) -> f64 {
        self.pantographs[k][1]
    }
    fn base_y(&self, k: usize) -> f64 {
        self.pantographs[k][2]
    }

    /// The inputs `k/n` of the way to `to` (exactly `to` at `k = n`).
    fn towards(&self, to: &Inputs, k: usize, n: usize) -> Inputs {
        if k == n {
            return *to;
        }
        let w = k as f64 / n as f64;
        let lerp = |a: f64, b: f64| a + (b - a) * w;
        Inputs {
            speed: lerp(self.speed, to.speed),
            pantographs: std::array::from_fn(|p| std::array::from_fn(|i| lerp(self.pantographs[p][i], to.pantographs[p][i]))),
        }
    }

    fn as_vec(&self) -> Vec<f64> {
        std::iter::once(self.speed).chain(self.pantographs.iter().flatten().copied()).collect()
    }

    fn from_slice(x: &[f64]) -> Inputs {
        Inputs { speed: x[0], pantographs: std::array::from_fn(|p| std::array::from_fn(|i| x[1 + 3 * p + i])) }
    }
}

fn variables() -> Vec<Variable> {
    use V::*;
    // Design values: -1 selects the preset's value, so the minimum is -1.
    let d = |v: V, name: &'static str, q: Q, desc: &'static str| Variable::real(v, name, FROM_PRESET).parameter().quantity(q).min(FROM_PRESET).describe(desc);
    let di = |v: V, name: &'static str, desc: &'static str| Variable::integer(v, name, -1).parameter().min(-1.0).describe(desc);
    let out = |v: V, name: &'static str, q: Q, desc: &'static str| Variable::real(v, name, 0.0).output().quantity(q).describe(desc).depends_on::<V>(&[]);
    let calc = |v: V, name: &'static str, q: Q, desc: &'static str| Variable::real(v, name, 0.0).calculated_parameter().quantity(q).describe(desc);
    let mut v = vec![
        Variable::real(Speed, "speed", 250.0 / 3.6).input().quantity(Q::Velocity).min(0.0).max(150.0).describe("Train speed: the contact point moves along the contact wire at this speed"),
        Variable::real(UpliftForce, "pantograph.uplift_force", 0.0).input().quantity(Q::Force).describe("Additional (control) uplift force on the lowest frame, on top of pantograph.static_uplift and the aerodynamic force"),
        Variable::real(BaseZ, "pantograph.base_z", 0.0).input().quantity(Q::Length).min(-0.5).max(0.5).describe("Vertical displacement of the roof mounting (from the vehicle), upwards"),
        Variable::string(Preset, "preset", "EN50318-2002").parameter().describe("Reference set of the catenary and pantograph values: EN50318-2002 (EN 50318:2002 reference model) or EN50318-2018-simple (simple AC catenary and three-mass pantograph of EN 50318:2018 = the 2015 PantoCat benchmark); catenary.file and pantograph.file replace its line and pantograph; each value below overrides them when set"),
        di(Spans, "catenary.spans", "Number of spans (-1: the line's; 10 in both presets); other counts repeat the line's spans and supports").max(MAX_SPANS as f64),
        d(SpanLength, "catenary.span_length", Q::Length, "Length of every span (-1: the line's; 60 m / 55 m)").max(MAX_SPAN_LENGTH),
        d(CwMass, "contact_wire.mass_per_length", Q::MassPerLength, "Contact wire mass per length (-1: the line's; 1.35 kg/m)"),
        d(CwTension, "contact_wire.tension", Q::Force, "Contact wire tension (-1: the line's; 20 kN / 22 kN)"),
        d(CwEa, "contact_wire.EA", Q::Force, "Contact wire axial stiffness (-1: the line's)"),
        d(CwEi, "contact_wire.EI", Q::BendingStiffness, "Contact wire bending stiffness (-1: the line's; 195 N.m2)"),
        d(MwMass, "messenger_wire.mass_per_length", Q::MassPerLength, "Messenger wire mass per length (-1: the line's; 1.07 / 1.08 kg/m)"),
        d(MwTension, "messenger_wire.tension", Q::Force, "Messenger wire tension (-1: the line's; 16 kN)"),
        d(MwEa, "messenger_wire.EA", Q::Force, "Messenger wire axial stiffness (-1: the line's)"),
        d(MwEi, "messenger_wire.EI", Q::BendingStiffness, "Messenger wire bending stiffness (-1: the line's; 131.7 N.m2)"),
        d(Encumbrance, "catenary.encumbrance", Q::Length, "System height at every support (-1: the line's; 1.2 m)"),
        d(CwHeight, "catenary.contact_wire_height", Q::Length, "Contact wire height at the supports (-1: the line's; 5.3 m)"),
        d(Presag, "catenary.presag", Q::Length, "Largest contact wire pre-sag of every span, mid-way between its outer droppers (-1: the line's; 0 / 55 mm)"),
        Variable::string(Droppers, "catenary.droppers", "").parameter().describe("Dropper positions in every span from its first support, increasing, comma-separated, in m (empty: the line's)"),
        d(DropperMass, "dropper.mass_per_length", Q::MassPerLength, "Dropper mass per length (-1: the line's)"),
        d(DropperStiffness, "dropper.stiffness", Q::TranslationalStiffness, "Dropper stiffness in tension, none in compression (-1: the line's)"),
        d(DropperEa, "dropper.EA", Q::Force, "Dropper axial stiffness; when positive a dropper of length l has EA/l instead of dropper.stiffness; 0: use dropper.stiffness (-1: the line's)"),
        d(ClampContact, "clamp.mass_contact", Q::Mass, "Dropper clamp mass on the contact wire (-1: the line's)"),
        d(ClampMessenger, "clamp.mass_messenger", Q::Mass, "Dropper clamp mass on the messenger wire (-1: the line's)"),
        d(SteadyArmMass, "steady_arm.mass", Q::Mass, "Steady arm mass on the contact wire at a support (-1: the line's)"),
        d(SteadyArmStiffness, "steady_arm.stiffness", Q::TranslationalStiffness, "Vertical steady arm stiffness (-1: the line's)"),
        d(MessengerSupportStiffness, "messenger_support.stiffness", Q::TranslationalStiffness, "Vertical messenger support stiffness (-1: the line's)"),
        d(Alpha, "damping.alpha", Q::Rate, "Rayleigh damping, mass-proportional coefficient (-1: the line's; 0.0125 1/s)"),
        d(Beta, "damping.beta", Q::Time, "Rayleigh damping, stiffness-proportional coefficient (-1: the line's; 1e-4 s)"),
        d(ElementLength, "catenary.element_length", Q::Length, "Largest finite-element length (-1: the line's; 1 m); the line may have at most 50 000 nodes per wire").max(MAX_SPAN_LENGTH),
        di(FirstSpan, "stats.first_span", "First evaluated span, 1-based (-1: the line's; 5)").max(MAX_SPANS as f64),
        di(LastSpan, "stats.last_span", "Last evaluated span, 1-based (-1: the line's; 6)").max(MAX_SPANS as f64),
        di(Stages, "pantograph.masses", "Number of pantograph masses, 1 to 3 (-1: the pantograph's; more through pantograph.file)").max(3.0),
        d(M1, "pantograph.m1", Q::Mass, "Pan-head mass (-1: the pantograph's)"),
        d(K1, "pantograph.k1", Q::TranslationalStiffness, "Stiffness between the head and the next mass (-1: the pantograph's)"),
        d(C1, "pantograph.c1", Q::TranslationalDamping, "Damping between the head and the next mass (-1: the pantograph's)"),
        d(M2, "pantograph.m2", Q::Mass, "Second mass: the frame (2 masses) or the upper frame (3 masses) (-1: the pantograph's)"),
        d(K2, "pantograph.k2", Q::TranslationalStiffness, "Stiffness below the second mass (to the roof for 2 masses) (-1: the pantograph's)"),
        d(C2, "pantograph.c2", Q::TranslationalDamping, "Damping below the second mass (-1: the pantograph's)"),
        d(M3, "pantograph.m3", Q::Mass, "Lower frame mass (3 masses only) (-1: the pantograph's)"),
        d(K3, "pantograph.k3", Q::TranslationalStiffness, "Lower frame to roof stiffness (3 masses only) (-1: the pantograph's)"),
        d(C3, "pantograph.c3", Q::TranslationalDamping, "Lower frame to roof damping (3 masses only) (-1: the pantograph's)"),
        d(StaticUplift, "pantograph.static_uplift", Q::Force, "Static uplift force on the lowest frame (-1: the pantograph's; 120 N / 70 N)"),
        Variable::real(AeroCoefficient, "pantograph.aero_coefficient", FROM_PRESET).parameter().quantity(Q::AerodynamicCoefficient).max(1.0).describe("Aerodynamic uplift c V^2 on the lowest frame (negative: the pantograph's; 0 / 0.012571)"),
        Variable::real(ContactStiffness, "contact.stiffness", 50_000.0).parameter().quantity(Q::TranslationalStiffness).min(1.0).describe("Penalty stiffness of the elastic contact formulation (EN 50318: 50 kN/m)"),
        Variable::string(Formulation, "contact.formulation", "ECF").parameter().describe("ECF: penalty contact, loss of contact allowed; CCF: Lagrange multiplier, no separation"),
        Variable::real(StartPosition, "pantograph.start_position", 0.0).parameter().quantity(Q::Length).min(0.0).describe("Position of the contact point along the catenary at the start (0: the first support)"),
        Variable::real(Step, "solver.step", 2e-3).parameter().quantity(Q::Time).min(MIN_STEP).max(0.01).describe("Largest integration step of catenary and pantograph, and the sampling interval of the statistics: a communication step H takes ceil(H/solver.step) equal substeps, the inputs ramped linearly over it"),
        calc(LineLength, "catenary.length", Q::Length, "Length of the modelled catenary; the pantograph must stay on it"),
        calc(WaveSpeed, "contact_wire.wave_speed", Q::Velocity, "Wave propagation speed on the contact wire, sqrt(T/rho A)"),
        out(ContactForce, "contact.force", Q::Force, "Contact force between pan-head and contact wire (unfiltered)"),
        out(ContactForceFiltered, "contact.force_filtered", Q::Force, "Contact force low-pass filtered at 20 Hz (4th-order Butterworth)"),
        // A Boolean cannot be continuous in FMI 2.0: it changes at communication points.
        Variable { variability: Variability::Discrete, ..Variable::boolean(ContactLoss, "contact.loss", false).output().describe("The pan-head has lost contact with the wire").depends_on::<V>(&[]) },
        out(ContactPosition, "contact.position", Q::Length, "Distance of the contact point along the catenary from the first support"),
        out(HeadZ, "pantograph.head_z", Q::Length, "Height of the pan-head above the rail"),
        out(Uplift, "contact_wire.uplift", Q::Length, "Uplift of the contact wire at the contact point, from its static position"),
        out(BaseForce, "pantograph.base_force", Q::Force, "Force of the pantograph on the roof, positive downwards"),
        out(StatsMean, "stats.mean", Q::Force, "Mean of the filtered contact force over the evaluated spans (so far)"),
        out(StatsStd, "stats.std", Q::Force, "Standard deviation of the filtered contact force over the evaluated spans"),
        out(StatsMax, "stats.max", Q::Force, "Maximum of the filtered contact force over the evaluated spans"),
        out(StatsMin, "stats.min", Q::Force, "Minimum of the filtered contact force over the evaluated spans"),
        out(StatsStatMax, "stats.stat_max", Q::Force, "Statistical maximum, mean + 3 std"),
        out(StatsStatMin, "stats.stat_min", Q::Force, "Statistical minimum, mean - 3 std"),
        out(StatsLoss, "stats.loss_percent", Q::Ratio, "Share of the time in the evaluated spans with loss of contact, in percent"),
        out(StatsSupportUplift, "stats.support_uplift_max", Q::Length, "Largest uplift of the contact wire at a support of the evaluated spans"),
        Variable::real(RhoInf, "solver.rho_inf", AUTO_RHO_INF).parameter().min(AUTO_RHO_INF).max(1.0).describe("Spectral radius at infinite frequency of the generalised-alpha integrator of catenary and pantograph: 1 is the trapezoidal rule (no numerical damping), below 1 damps the highest frequencies; -1: 1 for ECF, 0 for CCF (whose multiplier needs damping)"),
        Variable::string(Wires, "catenary.wires", "linearised").parameter().describe("linearised: wires linearised about the static state, droppers (tension-only) and contact exact, one solve per step; exact: the wires' geometrically exact elastic forces by modified Newton (about 4 times slower, same EN 50318 statistics within 1 N)"),
        Variable::string(CatenaryFile, "catenary.file", "").parameter().describe("Line file (JSON): an absolute path or a file in the FMU's resources (lines/EN50318-2002.json, lines/EN50318-2018-simple.json: the presets' lines); empty: the preset's line. The catenary parameters above override it when set"),
        Variable::string(PantographFile, "pantograph.file", "").parameter().describe("Pantograph file (JSON, 1 to 8 lumped masses): an absolute path or a file in the FMU's resources (pantographs/EN50318-2002.json, pantographs/EN50318-2018.json: the presets' pantographs); empty: the preset's. The pantograph parameters above override it when set"),
        Variable::integer(PantographCount, "pantograph.count", 1).parameter().min(1.0).max(PANTOGRAPHS as f64).describe("Number of raised pantographs, 1 to 3, all of pantograph.file's design: the first has the variables without an index (pantograph.base_z, contact.force, stats.std, ...), the trailing ones pantograph[k].*, at pantograph[k].offset behind it; they run over the same line and see each other's waves"),
        Variable::real(HeadHalfWidth, "pantograph.head_half_width", 0.8).parameter().quantity(Q::Length).min(0.05).max(1.5).describe("Half the length of the pan-head across the track (EN 50367: 1600 mm head, 0.8 m): a contact point further out from the head's centre (contact.lateral) is a dewirement, the step ends with fmi2Discard"),
        Variable::real(BaseY, "pantograph.base_y", 0.0).input().quantity(Q::Length).min(-0.5).max(0.5).describe("Lateral displacement of the pantograph (the pan-head's centre) from the track centre line, positive to the left (from the vehicle)"),
        out(ContactLateral, "contact.lateral", Q::Length, "Lateral position of the contact point on the pan-head from its centre, positive to the left: the stagger of the contact wire (linear between its supports) less pantograph.base_y"),
        Variable::real(ProbePosition, "probe.position", 0.0).parameter().quantity(Q::Length).min(0.0).describe("A fixed point of the contact wire, its distance along the catenary from the first support, whose uplift probe.uplift reports (the mid-span of a span, for the wave that the pantograph leaves there)"),
        out(ProbeUplift, "probe.uplift", Q::Length, "Uplift of the contact wire at the fixed point probe.position, from its static position"),
    ];
    for k in 1..PANTOGRAPHS {
        v.extend(trailing_variables(k));
    }
    let used = used_variables(&v);
    v.extend(used);
    v
}

/// The variables of trailing pantograph `k` (1-based name `k + 1`), in the order of
/// their references ([`Refs::of`]).
fn trailing_variables(k: usize) -> Vec<Variable> {
    let r = Refs::of(k);
    let n = k + 1;
    let name = |s: &str| format!("pantograph[{n}].{s}");
    let out = |vr: u32, s: &str, q: Q, desc: &'static str| Variable::real(vr, name(s), 0.0).output().quantity(q).describe(desc).depends_on::<u32>(&[]);
    let input = |vr: u32, s: &str, q: Q, desc: &'static str| Variable::real(vr, name(s), 0.0).input().quantity(q).describe(desc);
    let stats = [
        ("stats.mean", "Mean of its filtered contact force over the evaluated spans (so far)"),
        ("stats.std", "Standard deviation of its filtered contact force over the evaluated spans"),
        ("stats.max", "Maximum of its filtered contact force over the evaluated spans"),
        ("stats.min", "Minimum of its filtered contact force over the evaluated spans"),
        ("stats.stat_max", "Its statistical maximum, mean + 3 std"),
        ("stats.stat_min", "Its statistical minimum, mean - 3 std"),
        ("stats.loss_percent", "Share of the time in the evaluated spans with loss of its contact, in percent"),
        ("stats.support_uplift_max", "Largest uplift of the contact wire at a support of the evaluated spans while this pantograph is the nearest to it"),
    ];
    let mut v = vec![
        Variable::real(r.offset.unwrap(), name("offset"), 200.0 * k as f64)
            .parameter()
            .quantity(Q::Length)
            .min(0.0)
            .max(2000.0)
            .describe("Distance of this pantograph behind the first along the train (used when pantograph.count reaches it; larger than the one before)"),
        input(r.uplift_force, "uplift_force", Q::Force, "Additional (control) uplift force on its lowest frame, as pantograph.uplift_force"),
        input(r.base_z, "base_z", Q::Length, "Vertical displacement of its roof mounting, upwards").min(-0.5).max(0.5),
        input(r.base_y, "base_y", Q::Length, "Its lateral displacement from the track centre line, positive to the left").min(-0.5).max(0.5),
        out(r.force, "contact.force", Q::Force, "Its contact force (unfiltered)"),
        out(r.force_filtered, "contact.force_filtered", Q::Force, "Its contact force low-pass filtered at 20 Hz (4th-order Butterworth)"),
        Variable {
            variability: Variability::Discrete,
            ..Variable::boolean(r.loss, name("contact.loss"), false).output().describe("Its pan-head has lost contact with the wire").depends_on::<u32>(&[])
        },
        out(r.position, "contact.position", Q::Length, "Distance of its contact point along the catenary from the first support"),
        out(r.lateral, "contact.lateral", Q::Length, "Lateral position of its contact point on its pan-head, as contact.lateral"),
        out(r.head_z, "head_z", Q::Length, "Height of its pan-head above the rail"),
        out(r.uplift, "contact_wire.uplift", Q::Length, "Uplift of the contact wire at its contact point, from its static position"),
        out(r.base_force, "base_force", Q::Force, "Its force on the roof, positive downwards"),
    ];
    for (vr, (s, desc)) in r.stats.into_iter().zip(stats) {
        let q = if s == "stats.loss_percent" {
            Q::Ratio
        } else if s == "stats.support_uplift_max" {
            Q::Length
        } else {
            Q::Force
        };
        v.push(out(vr, s, q, desc));
    }
    v
}

/// Value reference of the first `<parameter>.used` variable, after the trailing
/// pantographs' ([`USED`] gives their order).
const USED_BASE: u32 = TRAILING_BASE + (PANTOGRAPHS as u32 - 1) * PER_PANTOGRAPH;

/// What a design parameter's value in force is read from: the designs that
/// initialisation built (preset or files, overridden by the parameters that are
/// set) and the integrator's ρ∞.
type InForce = fn(&CatenaryDesign, &PantographDesign, f64) -> f64;

/// The design parameters whose start value −1 means "the line's" or "the
/// pantograph's", each with the value in force, which initialisation publishes as
/// the calculated parameter `<parameter>.used` (FMI 2.0 §2.2.7: causality
/// calculatedParameter, variability fixed, initial calculated: readable in
/// Initialization Mode once the parameters are set, and after it). Values that a
/// line file may give per span or per support (span length, pre-sag, encumbrance)
/// report the largest; a stage the pantograph does not have reports 0.
const USED: &[(V, InForce)] = &[
    (V::Spans, |c, _, _| c.spans.len() as f64),
    (V::SpanLength, |c, _, _| c.spans.iter().map(|s| s.length).fold(0.0, f64::max)),
    (V::CwMass, |c, _, _| c.contact_wire.mass_per_length),
    (V::CwTension, |c, _, _| c.contact_wire.tension),
    (V::CwEa, |c, _, _| c.contact_wire.ea),
    (V::CwEi, |c, _, _| c.contact_wire.ei),
    (V::MwMass, |c, _, _| c.messenger_wire.mass_per_length),
    (V::MwTension, |c, _, _| c.messenger_wire.tension),
    (V::MwEa, |c, _, _| c.messenger_wire.ea),
    (V::MwEi, |c, _, _| c.messenger_wire.ei),
    (V::Encumbrance, |c, _, _| c.supports.iter().map(|s| s.encumbrance).fold(0.0, f64::max)),
    (V::CwHeight, |c, _, _| c.contact_wire_height),
    (V::Presag, |c, _, _| c.spans.iter().map(|s| s.presag).fold(0.0, f64::max)),
    (V::DropperMass, |c, _, _| c.dropper_mass_per_length),
    (V::DropperStiffness, |c, _, _| c.dropper_stiffness),
    // 0: the droppers have dropper.stiffness (the parameter's own convention).
    (V::DropperEa, |c, _, _| c.dropper_ea.unwrap_or(0.0)),
    (V::ClampContact, |c, _, _| c.clamp_mass_contact),
    (V::ClampMessenger, |c, _, _| c.clamp_mass_messenger),
    (V::SteadyArmMass, |c, _, _| c.steady_arm_mass),
    (V::SteadyArmStiffness, |c, _, _| c.steady_arm_stiffness),
    (V::MessengerSupportStiffness, |c, _, _| c.messenger_support_stiffness),
    (V::Alpha, |c, _, _| c.rayleigh_alpha),
    (V::Beta, |c, _, _| c.rayleigh_beta),
    (V::ElementLength, |c, _, _| c.element_length),
    (V::FirstSpan, |c, _, _| (c.evaluated_spans.start + 1) as f64),
    (V::LastSpan, |c, _, _| c.evaluated_spans.end as f64),
    (V::Stages, |_, p, _| p.stages.len() as f64),
    (V::M1, |_, p, _| p.stages.first().map_or(0.0, |s| s.mass)),
    (V::K1, |_, p, _| p.stages.first().map_or(0.0, |s| s.stiffness)),
    (V::C1, |_, p, _| p.stages.first().map_or(0.0, |s| s.damping)),
    (V::M2, |_, p, _| p.stages.get(1).map_or(0.0, |s| s.mass)),
    (V::K2, |_, p, _| p.stages.get(1).map_or(0.0, |s| s.stiffness)),
    (V::C2, |_, p, _| p.stages.get(1).map_or(0.0, |s| s.damping)),
    (V::M3, |_, p, _| p.stages.get(2).map_or(0.0, |s| s.mass)),
    (V::K3, |_, p, _| p.stages.get(2).map_or(0.0, |s| s.stiffness)),
    (V::C3, |_, p, _| p.stages.get(2).map_or(0.0, |s| s.damping)),
    (V::StaticUplift, |_, p, _| p.static_uplift),
    (V::AeroCoefficient, |_, p, _| p.aero_coefficient),
    (V::RhoInf, |_, _, rho| rho),
];

/// The `<parameter>.used` variables, in the order of [`USED`], declared like their
/// parameter (type, quantity) from its declaration in `declared`.
fn used_variables(declared: &[Variable]) -> Vec<Variable> {
    USED.iter()
        .enumerate()
        .map(|(i, &(parameter, _))| {
            let p = &declared[parameter as usize];
            let used = match p.start {
                railfmu_fmi::Value::Integer(_) => Variable::integer(USED_BASE + i as u32, format!("{}.used", p.name), 0),
                _ => Variable { quantity: p.quantity, ..Variable::real(USED_BASE + i as u32, format!("{}.used", p.name), 0.0) },
            };
            used.calculated_parameter().describe(
                "Value in force of the parameter named without .used: its own where set, else the line's or the pantograph's (per span or support: the largest; a stage the pantograph lacks: 0)",
            )
        })
        .collect()
}

const DOCUMENTATION: &str = include_str!("pantograph_catenary.html");

/// The PantographCatenary FMU.
pub struct PantographCatenary {
    run: Option<Run>,
    /// What the last initialisation found the user should know (see
    /// [`PantographCatenary::experiment_warnings`]).
    warnings: Vec<String>,
}

impl Clone for PantographCatenary {
    fn clone(&self) -> Self {
        PantographCatenary { run: self.run.clone(), warnings: self.warnings.clone() }
    }
}

impl PantographCatenary {
    /// The warnings of an experiment on `run`: a stop time beyond the end of the
    /// line at the start speed (the step that reaches the end is discarded, and the
    /// last span's end effects, the contact force rising towards the anchor, are no
    /// part of any line's behaviour), and an evaluation section that takes in the
    /// first or the last span, where those end effects are.
    fn experiment_warnings(run: &Run, ctx: &Context) -> Vec<String> {
        let mut warnings = Vec::new();
        let (length, speed) = (run.line.length(), run.inputs.speed);
        if let Some(stop) = ctx.stop_time {
            // Also at speed 0 (never reaches it) nothing to say.
            let end = ctx.start_time + (length - run.x) / speed;
            if speed > 0.0 && stop > end {
                warnings.push(format!(
                    "the stop time {stop} s lies beyond the end of the line: at the start speed {speed:.3} m/s the first pantograph, starting at {:.2} m, reaches the end of the modelled catenary ({length:.2} m) at t = {end:.3} s, where the step that would take it further is discarded; the statistics cover only stats.first_span to stats.last_span",
                    run.x
                ));
            }
        }
        let spans = &run.catenary.evaluated_spans;
        let last = run.catenary.spans.len();
        if spans.start == 0 || spans.end == last {
            warnings.push(format!(
                "the statistics evaluate spans {} to {} of {last}, which include the {} span: the end effects there (the contact force rises towards the anchor) are in them; EN 50318 evaluates spans away from both ends",
                spans.start + 1,
                spans.end,
                if spans.start == 0 && spans.end == last {
                    "first and the last"
                } else if spans.start == 0 {
                    "first"
                } else {
                    "last"
                }
            ));
        }
        warnings
    }
}

/// One raised pantograph of the train.
#[derive(Clone)]
struct Unit {
    pantograph: Pantograph,
    stats: ContactStatistics,
    /// Distance behind the first pantograph [m] (0 for the first).
    offset: f64,
    /// Contact force at the end of the last step [N].
    force: f64,
}

/// Everything an initialized instance holds.
struct Run {
    catenary: CatenaryDesign,
    line: Box<dyn ContactWire>,
    /// The raised pantographs, the first (leading) one first.
    units: Vec<Unit>,
    formulation: Formulation,
    contact_stiffness: f64,
    /// Head height at which the pantograph delivers its static uplift (u = 0): the
    /// mean static height of the contact wire [m].
    head_ref: f64,
    /// Half length of the pan-head across the track [m].
    head_half_width: f64,
    /// The fixed point whose uplift `probe.uplift` reports [m].
    probe: f64,
    /// Contact point of the first pantograph along the line [m].
    x: f64,
    /// Largest integration step, `solver.step` [s].
    max_step: f64,
    /// The integrator's ρ∞ (`solver.rho_inf` or the formulation's default).
    rho_inf: f64,
    /// The inputs at the last communication point, where the next step's ramps
    /// start (and what the outputs were computed with).
    inputs: Inputs,
    /// Indices and positions of the supports of the evaluation section.
    supports: Vec<(usize, f64)>,
}

impl Clone for Run {
    fn clone(&self) -> Self {
        Run {
            catenary: self.catenary.clone(),
            line: self.line.boxed_clone(),
            units: self.units.clone(),
            formulation: self.formulation,
            contact_stiffness: self.contact_stiffness,
            head_ref: self.head_ref,
            head_half_width: self.head_half_width,
            probe: self.probe,
            x: self.x,
            max_step: self.max_step,
            rho_inf: self.rho_inf,
            inputs: self.inputs,
            supports: self.supports.clone(),
        }
    }
}

/// The catenary and pantograph designs: the preset's, or the line and pantograph
/// files (a relative path is in `resources`), overridden by every design parameter
/// that is set (not negative).
pub fn designs(values: &Values, resources: &Path) -> Result<(CatenaryDesign, PantographDesign), String> {
    let preset = Preset::from_name(values.string(V::Preset))?;
    let file = |v: V| Some(values.string(v).trim()).filter(|f| !f.is_empty()).map(|f| super::resolve_resource(resources, f));
    let mut c = match file(V::CatenaryFile) {
        Some(path) => CatenaryDesign::read(&path).map_err(|e| format!("catenary.file: {e}"))?,
        None => preset.catenary(),
    };
    let mut p = match file(V::PantographFile) {
        Some(path) => PantographDesign::read(&path).map_err(|e| format!("pantograph.file: {e}"))?,
        None => preset.pantograph(),
    };
    let set = |v: V, target: &mut f64| {
        let x = values.real(v);
        if x >= 0.0 {
            *target = x;
        }
    };
    // Applied to every span or support; -1 (or any negative value) keeps the line's.
    let given = |v: V| Some(values.real(v)).filter(|x| *x >= 0.0);
    let spans = values.integer(V::Spans);
    if spans >= 0 {
        c.set_span_count(spans as usize)?;
    }
    if let Some(l) = given(V::SpanLength) {
        c.set_span_length(l);
    }
    set(V::CwMass, &mut c.contact_wire.mass_per_length);
    set(V::CwTension, &mut c.contact_wire.tension);
    set(V::CwEa, &mut c.contact_wire.ea);
    set(V::CwEi, &mut c.contact_wire.ei);
    set(V::MwMass, &mut c.messenger_wire.mass_per_length);
    set(V::MwTension, &mut c.messenger_wire.tension);
    set(V::MwEa, &mut c.messenger_wire.ea);
    set(V::MwEi, &mut c.messenger_wire.ei);
    if let Some(e) = given(V::Encumbrance) {
        c.set_encumbrance(e);
    }
    set(V::CwHeight, &mut c.contact_wire_height);
    if let Some(p) = given(V::Presag) {
        c.set_presag(p);
    }
    let droppers = values.string(V::Droppers).trim();
    if !droppers.is_empty() {
        let positions: Vec<f64> = droppers
            .split(',')
            .map(|s| s.trim().parse::<f64>().map_err(|_| format!("catenary.droppers: \"{}\" is not a number", s.trim())))
            .collect::<Result<_, _>>()?;
        // Bounded before it reaches every span.
        if positions.len() > crate::catenary::design::MAX_DROPPERS_PER_SPAN {
            return Err(format!("catenary.droppers: {} droppers, more than {} per span", positions.len(), crate::catenary::design::MAX_DROPPERS_PER_SPAN));
        }
        c.set_droppers(&positions);
    }
    set(V::DropperMass, &mut c.dropper_mass_per_length);
    set(V::DropperStiffness, &mut c.dropper_stiffness);
    let ea = values.real(V::DropperEa);
    if ea == 0.0 {
        c.dropper_ea = None;
    } else if ea > 0.0 {
        c.dropper_ea = Some(ea);
    }
    set(V::ClampContact, &mut c.clamp_mass_contact);
    set(V::ClampMessenger, &mut c.clamp_mass_messenger);
    set(V::SteadyArmMass, &mut c.steady_arm_mass);
    set(V::SteadyArmStiffness, &mut c.steady_arm_stiffness);
    set(V::MessengerSupportStiffness, &mut c.messenger_support_stiffness);
    set(V::Alpha, &mut c.rayleigh_alpha);
    set(V::Beta, &mut c.rayleigh_beta);
    set(V::ElementLength, &mut c.element_length);
    let (first, last) = (values.integer(V::FirstSpan), values.integer(V::LastSpan));
    let start = if first >= 0 { first as usize } else { c.evaluated_spans.start + 1 };
    let end = if last >= 0 { last as usize } else { c.evaluated_spans.end };
    if start == 0 {
        return Err("stats.first_span counts from 1".into());
    }
    c.evaluated_spans = start - 1..end;
    let stages = values.integer(V::Stages);
    if stages >= 0 {
        let n = stages as usize;
        if !(1..=3).contains(&n) {
            return Err(format!("pantograph.masses must be 1 to 3 (got {n}; more masses through pantograph.file)"));
        }
        p.stages.resize(n, Stage { mass: FROM_PRESET, stiffness: FROM_PRESET, damping: FROM_PRESET });
    }
    // The parameters reach the first three masses.
    let triples = [(V::M1, V::K1, V::C1), (V::M2, V::K2, V::C2), (V::M3, V::K3, V::C3)];
    for (i, (s, (m, k, cc))) in p.stages.iter_mut().zip(triples).enumerate() {
        set(m, &mut s.mass);
        set(k, &mut s.stiffness);
        set(cc, &mut s.damping);
        if s.mass < 0.0 || s.stiffness < 0.0 || s.damping < 0.0 {
            return Err(format!("pantograph stage {} is not in the pantograph: set pantograph.m{0}, k{0}, c{0}", i + 1));
        }
    }
    set(V::StaticUplift, &mut p.static_uplift);
    let aero = values.real(V::AeroCoefficient);
    if aero >= 0.0 {
        p.aero_coefficient = aero;
    }
    c.validate()?;
    p.validate()?;
    Ok((c, p))
}

/// The ANCF catenary of [`crate::catenary::dynamics`] as the contact sees it.
#[derive(Clone)]
struct AncfLine {
    cat: Catenary,
}

impl AncfLine {
    fn new(design: &CatenaryDesign, options: Options) -> Result<AncfLine, String> {
        Ok(AncfLine { cat: Catenary::new(design, options).map_err(|e| e.to_string())? })
    }
}

impl ContactWire for AncfLine {
    fn length(&self) -> f64 {
        self.cat.extent().1
    }
    fn static_height(&self, x: f64) -> f64 {
        match (self.cat.contact_wire_height(x), self.cat.uplift_at(x)) {
            (Ok(z), Ok(u)) => z - u,
            _ => f64::NAN,
        }
    }
    fn uplift(&self, x: f64) -> f64 {
        self.cat.uplift_at(x).unwrap_or(f64::NAN)
    }
    fn support_uplift(&self) -> Vec<f64> {
        self.cat.support_uplift()
    }
    fn step(&mut self, heads: &[Head], formulation: Formulation, stiffness: f64) -> Result<Vec<f64>, String> {
        let loads: Vec<ContactLoad> =
            heads.iter().map(|h| ContactLoad::Head { x: h.x, head_free: h.free, head_compliance: h.compliance, formulation, stiffness }).collect();
        Ok(self.cat.step_loads(&loads).map_err(|e| e.to_string())?.iter().map(|o| o.force).collect())
    }
    fn set_step(&mut self, h: f64) -> Result<(), String> {
        self.cat.set_step(h).map_err(|e| e.to_string())
    }
    fn write(&self, w: &mut StateWriter) {
        self.cat.write(w)
    }
    fn read(&mut self, r: &mut StateReader) -> Result<(), String> {
        self.cat.read(r).map_err(|e| e.to_string())
    }
    fn boxed_clone(&self) -> Box<dyn ContactWire> {
        // Shares the factorisation; the state and the workspace are copied.
        Box::new(self.clone())
    }
}

impl Run {
    fn new(values: &Values, resources: &Path) -> Result<Run, String> {
        let (catenary, pdesign) = designs(values, resources)?;
        let h = values.real(V::Step);
        let formulation = Formulation::from_name(values.string(V::Formulation))?;
        let contact_stiffness = values.real(V::ContactStiffness);
        let x0 = values.real(V::StartPosition);
        let speed = values.real(V::Speed);
        if speed < 0.0 {
            return Err(format!("speed {speed} m/s is negative: the pantograph runs forwards only"));
        }
        let rho_inf = match values.real(V::RhoInf) {
            AUTO_RHO_INF => match formulation {
                Formulation::Elastic => 1.0,
                // The moving index-3 constraint's multiplier needs the strongest
                // damping of the highest frequencies to stay bounded at the default
                // mesh and step (ρ∞ = 0.5 diverges there at 2 ms, not at 1 ms).
                Formulation::Constraint => 0.0,
            },
            r => r,
        };
        GeneralizedAlpha::validate(rho_inf)?;
        let nonlinear = match values.string(V::Wires).trim() {
            "linearised" | "linearized" => false,
            "exact" => true,
            other => return Err(format!("unknown catenary.wires \"{other}\" (known: linearised, exact)")),
        };
        let options = Options { step: h, rho_inf, nonlinear, ..Options::default() };
        let line: Box<dyn ContactWire> = Box::new(AncfLine::new(&catenary, options)?);
        if x0 >= line.length() {
            return Err(format!("pantograph.start_position {x0} m is not on the catenary (it ends at {} m)", line.length()));
        }
        let count = values.integer(V::PantographCount);
        if !(1..=PANTOGRAPHS as i32).contains(&count) {
            return Err(format!("pantograph.count must be 1 to {PANTOGRAPHS} (got {count})"));
        }
        let mut offsets = vec![0.0];
        for k in 1..count as usize {
            let offset = values.real(Refs::of(k).offset.unwrap());
            if !(offset > offsets[k - 1]) {
                return Err(format!(
                    "pantograph[{}].offset = {offset} m: each pantograph must be further behind the first than the one before ({} m)",
                    k + 1,
                    offsets[k - 1]
                ));
            }
            offsets.push(offset);
        }
        let last = offsets[offsets.len() - 1];
        if x0 < last {
            return Err(format!(
                "pantograph.start_position {x0} m puts pantograph[{}] {last} m behind it off the catenary: start at {last} m or further",
                offsets.len()
            ));
        }
        let head_half_width = values.real(V::HeadHalfWidth);
        let probe = values.real(V::ProbePosition);
        if !(0.0..=line.length()).contains(&probe) {
            return Err(format!("probe.position {probe} m is not on the catenary (0 m to {} m)", line.length()));
        }
        // The static uplift is the force with the head at the contact wire's mean
        // static height z_ref (the springs' preload): so the mean contact force over a
        // span tends to the uplift as the speed tends to 0, as for a real pantograph
        // set to its nominal force at the working height. At the start each head rests
        // on the wire under it, in static equilibrium (the line at its static state:
        // the other heads' static forces are not on it yet).
        let samples = (line.length() / 0.5).ceil().max(1.0) as usize;
        let head_ref = (0..samples).map(|i| line.static_height((i as f64 + 0.5) * line.length() / samples as f64)).sum::<f64>() / samples as f64;
        let (s0, s1) = catenary.evaluation_section();
        let inputs = Inputs::of(values);
        let mut units = Vec::with_capacity(offsets.len());
        for (k, &offset) in offsets.iter().enumerate() {
            let uplift0 = pdesign.uplift(speed) + inputs.uplift_force(k);
            let mut pantograph = Pantograph::new(&pdesign, uplift0, GeneralizedAlpha::new(rho_inf), h);
            let xk = x0 - offset;
            let base = inputs.base_z(k);
            let wire = line.static_height(xk) + line.uplift(xk) - head_ref;
            let stiffness = pantograph.static_stiffness();
            let head = match formulation {
                // The penalty spring is in series: F = (U − K (δw − z_b)) / (1 + K/k_c).
                Formulation::Elastic => wire + (uplift0 - stiffness * (wire - base)) / (1.0 + stiffness / contact_stiffness) / contact_stiffness,
                Formulation::Constraint => wire,
            };
            let force = pantograph.set_static(head, uplift0, base);
            let mut stats = ContactStatistics::new(h, (s0, s1))?;
            stats.start_at(force);
            units.push(Unit { pantograph, stats, offset, force });
        }
        let positions = catenary.support_positions();
        let supports = (catenary.evaluated_spans.start..=catenary.evaluated_spans.end).map(|i| (i, positions[i])).collect();
        let run =
            Run { catenary, line, units, formulation, contact_stiffness, head_ref, head_half_width, probe, x: x0, max_step: h, rho_inf, inputs, supports };
        Ok(run)
    }

    /// The uplift force on the lowest frame of pantograph `k` for the inputs `u` [N].
    fn uplift_force(&self, u: &Inputs, k: usize) -> f64 {
        self.units[k].pantograph.design().uplift(u.speed) + u.uplift_force(k)
    }

    /// Lateral position of the contact point of pantograph `k` on its pan-head [m],
    /// at `x` along the line (its own contact point) with its base at `base_y`.
    fn lateral(&self, x: f64, base_y: f64) -> f64 {
        self.catenary.stagger_at(x).unwrap_or(f64::NAN) - base_y
    }

    /// Sets the step of catenary and pantograph [s].
    fn set_step(&mut self, h: f64) -> Result<(), String> {
        self.line.set_step(h)?;
        for unit in &mut self.units {
            unit.pantograph.set_step(h);
        }
        Ok(())
    }

    /// One integration step of `h`, the inputs ramped from `from` to `to` over it
    /// and the bases moving at `vb` (per pantograph): the contact points move by the
    /// mean speed (exact for the linear ramp), uplift and base act at the end of the
    /// step (where the method's equations hold). All pan-heads and the line are
    /// solved together.
    fn step(&mut self, h: f64, from: &Inputs, to: &Inputs, vb: &[f64]) -> Result<(), String> {
        let x1 = self.x + h * (0.5 * (from.speed + to.speed));
        if x1 > self.line.length() {
            return Err(format!(
                "the pantograph ran off the modelled catenary, which ends at x = {:.2} m (stop earlier, start further back or model more spans)",
                self.line.length()
            ));
        }
        let mut predictions = Vec::with_capacity(self.units.len());
        let mut heads = Vec::with_capacity(self.units.len());
        for (k, unit) in self.units.iter().enumerate() {
            let xk = x1 - unit.offset;
            let lateral = self.lateral(xk, to.base_y(k));
            if !(lateral.abs() <= self.head_half_width) {
                return Err(format!(
                    "dewirement: the contact wire would be {lateral:.3} m from the centre of the pan-head of {} at x = {xk:.2} m, beyond its half width pantograph.head_half_width = {} m (stagger {:.3} m, base_y {:.3} m)",
                    name(k),
                    self.head_half_width,
                    self.catenary.stagger_at(xk).unwrap_or(f64::NAN),
                    to.base_y(k)
                ));
            }
            let prediction = unit.pantograph.predict(self.uplift_force(to, k), (to.base_z(k), vb[k]));
            heads.push(Head { x: xk, free: self.head_ref + prediction.head_free(), compliance: prediction.head_compliance() });
            predictions.push(prediction);
        }
        let forces = self.line.step(&heads, self.formulation, self.contact_stiffness)?;
        for (k, &force) in forces.iter().enumerate() {
            // A contact force of this size is no pantograph's: the integration diverged
            // (the constraint contact's multiplier can, with too little numerical damping).
            if !(force.abs() < DIVERGED_FORCE) {
                return Err(format!(
                    "the contact force of {} diverged ({force:.3e} N) at x = {:.2} m: with contact.formulation = CCF lower solver.rho_inf (0 damps most) or solver.step, or use ECF",
                    name(k),
                    heads[k].x
                ));
            }
        }
        let formulation = self.formulation;
        for ((unit, prediction), &force) in self.units.iter_mut().zip(&predictions).zip(&forces) {
            unit.pantograph.advance(prediction, force);
            unit.stats.push_step(h, (self.x - unit.offset, unit.force), (x1 - unit.offset, force), |f| contact_lost(formulation, f));
            unit.force = force;
        }
        self.x = x1;
        // A support's uplift counts for the pantograph nearest to it (with one, all).
        let uplifts = self.line.support_uplift();
        for &(i, xs) in &self.supports {
            let nearest = (0..self.units.len()).min_by(|&a, &b| {
                let d = |k: usize| (x1 - self.units[k].offset - xs).abs();
                d(a).total_cmp(&d(b))
            });
            self.units[nearest.unwrap()].stats.push_support_uplift(uplifts[i]);
        }
        Ok(())
    }

    fn lost(&self, k: usize) -> bool {
        contact_lost(self.formulation, self.units[k].force)
    }
}

/// How the messages name pantograph `k` (0: the first).
fn name(k: usize) -> String {
    if k == 0 {
        "the first pantograph".into()
    } else {
        format!("pantograph[{}]", k + 1)
    }
}

/// Whether the contact force `force` [N] means that the pan-head has left the wire:
/// only the penalty contact separates (the constraint's multiplier may pull).
fn contact_lost(formulation: Formulation, force: f64) -> bool {
    formulation == Formulation::Elastic && force <= 0.0
}

impl Model for PantographCatenary {
    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "PantographCatenary",
            description: "Pantograph running under an overhead contact line: ANCF contact and messenger wires with droppers, lumped-mass pantograph, penalty or constraint contact, EN 50318 contact-force statistics",
            version: env!("CARGO_PKG_VERSION"),
            author: "railfmu",
            variables: variables(),
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 8.0, tolerance: 1e-6, step_size: 2e-3 },
            documentation: DOCUMENTATION,
            resources: Preset::ALL.iter().flat_map(|p| p.files()).collect(),
            capabilities: railfmu_fmi::Capabilities::default(),
        }
    }

    fn new() -> Self {
        PantographCatenary { run: None, warnings: Vec::new() }
    }

    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    fn initialize(&mut self, ctx: &Context, values: &mut Values) -> Result<(), String> {
        let run = Run::new(values, &ctx.resources)?;
        self.warnings = Self::experiment_warnings(&run, ctx);
        values.set_real(V::LineLength, run.line.length());
        values.set_real(V::WaveSpeed, run.catenary.contact_wire.wave_speed());
        let pantograph = run.units[0].pantograph.design();
        for (i, &(parameter, in_force)) in USED.iter().enumerate() {
            let x = in_force(&run.catenary, pantograph, run.rho_inf);
            let vr = USED_BASE + i as u32;
            match values.get(parameter as u32) {
                Some(railfmu_fmi::Value::Integer(_)) => values.put(vr, railfmu_fmi::Value::Integer(x as i32)),
                _ => values.set_real(vr, x),
            }
        }
        self.run = Some(run);
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, values: &Values, t: f64, h: f64) -> StepOutcome {
        let run = self.run.as_mut().expect("initialized before stepping");
        if let Some(discard) = super::exceeds_step_budget(t, h, run.max_step, "solver.step", MAX_SUBSTEPS_PER_CALL) {
            return discard;
        }
        if h < MIN_STEP {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("the communication step {h} s is shorter than the shortest integration step {MIN_STEP} s"),
                terminal: false,
            };
        }
        let to = Inputs::of(values);
        // Also catches NaN.
        if !(to.speed >= 0.0) {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("speed {} m/s is negative: the pantograph runs forwards only", to.speed),
                terminal: true,
            };
        }
        let (n, hs) = substeps(h, run.max_step);
        if let Err(reason) = run.set_step(hs) {
            return StepOutcome::Discard { reached: t, reason, terminal: false };
        }
        // Every input moves linearly over the communication step from its value at
        // the start to the one set for this step; the base at the constant rate that
        // gives.
        let from = run.inputs;
        let vb: Vec<f64> = (0..run.units.len()).map(|k| (to.base_z(k) - from.base_z(k)) / h).collect();
        for i in 0..n {
            let (a, b) = (from.towards(&to, i, n), from.towards(&to, i + 1, n));
            if let Err(reason) = run.step(hs, &a, &b, &vb) {
                run.inputs = a;
                return StepOutcome::Discard { reached: t + i as f64 * hs, reason, terminal: true };
            }
        }
        run.inputs = to;
        StepOutcome::Completed
    }

    fn update_outputs(&self, values: &mut Values) {
        let Some(run) = self.run.as_ref() else { return };
        values.set_real(V::ProbeUplift, run.line.uplift(run.probe));
        for (k, unit) in run.units.iter().enumerate() {
            let r = Refs::of(k);
            let x = run.x - unit.offset;
            values.set_real(r.force, unit.force);
            values.set_real(r.force_filtered, unit.stats.filtered);
            values.put(r.loss, railfmu_fmi::Value::Boolean(run.lost(k)));
            values.set_real(r.position, x);
            // With the inputs the state was reached with, not those set since: the
            // outputs depend on the inputs only through the state (no direct
            // feedthrough, as the ModelStructure declares).
            values.set_real(r.lateral, run.lateral(x, run.inputs.base_y(k)));
            // The penalty model's head overlaps the wire by F/k_c; report its surface.
            let overlap = if run.formulation == Formulation::Elastic { unit.force.max(0.0) / run.contact_stiffness } else { 0.0 };
            values.set_real(r.head_z, run.head_ref + unit.pantograph.head() - overlap);
            values.set_real(r.uplift, run.line.uplift(x));
            values.set_real(r.base_force, unit.pantograph.base_force(run.uplift_force(&run.inputs, k)));
            let s = unit.stats.summary();
            let stats = [s.mean, s.std, s.max, s.min, s.stat_max, s.stat_min, s.loss_percent, s.support_uplift_max];
            for (vr, value) in r.stats.into_iter().zip(stats) {
                values.set_real(vr, value);
            }
        }
    }

    fn write_state(&self, w: &mut StateWriter) {
        w.bool(self.run.is_some());
        if let Some(run) = &self.run {
            w.f64(run.x);
            w.f64s(&run.inputs.as_vec());
            // One block per pantograph; their number follows from the parameters.
            for unit in &run.units {
                w.f64(unit.force);
                unit.pantograph.write(w);
                w.f64s(&unit.stats.state());
            }
            run.line.write(w);
        }
    }

    fn read_state(&mut self, r: &mut StateReader, ctx: &Context, values: &Values) -> Result<(), String> {
        if !r.bool()? {
            self.run = None;
            return Ok(());
        }
        // Rebuild from the restored parameters, then overwrite the dynamic state.
        let mut run = Run::new(values, &ctx.resources)?;
        run.x = r.f64()?;
        let mut inputs = run.inputs.as_vec();
        r.f64s_into(&mut inputs)?;
        if !inputs.iter().all(|v| v.is_finite()) {
            return Err("the FMU state holds inputs that are not finite".into());
        }
        run.inputs = Inputs::from_slice(&inputs);
        for unit in &mut run.units {
            unit.force = r.f64()?;
            if !unit.force.is_finite() {
                return Err("the FMU state holds a contact force that is not finite".into());
            }
            unit.pantograph.read(r)?;
            let mut stats = unit.stats.state();
            r.f64s_into(&mut stats)?;
            unit.stats.set_state(&stats)?;
        }
        run.line.read(r)?;
        self.run = Some(run);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use railfmu_fmi::Value;

    fn start_values() -> Values {
        Values::from_start(&variables())
    }

    /// The 2002 preset cut to two spans of 60 m (quick in a debug build).
    fn two_spans() -> Values {
        let mut v = start_values();
        v.put(V::Spans as u32, Value::Integer(2));
        v.put(V::FirstSpan as u32, Value::Integer(1));
        v.put(V::LastSpan as u32, Value::Integer(2));
        v
    }

    #[test]
    fn declaration_is_consistent() {
        PantographCatenary::info().validate().unwrap();
        assert_eq!(variables().len(), USED_BASE as usize + USED.len());
        // The trailing pantographs' references in their declared order.
        let vars = variables();
        for k in 1..PANTOGRAPHS {
            let r = Refs::of(k);
            assert_eq!(vars[r.offset.unwrap() as usize].name, format!("pantograph[{}].offset", k + 1));
            assert_eq!(vars[r.stats[7] as usize].name, format!("pantograph[{}].stats.support_uplift_max", k + 1));
        }
    }

    #[test]
    fn presets_and_overrides() {
        let mut v = start_values();
        let (c, p) = designs(&v, Path::new(".")).unwrap();
        assert_eq!(c, Preset::En50318_2002.catenary());
        assert_eq!(p, Preset::En50318_2002.pantograph());
        v.put(V::Preset as u32, Value::String("EN50318-2018-simple".into()));
        v.set_real(V::CwTension, 25_000.0);
        v.put(V::Droppers as u32, Value::String("5, 27.5, 50".into()));
        let (c, p) = designs(&v, Path::new(".")).unwrap();
        assert_eq!(c.contact_wire.tension, 25_000.0);
        assert_eq!(c.spans[7].length, 55.0);
        assert_eq!(c.spans[7].droppers, vec![5.0, 27.5, 50.0]);
        assert_eq!(p.stages.len(), 3);
    }

    #[test]
    fn bad_input_gives_clear_errors() {
        let err = |f: &dyn Fn(&mut Values)| {
            let mut v = start_values();
            f(&mut v);
            let mut m = PantographCatenary::new();
            let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
            m.initialize(&ctx, &mut v).unwrap_err()
        };
        assert!(err(&|v| v.put(V::Preset as u32, Value::String("EN50318-1999".into()))).contains("unknown preset"));
        assert!(err(&|v| v.put(V::Spans as u32, Value::Integer(0))).contains("spans"));
        assert!(err(&|v| v.put(V::Droppers as u32, Value::String("10, 5".into()))).contains("must increase"));
        assert!(err(&|v| v.put(V::Droppers as u32, Value::String("5, 65".into()))).contains("outside the span"));
        assert!(err(&|v| v.put(V::Droppers as u32, Value::String("5, x".into()))).contains("not a number"));
        assert!(err(&|v| v.set_real(V::Speed, -1.0)).contains("negative"));
        assert!(err(&|v| v.put(V::Formulation as u32, Value::String("XYZ".into()))).contains("ECF, CCF"));
        assert!(err(&|v| v.set_real(V::StartPosition, 1000.0)).contains("not on the catenary"));
        assert!(err(&|v| v.set_real(V::ProbePosition, 1000.0)).contains("probe.position 1000 m is not on the catenary"));
    }

    /// The presets' shipped files give the presets; a bad file fails the
    /// initialisation with the parameter, the file, the key and the reason.
    #[test]
    fn line_and_pantograph_files() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/catenary");
        let mut v = start_values();
        v.put(V::Preset as u32, Value::String("EN50318-2002".into()));
        v.put(V::CatenaryFile as u32, Value::String("lines/EN50318-2018-simple.json".into()));
        v.put(V::PantographFile as u32, Value::String("pantographs/EN50318-2018.json".into()));
        let (c, p) = designs(&v, &dir).unwrap();
        assert_eq!((c, p), (Preset::En50318_2018Simple.catenary(), Preset::En50318_2018Simple.pantograph()));
        let tmp = std::env::temp_dir().join(format!("railfmu-line-{}.json", std::process::id()));
        std::fs::write(&tmp, crate::catenary::design::LINE_2002.1.replace("\"tension\": 20000.0", "\"tension\": 20000.0, \"tensoin\": 1")).unwrap();
        let mut v = start_values();
        v.put(V::CatenaryFile as u32, Value::String(tmp.display().to_string()));
        let mut m = PantographCatenary::new();
        let ctx = Context { resources: dir.clone(), tolerance: None, start_time: 0.0, stop_time: None };
        let e = m.initialize(&ctx, &mut v).unwrap_err();
        assert!(e.starts_with("catenary.file: ") && e.contains(&tmp.display().to_string()) && e.contains("unknown field `tensoin`"), "{e}");
        std::fs::remove_file(&tmp).unwrap();
        v.put(V::CatenaryFile as u32, Value::String("lines/none.json".into()));
        let e = m.initialize(&ctx, &mut v).unwrap_err();
        assert!(e.contains("lines/none.json"), "{e}");
        // The parameters reach the first three masses of a longer pantograph.
        let mut v = start_values();
        v.set_real(V::M1, 9.0);
        v.put(V::Stages as u32, Value::Integer(1));
        v.set_real(V::K1, 80.0);
        let (_, p) = designs(&v, &dir).unwrap();
        assert_eq!((p.stages.len(), p.stages[0].mass, p.stages[0].stiffness), (1, 9.0, 80.0));
    }

    #[test]
    fn running_off_the_catenary_is_a_discard() {
        let mut v = two_spans();
        v.set_real(V::StartPosition, 110.0);
        v.set_real(V::Speed, 100.0);
        let mut m = PantographCatenary::new();
        let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
        m.initialize(&ctx, &mut v).unwrap();
        assert_eq!(m.do_step(&ctx, &v, 0.0, 0.05), StepOutcome::Completed);
        match m.do_step(&ctx, &v, 0.05, 0.1) {
            StepOutcome::Discard { reason, terminal, reached } => {
                assert!(reason.contains("ran off the modelled catenary"), "{reason}");
                assert!(terminal);
                // The end (120 m) is reached at t = 0.1 s: the last valid step ends within one solver step of it.
                assert!((0.1 - 2e-3 - 1e-9..=0.1 + 1e-9).contains(&reached), "{reached}");
            }
            other => panic!("{other:?}"),
        }
    }

    /// A stop time past the point where the pantograph, at its start speed, reaches
    /// the end of the line gives a warning naming the line's length and that time;
    /// one before it does not. An evaluation section with an end span warns too.
    #[test]
    fn stop_time_beyond_the_line_warns() {
        let mut v = two_spans();
        v.set_real(V::StartPosition, 110.0);
        v.set_real(V::Speed, 100.0);
        let mut m = PantographCatenary::new();
        let at = |stop: f64| Context { resources: ".".into(), tolerance: None, start_time: 1.0, stop_time: Some(stop) };
        // 10 m left at 100 m/s from t = 1 s: the end at t = 1.1 s.
        m.initialize(&at(1.2), &mut v).unwrap();
        let w = m.warnings();
        assert!(w.iter().any(|w| w.contains("(120.00 m) at t = 1.100 s") && w.contains("stop time 1.2 s")), "{w:?}");
        // The two spans evaluated are the first and the last.
        assert!(w.iter().any(|w| w.contains("spans 1 to 2 of 2") && w.contains("first and the last")), "{w:?}");
        m.initialize(&at(1.09), &mut v).unwrap();
        assert!(!m.warnings().iter().any(|w| w.contains("stop time")), "{:?}", m.warnings());
        // Three spans, the middle one evaluated, no stop time: nothing to say.
        v.put(V::Spans as u32, Value::Integer(3));
        v.put(V::FirstSpan as u32, Value::Integer(2));
        v.set_real(V::StartPosition, 0.0);
        m.initialize(&Context { stop_time: None, ..at(0.0) }, &mut v).unwrap();
        assert_eq!(m.warnings(), Vec::<String>::new());
    }

    /// Every parameter whose start value −1 stands for the line's or the pantograph's
    /// value has a `<parameter>.used` that initialisation sets to the value in force:
    /// the EN 50318:2002 reference model's (its published tables: wires, droppers,
    /// supports, damping, the two-mass pantograph) where left at −1, the parameter's
    /// where set.
    #[test]
    fn values_in_force_are_published() {
        use railfmu_fmi::Causality;
        let vars = variables();
        let sentinels: Vec<&Variable> =
            vars.iter().filter(|v| v.causality == Causality::Parameter && (v.start == Value::Real(FROM_PRESET) || v.start == Value::Integer(-1))).collect();
        assert!(sentinels.len() >= 38, "{} sentinel parameters", sentinels.len());
        for p in &sentinels {
            let used = vars.iter().find(|v| v.name == format!("{}.used", p.name)).unwrap_or_else(|| panic!("{}.used is missing", p.name));
            assert_eq!(used.causality, Causality::CalculatedParameter);
            assert_eq!(std::mem::discriminant(&used.start), std::mem::discriminant(&p.start), "{}", p.name);
            assert_eq!(used.quantity, p.quantity, "{}", p.name);
        }
        let mut v = two_spans();
        v.set_real(V::CwTension, 21_000.0);
        v.set_real(V::K2, 60.0);
        let mut m = PantographCatenary::new();
        m.initialize(&Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None }, &mut v).unwrap();
        let used = |p: V| {
            let name = format!("{}.used", vars[p as usize].name);
            match v.get(vars.iter().find(|x| x.name == name).unwrap().value_reference) {
                Some(Value::Real(x)) => *x,
                Some(Value::Integer(i)) => *i as f64,
                other => panic!("{name}: {other:?}"),
            }
        };
        use V::*;
        let expected = [
            (Spans, 2.0),
            (SpanLength, 60.0),
            (CwMass, 1.35),
            (CwTension, 21_000.0),
            (CwEi, 195.0),
            (MwMass, 1.07),
            (MwTension, 16_000.0),
            (MwEi, 131.7),
            (Encumbrance, 1.2),
            (CwHeight, 5.3),
            (Presag, 0.0),
            (DropperStiffness, 1e5),
            (SteadyArmStiffness, 300.0),
            (MessengerSupportStiffness, 5e4),
            (Alpha, 0.0125),
            (Beta, 1e-4),
            (ElementLength, 1.0),
            (FirstSpan, 1.0),
            (LastSpan, 2.0),
            (Stages, 2.0),
            (M1, 7.2),
            (K1, 4200.0),
            (C1, 10.0),
            (M2, 15.0),
            (K2, 60.0),
            (C2, 90.0),
            (M3, 0.0),
            (StaticUplift, 120.0),
            (AeroCoefficient, 0.0),
            (RhoInf, 1.0),
        ];
        for (p, x) in expected {
            assert_eq!(used(p), x, "{}.used", vars[p as usize].name);
        }
    }

    #[test]
    fn the_state_round_trips() {
        // Saved after 0.3 s, restored into a fresh instance: both continue identically.
        let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
        let mut v = two_spans();
        let mut a = PantographCatenary::new();
        a.initialize(&ctx, &mut v).unwrap();
        for i in 0..3 {
            v.set_real(V::BaseZ, 0.002 * (i + 1) as f64);
            assert_eq!(a.do_step(&ctx, &v, 0.1 * i as f64, 0.1), StepOutcome::Completed);
        }
        let mut w = StateWriter::new();
        a.write_state(&mut w);
        let bytes = w.into_inner();
        let mut b = PantographCatenary::new();
        b.read_state(&mut StateReader::new(&bytes), &ctx, &v).unwrap();
        v.set_real(V::BaseZ, -0.003);
        a.do_step(&ctx, &v, 0.3, 0.1);
        b.do_step(&ctx, &v, 0.3, 0.1);
        let (mut va, mut vb) = (v.clone(), v.clone());
        a.update_outputs(&mut va);
        b.update_outputs(&mut vb);
        for out in [V::ContactForce, V::HeadZ, V::BaseForce, V::StatsMean, V::ContactPosition] {
            assert_eq!(va.real(out), vb.real(out), "{out:?}");
        }
        assert!((va.real(V::ContactPosition) - 0.4 * 250.0 / 3.6).abs() < 1e-9);
    }

    #[test]
    fn substeps_cover_any_communication_step() {
        let s = 2e-3;
        assert_eq!(substeps(2e-3, s), (1, 2e-3));
        assert_eq!(substeps(0.1, s), (50, 2e-3));
        assert_eq!(substeps(1e-3, s), (1, 2e-3 * 0.5));
        assert_eq!(substeps(3e-3, s), (2, 2e-3 * 0.75));
        assert_eq!(substeps(5e-4, s), (1, 2e-3 * 0.25));
        // A master's step that differs in its last bits (fmpy's are differences of
        // communication points) meets the same substep, so the same factorisation.
        let jittered = (0.737 + 1e-3) - 0.737;
        assert_ne!(jittered, 1e-3);
        assert_eq!(substeps(jittered, s), (1, 1e-3));
        for h in [1.3e-3, 2.7e-3, 7.77e-3, 1e-6, 0.0123, 4.000001e-3] {
            let (n, hs) = substeps(h, s);
            assert!(hs <= s && (n - 1) as f64 * s < h, "{h}: {n} × {hs}");
            assert!((n as f64 * hs / h - 1.0).abs() < 4e-9, "{h}: {n} × {hs}");
        }
    }

    /// Communication steps of 1, 3, 0.5, 2 and 1.3 ms in turn with moving inputs: every
    /// step completes, the contact point moves by the mean of the ramped speed, and a
    /// state saved halfway continues bit-identically in a fresh instance.
    #[test]
    fn any_communication_step_and_the_state_round_trips() {
        let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
        let mut v = two_spans();
        let mut a = PantographCatenary::new();
        a.initialize(&ctx, &mut v).unwrap();
        // The speed ramps over the first step from its start value to the one set.
        let v0 = v.real(V::Speed);
        v.set_real(V::Speed, 50.0);
        assert_eq!(a.do_step(&ctx, &v, 0.0, 0.01), StepOutcome::Completed);
        let mut out = v.clone();
        a.update_outputs(&mut out);
        assert!((out.real(V::ContactPosition) - 0.01 * 0.5 * (v0 + 50.0)).abs() < 1e-12);
        let steps = [1e-3, 3e-3, 5e-4, 2e-3, 1.3e-3];
        let inputs = |v: &mut Values, k: usize| {
            v.set_real(V::BaseZ, 2e-3 * (0.3 * k as f64).sin());
            v.set_real(V::UpliftForce, 10.0 * (0.2 * k as f64).cos());
        };
        let mut t = 0.01;
        for k in 0..100 {
            inputs(&mut v, k);
            let h = steps[k % steps.len()];
            assert_eq!(a.do_step(&ctx, &v, t, h), StepOutcome::Completed, "step {k} of {h} s");
            t += h;
        }
        let mut w = StateWriter::new();
        a.write_state(&mut w);
        let bytes = w.into_inner();
        let mut b = PantographCatenary::new();
        b.read_state(&mut StateReader::new(&bytes), &ctx, &v).unwrap();
        for k in 100..150 {
            inputs(&mut v, k);
            let h = steps[k % steps.len()];
            assert_eq!(a.do_step(&ctx, &v, t, h), StepOutcome::Completed);
            assert_eq!(b.do_step(&ctx, &v, t, h), StepOutcome::Completed);
            t += h;
            let (mut va, mut vb) = (v.clone(), v.clone());
            a.update_outputs(&mut va);
            b.update_outputs(&mut vb);
            for out in [V::ContactForce, V::ContactForceFiltered, V::HeadZ, V::Uplift, V::BaseForce, V::StatsMean, V::StatsStd, V::ContactPosition] {
                assert_eq!(va.real(out), vb.real(out), "{out:?} after step {k}");
            }
        }
        // (To the substeps' rounding, at most 4e-9 of each step.)
        let mut out = v.clone();
        a.update_outputs(&mut out);
        let expected = 0.01 * 0.5 * (v0 + 50.0) + 50.0 * (t - 0.01);
        assert!((out.real(V::ContactPosition) - expected).abs() < 4e-9 * expected, "{} vs {expected}", out.real(V::ContactPosition));
    }

    /// Two pantographs 30 m apart: `contact.lateral` of each is the stagger of the
    /// 2002 line (±0.2 m alternating, straight between the supports 60 m apart) at
    /// its own contact point less its base's lateral position, to rounding; a state
    /// saved with both continues identically in a fresh instance; a base moved so
    /// far that the wire would leave a pan-head ends the step with a terminal discard
    /// that says dewirement.
    #[test]
    fn contact_lateral_follows_the_stagger_and_dewirement_discards() {
        let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
        let mut v = two_spans();
        let trailing = Refs::of(1);
        v.put(V::PantographCount as u32, Value::Integer(2));
        v.set_real(trailing.offset.unwrap(), 30.0);
        v.set_real(V::StartPosition, 40.0);
        v.set_real(V::BaseY, 0.1);
        v.set_real(trailing.base_y, -0.05);
        v.set_real(V::HeadHalfWidth, 0.4);
        let mut m = PantographCatenary::new();
        m.initialize(&ctx, &mut v).unwrap();
        let stagger = |x: f64| {
            let i = (x / 60.0).floor().min(1.0);
            let a = if i == 0.0 { 0.2 } else { -0.2 };
            a - 2.0 * a * (x - 60.0 * i) / 60.0
        };
        let mut t = 0.0;
        let mut saved = None;
        for k in 0..40 {
            assert_eq!(m.do_step(&ctx, &v, t, 0.02), StepOutcome::Completed, "step {k}");
            t += 0.02;
            let mut out = v.clone();
            m.update_outputs(&mut out);
            for (r, y) in [(Refs::of(0), 0.1), (trailing, -0.05)] {
                let x = out.real(r.position);
                assert!((out.real(r.lateral) - (stagger(x) - y)).abs() < 1e-12, "x = {x}: {} vs {}", out.real(r.lateral), stagger(x) - y);
            }
            assert!((out.real(V::ContactPosition) - out.real(trailing.position) - 30.0).abs() < 1e-9);
            if k == 20 {
                let mut w = StateWriter::new();
                m.write_state(&mut w);
                saved = Some((w.into_inner(), t));
            }
        }
        // Restored, it continues as the original did from the same point.
        let (bytes, t_saved) = saved.unwrap();
        let mut b = PantographCatenary::new();
        b.read_state(&mut StateReader::new(&bytes), &ctx, &v).unwrap();
        let mut a = PantographCatenary::new();
        a.read_state(&mut StateReader::new(&bytes), &ctx, &v).unwrap();
        a.do_step(&ctx, &v, t_saved, 0.02);
        b.do_step(&ctx, &v, t_saved, 0.02);
        let (mut va, mut vb) = (v.clone(), v.clone());
        a.update_outputs(&mut va);
        b.update_outputs(&mut vb);
        for vr in [trailing.force, trailing.head_z, trailing.stats[1], V::ContactForce as u32] {
            assert_eq!(va.get(vr), vb.get(vr));
        }
        assert_ne!(va.real(trailing.force), 0.0);
        // The first pantograph's head is at x ≈ 95.6 m, the stagger there 0.04 m: a
        // base 0.45 m to the right puts the wire 0.49 m from the head's centre, beyond
        // the half width of 0.4 m, partway through the step.
        v.set_real(V::BaseY, -0.45);
        match m.do_step(&ctx, &v, t, 0.02) {
            StepOutcome::Discard { reason, terminal, reached } => {
                assert!(terminal && reason.starts_with("dewirement") && reason.contains("first pantograph") && reason.contains("0.4 m"), "{reason}");
                assert!(reached > t && reached < t + 0.02, "{reached}");
            }
            other => panic!("{other:?}"),
        }
    }

    /// The filtered contact force starts at the contact force (issue 15: it started at
    /// 0 while the force was 119.8 N), for every pantograph.
    #[test]
    fn the_filtered_force_starts_at_the_force() {
        let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
        let mut v = two_spans();
        v.put(V::PantographCount as u32, Value::Integer(2));
        v.set_real(Refs::of(1).offset.unwrap(), 30.0);
        v.set_real(V::StartPosition, 40.0);
        let mut m = PantographCatenary::new();
        m.initialize(&ctx, &mut v).unwrap();
        let mut out = v.clone();
        m.update_outputs(&mut out);
        for r in [Refs::of(0), Refs::of(1)] {
            assert!(out.real(r.force) > 100.0);
            assert_eq!(out.real(r.force_filtered), out.real(r.force));
        }
        // One step on: the filter has moved from the start's force towards the new one
        // (a low-pass step response starts without over- or undershoot).
        let f0 = out.real(V::ContactForce);
        assert_eq!(m.do_step(&ctx, &v, 0.0, 2e-3), StepOutcome::Completed);
        m.update_outputs(&mut out);
        let (f1, filtered) = (out.real(V::ContactForce), out.real(V::ContactForceFiltered));
        assert!(f1 != f0 && filtered >= f0.min(f1) && filtered <= f0.max(f1), "{f0} -> {f1}: filtered {filtered}");
    }

    /// The outputs follow the inputs only through the state (no direct feedthrough,
    /// as declared): setting new inputs changes no output before the next step.
    /// `probe.uplift` is the uplift of the fixed point `probe.position`: under a
    /// pantograph standing there, that under the contact point, and it moves.
    #[test]
    fn the_probe_reports_its_point_of_the_wire() {
        let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
        let mut v = two_spans();
        v.set_real(V::Speed, 0.0);
        v.set_real(V::StartPosition, 30.0);
        v.set_real(V::ProbePosition, 30.0);
        v.set_real(V::UpliftForce, 50.0);
        let mut m = PantographCatenary::new();
        m.initialize(&ctx, &mut v).unwrap();
        for k in 0..20 {
            assert_eq!(m.do_step(&ctx, &v, k as f64 * 2e-3, 2e-3), StepOutcome::Completed);
            m.update_outputs(&mut v);
            assert_eq!(v.real(V::ProbeUplift), v.real(V::Uplift), "step {k}");
        }
        assert!(v.real(V::ProbeUplift) > 1e-4, "{}", v.real(V::ProbeUplift));
    }

    #[test]
    fn outputs_do_not_feed_through_the_inputs() {
        let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
        let mut v = two_spans();
        let mut m = PantographCatenary::new();
        m.initialize(&ctx, &mut v).unwrap();
        assert_eq!(m.do_step(&ctx, &v, 0.0, 0.01), StepOutcome::Completed);
        let mut before = v.clone();
        m.update_outputs(&mut before);
        let mut after = v.clone();
        after.set_real(V::Speed, 20.0);
        after.set_real(V::UpliftForce, 40.0);
        after.set_real(V::BaseZ, 0.01);
        m.update_outputs(&mut after);
        for out in variables().iter().filter(|x| x.causality == railfmu_fmi::Causality::Output) {
            assert_eq!(before.get(out.value_reference), after.get(out.value_reference), "{}", out.name);
        }
    }
}
