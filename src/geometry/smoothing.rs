//! Reinsch's smoothing spline (C. H. Reinsch, "Smoothing by spline functions",
//! *Numerische Mathematik* 10, 177–183, 1967; in matrix form Green & Silverman,
//! *Nonparametric Regression and Generalized Linear Models*, 1994, Section 2.3).
//!
//! Among all functions with square-integrable second derivative, the natural cubic
//! spline g with nodes xᵢ minimises
//!   Σ wᵢ (yᵢ − g(xᵢ))² + λ ∫ g″² dx,
//! λ ≥ 0 [units of w·x³]. With hᵢ = xᵢ₊₁ − xᵢ, the tridiagonal n × (n − 2) matrix Q
//! (column j: 1/hⱼ₋₁, −1/hⱼ₋₁ − 1/hⱼ, 1/hⱼ in rows j − 1, j, j + 1) and the
//! (n − 2)-square tridiagonal R (diagonal (hⱼ₋₁ + hⱼ)/3, off-diagonal hⱼ/6), the
//! interior second derivatives γ = g″(xⱼ) solve the pentadiagonal, symmetric positive
//! definite system
//!   (R + λ QᵀW⁻¹Q) γ = Qᵀy,   then g = y − λ W⁻¹Q γ,
//! and g″ = 0 at the ends. λ = 0 gives the natural interpolating spline, λ → ∞ the
//! weighted least-squares straight line (the null space of Qᵀ). With p = 1/λ the
//! same system reads (QᵀW⁻¹Q + pR) u = Qᵀy, u = λγ, g = y − W⁻¹Qu, which stays
//! bounded as λ → ∞ and is used for λ > 1.
//!
//! Reinsch's own criterion fixes the fit instead of λ: the smoothest g with
//! F = Σ ((yᵢ − g(xᵢ))/δyᵢ)² ≤ S (wᵢ = 1/δyᵢ²; S within n ± √(2n) when δyᵢ are
//! the standard deviations of the data). F(p) = uᵀQᵀW⁻¹Qu falls monotonically from
//! the straight line's residual at p = 0 to 0 as p → ∞, with
//!   dF/dp = −2 (uᵀRu − p (Ru)ᵀ(QᵀW⁻¹Q + pR)⁻¹(Ru));
//! Newton's method from p = 0, as in Reinsch 1967, here on F(p)^(−1/2) = S^(−1/2)
//! (the form de Boor's SMOOTH uses, *A Practical Guide to Splines*, Chapter XIV),
//! finds the p with F = S.

use super::banded::PentadiagonalLdl;
use super::spline::{validate, CubicSpline, SplineError};

/// The matrices of the smoothing problem for one data set.
struct Reinsch<'a> {
    x: &'a [f64],
    y: &'a [f64],
    w: &'a [f64],
    h: Vec<f64>,
    /// Qᵀy
    qty: Vec<f64>,
    /// R: diagonal, first off-diagonal.
    r: (Vec<f64>, Vec<f64>),
    /// T = QᵀW⁻¹Q: diagonal, first and second off-diagonals.
    t: (Vec<f64>, Vec<f64>, Vec<f64>),
}

impl<'a> Reinsch<'a> {
    /// Needs n ≥ 3 (one interior node at least).
    fn new(x: &'a [f64], y: &'a [f64], w: &'a [f64]) -> Self {
        let n = x.len();
        let k = n - 2;
        let h: Vec<f64> = x.windows(2).map(|p| p[1] - p[0]).collect();
        let inv: Vec<f64> = h.iter().map(|h| 1.0 / h).collect();
        // Column j of Q (interior node j + 1): rows j, j + 1, j + 2.
        let q = |j: usize| [inv[j], -inv[j] - inv[j + 1], inv[j + 1]];
        let qty = (0..k).map(|j| (y[j + 2] - y[j + 1]) * inv[j + 1] - (y[j + 1] - y[j]) * inv[j]).collect();
        let r_diag = (0..k).map(|j| (h[j] + h[j + 1]) / 3.0).collect();
        let r_off = (0..k.saturating_sub(1)).map(|j| h[j + 1] / 6.0).collect();
        let mut t0 = vec![0.0; k];
        let mut t1 = vec![0.0; k.saturating_sub(1)];
        let mut t2 = vec![0.0; k.saturating_sub(2)];
        for j in 0..k {
            let c = q(j);
            t0[j] = (0..3).map(|i| c[i] * c[i] / w[j + i]).sum();
            if j + 1 < k {
                let d = q(j + 1); // rows j + 1 .. j + 3
                t1[j] = c[1] * d[0] / w[j + 1] + c[2] * d[1] / w[j + 2];
            }
            if j + 2 < k {
                let d = q(j + 2); // rows j + 2 .. j + 4
                t2[j] = c[2] * d[0] / w[j + 2];
            }
        }
        Reinsch { x, y, w, h, qty, r: (r_diag, r_off), t: (t0, t1, t2) }
    }

