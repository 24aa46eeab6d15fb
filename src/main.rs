//! The railfmu command line: model descriptions and FMU packaging.

use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "\
usage:
  railfmu model-description [--write DIR | --check DIR]
      print (or write/check DIR/<Model>.xml) the modelDescription.xml of every FMU
  railfmu track FILE.csv [--ds 1.0] [--gauge 1.435] [--rail-distance 1.5]
      preprocess a track layout and print its geometry as CSV every ds metres
  railfmu variables MODEL
      print the variable table of MODEL in Markdown (as in the README)
  railfmu package --binary LIB.so --out DIR
      write DIR/<Model>.fmu for every model, with LIB.so as its binary
  railfmu contact [--wheel S1002|FILE] [--rail UIC60|FILE] [--inclination 0.025] [--gauge 1.435]
                  [--gauge-height 0.014] [--flange-back 1.360] [--radius 0.46 | --radius-left R --radius-right R]
                  [--y -0.012:0.012:0.0005] [--load N --speed V --mu MU --creep linear|she|polach|fastsim --yaw-per-y K --rolling axle|independent]
      print the wheel/rail contact geometry (and, with --load, the loaded free-rolling wheelset) as CSV
  railfmu conicity [profile options as for contact | --dr-table FILE.csv] [--amplitude 0.001:0.010:0.001]
      print the EN 15302 equivalent conicity against the amplitude as CSV
  railfmu catenary [LINE.json | --preset EN50318-2002|EN50318-2018-simple] [--presag M] [--element-length M] [--spans N]
                   [--elasticity [--span N]]
      print the static state (form finding) of a line file or a preset: its supports, every dropper's
      length and force as CSV; with --elasticity the static uplift per 100 N every 0.5 m along span N
      (default the first evaluated one) and its non-uniformity factor
  railfmu vehicle FILE.json [--speed 30] [--creep linear|she|polach|fastsim] [--mu 0.36]
                  [--wheel S1002|FILE|conical --rail UIC60|FILE --inclination 0.025 --conicity 0.05]
      print a vehicle's static equilibrium (wheel loads, suspension forces and deflections, body
      heights) and its linearised eigenmodes at the speed (frequency, damping ratio, name) as CSV";

fn arg(args: &[String], flag: &str) -> Option<PathBuf> {
    args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).map(PathBuf::from)
}

