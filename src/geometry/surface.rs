//! Parametric surfaces r(u, v): tangent plane, unit normal, the first and second
//! fundamental forms, the Weingarten map and from it the principal curvatures and
//! directions, Gaussian and mean curvature (Shabana Chapter 2; do Carmo,
//! *Differential Geometry of Curves and Surfaces*, Sections 2-5, 3-2, 3-3).
//!
//! Definitions, at a regular point (r_u × r_v ≠ 0):
//!
//! - unit normal n = (r_u × r_v)/|r_u × r_v|;
//! - first fundamental form I = E du² + 2F du dv + G dv², E = r_u·r_u, F = r_u·r_v,
//!   G = r_v·r_v (do Carmo Section 2-5);
//! - second fundamental form II = L du² + 2M du dv + N dv², L = r_uu·n, M = r_uv·n,
//!   N = r_vv·n (do Carmo Section 3-3).
//!
//! **Sign convention.** The curvatures of this module are counted positive where the
//! surface bends *away from* n: the normal curvature in the tangent direction
//! X = du r_u + dv r_v is κₙ = −II(X)/I(X). With n the outward normal of a solid, as
//! every implementation here is parameterised, a convex surface has positive principal
//! curvatures (a sphere of radius a: +1/a), which is how Hertz's theory counts them
//! (Johnson, *Contact Mechanics*, Section 4.1). This is the opposite sign of the textbook
//! κₙ = II/I (do Carmo Section 3-2) for the same normal; the Gaussian curvature K does not
//! depend on it, the mean curvature H does.
//!
//! The Weingarten map is dn: the Weingarten equations n_u = W₁₁ r_u + W₂₁ r_v,
//! n_v = W₁₂ r_u + W₂₂ r_v give W = −I⁻¹ II (do Carmo Section 3-3, whose shape operator
//! −dN is −W). The principal curvatures κ₁ ≤ κ₂ are the eigenvalues of W and their
//! eigenvectors the principal directions (Rodrigues: dn(dᵢ) = κᵢ dᵢ);
//! K = κ₁κ₂ = (LN − M²)/(EG − F²), H = (κ₁ + κ₂)/2 = −(EN − 2FM + GL)/(2(EG − F²))
//! (do Carmo Section 3-3, with this sign of H).

use nalgebra::{Matrix2, Vector2, Vector3};

/// Position and its first and second partial derivatives at (u, v).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceDerivatives {
    pub r: Vector3<f64>,
    pub r_u: Vector3<f64>,
    pub r_v: Vector3<f64>,
    pub r_uu: Vector3<f64>,
    pub r_uv: Vector3<f64>,
    pub r_vv: Vector3<f64>,
}

/// The tangent plane at a point: through `point`, spanned by r_u and r_v, unit normal
/// `normal` = (r_u × r_v)/|r_u × r_v|.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentPlane {
    pub point: Vector3<f64>,
    pub r_u: Vector3<f64>,
    pub r_v: Vector3<f64>,
    pub normal: Vector3<f64>,
}

impl TangentPlane {
    /// Signed distance of `p` from the plane, positive on the side of the normal \[m\].
    pub fn distance(&self, p: &Vector3<f64>) -> f64 {
        (p - self.point).dot(&self.normal)
    }
}

/// First fundamental form E du² + 2F du dv + G dv² (the metric).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FirstFundamentalForm {
    pub e: f64,
    pub f: f64,
    pub g: f64,
}

impl FirstFundamentalForm {
    /// [[E, F], [F, G]]
    pub fn matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.e, self.f, self.f, self.g)
    }

    /// EG − F² = |r_u × r_v|².
    pub fn determinant(&self) -> f64 {
        self.e * self.g - self.f * self.f
    }
}

/// Second fundamental form L du² + 2M du dv + N dv², with L = r_uu·n etc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SecondFundamentalForm {
    pub l: f64,
    pub m: f64,
    pub n: f64,
}

impl SecondFundamentalForm {
    /// [[L, M], [M, N]]
    pub fn matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.l, self.m, self.m, self.n)
    }
}

/// Principal curvatures and directions at a point, in the sign convention of the
/// module documentation (positive where the surface bends away from `normal`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Curvature {
    /// The unit normal n that the signs refer to.
    pub normal: Vector3<f64>,
    /// Smaller principal curvature κ₁ [1/m].
    pub k1: f64,
    /// Larger principal curvature κ₂ ≥ κ₁ [1/m].
    pub k2: f64,
    /// Unit principal direction of κ₁, in the tangent plane.
    pub d1: Vector3<f64>,
    /// Unit principal direction of κ₂: d₂ = n × d₁, so (d₁, d₂, n) is right-handed.
    /// At an umbilic (κ₁ = κ₂) d₁ = r_u/|r_u|.
    pub d2: Vector3<f64>,
    /// Gaussian curvature K = κ₁κ₂ [1/m²].
    pub gaussian: f64,
    /// Mean curvature H = (κ₁ + κ₂)/2 [1/m].
    pub mean: f64,
}

