//! Band Cholesky (`LDLᵀ`) factorisation: the time integrator's effective matrix, factorised
//! once and solved every step.
//!
//! The mesh numbers its unknowns along the line, station by station, contact wire
//! and messenger interleaved (`mesh::Mesh::from_design`), so every element and
//! dropper couples unknowns a few indices apart: the matrix is banded, and its
//! Cholesky factor has no fill outside the band (Golub & Van Loan, *Matrix
//! Computations*, 4th ed., §4.3.5, band Cholesky). The factor is stored as dense
//! rows of the band, padded to a fixed width so that the per-row loops of the
//! triangular solves have a length known at compile time: they then run over
//! contiguous memory without bounds checks, unrolled, with independent partial
//! sums, where a general sparse solve (faer's simplicial one on the same factor,
//! about twice slower on the EN 50318 mesh, half-bandwidth 11) addresses every
//! entry indirectly. Assembly, the products and the static solve's LU stay sparse
//! (`sparse`).

use super::sparse::Matrix;

/// Largest `|i − j|` over the stored entries of a square sparse matrix.
pub fn half_bandwidth(a: &Matrix) -> usize {
    let sym = a.0.symbolic();
    (0..a.n()).flat_map(|j| sym.row_idx()[sym.col_ptr()[j]..sym.col_ptr()[j + 1]].iter().map(move |&i| i.abs_diff(j))).max().unwrap_or(0)
}

/// A vector that is zero outside one window, `values` from index `start`: the
/// response `A⁻¹b` to a load `b` on a few coordinates, kept where it is not
/// negligible. The integrator's matrix is dominated by its mass term `M/(βh²)`, so
/// such a response decays away from the load, and the updates that use it every
/// step need not run over the whole line (on the EN 50318 mesh with 2 ms steps the
/// window is about a third of it: the stiff axial coupling of the wires carries the
/// response further than the bending waves do).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Local {
    pub start: usize,
    pub values: Vec<f64>,
}

/// Entries below this fraction of a response's largest are dropped: far below the
/// rounding of the solve itself.
const NEGLIGIBLE: f64 = 1e-17;

impl Local {
    /// The window of `x` outside which every entry is below [`NEGLIGIBLE`] times the
    /// largest.
    pub fn truncated(x: &[f64]) -> Local {
        // A non-finite entry is kept with everything else: dropping it would read
        // as no response at all.
        if !x.iter().all(|v| v.is_finite()) {
            return Local { start: 0, values: x.to_vec() };
        }
        let max = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let keep = |v: &f64| v.abs() > NEGLIGIBLE * max;
        match (x.iter().position(keep), x.iter().rposition(keep)) {
            (Some(a), Some(b)) => Local { start: a, values: x[a..=b].to_vec() },
            _ => Local::default(),
        }
    }

    /// Entry `i`.
    #[inline]
    pub fn get(&self, i: usize) -> f64 {
        i.checked_sub(self.start).and_then(|k| self.values.get(k)).copied().unwrap_or(0.0)
    }

    /// `y += s · self`.
    #[inline]
    pub fn add_scaled_to(&self, s: f64, y: &mut [f64]) {
        for (y, v) in y[self.start..self.start + self.values.len()].iter_mut().zip(&self.values) {
            *y += s * v;
        }
    }
}

/// `A = L D Lᵀ` (square-root-free Cholesky) of a symmetric positive definite band
/// matrix, `L` unit lower triangular, kept twice: by rows for the forward sweep and
/// by columns for the backward one, so that both sweeps are dot products over
/// contiguous windows of the right-hand side.
///
/// Layout: `P` = the half-bandwidth + 1 rounded up to a multiple of four. Row `i` of
/// `lower` holds `L_{i, i−P+1 ..= i}`, row `i` of `upper` holds `L_{i ..= i+P−1, i}`;
/// entries outside the band or the matrix are zero, and so is the (unit) diagonal's
/// place.
///
/// Why this shape: a substitution is a chain, each unknown waiting for the one
/// before. With a unit diagonal the link between neighbours is one multiplication
/// and one subtraction (`D⁻¹` is applied to all unknowns at once between the
/// sweeps), and the three newest unknowns are carried in registers: reading them
/// back from memory right after they were written would stall the chain on the
/// store (a wide load over a fresh narrow store cannot be forwarded).
#[derive(Clone, Debug)]
pub struct BandCholesky {
    n: usize,
    /// Stored width `P` of a row.
    p: usize,
    lower: Vec<f64>,
    upper: Vec<f64>,
    inv_d: Vec<f64>,
}

