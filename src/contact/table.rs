//! Precomputed contact tables: the constraint (CCF) contact of a wheelset at zero yaw
//! over a grid of lateral displacements, the fast path of the contact geometry (the
//! classic "contact geometry functions" of Shabana Section 4.9 and of every
//! table-based vehicle code). The online search ([`super::search`]) stays the exact
//! path; a test shows both agree.
//!
//! Each row holds the roll and vertical displacement that keep both wheels on their
//! rails, and the lowest contact point of each wheel with every geometric quantity;
//! queries interpolate between rows with monotone piecewise cubics (PCHIP): smooth
//! (C1) for the integrator, while the jump of a point from tread to flange stays a
//! steep rise one grid step wide instead of an overshooting spline. The wheelset's
//! vertical displacement and roll, whose second derivatives enter the constraint
//! contact's accelerations (z″ẏ², φ″ẏ²), are quintic Hermite instead (C2): the same
//! values and slopes at the rows, with second derivatives there too, so that the
//! equations of motion stay continuous across rows. With the cubic's second
//! derivative jumping at every row (by up to Δz′/h where the point jumps onto the
//! flange), a flange impact was a discontinuity of the right-hand side that an
//! error-controlled step could only cross by falling below a nanosecond.

use super::pair::WheelRailPair;
use super::search::{constrained, ContactPoint, Curvatures, Pose, SearchOptions};
use nalgebra::Vector3;
use std::fmt;

/// A row of the table.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    pub pose: Pose,
    pub left: ContactPoint,
    pub right: ContactPoint,
    /// Number of contact points of each wheel: stationary points within
    /// [`ContactTable::TWO_POINT_GAP`] of touching.
    pub left_points: u8,
    pub right_points: u8,
    /// Gap of the second-lowest stationary point of each wheel (∞ if none) [m].
    pub left_second_gap: f64,
    pub right_second_gap: f64,
}

/// Why a table could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum TableError {
    /// Bad grid bounds or step.
    Grid(String),
    /// No contact (or no converged constraint) at this lateral displacement [m].
    NoContact(f64),
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TableError::Grid(m) => f.write_str(m),
            TableError::NoContact(y) => write!(
                f,
                "no wheel/rail contact on one wheel at y = {:.3} mm: the profiles cannot touch there (beyond the flange, or the gauge and flange back do not fit the profiles)",
                y * 1e3
            ),
        }
    }
}

impl std::error::Error for TableError {}

/// The CCF contact over lateral displacements y0, y0 + h, …
#[derive(Clone, Debug)]
pub struct ContactTable {
    y0: f64,
    step: f64,
    rows: Vec<Row>,
    /// Every interpolated quantity of each row ([`columns`]) and its PCHIP slope.
    values: Vec<[f64; COLUMNS]>,
    slopes: Vec<[f64; COLUMNS]>,
    /// Hertz's ellipse under a unit load on each wheel's point and Kalker's
    /// coefficients of its shape, (a, b, approach, C11, C22, C23, C33) for left and
    /// right: a, b grow as N^(1/3), the approach as N^(2/3), exactly, and a/b (so the
    /// coefficients) stays.
    unit: Vec<[f64; UNIT]>,
    unit_slopes: Vec<[f64; UNIT]>,
    /// Second derivatives d²z/dy², d²φ/dy² at the rows for the quintic Hermite of z and
    /// roll ([`pose_curvatures`]).
    curvatures: Vec<[f64; 2]>,
}

/// Unit-load ellipse and Kalker coefficients of both wheels.
const UNIT: usize = 14;

/// Quantities of one contact point that the table interpolates.
pub(crate) const POINT_COLUMNS: usize = 14;
/// z, roll, both points, both second gaps.
const COLUMNS: usize = 2 + 2 * POINT_COLUMNS + 2;

