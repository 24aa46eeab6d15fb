//! Cubic splines s(x) on tabulated data, with exact first and second derivatives:
//! the interpolating spline with natural or clamped end conditions here, Reinsch's
//! smoothing spline in [`super::smoothing`].
//!
//! On [xᵢ, xᵢ₊₁], h = xᵢ₊₁ − xᵢ, t = x − xᵢ, with node values yᵢ and second
//! derivatives mᵢ = s″(xᵢ) (de Boor, *A Practical Guide to Splines*, Chapter IV;
//! Ahlberg, Nilson & Walsh 1967):
//!   s = yᵢ + bᵢ t + (mᵢ/2) t² + (mᵢ₊₁ − mᵢ)/(6h) t³,  bᵢ = (yᵢ₊₁ − yᵢ)/h − h(2mᵢ + mᵢ₊₁)/6.
//! Continuity of s′ at the interior nodes gives the tridiagonal system
//!   hᵢ₋₁ mᵢ₋₁ + 2(hᵢ₋₁ + hᵢ) mᵢ + hᵢ mᵢ₊₁ = 6[(yᵢ₊₁ − yᵢ)/hᵢ − (yᵢ − yᵢ₋₁)/hᵢ₋₁],
//! closed by m = 0 at a natural end or, at a clamped end with slope s′ = d,
//!   2h₀ m₀ + h₀ m₁ = 6[(y₁ − y₀)/h₀ − d],  hₙ₋₁ mₙ₋₁ + 2hₙ₋₁ mₙ = 6[d − (yₙ − yₙ₋₁)/hₙ₋₁].
//!
//! Outside [x₀, xₙ] the end pieces continue (their cubics extrapolate).

use super::banded::solve_tridiagonal;
use std::fmt;

/// End condition of an interpolating spline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EndCondition {
    /// s″ = 0 at the end.
    Natural,
    /// Given slope s′ at the end.
    Clamped(f64),
}

/// Why a spline could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum SplineError {
    /// Fewer than two nodes.
    TooFewNodes(usize),
    /// A data array (values, weights, tolerances) of the wrong length.
    LengthMismatch { nodes: usize, data: usize },
    /// The abscissae are not strictly increasing at this index.
    NotIncreasing(usize),
    /// A node, value or end slope that is NaN or infinite, at this index (for an end
    /// slope, 0 or the number of nodes).
    NotFinite(usize),
    /// A weight or tolerance that is not positive and finite, at this index.
    BadWeight(usize),
    /// A smoothing parameter or residual bound that is negative or NaN.
    BadSmoothing(f64),
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SplineError::TooFewNodes(n) => write!(f, "a spline needs two nodes or more, got {n}"),
            SplineError::LengthMismatch { nodes, data } => {
                write!(f, "{data} data values for {nodes} nodes")
            }
            SplineError::NotIncreasing(i) => {
                write!(f, "spline nodes not strictly increasing at index {i}")
            }
            SplineError::NotFinite(i) => write!(f, "spline data not finite at index {i}"),
            SplineError::BadWeight(i) => {
                write!(f, "spline weight or tolerance not positive at index {i}")
            }
            SplineError::BadSmoothing(p) => write!(f, "smoothing parameter {p} out of range"),
        }
    }
}

impl std::error::Error for SplineError {}

/// A cached interval for sequential evaluation ([`CubicSpline::evaluate_with`]):
/// each caller (thread, wheel, contact point) keeps its own, so the spline itself
/// stays immutable, `Sync` and free of global state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cursor {
    interval: usize,
}

impl Cursor {
    /// Index i of the interval [xᵢ, xᵢ₊₁] of the last evaluation.
    pub fn interval(&self) -> usize {
        self.interval
    }
}

/// A cubic spline: nodes, node values and node second derivatives, with the
/// polynomial coefficients of every interval.
#[derive(Clone, Debug, PartialEq)]
pub struct CubicSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    /// s = c₀ + c₁t + c₂t² + c₃t³ on interval i, t = x − xᵢ.
    coefficients: Vec<[f64; 4]>,
    /// The interval holding x₀ + k·w for k = 0 … n − 1, w = (xₙ − x₀)/n with n the
    /// number of intervals: the starting point of [`CubicSpline::interval`], a step or
    /// two from the answer where the nodes are roughly evenly spaced (profiles are
    /// sampled at equal arc length; a contact search jumps several nodes at a time).
    buckets: Vec<u32>,
    /// 1/w.
    bucket_scale: f64,
}

