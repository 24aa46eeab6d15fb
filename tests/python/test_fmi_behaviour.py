"""FMI 2.0 Co-Simulation behaviour of Wheelset.fmu, driven through fmpy's
low-level API (fmpy.fmi2.FMU2Slave) and, for the error cases, through ctypes
in a subprocess so that a crash (segfault, abort, Rust panic across the FFI
boundary) shows up as a failed test instead of killing the test session.

Bit-identity is checked with np.array_equal: no tolerance.
"""

from __future__ import annotations

import json
import math
import pathlib
import re
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

from fmpy.fmi2 import fmi2LastSuccessfulTime, fmi2Terminated

HERE = pathlib.Path(__file__).resolve().parent

FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR, FMI_FATAL = 0, 1, 2, 3, 4

STATE_OUTPUTS = ["wheelset[1].y", "wheelset[1].yaw", "wheelset[1].vy", "wheelset[1].yaw_rate"]


def log_text(records) -> str:
    return "\n".join(str(r) for r in records) or "(nothing logged)"


# ---------------------------------------------------------------------------
# Start values and parameters
# ---------------------------------------------------------------------------


def test_start_values_reach_outputs_at_t0(make_wheelset):
    w = make_wheelset()
    w.init({"init.y": 0.003, "init.yaw": 0.001})
    assert w.get1("wheelset[1].y") == 0.003
    assert w.get1("wheelset[1].yaw") == 0.001
    assert w.get1("distance") == 0.0
    assert w.get1("wheelset[1].omega") == pytest.approx(30.0 / 0.46, rel=1e-3)
    assert w.get1("wheelset.mass") == 1813.0
    assert w.get1("init.y") == 0.003


def test_defaults_give_centred_wheelset(make_wheelset):
    w = make_wheelset()
    w.init()
    for name in STATE_OUTPUTS:
        assert w.get1(name) == 0.0, name
    out = w.run(0.2, 1e-3, ["wheelset[1].y", "wheelset[1].yaw"])
    assert np.all(np.isfinite(out))
    assert np.max(np.abs(out)) < 1e-9, "a centred wheelset on tangent track should stay centred"


def test_mass_parameter_changes_response(make_wheelset):
    names = ["wheelset[1].y", "wheelset[1].yaw"]
    a = make_wheelset("a").init({"init.y": 0.003}).run(1.0, 1e-3, names)
    b = make_wheelset("b").init({"init.y": 0.003, "wheelset.mass": 2.0 * 1813.0}).run(1.0, 1e-3, names)
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    assert a[0, 0] == b[0, 0] == 0.003
    assert np.max(np.abs(a[:, 0] - b[:, 0])) > 1e-6, "doubling wheelset.mass did not change y(t)"


def test_load_parameter_changes_calculated_parameters(make_wheelset):
    calc = ["contact.a", "contact.b", "creep.f11", "creep.f22", "creep.f23"]
    w1 = make_wheelset("nominal").init()
    # doubling the frame load and the wheelset mass doubles the static wheel load
    w2 = make_wheelset("heavy").init({"wheelset.load": 2.0 * 91307.0, "wheelset.mass": 2.0 * 1813.0})
    c1, c2 = np.array(w1.get(calc)), np.array(w2.get(calc))
    assert np.all(np.isfinite(c1)) and np.all(c1 > 0), dict(zip(calc, c1))
    # Hertz: at the same curvatures both semi-axes grow like N^(1/3) (a/b stays, so do
    # Kalker's C_ij); f11 = f22 = G·ab·C and f23 = G·(ab)^(3/2)·C23 grow like N^(2/3) and N.
    expected = [2 ** (1 / 3), 2 ** (1 / 3), 2 ** (2 / 3), 2 ** (2 / 3), 2.0]
    assert c2 / c1 == pytest.approx(expected, rel=1e-9), dict(zip(calc, c2 / c1))


