"""RailVehicle.fmu (the Manchester benchmark vehicle 1 on S1002/UIC60 1:40) through
fmpy: static equilibrium, suspensions in series, steady curving against the closed
forms, flange contact in a tight curve, derailment, FMU states and communication
steps, bad input.

Every reference value is computed here from the vehicle file's data and textbook
formulas (weight shares, springs in series, the uncompensated acceleration, Nadal).
"""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Terminated

from conftest import FMI_DISCARD, FMI_ERROR, FMI_OK, Wheelset as Slave, fmu_dir

G = 9.80665
NAME = "RailVehicle"


@pytest.fixture(scope="module")
def unzipped(rail_vehicle_unzipped) -> pathlib.Path:
    return rail_vehicle_unzipped


@pytest.fixture(scope="module")
def vehicle(unzipped) -> dict:
    return json.loads((unzipped / "resources" / "vehicles" / "manchester.json").read_text())


@pytest.fixture
def make(unzipped):
    created = []

    def factory(name="vehicle"):
        s = Slave(unzipped, instance_name=name)
        created.append(s)
        return s

    yield factory
    for s in created:
        try:
            s.free()
        except Exception:
            pass


def masses(vehicle):
    return {b["name"]: b["mass"] for b in vehicle["bodies"]}


def element(vehicle, name):
    return next(e for e in vehicle["elements"] if e["name"] == name)


WHEELS = [f"wheelset[{i}].{side}" for i in range(1, 5) for side in ("left", "right")]


def test_static_wheel_loads_are_the_weight_shares(make, vehicle):
    v = make().init()
    total = sum(masses(vehicle).values()) * G
    q = np.array(v.get([f"{w}.Q" for w in WHEELS]))
    np.testing.assert_allclose(q, total / 8, rtol=1e-3)
    # At rest on tangent track the wheels are unloaded by nothing and far from Nadal.
    assert np.abs(v.get([f"{w}.dQQ" for w in WHEELS])).max() < 1e-3
    assert v.get1("vehicle.wheelsets") == 4
    # Prud'homme's limit from the static axle load.
    assert v.get1("wheelset[1].prudhomme_limit") == pytest.approx(10e3 + 2 * total / 8 / 3, rel=1e-3)


@pytest.mark.parametrize("formulation", ["ECF", "ECF-online"])
def test_elastic_contact_carries_the_static_loads(make, vehicle, formulation):
    """The elastic contact (z and roll of each wheelset free, Hertz penetration of every
    contact point): the nominal configuration sinks each wheelset by the Hertz approach
    of its static load, so the vehicle starts at rest on its wheels with the weight
    shares (0.1 %), on the ECF table and through the online search, and stays there
    running (a wrong approach would drop or throw the wheelsets on their 240 Hz
    contact springs). At the start the vertical share of the spin creep forces, which
    the approach leaves out, is not yet balanced (0.13 %); the wheelsets settle within
    a few milliseconds to the weight shares to 10⁻⁶. (The centred S1002 sunk into
    UIC60 at 1:40 touches a second tread zone too: two points per wheel.)"""
    v = make(formulation).init({"contact.formulation": formulation})
    total = sum(masses(vehicle).values()) * G
    names = [f"{w}.Q" for w in WHEELS]
    q = v.run(0.3, 1e-3, names)
    np.testing.assert_allclose(q, total / 8, rtol=3e-3)
    np.testing.assert_allclose(q[-100:].mean(axis=0), total / 8, rtol=1e-6)


