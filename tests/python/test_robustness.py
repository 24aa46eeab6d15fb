"""The FMU never takes its host down: what a fuzzer found (issue 15), one case each.

Every case runs in its own process with a time limit, so that an abort (an
allocation failure is one in Rust), a hang or a panic message on the host's
standard error fails the test instead of the session.
"""

from __future__ import annotations

import json
import os
import pathlib
import struct
import subprocess
import sys
import textwrap

import pytest

from conftest import fmu_dir

HERE = pathlib.Path(__file__).resolve().parent
FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR = 0, 1, 2, 3

PRELUDE = textwrap.dedent(
    """
    import ctypes, json, math, os, struct, sys, time, zlib
    sys.path.insert(0, {here!r})
    import fmpy
    from conftest import Wheelset as Instance, LOG
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2Byte, fmi2FMUstate

    NAME = sys.argv[1]
    UNZIPPED = fmpy.extract(sys.argv[2])
    result = {{}}

    def make(values=None, logging_on=True):
        w = Instance(UNZIPPED, instance_name="fuzz")
        assert w.instantiate(logging_on=logging_on) is not None
        w.fmu.setupExperiment(startTime=0.0)
        if values:
            w.set(values)
        return w

    def status(fn, *args):
        try:
            fn(*args)
            return 0
        except FMICallException as e:
            return e.status

    def serialize(w):
        state = w.fmu.getFMUstate()
        return bytes(w.fmu.serializeFMUstate(state))

    def deserialize(w, data):
        buf = (fmi2Byte * len(data)).from_buffer_copy(data)
        state = fmi2FMUstate()
        return w.dll.fmi2DeSerializeFMUstate(w.fmu.component, buf, len(data), ctypes.byref(state))

    def reseal(data, payload):
        # magic 8, version u32, GUID length u32 + GUID, payload length u64, payload, CRC-32.
        glen = struct.unpack_from("<I", data, 12)[0]
        head = data[:16 + glen] + struct.pack("<Q", len(payload)) + payload
        return head + struct.pack("<I", zlib.crc32(head))

    def payload_of(data):
        glen = struct.unpack_from("<I", data, 12)[0]
        return data[16 + glen + 8:-4]

    def errors(w):
        return [r.message for r in w.log() if r.status >= 3]
    """
).format(here=str(HERE))


def run(model: str, body: str, timeout: float = 60) -> dict:
    code = PRELUDE + textwrap.dedent(body) + '\nprint("RESULT " + json.dumps(result), flush=True)\n'
    proc = subprocess.run([sys.executable, "-c", code, model, str(fmu_dir() / f"{model}.fmu")],
                          capture_output=True, text=True, timeout=timeout)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"the host process died (exit code {proc.returncode}):\n{out[-4000:]}"
    assert "panicked" not in proc.stderr, f"a panic message reached the host's stderr:\n{proc.stderr[-2000:]}"
    lines = [l for l in proc.stdout.splitlines() if l.startswith("RESULT ")]
    assert lines, out[-4000:]
    return json.loads(lines[-1][len("RESULT "):])


# --------------------------------------------------------------------------
# Sizes from outside are bounded before anything is allocated
# --------------------------------------------------------------------------

@pytest.mark.parametrize("name, value, pattern", [
    ("catenary.spans", 2147483647, r"catenary\.spans|spans"),
    ("catenary.span_length", 1e12, r"span_length|longer than"),
    ("catenary.span_length", 1e308, r"span_length|longer than"),
    ("catenary.element_length", 1e-308, r"element_length"),
])
def test_sizes_of_the_catenary_are_refused_before_allocation(name, value, pattern):
    res = run("PantographCatenary", f"""
        w = make()
        t = time.time()
        st = status(w.set, {{{name!r}: {value!r}}})
        if st == 0:
            w.fmu.enterInitializationMode()
            st = status(w.fmu.exitInitializationMode)
        result.update(status=st, seconds=time.time() - t, errors=errors(w))
    """)
    assert res["status"] == FMI_ERROR, res
    assert res["seconds"] < 5, res
    assert any(__import__("re").search(pattern, e) for e in res["errors"]), res


