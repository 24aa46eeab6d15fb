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

/// Bounds the work of one `fmi2DoStep`: a communication step `h` that needs more
/// than `max_steps` internal steps of at most `step` (the parameter `step_name`) is
/// discarded before any work, at `t`, with the longest step that would be taken, so
/// that `fmi2DoStep(0, 1e9)` returns at once instead of running for days.
fn exceeds_step_budget(t: f64, h: f64, step: f64, step_name: &str, max_steps: f64) -> Option<railfmu_fmi::StepOutcome> {
    (h / step > max_steps).then(|| railfmu_fmi::StepOutcome::Discard {
        reached: t,
        reason: format!(
            "the communication step {h} s needs more than {max_steps:e} internal steps of at most {step_name} = {step} s, the most one fmi2DoStep takes: use communication steps of at most {} s",
            max_steps * step
        ),
        terminal: false,
    })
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