    /// Factors αR + βT and solves it for Qᵀy: (factors, u).
    fn solve(&self, alpha: f64, beta: f64) -> (PentadiagonalLdl, Vec<f64>) {
        let k = self.qty.len();
        let a: Vec<f64> = (0..k).map(|j| alpha * self.r.0[j] + beta * self.t.0[j]).collect();
        let b: Vec<f64> = (0..k.saturating_sub(1)).map(|j| alpha * self.r.1[j] + beta * self.t.1[j]).collect();
        let c: Vec<f64> = self.t.2.iter().map(|t| beta * t).collect();
        let ldl = PentadiagonalLdl::factor(&a, &b, &c)
            .expect("the profile's points are too dense or too irregular to be smoothed (the smoothing spline's system is not positive definite in floating point): thin the points or check their units");
        let mut u = self.qty.clone();
        ldl.solve(&mut u);
        (ldl, u)
    }

    /// (Q u)ᵢ for the interior vector u (zero at the ends).
    fn q_times(&self, u: &[f64]) -> Vec<f64> {
        let n = self.x.len();
        let at = |j: usize| if j >= 1 && j <= n - 2 { u[j - 1] } else { 0.0 };
        (0..n)
            .map(|i| {
                let mut s = 0.0;
                if i >= 1 {
                    s += at(i - 1) / self.h[i - 1];
                }
                if i + 1 < n {
                    s += at(i + 1) / self.h[i];
                }
                let mut diag = 0.0;
                if i >= 1 {
                    diag -= 1.0 / self.h[i - 1];
                }
                if i + 1 < n {
                    diag -= 1.0 / self.h[i];
                }
                s + diag * at(i)
            })
            .collect()
    }

    /// The spline for the solution u of (αR + βT)u = Qᵀy: γ = αu, g = y − βW⁻¹Qu.
    fn spline(&self, u: &[f64], alpha: f64, beta: f64) -> CubicSpline {
        let qu = self.q_times(u);
        let g = (0..self.x.len()).map(|i| self.y[i] - beta * qu[i] / self.w[i]).collect();
        let mut m = vec![0.0; self.x.len()];
        for (j, uj) in u.iter().enumerate() {
            m[j + 1] = alpha * uj;
        }
        CubicSpline::from_second_derivatives(self.x.to_vec(), g, m)
    }

    /// F = Σ wᵢ (yᵢ − gᵢ)² = β² Σ (Qu)ᵢ²/wᵢ.
    fn residual(&self, u: &[f64], beta: f64) -> f64 {
        let qu = self.q_times(u);
        beta * beta * qu.iter().zip(self.w).map(|(q, w)| q * q / w).sum::<f64>()
    }

    /// R u
    fn r_times(&self, u: &[f64]) -> Vec<f64> {
        let k = u.len();
        (0..k)
            .map(|j| {
                let mut s = self.r.0[j] * u[j];
                if j >= 1 {
                    s += self.r.1[j - 1] * u[j - 1];
                }
                if j + 1 < k {
                    s += self.r.1[j] * u[j + 1];
                }
                s
            })
            .collect()
    }
}

/// Weights (or tolerances): as many as nodes, positive and finite.
fn validate_weights(n: usize, w: &[f64]) -> Result<(), SplineError> {
    if w.len() != n {
        return Err(SplineError::LengthMismatch { nodes: n, data: w.len() });
    }
    match w.iter().position(|w| !(*w > 0.0 && w.is_finite())) {
        Some(i) => Err(SplineError::BadWeight(i)),
        None => Ok(()),
    }
}

