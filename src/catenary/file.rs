//! Line files and pantograph files: a catenary and a lumped-mass pantograph as data
//! (JSON through serde, as the project's vehicle files). Unknown keys are refused,
//! every value is checked ([`CatenaryDesign::validate`],
//! [`PantographDesign::validate`]), every size is bounded before anything is
//! allocated for it, and each error names the file, the key and the reason.
//!
//! # Line file
//! SI units. `x` runs along the line from the first support; dropper positions are
//! from their span's first support. An entry of `spans` or `supports` with
//! `"count": n` stands for n equal ones (default 1); there are as many supports as
//! spans plus one, the first and last being the anchors.
//!
//! ```json
//! {
//!   "name": "EN50318-2002",
//!   "source": "free text: where the values come from",
//!   "contact_wire":   {"mass_per_length": 1.35, "tension": 20000, "EA": 1.5e7, "EI": 195},
//!   "messenger_wire": {"mass_per_length": 1.07, "tension": 16000, "EA": 1.2e7, "EI": 131.7},
//!   "contact_wire_height": 5.3,
//!   "spans": [
//!     {"count": 10, "length": 60, "droppers": [5, 10.5, 17, 23.5, 30, 36.5, 43, 49.5, 55], "presag": 0}
//!   ],
//!   "supports": [
//!     {"encumbrance": 1.2, "stagger": 0.2},
//!     {"encumbrance": 1.2, "stagger": -0.2, "count": 1}
//!   ],
//!   "droppers": {"mass_per_length": 0, "stiffness": 1e5, "slack": true},
//!   "clamps": {"contact_wire": 0, "messenger_wire": 0},
//!   "steady_arm": {"mass": 0, "stiffness": 300},
//!   "registration_arm": {"mass": 1.0, "stiffness": 1e5},
//!   "messenger_support": {"stiffness": 5e4},
//!   "damping": {"alpha": 0.0125, "beta": 1e-4},
//!   "element_length": 1.0,
//!   "evaluated_spans": [5, 6]
//! }
//! ```
//! * `droppers`: `stiffness` [N/m] in tension, or `EA` [N] (a dropper of length l
//!   then has EA/l; `EA` wins when both are given); `slack` (default true): no
//!   stiffness in compression; false: a linear spring both ways.
//! * `registration_arm` (optional; rigid when absent): in series with the steady arm
//!   ([`CatenaryDesign::contact_support_stiffness`], [`CatenaryDesign::contact_support_mass`]).
//! * `element_length` (default 1 m) and `evaluated_spans` (1-based first and last;
//!   default the two central spans, or all of a line of fewer than three).
//!
//! # Pantograph file
//! ```json
//! {
//!   "name": "EN50318-2002",
//!   "masses": [
//!     {"mass": 7.2, "stiffness": 4200, "damping": 10},
//!     {"mass": 15, "stiffness": 50, "damping": 90}
//!   ],
//!   "static_uplift": 120,
//!   "aero_coefficient": 0
//! }
//! ```
//! `masses` from the pan-head down, each with the spring and damper to the next (the
//! last one to the roof); the uplift on the lowest frame is
//! F = `static_uplift` + `aero_coefficient`·V², V the train speed in m/s.

use super::design::{Arm, CatenaryDesign, DesignError, PantographDesign, Span, Stage, Support, Wire, MAX_DROPPERS_PER_SPAN, MAX_SPANS, MAX_STAGES};
use serde::Deserialize;
use std::path::Path;