impl SurfaceDerivatives {
    /// Unit normal (r_u × r_v)/|r_u × r_v|; NaN at a singular point.
    pub fn normal(&self) -> Vector3<f64> {
        let c = self.r_u.cross(&self.r_v);
        c / c.norm()
    }

    pub fn tangent_plane(&self) -> TangentPlane {
        TangentPlane { point: self.r, r_u: self.r_u, r_v: self.r_v, normal: self.normal() }
    }

    /// E = r_u·r_u, F = r_u·r_v, G = r_v·r_v.
    pub fn first_fundamental_form(&self) -> FirstFundamentalForm {
        FirstFundamentalForm { e: self.r_u.dot(&self.r_u), f: self.r_u.dot(&self.r_v), g: self.r_v.dot(&self.r_v) }
    }

    /// L = r_uu·n, M = r_uv·n, N = r_vv·n.
    pub fn second_fundamental_form(&self) -> SecondFundamentalForm {
        let n = self.normal();
        SecondFundamentalForm { l: self.r_uu.dot(&n), m: self.r_uv.dot(&n), n: self.r_vv.dot(&n) }
    }

    /// The Weingarten map dn in the basis (r_u, r_v): W = −I⁻¹ II, so that
    /// n_u = W₁₁ r_u + W₂₁ r_v and n_v = W₁₂ r_u + W₂₂ r_v (Weingarten equations).
    /// Its eigenvalues are the principal curvatures in this module's sign.
    pub fn shape_operator(&self) -> Matrix2<f64> {
        let i = self.first_fundamental_form();
        let ii = self.second_fundamental_form().matrix();
        let inv = Matrix2::new(i.g, -i.f, -i.f, i.e) / i.determinant();
        -(inv * ii)
    }

    /// Normal curvature κₙ = −II(X)/I(X) in the tangent direction X = du r_u + dv r_v.
    pub fn normal_curvature(&self, du: f64, dv: f64) -> f64 {
        let x = Vector2::new(du, dv);
        let i = self.first_fundamental_form().matrix();
        let ii = self.second_fundamental_form().matrix();
        -(x.dot(&(ii * x))) / x.dot(&(i * x))
    }

    /// Principal curvatures and directions. The Weingarten map is symmetric in the
    /// orthonormal tangent basis e₁ = r_u/|r_u|, e₂ = n × e₁; there its matrix is
    /// B = [−II(eᵢ, eⱼ)], whose eigen-decomposition is that of a symmetric 2 × 2 matrix
    /// (rotation angle φ = ½ atan2(2B₁₂, B₁₁ − B₂₂)), stable also near umbilics.
    pub fn curvature(&self) -> Curvature {
        let n = self.normal();
        let e1 = self.r_u / self.r_u.norm();
        let e2 = n.cross(&e1);
        let i = self.first_fundamental_form();
        let ii = self.second_fundamental_form().matrix();
        let inv = Matrix2::new(i.g, -i.f, -i.f, i.e) / i.determinant();
        // Components of e₁, e₂ in the basis (r_u, r_v).
        let c1 = inv * Vector2::new(e1.dot(&self.r_u), e1.dot(&self.r_v));
        let c2 = inv * Vector2::new(e2.dot(&self.r_u), e2.dot(&self.r_v));
        let p = -c1.dot(&(ii * c1));
        let q = -c1.dot(&(ii * c2));
        let r = -c2.dot(&(ii * c2));
        let mean = 0.5 * (p + r);
        let radius = (0.5 * (p - r)).hypot(q);
        // The eigenvector of the larger eigenvalue is (cos φ, sin φ) in (e₁, e₂). At an
        // umbilic every direction is principal: d₁ = e₁ by convention.
        let (d1, d2) = if radius == 0.0 {
            (e1, e2)
        } else {
            let phi = 0.5 * f64::atan2(2.0 * q, p - r);
            let (sin, cos) = phi.sin_cos();
            let d2 = cos * e1 + sin * e2;
            (d2.cross(&n), d2)
        };
        Curvature { normal: n, k1: mean - radius, k2: mean + radius, d1, d2, gaussian: p * r - q * q, mean }
    }
}

