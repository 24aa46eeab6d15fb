//! LU factorisation with partial pivoting of small dense matrices (the implicit
//! integrator's iteration matrix, a body's or a wheelset's equations), fixed-size or
//! dynamic through nalgebra's `Dim`.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector};

/// LU factorisation with partial pivoting of a small dense matrix, eliminated by
/// columns (contiguous in nalgebra's column-major storage).
#[derive(Clone, Debug)]
pub struct Lu<Dm: Dim>
where
    DefaultAllocator: Allocator<Dm, Dm>,
{
    m: OMatrix<f64, Dm, Dm>,
    perm: Vec<usize>,
    /// Per column j: one past the last nonzero row of L below the diagonal, and the
    /// first nonzero row of U above it. The substitutions skip the zeros outside
    /// (a multibody iteration matrix's factors are about two thirds profile).
    profile: Vec<(usize, usize)>,
}

impl<Dm: Dim> Lu<Dm>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    pub fn new(mut m: OMatrix<f64, Dm, Dm>) -> Option<Self> {
        let n = m.nrows();
        let mut perm: Vec<usize> = (0..n).collect();
        for k in 0..n {
            let mut piv = k;
            for i in k + 1..n {
                if m[(i, k)].abs() > m[(piv, k)].abs() {
                    piv = i;
                }
            }
            let best = m[(piv, k)].abs();
            if !(best > 0.0) || !best.is_finite() {
                return None;
            }
            if piv != k {
                m.swap_rows(piv, k);
                perm.swap(piv, k);
            }
            let p = m[(k, k)];
            for i in k + 1..n {
                m[(i, k)] /= p;
            }
            for j in k + 1..n {
                let mkj = m[(k, j)];
                if mkj != 0.0 {
                    for i in k + 1..n {
                        let l = m[(i, k)];
                        m[(i, j)] -= l * mkj;
                    }
                }
            }
        }
        let profile = (0..n)
            .map(|j| {
                let end = (j + 1..n).rev().find(|&i| m[(i, j)] != 0.0).map_or(j + 1, |i| i + 1);
                let start = (0..j).find(|&i| m[(i, j)] != 0.0).unwrap_or(j);
                (end, start)
            })
            .collect();
        Some(Lu { m, perm, profile })
    }

    /// Forward and back substitution by columns (axpy on contiguous storage, within
    /// each column's profile).
    pub fn solve(&self, b: &OVector<f64, Dm>) -> OVector<f64, Dm> {
        let n = b.len();
        let mut out = b.clone();
        let (m, x) = (self.m.as_slice(), out.as_mut_slice());
        for (xi, &p) in x.iter_mut().zip(&self.perm) {
            *xi = b[p];
        }
        for (j, &(end, _)) in self.profile.iter().enumerate() {
            let xj = x[j];
            if xj != 0.0 {
                for (xi, l) in x[j + 1..end].iter_mut().zip(&m[j * n + j + 1..j * n + end]) {
                    *xi -= l * xj;
                }
            }
        }
        for (j, &(_, start)) in self.profile.iter().enumerate().rev() {
            x[j] /= m[j * n + j];
            let xj = x[j];
            if xj != 0.0 {
                for (xi, u) in x[start..j].iter_mut().zip(&m[j * n + start..j * n + j]) {
                    *xi -= u * xj;
                }
            }
        }
        out
    }
}
