//! The design data of an overhead contact line (catenary) and of a lumped-mass
//! pantograph, and the reference sets of EN 50318.
//!
//! Everything here is input data: the mesh, the static solve and the dynamics are
//! built from a [`CatenaryDesign`] and a [`PantographDesign`] elsewhere. SI units
//! throughout (m, kg, N, s).
//!
//! # Sources of the presets
//! The standard itself (EN 50318:2002, EN 50318:2018) was not available; the values
//! are the ones that public sources report for its reference models, as collected in
//! the project's reference notes (`shared/reference/en50318.md`), where two
//! independent public sources agree on the 2002 acceptance ranges and report the
//! parameter sets below. The 2018 simple catenary is the catenary of the
//! pantograph–catenary interaction benchmark (Bruni S., Ambrosio J., Carnicero A. et
//! al., "The results of the pantograph–catenary interaction benchmark", Vehicle
//! System Dynamics 53(3), 2015, 412–435). Each field of each preset says where its
//! value comes from; values that no source gives are marked **assumed** with the
//! reason for the choice. Every value is a parameter of the FMU and can be
//! overridden.
//!
//! # Conventions
//! * `x` runs along the line from the first support (x = 0); support `i` is at
//!   `i * span_length`, `i = 0..=spans`.
//! * Dropper positions are distances from the span's first support, the same in every
//!   span.
//! * Pre-sag is the contact wire's design sag below its height at the supports, a
//!   parabola that is zero at the first and last dropper of the span and `presag` at
//!   mid-way between them; between a support and the outer dropper it is zero. This is
//!   the convention of the benchmark, whose pre-sag at the nine droppers is
//!   0, 24, 41, 52, 55, 52, 41, 24, 0 mm: a parabola through the outer droppers
//!   (4·55·5.75·40.25/46² = 24.1 mm at the second dropper).

use std::fmt;
use std::ops::Range;

/// One wire (contact wire or messenger wire).
#[derive(Clone, Debug, PartialEq)]
pub struct Wire {
    /// Mass per unit length [kg/m].
    pub mass_per_length: f64,
    /// Axial (tensioning) force, held constant by the balance weights [N].
    pub tension: f64,
    /// Axial stiffness E·A [N].
    pub ea: f64,
    /// Bending stiffness E·I [N·m²].
    pub ei: f64,
}

impl Wire {
    /// Speed of transverse waves on the tensioned string, c = √(T/ρA) [m/s].
    pub fn wave_speed(&self) -> f64 {
        (self.tension / self.mass_per_length).sqrt()
    }
}

/// One span: the stretch between two consecutive supports.
#[derive(Clone, Debug, PartialEq)]
pub struct Span {
    /// Distance between its supports [m].
    pub length: f64,
    /// Dropper positions from the span's first support, increasing, inside the span [m].
    pub droppers: Vec<f64>,
    /// Largest design pre-sag of the contact wire, mid-way between the span's outer
    /// droppers [m] (see the module's conventions).
    pub presag: f64,
}

/// One support (cantilever): where the messenger is held and the contact wire
/// registered.
#[derive(Clone, Debug, PartialEq)]
pub struct Support {
    /// System height (encumbrance): messenger above contact wire at the support [m].
    pub encumbrance: f64,
    /// Stagger: lateral offset of the contact wire from the track centre line at the
    /// support, positive to the left [m]. Read, checked and reported; the dynamics
    /// are planar (module [`super::mesh`] says why).
    pub stagger: f64,
}

/// The registration arm, in series between the steady arm and the cantilever.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arm {
    /// [kg]
    pub mass: f64,
    /// Vertical stiffness [N/m].
    pub stiffness: f64,
}