def test_elastic_contact_curves_as_the_constraint_contact(make):
    """Steady curving (R = 1200 m, 150 mm cant, 40 m/s) with the elastic contact on the
    ECF table gives the constraint contact's response: the leading wheelset's lateral
    displacement and track shift force within 1 %, every wheel load within 0.5 %; and
    the augmented formulation with the elastic contact the embedding's (0.1 %)."""
    start = {"speed": 40.0, "track.radius": 1200.0, "track.superelevation": 0.15}
    names = ["wheelset[1].y", "wheelset[1].sumY", *(f"{w}.Q" for w in WHEELS)]
    ccf = make("ccf").init(start).run(1.0, 1e-3, names)[-1]
    ecf = make("ecf").init({**start, "contact.formulation": "ECF"}).run(1.0, 1e-3, names)[-1]
    assert ecf[0] == pytest.approx(ccf[0], rel=0.01), f"y1 {ecf[0] * 1e3:.3f} vs {ccf[0] * 1e3:.3f} mm"
    assert ecf[1] == pytest.approx(ccf[1], rel=0.01), f"ΣY1 {ecf[1]:.0f} vs {ccf[1]:.0f} N"
    np.testing.assert_allclose(ecf[2:], ccf[2:], rtol=5e-3)
    # The augmented formulation with the elastic contact: the same state.
    aug = make("ecf augmented").init({**start, "contact.formulation": "ECF", "formulation": "augmented"}).run(1.0, 1e-3, names)[-1]
    np.testing.assert_allclose(aug, ecf, rtol=1e-3)


@pytest.mark.parametrize("motor", [True, False], ids=["motor on the bogie", "no reaction"])
def test_traction_reaction_shifts_load_between_the_axles(make, vehicle, tmp_path, motor):
    """A bogie with both axles driven by frame-mounted motors (the vehicle file's
    `motor`), axlebox springs at axle height: the motors' reaction 2T pitches the frame,
    and its vertical springs at ±a hand the leading axle T/a less load and the trailing
    one T/a more (the rail's traction forces act through the wheelsets' centres, which
    the prescribed forward motion holds). Without a reaction in the vehicle, no load
    moves."""
    a, r, torque = 1.28, 0.46, 2000.0
    body = lambda name, x: {"name": name, "role": "wheelset", "mass": 1813, "inertia": [1120, 112, 1120], "x": x, **({"motor": "bogie"} if motor else {})}
    spring = lambda name, x: {"name": name, "type": "spring_damper", "between": ["bogie", name.replace("primary", "wheelset")], "at": [x, 1.0, r], "mirror": True,
                              "stiffness": [31.391e6, 3.884e6, 1.22e6], "damping": [15e3, 2e3, 4e3]}
    bogie = {
        "name": "motor bogie",
        "bodies": [{"name": "bogie", "role": "bogie", "mass": 2615, "inertia": [1722, 1476, 3067], "x": 0.0, "height": r}, body("wheelset1", a), body("wheelset2", -a)],
        "elements": [spring("primary1", a), spring("primary2", -a)],
        "contact": vehicle["contact"],
    }
    path = tmp_path / "bogie.json"
    path.write_text(json.dumps(bogie))
    v = make().init({"vehicle.file": str(path), "speed": 10.0, "traction_torque[1]": torque, "traction_torque[2]": torque})
    axle = [f"wheelset[{i}].{side}.Q" for i in (1, 2) for side in ("left", "right")]
    q = v.run(2.0, 1e-3, axle)[-1]
    front, rear = q[0] + q[1], q[2] + q[3]
    weight = (2615 + 2 * 1813) * G
    assert front + rear == pytest.approx(weight, rel=1e-4)
    shift = (rear - front) / 2
    expected = torque / a if motor else 0.0
    assert shift == pytest.approx(expected, abs=0.01 * torque / a), f"{shift:.1f} N vs {expected:.1f} N"


def test_pantograph_force_lowers_the_roof_by_the_springs_in_series(make, vehicle):
    """1 kN on the roof right over the rear bogie: the rigid carbody hands all of it to
    that bogie's two secondary springs, and the bogie to its four axlebox springs, so
    the roof sinks by F/(2 k_s) + F/(4 k_p); the front bogie carries none of it."""
    v = make().init({"speed": 10.0, "pantograph.force": 1000.0})
    # The dampers take the carbody's bounce and pitch (about 1 Hz, 13 % damped) down.
    v.run(10.0, 0.01, ["pantograph.base_z"])
    z = v.get1("pantograph.base_z")
    panto_x = vehicle["pantograph"]["at"][0]
    bogie = next(b for b in vehicle["bodies"] if b["role"] == "bogie" and abs(b["x"] - panto_x) < 1e-9)
    assert bogie["name"] == "bogie2"
    ks = element(vehicle, "secondary2")["stiffness"][2]
    kp = element(vehicle, "primary3")["stiffness"][2]
    expected = -1000.0 * (1 / (2 * ks) + 1 / (4 * kp))
    # The secondary longitudinal springs below the carbody's centre of gravity resist
    # its pitch a little (0.4 %).
    assert z == pytest.approx(expected, rel=0.01), f"{z * 1e3:.4f} mm vs {expected * 1e3:.4f} mm"


