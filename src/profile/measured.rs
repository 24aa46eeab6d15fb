//! From measured (or tabulated) points to a smooth profile z(y).
//!
//! Measured point sets are polylines along the profile, not functions: they may run
//! from the field side to the flange, repeat y values, carry vertical parts (a flange
//! back, the sides of a rail head, a gauge face) and neighbours only 5e-5 mm apart
//! that make difference quotients useless. The data are cleaned in four steps:
//! 1. **orientation**: reversed if y falls from the first to the last point;
//! 2. **envelope**: only what is visible from the mating body is kept, the lower
//!    envelope of a wheel (the rail is below it), the upper envelope of a rail: a
//!    point is dropped where another segment of the polyline passes over it (under
//!    it, for a wheel) within its y range. Vertical parts and undercuts (a gauge face
//!    that leans back, the underside of a rail head) never carry a contact seen from
//!    above or below, and they are not functions of y;
//! 3. **merging**: points closer than [`MERGE_DY`] in y become their mean, so y is
//!    strictly increasing and no interval is degenerate;
//! 4. **trimming**: end parts steeper than [`MAX_SLOPE`] (≈ 87°) are dropped; wheel
//!    flanks (60°–75°) never touch the rail there.
//!
//! The points are then carried by Reinsch's smoothing spline ([`CubicSpline::smoothing_within`]):
//! the spline of least ∫z″² with Σ((zᵢ − s(yᵢ))/δᵢ)² ≤ n, δᵢ the tolerance, so the
//! r.m.s. vertical distance of the points from the spline is the tolerance. Reinsch's
//! bound n is his choice for data with errors of standard deviation δ: the spline
//! follows the data to their resolution and no closer, which removes the wiggles an
//! interpolant makes of rounding errors and measurement noise, while slope and
//! curvature are those of one C2 spline, exact and continuous. [`DEFAULT_TOLERANCE`]
//! (0.002 mm) is of the order of the resolution of the reference profile tables and of
//! profilometers; tolerance 0 gives the natural interpolating spline.
//!
//! Two measures keep the ends right. The tolerance is vertical, not normal, which
//! holds the steep flange back and gauge faces, where the bending penalty is largest,
//! tighter. And the smoothing spline's natural end conditions (z″ = 0), which would
//! flatten a curved end over a few smoothing lengths, are kept off the data by ghost
//! points on the end parabolas and by tapering the tolerance to a tenth over ten
//! smoothing lengths at each end (found from a first pass). Measured effect: on
//! exact arcs of R13 and R80 the curvature is within a relative 1e-3 of 1/R (R13: up
//! to 1.5 mm from the ends of the data); on a flat R300 arc within 1e-2 (the data hardly constrain a
//! curvature that small against the penalty); the sampled S1002 and UIC60, read back
//! smoothed, lie within 0.0005 mm of their nodes.

use super::generators::MAX_SLOPE;
use super::{Kind, Profile, ProfileError};
use crate::geometry::{CubicSpline, SplineError};

/// Default smoothing tolerance of measured profiles [m] (module documentation).
pub const DEFAULT_TOLERANCE: f64 = 2e-6;

/// Points closer than this in y are merged [m] (1e-4 mm, the minimum point distance
/// CONTACT uses for SIMPACK files).
pub const MERGE_DY: f64 = 1e-7;

/// How far a point must lie behind another segment to count as hidden [m]: far
/// below the data resolution, so noise does not hide points of the visible surface.
const HIDDEN_BY: f64 = 1e-8;

