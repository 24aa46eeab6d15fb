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
        Some(Lu { m, perm })
    }

    /// Forward and back substitution by columns (axpy on contiguous storage).
    pub fn solve(&self, b: &OVector<f64, Dm>) -> OVector<f64, Dm> {
        let n = b.len();
        let mut x = b.clone();
        for i in 0..n {
            x[i] = b[self.perm[i]];
        }
        let (m, x) = (self.m.as_slice(), x.as_mut_slice());
        for j in 0..n {
            let xj = x[j];
            if xj != 0.0 {
                for (xi, l) in x[j + 1..].iter_mut().zip(&m[j * n + j + 1..(j + 1) * n]) {
                    *xi -= l * xj;
                }
            }
        }
        for j in (0..n).rev() {
            x[j] /= m[j * n + j];
            let xj = x[j];
            if xj != 0.0 {
                for (xi, u) in x[..j].iter_mut().zip(&m[j * n..j * n + j]) {
                    *xi -= u * xj;
                }
            }
        }
        OVector::from_column_slice_generic(self.m.shape_generic().0, nalgebra::Const::<1>, x)
    }
}
