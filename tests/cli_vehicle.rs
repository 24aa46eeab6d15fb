//! `railfmu vehicle FILE`: the static equilibrium and the linearised modes of a
//! vehicle file, for the shipped Manchester vehicle and the two-axle wagon.

use std::path::Path;
use std::process::Command;

fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_railfmu")).args(args).output().expect("runs");
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

fn vehicle(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src/models/resources/RailVehicle/vehicles").join(name).display().to_string()
}

/// The CSV section that follows the header line starting with `first`.
fn section<'a>(out: &'a str, first: &str) -> Vec<Vec<&'a str>> {
    out.lines().skip_while(|l| !l.starts_with(first)).skip(1).take_while(|l| !l.starts_with('#')).map(|l| l.split(',').collect()).collect()
}

#[test]
fn manchester_vehicle_report() {
    let (ok, out, err) = run(&["vehicle", &vehicle("manchester.json"), "--speed", "30"]);
    assert!(ok, "{err}");
    let g = railfmu::constants::GRAVITY;
    let q0 = (32000.0 + 2.0 * 2615.0 + 4.0 * 1813.0) * g / 8.0;
    let wheels = section(&out, "wheelset,side,Q_N");
    assert_eq!(wheels.len(), 8);
    for w in &wheels {
        let q: f64 = w[2].parse().unwrap();
        assert!((q / q0 - 1.0).abs() < 1e-3, "{w:?} vs {q0}");
    }
    // The secondary springs' static deflection: a quarter of the carbody over 430 kN/m.
    let springs = section(&out, "element,between");
    let secondary = springs.iter().find(|r| r[0] == "secondary1.left").unwrap();
    let dz: f64 = secondary[7].parse().unwrap();
    assert!((-dz / (32000.0 * g / 4.0 / 430e3) - 1.0).abs() < 1e-3, "{secondary:?}");
    let modes = section(&out, "frequency_Hz,damping_ratio,name");
    let names: Vec<&str> = modes.iter().map(|m| m[2]).collect();
    for expected in ["carbody lower sway", "carbody bounce", "carbody pitch", "carbody upper sway"] {
        assert!(names.contains(&expected), "{expected} missing from {names:?}");
    }
}

#[test]
fn two_axle_wagon_and_bad_files() {
    let (ok, out, err) = run(&["vehicle", &vehicle("two_axle_wagon.json")]);
    assert!(ok, "{err}");
    assert_eq!(section(&out, "wheelset,side,Q_N").len(), 4);
    let dir = std::env::temp_dir().join(format!("railfmu-cli-vehicle-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    let text = std::fs::read_to_string(vehicle("two_axle_wagon.json")).unwrap().replace("\"mass\": 20000", "\"mass\": -1");
    std::fs::write(&bad, text).unwrap();
    let (ok, _, err) = run(&["vehicle", bad.to_str().unwrap()]);
    assert!(!ok && err.contains("bad.json") && err.contains("bodies[0] (carbody).mass = -1"), "{err}");
    let (ok, _, err) = run(&["vehicle", dir.join("missing.json").to_str().unwrap()]);
    assert!(!ok && err.contains("missing.json"), "{err}");
}
