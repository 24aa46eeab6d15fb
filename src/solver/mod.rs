//! Time integration of the models' equations of motion.

mod tr_bdf2;

pub use tr_bdf2::{Settings, Statistics, StepFailure, TrBdf2};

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
