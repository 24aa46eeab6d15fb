//! The overhead contact line (catenary) and the pantograph that runs under it.
//!
//! # The catenary
//! * [`ancf`]: the planar ANCF cable element (positions and position gradients,
//!   cubic Hermite, consistent mass, exact Green–Lagrange axial strain with initial
//!   stress, EI bending; Gerstmayr & Shabana 2006), generic over the dimension.
//! * [`mesh`]: contact wire and messenger of such elements, nodes at every dropper
//!   and support, tension-only droppers, clamps, steady arms, messenger supports,
//!   Rayleigh damping, from a [`design::CatenaryDesign`], which a line file
//!   ([`file`]) describes.
//! * [`statics`]: Newton on the nonlinear equilibrium with height constraints (sparse
//!   LU), and the form finding: dropper lengths, support preloads and wire pre-stress
//!   such that the contact wire passes through its design heights (pre-sag) at the
//!   droppers and both wires carry their design tensions.
//! * [`dynamics`]: [`dynamics::Catenary`], generalised-α
//!   ([`crate::solver::GeneralizedAlpha`]: Chung & Hulbert 1993 in the Arnold & Brüls
//!   2007 form) on a band Cholesky (`LDLᵀ`) factorised once; slack droppers
//!   and the moving contact (penalty or Lagrange multiplier, solved together with a
//!   pantograph's step compliance) by Sherman–Morrison–Woodbury corrections.
//! * [`sparse`]: the faer matrices (assembly, products, the static solve's LU);
//!   [`band`]: the band `LDLᵀ` factorisation of the integrator's matrix.
//!
//! ```no_run
//! use railfmu::catenary::design::Preset;
//! use railfmu::catenary::dynamics::{Catenary, ContactLoad, Options};
//! let mut design = Preset::En50318_2002.catenary();
//! design.element_length = 1.0;
//! let mut cat = Catenary::new(&design, Options { step: 2e-3, nonlinear: false, ..Options::default() }).unwrap();
//! let out = cat.step(&ContactLoad::Force { x: 100.0, force: 120.0 }).unwrap();
//! println!("force {} N, uplift {} m", out.force, cat.uplift_at(100.0).unwrap());
//! ```

pub mod ancf;
pub mod band;
pub mod design;
pub mod dynamics;
pub mod elasticity;
pub mod file;
pub mod mesh;
pub mod pantograph;
pub mod sparse;
pub mod statics;
pub mod statistics;
#[cfg(test)]
mod verification;
