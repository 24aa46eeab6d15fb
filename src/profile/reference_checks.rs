//! Checks of the generators and readers against the reference point sets of
//! `shared/reference/profiles` (see its README.md for each file's axes, origin and
//! cant). The folder is not part of the repository: every test here returns early,
//! with a note, where it is absent.

use super::*;
use std::path::PathBuf;

/// The reference profile folder, if present: `$RAILFMU_REFERENCE/profiles`, else
/// `shared/reference/profiles` in or beside the checkout, else `/work/shared/…`.
fn reference_dir() -> Option<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut candidates = vec![];
    if let Some(dir) = std::env::var_os("RAILFMU_REFERENCE") {
        candidates.push(PathBuf::from(dir).join("profiles"));
    }
    candidates.push(root.join("shared/reference/profiles"));
    candidates.push(root.join("../shared/reference/profiles"));
    candidates.push(PathBuf::from("/work/shared/reference/profiles"));
    candidates.into_iter().find(|d| d.join("README.md").is_file())
}

/// The path of a reference file, or None (with a note) when the folder is absent.
fn reference(file: &str) -> Option<PathBuf> {
    match reference_dir() {
        Some(dir) => Some(dir.join(file)),
        None => {
            println!("note: shared/reference/profiles absent, {file} check skipped");
            None
        }
    }
}

/// Largest distance normal to `profile` of the points with y in [a, b] [m]
/// (vertical distance times the cosine of the profile's slope), and where.
fn deviation(profile: &Profile, points: &ProfilePoints, a: f64, b: f64) -> (f64, f64) {
    let mut worst = (0.0, f64::NAN);
    for (&y, &z) in points.y.iter().zip(&points.z) {
        if y < a || y > b {
            continue;
        }
        let (v, d, _) = profile.evaluate(y);
        let dist = (z - v).abs() / (1.0 + d * d).sqrt();
        if dist > worst.0 {
            worst = (dist, y);
        }
    }
    worst
}

/// The shift (dy, dz) [m] of `profile` that fits the points inside its domain best
/// in the least-squares sense, normal to the profile (Gauss–Newton).
fn fit_shift(profile: &Profile, points: &ProfilePoints) -> (f64, f64) {
    let (mut dy, mut dz) = (0.0, 0.0);
    for _ in 0..30 {
        let (a, b) = profile.domain();
        let (mut saa, mut sab, mut sbb, mut sa, mut sb) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (&y, &z) in points.y.iter().zip(&points.z) {
            let u = y - dy;
            if u < a || u > b {
                continue;
            }
            let (v, d, _) = profile.evaluate(u);
            let w = 1.0 / (1.0 + d * d);
            // r = z − v(y − dy) − dz; ∂r/∂dy = d, ∂r/∂dz = −1.
            let r = z - v - dz;
            saa += w * d * d;
            sab -= w * d;
            sbb += w;
            sa -= w * d * r;
            sb += w * r;
        }
        let det = saa * sbb - sab * sab;
        let (ey, ez) = ((sa * sbb - sab * sb) / det, (saa * sb - sab * sa) / det);
        dy += ey;
        dz += ez;
        if ey.abs() + ez.abs() < 1e-13 {
            break;
        }
    }
    (dy, dz)
}

/// The highest point of a rail profile (z′ = 0 by bisection near the sampled top).
fn top(profile: &Profile) -> (f64, f64) {
    let (a, b) = profile.domain();
    let n = 4000;
    let (mut best, mut zb) = (a, f64::MIN);
    for k in 0..=n {
        let y = a + (b - a) * k as f64 / n as f64;
        if profile.z(y) > zb {
            (best, zb) = (y, profile.z(y));
        }
    }
    let (mut lo, mut hi) = (best - (b - a) / n as f64, best + (b - a) / n as f64);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if profile.evaluate(mid).1 > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let y = 0.5 * (lo + hi);
    (y, profile.z(y))
}

#[test]
fn s1002_against_the_manchester_benchmark_file() {
    let Some(path) = reference("MBench_S1002_v3.prw") else {
        return;
    };
    let points = formats::read_points(&path, None).unwrap();
    assert_eq!(points.kind, Kind::Wheel);
    let s1002 = s1002().unwrap();
    let (dev, at) = deviation(&s1002, &points, -0.0696, 0.060);
    println!("S1002 vs MBench_S1002_v3.prw: max normal deviation {:.5} mm at y = {:.2} mm", dev * 1e3, at * 1e3);
    assert!(dev < 2e-5, "{dev}");
    // The file as read: flange at negative y, tip 28 mm below the tread datum.
    let read = Profile::read(&path, Some(Kind::Wheel)).unwrap();
    let (tip, ztip) = lowest(&read);
    assert!((ztip + 0.028).abs() < 2e-6 && (tip + 0.0549).abs() < 5e-4, "{tip} {ztip}");
    assert!(read.z(0.0).abs() < 2e-6);
    let (dev, at) = deviation(&s1002, &points_of(&read), -0.0696, 0.060);
    println!("S1002 vs MBench_S1002_v3.prw smoothed: {:.5} mm at y = {:.2} mm", dev * 1e3, at * 1e3);
    assert!(dev < 2e-5, "{dev}");
}