/// Steps of the walk from a bucket's interval before [`CubicSpline::interval`] falls
/// back on bisection (nodes clustered far more densely than on average).
const MAX_WALK: usize = 8;

impl CubicSpline {
    /// The natural interpolating spline (s″ = 0 at both ends).
    pub fn natural(x: &[f64], y: &[f64]) -> Result<Self, SplineError> {
        Self::interpolating(x, y, EndCondition::Natural, EndCondition::Natural)
    }

    /// The clamped (complete) interpolating spline with end slopes s′(x₀), s′(xₙ).
    pub fn clamped(x: &[f64], y: &[f64], slope_start: f64, slope_end: f64) -> Result<Self, SplineError> {
        Self::interpolating(x, y, EndCondition::Clamped(slope_start), EndCondition::Clamped(slope_end))
    }

    /// The interpolating spline through (xᵢ, yᵢ) with the given end conditions
    /// (system of the module documentation).
    pub fn interpolating(x: &[f64], y: &[f64], start: EndCondition, end: EndCondition) -> Result<Self, SplineError> {
        validate(x, y)?;
        let n = x.len();
        for (cond, index) in [(start, 0), (end, n)] {
            if let EndCondition::Clamped(d) = cond {
                if !d.is_finite() {
                    return Err(SplineError::NotFinite(index));
                }
            }
        }
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let slope: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        let mut sub = vec![0.0; n - 1];
        let mut diag = vec![0.0; n];
        let mut sup = vec![0.0; n - 1];
        let mut m = vec![0.0; n];
        for i in 1..n - 1 {
            sub[i - 1] = h[i - 1];
            diag[i] = 2.0 * (h[i - 1] + h[i]);
            sup[i] = h[i];
            m[i] = 6.0 * (slope[i] - slope[i - 1]);
        }
        match start {
            EndCondition::Natural => diag[0] = 1.0,
            EndCondition::Clamped(d) => {
                diag[0] = 2.0 * h[0];
                sup[0] = h[0];
                m[0] = 6.0 * (slope[0] - d);
            }
        }
        match end {
            EndCondition::Natural => diag[n - 1] = 1.0,
            EndCondition::Clamped(d) => {
                diag[n - 1] = 2.0 * h[n - 2];
                sub[n - 2] = h[n - 2];
                m[n - 1] = 6.0 * (d - slope[n - 2]);
            }
        }
        solve_tridiagonal(&sub, &diag, &sup, &mut m);
        Ok(Self::from_second_derivatives(x.to_vec(), y.to_vec(), m))
    }

    /// The spline with node values y and node second derivatives m (which must make
    /// s′ continuous: the caller has solved the spline system).
    pub(crate) fn from_second_derivatives(x: Vec<f64>, y: Vec<f64>, m: Vec<f64>) -> Self {
        let coefficients = (0..x.len() - 1)
            .map(|i| {
                let h = x[i + 1] - x[i];
                let b = (y[i + 1] - y[i]) / h - h * (2.0 * m[i] + m[i + 1]) / 6.0;
                [y[i], b, 0.5 * m[i], (m[i + 1] - m[i]) / (6.0 * h)]
            })
            .collect();
        let intervals = x.len() - 1;
        let (x0, xn) = (x[0], x[intervals]);
        let bucket_scale = intervals as f64 / (xn - x0);
        let buckets = (0..intervals).map(|k| bisect(&x, x0 + k as f64 / bucket_scale) as u32).collect();
        CubicSpline { x, y, m, coefficients, buckets, bucket_scale }
    }

    /// The nodes x₀ < … < xₙ.
    pub fn nodes(&self) -> &[f64] {
        &self.x
    }

    /// s(xᵢ): the data for an interpolating spline, the smoothed values otherwise.
    pub fn values(&self) -> &[f64] {
        &self.y
    }

    /// s″(xᵢ).
    pub fn second_derivatives(&self) -> &[f64] {
        &self.m
    }

