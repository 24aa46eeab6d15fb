//! Analytic profiles: the S1002 wheel, the UIC60 (60E1) rail, a conical wheel and a
//! knife-edge rail, and [`builtin`] to get them by name.
//!
//! The analytic definitions are sampled at nodes about 0.05 mm apart along the arc
//! (so the steep flange and gauge-corner parts get as many nodes per millimetre of
//! profile as the flat tread),
//! every section joint being a node, and carried by the clamped interpolating spline
//! with the exact end slopes. The spline is C2 while the definitions are only C1 at
//! their joints (the curvature jumps there); the interpolant's departure from the
//! definition stays below 1e-4 mm (tested).

use super::{Kind, Profile, ProfileError};
use crate::geometry::CubicSpline;

/// Arc-length step of the sampled analytic profiles [mm].
const SAMPLE_STEP_MM: f64 = 0.05;

/// Where the analytic profiles end: the slope |dz/dy| at which a profile turns into
/// a (near-)vertical face, 20 ≈ 87°. Wheel flanks never touch the rail that steeply
/// (flange angles are 60°–75°), and a function z(y) cannot carry the vertical part.
pub const MAX_SLOPE: f64 = 20.0;

/// The names [`builtin`] knows, for messages.
pub const BUILTIN_NAMES: &str = "S1002, UIC60 (alias 60E1), conical:<gamma> (e.g. conical:0.05), knife-edge or knife-edge:<crown radius in mm>";

/// A built-in profile by name (case-insensitive): `S1002`, `UIC60` or `60E1`,
/// `conical:<gamma>` and `knife-edge[:<crown radius in mm>]`.
pub fn builtin(name: &str) -> Result<Profile, ProfileError> {
    let trimmed = name.trim();
    let lower = trimmed.to_ascii_lowercase();
    let parameter = |prefix: &str| -> Option<Result<f64, ProfileError>> {
        let rest = lower.strip_prefix(prefix)?;
        Some(rest.trim().parse::<f64>().map_err(|_| ProfileError::Invalid(format!("profile \"{trimmed}\": \"{}\" is not a number", rest.trim()))))
    };
    match lower.as_str() {
        "s1002" => return s1002(),
        "uic60" | "60e1" => return uic60(),
        "knife-edge" => return knife_edge(KNIFE_EDGE_RADIUS),
        _ => {}
    }
    if let Some(gamma) = parameter("conical:") {
        return conical(gamma?);
    }
    if let Some(radius) = parameter("knife-edge:") {
        return knife_edge(radius? * 1e-3);
    }
    Err(ProfileError::Invalid(format!("unknown profile \"{trimmed}\"; the built-in profiles are {BUILTIN_NAMES}")))
}

/// A profile sampled from z(y) and dz/dy given in mm between the breaks [mm], each a
/// node, as the clamped spline through nodes about `step` [mm] apart along the arc.
fn sample_mm(kind: Kind, name: &str, f: &dyn Fn(f64) -> (f64, f64), breaks: &[f64], step: f64) -> Result<Profile, ProfileError> {
    let mut y = Vec::new();
    for w in breaks.windows(2) {
        let (a, b) = (w[0], w[1]);
        // Cumulative arc length on a fine grid, then nodes at equal arc length.
        let fine = 2000;
        let mut s = vec![0.0; fine + 1];
        for k in 1..=fine {
            let t = a + (b - a) * (k as f64 - 0.5) / fine as f64;
            let slope = f(t).1;
            s[k] = s[k - 1] + (b - a) / fine as f64 * (1.0 + slope * slope).sqrt();
        }
        let n = ((s[fine] / step).ceil() as usize).max(1);
        let mut k = 0;
        for j in 0..n {
            let target = s[fine] * j as f64 / n as f64;
            while s[k + 1] < target {
                k += 1;
            }
            let frac = (target - s[k]) / (s[k + 1] - s[k]);
            y.push(a + (b - a) * (k as f64 + frac) / fine as f64);
        }
    }
    y.push(breaks[breaks.len() - 1]);
    let z: Vec<f64> = y.iter().map(|&t| f(t).0 * 1e-3).collect();
    let (d0, d1) = (f(y[0]).1, f(y[y.len() - 1]).1);
    let y: Vec<f64> = y.iter().map(|t| t * 1e-3).collect();
    let spline = CubicSpline::clamped(&y, &z, d0, d1)?;
    Ok(Profile::from_spline(kind, name, spline))
}