/// The planar (vertical plane along the track) design of a simple catenary.
#[derive(Clone, Debug, PartialEq)]
pub struct CatenaryDesign {
    /// Name of the line (the file's, or the preset's).
    pub name: String,
    /// The spans modelled, in order from the first support (the line ends at the
    /// last support).
    pub spans: Vec<Span>,
    /// The supports, `spans.len() + 1` of them; the first and the last are the
    /// anchors, where both wires are held fixed.
    pub supports: Vec<Support>,
    pub contact_wire: Wire,
    pub messenger_wire: Wire,
    /// Height of the contact wire above the rail at the supports [m].
    pub contact_wire_height: f64,
    /// Mass per unit length of a dropper [kg/m] (half of each dropper's mass is
    /// lumped on each of its ends).
    pub dropper_mass_per_length: f64,
    /// Stiffness of a dropper in tension when `dropper_ea` is `None` [N/m].
    pub dropper_stiffness: f64,
    /// Axial stiffness E·A of a dropper [N]; when set, a dropper of length `l` has
    /// the tension stiffness E·A/l instead of `dropper_stiffness`.
    pub dropper_ea: Option<f64>,
    /// Whether a dropper goes slack in compression (no stiffness there: a wire
    /// dropper, the usual case); if not, it is a linear spring both ways (a rod).
    pub dropper_slack: bool,
    /// Mass of the dropper clamp on the contact wire [kg].
    pub clamp_mass_contact: f64,
    /// Mass of the dropper clamp on the messenger wire [kg].
    pub clamp_mass_messenger: f64,
    /// Mass of a steady arm, lumped on the contact wire at a support [kg].
    pub steady_arm_mass: f64,
    /// Vertical stiffness of a steady arm, contact wire at a support to the
    /// registration arm (to ground when there is none) [N/m].
    pub steady_arm_stiffness: f64,
    /// The registration arm that carries the steady arm; `None`: rigid.
    pub registration_arm: Option<Arm>,
    /// Vertical stiffness of a messenger support (cantilever) [N/m].
    pub messenger_support_stiffness: f64,
    /// Rayleigh damping C = α M + β K: mass-proportional coefficient α [1/s].
    pub rayleigh_alpha: f64,
    /// Rayleigh damping: stiffness-proportional coefficient β [s].
    pub rayleigh_beta: f64,
    /// Largest finite-element length [m]; the mesh puts a node at every dropper and
    /// every support and divides the intervals between them evenly.
    pub element_length: f64,
    /// The spans (0-based, end exclusive) over which the standard evaluates the
    /// contact force and the support uplift.
    pub evaluated_spans: Range<usize>,
}

/// One stage of a lumped-mass pantograph: a mass and the spring and damper that
/// connect it to the stage below (the last stage to the roof).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// [kg]
    pub mass: f64,
    /// [N/m]
    pub stiffness: f64,
    /// [N·s/m]
    pub damping: f64,
}

/// The most masses of a lumped-mass pantograph.
pub const MAX_STAGES: usize = 8;

/// A lumped-mass pantograph: 1 to [`MAX_STAGES`] stages, from the pan-head (first)
/// down to the lowest frame (last), the last one sprung on the roof.
#[derive(Clone, Debug, PartialEq)]
pub struct PantographDesign {
    /// The stages from the head down.
    pub stages: Vec<Stage>,
    /// Static uplift force, applied on the lowest frame [N]: the contact force at rest
    /// with the pan-head at the contact wire's mean static height (the FMU sets the
    /// springs' preload there).
    pub static_uplift: f64,
    /// Aerodynamic uplift c·V², also applied on the lowest frame (so that the mean
    /// contact force is `static_uplift + aero_coefficient·V²`) [N·s²/m²].
    pub aero_coefficient: f64,
}

/// An invalid design value, with a message that names the value.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignError(pub String);

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DesignError {}

impl From<DesignError> for String {
    fn from(e: DesignError) -> String {
        e.0
    }
}

fn positive(name: &str, v: f64) -> Result<(), DesignError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(DesignError(format!("{name} must be positive and finite (got {v})")))
    }
}

fn non_negative(name: &str, v: f64) -> Result<(), DesignError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(DesignError(format!("{name} must be zero or positive and finite (got {v})")))
    }
}

/// The most spans, droppers per span and finite-element stations a line may have:
/// every size read from a file is checked against these before anything is
/// allocated for it. The initialisation grows faster than linearly with the line
/// (release build, loaded 2-core machine: 20 spans 0.9 s, 50 spans 2.9 s, 100 spans
/// 10 s, 200 spans 39 s; 12 000 stations 16 s), so the limits keep it near 10 s:
/// 100 spans are 5 to 6 km, 15 000 stations 100 spans of 60 m at 0.4 m elements.
pub const MAX_SPANS: usize = 100;
pub const MAX_DROPPERS_PER_SPAN: usize = 64;
pub const MAX_STATIONS: usize = 15_000;
/// Longest span accepted [m]: real spans are up to about 80 m; this bounds the
/// line's length, which the FMU samples every 0.5 m.
pub const MAX_SPAN_LENGTH: f64 = 500.0;
/// Largest stagger accepted [m]: wider than the working width of any pan head
/// (EN 50367: 1600 mm and 1950 mm heads, half widths 0.8 and 0.975 m); a larger
/// value is a unit mistake (mm for m).
pub const MAX_STAGGER: f64 = 1.0;

impl CatenaryDesign {
    /// Number of spans.
    pub fn span_count(&self) -> usize {
        self.spans.len()
    }

    /// Length of the modelled line, first to last support [m].
    pub fn length(&self) -> f64 {
        self.spans.iter().map(|s| s.length).sum()
    }

    /// Positions of the supports, `spans + 1` of them [m].
    pub fn support_positions(&self) -> Vec<f64> {
        let mut x = Vec::with_capacity(self.spans.len() + 1);
        x.push(0.0);
        for s in &self.spans {
            x.push(x[x.len() - 1] + s.length);
        }
        x
    }

