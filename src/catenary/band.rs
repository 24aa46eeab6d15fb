//! Block `LDLᵀ` factorisation of a band matrix: the time integrator's effective
//! matrix, factorised once and solved every step.
//!
//! The mesh numbers its unknowns along the line, station by station (contact wire and
//! messenger node of a station next to each other, `mesh::Mesh::from_design`), and
//! every element and dropper couples a station only with itself and its neighbours:
//! cut into blocks of one station's unknowns (8), the matrix is block tridiagonal
//! (half-bandwidth 11, but no entry two blocks from the diagonal). Its block `LDLᵀ`
//! (Golub & Van Loan, *Matrix Computations*, 4th ed., §4.5.2 and §4.3 for the
//! symmetric positive definite case: the block tridiagonal factorisation),
//! `L` block unit lower bidiagonal with blocks `L_S = A_{S,S−1} D_{S−1}⁻¹`,
//! `D` block diagonal with the Schur complements `D_S = A_SS − L_S A_{S,S−1}ᵀ`,
//! turns each substitution into one dense `B×B` product per block:
//!
//! * `L z = b`: `z_S = b_S − L_S z_{S−1}`, then `y_S = D_S⁻¹ z_S` (`D_S⁻¹` is kept);
//! * `Lᵀ x = y`: `x_S = y_S − L_{S+1}ᵀ x_{S+1}`.
//!
//! A product is `B` broadcasts and `B/4` four-lane multiplications and additions per
//! column, with no reductions across lanes, and the chain from block to block, which
//! sets the time of a substitution, is one product (two partial sums) and one
//! subtraction per `B` unknowns, where a scalar band substitution chains one
//! multiplication and one subtraction per unknown. On the EN 50318 mesh a solve takes
//! a quarter of the instructions of the scalar band `LDLᵀ` with rows padded to 12
//! that it replaced (and faer's simplicial sparse solve was twice slower than that).
//! The flops are the same: the fill of a band factor fills the band anyway.
//! Assembly, the products and the static solve's LU stay sparse (`sparse`).

use super::sparse::Matrix;
use crate::math::simd::with_avx2;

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

/// `A = L D Lᵀ` of a symmetric positive definite band matrix in blocks of `B`
/// unknowns, `B` the least multiple of four for which the matrix is block
/// tridiagonal (see the module).
///
/// Layout: block `S` of `below` is `L_S` (`L_{S,S−1}`, zero for `S = 0`) by columns,
/// of `below_t` the same by rows, for the forward and the backward product, each a
/// sum of columns; block `S` of `inv_d` is `D_S⁻¹`. A size that is not a multiple of
/// `B` is padded with identity rows.
#[derive(Clone, Debug)]
pub struct BandCholesky {
    n: usize,
    /// Block size `B`.
    b: usize,
    below: Vec<f64>,
    below_t: Vec<f64>,
    inv_d: Vec<f64>,
}

/// The widest block: beyond it a matrix is refused (the catenary's have 8; a block
/// costs `B²` per block of storage and work).
const MAX_BLOCK: usize = 16;

/// `M v` for the `B×B` block `m` stored by columns, in two partial sums (even and odd
/// columns) to halve the chain of additions. `B` is a constant where inlined.
#[inline(always)]
fn product<const B: usize>(m: &[f64], v: &[f64; B]) -> [f64; B] {
    let (columns, _) = m[..B * B].as_chunks::<B>();
    let mut acc = [[0.0; B]; 2];
    for (j, c) in columns.iter().enumerate() {
        for i in 0..B {
            acc[j % 2][i] += c[i] * v[j];
        }
    }
    std::array::from_fn(|i| acc[0][i] + acc[1][i])
}

/// Block `s` of blocks of `B×B` stored one after the other.
#[inline(always)]
fn block<const B: usize>(m: &[f64], s: usize) -> &[f64] {
    &m[s * B * B..(s + 1) * B * B]
}

/// Whether every stored entry of `a` lies in a diagonal block of size `b` or next to one.
fn block_tridiagonal(a: &Matrix, b: usize) -> bool {
    let sym = a.0.symbolic();
    (0..a.n()).all(|j| sym.row_idx()[sym.col_ptr()[j]..sym.col_ptr()[j + 1]].iter().all(|&i| (i / b).abs_diff(j / b) <= 1))
}

