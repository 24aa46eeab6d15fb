//! Differential geometry of curves and surfaces (Shabana Chapter 2), and the cubic
//! splines that carry tabulated profiles and track data.
//!
//! - **Space curves** ([`SpaceCurve`]): position and analytic derivatives r′, r″, r‴;
//!   from them the Serret–Frenet frame, curvature and torsion ([`Frenet`]). Curves,
//!   all parameterised by arc length: [`Line`], [`Circle`], [`Helix`] and the
//!   transition curve [`Clothoid`], whose position comes from the Fresnel integrals
//!   ([`fresnel()`]).
//! - **Surfaces** ([`Surface`]): from r and its first and second partial derivatives,
//!   the tangent plane, unit normal, first and second fundamental forms, the
//!   Weingarten map and the principal curvatures and directions, Gaussian and mean
//!   curvature ([`Curvature`]). Curvatures are positive where the surface bends away
//!   from its normal, so convex for an outward normal, as Hertz's theory counts them
//!   (see [`surface`] for the exact convention). Surfaces: [`Cylinder`], [`Sphere`],
//!   [`Torus`] and [`SurfaceOfRevolution`] of a radius [`Profile`] about the y axis
//!   (a wheel about its axle).
//! - **Splines** ([`CubicSpline`]): interpolating with natural or clamped ends
//!   ([`EndCondition`]), and Reinsch's smoothing spline ([`smoothing`]); value, first
//!   and second derivative anywhere, by bisection or, for sequential queries, in O(1)
//!   through a caller-held [`Cursor`].
//!
//! SI units throughout: lengths in m, angles in rad, curvatures in 1/m.

mod banded;
pub mod circle;
pub mod clothoid;
pub mod curve;
pub mod cylinder;
pub mod fresnel;
pub mod helix;
pub mod line;
pub mod revolution;
pub mod smoothing;
pub mod sphere;
pub mod spline;
pub mod surface;
pub mod torus;

pub use circle::Circle;
pub use clothoid::Clothoid;
pub use curve::{CurveDerivatives, Frenet, SpaceCurve};
pub use cylinder::Cylinder;
pub use fresnel::fresnel;
pub use helix::Helix;
pub use line::Line;
pub use revolution::{Profile, SurfaceOfRevolution};
pub use sphere::Sphere;
pub use spline::{CubicSpline, Cursor, EndCondition, SplineError};
pub use surface::{Curvature, FirstFundamentalForm, SecondFundamentalForm, Surface, SurfaceDerivatives, TangentPlane};
pub use torus::Torus;

/// Deterministic values in [−1, 1) for the tests (a linear congruential generator).
#[cfg(test)]
pub(crate) fn test_noise(seed: u64, n: usize) -> Vec<f64> {
    let mut state = seed;
    (0..n)
        .map(|_| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}
