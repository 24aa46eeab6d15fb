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
pub use implicit::{Implicit, Method};
pub use lu::Lu;
pub use generalized_alpha::{GeneralizedAlpha, Motion, Update};
pub use step_cache::StepCache;
pub use newton::Statistics;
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
}