    /// Positions of all droppers along the line, span after span [m].
    pub fn dropper_positions(&self) -> Vec<f64> {
        let starts = self.support_positions();
        self.spans.iter().zip(starts).flat_map(|(s, x0)| s.droppers.iter().map(move |d| x0 + d)).collect()
    }

    /// The span that holds `x` and `x` from its first support (a support belongs to
    /// the span that it begins; the last one to the last span).
    pub fn span_at(&self, x: f64) -> Option<(usize, f64)> {
        let mut x0 = 0.0;
        for (i, s) in self.spans.iter().enumerate() {
            if x < x0 + s.length || i + 1 == self.spans.len() {
                return (x >= x0 && x <= x0 + s.length).then_some((i, x - x0));
            }
            x0 += s.length;
        }
        None
    }

    /// Stagger of the contact wire at `x` along the line, from the track centre line,
    /// positive to the left [m]: the wire runs straight from one registration to the
    /// next, so the stagger is linear in `x` between the supports' values. `None` off
    /// the line.
    pub fn stagger_at(&self, x: f64) -> Option<f64> {
        let (i, s) = self.span_at(x)?;
        let (a, b) = (self.supports[i].stagger, self.supports[i + 1].stagger);
        Some(a + (b - a) * s / self.spans[i].length)
    }

    /// Design pre-sag of the contact wire at `x` along the line (positive downwards) [m].
    pub fn presag_at(&self, x: f64) -> f64 {
        let Some((i, local)) = self.span_at(x) else { return 0.0 };
        let span = &self.spans[i];
        let (Some(&first), Some(&last)) = (span.droppers.first(), span.droppers.last()) else { return 0.0 };
        let w = last - first;
        if w <= 0.0 || local <= first || local >= last {
            return 0.0;
        }
        4.0 * span.presag * (local - first) * (last - local) / (w * w)
    }

    /// Design height of the contact wire at `x` [m].
    pub fn contact_wire_design_height(&self, x: f64) -> f64 {
        self.contact_wire_height - self.presag_at(x)
    }

    /// Tension stiffness of a dropper of (unstretched) length `length` [N/m].
    pub fn dropper_stiffness_for(&self, length: f64) -> f64 {
        match self.dropper_ea {
            Some(ea) if length > 0.0 => ea / length,
            _ => self.dropper_stiffness,
        }
    }

    /// Vertical stiffness of the contact wire's support: the steady arm in series
    /// with the registration arm, 1/k = 1/k_sa + 1/k_ra [N/m].
    pub fn contact_support_stiffness(&self) -> f64 {
        match self.registration_arm {
            Some(ra) if self.steady_arm_stiffness + ra.stiffness > 0.0 => self.steady_arm_stiffness * ra.stiffness / (self.steady_arm_stiffness + ra.stiffness),
            Some(_) => 0.0,
            None => self.steady_arm_stiffness,
        }
    }

    /// The support masses lumped on the contact wire at a support [kg]: the steady
    /// arm, and the registration arm's mass weighted by the square of the share of
    /// the contact wire's deflection that it moves, (k_sa/(k_sa + k_ra))². That is
    /// Rayleigh's method on the static deflection shape of the two springs in series
    /// (the kinetic energy of the joint, at r·w, is m_ra r² ẇ²/2): exact for a
    /// registration arm much stiffer than the steady arm (it barely moves) and for a
    /// much softer one (it moves with the wire), and it spares every support a
    /// degree of freedom that would widen the band of the step matrix.
    pub fn contact_support_mass(&self) -> f64 {
        match self.registration_arm {
            Some(ra) if self.steady_arm_stiffness + ra.stiffness > 0.0 => {
                let r = self.steady_arm_stiffness / (self.steady_arm_stiffness + ra.stiffness);
                self.steady_arm_mass + ra.mass * r * r
            }
            Some(ra) => self.steady_arm_mass + ra.mass,
            None => self.steady_arm_mass,
        }
    }

    /// Start and end of the evaluation section along the line [m].
    pub fn evaluation_section(&self) -> (f64, f64) {
        let x = self.support_positions();
        (x[self.evaluated_spans.start.min(self.spans.len())], x[self.evaluated_spans.end.min(self.spans.len())])
    }

    /// Number of mesh stations (nodes of each wire) that [`super::mesh::Mesh`] makes:
    /// every interval between supports and droppers divided into elements no longer
    /// than `element_length` (saturating, so that an absurd element length does not
    /// overflow before the bound catches it).
    pub fn station_count(&self) -> usize {
        let mut n = 1usize;
        for s in &self.spans {
            let mut prev = 0.0;
            for &d in s.droppers.iter().chain(std::iter::once(&s.length)) {
                let k = ((d - prev) / self.element_length - 1e-9).ceil().max(1.0);
                n = n.saturating_add(if k < 1e12 { k as usize } else { usize::MAX / 2 });
                prev = d;
            }
        }
        n
    }