def test_speed_input_sets_distance(make_wheelset):
    w = make_wheelset()
    w.init({"speed": 20.0})
    w.run(1.0, 1e-3, ["distance"])
    assert w.get1("distance") == pytest.approx(20.0, rel=1e-9)
    w.set({"speed": 40.0})  # inputs are settable while stepping
    w.run(1.5, 1e-3, ["distance"])
    assert w.get1("distance") == pytest.approx(40.0, rel=1e-9)


def test_simulate_fmu_default_experiment_style(wheelset_unzipped):
    from fmpy import simulate_fmu

    res = simulate_fmu(str(wheelset_unzipped), start_time=0.0, stop_time=1.0, output_interval=1e-3,
                       start_values={"init.y": 0.002},
                       output=["wheelset[1].y", "distance", "wheelset[1].left.Q"])
    assert len(res) == 1001
    assert res["time"][-1] == pytest.approx(1.0)
    assert res["wheelset[1].y"][0] == 0.002
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name])), name


# ---------------------------------------------------------------------------
# Reset, FMU state, determinism
# ---------------------------------------------------------------------------


def test_reset_reproduces_first_run_bit_identically(make_wheelset):
    w = make_wheelset()
    names = w.real_outputs()
    w.init({"init.y": 0.003})
    first = w.run(1.0, 1e-3, names)
    w.fmu.terminate()
    w.reset()
    w.init({"init.y": 0.003})
    second = w.run(1.0, 1e-3, names)
    assert np.array_equal(first, second), "run after fmi2Reset differs from the first run"


def test_reset_restores_start_values(make_wheelset):
    w = make_wheelset()
    w.init({"init.y": 0.003, "wheelset.mass": 2500.0})
    w.run(0.1, 1e-3, ["wheelset[1].y"])
    w.reset()
    w.init()
    assert w.get1("wheelset[1].y") == 0.0, "fmi2Reset did not restore init.y's start value"
    assert w.get1("wheelset.mass") == 1813.0, "fmi2Reset did not restore wheelset.mass's start value"


def test_get_set_fmu_state_bit_identical(make_wheelset):
    w = make_wheelset()
    names = w.real_outputs()
    w.init({"init.y": 0.003})
    w.run(0.5, 1e-3, names)
    state = w.fmu.getFMUstate()
    ref = w.run(1.0, 1e-3, names)
    w.fmu.setFMUstate(state)
    w.time = 0.5
    again = w.run(1.0, 1e-3, names)
    assert np.array_equal(ref, again), "fmi2SetFMUstate + rerun differs"
    # the state can be restored more than once
    w.fmu.setFMUstate(state)
    w.time = 0.5
    assert np.array_equal(ref, w.run(1.0, 1e-3, names))
    w.fmu.freeFMUstate(state)


def test_serialize_deserialize_same_instance(make_wheelset):
    w = make_wheelset()
    names = w.real_outputs()
    w.init({"init.y": 0.003})
    w.run(0.5, 1e-3, names)
    state = w.fmu.getFMUstate()
    blob = w.fmu.serializeFMUstate(state)
    assert isinstance(blob, bytes) and len(blob) > 0
    ref = w.run(1.0, 1e-3, names)
    restored = w.fmu.deSerializeFMUstate(blob)
    w.fmu.setFMUstate(restored)
    w.time = 0.5
    again = w.run(1.0, 1e-3, names)
    assert np.array_equal(ref, again), "deserialized state + rerun differs"
    # deserializing into an existing state object (re-use) works as well
    reused = w.fmu.deSerializeFMUstate(blob, state)
    w.fmu.setFMUstate(reused)
    w.time = 0.5
    assert np.array_equal(ref, w.run(1.0, 1e-3, names))
    w.fmu.freeFMUstate(restored)
    w.fmu.freeFMUstate(reused)


