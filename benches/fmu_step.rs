//! Step-throughput and memory benchmark for the packaged Wheelset, RailVehicle and
//! PantographCatenary FMUs.
//!
//! This harness (`harness = false`) loads the FMU's shared library directly with
//! `dlopen` -- no Python, no FMI library in the loop -- and drives it exactly as a
//! co-simulation master would: set the `speed` input, `fmi2DoStep` with a 1 ms
//! communication step, read `wheelset[1].y` with `fmi2GetReal`, repeat.
//!
//! Targets (from the issues), per model (the modelDescription's model identifier):
//! * Wheelset: real-time factor (simulated time / wall time) >= 1000 on one core in
//!   every scenario; one instance uses less than 5 MB;
//! * RailVehicle (Manchester vehicle): >= 100 in the embedding formulation on
//!   S1002/UIC60 CCF tables with Polach creep (the default), >= 10 in the augmented
//!   one; the other scenarios (ECF, FASTSIM, online search) are reported without a
//!   target; one instance uses less than 20 MB.
//!
//! Usage:
//! ```text
//! cargo xtask fmu                       # builds target/fmu/*.fmu
//! cargo bench --bench fmu_step
//! RAILFMU_FMU=/path/to/Wheelset.fmu RAILFMU_BENCH_SECONDS=10 cargo bench --bench fmu_step
//! RAILFMU_FMU=target/fmu/RailVehicle.fmu cargo bench --bench fmu_step
//! ```
//! Environment:
//! * `RAILFMU_FMU`             FMU to load (default `<crate>/target/fmu/Wheelset.fmu`)
//! * `RAILFMU_BENCH_SECONDS`   simulated seconds per run (default 60; RailVehicle 5)
//! * `RAILFMU_BENCH_REPEATS`   runs per scenario (default 3)
//! * `RAILFMU_BENCH_INSTANCES` instances for the memory measurement (default 100; RailVehicle 10)
//! * `RAILFMU_BENCH_FILTER`    runs only the scenarios whose label contains it
//! * `RAILFMU_BENCH_METHOD`    `solver.method` of every scenario (BDF2, TR-BDF2)
//!
//! Everything runs on the main thread (single-threaded); the process is not pinned
//! to a core. The result table is followed by a `PASS` or `FAIL` line; missing the
//! targets still exits 0 (this is a benchmark, not a test). A missing FMU prints a
//! hint and exits 0; an FMU that cannot be loaded, instantiated or stepped is
//! reported as `FAIL` and exits 1.
//!
//! Command-line arguments (cargo passes `--bench`, maybe a filter) are ignored.

use std::ffi::{c_char, c_double, c_int, c_uint, c_void, CStr, CString};
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicIsize, AtomicUsize, Ordering};
use std::time::Instant;

// ---------------------------------------------------------------------------
// libc / libdl, declared by hand (no extra crates)
// ---------------------------------------------------------------------------

const RTLD_NOW: c_int = 2;
const RTLD_LOCAL: c_int = 0;

#[link(name = "dl")]
extern "C" {
    fn dlopen(filename: *const c_char, flag: c_int) -> *mut c_void;
    fn dlsym(handle: *mut c_void, symbol: *const c_char) -> *mut c_void;
    fn dlclose(handle: *mut c_void) -> c_int;
    fn dlerror() -> *mut c_char;
}

extern "C" {
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

fn dl_error() -> String {
    // SAFETY: dlerror returns NULL or a NUL-terminated string owned by libdl.
    unsafe {
        let e = dlerror();
        if e.is_null() {
            "unknown dl error".into()
        } else {
            CStr::from_ptr(e).to_string_lossy().into_owned()
        }
    }
}

/// glibc's `struct mallinfo2` (glibc >= 2.33), looked up at run time so the bench
/// still links against an older glibc.
#[repr(C)]
#[derive(Default, Clone, Copy)]
struct MallInfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

/// Bytes currently allocated from the C heap (brk arenas + mmapped chunks), if
/// glibc's `mallinfo2` is available. Rust's global allocator is malloc, so this
/// also covers the FMU's own `Box`/`Vec` allocations.
fn heap_in_use() -> Option<usize> {
    // SAFETY: RTLD_DEFAULT (NULL) lookup; the signature is glibc's.
    unsafe {
        let p = dlsym(std::ptr::null_mut(), c"mallinfo2".as_ptr());
        if p.is_null() {
            return None;
        }
        let f: extern "C" fn() -> MallInfo2 = fn_ptr(p);
        let m = f();
        Some(m.uordblks + m.hblkhd)
    }
}

/// A `/proc/self/status` field in kB (VmRSS, VmHWM, ...).
fn proc_status_kb(field: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    s.lines().find(|l| l.starts_with(field) && l[field.len()..].starts_with(':')).and_then(|l| l[field.len() + 1..].split_whitespace().next()?.parse().ok())
}

// ---------------------------------------------------------------------------
// FMI 2.0 C ABI
// ---------------------------------------------------------------------------

type Fmi2Component = *mut c_void;
type Fmi2FmuState = *mut c_void;
type Fmi2Status = c_int;
type Fmi2Boolean = c_int;
type Fmi2ValueReference = c_uint;

const FMI2_OK: Fmi2Status = 0;
const FMI2_WARNING: Fmi2Status = 1;
const FMI2_CO_SIMULATION: c_int = 1;
const FMI2_TRUE: Fmi2Boolean = 1;
const FMI2_FALSE: Fmi2Boolean = 0;

fn status_name(s: Fmi2Status) -> &'static str {
    match s {
        0 => "fmi2OK",
        1 => "fmi2Warning",
        2 => "fmi2Discard",
        3 => "fmi2Error",
        4 => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "fmi2Status(?)",
    }
}