/// `Σ aₖ bₖ` over `k ∈ [lo, hi)` of `P` entries with four independent partial sums
/// (one running sum is a chain of dependent additions, which the compiler may not
/// reorder). `lo`, `hi` are constants where it is inlined.
#[inline(always)]
fn dot<const P: usize>(a: &[f64; P], b: &[f64; P], lo: usize, hi: usize) -> f64 {
    let mut acc = [0.0; 4];
    for k in (0..P).step_by(4) {
        for j in 0..4 {
            if k + j >= lo && k + j < hi {
                acc[j] += a[k + j] * b[k + j];
            }
        }
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3])
}

impl BandCholesky {
    /// Factorises the symmetric positive definite `a` (both triangles stored, as the
    /// assembly gives them; the lower one is read).
    pub fn new(a: &Matrix) -> Result<BandCholesky, String> {
        let n = a.n();
        let w = half_bandwidth(a);
        let p = (w + 1).div_ceil(4) * 4;
        // The lower band of A in the row layout: entry (i, j) at i·P + P−1 − (i−j).
        let at = |i: usize, j: usize| i * p + p - 1 - (i - j);
        let mut l = vec![0.0; n * p];
        let sym = a.0.symbolic();
        for j in 0..n {
            for k in sym.col_ptr()[j]..sym.col_ptr()[j + 1] {
                let i = sym.row_idx()[k];
                if i >= j {
                    l[at(i, j)] += a.0.val()[k];
                }
            }
        }
        // Row by row (Golub & Van Loan Alg. 4.1.2 restricted to the band), with
        // u_ik = L_ik d_k: u_ij = A_ij − Σ_{k<j} u_ik L_jk, L_ij = u_ij / d_j,
        // d_i = A_ii − Σ_{k<i} u_ik L_ik.
        let mut d = vec![0.0; n];
        let mut u = vec![0.0; p];
        for i in 0..n {
            let lo = i.saturating_sub(w);
            for j in lo..i {
                let mut s = l[at(i, j)];
                for k in lo.max(j.saturating_sub(w))..j {
                    s -= u[k + p - 1 - i] * l[at(j, k)];
                }
                u[j + p - 1 - i] = s;
                l[at(i, j)] = s / d[j];
            }
            let s = l[at(i, i)] - (lo..i).map(|k| u[k + p - 1 - i] * l[at(i, k)]).sum::<f64>();
            if !(s > 0.0 && s.is_finite()) {
                return Err(format!("band Cholesky: matrix not positive definite (pivot {s:e} at row {i})"));
            }
            d[i] = s;
            l[at(i, i)] = 0.0;
        }
        let mut upper = vec![0.0; n * p];
        for i in 0..n {
            for j in (i + 1).saturating_sub(p)..i {
                upper[j * p + i - j] = l[at(i, j)];
            }
        }
        Ok(BandCholesky { n, p, lower: l, upper, inv_d: d.iter().map(|v| 1.0 / v).collect() })
    }

    /// The factor of the `n × n` identity (a placeholder before the first
    /// factorisation).
    pub fn identity(n: usize) -> BandCholesky {
        BandCholesky { n, p: 4, lower: vec![0.0; 4 * n], upper: vec![0.0; 4 * n], inv_d: vec![1.0; n] }
    }

    pub fn n(&self) -> usize {
        self.n
    }

    /// The response `A⁻¹b` to the load `b` on a few coordinates, as a [`Local`].
    pub fn solve_local(&self, load: &[(usize, f64)]) -> Local {
        let mut x = vec![0.0; self.n];
        for &(i, v) in load {
            x[i] += v;
        }
        self.solve_in_place(&mut x);
        Local::truncated(&x)
    }