def uncompensated(speed, radius, h, rail_distance=1.5):
    s = h / rail_distance
    return speed**2 / radius * math.sqrt(1 - s * s) - G * s


@pytest.mark.parametrize("speed", [34.30, 45.0])
def test_steady_curving_lateral_forces_carry_the_uncompensated_acceleration(make, vehicle, speed):
    """R = 1200 m, h = 150 mm: the rails' lateral forces on all wheels together equal
    the vehicle's mass times the uncompensated acceleration in the plane of the track,
    V²/R cos θ − g sin θ (zero at the balance speed √(gRh/G) = 34.30 m/s)."""
    radius, h = 1200.0, 0.15
    v = make().init({"speed": speed, "track.radius": radius, "track.superelevation": h})
    v.run(12.0, 0.01, ["wheelset[1].y"])
    sum_y = sum(v.get([f"wheelset[{i}].sumY" for i in range(1, 5)]))
    total_mass = sum(masses(vehicle).values())
    expected = total_mass * uncompensated(speed, radius, h)
    scale = max(abs(expected), total_mass * G * h / 1.5)
    assert abs(sum_y - expected) < 0.01 * scale, f"ΣY = {sum_y:.0f} N, M·a = {expected:.0f} N"


def test_tight_curve_flanges_the_leading_outer_wheel(make):
    """R = 300 m, h = 150 mm at 15 m/s: the leading wheelset runs to the outer rail (the
    right one of a left-hand curve) and leans on its flange root, far steeper than the
    tread (about 2°); its angle of attack steers it outwards."""
    v = make().init({"speed": 15.0, "track.radius": 300.0, "track.superelevation": 0.15})
    v.run(6.0, 0.01, ["wheelset[1].y"])
    angle, yq, y, yaw = v.get(["wheelset[1].right.contact_angle", "wheelset[1].right.YQ", "wheelset[1].y", "wheelset[1].yaw"])
    assert angle > math.radians(30), f"contact angle {math.degrees(angle):.1f}°"
    assert y < -5e-3, f"y = {y * 1e3:.2f} mm"
    # Under-radial: the leading axle points out of the curve (yaw to the right, negative).
    assert yaw < -1.28 / 300, f"angle of attack {yaw * 1e3:.2f} mrad"
    assert 0.3 < yq < math.tan(angle), f"Y/Q = {yq:.3f}"
    assert v.get1("derailment.nadal_margin") > 0
    # In steady curving the 2 m sliding mean of Y/Q (EN 14363) is Y/Q itself.
    assert v.get1("wheelset[1].right.YQ_2m") == pytest.approx(yq, rel=1e-3)
    assert v.get1("derailment.YQ_2m") >= yq * (1 - 1e-3)


def test_a_large_lateral_rail_shift_derails_with_a_discard(make):
    """The rails under the leading wheelset jump 30 mm to the left, beyond what the
    flange can follow: the step ends with fmi2Discard and says why, and fmi2Terminated."""
    v = make().init({"speed": 10.0})
    v.run(0.2, 0.01, ["wheelset[1].y"])
    v.set({"wheelset[1].left.rail.dy": -0.03, "wheelset[1].right.rail.dy": -0.03})
    status = v.do_step(0.01)
    assert status == FMI_DISCARD
    text = " ".join(r.message for r in v.log())
    assert "derailment" in text and "wheelset1" in text, text
    assert v.fmu.getBooleanStatus(fmi2Terminated) is True


