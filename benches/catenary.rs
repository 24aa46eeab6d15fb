//! Benchmark of the catenary: the EN 50318:2002 reference model with its two-mass
//! pantograph at 300 km/h from the start to the end of the line (target: at least 10
//! times faster than real time on one core, under 200 MB), with the EN 50318
//! statistics of the 20 Hz filtered contact force over the evaluation section.
//!
//! `cargo bench --bench catenary [-- STEP_S ELEMENT_M]` (defaults: 2 ms and 1.0 m,
//! the FMU's, which changes the contact-force standard deviation by 0.2 % from 1 ms
//! and 0.5 m); `RAILFMU_BENCH_REPEATS` runs (default 3) per configuration;
//! every configuration is timed with linearised and exact (nonlinear) wires
//! (`CATENARY_WIRES=linear` or `nonlinear` for one of them, `none` to time the FMU alone). `CATENARY_PRESAG=0.055`
//! overrides the preset's pre-sag [m], `CATENARY_KMH=250,300` adds speeds before the
//! timed one (the last).
//!
//! Then the `PantographCatenary` FMU itself, driven through its `Model` interface as
//! the FMI layer drives it (`do_step` and the outputs after each, no dlopen, no
//! Python), default preset at 300 km/h over the whole line, at the communication
//! steps of `CATENARY_FMU_STEPS` (default `0.002,0.001`: a multiple of `solver.step`
//! and one that takes 1 ms substeps); target: at least 10 times faster than real time
//! at 1 ms. `CATENARY_FMU_PANTOGRAPHS` (default `1,2`) the numbers of pantographs,
//! 200 m apart (target with two: 8×). `CATENARY_FMU_STEPS=none` skips it.

use railfmu::catenary::design::Preset;
use railfmu::catenary::dynamics::{Catenary, ContactLoad, Options};
use railfmu::catenary::pantograph::{Formulation, Pantograph};
use railfmu::catenary::statistics::ContactStatistics;
use railfmu::models::PantographCatenary;
use railfmu_fmi::{Context, Model, StepOutcome, Values};
use std::time::Instant;

fn rss_kb(field: &str) -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines().find(|l| l.starts_with(field)).and_then(|l| l.split_whitespace().nth(1)).and_then(|v| v.parse().ok()).unwrap_or(0)
}

/// CPU time of this thread [s] (the machine may be shared: wall time alone would
/// count the other processes' time slices).
fn cpu_s() -> f64 {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").unwrap_or_default();
    s.split_whitespace().next().and_then(|v| v.parse::<f64>().ok()).map_or(f64::NAN, |ns| ns * 1e-9)
}

/// One run; returns the real-time factor on CPU time.
fn run(step: f64, element: Option<f64>, nonlinear: bool, speed: f64) -> f64 {
    let preset = Preset::En50318_2002;
    let mut design = preset.catenary();
    if let Some(e) = element {
        design.element_length = e;
    }
    if let Some(p) = std::env::var("CATENARY_PRESAG").ok().and_then(|v| v.parse().ok()) {
        design.set_presag(p);
    }
    let pan_design = preset.pantograph();
    let t0 = Instant::now();
    let mut cat = Catenary::new(&design, Options { step, nonlinear, ..Options::default() }).unwrap();
    let build = t0.elapsed().as_secs_f64();
    let uplift = pan_design.uplift(speed);
    let mut pan = Pantograph::new(&pan_design, uplift, cat.integrator(), step);
    let k_c = 50_000.0;
    let (start, end) = cat.extent();
    // Head datum: at rest on the static wire at the start, penetrated by U/k_c.
    let datum = cat.contact_wire_height(start).unwrap() + uplift / k_c;
    pan.equilibrate_accelerations(uplift, uplift);
    let mut stats = ContactStatistics::new(step, design.evaluation_section()).unwrap();
    let supports_in_section: Vec<usize> = {
        let (a, b) = design.evaluation_section();
        design.support_positions().iter().enumerate().filter(|(_, &x)| x >= a && x <= b).map(|(i, _)| i).collect()
    };
    let t1 = Instant::now();
    let c1 = cpu_s();
    let mut steps = 0usize;
    let mut iterations = 0usize;
    loop {
        let x = start + speed * (cat.time() + step);
        if x > end {
            break;
        }
        let pred = pan.predict(uplift, (0.0, 0.0));
        let out = cat
            .step(&ContactLoad::Head {
                x,
                head_free: datum + pred.head_free(),
                head_compliance: pred.head_compliance(),
                formulation: Formulation::Elastic,
                stiffness: k_c,
            })
            .unwrap();
        pan.advance(&pred, out.force);
        stats.push(x, out.force, !out.in_contact);
        let su = cat.support_uplift();
        for &i in &supports_in_section {
            stats.push_support_uplift(su[i]);
        }
        steps += 1;
        iterations += out.iterations;
    }
    let wall = t1.elapsed().as_secs_f64();
    let cpu = cpu_s() - c1;
    let simulated = cat.time();
    let s = stats.summary();
    println!(
        "step {:.2} ms, element {:.2} m, {} wires, {} dofs: build {build:.2} s, run {wall:.2} s for {simulated:.2} s simulated \
         ({:.1}× real time; CPU {cpu:.2} s, {:.1}× real time, {:.1} µs/step; {:.2} iterations/step), peak RSS {} MB",
        step * 1e3,
        design.element_length,
        if nonlinear { "nonlinear" } else { "linearised" },
        cat.mesh().ndof(),
        simulated / wall,
        simulated / cpu,
        cpu / steps as f64 * 1e6,
        iterations as f64 / steps as f64,
        rss_kb("VmHWM:") / 1024
    );
    println!(
        "    {:.0} km/h: mean {:.1} N, std {:.1} N, max {:.1} N, min {:.1} N, stat max {:.1} N, stat min {:.1} N, loss {:.2} %, support uplift {:.1} mm",
        speed * 3.6,
        s.mean,
        s.std,
        s.max,
        s.min,
        s.stat_max,
        s.stat_min,
        s.loss_percent,
        s.support_uplift_max * 1e3
    );
    simulated / cpu
}

