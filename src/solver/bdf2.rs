//! Variable-step BDF2 with one implicit stage per step: where TR-BDF2 solves two
//! stages (two evaluations of the equations at the least), BDF2 solves one, which
//! halves the work at the small communication steps of a coupled simulation.
//!
//! With the step ratio ω = hₙ/hₙ₋₁ (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! §III.5, Eq. 5.12):
//! ```text
//! xₙ₊₁ − (1+ω)²/(1+2ω) xₙ + ω²/(1+2ω) xₙ₋₁ = h (1+ω)/(1+2ω) f(xₙ₊₁)
//! ```
//! zero-stable for ω < 1 + √2 (Grigorieff), so the ratio is held to 2. Its local
//! error is −h³ (1+ω)²/(6ω(1+2ω)) x‴ (Taylor expansion of the formula; −2/9 h³ x‴
//! at ω = 1), estimated from the difference to the trapezoidal rule taken with the
//! same end slopes (error −h³/12 x‴), and filtered through (I − βJ)⁻¹ as in
//! TR-BDF2 (Shampine), so that stiff components do not inflate it. The first step,
//! and the first after the caller moved the state, is an implicit Euler step (error
//! estimated against the trapezoidal rule, h² x″/2).
//!
//! The slope at the current point, used by the estimate and the predictor, is the
//! last corrector's (xₙ − ψ)/β. When the caller's inputs change (held constant over
//! each communication step), the slope is evaluated anew at xₙ and the previous
//! point moved by −hₙ₋₁ Δf: the history then lies on the trajectory of the new
//! inputs, with the curvature of the old one, so that the inputs act exactly as held
//! from the communication point on (ẋ = u integrates to Σ u h) at the cost of one
//! evaluation; with unchanged inputs a step costs one evaluation in all.

use super::newton::{landing, Newton, Statistics};
use super::tr_bdf2::{Settings, StepFailure};
use super::OdeSystem;
use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};
use railfmu_fmi::state::{StateReader, StateWriter};

/// Largest ratio of consecutive steps (zero stability needs ω < 1 + √2).
const MAX_RATIO: f64 = 2.0;
/// The Newton contraction rate up to which a step counts as smooth for the predictor.
const SMOOTH_RATE: f64 = 0.1;

/// Integrator memory over a state of dimension `Dm`; part of the FMU state
/// ([`Self::write`]), so that a restored run continues bit-identically.
#[derive(Clone, Debug)]
pub struct Bdf2<Dm: Dim>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    /// Step size to try next.
    h: f64,
    /// The stage's Newton solver (Jacobian, factors, contraction rate).
    newton: Newton<Dm>,
    /// The previous accepted point xₙ₋₁ and the step hₙ₋₁ from it to the current one.
    previous: Option<(OVector<f64, Dm>, f64)>,
    /// The slope at the current point (see the module's comment).
    slope: Option<OVector<f64, Dm>>,
    /// The inputs changed since the slope was taken (set and used within one call
    /// of the caller's step, so never part of the state).
    inputs_changed: bool,
}

