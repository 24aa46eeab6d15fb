//! TR-BDF2: an L-stable, stiffly accurate, second-order singly diagonally implicit
//! Runge–Kutta method (Bank et al. 1985) with the embedded third-order companion of
//! Hosea & Shampine (1996, "Analysis and implementation of TR-BDF2", Appl. Numer.
//! Math. 20), adaptive step size, simplified Newton iterations and Jacobian reuse.
//!
//! Butcher tableau (γ = 2 − √2, d = γ/2, w = √2/4):
//! ```text
//!  0  |  0   0   0
//!  γ  |  d   d   0
//!  1  |  w   w   d
//! ----+-------------
//!  b  |  w   w   d        (second order, = last row: stiffly accurate)
//!  b̂  | (1−w)/3 (3w+1)/3 d/3   (third order)
//! ```
//! The error estimate is filtered through (I − h d J)⁻¹ (Shampine), so that stiff
//! components do not inflate it. Creep forces make the wheelset equations very stiff
//! at low speed (eigenvalues ≈ −2 f22/(m V)), which is why an implicit method is used.

use super::newton::{landing, Newton, Statistics};
use super::OdeSystem;
use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};
use railfmu_fmi::state::{StateReader, StateWriter};

const SQRT2: f64 = std::f64::consts::SQRT_2;
const D: f64 = 1.0 - SQRT2 / 2.0;
const W: f64 = SQRT2 / 4.0;
const BHAT: [f64; 3] = [(1.0 - W) / 3.0, (3.0 * W + 1.0) / 3.0, D / 3.0];
const B: [f64; 3] = [W, W, D];
/// Largest ratio of the next step to the last accepted one.
const MAX_GROWTH: f64 = 5.0;

/// Tunable settings of the integrator.
#[derive(Clone, Copy, Debug)]
pub struct Settings {
    /// Relative tolerance (from `fmi2SetupExperiment`).
    pub rtol: f64,
    /// Largest step the integrator may take [s].
    pub max_step: f64,
    /// Smallest step before the integrator gives up [s].
    pub min_step: f64,
}

/// The integrator could not advance (the caller keeps the last valid state).
#[derive(Clone, Debug, PartialEq)]
pub enum StepFailure {
    /// The step size fell below `min_step` (the equations are too stiff or singular).
    StepTooSmall { t: f64, h: f64 },
    /// The state or its derivative is not finite.
    NotFinite { t: f64 },
    /// The model's own check rejected the state reached at `t`.
    Invalid { t: f64, reason: String },
}

/// Integrator memory over a state of dimension `Dm` (a fixed size for the wheelset,
/// `Dyn` for a vehicle from a file); part of the FMU state ([`Self::write`]), so that
/// a restored run continues bit-identically.
#[derive(Clone, Debug)]
pub struct TrBdf2<Dm: Dim>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    /// Step size to try next.
    h: f64,
    /// The stages' Newton solver (Jacobian, factors, contraction rate).
    newton: Newton<Dm>,
    /// f(x) at the current state ("first same as last"), kept across calls while the
    /// caller's inputs stay the same; the caller clears it when they change.
    fsal: Option<OVector<f64, Dm>>,
}

