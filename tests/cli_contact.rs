//! The command-line wheel/rail contact preprocessor: `railfmu contact` and
//! `railfmu conicity`.

use std::process::Command;

fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_railfmu")).args(args).output().expect("runs");
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

const STANDARD: [&str; 14] = [
    "--wheel",
    "S1002",
    "--rail",
    "UIC60",
    "--inclination",
    "0.025",
    "--gauge",
    "1.435",
    "--gauge-height",
    "0.014",
    "--flange-back",
    "1.360",
    "--radius",
    "0.46",
];

fn table(out: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = out.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("railfmu-cli-contact-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn contact_geometry_of_s1002_on_uic60() {
    let mut args = vec!["contact"];
    args.extend(STANDARD);
    args.extend(["--y", "-0.012:0.012:0.0005"]);
    let (ok, out, err) = run(&args);
    assert!(ok, "{err}");
    let (header, rows) = table(&out);
    assert_eq!(header.join(","), "y,roll,left_r,right_r,dr,left_angle,right_angle,left_ywheel,right_ywheel,left_yrail,right_yrail,left_points,right_points");
    assert_eq!(rows.len(), 49);
    for (row, mirror) in rows.iter().zip(rows.iter().rev()) {
        // y positive to the left: the left wheel rolls on the larger radius; Δr = r_L − r_R
        // is odd in y, the roll too, and the sides swap.
        assert!((row[4] - (row[2] - row[3])).abs() < 1e-15);
        assert!((row[4] + mirror[4]).abs() < 1e-8, "Δr({}) = {}, Δr({}) = {}", row[0], row[4], mirror[0], mirror[4]);
        assert!((row[1] + mirror[1]).abs() < 1e-8);
        assert!((row[5] - mirror[6]).abs() < 1e-6 && (row[7] - mirror[8]).abs() < 1e-6);
        assert!(row[0] <= 0.0 || row[4] > 0.0);
    }
    // The flange closes in for y > 0 on the left wheel: at 10 mm it touches the flange
    // (contact angle above 40°, the wheel point on the flange, beyond −30 mm).
    let at = |y: f64| rows.iter().find(|r| (r[0] - y).abs() < 1e-9).unwrap();
    assert!(at(0.010)[5] > 0.7 && at(0.010)[7] < -0.030, "{:?}", at(0.010));
    assert!(at(0.0)[5].abs() < 0.1, "tread contact when centred");
    // Unequal wheels shift Δr by the radius difference at the centre.
    let mut args = vec!["contact"];
    args.extend(STANDARD);
    args.extend(["--radius-left", "0.461", "--radius-right", "0.459", "--y", "0"]);
    let (ok, out, err) = run(&args);
    assert!(ok, "{err}");
    let (_, rows) = table(&out);
    // The larger wheel also rolls the wheelset, which moves both contacts on the treads.
    assert!(rows[0][4] > 0.0015 && rows[0][4] < 0.0035, "Δr(0) = {}", rows[0][4]);
}

#[test]
fn loaded_free_rolling_wheelset_carries_its_load() {
    let mut args = vec!["contact"];
    args.extend(STANDARD);
    args.extend(["--y", "-0.004:0.004:0.002", "--load", "50000", "--speed", "30", "--mu", "0.3", "--creep", "polach", "--yaw-per-y", "0"]);
    let (ok, out, err) = run(&args);
    assert!(ok, "{err}");
    let (header, rows) = table(&out);
    assert_eq!(
        header[13..].join(","),
        "left_N,left_Fx,left_Fs,right_N,right_Fx,right_Fs,left_a,left_b,right_a,right_b,\
         left_Y,left_Q,right_Y,right_Q,left_angle_loaded,right_angle_loaded,left_points_loaded,right_points_loaded,\
         left_ywheel_loaded,right_ywheel_loaded"
    );
    for r in &rows {
        // Each wheel carries the 50 kN load with its normal and creep forces together,
        // Q = N cos δ + s Fs sin δ (s = +1 left, −1 right), δ of the loaded contact.
        for (n, fs, q, angle, points, s) in [(r[13], r[15], r[24], r[27], r[29], 1.0), (r[16], r[18], r[26], r[28], r[30], -1.0)] {
            assert!((q - 50e3).abs() < 1e-6 * 50e3, "Q = {q}");
            if points == 1.0 {
                let carried = n * angle.cos() + s * fs * angle.sin();
                assert!((carried - q).abs() < 1e-6 * q, "N cos δ + s Fs sin δ = {carried}, Q = {q}");
            }
        }
        // Free rolling: the longitudinal creep forces balance about the axle (their
        // arms differ from the radii by the roll, e·φ ≈ 0.1 mm). On the larger radius
        // the wheel's contact point slips backwards (Ωr_L > V), so the rail pushes it
        // forwards: Fx > 0 on the left for y > 0, the steering yaw moment.
        let moment = r[14] * r[2] + r[17] * r[3];
        assert!(moment.abs() < 1e-3 * r[14].abs() * 0.46 + 5.0, "net moment {moment}");
        if r[0] > 0.0 {
            assert!(r[14] > 0.0 && r[17] < 0.0);
        }
        // Hertz ellipses of a few millimetres.
        assert!(r[19..23].iter().all(|&x| x > 1e-3 && x < 2e-2), "{:?}", &r[19..23]);
    }
}

/// Nadal's limit Y/Q = (tan δ − μ)/(1 + μ tan δ) of a flange at full lateral slip.
fn nadal(angle: f64, mu: f64) -> f64 {
    (angle.tan() - mu) / (1.0 + mu * angle.tan())
}

#[test]
fn flange_at_full_lateral_slip_meets_nadal() {
    // A large angle of attack (ψ = 2–4 mrad per mm, 14–36 mrad) on the flange, the
    // wheels rolling independently so that no longitudinal creep force takes a share
    // of μN: the lateral creep force saturates at μN up the flange, and the load is
    // carried by N cos δ and the creep force's vertical component Fs sin δ together.
    for law in ["fastsim", "she"] {
        for k in ["2", "4"] {
            let mut args = vec!["contact"];
            args.extend(STANDARD);
            args.extend(["--y", "0.007:0.009:0.001", "--load", "50000", "--speed", "30", "--mu", "0.3", "--creep", law]);
            args.extend(["--yaw-per-y", k, "--rolling", "independent"]);
            let (ok, out, err) = run(&args);
            assert!(ok, "{err}");
            let (_, rows) = table(&out);
            assert_eq!(rows.len(), 3);
            for r in &rows {
                let (n, fx, fs, y, q, angle) = (r[13], r[14], r[15], r[23], r[24], r[27]);
                assert!(angle > 0.8, "flange contact: δ = {angle}");
                assert!(fx.abs() < 0.1 * fs, "{law} y = {}: Fx = {fx}, Fs = {fs}", r[0]);
                assert!((fs.hypot(fx) / (0.3 * n) - 1.0).abs() < 0.02, "{law}: saturated, |F| = {} vs μN = {}", fs.hypot(fx), 0.3 * n);
                // The vertical force of each wheel is the prescribed load.
                assert!((q - 50e3).abs() < 1e-3 * 50e3, "Q = {q}");
                assert!((r[26] - 50e3).abs() < 1e-3 * 50e3, "right Q = {}", r[26]);
                // The rail pushes the flanging left wheel to the right: Y < 0.
                let ratio = -y / q;
                let expected = nadal(angle, 0.3);
                assert!((ratio / expected - 1.0).abs() < 0.02, "{law} k = {k} y = {}: Y/Q = {ratio}, Nadal {expected}", r[0]);
                // N cos δ alone would have to carry all of Q: the creep force's share.
                assert!(n * angle.cos() < 0.8 * q, "N cos δ = {}", n * angle.cos());
            }
        }
    }
}

#[test]
fn conicity_from_profiles_equals_conicity_from_their_dr_table() {
    let mut args = vec!["contact"];
    args.extend(STANDARD);
    args.extend(["--y", "-0.012:0.012:0.00005"]);
    let (ok, out, err) = run(&args);
    assert!(ok, "{err}");
    let (_, rows) = table(&out);
    let file = temp("dr.csv");
    let mut csv = String::from("# S1002/UIC60 1:40, 1435/1360\ny_mm,dr_mm\n");
    for r in &rows {
        csv += &format!("{},{}\n", r[0] * 1e3, r[4] * 1e3);
    }
    std::fs::write(&file, csv).unwrap();
    let mut args = vec!["conicity"];
    args.extend(STANDARD);
    args.extend(["--amplitude", "0.001:0.010:0.001"]);
    let (ok, from_profiles, err) = run(&args);
    assert!(ok, "{err}");
    let (ok, from_table, err) = run(&["conicity", "--dr-table", file.to_str().unwrap(), "--amplitude", "0.001:0.010:0.001"]);
    assert!(ok, "{err}");
    let (h, a) = table(&from_profiles);
    let (_, b) = table(&from_table);
    assert_eq!(h.join(","), "amplitude,conicity");
    assert_eq!(a.len(), 10);
    for (x, y) in a.iter().zip(&b) {
        assert!((x[1] - y[1]).abs() < 2e-3 * x[1], "at {} m: {} vs {}", x[0], x[1], y[1]);
    }
    // New S1002 on UIC60 1:40 at standard gauge: moderate conicity at 3 mm, rising
    // steeply once the flange comes in.
    let at = |amp: f64| a.iter().find(|r| (r[0] - amp).abs() < 1e-9).unwrap()[1];
    assert!(at(0.003) > 0.1 && at(0.003) < 0.3, "{}", at(0.003));
    assert!(at(0.008) > 2.0 * at(0.003));
}

#[test]
fn conicity_of_the_en15302_tables_at_every_benchmark_amplitude() {
    // The off-centre cases E5–E7 (wheels of 920 and 918 mm) oscillate onto the left
    // flange at 6 mm, past the end of their tables.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/reference/en15302");
    if !dir.join("dr_E5.csv").is_file() {
        eprintln!("note: ../shared/reference/en15302 is absent, skipped");
        return;
    }
    for case in 1..=9 {
        let file = dir.join(format!("dr_E{case}.csv"));
        let (ok, out, err) = run(&["conicity", "--dr-table", file.to_str().unwrap(), "--amplitude", "0.001:0.006:0.001"]);
        assert!(ok, "{err}");
        let (_, rows) = table(&out);
        assert_eq!(rows.len(), 6, "E{case}: {out}");
        assert!(rows.iter().all(|r| r[1] >= 0.0 && r[1] < 1.0), "E{case}: {out}");
    }
    // A table cut off on a tread is not continued: the row names the end it leaves.
    let file = temp("cut.csv");
    let csv: String = (-30..=30).map(|i| format!("{},{}\n", 0.1 * i as f64, 0.6 * (0.1 * i as f64 + 1.0))).collect();
    std::fs::write(&file, format!("y_mm,dr_mm\n{csv}")).unwrap();
    let (ok, out, err) = run(&["conicity", "--dr-table", file.to_str().unwrap(), "--amplitude", "0.002"]);
    assert!(ok, "{err}");
    assert!(out.contains("beyond y = -3.000 mm"), "{out}");
}

#[test]
fn bad_input_is_named() {
    let (ok, _, err) = run(&["contact", "--wheel", "/nonexistent/wheel.prw"]);
    assert!(!ok && err.contains("wheel.prw"), "{err}");
    let file = temp("garbled.prw");
    std::fs::write(&file, "header.begin\n  type = 1\nheader.end\nspline.begin\n point.begin\n 1.0 abc\n").unwrap();
    let (ok, _, err) = run(&["contact", "--wheel", file.to_str().unwrap()]);
    assert!(!ok && err.contains("garbled.prw"), "{err}");
    let (ok, _, err) = run(&["contact", "--wheel", "UIC60"]);
    assert!(!ok && err.contains("not a Wheel profile"), "{err}");
    let (ok, _, err) = run(&["contact", "--gauge", "1.2"]);
    assert!(!ok && err.contains("gauge"), "{err}");
    let (ok, _, err) = run(&["contact", "--y", "0.01:0.0:0.001"]);
    assert!(!ok && err.contains("--y"), "{err}");
    let (ok, _, err) = run(&["contact", "--load", "50000", "--creep", "magic"]);
    assert!(!ok && err.contains("magic") && err.contains("polach"), "{err}");
    // Far beyond the flange the wheel has climbed past its flange tip: the row says so.
    let (ok, out, err) = run(&["contact", "--y", "0.05"]);
    assert!(ok, "{err}");
    assert!(out.lines().nth(1).unwrap().starts_with("0.05,derailed"), "{out}");
}