pub(crate) fn point_columns(p: &ContactPoint) -> [f64; POINT_COLUMNS] {
    [
        p.position.x,
        p.position.y,
        p.position.z,
        p.wheel_y,
        p.rail_y,
        p.gap,
        p.sin_angle,
        p.cos_angle,
        p.radius,
        p.curvature.wheel_rolling,
        p.curvature.wheel_lateral,
        p.curvature.rail_lateral,
        p.dgap_droll,
        p.dgap_dy,
    ]
}

pub(crate) fn point_from(c: &[f64]) -> ContactPoint {
    ContactPoint {
        position: Vector3::new(c[0], c[1], c[2]),
        wheel_y: c[3],
        rail_y: c[4],
        gap: c[5],
        sin_angle: c[6],
        cos_angle: c[7],
        radius: c[8],
        curvature: Curvatures { wheel_rolling: c[9], wheel_lateral: c[10], rail_lateral: c[11] },
        dgap_droll: c[12],
        dgap_dy: c[13],
    }
}

fn columns(r: &Row) -> [f64; COLUMNS] {
    let mut c = [0.0; COLUMNS];
    c[0] = r.pose.z;
    c[1] = r.pose.roll;
    c[2..2 + POINT_COLUMNS].copy_from_slice(&point_columns(&r.left));
    c[2 + POINT_COLUMNS..2 + 2 * POINT_COLUMNS].copy_from_slice(&point_columns(&r.right));
    // A missing second point interpolates as a far one (1 m), not as ∞.
    c[COLUMNS - 2] = r.left_second_gap.min(1.0);
    c[COLUMNS - 1] = r.right_second_gap.min(1.0);
    c
}

/// Fritsch–Carlson slopes of the monotone piecewise cubic Hermite interpolant
/// (Fritsch & Carlson, SIAM J. Numer. Anal. 17, 1980; the three-point end formula of
/// Moler's pchip): C1, local, and free of overshoot where the contact point jumps
/// from tread to flange, where a spline would ring.
fn pchip_slopes<const N: usize>(values: &[[f64; N]], h: f64) -> Vec<[f64; N]> {
    let n = values.len();
    let mut d = vec![[0.0; N]; n];
    for k in 0..N {
        let delta: Vec<f64> = (0..n - 1).map(|i| (values[i + 1][k] - values[i][k]) / h).collect();
        for i in 1..n - 1 {
            let (a, b) = (delta[i - 1], delta[i]);
            d[i][k] = if a * b > 0.0 { 2.0 / (1.0 / a + 1.0 / b) } else { 0.0 };
        }
        let end = |d1: f64, d2: f64| {
            let e = (3.0 * d1 - d2) / 2.0;
            if e * d1 <= 0.0 {
                0.0
            } else if d1 * d2 <= 0.0 && e.abs() > 3.0 * d1.abs() {
                3.0 * d1
            } else {
                e
            }
        };
        if n == 2 {
            d[0][k] = delta[0];
            d[1][k] = delta[0];
        } else {
            d[0][k] = end(delta[0], delta[1]);
            d[n - 1][k] = end(delta[n - 2], delta[n - 3]);
        }
    }
    d
}

/// Second derivatives of z and roll at the rows: the central difference of their PCHIP
/// slopes (one-sided at the ends). Where the slopes change little this is the
/// function's second derivative to O(h²); across the tread-to-flange jump it is the
/// mean rate of the slopes over the two intervals, bounded like the slopes themselves.
fn pose_curvatures(slopes: &[[f64; COLUMNS]], h: f64) -> Vec<[f64; 2]> {
    let n = slopes.len();
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            std::array::from_fn(|k| (slopes[b][k] - slopes[a][k]) / ((b - a) as f64 * h))
        })
        .collect()
}

