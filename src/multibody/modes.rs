//! Linearised eigenmodes of the vehicle about a steady state: the Jacobian of the
//! first-order equations by central differences, its eigenvalues λ (faer's dense
//! eigendecomposition), the natural frequency |λ|/2π and damping ratio −Re λ/|λ| of
//! each oscillatory mode, and a name from the body and motion that carry most of the
//! mode's kinetic energy (modal masses m for y, z and the principal inertias for the
//! angles).
//!
//! A carbody's coupled lateral and roll motion is a sway: with y and φ its amplitudes
//! the roll centre lies at ζ = y/φ above the centre of gravity (a point at height ζ
//! moves by y − ζφ). In the **lower sway** the roll centre lies below the centre of
//! gravity (mostly lateral motion, the lower frequency), in the **upper sway** above
//! it (mostly roll); GENSYS's manual says the same in its axes (y to the right): the
//! lateral motion in phase with the roll in the lower sway, out of phase in the upper.

use super::body::{Role, COORDINATE_NAMES, PITCH, ROLL, Y, YAW, Z};
use super::statics::steady;
use super::vehicle::{Coordinate, Inputs, Vehicle};
use nalgebra::{DMatrix, DVector};

/// One oscillatory mode.
#[derive(Clone, Debug)]
pub struct Mode {
    pub eigenvalue: (f64, f64),
    /// Natural frequency |λ|/2π [Hz].
    pub frequency: f64,
    pub damping_ratio: f64,
    pub name: String,
    /// The largest shares of the kinetic energy: ("body.coordinate", share).
    pub participation: Vec<(String, f64)>,
}

/// The steady state at `speed` on the vehicle's track (uniform), and the linearised
/// modes about it, sorted by frequency.
pub fn modes(vehicle: &Vehicle, speed: f64) -> Result<(DVector<f64>, Vec<Mode>), String> {
    let inputs = Inputs::rolling(speed, vehicle.wheelsets.len());
    let (x0, _) = steady(vehicle, &vehicle.nominal_state(0.0, speed), &inputs, true)?;
    let n = vehicle.n_free();
    // Positions and velocities, less the wheelsets' spin angles (cyclic).
    let mut states = vec![];
    let mut labels = vec![];
    let mut modal_mass = vec![];
    for (b, body) in vehicle.bodies.iter().enumerate() {
        for (i, c) in vehicle.coordinates(b).iter().enumerate() {
            if let Coordinate::Free(k) = *c {
                if !(body.role == Role::Wheelset && i == PITCH) {
                    states.push(k);
                    labels.push((b, i));
                    modal_mass.push(match i {
                        Y | Z => body.mass,
                        _ => body.inertia[(i - ROLL, i - ROLL)],
                    });
                }
            }
        }
    }
    let positions = states.len();
    states.extend((0..n).map(|k| n + k));
    let m = states.len();
    let mut jac = DMatrix::zeros(m, m);
    for (j, &k) in states.iter().enumerate() {
        let h = if k < n { 1e-7 } else { 1e-6 };
        let (mut xp, mut xm) = (x0.clone(), x0.clone());
        xp[k] += h;
        xm[k] -= h;
        let (fp, fm) = (vehicle.evaluate(&xp, &inputs)?.dx, vehicle.evaluate(&xm, &inputs)?.dx);
        for (i, &r) in states.iter().enumerate() {
            jac[(i, j)] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    let a = faer::Mat::<f64>::from_fn(m, m, |i, j| jac[(i, j)]);
    let evd = a.eigen().map_err(|e| format!("eigenvalues: {e:?}"))?;
    let (s, u) = (evd.S(), evd.U());
    let mut out = vec![];
    for j in 0..m {
        let l = s.column_vector()[j];
        if l.im <= 1e-9 {
            continue;
        }
        let energy: Vec<f64> = (0..positions).map(|i| u[(i, j)].norm_sqr() * modal_mass[i]).collect();
        let total: f64 = energy.iter().sum();
        if !(total > 0.0) {
            continue;
        }
        let mut per_body = vec![0.0; vehicle.bodies.len()];
        for (i, &(b, _)) in labels.iter().enumerate() {
            per_body[b] += energy[i];
        }
        let body = (0..per_body.len()).max_by(|&x, &y| per_body[x].total_cmp(&per_body[y])).unwrap_or(0);
        let coord = (0..positions).filter(|&i| labels[i].0 == body).max_by(|&x, &y| energy[x].total_cmp(&energy[y])).map(|i| labels[i].1).unwrap_or(Y);
        let b = &vehicle.bodies[body];
        let find = |c: usize| (0..positions).find(|&i| labels[i] == (body, c)).map(|i| u[(i, j)]);
        let name = match (b.role, coord) {
            (Role::Carbody, Y | ROLL) => match (find(Y), find(ROLL)) {
                (Some(y), Some(r)) if r.norm() > 0.0 => {
                    let zeta = (y / r).re;
                    if zeta < 0.0 {
                        "carbody lower sway".to_string()
                    } else {
                        "carbody upper sway".to_string()
                    }
                }
                _ => "carbody lateral".to_string(),
            },
            (Role::Carbody, Z) => "carbody bounce".into(),
            (Role::Carbody, PITCH) => "carbody pitch".into(),
            (Role::Carbody, YAW) => "carbody yaw".into(),
            (_, c) => format!("{} {}", b.name, ["", "lateral", "bounce", "roll", "pitch", "yaw"][c]),
        };
        let mut shares: Vec<(String, f64)> =
            labels.iter().zip(&energy).map(|(&(bb, c), &e)| (format!("{}.{}", vehicle.bodies[bb].name, COORDINATE_NAMES[c]), e / total)).collect();
        shares.sort_by(|x, y| y.1.total_cmp(&x.1));
        shares.truncate(3);
        let modulus = l.re.hypot(l.im);
        out.push(Mode {
            eigenvalue: (l.re, l.im),
            frequency: modulus / (2.0 * std::f64::consts::PI),
            damping_ratio: -l.re / modulus,
            name,
            participation: shares,
        });
    }
    out.sort_by(|x, y| x.frequency.total_cmp(&y.frequency));
    Ok((x0, out))
}
