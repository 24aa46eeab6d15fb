//! The wheel/rail contact preprocessor of the command line: `railfmu contact` (the
//! contact geometry functions, optionally with the loaded, freely rolling wheelset)
//! and `railfmu conicity` (EN 15302 equivalent conicity). Each returns its CSV text.

use crate::contact::conicity::{DrFunction, Method};
use crate::contact::hertz::Material;
use crate::contact::quasi_static::{self, Operating, Rolling};
use crate::contact::table;
use crate::contact::{Pose, SearchOptions, Setup, WheelRailPair};
use crate::creep::{Law, Patch};
use crate::profile::{self, Kind, Profile};
use std::fmt::Write;
use std::path::Path;

/// Steel of wheel and rail (E = 210 GPa, ν = 0.28).
pub const STEEL: Material = Material { young: 2.1e11, poisson: 0.28 };

/// The value after `flag`, if present.
fn value<'a>(args: &'a [String], flag: &str) -> Option<&'a str> {
    args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).map(String::as_str)
}

fn number(args: &[String], flag: &str, default: Option<f64>) -> Result<Option<f64>, String> {
    match value(args, flag) {
        Some(v) => v.parse::<f64>().ok().filter(|x| x.is_finite()).map(Some).ok_or(format!("{flag} needs a number, got '{v}'")),
        None if args.iter().any(|a| a == flag) => Err(format!("{flag} needs a number")),
        None => Ok(default),
    }
}

