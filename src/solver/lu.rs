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
    /// The row exchanged with row k at step k of the elimination.
    swaps: Vec<usize>,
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
        let mut swaps: Vec<usize> = (0..n).collect();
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
            }
            swaps[k] = piv;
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
        Some(Lu { m, swaps, profile })
    }

    /// Forward and back substitution by columns (axpy on contiguous storage, within
    /// each column's profile).
    pub fn solve(&self, b: &OVector<f64, Dm>) -> OVector<f64, Dm> {
        let mut out = b.clone();
        self.solve_in_place(out.as_mut_slice());
        out
    }

    /// [`Self::solve`] overwriting its right-hand side with the solution (no allocation:
    /// the row exchanges are applied as the elimination made them).
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let n = x.len();
        let m = self.m.as_slice();
        for (k, &p) in self.swaps.iter().enumerate() {
            x.swap(k, p);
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
    }
}

/// LU factorisation with partial pivoting of a small fixed-size matrix, on the stack:
/// a body's or a wheelset's equations, factorised at every evaluation and solved for
/// a few right-hand sides (nalgebra's generic LU costs about twice as much there).
#[derive(Clone, Copy, Debug)]
pub struct SmallLu<const N: usize> {
    /// The factors by columns, L below the diagonal (unit diagonal), U on and above.
    cols: [[f64; N]; N],
    perm: [usize; N],
}

impl<const N: usize> SmallLu<N> {
    /// None when a pivot is zero or not finite (a singular matrix). Eliminated by
    /// columns on nalgebra's column-major array, indexed as fixed-size arrays so that
    /// the loops carry no bounds checks.
    pub fn new(m: SMatrix<f64, N, N>) -> Option<Self> {
        let mut a = m.data.0;
        let mut perm = [0; N];
        for (k, p) in perm.iter_mut().enumerate() {
            *p = k;
        }
        // Every inner loop runs over all N rows (the rows above k masked), so that the
        // compiler unrolls and vectorises it: x − 0·m leaves those rows as they are.
        for k in 0..N {
            let mut piv = k;
            for i in 0..N {
                if i > k && a[k][i].abs() > a[k][piv].abs() {
                    piv = i;
                }
            }
            let best = a[k][piv].abs();
            if !(best > 0.0) || !best.is_finite() {
                return None;
            }
            if piv != k {
                for col in a.iter_mut() {
                    col.swap(piv, k);
                }
                perm.swap(piv, k);
            }
            let inv = 1.0 / a[k][k];
            let mut l = [0.0; N];
            for (i, (li, ai)) in l.iter_mut().zip(a[k].iter_mut()).enumerate() {
                if i > k {
                    *ai *= inv;
                    *li = *ai;
                }
            }
            for col in a.iter_mut().skip(k + 1) {
                let mkj = col[k];
                if mkj != 0.0 {
                    for (x, li) in col.iter_mut().zip(&l) {
                        *x -= li * mkj;
                    }
                }
            }
        }
        Some(SmallLu { cols: a, perm })
    }

    pub fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let a = &self.cols;
        let mut v = [0.0; N];
        for (vi, &p) in v.iter_mut().zip(&self.perm) {
            *vi = b[p];
        }
        for j in 0..N {
            let xj = v[j];
            for i in j + 1..N {
                v[i] -= a[j][i] * xj;
            }
        }
        for j in (0..N).rev() {
            v[j] /= a[j][j];
            let xj = v[j];
            for i in 0..j {
                v[i] -= a[j][i] * xj;
            }
        }
        SVector::from(v)
    }

    /// Solves Aᵀ z = b with the factors of A (PA = LU, so Aᵀ = Uᵀ Lᵀ P): a row of A⁻¹
    /// when b is a unit vector, which is how a few components of A⁻¹ r for many r cost
    /// one dot product each.
    pub fn solve_transpose(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let a = &self.cols;
        let mut v: [f64; N] = b.data.0[0];
        // Uᵀ y = b: column j of U (rows above the diagonal) against the y found so far.
        for j in 0..N {
            let mut dot = 0.0;
            for i in 0..j {
                dot += a[j][i] * v[i];
            }
            v[j] = (v[j] - dot) / a[j][j];
        }
        // Lᵀ w = y: column j of L (rows below the diagonal, unit diagonal).
        for j in (0..N).rev() {
            let mut dot = 0.0;
            for i in j + 1..N {
                dot += a[j][i] * v[i];
            }
            v[j] -= dot;
        }
        let mut z = SVector::<f64, N>::zeros();
        for (i, &p) in self.perm.iter().enumerate() {
            z[p] = v[i];
        }
        z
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
        // The transposed system with the same factors.
        let got = SmallLu::new(a).expect("regular").solve_transpose(&(a.transpose() * x));
        assert!((got - x).norm() < 1e-13, "{got}");
        let mut singular = a;
        singular.column_mut(2).fill(0.0);
        assert!(SmallLu::new(singular).is_none());
        singular[(1, 2)] = f64::NAN;
        assert!(SmallLu::new(singular).is_none());
    }
}
