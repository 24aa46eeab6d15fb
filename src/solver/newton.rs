//! Simplified Newton iterations for the stage equations of the implicit integrators
//! (TR-BDF2, BDF2): Y − c f(Y) = ψ, with a finite-difference Jacobian reused over
//! steps, the LU factors of I − c J kept for the last c, and the contraction rate
//! remembered between solves (Hairer & Wanner, *Solving ODEs II*, §IV.8).

use super::lu::Lu;
use super::tr_bdf2::StepFailure;
use super::OdeSystem;
use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DVectorView, DVectorViewMut, DefaultAllocator, Dim, Dyn, OMatrix, OVector};
use railfmu_fmi::state::{StateReader, StateWriter};

const MAX_NEWTON: usize = 7;
/// The finite-difference increments of the Jacobian are 1e-7 of a component or of
/// this multiple of its error scale: well above the noise of an iterative model (a
/// contact search converged to 1e-9 m), well below the scale of its nonlinearity.
const FD_SCALE: f64 = 100.0;
/// Newton stops when the estimated remaining error θ/(1−θ)·‖Δ‖ is below this
/// fraction of the tolerance (Hairer & Wanner §IV.8, κ).
const KAPPA: f64 = 0.03;
/// Corrections below this fraction of the tolerance measure no contraction rate.
const NOISE_FLOOR: f64 = 0.1;

/// What an integrator has done since it was made or restored.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Statistics {
    /// Evaluations of the right-hand side (those of the Jacobians included).
    pub evaluations: u64,
    /// Accepted steps.
    pub steps: u64,
    /// Steps rejected by the error estimate or a failed Newton solve.
    pub rejected: u64,
    /// Finite-difference Jacobians.
    pub jacobians: u64,
}

/// The factors of the iteration matrix I − c J. For a second-order system, x =
/// (p, v, s) with ṗ = v and ṡ independent of x (see [`OdeSystem::second_order`]),
/// J = [[0, I, 0], [A, B, C], [0, 0, 0]] and (I − c J) δ = r reduces to the
/// velocities:
/// ```text
/// (I − c B − c² A) δv = r_v + c (A r_p + C r_s),   δp = r_p + c δv,   δs = r_s
/// ```
/// a factorisation of a quarter of the size (an eighth of the work) and about half
/// the substitution.
#[derive(Clone, Debug)]
enum Factors<Dm: Dim>
where
    DefaultAllocator: Allocator<Dm, Dm>,
{
    Full(Lu<Dm>),
    /// `a_rows`: per column of A the rows from the first to the last that is not zero
    /// (bodies couple through their elements only: A is about half zeros).
    SecondOrder {
        n: usize,
        lu: Lu<Dyn>,
        a_rows: Vec<(usize, usize)>,
    },
}

impl<Dm: Dim> Factors<Dm>
where
    DefaultAllocator: Allocator<Dm, Dm>,
{
    fn second_order(&self) -> Option<usize> {
        match self {
            Factors::Full(_) => None,
            Factors::SecondOrder { n, .. } => Some(*n),
        }
    }
}

/// The Newton solver's memory over a state of dimension `Dm`: part of the FMU state
/// ([`Self::write`]), so that a restored run continues bit-identically.
#[derive(Clone, Debug)]
pub struct Newton<Dm: Dim>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    /// Jacobian ∂f/∂x, reused over steps while Newton converges well.
    jac: OMatrix<f64, Dm, Dm>,
    pub(super) jac_valid: bool,
    /// Per-component absolute scale: atol_i = rtol · scale_i.
    pub(super) scale: OVector<f64, Dm>,
    /// LU factors of I − c J for the c they were made for (derived, not serialized).
    lu: Option<(f64, Factors<Dm>)>,
    /// The contraction rate θ of the last solve that measured one: with it a first
    /// correction already small enough ends the iteration after one evaluation. It
    /// relaxes towards 1 at every solve that does not measure it, so that a stale
    /// estimate soon forces a second iteration.
    theta: f64,
    /// Work done so far (diagnostics, not part of the state).
    pub(super) stats: Statistics,
}

