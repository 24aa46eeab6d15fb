//! LU factorisation with partial pivoting of small dense matrices (the implicit
//! integrator's iteration matrix, a body's or a wheelset's equations), fixed-size or
//! dynamic through nalgebra's `Dim`.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, SMatrix, SVector};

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

/// LU factorisation with partial pivoting of a small fixed-size matrix, on the stack:
/// a body's or a wheelset's equations, factorised at every evaluation and solved for
/// a few right-hand sides (nalgebra's generic LU costs about twice as much there).
#[derive(Clone, Copy, Debug)]
pub struct SmallLu<const N: usize> {
    m: SMatrix<f64, N, N>,
    perm: [usize; N],
}

impl<const N: usize> SmallLu<N> {
    /// None when a pivot is zero or not finite (a singular matrix). Eliminated by
    /// columns on the column-major storage, so that the updates are contiguous.
    pub fn new(mut m: SMatrix<f64, N, N>) -> Option<Self> {
        let mut perm = [0; N];
        for (k, p) in perm.iter_mut().enumerate() {
            *p = k;
        }
        let a = m.as_mut_slice();
        for k in 0..N {
            let col = &a[k * N..k * N + N];
            let mut piv = k;
            for i in k + 1..N {
                if col[i].abs() > col[piv].abs() {
                    piv = i;
                }
            }
            let best = col[piv].abs();
            if !(best > 0.0) || !best.is_finite() {
                return None;
            }
            if piv != k {
                for j in 0..N {
                    a.swap(j * N + piv, j * N + k);
                }
                perm.swap(piv, k);
            }
            let (left, right) = a.split_at_mut((k + 1) * N);
            let col = &mut left[k * N..];
            let inv = 1.0 / col[k];
            for l in &mut col[k + 1..] {
                *l *= inv;
            }
            for cj in right.chunks_exact_mut(N) {
                let mkj = cj[k];
                if mkj != 0.0 {
                    for (x, l) in cj[k + 1..].iter_mut().zip(&col[k + 1..]) {
                        *x -= l * mkj;
                    }
                }
            }
        }
        Some(SmallLu { m, perm })
    }

    pub fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let a = self.m.as_slice();
        let mut x = SVector::<f64, N>::from_fn(|i, _| b[self.perm[i]]);
        let v = x.as_mut_slice();
        for (j, col) in a.chunks_exact(N).enumerate() {
            let xj = v[j];
            for (xi, l) in v[j + 1..].iter_mut().zip(&col[j + 1..]) {
                *xi -= l * xj;
            }
        }
        for (j, col) in a.chunks_exact(N).enumerate().rev() {
            v[j] /= col[j];
            let xj = v[j];
            for (xi, u) in v[..j].iter_mut().zip(&col[..j]) {
                *xi -= u * xj;
            }
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix4, Vector4};

    #[test]
    fn small_lu_solves_with_pivoting_and_refuses_singular() {
        // A zero leading pivot needs the row exchange.
        let a = Matrix4::new(0.0, 2.0, 1.0, 4.0, 1.0, 0.5, -3.0, 2.0, 4.0, -1.0, 2.0, 0.0, 2.0, 3.0, 1.0, -1.0);
        let x = Vector4::new(1.0, -2.0, 0.5, 3.0);
        let got = SmallLu::new(a).expect("regular").solve(&(a * x));
        assert!((got - x).norm() < 1e-13, "{got}");
        let dense = Lu::new(nalgebra::DMatrix::from_fn(4, 4, |i, j| a[(i, j)])).unwrap().solve(&nalgebra::DVector::from_fn(4, |i, _| (a * x)[i]));
        assert!((dense - nalgebra::DVector::from_fn(4, |i, _| x[i])).norm() < 1e-13);
        let mut singular = a;
        singular.column_mut(2).fill(0.0);
        assert!(SmallLu::new(singular).is_none());
        singular[(1, 2)] = f64::NAN;
        assert!(SmallLu::new(singular).is_none());
    }
}
