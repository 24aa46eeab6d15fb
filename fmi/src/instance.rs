//! One FMU instance: the FMI 2.0 co-simulation state machine around a [`Model`].
//! Everything here is safe Rust; `ffi.rs` turns C pointers into the slices used here.

use crate::description::ModelInfo;
use crate::logger::Logger;
use crate::model::{Context, Model, StepOutcome, Values};
use crate::state::{self, StateReader, StateWriter};
use crate::types::Status;
use crate::variable::{Causality, Value, Variability, Variable};
use std::any::Any;
use std::ffi::CString;

/// The states of FMI 2.0 §4.2.4 (co-simulation without asynchronous steps).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FsmState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl FsmState {
    fn name(self) -> &'static str {
        match self {
            FsmState::Instantiated => "Instantiated",
            FsmState::InitializationMode => "Initialization Mode",
            FsmState::StepComplete => "Step Complete",
            FsmState::StepFailed => "Step Failed",
            FsmState::Terminated => "Terminated",
            FsmState::Error => "Error",
        }
    }
    fn code(self) -> u32 {
        self as u32
    }
    fn from_code(c: u32) -> Option<Self> {
        use FsmState::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error].get(c as usize).copied()
    }
}

use FsmState as S;

/// An FMI call, for checking it against the state machine.
#[derive(Clone, Copy, Debug)]
pub enum Call {
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Get,
    Set,
    GetFMUstate,
    SetFMUstate,
    DoStep,
    GetStatus,
}

impl Call {
    fn name(self) -> &'static str {
        match self {
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Get => "fmi2Get*",
            Call::Set => "fmi2Set*",
            Call::GetFMUstate => "fmi2GetFMUstate/fmi2SerializeFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate/fmi2DeSerializeFMUstate",
            Call::DoStep => "fmi2DoStep",
            Call::GetStatus => "fmi2Get*Status",
        }
    }
    fn allowed(self, s: FsmState) -> bool {
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => s == S::Instantiated,
            Call::ExitInitializationMode => s == S::InitializationMode,
            Call::Terminate => matches!(s, S::StepComplete | S::StepFailed),
            Call::Get => !matches!(s, S::Instantiated),
            Call::Set => matches!(s, S::Instantiated | S::InitializationMode | S::StepComplete),
            Call::GetFMUstate | Call::SetFMUstate => true,
            Call::DoStep => s == S::StepComplete,
            Call::GetStatus => matches!(s, S::StepComplete | S::StepFailed | S::Terminated),
        }
    }
}

/// `fmi2StatusKind` values that the getters answer.
#[derive(Clone, Copy, Debug)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

/// Result of an FMI call that fails: the status and a message for the log.
pub type Fail = (Status, String);

/// An FMU state kept in memory by `fmi2GetFMUstate`.
pub struct Snapshot {
    pub guid: String,
    pub data: Box<dyn Any + Send>,
}

#[derive(Clone)]
struct Core<M: Model> {
    state: FsmState,
    model: M,
    values: Values,
    time: f64,
    last_successful_time: f64,
    terminated: bool,
    /// Why the last step was discarded: repeated in the error of every call that the
    /// Step Failed state then refuses, since the Discard itself is logged under
    /// `logStatusDiscard`, which is off by default. Not serialized.
    discard: Option<String>,
    outputs_valid: bool,
    ctx: Context,
}

/// The type-erased instance the C layer holds.
pub trait Component: Send {
    fn logger(&self) -> &Logger;
    fn logger_mut(&mut self) -> &mut Logger;
    fn instance_name(&self) -> &str;
    /// Marks the instance as broken (after a caught panic).
    fn enter_error(&mut self);
    fn check(&mut self, call: Call) -> Result<(), Fail>;
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), Fail>;
    fn enter_initialization_mode(&mut self) -> Result<(), Fail>;
    /// `fmi2Warning` where the model has warnings (each logged).
    fn exit_initialization_mode(&mut self) -> Result<Status, Fail>;
    fn terminate(&mut self) -> Result<(), Fail>;
    fn reset(&mut self) -> Result<(), Fail>;
    /// Hands the value of each reference to `out` (no allocation on this hot path).
    fn get(&mut self, vrs: &[u32], out: &mut dyn FnMut(usize, &Value) -> Result<(), Fail>) -> Result<(), Fail>;
    /// Sets `value(i)` for each `vrs[i]`: all are checked before any is stored.
    fn set(&mut self, vrs: &[u32], value: &dyn Fn(usize) -> Result<Value, String>) -> Result<(), Fail>;
    fn string_cache(&mut self) -> &mut Vec<CString>;
    fn do_step(&mut self, t: f64, h: f64) -> Result<Status, Fail>;
    fn get_state(&mut self) -> Result<Snapshot, Fail>;
    fn set_state(&mut self, s: &Snapshot) -> Result<(), Fail>;
    fn serialize(&mut self, s: &Snapshot) -> Result<Vec<u8>, Fail>;
    fn deserialize(&mut self, bytes: &[u8]) -> Result<Snapshot, Fail>;
    fn real_status(&mut self, kind: StatusKind) -> Result<f64, Fail>;
    fn boolean_status(&mut self, kind: StatusKind) -> Result<bool, Fail>;
}