    /// (x₀, xₙ)
    pub fn domain(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// Index i of the interval [xᵢ, xᵢ₊₁) holding x; the end intervals extend to ∓∞.
    /// From the interval of x's bucket (O(1) for evenly spaced nodes), walking to the
    /// neighbour that holds x; by bisection (O(log n)) where the walk gets long. Either
    /// way the same index as bisection (a NaN gives 0).
    #[inline]
    pub fn interval(&self, x: f64) -> usize {
        let last = self.x.len() - 2;
        if !(x > self.x[0]) {
            return 0;
        }
        if x >= self.x[last] {
            return last;
        }
        let k = (((x - self.x[0]) * self.bucket_scale) as usize).min(last);
        let mut i = self.buckets[k] as usize;
        for _ in 0..MAX_WALK {
            if x < self.x[i] {
                i -= 1;
            } else if x >= self.x[i + 1] {
                i += 1;
            } else {
                return i;
            }
        }
        bisect(&self.x, x)
    }

    /// Whether interval i holds x in the sense of [`CubicSpline::interval`].
    fn holds(&self, i: usize, x: f64) -> bool {
        let last = self.x.len() - 2;
        (i == 0 || x >= self.x[i]) && (i == last || x < self.x[i + 1])
    }

    /// (s, s′, s″) at x on interval i.
    fn evaluate_on(&self, i: usize, x: f64) -> (f64, f64, f64) {
        let [c0, c1, c2, c3] = self.coefficients[i];
        let t = x - self.x[i];
        (c0 + t * (c1 + t * (c2 + t * c3)), c1 + t * (2.0 * c2 + 3.0 * t * c3), 2.0 * c2 + 6.0 * t * c3)
    }

    /// (s(x), s′(x), s″(x)).
    pub fn evaluate(&self, x: f64) -> (f64, f64, f64) {
        self.evaluate_on(self.interval(x), x)
    }

    /// (s(x), s′(x), s″(x)), first trying the cursor's interval (repeated queries on one
    /// interval, as a minimisation's last iterations), else [`CubicSpline::interval`];
    /// the cursor then holds x's interval.
    pub fn evaluate_with(&self, cursor: &mut Cursor, x: f64) -> (f64, f64, f64) {
        let hint = cursor.interval.min(self.x.len() - 2);
        let i = if self.holds(hint, x) { hint } else { self.interval(x) };
        cursor.interval = i;
        self.evaluate_on(i, x)
    }

    pub fn value(&self, x: f64) -> f64 {
        self.evaluate(x).0
    }

    pub fn derivative(&self, x: f64) -> f64 {
        self.evaluate(x).1
    }

    pub fn second_derivative(&self, x: f64) -> f64 {
        self.evaluate(x).2
    }
}

/// The interval of x among the nodes, by bisection (O(log n)): the i with xᵢ ≤ x < xᵢ₊₁,
/// the end intervals extended to ∓∞.
fn bisect(nodes: &[f64], x: f64) -> usize {
    nodes[1..nodes.len() - 1].partition_point(|&xi| xi <= x)
}

/// At least two nodes, as many values, all finite, nodes strictly increasing.
pub(crate) fn validate(x: &[f64], y: &[f64]) -> Result<(), SplineError> {
    if x.len() < 2 {
        return Err(SplineError::TooFewNodes(x.len()));
    }
    if y.len() != x.len() {
        return Err(SplineError::LengthMismatch { nodes: x.len(), data: y.len() });
    }
    if let Some(i) = (0..x.len()).find(|&i| !x[i].is_finite() || !y[i].is_finite()) {
        return Err(SplineError::NotFinite(i));
    }
    if let Some(i) = (1..x.len()).find(|&i| x[i] <= x[i - 1]) {
        return Err(SplineError::NotIncreasing(i));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unevenly spaced nodes on [a, b]: a + (b − a)(k + 0.3 sin k)/n-ish, increasing.
    fn uneven(a: f64, b: f64, n: usize) -> Vec<f64> {
        let raw: Vec<f64> = (0..=n).map(|k| k as f64 + 0.3 * (1.7 * k as f64).sin()).collect();
        let (lo, hi) = (raw[0], raw[n]);
        raw.iter().map(|r| a + (b - a) * (r - lo) / (hi - lo)).collect()
    }

    fn cubic(x: f64) -> (f64, f64, f64) {
        (2.0 - 1.5 * x + 0.7 * x * x - 0.3 * x * x * x, -1.5 + 1.4 * x - 0.9 * x * x, 1.4 - 1.8 * x)
    }

    #[test]
    fn clamped_reproduces_a_cubic() {
        let x = uneven(-1.0, 3.0, 9);
        let y: Vec<f64> = x.iter().map(|&x| cubic(x).0).collect();
        let s = CubicSpline::clamped(&x, &y, cubic(-1.0).1, cubic(3.0).1).unwrap();
        // Also beyond the ends, where the end pieces continue.
        for k in 0..=100 {
            let t = -1.5 + 5.0 * k as f64 / 100.0;
            let (v, d, dd) = s.evaluate(t);
            let (ev, ed, edd) = cubic(t);
            assert!((v - ev).abs() < 1e-13 && (d - ed).abs() < 1e-13 && (dd - edd).abs() < 1e-12);
        }
    }

    #[test]
    fn interpolates_with_continuous_second_derivative() {
        let x = uneven(0.0, 5.0, 12);
        let y: Vec<f64> = x.iter().map(|&x| (x * 1.3).sin() + 0.1 * x * x).collect();
        for (start, end) in [
            (EndCondition::Natural, EndCondition::Natural),
            (EndCondition::Clamped(0.5), EndCondition::Natural),
            (EndCondition::Natural, EndCondition::Clamped(-2.0)),
        ] {
            let s = CubicSpline::interpolating(&x, &y, start, end).unwrap();
            for i in 0..x.len() {
                assert!((s.value(x[i]) - y[i]).abs() < 1e-14, "node {i}");
            }
            // Left and right pieces agree in value, slope and curvature at every
            // interior node.
            for (i, &xi) in x.iter().enumerate().take(x.len() - 1).skip(1) {
                let left = s.evaluate_on(i - 1, xi);
                let right = s.evaluate_on(i, xi);
                assert!((left.0 - right.0).abs() < 1e-14);
                assert!((left.1 - right.1).abs() < 1e-13, "s' at {i}");
                assert!((left.2 - right.2).abs() < 1e-12, "s'' at {i}");
                assert!((right.2 - s.second_derivatives()[i]).abs() < 1e-12);
            }
            let (x0, xn) = s.domain();
            match start {
                EndCondition::Natural => assert!(s.second_derivative(x0).abs() < 1e-14),
                EndCondition::Clamped(d) => assert!((s.derivative(x0) - d).abs() < 1e-13),
            }
            match end {
                EndCondition::Natural => assert!(s.second_derivative(xn).abs() < 1e-13),
                EndCondition::Clamped(d) => assert!((s.derivative(xn) - d).abs() < 1e-13),
            }
        }
    }

    /// Largest errors of s, s′, s″ against sin on a fine grid.
    fn sine_errors(spline: &CubicSpline, a: f64, b: f64) -> [f64; 3] {
        let mut e = [0.0f64; 3];
        for k in 0..=2000 {
            let t = a + (b - a) * k as f64 / 2000.0;
            let (v, d, dd) = spline.evaluate(t);
            e[0] = e[0].max((v - t.sin()).abs());
            e[1] = e[1].max((d - t.cos()).abs());
            e[2] = e[2].max((dd + t.sin()).abs());
        }
        e
    }

    #[test]
    fn fourth_order_convergence_on_sine() {
        // Clamped with the exact slopes on [0, 3]; natural on [0, π], where sin″ = 0 at
        // both ends so that the natural end conditions are exact too. Error ratios on
        // halving h: 2⁴ = 16 for s, 2³ = 8 for s′, 2² = 4 for s″.
        let build = |n: usize, natural: bool| {
            let (a, b) = if natural { (0.0, std::f64::consts::PI) } else { (0.0, 3.0) };
            let x: Vec<f64> = (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect();
            let y: Vec<f64> = x.iter().map(|x| x.sin()).collect();
            let s = if natural { CubicSpline::natural(&x, &y) } else { CubicSpline::clamped(&x, &y, a.cos(), b.cos()) };
            sine_errors(&s.unwrap(), a, b)
        };
        for natural in [false, true] {
            let coarse = build(16, natural);
            let fine = build(32, natural);
            let ratio: Vec<f64> = (0..3).map(|k| coarse[k] / fine[k]).collect();
            assert!((ratio[0] - 16.0).abs() < 1.0, "s ratio {ratio:?} natural {natural}");
            assert!((ratio[1] - 8.0).abs() < 0.5, "s' ratio {ratio:?} natural {natural}");
            assert!((ratio[2] - 4.0).abs() < 0.25, "s'' ratio {ratio:?} natural {natural}");
        }
        // The clamped spline within the classical bound (5/384) h⁴ max|f⁗|
        // (Hall & Meyer 1976), here max|sin⁗| = 1.
        let h: f64 = 3.0 / 32.0;
        let fine = build(32, false);
        assert!(fine[0] <= 5.0 / 384.0 * h.powi(4), "{fine:?}");
    }

    #[test]
    fn cursor_agrees_with_bisection() {
        let x = uneven(0.0, 10.0, 30);
        let y: Vec<f64> = x.iter().map(|x| x.cos()).collect();
        let s = CubicSpline::natural(&x, &y).unwrap();
        let mut cursor = Cursor::default();
        // Forwards, backwards, jumps and beyond both ends.
        let mut queries: Vec<f64> = (0..500).map(|k| -0.5 + 11.0 * k as f64 / 499.0).collect();
        queries.extend(queries.clone().iter().rev());
        // From just below a node onto it: the node belongs to the interval above.
        queries.extend([3.3, 9.99, 0.0, 10.0, -4.0, 20.0, x[7], x[8] - 1e-15, x[8], x[30]]);
        for &q in &queries {
            let fast = s.evaluate_with(&mut cursor, q);
            assert_eq!(fast, s.evaluate(q), "at {q}");
            assert_eq!(cursor.interval(), s.interval(q));
            let i = cursor.interval();
            assert!(i <= 29 && (i == 0 || q >= x[i]) && (i == 29 || q < x[i + 1]));
        }
        // A cursor from a longer spline is clamped, not trusted.
        let short = CubicSpline::natural(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.0]).unwrap();
        let mut cursor = Cursor { interval: 25 };
        assert_eq!(short.evaluate_with(&mut cursor, 0.5), short.evaluate(0.5));
    }

    #[test]
    fn bucketed_interval_agrees_with_bisection() {
        // Evenly spaced nodes, uneven ones, and a dense cluster among sparse ones (the
        // walk gives up there and bisects): every node, its neighbours one ulp away,
        // points between, beyond both ends and NaN.
        let mut clustered: Vec<f64> = (0..200).map(|k| 1.0 + 1e-4 * k as f64).collect();
        clustered.extend([0.0, 0.5, 3.0, 7.0, 9.0]);
        clustered.sort_by(f64::total_cmp);
        for x in [uneven(0.0, 10.0, 40), (0..=50).map(|k| -2.0 + 0.1 * k as f64).collect(), clustered, vec![1.0, 3.0]] {
            let y: Vec<f64> = x.iter().map(|x| x.sin()).collect();
            let s = CubicSpline::natural(&x, &y).unwrap();
            let mut queries: Vec<f64> = x.iter().flat_map(|&xi| [xi, xi.next_down(), xi.next_up()]).collect();
            queries.extend((0..997).map(|k| -3.0 + 15.0 * k as f64 / 996.0));
            queries.extend([f64::NEG_INFINITY, f64::INFINITY, f64::NAN]);
            for &q in &queries {
                assert_eq!(s.interval(q), bisect(&x, q), "at {q} of {} nodes", x.len());
            }
        }
    }

    #[test]
    fn two_nodes_and_errors() {
        let s = CubicSpline::natural(&[1.0, 3.0], &[2.0, 6.0]).unwrap();
        assert_eq!(s.evaluate(2.5), (5.0, 2.0, 0.0));
        // Clamped on two nodes: the cubic Hermite interpolant of x³ on [0, 1].
        let s = CubicSpline::clamped(&[0.0, 1.0], &[0.0, 1.0], 0.0, 3.0).unwrap();
        assert!((s.value(0.5) - 0.125).abs() < 1e-15 && (s.second_derivative(0.5) - 3.0).abs() < 1e-14);
        assert_eq!(CubicSpline::natural(&[1.0], &[1.0]), Err(SplineError::TooFewNodes(1)));
        assert_eq!(CubicSpline::natural(&[0.0, 1.0, 1.0], &[0.0; 3]), Err(SplineError::NotIncreasing(2)));
        assert_eq!(CubicSpline::natural(&[0.0, 1.0], &[0.0, f64::NAN]), Err(SplineError::NotFinite(1)));
        assert_eq!(CubicSpline::natural(&[0.0, 1.0], &[0.0]), Err(SplineError::LengthMismatch { nodes: 2, data: 1 }));
        assert_eq!(CubicSpline::clamped(&[0.0, 1.0], &[0.0, 1.0], 0.0, f64::INFINITY), Err(SplineError::NotFinite(2)));
    }
}
