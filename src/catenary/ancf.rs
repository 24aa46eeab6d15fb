//! The absolute nodal coordinate formulation (ANCF) cable/beam element.
//!
//! A two-node element whose nodal coordinates are the absolute position `r` and the
//! position gradient `r' = ∂r/∂x` at each node (Gerstmayr & Shabana 2006, "Analysis
//! of thin beams and cables using the absolute nodal co-ordinate formulation",
//! Nonlinear Dynamics 45, the planar cable element; Shabana, *Railroad Vehicle Dynamics: A
//! Computational Approach*, Ch. 7, the catenary). The element is generic over the
//! number `D` of position components: `D = 2` is the vertical plane along the track
//! (x, z), `D = 3` adds the stagger (y) with no change to this file.
//!
//! * Position field: `r(x) = S(x) q = Σ_k s_k(x) q_k`, `q = [r_a, r'_a, r_b, r'_b]`,
//!   with the cubic Hermite polynomials `s_k` (the element's shape functions in Gerstmayr & Shabana 2006). `x` is
//!   the arc length of the straight reference configuration.
//! * Mass: `M = ∫ ρA SᵀS dx`, constant (the classical consistent Hermite matrix, each
//!   entry times the `D×D` identity).
//! * Axial strain: the exact Green–Lagrange strain `ε = ½(r'·r' − 1)` of the
//!   reference line (the axial strain measure of Gerstmayr & Shabana 2006), with the *initial stress*
//!   `N₀`: the axial energy is `U_a = ∫ (N₀ ε + ½ EA ε²) dx`, so the axial force is
//!   `N = N₀ + EA ε` and the reference configuration carries exactly the tension `N₀`
//!   (the pre-stress of a tensioned wire, independent of the mesh).
//! * Bending: `U_b = ½ ∫ EI r''·r'' dx`, the simplified bending energy of a thin
//!   cable with small axial strain that Gerstmayr & Shabana 2006 compare with the
//!   exact curvature: for the strains of a tensioned wire, ε ≈ 1e-3, the exact
//!   curvature `|r'×r''|/|r'|³` differs from `|r''|` by order ε. It is linear in `q`,
//!   so its stiffness is the constant Hermite bending matrix.
//!
//! The generalised elastic force is `Q = ∂U/∂q` and the tangent `K = ∂Q/∂q`:
//! `K = ∫ [N s'_k s'_l I + EA s'_k s'_l r' r'ᵀ] dx + EI K_b` (axial part by
//! Gauss–Legendre quadrature, exact for the linearised terms).

/// Nodal coordinates or nodal forces of one element: `[r_a, r'_a, r_b, r'_b]`.
pub type ElementVector<const D: usize> = [[f64; D]; 4];

/// Tangent stiffness of one element: block `[k][l]` is the `D×D` matrix that couples
/// nodal vector `k` with nodal vector `l`.
pub type ElementMatrix<const D: usize> = [[[[f64; D]; D]; 4]; 4];

/// Cross-section data of a wire.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// ρA [kg/m].
    pub mass_per_length: f64,
    /// EA [N].
    pub ea: f64,
    /// EI [N·m²].
    pub ei: f64,
}

/// Gauss–Legendre points and weights on [0, 1], three points (exact to degree 5: the
/// pre-stress and linearised axial terms, of degree 4, are integrated exactly).
const GAUSS: [(f64, f64); 3] = [(0.112_701_665_379_258_31, 5.0 / 18.0), (0.5, 8.0 / 18.0), (0.887_298_334_620_741_7, 5.0 / 18.0)];

/// Cubic Hermite shape functions on ξ ∈ [0, 1] for an element of length `l`
/// (Gerstmayr & Shabana 2006): values.
#[inline]
pub fn shape(l: f64, xi: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [1.0 - 3.0 * x2 + 2.0 * x3, l * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, l * (x3 - x2)]
}

/// First derivatives of the shape functions with respect to x (= d/dξ / l).
#[inline]
pub fn shape_dx(l: f64, xi: f64) -> [f64; 4] {
    let x2 = xi * xi;
    [(6.0 * x2 - 6.0 * xi) / l, 1.0 - 4.0 * xi + 3.0 * x2, (6.0 * xi - 6.0 * x2) / l, 3.0 * x2 - 2.0 * xi]
}

/// Interpolates the field `Σ_k s_k q_k` (or a derivative, with `shape_dx` etc.).
#[inline]
pub fn interpolate<const D: usize>(s: &[f64; 4], q: &ElementVector<D>) -> [f64; D] {
    let mut r = [0.0; D];
    for (sk, qk) in s.iter().zip(q) {
        for i in 0..D {
            r[i] += sk * qk[i];
        }
    }
    r
}

/// One ANCF cable element: reference length and initial axial force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Element {
    /// Length of the straight reference configuration [m].
    pub length: f64,
    /// Initial axial force N₀ carried by the reference configuration [N].
    pub prestress: f64,
}

