//! A vehicle from its file and the run's options: the bodies and elements of the
//! file, a wheel/rail contact for every wheelset (one contact table shared by all),
//! the track, and the suspension preloads of the loaded nominal configuration.

use super::element::WheelRail;
use super::file::{ContactEntry, VehicleFile};
use super::vehicle::Vehicle;
use crate::contact::hertz::{Hertz, Material};
use crate::contact::knife_edge::ConicalKnifeEdge;
use crate::contact::Setup;
use crate::creep::Law;
use crate::dynamics::wheelset::{ContactModel, CreepModel, ProfileContact};
use crate::profile::{self, Kind, Profile};
use crate::track::irregularity::Irregularities;
use crate::track::{Track, TrackLocal};
use std::path::Path;
use std::sync::Arc;

/// The run's choices that are not part of the vehicle.
#[derive(Clone, Debug)]
pub struct Options {
    /// The contact of the file, or the caller's.
    pub contact: Option<ContactEntry>,
    pub law: Law,
    /// Contact formulation of real profiles: CCF, ECF or ECF-online (see
    /// [`ContactModel::for_profiles`]).
    pub formulation: String,
    pub mu: f64,
    pub material: Material,
    /// Transverse radius of the rail head, for the fixed ellipse of conical wheels [m].
    pub rail_head_radius: f64,
    /// Lateral range of the contact table ±limit [m].
    pub limit_y: f64,
    pub track: Track,
    pub irregularities: Option<Arc<Irregularities>>,
    pub rail_distance: f64,
    pub gravity: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            contact: None,
            law: Law::Linear,
            formulation: "CCF".into(),
            mu: 0.36,
            material: Material { young: 2.1e11, poisson: 0.28 },
            rail_head_radius: 0.3,
            limit_y: 0.015,
            track: Track::Uniform(TrackLocal::uniform(0.0, 0.0, 1.5)),
            irregularities: None,
            rail_distance: 1.5,
            gravity: crate::constants::GRAVITY,
        }
    }
}

/// A built-in profile or a profile file, relative to `base`.
fn profile(spec: &str, kind: Kind, base: &Path, key: &str) -> Result<Profile, String> {
    if let Ok(p) = profile::builtin(spec) {
        if p.kind() != kind {
            return Err(format!("{key}: '{spec}' is a built-in {:?} profile, not a {kind:?} profile", p.kind()));
        }
        return Ok(p);
    }
    let path = base.join(spec);
    if !path.is_file() {
        return Err(format!("{key}: '{spec}' is neither a built-in profile nor a file (looked for {})", path.display()));
    }
    Profile::read(&path, Some(kind)).map_err(|e| format!("{key}: {e}"))
}

/// Builds the vehicle of `file` (relative profile names are looked up in `base`) and
/// settles it into its loaded nominal configuration.
pub fn build(file: &VehicleFile, base: &Path, options: &Options) -> Result<Vehicle, String> {
    let c = options.contact.clone().unwrap_or_else(|| file.contact.clone());
    let topology = file.topology(c.radius)?;
    if topology.wheelsets.is_empty() {
        return Err(format!("{}: a vehicle needs at least one body of role \"wheelset\"", file.name));
    }
    let weight: f64 = topology.bodies.iter().map(|b| b.mass).sum::<f64>() * options.gravity;
    let wheel_load = weight / (2.0 * topology.wheelsets.len() as f64);
    let material = options.material;
    let conical = c.wheel.trim().eq_ignore_ascii_case("conical");
    if conical && !options.formulation.trim().eq_ignore_ascii_case("CCF") {
        return Err(format!("contact.formulation = {} needs real profiles; conical wheels have the constraint contact only", options.formulation));
    }
    let (contact, fixed) = if conical {
        // Hertz at the static load: the wheel curved 1/r0 along the rolling direction,
        // the rail head crowned with its radius across.
        let e = Hertz::ellipse(wheel_load, 0.5 / c.radius, 0.5 / options.rail_head_radius, material, material);
        (ContactModel::Conical(ConicalKnifeEdge::new(c.conicity, c.radius, c.semi_distance)), Some((e.a, e.b)))
    } else {
        let wheel = profile(&c.wheel, Kind::Wheel, base, "contact.wheel")?;
        let rail = profile(&c.rail, Kind::Rail, base, "contact.rail")?;
        let setup =
            Setup { gauge: c.gauge, flange_back: c.flange_back, inclination: c.inclination, radius_left: c.radius, radius_right: c.radius, ..Setup::default() };
        let pc = ProfileContact::build(wheel, &rail, setup, options.limit_y, material)?;
        (ContactModel::for_profiles(&options.formulation, pc)?, None)
    };
    let creep = CreepModel::new(options.law, material.shear_modulus(), material.poisson, fixed);
    let wheelsets = topology
        .wheelsets
        .iter()
        .map(|&body| {
            let mut w = WheelRail::new(body, contact.clone(), creep.clone(), options.mu, options.irregularities.clone(), options.rail_distance)?;
            w.set_static_load(wheel_load)?;
            Ok(w)
        })
        .collect::<Result<Vec<_>, String>>()?;
    let resistance = topology.resistance;
    let motors = topology.motors;
    let joints = topology.joints;
    let mut vehicle =
        Vehicle::new(file.name.clone(), topology.bodies, topology.elements, wheelsets, topology.pantograph, options.track.clone(), options.gravity)?;
    vehicle.floor_height = file.floor_height.unwrap_or(1.2);
    vehicle.resistance = resistance;
    vehicle.motors = motors;
    vehicle.joints = joints;
    super::statics::settle(&mut vehicle)?;
    Ok(vehicle)
}
