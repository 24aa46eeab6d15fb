//! The vehicle file: a vehicle as data (JSON through serde, which the project already
//! uses and every tool can write). Unknown keys are refused, every value is checked,
//! and each error names the file, the key and the reason.
//!
//! Positions are given in the vehicle's nominal frame on tangent track: x forward
//! from the vehicle's reference point, y to the left, z up from the plane of the
//! rails, in metres; the nominal configuration is the loaded one (the bodies at their
//! running heights), and every spring carries there the static load that the engine
//! computes for it (see [`super::statics`]).
//!
//! ```json
//! {
//!   "name": "Manchester benchmark passenger vehicle 1",
//!   "bodies": [
//!     { "name": "carbody", "role": "carbody", "mass": 32000, "inertia": [56800, 1.97e6, 1.97e6], "x": 0, "height": 1.8 },
//!     { "name": "bogie1", "role": "bogie", "mass": 2615, "inertia": [1722, 1476, 3067], "x": 9.5, "height": 0.6 },
//!     { "name": "wheelset1", "role": "wheelset", "mass": 1813, "inertia": [1120, 112, 1120], "x": 10.78 }
//!   ],
//!   "elements": [
//!     { "name": "primary1", "type": "spring_damper", "between": ["bogie1", "wheelset1"], "at": [10.78, 1.0, 0.46],
//!       "mirror": true, "stiffness": [31.391e6, 3.884e6, 1.22e6], "damping": [15e3, 2e3, 4e3] },
//!     { "name": "yaw1", "type": "yaw_spring", "between": ["carbody", "bogie1"], "stiffness": 10500 }
//!   ],
//!   "contact": { "wheel": "S1002", "rail": "UIC60", "inclination": 0.025 },
//!   "pantograph": { "body": "carbody", "at": [-6.0, 0.0, 3.9] }
//! }
//! ```

use super::body::{Body, Role};
use super::element::{BumpStop, Element, Kind, RotationalSpring, SpringDamper};
use super::joint::Joint;
use super::vehicle::Attachment;
use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;
use std::path::Path;