impl Element {
    /// Scalar consistent mass matrix `ρA ∫ s_k s_l dx` (the classical Hermite matrix,
    /// ρAl/420·[156, 22l, 54, −13l; …]); the element's mass is this times `I_D`.
    pub fn mass(&self, rho_a: f64) -> [[f64; 4]; 4] {
        let l = self.length;
        let c = rho_a * l / 420.0;
        [
            [156.0 * c, 22.0 * l * c, 54.0 * c, -13.0 * l * c],
            [22.0 * l * c, 4.0 * l * l * c, 13.0 * l * c, -3.0 * l * l * c],
            [54.0 * c, 13.0 * l * c, 156.0 * c, -22.0 * l * c],
            [-13.0 * l * c, -3.0 * l * l * c, -22.0 * l * c, 4.0 * l * l * c],
        ]
    }

    /// Scalar bending matrix `EI ∫ s''_k s''_l dx` (EI/l³·[12, 6l, −12, 6l; …]).
    pub fn bending(&self, ei: f64) -> [[f64; 4]; 4] {
        let l = self.length;
        let c = ei / (l * l * l);
        [
            [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
            [6.0 * l * c, 4.0 * l * l * c, -6.0 * l * c, 2.0 * l * l * c],
            [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
            [6.0 * l * c, 2.0 * l * l * c, -6.0 * l * c, 4.0 * l * l * c],
        ]
    }

    /// Green–Lagrange axial strain ε = ½(r'·r' − 1) at ξ.
    pub fn strain<const D: usize>(&self, q: &ElementVector<D>, xi: f64) -> f64 {
        let rp = interpolate(&shape_dx(self.length, xi), q);
        0.5 * (dot(&rp, &rp) - 1.0)
    }

    /// Axial force N = N₀ + EA ε at ξ [N].
    pub fn axial_force<const D: usize>(&self, sec: &Section, q: &ElementVector<D>, xi: f64) -> f64 {
        self.prestress + sec.ea * self.strain(q, xi)
    }

    /// Generalised elastic force `Q = ∂(U_a + U_b)/∂q`, added to `out`.
    pub fn add_elastic_force<const D: usize>(&self, sec: &Section, q: &ElementVector<D>, out: &mut ElementVector<D>) {
        let l = self.length;
        // Axial: Q_k = ∫ N s'_k r' dx.
        for &(xi, w) in &GAUSS {
            let sp = shape_dx(l, xi);
            let rp = interpolate(&sp, q);
            let n = self.prestress + sec.ea * 0.5 * (dot(&rp, &rp) - 1.0);
            let f = n * w * l;
            for k in 0..4 {
                for i in 0..D {
                    out[k][i] += f * sp[k] * rp[i];
                }
            }
        }
        // Bending: Q = K_b q, componentwise.
        let kb = self.bending(sec.ei);
        for k in 0..4 {
            for (m, qm) in q.iter().enumerate() {
                for i in 0..D {
                    out[k][i] += kb[k][m] * qm[i];
                }
            }
        }
    }

    /// Tangent stiffness `∂Q/∂q`.
    // Index loops: the block and component indices address several arrays at once.
    #[allow(clippy::needless_range_loop)]
    pub fn tangent<const D: usize>(&self, sec: &Section, q: &ElementVector<D>) -> ElementMatrix<D> {
        let l = self.length;
        let mut k = [[[[0.0; D]; D]; 4]; 4];
        for &(xi, w) in &GAUSS {
            let sp = shape_dx(l, xi);
            let rp = interpolate(&sp, q);
            let n = self.prestress + sec.ea * 0.5 * (dot(&rp, &rp) - 1.0);
            for a in 0..4 {
                for b in 0..4 {
                    let s = sp[a] * sp[b] * w * l;
                    for i in 0..D {
                        k[a][b][i][i] += n * s;
                        for j in 0..D {
                            k[a][b][i][j] += sec.ea * s * rp[i] * rp[j];
                        }
                    }
                }
            }
        }
        let kb = self.bending(sec.ei);
        for a in 0..4 {
            for b in 0..4 {
                for i in 0..D {
                    k[a][b][i][i] += kb[a][b];
                }
            }
        }
        k
    }

    /// Consistent nodal load of a distributed load `f` per unit reference length
    /// (e.g. the weight −ρA g e_z): `∫ sᵀ f dx`, added to `out`.
    pub fn add_distributed_load<const D: usize>(&self, f: [f64; D], out: &mut ElementVector<D>) {
        let l = self.length;
        // ∫ s dx = [l/2, l²/12, l/2, −l²/12].
        let c = [l / 2.0, l * l / 12.0, l / 2.0, -l * l / 12.0];
        for k in 0..4 {
            for i in 0..D {
                out[k][i] += c[k] * f[i];
            }
        }
    }

    /// The nodal coordinates of the straight reference configuration from `start`
    /// along the unit vector `dir`.
    pub fn reference<const D: usize>(&self, start: [f64; D], dir: [f64; D]) -> ElementVector<D> {
        let mut end = start;
        for i in 0..D {
            end[i] += self.length * dir[i];
        }
        [start, dir, end, dir]
    }
}

#[inline]
pub fn dot<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    (0..D).map(|i| a[i] * b[i]).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    const SEC: Section = Section { mass_per_length: 1.35, ea: 1.5e7, ei: 195.0 };

    fn perturbed() -> ElementVector<2> {
        let e = Element { length: 0.7, prestress: 2.0e4 };
        let mut q = e.reference([1.0, 5.3], [1.0, 0.0]);
        // A bent and stretched state, far from the reference.
        q[0][1] += 0.01;
        q[1] = [1.002, 0.03];
        q[2][0] += 0.001;
        q[3] = [0.999, -0.05];
        q
    }

    #[test]
    fn reference_state_carries_exactly_the_prestress() {
        let e = Element { length: 0.5, prestress: 2.0e4 };
        let q = e.reference([0.0, 5.3], [1.0, 0.0]);
        for xi in [0.0, 0.3, 1.0] {
            assert!((e.axial_force(&SEC, &q, xi) - 2.0e4).abs() < 1e-6);
        }
        // Free body in equilibrium: the nodal forces are ∓N₀ along the axis at the ends.
        let mut f = [[0.0; 2]; 4];
        e.add_elastic_force(&SEC, &q, &mut f);
        assert!((f[0][0] + 2.0e4).abs() < 1e-8 && (f[2][0] - 2.0e4).abs() < 1e-8, "{f:?}");
        assert!(f[1][0].abs() < 1e-8 && f[3][0].abs() < 1e-8 && f[0][1].abs() < 1e-12);
    }

    #[test]
    fn tangent_is_the_derivative_of_the_force() {
        let e = Element { length: 0.7, prestress: 2.0e4 };
        let q = perturbed();
        let k = e.tangent(&SEC, &q);
        let h = 1e-7;
        for b in 0..4 {
            for j in 0..2 {
                let (mut qp, mut qm) = (q, q);
                qp[b][j] += h;
                qm[b][j] -= h;
                let (mut fp, mut fm) = ([[0.0; 2]; 4], [[0.0; 2]; 4]);
                e.add_elastic_force(&SEC, &qp, &mut fp);
                e.add_elastic_force(&SEC, &qm, &mut fm);
                for a in 0..4 {
                    for i in 0..2 {
                        let fd = (fp[a][i] - fm[a][i]) / (2.0 * h);
                        let scale = 1.0 + k[a][b][i][j].abs();
                        assert!((fd - k[a][b][i][j]).abs() / scale < 1e-5, "K[{a}][{b}][{i}][{j}] = {} vs {fd}", k[a][b][i][j]);
                    }
                }
            }
        }
    }

    #[test]
    // Index loops: the block and component indices address several arrays at once.
    #[allow(clippy::needless_range_loop)]
    fn rigid_translation_and_symmetry() {
        let e = Element { length: 0.7, prestress: 2.0e4 };
        let q = perturbed();
        let mut q2 = q;
        for n in [0, 2] {
            q2[n][0] += 3.0;
            q2[n][1] -= 2.0;
        }
        let (mut f1, mut f2) = ([[0.0; 2]; 4], [[0.0; 2]; 4]);
        e.add_elastic_force(&SEC, &q, &mut f1);
        e.add_elastic_force(&SEC, &q2, &mut f2);
        for a in 0..4 {
            for i in 0..2 {
                assert!((f1[a][i] - f2[a][i]).abs() < 1e-6);
            }
        }
        let k = e.tangent(&SEC, &q);
        for a in 0..4 {
            for b in 0..4 {
                for i in 0..2 {
                    for j in 0..2 {
                        assert!((k[a][b][i][j] - k[b][a][j][i]).abs() < 1e-6);
                    }
                }
            }
        }
    }

    #[test]
    fn mass_integrates_to_the_element_mass() {
        let e = Element { length: 0.8, prestress: 0.0 };
        let m = e.mass(1.35);
        // Rigid translation: 1ᵀ M 1 over the position entries = ρA l.
        let total = m[0][0] + m[0][2] + m[2][0] + m[2][2];
        assert!((total - 1.35 * 0.8).abs() < 1e-12);
        // Distributed load matches ∫ s dx from the mass matrix (mass times unit field).
        let mut f = [[0.0; 1]; 4];
        e.add_distributed_load([1.0], &mut f);
        for k in 0..4 {
            let from_m = (m[k][0] + m[k][2]) / 1.35;
            assert!((f[k][0] - from_m).abs() < 1e-12);
        }
    }
}