/// Largest line or pantograph file read [bytes]: far above any real line (a 200-span
/// line with its supports listed one by one is about 40 kB), and it bounds what the
/// JSON parser allocates.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LineFile {
    name: String,
    /// Where the values come from: for the reader of the file.
    #[serde(default)]
    #[allow(dead_code)]
    source: String,
    contact_wire: WireEntry,
    messenger_wire: WireEntry,
    contact_wire_height: f64,
    spans: Vec<SpanEntry>,
    supports: Vec<SupportEntry>,
    droppers: DropperEntry,
    clamps: ClampEntry,
    steady_arm: ArmEntry,
    #[serde(default)]
    registration_arm: Option<ArmEntry>,
    messenger_support: StiffnessEntry,
    damping: DampingEntry,
    #[serde(default)]
    element_length: Option<f64>,
    #[serde(default)]
    evaluated_spans: Option<[usize; 2]>,
}

#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct WireEntry {
    mass_per_length: f64,
    tension: f64,
    #[serde(rename = "EA")]
    ea: f64,
    #[serde(rename = "EI")]
    ei: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpanEntry {
    #[serde(default = "one")]
    count: usize,
    length: f64,
    droppers: Vec<f64>,
    presag: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SupportEntry {
    #[serde(default = "one")]
    count: usize,
    encumbrance: f64,
    stagger: f64,
}

fn one() -> usize {
    1
}

fn yes() -> bool {
    true
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DropperEntry {
    mass_per_length: f64,
    #[serde(default)]
    stiffness: Option<f64>,
    #[serde(default, rename = "EA")]
    ea: Option<f64>,
    #[serde(default = "yes")]
    slack: bool,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ClampEntry {
    contact_wire: f64,
    messenger_wire: f64,
}

#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ArmEntry {
    mass: f64,
    stiffness: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StiffnessEntry {
    stiffness: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DampingEntry {
    alpha: f64,
    beta: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PantographFile {
    /// Name and sources: for the reader of the file.
    #[allow(dead_code)]
    name: String,
    #[serde(default)]
    #[allow(dead_code)]
    source: String,
    masses: Vec<StageEntry>,
    static_uplift: f64,
    aero_coefficient: f64,
}

#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StageEntry {
    mass: f64,
    stiffness: f64,
    damping: f64,
}

/// Reads a file of at most [`MAX_FILE_BYTES`] as text.
fn read_text(path: &Path) -> Result<String, String> {
    crate::input_file::read_text(path, "a line or pantograph file", MAX_FILE_BYTES)
}

/// The key whose value starts before `column` on line `line` (1-based, as serde_json
/// reports them): the last `"key":` before the position. serde_json names the key
/// of a missing or unknown field, but not the one whose value has the wrong type.
fn key_before(text: &str, line: usize, column: usize) -> Option<String> {
    let mut before = String::new();
    for (i, l) in text.lines().enumerate().take(line) {
        if i + 1 == line {
            before.push_str(&l.chars().take(column).collect::<String>());
        } else {
            before.push_str(l);
            before.push('\n');
        }
    }
    let colon = before.rfind(':')?;
    let head = before[..colon].trim_end().strip_suffix('"')?;
    let start = head.rfind('"')?;
    Some(head[start + 1..].to_string())
}

/// Parses `text` as a `T`; errors name `origin`, the key and serde's reason.
fn parse_json<T: for<'de> Deserialize<'de>>(text: &str, origin: &str) -> Result<T, String> {
    serde_json::from_str(text).map_err(|e| {
        let data = matches!(e.classify(), serde_json::error::Category::Data);
        // Missing and unknown fields name their key already.
        let named = e.to_string().contains("field `");
        match (data && !named).then(|| key_before(text, e.line(), e.column())).flatten() {
            Some(key) => format!("{origin}: key \"{key}\": {e}"),
            None => format!("{origin}: {e}"),
        }
    })
}

/// Expands entries with a `count` into a list, checking the total against `max`
/// before allocating.
fn expand<E, T: Clone>(entries: &[E], count: impl Fn(&E) -> usize, make: impl Fn(&E) -> T, key: &str, max: usize) -> Result<Vec<T>, String> {
    let mut total = 0usize;
    for (i, e) in entries.iter().enumerate() {
        if count(e) == 0 {
            return Err(format!("{key}[{i}].count must be at least 1"));
        }
        total = total.saturating_add(count(e));
    }
    if total > max {
        return Err(format!("{key}: {total} in all, more than {max}"));
    }
    Ok(entries.iter().flat_map(|e| std::iter::repeat_n(make(e), count(e))).collect())
}

impl LineFile {
    fn design(&self) -> Result<CatenaryDesign, String> {
        if let Some((i, s)) = self.spans.iter().enumerate().find(|(_, s)| s.droppers.len() > MAX_DROPPERS_PER_SPAN) {
            return Err(format!("spans[{i}].droppers: {} droppers, more than {MAX_DROPPERS_PER_SPAN}", s.droppers.len()));
        }
        let spans = expand(&self.spans, |s| s.count, |s| Span { length: s.length, droppers: s.droppers.clone(), presag: s.presag }, "spans", MAX_SPANS)?;
        let supports = expand(&self.supports, |s| s.count, |s| Support { encumbrance: s.encumbrance, stagger: s.stagger }, "supports", MAX_SPANS + 1)?;
        let n = spans.len();
        let evaluated_spans = match self.evaluated_spans {
            Some([first, last]) => {
                if first == 0 || last < first || last > n {
                    return Err(format!("evaluated_spans: [{first}, {last}] is not a first and last span (1-based) of the {n} spans"));
                }
                first - 1..last
            }
            // The two central spans (the EN 50318 convention), or the whole of a short line.
            None if n >= 3 => n / 2 - 1..n / 2 + 1,
            None => 0..n,
        };
        let d = &self.droppers;
        if d.stiffness.is_none() && d.ea.is_none() {
            return Err("droppers: give \"stiffness\" [N/m] or \"EA\" [N]".into());
        }
        let wire = |w: &WireEntry| Wire { mass_per_length: w.mass_per_length, tension: w.tension, ea: w.ea, ei: w.ei };
        let design = CatenaryDesign {
            name: self.name.clone(),
            spans,
            supports,
            contact_wire: wire(&self.contact_wire),
            messenger_wire: wire(&self.messenger_wire),
            contact_wire_height: self.contact_wire_height,
            dropper_mass_per_length: d.mass_per_length,
            dropper_stiffness: d.stiffness.unwrap_or(0.0),
            dropper_ea: d.ea,
            dropper_slack: d.slack,
            clamp_mass_contact: self.clamps.contact_wire,
            clamp_mass_messenger: self.clamps.messenger_wire,
            steady_arm_mass: self.steady_arm.mass,
            steady_arm_stiffness: self.steady_arm.stiffness,
            registration_arm: self.registration_arm.map(|a| Arm { mass: a.mass, stiffness: a.stiffness }),
            messenger_support_stiffness: self.messenger_support.stiffness,
            rayleigh_alpha: self.damping.alpha,
            rayleigh_beta: self.damping.beta,
            element_length: self.element_length.unwrap_or(1.0),
            evaluated_spans,
        };
        design.validate().map_err(|e| e.0)?;
        Ok(design)
    }
}

impl CatenaryDesign {
    /// Parses and checks a line file's text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<CatenaryDesign, String> {
        let file: LineFile = parse_json(text, origin)?;
        file.design().map_err(|e| format!("{origin}: {e}"))
    }

    /// Reads a line file.
    pub fn read(path: &Path) -> Result<CatenaryDesign, String> {
        Self::parse(&read_text(path)?, &path.display().to_string())
    }
}

impl PantographDesign {
    /// Parses and checks a pantograph file's text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<PantographDesign, String> {
        let file: PantographFile = parse_json(text, origin)?;
        if file.masses.is_empty() || file.masses.len() > MAX_STAGES {
            return Err(format!("{origin}: masses: a lumped-mass pantograph has 1 to {MAX_STAGES} masses (got {})", file.masses.len()));
        }
        let design = PantographDesign {
            stages: file.masses.iter().map(|s| Stage { mass: s.mass, stiffness: s.stiffness, damping: s.damping }).collect(),
            static_uplift: file.static_uplift,
            aero_coefficient: file.aero_coefficient,
        };
        design.validate().map_err(|DesignError(e)| format!("{origin}: {e}"))?;
        Ok(design)
    }

    /// Reads a pantograph file.
    pub fn read(path: &Path) -> Result<PantographDesign, String> {
        Self::parse(&read_text(path)?, &path.display().to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catenary::design::{Preset, LINE_2002, LINE_2018_SIMPLE};

    fn line_error(edit: impl Fn(&mut serde_json::Value)) -> String {
        let mut v: serde_json::Value = serde_json::from_str(LINE_2002.1).unwrap();
        edit(&mut v);
        CatenaryDesign::parse(&serde_json::to_string_pretty(&v).unwrap(), "my-line.json").unwrap_err()
    }

    #[test]
    fn shipped_files_are_the_presets() {
        for p in Preset::ALL {
            let [(line, _), (pantograph, _)] = p.files();
            assert!(line.starts_with("lines/") && pantograph.starts_with("pantographs/"));
            let c = p.catenary();
            assert_eq!(c.name, p.name());
            assert_eq!((c.span_count(), c.supports.len(), c.evaluated_spans.clone()), (10, 11, 4..6));
            assert!(c.supports.iter().all(|s| s.encumbrance == 1.2 && s.stagger.abs() == 0.2));
        }
        let c = CatenaryDesign::parse(LINE_2018_SIMPLE.1, "x").unwrap();
        assert_eq!(c.spans[0].droppers, (0..9).map(|k| 4.5 + 5.75 * k as f64).collect::<Vec<_>>());
        assert_eq!((c.dropper_ea, c.dropper_stiffness, c.rayleigh_beta), (Some(2.0e5), 2.0e5, 1.0e-4));
        // Parsed exactly as the literals (serde_json's float_roundtrip).
        assert_eq!(Preset::En50318_2018Simple.pantograph().aero_coefficient, 0.00097 * 3.6 * 3.6);
        assert_eq!(Preset::En50318_2002.pantograph().stages.len(), 2);
    }

    #[test]
    fn bad_line_files_name_file_key_and_reason() {
        let e = line_error(|v| v["contact_wire"]["colour"] = "copper".into());
        assert!(e.starts_with("my-line.json: ") && e.contains("unknown field `colour`"), "{e}");
        let e = line_error(|v| {
            v["contact_wire"].as_object_mut().unwrap().remove("tension");
        });
        assert!(e.contains("my-line.json") && e.contains("missing field `tension`"), "{e}");
        let e = line_error(|v| v["clamps"]["contact_wire"] = (-0.2).into());
        assert!(e.contains("my-line.json") && e.contains("clamps.contact_wire") && e.contains("positive"), "{e}");
        let e = line_error(|v| v["steady_arm"]["mass"] = (-1.0).into());
        assert!(e.contains("steady_arm.mass"), "{e}");
        let e = line_error(|v| v["spans"][0]["length"] = "sixty".into());
        assert!(e.contains("my-line.json") && e.contains("key \"length\"") && e.contains("invalid type"), "{e}");
        let e = line_error(|v| v["spans"][0]["count"] = 9.into());
        assert!(e.contains("supports: 9 spans need 10 supports (got 11)"), "{e}");
        let e = line_error(|v| v["supports"][3]["stagger"] = 200.into());
        assert!(e.contains("supports[3].stagger"), "{e}");
        let e = line_error(|v| v["spans"][0]["droppers"][2] = 70.0.into());
        assert!(e.contains("spans[0].droppers") && e.contains("outside the span"), "{e}");
        let e = line_error(|v| v["evaluated_spans"] = serde_json::json!([0, 2]));
        assert!(e.contains("evaluated_spans"), "{e}");
        let e = line_error(|v| {
            v["droppers"].as_object_mut().unwrap().remove("stiffness");
        });
        assert!(e.contains("droppers: give"), "{e}");
        // Sizes are checked before anything is allocated for them.
        let e = line_error(|v| v["spans"][0]["count"] = 1_000_000_000_000u64.into());
        assert!(e.contains(&format!("spans: 1000000000000 in all, more than {}", crate::catenary::design::MAX_SPANS)), "{e}");
        let e = line_error(|v| v["spans"][0]["droppers"] = serde_json::json!((1..100).map(|k| k as f64 * 0.5).collect::<Vec<_>>()));
        assert!(e.contains("more than 64"), "{e}");
        let e = line_error(|v| v["element_length"] = 1e-6.into());
        assert!(e.contains("element_length") && e.contains("nodes per wire"), "{e}");
        // Garbled JSON: where it broke.
        let e = CatenaryDesign::parse("{\"name\": \"x\",\n \"spans\": [", "garbled.json").unwrap_err();
        assert!(e.starts_with("garbled.json: ") && e.contains("line 2"), "{e}");
        let e = CatenaryDesign::read(Path::new("/nonexistent/line.json")).unwrap_err();
        assert!(e.contains("/nonexistent/line.json"), "{e}");
    }

    #[test]
    fn a_line_of_different_spans_reads() {
        let mut v: serde_json::Value = serde_json::from_str(LINE_2002.1).unwrap();
        v["spans"] = serde_json::json!([
            {"count": 2, "length": 60, "droppers": [5, 30, 55], "presag": 0},
            {"length": 48, "droppers": [4, 24, 44], "presag": 0.03},
            {"count": 2, "length": 60, "droppers": [5, 30, 55], "presag": 0}
        ]);
        v["supports"] = serde_json::json!([{"count": 6, "encumbrance": 1.1, "stagger": 0.3}]);
        v["registration_arm"] = serde_json::json!({"mass": 1.5, "stiffness": 2e4});
        v.as_object_mut().unwrap().remove("evaluated_spans");
        let c = CatenaryDesign::parse(&v.to_string(), "five.json").unwrap();
        assert_eq!(c.support_positions(), vec![0.0, 60.0, 120.0, 168.0, 228.0, 288.0]);
        assert_eq!(c.evaluated_spans, 1..3);
        assert_eq!(c.registration_arm, Some(Arm { mass: 1.5, stiffness: 2e4 }));
        assert!(c.dropper_slack);
    }

    #[test]
    fn pantograph_files() {
        let text = r#"{"name": "four", "masses": [
            {"mass": 6, "stiffness": 8000, "damping": 20}, {"mass": 5, "stiffness": 12000, "damping": 5},
            {"mass": 8, "stiffness": 9000, "damping": 0}, {"mass": 10, "stiffness": 80, "damping": 70}],
            "static_uplift": 100, "aero_coefficient": 0.01}"#;
        let p = PantographDesign::parse(text, "four.json").unwrap();
        assert_eq!(p.stages.len(), 4);
        assert_eq!(p.uplift(10.0), 101.0);
        let e = PantographDesign::parse(&text.replace("\"mass\": 5", "\"mass\": -5"), "four.json").unwrap_err();
        assert!(e.contains("four.json") && e.contains("masses[1].mass"), "{e}");
        let e = PantographDesign::parse(&text.replace("\"damping\": 70", "\"damping\": 70, \"friction\": 3"), "four.json").unwrap_err();
        assert!(e.contains("unknown field `friction`"), "{e}");
        let e = PantographDesign::parse(r#"{"name": "none", "masses": [], "static_uplift": 100, "aero_coefficient": 0}"#, "p.json").unwrap_err();
        assert!(e.contains("1 to 8 masses"), "{e}");
    }
}
