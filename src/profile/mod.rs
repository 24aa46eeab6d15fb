//! Wheel and rail profiles: the cross-sections of the running surfaces.
//!
//! # The canonical convention
//! Every profile, whatever its source, is held in one form (the form of the EN 15302
//! reference data and of A_WRCC; SIMPACK and MiniProf files are converted on reading):
//! - it is the profile of the **right** wheel or rail, seen from behind the vehicle;
//!   the left one is its mirror image, which the contact geometry applies;
//! - `y` [m] is lateral, **positive towards the field side** (away from the track
//!   centre), so a wheel's flange lies at negative y;
//! - `z` [m] is vertical, **positive upwards** (from the rail towards the axle);
//! - a **wheel** profile has its origin at the tread datum (the running circle, on the
//!   nominal radius; EN 13715 puts it 70 mm from the flange back), so the rolling
//!   radius at y is r(y) = r_nominal − z(y) and the flange tip of S1002 lies at
//!   z = −28 mm;
//! - a **rail** profile has its origin at the top of the rail head as the profile is
//!   given (upright for the built-in UIC60, on the head's symmetry axis); the track's
//!   rail inclination rotates it about that origin towards the track centre.
//!
//! A profile is a function z(y) on its domain, carried by a C2 cubic spline with exact
//! slope and curvature. Vertical parts of the input (a flange back, the vertical
//! sides of some rail drawings), which are not functions of y and never carry a
//! contact seen from above or below, are dropped on reading.
//!
//! # Sources of profiles
//! - [`builtin`]: the analytic S1002 wheel (EN 13715, ORE/UIC sections), the UIC60 / 60E1 rail
//!   (EN 13674-1), conical wheels and a knife-edge rail for tests ([`generators`]);
//! - [`Profile::from_measured`]: measured or tabulated points, cleaned and smoothed
//!   by Reinsch's spline to the data's resolution ([`measured`]);
//! - [`Profile::read`]: SIMPACK `.prw`/`.prr`, MiniProf `.whl`/`.ban` and plain text
//!   files, converted into this convention ([`formats`]), and `Profile::write`.
//!
//! All lengths are in metres inside; files hold millimetres.
//!
//! # Conversion on reading (details in [`formats`])
//! - **SIMPACK** `.prw`/`.prr`: the file's own keywords are applied as CONTACT applies
//!   them (shift, bounds, mirror.y/z, units.len.f, inversion), which gives CONTACT's
//!   canonical form: right side, y to the field side, z **downwards**; z is negated.
//!   The Manchester benchmark S1002 (mirror.y = 1, inversion = 1) so reads with its
//!   flange at negative y, the tip at z = −28 mm, the origin at the tread datum.
//! - **MiniProf** `.whl`/`.ban`: X, Y columns (ColumnDef) plus offsets; the vertical
//!   sense and, for wheels, the side are recognised from the shape (the flange tip is
//!   a wheel's lowest point and goes to negative y; the crown is a rail's highest).
//! - **Plain** `.txt`/`.dat`/`.csv` (y, z in mm): taken as already canonical, as the
//!   EN 15302 reference profiles are.
//!
//! Every reader then cleans and smooths the points ([`measured`]): what is not
//! visible from the mating body and the end parts steeper than [`MAX_SLOPE`] are
//! dropped, and Reinsch's spline with [`DEFAULT_TOLERANCE`] carries the rest. A rail
//! file's inclination or cant stays in the profile (the MBench UIC60 is canted 1:40,
//! the EN 15302 SUIC519A inclined 1:20): the track's inclination is then to be set
//! to zero, or the profile rotated back with [`Profile::rotated`].

pub mod formats;
pub mod generators;
pub mod measured;

pub use formats::{Format, ProfilePoints};
pub use generators::{builtin, conical, knife_edge, s1002, uic60, Uic60Head, BUILTIN_NAMES, MAX_SLOPE};
pub use measured::DEFAULT_TOLERANCE;

use crate::geometry::{CubicSpline, Cursor, SplineError};
use std::fmt;

/// Whether a profile is a wheel's or a rail's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Wheel,
    Rail,
}