    /// Repeats or truncates the spans to `count`: span `i` becomes the old span
    /// `i mod n`, support `i` the old support `i` where there is one, else support
    /// `i mod n` (so that a periodic line stays periodic). More than [`MAX_SPANS`]
    /// is an error, before anything is allocated.
    pub fn set_span_count(&mut self, count: usize) -> Result<(), DesignError> {
        if count > MAX_SPANS {
            return Err(DesignError(format!("spans must be at least 1 and at most {MAX_SPANS} (got {count})")));
        }
        let n = self.spans.len();
        if n == 0 {
            return Ok(());
        }
        let (spans, supports) = (self.spans.clone(), self.supports.clone());
        self.spans = (0..count).map(|i| spans[i % n].clone()).collect();
        self.supports = (0..=count).map(|i| supports.get(i).unwrap_or(&supports[i % n]).clone()).collect();
        Ok(())
    }

    /// Sets the length of every span [m].
    pub fn set_span_length(&mut self, length: f64) {
        self.spans.iter_mut().for_each(|s| s.length = length);
    }

    /// Sets the pre-sag of every span [m].
    pub fn set_presag(&mut self, presag: f64) {
        self.spans.iter_mut().for_each(|s| s.presag = presag);
    }

    /// Sets the dropper positions of every span [m].
    pub fn set_droppers(&mut self, droppers: &[f64]) {
        self.spans.iter_mut().for_each(|s| s.droppers = droppers.to_vec());
    }

    /// Sets the encumbrance at every support [m].
    pub fn set_encumbrance(&mut self, encumbrance: f64) {
        self.supports.iter_mut().for_each(|s| s.encumbrance = encumbrance);
    }

    /// Checks that the design describes a catenary that can be built. Messages name
    /// the value by its key in the line file (`spans[2].length`).
    pub fn validate(&self) -> Result<(), DesignError> {
        if self.spans.is_empty() || self.spans.len() > MAX_SPANS {
            return Err(DesignError(format!("spans must be at least 1 and at most {MAX_SPANS} (got {})", self.spans.len())));
        }
        if self.supports.len() != self.spans.len() + 1 {
            return Err(DesignError(format!("supports: {} spans need {} supports (got {})", self.spans.len(), self.spans.len() + 1, self.supports.len())));
        }
        for (name, w) in [("contact_wire", &self.contact_wire), ("messenger_wire", &self.messenger_wire)] {
            positive(&format!("{name}.mass_per_length"), w.mass_per_length)?;
            positive(&format!("{name}.tension"), w.tension)?;
            positive(&format!("{name}.EA"), w.ea)?;
            non_negative(&format!("{name}.EI"), w.ei)?;
        }
        positive("contact_wire_height", self.contact_wire_height)?;
        for (i, s) in self.supports.iter().enumerate() {
            positive(&format!("supports[{i}].encumbrance"), s.encumbrance)?;
            if !(s.stagger.is_finite() && s.stagger.abs() <= MAX_STAGGER) {
                return Err(DesignError(format!("supports[{i}].stagger = {} m: beyond ±{MAX_STAGGER} m, wider than any pan head (is it in mm?)", s.stagger)));
            }
        }
        for (i, s) in self.spans.iter().enumerate() {
            let key = format!("spans[{i}]");
            positive(&format!("{key}.length"), s.length)?;
            if s.length > MAX_SPAN_LENGTH {
                return Err(DesignError(format!("{key}.length = {} m: longer than {MAX_SPAN_LENGTH} m, which no contact line spans", s.length)));
            }
            non_negative(&format!("{key}.presag"), s.presag)?;
            if s.droppers.is_empty() || s.droppers.len() > MAX_DROPPERS_PER_SPAN {
                return Err(DesignError(format!(
                    "{key}.droppers: a span needs at least one dropper and at most {MAX_DROPPERS_PER_SPAN} (got {})",
                    s.droppers.len()
                )));
            }
            for (j, &d) in s.droppers.iter().enumerate() {
                if !(d.is_finite() && d > 0.0 && d < s.length) {
                    return Err(DesignError(format!("{key}.droppers: dropper {} at {d} m lies outside the span (0, {} m)", j + 1, s.length)));
                }
                if j > 0 && d <= s.droppers[j - 1] {
                    return Err(DesignError(format!(
                        "{key}.droppers: dropper positions must increase (dropper {} at {d} m follows {} m)",
                        j + 1,
                        s.droppers[j - 1]
                    )));
                }
            }
            let encumbrance = self.supports[i].encumbrance.min(self.supports[i + 1].encumbrance);
            if s.presag >= encumbrance {
                return Err(DesignError(format!("{key}.presag {} m is not smaller than the encumbrance {encumbrance} m at its supports", s.presag)));
            }
        }
        non_negative("droppers.mass_per_length", self.dropper_mass_per_length)?;
        match self.dropper_ea {
            Some(ea) => positive("droppers.EA", ea)?,
            None => positive("droppers.stiffness", self.dropper_stiffness)?,
        }
        non_negative("clamps.contact_wire", self.clamp_mass_contact)?;
        non_negative("clamps.messenger_wire", self.clamp_mass_messenger)?;
        non_negative("steady_arm.mass", self.steady_arm_mass)?;
        non_negative("steady_arm.stiffness", self.steady_arm_stiffness)?;
        if let Some(ra) = self.registration_arm {
            non_negative("registration_arm.mass", ra.mass)?;
            positive("registration_arm.stiffness", ra.stiffness)?;
        }
        positive("messenger_support.stiffness", self.messenger_support_stiffness)?;
        non_negative("damping.alpha", self.rayleigh_alpha)?;
        non_negative("damping.beta", self.rayleigh_beta)?;
        positive("element_length", self.element_length)?;
        let shortest = self.spans.iter().map(|s| s.length).fold(f64::INFINITY, f64::min);
        if self.element_length > shortest {
            return Err(DesignError(format!("element_length {} m exceeds the shortest span, {shortest} m", self.element_length)));
        }
        let stations = self.station_count();
        if stations > MAX_STATIONS {
            return Err(DesignError(format!("element_length {} m gives {stations} nodes per wire, more than {MAX_STATIONS}", self.element_length)));
        }
        let r = &self.evaluated_spans;
        if r.start >= r.end || r.end > self.spans.len() {
            return Err(DesignError(format!("evaluated_spans {}..{} is not a non-empty range of the {} spans", r.start + 1, r.end, self.spans.len())));
        }
        Ok(())
    }
}

