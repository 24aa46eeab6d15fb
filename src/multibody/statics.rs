//! Static equilibrium and steady states of the vehicle, by Newton's method on the
//! accelerations of the equations of motion (Jacobian by differences).
//!
//! The vehicle file describes the loaded vehicle: the bodies at their running
//! heights. [`settle`] finds the equilibrium of the vehicle with unloaded springs on
//! tangent track (the bodies sink under their weight), and makes the forces every
//! element carries there its preload: the nominal configuration is then the static
//! equilibrium, and each element's static deflection is its preload over its
//! stiffness, the quantity that the closed forms give (for a symmetric vehicle the
//! weight shares over the spring rates).

use super::body::{Role, PITCH};
use super::vehicle::{Coordinate, Equations, Evaluation, Inputs, Vehicle};
use crate::solver::{Settings, TrBdf2};
use crate::track::{Track, TrackLocal};
use nalgebra::{DMatrix, DVector};

/// Newton's iterations before giving up.
const MAX_ITERATIONS: usize = 60;

/// The state indices that a steady state leaves free: every position but the
/// wheelsets' spin angles (neutral), and with `spin` the wheelsets' spin rates.
fn unknowns(vehicle: &Vehicle, spin: bool) -> (Vec<usize>, Vec<usize>) {
    let n = vehicle.n_free();
    let (mut unknown, mut residual) = (vec![], vec![]);
    for b in 0..vehicle.bodies.len() {
        for (i, c) in vehicle.coordinates(b).iter().enumerate() {
            if let Coordinate::Free(k) = *c {
                let cyclic = vehicle.bodies[b].role == Role::Wheelset && i == PITCH;
                if !cyclic {
                    unknown.push(k);
                    residual.push(n + k);
                } else if spin {
                    unknown.push(n + k);
                    residual.push(n + k);
                }
            }
        }
    }
    (unknown, residual)
}

/// Solves for the state where the chosen accelerations vanish, from `x0`; returns the
/// state and its evaluation.
pub fn steady(vehicle: &Vehicle, x0: &DVector<f64>, inputs: &Inputs, spin: bool) -> Result<(DVector<f64>, Evaluation), String> {
    let (unknown, residual) = unknowns(vehicle, spin);
    let m = unknown.len();
    let f = |x: &DVector<f64>| -> Result<(DVector<f64>, Evaluation), String> {
        let e = vehicle.evaluate(x, inputs)?;
        Ok((DVector::from_iterator(m, residual.iter().map(|&i| e.dx[i])), e))
    };
    let mut x = x0.clone();
    let (mut r, mut e) = f(&x)?;
    for _ in 0..MAX_ITERATIONS {
        if r.amax() < 1e-11 {
            return Ok((x, e));
        }
        let scale = r.amax();
        let mut jac = DMatrix::zeros(m, m);
        for (j, &k) in unknown.iter().enumerate() {
            let h = 1e-7 * (1.0 + x[k].abs());
            let mut xp = x.clone();
            xp[k] += h;
            let (rp, _) = f(&xp)?;
            jac.set_column(j, &((rp - &r) / h));
        }
        let step = jac.lu().solve(&r).ok_or("static equilibrium: singular Jacobian (a body is not held by any element)")?;
        // Backtracking: the full Newton step unless the residual grows.
        let mut lambda = 1.0;
        loop {
            let mut xt = x.clone();
            for (j, &k) in unknown.iter().enumerate() {
                xt[k] -= lambda * step[j];
            }
            match f(&xt) {
                Ok((rt, et)) if rt.amax() < scale || lambda < 1e-3 => {
                    x = xt;
                    (r, e) = (rt, et);
                    break;
                }
                _ if lambda < 1e-3 => return Err("static equilibrium: no descent (the contact leaves its table?)".into()),
                _ => lambda *= 0.5,
            }
        }
        if step.amax() * lambda < 1e-12 {
            return Ok((x, e));
        }
    }
    Err(format!("static equilibrium: no convergence in {MAX_ITERATIONS} iterations (residual {:.3e})", r.amax()))
}

/// The equilibrium at rest from the nominal configuration at station S.
pub fn at_rest(vehicle: &Vehicle, station: f64) -> Result<(DVector<f64>, Evaluation), String> {
    let inputs = Inputs::rolling(0.0, vehicle.wheelsets.len());
    steady(vehicle, &vehicle.nominal_state(station, 0.0), &inputs, false)
}

