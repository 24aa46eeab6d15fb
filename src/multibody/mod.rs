//! The multibody engine of the vehicle: rigid bodies in trajectory coordinates, the
//! force elements that join them, and the assembly of their equations of motion.

pub mod augmented;
pub mod body;
pub mod criteria;

pub use body::{Body, Coords, Motion, Role, Wrench};
pub mod element;
pub mod file;
pub mod joint;
pub mod modes;
pub mod report;
pub mod saddle;
pub mod setup;
pub mod single_wheelset;
pub mod statics;
pub mod vehicle;

pub use vehicle::{Coordinate, Equations, Evaluation, Inputs, Vehicle};