impl PantographDesign {
    /// Total mass of the pantograph's frames and head [kg].
    pub fn total_mass(&self) -> f64 {
        self.stages.iter().map(|s| s.mass).sum()
    }

    /// Uplift force on the lowest frame at speed `v` [m/s]: static plus aerodynamic [N].
    pub fn uplift(&self, v: f64) -> f64 {
        self.static_uplift + self.aero_coefficient * v * v
    }

    /// Checks that the pantograph can be built.
    pub fn validate(&self) -> Result<(), DesignError> {
        if !(1..=MAX_STAGES).contains(&self.stages.len()) {
            return Err(DesignError(format!("pantograph: a lumped-mass model has 1 to {MAX_STAGES} masses (got {})", self.stages.len())));
        }
        // Named by the pantograph file's key and the FMU's parameter.
        let key = |i: usize, file: &str, fmu: char| format!("masses[{i}].{file} (pantograph.{fmu}{})", i + 1);
        for (i, s) in self.stages.iter().enumerate() {
            positive(&key(i, "mass", 'm'), s.mass)?;
            non_negative(&key(i, "stiffness", 'k'), s.stiffness)?;
            non_negative(&key(i, "damping", 'c'), s.damping)?;
        }
        // Between two masses a spring is needed, else the head is a free body.
        for (i, s) in self.stages[..self.stages.len() - 1].iter().enumerate() {
            positive(&key(i, "stiffness", 'k'), s.stiffness)?;
        }
        non_negative("static_uplift (pantograph.static_uplift)", self.static_uplift)?;
        if !self.aero_coefficient.is_finite() {
            return Err(DesignError("aero_coefficient (pantograph.aero_coefficient) must be finite".into()));
        }
        Ok(())
    }
}

/// The reference sets, selected by the FMU's `preset` parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// The reference model of EN 50318:2002 (two-mass pantograph, 10 spans of 60 m).
    En50318_2002,
    /// The simple AC catenary and three-mass pantograph of EN 50318:2018, which are
    /// those of the 2015 benchmark (Bruni et al. 2015).
    En50318_2018Simple,
}

impl Preset {
    pub const ALL: [Preset; 2] = [Preset::En50318_2002, Preset::En50318_2018Simple];

    pub fn name(self) -> &'static str {
        match self {
            Preset::En50318_2002 => "EN50318-2002",
            Preset::En50318_2018Simple => "EN50318-2018-simple",
        }
    }

    /// The preset of that name (case-sensitive, as in the modelDescription).
    pub fn from_name(name: &str) -> Result<Preset, DesignError> {
        Preset::ALL.into_iter().find(|p| p.name() == name.trim()).ok_or_else(|| {
            let known: Vec<_> = Preset::ALL.iter().map(|p| p.name()).collect();
            DesignError(format!("unknown preset \"{name}\" (known: {})", known.join(", ")))
        })
    }

    pub fn catenary(self) -> CatenaryDesign {
        match self {
            Preset::En50318_2002 => en50318_2002_catenary(),
            Preset::En50318_2018Simple => en50318_2018_simple_catenary(),
        }
    }

    pub fn pantograph(self) -> PantographDesign {
        match self {
            Preset::En50318_2002 => en50318_2002_pantograph(),
            Preset::En50318_2018Simple => en50318_2018_simple_pantograph(),
        }
    }

    /// The preset's line file and pantograph file: their names in the FMU's
    /// `resources/` and their text (shipped there, and what the preset reads).
    pub fn files(self) -> [(&'static str, &'static str); 2] {
        match self {
            Preset::En50318_2002 => [LINE_2002, PANTOGRAPH_2002],
            Preset::En50318_2018Simple => [LINE_2018_SIMPLE, PANTOGRAPH_2018],
        }
    }
}