impl<Dm: Dim> TrBdf2<Dm>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    pub fn new(scale: OVector<f64, Dm>, h0: f64) -> Self {
        TrBdf2 { h: h0, newton: Newton::new(scale), fsal: None }
    }

    /// The work done since the integrator was made or restored.
    pub fn statistics(&self) -> Statistics {
        self.newton.stats
    }

    /// Forgets f(x) of the current state (the inputs changed).
    pub fn forget_derivative(&mut self) {
        self.fsal = None;
    }

    /// Forgets the Jacobian (the parameters changed).
    pub fn forget_jacobian(&mut self) {
        self.newton.jac_valid = false;
    }

    /// Writes the integrator's memory: step size, Newton solver and f(x).
    pub fn write(&self, w: &mut StateWriter) {
        w.f64(self.h);
        self.newton.write(w);
        w.bool(self.fsal.is_some());
        if let Some(f) = &self.fsal {
            w.f64s(f.as_slice());
        }
    }

    /// Restores what [`Self::write`] wrote, for a state of the dimension of `scale`.
    pub fn read(scale: OVector<f64, Dm>, r: &mut StateReader) -> Result<Self, String> {
        let h = r.f64()?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("integrator step {h} s in the state is not a positive number"));
        }
        let newton = Newton::read(scale, r)?;
        let fsal = if r.bool()? {
            let mut f = newton.scale.clone();
            r.f64s_into(f.as_mut_slice())?;
            Some(f)
        } else {
            None
        };
        Ok(TrBdf2 { h, newton, fsal })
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
        let mut k1 = match self.fsal.take() {
            Some(k) => k,
            None => {
                self.newton.stats.evaluations += 1;
                sys.rhs(x)
            }
        };
        if !k1.iter().all(|v| v.is_finite()) {
            return Err(StepFailure::NotFinite { t: *t });
        }
        let mut fresh_jac = false;
        if !self.newton.jac_valid {
            self.newton.update_jacobian(sys, x);
            fresh_jac = true;
        }
        while *t < t_end {
            let remaining = t_end - *t;
            let mut h = self.h.min(settings.max_step);
            h = landing(h, remaining, *t, settings.min_step)?;
            let hd = h * D;
            if !self.newton.factor(hd, sys.second_order()) {
                if !self.newton.renew(sys, x, &mut fresh_jac) {
                    self.h = 0.25 * h;
                }
                continue;
            }
            // Stage 2 (trapezoidal rule to t + γh).
            let psi2 = &*x + &k1 * hd;
            let stage2 = self.newton.iterate(sys, &psi2, &*x + &k1 * (2.0 * hd), hd, x, rtol);
            let stage = stage2.and_then(|(y2, r2)| {
                let k2 = (y2 - &psi2) / hd;
                // Stage 3 (BDF2 to t + h).
                let psi3 = &*x + (&k1 + &k2) * (W * h);
                let guess = &psi3 + &k2 * hd;
                self.newton.iterate(sys, &psi3, guess, hd, x, rtol).map(|(y3, r3)| (k2, y3, psi3, r2.max(r3)))
            });
            let Some((k2, y3, psi3, rate)) = stage else {
                self.newton.stats.rejected += 1;
                // Newton failed: refresh the Jacobian first, then shrink the step.
                if !self.newton.renew(sys, x, &mut fresh_jac) {
                    self.h = 0.25 * h;
                }
                continue;
            };
            let k3 = (&y3 - psi3) / hd;
            let est = (&k1 * (B[0] - BHAT[0]) + &k2 * (B[1] - BHAT[1]) + &k3 * (B[2] - BHAT[2])) * h;
            let err = self.newton.filtered_error(est, x, &y3, rtol, (0.9 / MAX_GROWTH).powi(3));
            if !err.is_finite() {
                self.h = 0.25 * h;
                if self.h < settings.min_step {
                    return Err(StepFailure::NotFinite { t: *t });
                }
                continue;
            }
            let factor = if err == 0.0 { MAX_GROWTH } else { (0.9 / err.cbrt()).clamp(0.2, MAX_GROWTH) };
            if err > 1.0 {
                self.newton.stats.rejected += 1;
                self.h = h * factor.min(0.9);
                continue;
            }
            check(&y3).map_err(|reason| StepFailure::Invalid { t: *t + h, reason })?;
            self.newton.stats.steps += 1;
            *x = y3;
            *t = if h == remaining { t_end } else { *t + h };
            k1 = k3;
            // Keep the step proposal unless it is the truncated last one.
            if h != remaining || factor < 1.0 {
                self.h = h * factor;
            }
            fresh_jac = self.newton.after_step(sys, x, rate, *t < t_end);
        }
        self.fsal = Some(k1);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_systems::{Oscillator, Stiff};
    use super::*;
    use nalgebra::{Const, Vector2};

    fn run<S: OdeSystem<Const<2>>>(sys: &S, x0: Vector2<f64>, t_end: f64, rtol: f64, comm: f64) -> Vector2<f64> {
        let mut s = TrBdf2::new(Vector2::new(1.0, 1.0), 1e-3);
        let mut x = x0;
        let mut t = 0.0;
        let settings = Settings { rtol, max_step: 1.0, min_step: 1e-12 };
        let n = (t_end / comm).round() as usize;
        for _ in 0..n {
            s.advance(sys, &mut x, &mut t, comm, &settings, |_| Ok(())).unwrap();
        }
        assert!((t - t_end).abs() < 1e-12);
        x
    }

    #[test]
    fn harmonic_oscillator_converges_with_tolerance() {
        let exact = Vector2::new(10f64.cos(), -10f64.sin());
        let errs: Vec<f64> = [1e-4, 1e-6, 1e-8].iter().map(|&tol| (run(&Oscillator, Vector2::new(1.0, 0.0), 10.0, tol, 0.5) - exact).norm()).collect();
        // Second order under per-step error control: global error ∝ tol^(2/3), so each
        // factor 100 on the tolerance gains about 20 on the error.
        assert!(errs[0] < 1e-2 && errs[1] < errs[0] / 10.0 && errs[2] < errs[1] / 10.0, "{errs:?}");
    }

    #[test]
    fn very_stiff_problem_is_stable_and_accurate() {
        let sys = Stiff { lambda: -1e6 };
        // 1 ms communication steps, as a master would call.
        let x = run(&sys, Vector2::new(0.0, 0.0), 2.0, 1e-6, 1e-3);
        assert!((x[0] - 2f64.sin()).abs() < 1e-6, "{}", x[0] - 2f64.sin());
    }
}
