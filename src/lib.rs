//! railfmu: railroad vehicle system dynamics, exported as FMI 2.0 co-simulation FMUs.
//!
//! One folder per concern: `constants` (physical constants), `math` (special functions), `geometry` (curves, surfaces,
//! splines), `profile` (wheel and rail profiles), `contact` (wheel/rail contact
//! geometry, contact tables and normal contact), `creep` (creep-force laws), `solver`
//! (time integration), `track` (track layout and preprocessor), `dynamics` (equations
//! of motion), `catenary` (ANCF catenary, pantograph and their contact), `models` (the
//! FMUs' declarations), `package` (building `.fmu` files), `cli` (the contact
//! preprocessor of the command line).

pub mod catenary;
pub mod cli;
pub mod constants;
pub mod contact;
pub mod creep;
pub mod dynamics;
pub mod geometry;
pub mod input_file;
pub mod math;
pub mod models;
pub mod multibody;
pub mod package;
pub mod profile;
pub mod solver;
pub mod track;

railfmu_fmi::export_fmi2!(models::Wheelset, models::PantographCatenary, models::RailVehicle);
