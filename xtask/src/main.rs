//! Project automation (the cargo-xtask pattern): `cargo xtask <command>`.
//!
//! - `fmu`: build the release library and write every FMU into `target/fmu/`
//! - `model-description`: regenerate the committed `modelDescription/*.xml`
//! - `demo`: build the FMUs and run the demo scenarios through fmpy (`target/demo/`):
//!   wheelset hunting and curving, a pantograph under the EN 50318:2002 catenary, the
//!   Manchester vehicle in a curve, hunting and its nonlinear critical speed, and the
//!   critical-speed study of the Wheelset on S1002/UIC60 (python -m railfmu study)
//! - `test`: `cargo fmt --check`, `cargo clippy -D warnings`, cargo tests, FMU build,
//!   valgrind (installed where missing, as root with apt), and the pytest suite through
//!   fmpy, the reliability harness (tests/harness) among it
//! - `bench`: build the FMUs and run the benchmarks (FMU stepping, track preprocessing,
//!   ..., the study tool's scaling over Dask workers and its overhead per run)

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the workspace").to_path_buf()
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

fn run(cmd: &mut Command) -> Result<(), String> {
    eprintln!("xtask: {cmd:?}");
    let status = cmd.current_dir(root()).status().map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{cmd:?} failed with {status}"))
    }
}

/// Cargo's target directory (honours CARGO_TARGET_DIR).
fn target() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).map(|t| root().join(t)).unwrap_or_else(|| root().join("target"))
}

/// The target of the FMU binaries: glibc 2.17, the manylinux2014 baseline, so that
/// they load on RHEL 7/8, Ubuntu 18.04 and later (linked against the host's glibc they
/// would need its version, 2.35 here through `hypot`).
const FMU_TRIPLE: &str = "x86_64-unknown-linux-gnu";
const FMU_GLIBC: &str = "2.17";

/// Builds the FMU binary with cargo-zigbuild (Zig links against the glibc stubs of
/// FMU_GLIBC; both come pinned from PyPI into the virtual environment), the packager,
/// and packages the FMUs into target/fmu.
fn fmu(python: &Path) -> Result<(), String> {
    let bin = python.parent().expect("the venv's bin folder");
    let host_path = std::env::var_os("PATH").unwrap_or_default();
    let path = std::env::join_paths(std::iter::once(bin.to_path_buf()).chain(std::env::split_paths(&host_path))).map_err(|e| e.to_string())?;
    run(Command::new(bin.join("cargo-zigbuild"))
        .args(["zigbuild", "--release", "-p", "railfmu", "--lib", "--target", &format!("{FMU_TRIPLE}.{FMU_GLIBC}")])
        .env("PATH", path)
        .env("CARGO_ZIGBUILD_PYTHON_PATH", python))?;
    run(cargo().args(["build", "--release", "-p", "railfmu", "--bin", "railfmu"]))?;
    let library = target().join(FMU_TRIPLE).join("release/librailfmu.so");
    run(Command::new(target().join("release/railfmu")).args(["package", "--binary"]).arg(library).arg("--out").arg(target().join("fmu")))
}

/// The Python virtual environment, made from the pinned requirements when missing or
/// when the requirements changed since it was made, with the study package
/// `python/railfmu` on its path.
fn venv() -> Result<PathBuf, String> {
    let python = requirements()?;
    link_package(&python)?;
    Ok(python)
}

/// The package is put on the environment's path by a `.pth` file naming this
/// checkout's `python/` folder (what `pip install -e` does, without a build backend
/// to fetch): edits take effect at once, and a moved checkout re-links on the next run.
fn link_package(python: &Path) -> Result<(), String> {
    let out = Command::new(python)
        .args(["-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"])
        .output()
        .map_err(|e| format!("cannot run {}: {e}", python.display()))?;
    let site = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    let line = format!("{}\n", root().join("python").display());
    let pth = site.join("railfmu-source.pth");
    if std::fs::read_to_string(&pth).ok().as_deref() != Some(line.as_str()) {
        std::fs::write(&pth, line).map_err(|e| format!("{}: {e}", pth.display()))?;
    }
    Ok(())
}

fn requirements() -> Result<PathBuf, String> {
    let dir = root().join(".venv");
    let python = dir.join("bin/python");
    let requirements = root().join("requirements.txt");
    let stamp = dir.join("requirements.installed");
    let wanted = std::fs::read_to_string(&requirements).map_err(|e| format!("{}: {e}", requirements.display()))?;
    if python.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok(python);
    }
    let host = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    if !python.exists() {
        run(Command::new(&host).args(["-m", "venv"]).arg(&dir))?;
    }
    run(Command::new(&python).args(["-m", "pip", "install", "--disable-pip-version-check", "-q", "-r"]).arg(&requirements))?;
    std::fs::write(&stamp, wanted).map_err(|e| e.to_string())?;
    Ok(python)
}