/// The quintic Hermite of one interval of length h at t ∈ [0, 1] through the values
/// v, slopes d and second derivatives c at its ends: value, slope and second
/// derivative (C2 across intervals).
fn quintic(v: [f64; 2], d: [f64; 2], c: [f64; 2], t: f64, h: f64) -> (f64, f64, f64) {
    let (t2, t3) = (t * t, t * t * t);
    let (t4, t5) = (t3 * t, t3 * t2);
    let (dv, dd, dc) = (v[1] - v[0], [d[0] * h, d[1] * h], [c[0] * h * h, c[1] * h * h]);
    // p(t) = v0 + d0 h t + c0 h² t²/2 + the quintic blend of what the ends still need.
    let value = v[0]
        + dd[0] * t
        + 0.5 * dc[0] * t2
        + (10.0 * t3 - 15.0 * t4 + 6.0 * t5) * dv
        + (-6.0 * t3 + 8.0 * t4 - 3.0 * t5) * dd[0]
        + (-4.0 * t3 + 7.0 * t4 - 3.0 * t5) * dd[1]
        + (-1.5 * t3 + 1.5 * t4 - 0.5 * t5) * dc[0]
        + (0.5 * t3 - t4 + 0.5 * t5) * dc[1];
    let slope = dd[0]
        + dc[0] * t
        + (30.0 * t2 - 60.0 * t3 + 30.0 * t4) * dv
        + (-18.0 * t2 + 32.0 * t3 - 15.0 * t4) * dd[0]
        + (-12.0 * t2 + 28.0 * t3 - 15.0 * t4) * dd[1]
        + (-4.5 * t2 + 6.0 * t3 - 2.5 * t4) * dc[0]
        + (1.5 * t2 - 4.0 * t3 + 2.5 * t4) * dc[1];
    let curvature = dc[0]
        + (60.0 * t - 180.0 * t2 + 120.0 * t3) * dv
        + (-36.0 * t + 96.0 * t2 - 60.0 * t3) * dd[0]
        + (-24.0 * t + 84.0 * t2 - 60.0 * t3) * dd[1]
        + (-9.0 * t + 18.0 * t2 - 10.0 * t3) * dc[0]
        + (3.0 * t - 12.0 * t2 + 10.0 * t3) * dc[1];
    (value, slope / h, curvature / (h * h))
}

/// Values of the Hermite cubics of one interval at t ∈ [0, 1] (z and roll, whose
/// slopes are needed, take [`quintic`] instead).
fn hermite<const N: usize>(v0: &[f64; N], v1: &[f64; N], d0: &[f64; N], d1: &[f64; N], t: f64, h: f64) -> [f64; N] {
    let (t2, t3) = (t * t, t * t * t);
    let (h00, h10, h01, h11) = (2.0 * t3 - 3.0 * t2 + 1.0, (t3 - 2.0 * t2 + t) * h, -2.0 * t3 + 3.0 * t2, (t3 - t2) * h);
    std::array::from_fn(|k| h00 * v0[k] + h10 * d0[k] + h01 * v1[k] + h11 * d1[k])
}

/// An interpolated row of the table.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub row: Row,
    /// dφ/dy and dz/dy, and d²φ/dy², d²z/dy² (of the interval's cubic).
    pub roll_per_y: f64,
    pub z_per_y: f64,
    pub roll_per_y2: f64,
    pub z_per_y2: f64,
    /// Hertz ellipse (a, b, approach) of each wheel under a unit load, and Kalker's
    /// coefficients of its shape (zeros before [`ContactTable::with_material`]).
    pub unit_left: (f64, f64, f64),
    pub unit_right: (f64, f64, f64),
    pub kalker_left: crate::creep::KalkerCoefficients,
    pub kalker_right: crate::creep::KalkerCoefficients,
}

/// One row of the constraint contact, or None where a wheel has no contact.
pub fn row(pair: &WheelRailPair, y: f64, guess: Option<Pose>, options: &SearchOptions) -> Option<Row> {
    let c = constrained(pair, y, 0.0, guess, options)?;
    let count = |p: &super::search::WheelPoints| p.below(ContactTable::TWO_POINT_GAP).len().max(1) as u8;
    let second = |p: &super::search::WheelPoints| p.as_slice().get(1).map_or(f64::INFINITY, |q| q.gap);
    Some(Row {
        pose: c.pose,
        left: *c.left.lowest()?,
        right: *c.right.lowest()?,
        left_points: count(&c.left),
        right_points: count(&c.right),
        left_second_gap: second(&c.left),
        right_second_gap: second(&c.right),
    })
}