    /// Solves `A x = b` in place.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        assert_eq!(b.len(), self.n);
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.solve_avx2(b) };
        }
        self.solve_any(b);
    }

    /// [`Self::solve_any`] compiled for AVX2 (four lanes where the baseline x86-64
    /// has two; no FMA, so that the result is bit for bit the baseline's, the same
    /// operations in the same order): −15 % instructions per solve on the EN 50318
    /// mesh (the substitution chain stays scalar).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn solve_avx2(&self, b: &mut [f64]) {
        self.solve_any(b);
    }

    #[inline(always)]
    fn solve_any(&self, b: &mut [f64]) {
        match self.p {
            8 => self.solve_fixed::<8>(b),
            12 => self.solve_fixed::<12>(b),
            16 => self.solve_fixed::<16>(b),
            20 => self.solve_fixed::<20>(b),
            24 => self.solve_fixed::<24>(b),
            _ => {
                self.forward_general(b, 0..self.n);
                self.scale(b);
                self.backward_general(b, 0..self.n);
            }
        }
    }

    #[inline(always)]
    fn scale(&self, b: &mut [f64]) {
        for (v, s) in b.iter_mut().zip(&self.inv_d) {
            *v *= s;
        }
    }

    /// The solve for a row width `P ≥ 8` known at compile time. The interior rows
    /// take whole windows of `P` entries of `b`; the `P−1` rows at the start
    /// (forward) and at the end (backward) take the general path.
    #[inline(always)]
    fn solve_fixed<const P: usize>(&self, b: &mut [f64]) {
        let n = self.n;
        let edge = (P - 1).min(n);
        // L z = b: z_i = b_i − Σ_{k<i} L_ik z_k, the three newest z in registers.
        self.forward_general(b, 0..edge);
        let (mut z1, mut z2, mut z3) = if edge == P - 1 { (b[edge - 1], b[edge - 2], b[edge - 3]) } else { (0.0, 0.0, 0.0) };
        for i in edge..n {
            let row: &[f64; P] = self.lower[i * P..(i + 1) * P].try_into().unwrap();
            let win: &[f64; P] = b[i + 1 - P..=i].try_into().unwrap();
            let older = dot(row, win, 0, P - 4);
            let z = ((b[i] - older) - row[P - 4] * z3 - row[P - 3] * z2) - row[P - 2] * z1;
            b[i] = z;
            (z3, z2, z1) = (z2, z1, z);
        }
        self.scale(b);
        // Lᵀ x = y: x_i = y_i − Σ_{k>i} L_ki x_k, the three newest x in registers.
        let tail = n - edge;
        self.backward_general(b, tail..n);
        let (mut x1, mut x2, mut x3) = if edge == P - 1 { (b[tail], b[tail + 1], b[tail + 2]) } else { (0.0, 0.0, 0.0) };
        for i in (0..tail).rev() {
            let col: &[f64; P] = self.upper[i * P..(i + 1) * P].try_into().unwrap();
            let win: &[f64; P] = b[i..i + P].try_into().unwrap();
            let older = dot(col, win, 4, P);
            let x = ((b[i] - older) - col[3] * x3 - col[2] * x2) - col[1] * x1;
            b[i] = x;
            (x3, x2, x1) = (x2, x1, x);
        }
    }

    /// Forward substitution (unit `L`) over `rows`, any width.
    fn forward_general(&self, b: &mut [f64], rows: std::ops::Range<usize>) {
        let p = self.p;
        for i in rows {
            let lo = (i + 1).saturating_sub(p);
            let row = &self.lower[i * p + p - 1 - (i - lo)..i * p + p - 1];
            let s: f64 = row.iter().zip(&b[lo..i]).map(|(l, y)| l * y).sum();
            b[i] -= s;
        }
    }

    /// Backward substitution (unit `Lᵀ`) over `rows`, taken in reverse, any width.
    fn backward_general(&self, b: &mut [f64], rows: std::ops::Range<usize>) {
        let (p, n) = (self.p, self.n);
        for i in rows.rev() {
            let hi = (i + p).min(n);
            let col = &self.upper[i * p + 1..i * p + hi - i];
            let s: f64 = col.iter().zip(&b[i + 1..hi]).map(|(l, x)| l * x).sum();
            b[i] -= s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catenary::sparse::Assembly;

    /// A symmetric positive definite matrix of half-bandwidth `w` with zeros inside
    /// the band (like the two wires' blocks).
    fn sample(n: usize, w: usize) -> Matrix {
        let mut a = Assembly::new(n);
        for i in 0..n {
            a.add(i, i, 4.0 * w as f64 + 1.0 + (i % 5) as f64);
            for d in 1..=w {
                if i + d < n && (i + 2 * d) % 3 != 0 {
                    let v = -1.0 / d as f64 + 0.01 * (i % 7) as f64;
                    a.add(i, i + d, v);
                    a.add(i + d, i, v);
                }
            }
        }
        a.build()
    }

    #[test]
    fn band_cholesky_solves_like_the_sparse_lu_for_every_width() {
        // Widths on every fixed path (P = 8 … 24), the general one (P = 4 and beyond
        // 24), and matrices shorter than a row.
        for (n, w) in [(37, 3), (40, 7), (61, 11), (50, 13), (50, 17), (45, 23), (30, 26), (5, 11), (11, 11), (1, 0)] {
            let m = sample(n, w);
            assert_eq!(half_bandwidth(&m), w.min(n - 1));
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() + 0.1 * i as f64).collect();
            let mut rhs = vec![0.0; n];
            m.mul_add(&x, 1.0, &mut rhs);
            let mut sol = rhs.clone();
            let factor = BandCholesky::new(&m).unwrap();
            factor.solve_in_place(&mut sol);
            // The AVX2 build of the solve (where the CPU has it) gives the baseline's bits.
            let mut baseline = rhs.clone();
            factor.solve_any(&mut baseline);
            assert!(sol.iter().zip(&baseline).all(|(a, b)| a.to_bits() == b.to_bits()), "n {n}, w {w}: AVX2 and baseline solves differ");
            let mut lu = rhs.clone();
            m.lu().unwrap().solve_in_place(&mut lu);
            for i in 0..n {
                assert!((sol[i] - x[i]).abs() < 1e-11 && (lu[i] - x[i]).abs() < 1e-11, "n {n}, w {w}, row {i}");
            }
        }
    }

    #[test]
    fn identity_solves_to_the_right_hand_side() {
        let mut b: Vec<f64> = (0..9).map(|i| i as f64 - 3.5).collect();
        let expected = b.clone();
        BandCholesky::identity(9).solve_in_place(&mut b);
        assert_eq!(b, expected);
    }

    #[test]
    fn a_local_response_is_the_full_one_where_it_matters() {
        // A mass-dominated band matrix: the response to a unit load decays away from it.
        let n = 400;
        let m = sample(n, 7);
        let c = BandCholesky::new(&m).unwrap();
        let local = c.solve_local(&[(200, 1.0), (201, -0.5)]);
        let mut full = vec![0.0; n];
        full[200] = 1.0;
        full[201] = -0.5;
        c.solve_in_place(&mut full);
        let max = full.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for (i, v) in full.iter().enumerate() {
            assert!((local.get(i) - v).abs() <= 1e-17 * max, "entry {i}");
        }
        assert!(local.values.len() < n / 2, "window {} of {n}", local.values.len());
        let mut y = vec![1.0; n];
        local.add_scaled_to(2.0, &mut y);
        assert!((y[200] - (1.0 + 2.0 * full[200])).abs() < 1e-15 && y[0] == 1.0);
        // A non-finite response is kept whole.
        let bad = Local::truncated(&[0.0, f64::NAN, 1.0, 0.0]);
        assert_eq!((bad.start, bad.values.len()), (0, 4));
    }

    #[test]
    fn indefinite_matrix_is_refused() {
        let mut a = Assembly::new(2);
        a.add(0, 0, 1.0);
        a.add(0, 1, 2.0);
        a.add(1, 0, 2.0);
        a.add(1, 1, 1.0);
        let e = BandCholesky::new(&a.build()).unwrap_err();
        assert!(e.contains("not positive definite"), "{e}");
    }
}