def test_serialized_state_moves_to_a_fresh_instance(make_wheelset):
    a = make_wheelset("origin")
    names = a.real_outputs()
    a.init({"init.y": 0.003, "wheelset.mass": 2000.0})
    a.run(0.5, 1e-3, names)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    ref = a.run(1.0, 1e-3, names)

    b = make_wheelset("target")
    b.init()  # default parameters: the state must carry everything
    s = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(s)
    b.fmu.freeFMUstate(s)
    b.time = 0.5
    assert b.get1("wheelset.mass") == 2000.0, "parameters are not part of the serialized state"
    got = b.run(1.0, 1e-3, names)
    assert np.array_equal(ref, got), "second instance continues differently after deserialization"


def test_two_instances_stepped_alternately(make_wheelset):
    names = make_wheelset("probe").real_outputs()
    ref_a = make_wheelset("ref_a").init({"init.y": 0.002}).run(1.0, 1e-3, names)
    ref_b = make_wheelset("ref_b").init({"init.y": 0.004, "speed": 45.0}).run(1.0, 1e-3, names)
    assert not np.array_equal(ref_a, ref_b)

    a = make_wheelset("a").init({"init.y": 0.002})
    b = make_wheelset("b").init({"init.y": 0.004, "speed": 45.0})
    vrs = [a.vr(n) for n in names]
    rows_a, rows_b = [a.get_reals(vrs)], [b.get_reals(vrs)]
    for k in range(1000):
        assert a.do_step(1e-3, k * 1e-3) == FMI_OK
        rows_a.append(a.get_reals(vrs))
        assert b.do_step(1e-3, k * 1e-3) == FMI_OK
        rows_b.append(b.get_reals(vrs))
    assert np.array_equal(ref_a, np.array(rows_a)), "instance a disturbed by instance b"
    assert np.array_equal(ref_b, np.array(rows_b)), "instance b disturbed by instance a"


def test_two_instances_in_two_threads(make_wheelset):
    names = make_wheelset("probe").real_outputs()
    starts = [{"init.y": 0.002}, {"init.y": 0.004, "speed": 45.0}]
    refs = [make_wheelset(f"ref{i}").init(sv).run(2.0, 1e-3, names) for i, sv in enumerate(starts)]
    ws = [make_wheelset(f"thread{i}").init(sv) for i, sv in enumerate(starts)]
    results: dict[int, np.ndarray] = {}
    errors: list[BaseException] = []
    barrier = threading.Barrier(2)

    def worker(i):
        try:
            barrier.wait()
            results[i] = ws[i].run(2.0, 1e-3, names)
        except BaseException as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert not errors, errors
    for i in range(2):
        assert np.array_equal(refs[i], results[i]), f"thread {i} result differs from the separate run"


def test_variable_communication_step_sizes(make_wheelset):
    pattern = [1e-3, 5e-3, 0.3e-3, 20e-3]
    w = make_wheelset("variable")
    w.init({"init.y": 0.003})
    vr_y = w.vr("wheelset[1].y")
    times, ys = [0.0], [w.get_reals([vr_y])[0]]
    t, k = 0.0, 0
    while t < 2.0:
        h = pattern[k % len(pattern)]
        status = w.do_step(h, t)
        assert status == FMI_OK, f"doStep(t={t}, h={h}) -> {status}: {log_text(w.log())}"
        t += h
        k += 1
        lst = w.fmu.getRealStatus(fmi2LastSuccessfulTime)
        assert math.isclose(lst, t, rel_tol=0, abs_tol=1e-12), f"lastSuccessfulTime {lst} != {t}"
        times.append(t)
        ys.append(w.get_reals([vr_y])[0])
    ys = np.array(ys)
    assert np.all(np.isfinite(ys))
    assert w.get1("distance") == pytest.approx(30.0 * t, rel=1e-9)

    # every communication point above lies on a 0.1 ms grid: compare with a fine fixed-step run
    ref = make_wheelset("fixed").init({"init.y": 0.003}).run(round(t, 10), 1e-4, ["wheelset[1].y"])[:, 0]
    idx = np.rint(np.array(times) / 1e-4).astype(int)
    diff = np.max(np.abs(ref[idx] - ys))
    scale = max(np.max(np.abs(ref)), 1e-6)
    # the internal solver is adaptive (relative tolerance 1e-6): 0.1 % of the amplitude is ample
    assert diff <= 1e-3 * scale, f"variable-step y(t) deviates by {diff:.3g} m from the 0.1 ms run (scale {scale:.3g} m)"