// ---------------------------------------------------------------------------------
// S1002

/// Section joints of S1002 [mm], from the flange back to the field side: sections
/// H, G, F, E, D, C, B, A of the ORE/UIC definition of S1002 (the tread profile
/// standardised in EN 13715), as its section bounds and coefficients are reproduced
/// in the wheel–rail literature and in DLR's S1002 function (H. Netter).
pub const S1002_JOINTS: [f64; 9] = [-70.0, -62.764705882, -49.662510381, -39.764473993, -38.426669071, -35.0, -26.0, 32.15796, 60.0];

/// Section B (tread), −26 ≤ y ≤ 32.15796 mm: coefficients of y⁰ … y⁸ of the
/// downward coordinate F(y) [mm].
const S1002_B: [f64; 9] =
    [0.0, -3.358537058e-2, 1.565681624e-3, -2.810427944e-5, 5.844240864e-8, -1.562379023e-8, 5.309217349e-15, -5.957839843e-12, 2.646656573e-13];

/// Section C (flange root), −35 ≤ y ≤ −26 mm: coefficients of y⁰ … y⁷ of F(y).
const S1002_C: [f64; 8] = [-4.320221063e3, -1.038384026e3, -1.065501873e2, -6.051367875, -2.054332446e-1, -4.169739389e-3, -4.687195829e-5, -2.252755540e-7];

/// Value and derivative of Σ cₖ yᵏ.
fn polynomial(c: &[f64], y: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut d = 0.0;
    for &ck in c.iter().rev() {
        d = d * y + v;
        v = v * y + ck;
    }
    (v, d)
}

/// F = a + sign·√(r² − (y + c)²) and its derivative: a circular arc of radius r
/// about (−c, a) in the (y, F) plane, F downwards.
fn arc(a: f64, r: f64, c: f64, sign: f64, y: f64) -> (f64, f64) {
    let u = y + c;
    let root = (r * r - u * u).max(0.0).sqrt();
    (a + sign * root, -sign * u / root)
}

/// Section C with a cubic Hermite correction that makes it meet sections D and B in
/// value and slope: its published 10-digit coefficients miss D by 1.2e-4 mm (slope
/// 7.7e-6) and B by 3.7e-5 mm (3.2e-6), and a jump that small between two sampled
/// nodes 0.05 mm apart would still put a curvature spike of 100 1/m into the
/// spline. The other joints meet to 6e-8 mm.
fn section_c(y: f64) -> (f64, f64) {
    let (a, b) = (S1002_JOINTS[5], S1002_JOINTS[6]);
    let d = arc(16.446, 13.0, 26.210665, -1.0, a);
    let c_a = polynomial(&S1002_C, a);
    let b_b = polynomial(&S1002_B, b);
    let c_b = polynomial(&S1002_C, b);
    let (ea, sa, eb, sb) = (d.0 - c_a.0, d.1 - c_a.1, b_b.0 - c_b.0, b_b.1 - c_b.1);
    let l = b - a;
    let t = (y - a) / l;
    let (t2, t3) = (t * t, t * t * t);
    let value = (2.0 * t3 - 3.0 * t2 + 1.0) * ea + (t3 - 2.0 * t2 + t) * l * sa + (-2.0 * t3 + 3.0 * t2) * eb + (t3 - t2) * l * sb;
    let slope = ((6.0 * t2 - 6.0 * t) * ea + (3.0 * t2 - 4.0 * t + 1.0) * l * sa + (-6.0 * t2 + 6.0 * t) * eb + (3.0 * t2 - 2.0 * t) * l * sb) / l;
    let (v, s) = polynomial(&S1002_C, y);
    (v + value, s + slope)
}

/// The S1002 definition F(y) (downwards, CONTACT's orientation) and dF/dy, y [mm]
/// positive towards the field side, for −70 < y ≤ 60 (the flange back to the field
/// side; the slope is infinite at −70).
pub fn s1002_section(y: f64) -> (f64, f64) {
    let j = &S1002_JOINTS;
    if y < j[1] {
        arc(9.519259302, 20.5, 49.5, 1.0, y) // H: flange back rounding, R20.5
    } else if y < j[2] {
        arc(16.0, 12.0, 55.0, 1.0, y) // G: flange tip, R12
    } else if y < j[3] {
        arc(8.834924130, 20.0, 58.558326413, 1.0, y) // F: flange face, R20
    } else if y < j[4] {
        (-93.576667419 - 2.747477419 * y, -2.747477419) // E: straight flank
    } else if y < j[5] {
        arc(16.446, 13.0, 26.210665, -1.0, y) // D: flange root, R13
    } else if y < j[6] {
        section_c(y)
    } else if y < j[7] {
        polynomial(&S1002_B, y) // B: tread
    } else {
        (1.364323640 - 0.066666667 * y, -0.066666667) // A: field side, straight
    }
}