impl BandCholesky {
    /// Factorises the symmetric positive definite `a` (both triangles stored, as the
    /// assembly gives them; the lower one is read).
    pub fn new(a: &Matrix) -> Result<BandCholesky, String> {
        use nalgebra::DMatrix;
        let n = a.n();
        // A half-bandwidth w < B always gives a block tridiagonal matrix; the wires'
        // pattern allows less.
        let w = half_bandwidth(a);
        let b = (4..=(w + 1).div_ceil(4) * 4).step_by(4).find(|&b| block_tridiagonal(a, b)).unwrap_or(4);
        if b > MAX_BLOCK {
            return Err(format!("band Cholesky: half-bandwidth {w} needs blocks of {b} unknowns, more than {MAX_BLOCK}"));
        }
        let nb = n.div_ceil(b).max(1);
        // The lower triangle of A in blocks: diagonal ones (lower part) and those below.
        let mut diag = vec![DMatrix::<f64>::zeros(b, b); nb];
        let mut sub = vec![DMatrix::<f64>::zeros(b, b); nb];
        for i in n..nb * b {
            diag[i / b][(i % b, i % b)] = 1.0;
        }
        let sym = a.0.symbolic();
        for j in 0..n {
            for k in sym.col_ptr()[j]..sym.col_ptr()[j + 1] {
                let i = sym.row_idx()[k];
                if i >= j {
                    let block = if i / b == j / b { &mut diag[i / b] } else { &mut sub[i / b] };
                    block[(i % b, j % b)] += a.0.val()[k];
                }
            }
        }
        let (mut below, mut below_t, mut inv_d) = (vec![0.0; nb * b * b], vec![0.0; nb * b * b], vec![0.0; nb * b * b]);
        let mut previous_inv = DMatrix::<f64>::zeros(b, b);
        for s in 0..nb {
            // D_S = A_SS − L_S A_{S,S−1}ᵀ with L_S = A_{S,S−1} D_{S−1}⁻¹ (the upper
            // triangle of A_SS from its lower one).
            let mut d = diag[s].clone();
            d.fill_upper_triangle_with_lower_triangle();
            if s > 0 {
                let l = &sub[s] * &previous_inv;
                d -= &l * sub[s].transpose();
                below[s * b * b..(s + 1) * b * b].copy_from_slice(l.as_slice());
                below_t[s * b * b..(s + 1) * b * b].copy_from_slice(l.transpose().as_slice());
            }
            let Some(cholesky) = d.cholesky() else {
                return Err(format!("band Cholesky: matrix not positive definite (block of rows {} to {})", s * b, ((s + 1) * b).min(n) - 1));
            };
            previous_inv = cholesky.inverse();
            inv_d[s * b * b..(s + 1) * b * b].copy_from_slice(previous_inv.as_slice());
        }
        Ok(BandCholesky { n, b, below, below_t, inv_d })
    }