# ---------------------------------------------------------------------------
# Status inquiry and Discard
# ---------------------------------------------------------------------------


def test_status_after_normal_step(make_wheelset):
    w = make_wheelset()
    w.init()
    assert w.do_step(1e-3, 0.0) == FMI_OK
    assert w.fmu.getRealStatus(fmi2LastSuccessfulTime) == 0.0 + 1e-3
    assert w.fmu.getBooleanStatus(fmi2Terminated) is False
    assert w.do_step(2.5e-3, 1e-3) == FMI_OK
    assert math.isclose(w.fmu.getRealStatus(fmi2LastSuccessfulTime), 1e-3 + 2.5e-3, rel_tol=0, abs_tol=1e-15)
    assert w.fmu.getBooleanStatus(fmi2Terminated) is False


def test_discard_when_lateral_limit_exceeded(make_wheelset):
    """A wheelset without primary suspension (primary.kx = primary.ky = 0) at
    100 m/s hunts with a growing amplitude: released at 2 mm it soon passes
    limit.y = 5 mm and the step must end in fmi2Discard."""
    w = make_wheelset("discard")
    w.init({"speed": 100.0, "init.y": 0.002, "limit.y": 0.005, "primary.kx": 0.0, "primary.ky": 0.0})
    t, h = 0.0, 0.01
    status = FMI_OK
    while t < 10.0 - 1e-9:
        status = w.do_step(h, t)
        if status != FMI_OK:
            break
        assert w.fmu.getBooleanStatus(fmi2Terminated) is False
        t += h
    assert status == FMI_DISCARD, (
        f"expected fmi2Discard once |y| > limit.y, got status {status} at t={t}; "
        f"y={w.get1('wheelset[1].y')}; log:\n{log_text(w.log())}")
    lst = w.fmu.getRealStatus(fmi2LastSuccessfulTime)
    assert t <= lst < t + h, f"lastSuccessfulTime {lst} not in [{t}, {t + h})"
    assert w.fmu.getBooleanStatus(fmi2Terminated) is True
    recs = [r for r in w.log() if r.status in (FMI_WARNING, FMI_DISCARD, FMI_ERROR)]
    assert any(re.search(r"limit|\by\b|lateral", r.message, re.I) for r in recs), \
        "no clear message about the lateral limit was logged:\n" + log_text(w.log())
    assert np.isfinite(w.get1("wheelset[1].y"))


def test_reason_of_a_discard_reaches_a_user_without_debug_logging(make_wheelset):
    """With loggingOn = false only errors are logged: the Discard's reason is not, so
    the error of the next call that Step Failed refuses must repeat it."""
    w = make_wheelset("quiet")
    assert w.instantiate(logging_on=False) is not None
    w.init({"speed": 100.0, "init.y": 0.002, "limit.y": 0.005, "primary.kx": 0.0, "primary.ky": 0.0})
    t, h = 0.0, 0.01
    while w.do_step(h, t) == FMI_OK:
        t += h
        assert t < 10.0, "the hunting wheelset never reached limit.y"
    assert not any(r.status == FMI_DISCARD for r in w.log()), "the Discard was logged with logging off"
    assert w.fmu.getBooleanStatus(fmi2Terminated) is True, "a flange climb ends the run"
    assert w.dll.fmi2DoStep(w.fmu.component, w.fmu.getRealStatus(fmi2LastSuccessfulTime), h, 1) == FMI_ERROR
    errors = [r.message for r in w.log() if r.status == FMI_ERROR]
    assert errors and re.search(r"not allowed in state Step Failed: the step from t = .* discarded at t = .*limit\.y.*"
                                r"cannot continue", errors[-1]), log_text(w.log())