impl<Dm: Dim> Newton<Dm>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    pub fn new(scale: OVector<f64, Dm>) -> Self {
        let (rows, _) = scale.shape_generic();
        Newton { jac: OMatrix::zeros_generic(rows, rows), jac_valid: false, scale, lu: None, theta: 1.0, stats: Statistics::default() }
    }

    /// Writes the Jacobian, its validity and the contraction rate.
    pub fn write(&self, w: &mut StateWriter) {
        w.bool(self.jac_valid);
        w.f64(self.theta);
        // A multibody Jacobian is mostly zeros (bodies couple through their elements
        // only): a bitmap of the entries that are not +0.0, then their values, keeps
        // the FMU state small and exact.
        let jac = self.jac.as_slice();
        let mut bits = vec![0u8; jac.len().div_ceil(8)];
        for (i, v) in jac.iter().enumerate() {
            if v.to_bits() != 0 {
                bits[i / 8] |= 1 << (i % 8);
            }
        }
        w.bytes(&bits);
        for v in jac.iter().filter(|v| v.to_bits() != 0) {
            w.f64(*v);
        }
    }

    /// Restores what [`Self::write`] wrote, for a state of the dimension of `scale`.
    pub fn read(scale: OVector<f64, Dm>, r: &mut StateReader) -> Result<Self, String> {
        let mut s = Newton::new(scale);
        s.jac_valid = r.bool()?;
        s.theta = r.f64()?;
        if !(0.0..=1.0).contains(&s.theta) {
            return Err(format!("Newton contraction rate {} in the state is outside [0, 1]", s.theta));
        }
        let jac = s.jac.as_mut_slice();
        let bits = r.bytes()?;
        if bits.len() != jac.len().div_ceil(8) {
            return Err(format!("the FMU state's Jacobian has a map of {} bytes, {} expected", bits.len(), jac.len().div_ceil(8)));
        }
        for (i, v) in jac.iter_mut().enumerate() {
            *v = if bits[i / 8] & (1 << (i % 8)) != 0 { r.f64()? } else { 0.0 };
        }
        if !jac.iter().all(|v| v.is_finite()) {
            return Err("the FMU state holds a Jacobian that is not finite".into());
        }
        Ok(s)
    }

    /// Forward differences about f(x) itself: a reused stage derivative differs from
    /// f(x) by the Newton residual over c, which the division by δ would amplify.
    pub fn update_jacobian<S: OdeSystem<Dm>>(&mut self, sys: &S, x: &OVector<f64, Dm>) {
        self.stats.jacobians += 1;
        self.stats.evaluations += x.len() as u64 + 1;
        let f0 = sys.rhs(x);
        let mut xp = x.clone();
        for j in 0..x.len() {
            let delta = 1e-7 * x[j].abs().max(FD_SCALE * self.scale[j]);
            xp[j] = x[j] + delta;
            let fp = sys.rhs(&xp);
            xp[j] = x[j];
            self.jac.set_column(j, &((fp - &f0) / delta));
        }
        self.jac_valid = true;
        self.lu = None;
        // A new Jacobian: its contraction rate is unknown.
        self.theta = 1.0;
    }

    /// Factors I − c J (kept while c stays the same); false when it is singular.
    /// `second_order`: the system's [`OdeSystem::second_order`].
    pub fn factor(&mut self, c: f64, second_order: Option<usize>) -> bool {
        if let Some((l, f)) = &self.lu {
            if *l == c && f.second_order() == second_order {
                return true;
            }
        }
        self.lu = match second_order {
            Some(n) => {
                // I − c B − c² A of the velocities (the module's comment of Factors).
                let (a, b) = (self.jac.view((n, 0), (n, n)), self.jac.view((n, n), (n, n)));
                let m = DMatrix::identity(n, n) - b * c - a * (c * c);
                let a_rows = (0..n)
                    .map(|j| {
                        let column = a.column(j);
                        let first = column.iter().position(|v| *v != 0.0).unwrap_or(0);
                        let end = column.iter().rposition(|v| *v != 0.0).map_or(0, |i| i + 1);
                        (first, end.max(first))
                    })
                    .collect();
                Lu::<Dyn>::new(m).map(|lu| Factors::SecondOrder { n, lu, a_rows })
            }
            None => {
                let (rows, _) = self.scale.shape_generic();
                Lu::new(OMatrix::<f64, Dm, Dm>::identity_generic(rows, rows) - &self.jac * c).map(Factors::Full)
            }
        }
        .map(|f| (c, f));
        self.lu.is_some()
    }

    /// (I − c J)⁻¹ r with the factors of the last [`Self::factor`].
    #[cfg(test)]
    pub fn solve(&self, r: &OVector<f64, Dm>) -> OVector<f64, Dm> {
        let mut out = r.clone();
        self.solve_in_place(&mut out);
        out
    }

    /// [`Self::solve`] overwriting r with the solution, without allocating: the
    /// reduced system's right-hand side r_v + c (A r_p + C r_s) is formed in r_v, solved
    /// there, and δp = r_p + c δv added in r_p.
    pub fn solve_in_place(&self, r: &mut OVector<f64, Dm>) {
        let (c, factors) = self.lu.as_ref().expect("factorised");
        match factors {
            Factors::Full(lu) => lu.solve_in_place(r.as_mut_slice()),
            Factors::SecondOrder { n, lu, a_rows } => {
                let n = *n;
                let dim = r.len();
                let (p, rest) = r.as_mut_slice().split_at_mut(n);
                let (v, s) = rest.split_at_mut(n);
                let jac = self.jac.as_slice();
                // c A r_p by columns, within each column's nonzero rows; then c C r_s.
                for (j, (&pj, &(first, end))) in p.iter().zip(a_rows).enumerate() {
                    let x = *c * pj;
                    if x != 0.0 {
                        let column = &jac[j * dim + n + first..j * dim + n + end];
                        for (vi, a) in v[first..end].iter_mut().zip(column) {
                            *vi += a * x;
                        }
                    }
                }
                let rs = DVectorView::from_slice(s, s.len());
                DVectorViewMut::from_slice(v, n).gemv(*c, &self.jac.view((n, 2 * n), (n, rs.len())), &rs, 1.0);
                lu.solve_in_place(v);
                for (pi, vi) in p.iter_mut().zip(v.iter()) {
                    *pi += *c * vi;
                }
            }
        }
    }

    /// The error estimate `raw` filtered through (I − c J)⁻¹ (Shampine), as an RMS norm
    /// in units of the tolerance. The filter damps the estimate's stiff components;
    /// it amplifies the others by at most 1/(1 − cλ) for a slowly growing mode λ, far
    /// below ten. So where the raw norm is under a tenth of `clamped_below`, the error
    /// at which the caller's step proposal reaches its largest ratio anyway, the
    /// filtered norm would give the same acceptance and proposal: the raw one is
    /// returned without the substitution (one of the two per step of a smooth run).
    pub fn filtered_error(&self, mut raw: OVector<f64, Dm>, x0: &OVector<f64, Dm>, x1: &OVector<f64, Dm>, rtol: f64, clamped_below: f64) -> f64 {
        let unfiltered = self.norm(&raw, x0, x1, rtol);
        if unfiltered <= 0.1 * clamped_below {
            return unfiltered;
        }
        self.solve_in_place(&mut raw);
        self.norm(&raw, x0, x1, rtol)
    }

    /// The RMS norm of `v` in units of the tolerance at the larger of x0 and x1.
    pub fn norm(&self, v: &OVector<f64, Dm>, x0: &OVector<f64, Dm>, x1: &OVector<f64, Dm>, rtol: f64) -> f64 {
        let n = v.len();
        let mut s = 0.0;
        for i in 0..n {
            let sc = rtol * (self.scale[i] + x0[i].abs().max(x1[i].abs()));
            s += (v[i] / sc).powi(2);
        }
        (s / n as f64).sqrt()
    }

    /// Solves Y − c f(Y) = ψ by simplified Newton from `y` (factors of I − c J in
    /// place); returns the iterate and the convergence rate (0 when one correction
    /// sufficed), or None when it diverges.
    pub fn iterate<S: OdeSystem<Dm>>(
        &mut self,
        sys: &S,
        psi: &OVector<f64, Dm>,
        mut y: OVector<f64, Dm>,
        c: f64,
        x0: &OVector<f64, Dm>,
        rtol: f64,
    ) -> Option<(OVector<f64, Dm>, f64)> {
        let mut prev = f64::INFINITY;
        // The rate remembered from earlier solves, relaxed towards 1 (Hairer's
        // faccon = max(faccon, uround)^0.8).
        let mut rate: f64 = self.theta.max(1e-4).powf(0.8).min(0.9);
        self.theta = rate;
        for it in 0..MAX_NEWTON {
            self.stats.evaluations += 1;
            // The correction −(y − c f(y) − ψ), solved in place.
            let mut dy = sys.rhs(&y);
            for ((d, yi), p) in dy.iter_mut().zip(y.iter()).zip(psi.iter()) {
                *d = p - (yi - *d * c);
            }
            self.solve_in_place(&mut dy);
            y += &dy;
            let n = self.norm(&dy, x0, &y, rtol);
            if !n.is_finite() {
                return None;
            }
            if it > 0 {
                rate = n / prev;
                if rate > 0.9 {
                    return None;
                }
                self.theta = rate;
            }
            // Converged when the remaining error, estimated from the contraction rate,
            // is a small fraction of the tolerance.
            if n < 1e-3 || rate / (1.0 - rate) * n < KAPPA {
                // Only a measured rate may ask for a new Jacobian, and only one measured
                // on corrections above the model's own noise (an iterative contact
                // search converged to a fraction of the tolerance): the ratio of two
                // corrections far inside the tolerance says nothing of the Jacobian.
                let measured = it > 0 && prev > NOISE_FLOOR;
                return Some((y, if measured { rate } else { 0.0 }));
            }
            prev = n;
        }
        None
    }

    /// After a failed factorisation or Newton solve: a Jacobian older than the step is
    /// renewed (true: retry the same step), a fresh one leaves only a smaller step
    /// (false). `fresh` tells and is updated.
    pub fn renew<S: OdeSystem<Dm>>(&mut self, sys: &S, x: &OVector<f64, Dm>, fresh: &mut bool) -> bool {
        if *fresh {
            return false;
        }
        self.update_jacobian(sys, x);
        *fresh = true;
        true
    }

    /// After an accepted step whose Newton solve contracted at `rate`: a slow
    /// contraction asks for a new Jacobian, taken at once at `x` when the span goes
    /// on (`more`). Returns whether the Jacobian is then fresh.
    pub fn after_step<S: OdeSystem<Dm>>(&mut self, sys: &S, x: &OVector<f64, Dm>, rate: f64, more: bool) -> bool {
        if rate > 0.3 {
            self.jac_valid = false;
        }
        if !self.jac_valid && more {
            self.update_jacobian(sys, x);
            return true;
        }
        false
    }
}