/// The shipped line and pantograph files: (name in the FMU's `resources/`, text).
pub const LINE_2002: (&str, &str) = ("lines/EN50318-2002.json", include_str!("lines/EN50318-2002.json"));
pub const LINE_2018_SIMPLE: (&str, &str) = ("lines/EN50318-2018-simple.json", include_str!("lines/EN50318-2018-simple.json"));
pub const PANTOGRAPH_2002: (&str, &str) = ("pantographs/EN50318-2002.json", include_str!("pantographs/EN50318-2002.json"));
pub const PANTOGRAPH_2018: (&str, &str) = ("pantographs/EN50318-2018.json", include_str!("pantographs/EN50318-2018.json"));

/// A shipped file's design (tested valid: `shipped_files_are_the_presets`).
fn shipped<T>(file: (&str, &str), parse: fn(&str, &str) -> Result<T, String>) -> T {
    parse(file.1, file.0).unwrap_or_else(|e| panic!("the shipped file is invalid: {e}"))
}

/// The EN 50318:2002 reference catenary (the shipped `lines/EN50318-2002.json`).
///
/// | value | source |
/// |---|---|
/// | 10 spans of 60 m, 9 droppers at 5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0 m | reported 2002 set (ref. notes) |
/// | pre-sag 0 | see below: the 55 mm of the reported set belongs to the 55 m benchmark catenary |
/// | contact wire 1.35 kg/m, 20 kN, EI 195 N·m² | reported 2002 set |
/// | messenger 1.07 kg/m, 16 kN, EI 131.7 N·m² | reported 2002 set |
/// | dropper 1e5 N/m in tension, 0 in compression | reported 2002 set |
/// | messenger support 5e4 N/m | reported 2002 set |
/// | steady arm 300 N/m | reported 2002 set, flagged suspect there; kept (see below) |
/// | Rayleigh α = 0.0125 1/s, β = 1e-4 s | reported 2002 set |
/// | EA contact 1.5e7 N, messenger 1.2e7 N | **assumed**: 1.35 kg/m is a 150 mm² copper wire (8.9 t/m³), E ≈ 100 GPa; 1.07 kg/m a 120 mm² bronze strand, E ≈ 100 GPa. Axial stiffness barely enters the vertical dynamics of a wire at constant tension |
/// | encumbrance 1.2 m | **assumed**: the set gives none; 1.2 m is the 2018 simple catenary's (benchmark) and a usual value for high-speed simple catenaries |
/// | contact wire height 5.3 m | **assumed**: nominal height of EN 50119 / TSI ENE (5.08–5.30 m); only a datum, no dynamic effect |
/// | droppers and clamps massless, steady arm 0 kg | **assumed**: the reported 2002 set lists no such masses; the 2018 set adds them |
/// | element length 1.0 m | **assumed**: with the default 2 ms step the contact-force statistics are converged (halving both changes the standard deviation at 300 km/h by 0.2 %, `benches/catenary.rs`) |
/// | evaluated spans 5 and 6 (0-based 4..6) | the two central spans of ten (ref. notes: "two spans in the middle of ten") |
/// | stagger ±0.2 m, alternating | **assumed**: the set is planar; ±0.2 m is a usual stagger, and the planar dynamics do not use it |
/// | no registration arm (rigid), droppers slack in compression | as the reported set |
///
/// On the pre-sag: the reported 60 m set lists 55 mm, but 55 mm is the pre-sag of
/// the 55 m benchmark catenary (span/1000, a parabola between the outer droppers:
/// 0, 24, 41, 52, 55 mm), whose wires (EI 195 and 131.7 N·m²) the reported set
/// shares; a 60 m span of that rule would have 60 mm. The public reproductions of
/// the 60 m reference set that name their source (Liu et al., Applied Sciences 13,
/// 6819, 2023, as followed by public codes) have no pre-sag, and that is what we
/// take. The standard's own table was not available; the acceptance test
/// (`tests/python/test_pantograph_en50318.py`) documents how the statistics depend
/// on this value.
///
/// On the steady arm: 300 N/m is far below a real registration arm's vertical
/// stiffness, which is why the notes call it suspect, but the arm of a simple
/// catenary is hinged and carries the contact wire only through its small vertical
/// stiffness and mass, so a soft spring is the physically plausible reading. The
/// benchmark's contact-wire support spring (2673.58 N/m) is of the same order. We
/// keep the reported value; the support-uplift statistic (48–55 mm at 250 km/h)
/// is the check on it.
pub fn en50318_2002_catenary() -> CatenaryDesign {
    shipped(LINE_2002, CatenaryDesign::parse)
}