/// The lowest point of a profile, sampled every 1 µm.
fn lowest(profile: &Profile) -> (f64, f64) {
    let (a, b) = profile.domain();
    let n = ((b - a) / 1e-6) as usize;
    (0..=n)
        .map(|k| {
            let y = a + (b - a) * k as f64 / n as f64;
            (y, profile.z(y))
        })
        .fold((0.0, f64::MAX), |best, p| if p.1 < best.1 { p } else { best })
}

/// A profile's nodes as points.
fn points_of(p: &Profile) -> ProfilePoints {
    ProfilePoints { kind: p.kind(), name: p.name().to_string(), y: p.spline().nodes().to_vec(), z: p.spline().values().to_vec() }
}

/// The points at most `depth` [m] below the highest of them.
fn upper_part(points: &ProfilePoints, depth: f64) -> ProfilePoints {
    let top = points.z.iter().cloned().fold(f64::MIN, f64::max);
    let keep: Vec<usize> = (0..points.y.len()).filter(|&i| points.z[i] >= top - depth).collect();
    ProfilePoints {
        kind: points.kind,
        name: points.name.clone(),
        y: keep.iter().map(|&i| points.y[i]).collect(),
        z: keep.iter().map(|&i| points.z[i]).collect(),
    }
}

/// The running surface of a rail, for the checks: down to 10 mm below the crown,
/// which takes in the gauge corner up to a 70° flank contact (10.5 mm below the
/// top of the upright UIC60).
const RUNNING_DEPTH: f64 = 0.010;

#[test]
fn uic60_against_the_inclined_reference_rails() {
    let Some(suic) = reference("SUIC519A.dat") else {
        return;
    };
    let Some(mbench) = reference("MBench_UIC60_v3.prr") else {
        return;
    };
    let uic60 = uic60().unwrap();
    // SUIC519A: inclined 1:20 towards the track centre, its origin not on the head's
    // axis (README): the shift is fitted, the shape compared.
    let points = formats::read_points(&suic, Some(Kind::Rail)).unwrap();
    let inclined = uic60.rotated((1.0f64 / 20.0).atan()).unwrap();
    let (dy, dz) = fit_shift(&inclined, &points);
    println!("UIC60 at 1:20 fitted to SUIC519A.dat: shift dy = {:.4} mm, dz = {:.4} mm", dy * 1e3, dz * 1e3);
    assert!((dy - 0.0026).abs() < 1e-4, "the head's axis 2.6 mm field-ward (README): {dy}");
    let inclined = inclined.translated(dy, dz);
    let (a, b) = inclined.domain();
    let (all, at_all) = deviation(&inclined, &points, a, b);
    let (dev, at) = deviation(&inclined, &upper_part(&points, RUNNING_DEPTH), a, b);
    let flat = ProfilePoints {
        kind: Kind::Rail,
        name: String::new(),
        y: points.y.iter().copied().filter(|&y| inclined.evaluate(y).1.abs() <= 1.0).collect(),
        z: points.y.iter().zip(&points.z).filter(|(&y, _)| inclined.evaluate(y).1.abs() <= 1.0).map(|(_, &z)| z).collect(),
    };
    let (crown, at_crown) = deviation(&inclined, &flat, a, b);
    println!(
        "UIC60 at 1:20 vs SUIC519A.dat: max normal deviation {:.4} mm at y = {:.2} mm where the slope is below 45°, {:.4} mm at y = {:.2} mm down to 10 mm below the crown, {:.4} mm at y = {:.2} mm everywhere",
        crown * 1e3, at_crown * 1e3, dev * 1e3, at * 1e3, all * 1e3, at_all * 1e3
    );
    assert!(crown < 5e-6, "{crown}");
    // Where the file is steeper than about 2:1, on the gauge and field corners, its
    // points sag from the arcs in a sawtooth of up to 0.024 mm: the MBench file, the
    // same head, agrees with ours to 0.006 mm there, and SUIC519A against MBench
    // directly shows the same ±0.025 mm sawtooth (checked while writing this test).
    assert!(dev < 3e-5 && all < 3e-5, "{dev} {all}");
    // MBench: canted 1:40, the origin moved to the highest point.
    let points = formats::read_points(&mbench, None).unwrap();
    assert_eq!(points.kind, Kind::Rail);
    let canted = uic60.rotated((1.0f64 / 40.0).atan()).unwrap();
    let (yt, zt) = top(&canted);
    // The crown's top moves by R300 · 1/40 = 7.5 mm to the field side.
    assert!((yt - 0.0075).abs() < 1e-5, "{yt}");
    let canted = canted.translated(-yt, -zt);
    let (a, b) = canted.domain();
    let (dev, at) = deviation(&canted, &points, a, b);
    println!(
        "UIC60 at 1:40 vs MBench_UIC60_v3.prr: max normal deviation {:.4} mm at y = {:.2} mm (all of our domain, {:.2} … {:.2} mm)",
        dev * 1e3,
        at * 1e3,
        a * 1e3,
        b * 1e3
    );
    assert!(dev < 1e-5, "{dev}");
    let read = Profile::read(&mbench, None).unwrap();
    let (dev, at) = deviation(&canted, &points_of(&read), a, b);
    println!("  … the file as read and smoothed: {:.4} mm at y = {:.2} mm", dev * 1e3, at * 1e3);
    assert!(dev < 1.5e-5, "{dev}");
    // Read, the file is a rail with its crown's top at the origin, canted towards the
    // track centre: the head's axis lies 7.5 mm to the gauge side (negative y), so
    // 20 mm from the top the gauge side is still on the R80 arc, the field side on
    // the R13 corner, lower.
    let (_, slope, _) = read.evaluate(0.0);
    assert!(read.z(0.0).abs() < 1e-6 && slope.abs() < 1e-3, "{} {slope}", read.z(0.0));
    assert!(read.z(-0.02) > read.z(0.02) + 1e-3);
}

