//! The saddle-point system of the augmented formulation,
//! ```text
//! [ M  B ] [a]   [f]
//! [ G  D ] [λ] = [c]
//! ```
//! with M block diagonal (each body's 6×6 mass matrix on its accelerations R̈, ω̇), G
//! the constraints' rows on the accelerations, B the reactions' columns and D the
//! multipliers' own block (the identity on a multiplier held at zero), solved by the
//! Schur complement on the multipliers (Golub & Van Loan, *Matrix Computations*,
//! §4.2 on block elimination):
//! ```text
//! S = D − G M⁻¹ B,   S λ = c − G M⁻¹ f,   a = M⁻¹ (f − B λ)
//! ```
//! A constraint touches one body (a prescribed station, a wheel/rail contact) or two
//! (a joint), so the blocks of G and B are a few 6-vectors per body and S is as small
//! as the number of multipliers (15 for a four-axle vehicle): its dense LU and the
//! bodies' 6×6 factors cost a fraction of a general sparse LU of the whole system (a
//! third of the instructions of an evaluation went to faer's sparse LU, and its dense
//! one spends more on dispatch and allocation than on arithmetic at this size), and a
//! further right-hand side (the creep forces' fixed point) a few hundred operations.

use crate::solver::{Lu, SmallLu};
use nalgebra::{DMatrix, DVector, Dyn, Matrix6, Vector6};

/// One body's part of the system: its mass matrix and its entries of G and B.
#[derive(Clone, Debug, Default)]
struct Block {
    mass: Matrix6<f64>,
    /// Rows of G on this body's accelerations: (multiplier index, row).
    rows: Vec<(usize, Vector6<f64>)>,
    /// Columns of B in this body's equations: (multiplier index, column).
    columns: Vec<(usize, Vector6<f64>)>,
}

/// The entry of `list` for multiplier `k`, made when missing.
fn entry(list: &mut Vec<(usize, Vector6<f64>)>, k: usize) -> &mut Vector6<f64> {
    let at = match list.iter().position(|(j, _)| *j == k) {
        Some(at) => at,
        None => {
            list.push((k, Vector6::zeros()));
            list.len() - 1
        }
    };
    &mut list[at].1
}

/// The system of `bodies` bodies and `multipliers` multipliers, assembled entry by
/// entry: unknowns 0..6·bodies are the accelerations (6 per body), the rest the
/// multipliers; equations in the same order.
#[derive(Clone, Debug)]
pub struct Saddle {
    blocks: Vec<Block>,
    d: DMatrix<f64>,
}

/// The factors of a [`Saddle`], ready for right-hand sides.
pub struct SaddleFactors {
    masses: Vec<SmallLu<6>>,
    /// Per body: G's rows, and M⁻¹ B's columns.
    rows: Vec<Vec<(usize, Vector6<f64>)>>,
    reactions: Vec<Vec<(usize, Vector6<f64>)>>,
    schur: Lu<Dyn>,
    multipliers: usize,
}

impl Saddle {
    pub fn new(bodies: usize, multipliers: usize) -> Self {
        Saddle { blocks: vec![Block::default(); bodies], d: DMatrix::zeros(multipliers, multipliers) }
    }

    /// Adds v to the entry of equation `row`, unknown `col`. Two accelerations of
    /// different bodies never share an entry (M is block diagonal).
    pub fn add(&mut self, row: usize, col: usize, v: f64) {
        let n = 6 * self.blocks.len();
        match (row < n, col < n) {
            (true, true) => {
                debug_assert_eq!(row / 6, col / 6, "mass entry between two bodies");
                self.blocks[row / 6].mass[(row % 6, col % 6)] += v;
            }
            (true, false) => entry(&mut self.blocks[row / 6].columns, col - n)[row % 6] += v,
            (false, true) => entry(&mut self.blocks[col / 6].rows, row - n)[col % 6] += v,
            (false, false) => self.d[(row - n, col - n)] += v,
        }
    }

