"""PantographCatenary.fmu: bad input is a clear error, running off the catenary a
fmi2Discard, never a crash.

Each error case runs in a subprocess (a crash would fail the test, not the session)
and reads the FMU's messages from fmpy's default logger on standard output.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys

import fmpy
import pytest

from conftest import fmu_dir

NAME = "PantographCatenary"


@pytest.fixture(scope="module")
def fmu() -> pathlib.Path:
    path = fmu_dir() / f"{NAME}.fmu"
    assert path.is_file(), f"{path} is missing: build it with `cargo xtask fmu`"
    return path


SCRIPT = '''
import sys, json
from fmpy.fmi2 import FMU2Slave
from fmpy import read_model_description, extract
fmu, values, step = sys.argv[1], json.loads(sys.argv[2]), float(sys.argv[3])
d = extract(fmu); md = read_model_description(d)
var = {v.name: v for v in md.modelVariables}
s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="PantographCatenary", instanceName="pc")
s.instantiate(loggingOn=True)
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
try:
    for name, value in values.items():
        v = var[name]
        if v.type == "String":
            s.setString([v.valueReference], [value])
        elif v.type == "Integer":
            s.setInteger([v.valueReference], [int(value)])
        else:
            s.setReal([v.valueReference], [float(value)])
    s.exitInitializationMode()
except Exception as e:
    print("STATUS error", e)
    sys.exit(0)
t = 0.0
while t < 60.0:
    try:
        status = s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
    except Exception as e:  # fmpy raises on fmi2Discard and worse
        print("STATUS step failed at", t, ":", e)
        sys.exit(0)
    if status not in (None, 0):
        print("STATUS step", status, "at", t)
        sys.exit(0)
    t += step
print("STATUS ok")
'''


def run(fmu, values: dict, step: float = 0.1) -> str:
    import json
    p = subprocess.run([sys.executable, "-c", SCRIPT, str(fmu), json.dumps(values), str(step)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, f"the process crashed (rc {p.returncode}):\n{p.stdout}\n{p.stderr}"
    return p.stdout + p.stderr


@pytest.mark.parametrize("values,expect", [
    ({"preset": "EN50318-1999"}, "unknown preset"),
    ({"catenary.spans": 0}, "spans must be at least 1"),
    ({"catenary.droppers": "10, 5, 20"}, "must increase"),
    ({"catenary.droppers": "5, 30, 65"}, "outside the span"),
    ({"speed": -10.0}, "below its minimum"),
    ({"contact.formulation": "XCF"}, "ECF, CCF"),
    ({"pantograph.start_position": 700.0}, "not on the catenary"),
    ({"catenary.wires": "rigid"}, "linearised, exact"),
    ({"solver.rho_inf": 1.5}, "solver.rho_inf"),
    ({"catenary.file": "lines/none.json"}, "catenary.file: "),
    # A pantograph file is no line file: the message names the file and the key.
    ({"catenary.file": "pantographs/EN50318-2002.json"}, "EN50318-2002.json: unknown field `masses`"),
    ({"pantograph.file": "lines/EN50318-2002.json"}, "pantograph.file: "),
])
def test_bad_input_is_a_clear_error(fmu, values, expect):
    out = run(fmu, values)
    assert "STATUS error" in out, out
    assert expect in out, f"expected the message to contain {expect!r}:\n{out}"


def test_running_off_the_catenary_discards(fmu):
    # From 590 m at 100 m/s the contact point leaves the 600 m line at t = 0.1 s.
    out = run(fmu, {"pantograph.start_position": 590.0, "speed": 100.0}, step=0.05)
    assert "STATUS step failed at 0.05" in out and "(discard)" in out, out
    assert "ran off the modelled catenary" in out, out


def test_the_start_is_a_static_equilibrium(fmu):
    # At (almost) zero speed nothing moves: the pantograph starts at rest on the wire.
    # At the first support the wire is above its mean height, where the uplift is
    # 120 N, so the force is a little less: 120 N − K·Δz with K ≈ 49 N/m, Δz ≈ 35 mm.
    r = fmpy.simulate_fmu(str(fmu), stop_time=0.5, output_interval=0.1, start_values={"speed": 1e-3},
                          output=["contact.force", "pantograph.base_force", "contact_wire.uplift"])
    f = r["contact.force"]
    assert 116.0 < f[0] < 120.0, f
    assert abs(f[-1] - f[0]) < 0.05, f
    assert abs(r["pantograph.base_force"][-1] - f[-1]) < 0.05
    assert abs(r["contact_wire.uplift"][-1]) < 1e-4


def test_constraint_contact_is_bounded_and_agrees_with_the_penalty_contact(fmu):
    """CCF (Lagrange multiplier, default rho_inf = 0) over the whole EN 50318 run at
    300 km/h: the multiplier stays bounded, and the filtered force has the penalty
    contact's mean within 1 % and its standard deviation within 15 % (a rigid
    contact follows the wire's kinks at the clamps more closely than a 50 kN/m
    spring does)."""
    v = 300 / 3.6
    stop = round(365.0 / v / 0.01) * 0.01
    names = ["stats.mean", "stats.std", "stats.max", "stats.min", "contact.force"]
    runs = {f: fmpy.simulate_fmu(str(fmu), stop_time=stop, output_interval=0.01,
                                 start_values={"speed": v, "contact.formulation": f}, output=names)
            for f in ("ECF", "CCF")}
    ecf, ccf = ({n: float(r[n][-1]) for n in names[:4]} for r in (runs["ECF"], runs["CCF"]))
    assert abs(max(abs(runs["CCF"]["contact.force"]))) < 2000.0
    assert abs(ccf["stats.mean"] - ecf["stats.mean"]) < 0.01 * ecf["stats.mean"], (ecf, ccf)
    assert abs(ccf["stats.std"] - ecf["stats.std"]) < 0.15 * ecf["stats.std"], (ecf, ccf)
    assert 0.0 < ccf["stats.min"] < ccf["stats.max"] < 300.0, ccf


def test_exact_wires_give_the_linearised_statistics(fmu):
    """catenary.wires = exact (geometrically exact wires, modified Newton) against the
    default linearised wires at 250 km/h: the same statistics within 1 N."""
    v = 250 / 3.6
    stop = round(365.0 / v / 0.01) * 0.01
    names = ["stats.mean", "stats.std", "stats.max", "stats.min"]
    res = {w: fmpy.simulate_fmu(str(fmu), stop_time=stop, output_interval=0.01,
                                start_values={"speed": v, "catenary.wires": w}, output=names)
           for w in ("linearised", "exact")}
    for n in names:
        a, b = float(res["linearised"][n][-1]), float(res["exact"][n][-1])
        assert abs(a - b) < 1.0, f"{n}: linearised {a:.3f} N, exact {b:.3f} N"


def _slave(fmu, name, formulation):
    from fmpy.fmi2 import FMU2Slave
    from fmpy import extract, read_model_description
    d = extract(str(fmu))
    md = read_model_description(d)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=NAME, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.enterInitializationMode()
    s.setString([vr["contact.formulation"]], [formulation])
    s.exitInitializationMode()
    return s, [vr[n] for n in ("contact.force", "pantograph.head_z", "contact_wire.uplift", "stats.std")]


def _advance(s, refs, t0, steps, h=0.01):
    out = []
    for k in range(steps):
        s.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        out.append(s.getReal(refs))
    return out


@pytest.mark.parametrize("formulation", ["ECF", "CCF"])
def test_fmu_state_restores_and_moves_to_a_fresh_instance_bit_identically(fmu, formulation):
    """fmi2GetFMUstate after 0.3 s, 0.2 s more, fmi2SetFMUstate, the same 0.2 s again:
    identical outputs; the serialised state continues identically in a fresh instance.
    (CCF runs the dissipative generalised-α, whose pseudo-accelerations are state.)"""
    a, refs = _slave(fmu, "a", formulation)
    _advance(a, refs, 0.0, 30)
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    first = _advance(a, refs, 0.3, 20)
    a.setFMUstate(state)
    again = _advance(a, refs, 0.3, 20)
    assert first == again
    b, _ = _slave(fmu, "b", formulation)
    restored = b.deSerializeFMUstate(blob)
    b.setFMUstate(restored)
    assert _advance(b, refs, 0.3, 20) == first
    for s, st in ((a, state), (b, restored)):
        s.freeFMUstate(st)
        s.terminate()
        s.freeInstance()


def initialised(fmu, start: dict, stop_time=None):
    """An instance initialised with `start` (and the stop time given to
    fmi2SetupExperiment): (slave, value references by name, status of
    fmi2ExitInitializationMode, the messages it logged with debug logging off)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from conftest import log_for, make_callbacks
    d = extract(str(fmu))
    md = read_model_description(d)
    var = {v.name: v for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=NAME, instanceName="pc")
    cb, env = make_callbacks()
    s.callbacks = cb  # kept alive with the instance
    s.instantiate(callbacks=cb, loggingOn=False)
    s.setupExperiment(startTime=0.0, stopTime=stop_time)
    s.enterInitializationMode()
    for name, value in start.items():
        v = var[name]
        (s.setInteger if v.type == "Integer" else s.setReal)([v.valueReference], [value])
    status = s.exitInitializationMode()
    return s, d, var, status, log_for(env)