fn run(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        Some("model-description") => {
            for info in railfmu::models::all() {
                let xml = railfmu_fmi::xml::model_description(&info);
                if let Some(dir) = arg(args, "--write") {
                    let path = dir.join(format!("{}.xml", info.identifier));
                    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
                    std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
                    eprintln!("wrote {}", path.display());
                } else if let Some(dir) = arg(args, "--check") {
                    let path = dir.join(format!("{}.xml", info.identifier));
                    let old = std::fs::read_to_string(&path).unwrap_or_default();
                    if old != xml {
                        return Err(format!("{} is stale: run `cargo xtask model-description`", path.display()));
                    }
                } else {
                    print!("{xml}");
                }
            }
            Ok(())
        }
        Some("track") => {
            let file = args.get(1).filter(|a| !a.starts_with("--")).ok_or("track needs a layout file")?;
            let number = |flag: &str, default: f64| -> Result<f64, String> {
                match args.iter().position(|a| a == flag) {
                    Some(i) => args.get(i + 1).and_then(|v| v.parse().ok()).ok_or(format!("{flag} needs a number")),
                    None => Ok(default),
                }
            };
            let ds = number("--ds", 1.0)?;
            let gauge = number("--gauge", 1.435)?;
            let rail_distance = number("--rail-distance", 1.5)?;
            if !(ds > 0.0) {
                return Err("--ds must be positive".into());
            }
            let layout = railfmu::track::Layout::read(std::path::Path::new(file))?;
            let end = layout.end();
            let track = railfmu::track::Preprocessor::new(layout, rail_distance, end, ds.min(1.0))?;
            let mut out = String::from("s,x,y,z,yaw,pitch,roll,curvature,superelevation,grade,left_x,left_y,left_z,right_x,right_y,right_z\n");
            let (start, end) = track.range();
            let n = ((end - start) / ds + 1e-9).floor() as usize;
            let mut cursor = railfmu::track::TrackCursor::default();
            for k in 0..=n {
                let p = track.at_with(&mut cursor, start + k as f64 * ds);
                let (l, r) = track.rails(&p, gauge);
                let v = [
                    p.s,
                    p.position.x,
                    p.position.y,
                    p.position.z,
                    p.yaw,
                    p.pitch,
                    p.roll,
                    p.curvature,
                    p.superelevation,
                    p.grade,
                    l.x,
                    l.y,
                    l.z,
                    r.x,
                    r.y,
                    r.z,
                ];
                // `+ 0.0` prints −0 as 0.
                out += &v.iter().map(|x| format!("{}", x + 0.0)).collect::<Vec<_>>().join(",");
                out.push('\n');
            }
            print!("{out}");
            Ok(())
        }
        Some("variables") => {
            let name = args.get(1).ok_or("variables needs a model name")?;
            let info = railfmu::models::all().into_iter().find(|i| i.identifier == name).ok_or_else(|| format!("no model named {name}"))?;
            print!("{}", railfmu::package::variable_table_markdown(&info));
            Ok(())
        }
        Some("package") => {
            let binary = arg(args, "--binary").ok_or("package needs --binary LIB.so")?;
            let out = arg(args, "--out").ok_or("package needs --out DIR")?;
            for info in railfmu::models::all() {
                let path = railfmu::package::write_fmu(&info, &binary, &out)?;
                eprintln!("wrote {}", path.display());
            }
            Ok(())
        }
        Some("contact") => {
            print!("{}", railfmu::cli::contact(&args[1..])?);
            Ok(())
        }
        Some("conicity") => {
            print!("{}", railfmu::cli::conicity(&args[1..])?);
            Ok(())
        }
        Some("vehicle") => {
            let file = args.get(1).filter(|a| !a.starts_with("--")).ok_or("vehicle needs a vehicle file")?;
            print!("{}", vehicle(std::path::Path::new(file), &args[2..])?);
            Ok(())
        }
        Some("catenary") => {
            print!("{}", railfmu::cli::catenary(&args[1..])?);
            Ok(())
        }
        _ => Err(USAGE.into()),
    }
}

/// `railfmu vehicle`: the vehicle file with the contact options of the command line.
fn vehicle(path: &std::path::Path, args: &[String]) -> Result<String, String> {
    use railfmu::multibody::{file::VehicleFile, setup};
    let value = |flag: &str| args.iter().position(|a| a == flag).map(|i| args.get(i + 1).cloned().ok_or(format!("{flag} needs a value")));
    let number = |flag: &str| -> Result<Option<f64>, String> {
        value(flag).transpose()?.map(|v| v.parse::<f64>().ok().filter(|x| x.is_finite()).ok_or(format!("{flag} needs a number, got '{v}'"))).transpose()
    };
    let file = VehicleFile::read(path)?;
    let mut contact = file.contact.clone();
    if let Some(w) = value("--wheel").transpose()? {
        contact.wheel = w;
    }
    if let Some(r) = value("--rail").transpose()? {
        contact.rail = r;
    }
    if let Some(i) = number("--inclination")? {
        contact.inclination = i;
    }
    if let Some(g) = number("--conicity")? {
        contact.conicity = g;
        contact.wheel = "conical".into();
    }
    let mut options = setup::Options { contact: Some(contact), ..setup::Options::default() };
    if let Some(law) = value("--creep").transpose()? {
        options.law = railfmu::creep::Law::parse(&law).map_err(|e| format!("--creep: {e}"))?;
    }
    if let Some(mu) = number("--mu")? {
        options.mu = mu;
    }
    let speed = number("--speed")?.unwrap_or(30.0);
    if !(speed > 0.0) {
        return Err("--speed must be positive".into());
    }
    let base = path.parent().unwrap_or(std::path::Path::new("."));
    let v = setup::build(&file, base, &options)?;
    railfmu::multibody::report::report(&v, speed)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("railfmu: {e}");
            ExitCode::FAILURE
        }
    }
}