# ---------------------------------------------------------------------------
# Error cases, each in its own process
# ---------------------------------------------------------------------------

PRELUDE = textwrap.dedent(
    """
    import ctypes, json, math, sys
    sys.path.insert(0, {here!r})
    from conftest import Wheelset, make_callbacks, LOG
    from fmpy.fmi1 import FMICallException
    
    UNZIPPED = sys.argv[1]
    SO = UNZIPPED + "/binaries/linux64/Wheelset.so"
    result = {{}}

    def status_of(fn, *args):
        try:
            fn(*args)
            return 0
        except FMICallException as e:
            return e.status

    def done():
        result["log"] = [dict(instance=r.instance, status=r.status, category=r.category, message=r.message)
                         for r in LOG]
        print("RESULT " + json.dumps(result), flush=True)
    """
).format(here=str(HERE))


def run_case(unzipped, body: str, timeout: float = 120) -> dict:
    code = PRELUDE + textwrap.dedent(body) + "\ndone()\n"
    proc = subprocess.run([sys.executable, "-c", code, str(unzipped)],
                          capture_output=True, text=True, timeout=timeout)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, (
        f"the subprocess died with exit code {proc.returncode} "
        f"({'signal ' + str(-proc.returncode) if proc.returncode < 0 else 'error'}):\n{out[-6000:]}")
    assert "panicked" not in proc.stderr, f"Rust panic reported on stderr:\n{proc.stderr[-4000:]}"
    lines = [l for l in proc.stdout.splitlines() if l.startswith("RESULT ")]
    assert lines, f"no RESULT line:\n{out[-6000:]}"
    res = json.loads(lines[-1][len("RESULT "):])
    res["_stdout"], res["_stderr"] = proc.stdout, proc.stderr
    return res


def fmt_log(res) -> str:
    return "\n".join(f"  [{r['status']}] {r['instance']!r} {r['category']!r}: {r['message']}"
                     for r in res["log"]) or "  (nothing logged)"


def assert_logged(res, pattern: str, min_status: int = FMI_ERROR):
    """A non-empty message at status >= min_status that matches `pattern` was logged."""
    rx = re.compile(pattern, re.I)
    hits = [r for r in res["log"] if r["status"] >= min_status and r["message"].strip() and rx.search(r["message"])]
    assert hits, f"no log message with status >= {min_status} matching /{pattern}/; log:\n{fmt_log(res)}"
    return hits