/// The S1002 wheel profile (EN 13715; flange height 28 mm, flange thickness
/// 32.5 mm, tread datum 70 mm from the flange back), in the canonical convention:
/// z = −F. It runs from the flange back rounding, where its slope reaches
/// [`MAX_SLOPE`] (y ≈ −69.97 mm), to the field side at y = 60 mm.
pub fn s1002() -> Result<Profile, ProfileError> {
    let start = -49.5 - 20.5 * MAX_SLOPE / (1.0 + MAX_SLOPE * MAX_SLOPE).sqrt();
    let mut breaks = vec![start];
    breaks.extend_from_slice(&S1002_JOINTS[1..]);
    sample_mm(
        Kind::Wheel,
        "S1002",
        &|y| {
            let (f, d) = s1002_section(y);
            (-f, -d)
        },
        &breaks,
        SAMPLE_STEP_MM,
    )
}

// ---------------------------------------------------------------------------------
// UIC60 / 60E1

/// The 60E1 head (EN 13674-1, profile 60E1 = the former UIC 60) in mm, upright, the
/// origin on top of the head on its axis, z upwards: a crown of R300, the R80 sides,
/// the R13 gauge corners and the 1:20 flanks, each tangent to the next, the flanks
/// touching the R13 arcs at the head width of 72 mm.
///
/// Tangency fixes all but one dimension, where the R80 arcs begin. Its value here,
/// the R80 centres 7.7 mm from the axis (so the R300 crown is 21.0 mm wide), is
/// the one of the UIC60 in the EN 15302 (UIC 519) Annex D reference data and in the
/// Manchester contact benchmark: both files fit these arcs to 1e-5 mm (centres of
/// R80 at (±7.700, −80.135) and R13 at (±23.016, −14.909)). A public redrawing of
/// the EN 13674-1 drawing that begins the R80 at a 20.456 mm chord departs from both
/// data sets by 0.04 mm and was not followed.
#[derive(Clone, Copy, Debug)]
pub struct Uic60Head {
    /// Half-widths of the R300/R80 and R80/R13 joints [mm].
    pub joint_300_80: f64,
    pub joint_80_13: f64,
    /// Centres (y, z) of the right-hand R80 and R13 arcs [mm].
    pub centre_80: (f64, f64),
    pub centre_13: (f64, f64),
    /// The right-hand tangent point of the R13 arc and the 1:20 flank [mm].
    pub flank_point: (f64, f64),
}

impl Uic60Head {
    pub const R_CROWN: f64 = 300.0;
    pub const R_SIDE: f64 = 80.0;
    pub const R_CORNER: f64 = 13.0;
    /// The flank's inclination dy/dz (1:20).
    pub const FLANK: f64 = 1.0 / 20.0;
    /// The head width [mm], at the tangent points of the gauge corners and flanks.
    pub const HEAD_WIDTH: f64 = 72.0;
    /// Lateral distance of the R80 centres from the axis [mm].
    pub const SIDE_CENTRE: f64 = 7.7;

    pub fn new() -> Self {
        let (r1, r2, r3) = (Self::R_CROWN, Self::R_SIDE, Self::R_CORNER);
        // Internal tangency: the centres lie |R − r| apart, the joint on their line.
        let c2 = (Self::SIDE_CENTRE, -r1 + ((r1 - r2).powi(2) - Self::SIDE_CENTRE.powi(2)).sqrt());
        let joint_300_80 = c2.0 * r1 / (r1 - r2);
        // The flank's outward normal is (1, 1/20)/|…|: the corner centre lies r3 inside
        // the tangent point at the head width.
        let norm = (1.0 + Self::FLANK * Self::FLANK).sqrt();
        let c3y = 0.5 * Self::HEAD_WIDTH - r3 / norm;
        let c3 = (c3y, c2.1 + ((r2 - r3).powi(2) - (c3y - c2.0).powi(2)).sqrt());
        let joint_80_13 = c2.0 + r2 * (c3.0 - c2.0) / (r2 - r3);
        let flank_point = (c3.0 + r3 / norm, c3.1 + r3 * Self::FLANK / norm);
        Uic60Head { joint_300_80, joint_80_13, centre_80: c2, centre_13: c3, flank_point }
    }