/// The points (y, z) [m] of a profile, cleaned as the module documentation says:
/// strictly increasing y, visible from the mating body, no steep ends.
pub fn clean(kind: Kind, y: &[f64], z: &[f64]) -> Result<(Vec<f64>, Vec<f64>), ProfileError> {
    if y.len() != z.len() {
        return Err(SplineError::LengthMismatch { nodes: y.len(), data: z.len() }.into());
    }
    if let Some(i) = (0..y.len()).find(|&i| !(y[i].is_finite() && z[i].is_finite())) {
        return Err(SplineError::NotFinite(i).into());
    }
    if y.len() < 2 {
        return Err(SplineError::TooFewNodes(y.len()).into());
    }
    let mut p: Vec<(f64, f64)> = y.iter().copied().zip(z.iter().copied()).collect();
    if p[p.len() - 1].0 < p[0].0 {
        p.reverse();
    }
    // A wheel is seen from below: flip z so that both are seen from above.
    let up = if kind == Kind::Wheel { -1.0 } else { 1.0 };
    for q in &mut p {
        q.1 *= up;
    }
    // A polyline with increasing y is a graph and hides nothing (and most files are
    // such): the quadratic search is only for the others.
    let visible: Vec<(f64, f64)> = if p.windows(2).all(|w| w[1].0 > w[0].0) { p } else { (0..p.len()).filter(|&i| !hidden(&p, i)).map(|i| p[i]).collect() };
    let mut sorted = visible;
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Merge runs of points closer than MERGE_DY to their first one.
    let mut merged: Vec<(f64, f64)> = Vec::with_capacity(sorted.len());
    let mut i = 0;
    while i < sorted.len() {
        let mut j = i + 1;
        while j < sorted.len() && sorted[j].0 - sorted[i].0 < MERGE_DY {
            j += 1;
        }
        let n = (j - i) as f64;
        let sy: f64 = sorted[i..j].iter().map(|q| q.0).sum();
        let sz: f64 = sorted[i..j].iter().map(|q| q.1).sum();
        merged.push((sy / n, sz / n));
        i = j;
    }
    let steep = |a: (f64, f64), b: (f64, f64)| (b.1 - a.1).abs() > MAX_SLOPE * (b.0 - a.0);
    let mut lo = 0;
    let mut hi = merged.len();
    while hi - lo >= 2 && steep(merged[lo], merged[lo + 1]) {
        lo += 1;
    }
    while hi - lo >= 2 && steep(merged[hi - 2], merged[hi - 1]) {
        hi -= 1;
    }
    let kept = &merged[lo..hi];
    if kept.len() < 2 {
        return Err(SplineError::TooFewNodes(kept.len()).into());
    }
    Ok((kept.iter().map(|q| q.0).collect(), kept.iter().map(|q| up * q.1).collect()))
}

/// Whether point i lies below another segment of the polyline p (seen from above).
fn hidden(p: &[(f64, f64)], i: usize) -> bool {
    let (y, z) = p[i];
    (0..p.len() - 1).filter(|&k| k != i && k + 1 != i).any(|k| {
        let (a, b) = (p[k], p[k + 1]);
        let (lo, hi) = if a.0 <= b.0 { (a, b) } else { (b, a) };
        if y < lo.0 || y > hi.0 {
            return false;
        }
        let over = if hi.0 - lo.0 <= 0.0 { lo.1.max(hi.1) } else { lo.1 + (hi.1 - lo.1) * (y - lo.0) / (hi.0 - lo.0) };
        over > z + HIDDEN_BY
    })
}

/// The smoothing spline through cleaned points (module documentation), for a
/// tolerance [m] ≥ 0.
pub fn smooth(y: &[f64], z: &[f64], tolerance: f64) -> Result<CubicSpline, ProfileError> {
    if !(tolerance >= 0.0 && tolerance.is_finite()) {
        return Err(ProfileError::Invalid(format!("smoothing tolerance {tolerance} m must be finite and ≥ 0")));
    }
    if tolerance == 0.0 || y.len() < 3 {
        return Ok(CubicSpline::natural(y, z)?);
    }
    let n = y.len();
    // Natural end conditions (s″ = 0) bend the ends of a curved profile (the flange
    // back above all) over a few smoothing lengths. Ghost points on the end parabolas
    // take the first node or so of that; beyond, the tolerance tapers towards the
    // ends (to TAPER_MIN of itself) over three smoothing lengths, found from the λ of
    // a first, untapered pass: ℓ = (λ δ² h)^¼ for mean spacing h, the length over which
    // the data and the bending penalty balance.
    let mut gy = Vec::with_capacity(n + 2 * GHOSTS);
    let mut gz = Vec::with_capacity(n + 2 * GHOSTS);
    let start = ghosts(&y[..3], &z[..3], true);
    let end = ghosts(&y[n - 3..], &z[n - 3..], false);
    gy.extend(start.iter().rev().map(|p| p.0));
    gz.extend(start.iter().rev().map(|p| p.1));
    gy.extend_from_slice(y);
    gz.extend_from_slice(z);
    gy.extend(end.iter().map(|p| p.0));
    gz.extend(end.iter().map(|p| p.1));
    let m = gy.len();
    let mut arc = vec![0.0; m];
    for i in 1..m {
        arc[i] = arc[i - 1] + (gy[i] - gy[i - 1]).hypot(gz[i] - gz[i - 1]);
    }
    let (first, last) = (arc[GHOSTS], arc[GHOSTS + n - 1]);
    // A vertical tolerance, not one normal to the profile: the bending penalty
    // ∫z″² dy grows like (1 + z′²)³ on steep parts (z″ = κ(1 + z′²)^{3/2}) and pulls
    // the spline off the flange back and the gauge faces; held vertically, steep
    // parts are held tighter normal to the profile, which balances that.
    let vertical = vec![tolerance; m];
    let (_, lambda) = CubicSpline::smoothing_within(&gy, &gz, &vertical, m as f64)?;
    let h = (y[n - 1] - y[0]) / (n - 1) as f64;
    let length = if lambda.is_finite() { (lambda * tolerance * tolerance * h).powf(0.25) } else { f64::INFINITY };
    let taper = (END_TAPER_LENGTHS * length).min(0.25 * (last - first));
    let dz: Vec<f64> = (0..m)
        .map(|i| {
            let to_end = (arc[i] - first).abs().min((last - arc[i]).abs());
            vertical[i] * (to_end / taper).clamp(TAPER_MIN, 1.0)
        })
        .collect();
    let (spline, _) = CubicSpline::smoothing_within(&gy, &gz, &dz, m as f64)?;
    let cut = GHOSTS..GHOSTS + n;
    Ok(CubicSpline::from_second_derivatives(
        spline.nodes()[cut.clone()].to_vec(),
        spline.values()[cut.clone()].to_vec(),
        spline.second_derivatives()[cut].to_vec(),
    ))
}

