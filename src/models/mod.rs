//! The FMUs: each file declares one model's variables and maps them onto the engine.

pub mod pantograph_catenary;
pub mod rail_vehicle;
pub mod wheelset;

pub use pantograph_catenary::PantographCatenary;
pub use rail_vehicle::RailVehicle;
pub use wheelset::Wheelset;

use railfmu_fmi::ModelInfo;

/// Every model this library exports, for packaging and documentation.
pub fn all() -> Vec<ModelInfo> {
    use railfmu_fmi::Model;
    vec![Wheelset::info(), PantographCatenary::info(), RailVehicle::info()]
}

/// A file parameter's path: absolute as given, else in the FMU's `resources/`.
fn resolve_resource(resources: &std::path::Path, name: &str) -> std::path::PathBuf {
    let path = std::path::Path::new(name);
    if path.is_absolute() {
        path.to_path_buf()
    } else {
        resources.join(path)
    }
}

/// How an integrator's advance over a communication step ends for the FMI layer: a
/// state the model rejected (a physical limit) ends the run, a numerical failure
/// may pass at a smaller communication step.
fn step_outcome(outcome: Result<(), crate::solver::StepFailure>, reached: f64) -> railfmu_fmi::StepOutcome {
    use crate::solver::StepFailure;
    match outcome {
        Ok(()) => railfmu_fmi::StepOutcome::Completed,
        Err(failure) => {
            let (reason, terminal) = match failure {
                StepFailure::Invalid { reason, .. } => (reason, true),
                StepFailure::NotFinite { .. } => ("the equations gave a non-finite result".into(), false),
                StepFailure::StepTooSmall { h, .. } => (format!("the integration step fell to {h:e} s"), false),
            };
            railfmu_fmi::StepOutcome::Discard { reached, reason, terminal }
        }
    }
}
