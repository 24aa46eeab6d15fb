"""The reliability harness (tests/harness, issue 15): a C host that dlopens each FMU's
binary and drives it through random call sequences, valgrind, dlopen/dlclose, threads
and long runs. A crash, hang, abort, leak or invalid access fails the test.

The host is compiled here with the system C compiler (``cc``; the test is skipped
with a message where there is none); valgrind is installed by ``cargo xtask test``
where it can be (root and apt), else its test is skipped with a message. CI runs a
few hundred sequences per FMU with fixed seeds; tests/harness/harness.py runs more
(see the README, "Limits and robustness").
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys

import pytest

from conftest import REPO_ROOT, fmu_dir

sys.path.insert(0, str(REPO_ROOT / "tests" / "harness"))
import harness  # noqa: E402

# A small catenary (4 spans of a coarse mesh, statistics over the middle two): the
# preset's 10 spans take a second or more to initialise, which would leave the fuzzer
# a few dozen sequences in CI's time.
SMALL_CATENARY = ["-p", "catenary.spans=4", "-p", "stats.first_span=2", "-p", "stats.last_span=3", "-p", "catenary.element_length=5"]

# sequences in CI, extra host options: the RailVehicle's and the catenary's initialisation
# is the slow part, so their sequences make at most one fmi2ExitInitializationMode each.
MODELS = {
    "Wheelset": dict(sequences=400, fuzz=[], presets=[]),
    "PantographCatenary": dict(sequences=120, fuzz=["-i", "1"], presets=SMALL_CATENARY),
    "RailVehicle": dict(sequences=60, fuzz=["-i", "1"], presets=[]),
}
SEED = 15  # fixed: CI runs the same sequences every time

DO_STEP_OK, ERROR = 0, 3


@pytest.fixture(scope="module")
def host(tmp_path_factory) -> pathlib.Path:
    if harness.compiler() is None:
        pytest.skip("no C compiler (cc) on PATH: the reliability harness cannot be built")
    try:
        return harness.build(tmp_path_factory.mktemp("host"))
    except subprocess.CalledProcessError as e:
        pytest.fail(f"the harness host does not compile:\n{e.stderr}")


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> dict[str, harness.Fmu]:
    root = tmp_path_factory.mktemp("fmus")
    out = {}
    for model in MODELS:
        path = fmu_dir() / f"{model}.fmu"
        assert path.exists(), f"{path} is missing: run `cargo xtask fmu`"
        out[model] = harness.Fmu(path, root / model)
    return out


def run(cmd: list[str], timeout: float) -> tuple[int, dict, str]:
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    return proc.returncode, harness.parse(proc.stdout), proc.stdout + proc.stderr


def test_the_harness_sees_crashes_hangs_and_aborts(host, fmus):
    """Self-test: children that segfault, hang (twice: a slow one runs again) and abort
    are counted and fail the run."""
    rc, r, out = run(fmus["Wheelset"].args(host, "fuzz") + ["-n", "3", "-t", "1", "-X"], timeout=30)
    assert rc == 1, out
    assert (r["crashes"], r["hangs"], r["retried"]) == (2, 1, 1), out
    assert len(r["events"]) == 3, out


@pytest.mark.parametrize("model", MODELS)
def test_random_call_sequences(host, fmus, model):
    """Legal and illegal call orders, NULL and wrong value references, special values on
    every Real/Integer/Boolean and garbage or 1 MiB strings on every String variable,
    mutated and crafted states: no signal, no hang over 10 s, no abort under a 2 GiB
    address-space limit, and no non-finite output with fmi2OK."""
    cfg = MODELS[model]
    cmd = fmus[model].args(host, "fuzz") + ["-n", str(cfg["sequences"]), "-s", str(SEED), "-m", "2048", "-t", "10"] + cfg["fuzz"] + cfg["presets"]
    rc, r, out = run(cmd, timeout=300)
    assert r.get("sequences") == cfg["sequences"], out
    assert (r["crashes"], r["hangs"], r["bad_exits"]) == (0, 0, 0), "\n".join(r["events"]) + f"\nreproduce one with: {' '.join(cmd)} -S <seed> -v"
    assert rc == 0, out
    assert r["ok_non_finite"] == 0, out
    # The sequences reach what they are meant to exercise (else the run proves little).
    st = r["status"]
    assert st["fmi2DoStep"][DO_STEP_OK] >= cfg["sequences"], st["fmi2DoStep"]
    assert st["fmi2ExitInitializationMode"][0] > 0 and st["fmi2SetReal"][ERROR] > 0
    assert st["fmi2DeSerializeFMUstate"][0] > 0 and st["fmi2DeSerializeFMUstate"][ERROR] > 0, st["fmi2DeSerializeFMUstate"]
    assert st["fmi2SetString"][ERROR] > 0 and st["fmi2GetString"][0] > 0


def valgrind_or_skip():
    if shutil.which("valgrind") is None:
        pytest.skip("valgrind is not installed (cargo xtask test installs it with apt-get where it runs as root): memory checks skipped")


def test_valgrind_sees_a_leak_and_an_invalid_read(host, fmus):
    """Self-test of the valgrind options: the host's own lost block and read past a block fail it."""
    valgrind_or_skip()
    rc, _, out = run(harness.valgrind_args() + fmus["Wheelset"].args(host, "cycles") + ["-n", "0", "-X"], timeout=120)
    assert rc == 99, out
    assert "Invalid read" in out and "definitely lost" in out, out