/// The EN 50318:2002 reference pantograph: two masses (the shipped
/// `pantographs/EN50318-2002.json`).
///
/// Head m1 = 7.2 kg, k1 = 4200 N/m, c1 = 10 N·s/m (head to frame); frame m2 = 15 kg,
/// k2 = 50 N/m, c2 = 90 N·s/m (frame to roof): reported 2002 set (ref. notes).
/// Static uplift 120 N, no aerodynamic term: reported ("about 120 N"), consistent
/// with the acceptance range of the mean contact force (110–120 N), which for a
/// linear pantograph on a fixed base equals the uplift.
pub fn en50318_2002_pantograph() -> PantographDesign {
    shipped(PANTOGRAPH_2002, PantographDesign::parse)
}

/// The simple AC catenary of EN 50318:2018 = the 2015 benchmark catenary (the
/// shipped `lines/EN50318-2018-simple.json`).
///
/// | value | source |
/// |---|---|
/// | span 55 m, 9 droppers at 4.5 + 5.75·k m | benchmark (Bruni et al. 2015), ref. notes |
/// | encumbrance 1.2 m, pre-sag 55 mm (0, 24, 41, 52, 55, 52, 41, 24, 0 mm at the droppers) | benchmark |
/// | contact wire 1.35 kg/m, 22 kN, EI 195 N·m² | benchmark |
/// | messenger 1.08 kg/m, 16 kN, EI 131.7 N·m² | benchmark |
/// | droppers 0.117 kg/m, EA 200 kN | benchmark |
/// | clamps 0.195 kg (messenger), 0.165 kg (contact wire) | benchmark |
/// | contact-wire support (steady arm) 2673.58 N/m, messenger support 5e5 N/m | reported with the benchmark set, origin not known (ref. notes) |
/// | Rayleigh α = 0.0125 1/s, β = 1e-4 s | **assumed** equal to the 2002 set: the notes give none for 2018 |
/// | EA contact 1.5e7 N, messenger 1.2e7 N | **assumed**, as for 2002 (same wires) |
/// | steady arm mass 0 | **assumed**: the notes give none |
/// | contact wire height 5.3 m | **assumed**, a datum only |
/// | 10 spans, evaluated spans 5 and 6 | **assumed**: the same central-two-of-ten convention as the 2002 model |
/// | element length 1.0 m | **assumed**: converged with the default 2 ms step (halving both changes the standard deviation at 320 km/h by 0.3 %) |
/// | stagger ±0.2 m, alternating | **assumed**, as for 2002 (not used by the planar dynamics) |
///
/// Where the 2002 and 2018 sets differ (tension 20 vs 22 kN, messenger 1.07 vs
/// 1.08 kg/m, support stiffnesses) each preset keeps its own source's values.
pub fn en50318_2018_simple_catenary() -> CatenaryDesign {
    shipped(LINE_2018_SIMPLE, CatenaryDesign::parse)
}