pub struct Instance<M: Model> {
    info: ModelInfo,
    guid: String,
    name: String,
    logger: Logger,
    core: Core<M>,
    strings: Vec<CString>,
}

fn err(msg: impl Into<String>) -> Fail {
    (Status::Error, msg.into())
}

impl<M: Model> Instance<M> {
    pub fn new(info: ModelInfo, guid: String, name: &str, logger: Logger, ctx: Context) -> Self {
        let values = Values::from_start(&info.variables);
        Instance {
            info,
            guid,
            name: name.to_owned(),
            logger,
            core: Core {
                state: S::Instantiated,
                model: M::new(),
                values,
                time: ctx.start_time,
                last_successful_time: ctx.start_time,
                terminated: false,
                discard: None,
                outputs_valid: false,
                ctx,
            },
            strings: Vec::new(),
        }
    }

    fn variable(&self, vr: u32) -> Result<&Variable, Fail> {
        self.info.variables.get(vr as usize).ok_or_else(|| err(format!("value reference {vr} does not exist in model {}", self.info.identifier)))
    }

    /// Brings outputs and calculated parameters up to date before a get.
    fn refresh(&mut self) -> Result<(), Fail> {
        if self.core.outputs_valid {
            return Ok(());
        }
        let c = &mut self.core;
        if c.state == S::InitializationMode {
            c.model.initialize(&c.ctx, &mut c.values).map_err(|e| err(format!("initialization failed: {e}")))?;
        }
        c.model.update_outputs(&mut c.values);
        c.outputs_valid = true;
        Ok(())
    }

    fn snapshot_core<'s>(&self, s: &'s Snapshot) -> Result<&'s Core<M>, Fail> {
        if s.guid != self.guid {
            return Err(err(format!("FMU state of model {} cannot be used by model {}", s.guid, self.guid)));
        }
        s.data.downcast_ref::<Core<M>>().ok_or_else(|| err("FMU state is of another model type"))
    }

    fn write_payload(c: &Core<M>) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.u32(c.state.code());
        w.bool(c.ctx.tolerance.is_some());
        w.f64(c.ctx.tolerance.unwrap_or(0.0));
        w.f64(c.ctx.start_time);
        w.bool(c.ctx.stop_time.is_some());
        w.f64(c.ctx.stop_time.unwrap_or(0.0));
        w.f64(c.time);
        w.f64(c.last_successful_time);
        w.bool(c.terminated);
        w.u64(c.values.len() as u64);
        for v in c.values.as_slice() {
            match v {
                Value::Real(x) => w.f64(*x),
                Value::Integer(x) => w.i32(*x),
                Value::Boolean(x) => w.bool(*x),
                Value::String(x) => w.str(x),
            }
        }
        let mut m = StateWriter::new();
        c.model.write_state(&mut m);
        w.bytes(&m.into_inner());
        w.into_inner()
    }

    fn read_payload(&self, payload: &[u8]) -> Result<Core<M>, String> {
        let mut r = StateReader::new(payload);
        let state = FsmState::from_code(r.u32()?).ok_or("FMU state holds an unknown instance state")?;
        let mut ctx = self.core.ctx.clone();
        let has_tol = r.bool()?;
        let tol = r.f64()?;
        ctx.tolerance = has_tol.then_some(tol);
        ctx.start_time = r.f64()?;
        let has_stop = r.bool()?;
        let stop = r.f64()?;
        ctx.stop_time = has_stop.then_some(stop);
        let time = r.f64()?;
        let last_successful_time = r.f64()?;
        let terminated = r.bool()?;
        let n = r.u64()? as usize;
        if n != self.info.variables.len() {
            return Err(format!("FMU state holds {n} variables where the model has {}", self.info.variables.len()));
        }
        let mut values = Values::from_start(&self.info.variables);
        for (i, var) in self.info.variables.iter().enumerate() {
            let v = match &var.start {
                Value::Real(_) => Value::Real(r.f64()?),
                Value::Integer(_) => Value::Integer(r.i32()?),
                Value::Boolean(_) => Value::Boolean(r.bool()?),
                Value::String(_) => Value::String(r.string()?),
            };
            // A restored value passes the checks of fmi2Set*: a crafted state must not
            // bring in what fmi2SetReal refuses (NaN, out of range).
            if matches!(var.causality, Causality::Parameter | Causality::Input) {
                var.check(&v).map_err(|e| format!("FMU state: {e}"))?;
            }
            values.put(i as u32, v);
        }
        if !(time.is_finite() && last_successful_time.is_finite() && ctx.start_time.is_finite()) {
            return Err("FMU state: its time is not finite".into());
        }
        if ctx.tolerance.is_some_and(|t| !(t > 0.0 && t < 1.0)) || ctx.stop_time.is_some_and(|s| !(s >= ctx.start_time)) {
            return Err("FMU state: its tolerance or stop time is not valid".into());
        }
        let mut model = M::new();
        let mut mr = StateReader::new(r.bytes()?);
        model.read_state(&mut mr, &ctx, &values)?;
        mr.finish()?;
        r.finish()?;
        Ok(Core { state, model, values, time, last_successful_time, terminated, discard: None, outputs_valid: false, ctx })
    }
}