    /// z(y) and dz/dy [mm], |y| ≤ the flank point.
    pub fn z(&self, y: f64) -> (f64, f64) {
        let (u, sign) = (y.abs(), y.signum());
        let upper = |c: (f64, f64), r: f64| {
            let du = u - c.0;
            let root = (r * r - du * du).max(0.0).sqrt();
            (c.1 + root, -sign * du / root)
        };
        if u <= self.joint_300_80 {
            upper((0.0, -Self::R_CROWN), Self::R_CROWN)
        } else if u <= self.joint_80_13 {
            upper(self.centre_80, Self::R_SIDE)
        } else {
            upper(self.centre_13, Self::R_CORNER)
        }
    }
}

impl Default for Uic60Head {
    fn default() -> Self {
        Self::new()
    }
}

/// The UIC60 (60E1) rail head, upright ([`Uic60Head`]), between the tangent points
/// of the gauge-corner arcs with the flanks (|y| ≤ 36 mm, 14.3 mm below the top,
/// where the slope is 20).
/// The flanks themselves, steeper than [`MAX_SLOPE`], are left out.
pub fn uic60() -> Result<Profile, ProfileError> {
    let head = Uic60Head::new();
    let e = head.flank_point.0;
    let (a, b) = (head.joint_300_80, head.joint_80_13);
    sample_mm(Kind::Rail, "UIC60", &|y| head.z(y), &[-e, -b, -a, 0.0, a, b, e], SAMPLE_STEP_MM)
}

// ---------------------------------------------------------------------------------
// Test profiles

/// Half-width of the conical wheel [m]: as wide as a standard 135 mm tyre.
pub const CONICAL_HALF_WIDTH: f64 = 0.065;

/// A conical wheel of conicity γ: z = γ·y, i.e. the rolling radius r0 − γ·y, over
/// |y| ≤ [`CONICAL_HALF_WIDTH`], no flange.
pub fn conical(gamma: f64) -> Result<Profile, ProfileError> {
    if !(gamma.is_finite() && gamma.abs() < 1.0) {
        return Err(ProfileError::Invalid(format!("conicity {gamma} out of range: |γ| < 1 is required")));
    }
    let n = 26;
    let y: Vec<f64> = (0..=n).map(|k| CONICAL_HALF_WIDTH * (2.0 * k as f64 / n as f64 - 1.0)).collect();
    let z: Vec<f64> = y.iter().map(|y| gamma * y).collect();
    let spline = CubicSpline::natural(&y, &z)?;
    Ok(Profile::from_spline(Kind::Wheel, &format!("conical:{gamma}"), spline))
}

/// Crown radius of the default knife-edge rail [m].
pub const KNIFE_EDGE_RADIUS: f64 = 1e-3;