/// A range `start:stop:step` (inclusive of stop within rounding) or a single value.
fn range(text: &str, flag: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<f64> = text
        .split(':')
        .map(|p| p.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<_>>()
        .ok_or(format!("{flag} needs start:stop:step or a number, got '{text}'"))?;
    match parts[..] {
        [x] => Ok(vec![x]),
        [a, b, h] if h > 0.0 && b >= a => {
            let n = ((b - a) / h + 1e-9).floor() as usize;
            if n > 1_000_000 {
                return Err(format!("{flag}: {} values is too many", n + 1));
            }
            Ok((0..=n).map(|i| a + h * i as f64).collect())
        }
        _ => Err(format!("{flag} needs start:stop:step with step > 0 and stop ≥ start, got '{text}'")),
    }
}

/// A built-in profile name or a profile file.
pub fn load_profile(spec: &str, kind: Kind) -> Result<Profile, String> {
    let path = Path::new(spec);
    if path.exists() {
        return Profile::read(path, Some(kind)).map_err(|e| e.to_string());
    }
    match profile::builtin(spec) {
        Ok(p) if p.kind() == kind => Ok(p),
        Ok(p) => Err(format!("'{spec}' is a built-in {:?} profile, not a {kind:?} profile", p.kind())),
        Err(e) => Err(format!("'{spec}' is neither a profile file nor a built-in profile: {e}")),
    }
}

/// The wheel/rail pair of the command-line options.
pub fn pair(args: &[String]) -> Result<WheelRailPair, String> {
    let d = Setup::default();
    let radius = number(args, "--radius", Some(d.radius_left))?.unwrap_or_default();
    let setup = Setup {
        gauge: number(args, "--gauge", Some(d.gauge))?.unwrap_or_default(),
        gauge_height: number(args, "--gauge-height", Some(d.gauge_height))?.unwrap_or_default(),
        flange_back: number(args, "--flange-back", Some(d.flange_back))?.unwrap_or_default(),
        datum_offset: d.datum_offset,
        inclination: number(args, "--inclination", Some(d.inclination))?.unwrap_or_default(),
        radius_left: number(args, "--radius-left", Some(radius))?.unwrap_or_default(),
        radius_right: number(args, "--radius-right", Some(radius))?.unwrap_or_default(),
    };
    let wheel = load_profile(value(args, "--wheel").unwrap_or("S1002"), Kind::Wheel)?;
    let rail = load_profile(value(args, "--rail").unwrap_or("UIC60"), Kind::Rail)?;
    WheelRailPair::symmetric(wheel, &rail, setup).map_err(|e| e.to_string())
}

/// `railfmu contact …`: one CSV row per lateral displacement.
pub fn contact(args: &[String]) -> Result<String, String> {
    let pair = pair(args)?;
    let ys = range(value(args, "--y").unwrap_or("-0.012:0.012:0.0005"), "--y")?;
    let load = number(args, "--load", None)?;
    let options = SearchOptions::default();
    let mut out = String::from("y,roll,left_r,right_r,dr,left_angle,right_angle,left_ywheel,right_ywheel,left_yrail,right_yrail,left_points,right_points");
    let loaded = match load {
        Some(n) => {
            if !(n > 0.0) {
                return Err(format!("--load must be positive, got {n}"));
            }
            let speed = number(args, "--speed", Some(30.0))?.unwrap_or_default();
            let mu = number(args, "--mu", Some(0.3))?.unwrap_or_default();
            if !(speed > 0.0) || !(mu > 0.0) {
                return Err("--speed and --mu must be positive".into());
            }
            let law = Law::parse(value(args, "--creep").unwrap_or("polach")).map_err(|e| e.to_string())?;
            let yaw_per_y = number(args, "--yaw-per-y", Some(0.0))?.unwrap_or_default();
            let rolling = Rolling::parse(value(args, "--rolling").unwrap_or("axle"))?;
            out += ",left_N,left_Fx,left_Fs,right_N,right_Fx,right_Fs,left_a,left_b,right_a,right_b";
            out += ",left_Y,left_Q,right_Y,right_Q,left_angle_loaded,right_angle_loaded,left_points_loaded,right_points_loaded";
            out += ",left_ywheel_loaded,right_ywheel_loaded";
            Some((n, speed, mu, law, yaw_per_y, rolling))
        }
        None => None,
    };
    out.push('\n');
    // Warm starts march outwards from the centre; rows are printed in the order given.
    let mut rows = vec![String::new(); ys.len()];
    let mut order: Vec<usize> = (0..ys.len()).collect();
    order.sort_by(|&i, &j| ys[i].abs().total_cmp(&ys[j].abs()));
    let mut guess: Option<Pose> = None;
    let tips = (table::flange_tip(&pair.left.wheel), table::flange_tip(&pair.right.wheel));
    for i in order {
        let y = ys[i];
        let row = match table::row(&pair, y, guess, &options) {
            None => {
                rows[i] = format!("{y},no contact: a wheel cannot touch its rail at this displacement\n");
                continue;
            }
            Some(r) => r,
        };
        let past = |tip: Option<f64>, wheel_y: f64| tip.is_some_and(|t| wheel_y <= t + table::TIP_MARGIN);
        if past(tips.0, row.left.wheel_y) || past(tips.1, row.right.wheel_y) {
            let side = if past(tips.0, row.left.wheel_y) { "left" } else { "right" };
            rows[i] = format!("{y},derailed: the {side} flange has climbed past its tip\n");
            continue;
        }
        guess = Some(row.pose);
        let (l, r) = (&row.left, &row.right);
        let mut line = format!(
            "{y},{},{},{},{},{},{},{},{},{},{},{},{}",
            row.pose.roll,
            l.radius,
            r.radius,
            l.radius - r.radius,
            l.sin_angle.asin(),
            r.sin_angle.asin(),
            l.wheel_y,
            r.wheel_y,
            l.rail_y,
            r.rail_y,
            row.left_points,
            row.right_points
        );
        if let Some((n, speed, mu, law, yaw_per_y, rolling)) = &loaded {
            let op = Operating { load: *n, speed: *speed, yaw: yaw_per_y * y, wheel: STEEL, rail: STEEL };
            let g = STEEL.shear_modulus();
            let creep = |e: &crate::contact::Ellipse, normal: f64, c: &crate::creep::Creepage| {
                let patch = Patch { a: e.a, b: e.b, normal_force: normal, mu: *mu, shear_modulus: g, poisson: STEEL.poisson, speed: *speed };
                law.forces(&patch, c)
            };
            match quasi_static::solve(&pair, y, &op, *rolling, &options, Some(row.pose), creep) {
                Ok(q) => {
                    let (ml, mr) = (q.left.main().expect("loaded"), q.right.main().expect("loaded"));
                    let (fl, fr) = (q.left.force(), q.right.force());
                    let _ = write!(
                        line,
                        ",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                        q.left.normal(),
                        q.left.fx(),
                        q.left.fy(),
                        q.right.normal(),
                        q.right.fx(),
                        q.right.fy(),
                        ml.ellipse.a,
                        ml.ellipse.b,
                        mr.ellipse.a,
                        mr.ellipse.b,
                        fl.y,
                        fl.z,
                        fr.y,
                        fr.z,
                        ml.point.sin_angle.asin(),
                        mr.point.sin_angle.asin(),
                        q.left.points.len(),
                        q.right.points.len(),
                        ml.point.wheel_y,
                        mr.point.wheel_y
                    );
                }
                Err(e) => {
                    let _ = write!(line, ",no loaded equilibrium: {e}");
                }
            }
        }
        line.push('\n');
        rows[i] = line;
    }
    out.extend(rows);
    Ok(out)
}

/// `railfmu conicity …`: equivalent conicity against amplitude.
pub fn conicity(args: &[String]) -> Result<String, String> {
    let amplitudes = range(value(args, "--amplitude").unwrap_or("0.001:0.010:0.001"), "--amplitude")?;
    let dr = match value(args, "--dr-table") {
        Some(file) => DrFunction::from_csv_file(file).map_err(|e| e.to_string())?,
        None => dr_function(&pair(args)?, 0.012, 5e-5)?,
    };
    let mut out = String::from("amplitude,conicity\n");
    for a in amplitudes {
        match dr.equivalent_conicity(a, Method::Klingel) {
            Ok(c) => {
                let _ = writeln!(out, "{a},{}", c.tan_gamma_e);
            }
            Err(e) => {
                let _ = writeln!(out, "{a},{e}");
            }
        }
    }
    Ok(out)
}

/// Δr(y) = r_L − r_R of the constraint contact over ±`half` at `step`.
pub fn dr_function(pair: &WheelRailPair, half: f64, step: f64) -> Result<DrFunction, String> {
    let t = table::ContactTable::build(pair, -half, half, step, &SearchOptions::default()).map_err(|e| e.to_string())?;
    let y: Vec<f64> = (0..t.rows().len()).map(|i| t.y(i)).collect();
    let dr: Vec<f64> = t.rows().iter().map(|r| r.left.radius - r.right.radius).collect();
    DrFunction::from_samples(&y, &dr).map_err(|e| e.to_string())
}

/// `railfmu catenary [FILE]`: the static state of a line (form finding) from a line
/// file or a preset, one CSV row per dropper: position, span, unstretched length,
/// static force, and the heights of both wires at it; comment lines first with the
/// line's totals and its supports (position, encumbrance, stagger, support forces).
/// With `--elasticity` the CSV is instead the elasticity curve of one span (static
/// uplift per 100 N at 0.5 m intervals), with its range and non-uniformity factor.
pub fn catenary(args: &[String]) -> Result<String, String> {
    use crate::catenary::design::{CatenaryDesign, Preset};
    use crate::catenary::dynamics::{Catenary, Options};
    use crate::catenary::elasticity;
    use crate::catenary::mesh::{dof, Z};
    use crate::constants::GRAVITY;
    // The line file: the first argument that is neither a flag nor a flag's value.
    let flags_with_value = ["--preset", "--presag", "--element-length", "--spans", "--span"];
    let file = args.iter().enumerate().find(|(i, a)| !a.starts_with("--") && (*i == 0 || !flags_with_value.contains(&args[i - 1].as_str()))).map(|(_, a)| a);
    let mut design = match (file, value(args, "--preset")) {
        (Some(_), Some(_)) => return Err("give a line file or --preset, not both".into()),
        (Some(f), None) => CatenaryDesign::read(Path::new(f))?,
        (None, p) => Preset::from_name(p.unwrap_or("EN50318-2002"))?.catenary(),
    };
    if let Some(p) = number(args, "--presag", None)? {
        design.set_presag(p);
    }
    if let Some(e) = number(args, "--element-length", None)? {
        design.element_length = e;
    }
    if let Some(s) = number(args, "--spans", None)? {
        if !(s >= 1.0 && s.fract() == 0.0) {
            return Err(format!("--spans needs a whole number of at least 1, got {s}"));
        }
        design.set_span_count(s as usize)?;
        design.evaluated_spans = 0..design.span_count();
    }
    let cat = Catenary::new(&design, Options::default()).map_err(|e| e.to_string())?;
    let (mesh, q) = (cat.mesh(), &cat.static_state().q);
    let layout = cat.layout().ok_or("the catenary has no layout")?;
    let mut out = String::new();
    if args.iter().any(|a| a == "--elasticity") {
        // Default: the first evaluated span (the first central one).
        let span = match number(args, "--span", None)? {
            Some(s) if s >= 1.0 && s.fract() == 0.0 && s as usize <= design.span_count() => s as usize - 1,
            Some(s) => return Err(format!("--span needs a span number from 1 to {}, got {s}", design.span_count())),
            None => design.evaluated_spans.start,
        };
        let x = design.support_positions();
        let xs = elasticity::stations(x[span], x[span + 1], elasticity::INTERVAL);
        let e = elasticity::uplift_curve(mesh, q, layout.contact, &xs, elasticity::FORCE)?;
        let (lo, hi) = e.range();
        let _ = writeln!(
            out,
            "# {}: elasticity of span {} ({} m to {} m): static uplift under {} N every {} m; {:.2} to {:.2} mm/100 N, mean {:.2} mm/100 N, non-uniformity (e_max - e_min)/(e_max + e_min) = {:.3}",
            design.name,
            span + 1,
            x[span],
            x[span + 1],
            elasticity::FORCE,
            elasticity::INTERVAL,
            lo * 1e5,
            hi * 1e5,
            e.mean() * 1e5,
            e.non_uniformity()
        );
        out.push_str("x,uplift_mm_per_100N\n");
        for (x, u) in e.x.iter().zip(e.per_newton()) {
            let _ = writeln!(out, "{x},{:.4}", u * 1e5);
        }
        return Ok(out);
    }
    let forces = cat.static_dropper_forces();
    // The contact wire, its clamps and the half of each dropper lumped on it.
    let weight = (design.contact_wire.mass_per_length * design.length()
        + mesh.droppers.iter().map(|d| design.clamp_mass_contact + 0.5 * design.dropper_mass_per_length * d.length).sum::<f64>())
        * GRAVITY;
    let lengths: Vec<f64> = design.spans.iter().map(|s| s.length).collect();
    let spans = if lengths.iter().all(|&l| l == lengths[0]) {
        format!("{} spans of {} m", lengths.len(), lengths[0])
    } else {
        format!("{} spans of {} m", lengths.len(), lengths.iter().map(f64::to_string).collect::<Vec<_>>().join(", "))
    };
    let _ = writeln!(
        out,
        "# {}: {spans}, {} droppers carrying {:.1} N of the {:.1} N that the contact wire, its clamps and the droppers' lower halves weigh (the steady arms and the anchors carry the rest)",
        design.name,
        mesh.droppers.len(),
        forces.iter().sum::<f64>(),
        weight
    );
    // Supports: the inner ones carry a steady arm and a messenger support (spring
    // forces in that order, `springs` pairs); the anchors hold both wires fixed.
    let spring_forces = &cat.static_state().spring_forces;
    for (i, (x, s)) in design.support_positions().iter().zip(&design.supports).enumerate() {
        // Inner support i is the (i − 1)-th steady arm and messenger support.
        let forces = match i.checked_sub(1).filter(|&k| k < layout.steady_arms.len()) {
            Some(k) => {
                format!("steady arm {:.1} N, messenger support {:.1} N", spring_forces[layout.steady_arms[k]], spring_forces[layout.messenger_supports[k]])
            }
            None => "anchor".into(),
        };
        let _ = writeln!(
            out,
            "# support {}: x {x} m, encumbrance {} m, stagger {:+} m, contact wire {:.4} m, messenger {:.4} m, {forces}",
            i + 1,
            s.encumbrance,
            s.stagger,
            q[dof(layout.support_contact_nodes[i], Z)],
            q[dof(layout.support_messenger_nodes[i], Z)]
        );
    }
    out.push_str("x,span,length,force,contact_wire_z,messenger_z\n");
    for (i, d) in mesh.droppers.iter().enumerate() {
        let span = design.span_at(d.x).map_or(0, |(k, _)| k + 1);
        let _ = writeln!(out, "{},{},{:.6},{:.3},{:.6},{:.6}", d.x, span, d.length, forces[i], q[dof(d.contact, Z)], q[dof(d.messenger, Z)]);
    }
    Ok(out)
}