/// The logger is variadic in C:
/// `void logger(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status,
///              fmi2String category, fmi2String message, ...)`.
/// Defining a C-variadic function needs nightly (`c_variadic`), so it is declared
/// with one extra fixed pointer parameter instead. On x86_64 SysV (and aarch64
/// Linux) the first variadic argument after five register arguments travels in
/// the sixth integer register, exactly where a sixth fixed parameter is read, so
/// this reads the fixed args plus the first vararg. The extra argument is only
/// dereferenced when the format is exactly `"%s"` (the railfmu FMU always logs
/// `("%s", text)`); any other format is printed verbatim, unexpanded.
type Fmi2CallbackLogger = unsafe extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char, *const c_char);

#[repr(C)]
struct Fmi2CallbackFunctions {
    logger: Option<Fmi2CallbackLogger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    component_environment: *mut c_void,
}

static LOG_COUNT: AtomicUsize = AtomicUsize::new(0);
const LOG_PRINT_LIMIT: usize = 50;

unsafe fn cstr_or<'a>(p: *const c_char, default: &'a str) -> std::borrow::Cow<'a, str> {
    if p.is_null() {
        default.into()
    } else {
        CStr::from_ptr(p).to_string_lossy()
    }
}

unsafe extern "C" fn logger(
    _env: *mut c_void,
    instance_name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    message: *const c_char,
    arg0: *const c_char,
) {
    let n = LOG_COUNT.fetch_add(1, Ordering::Relaxed);
    if n >= LOG_PRINT_LIMIT {
        if n == LOG_PRINT_LIMIT {
            eprintln!("[fmu log] ... further log messages suppressed");
        }
        return;
    }
    let fmt = cstr_or(message, "");
    let text = if fmt == "%s" { cstr_or(arg0, "(null)") } else { fmt };
    eprintln!("[fmu log] {} {} [{}]: {}", cstr_or(instance_name, "?"), status_name(status), cstr_or(category, ""), text);
}

/// Bytes live through `allocateMemory`. Each block carries a 16-byte header with
/// its size so that `freeMemory` can account for it (16 keeps malloc alignment).
static CB_LIVE_BYTES: AtomicIsize = AtomicIsize::new(0);
const CB_HEADER: usize = 16;

unsafe extern "C" fn allocate_memory(nobj: usize, size: usize) -> *mut c_void {
    let Some(bytes) = nobj.checked_mul(size) else {
        return std::ptr::null_mut();
    };
    let p = calloc(1, bytes + CB_HEADER) as *mut u8;
    if p.is_null() {
        return std::ptr::null_mut();
    }
    (p as *mut usize).write(bytes);
    CB_LIVE_BYTES.fetch_add(bytes as isize, Ordering::Relaxed);
    p.add(CB_HEADER) as *mut c_void
}

unsafe extern "C" fn free_memory(obj: *mut c_void) {
    if obj.is_null() {
        return;
    }
    let p = (obj as *mut u8).sub(CB_HEADER);
    let bytes = (p as *const usize).read();
    CB_LIVE_BYTES.fetch_sub(bytes as isize, Ordering::Relaxed);
    free(p as *mut c_void);
}

/// The FMI functions used here, resolved with `dlsym`.
struct Api {
    handle: *mut c_void,
    instantiate:
        unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Fmi2CallbackFunctions, Fmi2Boolean, Fmi2Boolean) -> Fmi2Component,
    free_instance: unsafe extern "C" fn(Fmi2Component),
    setup_experiment: unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, c_double, c_double, Fmi2Boolean, c_double) -> Fmi2Status,
    enter_initialization_mode: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    exit_initialization_mode: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    terminate: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    do_step: unsafe extern "C" fn(Fmi2Component, c_double, c_double, Fmi2Boolean) -> Fmi2Status,
    get_real: unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *mut c_double) -> Fmi2Status,
    set_real: unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *const c_double) -> Fmi2Status,
    set_integer: unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *const std::ffi::c_int) -> Fmi2Status,
    set_string: unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *const *const c_char) -> Fmi2Status,
    get_version: Option<unsafe extern "C" fn() -> *const c_char>,
    get_types_platform: Option<unsafe extern "C" fn() -> *const c_char>,
    get_fmu_state: Option<unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status>,
    free_fmu_state: Option<unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status>,
    serialized_fmu_state_size: Option<unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> Fmi2Status>,
    callbacks: &'static Fmi2CallbackFunctions,
}

/// Reinterprets a non-null `dlsym` result as the function pointer type `F`.
///
/// # Safety
/// `F` must be an `extern "C"` function pointer type matching the symbol.
unsafe fn fn_ptr<F: Copy>(p: *mut c_void) -> F {
    assert_eq!(std::mem::size_of::<F>(), std::mem::size_of::<*mut c_void>());
    std::mem::transmute_copy(&p)
}