/// The three-mass pantograph of EN 50318:2018 / the benchmark (the shipped
/// `pantographs/EN50318-2018.json`).
///
/// Head 7.5 kg, 7000 N/m, 45 N·s/m (to the upper frame); upper frame 9 kg,
/// 15 500 N/m, 0 N·s/m (to the lower frame); lower frame 6 kg, 160 N/m, 100 N·s/m
/// (to the roof): reported benchmark / 2018 set (ref. notes).
///
/// Uplift: the 2018 edition reportedly applies a constant uplift equal to the
/// EN 50367 AC target mean force Fm = 0.00097·v² + 70 N (v in km/h). Written as a
/// static 70 N plus c·V² with V in m/s, c = 0.00097·3.6² = 0.012571 N·s²/m², which
/// at a constant speed gives exactly that force (the standard's force is constant
/// at each speed; so is ours).
pub fn en50318_2018_simple_pantograph() -> PantographDesign {
    shipped(PANTOGRAPH_2018, PantographDesign::parse)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_named() {
        for p in Preset::ALL {
            p.catenary().validate().unwrap();
            p.pantograph().validate().unwrap();
            assert_eq!(Preset::from_name(p.name()).unwrap(), p);
        }
        let e = Preset::from_name("EN50318").unwrap_err();
        assert!(e.0.contains("unknown preset") && e.0.contains("EN50318-2002"), "{e}");
    }

    #[test]
    fn benchmark_presag_at_the_droppers() {
        // The benchmark's design pre-sag at its nine droppers, in mm.
        let c = en50318_2018_simple_catenary();
        let expected = [0.0, 24.0, 41.0, 52.0, 55.0, 52.0, 41.0, 24.0, 0.0];
        for (d, e) in c.spans[3].droppers.iter().zip(expected) {
            assert!((c.presag_at(3.0 * 55.0 + d) * 1e3 - e).abs() < 0.6, "at {d} m");
        }
        assert_eq!(c.presag_at(2.0), 0.0);
    }

    #[test]
    fn wave_speed_of_the_2002_contact_wire() {
        // 20 kN on 1.35 kg/m: 121.7 m/s.
        assert!((en50318_2002_catenary().contact_wire.wave_speed() - 121.72).abs() < 0.01);
    }

    #[test]
    fn uplift_2018_matches_en50367_at_its_speeds() {
        let p = en50318_2018_simple_pantograph();
        for kmh in [275.0, 320.0] {
            let fm = 0.00097 * kmh * kmh + 70.0;
            assert!((p.uplift(kmh / 3.6) - fm).abs() < 1e-9);
        }
    }

    #[test]
    fn bad_designs_are_rejected_with_a_message() {
        let ok = en50318_2002_catenary();
        let err = |f: &dyn Fn(&mut CatenaryDesign)| {
            let mut c = ok.clone();
            f(&mut c);
            c.validate().unwrap_err().0
        };
        assert!(err(&|c| c.set_span_count(0).unwrap()).contains("spans"));
        assert!(err(&|c| c.spans[0].length = 600.0).contains("longer than 500 m"));
        assert!(ok.clone().set_span_count(1_000_000_000).unwrap_err().0.contains("at most 100"));
        assert!(err(&|c| c.set_droppers(&[5.0, 70.0])).contains("outside the span"));
        assert!(err(&|c| c.set_droppers(&[10.0, 5.0])).contains("must increase"));
        assert!(err(&|c| c.set_droppers(&[])).contains("at least one dropper"));
        assert!(err(&|c| c.contact_wire.tension = -1.0).contains("contact_wire.tension"));
        assert!(err(&|c| c.spans[3].length = f64::NAN).contains("spans[3].length"));
        assert!(err(&|c| c.evaluated_spans = 8..12).contains("evaluated_spans"));
        assert!(err(&|c| c.steady_arm_mass = -0.1).contains("steady_arm.mass"));
        assert!(err(&|c| c.supports[2].stagger = 300.0).contains("supports[2].stagger"));
        assert!(err(&|c| c.supports.pop().map(|_| ()).unwrap()).contains("11 supports"));
        assert!(err(&|c| c.element_length = 1e-4).contains("nodes per wire"));
        assert!(err(&|c| c.registration_arm = Some(Arm { mass: 1.0, stiffness: 0.0 })).contains("registration_arm.stiffness"));
        let mut p = en50318_2002_pantograph();
        p.stages.clear();
        assert!(p.validate().unwrap_err().0.contains("1 to 8 masses"));
        let mut p = en50318_2002_pantograph();
        p.stages[0].mass = 0.0;
        let e = p.validate().unwrap_err().0;
        assert!(e.contains("masses[0].mass") && e.contains("pantograph.m1"), "{e}");
    }

    /// Lines of spans of different lengths: supports, spans and pre-sag follow them.
    #[test]
    fn spans_of_different_lengths() {
        let mut c = en50318_2018_simple_catenary();
        c.set_span_count(3).unwrap();
        c.spans[1].length = 45.0;
        c.spans[1].droppers = vec![5.0, 22.5, 40.0];
        c.evaluated_spans = 0..3;
        c.validate().unwrap();
        assert_eq!(c.support_positions(), vec![0.0, 55.0, 100.0, 155.0]);
        assert_eq!(c.length(), 155.0);
        assert_eq!(c.span_at(55.0), Some((1, 0.0)));
        assert_eq!(c.span_at(155.0), Some((2, 55.0)));
        assert_eq!(c.span_at(155.1), None);
        assert_eq!(c.dropper_positions()[9..12], [60.0, 77.5, 95.0]);
        // The middle span's pre-sag peaks mid-way between its outer droppers.
        assert!((c.presag_at(77.5) - 0.055).abs() < 1e-12);
        assert_eq!(c.evaluation_section(), (0.0, 155.0));
        // Repeating keeps the pattern, supports included.
        c.supports[1].stagger = -0.3;
        c.set_span_count(7).unwrap();
        assert_eq!(c.spans[4].length, 45.0);
        assert_eq!(c.supports[4].stagger, -0.3);
    }

    /// The registration arm in series with the steady arm: stiffness and the
    /// Rayleigh mass of the joint.
    #[test]
    fn registration_arm_in_series() {
        let mut c = en50318_2002_catenary();
        assert_eq!(c.contact_support_stiffness(), 300.0);
        assert_eq!(c.contact_support_mass(), 0.0);
        c.steady_arm_mass = 1.0;
        c.registration_arm = Some(Arm { mass: 2.0, stiffness: 900.0 });
        assert!((c.contact_support_stiffness() - 225.0).abs() < 1e-12);
        // The joint moves by 300/1200 of the wire.
        assert!((c.contact_support_mass() - (1.0 + 2.0 * 0.0625)).abs() < 1e-12);
    }
}
