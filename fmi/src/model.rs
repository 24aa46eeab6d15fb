//! What a model supplies to the FMI layer. The model knows nothing of the C API,
//! of the state machine or of logging: it declares its variables and supplies its
//! equations (the Reference-FMU split).

use crate::description::ModelInfo;
use crate::state::{StateReader, StateWriter};
use crate::variable::{Value, Variable};
use std::path::PathBuf;

/// The values of all variables, indexed by value reference.
#[derive(Clone, Debug)]
pub struct Values {
    values: Vec<Value>,
}

impl Values {
    pub fn from_start(variables: &[Variable]) -> Self {
        Values { values: variables.iter().map(|v| v.start.clone()).collect() }
    }
    pub fn len(&self) -> usize {
        self.values.len()
    }
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
    pub fn get(&self, vr: u32) -> Option<&Value> {
        self.values.get(vr as usize)
    }
    /// Stores a value; the caller has checked the type and range.
    pub fn put(&mut self, vr: u32, value: Value) {
        self.values[vr as usize] = value;
    }
    pub fn real(&self, vr: impl Into<u32>) -> f64 {
        match &self.values[vr.into() as usize] {
            Value::Real(x) => *x,
            other => panic!("value reference is not a Real: {other:?}"),
        }
    }
    pub fn boolean(&self, vr: impl Into<u32>) -> bool {
        match &self.values[vr.into() as usize] {
            Value::Boolean(x) => *x,
            other => panic!("value reference is not a Boolean: {other:?}"),
        }
    }
    pub fn integer(&self, vr: impl Into<u32>) -> i32 {
        match &self.values[vr.into() as usize] {
            Value::Integer(x) => *x,
            other => panic!("value reference is not an Integer: {other:?}"),
        }
    }
    pub fn string(&self, vr: impl Into<u32>) -> &str {
        match &self.values[vr.into() as usize] {
            Value::String(x) => x,
            other => panic!("value reference is not a String: {other:?}"),
        }
    }
    pub fn set_real(&mut self, vr: impl Into<u32>, x: f64) {
        self.values[vr.into() as usize] = Value::Real(x);
    }
    pub fn as_slice(&self) -> &[Value] {
        &self.values
    }
}

/// The experiment and the environment an instance runs in.
#[derive(Clone, Debug)]
pub struct Context {
    /// The FMU's `resources/` folder (already checked to exist).
    pub resources: PathBuf,
    /// Relative tolerance from `fmi2SetupExperiment`, if the master defined one.
    pub tolerance: Option<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
}

/// How a communication step ended.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    /// Reached `t + h`.
    Completed,
    /// The step could not be completed: the model stopped at `reached` (the last valid
    /// time, state kept there) for the reason given. `terminal` says that the model
    /// cannot go on at all (a physical limit), as opposed to a numerical failure
    /// that a smaller communication step might avoid.
    Discard { reached: f64, reason: String, terminal: bool },
}

/// A model that the FMI layer can export.
pub trait Model: Clone + Send + 'static {
    /// The static declaration: identifier, variables, documentation.
    fn info() -> ModelInfo;

    /// A model in its start configuration (before any parameter is read).
    fn new() -> Self;

    /// Reads parameters and inputs and computes the initial state and the calculated
    /// parameters. Called in Initialization Mode whenever an initial unknown is
    /// requested and at `fmi2ExitInitializationMode`; it must be repeatable.
    fn initialize(&mut self, ctx: &Context, values: &mut Values) -> Result<(), String>;

    /// What the user should know about the last [`Model::initialize`] although the
    /// model runs (an experiment that outlasts the model's validity, for example):
    /// `fmi2ExitInitializationMode` logs each message with status `fmi2Warning` and
    /// returns `fmi2Warning`. None by default.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }

    /// Advances the model from `t` to `t + h` with the inputs held in `values`.
    fn do_step(&mut self, ctx: &Context, values: &Values, t: f64, h: f64) -> StepOutcome;

    /// Writes the outputs for the current state and inputs into `values`.
    fn update_outputs(&self, values: &mut Values);

    /// Writes the model's internal state (not the variables: the layer saves those).
    fn write_state(&self, w: &mut StateWriter);

    /// Restores what `write_state` wrote; `values` are the variables restored with it.
    fn read_state(&mut self, r: &mut StateReader, ctx: &Context, values: &Values) -> Result<(), String>;
}