def test_error_nan_and_inf_speed(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        for i, bad in enumerate([float("nan"), float("inf"), float("-inf")]):
            w = Wheelset(UNZIPPED, instance_name=f"nan{i}")
            w.init()
            result[f"status{i}"] = status_of(w.set, {"speed": bad})
            w.free()
        w = Wheelset(UNZIPPED, instance_name="nan_init")
        w.instantiate()
        w.fmu.setupExperiment(startTime=0.0)
        result["status_before_init"] = status_of(w.set, {"speed": float("nan")})
        w.free()
    """)
    for key in ("status0", "status1", "status2", "status_before_init"):
        assert res[key] == FMI_ERROR, f"{key}: setReal(speed=non-finite) -> {res[key]}\n{fmt_log(res)}"
    assert_logged(res, r"speed")
    assert_logged(res, r"nan|finite|inf")


# Error cases that need one call on an instance in a given state: the setup, the
# call whose status is recorded, and what the log must mention.
SIMPLE_ERRORS = {
    "negative speed": ("w.init()", 'status_of(w.set, {"speed": -1.0})', r"speed"),
    "negative communication step": ("w.init()", "w.do_step(-1e-3, 0.0)", r"step"),
    "doStep before initialization": ("w.instantiate()", "w.do_step(1e-3, 0.0)", r"doStep|initiali|state|mode"),
    "exit initialization without enter": (
        "w.instantiate(); w.fmu.setupExperiment(startTime=0.0)",
        "status_of(w.fmu.exitInitializationMode)",
        r"ExitInitializationMode|initiali|state|mode",
    ),
}


@pytest.mark.parametrize("case", list(SIMPLE_ERRORS))
def test_error_simple_cases(wheelset_unzipped, case):
    setup, call, pattern = SIMPLE_ERRORS[case]
    res = run_case(wheelset_unzipped, f"""
        w = Wheelset(UNZIPPED)
        {setup}
        result["status"] = {call}
        w.free()
    """)
    assert res["status"] == FMI_ERROR, fmt_log(res)
    assert_logged(res, pattern)


def test_error_wrong_guid(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        w = Wheelset(UNZIPPED)
        comp = w.instantiate(guid="{wrong-%s%n%d-guid}")
        result["null"] = comp is None
        # fmpy's high-level instantiate raises on NULL
        from fmpy.fmi2 import FMU2Slave
        f = FMU2Slave(guid="{wrong}", unzipDirectory=UNZIPPED, modelIdentifier="Wheelset", instanceName="x")
        cb, _ = make_callbacks()
        try:
            f.instantiate(callbacks=cb)
            result["raised"] = False
        except Exception as e:
            result["raised"] = "instantiate" in str(e)
        w.free()
    """)
    assert res["null"] is True, "fmi2Instantiate accepted a wrong GUID"
    assert res["raised"] is True
    hits = assert_logged(res, r"guid")
    for h in hits:
        if "wrong-" in h["message"]:
            assert "{wrong-%s%n%d-guid}" in h["message"], f"GUID not echoed verbatim: {h['message']!r}"


def test_error_missing_resources_folder(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        w = Wheelset(UNZIPPED)
        comp = w.instantiate(resource_uri="file:///nonexistent/railfmu/resources")
        result["null"] = comp is None
        if comp is not None:
            w.free()
    """)
    assert res["null"] is True, "fmi2Instantiate accepted a non-existent resources folder"
    assert_logged(res, r"resource")


NULL_ARGS_BODY = """
    lib = ctypes.CDLL(SO)
    inst = lib.fmi2Instantiate
    inst.restype = ctypes.c_void_p
    inst.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                     ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
    from fmpy import read_model_description
    import pathlib
    md = read_model_description(UNZIPPED)
    guid = md.guid.encode()
    res_uri = pathlib.Path(UNZIPPED, "resources").as_uri().encode()
    cb, _ = make_callbacks()
    args = dict(name=b"x", type=1, guid=guid, res=res_uri)
    args[{which!r}] = {value}
    # loggingOn = fmi2False: errors must be logged all the same
    comp = inst(args["name"], args["type"], args["guid"], args["res"], ctypes.addressof(cb), 0, 0)
    result["null"] = comp is None
    if comp is not None:
        lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
        lib.fmi2FreeInstance(comp)
"""


@pytest.mark.parametrize("which,value,pattern", [
    ("name", "None", r"instance\s*name|instanceName|name"),
    ("guid", "None", r"guid"),
    ("res", "None", r"resource"),
    ("type", "0", r"type|model\s*exchange|co-?simulation"),
], ids=["null_instance_name", "null_guid", "null_resource_location", "model_exchange_type"])
def test_error_instantiate_bad_arguments(wheelset_unzipped, which, value, pattern):
    res = run_case(wheelset_unzipped, NULL_ARGS_BODY.format(which=which, value=value))
    assert res["null"] is True, f"fmi2Instantiate with {which}={value} did not return NULL"
    assert_logged(res, pattern)


def test_instantiate_without_callbacks_or_logger_does_not_crash(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        from fmpy import read_model_description
        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
        from fmpy import calloc, free
        import pathlib
        lib = ctypes.CDLL(SO)
        inst = lib.fmi2Instantiate
        inst.restype = ctypes.c_void_p
        inst.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                         ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
        lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
        lib.fmi2SetReal.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t,
                                    ctypes.POINTER(ctypes.c_double)]
        md = read_model_description(UNZIPPED)
        guid = md.guid.encode()
        res_uri = pathlib.Path(UNZIPPED, "resources").as_uri().encode()
        # 1. no callback struct at all: NULL, nothing to log to
        result["null_callbacks"] = inst(b"x", 1, guid, res_uri, None, 0, 0) is None
        # 2. a callback struct without a logger: either NULL or a working instance, never a crash
        cb = fmi2CallbackFunctions()
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        comp = inst(b"x", 1, b"{wrong}", res_uri, ctypes.addressof(cb), 0, 1)
        result["no_logger_wrong_guid_null"] = comp is None
        comp = inst(b"x", 1, guid, res_uri, ctypes.addressof(cb), 0, 1)
        if comp is not None:
            speed = [v.valueReference for v in md.modelVariables if v.name == "speed"][0]
            vr = (ctypes.c_uint * 1)(speed)
            val = (ctypes.c_double * 1)(float("nan"))
            result["no_logger_nan_status"] = lib.fmi2SetReal(comp, vr, 1, val)
            lib.fmi2FreeInstance(comp)
        result["ok"] = True
    """)
    assert res["ok"] is True
    assert res["null_callbacks"] is True, "fmi2Instantiate with functions == NULL did not return NULL"
    assert res["no_logger_wrong_guid_null"] is True
    if "no_logger_nan_status" in res:
        assert res["no_logger_nan_status"] == FMI_ERROR