/// A contact point this close to the flange tip (on the wheel profile) counts as past
/// it: the flange has climbed over the rail [m].
pub const TIP_MARGIN: f64 = 0.5e-3;

/// The lateral coordinate of a wheel profile's flange tip (its lowest point), or None
/// for a profile without a flange (lowest at an end of its domain).
pub fn flange_tip(wheel: &crate::profile::Profile) -> Option<f64> {
    let (y0, y1) = wheel.domain();
    let n = 2000;
    let (i, _) = (0..=n).map(|i| wheel.z(y0 + (y1 - y0) * i as f64 / n as f64)).enumerate().min_by(|a, b| a.1.total_cmp(&b.1))?;
    (i > 0 && i < n).then(|| y0 + (y1 - y0) * i as f64 / n as f64)
}

impl ContactTable {
    /// A second stationary point this close to its rail counts as a contact point
    /// [m]: within the elastic approach of a loaded wheel (≈ 0.1 mm), it shares the
    /// load.
    pub const TWO_POINT_GAP: f64 = 1e-6;

    /// The table over [y_min, y_max] at the step `step` (both in m); an error where
    /// any row has no contact.
    pub fn build(pair: &WheelRailPair, y_min: f64, y_max: f64, step: f64, options: &SearchOptions) -> Result<Self, TableError> {
        let (table, complete) = Self::build_within(pair, y_min, y_max, step, options)?;
        match complete {
            Ok(()) => Ok(table),
            Err(y) => Err(TableError::NoContact(y)),
        }
    }

