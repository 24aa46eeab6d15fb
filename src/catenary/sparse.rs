//! Sparse matrices of the catenary's finite-element system, held in faer.
//!
//! Assembly by triplets (duplicates summed), products by the compressed-column
//! structure, and the sparse LU of the non-symmetric saddle-point (Newton–KKT)
//! matrix of the static form finding. The time integrator's symmetric positive
//! definite matrix is banded in the mesh's order and factorised by `band`.

use crate::math::simd::with_avx2;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMat, Triplet};
use faer::MatMut;

/// Triplet list of an `n × n` matrix being assembled.
#[derive(Clone, Debug, Default)]
pub struct Assembly {
    pub n: usize,
    entries: Vec<Triplet<usize, usize, f64>>,
    /// Whether entries that are exactly zero stay in the pattern (see
    /// [`Self::keeping_zeros`]).
    keep_zeros: bool,
}

impl Assembly {
    pub fn new(n: usize) -> Self {
        Assembly { n, entries: Vec::new(), keep_zeros: false }
    }

    /// An assembly whose pattern holds every entry added, zeros included: the matrices
    /// of an iteration then share one pattern even where some entries vanish at its
    /// start (a straight wire's cross-coupling terms), so that the symbolic LU
    /// analysis is made once ([`Matrix::lu_reusing`]) rather than at each pattern change.
    pub fn keeping_zeros(n: usize) -> Self {
        Assembly { n, entries: Vec::new(), keep_zeros: true }
    }