impl Api {
    fn load(so: &Path) -> Result<Api, String> {
        let c_path = CString::new(so.as_os_str().as_encoded_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: plain dlopen of a path.
        let handle = unsafe { dlopen(c_path.as_ptr(), RTLD_NOW | RTLD_LOCAL) };
        if handle.is_null() {
            return Err(format!("dlopen({}) failed: {}", so.display(), dl_error()));
        }
        let sym = |name: &str| -> *mut c_void {
            let c = CString::new(name).unwrap();
            // SAFETY: handle is a live dlopen handle.
            unsafe { dlsym(handle, c.as_ptr()) }
        };
        macro_rules! required {
            ($name:literal) => {{
                let p = sym($name);
                if p.is_null() {
                    // SAFETY: handle came from dlopen above.
                    unsafe { dlclose(handle) };
                    return Err(format!("symbol {} not exported by {}", $name, so.display()));
                }
                // SAFETY: the FMI 2.0 standard fixes the C signature of each symbol;
                // the target type is the matching field's type.
                unsafe { fn_ptr(p) }
            }};
        }
        macro_rules! optional {
            ($name:literal) => {{
                let p = sym($name);
                if p.is_null() {
                    None
                } else {
                    // SAFETY: as for `required!`.
                    Some(unsafe { fn_ptr(p) })
                }
            }};
        }
        let callbacks: &'static Fmi2CallbackFunctions = Box::leak(Box::new(Fmi2CallbackFunctions {
            logger: Some(logger),
            allocate_memory: Some(allocate_memory),
            free_memory: Some(free_memory),
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        }));
        Ok(Api {
            handle,
            instantiate: required!("fmi2Instantiate"),
            free_instance: required!("fmi2FreeInstance"),
            setup_experiment: required!("fmi2SetupExperiment"),
            enter_initialization_mode: required!("fmi2EnterInitializationMode"),
            exit_initialization_mode: required!("fmi2ExitInitializationMode"),
            terminate: required!("fmi2Terminate"),
            do_step: required!("fmi2DoStep"),
            get_real: required!("fmi2GetReal"),
            set_real: required!("fmi2SetReal"),
            set_integer: required!("fmi2SetInteger"),
            set_string: required!("fmi2SetString"),
            get_version: optional!("fmi2GetVersion"),
            get_types_platform: optional!("fmi2GetTypesPlatform"),
            get_fmu_state: optional!("fmi2GetFMUstate"),
            free_fmu_state: optional!("fmi2FreeFMUstate"),
            serialized_fmu_state_size: optional!("fmi2SerializedFMUstateSize"),
            callbacks,
        })
    }
}

impl Drop for Api {
    fn drop(&mut self) {
        // SAFETY: all instances are freed before the Api is dropped (they borrow it).
        if unsafe { dlclose(self.handle) } != 0 {
            eprintln!("warning: dlclose failed: {}", dl_error());
        }
    }
}

fn check(what: &str, s: Fmi2Status) -> Result<(), String> {
    if s == FMI2_OK || s == FMI2_WARNING {
        Ok(())
    } else {
        Err(format!("{what} returned {}", status_name(s)))
    }
}

/// One FMU instance; terminated (if initialized) and freed on drop.
struct Instance<'a> {
    api: &'a Api,
    c: Fmi2Component,
    initialized: bool,
}

impl<'a> Instance<'a> {
    fn new(api: &'a Api, md: &ModelDescription, name: &str) -> Result<Self, String> {
        let name = CString::new(name).unwrap();
        let guid = CString::new(md.guid.as_str()).unwrap();
        let res = CString::new(md.resource_uri.as_str()).unwrap();
        // SAFETY: all strings are NUL-terminated and outlive the call; the callback
        // struct is 'static.
        let c = unsafe { (api.instantiate)(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), res.as_ptr(), api.callbacks, FMI2_FALSE, FMI2_FALSE) };
        if c.is_null() {
            return Err("fmi2Instantiate returned NULL".into());
        }
        Ok(Instance { api, c, initialized: false })
    }

    fn set_real(&self, what: &str, vr: Fmi2ValueReference, v: f64) -> Result<(), String> {
        // SAFETY: one value reference, one value.
        check(what, unsafe { (self.api.set_real)(self.c, &vr, 1, &v) })
    }

    /// SetupExperiment, set parameters/inputs, Enter/ExitInitializationMode.
    fn initialize(
        &mut self,
        tolerance: f64,
        sets: &[(&str, Fmi2ValueReference, f64)],
        integers: &[(&str, Fmi2ValueReference, i32)],
        strings: &[(&str, Fmi2ValueReference, &str)],
    ) -> Result<(), String> {
        // SAFETY: live component.
        unsafe {
            check("fmi2SetupExperiment", (self.api.setup_experiment)(self.c, FMI2_TRUE, tolerance, 0.0, FMI2_FALSE, 0.0))?;
            for &(name, vr, v) in sets {
                self.set_real(&format!("fmi2SetReal({name} = {v})"), vr, v)?;
            }
            for &(name, vr, v) in integers {
                check(&format!("fmi2SetInteger({name} = {v})"), (self.api.set_integer)(self.c, &vr, 1, &v))?;
            }
            for &(name, vr, v) in strings {
                let text = CString::new(v).map_err(|e| e.to_string())?;
                let ptr = text.as_ptr();
                check(&format!("fmi2SetString({name} = {v})"), (self.api.set_string)(self.c, &vr, 1, &ptr))?;
            }
            check("fmi2EnterInitializationMode", (self.api.enter_initialization_mode)(self.c))?;
            check("fmi2ExitInitializationMode", (self.api.exit_initialization_mode)(self.c))?;
        }
        self.initialized = true;
        Ok(())
    }

    /// Size of the serialized FMU state, if the FMU supports it.
    fn serialized_state_size(&self) -> Result<usize, String> {
        let api = self.api;
        let (Some(get), Some(size), Some(free_state)) = (api.get_fmu_state, api.serialized_fmu_state_size, api.free_fmu_state) else {
            return Err("fmi2GetFMUstate/fmi2SerializedFMUstateSize/fmi2FreeFMUstate not exported".into());
        };
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        let mut n = 0usize;
        // SAFETY: live component; the state is freed again below.
        unsafe {
            check("fmi2GetFMUstate", get(self.c, &mut state))?;
            let r = check("fmi2SerializedFMUstateSize", size(self.c, state, &mut n));
            check("fmi2FreeFMUstate", free_state(self.c, &mut state))?;
            r?;
        }
        Ok(n)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: live component, freed exactly once.
        unsafe {
            if self.initialized {
                let s = (self.api.terminate)(self.c);
                if s != FMI2_OK {
                    eprintln!("warning: fmi2Terminate returned {}", status_name(s));
                }
            }
            (self.api.free_instance)(self.c);
        }
    }
}

