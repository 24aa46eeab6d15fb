//! Verification of the catenary's dynamics against closed-form solutions: wave
//! propagation on a tensioned wire and a taut string under a moving force; the
//! Woodbury-corrected step against dropper slackening; state save/restore.

use super::ancf::Section;
use super::design::en50318_2002_pantograph;
use super::design::{en50318_2018_simple_catenary, CatenaryDesign};
use super::dynamics::{Catenary, ContactLoad, Options};
use super::mesh::{dof, Mesh, D, Z};
use super::pantograph::{Formulation, Pantograph};

const CONTACT_WIRE: Section = Section { mass_per_length: 1.35, ea: 1.5e7, ei: 195.0 };
const TENSION: f64 = 2.0e4;

/// Peak position of a sampled pulse by a parabola through the largest sample and its
/// neighbours.
fn peak(xs: &[f64], zs: &[f64], from: f64) -> f64 {
    let (mut k, mut best) = (1, f64::NEG_INFINITY);
    for i in 1..xs.len() - 1 {
        if xs[i] > from && zs[i] > best {
            best = zs[i];
            k = i;
        }
    }
    let (a, b, c) = (zs[k - 1], zs[k], zs[k + 1]);
    let h = xs[k + 1] - xs[k];
    xs[k] + 0.5 * h * (a - c) / (a - 2.0 * b + c)
}

/// A Gaussian pulse released from rest on a tensioned contact wire splits into two
/// halves that travel at c = √(T/ρA) (d'Alembert). Bending makes the wire slightly
/// dispersive, c² = (T + EI k²)/ρA, which for a pulse of σ = 3 m is 5e-4 of c².
#[test]
fn pulse_travels_at_the_wave_speed() {
    let len = 300.0;
    let mesh = Mesh::single_wire(0.0, len, 5.3, 1200, CONTACT_WIRE, TENSION);
    let mut cat = Catenary::from_mesh(mesh, Options { step: 1e-3, ..Options::default() }).unwrap();
    let (x0, sigma, amp) = (100.0, 3.0, 0.01);
    let mut q = cat.coordinates().to_vec();
    let xs = cat.mesh().wires[0].x.clone();
    for (node, &x) in xs.iter().enumerate() {
        let g = amp * (-(x - x0) * (x - x0) / (2.0 * sigma * sigma)).exp();
        q[dof(node, Z)] += g;
        q[dof(node, D + Z)] = -g * (x - x0) / (sigma * sigma);
    }
    let v = vec![0.0; q.len()];
    cat.set_motion(&q, &v).unwrap();
    let (mut ts, mut ps) = (Vec::new(), Vec::new());
    for n in 1..=900 {
        cat.step(&ContactLoad::None).unwrap();
        if n >= 300 && n % 50 == 0 {
            let zs: Vec<f64> = (0..xs.len()).map(|i| cat.coordinates()[dof(i, Z)] - 5.3).collect();
            ts.push(cat.time());
            ps.push(peak(&xs, &zs, x0));
        }
    }
    // Least-squares slope of peak position against time.
    let m = ts.len() as f64;
    let (tm, pm) = (ts.iter().sum::<f64>() / m, ps.iter().sum::<f64>() / m);
    let num: f64 = ts.iter().zip(&ps).map(|(t, p)| (t - tm) * (p - pm)).sum();
    let den: f64 = ts.iter().map(|t| (t - tm) * (t - tm)).sum();
    let speed = num / den;
    let c = (TENSION / CONTACT_WIRE.mass_per_length).sqrt();
    let err = speed / c - 1.0;
    eprintln!("wave speed {speed:.3} m/s vs √(T/ρA) = {c:.3} m/s: error {:.3} %", 100.0 * err);
    assert!(err.abs() < 2e-3, "wave speed {speed} vs {c}");
}