#[test]
fn en15302_wheels_read_in_our_convention() {
    for file in ["RUIC519A.dat", "RUIC519B.dat", "RUIC519H.dat", "RUIC519I.dat"] {
        let Some(path) = reference(file) else { return };
        let points = formats::read_points(&path, None).unwrap();
        assert_eq!(points.kind, Kind::Wheel, "{file}");
        let read = Profile::read(&path, None).unwrap();
        let (tip, ztip) = lowest(&read);
        let s1002 = s1002().unwrap();
        let (dev, at) = deviation(&s1002, &points, -0.068, -0.040);
        let (dev_all, at_all) = deviation(&s1002, &points, -0.0696, 0.060);
        println!(
            "{file}: tip {:.4} mm at y = {:.3} mm; vs S1002 on the flange (−68…−40 mm) {:.4} mm at {:.2} mm, everywhere {:.3} mm at {:.2} mm",
            ztip * 1e3,
            tip * 1e3,
            dev * 1e3,
            at * 1e3,
            dev_all * 1e3,
            at_all * 1e3
        );
        assert!((ztip + 0.028).abs() < 5e-6 && (tip + 0.055).abs() < 5e-4);
        // Smoothing moves the file's own points by little more than its tolerance.
        let (own, at_own) = deviation(&read, &points, -1.0, 1.0);
        println!("  {file} smoothed vs its points: {:.4} mm at y = {:.2} mm", own * 1e3, at_own * 1e3);
        assert!(own < 4.0 * DEFAULT_TOLERANCE, "{own}");
        // Their flanges are S1002's (README); their treads differ by design.
        assert!(dev < 2e-5, "{file}: {dev}");
    }
}

#[test]
fn vertical_sides_are_dropped() {
    // uic60_true.prr: a symmetric head (not the UIC60 one, README) with vertical sides
    // at |y| = 40.435889 mm from 15.5 to 31.5 mm down.
    let Some(path) = reference("uic60_true.prr") else {
        return;
    };
    let p = Profile::read(&path, None).unwrap();
    assert_eq!(p.kind(), Kind::Rail);
    let (a, b) = p.domain();
    println!("uic60_true.prr read: domain {:.4} … {:.4} mm", a * 1e3, b * 1e3);
    assert!(a > -0.040436 && b < 0.040436 && a < -0.0400 && b > 0.0400, "{a} {b}");
    println!("  end slopes {:.2} {:.2}", p.evaluate(a).1, p.evaluate(b).1);
    // No wiggle where the corners turn into the (dropped) sides: the head falls away
    // from its top on both sides all the way.
    for k in 0..=8000 {
        let y = a + (b - a) * k as f64 / 8000.0;
        let d = p.evaluate(y).1;
        assert!(
            if y < -1e-4 {
                d > 0.0
            } else if y > 1e-4 {
                d < 0.0
            } else {
                true
            },
            "at {y}: {d}"
        );
    }
    assert!(p.z(0.0).abs() < 2e-6 && (p.z(0.010) + 0.1667e-3).abs() < 2e-6);
    assert!((p.z(0.02) - p.z(-0.02)).abs() < 5e-6);
}
