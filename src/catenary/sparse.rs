//! Sparse matrices of the catenary's finite-element system, held in faer.
//!
//! Assembly by triplets (duplicates summed), products by the compressed-column
//! structure, and the sparse LU of the non-symmetric saddle-point (Newton–KKT)
//! matrix of the static form finding. The time integrator's symmetric positive
//! definite matrix is banded in the mesh's order and factorised by `band`.

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMat, Triplet};
use faer::MatMut;

/// Triplet list of an `n × n` matrix being assembled.
#[derive(Clone, Debug, Default)]
pub struct Assembly {
    pub n: usize,
    entries: Vec<Triplet<usize, usize, f64>>,
}

impl Assembly {
    pub fn new(n: usize) -> Self {
        Assembly { n, entries: Vec::new() }
    }

    #[inline]
    pub fn add(&mut self, row: usize, col: usize, v: f64) {
        if v != 0.0 {
            self.entries.push(Triplet::new(row, col, v));
        }
    }

    /// Adds `s · other` entry by entry.
    pub fn add_scaled(&mut self, other: &Assembly, s: f64) {
        self.entries.extend(other.entries.iter().map(|t| Triplet::new(t.row, t.col, s * t.val)));
    }

    /// Makes the rows and columns of the `fixed` degrees of freedom those of the
    /// identity, so that a fixed coordinate decouples (its increment is zero).
    pub fn constrain(&mut self, fixed: &[bool]) {
        self.entries.retain(|t| !(fixed.get(t.row).copied().unwrap_or(false) || fixed.get(t.col).copied().unwrap_or(false)));
        for (i, &f) in fixed.iter().enumerate() {
            if f {
                self.entries.push(Triplet::new(i, i, 1.0));
            }
        }
    }

    pub fn build(&self) -> Matrix {
        Matrix(SparseColMat::try_new_from_triplets(self.n, self.n, &self.entries).expect("valid triplets"))
    }
}

/// A square sparse matrix in compressed-column form.
#[derive(Clone, Debug)]
pub struct Matrix(pub SparseColMat<usize, f64>);

impl Matrix {
    pub fn n(&self) -> usize {
        self.0.nrows()
    }

    pub fn nnz(&self) -> usize {
        self.0.val().len()
    }

    /// `y += s · A x`.
    pub fn mul_add(&self, x: &[f64], s: f64, y: &mut [f64]) {
        let sym = self.0.symbolic();
        let (cp, ri, val) = (sym.col_ptr(), sym.row_idx(), self.0.val());
        for (j, &xj) in x.iter().enumerate() {
            let sx = s * xj;
            if sx == 0.0 {
                continue;
            }
            for k in cp[j]..cp[j + 1] {
                y[ri[k]] += val[k] * sx;
            }
        }
    }

    /// Sparse LU factor with partial pivoting.
    pub fn lu(&self) -> Result<LuFactor, String> {
        self.0.sp_lu().map(LuFactor).map_err(|e| format!("sparse LU failed: {e:?}"))
    }

    /// Sparse LU reusing the symbolic analysis of `pattern` while the sparsity
    /// pattern is the one it was made for (a Newton iteration's matrices usually
    /// share it; an entry that turns exactly zero drops out of the assembly and
    /// changes it, and the analysis is then redone).
    pub fn lu_reusing(&self, pattern: &mut LuPattern) -> Result<LuFactor, String> {
        let sym = self.0.symbolic();
        let same = matches!(&pattern.0, Some((c, r, _)) if c.as_slice() == sym.col_ptr() && r.as_slice() == sym.row_idx());
        if !same {
            let symbolic = SymbolicLu::try_new(sym).map_err(|e| format!("sparse LU (symbolic) failed: {e:?}"))?;
            pattern.0 = Some((sym.col_ptr().to_vec(), sym.row_idx().to_vec(), symbolic));
        }
        let symbolic = pattern.0.as_ref().expect("set above").2.clone();
        Lu::try_new_with_symbolic(symbolic, self.0.as_ref()).map(LuFactor).map_err(|e| format!("sparse LU failed: {e:?}"))
    }
}

/// The symbolic LU analysis of one sparsity pattern, for [`Matrix::lu_reusing`].
#[derive(Default)]
pub struct LuPattern(Option<(Vec<usize>, Vec<usize>, SymbolicLu<usize>)>);

/// Two symmetric matrices on the union of their patterns, for
/// `y += s₁ A x₁ + s₂ B x₂` in one pass: the mass and stiffness products of the
/// integrator's residual share their structure. Only the strict upper triangle is
/// stored (each entry serves both of its symmetric positions) with 32-bit row
/// indices, plus the diagonals: a third of the memory traffic of two full products.
#[derive(Clone, Debug)]
pub struct Pair {
    col_ptr: Vec<u32>,
    row: Vec<u32>,
    a: Vec<f64>,
    b: Vec<f64>,
    diag_a: Vec<f64>,
    diag_b: Vec<f64>,
}