def test_synthetic_irregularities_fade_in_from_the_leading_wheelset(make, vehicle):
    """A synthetic record starts at the leading wheelset's initial station and fades in
    over its run-in (50 m by default): on FRA4, rough enough to flange the vehicle,
    every wheel starts with its static load (ideal track under every wheelset), and
    over the first 6 m (the window at most 1.3 % of the record) the loads stay within
    5 % of it. With `runin=0` the full record is under the wheelsets at t = 0: they
    start off their equilibria with unequal loads (the trailing wheelsets used to
    start unloaded on their flanges, and the first step was discarded)."""
    total = sum(masses(vehicle).values()) * G
    names = [f"{w}.Q" for w in WHEELS]
    faded = make("faded").init({"speed": 30.0, "track.irregularities": "FRA4:seed=1"})
    np.testing.assert_allclose(faded.get(names), total / 8, rtol=1e-3)
    q = faded.run(0.2, 1e-3, names)
    assert np.abs(q / (total / 8) - 1).max() < 0.05
    full = make("full").init({"speed": 30.0, "track.irregularities": "FRA4:seed=1:runin=0"})
    assert np.abs(np.array(full.get(names)) / (total / 8) - 1).max() > 0.2


def test_flange_impacts_on_rough_track_are_integrated_through(make):
    """On FRA4 track at 30 m/s the leading wheelset's flange strikes the rail at
    3.70 s (the contact angle jumps past 0.4 rad): the step used to fall below a
    nanosecond there and end with fmi2Discard, where the CCF table's second
    derivatives jumped from row to row. Now the run goes on, with the default
    tolerance and BDF2."""
    v = make().init({"speed": 30.0, "track.irregularities": "FRA4:seed=1"})
    angles = v.run(3.8, 1e-3, [f"wheelset[1].{side}.contact_angle" for side in ("left", "right")])
    assert v.time == pytest.approx(3.8)
    assert angles[-200:].max() > 0.4, "the flange impact is in the run"


@pytest.mark.parametrize("variant", [{}, {"contact.formulation": "ECF"}, {"longitudinal": "free"}, {"formulation": "augmented", "longitudinal": "free"}], ids=["CCF", "ECF", "free", "augmented-free"])
def test_fmu_state_restores_bit_identically(make, variant):
    """A state taken mid-run and restored (in place, and serialized into a fresh
    instance) continues bit for bit, the outputs read right after the restore
    included, and serializes under 64 kB; with either contact formulation and with
    the free forward motion in both formulations (a deserialized state takes the
    free layout of the coordinates)."""
    start = {"speed": 30.0, "init.y": 2e-3, "track.irregularities": "ERRI-low:seed=3", **variant}
    v = make().init(start)
    names = ["wheelset[1].y", "wheelset[4].left.Q", "carbody.acc_y.front", "pantograph.base_z"]
    v.run(0.3, 1e-3, names)
    state = v.fmu.getFMUstate()
    first = v.run(0.6, 1e-3, names)
    v.fmu.setFMUstate(state)
    v.time = 0.3
    again = v.run(0.6, 1e-3, names)
    np.testing.assert_array_equal(first, again)
    bytes_ = v.fmu.serializeFMUstate(state)
    assert len(bytes_) < 64 * 1024, f"{len(bytes_)} bytes"
    fresh = make("fresh").init(start)
    fresh.fmu.setFMUstate(fresh.fmu.deSerializeFMUstate(bytes_))
    fresh.time = 0.3
    np.testing.assert_array_equal(first, fresh.run(0.6, 1e-3, names))


@pytest.mark.parametrize("h", [5e-4, 3e-3])
def test_any_communication_step_gives_the_same_response(make, h):
    names = ["wheelset[1].y", "carbody.y"]
    ref = make("ref").init({"init.y": 3e-3})
    other = make("other").init({"init.y": 3e-3})
    a = ref.run(0.6, 1e-3, names)[-1]
    b = other.run(0.6, h, names)[-1]
    np.testing.assert_allclose(b, a, atol=2e-6)