/// The FMU at communication step `h` [s] from the first support to 5 m before the
/// end of the line at `kmh` with `pantographs` pantographs 200 m apart (the first
/// then starts at the trailing one's offset); returns the real-time factor on CPU
/// time.
fn fmu_run(h: f64, kmh: f64, pantographs: usize) -> f64 {
    let info = PantographCatenary::info();
    let vr = |name: &str| info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).value_reference;
    let mut values = Values::from_start(&info.variables);
    values.put(vr("speed"), railfmu_fmi::Value::Real(kmh / 3.6));
    values.put(vr("pantograph.count"), railfmu_fmi::Value::Integer(pantographs as i32));
    let start = 200.0 * (pantographs - 1) as f64;
    for k in 2..=pantographs {
        values.put(vr(&format!("pantograph[{k}].offset")), railfmu_fmi::Value::Real(200.0 * (k - 1) as f64));
    }
    values.put(vr("pantograph.start_position"), railfmu_fmi::Value::Real(start));
    let ctx = Context { resources: ".".into(), tolerance: None, start_time: 0.0, stop_time: None };
    let mut model = PantographCatenary::new();
    let t0 = Instant::now();
    model.initialize(&ctx, &mut values).unwrap();
    let build = t0.elapsed().as_secs_f64();
    let length = match values.get(vr("catenary.length")) {
        Some(railfmu_fmi::Value::Real(l)) => *l,
        other => panic!("catenary.length: {other:?}"),
    };
    let steps = ((length - 5.0 - start) / (kmh / 3.6) / h).floor() as usize;
    let c1 = cpu_s();
    let mut t = 0.0;
    for _ in 0..steps {
        let outcome = model.do_step(&ctx, &values, t, h);
        assert_eq!(outcome, StepOutcome::Completed, "at t = {t} s");
        model.update_outputs(&mut values);
        t += h;
    }
    let cpu = cpu_s() - c1;
    let stat = |name: &str| match values.get(vr(name)) {
        Some(railfmu_fmi::Value::Real(x)) => *x,
        _ => f64::NAN,
    };
    println!(
        "FMU, {pantographs} pantograph(s), communication step {:.2} ms, {kmh:.0} km/h: initialisation {build:.2} s, CPU {cpu:.2} s for {t:.2} s simulated ({:.1}× real time, {:.1} µs per step); mean {:.2} N, std {:.2} N, max {:.2} N, min {:.2} N",
        h * 1e3,
        t / cpu,
        cpu / steps as f64 * 1e6,
        stat("stats.mean"),
        stat("stats.std"),
        stat("stats.max"),
        stat("stats.min"),
    );
    t / cpu
}

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let step = args.first().copied().unwrap_or(2e-3);
    let element = Some(args.get(1).copied().unwrap_or(1.0));
    let modes: &[bool] = match std::env::var("CATENARY_WIRES").as_deref() {
        Ok("linear") => &[false],
        Ok("nonlinear") => &[true],
        Ok("none") => &[],
        _ => &[false, true],
    };
    // Repeated runs: a shared machine's load varies, the median and the best say more
    // than one run.
    // Statistics at other speeds first (timed once each); the last speed is the timed one.
    let speeds: Vec<f64> = std::env::var("CATENARY_KMH")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .filter(|v: &Vec<f64>| !v.is_empty())
        .unwrap_or_else(|| vec![300.0]);
    let repeats = std::env::var("RAILFMU_BENCH_REPEATS").ok().and_then(|v| v.parse().ok()).unwrap_or(3usize).max(1);
    for &nonlinear in modes {
        for &kmh in &speeds[..speeds.len() - 1] {
            run(step, element, nonlinear, kmh / 3.6);
        }
        let last = speeds[speeds.len() - 1] / 3.6;
        let mut factors: Vec<f64> = (0..repeats).map(|_| run(step, element, nonlinear, last)).collect();
        factors.sort_by(f64::total_cmp);
        println!(
            "{} wires: real-time factor (CPU) over {repeats} runs: median {:.1}×, best {:.1}×, worst {:.1}×",
            if nonlinear { "nonlinear" } else { "linearised" },
            factors[repeats / 2],
            factors[repeats - 1],
            factors[0]
        );
    }
    let fmu_steps: Vec<f64> = match std::env::var("CATENARY_FMU_STEPS").as_deref() {
        Ok("none") => Vec::new(),
        Ok(v) => v.split(',').filter_map(|x| x.trim().parse().ok()).collect(),
        Err(_) => vec![2e-3, 1e-3],
    };
    let pantographs: Vec<usize> =
        std::env::var("CATENARY_FMU_PANTOGRAPHS").ok().map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect()).unwrap_or_else(|| vec![1, 2]);
    for (&h, &count) in fmu_steps.iter().flat_map(|h| pantographs.iter().map(move |c| (h, c))) {
        let mut factors: Vec<f64> = (0..repeats).map(|_| fmu_run(h, 300.0, count)).collect();
        factors.sort_by(f64::total_cmp);
        println!(
            "FMU, {count} pantograph(s), at {:.2} ms communication steps: real-time factor (CPU) over {repeats} runs: median {:.1}×, best {:.1}×, worst {:.1}× (targets at 1 ms: 10× with one, 8× with two)",
            h * 1e3,
            factors[repeats / 2],
            factors[repeats - 1],
            factors[0]
        );
    }
}
