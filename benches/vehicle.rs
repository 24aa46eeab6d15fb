//! Step throughput of the RailVehicle model, driven through its `Model` interface as
//! the FMI layer drives it (no dlopen, no Python): initialize, then `do_step` with a
//! communication step of 1 ms and the outputs updated after each, as a master reads
//! them. `RAILFMU_BENCH_SECONDS` (default 5) simulated seconds per scenario;
//! `RAILFMU_BENCH_FILTER` runs only the scenarios whose label contains it;
//! `RAILFMU_BENCH_METHOD` (BDF2, TR-BDF2) sets `solver.method` in every scenario.
//!
//! ```text
//! cargo bench --bench vehicle
//! ```

use railfmu::models::RailVehicle;
use railfmu_fmi::{Context, Model, StepOutcome, Value, Values};
use std::time::Instant;

fn run(label: &str, settings: &[(&str, Value)], seconds: f64, step: f64) {
    if let Ok(f) = std::env::var("RAILFMU_BENCH_FILTER") {
        if !label.contains(&f) {
            return;
        }
    }
    let info = RailVehicle::info();
    let mut values = Values::from_start(&info.variables);
    let method = std::env::var("RAILFMU_BENCH_METHOD").ok().map(|m| ("solver.method", Value::String(m)));
    for (name, v) in settings.iter().chain(method.as_ref()) {
        let var = info.variables.iter().find(|x| x.name == *name).unwrap_or_else(|| panic!("no variable {name}"));
        values.put(var.value_reference, v.clone());
    }
    let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/models/resources/RailVehicle");
    // The shipped track files live beside the Wheelset's; the bench uses uniform tracks.
    let ctx = Context { resources, tolerance: None, start_time: 0.0, stop_time: Some(seconds) };
    let mut model = RailVehicle::new();
    let t0 = Instant::now();
    if let Err(e) = model.initialize(&ctx, &mut values) {
        println!("{label:<44} ERROR: {e}");
        return;
    }
    let init = t0.elapsed().as_secs_f64();
    let y = info.variables.iter().find(|x| x.name == "wheelset[1].y").unwrap().value_reference;
    let n = (seconds / step).round() as usize;
    let t1 = Instant::now();
    let mut max_y: f64 = 0.0;
    let mut t = 0.0;
    for _ in 0..n {
        if let StepOutcome::Discard { reason, .. } = model.do_step(&ctx, &values, t, step) {
            println!("{label:<44} DISCARD at {t:.3} s: {reason}");
            return;
        }
        t += step;
        model.update_outputs(&mut values);
        max_y = max_y.max(values.real(y).abs());
    }
    let wall = t1.elapsed().as_secs_f64();
    let work = model.solver_statistics().map_or(String::new(), |s| {
        format!(
            "  per step: {:.2} evaluations, {:.2} internal steps, {} rejected, {} Jacobians",
            s.evaluations as f64 / n as f64,
            s.steps as f64 / n as f64,
            s.rejected,
            s.jacobians
        )
    });
    println!(
        "{label:<44} {seconds:>6.1} s  wall {wall:>7.3} s  RTF {:>7.1}  {:>7.1} µs/step  init {:>6.0} ms  max |y1| {:.3} mm{work}",
        seconds / wall,
        wall / n as f64 * 1e6,
        init * 1e3,
        max_y * 1e3
    );
}

/// The cost of one evaluation of the vehicle's equations (the integrator's unit of work).
fn evaluation_cost() {
    use railfmu::multibody::{file::VehicleFile, setup, Inputs};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/models/resources/RailVehicle/vehicles/manchester.json");
    let file = VehicleFile::read(&path).expect("the shipped vehicle");
    let options = setup::Options { law: railfmu::creep::Law::parse("polach").expect("a law"), ..setup::Options::default() };
    let v = setup::build(&file, path.parent().expect("a folder"), &options).expect("builds");
    let mut x = v.nominal_state(0.0, 30.0);
    for k in 0..v.n_free() {
        x[k] += 1e-4 * (k as f64).sin();
    }
    let inputs = Inputs::rolling(30.0, v.wheelsets.len());
    let n: usize = std::env::var("RAILFMU_BENCH_EVALUATIONS").ok().and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(v.evaluate(std::hint::black_box(&x), &inputs).expect("evaluates"));
    }
    println!("one evaluation of the Manchester vehicle's equations (Polach): {:.2} µs ({} states)", t.elapsed().as_secs_f64() / n as f64 * 1e6, x.len());
}