// ---------------------------------------------------------------------------
// FMU unpacking and modelDescription.xml
// ---------------------------------------------------------------------------

/// Removes the unpacked FMU on drop.
struct TempDir(PathBuf);

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

struct ModelDescription {
    fmi_version: String,
    guid: String,
    model_identifier: String,
    resource_uri: String,
    can_get_set_state: bool,
    can_serialize_state: bool,
    variables: Vec<ScalarVariable>,
}

struct ScalarVariable {
    name: String,
    vr: Fmi2ValueReference,
    causality: String,
    start: Option<String>,
}

impl ModelDescription {
    fn var(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// Value of `attr="..."` inside `tag` (the text of one start tag), with the five
/// predefined XML entities decoded. Attributes are scanned one by one, so text
/// inside another attribute's value (a `description`, say) never matches.
fn xml_attr(tag: &str, attr: &str) -> Option<String> {
    // Skip `<ElementName`.
    let mut rest = tag.strip_prefix('<')?;
    rest = rest.trim_start_matches(|c: char| !c.is_ascii_whitespace() && c != '>' && c != '/');
    loop {
        rest = rest.trim_start();
        let name_end = rest.find(|c: char| c == '=' || c.is_ascii_whitespace() || c == '>' || c == '/')?;
        let name = &rest[..name_end];
        if name.is_empty() {
            return None; // reached `>` or `/>`
        }
        rest = rest[name_end..].trim_start().strip_prefix('=')?.trim_start();
        let quote = rest.chars().next()?;
        if quote != '"' && quote != '\'' {
            return None;
        }
        let end = rest[1..].find(quote)?;
        let raw = &rest[1..1 + end];
        rest = &rest[end + 2..];
        if name == attr {
            return Some(raw.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&apos;", "'").replace("&amp;", "&"));
        }
    }
}

/// Text of the first start tag `<name ...>` (up to and including `>`).
fn start_tag<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let open = format!("<{name}");
    let mut from = 0;
    while let Some(i) = xml[from..].find(&open) {
        let at = from + i;
        from = at + open.len();
        if xml[from..].starts_with(|c: char| c.is_ascii_whitespace() || c == '>' || c == '/') {
            let end = xml[at..].find('>')?;
            return Some(&xml[at..=at + end]);
        }
    }
    None
}

fn parse_model_description(xml: &str, resources: &Path) -> Result<ModelDescription, String> {
    let root = start_tag(xml, "fmiModelDescription").ok_or("modelDescription.xml has no <fmiModelDescription> element")?;
    let guid = xml_attr(root, "guid").ok_or("no guid attribute on <fmiModelDescription>")?;
    let fmi_version = xml_attr(root, "fmiVersion").unwrap_or_default();
    let cs = start_tag(xml, "CoSimulation").ok_or("modelDescription.xml has no <CoSimulation>")?;
    let model_identifier = xml_attr(cs, "modelIdentifier").ok_or("no modelIdentifier on <CoSimulation>")?;
    let flag = |a: &str| xml_attr(cs, a).is_some_and(|v| v == "true");

    let mut variables = Vec::new();
    let mut rest = xml;
    while let Some(i) = rest.find("<ScalarVariable") {
        rest = &rest[i..];
        let Some(tag) = start_tag(rest, "ScalarVariable") else {
            break;
        };
        // The element body (type element with start=...), if not self-closing.
        let body = if tag.ends_with("/>") {
            ""
        } else {
            let end = rest.find("</ScalarVariable>").unwrap_or(rest.len());
            &rest[tag.len()..end]
        };
        if let (Some(name), Some(vr)) = (xml_attr(tag, "name"), xml_attr(tag, "valueReference")) {
            let vr = vr.trim().parse().map_err(|_| format!("bad valueReference {vr:?} for {name}"))?;
            let start = ["Real", "Integer", "Boolean", "String", "Enumeration"].iter().find_map(|t| start_tag(body, t)).and_then(|t| xml_attr(t, "start"));
            variables.push(ScalarVariable { name, vr, causality: xml_attr(tag, "causality").unwrap_or_else(|| "local".into()), start });
        }
        rest = &rest[tag.len()..];
    }

    let abs = std::fs::canonicalize(resources).unwrap_or_else(|_| resources.to_path_buf());
    Ok(ModelDescription {
        fmi_version,
        guid,
        model_identifier,
        resource_uri: file_uri(&abs),
        can_get_set_state: flag("canGetAndSetFMUstate"),
        can_serialize_state: flag("canSerializeFMUstate"),
        variables,
    })
}

/// `file:///abs/path` with RFC 3986 percent-encoding of everything but unreserved
/// characters and `/`.
fn file_uri(p: &Path) -> String {
    let mut s = String::from("file://");
    for &b in p.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            let _ = write!(s, "%{b:02X}");
        }
    }
    s
}