/// A regular parametric surface r(u, v).
pub trait Surface {
    /// r, r_u, r_v, r_uu, r_uv, r_vv at (u, v) (analytic).
    fn derivatives(&self, u: f64, v: f64) -> SurfaceDerivatives;

    fn position(&self, u: f64, v: f64) -> Vector3<f64> {
        self.derivatives(u, v).r
    }

    /// Unit normal (r_u × r_v)/|r_u × r_v|.
    fn normal(&self, u: f64, v: f64) -> Vector3<f64> {
        self.derivatives(u, v).normal()
    }

    fn tangent_plane(&self, u: f64, v: f64) -> TangentPlane {
        self.derivatives(u, v).tangent_plane()
    }

    fn first_fundamental_form(&self, u: f64, v: f64) -> FirstFundamentalForm {
        self.derivatives(u, v).first_fundamental_form()
    }

    fn second_fundamental_form(&self, u: f64, v: f64) -> SecondFundamentalForm {
        self.derivatives(u, v).second_fundamental_form()
    }

    /// The Weingarten map W = −I⁻¹ II ([`SurfaceDerivatives::shape_operator`]).
    fn shape_operator(&self, u: f64, v: f64) -> Matrix2<f64> {
        self.derivatives(u, v).shape_operator()
    }

    /// Principal curvatures and directions ([`SurfaceDerivatives::curvature`]).
    fn curvature(&self, u: f64, v: f64) -> Curvature {
        self.derivatives(u, v).curvature()
    }

    /// K = (LN − M²)/(EG − F²) [1/m²].
    fn gaussian_curvature(&self, u: f64, v: f64) -> f64 {
        let d = self.derivatives(u, v);
        let (i, ii) = (d.first_fundamental_form(), d.second_fundamental_form());
        (ii.l * ii.n - ii.m * ii.m) / i.determinant()
    }

    /// H = −(EN − 2FM + GL)/(2(EG − F²)) [1/m], positive where convex about n.
    fn mean_curvature(&self, u: f64, v: f64) -> f64 {
        let d = self.derivatives(u, v);
        let (i, ii) = (d.first_fundamental_form(), d.second_fundamental_form());
        -(i.e * ii.n - 2.0 * i.f * ii.m + i.g * ii.l) / (2.0 * i.determinant())
    }
}