    /// Factors the bodies' mass matrices and the Schur complement.
    pub fn factor(self) -> Result<SaddleFactors, String> {
        let m = self.d.nrows();
        let mut schur = self.d;
        let mut masses = Vec::with_capacity(self.blocks.len());
        let mut rows = Vec::with_capacity(self.blocks.len());
        let mut reactions = Vec::with_capacity(self.blocks.len());
        for (b, block) in self.blocks.into_iter().enumerate() {
            let lu = SmallLu::new(block.mass).ok_or_else(|| format!("body {b}: singular mass matrix"))?;
            let solved: Vec<(usize, Vector6<f64>)> = block.columns.iter().map(|(j, col)| (*j, lu.solve(col))).collect();
            for (i, row) in &block.rows {
                for (j, u) in &solved {
                    schur[(*i, *j)] -= row.dot(u);
                }
            }
            masses.push(lu);
            rows.push(block.rows);
            reactions.push(solved);
        }
        let schur = Lu::new(schur).ok_or("singular constraint equations")?;
        Ok(SaddleFactors { masses, rows, reactions, schur, multipliers: m })
    }
}

impl SaddleFactors {
    /// The solution for right-hand side r (accelerations, then multipliers).
    pub fn solve(&self, r: &[f64]) -> Vec<f64> {
        let n = 6 * self.masses.len();
        // a₀ = M⁻¹ f and S λ = c − G a₀.
        let free: Vec<Vector6<f64>> = self.masses.iter().enumerate().map(|(b, lu)| lu.solve(&Vector6::from_column_slice(&r[6 * b..6 * b + 6]))).collect();
        let mut c = DVector::from_column_slice(&r[n..]);
        for (rows, a0) in self.rows.iter().zip(&free) {
            for (i, row) in rows {
                c[*i] -= row.dot(a0);
            }
        }
        let lambda = self.schur.solve(&c);
        // a = a₀ − M⁻¹ B λ.
        let mut out = vec![0.0; n + self.multipliers];
        for (b, (reactions, a0)) in self.reactions.iter().zip(&free).enumerate() {
            let mut a = *a0;
            for (j, u) in reactions {
                a -= u * lambda[*j];
            }
            out[6 * b..6 * b + 6].copy_from_slice(a.as_slice());
        }
        out[n..].copy_from_slice(lambda.as_slice());
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three bodies with full symmetric mass matrices, a constraint on one body, a
    /// joint row coupling two (its reaction columns not the row's transpose, as a
    /// contact's normal force), a multiplier held at zero by the identity: the Schur
    /// solution equals a dense LU of the whole system, and a singular system is refused.
    #[test]
    fn schur_complement_solves_the_whole_system() {
        let (bodies, multipliers) = (3, 3);
        let n = 6 * bodies + multipliers;
        let mut seed = 99u64;
        let mut random = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut full = DMatrix::zeros(n, n);
        for b in 0..bodies {
            let a = Matrix6::from_fn(|_, _| random());
            let mass = a * a.transpose() + Matrix6::identity() * (100.0 * (b + 1) as f64);
            for i in 0..6 {
                for j in 0..6 {
                    full[(6 * b + i, 6 * b + j)] = mass[(i, j)];
                }
            }
        }
        let m0 = 6 * bodies;
        // Multiplier 0 on body 1; multiplier 1 between bodies 0 and 2; multiplier 2 held.
        for (k, touched) in [(0, vec![1]), (1, vec![0, 2])] {
            for b in touched {
                for i in 0..6 {
                    full[(m0 + k, 6 * b + i)] = random();
                    full[(6 * b + i, m0 + k)] = random();
                }
            }
        }
        full[(m0 + 2, m0 + 2)] = 1.0;
        full[(m0, m0)] = 0.3;
        let mut saddle = Saddle::new(bodies, multipliers);
        for i in 0..n {
            for j in 0..n {
                if full[(i, j)] != 0.0 {
                    saddle.add(i, j, full[(i, j)]);
                }
            }
        }
        let r = DVector::from_fn(n, |_, _| random());
        let got = saddle.clone().factor().expect("regular").solve(r.as_slice());
        let expected = full.clone().lu().solve(&r).expect("regular");
        for i in 0..n {
            assert!((got[i] - expected[i]).abs() < 1e-12 * (1.0 + expected[i].abs()), "unknown {i}: {} vs {}", got[i], expected[i]);
        }
        // A multiplier that nothing determines: S has a zero row.
        let mut singular = Saddle::new(bodies, multipliers);
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                if full[(i, j)] != 0.0 {
                    singular.add(i, j, full[(i, j)]);
                }
            }
        }
        assert!(singular.factor().is_err());
    }
}