/// Why a profile could not be built or read.
#[derive(Clone, Debug, PartialEq)]
pub enum ProfileError {
    /// Too few points, or points that do not form a function z(y).
    Spline(SplineError),
    /// A file that could not be read or parsed: the file (or source name), the line
    /// (1-based, 0 when not line-specific) and what is wrong.
    Parse { source: String, line: usize, message: String },
    /// An unknown built-in name or an invalid parameter of a generator.
    Invalid(String),
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProfileError::Spline(e) => write!(f, "profile points: {e}"),
            ProfileError::Parse { source, line: 0, message } => write!(f, "{source}: {message}"),
            ProfileError::Parse { source, line, message } => write!(f, "{source}, line {line}: {message}"),
            ProfileError::Invalid(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ProfileError {}

impl From<SplineError> for ProfileError {
    fn from(e: SplineError) -> Self {
        ProfileError::Spline(e)
    }
}

/// A wheel or rail profile z(y) in the canonical convention (module documentation).
#[derive(Clone, Debug)]
pub struct Profile {
    kind: Kind,
    name: String,
    spline: CubicSpline,
}

impl Profile {
    /// The profile through the points (y, z) [m], y strictly increasing, as an
    /// interpolating natural spline.
    pub fn from_points(kind: Kind, name: &str, y: &[f64], z: &[f64]) -> Result<Self, ProfileError> {
        Ok(Profile { kind, name: name.to_string(), spline: CubicSpline::natural(y, z)? })
    }

    /// A profile carried by a given spline.
    pub fn from_spline(kind: Kind, name: &str, spline: CubicSpline) -> Self {
        Profile { kind, name: name.to_string(), spline }
    }

    pub fn kind(&self) -> Kind {
        self.kind
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn spline(&self) -> &CubicSpline {
        &self.spline
    }

    /// The lateral extent [y_min, y_max] of the profile [m].
    pub fn domain(&self) -> (f64, f64) {
        self.spline.domain()
    }

    /// (z, dz/dy, d²z/dy²) at y [m, 1, 1/m].
    pub fn evaluate(&self, y: f64) -> (f64, f64, f64) {
        self.spline.evaluate(y)
    }

    /// As [`Profile::evaluate`], O(1) for nearby sequential queries.
    pub fn evaluate_with(&self, cursor: &mut Cursor, y: f64) -> (f64, f64, f64) {
        self.spline.evaluate_with(cursor, y)
    }

    /// z(y) [m].
    pub fn z(&self, y: f64) -> f64 {
        self.spline.value(y)
    }

    /// The profile moved by (dy, dz) [m] (exactly: the same spline, shifted).
    pub fn translated(&self, dy: f64, dz: f64) -> Profile {
        let x = self.spline.nodes().iter().map(|x| x + dy).collect();
        let v = self.spline.values().iter().map(|v| v + dz).collect();
        let m = self.spline.second_derivatives().to_vec();
        Profile::from_spline(self.kind, &self.name, CubicSpline::from_second_derivatives(x, v, m))
    }

    /// The mirror image y → −y (exactly), e.g. the left profile of a right one.
    pub fn mirrored(&self) -> Profile {
        let x = self.spline.nodes().iter().rev().map(|x| -x).collect();
        let v = self.spline.values().iter().rev().copied().collect();
        let m = self.spline.second_derivatives().iter().rev().copied().collect();
        Profile::from_spline(self.kind, &self.name, CubicSpline::from_second_derivatives(x, v, m))
    }

    /// The profile rotated by `angle` [rad] about its origin, counter-clockwise in the
    /// (y, z) plane seen from behind (y to the right, z up), and resampled as a
    /// function z(y): for a right rail, a positive angle inclines it towards the track
    /// centre (1:20 is atan(1/20)), its crown then facing the wheel's coned tread.
    ///
    /// The curve is sampled at steps of about 0.05 mm along the arc, rotated, cleaned
    /// as a measured profile (parts turned vertical or hidden are dropped, steep ends
    /// trimmed) and interpolated with the rotated end slopes: deviations from the
    /// exact rotated curve stay below 1e-4 mm.
    pub fn rotated(&self, angle: f64) -> Result<Profile, ProfileError> {
        if !angle.is_finite() || angle.abs() >= 0.5 * std::f64::consts::PI {
            return Err(ProfileError::Invalid(format!("rotation angle {angle} rad out of (−π/2, π/2)")));
        }
        let (c, s) = (angle.cos(), angle.sin());
        let (ys, zs) = self.arc_samples(5e-5);
        let yr: Vec<f64> = ys.iter().zip(&zs).map(|(y, z)| c * y - s * z).collect();
        let zr: Vec<f64> = ys.iter().zip(&zs).map(|(y, z)| s * y + c * z).collect();
        let (y, z) = measured::clean(self.kind, &yr, &zr)?;
        // The slope at a rotated point, from the original slope at its preimage.
        let slope = |yr: f64, zr: f64| {
            let d = self.evaluate(c * yr + s * zr).1;
            (d.atan() + angle).tan()
        };
        let n = y.len();
        let spline = CubicSpline::clamped(&y, &z, slope(y[0], z[0]), slope(y[n - 1], z[n - 1]))?;
        Ok(Profile::from_spline(self.kind, &self.name, spline))
    }

    /// Points on the profile at most about `step` [m] apart along the arc, the nodes
    /// among them.
    fn arc_samples(&self, step: f64) -> (Vec<f64>, Vec<f64>) {
        let x = self.spline.nodes();
        let mut ys = vec![x[0]];
        for w in x.windows(2) {
            let h = w[1] - w[0];
            let slope = [w[0], 0.5 * (w[0] + w[1]), w[1]].iter().map(|&t| self.evaluate(t).1.abs()).fold(0.0, f64::max);
            let k = ((h * (1.0 + slope * slope).sqrt() / step).ceil() as usize).max(1);
            ys.extend((1..=k).map(|j| w[0] + h * j as f64 / k as f64));
        }
        let zs = ys.iter().map(|&y| self.z(y)).collect();
        (ys, zs)
    }
}

#[cfg(test)]
mod reference_checks;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotating_a_circle_moves_its_centre() {
        // The crown circle of radius r about (0, −r), rotated by α about the origin,
        // is the circle about (r sin α, −r cos α).
        let r = 0.3;
        let y: Vec<f64> = (0..=300).map(|k| -0.03 + 0.06 * k as f64 / 300.0).collect();
        let z: Vec<f64> = y.iter().map(|t| (r * r - t * t).sqrt() - r).collect();
        let p = Profile::from_points(Kind::Rail, "crown", &y, &z).unwrap();
        for alpha in [0.05, -0.025] {
            let q = p.rotated(alpha).unwrap();
            let (cy, cz) = (r * f64::sin(alpha), -r * f64::cos(alpha));
            let (a, b) = q.domain();
            assert!((a - (-0.03 * alpha.cos() - p.z(-0.03) * alpha.sin())).abs() < 1e-9);
            for k in 0..=100 {
                let t = a + (b - a) * k as f64 / 100.0;
                let exact = cz + (r * r - (t - cy).powi(2)).sqrt();
                assert!((q.z(t) - exact).abs() < 1e-9, "α {alpha} at {t}: {}", q.z(t) - exact);
            }
        }
        assert!(matches!(p.rotated(2.0), Err(ProfileError::Invalid(_))));
    }

    #[test]
    fn rotating_back_and_forth_and_steep_ends() {
        let rail = uic60().unwrap();
        let alpha = (1.0f64 / 20.0).atan();
        let there = rail.rotated(alpha).unwrap();
        // The gauge corner (negative y, slope +20) turns vertical and is trimmed; the
        // field corner stays.
        let (a, b) = there.domain();
        assert!(a > -0.0355 && b > 0.0366, "{a} {b}");
        let back = there.rotated(-alpha).unwrap();
        let (c, d) = back.domain();
        for k in 0..=200 {
            let y = c + (d - c) * k as f64 / 200.0;
            assert!((back.z(y) - rail.z(y)).abs() < 1e-7, "at {y}");
        }
    }

    #[test]
    fn mirroring_and_translation_are_exact() {
        let wheel = s1002().unwrap();
        let m = wheel.mirrored();
        let (a, b) = wheel.domain();
        assert_eq!(m.domain(), (-b, -a));
        for y in [-0.06, -0.055, -0.02, 0.0, 0.031, 0.059] {
            let (z, d, dd) = wheel.evaluate(y);
            let (mz, md, mdd) = m.evaluate(-y);
            assert!((z - mz).abs() < 1e-15 && (d + md).abs() < 1e-12 && (dd - mdd).abs() < 1e-6);
        }
        assert_eq!(m.mirrored().spline(), wheel.spline());
        let t = wheel.translated(0.001, -0.002);
        for y in [-0.06, 0.0, 0.03] {
            assert!((t.z(y + 0.001) - wheel.z(y) + 0.002).abs() < 1e-15);
            assert!((t.evaluate(y + 0.001).1 - wheel.evaluate(y).1).abs() < 1e-12);
        }
    }
}