    /// The table over the part of [y_min, y_max] around the centre where the wheels
    /// keep their contact on the running surfaces: marching outwards, each side stops
    /// before the first row without contact or with a wheel touching beyond its
    /// flange tip (a derailed wheel). Returns the table and whether it is complete
    /// (else the first lateral displacement left out). An error only when the
    /// centre itself has no contact.
    pub fn build_within(pair: &WheelRailPair, y_min: f64, y_max: f64, step: f64, options: &SearchOptions) -> Result<(Self, Result<(), f64>), TableError> {
        if !(y_min < y_max && step > 0.0 && y_min.is_finite() && y_max.is_finite() && step.is_finite()) {
            return Err(TableError::Grid(format!("contact table: need y_min < y_max and a positive step, got {y_min}, {y_max}, {step}")));
        }
        let n = ((y_max - y_min) / step).round() as usize + 1;
        if n > 100_000 {
            return Err(TableError::Grid(format!("contact table: {n} rows is too many; use a coarser step")));
        }
        let step = (y_max - y_min) / (n - 1) as f64;
        let ys: Vec<f64> = (0..n).map(|i| y_min + step * i as f64).collect();
        let tips = (flange_tip(&pair.left.wheel), flange_tip(&pair.right.wheel));
        let on_running_surface = |r: &Row| tips.0.is_none_or(|t| r.left.wheel_y > t + TIP_MARGIN) && tips.1.is_none_or(|t| r.right.wheel_y > t + TIP_MARGIN);
        // March outwards from the row nearest the centre, each row warm-started by its
        // neighbour: Newton then needs two or three iterations.
        let centre = ys.iter().enumerate().min_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).map_or(0, |(i, _)| i);
        let mut rows: Vec<Option<Row>> = vec![None; n];
        let mut missing = None;
        for range in [(centre..n).collect::<Vec<_>>(), (0..centre).rev().collect()] {
            let mut guess = rows[centre].map(|r| r.pose);
            for i in range {
                match row(pair, ys[i], guess, options).filter(on_running_surface) {
                    Some(r) => {
                        guess = Some(r.pose);
                        rows[i] = Some(r);
                    }
                    None if i == centre => return Err(TableError::NoContact(ys[i])),
                    None => {
                        missing = missing.or(Some(ys[i]));
                        break;
                    }
                }
            }
        }
        let first = rows.iter().position(Option::is_some).expect("the centre row");
        let rows: Vec<Row> = rows.into_iter().flatten().collect();
        if rows.len() < 2 {
            return Err(TableError::NoContact(ys[centre] + step));
        }
        let values: Vec<[f64; COLUMNS]> = rows.iter().map(columns).collect();
        let slopes = pchip_slopes(&values, step);
        let curvatures = pose_curvatures(&slopes, step);
        let unit = vec![[0.0; UNIT]; rows.len()];
        let unit_slopes = unit.clone();
        let table = ContactTable { y0: ys[first], step, rows, values, slopes, unit, unit_slopes, curvatures };
        Ok((table, missing.map_or(Ok(()), Err)))
    }

    pub fn rows(&self) -> &[Row] {
        &self.rows
    }

    /// The lateral displacement of row i [m].
    pub fn y(&self, i: usize) -> f64 {
        self.y0 + self.step * i as f64
    }

    /// The range of lateral displacement covered [m].
    pub fn domain(&self) -> (f64, f64) {
        (self.y0, self.y(self.rows.len() - 1))
    }

    /// Adds Hertz's unit-load ellipses of the wheel and rail material.
    pub fn with_material(mut self, wheel: crate::contact::hertz::Material, rail: crate::contact::hertz::Material) -> Self {
        // Kalker's table is for one material: the mean Poisson's ratio of the pair.
        let nu = 0.5 * (wheel.poisson + rail.poisson);
        let unit = |p: &ContactPoint| {
            let (a, b) = p.curvature.relative();
            let e = crate::contact::Hertz::ellipse(1.0, a, b, wheel, rail);
            let k = crate::creep::KalkerCoefficients::new(e.a, e.b, nu);
            [e.a, e.b, e.approach, k.c11, k.c22, k.c23, k.c33]
        };
        self.unit = self
            .rows
            .iter()
            .map(|r| {
                let mut u = [0.0; UNIT];
                u[..7].copy_from_slice(&unit(&r.left));
                u[7..].copy_from_slice(&unit(&r.right));
                u
            })
            .collect();
        self.unit_slopes = pchip_slopes(&self.unit, self.step);
        self
    }

    /// The contact at lateral displacement y, by monotone cubic (PCHIP) interpolation
    /// of every quantity between rows; None outside the table.
    pub fn at(&self, y: f64) -> Option<Sample> {
        let (lo, hi) = self.domain();
        if !(y >= lo && y <= hi) {
            return None;
        }
        let f = (y - self.y0) / self.step;
        let i = (f.floor() as usize).min(self.rows.len() - 2);
        let t = f - i as f64;
        let mut c = hermite(&self.values[i], &self.values[i + 1], &self.slopes[i], &self.slopes[i + 1], t, self.step);
        let u = hermite(&self.unit[i], &self.unit[i + 1], &self.unit_slopes[i], &self.unit_slopes[i + 1], t, self.step);
        // z and roll (columns 0 and 1): the quintic, with its slope and second derivative.
        let pose = [0, 1].map(|k| {
            let (v, s) = (&self.values, &self.slopes);
            quintic([v[i][k], v[i + 1][k]], [s[i][k], s[i + 1][k]], [self.curvatures[i][k], self.curvatures[i + 1][k]], t, self.step)
        });
        c[0] = pose[0].0;
        c[1] = pose[1].0;
        let (a, b) = (&self.rows[i], &self.rows[i + 1]);
        let near = if t < 0.5 { a } else { b };
        let second = |x: f64| if x >= 1.0 { f64::INFINITY } else { x };
        let row = Row {
            pose: Pose { y, z: c[0], roll: c[1], yaw: 0.0 },
            left: point_from(&c[2..2 + POINT_COLUMNS]),
            right: point_from(&c[2 + POINT_COLUMNS..2 + 2 * POINT_COLUMNS]),
            left_points: near.left_points,
            right_points: near.right_points,
            left_second_gap: second(c[COLUMNS - 2]),
            right_second_gap: second(c[COLUMNS - 1]),
        };
        Some(Sample {
            row,
            roll_per_y: pose[1].1,
            z_per_y: pose[0].1,
            roll_per_y2: pose[1].2,
            z_per_y2: pose[0].2,
            unit_left: (u[0], u[1], u[2]),
            unit_right: (u[7], u[8], u[9]),
            kalker_left: crate::creep::KalkerCoefficients { c11: u[3], c22: u[4], c23: u[5], c33: u[6] },
            kalker_right: crate::creep::KalkerCoefficients { c11: u[10], c22: u[11], c23: u[12], c33: u[13] },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::pair::Setup;
    use crate::profile::{Kind, Profile};
    use std::path::Path;

    /// A two-column (y, z) file in mm, already in the canonical convention (the
    /// EN 15302 reference profiles of ../shared/reference/profiles).
    fn read_plain(path: &Path, kind: Kind) -> Profile {
        let text = std::fs::read_to_string(path).unwrap();
        let (mut y, mut z) = (vec![], vec![]);
        for line in text.lines() {
            let v: Vec<f64> = line.split_whitespace().map(|t| t.parse().unwrap()).collect();
            if v.len() == 2 {
                y.push(v[0] * 1e-3);
                z.push(v[1] * 1e-3);
            }
        }
        Profile::from_points(kind, &path.display().to_string(), &y, &z).unwrap()
    }

    fn s1002_uic60() -> WheelRailPair {
        let wheel = crate::profile::builtin("S1002").unwrap();
        let rail = crate::profile::builtin("UIC60").unwrap();
        WheelRailPair::symmetric(wheel, &rail, Setup::default()).unwrap()
    }

    #[test]
    fn second_derivatives_are_the_rates_of_the_slopes() {
        let pair = s1002_uic60();
        let table = ContactTable::build(&pair, -0.008, 0.008, 5e-5, &SearchOptions::default()).unwrap();
        for y in [-6.1337e-3, -1.0171e-3, 0.2113e-3, 3.3137e-3, 5.9021e-3] {
            // The quintic's fourth derivative is large next to the flange jump: a
            // small difference step keeps the difference quotient's error O(h²) small.
            let h = 1e-8;
            let (p, m, c) = (table.at(y + h).unwrap(), table.at(y - h).unwrap(), table.at(y).unwrap());
            let (dz, dr) = ((p.z_per_y - m.z_per_y) / (2.0 * h), (p.roll_per_y - m.roll_per_y) / (2.0 * h));
            assert!((dz - c.z_per_y2).abs() < 1e-5 * (1.0 + dz.abs()), "y = {y}: {dz} vs {}", c.z_per_y2);
            assert!((dr - c.roll_per_y2).abs() < 1e-5 * (1.0 + dr.abs()), "y = {y}: {dr} vs {}", c.roll_per_y2);
        }
    }

    #[test]
    fn pose_is_c2_across_rows_also_where_the_point_jumps_to_the_flange() {
        // The cubic's second derivative jumped at every row, by up to 2·10⁴ 1/m at the
        // flange (a discontinuity of the vehicle's equations); the quintic's does not,
        // and it keeps the rows' values and slopes.
        let pair = s1002_uic60();
        let table = ContactTable::build(&pair, -0.010, 0.010, 5e-5, &SearchOptions::default()).unwrap();
        let n = table.rows().len();
        let mut largest: f64 = 0.0;
        for i in 1..n - 1 {
            let y = table.y(i);
            let (a, b, at) = (table.at(y - 1e-12).unwrap(), table.at(y + 1e-12).unwrap(), table.at(y).unwrap());
            assert!((at.row.pose.z - table.values[i][0]).abs() < 1e-15 && (at.z_per_y - table.slopes[i][0]).abs() < 1e-9, "row {i}");
            for (l, r) in [(a.z_per_y2, b.z_per_y2), (a.roll_per_y2, b.roll_per_y2)] {
                assert!((l - r).abs() < 1e-5 * (1.0 + l.abs()), "y = {y}: {l} | {r}");
            }
            largest = largest.max(at.roll_per_y2.abs());
        }
        assert!(largest > 100.0, "the flange jump is in the table ({largest})");
    }

    #[test]
    fn s1002_on_uic60_is_symmetric_smooth_and_jumps_to_the_flange() {
        let pair = s1002_uic60();
        let table = ContactTable::build(&pair, -0.010, 0.010, 5e-5, &SearchOptions::default()).unwrap();
        let n = table.rows().len();
        let dr: Vec<f64> = table.rows().iter().map(|r| r.left.radius - r.right.radius).collect();
        // Mirror symmetry: Δr(−y) = −Δr(y), the roll too.
        for i in 0..n {
            let (a, b) = (&table.rows()[i], &table.rows()[n - 1 - i]);
            assert!((dr[i] + dr[n - 1 - i]).abs() < 1e-8, "Δr not antisymmetric at y = {}: {:e}", table.y(i), dr[i] + dr[n - 1 - i]);
            assert!((a.pose.roll + b.pose.roll).abs() < 1e-8);
            assert!((a.left.radius - b.right.radius).abs() < 1e-8);
        }
        // Δr rises with y. The contact point jumps where the gap has two minima at
        // once (S1002 on UIC60 1:40: across the tread near the centre, and onto the
        // flange): the rows where it moves by more than a millimetre.
        let slope: Vec<f64> = dr.windows(2).map(|w| (w[1] - w[0]) / 5e-5).collect();
        assert!(slope.iter().all(|&s| s > 0.0), "Δr must grow with y");
        let rows = table.rows();
        let jumps: Vec<usize> = (0..n - 1).filter(|&i| (rows[i + 1].left.wheel_y - rows[i].left.wheel_y).abs() > 1e-3).collect();
        let angle = |i: usize| rows[i].left.sin_angle.asin();
        let flange: Vec<f64> = jumps.iter().filter(|&&i| angle(i + 1) - angle(i) > 0.4 && angle(i + 1) > 1.0).map(|&i| table.y(i)).collect();
        assert_eq!(flange.len(), 1, "one jump onto the flange of the left wheel, got {flange:?}");
        assert!(flange[0] > 4e-3 && flange[0] < 8e-3, "flange contact begins at y = {}", flange[0]);
        // On the tread, between the jumps, Δr is smooth: its slope changes little from
        // one 0.05 mm interval to the next.
        let near_jump = |i: usize| jumps.iter().chain(jumps.iter().map(|j| n - 2 - j).collect::<Vec<_>>().iter()).any(|&j| i + 2 >= j && i <= j + 2);
        let on_tread = |i: usize| table.y(i).abs() < flange[0] - 2e-4;
        let roughest = (1..slope.len())
            .filter(|&i| !near_jump(i) && on_tread(i))
            .map(|i| (slope[i] - slope[i - 1]).abs() / slope[i].abs().max(slope[i - 1].abs()))
            .fold(0.0, f64::max);
        // (The steepest smooth change, 14 % per interval, is the approach to the flange root.)
        assert!(roughest < 0.2, "Δr slope changes by {roughest} (relative) between neighbouring intervals");
    }

    #[test]
    fn table_and_online_search_agree() {
        let pair = s1002_uic60();
        let opts = SearchOptions::default();
        let table = ContactTable::build(&pair, -0.010, 0.010, 5e-5, &opts).unwrap();
        let mut worst: (f64, f64, f64) = (0.0, 0.0, 0.0);
        // Where the contact point jumps from tread to flange (the wheel coordinate
        // moves by millimetres between rows), and the roll turns sharply after it.
        let jumps: Vec<f64> =
            table.rows().windows(2).enumerate().filter(|(_, w)| (w[1].left.wheel_y - w[0].left.wheel_y).abs() > 1e-3).map(|(i, _)| table.y(i)).collect();
        for k in 0..200 {
            // Off the grid, away from the jumps, where interpolation blends.
            let y = -9.9e-3 + 9.9e-5 * k as f64 + 1.7e-5;
            if jumps.iter().any(|j| (y - j).abs() < 3e-4) {
                continue;
            }
            let Some(online) = constrained(&pair, y, 0.0, None, &opts) else { panic!("no constrained contact at {y}") };
            let s = table.at(y).unwrap();
            let (ol, or) = (online.left.lowest().unwrap(), online.right.lowest().unwrap());
            if (ol.wheel_y - s.row.left.wheel_y).abs() > 1e-3 || (or.wheel_y - s.row.right.wheel_y).abs() > 1e-3 {
                continue; // the grid interval holding the jump
            }
            worst.0 = worst.0.max((online.pose.roll - s.row.pose.roll).abs());
            worst.1 = worst.1.max((ol.radius - s.row.left.radius).abs().max((or.radius - s.row.right.radius).abs()));
            worst.2 = worst.2.max((ol.sin_angle - s.row.left.sin_angle).abs());
        }
        eprintln!("table vs online: roll {:.2e} rad, radius {:.2e} m, sin δ {:.2e}", worst.0, worst.1, worst.2);
        // Cubic interpolation on 0.05 mm: micrometres and tens of microradians where
        // the flange climbs (roll up to 13 mrad), far below the quantities themselves.
        assert!(worst.0 < 3e-5 && worst.1 < 5e-6 && worst.2 < 1e-4, "{worst:?}");
    }

    #[test]
    fn en15302_case_e1_rolling_radius_difference() {
        // The EN 15302 benchmark case E1 (wheels RUIC519A, rail SUIC519A, gauge 1435,
        // flange back 1360): our Δr of the unrolled wheelset against the standard's Δr
        // function. The reference places the gauge point 14 mm below the rail's
        // origin, not below its highest point (0.49 mm higher); so do we here. Our
        // CCF table also rolls the wheelset, which brings the flange in ≈ r0·φ earlier.
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/reference");
        if !dir.exists() {
            eprintln!("skipped: {} not present", dir.display());
            return;
        }
        let wheel = read_plain(&dir.join("profiles/RUIC519A.dat"), Kind::Wheel);
        let rail = read_plain(&dir.join("profiles/SUIC519A.dat"), Kind::Rail);
        let setup = Setup { inclination: 0.0, gauge_height: 0.014 + 0.4917e-3, ..Setup::default() };
        let pair = WheelRailPair::symmetric(wheel, &rail, setup).unwrap();
        let reference = std::fs::read_to_string(dir.join("en15302/dr_E1.csv")).unwrap();
        let mut worst: f64 = 0.0;
        for line in reference.lines().filter(|l| !l.starts_with('#') && !l.starts_with('y')) {
            let v: Vec<f64> = line.split(',').map(|t| t.trim().parse().unwrap()).collect();
            let (y, dr) = (v[0] * 1e-3, v[1] * 1e-3);
            if y.abs() > 6.0e-3 {
                continue;
            }
            let (l, r) = crate::contact::wheelset_minima(&pair, &Pose { y, ..Pose::default() }, &SearchOptions::default());
            let flat = l.lowest().unwrap().radius - r.lowest().unwrap().radius;
            worst = worst.max((flat - dr).abs());
        }
        eprintln!("E1: largest |Δr − Δr_EN15302| = {:.4} mm for |y| ≤ 6 mm", worst * 1e3);
        // Near-conformal tread contact makes Δr sensitive to the interpolation of
        // the profile data: up to 0.15 mm of the 4 mm range (measured 0.148 mm).
        assert!(worst < 0.16e-3, "{worst}");
    }
}