fn unpack(fmu: &Path, dir: &Path) -> Result<(), String> {
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).map_err(|e| format!("create {}: {e}", dir.display()))?;
    let f = std::fs::File::open(fmu).map_err(|e| format!("open {}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(f).map_err(|e| format!("{} is not a zip: {e}", fmu.display()))?;
    zip.extract(dir).map_err(|e| format!("unzip {}: {e}", fmu.display()))
}

// ---------------------------------------------------------------------------
// Benchmark
// ---------------------------------------------------------------------------

const STEP: f64 = 1e-3;

/// What a model is measured on and against.
struct Plan {
    scenarios: Vec<Scenario>,
    memory_target_bytes: f64,
    default_seconds: f64,
    default_instances: usize,
    /// The output read each step, and the unit and scale of its report columns.
    observed: &'static str,
    unit: &'static str,
    scale: f64,
}

/// The scenarios and targets of the model named by `model_identifier`.
fn plan(model_identifier: &str) -> Plan {
    // The tolerance of each model's default experiment.
    let tolerance = if model_identifier == "RailVehicle" { 1e-5 } else { 1e-6 };
    let sc = |label, strings: Vec<(&'static str, &'static str)>, sets: Vec<(&'static str, f64)>, io, target| Scenario {
        label,
        sets,
        strings,
        integers: Vec::new(),
        io,
        target,
        tolerance,
    };
    let disturbed = || vec![("init.y", 0.003)];
    if model_identifier == "RailVehicle" {
        return Plan {
            scenarios: vec![
                sc("Manchester CCF Polach", vec![], vec![], true, Some(100.0)),
                sc("  bare step", vec![], vec![], false, Some(100.0)),
                sc("  init.y = 3 mm", vec![], disturbed(), true, None),
                sc("  FASTSIM, init.y = 3 mm", vec![("creep.law", "fastsim")], disturbed(), true, None),
                sc("  ECF, init.y = 3 mm", vec![("contact.formulation", "ECF")], disturbed(), true, None),
                sc("  ECF-online, init.y 3mm", vec![("contact.formulation", "ECF-online")], disturbed(), true, None),
                sc("  augmented, init.y 3 mm", vec![("formulation", "augmented")], disturbed(), true, Some(10.0)),
            ],
            memory_target_bytes: 20.0e6,
            default_seconds: 5.0,
            default_instances: 10,
            observed: "wheelset[1].y",
            unit: "mm",
            scale: 1e3,
        };
    }
    if model_identifier == "PantographCatenary" {
        // Issue 11: the default preset at 300 km/h, one pantograph ≥ 10×, two ≥ 8×; the
        // run ends before the line's end (4.5 s at 83.3 m/s: 375 m of the 600 m line).
        let speed = ("speed", 300.0 / 3.6);
        return Plan {
            scenarios: vec![
                sc("preset, 300 km/h", vec![], vec![speed], true, Some(10.0)),
                sc("  bare step", vec![], vec![speed], false, Some(10.0)),
                Scenario {
                    integers: vec![("pantograph.count", 2)],
                    // 200 m apart, the leading one starting at the trailing one's offset.
                    ..sc("  two pantographs", vec![], vec![speed, ("pantograph[2].offset", 200.0), ("pantograph.start_position", 200.0)], true, Some(8.0))
                },
            ],
            memory_target_bytes: 20.0e6,
            default_seconds: 4.5,
            default_instances: 10,
            observed: "contact.force",
            unit: "N",
            scale: 1.0,
        };
    }
    Plan {
        scenarios: vec![
            sc(
                "S1002/UIC60 CCF, Polach, init.y = 3 mm",
                vec![("wheel.profile", "S1002"), ("rail.profile", "UIC60"), ("creep.law", "polach")],
                disturbed(),
                true,
                Some(1000.0),
            ),
            sc("defaults (30 m/s)", vec![], vec![], true, Some(1000.0)),
            sc("speed 5 m/s", vec![], vec![("speed", 5.0)], true, Some(1000.0)),
            sc("init.y = 3 mm, 30 m/s", vec![], disturbed(), true, Some(1000.0)),
            sc("init.y = 3 mm, bare step", vec![], disturbed(), false, Some(1000.0)),
        ],
        memory_target_bytes: 5.0e6,
        default_seconds: 60.0,
        default_instances: 100,
        observed: "wheelset[1].y",
        unit: "mm",
        scale: 1e3,
    }
}

struct Scenario {
    /// The tolerance given to fmi2SetupExperiment: the model's default experiment's.
    tolerance: f64,
    /// Median real-time factor to reach (None: reported only).
    target: Option<f64>,
    label: &'static str,
    /// (variable, value) set before EnterInitializationMode.
    sets: Vec<(&'static str, f64)>,
    /// (variable, text) String parameters set before EnterInitializationMode.
    strings: Vec<(&'static str, &'static str)>,
    /// (variable, value) Integer parameters set before EnterInitializationMode.
    integers: Vec<(&'static str, i32)>,
    /// Master I/O each step (SetReal speed, GetReal y); `false` times bare fmi2DoStep.
    io: bool,
}

struct Run {
    wall_s: f64,
    init_s: f64,
    steps: u64,
    y_final: f64,
    y_max_abs: f64,
}

fn run_once(
    api: &Api,
    md: &ModelDescription,
    sc: &Scenario,
    vr_y: Fmi2ValueReference,
    speed: Option<(Fmi2ValueReference, f64)>,
    sim_seconds: f64,
) -> Result<Run, String> {
    let sets: Vec<(&str, Fmi2ValueReference, f64)> = sc.sets.iter().map(|&(n, v)| (n, md.var(n).expect("checked by caller").vr, v)).collect();
    let strings: Vec<(&str, Fmi2ValueReference, &str)> = sc.strings.iter().map(|&(n, v)| (n, md.var(n).expect("checked by caller").vr, v)).collect();
    let integers: Vec<(&str, Fmi2ValueReference, i32)> = sc.integers.iter().map(|&(n, v)| (n, md.var(n).expect("checked by caller").vr, v)).collect();
    let t0 = Instant::now();
    let mut inst = Instance::new(api, md, "wheelset_bench")?;
    inst.initialize(sc.tolerance, &sets, &integers, &strings)?;
    let init_s = t0.elapsed().as_secs_f64();

    let steps = (sim_seconds / STEP).round() as u64;
    let (do_step, get_real, set_real, c) = (api.do_step, api.get_real, api.set_real, inst.c);
    let mut y = 0.0f64;
    let mut y_max_abs = 0.0f64;
    let t0 = Instant::now();
    for k in 0..steps {
        let t = k as f64 * STEP;
        // SAFETY: live, initialized component; one value reference per call.
        unsafe {
            if let Some((vr_speed, v)) = speed.filter(|_| sc.io) {
                // As a master with a connected input would: set it every step.
                let s = set_real(c, &vr_speed, 1, &v);
                if s > FMI2_WARNING {
                    return Err(format!("fmi2SetReal(speed) at t = {t} s returned {}", status_name(s)));
                }
            }
            let s = do_step(c, t, STEP, FMI2_TRUE);
            if s > FMI2_WARNING {
                return Err(format!("fmi2DoStep at t = {t:.3} s returned {}", status_name(s)));
            }
            let s = if sc.io { get_real(c, &vr_y, 1, &mut y) } else { FMI2_OK };
            if s > FMI2_WARNING {
                return Err(format!("fmi2GetReal of the observed output at t = {t} s returned {}", status_name(s)));
            }
        }
        y_max_abs = y_max_abs.max(black_box(y).abs());
    }
    let wall_s = t0.elapsed().as_secs_f64();
    if !sc.io {
        // SAFETY: as above.
        check("fmi2GetReal of the observed output", unsafe { get_real(c, &vr_y, 1, &mut y) })?;
        y_max_abs = y.abs();
    }
    if !y.is_finite() {
        return Err(format!("the observed output is {y} at the end of the run"));
    }
    Ok(Run { wall_s, init_s, steps, y_final: y, y_max_abs })
}

struct Memory {
    n: usize,
    rss_before_kb: u64,
    rss_first_kb: u64,
    rss_after_kb: u64,
    heap_before: Option<usize>,
    heap_after: Option<usize>,
    cb_bytes: isize,
    state_size: Result<usize, String>,
}

fn measure_memory(api: &Api, md: &ModelDescription, n: usize, tolerance: f64) -> Result<Memory, String> {
    let rss = || proc_status_kb("VmRSS").ok_or("cannot read VmRSS from /proc/self/status");
    let rss_before_kb = rss()?;
    let heap_before = heap_in_use();
    let cb_before = CB_LIVE_BYTES.load(Ordering::Relaxed);
    let mut rss_first_kb = rss_before_kb;
    let mut instances = Vec::with_capacity(n);
    for i in 0..n {
        let mut inst = Instance::new(api, md, &format!("wheelset_{i}"))?;
        inst.initialize(tolerance, &[], &[], &[])?;
        // SAFETY: live, initialized component.
        check("fmi2DoStep", unsafe { (api.do_step)(inst.c, 0.0, STEP, FMI2_TRUE) })?;
        instances.push(inst);
        if i == 0 {
            rss_first_kb = rss()?;
        }
    }
    let rss_after_kb = rss()?;
    let heap_after = heap_in_use();
    let cb_bytes = CB_LIVE_BYTES.load(Ordering::Relaxed) - cb_before;
    let state_size = instances[0].serialized_state_size();
    drop(instances);
    Ok(Memory { n, rss_before_kb, rss_first_kb, rss_after_kb, heap_before, heap_after, cb_bytes, state_size })
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn env_parse<T: std::str::FromStr>(name: &str, default: T) -> T {
    match std::env::var(name) {
        Ok(s) => s.trim().parse().unwrap_or_else(|_| {
            eprintln!("warning: ignoring unparsable {name}={s:?}");
            default
        }),
        Err(_) => default,
    }
}

fn main() {
    // `cargo bench` passes `--bench` (and possibly a filter): ignored on purpose.
    let _ = std::env::args();
    match bench() {
        Ok(()) => {}
        Err(e) => {
            println!("FAIL: {e}");
            std::process::exit(1);
        }
    }
}

fn bench() -> Result<(), String> {
    let fmu = std::env::var_os("RAILFMU_FMU").map(PathBuf::from).unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu/Wheelset.fmu"));
    if !fmu.is_file() {
        println!("fmu_step: no FMU at {} -- build it with `cargo xtask fmu` or set RAILFMU_FMU. Nothing measured.", fmu.display());
        return Ok(());
    }

    let dir = TempDir(std::env::temp_dir().join(format!("railfmu-bench-{}", std::process::id())));
    unpack(&fmu, &dir.0)?;
    let xml = std::fs::read_to_string(dir.0.join("modelDescription.xml")).map_err(|e| format!("read modelDescription.xml: {e}"))?;
    let md = parse_model_description(&xml, &dir.0.join("resources"))?;
    let Plan { scenarios: mut planned, memory_target_bytes, default_seconds, default_instances, observed, unit, scale } = plan(&md.model_identifier);
    let sim_seconds: f64 = env_parse("RAILFMU_BENCH_SECONDS", default_seconds);
    let repeats: usize = env_parse("RAILFMU_BENCH_REPEATS", 3usize).max(1);
    let n_inst: usize = env_parse("RAILFMU_BENCH_INSTANCES", default_instances).max(1);
    if !sim_seconds.is_finite() || sim_seconds <= 0.0 {
        return Err(format!("RAILFMU_BENCH_SECONDS must be > 0, got {sim_seconds}"));
    }
    let so = dir.0.join("binaries/linux64").join(format!("{}.so", md.model_identifier));
    let so_size = std::fs::metadata(&so).map(|m| m.len()).unwrap_or(0);

    let var_y = md.var(observed).ok_or(format!("no variable `{observed}` in modelDescription.xml"))?;
    let vr_y = var_y.vr;
    let var_speed = md.var("speed");
    let default_speed = var_speed.and_then(|v| v.start.as_deref()?.parse::<f64>().ok());

    let rss_pre_load = proc_status_kb("VmRSS").unwrap_or(0);
    let api = Api::load(&so)?;
    let rss_post_load = proc_status_kb("VmRSS").unwrap_or(0);

    // SAFETY: both return static NUL-terminated strings.
    let version = api.get_version.map(|f| unsafe { cstr_or(f(), "?").into_owned() });
    let platform = api.get_types_platform.map(|f| unsafe { cstr_or(f(), "?").into_owned() });

    println!("railfmu FMU step benchmark (single-threaded, not pinned)");
    println!("  FMU            {}", fmu.display());
    println!("  binary         {} ({:.1} kB)", so.display(), so_size as f64 / 1e3);
    println!(
        "  fmiVersion     {} (fmi2GetVersion: {}, types platform: {})",
        md.fmi_version,
        version.as_deref().unwrap_or("-"),
        platform.as_deref().unwrap_or("-")
    );
    println!("  guid           {}", md.guid);
    println!("  resources      {}", md.resource_uri);
    println!(
        "  variables      {} ({observed} vr={}, speed {}, init.y {})",
        md.variables.len(),
        vr_y,
        var_speed.map_or("absent".to_string(), |v| format!("vr={} {} start={}", v.vr, v.causality, v.start.as_deref().unwrap_or("-"))),
        md.var("init.y").map_or("absent".to_string(), |v| format!("vr={} {} start={}", v.vr, v.causality, v.start.as_deref().unwrap_or("-"))),
    );
    println!("  run            {sim_seconds} s simulated per run, communication step {} ms, {repeats} runs per scenario", STEP * 1e3);
    println!("  loop           fmi2SetReal(speed) + fmi2DoStep(t, 1 ms) + fmi2GetReal({observed}) per step");
    println!("                 (\"bare step\": fmi2DoStep only; its max |y| column is the final |y|)");
    println!();

    // ---- memory first, in a fresh heap (freed memory from earlier runs would be
    // reused and hide the cost of new instances) ----
    let mem = measure_memory(&api, &md, n_inst, planned.first().map_or(1e-6, |sc| sc.tolerance))?;

    // ---- timing ----
    if let Ok(filter) = std::env::var("RAILFMU_BENCH_FILTER") {
        planned.retain(|sc| sc.label.contains(filter.as_str()));
    }
    let mut scenarios = planned;
    if let Ok(method) = std::env::var("RAILFMU_BENCH_METHOD") {
        let method: &'static str = Box::leak(method.into_boxed_str());
        for sc in scenarios.iter_mut() {
            sc.strings.push(("solver.method", method));
        }
    }
    struct Row {
        label: &'static str,
        target: Option<f64>,
        result: Result<(Vec<Run>, f64, f64), String>,
        skipped: bool,
    }
    let mut rows = Vec::new();
    for sc in &scenarios {
        if let Some(missing) = sc
            .sets
            .iter()
            .map(|(n, _)| n)
            .chain(sc.strings.iter().map(|(n, _)| n))
            .chain(sc.integers.iter().map(|(n, _)| n))
            .find(|n| md.var(n).is_none())
            .map(|n| (*n, 0.0))
        {
            rows.push(Row { label: sc.label, target: sc.target, result: Err(format!("variable `{}` not in modelDescription.xml", missing.0)), skipped: true });
            continue;
        }
        let speed_value = sc.sets.iter().find(|(n, _)| *n == "speed").map(|&(_, v)| v).or(default_speed);
        let speed = var_speed.zip(speed_value).map(|(v, s)| (v.vr, s));
        let mut runs = Vec::new();
        let mut err = None;
        for _ in 0..repeats {
            match run_once(&api, &md, sc, vr_y, speed, sim_seconds) {
                Ok(r) => runs.push(r),
                Err(e) => {
                    err = Some(e);
                    break;
                }
            }
        }
        let result = match err {
            Some(e) => Err(e),
            None => {
                let mut rtf: Vec<f64> = runs.iter().map(|r| r.steps as f64 * STEP / r.wall_s).collect();
                let best = rtf.iter().cloned().fold(0.0, f64::max);
                let med = median(&mut rtf);
                Ok((runs, best, med))
            }
        };
        rows.push(Row { label: sc.label, target: sc.target, result, skipped: false });
    }

    // ---- report ----
    println!(
        "{:<24} {:>8} {:>9} {:>9} {:>10} {:>10} {:>9} {:>9} {:>8} {:>11} {:>11} {:>7}",
        "scenario", "sim [s]", "wall best", "wall med", "RTF best", "RTF med", "µs/step", "µs/step", "init", "y end", "max |y|", "target"
    );
    println!(
        "{:<24} {:>8} {:>9} {:>9} {:>10} {:>10} {:>9} {:>9} {:>8} {:>11} {:>11} {:>7}",
        "",
        "",
        "[s]",
        "[s]",
        "",
        "",
        "best",
        "med",
        "[ms]",
        format!("[{unit}]"),
        format!("[{unit}]"),
        "RTF"
    );
    let mut all_rtf_ok = true;
    let mut any_failed = false;
    for row in &rows {
        match &row.result {
            Ok((runs, best, med)) => {
                let mut walls: Vec<f64> = runs.iter().map(|r| r.wall_s).collect();
                let wall_best = walls.iter().cloned().fold(f64::INFINITY, f64::min);
                let wall_med = median(&mut walls);
                let steps = runs[0].steps as f64;
                let mut inits: Vec<f64> = runs.iter().map(|r| r.init_s).collect();
                let last = runs.last().unwrap();
                println!(
                    "{:<24} {:>8.1} {:>9.4} {:>9.4} {:>10.1} {:>10.1} {:>9.2} {:>9.2} {:>8.2} {:>11.5} {:>11.5} {:>7}",
                    row.label,
                    steps * STEP,
                    wall_best,
                    wall_med,
                    best,
                    med,
                    wall_best / steps * 1e6,
                    wall_med / steps * 1e6,
                    median(&mut inits) * 1e3,
                    last.y_final * scale,
                    last.y_max_abs * scale,
                    row.target.map_or("-".to_string(), |t| format!("{t:.0}")),
                );
                all_rtf_ok &= row.target.is_none_or(|t| *med >= t);
            }
            Err(e) if row.skipped => println!("{:<24} SKIPPED: {e}", row.label),
            Err(e) => {
                println!("{:<24} ERROR: {e}", row.label);
                any_failed = true;
            }
        }
    }
    println!();

    let kb = |x: u64| x as f64;
    let per_inst_kb = (kb(mem.rss_after_kb) - kb(mem.rss_before_kb)) / mem.n as f64;
    let per_inst_bytes = per_inst_kb * 1024.0;
    println!("memory ({} instances, each instantiated, initialized and stepped once):", mem.n);
    println!(
        "  VmRSS   loading the .so: {:+} kB; before instances {} kB, after first {} kB, after all {} kB",
        rss_post_load as i64 - rss_pre_load as i64,
        mem.rss_before_kb,
        mem.rss_first_kb,
        mem.rss_after_kb
    );
    println!(
        "  VmRSS   per instance (after - before) / {}: {:.1} kB   (first instance alone, incl. first-touch code/data pages: {} kB)",
        mem.n,
        per_inst_kb,
        mem.rss_first_kb as i64 - mem.rss_before_kb as i64
    );
    match (mem.heap_before, mem.heap_after) {
        (Some(a), Some(b)) => println!("  malloc  heap in use per instance (mallinfo2): {:.1} kB", (b as f64 - a as f64) / mem.n as f64 / 1024.0),
        _ => println!("  malloc  heap in use per instance: n/a (no mallinfo2)"),
    }
    println!("  via allocateMemory callback per instance: {:.1} kB", mem.cb_bytes as f64 / mem.n as f64 / 1024.0);
    match &mem.state_size {
        Ok(n) => println!("  serialized FMU state: {n} bytes (canGetAndSetFMUstate={}, canSerializeFMUstate={})", md.can_get_set_state, md.can_serialize_state),
        Err(e) => println!("  serialized FMU state: n/a ({e})"),
    }
    if let Some(hwm) = proc_status_kb("VmHWM") {
        println!("  process peak RSS (VmHWM): {hwm} kB");
    }
    let logs = LOG_COUNT.load(Ordering::Relaxed);
    if logs > 0 {
        println!("  FMU log messages received: {logs}");
    }
    println!();

    let mem_ok = per_inst_bytes < memory_target_bytes;
    println!(
        "targets: median RTF at its target in every scenario that has one: {}; memory per instance < {:.0} MB: {} ({:.2} MB)",
        if any_failed {
            "ERROR"
        } else if all_rtf_ok {
            "yes"
        } else {
            "no"
        },
        memory_target_bytes / 1e6,
        if mem_ok { "yes" } else { "no" },
        per_inst_bytes / 1e6
    );
    if all_rtf_ok && mem_ok && !any_failed {
        println!("PASS");
    } else {
        println!("FAIL");
    }
    drop(api); // dlclose after every instance is gone
    drop(dir);
    Ok(())
}