def failed_initialization(v, start) -> list[str]:
    """Initializes with `start`, which must fail with fmi2Error; the messages logged."""
    v.instantiate()
    v.fmu.setupExperiment(startTime=0.0)
    v.set(start)
    v.fmu.enterInitializationMode()
    assert v.dll.fmi2ExitInitializationMode(v.fmu.component) == FMI_ERROR
    return [r.message for r in v.log()]


@pytest.mark.parametrize(
    "start, pattern",
    [
        ({"vehicle.file": "vehicles/none.json"}, "vehicle.file"),
        ({"creep.law": "magic"}, "creep.law"),
        ({"wheel.profile": "nonsense"}, "contact.wheel"),
        ({"track.radius": 5.0}, "track.radius"),
    ],
)
def test_bad_parameters_fail_initialization_with_a_message(make, start, pattern):
    messages = failed_initialization(make(), start)
    assert any(pattern in m for m in messages), messages


def test_a_garbled_vehicle_file_names_the_file_the_key_and_the_reason(make, vehicle, tmp_path):
    bad = dict(vehicle)
    bad["bodies"] = [dict(b) for b in vehicle["bodies"]]
    bad["bodies"][1]["mass"] = -5
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad))
    text = " ".join(failed_initialization(make(), {"vehicle.file": str(path)}))
    assert "bad.json" in text and "bodies[1] (bogie1).mass = -5" in text, text


COSIM = r"""
import json, sys
from libcosimpy.CosimLogging import log_output_level, CosimLogLevel
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimSlave import CosimLocalSlave
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy._internal import get_last_error_message
fmu, step_ns = sys.argv[1], int(sys.argv[2])
log_output_level(CosimLogLevel.DEBUG)
ex = CosimExecution.from_step_size(step_size=step_ns)
idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="vehicle"))
res = {"index": idx, "error": get_last_error_message() if idx < 0 else ""}
if idx >= 0:
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    last = CosimObserver.create_last_value()
    ex.add_observer(observer=last)
    ex.real_initial_value(idx, refs["init.y"], 0.002)
    ok = ex.simulate_until(target_time=int(0.5e9))
    res["ok"] = bool(ok)
    res["error"] = "" if ok else get_last_error_message()
    res["s"], res["y"], res["q"] = last.last_real_values(idx, [refs["vehicle.s"], refs["wheelset[1].y"], refs["wheelset[1].left.Q"]])
print("RESULT " + json.dumps(res), flush=True)
"""


@pytest.mark.parametrize("step", [1e-3, 5e-4], ids=["1ms", "0.5ms"])
def test_libcosim_runs_the_vehicle(step):
    import re
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, "-c", COSIM, str(fmu_dir() / f"{NAME}.fmu"), str(int(round(step * 1e9)))],
                          capture_output=True, text=True, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-4000:]
    problems = [l for l in out.splitlines() if re.search(r"\[(warning|error|fatal)\]", l, re.IGNORECASE)]
    assert not problems, "\n".join(problems[:20])
    assert "Parsing finished successfully" in out
    res = json.loads([l for l in out.splitlines() if l.startswith("RESULT ")][-1][7:])
    assert res["index"] >= 0 and res["ok"], res["error"]
    # 30 m/s for 0.5 s from the initial station 20 m; the wheel load near its share.
    assert res["s"] == pytest.approx(20.0 + 15.0, rel=1e-9)
    assert abs(res["y"]) < 0.005 and 40e3 < res["q"] < 70e3


def trend(t, v):
    """The slope a of v ≈ c + a·t + A sin ωt + B cos ωt, ω chosen by least squares over
    0.2–3 Hz: the carbody oscillates on its undamped longitudinal secondary springs
    (about 0.7 Hz) when the tractive force sets in, which a straight line would take
    for acceleration."""
    best = None
    for f in np.linspace(0.2, 3.0, 281):
        w = 2 * math.pi * f
        m = np.column_stack([np.ones_like(t), t, np.sin(w * t), np.cos(w * t)])
        coef, res, *_ = np.linalg.lstsq(m, v, rcond=None)
        r = float(np.sum((m @ coef - v) ** 2))
        if best is None or r < best[0]:
            best = (r, coef[1])
    return best[1]


