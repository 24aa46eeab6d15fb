//! The generalised-α time integrator of second-order systems `M a + C v + f(q) = f_ext`,
//! shared by the catenary and the pantograph so that both halves of their coupled
//! step advance with the same method.
//!
//! Chung & Hulbert 1993 ("A time integration algorithm for structural dynamics with
//! improved numerical dissipation: the generalized-α method", J. Appl. Mech. 60(2),
//! 371–375) give the coefficients from the spectral radius at infinite frequency
//! ρ∞ ∈ [0, 1]: `αm = (2ρ∞−1)/(ρ∞+1)`, `αf = ρ∞/(ρ∞+1)`, `γ = ½ − αm + αf`,
//! `β = ¼(1 − αm + αf)²`. They are used in the form of Arnold & Brüls 2007
//! ("Convergence of the generalized-α scheme for constrained mechanical systems",
//! Multibody Syst. Dyn. 18, 185–202): the equations of motion hold at the end of the
//! step, `M a_{n+1} + C v_{n+1} + f(q_{n+1}) = f_ext(t_{n+1})`, and Newmark's update
//! runs on a pseudo-acceleration `â`:
//!
//! * `q_{n+1} = q_n + h v_n + h²(½ − β) â_n + h² β â_{n+1}`,
//! * `v_{n+1} = v_n + h(1 − γ) â_n + h γ â_{n+1}`,
//! * `(1 − αm) â_{n+1} + αm â_n = (1 − αf) a_{n+1} + αf a_n`.
//!
//! Forces (a contact force, a Lagrange multiplier) then act at `t_{n+1}` with weight
//! one, which removes the alternating mode that the force-averaging form of Chung &
//! Hulbert adds to a constraint's multiplier; a moving constraint still needs
//! `ρ∞ < 1` (see `catenary::dynamics`). `ρ∞ = 1` is the trapezoidal
//! rule (Newmark β = ¼, γ = ½, `â = a`), without numerical dissipation; `ρ∞ < 1`
//! damps the highest frequencies and stays second-order accurate.
//!
//! [`Motion`] holds the integrator's state `(q, v, a, â)` and serialises it; the
//! system (which alone knows `M`, `C` and `f`) solves for `q_{n+1}` with the affine
//! end-of-step velocity and acceleration ([`Motion::end_of_step`]) and hands it back
//! ([`Motion::advance`]). The step size may change from one step to the next: the
//! update holds for any `h`, its memory `(a, â)` is that of the end of the last step.

use crate::math::simd::with_avx2;
use railfmu_fmi::state::{StateReader, StateWriter};

/// The coefficients of the method for one ρ∞.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneralizedAlpha {
    rho_inf: f64,
    am: f64,
    af: f64,
    beta: f64,
    gamma: f64,
}

impl GeneralizedAlpha {
    /// The coefficients for spectral radius `rho_inf` (checked by the callers to lie
    /// in [0, 1]).
    pub fn new(rho_inf: f64) -> GeneralizedAlpha {
        let am = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
        let af = rho_inf / (rho_inf + 1.0);
        let gamma = 0.5 - am + af;
        let beta = 0.25 * (1.0 - am + af) * (1.0 - am + af);
        GeneralizedAlpha { rho_inf, am, af, beta, gamma }
    }

    /// The spectral radius at infinite frequency it was made for.
    pub fn rho_inf(&self) -> f64 {
        self.rho_inf
    }

    /// The trapezoidal rule (ρ∞ = 1).
    pub fn trapezoidal() -> GeneralizedAlpha {
        GeneralizedAlpha::new(1.0)
    }

    /// Checks ρ∞.
    pub fn validate(rho_inf: f64) -> Result<(), String> {
        if (0.0..=1.0).contains(&rho_inf) {
            Ok(())
        } else {
            Err(format!("solver.rho_inf must lie in [0, 1], or be -1 for the formulation's default (got {rho_inf})"))
        }
    }

    /// Weight of the mass matrix in the step's effective matrix relative to the
    /// stiffness, `(1 − αm) / ((1 − αf) β h²)`: the derivative of `a_{n+1}` by `q_{n+1}`.
    #[inline]
    pub fn mass_weight(&self, h: f64) -> f64 {
        (1.0 - self.am) / ((1.0 - self.af) * self.beta * h * h)
    }

    /// Weight of the damping matrix, `γ / (β h)`: the derivative of `v_{n+1}` by `q_{n+1}`.
    #[inline]
    pub fn damping_weight(&self, h: f64) -> f64 {
        self.gamma / (self.beta * h)
    }

