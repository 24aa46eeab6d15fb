//! The C ABI of FMI 2.0 co-simulation. Every function checks its pointers, catches
//! panics and answers with a status; the `export_fmi2!` macro gives them their names.

use crate::description::ModelInfo;
use crate::instance::{Call, Component, Instance, Snapshot, StatusKind};
use crate::logger::Logger;
use crate::model::{Context, Model};
use crate::types::*;
use crate::uri::file_uri_to_path;
use crate::variable::Value;
use std::ffi::{c_char, c_int, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What a binary knows how to instantiate: one entry per model it exports.
pub struct Factory {
    pub info: fn() -> ModelInfo,
    pub create: fn(info: ModelInfo, guid: String, name: &str, logger: Logger, ctx: Context) -> Box<dyn Component>,
}

impl Factory {
    pub fn of<M: Model>() -> Factory {
        Factory { info: M::info, create: |info, guid, name, logger, ctx| Box::new(Instance::<M>::new(info, guid, name, logger, ctx)) }
    }
}

type Handle = Box<dyn Component>;

thread_local! {
    /// How many FMI calls this thread is inside (a host may call one FMU from the
    /// logger callback of another).
    static IN_FMU_CALL: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// Runs `f` catching a panic, without the panic's message on the host's stderr: it
/// reaches the host through the FMI logger only (see `with`). The panic hook is
/// process-wide, so it is set once and stays silent only for panics on a thread
/// that is inside an FMI call; any other panic goes to the hook it replaced (the
/// host's, if it is a Rust program). It holds no state of its own: instances and
/// threads share nothing through it.
pub fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_FMU_CALL.with(|d| d.get()) == 0 {
                previous(info);
            }
        }));
    });
    IN_FMU_CALL.with(|d| d.set(d.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_FMU_CALL.with(|d| d.set(d.get() - 1));
    r
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".into()
    }
}

/// Runs `f` on the instance behind `c`: NULL is an error, a failure is logged, a
/// panic becomes fmi2Error and leaves the instance in the Error state.
unsafe fn with<F>(c: Fmi2Component, function: &str, f: F) -> c_int
where
    F: FnOnce(&mut dyn Component) -> Result<Status, (Status, String)>,
{
    if c.is_null() {
        return Status::Error as c_int;
    }
    // SAFETY: a non-NULL component is a pointer returned by fmi2Instantiate.
    let handle: &mut Handle = &mut *(c as *mut Handle);
    let inst: &mut dyn Component = handle.as_mut();
    inst.logger().trace(|| function.to_string());
    let result = guarded(|| f(&mut *inst));
    match result {
        Ok(Ok(status)) => status as c_int,
        Ok(Err((status, msg))) => {
            let _ = guarded(|| inst.logger().status(status, &format!("{function}: {msg}")));
            if status >= Status::Error {
                inst.enter_error();
            }
            status as c_int
        }
        Err(p) => {
            let msg = panic_message(p.as_ref());
            inst.enter_error();
            let _ = guarded(|| inst.logger().status(Status::Error, &format!("{function}: internal error: {msg}")));
            Status::Error as c_int
        }
    }
}

fn error(msg: impl Into<String>) -> (Status, String) {
    (Status::Error, msg.into())
}

unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], (Status, String)> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(error(format!("{what} is NULL for {n} values")))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], (Status, String)> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(error(format!("{what} is NULL for {n} values")))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: NULL on any problem, with the reason logged when a logger was given.
///
/// # Safety
/// Pointers as in the FMI 2.0 standard.
#[allow(clippy::too_many_arguments)] // fmi2Instantiate's own arguments
pub unsafe fn instantiate(
    registry: &[Factory],
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let r = guarded(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let f = &*functions;
        let name = c_str(instance_name).unwrap_or("");
        let logger = Logger::new(f.logger, f.component_environment, if name.is_empty() { "?" } else { name }, logging_on != 0);
        let fail = |msg: String| {
            logger.status(Status::Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return fail("the instance name is NULL or empty".into());
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(format!("fmuType {fmu_type} is not supported: this FMU implements co-simulation (fmi2CoSimulation = 1) only"));
        }
        let Some(guid) = c_str(guid).filter(|g| !g.is_empty()) else {
            return fail("the GUID is NULL or empty".into());
        };
        let mut found = None;
        let mut known = Vec::new();
        for factory in registry {
            let info = (factory.info)();
            let g = crate::xml::guid(&info);
            if g == guid {
                found = Some((factory, info, g));
                break;
            }
            known.push(format!("{} {}", info.identifier, g));
        }
        let Some((factory, info, g)) = found else {
            return fail(format!(
                "GUID {guid} does not match this binary's models ({}): the modelDescription.xml and the binary are from different builds",
                known.join(", ")
            ));
        };
        let Some(location) = c_str(resource_location).filter(|l| !l.is_empty()) else {
            return fail("the resource location is NULL or empty (expected a file: URI of the FMU's resources folder)".into());
        };
        let path = match file_uri_to_path(location) {
            Ok(p) => p,
            Err(e) => return fail(e),
        };
        if !path.is_dir() {
            return fail(format!("the resources folder {} (from '{location}') does not exist", path.display()));
        }
        let ctx = Context { resources: path, tolerance: None, start_time: 0.0, stop_time: None };
        logger.event(&format!("instantiated {} ({})", info.identifier, g));
        let handle: Handle = (factory.create)(info, g, name, logger, ctx);
        Box::into_raw(Box::new(handle)) as Fmi2Component
    });
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or a pointer returned by `instantiate`, not freed before.
pub unsafe fn free_instance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = guarded(|| drop(Box::from_raw(c as *mut Handle)));
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn set_debug_logging(c: Fmi2Component, on: Fmi2Boolean, n: usize, categories: *const Fmi2String) -> c_int {
    with(c, "fmi2SetDebugLogging", |inst| {
        let cats = slice(categories, n, "the category array")?;
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            names.push(c_str(p).ok_or_else(|| error("a log category is NULL or not UTF-8"))?.to_owned());
        }
        inst.logger_mut().set_debug_logging(on != 0, &names).map_err(error)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn setup_experiment(c: Fmi2Component, tol_defined: Fmi2Boolean, tol: f64, start: f64, stop_defined: Fmi2Boolean, stop: f64) -> c_int {
    with(c, "fmi2SetupExperiment", |inst| {
        inst.check(Call::SetupExperiment)?;
        inst.setup_experiment((tol_defined != 0).then_some(tol), start, (stop_defined != 0).then_some(stop))?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn simple(c: Fmi2Component, call: Call) -> c_int {
    let name = match call {
        Call::EnterInitializationMode => "fmi2EnterInitializationMode",
        Call::ExitInitializationMode => "fmi2ExitInitializationMode",
        _ => "fmi2Terminate",
    };
    with(c, name, |inst| {
        inst.check(call)?;
        match call {
            Call::EnterInitializationMode => inst.enter_initialization_mode()?,
            Call::ExitInitializationMode => return inst.exit_initialization_mode(),
            _ => inst.terminate()?,
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn reset(c: Fmi2Component) -> c_int {
    with(c, "fmi2Reset", |inst| {
        inst.reset()?;
        Ok(Status::Ok)
    })
}

/// Reads values of one base type.
///
/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn get<T>(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, out: *mut T, convert: impl Fn(&Value) -> Option<T>) -> c_int {
    with(c, "fmi2Get", |inst| {
        inst.check(Call::Get)?;
        let vrs = slice(vr, n, "the value-reference array")?;
        let out = slice_mut(out, n, "the value array")?;
        inst.get(vrs, &mut |i, v| {
            out[i] = convert(v).ok_or_else(|| error(format!("value reference {} is not of the requested type", vrs[i])))?;
            Ok(())
        })?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn get_string(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, out: *mut Fmi2String) -> c_int {
    with(c, "fmi2GetString", |inst| {
        inst.check(Call::Get)?;
        let vrs = slice(vr, n, "the value-reference array")?;
        let out = slice_mut(out, n, "the value array")?;
        let mut strings = Vec::with_capacity(n);
        inst.get(vrs, &mut |i, v| match v {
            Value::String(s) => {
                strings.push(CString::new(s.replace('\0', "")).expect("NULs removed"));
                Ok(())
            }
            _ => Err(error(format!("value reference {} is not a String", vrs[i]))),
        })?;
        // The pointers stay valid until the next fmi2GetString on this instance.
        let cache = inst.string_cache();
        *cache = strings;
        for (slot, s) in out.iter_mut().zip(cache.iter()) {
            *slot = s.as_ptr();
        }
        Ok(Status::Ok)
    })
}

/// Writes values of one base type.
///
/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn set<T: Copy>(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, values: *const T, convert: impl Fn(T) -> Result<Value, String>) -> c_int {
    with(c, "fmi2Set", |inst| {
        inst.check(Call::Set)?;
        let vrs = slice(vr, n, "the value-reference array")?;
        let vals = slice(values, n, "the value array")?;
        inst.set(vrs, &|i| convert(vals[i]))?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn string_value(p: Fmi2String) -> Result<Value, String> {
    c_str(p).map(|s| Value::String(s.to_owned())).ok_or_else(|| "a String value is NULL or not UTF-8".to_string())
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn do_step(c: Fmi2Component, t: f64, h: f64) -> c_int {
    with(c, "fmi2DoStep", |inst| {
        inst.check(Call::DoStep)?;
        inst.do_step(t, h)
    })
}

const SNAPSHOT_MAGIC: u64 = 0x5241_494C_464D_5553; // "RAILFMUS"

#[repr(C)]
struct SnapshotBox {
    magic: u64,
    snapshot: Snapshot,
}

unsafe fn snapshot<'a>(s: Fmi2FMUstate) -> Result<&'a Snapshot, (Status, String)> {
    if s.is_null() {
        return Err(error("the FMU state is NULL"));
    }
    let b = &*(s as *const SnapshotBox);
    if b.magic != SNAPSHOT_MAGIC {
        return Err(error("the FMU state pointer does not point to a railfmu FMU state"));
    }
    Ok(&b.snapshot)
}

unsafe fn store_snapshot(slot: *mut Fmi2FMUstate, snap: Snapshot) {
    if !(*slot).is_null() {
        free_snapshot(*slot);
    }
    *slot = Box::into_raw(Box::new(SnapshotBox { magic: SNAPSHOT_MAGIC, snapshot: snap })) as Fmi2FMUstate;
}

unsafe fn free_snapshot(s: Fmi2FMUstate) {
    let mut b = Box::from_raw(s as *mut SnapshotBox);
    b.magic = 0;
    drop(b);
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn get_fmu_state(c: Fmi2Component, state: *mut Fmi2FMUstate) -> c_int {
    with(c, "fmi2GetFMUstate", |inst| {
        inst.check(Call::GetFMUstate)?;
        if state.is_null() {
            return Err(error("the FMUstate pointer is NULL"));
        }
        if !(*state).is_null() {
            snapshot(*state)?;
        }
        let snap = inst.get_state()?;
        store_snapshot(state, snap);
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn set_fmu_state(c: Fmi2Component, state: Fmi2FMUstate) -> c_int {
    with(c, "fmi2SetFMUstate", |inst| {
        inst.check(Call::SetFMUstate)?;
        let snap = snapshot(state)?;
        inst.set_state(snap)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn free_fmu_state(c: Fmi2Component, state: *mut Fmi2FMUstate) -> c_int {
    with(c, "fmi2FreeFMUstate", |_inst| {
        if state.is_null() || (*state).is_null() {
            return Ok(Status::Ok);
        }
        snapshot(*state)?;
        free_snapshot(*state);
        *state = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn serialized_size(c: Fmi2Component, state: Fmi2FMUstate, size: *mut usize) -> c_int {
    with(c, "fmi2SerializedFMUstateSize", |inst| {
        inst.check(Call::GetFMUstate)?;
        if size.is_null() {
            return Err(error("the size pointer is NULL"));
        }
        *size = inst.serialize(snapshot(state)?)?.len();
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn serialize(c: Fmi2Component, state: Fmi2FMUstate, bytes: *mut Fmi2Byte, size: usize) -> c_int {
    with(c, "fmi2SerializeFMUstate", |inst| {
        inst.check(Call::GetFMUstate)?;
        let data = inst.serialize(snapshot(state)?)?;
        if data.len() != size {
            return Err(error(format!("the buffer holds {size} bytes; the state needs {} (ask fmi2SerializedFMUstateSize)", data.len())));
        }
        let out = slice_mut(bytes as *mut u8, size, "the byte buffer")?;
        out.copy_from_slice(&data);
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn deserialize(c: Fmi2Component, bytes: *const Fmi2Byte, size: usize, state: *mut Fmi2FMUstate) -> c_int {
    with(c, "fmi2DeSerializeFMUstate", |inst| {
        inst.check(Call::SetFMUstate)?;
        if state.is_null() {
            return Err(error("the FMUstate pointer is NULL"));
        }
        if !(*state).is_null() {
            snapshot(*state)?;
        }
        let data = slice(bytes as *const u8, size, "the byte buffer")?;
        let snap = inst.deserialize(data)?;
        store_snapshot(state, snap);
        Ok(Status::Ok)
    })
}

/// A function the model's capabilities exclude.
///
/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn unsupported(c: Fmi2Component, function: &str, why: &str) -> c_int {
    with(c, function, |_| Err(error(format!("not supported: {why}"))))
}

fn status_kind(kind: c_int) -> Result<StatusKind, (Status, String)> {
    match kind {
        FMI2_DO_STEP_STATUS => Ok(StatusKind::DoStepStatus),
        FMI2_PENDING_STATUS => Ok(StatusKind::PendingStatus),
        FMI2_LAST_SUCCESSFUL_TIME => Ok(StatusKind::LastSuccessfulTime),
        FMI2_TERMINATED => Ok(StatusKind::Terminated),
        k => Err(error(format!("unknown fmi2StatusKind {k}"))),
    }
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn get_real_status(c: Fmi2Component, kind: c_int, value: *mut f64) -> c_int {
    with(c, "fmi2GetRealStatus", |inst| {
        inst.check(Call::GetStatus)?;
        if value.is_null() {
            return Err(error("the value pointer is NULL"));
        }
        *value = inst.real_status(status_kind(kind)?)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn get_boolean_status(c: Fmi2Component, kind: c_int, value: *mut Fmi2Boolean) -> c_int {
    with(c, "fmi2GetBooleanStatus", |inst| {
        inst.check(Call::GetStatus)?;
        if value.is_null() {
            return Err(error("the value pointer is NULL"));
        }
        *value = inst.boolean_status(status_kind(kind)?)? as Fmi2Boolean;
        Ok(Status::Ok)
    })
}

/// `fmi2GetStatus`, `fmi2GetIntegerStatus`, `fmi2GetStringStatus`: nothing to report,
/// since steps never run asynchronously (fmi2Discard, as the standard prescribes).
///
/// # Safety
/// FMI 2.0 pointers.
pub unsafe fn get_other_status(c: Fmi2Component, function: &str, kind: c_int) -> c_int {
    with(c, function, |inst| {
        inst.check(Call::GetStatus)?;
        let k = status_kind(kind)?;
        Err((Status::Discard, format!("status kind {k:?} is not available: steps never run asynchronously")))
    })
}