/// Resident memory of this process [kB].
fn rss_kb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|t| t.lines().find(|l| l.starts_with("VmRSS:")).and_then(|l| l.split_whitespace().nth(1)?.parse().ok()))
        .unwrap_or(f64::NAN)
}

/// Memory per initialized instance and the size of its state.
fn memory() {
    let info = RailVehicle::info();
    let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/models/resources/RailVehicle");
    let ctx = Context { resources, tolerance: None, start_time: 0.0, stop_time: None };
    let before = rss_kb();
    let mut kept = vec![];
    let n = 10;
    let mut state = 0;
    for _ in 0..n {
        let mut values = Values::from_start(&info.variables);
        let mut m = RailVehicle::new();
        m.initialize(&ctx, &mut values).expect("initializes");
        for k in 0..200 {
            let _ = m.do_step(&ctx, &values, k as f64 * 1e-3, 1e-3);
        }
        let mut w = railfmu_fmi::StateWriter::new();
        m.write_state(&mut w);
        state = w.into_inner().len();
        kept.push((m, values));
    }
    let after = rss_kb();
    println!(
        "memory: {:.1} MB per instance (VmRSS over {n} instances, each after 0.2 s at 1 ms); model state {:.1} kB",
        (after - before) / n as f64 / 1024.0,
        state as f64 / 1024.0
    );
}

fn main() {
    // A filtered run profiles its scenarios alone.
    let filter = std::env::var("RAILFMU_BENCH_FILTER").ok();
    if filter.is_none() {
        memory();
    }
    if filter.as_deref().is_none_or(|f| "evaluation".contains(f)) {
        evaluation_cost();
    }
    let seconds: f64 = std::env::var("RAILFMU_BENCH_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(5.0);
    println!("RailVehicle step benchmark (Model interface, 1 ms communication steps, single thread)");
    let s = |x: &str| Value::String(x.into());
    run("Manchester, S1002/UIC60 CCF, Polach, 30 m/s", &[], seconds, 1e-3);
    run("  init.y = 3 mm", &[("init.y", Value::Real(0.003))], seconds, 1e-3);
    run("  linear creep, init.y = 3 mm", &[("init.y", Value::Real(0.003)), ("creep.law", s("linear"))], seconds, 1e-3);
    run("  FASTSIM, init.y = 3 mm", &[("init.y", Value::Real(0.003)), ("creep.law", s("fastsim"))], seconds, 1e-3);
    run(
        "  R = 1200 m, h = 150 mm, 40 m/s",
        &[("track.radius", Value::Real(1200.0)), ("track.superelevation", Value::Real(0.15)), ("speed", Value::Real(40.0))],
        seconds,
        1e-3,
    );
    run("  ECF, init.y = 3 mm", &[("init.y", Value::Real(0.003)), ("contact.formulation", s("ECF"))], seconds, 1e-3);
    run("  ECF-online, init.y = 3 mm", &[("init.y", Value::Real(0.003)), ("contact.formulation", s("ECF-online"))], seconds, 1e-3);
    run("  augmented, undisturbed", &[("formulation", s("augmented"))], seconds, 1e-3);
    run("  augmented, init.y = 3 mm", &[("init.y", Value::Real(0.003)), ("formulation", s("augmented"))], seconds, 1e-3);
    run("  ERRI-low irregularities", &[("track.irregularities", s("ERRI-low:seed=5:runin=0"))], seconds, 1e-3);
    run("  FRA4 irregularities, 50 m run-in", &[("track.irregularities", s("FRA4:seed=1"))], seconds, 1e-3);
    run("  augmented, ERRI-low irregularities", &[("track.irregularities", s("ERRI-low:seed=5:runin=0")), ("formulation", s("augmented"))], seconds, 1e-3);
    run("two-axle wagon, init.y = 3 mm", &[("vehicle.file", s("vehicles/two_axle_wagon.json")), ("init.y", Value::Real(0.003))], seconds, 1e-3);
}