    /// The update for step `h`, with its constants computed once.
    pub fn with_step(&self, h: f64) -> Update {
        Update { h, hb: h * h * (0.5 - self.beta), ib: 1.0 / (self.beta * h * h), iaf: 1.0 / (1.0 - self.af), am: self.am, af: self.af, gamma: self.gamma }
    }
}

/// Newmark's update of one step of length `h` (see the module): its constants
/// divided out once, since a division per coordinate and step would cost more than
/// the rest of the update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Update {
    h: f64,
    /// h²(½ − β)
    hb: f64,
    /// 1 / (β h²)
    ib: f64,
    /// 1 / (1 − αf)
    iaf: f64,
    am: f64,
    af: f64,
    gamma: f64,
}

impl Update {
    /// The end-of-step pseudo-acceleration, velocity and acceleration
    /// `(â_{n+1}, v_{n+1}, a_{n+1})` of one coordinate for its end-of-step value `q1`
    /// and its state `(q, v, a, â)` at the start.
    #[inline(always)]
    pub fn end_of_step(&self, q1: f64, q: f64, v: f64, a: f64, ah: f64) -> (f64, f64, f64) {
        let ah1 = (q1 - q - self.h * v - self.hb * ah) * self.ib;
        let v1 = v + self.h * ((1.0 - self.gamma) * ah + self.gamma * ah1);
        let a1 = ((1.0 - self.am) * ah1 + self.am * ah - self.af * a) * self.iaf;
        (ah1, v1, a1)
    }

    /// The predictor of a step, `q + h v + ½h² â` (constant pseudo-acceleration; for
    /// a linear system any start is exact after one solve).
    #[inline(always)]
    pub fn predict(&self, q: f64, v: f64, ah: f64) -> f64 {
        q + self.h * v + 0.5 * self.h * self.h * ah
    }
}

/// The state of a second-order system under the method: coordinates `q`, velocities
/// `v`, accelerations `a` and pseudo-accelerations `â` (Arnold & Brüls 2007), all at
/// the end of the last step. `(a, â)` are the method's memory; at ρ∞ = 1 they stay
/// equal.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    method: GeneralizedAlpha,
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    ah: Vec<f64>,
}

impl Motion {
    /// At rest at `q` (v = a = â = 0).
    pub fn at_rest(method: GeneralizedAlpha, q: &[f64]) -> Motion {
        let n = q.len();
        Motion { method, q: q.to_vec(), v: vec![0.0; n], a: vec![0.0; n], ah: vec![0.0; n] }
    }

    pub fn method(&self) -> GeneralizedAlpha {
        self.method
    }