def test_free_instance_null_is_noop(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        lib = ctypes.CDLL(SO)
        lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
        lib.fmi2FreeInstance.restype = None
        lib.fmi2FreeInstance(None)
        lib.fmi2FreeInstance(None)
        result["ok"] = True
    """)
    assert res["ok"] is True


def test_error_deserialize_garbage_and_truncated_state(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        import random
        w = Wheelset(UNZIPPED, instance_name="origin")
        w.init({"init.y": 0.001})
        w.run(0.01, 1e-3)
        good = w.fmu.serializeFMUstate(w.fmu.getFMUstate())
        w.free()
        result["size"] = len(good)
        rnd = random.Random(1234)
        flipped = bytearray(good)
        flipped[len(good) // 2] ^= 0x40
        cases = {
            "garbage": bytes(rnd.randrange(256) for _ in range(max(len(good), 64))),
            "garbage_short": b"\\x00\\x01garbage",
            "half": good[: len(good) // 2],
            "minus_one": good[:-1],
            "one_byte": good[:1],
            "trailing_byte": good + b"\\x00",
            "flipped_bit": bytes(flipped),
            "good": good,  # control: the intact blob deserializes
        }
        for key, blob in cases.items():
            w = Wheelset(UNZIPPED, instance_name=key)  # a fresh instance per case
            w.init()
            result[key] = status_of(w.fmu.deSerializeFMUstate, blob)
            w.free()
    """)
    assert res["size"] > 0
    for key in ("garbage", "garbage_short", "half", "minus_one", "one_byte", "trailing_byte", "flipped_bit"):
        assert res[key] == FMI_ERROR, f"deSerializeFMUstate({key}) -> {res[key]}\n{fmt_log(res)}"
    assert res["good"] == FMI_OK, fmt_log(res)
    for key in ("garbage", "half", "minus_one", "trailing_byte", "flipped_bit"):
        recs = [r for r in res["log"] if r["instance"] == key and r["status"] >= FMI_ERROR]
        assert recs and all(r["message"].strip() for r in recs), f"{key}: no error logged\n{fmt_log(res)}"
    assert_logged(res, r"state|serial")