/// A knife-edge-like rail for tests: a crown arc of the given (small) radius [m]
/// about (0, −radius), z(0) = 0, down to the slope [`MAX_SLOPE`] on either side
/// (so only about 2 radii wide): every wheel touches it at y ≈ 0.
pub fn knife_edge(radius: f64) -> Result<Profile, ProfileError> {
    if !(radius.is_finite() && radius > 0.0 && radius < 1.0) {
        return Err(ProfileError::Invalid(format!("knife-edge crown radius {radius} m out of range (0, 1)")));
    }
    let r = radius * 1e3;
    let e = r * MAX_SLOPE / (1.0 + MAX_SLOPE * MAX_SLOPE).sqrt();
    let mut profile = sample_mm(
        Kind::Rail,
        "knife-edge",
        &|y| {
            let root = (r * r - y * y).max(0.0).sqrt();
            (root - r, -y / root)
        },
        &[-e, 0.0, e],
        SAMPLE_STEP_MM.min(r / 100.0),
    )?;
    profile.name = format!("knife-edge:{r}");
    Ok(profile)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Curvature of z(y) [1/m], positive where the profile is convex from below.
    fn curvature(p: &Profile, y: f64) -> f64 {
        let (_, d, dd) = p.evaluate(y);
        dd / (1.0 + d * d).powf(1.5)
    }

    #[test]
    fn s1002_sections_join_with_continuous_slope() {
        // With section C corrected, the sections meet to 1e-7 mm in value and 1e-7
        // in slope (the coefficients are rounded to 9–10 digits).
        for &y in &S1002_JOINTS[1..8] {
            let (l, r) = (s1002_section(y - 1e-10), s1002_section(y + 1e-10));
            assert!((l.0 - r.0).abs() < 1e-7, "value jump {} at {y}", l.0 - r.0);
            assert!((l.1 - r.1).abs() < 1e-7, "slope jump {} at {y}", l.1 - r.1);
        }
        // The correction is far below any tolerance of the profile.
        for k in 0..=90 {
            let y = -35.0 + 0.1 * k as f64;
            assert!((section_c(y).0 - polynomial(&S1002_C, y).0).abs() <= 1.2e-4);
        }
        // Not C2: the curvature jumps at the arc joints (R12 tip to R20 face, say).
        let kink = |y: f64| {
            let h = 1e-4;
            let c = |t: f64| (s1002_section(t + h).1 - s1002_section(t - h).1) / (2.0 * h);
            (c(y - 2.0 * h) - c(y + 2.0 * h)).abs()
        };
        assert!(kink(S1002_JOINTS[2]) > 1e-3);
    }

    #[test]
    fn s1002_spline_follows_the_definition() {
        let p = s1002().unwrap();
        let (a, b) = p.domain();
        assert!((b - 0.06).abs() < 1e-15 && (a + 0.06997).abs() < 1e-5, "{a} {b}");
        let x = p.spline().nodes();
        let mut worst: f64 = 0.0;
        for w in x.windows(2) {
            let t = 0.5 * (w[0] + w[1]);
            worst = worst.max((p.z(t) + 1e-3 * s1002_section(t * 1e3).0).abs());
        }
        assert!(worst < 1e-7, "{worst}");
        // No curvature spikes at the joints of the flange root (C with D and B): the
        // spline's curvature stays within that of the R13 root arc.
        for k in 0..=11000 {
            let y = -0.036 + 1e-6 * k as f64;
            assert!(curvature(&p, y).abs() < 1.02 / 0.013, "at {y}: {}", curvature(&p, y));
        }
        // The end slopes are the definition's: 20 at the flange back, 1/15 outside.
        assert!((p.evaluate(a).1 + MAX_SLOPE).abs() < 1e-9);
        assert!((p.evaluate(b).1 - 0.066666667).abs() < 1e-12);
    }

    #[test]
    fn s1002_flange_height_thickness_and_radii() {
        let p = s1002().unwrap();
        assert!(p.z(0.0).abs() < 1e-9, "tread datum at the origin");
        // Flange tip: the lowest point, 28 mm below the tread datum, on the R12 arc.
        let (mut tip, mut ztip) = (0.0, f64::MAX);
        for k in 0..=20000 {
            let y = -0.065 + 0.02 * k as f64 / 20000.0;
            if p.z(y) < ztip {
                (tip, ztip) = (y, p.z(y));
            }
        }
        assert!((ztip + 0.028).abs() < 1e-6, "flange height {}", -ztip);
        assert!((tip + 0.055).abs() < 1e-5, "tip at {tip}");
        // Flange thickness: from the flange back (y = −70 mm) to the flange face 10 mm
        // below the tread datum, by bisection on the face.
        let (mut lo, mut hi) = (-0.050, -0.030);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if p.z(mid) < -0.010 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let thickness = 0.5 * (lo + hi) + 0.070;
        assert!((thickness - 0.0325).abs() < 1e-5, "flange thickness {thickness}");
        // Arc radii of the sections: tip R12 (convex), face R20, flange back R20.5,
        // root R13 (concave).
        for (y, r) in [(-0.055, 0.012), (-0.045, 0.020), (-0.066, 0.0205), (-0.0367, -0.013)] {
            let k = curvature(&p, y);
            assert!((k * r - 1.0).abs() < 1e-4, "at {y}: R {}", 1.0 / k);
        }
    }

    #[test]
    fn uic60_head_geometry() {
        let h = Uic60Head::new();
        // Tangency: value and slope continuous at both joints.
        for y in [h.joint_300_80, h.joint_80_13] {
            let (l, r) = (h.z(y - 1e-9), h.z(y + 1e-9));
            assert!((l.0 - r.0).abs() < 1e-9 && (l.1 - r.1).abs() < 1e-6, "at {y}");
        }
        // The flank point: 1:20 slope, at the 72 mm head width, 14.3 mm down.
        let (e, ze) = h.flank_point;
        assert!((2.0 * e - 72.0).abs() < 1e-9 && (ze + 14.26).abs() < 0.005, "{e} {ze}");
        assert!((h.z(e - 1e-12).1 + 20.0).abs() < 1e-3);
        assert!((h.joint_300_80 - 10.5).abs() < 1e-9);
        let p = uic60().unwrap();
        let (a, b) = p.domain();
        assert!((a + 0.036).abs() < 1e-12 && (b - 0.036).abs() < 1e-12);
        // Symmetric; the crown, side and corner radii.
        for k in 0..=100 {
            let y = b * k as f64 / 100.0;
            assert!((p.z(y) - p.z(-y)).abs() < 1e-12);
        }
        for (y, r) in [(0.0, 0.3), (0.005, 0.3), (0.018, 0.08), (0.031, 0.013), (-0.031, 0.013)] {
            let k = curvature(&p, y);
            assert!((k * r + 1.0).abs() < 1e-4, "at {y}: R {}", -1.0 / k);
        }
        assert!(p.z(0.0).abs() < 1e-15 && p.evaluate(0.0).1.abs() < 1e-12);
        // Head widths as in the MBench / EN 15302 files (README): 49.75, 62.86 and
        // 70.11 mm at 2, 5 and 10 mm below the top.
        for (depth, width) in [(0.002, 0.04975), (0.005, 0.06286), (0.010, 0.07011)] {
            let (mut lo, mut hi) = (0.0, b);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if p.z(mid) > -depth {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            assert!((lo + hi - width).abs() < 2e-5, "at {depth}: {}", lo + hi);
        }
    }

    #[test]
    fn conical_and_knife_edge() {
        let p = conical(0.05).unwrap();
        assert_eq!(p.kind(), Kind::Wheel);
        assert_eq!(p.domain(), (-CONICAL_HALF_WIDTH, CONICAL_HALF_WIDTH));
        for y in [-0.06, -0.01, 0.0, 0.033] {
            let (z, d, dd) = p.evaluate(y);
            assert!((z - 0.05 * y).abs() < 1e-16 && (d - 0.05).abs() < 1e-14 && dd.abs() < 1e-12);
        }
        assert!(matches!(conical(f64::NAN), Err(ProfileError::Invalid(_))));
        assert!(matches!(conical(1.5), Err(ProfileError::Invalid(_))));
        let k = knife_edge(1e-3).unwrap();
        assert_eq!(k.kind(), Kind::Rail);
        let (a, b) = k.domain();
        assert!(a > -1e-3 && b < 1e-3 && b > 0.99e-3);
        assert!((curvature(&k, 0.0) * 1e-3 + 1.0).abs() < 1e-4 && k.z(0.0).abs() < 1e-15);
        assert!(matches!(knife_edge(0.0), Err(ProfileError::Invalid(_))));
    }

    #[test]
    fn builtin_names() {
        for name in ["S1002", "s1002", " S1002 "] {
            assert_eq!(builtin(name).unwrap().name(), "S1002");
        }
        for name in ["UIC60", "uic60", "60E1"] {
            let p = builtin(name).unwrap();
            assert_eq!((p.kind(), p.name()), (Kind::Rail, "UIC60"));
        }
        let c = builtin("conical:0.05").unwrap();
        assert!((c.evaluate(0.01).1 - 0.05).abs() < 1e-14);
        assert!((builtin("conical:-0.2").unwrap().z(0.01) + 0.002).abs() < 1e-16);
        let k = builtin("knife-edge:2").unwrap();
        assert!((curvature(&k, 0.0) * 2e-3 + 1.0).abs() < 1e-4);
        assert!(builtin("knife-edge").is_ok());
        match builtin("S1003") {
            Err(ProfileError::Invalid(m)) => {
                assert!(m.contains("S1003") && m.contains("S1002") && m.contains("conical:<gamma>"), "{m}")
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(builtin("conical:abc"), Err(ProfileError::Invalid(m)) if m.contains("abc")));
        assert!(matches!(builtin("conical:"), Err(ProfileError::Invalid(_))));
    }
}
