//! Surfaces of revolution about the y axis, the shape of a wheel about its axle:
//! a profile ρ(y) (the radius at the axial coordinate y) revolved by the angle v,
//!   r(u, v) = (ρ(u) sin v, u, −ρ(u) cos v),
//! so that v = 0 is the lowest point (0, u, −ρ), where a wheel meets its rail, and
//! r_v points along +x there. The normal r_u × r_v = ρ (sin v, −ρ′, −cos v) points
//! away from the axis. The principal directions are the meridians and the parallels
//! (do Carmo Section 3-3) with, in this module's sign,
//!   κ_meridian = −ρ″/(1 + ρ′²)^(3/2),  κ_parallel = 1/(ρ √(1 + ρ′²)).

use super::spline::CubicSpline;
use super::surface::{Surface, SurfaceDerivatives};
use nalgebra::Vector3;

/// A radius profile ρ(y) > 0 with its first two derivatives.
pub trait Profile {
    /// (ρ, dρ/dy, d²ρ/dy²) at the axial coordinate y [m, 1, 1/m].
    fn radius(&self, y: f64) -> (f64, f64, f64);
}

/// A closure y ↦ (ρ, ρ′, ρ″) is a profile.
impl<F: Fn(f64) -> (f64, f64, f64)> Profile for F {
    fn radius(&self, y: f64) -> (f64, f64, f64) {
        self(y)
    }
}

/// A tabulated profile: the spline's exact first and second derivatives.
impl Profile for CubicSpline {
    fn radius(&self, y: f64) -> (f64, f64, f64) {
        self.evaluate(y)
    }
}

/// The surface swept by the profile ρ(u) revolving about the y axis (module
/// documentation); u is the axial coordinate \[m\], v the angle from the lowest point
/// \[rad\]. Regular where ρ > 0.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceOfRevolution<P: Profile> {
    profile: P,
}

impl<P: Profile> SurfaceOfRevolution<P> {
    pub fn new(profile: P) -> Self {
        SurfaceOfRevolution { profile }
    }

    pub fn profile(&self) -> &P {
        &self.profile
    }
}

