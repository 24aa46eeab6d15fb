//! The wheel/rail pair of a wheelset on its track: two wheel and two rail profiles
//! placed in the track's cross-section.
//!
//! Frames (Shabana Chapter 4): the track frame has x along the track, y to the left
//! and z up, its origin on the centreline in the plane of the rail tops. Each side
//! s = +1 (left) or −1 (right) is described in its own lateral coordinate
//! u = s·y, positive towards that side's field side, so that one canonical
//! (right-side) profile serves both sides: the left profiles are mirrored by the sign.
//!
//! - **Wheels**: the tread datum (profile origin) of side s lies at u = d on the axle,
//!   d = flange back/2 + datum offset (EN 13715: the tread datum is 70 mm from the
//!   flange back), at the nominal rolling radius r_s; a profile point y_w has axle
//!   coordinate u = d + y_w and radius ρ = r_s − z_w(y_w).
//! - **Rails**: the canonical profile is rotated about its origin by the inclination
//!   α towards the track centre, lowered so that its highest point is at z = 0, and
//!   shifted laterally so that its gauge point (the innermost point `gauge_height`
//!   below the top) lies at u = gauge/2 (EN 13848-1 measures gauge 14 mm below the
//!   running surface). The placed rail is resampled as z_r(u), a function of the
//!   side coordinate, with the canonical coordinate y_r(u) beside it.

use crate::geometry::{CubicSpline, Cursor};
use crate::profile::{Kind, Profile};
use std::fmt;

/// Track and wheelset dimensions that place the profiles, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// Track gauge [m] (1.435 standard gauge).
    pub gauge: f64,
    /// Depth of the gauge point below the rail top [m] (0.014, EN 13848-1).
    pub gauge_height: f64,
    /// Distance between the flange backs of the wheelset [m] (1.360).
    pub flange_back: f64,
    /// Distance of the tread datum from the flange back [m] (0.070, EN 13715).
    pub datum_offset: f64,
    /// Rail inclination as the tangent of the cant angle towards the track centre
    /// (0.025 for 1:40, 0.05 for 1:20).
    pub inclination: f64,
    /// Nominal rolling radii of the left and right wheels at the tread datum [m].
    pub radius_left: f64,
    pub radius_right: f64,
}

impl Default for Setup {
    fn default() -> Self {
        Setup { gauge: 1.435, gauge_height: 0.014, flange_back: 1.360, datum_offset: 0.070, inclination: 0.025, radius_left: 0.46, radius_right: 0.46 }
    }
}

/// Why a wheel/rail pair cannot be set up.
#[derive(Clone, Debug, PartialEq)]
pub enum PairError {
    /// A wheel profile given as a rail or the other way round.
    WrongKind(String),
    /// A dimension that is not positive and finite, or inconsistent.
    Dimension(String),
    /// The rail profile does not reach down to the gauge height on its gauge side.
    NoGaugePoint(String),
}