@pytest.mark.parametrize("formulation", ["embedding", "augmented"])
@pytest.mark.parametrize("torque, grade, resistance", [(5e3, 0.0, 0.0), (0.0, 0.01, 0.0), (0.0, 0.0, 2e3), (-4e3, 0.01, 1e3)],
                         ids=["traction", "grade", "resistance", "braking-uphill"])
def test_free_forward_motion_follows_newton(make, vehicle, tmp_path, torque, grade, resistance, formulation):
    """longitudinal = free: the forward acceleration is the tractive force 4T/r less the
    grade's g·sin(atan g)·M and the running resistance, over the translating mass plus
    the wheelsets' rotary inertia 4·Iyy/r² (rolling without slip to a creepage of 1e-3),
    in both formulations (the augmented one finds each body's station as the foot of
    its centre of gravity on the track)."""
    start = {"longitudinal": "free", "speed": 20.0, "formulation": formulation}
    for i in range(1, 5):
        start[f"traction_torque[{i}]"] = torque
    if grade:
        layout = tmp_path / "grade.csv"
        layout.write_text(f"s,curvature,superelevation,grade\n0,0,0,{grade}\n3000,0,0,{grade}\n")
        start["track.file"] = str(layout)
    if resistance:
        modified = dict(vehicle, running_resistance={"body": "carbody", "a": resistance, "b": 0.0, "c": 0.0})
        path = tmp_path / "vehicle.json"
        path.write_text(json.dumps(modified))
        start["vehicle.file"] = str(path)
    v = make().init(start)
    rows = v.run(3.0, 0.01, ["vehicle.speed", "wheelset[1].left.r"])
    t = np.arange(len(rows)) * 0.01
    late = t > 0.5
    accel = trend(t[late], rows[late, 0])
    r = rows[-1, 1]
    mass = sum(masses(vehicle).values())
    iyy = next(b for b in vehicle["bodies"] if b["role"] == "wheelset")["inertia"][1]
    theta = math.atan(grade)
    expected = (4 * torque / r - mass * G * math.sin(theta) - resistance) / (mass + 4 * iyy / r**2)
    assert accel == pytest.approx(expected, rel=0.005, abs=1e-4), f"{accel:.5f} vs {expected:.5f} m/s²"


def test_traction_rods_hold_the_bogies_on_a_grade(make, vehicle, tmp_path):
    """Traction rods (distance joints) from the carbody to each bogie frame, level
    with the frame's centre of gravity: with formulation = augmented the frames lose
    their prescribed stations to the rods. Put on a 2 % grade, each rod at once pulls
    its frame up the slope with the frame's weight component along the track,
    m_b·g·sin(atan 0.02) (the springs are still undeflected; 1 %). The rods act 1.2 m
    below the carbody's centre of gravity and pitch it, which hands part of the load
    to the stiff axlebox springs over the next second (the split is statically
    indeterminate), so only the first instant has a closed form. On level track the
    rods carry nothing. The embedding, whose coordinates cannot express the rods,
    refuses the vehicle with a message."""
    modified = dict(vehicle)
    bogies = [b for b in vehicle["bodies"] if b["role"] == "bogie"]
    modified["joints"] = [
        {"name": f"traction rod {b['name']}", "type": "distance", "between": ["carbody", b["name"]], "at": [[b["x"] + 1.2, 0.0, b["height"]], [b["x"], 0.0, b["height"]]]}
        for b in bogies
    ]
    path = tmp_path / "rods.json"
    path.write_text(json.dumps(modified))
    grade = 0.02
    layout = tmp_path / "grade.csv"
    layout.write_text(f"s,curvature,superelevation,grade\n0,0,0,{grade}\n3000,0,0,{grade}\n")
    start = {"vehicle.file": str(path), "track.file": str(layout), "speed": 20.0}
    names = ["joint[1].force", "joint[2].force", "joint[3].force"]
    forces = make("augmented").init({**start, "formulation": "augmented"}).run(1e-3, 1e-3, names)[0]
    expected = [b["mass"] * G * math.sin(math.atan(grade)) for b in bogies]
    np.testing.assert_allclose(forces[:2], expected, rtol=0.01)
    assert forces[2] == 0.0
    level = make("level").init({"vehicle.file": str(path), "speed": 20.0, "formulation": "augmented"}).run(0.5, 1e-3, names)
    assert np.abs(level).max() < 1.0
    messages = failed_initialization(make("embedding"), start)
    assert any("formulation = augmented" in m for m in messages), messages


