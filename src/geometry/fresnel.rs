//! The Fresnel integrals C(x) = ∫₀ˣ cos(πt²/2) dt and S(x) = ∫₀ˣ sin(πt²/2) dt
//! (Abramowitz & Stegun, *Handbook of Mathematical Functions*, Section 7.3; DLMF §7.2),
//! which give the clothoid's position.
//!
//! For |x| ≤ 1.5 the power series (A&S Section 7.3; DLMF §7.6)
//!   C(x) = Σₖ (−1)ᵏ (π/2)²ᵏ x⁴ᵏ⁺¹ / ((2k)! (4k + 1)),
//!   S(x) = Σₖ (−1)ᵏ (π/2)²ᵏ⁺¹ x⁴ᵏ⁺³ / ((2k + 1)! (4k + 3));
//! beyond, C + iS = ½(1 + i)·[1 − erfc(z)] with z = ½√π (1 − i) x (A&S Section 7.3), and
//! erfc(z) = (2z/√π) e^(−z²) / (2z² + 1 − 1·2/(2z² + 5 − 3·4/(2z² + 9 − …))), the
//! even part of Laplace's continued fraction for erfc (A&S Section 7.1; DLMF §7.9),
//! evaluated by the modified Lentz method; this is the scheme of Press et al.,
//! *Numerical Recipes in C*, 2nd ed., Sections 5.2 and 6.9, taken to f64. Against
//! mpmath the absolute error is below 5e-16 on the series, 1.2e-15 for x < 10 and
//! 5e-15 up to x = 60, where the rounding of the phase πx²/2 dominates.

use nalgebra::Complex;
use std::f64::consts::{FRAC_PI_2, PI};

/// Where the power series hands over to the continued fraction. The largest term of
/// the series there is about 7, so cancellation costs less than one digit, and the
/// continued fraction converges in about 70 steps (fewer as x grows).
const SERIES_LIMIT: f64 = 1.5;

/// Beyond this |x| the deviations of C and S from ½ (at most 1/(π|x|) ≈ 3e-9) have a
/// phase πx²/2 that f64 cannot resolve (its rounding exceeds a radian): the result is
/// ±½, the limit C(±∞) = S(±∞) = ±½.
const ASYMPTOTIC_LIMIT: f64 = 1e8;

/// Relative tolerance of the series terms and of the continued fraction's convergence.
const EPS: f64 = 1e-17;

/// (C(x), S(x)), both odd functions of x.
pub fn fresnel(x: f64) -> (f64, f64) {
    let ax = x.abs();
    let (c, s) = if ax <= SERIES_LIMIT {
        series(ax)
    } else if ax < ASYMPTOTIC_LIMIT {
        continued_fraction(ax)
    } else if ax.is_nan() {
        (f64::NAN, f64::NAN)
    } else {
        (0.5, 0.5)
    };
    if x < 0.0 {
        (-c, -s)
    } else {
        (c, s)
    }
}

/// The power series: term k of the combined series is (−1)^⌊k/2⌋ (πx²/2)ᵏ x/(k!(2k+1)),
/// even k for C, odd k for S.
fn series(x: f64) -> (f64, f64) {
    let q = FRAC_PI_2 * x * x;
    let (mut c, mut s) = (x, 0.0);
    let mut power = x; // (πx²/2)ᵏ x / k!
    for k in 1..60 {
        power *= q / k as f64;
        let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
        let term = sign * power / (2 * k + 1) as f64;
        if k % 2 == 0 {
            c += term;
        } else {
            s += term;
        }
        if power < EPS * (c.abs() + s.abs()) {
            break;
        }
    }
    (c, s)
}