impl CubicSpline {
    /// Reinsch's smoothing spline minimising Σ wᵢ(yᵢ − s(xᵢ))² + λ∫s″² for the
    /// weights `weights` (> 0) and `lambda` in [0, ∞]; `f64::INFINITY` gives the
    /// weighted least-squares straight line (module documentation).
    pub fn smoothing(x: &[f64], y: &[f64], weights: &[f64], lambda: f64) -> Result<Self, SplineError> {
        validate(x, y)?;
        validate_weights(x.len(), weights)?;
        if lambda.is_nan() || lambda < 0.0 {
            return Err(SplineError::BadSmoothing(lambda));
        }
        if x.len() == 2 {
            return Self::natural(x, y);
        }
        let problem = Reinsch::new(x, y, weights);
        // (R + λT)γ = Qᵀy for λ ≤ 1, (pR + T)u = Qᵀy with p = 1/λ beyond.
        let (alpha, beta) = if lambda <= 1.0 { (1.0, lambda) } else { (1.0 / lambda, 1.0) };
        let (_, u) = problem.solve(alpha, beta);
        Ok(problem.spline(&u, alpha, beta))
    }

    /// Reinsch's smoothing spline in his own form: the spline with the least ∫s″²
    /// among those with Σ((yᵢ − s(xᵢ))/δyᵢ)² ≤ `bound`, for the tolerances `dy` (> 0).
    /// Returns the spline and its λ (∞ when the straight line already fits within
    /// the bound, 0 for `bound` = 0).
    pub fn smoothing_within(x: &[f64], y: &[f64], dy: &[f64], bound: f64) -> Result<(Self, f64), SplineError> {
        validate(x, y)?;
        validate_weights(x.len(), dy)?;
        if !(bound >= 0.0 && bound.is_finite()) {
            return Err(SplineError::BadSmoothing(bound));
        }
        if x.len() == 2 {
            return Ok((Self::natural(x, y)?, 0.0));
        }
        if bound == 0.0 {
            return Ok((Self::natural(x, y)?, 0.0));
        }
        let w: Vec<f64> = dy.iter().map(|d| 1.0 / (d * d)).collect();
        let problem = Reinsch::new(x, y, &w);
        let target = bound.powf(-0.5);
        let mut p = 0.0;
        let (mut ldl, mut u) = problem.solve(p, 1.0);
        let mut f = problem.residual(&u, 1.0);
        if f <= bound {
            return Ok((problem.spline(&u, p, 1.0), f64::INFINITY));
        }
        for _ in 0..100 {
            // Newton step on φ(p) = F^(−1/2) − S^(−1/2), φ′ = −½F^(−3/2)F′.
            let ru = problem.r_times(&u);
            let mut z = ru.clone();
            ldl.solve(&mut z);
            let u_ru: f64 = u.iter().zip(&ru).map(|(a, b)| a * b).sum();
            let ru_z: f64 = ru.iter().zip(&z).map(|(a, b)| a * b).sum();
            let df = -2.0 * (u_ru - p * ru_z);
            let step = 2.0 * (f.powf(-0.5) - target) * f.powf(1.5) / df;
            if !(step > 0.0 && step.is_finite()) {
                break;
            }
            p += step;
            (ldl, u) = problem.solve(p, 1.0);
            f = problem.residual(&u, 1.0);
            if (f - bound).abs() <= 1e-13 * bound || step <= 1e-15 * p {
                break;
            }
        }
        Ok((problem.spline(&u, p, 1.0), 1.0 / p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::geometry::test_noise as noise;

    fn data(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (0..n).map(|i| i as f64 * 0.4 + 0.1 * (i as f64).sin()).collect();
        let e = noise(11, n);
        let y: Vec<f64> = x.iter().zip(&e).map(|(x, e)| (0.7 * x).sin() + 0.2 * e).collect();
        let w: Vec<f64> = (0..n).map(|i| 1.0 + 0.5 * (i as f64 * 0.9).cos()).collect();
        (x, y, w)
    }

    /// The weighted least-squares line a + b x, from the normal equations.
    fn least_squares_line(x: &[f64], y: &[f64], w: &[f64]) -> (f64, f64) {
        let sum = |f: &dyn Fn(usize) -> f64| (0..x.len()).map(f).sum::<f64>();
        let (s0, s1, s2) = (sum(&|i| w[i]), sum(&|i| w[i] * x[i]), sum(&|i| w[i] * x[i] * x[i]));
        let (t0, t1) = (sum(&|i| w[i] * y[i]), sum(&|i| w[i] * x[i] * y[i]));
        let det = s0 * s2 - s1 * s1;
        ((t0 * s2 - s1 * t1) / det, (s0 * t1 - s1 * t0) / det)
    }

    #[test]
    fn no_smoothing_is_the_natural_interpolant() {
        let (x, y, w) = data(25);
        let natural = CubicSpline::natural(&x, &y).unwrap();
        let s = CubicSpline::smoothing(&x, &y, &w, 0.0).unwrap();
        for k in 0..=200 {
            let t = 10.0 * k as f64 / 200.0;
            let (a, b) = (s.evaluate(t), natural.evaluate(t));
            assert!((a.0 - b.0).abs() < 1e-13 && (a.1 - b.1).abs() < 1e-12 && (a.2 - b.2).abs() < 1e-11);
        }
        // Small λ: within O(λ) of the interpolant.
        let near = CubicSpline::smoothing(&x, &y, &w, 1e-8).unwrap();
        let dev = (0..x.len()).map(|i| (near.values()[i] - y[i]).abs()).fold(0.0, f64::max);
        assert!(dev > 0.0 && dev < 1e-6, "{dev}");
    }

    #[test]
    fn infinite_smoothing_is_the_least_squares_line() {
        let (x, y, w) = data(25);
        let (a, b) = least_squares_line(&x, &y, &w);
        let line = CubicSpline::smoothing(&x, &y, &w, f64::INFINITY).unwrap();
        for k in 0..=100 {
            let t = -1.0 + 12.0 * k as f64 / 100.0;
            let (v, d, dd) = line.evaluate(t);
            assert!((v - (a + b * t)).abs() < 1e-12 && (d - b).abs() < 1e-12 && dd.abs() < 1e-12);
        }
        // Large finite λ: the distance to the line falls like 1/λ.
        let dist = |lambda: f64| {
            let s = CubicSpline::smoothing(&x, &y, &w, lambda).unwrap();
            (0..x.len()).map(|i| (s.values()[i] - (a + b * x[i])).abs()).fold(0.0, f64::max)
        };
        let (d1, d2) = (dist(1e6), dist(1e7));
        assert!(d1 < 1e-3 && (d1 / d2 - 10.0).abs() < 0.5, "{d1} {d2}");
    }

    #[test]
    fn minimises_the_penalised_functional() {
        // Perturbing the node values of the smoothing spline (and re-solving for the
        // natural spline through them) only raises Σw(y − g)² + λ∫g″².
        let (x, y, w) = data(15);
        let lambda = 0.3;
        let objective = |s: &CubicSpline| {
            let fit: f64 = (0..x.len()).map(|i| w[i] * (y[i] - s.values()[i]).powi(2)).sum();
            // ∫ s″² exactly: s″ is linear on each interval.
            let m = s.second_derivatives();
            let bend: f64 = (0..x.len() - 1).map(|i| (x[i + 1] - x[i]) * (m[i] * m[i] + m[i] * m[i + 1] + m[i + 1] * m[i + 1]) / 3.0).sum();
            fit + lambda * bend
        };
        let best = CubicSpline::smoothing(&x, &y, &w, lambda).unwrap();
        let j0 = objective(&best);
        for (k, e) in noise(3, 20).iter().enumerate() {
            let mut g = best.values().to_vec();
            g[k % x.len()] += 1e-3 * e;
            g[(3 * k + 1) % x.len()] -= 1e-3;
            let other = CubicSpline::natural(&x, &g).unwrap();
            assert!(objective(&other) > j0, "{k}");
        }
    }

    #[test]
    fn reduces_the_noise_of_samples() {
        // Samples of sin on [0, 2π] with uniform noise of standard deviation σ; with
        // Reinsch's bound S = n the spline is much closer to sin than the data.
        let n = 201;
        let sigma = 0.05;
        let x: Vec<f64> = (0..n).map(|i| 2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64).collect();
        let e = noise(42, n);
        let y: Vec<f64> = (0..n).map(|i| x[i].sin() + sigma * 3f64.sqrt() * e[i]).collect();
        let dy = vec![sigma; n];
        let (s, lambda) = CubicSpline::smoothing_within(&x, &y, &dy, n as f64).unwrap();
        assert!(lambda > 0.0 && lambda.is_finite());
        let fit: f64 = (0..n).map(|i| ((y[i] - s.values()[i]) / sigma).powi(2)).sum();
        assert!((fit - n as f64).abs() < 1e-9 * n as f64, "{fit}");
        // The same λ through the other constructor gives the same spline.
        let w = vec![1.0 / (sigma * sigma); n];
        let again = CubicSpline::smoothing(&x, &y, &w, lambda).unwrap();
        for i in 0..n {
            assert!((again.values()[i] - s.values()[i]).abs() < 1e-10);
        }
        let rms = |v: &dyn Fn(f64) -> f64| {
            let sum: f64 = (0..=1000)
                .map(|k| {
                    let t = 2.0 * std::f64::consts::PI * k as f64 / 1000.0;
                    (v(t) - t.sin()).powi(2)
                })
                .sum();
            (sum / 1001.0).sqrt()
        };
        let data_rms = (0..n).map(|i| (y[i] - x[i].sin()).powi(2)).sum::<f64>() / n as f64;
        let smooth_rms = rms(&|t| s.value(t));
        assert!(smooth_rms < 0.35 * data_rms.sqrt(), "{smooth_rms} vs {}", data_rms.sqrt());
        // Its slope is close to cos, where the interpolant's is not.
        let interpolant = CubicSpline::natural(&x, &y).unwrap();
        let slope_err = |sp: &CubicSpline| {
            (0..=1000)
                .map(|k| {
                    let t = 0.5 + 5.0 * k as f64 / 1000.0;
                    (sp.derivative(t) - t.cos()).abs()
                })
                .fold(0.0, f64::max)
        };
        assert!(slope_err(&s) < 0.1 && slope_err(&interpolant) > 1.0);
    }

    #[test]
    fn residual_bound_limits() {
        let (x, y, w) = data(20);
        let dy: Vec<f64> = w.iter().map(|w| 1.0 / w.sqrt()).collect();
        let (a, b) = least_squares_line(&x, &y, &w);
        let line_fit: f64 = (0..x.len()).map(|i| w[i] * (y[i] - a - b * x[i]).powi(2)).sum();
        // A bound the straight line meets: the line.
        let (s, lambda) = CubicSpline::smoothing_within(&x, &y, &dy, 1.01 * line_fit).unwrap();
        assert!(lambda == f64::INFINITY && (s.value(3.0) - (a + 3.0 * b)).abs() < 1e-12);
        // Zero: the interpolant.
        let (s, lambda) = CubicSpline::smoothing_within(&x, &y, &dy, 0.0).unwrap();
        assert!(lambda == 0.0 && (s.values()[7] - y[7]).abs() < 1e-15);
        // In between: the bound is met with equality.
        for frac in [0.9, 0.3, 0.01] {
            let (s, _) = CubicSpline::smoothing_within(&x, &y, &dy, frac * line_fit).unwrap();
            let fit: f64 = (0..x.len()).map(|i| w[i] * (y[i] - s.values()[i]).powi(2)).sum();
            assert!((fit - frac * line_fit).abs() < 1e-10 * line_fit, "{frac}: {fit}");
        }
    }

    #[test]
    fn bad_input() {
        let (x, y, w) = data(6);
        assert_eq!(CubicSpline::smoothing(&x, &y, &w, -1.0), Err(SplineError::BadSmoothing(-1.0)));
        assert!(matches!(CubicSpline::smoothing(&x, &y, &w, f64::NAN), Err(SplineError::BadSmoothing(_))));
        let mut bad = w.clone();
        bad[3] = 0.0;
        assert_eq!(CubicSpline::smoothing(&x, &y, &bad, 1.0), Err(SplineError::BadWeight(3)));
        assert_eq!(CubicSpline::smoothing(&x, &y, &w[..5], 1.0), Err(SplineError::LengthMismatch { nodes: 6, data: 5 }));
        assert!(CubicSpline::smoothing_within(&x, &y, &w, f64::INFINITY).is_err());
        // Two nodes: the line through them, whatever λ.
        let s = CubicSpline::smoothing(&[0.0, 2.0], &[1.0, 5.0], &[1.0, 3.0], 10.0).unwrap();
        assert!((s.value(1.0) - 3.0).abs() < 1e-15);
    }
}