/// Closed-form deflection of a pinned tensioned beam (string with bending) under a
/// force `p` (upwards) moving at `v` from x = 0 at t = 0, by its modal series
/// (Frýba, *Vibration of Solids and Structures under Moving Loads*, 1972, Ch. 1):
/// `w = Σ 2p/(ρA L) / (ω_n² − Ω_n²) · (sin Ω_n t − Ω_n/ω_n · sin ω_n t) · sin(nπx/L)`,
/// `Ω_n = nπv/L`, `ω_n² = (T (nπ/L)² + EI (nπ/L)⁴)/ρA`.
fn moving_load_deflection(x: f64, t: f64, p: f64, v: f64, len: f64, modes: usize) -> f64 {
    let mut w = 0.0;
    for n in 1..=modes {
        let k = n as f64 * std::f64::consts::PI / len;
        let om = ((TENSION * k * k + CONTACT_WIRE.ei * k.powi(4)) / CONTACT_WIRE.mass_per_length).sqrt();
        let big = k * v;
        let eta = 2.0 * p / (CONTACT_WIRE.mass_per_length * len) / (om * om - big * big) * ((big * t).sin() - big / om * (om * t).sin());
        w += eta * (k * x).sin();
    }
    w
}

#[test]
fn taut_string_under_a_moving_force_matches_the_modal_solution() {
    let len = 50.0;
    let mesh = Mesh::single_wire(0.0, len, 0.0, 200, CONTACT_WIRE, TENSION);
    let mut cat = Catenary::from_mesh(mesh, Options { step: 5e-4, ..Options::default() }).unwrap();
    let c = (TENSION / CONTACT_WIRE.mass_per_length).sqrt();
    // A small force: a deflection w stretches the pinned wire and raises its tension by
    // ≈ EA·(w/L)², which at 0.01 m is 6e-4 of T (0.1 m would give 1.5 %).
    let (p, v) = (-10.0, 0.5 * c);
    let steps = (len / v / 5e-4) as usize - 1;
    let (mut worst, mut peak_w) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        let x = v * (cat.time() + 5e-4);
        cat.step(&ContactLoad::Force { x, force: p }).unwrap();
        let t = cat.time();
        for xe in [x, 0.5 * len, 0.25 * len] {
            let exact = moving_load_deflection(xe, t, p, v, len, 400);
            let fe = cat.contact_wire_height(xe).unwrap();
            worst = worst.max((fe - exact).abs());
            peak_w = peak_w.max(exact.abs());
        }
    }
    eprintln!("moving load: worst error {worst:.3e} m of peak deflection {peak_w:.3e} m ({:.3} %)", 100.0 * worst / peak_w);
    assert!(peak_w > 0.008, "deflection {peak_w}");
    assert!(worst < 5e-3 * peak_w, "worst error {worst} of {peak_w}");
}

fn small_catenary() -> CatenaryDesign {
    let mut d = en50318_2018_simple_catenary();
    d.set_span_count(2).unwrap();
    d.evaluated_spans = 0..2;
    d.element_length = 1.0;
    d
}

/// A pull upwards larger than the static dropper forces: the droppers next to it go
/// slack; the Woodbury-corrected iteration still converges to the exact equilibrium
/// within a few back-substitutions, and the slack droppers carry nothing.
#[test]
fn droppers_go_slack_under_a_strong_uplift() {
    let design = small_catenary();
    for nonlinear in [false, true] {
        let mut cat = Catenary::new(&design, Options { step: 1e-3, nonlinear, ..Options::default() }).unwrap();
        let x = 55.0 + 27.0;
        let mut worst_iter = 0;
        for n in 0..300 {
            let f = 400.0 * (n as f64 / 100.0).min(1.0);
            let out = cat.step(&ContactLoad::Force { x, force: f }).unwrap();
            worst_iter = worst_iter.max(out.iterations);
        }
        let forces = cat.dropper_forces();
        let slack = forces.iter().filter(|&&f| f == 0.0).count();
        eprintln!("nonlinear {nonlinear}: {slack} slack droppers, at most {worst_iter} iterations, uplift {:.4} m", cat.uplift_at(x).unwrap());
        assert!(slack >= 1, "{forces:?}");
        assert!(worst_iter <= 8, "{worst_iter} iterations");
        assert!(cat.uplift_at(x).unwrap() > 0.01);
    }
}

