//! Cost of one derivative evaluation of the single wheelset, S1002/UIC60 CCF table,
//! Polach, on a canted 1200 m curve: dynamics::wheelset against the engine's
//! configuration of it (multibody::single_wheelset), the port's performance check.
//! Median of 5 runs of N evaluations at states along a lateral sweep.
//! `cargo bench --bench wheelset_engine [-- old|engine [N]]`; instruction counts:
//! `valgrind --tool=callgrind target/release/deps/wheelset_engine-* engine 4000`
//! less the same with N = 0 (the contact table's build), over N.
use railfmu::contact::hertz::Material;
use railfmu::contact::Setup;
use railfmu::creep::Law;
use railfmu::dynamics::wheelset::{self as ws, ContactModel, CreepModel, Params, ProfileContact, State, Wheelset};
use railfmu::multibody::single_wheelset::{inputs, vehicle, Layout};
use railfmu::track::{Track, TrackLocal};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let n: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(20000);
    let kinds: Vec<&str> = match args.first() {
        Some(w) => vec![w.as_str()],
        None => vec!["old", "engine"],
    };
    let steel = Material { young: 2.1e11, poisson: 0.28 };
    let pc = ProfileContact::build(railfmu::profile::builtin("S1002").unwrap(), &railfmu::profile::builtin("UIC60").unwrap(), Setup::default(), 0.012, steel)
        .unwrap();
    let p = Params {
        contact: ContactModel::for_profiles("CCF", pc).unwrap(),
        mass: 1813.0,
        ixx: 1120.0,
        iyy: 112.0,
        izz: 1120.0,
        frame_load: 91_307.0,
        kx: 8e5,
        ky: 3e5,
        cx: 2e3,
        cy: 4e3,
        semi_spacing: 1.0,
        creep: CreepModel::new(Law::parse("polach").unwrap(), steel.shear_modulus(), 0.28, None),
        mu: 0.36,
        track: Track::Uniform(TrackLocal::uniform(1.0 / 1200.0, 0.1, 1.5)),
        irregularities: None,
        rail_distance: 1.5,
        gravity: 9.81,
    };
    let u = ws::Inputs { speed: 30.0, torque: 0.0, alignment: 0.0 };
    let v = vehicle(&p).unwrap();
    let layout = Layout::of(&v);
    let vi = inputs(&u);
    let old = Wheelset::new(&p, u);
    // ÿ in the engine's state, for the checksum.
    let layout_vy = v.n_free();
    for which in kinds {
        let mut runs = vec![];
        let mut acc = 0.0;
        for _ in 0..5 {
            let t = std::time::Instant::now();
            for i in 0..n {
                let mut x = State::zeros();
                x[ws::Y] = 3e-3 * ((i as f64) * 0.001).sin();
                x[ws::VY] = 0.01;
                x[ws::YAW] = 1e-3;
                x[ws::OMEGA] = 30.0 / 0.46;
                x[ws::S] = 10.0 + i as f64 * 1e-3;
                if which == "old" {
                    acc += old.evaluate(&x).unwrap().0[ws::VY];
                } else {
                    let xe = layout.engine(&x);
                    acc += v.evaluate(&xe, &vi).unwrap().dx[layout_vy];
                }
            }
            runs.push(t.elapsed().as_secs_f64() * 1e6 / n.max(1) as f64);
        }
        runs.sort_by(f64::total_cmp);
        println!("{which}: {n} evaluations, {:.2} µs each (median of 5; checksum {acc:.3})", runs[2]);
    }
}