/// Largest vehicle file read [bytes], and the most bodies, elements and table rows.
pub const MAX_FILE_BYTES: u64 = 4 << 20;
pub const MAX_BODIES: usize = 64;
pub const MAX_ELEMENTS: usize = 4096;
pub const MAX_TABLE_ROWS: usize = 1000;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    pub name: String,
    /// Where the data come from (free text).
    #[serde(default)]
    pub source: String,
    pub bodies: Vec<BodyEntry>,
    pub elements: Vec<ElementEntry>,
    #[serde(default)]
    pub contact: ContactEntry,
    #[serde(default)]
    pub pantograph: Option<PantographEntry>,
    /// Height of the carbody floor above the rails, where the carbody accelerations
    /// are reported [m] (1.2 m when omitted).
    #[serde(default)]
    pub floor_height: Option<f64>,
    /// Running resistance of the vehicle (Davis), acting on one body.
    #[serde(default)]
    pub running_resistance: Option<ResistanceEntry>,
    /// Joints: constraints that only the augmented formulation expresses.
    #[serde(default)]
    pub joints: Vec<JointEntry>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum JointType {
    /// A pinned link of fixed length between two points (a traction rod); it holds
    /// the second body along the track in place of its prescribed station.
    Distance,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointEntry {
    pub name: String,
    #[serde(rename = "type")]
    pub kind: JointType,
    /// [a, b]: the link holds b.
    pub between: [String; 2],
    /// The end on a and the end on b [x, y, z] [m].
    pub at: [[f64; 3]; 2],
}

/// F = a + b·v + c·v² against the motion [N, N·s/m, N·s²/m²].
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResistanceEntry {
    pub body: String,
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum RoleEntry {
    Carbody,
    Bogie,
    Wheelset,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyEntry {
    pub name: String,
    pub role: RoleEntry,
    /// [kg]
    pub mass: f64,
    /// Principal moments [Ixx, Iyy, Izz], or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] [kg·m²].
    pub inertia: Vec<f64>,
    /// Longitudinal position of the centre of gravity [m].
    pub x: f64,
    /// Height of the centre of gravity above the rails [m]; a wheelset's is its
    /// rolling radius (from the contact) when omitted.
    #[serde(default)]
    pub height: Option<f64>,
    /// Wheelset: the body that carries its traction motor (a frame-mounted motor on
    /// the bogie): the reaction of `traction_torque` acts on it. Omitted, the torque
    /// has no reaction in the vehicle (as from outside it).
    #[serde(default)]
    pub motor: Option<String>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ElementType {
    SpringDamper,
    YawSpring,
    AntiRollBar,
    BumpStop,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementEntry {
    pub name: String,
    #[serde(rename = "type")]
    pub kind: ElementType,
    /// [a, b]: the force on b, its reaction on a, in a's axes.
    pub between: [String; 2],
    /// Attachment point [x, y, z] [m] (spring_damper, bump_stop).
    #[serde(default)]
    pub at: Option<[f64; 3]>,
    /// Also the element mirrored to −y (names get ".left" and ".right").
    #[serde(default)]
    pub mirror: bool,
    /// spring_damper: [kx, ky, kz] [N/m]; yaw_spring, anti_roll_bar: k [N·m/rad].
    #[serde(default)]
    pub stiffness: Option<serde_json::Value>,
    /// spring_damper: [cx, cy, cz] [N·s/m]; yaw_spring, anti_roll_bar: c [N·m·s/rad].
    #[serde(default)]
    pub damping: Option<serde_json::Value>,
    /// bump_stop: "lateral", "longitudinal" or "vertical".
    #[serde(default)]
    pub direction: Option<String>,
    /// bump_stop: free travel [m].
    #[serde(default)]
    pub clearance: Option<f64>,
    /// bump_stop: [[deflection m, force N], …], deflections increasing past the clearance.
    #[serde(default)]
    pub table: Option<Vec<[f64; 2]>>,
}

/// The wheel/rail contact of every wheelset (the FMU's parameters override it).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactEntry {
    /// Built-in profile name, a profile file (relative to the vehicle file), or
    /// "conical" for cones of `conicity` on knife-edge rails.
    pub wheel: String,
    pub rail: String,
    pub inclination: f64,
    pub gauge: f64,
    pub flange_back: f64,
    /// Nominal rolling radius [m].
    pub radius: f64,
    /// Conical wheels only: conicity and lateral semi-distance of the contact points.
    pub conicity: f64,
    pub semi_distance: f64,
}

impl Default for ContactEntry {
    fn default() -> Self {
        ContactEntry {
            wheel: "S1002".into(),
            rail: "UIC60".into(),
            inclination: 0.025,
            gauge: 1.435,
            flange_back: 1.360,
            radius: 0.46,
            conicity: 0.05,
            semi_distance: 0.75,
        }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PantographEntry {
    pub body: String,
    /// Base of the pantograph on the roof [x, y, z] [m].
    pub at: [f64; 3],
}

/// The bodies, elements and pantograph of a file, with the wheelsets' indices.
#[derive(Clone, Debug)]
pub struct Topology {
    pub bodies: Vec<Body>,
    pub elements: Vec<Element>,
    /// Body index of each wheelset, in the order of the file.
    pub wheelsets: Vec<usize>,
    pub pantograph: Option<Attachment>,
    pub resistance: Option<(usize, [f64; 3])>,
    /// The body carrying each wheelset's motor, in the order of `wheelsets`.
    pub motors: Vec<Option<usize>>,
    pub joints: Vec<Joint>,
}

/// A number from a JSON value that may be a number or an array of three.
fn three(v: &serde_json::Value, key: &str) -> Result<Vector3<f64>, String> {
    let list: Vec<f64> = match v {
        serde_json::Value::Number(n) => vec![n.as_f64().unwrap_or(f64::NAN)],
        serde_json::Value::Array(a) => a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect(),
        _ => return Err(format!("{key}: expected an array of three numbers")),
    };
    match list[..] {
        [x, y, z] if [x, y, z].iter().all(|c| c.is_finite() && *c >= 0.0) => Ok(Vector3::new(x, y, z)),
        _ => Err(format!("{key}: expected three finite, non-negative numbers, got {v}")),
    }
}

fn needs<'a>(v: &'a Option<serde_json::Value>, key: &str) -> Result<&'a serde_json::Value, String> {
    v.as_ref().ok_or(format!(".{key}: missing"))
}

fn one(v: &serde_json::Value, key: &str) -> Result<f64, String> {
    match v.as_f64() {
        Some(x) if x.is_finite() && x >= 0.0 => Ok(x),
        _ => Err(format!("{key}: expected one finite, non-negative number, got {v}")),
    }
}

impl VehicleFile {
    /// Reads a vehicle file: a regular file of at most [`MAX_FILE_BYTES`].
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = crate::input_file::read_text(path, "a vehicle file", MAX_FILE_BYTES)?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses and checks a vehicle file's text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, String> {
        let file: VehicleFile = serde_json::from_str(text).map_err(|e| format!("{origin}: {e}"))?;
        file.check().map_err(|e| format!("{origin}: {e}"))?;
        Ok(file)
    }

    fn check(&self) -> Result<(), String> {
        if self.bodies.is_empty() || self.bodies.len() > MAX_BODIES {
            return Err(format!("bodies: {} bodies (1 to {MAX_BODIES} allowed)", self.bodies.len()));
        }
        if self.elements.len() > MAX_ELEMENTS {
            return Err(format!("elements: {} elements (at most {MAX_ELEMENTS})", self.elements.len()));
        }
        for (i, b) in self.bodies.iter().enumerate() {
            let key = format!("bodies[{i}] ({})", b.name);
            if self.bodies[..i].iter().any(|o| o.name == b.name) {
                return Err(format!("{key}: the name '{}' is used twice", b.name));
            }
            if !(b.mass.is_finite() && b.mass > 0.0) {
                return Err(format!("{key}.mass = {}: a mass must be positive and finite", b.mass));
            }
            inertia(&b.inertia).map_err(|e| format!("{key}.inertia: {e}"))?;
            if !b.x.is_finite() || b.height.is_some_and(|h| !h.is_finite()) {
                return Err(format!("{key}: x and height must be finite"));
            }
            if let Some(m) = &b.motor {
                if b.role != RoleEntry::Wheelset {
                    return Err(format!("{key}.motor: only a wheelset is driven by a motor"));
                }
                if self.index(m).is_none_or(|j| j == i) {
                    return Err(format!("{key}.motor: '{m}' names no other body"));
                }
            }
        }
        for (i, e) in self.elements.iter().enumerate() {
            self.element(e).map_err(|m| format!("elements[{i}] ({}){m}", e.name))?;
        }
        if let Some(p) = &self.pantograph {
            if self.index(&p.body).is_none() {
                return Err(format!("pantograph.body: no body named '{}'", p.body));
            }
            if p.at.iter().any(|x| !x.is_finite()) {
                return Err("pantograph.at: the position must be finite".into());
            }
        }
        if let Some(r) = &self.running_resistance {
            if self.index(&r.body).is_none() {
                return Err(format!("running_resistance.body: no body named '{}'", r.body));
            }
            for (k, v) in [("a", r.a), ("b", r.b), ("c", r.c)] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(format!("running_resistance.{k} = {v}: must be finite and non-negative"));
                }
            }
        }
        if self.joints.len() > MAX_BODIES {
            return Err(format!("joints: {} joints (at most {MAX_BODIES})", self.joints.len()));
        }
        for (i, j) in self.joints.iter().enumerate() {
            let key = format!("joints[{i}] ({})", j.name);
            let (a, b) = (self.index(&j.between[0]), self.index(&j.between[1]));
            let (Some(a), Some(b)) = (a, b) else {
                return Err(format!("{key}.between: no body named '{}'", if a.is_none() { &j.between[0] } else { &j.between[1] }));
            };
            if a == b {
                return Err(format!("{key}.between: a joint joins two different bodies"));
            }
            if self.joints[..i].iter().any(|o| o.between[1] == j.between[1]) {
                return Err(format!("{key}.between: '{}' is held by another joint already", j.between[1]));
            }
            if j.at.iter().flatten().any(|x| !x.is_finite()) {
                return Err(format!("{key}.at: the end points must be finite"));
            }
            let length = (Vector3::from(j.at[0]) - Vector3::from(j.at[1])).norm();
            if !(length > 1e-3 && length < 50.0) {
                return Err(format!("{key}.at: a link of {length} m (1 mm to 50 m expected)"));
            }
        }
        if let Some(h) = self.floor_height {
            if !(h.is_finite() && h > 0.0 && h < 6.0) {
                return Err(format!("floor_height = {h}: expected a height above the rails between 0 and 6 m"));
            }
        }
        let c = &self.contact;
        for (k, v, lo, hi) in [
            ("inclination", c.inclination, 0.0, 0.2),
            ("gauge", c.gauge, 0.5, 2.0),
            ("flange_back", c.flange_back, 0.5, 2.0),
            ("radius", c.radius, 0.1, 1.5),
            ("conicity", c.conicity, 0.0, 1.0),
            ("semi_distance", c.semi_distance, 0.2, 1.5),
        ] {
            if !(v >= lo && v <= hi) {
                return Err(format!("contact.{k} = {v} is outside [{lo}, {hi}]"));
            }
        }
        Ok(())
    }

    fn index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Checks one element entry and returns the elements it stands for (two when
    /// mirrored); errors start with ".key".
    fn element(&self, e: &ElementEntry) -> Result<Vec<Element>, String> {
        let a = self.index(&e.between[0]).ok_or(format!(".between: no body named '{}'", e.between[0]))?;
        let b = self.index(&e.between[1]).ok_or(format!(".between: no body named '{}'", e.between[1]))?;
        if a == b {
            return Err(".between: an element joins two different bodies".into());
        }
        let at = || -> Result<Vector3<f64>, String> {
            let p = e.at.ok_or(".at: missing (the attachment point)")?;
            if p.iter().any(|x| !x.is_finite()) {
                return Err(".at: the position must be finite".into());
            }
            Ok(Vector3::from(p))
        };
        let arms = |p: Vector3<f64>| {
            let (ba, bb) = (&self.bodies[a], &self.bodies[b]);
            let ha = ba.height.unwrap_or(self.contact.radius);
            let hb = bb.height.unwrap_or(self.contact.radius);
            (p - Vector3::new(ba.x, 0.0, ha), p - Vector3::new(bb.x, 0.0, hb))
        };
        let rotational = |axis: usize| -> Result<RotationalSpring, String> {
            let k = one(needs(&e.stiffness, "stiffness")?, ".stiffness")?;
            let c = e.damping.as_ref().map(|d| one(d, ".damping")).transpose()?.unwrap_or(0.0);
            let (mut ks, mut cs) = (Vector3::zeros(), Vector3::zeros());
            ks[axis] = k;
            cs[axis] = c;
            Ok(RotationalSpring { stiffness: ks, damping: cs, preload: Vector3::zeros() })
        };
        let kinds: Vec<(String, Kind)> = match e.kind {
            ElementType::SpringDamper | ElementType::BumpStop => {
                let p = at()?;
                let mut places = vec![(e.name.clone(), p)];
                if e.mirror {
                    let q = Vector3::new(p.x, -p.y, p.z);
                    let (l, r) = if p.y >= 0.0 { (p, q) } else { (q, p) };
                    places = vec![(format!("{}.left", e.name), l), (format!("{}.right", e.name), r)];
                }
                let mut out = vec![];
                for (name, p) in places {
                    let (arm_a, arm_b) = arms(p);
                    let kind = if e.kind == ElementType::SpringDamper {
                        let stiffness = three(needs(&e.stiffness, "stiffness")?, ".stiffness")?;
                        let damping = e.damping.as_ref().map(|d| three(d, ".damping")).transpose()?.unwrap_or_default();
                        Kind::SpringDamper(SpringDamper { arm_a, arm_b, stiffness, damping, preload: Vector3::zeros() })
                    } else {
                        let direction = match e.direction.as_deref() {
                            Some("lateral") => Vector3::y(),
                            Some("longitudinal") => Vector3::x(),
                            Some("vertical") => Vector3::z(),
                            other => return Err(format!(".direction: {other:?}, expected \"lateral\", \"longitudinal\" or \"vertical\"")),
                        };
                        let clearance = e.clearance.ok_or(".clearance: missing")?;
                        if !(clearance.is_finite() && clearance >= 0.0) {
                            return Err(format!(".clearance = {clearance}: must be finite and non-negative"));
                        }
                        let rows = e.table.as_ref().ok_or(".table: missing")?;
                        if rows.is_empty() || rows.len() > MAX_TABLE_ROWS {
                            return Err(format!(".table: {} rows (1 to {MAX_TABLE_ROWS})", rows.len()));
                        }
                        let mut prev = (clearance, 0.0);
                        for (i, &[d, f]) in rows.iter().enumerate() {
                            if !(d.is_finite() && f.is_finite() && d > prev.0 && f >= prev.1) {
                                return Err(format!(".table[{i}] = [{d}, {f}]: deflections must increase past the clearance and forces must not decrease"));
                            }
                            prev = (d, f);
                        }
                        let table = rows.iter().map(|r| (r[0], r[1])).collect();
                        Kind::BumpStop(BumpStop { arm_a, arm_b, direction, clearance, table })
                    };
                    out.push((name, kind));
                }
                out
            }
            ElementType::YawSpring => vec![(e.name.clone(), Kind::Rotational(rotational(2)?))],
            ElementType::AntiRollBar => vec![(e.name.clone(), Kind::Rotational(rotational(0)?))],
        };
        Ok(kinds.into_iter().map(|(name, kind)| Element { name, a, b, kind }).collect())
    }

    /// The bodies and elements; a wheelset's height defaults to `radius`.
    pub fn topology(&self, radius: f64) -> Result<Topology, String> {
        let mut bodies = vec![];
        let mut wheelsets = vec![];
        for (i, b) in self.bodies.iter().enumerate() {
            let role = match b.role {
                RoleEntry::Carbody => Role::Carbody,
                RoleEntry::Bogie => Role::Bogie,
                RoleEntry::Wheelset => {
                    wheelsets.push(i);
                    Role::Wheelset
                }
            };
            let height = b.height.unwrap_or(radius);
            bodies.push(Body { name: b.name.clone(), role, mass: b.mass, inertia: inertia(&b.inertia)?, x: b.x, height });
        }
        let mut elements = vec![];
        for e in &self.elements {
            elements.extend(self.element(e)?);
        }
        let pantograph = self.pantograph.as_ref().map(|p| {
            let body = self.index(&p.body).unwrap_or(0);
            Attachment { body, arm: Vector3::from(p.at) - Vector3::new(bodies[body].x, 0.0, bodies[body].height) }
        });
        let resistance = self.running_resistance.as_ref().map(|r| (self.index(&r.body).unwrap_or(0), [r.a, r.b, r.c]));
        let motors = wheelsets.iter().map(|&i| self.bodies[i].motor.as_ref().and_then(|m| self.index(m))).collect();
        let joints = self
            .joints
            .iter()
            .map(|j| {
                let (a, b) = (self.index(&j.between[0]).unwrap_or(0), self.index(&j.between[1]).unwrap_or(0));
                let arm = |k: usize, p: [f64; 3]| Vector3::from(p) - Vector3::new(bodies[k].x, 0.0, bodies[k].height);
                let length = (Vector3::from(j.at[0]) - Vector3::from(j.at[1])).norm();
                Joint { name: j.name.clone(), a, b, arm_a: arm(a, j.at[0]), arm_b: arm(b, j.at[1]), length }
            })
            .collect();
        Ok(Topology { bodies, elements, wheelsets, pantograph, resistance, motors, joints })
    }
}

/// The inertia tensor of three principal or six moments, checked to be physical: positive
/// definite and each principal moment at most the sum of the other two.
fn inertia(v: &[f64]) -> Result<Matrix3<f64>, String> {
    let m = match *v {
        [a, b, c] => Matrix3::new(a, 0.0, 0.0, 0.0, b, 0.0, 0.0, 0.0, c),
        [a, b, c, xy, xz, yz] => Matrix3::new(a, -xy, -xz, -xy, b, -yz, -xz, -yz, c),
        _ => return Err(format!("{} values, expected [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]", v.len())),
    };
    if v.iter().any(|x| !x.is_finite()) {
        return Err("the moments must be finite".into());
    }
    let e = m.symmetric_eigenvalues();
    let (lo, sum) = (e.min(), e.sum());
    if !(lo > 0.0) {
        return Err(format!("not positive definite (principal moments {:.4e}, {:.4e}, {:.4e} kg·m²)", e[0], e[1], e[2]));
    }
    if e.iter().any(|&x| x > sum - x + 1e-9 * sum) {
        return Err(format!("principal moments {:.4e}, {:.4e}, {:.4e} kg·m² violate the triangle inequality: no body has them", e[0], e[1], e[2]));
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn minimal(body: &str, element: &str) -> String {
        format!(
            r#"{{"name": "t", "bodies": [{{"name": "a", "role": "bogie", "mass": 100, "inertia": [10, 10, 10], "x": 0, "height": 0.6}},
            {body}], "elements": [{element}]}}"#
        )
    }

    const B: &str = r#"{"name": "w", "role": "wheelset", "mass": 1000, "inertia": [100, 10, 100], "x": 1}"#;
    const E: &str = r#"{"name": "p", "type": "spring_damper", "between": ["a", "w"], "at": [1, 1, 0.46], "mirror": true, "stiffness": [1, 2, 3]}"#;

    #[test]
    fn a_valid_file_gives_bodies_and_mirrored_elements() {
        let f = VehicleFile::parse(&minimal(B, E), "t.json").unwrap();
        let t = f.topology(0.46).unwrap();
        assert_eq!(t.wheelsets, vec![1]);
        assert_eq!(t.elements.len(), 2);
        assert_eq!(t.elements[0].name, "p.left");
        match &t.elements[1].kind {
            Kind::SpringDamper(s) => {
                assert!((s.arm_a - Vector3::new(1.0, -1.0, -0.14)).norm() < 1e-15);
                assert!((s.arm_b - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
            }
            _ => panic!(),
        }
    }

    #[test]
    fn errors_name_the_file_the_key_and_the_reason() {
        let cases = [
            (minimal(&B.replace("1000", "-5"), E), "t.json: bodies[1] (w).mass = -5"),
            (minimal(&B.replace("[100, 10, 100]", "[100, 10, 300]"), E), "bodies[1] (w).inertia: principal moments"),
            (minimal(&B.replace("[100, 10, 100]", "[100, -10, 100]"), E), "not positive definite"),
            (minimal(&B.replace("\"x\"", "\"mas\": 1, \"x\""), E), "unknown field `mas`"),
            (minimal(B, &E.replace("\"w\"]", "\"v\"]")), "elements[0] (p).between: no body named 'v'"),
            (minimal(B, &E.replace("[1, 2, 3]", "[1, 2]")), "elements[0] (p).stiffness: expected three"),
            (minimal(B, &E.replace("\"stiffness\": [1, 2, 3]", "\"damping\": [1, 1, 1]")), "elements[0] (p).stiffness: missing"),
            (minimal(&B.replace(", \"x\": 1", ""), E), "missing field `x`"),
        ];
        for (text, expected) in cases {
            let err = VehicleFile::parse(&text, "t.json").unwrap_err();
            assert!(err.contains(expected) && err.starts_with("t.json: "), "{err}\n  expected: {expected}");
        }
    }
}