def test_error_get_real_invalid_value_reference(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        w = Wheelset(UNZIPPED)
        w.init()
        bad = max(v.valueReference for v in w.md.modelVariables) + 1000
        result["bad_vr"] = bad
        result["status"] = status_of(w.fmu.getReal, [bad])
        result["status_mixed"] = status_of(w.fmu.getReal, [w.vr("wheelset[1].y"), 4294967295])
        result["status_set"] = status_of(w.fmu.setReal, [bad], [1.0])
        w.free()
    """)
    assert res["status"] == FMI_ERROR, fmt_log(res)
    assert res["status_mixed"] == FMI_ERROR, fmt_log(res)
    assert res["status_set"] == FMI_ERROR, fmt_log(res)
    assert_logged(res, r"value\s*reference|valueReference|\bvr\b|reference|" + str(res["bad_vr"]))


def test_error_set_fixed_parameter_after_initialization(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        w = Wheelset(UNZIPPED)
        w.init()
        result["status"] = status_of(w.set, {"wheelset.mass": 2000.0})
        result["status_bool"] = status_of(w.set, {"creep.saturation": False})
        w.free()
        w = Wheelset(UNZIPPED, instance_name="second")
        w.init()
        w.run(0.01, 1e-3)
        result["status_after_steps"] = status_of(w.set, {"track.radius": 1000.0})
        result["mass"] = Wheelset.get1(w, "wheelset.mass")
        w.free()
    """)
    assert res["status"] == FMI_ERROR, fmt_log(res)
    assert res["status_bool"] == FMI_ERROR, fmt_log(res)
    assert res["status_after_steps"] == FMI_ERROR, fmt_log(res)
    assert res["mass"] == 1813.0
    assert_logged(res, r"wheelset\.mass|fixed|parameter|initiali")


def test_error_set_output(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        w = Wheelset(UNZIPPED)
        w.init()
        result["status"] = status_of(w.set, {"wheelset[1].y": 0.01})
        result["status_calc"] = status_of(w.set, {"creep.f11": 1.0})
        w.free()
    """)
    assert res["status"] == FMI_ERROR, fmt_log(res)
    assert res["status_calc"] == FMI_ERROR, fmt_log(res)
    assert_logged(res, r"output|wheelset\[1\]\.y|calculated|cannot|not settable|causality")


def test_format_characters_in_instance_name_come_through_verbatim(wheelset_unzipped):
    res = run_case(wheelset_unzipped, """
        w = Wheelset(UNZIPPED, instance_name="bad%s%n%d")
        w.init()
        result["status"] = status_of(w.set, {"speed": float("nan")})
        result["step_status"] = w.do_step(-1.0, 0.0)
        w.free()
    """)
    assert res["status"] == FMI_ERROR
    assert res["step_status"] == FMI_ERROR
    recs = [r for r in res["log"] if r["status"] >= FMI_ERROR]
    assert recs, "no error message logged"
    for r in recs:
        assert r["instance"] == "bad%s%n%d", f"instance name not passed verbatim: {r['instance']!r}"
        if "bad" in r["message"]:
            assert "bad%s%n%d" in r["message"], f"instance name mangled in message: {r['message']!r}"
    assert any("bad%s%n%d" in (r["instance"] + r["message"]) for r in recs)


def test_state_taken_before_initialization_restores(make_wheelset):
    """A state saved while the parameters are still being set (here a curve radius
    that initialization would reject) serializes and restores; the instance then
    initializes normally once the parameter is corrected."""
    w = make_wheelset()
    try:
        assert w.instantiate() is not None
        w.fmu.setupExperiment(startTime=0.0)
        w.set({"track.radius": 5.0})
        state = w.fmu.getFMUstate()
        restored = w.fmu.deSerializeFMUstate(w.fmu.serializeFMUstate(state))
        w.fmu.setFMUstate(restored)
        w.fmu.freeFMUstate(state)
        w.fmu.freeFMUstate(restored)
        w.set({"track.radius": 1200.0})
        w.fmu.enterInitializationMode()
        w.fmu.exitInitializationMode()
        assert w.do_step(1e-3) == FMI_OK
    finally:
        w.free()