    /// The factor of the `n × n` identity (a placeholder before the first
    /// factorisation).
    pub fn identity(n: usize) -> BandCholesky {
        let (b, nb) = (4, n.div_ceil(4).max(1));
        let mut inv_d = vec![0.0; nb * 16];
        for i in 0..nb * 4 {
            inv_d[(i / 4) * 16 + (i % 4) * 5] = 1.0;
        }
        BandCholesky { n, b, below: vec![0.0; nb * 16], below_t: vec![0.0; nb * 16], inv_d }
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
    pub fn solve_in_place(&self, x: &mut [f64]) {
        assert_eq!(x.len(), self.n);
        if !self.n.is_multiple_of(self.b) || self.n == 0 {
            let mut padded = x.to_vec();
            padded.resize(self.inv_d.len() / self.b, 0.0);
            self.solve_padded(&mut padded, true);
            x.copy_from_slice(&padded[..self.n]);
        } else {
            self.solve_padded(x, true);
        }
    }

    /// The solve on a whole number of blocks, compiled for AVX2 where the CPU has it
    /// if `dispatch` (else as built: the tests' baseline).
    fn solve_padded(&self, x: &mut [f64], dispatch: bool) {
        match self.b {
            4 => self.solve_blocks::<4>(x, dispatch),
            8 => self.solve_blocks::<8>(x, dispatch),
            12 => self.solve_blocks::<12>(x, dispatch),
            16 => self.solve_blocks::<16>(x, dispatch),
            b => unreachable!("block size {b}"),
        }
    }

    fn solve_blocks<const B: usize>(&self, x: &mut [f64], dispatch: bool) {
        if dispatch {
            with_avx2!({ self.substitute::<B>(x) })
        } else {
            self.substitute::<B>(x)
        }
    }

    /// Both substitutions for blocks of `B` known at compile time (`x` a whole
    /// number of blocks).
    #[inline(always)]
    fn substitute<const B: usize>(&self, x: &mut [f64]) {
        let (blocks, _) = x.as_chunks_mut::<B>();
        // L z = b, then y = D⁻¹ z, kept in x; z_{S−1} carried along.
        let mut z = [0.0; B];
        for (s, xs) in blocks.iter_mut().enumerate() {
            if s > 0 {
                let lz = product(block::<B>(&self.below, s), &z);
                z = std::array::from_fn(|i| xs[i] - lz[i]);
            } else {
                z = *xs;
            }
            *xs = product(block::<B>(&self.inv_d, s), &z);
        }
        // Lᵀ x = y.
        for s in (0..blocks.len().saturating_sub(1)).rev() {
            let ltx = product(block::<B>(&self.below_t, s + 1), &blocks[s + 1]);
            let xs = &mut blocks[s];
            *xs = std::array::from_fn(|i| xs[i] - ltx[i]);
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
        // Blocks of every size (4 … 16), sizes that are not a multiple of the block,
        // and matrices shorter than a block.
        for (n, w) in [(37, 3), (40, 7), (61, 11), (50, 13), (50, 15), (30, 14), (5, 11), (11, 11), (1, 0)] {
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
            baseline.resize(n.div_ceil(factor.b) * factor.b, 0.0);
            factor.solve_padded(&mut baseline, false);
            assert!(sol.iter().zip(&baseline).all(|(a, b)| a.to_bits() == b.to_bits()), "n {n}, w {w}: AVX2 and baseline solves differ");
            let mut lu = rhs.clone();
            m.lu().unwrap().solve_in_place(&mut lu);
            for i in 0..n {
                assert!((sol[i] - x[i]).abs() < 1e-11 && (lu[i] - x[i]).abs() < 1e-11, "n {n}, w {w}, row {i}");
            }
        }
    }

    /// The catenary's pattern: two wires of four-unknown nodes numbered station by
    /// station, each node coupled with its wire's neighbours and, at some stations,
    /// with the other wire's node (a dropper): half-bandwidth 11, block tridiagonal in
    /// blocks of 8, which the factor takes.
    #[test]
    fn the_two_wires_pattern_takes_blocks_of_one_station() {
        let stations = 40;
        let n = 8 * stations;
        let mut a = Assembly::new(n);
        let couple = |a: &mut Assembly, p: usize, q: usize, v: f64| {
            for i in 0..4 {
                for j in 0..4 {
                    let w = v / (1.0 + (i + 2 * j) as f64);
                    a.add(4 * p + i, 4 * q + j, w);
                    a.add(4 * q + j, 4 * p + i, w);
                }
            }
        };
        for s in 0..stations {
            for wire in 0..2 {
                let node = 2 * s + wire;
                for i in 0..4 {
                    a.add(4 * node + i, 4 * node + i, 20.0 + (s % 3) as f64);
                }
                if s + 1 < stations {
                    couple(&mut a, node, node + 2, -1.0);
                }
            }
            if s % 4 == 1 {
                couple(&mut a, 2 * s, 2 * s + 1, -0.5);
            }
        }
        let m = a.build();
        assert_eq!(half_bandwidth(&m), 11);
        let factor = BandCholesky::new(&m).unwrap();
        assert_eq!(factor.b, 8);
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.21).cos()).collect();
        let mut sol = vec![0.0; n];
        m.mul_add(&x, 1.0, &mut sol);
        factor.solve_in_place(&mut sol);
        assert!(sol.iter().zip(&x).all(|(a, b)| (a - b).abs() < 1e-12));
    }

    #[test]
    fn too_wide_a_band_is_refused() {
        let Err(e) = BandCholesky::new(&sample(200, 17)) else { panic!("a half-bandwidth of 17 was accepted") };
        assert!(e.contains("more than 16"), "{e}");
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