impl<P: Profile> Surface for SurfaceOfRevolution<P> {
    fn derivatives(&self, u: f64, v: f64) -> SurfaceDerivatives {
        let (rho, d1, d2) = self.profile.radius(u);
        let (sin, cos) = v.sin_cos();
        SurfaceDerivatives {
            r: Vector3::new(rho * sin, u, -rho * cos),
            r_u: Vector3::new(d1 * sin, 1.0, -d1 * cos),
            r_v: Vector3::new(rho * cos, 0.0, rho * sin),
            r_uu: Vector3::new(d2 * sin, 0.0, -d2 * cos),
            r_uv: Vector3::new(d1 * cos, 0.0, d1 * sin),
            r_vv: Vector3::new(-rho * sin, 0.0, rho * cos),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::cylinder::Cylinder;
    use super::super::sphere::Sphere;
    use super::super::surface::check_surface;
    use super::super::torus::Torus;
    use super::*;

    fn sorted(a: f64, b: f64) -> (f64, f64) {
        (a.min(b), a.max(b))
    }

    #[test]
    fn meridian_and_parallel_closed_forms() {
        // A wheel-like profile: radius 0.46 m with a lateral cubic.
        let profile = |y: f64| (0.46 - 0.05 * y + 0.8 * y * y - 3.0 * y * y * y, -0.05 + 1.6 * y - 9.0 * y * y, 1.6 - 18.0 * y);
        let wheel = SurfaceOfRevolution::new(profile);
        for &(u, v) in &[(0.0, 0.0), (0.03, 0.0), (-0.05, 0.4), (0.07, -2.0), (0.02, 3.0)] {
            let (rho, d1, d2) = profile(u);
            let q = 1.0 + d1 * d1;
            let meridian = -d2 / q.powf(1.5);
            let parallel = 1.0 / (rho * q.sqrt());
            let c = wheel.curvature(u, v);
            let (k1, k2) = sorted(meridian, parallel);
            assert!((c.k1 - k1).abs() < 1e-13 * k2.abs() && (c.k2 - k2).abs() < 1e-13 * k2.abs());
            // The parallel's principal direction is the rolling direction r_v.
            let d_par = if parallel == k2 { c.d2 } else { c.d1 };
            let r_v = Vector3::new(v.cos(), 0.0, v.sin());
            assert!(d_par.cross(&r_v).norm() < 1e-14, "({u}, {v})");
            // Normal away from the axle; at the lowest point (0, −ρ′, −1)/√(1 + ρ′²).
            let r = wheel.position(u, v);
            assert!(c.normal.dot(&Vector3::new(r.x, 0.0, r.z)) > 0.0);
            if v == 0.0 {
                assert!((c.normal - Vector3::new(0.0, -d1, -1.0) / q.sqrt()).norm() < 1e-15);
            }
            check_surface(&wheel, u, v, 1e-5, 1e-7);
        }
    }

    #[test]
    fn conical_wheel() {
        // ρ = r₀ − γy: straight meridians, κ = cos δ/ρ round the wheel, tan δ = γ.
        let (r0, gamma) = (0.46, 0.05);
        let cone = SurfaceOfRevolution::new(move |y: f64| (r0 - gamma * y, -gamma, 0.0));
        let c = cone.curvature(0.01, 0.0);
        let rho = r0 - gamma * 0.01;
        assert!(c.k1.abs() < 1e-16);
        assert!((c.k2 - 1.0 / (rho * (1.0 + gamma * gamma).sqrt())).abs() < 1e-14);
        // The meridian r_u = (0, 1, −ρ′) rises as the radius shrinks.
        assert!(c.d1.cross(&Vector3::new(0.0, 1.0, gamma)).norm() < 1e-15);
        assert!(c.gaussian.abs() < 1e-16);
    }

    #[test]
    fn cylinder_sphere_and_torus_as_special_cases() {
        // Cylinder of radius a.
        let a = 0.46;
        let cyl = SurfaceOfRevolution::new(move |_: f64| (a, 0.0, 0.0));
        let (c, e) = (cyl.curvature(0.1, 0.7), Cylinder::new(a).curvature(0.7, 0.1));
        assert!((c.k1 - e.k1).abs() < 1e-15 && (c.k2 - e.k2).abs() < 1e-14);
        assert!((c.k2 - 1.0 / a).abs() < 1e-14 && c.k1.abs() < 1e-15);
        check_surface(&cyl, 0.1, 0.7, 1e-5, 1e-7);

        // Sphere: ρ = √(a² − y²).
        let sphere = SurfaceOfRevolution::new(move |y: f64| {
            let rho = (a * a - y * y).sqrt();
            (rho, -y / rho, -a * a / (rho * rho * rho))
        });
        for &u in &[0.0, 0.2, -0.35] {
            let c = sphere.curvature(u, 1.1);
            let e = Sphere::new(a).curvature(0.3, (u / a).asin());
            assert!((c.k1 - 1.0 / a).abs() < 1e-13 && (c.k2 - 1.0 / a).abs() < 1e-13, "{c:?}");
            assert!((c.gaussian - e.gaussian).abs() < 1e-12 && (c.mean - e.mean).abs() < 1e-13);
            check_surface(&sphere, u, 1.1, 1e-5, 1e-7);
        }

        // Torus with its axis along y: the outer half ρ = R + √(r² − y²) has the
        // torus's outward normal; the inner half ρ = R − √(r² − y²) has the opposite
        // one (away from the axis, into the tube), so its curvatures change sign.
        let (big, r) = (0.9, 0.3);
        let torus = Torus::new(big, r);
        let outer = SurfaceOfRevolution::new(move |y: f64| {
            let s = (r * r - y * y).sqrt();
            (big + s, -y / s, -r * r / (s * s * s))
        });
        let inner = SurfaceOfRevolution::new(move |y: f64| {
            let s = (r * r - y * y).sqrt();
            (big - s, y / s, r * r / (s * s * s))
        });
        for &u in &[0.0, 0.1, -0.25] {
            let phi = (u / r).asin(); // tube angle from the outer equator
            let e = torus.curvature(0.0, phi);
            let c = outer.curvature(u, 0.5);
            assert!((c.k1 - e.k1).abs() < 1e-13 && (c.k2 - e.k2).abs() < 1e-13, "{u}");
            assert!((c.gaussian - torus.gaussian_curvature(0.0, phi)).abs() < 1e-12);
            let e = torus.curvature(0.0, std::f64::consts::PI - phi);
            let c = inner.curvature(u, 0.5);
            assert!((c.k1 + e.k2).abs() < 1e-13 && (c.k2 + e.k1).abs() < 1e-13, "{u}");
            assert!((c.gaussian - e.gaussian).abs() < 1e-12 && (c.mean + e.mean).abs() < 1e-13);
            check_surface(&outer, u, 0.5, 1e-5, 1e-7);
            check_surface(&inner, u, 0.5, 1e-5, 1e-7);
        }
        // The equators: 1/r and 1/(R + r) outside; −1/r and 1/(R − r) inside (the
        // torus's 1/r and −1/(R − r) seen from the other side).
        let c = outer.curvature(0.0, 0.0);
        assert!((c.k1 - 1.0 / (big + r)).abs() < 1e-14 && (c.k2 - 1.0 / r).abs() < 1e-13);
        let c = inner.curvature(0.0, 0.0);
        assert!((c.k1 + 1.0 / r).abs() < 1e-13 && (c.k2 - 1.0 / (big - r)).abs() < 1e-13);
    }

    #[test]
    fn tabulated_profile() {
        // A spherical wheel crown sampled every 5 mm: the spline profile's exact
        // derivatives give the sphere's curvatures to the spline's accuracy.
        let a: f64 = 0.3;
        let y: Vec<f64> = (0..=40).map(|i| -0.1 + 0.005 * i as f64).collect();
        let rho: Vec<f64> = y.iter().map(|y| (a * a - y * y).sqrt()).collect();
        let slope = |y: f64| -y / (a * a - y * y).sqrt();
        let spline = CubicSpline::clamped(&y, &rho, slope(-0.1), slope(0.1)).unwrap();
        let crown = SurfaceOfRevolution::new(spline);
        // The meridian curvature −ρ″/(1 + ρ′²)^(3/2) errs by at most |s″ − ρ″| ≤
        // (3/8) h² max|ρ⁗| (Hall & Meyer 1976), ρ⁗ = −3a²(a² + 4y²)/ρ⁷ largest at
        // the ends; the parallel curvature depends on s and s′ only.
        let h: f64 = 0.005;
        let end = (a * a - 0.01f64).sqrt();
        let bound = 3.0 / 8.0 * h * h * 3.0 * a * a * (a * a + 0.04) / end.powi(7);
        for &u in &[0.0, 0.0125, -0.0437, 0.08] {
            let c = crown.curvature(u, 0.0);
            assert!((c.k1 - 1.0 / a).abs() < bound && (c.k2 - 1.0 / a).abs() < bound, "{c:?}");
            assert!((c.k1 - 1.0 / a).abs() > 1e-9, "the spline is not exact");
        }
        check_surface(&crown, 0.0123, 0.2, 1e-6, 1e-6);
    }
}