impl Pair {
    /// `a` and `b` must be symmetric (as assembled; not checked).
    pub fn new(a: &Matrix, b: &Matrix) -> Pair {
        let n = a.n();
        assert!(a.nnz() + b.nnz() < u32::MAX as usize && n < u32::MAX as usize);
        let (sa, sb) = (a.0.symbolic(), b.0.symbolic());
        let (mut col_ptr, mut row, mut va, mut vb) = (vec![0u32], Vec::new(), Vec::new(), Vec::new());
        let (mut diag_a, mut diag_b) = (vec![0.0; n], vec![0.0; n]);
        for j in 0..n {
            let mut ea: Vec<(usize, f64)> = (sa.col_ptr()[j]..sa.col_ptr()[j + 1]).map(|k| (sa.row_idx()[k], a.0.val()[k])).collect();
            let mut eb: Vec<(usize, f64)> = (sb.col_ptr()[j]..sb.col_ptr()[j + 1]).map(|k| (sb.row_idx()[k], b.0.val()[k])).collect();
            ea.sort_by_key(|e| e.0);
            eb.sort_by_key(|e| e.0);
            let (mut i, mut k) = (0, 0);
            while i < ea.len() || k < eb.len() {
                let ra = ea.get(i).map_or(usize::MAX, |e| e.0);
                let rb = eb.get(k).map_or(usize::MAX, |e| e.0);
                let r = ra.min(rb);
                let x = if ra == r {
                    i += 1;
                    ea[i - 1].1
                } else {
                    0.0
                };
                let y = if rb == r {
                    k += 1;
                    eb[k - 1].1
                } else {
                    0.0
                };
                if r == j {
                    diag_a[j] = x;
                    diag_b[j] = y;
                } else if r < j {
                    row.push(r as u32);
                    va.push(x);
                    vb.push(y);
                }
            }
            col_ptr.push(row.len() as u32);
        }
        Pair { col_ptr, row, a: va, b: vb, diag_a, diag_b }
    }

    /// `y += s₁ A x₁ + s₂ B x₂`.
    pub fn mul_add(&self, x1: &[f64], s1: f64, x2: &[f64], s2: f64, y: &mut [f64]) {
        for j in 0..x1.len() {
            let (u, w) = (s1 * x1[j], s2 * x2[j]);
            let mut acc = self.diag_a[j] * u + self.diag_b[j] * w;
            for k in self.col_ptr[j] as usize..self.col_ptr[j + 1] as usize {
                let r = self.row[k] as usize;
                let (ak, bk) = (self.a[k], self.b[k]);
                // Entry (r, j), r < j, and its mirror (j, r).
                y[r] += ak * u + bk * w;
                acc += s1 * ak * x1[r] + s2 * bk * x2[r];
            }
            y[j] += acc;
        }
    }
}

/// `PA = LU`, solved in place.
pub struct LuFactor(Lu<usize, f64>);

impl LuFactor {
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let n = b.len();
        self.0.solve_in_place(MatMut::from_column_major_slice_mut(b, n, 1));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assemble_multiply_and_solve() {
        let n = 6;
        let mut a = Assembly::new(n);
        for i in 0..n {
            a.add(i, i, 2.0);
            a.add(i, i, 2.0);
            if i + 1 < n {
                a.add(i, i + 1, -1.0);
                a.add(i + 1, i, -1.0);
            }
        }
        let m = a.build();
        let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
        let mut b = vec![0.0; n];
        m.mul_add(&x, 1.0, &mut b);
        assert_eq!(b[0], 4.0 - 2.0);
        let mut z = b.clone();
        m.lu().unwrap().solve_in_place(&mut z);
        // The symbolic analysis reused for a matrix of the same pattern.
        let mut pattern = LuPattern::default();
        for scale in [1.0, 2.0] {
            let mut scaled = a.clone();
            scaled.add_scaled(&a, scale - 1.0);
            let mut w = b.clone();
            scaled.build().lu_reusing(&mut pattern).unwrap().solve_in_place(&mut w);
            for i in 0..n {
                assert!((w[i] * scale - x[i]).abs() < 1e-12);
            }
        }
        for i in 0..n {
            assert!((z[i] - x[i]).abs() < 1e-12);
        }
        let mut c = a.clone();
        c.constrain(&[false, true, false, false, false, false]);
        let mut d = vec![0.0; n];
        c.build().mul_add(&x, 1.0, &mut d);
        assert_eq!(d[1], 2.0);
        assert_eq!(d[0], 4.0);
        // The pair product equals the two products.
        let mut e = Assembly::new(n);
        e.add(0, 5, 3.0);
        e.add(5, 0, 3.0);
        e.add(2, 2, -1.0);
        let (ma, mb) = (a.build(), e.build());
        let p = Pair::new(&ma, &mb);
        let x2: Vec<f64> = (0..n).map(|i| (i * i) as f64).collect();
        let (mut y1, mut y2) = (vec![0.5; n], vec![0.5; n]);
        p.mul_add(&x, 2.0, &x2, -3.0, &mut y1);
        ma.mul_add(&x, 2.0, &mut y2);
        mb.mul_add(&x2, -3.0, &mut y2);
        assert_eq!(y1, y2);
    }
}