    /// Number of coordinates.
    pub fn len(&self) -> usize {
        self.q.len()
    }

    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }

    pub fn q(&self) -> &[f64] {
        &self.q
    }

    pub fn v(&self) -> &[f64] {
        &self.v
    }

    pub fn a(&self) -> &[f64] {
        &self.a
    }

    /// Back to rest at `q` (of the same length).
    pub fn rest_at(&mut self, q: &[f64]) {
        self.q.copy_from_slice(q);
        self.v.iter_mut().for_each(|x| *x = 0.0);
        self.a.iter_mut().for_each(|x| *x = 0.0);
        self.ah.iter_mut().for_each(|x| *x = 0.0);
    }

    /// Sets the coordinates and velocities (initial conditions).
    pub fn set_position(&mut self, q: &[f64], v: &[f64]) {
        self.q.copy_from_slice(q);
        self.v.copy_from_slice(v);
    }

    /// Sets the accelerations that the equations of motion give for the current `q`
    /// and `v`, and the pseudo-accelerations to them: the method's start (Arnold &
    /// Brüls 2007, `â_0 = a_0`), also after a discontinuous input.
    pub fn set_acceleration(&mut self, a: &[f64]) {
        self.a.copy_from_slice(a);
        self.ah.copy_from_slice(a);
    }

    /// The predictor of a step `h` into `q1`: `q + h v + ½h² â` (constant
    /// pseudo-acceleration; for a linear system any start is exact after one solve).
    pub fn predict(&self, h: f64, q1: &mut [f64]) {
        let u = self.method.with_step(h);
        for (q1, ((q, v), ah)) in q1.iter_mut().zip(self.q.iter().zip(&self.v).zip(&self.ah)) {
            *q1 = u.predict(*q, *v, *ah);
        }
    }

    /// [`Self::predict`] into `q1` and [`Self::end_of_step`] there into `v1`, `a1`,
    /// in one pass over the coordinates (the same arithmetic, so the same bits).
    pub fn predict_with_rates(&self, h: f64, q1: &mut [f64], v1: &mut [f64], a1: &mut [f64]) {
        let u = self.method.with_step(h);
        let n = self.q.len();
        let (q0, v0, a0, ah0) = (&self.q[..n], &self.v[..n], &self.a[..n], &self.ah[..n]);
        let (q1, v1, a1) = (&mut q1[..n], &mut v1[..n], &mut a1[..n]);
        with_avx2!({
            for i in 0..n {
                let q = u.predict(q0[i], v0[i], ah0[i]);
                let (_, v, a) = u.end_of_step(q, q0[i], v0[i], a0[i], ah0[i]);
                (q1[i], v1[i], a1[i]) = (q, v, a);
            }
        });
    }

    /// The end-of-step velocities `v1` and accelerations `a1` of a step `h` that ends
    /// at `q1`: Newmark's update above, affine in `q1`.
    pub fn end_of_step(&self, h: f64, q1: &[f64], v1: &mut [f64], a1: &mut [f64]) {
        let u = self.method.with_step(h);
        let n = self.q.len();
        let (q1, q0, v0, a0, ah0) = (&q1[..n], &self.q[..n], &self.v[..n], &self.a[..n], &self.ah[..n]);
        let (v1, a1) = (&mut v1[..n], &mut a1[..n]);
        with_avx2!({
            for i in 0..n {
                let (_, v, a) = u.end_of_step(q1[i], q0[i], v0[i], a0[i], ah0[i]);
                v1[i] = v;
                a1[i] = a;
            }
        });
    }

    /// Accepts the step `h` that ends at `q1`: the state moves to the end of the step,
    /// and `q1` receives the old coordinates (a scratch vector for the next step).
    pub fn advance(&mut self, h: f64, q1_vec: &mut Vec<f64>) {
        let u = self.method.with_step(h);
        let n = self.q.len();
        let (q1, q0, v, a, ah) = (&q1_vec[..n], &self.q[..n], &mut self.v[..n], &mut self.a[..n], &mut self.ah[..n]);
        // (Indexed slices of one length, so that the loop vectorises.)
        with_avx2!({
            for i in 0..n {
                (ah[i], v[i], a[i]) = u.end_of_step(q1[i], q0[i], v[i], a[i], ah[i]);
            }
        });
        std::mem::swap(&mut self.q, q1_vec);
    }

    /// Writes `q, v, a, â` (the coefficients follow from the parameters).
    pub fn write(&self, w: &mut StateWriter) {
        for x in [&self.q, &self.v, &self.a, &self.ah] {
            w.f64s(x);
        }
    }

    /// Restores what [`Self::write`] wrote, for the same number of coordinates.
    pub fn read(&mut self, r: &mut StateReader) -> Result<(), String> {
        for x in [&mut self.q, &mut self.v, &mut self.a, &mut self.ah] {
            r.f64s_into(x)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rho_one_is_the_trapezoidal_rule() {
        let g = GeneralizedAlpha::trapezoidal();
        assert!((g.am - 0.5).abs() < 1e-15 && (g.af - 0.5).abs() < 1e-15);
        assert!((g.beta - 0.25).abs() < 1e-15 && (g.gamma - 0.5).abs() < 1e-15);
        // With â = a the update keeps â = a.
        let (ah1, _, a1) = g.with_step(1e-3).end_of_step(1.0e-6, 0.0, 1e-3, 0.3, 0.3);
        assert!((ah1 - a1).abs() < 1e-12);
    }

    /// The amplification of the undamped oscillator u″ + ω²u = 0 over one step has
    /// spectral radius ρ∞ as ωh → ∞ and next to none at small ωh (Chung & Hulbert
    /// 1993, Fig. 1).
    #[test]
    fn spectral_radius_at_large_and_small_steps() {
        fn radius(g: &GeneralizedAlpha, wh: f64) -> f64 {
            // Propagate (q, v, a, â) from a unit displacement, renormalising every step,
            // and average the growth per step over the second half (at ωh → ∞ the
            // eigenvalue −ρ∞ is triple, a Jordan block, whose polynomial factor fades
            // from the average only slowly).
            let (h, w2) = (1.0, wh * wh);
            let (mut q, mut v, mut a, mut ah) = (1.0, 0.0, -w2, -w2);
            let norm = |q: f64, v: f64, a: f64, ah: f64| (q * q * w2 + v * v + (a * a + ah * ah) / w2).sqrt();
            let (steps, mut log_growth) = (4000, 0.0);
            let (mw, u) = (g.mass_weight(h), g.with_step(h));
            for k in 0..steps {
                let before = norm(q, v, a, ah);
                // M a1 + K q1 = 0 with a1 affine in q1.
                let (_, _, a_at_zero) = u.end_of_step(0.0, q, v, a, ah);
                let q1 = -a_at_zero / (mw + w2);
                let (ah1, v1, a1) = u.end_of_step(q1, q, v, a, ah);
                let after = norm(q1, v1, a1, ah1);
                if k >= steps / 2 {
                    log_growth += (after / before).max(1e-300).ln();
                }
                (q, v, a, ah) = (q1 / after, v1 / after, a1 / after, ah1 / after);
            }
            (log_growth / (steps / 2) as f64).exp()
        }
        for rho in [0.0, 0.5, 0.8, 1.0] {
            let g = GeneralizedAlpha::new(rho);
            let big = radius(&g, 1e4);
            assert!((big - rho).abs() < 0.01, "ρ∞ {rho}: radius {big} at ωh = 1e4");
            let small = radius(&g, 0.05);
            // Dissipation at 125 steps per period: at most 0.05 % per step (0.017 % at ρ∞ = 0).
            assert!(small <= 1.0 + 1e-12 && small > 1.0 - 5e-4, "ρ∞ {rho}: radius {small} at ωh = 0.05");
        }
    }

    /// A step taken through `Motion` equals the scalar update, the state round-trips
    /// through its serialisation, and a changed step size keeps the method's memory.
    /// The loops over the coordinates, compiled for AVX2 where the CPU has it, give
    /// the bits of the scalar update (a length that fills whole vectors and leaves
    /// a remainder).
    #[test]
    fn vector_loops_give_the_scalar_bits() {
        let g = GeneralizedAlpha::new(0.2);
        let n = 37;
        let f = |k: f64| (0..n).map(|i| (i as f64 * k).sin()).collect::<Vec<f64>>();
        let mut m = Motion::at_rest(g, &f(0.3));
        m.set_position(&f(0.3), &f(0.7));
        m.set_acceleration(&f(1.1));
        m.ah = f(1.9);
        let h = 1.3e-3;
        let u = g.with_step(h);
        let (mut q1, mut v1, mut a1) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        m.predict_with_rates(h, &mut q1, &mut v1, &mut a1);
        for i in 0..n {
            let q = u.predict(m.q[i], m.v[i], m.ah[i]);
            let (_, v, a) = u.end_of_step(q, m.q[i], m.v[i], m.a[i], m.ah[i]);
            assert_eq!((q1[i].to_bits(), v1[i].to_bits(), a1[i].to_bits()), (q.to_bits(), v.to_bits(), a.to_bits()), "entry {i}");
        }
        let mut q1 = f(0.31);
        let expected: Vec<_> = (0..n).map(|i| u.end_of_step(q1[i], m.q[i], m.v[i], m.a[i], m.ah[i])).collect();
        m.advance(h, &mut q1);
        for (i, e) in expected.iter().enumerate() {
            assert_eq!((m.ah[i].to_bits(), m.v[i].to_bits(), m.a[i].to_bits()), (e.0.to_bits(), e.1.to_bits(), e.2.to_bits()), "entry {i}");
        }
    }

    #[test]
    fn motion_steps_and_round_trips() {
        let g = GeneralizedAlpha::new(0.3);
        let mut m = Motion::at_rest(g, &[1.0, 2.0]);
        m.set_position(&[1.0, 2.0], &[0.1, -0.2]);
        m.set_acceleration(&[-1.0, 0.5]);
        for h in [1e-3, 1.5e-3, 1e-3] {
            let mut q1 = vec![0.0; 2];
            m.predict(h, &mut q1);
            let (mut qp, mut vp, mut ap, mut v0, mut a0) = (vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![0.0; 2]);
            m.predict_with_rates(h, &mut qp, &mut vp, &mut ap);
            m.end_of_step(h, &q1, &mut v0, &mut a0);
            assert_eq!((&qp, &vp, &ap), (&q1, &v0, &a0));
            q1[0] += 1e-7;
            let (mut v1, mut a1) = (vec![0.0; 2], vec![0.0; 2]);
            m.end_of_step(h, &q1, &mut v1, &mut a1);
            let expected: Vec<_> = (0..2).map(|i| g.with_step(h).end_of_step(q1[i], m.q[i], m.v[i], m.a[i], m.ah[i])).collect();
            m.advance(h, &mut q1);
            for i in 0..2 {
                assert_eq!((m.ah[i], m.v[i], m.a[i]), expected[i]);
                assert_eq!((v1[i], a1[i]), (expected[i].1, expected[i].2));
            }
        }
        let mut w = StateWriter::new();
        m.write(&mut w);
        let bytes = w.into_inner();
        let mut back = Motion::at_rest(g, &[0.0, 0.0]);
        back.read(&mut StateReader::new(&bytes)).unwrap();
        assert_eq!(back, m);
        assert!(Motion::at_rest(g, &[0.0]).read(&mut StateReader::new(&bytes)).is_err());
    }
}
