//! The command-line catenary report: `railfmu catenary`, the form-found static state
//! of a preset, one row per dropper.

use std::process::Command;

fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_railfmu")).args(args).output().expect("runs");
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

/// The rows of span `span` (1-based): x, span, length, force, contact_wire_z, messenger_z.
fn span_rows(out: &str, span: f64) -> Vec<Vec<f64>> {
    let mut lines = out.lines().filter(|l| !l.starts_with('#'));
    assert_eq!(lines.next().unwrap(), "x,span,length,force,contact_wire_z,messenger_z");
    lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect::<Vec<f64>>()).filter(|r| r[1] == span).collect()
}

#[test]
fn droppers_of_the_2002_line_carry_the_wire_between_them() {
    let (ok, out, err) = run(&["catenary", "--preset", "EN50318-2002"]);
    assert!(ok, "{err}");
    assert_eq!(out.lines().filter(|l| !l.starts_with('#')).count(), 1 + 90);
    let rows = span_rows(&out, 5.0);
    assert_eq!(rows.len(), 9);
    // A dropper between droppers 6.5 m to either side carries 6.5 m of contact wire,
    // 1.35 kg/m · 9.80665 m/s² · 6.5 m = 86.05 N (the wire's bending, EI 195 N·m², moves a
    // little load between neighbours: 0.2 %); the second and eighth, between a 5.5 m
    // and a 6.5 m interval, carry 6.0 m.
    let w = 1.35 * railfmu::constants::GRAVITY;
    for r in &rows[2..7] {
        assert!((r[3] - 6.5 * w).abs() < 0.002 * 6.5 * w, "{r:?}");
    }
    for r in [&rows[1], &rows[7]] {
        assert!((r[3] - 6.0 * w).abs() < 0.01 * 6.0 * w, "{r:?}");
    }
    // Symmetric about mid-span; every dropper at its design height (no pre-sag).
    for k in 0..9 {
        assert!((rows[k][3] - rows[8 - k][3]).abs() < 0.01, "dropper {k}");
        assert!((rows[k][4] - 5.3).abs() < 1e-6);
        // Unstretched length = the wires' distance less the stretch F/k (k = 100 kN/m, a
        // stretch of about 0.86 mm). The height difference stands for the distance to
        // 11 µm, more than the printed digits' 1.5 µm: the dropper's end nodes are also
        // 2 to 4 mm apart along the track (the wires' axial displacements differ), which
        // adds dx²/2dz (0 mid-span). 20 µm is 2 % of the stretch.
        assert!((rows[k][2] - (rows[k][5] - rows[k][4] - rows[k][3] / 1e5)).abs() < 2e-5, "{:?}", rows[k]);
    }
}

#[test]
fn presag_and_bad_input() {
    // With 55 mm pre-sag the middle dropper holds the wire 55 mm lower.
    let (ok, out, err) = run(&["catenary", "--presag", "0.055"]);
    assert!(ok, "{err}");
    let rows = span_rows(&out, 5.0);
    assert!((rows[4][4] - (5.3 - 0.055)).abs() < 1e-6, "{:?}", rows[4]);
    let (ok, _, err) = run(&["catenary", "--preset", "EN50318"]);
    assert!(!ok && err.contains("unknown preset"), "{err}");
    let (ok, _, err) = run(&["catenary", "--spans", "0"]);
    assert!(!ok && err.contains("--spans"), "{err}");
}

/// A line file of spans of different lengths: the form finding meets the design
/// heights in every span, and the supports are reported with their stagger.
#[test]
fn a_line_file_of_different_spans() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/catenary/lines/EN50318-2002.json")).unwrap();
    let spans = r#""spans": [
    {"length": 60.0, "droppers": [5.0, 17.0, 30.0, 43.0, 55.0], "presag": 0.0},
    {"length": 45.0, "droppers": [4.0, 12.5, 22.5, 32.5, 41.0], "presag": 0.03},
    {"length": 60.0, "droppers": [5.0, 17.0, 30.0, 43.0, 55.0], "presag": 0.0}
  ],"#;
    let start = text.find("\"spans\"").unwrap();
    let end = text.find("\"droppers\": {").unwrap();
    let supports = r#""supports": [{"encumbrance": 1.2, "stagger": 0.3}, {"encumbrance": 1.1, "stagger": -0.3, "count": 2}, {"encumbrance": 1.2, "stagger": 0.3}],
  "#;
    let line = format!("{}{spans}\n  {supports}{}", &text[..start], &text[end..]).replace("\"evaluated_spans\": [5, 6]", "\"evaluated_spans\": [1, 3]");
    let path = std::env::temp_dir().join(format!("railfmu-cli-line-{}.json", std::process::id()));
    std::fs::write(&path, line).unwrap();
    let (ok, out, err) = run(&["catenary", path.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.starts_with("# EN50318-2002: 3 spans of 60, 45, 60 m, 15 droppers"), "{out}");
    assert!(out.contains("# support 2: x 60 m, encumbrance 1.1 m, stagger -0.3 m"), "{out}");
    let middle = span_rows(&out, 2.0);
    assert_eq!(middle.iter().map(|r| r[0]).collect::<Vec<_>>(), vec![64.0, 72.5, 82.5, 92.5, 101.0]);
    // Pre-sag 30 mm mid-way between the outer droppers (82.5 m).
    assert!((middle[2][4] - (5.3 - 0.03)).abs() < 1e-6, "{:?}", middle[2]);
    let (ok, out, err) = run(&["catenary", path.to_str().unwrap(), "--elasticity", "--span", "2"]);
    assert!(ok, "{err}");
    assert!(out.contains("elasticity of span 2 (60 m to 105 m)"), "{out}");
    assert_eq!(out.lines().filter(|l| !l.starts_with('#')).count(), 1 + 91);
    std::fs::write(&path, "{\"name\": \"broken\", \"spans\": [}").unwrap();
    let (ok, _, err) = run(&["catenary", path.to_str().unwrap()]);
    assert!(!ok && err.contains(path.to_str().unwrap()) && err.contains("line 1"), "{err}");
    let (ok, _, err) = run(&["catenary", path.to_str().unwrap(), "--preset", "EN50318-2002"]);
    assert!(!ok && err.contains("not both"), "{err}");
    std::fs::remove_file(&path).unwrap();
}