impl fmt::Display for PairError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PairError::WrongKind(m) | PairError::Dimension(m) | PairError::NoGaugePoint(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for PairError {}

/// A rail profile placed on its side of the track.
#[derive(Clone, Debug)]
pub struct PlacedRail {
    /// z_r(u): the rail surface over the side coordinate.
    surface: CubicSpline,
    /// y_r(u): the canonical profile coordinate of the point at u.
    canonical: CubicSpline,
    /// Lateral position u of the rail profile's origin.
    pub origin: f64,
}

impl PlacedRail {
    /// Resampling step of the placed rail [m]: fine against the head radii (13 mm).
    const STEP: f64 = 1e-4;

    fn new(rail: &Profile, setup: &Setup) -> Result<Self, PairError> {
        let alpha = setup.inclination.atan();
        let (sa, ca) = alpha.sin_cos();
        let (y0, y1) = rail.domain();
        let n = ((y1 - y0) / Self::STEP).ceil() as usize + 1;
        let mut u = Vec::with_capacity(n);
        let mut z = Vec::with_capacity(n);
        let mut yc = Vec::with_capacity(n);
        let mut cursor = Cursor::default();
        for i in 0..n {
            let y = (y0 + (y1 - y0) * i as f64 / (n - 1) as f64).min(y1);
            let (zr, _, _) = rail.evaluate_with(&mut cursor, y);
            // Rotation by +α in the (u, z) plane tilts the rail's up-normal towards −u,
            // the track centre.
            let (ur, zrot) = (y * ca - zr * sa, y * sa + zr * ca);
            // Steep flanks can fold back under the rotation; keep the visible surface.
            if u.last().is_some_and(|&last| ur <= last) {
                continue;
            }
            u.push(ur);
            z.push(zrot);
            yc.push(y);
        }
        let top = z.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let depth = -setup.gauge_height;
        // The gauge point: the first crossing of the gauge height from the gauge side.
        let crossing = (1..u.len()).find(|&i| z[i - 1] - top <= depth && z[i] - top > depth);
        let i = crossing.ok_or_else(|| {
            PairError::NoGaugePoint(format!(
                "rail profile '{}' does not reach {:.1} mm below its top on the gauge side, so the gauge cannot be set",
                rail.name(),
                setup.gauge_height * 1e3
            ))
        })?;
        let t = (depth - (z[i - 1] - top)) / (z[i] - z[i - 1]);
        let u_gauge = u[i - 1] + t * (u[i] - u[i - 1]);
        let shift = 0.5 * setup.gauge - u_gauge;
        for (ui, zi) in u.iter_mut().zip(z.iter_mut()) {
            *ui += shift;
            *zi -= top;
        }
        let surface = CubicSpline::natural(&u, &z).map_err(|e| PairError::Dimension(format!("placed rail: {e}")))?;
        let canonical = CubicSpline::natural(&u, &yc).map_err(|e| PairError::Dimension(format!("placed rail: {e}")))?;
        Ok(PlacedRail { surface, canonical, origin: shift })
    }

    /// The side-coordinate extent of the rail surface.
    pub fn domain(&self) -> (f64, f64) {
        self.surface.domain()
    }

    /// (z_r, dz_r/du, d²z_r/du²) at u.
    pub fn surface_with(&self, cursor: &mut Cursor, u: f64) -> (f64, f64, f64) {
        self.surface.evaluate_with(cursor, u)
    }

    /// The canonical rail-profile coordinate at u (from the rail's origin, towards
    /// the field side, before the inclination).
    pub fn canonical(&self, u: f64) -> f64 {
        self.canonical.value(u)
    }
}

/// One side's wheel and rail.
#[derive(Clone, Debug)]
pub struct Side {
    pub wheel: Profile,
    pub rail: PlacedRail,
    /// Nominal rolling radius at the tread datum [m].
    pub radius: f64,
    /// Axle coordinate of the tread datum [m].
    pub datum: f64,
}

/// Both sides of a wheelset on its track.
#[derive(Clone, Debug)]
pub struct WheelRailPair {
    pub left: Side,
    pub right: Side,
    pub setup: Setup,
}

impl WheelRailPair {
    /// The pair from the wheel and rail profiles of each side (canonical, right-side
    /// form; module documentation).
    pub fn new(wheel_left: Profile, wheel_right: Profile, rail_left: &Profile, rail_right: &Profile, setup: Setup) -> Result<Self, PairError> {
        let positive = [
            ("gauge", setup.gauge),
            ("gauge height", setup.gauge_height),
            ("flange back", setup.flange_back),
            ("left radius", setup.radius_left),
            ("right radius", setup.radius_right),
        ];
        for (name, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return Err(PairError::Dimension(format!("{name} must be positive and finite, got {v}")));
            }
        }
        if !(setup.inclination.abs() < 0.2 && setup.datum_offset.is_finite()) {
            return Err(PairError::Dimension(format!("rail inclination {} out of range (|tan α| < 0.2)", setup.inclination)));
        }
        if setup.flange_back >= setup.gauge {
            return Err(PairError::Dimension(format!("flange back {} m must be smaller than the gauge {} m", setup.flange_back, setup.gauge)));
        }
        for w in [&wheel_left, &wheel_right] {
            if w.kind() != Kind::Wheel {
                return Err(PairError::WrongKind(format!("'{}' is a rail profile, not a wheel profile", w.name())));
            }
        }
        for r in [rail_left, rail_right] {
            if r.kind() != Kind::Rail {
                return Err(PairError::WrongKind(format!("'{}' is a wheel profile, not a rail profile", r.name())));
            }
        }
        let datum = 0.5 * setup.flange_back + setup.datum_offset;
        let left = Side { wheel: wheel_left, rail: PlacedRail::new(rail_left, &setup)?, radius: setup.radius_left, datum };
        let right = Side { wheel: wheel_right, rail: PlacedRail::new(rail_right, &setup)?, radius: setup.radius_right, datum };
        Ok(WheelRailPair { left, right, setup })
    }

    /// The same wheel and rail profile on both sides.
    pub fn symmetric(wheel: Profile, rail: &Profile, setup: Setup) -> Result<Self, PairError> {
        WheelRailPair::new(wheel.clone(), wheel, rail, rail, setup)
    }

    /// Side +1 (left) or −1 (right).
    pub fn side(&self, sign: f64) -> &Side {
        if sign > 0.0 {
            &self.left
        } else {
            &self.right
        }
    }

    /// Height of the axle centre above the rail-top plane in the centred position,
    /// the reference of the vertical displacement [m].
    pub fn reference_height(&self) -> f64 {
        0.5 * (self.left.radius + self.right.radius)
    }
}