/// C + iS = ½(1 + i)(1 − erfc z) with erfc's continued fraction, by modified Lentz.
fn continued_fraction(x: f64) -> (f64, f64) {
    let one = Complex::new(1.0, 0.0);
    let tiny = 1e-300;
    let pix2 = PI * x * x;
    // 2z² = −iπx²; the fraction is 1/(b₀ + a₁/(b₁ + a₂/(b₂ + …))), b_k = 2z² + 1 + 4k,
    // a_k = −(2k − 1)(2k).
    let mut b = Complex::new(1.0, -pix2);
    let mut c = Complex::new(1.0 / tiny, 0.0);
    let mut d = one / b;
    let mut h = d;
    for k in 1..300 {
        let a = -((2 * k - 1) * (2 * k)) as f64;
        b += Complex::new(4.0, 0.0);
        d = one / (d * a + b);
        c = b + Complex::new(a, 0.0) / c;
        let delta = c * d;
        h *= delta;
        if (delta.re - 1.0).abs() + delta.im.abs() < EPS {
            break;
        }
    }
    // erfc(z) = (1 − i) x e^(iπx²/2) h.
    let erfc = Complex::new(x, -x) * Complex::new((0.5 * pix2).cos(), (0.5 * pix2).sin()) * h;
    let cs = Complex::new(0.5, 0.5) * (one - erfc);
    (cs.re, cs.im)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫₀ˣ f by Romberg integration on unit panels: an independent reference.
    fn romberg(f: impl Fn(f64) -> f64, x: f64) -> f64 {
        let panels = x.ceil().max(1.0) as usize;
        let width = x / panels as f64;
        let mut total = 0.0;
        for p in 0..panels {
            let (a, b) = (p as f64 * width, (p + 1) as f64 * width);
            let mut rows: Vec<Vec<f64>> = vec![vec![0.5 * (b - a) * (f(a) + f(b))]];
            for level in 1..14 {
                let n = 1usize << level;
                let h = (b - a) / n as f64;
                let mid: f64 = (0..n / 2).map(|i| f(a + (2 * i + 1) as f64 * h)).sum();
                let mut row = vec![0.5 * rows[level - 1][0] + h * mid];
                for j in 1..=level {
                    let factor = 4f64.powi(j as i32);
                    let r = (factor * row[j - 1] - rows[level - 1][j - 1]) / (factor - 1.0);
                    row.push(r);
                }
                rows.push(row);
            }
            total += *rows.last().unwrap().last().unwrap();
        }
        total
    }

    #[test]
    fn known_values() {
        // C(1), S(1) to 16 digits (the values of the issue; mpmath agrees).
        let (c, s) = fresnel(1.0);
        assert!((c - 0.779_893_400_376_822_8).abs() < 1e-15, "{c}");
        assert!((s - 0.438_259_147_390_354_8).abs() < 1e-15, "{s}");
        // Odd symmetry.
        let (cn, sn) = fresnel(-1.0);
        assert!(cn == -c && sn == -s);
        let (c0, s0) = fresnel(0.0);
        assert!(c0 == 0.0 && s0 == 0.0);
    }

    #[test]
    fn agrees_with_quadrature_on_both_branches() {
        for &x in &[0.1, 0.5, 1.2, 1.49, 1.5, 1.51, 1.8, 2.5, 3.7, 5.0, 8.3] {
            let (c, s) = fresnel(x);
            let cq = romberg(|t| (FRAC_PI_2 * t * t).cos(), x);
            let sq = romberg(|t| (FRAC_PI_2 * t * t).sin(), x);
            assert!((c - cq).abs() < 1e-13, "C({x}) = {c}, quadrature {cq}");
            assert!((s - sq).abs() < 1e-13, "S({x}) = {s}, quadrature {sq}");
        }
    }

    #[test]
    fn continuous_at_the_change_of_method() {
        let (c1, s1) = series(SERIES_LIMIT);
        let (c2, s2) = continued_fraction(SERIES_LIMIT);
        assert!((c1 - c2).abs() < 2e-15 && (s1 - s2).abs() < 2e-15, "{c1} {c2} {s1} {s2}");
    }

    #[test]
    fn asymptotic_expansion_and_limit() {
        // DLMF 7.5.3–7.5.4, 7.12.2–7.12.3: C = ½ + f sin(πx²/2) − g cos(πx²/2),
        // S = ½ − f cos(πx²/2) − g sin(πx²/2), f ~ (1 − 3/(πx²)²)/(πx),
        // g ~ (1 − 15/(πx²)²)/(π²x³); truncation below 1e-14 at these x.
        for &x in &[20.0, 37.5, 100.0] {
            let q = PI * x * x;
            let f = (1.0 - 3.0 / (q * q) + 105.0 / (q * q * q * q)) / (PI * x);
            let g = (1.0 - 15.0 / (q * q)) / (PI * PI * x * x * x);
            let phase = 0.5 * q;
            let (c, s) = fresnel(x);
            assert!((c - (0.5 + f * phase.sin() - g * phase.cos())).abs() < 1e-14, "{x}");
            assert!((s - (0.5 - f * phase.cos() - g * phase.sin())).abs() < 1e-14, "{x}");
        }
        for &x in &[1e6, 1e9, 1e300, f64::INFINITY] {
            let (c, s) = fresnel(x);
            let bound = 1.0 / (PI * x) + 1e-16;
            assert!((c - 0.5).abs() <= bound && (s - 0.5).abs() <= bound, "{x}: {c} {s}");
            let (c, s) = fresnel(-x);
            assert!((c + 0.5).abs() <= bound && (s + 0.5).abs() <= bound, "{x}: {c} {s}");
        }
        let (c, s) = fresnel(f64::NAN);
        assert!(c.is_nan() && s.is_nan());
    }

    #[test]
    fn derivatives_are_the_integrands() {
        let h = 1e-5;
        for &x in &[0.3, 1.5, 2.2, 4.0] {
            let (cp, sp) = fresnel(x + h);
            let (cm, sm) = fresnel(x - h);
            let dc = (cp - cm) / (2.0 * h);
            let ds = (sp - sm) / (2.0 * h);
            assert!((dc - (FRAC_PI_2 * x * x).cos()).abs() < 1e-8, "{x}");
            assert!((ds - (FRAC_PI_2 * x * x).sin()).abs() < 1e-8, "{x}");
        }
    }
}