impl<M: Model> Component for Instance<M> {
    fn logger(&self) -> &Logger {
        &self.logger
    }
    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.logger
    }
    fn instance_name(&self) -> &str {
        &self.name
    }
    fn enter_error(&mut self) {
        self.core.state = S::Error;
    }

    fn check(&mut self, call: Call) -> Result<(), Fail> {
        let caps = self.info.capabilities;
        if matches!(call, Call::GetFMUstate | Call::SetFMUstate) && !caps.get_set_state {
            return Err(err(format!("{}: model {} declares canGetAndSetFMUstate = false", call.name(), self.info.identifier)));
        }
        if call.allowed(self.core.state) {
            return Ok(());
        }
        let mut msg = format!("{} is not allowed in state {}", call.name(), self.core.state.name());
        if let (S::StepFailed | S::Terminated, Some(why)) = (self.core.state, &self.core.discard) {
            msg += &format!(": the {why}");
            msg += if self.core.terminated {
                "; the model cannot continue (fmi2Terminated is true)"
            } else {
                "; restore an FMU state from before the step, or reset, to continue"
            };
        }
        Err(err(msg))
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), Fail> {
        if !start.is_finite() {
            return Err(err(format!("start time {start} is not finite")));
        }
        if let Some(tol) = tolerance {
            if !(tol > 0.0 && tol < 1.0) {
                return Err(err(format!("tolerance {tol} must lie in (0, 1)")));
            }
        }
        if let Some(stop) = stop {
            if !(stop >= start) {
                return Err(err(format!("stop time {stop} lies before start time {start}")));
            }
        }
        let c = &mut self.core;
        c.ctx.tolerance = tolerance;
        c.ctx.start_time = start;
        c.ctx.stop_time = stop;
        c.time = start;
        c.last_successful_time = start;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), Fail> {
        self.core.state = S::InitializationMode;
        self.core.outputs_valid = false;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<Status, Fail> {
        let c = &mut self.core;
        c.model.initialize(&c.ctx, &mut c.values).map_err(|e| err(format!("initialization failed: {e}")))?;
        c.model.update_outputs(&mut c.values);
        c.outputs_valid = true;
        c.state = S::StepComplete;
        self.logger.event(&format!("initialized at t = {}", c.time));
        let warnings = c.model.warnings();
        for w in &warnings {
            self.logger.status(Status::Warning, &format!("fmi2ExitInitializationMode: {w}"));
        }
        Ok(if warnings.is_empty() { Status::Ok } else { Status::Warning })
    }

    fn terminate(&mut self) -> Result<(), Fail> {
        self.core.state = S::Terminated;
        self.logger.event(&format!("terminated at t = {}", self.core.time));
        Ok(())
    }

    fn reset(&mut self) -> Result<(), Fail> {
        let ctx = Context { tolerance: None, start_time: 0.0, stop_time: None, ..self.core.ctx.clone() };
        self.core = Core {
            state: S::Instantiated,
            model: M::new(),
            values: Values::from_start(&self.info.variables),
            time: 0.0,
            last_successful_time: 0.0,
            terminated: false,
            discard: None,
            outputs_valid: false,
            ctx,
        };
        self.logger.event("reset to the instantiated state with start values");
        Ok(())
    }

    fn get(&mut self, vrs: &[u32], out: &mut dyn FnMut(usize, &Value) -> Result<(), Fail>) -> Result<(), Fail> {
        for &vr in vrs {
            self.variable(vr)?;
        }
        self.refresh()?;
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, self.core.values.get(vr).expect("checked"))?;
        }
        Ok(())
    }

    fn set(&mut self, vrs: &[u32], value: &dyn Fn(usize) -> Result<Value, String>) -> Result<(), Fail> {
        let state = self.core.state;
        for (i, &vr) in vrs.iter().enumerate() {
            let value = value(i).map_err(err)?;
            let v = self.variable(vr)?;
            let settable = match state {
                S::Instantiated | S::InitializationMode => matches!(v.causality, Causality::Parameter | Causality::Input),
                S::StepComplete => v.causality == Causality::Input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable),
                _ => false,
            };
            if !settable {
                return Err(err(format!("variable '{}' ({:?}, {:?}) cannot be set in state {}", v.name, v.causality, v.variability, state.name())));
            }
            v.check(&value).map_err(err)?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.core.values.put(vr, value(i).map_err(err)?);
        }
        self.core.outputs_valid = false;
        Ok(())
    }

    fn string_cache(&mut self) -> &mut Vec<CString> {
        &mut self.strings
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Status, Fail> {
        let c = &mut self.core;
        if !t.is_finite() || !h.is_finite() {
            return Err(err(format!("communication point {t} or step size {h} is not finite")));
        }
        if h < 0.0 {
            return Err(err(format!("communication step size {h} s is negative")));
        }
        let eps = 1e-9 * t.abs().max(1.0);
        if (t - c.time).abs() > eps {
            return Err(err(format!("communication point t = {t} s does not match the FMU's time {} s", c.time)));
        }
        if let Some(stop) = c.ctx.stop_time {
            if t + h > stop + eps {
                return Err(err(format!("step to {} s goes beyond the stop time {stop} s", t + h)));
            }
        }
        if h == 0.0 {
            return Ok(Status::Ok);
        }
        match c.model.do_step(&c.ctx, &c.values, t, h) {
            StepOutcome::Completed => {
                c.time = t + h;
                c.last_successful_time = c.time;
                c.outputs_valid = false;
                Ok(Status::Ok)
            }
            StepOutcome::Discard { reached, reason, terminal } => {
                c.time = reached;
                c.last_successful_time = reached;
                c.terminated = terminal;
                c.outputs_valid = false;
                c.state = S::StepFailed;
                let why = format!("step from t = {t} s was discarded at t = {reached} s: {reason}");
                c.discard = Some(why.clone());
                Err((Status::Discard, why))
            }
        }
    }

    fn get_state(&mut self) -> Result<Snapshot, Fail> {
        Ok(Snapshot { guid: self.guid.clone(), data: Box::new(self.core.clone()) })
    }

    fn set_state(&mut self, s: &Snapshot) -> Result<(), Fail> {
        self.core = self.snapshot_core(s)?.clone();
        self.logger.event(&format!("FMU state restored at t = {}", self.core.time));
        Ok(())
    }

    fn serialize(&mut self, s: &Snapshot) -> Result<Vec<u8>, Fail> {
        let core = self.snapshot_core(s)?;
        Ok(state::seal(&self.guid, &Self::write_payload(core)))
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<Snapshot, Fail> {
        let payload = state::open(&self.guid, bytes).map_err(err)?;
        let core = self.read_payload(payload).map_err(err)?;
        Ok(Snapshot { guid: self.guid.clone(), data: Box::new(core) })
    }

    fn real_status(&mut self, kind: StatusKind) -> Result<f64, Fail> {
        match kind {
            StatusKind::LastSuccessfulTime => Ok(self.core.last_successful_time),
            _ => Err((Status::Discard, format!("fmi2GetRealStatus does not answer {kind:?}"))),
        }
    }

    fn boolean_status(&mut self, kind: StatusKind) -> Result<bool, Fail> {
        match kind {
            StatusKind::Terminated => Ok(self.core.terminated),
            _ => Err((Status::Discard, format!("fmi2GetBooleanStatus does not answer {kind:?}"))),
        }
    }
}
