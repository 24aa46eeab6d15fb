//! Time integration of the models' equations of motion: TR-BDF2 or BDF2 for
//! first-order systems (the wheelset and the vehicle) and generalised-α for second-order
//! structural systems (the catenary and the pantograph), each keeping its own memory
//! behind private fields and serialising it for the FMU state; and the cache of what
//! a fixed-step integrator derives from its step size.

mod bdf2;
mod generalized_alpha;
mod implicit;
mod lu;
mod newton;
mod step_cache;
mod tr_bdf2;

pub use bdf2::Bdf2;
pub use generalized_alpha::{GeneralizedAlpha, Motion, Update};
pub use implicit::{Implicit, Method};
pub use lu::{Lu, SmallLu};
pub use newton::Statistics;
pub use step_cache::StepCache;
pub use tr_bdf2::{Settings, StepFailure, TrBdf2};

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};

/// A first-order system ẋ = f(x) of dimension `D`, with its inputs held constant over
/// a step.
pub trait OdeSystem<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    fn rhs(&self, x: &OVector<f64, D>) -> OVector<f64, D>;

    /// Some(n) when the state is x = (p, v, s) with n positions p whose rates are
    /// exactly the next n components, ṗ = v, and trailing components s whose rates
    /// do not depend on x: the integrators then solve their Newton systems for the
    /// velocities alone.
    fn second_order(&self) -> Option<usize> {
        None
    }
}

/// Problems with known solutions for the integrators' tests.
#[cfg(test)]
mod test_systems {
    use super::OdeSystem;
    use nalgebra::{Const, Vector2};

    /// Prothero–Robinson: x' = λ(x − sin t) + cos t, solution sin t for x(0) = 0; the
    /// second component carries time, so the system is autonomous.
    pub struct Stiff {
        pub lambda: f64,
    }
    impl OdeSystem<Const<2>> for Stiff {
        fn rhs(&self, x: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(self.lambda * (x[0] - x[1].sin()) + x[1].cos(), 1.0)
        }
    }

    /// The harmonic oscillator x'' = −x.
    pub struct Oscillator;
    impl OdeSystem<Const<2>> for Oscillator {
        fn rhs(&self, x: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(x[1], -x[0])
        }
    }
}