    #[inline]
    pub fn add(&mut self, row: usize, col: usize, v: f64) {
        if v != 0.0 || self.keep_zeros {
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

/// Side of the dense blocks of [`Pair`]: the coordinates of one planar ANCF node
/// (position and position gradient, `mesh::NODE_DOFS`).
pub const BLOCK: usize = 4;

/// One `BLOCK × BLOCK` block of both matrices, by columns: `a[c][r]` is entry
/// `(r, c)` of the block of `A`.
#[derive(Clone, Copy, Debug, Default)]
struct Block {
    a: [[f64; BLOCK]; BLOCK],
    b: [[f64; BLOCK]; BLOCK],
}

/// Two matrices on the union of their patterns, in dense `BLOCK × BLOCK` blocks, for
/// `y += s₁ A x₁ + s₂ B x₂` in one pass: the mass and stiffness products of the
/// integrator's residual. The mesh numbers the coordinates node by node, so an
/// element couples whole nodes and its entries fill node blocks (half of them zero
/// in the mass matrix, whose axial and vertical coordinates do not couple, fewer in
/// the tangent). A block row is a few dense 4 × 4 products on contiguous windows of
/// `x₁`, `x₂`: no index per entry, and loops of constant length that the compiler
/// unrolls and vectorises; each `yᵢ` is written once. Entry by entry (compressed
/// columns, one index per entry and a scattered update) the same product took
/// about five times the instructions on the EN 50318 mesh.
#[derive(Clone, Debug)]
pub struct Pair {
    /// Block row `I` holds the blocks `row_ptr[I]..row_ptr[I + 1]` of `blocks`,
    /// in block columns `col`.
    row_ptr: Vec<u32>,
    col: Vec<u32>,
    blocks: Vec<Block>,
}

impl Pair {
    /// `a` and `b` of the same size, a multiple of [`BLOCK`].
    pub fn new(a: &Matrix, b: &Matrix) -> Pair {
        let n = a.n();
        assert!(n.is_multiple_of(BLOCK) && b.n() == n, "a pair of {n} × {n} and {0} × {0} matrices, not in blocks of {BLOCK}", b.n());
        let rows = n / BLOCK;
        assert!(rows < u32::MAX as usize);
        // Block columns of each block row, then the entries.
        let mut pattern: Vec<Vec<u32>> = vec![Vec::new(); rows];
        for m in [a, b] {
            let sym = m.0.symbolic();
            for j in 0..n {
                for &i in &sym.row_idx()[sym.col_ptr()[j]..sym.col_ptr()[j + 1]] {
                    pattern[i / BLOCK].push((j / BLOCK) as u32);
                }
            }
        }
        let (mut row_ptr, mut col) = (vec![0u32], Vec::new());
        for p in &mut pattern {
            p.sort_unstable();
            p.dedup();
            col.extend_from_slice(p);
            row_ptr.push(col.len() as u32);
        }
        let mut blocks = vec![Block::default(); col.len()];
        for (m, first) in [(a, true), (b, false)] {
            let sym = m.0.symbolic();
            for j in 0..n {
                for k in sym.col_ptr()[j]..sym.col_ptr()[j + 1] {
                    let i = sym.row_idx()[k];
                    let (lo, hi) = (row_ptr[i / BLOCK] as usize, row_ptr[i / BLOCK + 1] as usize);
                    let at = lo + col[lo..hi].binary_search(&((j / BLOCK) as u32)).expect("in the pattern");
                    let block = &mut blocks[at];
                    let target = if first { &mut block.a } else { &mut block.b };
                    target[j % BLOCK][i % BLOCK] += m.0.val()[k];
                }
            }
        }
        Pair { row_ptr, col, blocks }
    }

    /// `y += s₁ A x₁ + s₂ B x₂`, compiled for AVX2 where the CPU has it (a block
    /// column in one register where the baseline x86-64 takes two): −46 %
    /// instructions per product on the EN 50318 mesh, the same bits (tested).
    pub fn mul_add(&self, x1: &[f64], s1: f64, x2: &[f64], s2: f64, y: &mut [f64]) {
        with_avx2!({ self.mul_add_any(x1, s1, x2, s2, y) })
    }

    #[inline(always)]
    fn mul_add_any(&self, x1: &[f64], s1: f64, x2: &[f64], s2: f64, y: &mut [f64]) {
        let rows = self.row_ptr.len() - 1;
        let (x1, x2, y) = (&x1[..rows * BLOCK], &x2[..rows * BLOCK], &mut y[..rows * BLOCK]);
        for (r, yr) in y.chunks_exact_mut(BLOCK).enumerate() {
            let mut acc = [0.0; BLOCK];
            let (lo, hi) = (self.row_ptr[r] as usize, self.row_ptr[r + 1] as usize);
            for (block, &c) in self.blocks[lo..hi].iter().zip(&self.col[lo..hi]) {
                let c = c as usize * BLOCK;
                let u: &[f64; BLOCK] = x1[c..c + BLOCK].try_into().unwrap();
                let w: &[f64; BLOCK] = x2[c..c + BLOCK].try_into().unwrap();
                for k in 0..BLOCK {
                    let (uk, wk) = (s1 * u[k], s2 * w[k]);
                    for ((acc, a), b) in acc.iter_mut().zip(&block.a[k]).zip(&block.b[k]) {
                        *acc += a * uk + b * wk;
                    }
                }
            }
            for (y, a) in yr.iter_mut().zip(acc) {
                *y += a;
            }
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
        // (In blocks of four: eight coordinates.)
        let n = 8;
        let mut a = Assembly::new(n);
        for i in 0..n {
            a.add(i, i, 2.0 + i as f64);
            if i + 1 < n {
                a.add(i, i + 1, -1.0);
                a.add(i + 1, i, -1.0);
            }
        }
        let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
        let mut e = Assembly::new(n);
        e.add(0, 5, 3.0);
        e.add(5, 0, 3.0);
        e.add(2, 2, -1.0);
        e.add(7, 1, 0.5);
        e.add(1, 7, 0.5);
        let (ma, mb) = (a.build(), e.build());
        let p = Pair::new(&ma, &mb);
        let x2: Vec<f64> = (0..n).map(|i| (i * i) as f64).collect();
        let (mut y1, mut y2) = (vec![0.5; n], vec![0.5; n]);
        p.mul_add(&x, 2.0, &x2, -3.0, &mut y1);
        ma.mul_add(&x, 2.0, &mut y2);
        mb.mul_add(&x2, -3.0, &mut y2);
        assert_eq!(y1, y2);
        // The AVX2 build of the product (where the CPU has it) gives the baseline's bits,
        // here with values that round.
        let x3: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin() / 3.0).collect();
        let (mut y3, mut y4) = (vec![0.1; n], vec![0.1; n]);
        p.mul_add(&x3, 1.0 / 7.0, &x2, -0.3, &mut y3);
        p.mul_add_any(&x3, 1.0 / 7.0, &x2, -0.3, &mut y4);
        assert!(y3.iter().zip(&y4).all(|(a, b)| a.to_bits() == b.to_bits()), "{y3:?} {y4:?}");
    }
}
