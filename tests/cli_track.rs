//! The command-line track preprocessor: `railfmu track FILE.csv --ds DS`.

use std::process::Command;

fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_railfmu")).args(args).output().expect("runs");
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

#[test]
fn prints_the_geometry_of_a_curve() {
    let dir = std::env::temp_dir().join(format!("railfmu-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("circle.csv");
    // A 500 m circle with 100 mm superelevation over 200 m.
    std::fs::write(&file, "# circle\ns,curvature,superelevation,grade\n0,0.002,0.1,0\n200,0.002,0.1,0\n").unwrap();
    let (ok, out, err) = run(&["track", file.to_str().unwrap(), "--ds", "0.5", "--gauge", "1.5"]);
    assert!(ok, "{err}");
    let mut lines = out.lines();
    assert_eq!(lines.next().unwrap(), "s,x,y,z,yaw,pitch,roll,curvature,superelevation,grade,left_x,left_y,left_z,right_x,right_y,right_z");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 401);
    let last = &rows[400];
    let (s, r) = (last[0], 500.0);
    assert_eq!(s, 200.0);
    assert!((last[1] - r * (s / r).sin()).abs() < 1e-6 && (last[2] - r * (1.0 - (s / r).cos())).abs() < 1e-6);
    assert!((last[4] - s / r).abs() < 1e-12);
    // The right rail is the superelevation above the left one, at the given gauge.
    assert!((last[15] - last[12] - 0.1).abs() < 1e-12);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn reports_bad_files() {
    let (ok, _, err) = run(&["track", "/nonexistent/layout.csv"]);
    assert!(!ok && err.contains("/nonexistent/layout.csv"), "{err}");
    let dir = std::env::temp_dir().join(format!("railfmu-cli-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.csv");
    std::fs::write(&file, "s,curvature,superelevation,grade\n0,0,0,0\n10,0,x,0\n").unwrap();
    let (ok, _, err) = run(&["track", file.to_str().unwrap()]);
    assert!(!ok && err.contains("bad.csv:3") && err.contains("'x' is not a number"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