/// The step towards a communication point `remaining` away: `h`, or exactly the rest
/// (without a sliver step after it); an error when it falls below `min_step` short of
/// the point.
pub fn landing(h: f64, remaining: f64, t: f64, min_step: f64) -> Result<f64, StepFailure> {
    let h = if h >= remaining * (1.0 - 1e-12) {
        remaining
    } else if h > 0.5 * remaining {
        0.5 * remaining
    } else {
        h
    };
    if h < min_step && h < remaining {
        return Err(StepFailure::StepTooSmall { t, h });
    }
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    #[test]
    fn second_order_factors_solve_the_full_system() {
        // x = (p[3], v[3], s[2]): J = [[0, I, 0], [A, B, C], [0, 0, 0]] with
        // arbitrary A, B, C; the reduced solve equals the full one.
        let (n, m) = (3, 2);
        let dim = 2 * n + m;
        let mut newton = Newton::new(DVector::from_element(dim, 1.0));
        let mut seed = 12345u64;
        let mut random = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for i in 0..n {
            newton.jac[(i, n + i)] = 1.0;
            for j in 0..dim {
                newton.jac[(n + i, j)] = 50.0 * random();
            }
        }
        let r = DVector::from_fn(dim, |_, _| random());
        let c = 0.013;
        assert!(newton.factor(c, None));
        let full = newton.solve(&r);
        assert!(newton.factor(c, Some(n)));
        assert!(matches!(newton.lu, Some((_, Factors::SecondOrder { .. }))));
        let reduced = newton.solve(&r);
        assert!((&full - &reduced).norm() < 1e-13 * full.norm(), "{full} {reduced}");
        // The residual of the full system, against its matrix itself.
        let matrix = DMatrix::identity(dim, dim) - &newton.jac * c;
        assert!((matrix * reduced - r).norm() < 1e-13);
    }
}
