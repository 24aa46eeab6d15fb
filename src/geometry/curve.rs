//! Space curves r(s) and their Serret–Frenet frame, computed from the derivatives
//! r′, r″, r‴ at a point (Shabana Chapter 2; the Serret–Frenet formulas and the
//! curvature and torsion of a curve in any parameter, do Carmo, *Differential Geometry
//! of Curves and Surfaces*, Section 1-5 and its exercises; Kreyszig, *Differential
//! Geometry*, chapter on the theory of curves):
//!
//!   t = r′/|r′|,  b = (r′ × r″)/|r′ × r″|,  n = b × t,
//!   κ = |r′ × r″| / |r′|³,  τ = (r′ × r″)·r‴ / |r′ × r″|².
//!
//! These hold for any regular parameter, not only for arc length; the curves of this
//! module are parameterised by arc length s \[m\], so that |r′| = 1.

use nalgebra::Vector3;

/// Position and first three derivatives with respect to the curve's parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveDerivatives {
    /// r \[m\]
    pub r: Vector3<f64>,
    /// dr/ds
    pub r_s: Vector3<f64>,
    /// d²r/ds²
    pub r_ss: Vector3<f64>,
    /// d³r/ds³
    pub r_sss: Vector3<f64>,
}

/// The Serret–Frenet frame with curvature and torsion at one point.
///
/// Convention where the curve is straight at the point (r′ × r″ = 0 to rounding, the
/// principal normal undefined): `n` and `b` are zero vectors and κ = τ = 0; `t` is
/// still the unit tangent. [`Frenet::is_straight`] tells this case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frenet {
    /// Unit tangent t.
    pub t: Vector3<f64>,
    /// Unit principal normal n, towards the centre of curvature.
    pub n: Vector3<f64>,
    /// Unit binormal b = t × n.
    pub b: Vector3<f64>,
    /// Curvature κ ≥ 0 [1/m].
    pub curvature: f64,
    /// Torsion τ [1/m], positive where the curve twists like a right-handed helix.
    pub torsion: f64,
}

impl Frenet {
    /// Whether the curvature vanishes at the point (n and b are then zero).
    pub fn is_straight(&self) -> bool {
        self.n == Vector3::zeros()
    }
}

impl CurveDerivatives {
    /// The Serret–Frenet frame, curvature and torsion from r′, r″, r‴ (formulas of the
    /// module documentation).
    ///
    /// Panics if r′ = 0 (the parameter is not regular there).
    pub fn frenet(&self) -> Frenet {
        let speed = self.r_s.norm();
        assert!(speed > 0.0, "curve parameter not regular: r' = 0");
        let t = self.r_s / speed;
        let cross = self.r_s.cross(&self.r_ss);
        let cross_norm = cross.norm();
        // r′ and r″ parallel to within rounding of their cross product: straight.
        if cross_norm <= 8.0 * f64::EPSILON * speed * self.r_ss.norm() {
            return Frenet { t, n: Vector3::zeros(), b: Vector3::zeros(), curvature: 0.0, torsion: 0.0 };
        }
        let b = cross / cross_norm;
        Frenet { t, n: b.cross(&t), b, curvature: cross_norm / (speed * speed * speed), torsion: cross.dot(&self.r_sss) / (cross_norm * cross_norm) }
    }
}

/// A regular space curve r(s).
pub trait SpaceCurve {
    /// r, r′, r″, r‴ at parameter s (analytic, not finite differences).
    fn derivatives(&self, s: f64) -> CurveDerivatives;

    /// Position r(s) \[m\].
    fn position(&self, s: f64) -> Vector3<f64> {
        self.derivatives(s).r
    }

    /// Serret–Frenet frame, curvature and torsion at s ([`CurveDerivatives::frenet`]).
    fn frenet(&self, s: f64) -> Frenet {
        self.derivatives(s).frenet()
    }
}