@pytest.mark.parametrize("track", [{}, {"track.file": "curve_R1200.csv", "init.s": 60.0, "speed": 40.0}], ids=["tangent", "curve_R1200.csv"])
def test_augmented_reproduces_the_embedding(make, track):
    """The augmented formulation (absolute coordinates and Euler parameters, the
    prescribed motion and the contact as constraints with multipliers) gives the
    embedding's response: with ERRI-low irregularities (3 to 120 m) and a lateral disturbance,
    every wheelset's and the carbody's lateral displacement within 1 % of its range
    over 10 s, on tangent track and into the shipped 1200 m curve (spirals, cant
    ramps: the embedding carries its relative velocities across the ramps' ends).
    The embedding integrated by TR-BDF2 instead of the default BDF2 gives the same
    response too (two integrators of different error constants and stages)."""
    names = [*(f"wheelset[{i}].y" for i in range(1, 5)), "carbody.y", "carbody.roll"]
    start = {"init.y": 2e-3, "track.irregularities": "ERRI-low:seed=5:lmin=3", **track}
    runs = {}
    for formulation, method in (("embedding", "BDF2"), ("augmented", "BDF2"), ("embedding", "TR-BDF2")):
        runs[formulation, method] = make(formulation + method).init({"formulation": formulation, "solver.method": method, **start}).run(10.0, 0.01, names)
    a = runs["embedding", "BDF2"]
    for other in (("augmented", "BDF2"), ("embedding", "TR-BDF2")):
        b = runs[other]
        for i, name in enumerate(names):
            span = a[:, i].max() - a[:, i].min()
            assert span > 1e-3 or name == "carbody.roll", f"{name} barely moves ({span})"
            assert np.abs(a[:, i] - b[:, i]).max() < 0.01 * span, f"{other} {name}: {np.abs(a[:, i] - b[:, i]).max():.3g} of {span:.3g}"


def test_flange_climb_in_a_tight_curve_follows_nadal(make, tmp_path):
    """Into an 80 m curve at 6 m/s with dry rails (μ = 0.8) the leading outer wheel's
    Y/Q passes Nadal's limit at the flange angle (the margin turns negative) and the
    flange then climbs past its tip: the step ends with fmi2Discard, the reason and
    fmi2Terminated. With μ = 0.3 Nadal's limit is higher and the same curve is run
    safely (the margin stays positive)."""
    layout = tmp_path / "tight.csv"
    layout.write_text("s,curvature,superelevation,grade\n0,0,0,0\n40,0,0,0\n60,0.0125,0,0\n500,0.0125,0,0\n")
    results = {}
    for mu in (0.8, 0.3):
        v = make(f"mu{mu}").init({"speed": 6.0, "track.file": str(layout), "init.s": 25.0, "friction.mu": mu})
        margins, status = [], FMI_OK
        for _ in range(600):
            status = v.do_step(0.01)
            if status != FMI_OK:
                break
            margins.append(v.get1("derailment.nadal_margin"))
        results[mu] = (status, min(margins), v)
    status, low, v = results[0.8]
    assert low < -0.1, f"the Nadal margin stayed at {low:.3f}"
    assert status == FMI_DISCARD
    text = " ".join(r.message for r in v.log())
    assert "flange climbs past its tip" in text and "wheelset1" in text, text
    assert v.fmu.getBooleanStatus(fmi2Terminated) is True
    status, low, _ = results[0.3]
    assert status == FMI_OK and low > 0.3, f"μ = 0.3: status {status}, margin {low:.3f}"