/// The state a run starts from at `speed`: in a curve the steady curving position of
/// the track's curvature and superelevation at the vehicle's station (the carbody
/// between its bogies, the wheelsets towards the outer rail), on irregular track the
/// quasi-static position on the rails under the vehicle, otherwise the nominal one.
/// Newton's method from the centred vehicle does not reach the curving position
/// (flange contact, bump stops and saturated creep forces make the equations nearly
/// non-smooth), so the vehicle runs into the curve instead: the curvature and cant
/// grow in `steps` increments, each run for `settle` seconds of the vehicle's own
/// damped motion (TR-BDF2 at large steps, L-stable); Newton then polishes the state
/// on the actual track when it can.
pub fn curving_start(vehicle: &mut Vehicle, station: f64, inputs: &Inputs, steps: usize, settle: f64) -> Result<DVector<f64>, String> {
    let local = vehicle.track.local(station, &mut crate::track::TrackCursor::default());
    let rail_distance = match &vehicle.track {
        Track::Layout(t) => t.rail_distance(),
        Track::Uniform(_) => 1.5,
    };
    let mut x = vehicle.nominal_state(station, inputs.speed);
    let irregular = vehicle.wheelsets.iter().any(|w| w.irregularities.is_some());
    if local.curvature == 0.0 && local.superelevation == 0.0 && !irregular {
        return Ok(x);
    }
    if local.curvature != 0.0 || local.superelevation != 0.0 {
        // The run into the curve on the design track (the irregularities set aside).
        let track = vehicle.track.clone();
        let irregularities: Vec<_> = vehicle.wheelsets.iter_mut().map(|w| w.irregularities.take()).collect();
        let settings = Settings { rtol: 1e-4, max_step: 0.05, min_step: 1e-9 };
        let mut result = Ok(());
        for k in 1..=steps {
            let f = k as f64 / steps as f64;
            vehicle.track = Track::Uniform(TrackLocal::uniform(local.curvature * f, local.superelevation * f, rail_distance));
            let mut solver = TrBdf2::new(DVector::from_element(x.len(), 1e-3), 1e-3);
            let mut t = 0.0;
            if let Err(e) = solver.advance(&Equations { vehicle, inputs }, &mut x, &mut t, settle, &settings, |_| Ok(())) {
                result = Err(format!("the vehicle does not settle at {:.0} % of the curve's curvature and cant: {e:?}", f * 100.0));
                break;
            }
        }
        vehicle.track = track;
        for (w, irr) in vehicle.wheelsets.iter_mut().zip(irregularities) {
            w.irregularities = irr;
        }
        result?;
        x[2 * vehicle.n_free()] = station;
    }
    // Newton polishes the state on the actual track under the vehicle (the rails
    // where the irregularities put them); where it fails the state stays.
    if let Ok((polished, _)) = steady(vehicle, &x, inputs, true) {
        x = polished;
    }
    x[2 * vehicle.n_free()] = station;
    Ok(x)
}

/// Runs `f` with the vehicle on ideal tangent track, its irregularities set aside (its
/// own track and irregularities restored afterwards): the design state that the
/// suspensions' preloads and the static wheel loads refer to.
pub fn on_tangent<T>(vehicle: &mut Vehicle, f: impl FnOnce(&mut Vehicle) -> T) -> T {
    let track = std::mem::replace(&mut vehicle.track, Track::Uniform(TrackLocal::uniform(0.0, 0.0, 1.5)));
    let irregularities: Vec<_> = vehicle.wheelsets.iter_mut().map(|w| w.irregularities.take()).collect();
    let out = f(vehicle);
    vehicle.track = track;
    for (w, irr) in vehicle.wheelsets.iter_mut().zip(irregularities) {
        w.irregularities = irr;
    }
    out
}

/// The static equilibrium on tangent track (the reference of wheel unloading and of
/// Prud'homme's limit, whatever track the vehicle runs on).
pub fn at_rest_on_tangent(vehicle: &mut Vehicle) -> Result<Evaluation, String> {
    on_tangent(vehicle, |v| at_rest(v, 0.0).map(|(_, e)| e))
}

/// Gives every element the preload of the loaded nominal configuration (see the
/// module documentation).
pub fn settle(vehicle: &mut Vehicle) -> Result<(), String> {
    let e = at_rest_on_tangent(vehicle).map_err(|err| format!("{}: {err}", vehicle.name))?;
    for (el, st) in vehicle.elements.iter_mut().zip(&e.elements) {
        el.add_preload(st.deflection.force);
    }
    Ok(())
}