/// Checks shared by the tests of every curve: the analytic derivatives against central
/// differences (step `h`) of the next lower one, and the Serret–Frenet formulas
/// t′ = v κ n, n′ = v(−κ t + τ b), b′ = −v τ n (v = |r′|) against central differences
/// of the frame. Vectors a, b agree when |a − b| ≤ tol·(|a| + |b|) + 1e-9.
#[cfg(test)]
pub(crate) fn check_curve(curve: &dyn SpaceCurve, s: f64, h: f64, tol: f64) {
    let d = curve.derivatives(s);
    let (dp, dm) = (curve.derivatives(s + h), curve.derivatives(s - h));
    let close = |a: Vector3<f64>, b: Vector3<f64>, what: &str| {
        assert!((a - b).norm() <= tol * (a.norm() + b.norm()) + 1e-9, "{what} at s = {s}: {a:?} vs {b:?}");
    };
    let diff = |p: Vector3<f64>, m: Vector3<f64>| (p - m) / (2.0 * h);
    close(d.r_s, diff(dp.r, dm.r), "r'");
    close(d.r_ss, diff(dp.r_s, dm.r_s), "r''");
    close(d.r_sss, diff(dp.r_ss, dm.r_ss), "r'''");
    let f = d.frenet();
    assert!((f.t.norm() - 1.0).abs() < 1e-14);
    assert!((f.t.dot(&d.r_s) - d.r_s.norm()).abs() < 1e-12 * d.r_s.norm());
    if f.is_straight() {
        return;
    }
    // Orthonormal and right-handed.
    assert!((f.n.norm() - 1.0).abs() < 1e-14 && (f.b.norm() - 1.0).abs() < 1e-14);
    assert!(f.t.dot(&f.n).abs() < 1e-14 && f.t.dot(&f.b).abs() < 1e-14);
    assert!((f.t.cross(&f.n) - f.b).norm() < 1e-14);
    // The normal points to the side r″ bends to.
    assert!(f.n.dot(&d.r_ss) > 0.0);
    let v = d.r_s.norm();
    let (fp, fm) = (dp.frenet(), dm.frenet());
    let (k, tau) = (f.curvature, f.torsion);
    close(diff(fp.t, fm.t), v * k * f.n, "t' = v k n");
    close(diff(fp.n, fm.n), v * (-k * f.t + tau * f.b), "n' = v(-k t + tau b)");
    close(diff(fp.b, fm.b), -v * tau * f.n, "b' = -v tau n");
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The twisted cubic r(t) = (t, t², t³), not parameterised by arc length:
    /// κ = 2√(9t⁴ + 9t² + 1)/(1 + 4t² + 9t⁴)^(3/2), τ = 3/(9t⁴ + 9t² + 1).
    struct TwistedCubic;
    impl SpaceCurve for TwistedCubic {
        fn derivatives(&self, t: f64) -> CurveDerivatives {
            CurveDerivatives {
                r: Vector3::new(t, t * t, t * t * t),
                r_s: Vector3::new(1.0, 2.0 * t, 3.0 * t * t),
                r_ss: Vector3::new(0.0, 2.0, 6.0 * t),
                r_sss: Vector3::new(0.0, 0.0, 6.0),
            }
        }
    }

    /// The ellipse (a cos t, b sin t, 0): κ = ab/(a² sin²t + b² cos²t)^(3/2), τ = 0.
    struct Ellipse {
        a: f64,
        b: f64,
    }
    impl SpaceCurve for Ellipse {
        fn derivatives(&self, t: f64) -> CurveDerivatives {
            let (s, c) = t.sin_cos();
            let (a, b) = (self.a, self.b);
            CurveDerivatives {
                r: Vector3::new(a * c, b * s, 0.0),
                r_s: Vector3::new(-a * s, b * c, 0.0),
                r_ss: Vector3::new(-a * c, -b * s, 0.0),
                r_sss: Vector3::new(a * s, -b * c, 0.0),
            }
        }
    }

    #[test]
    fn twisted_cubic_any_parameter() {
        for &t in &[-1.3, -0.2, 0.0, 0.4, 2.0] {
            let f = TwistedCubic.frenet(t);
            let q = 9.0 * t.powi(4) + 9.0 * t * t + 1.0;
            let kappa = 2.0 * q.sqrt() / (1.0 + 4.0 * t * t + 9.0 * t.powi(4)).powf(1.5);
            assert!((f.curvature - kappa).abs() < 1e-14 * kappa, "{t}");
            assert!((f.torsion - 3.0 / q).abs() < 1e-14 * (3.0 / q), "{t}");
            check_curve(&TwistedCubic, t, 1e-4, 1e-7);
        }
    }

    #[test]
    fn ellipse_any_parameter() {
        let e = Ellipse { a: 3.0, b: 1.2 };
        for &t in &[0.0, 0.7, 1.5, 2.9, -2.0] {
            let f = e.frenet(t);
            let (s, c) = f64::sin_cos(t);
            let kappa = e.a * e.b / (e.a * e.a * s * s + e.b * e.b * c * c).powf(1.5);
            assert!((f.curvature - kappa).abs() < 1e-14 * kappa, "{t}");
            assert!(f.torsion == 0.0);
            // Counter-clockwise in the xy plane: b = +z, n towards the inside.
            assert!((f.b - Vector3::z()).norm() < 1e-15);
            assert!(f.n.dot(&e.position(t)) < 0.0);
            check_curve(&e, t, 1e-4, 1e-7);
        }
    }

    #[test]
    fn straight_convention() {
        // r″ parallel to r′ (a line traversed with acceleration): straight.
        let d =
            CurveDerivatives { r: Vector3::zeros(), r_s: Vector3::new(1.0, 2.0, 3.0), r_ss: Vector3::new(0.3, 0.6, 0.9), r_sss: Vector3::new(1.0, 0.0, 0.0) };
        let f = d.frenet();
        assert!(f.is_straight() && f.curvature == 0.0 && f.torsion == 0.0);
        assert!((f.t - Vector3::new(1.0, 2.0, 3.0) / 14f64.sqrt()).norm() < 1e-15);
        // A small genuine curvature is not mistaken for a straight line.
        let d = CurveDerivatives { r_ss: Vector3::new(1e-9, 0.0, 0.0), r_s: Vector3::new(0.0, 1.0, 0.0), ..d };
        let f = d.frenet();
        assert!(!f.is_straight() && (f.curvature - 1e-9).abs() < 1e-24);
    }
}
