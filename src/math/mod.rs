//! Special functions.

pub mod brent;
pub mod elliptic;
pub mod simd;