@pytest.mark.parametrize("model", MODELS)
def test_valgrind_life_cycles(host, fmus, model):
    """Instantiate, initialise, step, get/serialize/deserialize/set the state, refused
    calls, terminate, free: 0 bytes definitely or indirectly lost, no invalid access."""
    valgrind_or_skip()
    cycles = "1" if model == "RailVehicle" else "2"
    rc, r, out = run(harness.valgrind_args() + fmus[model].args(host, "cycles") + ["-n", cycles, "-k", "20"] + MODELS[model]["presets"], timeout=300)
    assert rc == 0, out
    assert r["failures"] == 0, out


@pytest.mark.parametrize("model", ["Wheelset", "PantographCatenary"])
def test_dlopen_dlclose_200_times(host, fmus, model):
    """dlopen, an instance through 20 steps, dlclose, 200 times in one process: no crash,
    and resident memory flat over the second half. The heap's top is trimmed or not at
    the instant of a reading, so one instance's worth (a catenary's matrices, about
    700 KiB) comes and goes; a leak of 10 KiB per cycle would add 1 MiB over the last
    100 cycles and fail."""
    rc, r, out = run(fmus[model].args(host, "dlclose") + ["-n", "200", "-k", "20"] + MODELS[model]["presets"], timeout=120)
    assert rc == 0, out
    assert r["cycles"] == 200
    assert r["rss_last_kib"] - r["rss_half_kib"] <= 1024, out


@pytest.mark.parametrize("instances", [2, 8])
@pytest.mark.parametrize("model", MODELS)
def test_instances_on_two_threads_equal_serial_runs(host, fmus, model, instances):
    """Every output of every step, bit for bit; the instances differ in their first input."""
    rc, r, out = run(fmus[model].args(host, "threads") + ["-n", str(instances), "-k", "200"] + MODELS[model]["presets"], timeout=120)
    assert r["failed"] == 0, out
    assert r["distinct_instances"] == instances, out
    assert r["differing"] == 0 and rc == 0, out


def test_wheelset_one_hour_at_one_millisecond(host, fmus):
    """3.6 million steps: resident memory flat after the first tenth, outputs finite."""
    rc, r, out = run(fmus["Wheelset"].args(host, "long") + ["-T", "3600", "-h", "0.001"], timeout=300)
    assert rc == 0, out
    assert r["steps"] == 3_600_000 and r["last_status"] == 0, out
    assert r["non_finite"] == 0 and r["checks"] > 30_000, out
    assert r["rss_max_kib"] - r["rss_warm_kib"] <= 256, out


def test_pantograph_to_the_end_of_the_line(host, fmus):
    """The preset's line (10 spans of 60 m at 250 km/h: 8.64 s): the run ends with a
    discard that sets fmi2Terminated at the end of the line, memory flat, outputs finite."""
    rc, r, out = run(fmus["PantographCatenary"].args(host, "long") + ["-T", "60", "-h", "0.002"], timeout=300)
    assert rc == 0, out
    assert r["last_status"] == 2 and r["terminated"] == 1, out
    assert r["simulated"] == pytest.approx(600 / (250 / 3.6), abs=0.1), out
    assert r["non_finite"] == 0, out
    assert r["rss_max_kib"] - r["rss_warm_kib"] <= 256, out
