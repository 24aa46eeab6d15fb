//! The multibody vehicle at rest: the Manchester benchmark vehicle's static
//! equilibrium against the closed forms of a symmetric vehicle.

use railfmu::multibody::element::Kind;
use railfmu::multibody::file::VehicleFile;
use railfmu::multibody::setup::{build, Options};
use railfmu::multibody::statics::at_rest;
use std::path::Path;

const G: f64 = railfmu::constants::GRAVITY;

fn manchester() -> railfmu::multibody::Vehicle {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/models/resources/RailVehicle/vehicles/manchester.json");
    let file = VehicleFile::read(&path).unwrap();
    build(&file, path.parent().unwrap(), &Options::default()).unwrap()
}

#[test]
fn wheel_loads_and_suspension_deflections_equal_the_weight_shares() {
    let v = manchester();
    let (_, e) = at_rest(&v, 0.0).unwrap();
    let (mc, mb, mw) = (32000.0, 2615.0, 1813.0);
    let q0 = (mc + 2.0 * mb + 4.0 * mw) * G / 8.0;
    for (k, c) in e.contacts.iter().enumerate() {
        for w in [&c.left, &c.right] {
            assert!((w.vertical / q0 - 1.0).abs() < 1e-3, "wheelset {k}: Q = {} N, W/8 = {q0} N", w.vertical);
        }
    }
    // Each secondary spring carries a quarter of the carbody, each axlebox spring an
    // eighth of the carbody and a quarter of its bogie frame.
    let secondary = mc * G / 4.0 / 430e3;
    let primary = (mc / 2.0 + mb) * G / 4.0 / 1220e3;
    let mut seen = 0;
    for (el, st) in v.elements.iter().zip(&e.elements) {
        if let Kind::SpringDamper(s) = &el.kind {
            // Body b hangs below body a: the spring presses it down.
            let deflection = -st.deflection.force.z / s.stiffness.z;
            let expected = if el.name.starts_with("secondary") { secondary } else { primary };
            assert!((deflection / expected - 1.0).abs() < 1e-3, "{}: {deflection} m vs {expected} m", el.name);
            seen += 1;
        }
    }
    assert_eq!(seen, 12);
    // The nominal configuration is the equilibrium: the bodies stay at their heights.
    for (b, q) in v.bodies.iter().zip(&e.q) {
        assert!(q[2].abs() < 1e-6, "{} settles by {} m", b.name, q[2]);
    }
}

/// The undamped vertical modes of the symmetric vehicle are two-degree-of-freedom
/// chains: carbody on its secondary springs on the bogie frames on their axlebox
/// springs (the wheelsets held by the rails). Bounce: z_c, z_b with
/// M = diag(m_c, 2m_b), K = [[4k_s, −4k_s], [−4k_s, 4k_s + 8k_p]]; pitch: θ_c and the
/// bogies' antisymmetric bounce with M = diag(I_c, 2m_b),
/// K = [[4k_s l², 4k_s l], [4k_s l, 4k_s + 8k_p]], l = 9.5 m.
#[test]
fn undamped_bounce_and_pitch_frequencies_equal_the_two_mass_chains() {
    let mut v = manchester();
    for e in &mut v.elements {
        match &mut e.kind {
            Kind::SpringDamper(s) => s.damping = nalgebra::Vector3::zeros(),
            Kind::Rotational(r) => r.damping = nalgebra::Vector3::zeros(),
            Kind::BumpStop(_) => {}
        }
    }
    let (_, modes) = railfmu::multibody::modes::modes(&v, 30.0).unwrap();
    let (ks, kp, l) = (430e3, 1220e3, 9.5);
    let (mc, mb, ic) = (32000.0, 2615.0, 1.97e6);
    let chain = |m1: f64, m2: f64, k11: f64, k12: f64, k22: f64| {
        // ω² of det(K − ω² M) = 0.
        let (a, b, c) = (m1 * m2, -(k11 * m2 + k22 * m1), k11 * k22 - k12 * k12);
        let d = (b * b - 4.0 * a * c).sqrt();
        let f = |w2: f64| w2.sqrt() / (2.0 * std::f64::consts::PI);
        (f((-b - d) / (2.0 * a)), f((-b + d) / (2.0 * a)))
    };
    let (bounce, _) = chain(mc, 2.0 * mb, 4.0 * ks, -4.0 * ks, 4.0 * ks + 8.0 * kp);
    let (pitch, _) = chain(ic, 2.0 * mb, 4.0 * ks * l * l, 4.0 * ks * l, 4.0 * ks + 8.0 * kp);
    let find = |name: &str| modes.iter().find(|m| m.name == name).unwrap_or_else(|| panic!("no {name} in {modes:#?}")).frequency;
    let (fb, fp) = (find("carbody bounce"), find("carbody pitch"));
    assert!((fb / bounce - 1.0).abs() < 1e-3, "bounce {fb} Hz, closed form {bounce} Hz");
    // The secondary longitudinal springs, 0.97 m below the carbody's centre of gravity,
    // add 0.4 % to its pitch stiffness (not in the chain).
    assert!((fp / pitch - 1.0).abs() < 4e-3, "pitch {fp} Hz, closed form {pitch} Hz");
    let (lower, upper) = (find("carbody lower sway"), find("carbody upper sway"));
    assert!(lower < upper, "lower sway {lower} Hz, upper sway {upper} Hz");
}