/// A pan-head on a spring, stepped with the catenary: the elastic (penalty) contact and
/// the constraint contact give nearly the same force for a stiff penalty, and the
/// constraint holds the head on the wire.
#[test]
fn head_contact_elastic_and_constraint() {
    let design = small_catenary();
    let mut forces = Vec::new();
    for (formulation, k) in [(Formulation::Elastic, 1e8), (Formulation::Constraint, 0.0)] {
        let mut cat = Catenary::new(&design, Options::default()).unwrap();
        let x = 55.0 + 20.0;
        let z0 = cat.contact_wire_height(x).unwrap();
        // Head pressed up by a soft spring: 100 N at the static wire height.
        let (ks, g) = (1000.0, 1e-3);
        let mut out = None;
        for _ in 0..200 {
            let head_free = z0 + 100.0 / ks;
            out = Some(cat.step(&ContactLoad::Head { x, head_free, head_compliance: g, formulation, stiffness: k }).unwrap());
        }
        let o = out.unwrap();
        assert!(o.in_contact && o.force > 0.0);
        let head = z0 + 100.0 / ks - g * o.force;
        if formulation == Formulation::Constraint {
            assert!((head - o.wire_z).abs() < 1e-9);
        }
        forces.push(o.force);
    }
    assert!((forces[0] - forces[1]).abs() < 0.5, "{forces:?}");
}

#[test]
fn state_restores_exactly() {
    let mesh = Mesh::single_wire(0.0, 20.0, 0.0, 40, CONTACT_WIRE, TENSION);
    let mut cat = Catenary::from_mesh(mesh, Options::default()).unwrap();
    let load = |t: f64| ContactLoad::Force { x: 2.0 + 30.0 * t, force: -100.0 };
    for _ in 0..50 {
        let t = cat.time();
        cat.step(&load(t)).unwrap();
    }
    let mut w = railfmu_fmi::state::StateWriter::new();
    cat.write(&mut w);
    let saved = w.into_inner();
    let restore = |cat: &mut Catenary, bytes: &[u8]| cat.read(&mut railfmu_fmi::state::StateReader::new(bytes));
    let mut first = Vec::new();
    for _ in 0..50 {
        let t = cat.time();
        cat.step(&load(t)).unwrap();
        first.push(cat.contact_wire_height(10.0).unwrap());
    }
    restore(&mut cat, &saved).unwrap();
    for z in first {
        let t = cat.time();
        cat.step(&load(t)).unwrap();
        assert_eq!(cat.contact_wire_height(10.0).unwrap(), z);
    }
    assert!(restore(&mut cat, &saved[..saved.len() - 1]).is_err());
    assert!(matches!(cat.step(&ContactLoad::Force { x: 25.0, force: 1.0 }), Err(super::dynamics::CatenaryError::OffCatenary { .. })));
}