/// Ghost points on each side of the smoothed data.
const GHOSTS: usize = 6;

/// The end taper of the tolerance: its length in smoothing lengths, and the
/// tolerance's fraction at the very ends.
const END_TAPER_LENGTHS: f64 = 10.0;
const TAPER_MIN: f64 = 0.1;

/// `GHOSTS` points beyond the end of three points (the first three if `before`, else
/// the last three), on the parabola through them, spaced as the end interval.
fn ghosts(y: &[f64], z: &[f64], before: bool) -> Vec<(f64, f64)> {
    let parabola = |t: f64| {
        let l = |i: usize, j: usize, k: usize| (t - y[j]) * (t - y[k]) / ((y[i] - y[j]) * (y[i] - y[k]));
        z[0] * l(0, 1, 2) + z[1] * l(1, 0, 2) + z[2] * l(2, 0, 1)
    };
    let (origin, h) = if before { (y[0], y[0] - y[1]) } else { (y[2], y[2] - y[1]) };
    (1..=GHOSTS)
        .map(|k| {
            let t = origin + h * k as f64;
            (t, parabola(t))
        })
        .collect()
}

impl Profile {
    /// A profile from measured or tabulated points (y, z) [m] in the canonical
    /// convention, in their order along the profile: cleaned (vertical parts and
    /// undercuts dropped, duplicates merged, steep ends trimmed) and carried by
    /// Reinsch's smoothing spline with the r.m.s. vertical deviation `tolerance` [m]
    /// (e.g. [`DEFAULT_TOLERANCE`]; 0 interpolates). See [`super::measured`].
    pub fn from_measured(kind: Kind, name: &str, y: &[f64], z: &[f64], tolerance: f64) -> Result<Self, ProfileError> {
        let (y, z) = clean(kind, y, z)?;
        Ok(Profile::from_spline(kind, name, smooth(&y, &z, tolerance)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertical_parts_duplicates_and_order() {
        // A wheel-like polyline from the field side to a vertical flange back, with a
        // duplicate y, points 5e-8 m apart and an undercut behind the flange back.
        let mut y = vec![];
        let mut z = vec![];
        for k in 0..=60 {
            let t = 0.03 - 0.001 * k as f64; // 30 mm … −30 mm
            y.push(t);
            z.push(0.02 * t + 2.0 * t * t);
        }
        let last = (y[60], z[60]);
        y.push(last.0 + 5e-8);
        z.push(last.1 + 1e-9);
        y.push(last.0);
        z.push(last.1);
        // Vertical back face upwards, then an undercut leaning back under the tread.
        for k in 1..=10 {
            y.push(last.0);
            z.push(last.1 + 0.001 * k as f64);
        }
        y.push(last.0 + 0.002);
        z.push(last.1 + 0.012);
        let (cy, cz) = clean(Kind::Wheel, &y, &z).unwrap();
        assert!(cy.windows(2).all(|w| w[1] - w[0] >= MERGE_DY), "not increasing");
        assert_eq!(cy.len(), 61, "{cy:?}");
        assert!((cy[0] - last.0).abs() < 1e-7 && (cz[0] - last.1).abs() < 1e-8);
        // The same points as a rail (seen from above) keep the top of the back face
        // and the undercut's end instead and lose the tread beneath it.
        let (ry, rz) = clean(Kind::Rail, &y, &z).unwrap();
        assert!(rz.iter().cloned().fold(f64::MIN, f64::max) >= last.1 + 0.012 - 1e-12);
        assert!(ry.len() < 61);
    }

    #[test]
    fn smoothing_keeps_the_curvature_of_a_circle() {
        // Points on arcs of R13 and R300 rounded to 1e-6 mm, 0.1 mm apart, some
        // pairs 5e-5 mm apart: the curvature of the smoothed profile is 1/R.
        for r in [0.013, 0.08, 0.3] {
            let half = (0.6f64 * r).min(0.03);
            let mut y = vec![];
            let mut t = -half;
            while t <= half {
                y.push(t);
                if y.len() % 7 == 0 {
                    y.push(t + 5e-8);
                }
                t += 1e-4;
            }
            let round = |v: f64| (v * 1e9).round() * 1e-9;
            let z: Vec<f64> = y.iter().map(|&t| round((r * r - t * t).sqrt() - r)).collect();
            let p = Profile::from_measured(Kind::Rail, "arc", &y, &z, DEFAULT_TOLERANCE).unwrap();
            let mut worst: f64 = 0.0;
            for k in 0..=200 {
                let t = 0.8 * half * (2.0 * k as f64 / 200.0 - 1.0);
                let (v, d, dd) = p.evaluate(t);
                let kappa = -dd / (1.0 + d * d).powf(1.5);
                worst = worst.max((kappa * r - 1.0).abs());
                assert!((v - ((r * r - t * t).sqrt() - r)).abs() < 5e-6);
            }
            println!("R {r}: relative curvature error {worst}");
            // The flat crown's data hardly constrain its curvature against the bending
            // penalty: there the smoothing length is some 20 mm.
            let allowed = if r > 0.1 { 1e-2 } else { 1e-3 };
            assert!(worst < allowed, "R {r}: relative curvature error {worst}");
        }
    }

    #[test]
    fn smoothing_removes_measurement_noise() {
        // An R80 arc 0.1 mm apart with noise of ±0.002 mm: the interpolant's curvature
        // is dominated by the noise, the smoothed profile's is not.
        let r = 0.08;
        let n = 301;
        let y: Vec<f64> = (0..n).map(|i| -0.015 + 0.03 * i as f64 / (n - 1) as f64).collect();
        let noise = crate::geometry::test_noise(7, n);
        let z: Vec<f64> = y.iter().zip(&noise).map(|(&t, e)| (r * r - t * t).sqrt() - r + 2e-6 * e).collect();
        let error = |p: &Profile| {
            (0..=300)
                .map(|k| {
                    let t = 0.012 * (2.0 * k as f64 / 300.0 - 1.0);
                    let (_, d, dd) = p.evaluate(t);
                    (-dd / (1.0 + d * d).powf(1.5) * r - 1.0).abs()
                })
                .fold(0.0, f64::max)
        };
        let smooth = Profile::from_measured(Kind::Rail, "arc", &y, &z, DEFAULT_TOLERANCE).unwrap();
        let raw = Profile::from_measured(Kind::Rail, "arc", &y, &z, 0.0).unwrap();
        let (es, er) = (error(&smooth), error(&raw));
        println!("noisy R80: smoothed {es}, interpolated {er}");
        assert!(es < 0.7 && er > 100.0 * es, "{es} {er}");
    }

    #[test]
    fn bad_measured_input() {
        assert!(matches!(Profile::from_measured(Kind::Rail, "x", &[0.0, 1.0], &[0.0], 1e-6), Err(ProfileError::Spline(SplineError::LengthMismatch { .. }))));
        assert!(matches!(
            Profile::from_measured(Kind::Rail, "x", &[0.0, f64::NAN, 1.0], &[0.0; 3], 1e-6),
            Err(ProfileError::Spline(SplineError::NotFinite(1)))
        ));
        assert!(matches!(
            Profile::from_measured(Kind::Rail, "x", &[0.0, 0.0, 0.0], &[0.0, 1.0, 2.0], 1e-6),
            Err(ProfileError::Spline(SplineError::TooFewNodes(_)))
        ));
        assert!(matches!(Profile::from_measured(Kind::Rail, "x", &[0.0, 1.0, 2.0], &[0.0; 3], -1.0), Err(ProfileError::Invalid(_))));
    }
}