def test_too_many_droppers_are_refused_quickly():
    res = run("PantographCatenary", """
        w = make({"catenary.droppers": ",".join(str(0.02 * (k + 1)) for k in range(2000))})
        t = time.time()
        w.fmu.enterInitializationMode()
        result.update(status=status(w.fmu.exitInitializationMode), seconds=time.time() - t, errors=errors(w))
    """)
    assert res["status"] == FMI_ERROR and res["seconds"] < 5, res
    assert any("droppers" in e for e in res["errors"]), res


def test_declared_bounds_of_the_catenary_sizes():
    from fmpy import read_model_description
    md = read_model_description(str(fmu_dir() / "PantographCatenary.fmu"))
    v = {x.name: x for x in md.modelVariables}
    assert v["catenary.spans"].max is not None and float(v["catenary.spans"].max) <= 1000
    assert v["catenary.span_length"].max is not None and float(v["catenary.span_length"].max) <= 1000
    assert v["pantograph.aero_coefficient"].unit == "N.s2/m2" or v["pantograph.aero_coefficient"].declaredType.unit == "N.s2/m2"


# --------------------------------------------------------------------------
# Crafted FMU states
# --------------------------------------------------------------------------

def test_crafted_lengths_in_a_state_with_a_valid_checksum_are_refused():
    """Every plausible length field of the model's state set to 2^40, the CRC
    recomputed: each deserialization is an fmi2Error, none aborts."""
    res = run("PantographCatenary", """
        w = make(); w.fmu.enterInitializationMode(); w.fmu.exitInitializationMode()
        w.fmu.doStep(0.0, 0.01)
        data = serialize(w)
        payload = payload_of(data)
        candidates = [i for i in range(0, len(payload) - 8)
                      if 0 < struct.unpack_from("<Q", payload, i)[0] <= 1_000_000]
        step = max(1, len(candidates) // 150)
        statuses = []
        for i in candidates[::step]:
            p = bytearray(payload); p[i:i + 8] = struct.pack("<Q", 1 << 40)
            statuses.append(deserialize(w, reseal(data, bytes(p))))
        result.update(n=len(statuses), statuses=sorted(set(statuses)), intact=deserialize(w, data))
    """, timeout=120)
    assert res["n"] > 10 and res["intact"] == FMI_OK, res
    # A changed byte may still make a valid state; what must never happen is an abort.
    assert FMI_ERROR in res["statuses"] and set(res["statuses"]) <= {FMI_OK, FMI_ERROR}, res


@pytest.mark.parametrize("name, value", [
    ("speed", float("nan")), ("material.nu", float("nan")), ("solver.max_step", 0.0), ("wheelset.mass", -1.0),
])
def test_a_restored_state_is_checked_like_set_real(name, value):
    res = run("Wheelset", f"""
        w = make(); w.fmu.enterInitializationMode(); w.fmu.exitInitializationMode()
        w.fmu.doStep(0.0, 0.01)
        data = serialize(w)
        payload = bytearray(payload_of(data))
        # Instance header: state u32, tolerance (bool, f64), start f64, stop (bool, f64),
        # time f64, last successful time f64, terminated bool, count u64; then the variables.
        off = 4 + 9 + 8 + 9 + 8 + 8 + 1 + 8
        for v in w.md.modelVariables:
            if v.name == {name!r}:
                struct.pack_into("<d", payload, off, float({str(value)!r}))
                break
            off += dict(Real=8, Integer=4, Boolean=1).get(v.type) or 8 + struct.unpack_from("<Q", payload, off)[0]
        result.update(status=deserialize(w, reseal(data, bytes(payload))), errors=errors(w))
    """)
    assert res["status"] == FMI_ERROR, res
    assert any(name in e for e in res["errors"]), res