/// Checks shared by the tests of every surface at (u, v): the analytic derivatives
/// against central differences (step `h`) of the next lower ones; the Weingarten
/// equations against central differences of the normal; the principal directions
/// (unit, tangent, orthogonal, right-handed, eigenvectors of W, sorted); Euler's
/// theorem κₙ = κ₁cos²θ + κ₂sin²θ; K and H from the forms against κ₁κ₂ and (κ₁ + κ₂)/2.
/// Vectors a, b agree when |a − b| ≤ tol·(|a| + |b|) + 1e-9.
#[cfg(test)]
pub(crate) fn check_surface(surface: &dyn Surface, u: f64, v: f64, h: f64, tol: f64) {
    let d = surface.derivatives(u, v);
    let (up, um) = (surface.derivatives(u + h, v), surface.derivatives(u - h, v));
    let (vp, vm) = (surface.derivatives(u, v + h), surface.derivatives(u, v - h));
    let close = |a: Vector3<f64>, b: Vector3<f64>, what: &str| {
        assert!((a - b).norm() <= tol * (a.norm() + b.norm()) + 1e-9, "{what} at ({u}, {v}): {a:?} vs {b:?}");
    };
    let diff = |p: Vector3<f64>, m: Vector3<f64>| (p - m) / (2.0 * h);
    close(d.r_u, diff(up.r, um.r), "r_u");
    close(d.r_v, diff(vp.r, vm.r), "r_v");
    close(d.r_uu, diff(up.r_u, um.r_u), "r_uu");
    close(d.r_uv, diff(vp.r_u, vm.r_u), "r_uv from r_u");
    close(d.r_uv, diff(up.r_v, um.r_v), "r_uv from r_v");
    close(d.r_vv, diff(vp.r_v, vm.r_v), "r_vv");

    let n = d.normal();
    assert!((n.norm() - 1.0).abs() < 1e-14);
    assert!(n.dot(&d.r_u).abs() < 1e-13 * d.r_u.norm());
    assert!(n.dot(&d.r_v).abs() < 1e-13 * d.r_v.norm());
    let w = d.shape_operator();
    close(diff(up.normal(), um.normal()), w[(0, 0)] * d.r_u + w[(1, 0)] * d.r_v, "n_u");
    close(diff(vp.normal(), vm.normal()), w[(0, 1)] * d.r_u + w[(1, 1)] * d.r_v, "n_v");

    let c = d.curvature();
    let scale = c.k1.abs() + c.k2.abs() + 1e-300;
    assert!(c.k1 <= c.k2);
    assert!(c.normal == n);
    for (k, dir) in [(c.k1, c.d1), (c.k2, c.d2)] {
        assert!((dir.norm() - 1.0).abs() < 1e-14 && dir.dot(&n).abs() < 1e-14);
        // Rodrigues: dn(d) = κ d, with dn(X) = W applied to X's components.
        let i = d.first_fundamental_form().matrix();
        let comp = i.try_inverse().unwrap() * Vector2::new(dir.dot(&d.r_u), dir.dot(&d.r_v));
        let image = w * comp;
        let dn = image[0] * d.r_u + image[1] * d.r_v;
        assert!((dn - k * dir).norm() <= 1e-12 * scale, "Rodrigues at ({u}, {v})");
        assert!((d.normal_curvature(comp[0], comp[1]) - k).abs() <= 1e-12 * scale);
    }
    assert!((c.d2 - n.cross(&c.d1)).norm() < 1e-14);
    // Euler's theorem in a direction between the principal ones.
    let theta: f64 = 0.4;
    let x = theta.cos() * c.d1 + theta.sin() * c.d2;
    let i = d.first_fundamental_form().matrix();
    let comp = i.try_inverse().unwrap() * Vector2::new(x.dot(&d.r_u), x.dot(&d.r_v));
    let euler = c.k1 * theta.cos().powi(2) + c.k2 * theta.sin().powi(2);
    assert!((d.normal_curvature(comp[0], comp[1]) - euler).abs() <= 1e-12 * scale);
    // Invariants two ways.
    let (kk, hh) = (surface.gaussian_curvature(u, v), surface.mean_curvature(u, v));
    assert!((kk - c.k1 * c.k2).abs() <= 1e-12 * scale * scale, "K {kk} vs {c:?}");
    assert!((kk - c.gaussian).abs() <= 1e-12 * scale * scale);
    assert!((hh - c.mean).abs() <= 1e-12 * scale && (hh - 0.5 * (c.k1 + c.k2)).abs() <= 1e-12 * scale);
    assert!((w.determinant() - kk).abs() <= 1e-12 * scale * scale);
    assert!((0.5 * w.trace() - hh).abs() <= 1e-12 * scale);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The graph z = f(x, y) = a x² + b xy + c y² + p x³ + q x²y (a Monge patch, a rail
    /// head like shape for a, c < 0) with n upwards. Closed forms at any point
    /// (do Carmo Section 3-3), with this module's sign of H:
    /// K = (f_xx f_yy − f_xy²)/(1 + f_x² + f_y²)²,
    /// H = −((1 + f_y²) f_xx − 2 f_x f_y f_xy + (1 + f_x²) f_yy)/(2 (1 + f_x² + f_y²)^(3/2)).
    struct Monge;
    impl Monge {
        const A: f64 = -0.8;
        const B: f64 = 0.3;
        const C: f64 = -2.5;
        const P: f64 = 0.2;
        const Q: f64 = -0.4;
        fn partials(x: f64, y: f64) -> [f64; 5] {
            let (a, b, c, p, q) = (Self::A, Self::B, Self::C, Self::P, Self::Q);
            [
                2.0 * a * x + b * y + 3.0 * p * x * x + 2.0 * q * x * y,
                b * x + 2.0 * c * y + q * x * x,
                2.0 * a + 6.0 * p * x + 2.0 * q * y,
                b + 2.0 * q * x,
                2.0 * c,
            ]
        }
    }
    impl Surface for Monge {
        fn derivatives(&self, x: f64, y: f64) -> SurfaceDerivatives {
            let (a, b, c, p, q) = (Self::A, Self::B, Self::C, Self::P, Self::Q);
            let [fx, fy, fxx, fxy, fyy] = Self::partials(x, y);
            SurfaceDerivatives {
                r: Vector3::new(x, y, a * x * x + b * x * y + c * y * y + p * x * x * x + q * x * x * y),
                r_u: Vector3::new(1.0, 0.0, fx),
                r_v: Vector3::new(0.0, 1.0, fy),
                r_uu: Vector3::new(0.0, 0.0, fxx),
                r_uv: Vector3::new(0.0, 0.0, fxy),
                r_vv: Vector3::new(0.0, 0.0, fyy),
            }
        }
    }

    #[test]
    fn monge_patch_closed_forms() {
        for &(x, y) in &[(0.0, 0.0), (0.3, -0.2), (-0.7, 0.5), (1.1, 0.9)] {
            let [fx, fy, fxx, fxy, fyy] = Monge::partials(x, y);
            let w = 1.0 + fx * fx + fy * fy;
            let k = (fxx * fyy - fxy * fxy) / (w * w);
            let h = -((1.0 + fy * fy) * fxx - 2.0 * fx * fy * fxy + (1.0 + fx * fx) * fyy) / (2.0 * w.powf(1.5));
            let c = Monge.curvature(x, y);
            assert!((c.gaussian - k).abs() < 1e-14 * k.abs(), "K at ({x}, {y})");
            assert!((c.mean - h).abs() < 1e-14 * h.abs(), "H at ({x}, {y})");
            let disc = (h * h - k).sqrt();
            assert!((c.k1 - (h - disc)).abs() < 1e-13 && (c.k2 - (h + disc)).abs() < 1e-13);
            // Normal upwards: (−f_x, −f_y, 1)/√w.
            assert!((c.normal - Vector3::new(-fx, -fy, 1.0) / w.sqrt()).norm() < 1e-15);
            check_surface(&Monge, x, y, 1e-4, 1e-7);
        }
        // At the origin the graph bends down, away from n = +z: convex, positive
        // curvatures −eig(Hessian) = 2.5 ± … with directions of the Hessian.
        let c = Monge.curvature(0.0, 0.0);
        let hess = nalgebra::SymmetricEigen::new(Matrix2::<f64>::new(-1.6, 0.3, 0.3, -5.0));
        let mut expect = [-hess.eigenvalues[0], -hess.eigenvalues[1]];
        expect.sort_by(f64::total_cmp);
        assert!((c.k1 - expect[0]).abs() < 1e-14 && (c.k2 - expect[1]).abs() < 1e-14);
        assert!(c.k1 > 0.0);
    }

    /// A cylinder of radius a in the sheared parameters r(u, v) = (a cos u, a sin u,
    /// v + s u): F ≠ 0, yet the curvatures stay 0 and 1/a with the axis and the
    /// circle as principal directions.
    struct ShearedCylinder {
        a: f64,
        s: f64,
    }
    impl Surface for ShearedCylinder {
        fn derivatives(&self, u: f64, v: f64) -> SurfaceDerivatives {
            let (sin, cos) = u.sin_cos();
            let a = self.a;
            SurfaceDerivatives {
                r: Vector3::new(a * cos, a * sin, v + self.s * u),
                r_u: Vector3::new(-a * sin, a * cos, self.s),
                r_v: Vector3::new(0.0, 0.0, 1.0),
                r_uu: Vector3::new(-a * cos, -a * sin, 0.0),
                r_uv: Vector3::zeros(),
                r_vv: Vector3::zeros(),
            }
        }
    }

    #[test]
    fn curvature_does_not_depend_on_the_parameterisation() {
        let s = ShearedCylinder { a: 0.46, s: 0.7 };
        let (u, v) = (0.9, -0.3);
        assert!(s.first_fundamental_form(u, v).f.abs() > 0.1);
        let c = s.curvature(u, v);
        assert!(c.k1.abs() < 1e-15 && (c.k2 - 1.0 / 0.46).abs() < 1e-14, "{c:?}");
        assert!((c.d1.cross(&Vector3::z())).norm() < 1e-14);
        assert!((c.d2 - Vector3::new(-u.sin(), u.cos(), 0.0)).norm() < 1e-14);
        assert!((c.normal - Vector3::new(u.cos(), u.sin(), 0.0)).norm() < 1e-15);
        check_surface(&s, u, v, 1e-4, 1e-7);
    }

    #[test]
    fn tangent_plane_touches() {
        let (x, y) = (0.3, -0.2);
        let plane = Monge.tangent_plane(x, y);
        // A surface point at distance δ in the parameters leaves the plane by O(δ²):
        // ½ II(δ) to leading order.
        let delta = 1e-3;
        let p = Monge.position(x + delta, y + 0.5 * delta);
        let ii = Monge.second_fundamental_form(x, y);
        let expect = 0.5 * (ii.l + ii.m + 0.25 * ii.n) * delta * delta;
        assert!((plane.distance(&p) - expect).abs() < 1e-2 * expect.abs());
        assert!(plane.distance(&(plane.point + 0.2 * plane.r_u - 0.7 * plane.r_v)).abs() < 1e-15);
    }
}