def test_values_in_force_read_back_as_the_line_and_pantograph_files(fmu):
    """The parameters left at -1 ("the line's", "the pantograph's") publish the value
    in force as `<name>.used`: those of the preset's shipped line and pantograph files
    (read here from the FMU's resources, not from the FMU), and an override where set."""
    import json
    s, d, var, status, _ = initialised(fmu, {"contact_wire.tension": 21000.0, "pantograph.m1": 8.0})
    line = json.loads((pathlib.Path(d) / "resources" / "lines" / "EN50318-2002.json").read_text())
    pan = json.loads((pathlib.Path(d) / "resources" / "pantographs" / "EN50318-2002.json").read_text())
    expected = {
        "catenary.spans": sum(g["count"] for g in line["spans"]),
        "catenary.span_length": line["spans"][0]["length"],
        "contact_wire.mass_per_length": line["contact_wire"]["mass_per_length"],
        "contact_wire.tension": 21000.0,
        "contact_wire.EA": line["contact_wire"]["EA"],
        "contact_wire.EI": line["contact_wire"]["EI"],
        "messenger_wire.tension": line["messenger_wire"]["tension"],
        "messenger_wire.EI": line["messenger_wire"]["EI"],
        "catenary.encumbrance": line["supports"][0]["encumbrance"],
        "catenary.contact_wire_height": line["contact_wire_height"],
        "dropper.stiffness": line["droppers"]["stiffness"],
        "steady_arm.stiffness": line["steady_arm"]["stiffness"],
        "messenger_support.stiffness": line["messenger_support"]["stiffness"],
        "damping.alpha": line["damping"]["alpha"],
        "damping.beta": line["damping"]["beta"],
        "catenary.element_length": line["element_length"],
        "stats.first_span": line["evaluated_spans"][0],
        "stats.last_span": line["evaluated_spans"][1],
        "pantograph.masses": len(pan["masses"]),
        "pantograph.m1": 8.0,
        "pantograph.k1": pan["masses"][0]["stiffness"],
        "pantograph.c2": pan["masses"][1]["damping"],
        "pantograph.static_uplift": pan["static_uplift"],
        "pantograph.aero_coefficient": pan["aero_coefficient"],
        "solver.rho_inf": 1.0,
    }
    try:
        assert status == 0
        for name, x in expected.items():
            v = var[f"{name}.used"]
            assert v.causality == "calculatedParameter", name
            got = (s.getInteger if v.type == "Integer" else s.getReal)([v.valueReference])[0]
            assert got == x, f"{name}.used = {got}, expected {x}"
    finally:
        s.terminate()
        s.freeInstance()


def test_stop_time_beyond_the_line_is_a_warning(fmu):
    """A stop time at which the pantograph would have run past the line at its start
    speed: fmi2ExitInitializationMode returns fmi2Warning and logs, with debug logging
    off, the line's length and the time at which the pantograph reaches its end
    (600 m from 0 at 100 m/s: 6 s). A stop time before that: fmi2OK and no message."""
    s, _, _, status, log = initialised(fmu, {"speed": 100.0}, stop_time=10.0)
    s.terminate()
    s.freeInstance()
    warnings = [r.message for r in log if r.status == 1]
    assert status == 1, [str(r) for r in log]
    assert any("(600.00 m) at t = 6.000 s" in w and "stop time 10" in w for w in warnings), [str(r) for r in log]
    s, _, _, status, log = initialised(fmu, {"speed": 100.0}, stop_time=5.9)
    s.terminate()
    s.freeInstance()
    assert status == 0 and not [r for r in log if r.status == 1], [str(r) for r in log]