def test_a_state_with_a_nan_state_variable_is_refused():
    res = run("Wheelset", """
        w = make(); w.fmu.enterInitializationMode(); w.fmu.exitInitializationMode()
        w.fmu.doStep(0.0, 0.01)
        data = serialize(w)
        payload = bytearray(payload_of(data))
        y = w.fmu.getReal([w.vr("wheelset[1].y")])[0]
        at = payload.find(struct.pack("<d", y), 60)
        struct.pack_into("<d", payload, at, float("nan"))
        result.update(found=at > 0, status=deserialize(w, reseal(data, bytes(payload))), errors=errors(w))
    """)
    assert res["found"] and res["status"] == FMI_ERROR, res


# --------------------------------------------------------------------------
# The work of one call is bounded
# --------------------------------------------------------------------------

@pytest.mark.parametrize("model, values", [("Wheelset", {}), ("PantographCatenary", {"speed": 0.0}), ("RailVehicle", {})])
def test_a_huge_communication_step_returns_quickly(model, values):
    res = run(model, f"""
        w = make({values!r}); w.fmu.enterInitializationMode(); w.fmu.exitInitializationMode()
        t = time.time()
        st = w.dll.fmi2DoStep(w.fmu.component, 0.0, 1e9, 1)
        result.update(status=st, seconds=time.time() - t,
                      reached=w.fmu.getRealStatus(2) if st == 2 else None,
                      messages=[r.message for r in w.log() if r.status >= 2])
    """)
    assert res["status"] == FMI_DISCARD and res["seconds"] < 20, res
    assert 0.0 <= res["reached"] < 1e9, res
    assert any("internal steps" in e for e in res["messages"]), res


# --------------------------------------------------------------------------
# Files: what is not a regular file, or too large, is refused before reading
# --------------------------------------------------------------------------

FILE_PARAMETERS = [
    ("Wheelset", "track.file"), ("Wheelset", "track.irregularities"), ("Wheelset", "wheel.profile"),
    ("Wheelset", "rail.profile"), ("PantographCatenary", "catenary.file"), ("PantographCatenary", "pantograph.file"),
    ("RailVehicle", "vehicle.file"),
]


@pytest.mark.parametrize("model, name", FILE_PARAMETERS)
@pytest.mark.parametrize("special", ["fifo", "zero", "directory", "huge"])
def test_special_files_are_refused(tmp_path, model, name, special):
    suffix = {"wheel.profile": ".prw", "rail.profile": ".prr", "track.file": ".csv",
              "track.irregularities": ".csv"}.get(name, ".json")
    if special == "fifo":
        path = tmp_path / f"pipe{suffix}"
        os.mkfifo(path)
    elif special == "directory":
        path = tmp_path / f"folder{suffix}"
        path.mkdir()
    elif special == "huge":
        path = tmp_path / f"huge{suffix}"
        with open(path, "wb") as f:
            f.truncate(300 << 20)  # sparse: costs no disk
    else:  # a name the reader accepts, for /dev/zero
        path = tmp_path / f"zero{suffix}"
        path.symlink_to("/dev/zero")
    if name == "wheel.profile":
        extra = {}
    else:
        extra = {"wheel.profile": "S1002"} if name == "rail.profile" else {}
    res = run(model, f"""
        w = make({extra!r})
        t = time.time()
        st = status(w.set, {{{name!r}: {str(path)!r}}})
        if st == 0:
            w.fmu.enterInitializationMode()
            st = status(w.fmu.exitInitializationMode)
        result.update(status=st, seconds=time.time() - t, errors=errors(w))
    """, timeout=30)
    assert res["status"] == FMI_ERROR and res["seconds"] < 10, res
    assert any("not a regular file" in e or "larger than" in e for e in res["errors"]), res


# --------------------------------------------------------------------------
# Values that used to reach a panic (its message on the host's stderr) are refused
# by their declared range; a panic's silence is tested in fmi/tests/panic_hook.rs.
# --------------------------------------------------------------------------

def test_a_rail_head_radius_of_1e308_is_refused_by_its_range():
    res = run("Wheelset", """
        w = make()
        result.update(status=status(w.set, {"rail.head_radius": 1e308}), errors=errors(w))
    """)
    assert res["status"] == FMI_ERROR and any("rail.head_radius" in e and "maximum" in e for e in res["errors"]), res