impl<Dm: Dim> Bdf2<Dm>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    pub fn new(scale: OVector<f64, Dm>, h0: f64) -> Self {
        Bdf2 { h: h0, newton: Newton::new(scale), previous: None, slope: None, inputs_changed: false }
    }

    /// The work done since the integrator was made or restored.
    pub fn statistics(&self) -> Statistics {
        self.newton.stats
    }

    /// Forgets the Jacobian (the parameters changed).
    pub fn forget_jacobian(&mut self) {
        self.newton.jac_valid = false;
    }

    /// The inputs changed: the next step renews the slope and moves the history onto
    /// the new inputs' trajectory.
    pub fn inputs_changed(&mut self) {
        self.inputs_changed = true;
    }

    /// Forgets the history: the caller moved the state (the next step is implicit
    /// Euler from a fresh slope).
    pub fn restart(&mut self) {
        self.previous = None;
        self.slope = None;
    }

    /// Writes the integrator's memory: step size, Newton solver and history.
    pub fn write(&self, w: &mut StateWriter) {
        w.f64(self.h);
        self.newton.write(w);
        w.bool(self.previous.is_some());
        if let Some((x, h)) = &self.previous {
            w.f64s(x.as_slice());
            w.f64(*h);
        }
        w.bool(self.slope.is_some());
        if let Some(f) = &self.slope {
            w.f64s(f.as_slice());
        }
    }

    /// Restores what [`Self::write`] wrote, for a state of the dimension of `scale`.
    pub fn read(scale: OVector<f64, Dm>, r: &mut StateReader) -> Result<Self, String> {
        let positive = |h: f64, what: &str| if h.is_finite() && h > 0.0 { Ok(h) } else { Err(format!("{what} {h} s in the state is not a positive number")) };
        let h = positive(r.f64()?, "integrator step")?;
        let newton = Newton::read(scale, r)?;
        let vector = |r: &mut StateReader| -> Result<OVector<f64, Dm>, String> {
            let mut v = newton.scale.clone();
            r.f64s_into(v.as_mut_slice())?;
            if v.iter().all(|x| x.is_finite()) {
                Ok(v)
            } else {
                Err("the FMU state holds an integrator history that is not finite".into())
            }
        };
        let previous = if r.bool()? {
            let x = vector(r)?;
            Some((x, positive(r.f64()?, "previous integrator step")?))
        } else {
            None
        };
        let slope = if r.bool()? { Some(vector(r)?) } else { None };
        Ok(Bdf2 { h, newton, previous, slope, inputs_changed: false })
    }

    /// Advances `x` from `t` by exactly `span` (several internal steps as needed).
    /// `check` validates every accepted state; on failure `x` and `t` stay at the last
    /// valid point and the reason is returned.
    pub fn advance<S: OdeSystem<Dm>>(
        &mut self,
        sys: &S,
        x: &mut OVector<f64, Dm>,
        t: &mut f64,
        span: f64,
        settings: &Settings,
        check: impl Fn(&OVector<f64, Dm>) -> Result<(), String>,
    ) -> Result<(), StepFailure> {
        let t_end = *t + span;
        let rtol = settings.rtol;
        let mut f0 = match self.slope.take() {
            Some(k) if !self.inputs_changed => k,
            old => {
                self.newton.stats.evaluations += 1;
                let f = sys.rhs(x);
                if let (Some(old), Some((xp, hp))) = (old, self.previous.as_mut()) {
                    *xp -= (&f - old) * *hp;
                }
                f
            }
        };
        self.inputs_changed = false;
        if !f0.iter().all(|v| v.is_finite()) {
            return Err(StepFailure::NotFinite { t: *t });
        }
        let mut fresh_jac = false;
        let mut smooth = true;
        if !self.newton.jac_valid {
            self.newton.update_jacobian(sys, x);
            fresh_jac = true;
        }
        while *t < t_end {
            let remaining = t_end - *t;
            let mut h = self.h.min(settings.max_step);
            if let Some((_, hp)) = &self.previous {
                // After a sliver (a step cut at a communication point or at the
                // caller's event) the history is dropped rather than the step held to
                // twice the sliver: implicit Euler at the full step.
                if *hp < 0.1 * h {
                    self.previous = None;
                } else {
                    h = h.min(MAX_RATIO * hp);
                }
            }
            h = landing(h, remaining, *t, settings.min_step)?;
            // ψ and β of the step: BDF2 with a history, implicit Euler without.
            let (psi, beta, constant) = match &self.previous {
                Some((xp, hp)) => {
                    let w = h / hp;
                    let c = 1.0 + 2.0 * w;
                    let local = -(1.0 + w).powi(2) / (6.0 * w * c);
                    let (a, b) = ((1.0 + w).powi(2) / c, w * w / c);
                    (x.zip_map(xp, |x, xp| x * a - xp * b), h * (1.0 + w) / c, local / (local + 1.0 / 12.0))
                }
                None => (x.clone(), h, 1.0),
            };
            if !self.newton.factor(beta, sys.second_order()) {
                if !self.newton.renew(sys, x, &mut fresh_jac) {
                    self.h = 0.25 * h;
                }
                continue;
            }
            // The predictor: the quadratic through the previous point with the current
            // point and slope (third-order accurate) while the solution is smooth (the
            // last step's Newton contracted fast), else the tangent: across a contact
            // jump the history's curvature would throw the guess off.
            let guess = match &self.previous {
                Some((xp, hp)) if smooth => {
                    let (hp, h2) = (*hp, h * h);
                    x.zip_zip_map(xp, &f0, |x, xp, f| x + f * h + (xp - x + f * hp) / (hp * hp) * h2)
                }
                _ => x.zip_map(&f0, |x, f| x + f * h),
            };
            let Some((y, rate)) = self.newton.iterate(sys, &psi, guess, beta, x, rtol) else {
                self.newton.stats.rejected += 1;
                smooth = false;
                // Newton failed: refresh the Jacobian first, then shrink the step.
                if !self.newton.renew(sys, x, &mut fresh_jac) {
                    self.h = 0.25 * h;
                }
                continue;
            };
            let f1 = y.zip_map(&psi, |y, p| (y - p) / beta);
            // The difference to the trapezoidal rule over the same step.
            let mut raw = y.zip_zip_map(x, &f0, |y, x, f0| y - x - f0 * (0.5 * h));
            raw.zip_apply(&f1, |e, f1| *e = (*e - f1 * (0.5 * h)) * constant);
            let order = if self.previous.is_some() { 3.0 } else { 2.0 };
            let clamped_below = (0.9 / MAX_RATIO).powf(order);
            let err = self.newton.filtered_error(raw, x, &y, rtol, clamped_below);
            if !err.is_finite() {
                self.h = 0.25 * h;
                if self.h < settings.min_step {
                    return Err(StepFailure::NotFinite { t: *t });
                }
                continue;
            }
            let factor = if err == 0.0 { MAX_RATIO } else { (0.9 * err.powf(-1.0 / order)).clamp(0.2, MAX_RATIO) };
            if err > 1.0 {
                self.newton.stats.rejected += 1;
                self.h = h * factor.min(0.9);
                smooth = false;
                continue;
            }
            smooth = rate <= SMOOTH_RATE;
            check(&y).map_err(|reason| StepFailure::Invalid { t: *t + h, reason })?;
            self.newton.stats.steps += 1;
            self.previous = Some((std::mem::replace(x, y), h));
            *t = if h == remaining { t_end } else { *t + h };
            f0 = f1;
            // Keep the step proposal unless it is the truncated last one.
            if h != remaining || factor < 1.0 {
                self.h = h * factor;
            }
            fresh_jac = self.newton.after_step(sys, x, rate, *t < t_end);
        }
        self.slope = Some(f0);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_systems::{Oscillator, Stiff};
    use super::*;
    use nalgebra::{Const, Vector2};

    fn run<S: OdeSystem<Const<2>>>(sys: &S, x0: Vector2<f64>, t_end: f64, rtol: f64, comm: f64) -> (Vector2<f64>, Statistics) {
        let mut solver = Bdf2::new(Vector2::new(1.0, 1.0), 1e-4);
        let settings = Settings { rtol, max_step: 0.1, min_step: 1e-12 };
        let (mut x, mut t) = (x0, 0.0);
        while t < t_end - 1e-12 {
            solver.advance(sys, &mut x, &mut t, comm, &settings, |_| Ok(())).expect("advances");
        }
        (x, solver.statistics())
    }

    #[test]
    fn harmonic_oscillator_converges_with_tolerance() {
        // The global error falls with the tolerance (second order: about 10^(2/3) per
        // decade of a per-step error control).
        let exact = Vector2::new(10f64.cos(), -10f64.sin());
        let errors: Vec<f64> = [1e-4, 1e-6, 1e-8].iter().map(|&r| (run(&Oscillator, Vector2::new(1.0, 0.0), 10.0, r, 0.5).0 - exact).norm()).collect();
        assert!(errors[0] < 2e-2, "{errors:?}");
        assert!(errors[1] < errors[0] / 3.0 && errors[2] < errors[1] / 3.0, "{errors:?}");
        assert!(errors[2] < 1e-4, "{errors:?}");
    }

    #[test]
    fn very_stiff_problem_is_stable_and_accurate() {
        let (x, _) = run(&Stiff { lambda: -1e6 }, Vector2::new(0.0, 0.0), 2.0, 1e-6, 0.01);
        assert!((x[0] - 2f64.sin()).abs() < 1e-6, "{}", x[0] - 2f64.sin());
    }

    #[test]
    fn small_communication_steps_cost_one_evaluation_each() {
        // Steps pinned to the communication step: one Newton evaluation per step once
        // the contraction rate is known (TR-BDF2 needs two).
        let n = 2000;
        let (_, stats) = run(&Oscillator, Vector2::new(1.0, 0.0), n as f64 * 1e-3, 1e-4, 1e-3);
        // A few more from the first step of 0.1 ms growing to the communication step.
        assert!(stats.steps >= n as u64 && stats.steps < n as u64 + 10, "{stats:?}");
        let per_step = (stats.evaluations - stats.jacobians * 3) as f64 / stats.steps as f64;
        assert!(per_step < 1.05, "{per_step} evaluations per step");
    }

    #[test]
    fn a_sliver_span_does_not_hold_the_steps_after_it() {
        // A span cut at an event just before a communication point: the steps after
        // it are not limited to twice the sliver (which would fall below min_step).
        let mut solver = Bdf2::new(Vector2::new(1.0, 1.0), 1e-3);
        let settings = Settings { rtol: 1e-4, max_step: 0.01, min_step: 1e-8 };
        let (mut x, mut t) = (Vector2::new(1.0, 0.0), 0.0);
        solver.advance(&Oscillator, &mut x, &mut t, 0.0999999999999, &settings, |_| Ok(())).expect("advances");
        solver.advance(&Oscillator, &mut x, &mut t, 1e-13, &settings, |_| Ok(())).expect("advances the sliver");
        solver.advance(&Oscillator, &mut x, &mut t, 0.9, &settings, |_| Ok(())).expect("advances after the sliver");
        assert!((x - Vector2::new(1f64.cos(), -1f64.sin())).norm() < 1e-3, "{x}");
    }

    /// ẋ = u with the input u changed at every communication point.
    struct Held {
        u: f64,
    }
    impl OdeSystem<Const<2>> for Held {
        fn rhs(&self, x: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(self.u, -x[1])
        }
    }

    #[test]
    fn inputs_act_as_held_from_the_communication_point() {
        // The distance is the sum of u·h over the steps (zero-order hold), as with a
        // one-step method: the history follows the new input.
        let mut solver = Bdf2::new(Vector2::new(1.0, 1.0), 1e-3);
        let settings = Settings { rtol: 1e-6, max_step: 0.01, min_step: 1e-12 };
        let (mut x, mut t, mut sum) = (Vector2::new(0.0, 1.0), 0.0, 0.0);
        for k in 0..500 {
            let sys = Held { u: 10.0 + 0.03 * k as f64 };
            if k > 0 {
                solver.inputs_changed();
            }
            solver.advance(&sys, &mut x, &mut t, 1e-3, &settings, |_| Ok(())).expect("advances");
            sum += sys.u * 1e-3;
        }
        assert!((x[0] - sum).abs() < 1e-12 * sum, "{} against {sum}", x[0]);
    }

    #[test]
    fn second_order_at_a_fixed_step() {
        // Steps pinned by max_step: halving h quarters the error (order 2), the error
        // constant of BDF2 included (−2/9 h³ x‴ per step on x'' = −x).
        let err = |h: f64| {
            let mut solver = Bdf2::new(Vector2::new(1.0, 1.0), h);
            let settings = Settings { rtol: 1.0, max_step: h, min_step: 1e-12 };
            let (mut x, mut t) = (Vector2::new(1.0, 0.0), 0.0);
            solver.advance(&Oscillator, &mut x, &mut t, 1.0, &settings, |_| Ok(())).expect("advances");
            (x - Vector2::new(1f64.cos(), -1f64.sin())).norm()
        };
        let ratio = err(0.01) / err(0.005);
        assert!((ratio - 4.0).abs() < 0.4, "error ratio {ratio}");
    }

    #[test]
    fn state_round_trip_continues_bit_identically() {
        let settings = Settings { rtol: 1e-6, max_step: 0.1, min_step: 1e-12 };
        let mut a = Bdf2::new(Vector2::new(1.0, 1.0), 1e-4);
        let (mut x, mut t) = (Vector2::new(1.0, 0.0), 0.0);
        a.advance(&Oscillator, &mut x, &mut t, 0.3, &settings, |_| Ok(())).expect("advances");
        let mut w = StateWriter::new();
        a.write(&mut w);
        let bytes = w.into_inner();
        let mut b = Bdf2::read(Vector2::new(1.0, 1.0), &mut StateReader::new(&bytes)).expect("reads");
        let (mut xa, mut ta, mut xb, mut tb) = (x, t, x, t);
        a.advance(&Oscillator, &mut xa, &mut ta, 0.7, &settings, |_| Ok(())).expect("advances");
        b.advance(&Oscillator, &mut xb, &mut tb, 0.7, &settings, |_| Ok(())).expect("advances");
        assert_eq!(xa, xb);
    }
}