/// rustfmt and clippy, added through rustup on a toolchain that lacks them.
fn lint_tools() -> Result<(), String> {
    let present = |tool: &str| cargo().args([tool, "--version"]).output().is_ok_and(|o| o.status.success());
    if present("fmt") && present("clippy") {
        return Ok(());
    }
    run(Command::new("rustup").args(["component", "add", "rustfmt", "clippy"]))
}

/// valgrind for the reliability harness (tests/python/test_harness.py): installed with
/// apt-get where it is missing and this runs as root with apt; elsewhere, or where the
/// install fails, the harness skips its memory checks with a message.
fn valgrind() -> Result<(), String> {
    let present = |cmd: &str, arg: &str| Command::new(cmd).arg(arg).output().is_ok_and(|o| o.status.success());
    if present("valgrind", "--version") {
        return Ok(());
    }
    let root = Command::new("id").arg("-u").output().is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    if !root || !present("apt-get", "--version") {
        eprintln!("xtask: valgrind is missing and cannot be installed here (needs root and apt-get): the harness skips its memory checks");
        return Ok(());
    }
    if let Err(e) = run(Command::new("apt-get").args(["install", "-y", "valgrind"])) {
        eprintln!("xtask: {e}: the harness skips its memory checks");
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => venv().and_then(|py| fmu(&py)),
        Some("model-description") => {
            run(cargo().args(["run", "--release", "-p", "railfmu", "--bin", "railfmu", "--", "model-description", "--write", "modelDescription"]))
        }
        Some("demo") => venv().and_then(|py| fmu(&py).map(|_| py)).and_then(|py| {
            // The wheelset demo clears the folder first; the others add to it.
            [("examples/demo.py", "Wheelset"), ("examples/pantograph_demo.py", "PantographCatenary"), ("examples/vehicle_demo.py", "RailVehicle")]
                .iter()
                .try_for_each(|(script, model)| {
                    let fmu = target().join(format!("fmu/{model}.fmu"));
                    run(Command::new(&py).arg(script).arg("--fmu").arg(fmu).arg("--out").arg(target().join("demo")))
                })
                .and_then(|_| {
                    // The critical-speed study of the Wheelset on S1002/UIC60 with Polach
                    // creep, on a local Dask cluster: target/demo/study/bifurcation.png. A
                    // demo starts afresh (a stored study of an older FMU is refused).
                    let _ = std::fs::remove_dir_all(target().join("demo/study"));
                    run(Command::new(&py)
                        .args(["-m", "railfmu", "study", "examples/studies/wheelset_s1002_critical_speed.toml", "--fmu"])
                        .arg(target().join("fmu/Wheelset.fmu"))
                        .arg("--results")
                        .arg(target().join("demo/study")))
                })
        }),
        Some("test") => lint_tools()
            .and_then(|_| run(cargo().args(["fmt", "--all", "--check"])))
            .and_then(|_| run(cargo().args(["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"])))
            .and_then(|_| run(cargo().args(["test", "--workspace"])))
            .and_then(|_| venv())
            .and_then(|py| fmu(&py).map(|_| py))
            .and_then(|py| valgrind().map(|_| py))
            .and_then(|py| run(Command::new(py).args(["-m", "pytest", "tests/python", "-q"]).args(&args[1..]).env("RAILFMU_FMU_DIR", target().join("fmu")))),
        Some("bench") => venv()
            .and_then(|py| fmu(&py))
            .and_then(|_| run(cargo().args(["bench", "--bench", "fmu_step"])))
            .and_then(|_| run(cargo().args(["bench", "--bench", "track"])))
            .and_then(|_| run(cargo().args(["bench", "--bench", "contact"])))
            .and_then(|_| run(cargo().args(["bench", "--bench", "creep"])))
            .and_then(|_| run(cargo().args(["bench", "--bench", "catenary"])))
            .and_then(|_| run(cargo().args(["bench", "--bench", "vehicle"])))
            .and_then(|_| venv())
            .and_then(|py| {
                // The study tool: 1 and 2 Dask workers on a 40-run study, the overhead per run.
                run(Command::new(py)
                    .args(["-m", "railfmu", "bench", "--fmu"])
                    .arg(target().join("fmu/Wheelset.fmu"))
                    .arg("--out")
                    .arg(target().join("bench/study")))
            }),
        _ => Err("usage: cargo xtask fmu | model-description | demo | test [pytest args] | bench".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