/// The two-mass pantograph running at 80 m/s under the catenary with the constraint
/// contact (ρ∞ = 0.5): the multiplier stays bounded after the start, and its mean is
/// close to the elastic contact's (ρ∞ = 1).
#[test]
fn constraint_contact_is_stable_under_a_moving_pantograph() {
    let design = small_catenary();
    let pd = en50318_2002_pantograph();
    let (h, speed) = (1e-3, 80.0);
    let mut runs = Vec::new();
    for formulation in [Formulation::Constraint, Formulation::Elastic] {
        // The constraint needs numerical damping: with the trapezoidal rule (ρ∞ = 1) the
        // multiplier of the moving index-3 constraint alternates and grows from the
        // first step; ρ∞ = 0.5 damps it (Arnold & Brüls 2007).
        let rho_inf = if formulation == Formulation::Constraint { 0.5 } else { 1.0 };
        let mut cat = Catenary::new(&design, Options { step: h, nonlinear: false, rho_inf, ..Options::default() }).unwrap();
        let mut pan = Pantograph::new(&pd, pd.static_uplift, cat.integrator(), h);
        let x0 = 10.0;
        let datum = cat.contact_wire_height(x0).unwrap() + if formulation == Formulation::Elastic { pd.static_uplift / 5e4 } else { 0.0 };
        pan.equilibrate_accelerations(pd.static_uplift, pd.static_uplift);
        let (mut forces, mut worst_jump, mut last) = (Vec::new(), 0.0f64, pd.static_uplift);
        while x0 + speed * (cat.time() + h) < 100.0 {
            let x = x0 + speed * (cat.time() + h);
            let pred = pan.predict(pd.static_uplift, (0.0, 0.0));
            let out = cat
                .step(&ContactLoad::Head { x, head_free: datum + pred.head_free(), head_compliance: pred.head_compliance(), formulation, stiffness: 5e4 })
                .unwrap();
            pan.advance(&pred, out.force);
            if formulation == Formulation::Constraint {
                let head = datum + pan.head();
                assert!((head - out.wire_z).abs() < 1e-9 * (1.0 + head.abs()), "head {head} wire {}", out.wire_z);
            }
            // After the start-up transient of the first 50 ms.
            if forces.len() >= 50 {
                worst_jump = worst_jump.max((out.force - last).abs());
            }
            last = out.force;
            forces.push(out.force);
        }
        let mean = forces[50..].iter().sum::<f64>() / (forces.len() - 50) as f64;
        let max = forces[50..].iter().fold(f64::MIN, |m, &f| m.max(f));
        eprintln!("{formulation:?}: mean {mean:.1} N, max {max:.1} N, largest step-to-step change {worst_jump:.1} N");
        // Bounded: no growth from the first half of the run to the second. (A rigid
        // constraint on a wire with kinks at the clamps is impulsive where the head
        // passes one: the force is filtered at 20 Hz before it is evaluated.)
        let half = forces.len() / 2;
        let amp = |f: &[f64]| f.iter().fold(0.0f64, |m, &v| m.max((v - mean).abs()));
        let (first, second) = (amp(&forces[50..half]), amp(&forces[half..]));
        assert!(max < 2000.0 && second < 2.0 * first.max(50.0), "{formulation:?}: max {max}, amplitude {first} then {second}");
        runs.push(mean);
    }
    assert!((runs[0] - runs[1]).abs() < 5.0, "{runs:?}");
}

#[test]
fn catenary_is_send_and_clone() {
    fn check<T: Send + Clone>() {}
    check::<Catenary>();
}

#[test]
fn bad_options_and_designs_are_errors() {
    let design = small_catenary();
    for options in
        [Options { step: 0.0, ..Options::default() }, Options { step: f64::NAN, ..Options::default() }, Options { rho_inf: 1.5, ..Options::default() }]
    {
        let e = Catenary::new(&design, options).err().unwrap();
        assert!(matches!(e, super::dynamics::CatenaryError::Invalid(_)), "{e}");
    }
    let mut bad = design.clone();
    bad.set_droppers(&[30.0, 20.0]);
    let e = Catenary::new(&bad, Options::default()).err().unwrap();
    assert!(e.to_string().contains("must increase"), "{e}");
    let mut cat = Catenary::new(&design, Options::default()).unwrap();
    let e = cat.step(&ContactLoad::Head { x: 20.0, head_free: 5.3, head_compliance: 1e-4, formulation: Formulation::Elastic, stiffness: 0.0 });
    assert!(e.is_err());
    let e = cat.step(&ContactLoad::Force { x: -1.0, force: 100.0 }).unwrap_err();
    assert!(e.to_string().contains("off the modelled catenary"), "{e}");
}
