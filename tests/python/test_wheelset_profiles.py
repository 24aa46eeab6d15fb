"""The Wheelset FMU on real profiles: S1002 wheels on UIC60 rails inclined 1:40
(the Manchester benchmark pair), with the constraint (CCF, contact table) and the
elastic (ECF, online search) contact formulations."""

import math
import os
import pathlib
import subprocess

import fmpy
import numpy as np
import pytest

from fmpy.fmi2 import fmi2Terminated

from conftest import fmu_dir

Y = "wheelset[1].y"
PROFILES = {"wheel.profile": "S1002", "rail.profile": "UIC60", "rail.inclination": 0.025}
# Free wheelset, linear creep: the kinematic oscillation of Klingel.
FREE = {"primary.kx": 0.0, "primary.ky": 0.0, "primary.cx": 0.0, "primary.cy": 0.0, "creep.law": "linear"}


def railfmu_binary() -> pathlib.Path:
    """The command line built beside the FMUs (target/release/railfmu)."""
    return fmu_dir().parent / "release" / "railfmu"


def equivalent_conicity(amplitude: float) -> float:
    out = subprocess.run(
        [str(railfmu_binary()), "conicity", "--wheel", "S1002", "--rail", "UIC60", "--inclination", "0.025",
         "--amplitude", str(amplitude)],
        check=True, capture_output=True, text=True,
    ).stdout
    return float(out.splitlines()[1].split(",")[1])


def simulate(stop, start, outputs=(Y,), dt=1e-3):
    return fmpy.simulate_fmu(str(fmu_dir() / "Wheelset.fmu"), stop_time=stop, output_interval=dt,
                             start_values=start, output=list(outputs))


def cycles(distance, y):
    """(wavelength, amplitude) of each full cycle between upward zero crossings."""
    s, y = np.asarray(distance), np.asarray(y)
    i = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
    crossings = s[i] - y[i] * (s[i + 1] - s[i]) / (y[i + 1] - y[i])
    out = []
    for k in range(len(i) - 1):
        part = y[i[k]:i[k + 1] + 1]
        out.append((crossings[k + 1] - crossings[k], 0.5 * (part.max() - part.min())))
    return out


@pytest.mark.parametrize("amplitude", [0.002, 0.004])
def test_kinematic_wavelength_matches_klingel_with_the_equivalent_conicity(amplitude):
    """At walking pace without suspension the wheelset oscillates nearly kinematically;
    each cycle's wavelength is Klingel's 2π√(r0·e/tan γe) with the EN 15302 equivalent
    conicity of the same profiles at that cycle's amplitude (the definition of tan γe
    by the Klingel method). The oscillation is not quite neutral: the steep change of
    the contact angle on S1002/UIC60 gives a gravitational stiffness that the creep
    forces must carry, which slowly damps it, so the first cycles are compared."""
    v = 5.0
    r = simulate(12.0, {**PROFILES, **FREE, "speed": v, "init.y": amplitude}, outputs=(Y, "distance"))
    found = cycles(r["distance"], r[Y])[:2]
    assert len(found) == 2
    for lam, amp in found:
        gamma_e = equivalent_conicity(round(amp, 6))
        klingel = 2 * math.pi * math.sqrt(0.46 * 0.75 / gamma_e)
        assert lam == pytest.approx(klingel, rel=0.03), f"λ = {lam:.2f} m at {amp * 1e3:.2f} mm, Klingel {klingel:.2f} m (tan γe = {gamma_e:.3f})"


def test_flange_contact_limits_the_lateral_displacement():
    """A strong steady lateral push (a 300 m left-hand curve without cant at 30 m/s,
    3 m/s² uncompensated): the outer (right) flange takes it, and the wheelset stops at
    the flange, not at limit.y."""
    start = {**PROFILES, "speed": 30.0, "track.radius": 300.0, "primary.ky": 0.2e6, "creep.law": "polach"}
    outs = (Y, "wheelset[1].right.contact_angle", "wheelset[1].right.YQ", "wheelset[1].right.points")
    r = simulate(3.0, start, outputs=outs)
    y_end = r[Y][-1]
    assert -9e-3 < y_end < -5e-3, f"y = {y_end * 1e3:.2f} mm"
    assert np.max(np.abs(r[Y])) < 9e-3
    assert r["wheelset[1].right.contact_angle"][-1] > 0.5, "flange root contact (angle above 30°)"
    assert 0.2 < r["wheelset[1].right.YQ"][-1] < 1.2


def test_contact_outputs_of_the_centred_wheelset():
    r = simulate(0.1, {**PROFILES}, outputs=("wheelset[1].left.contact_angle", "wheelset[1].left.a", "wheelset[1].left.b",
                                            "wheelset[1].left.penetration", "wheelset[1].left.points", "wheelset[1].left.N",
                                            "wheelset[1].left.r", "wheelset[1].right.a"))
    last = {k: r[k][-1] for k in r.dtype.names}
    # Tread contact on the 1:40 rail: the contact angle is the inclination.
    assert last["wheelset[1].left.contact_angle"] == pytest.approx(math.atan(0.025), abs=0.01)
    # Hertz under ~55 kN: semi-axes of a few millimetres, approach near 0.1 mm.
    assert 2e-3 < last["wheelset[1].left.a"] < 1e-2 and 2e-3 < last["wheelset[1].left.b"] < 1e-2
    assert 3e-5 < last["wheelset[1].left.penetration"] < 3e-4
    assert last["wheelset[1].left.points"] == 1
    assert last["wheelset[1].left.a"] == pytest.approx(last["wheelset[1].right.a"], rel=1e-9)
    assert last["wheelset[1].left.r"] == pytest.approx(0.46, abs=5e-3)


@pytest.mark.parametrize("law", ["linear", "she", "polach", "fastsim"])
def test_every_creep_law_runs_the_hunting_case(law):
    r = simulate(1.0, {**PROFILES, "speed": 40.0, "init.y": 3e-3, "creep.law": law}, outputs=(Y, "wheelset[1].left.Fx"))
    assert np.all(np.isfinite(r[Y])) and np.max(np.abs(r[Y])) < 8e-3


def test_elastic_contact_carries_the_load_and_matches_the_constraint_contact():
    start = {**PROFILES, "speed": 20.0, "creep.law": "polach"}
    outs = ("wheelset[1].left.N", "wheelset[1].right.N", "wheelset[1].left.Q", "wheelset[1].left.penetration", "wheelset[1].left.points")
    ecf = simulate(0.2, {**start, "contact.formulation": "ECF"}, outputs=outs)
    ccf = simulate(0.2, {**start, "contact.formulation": "CCF"}, outputs=outs)
    # The wheel bounces on its contact stiffness at first (about 180 Hz, lightly
    # damped): compare the means over the last 50 ms.
    mean = lambda r, k: float(np.mean(r[k][-50:]))
    w = 0.5 * (91_307.0 + 1813.0 * 9.80665)
    assert mean(ecf, "wheelset[1].left.Q") == pytest.approx(w, rel=0.01)
    assert mean(ecf, "wheelset[1].left.N") == pytest.approx(mean(ccf, "wheelset[1].left.N"), rel=0.01)
    # Hertz's approach at the same load: ECF evaluates the curvatures at the deepest
    # point of the interpenetration, CCF at the first touch; on the nearly conformal
    # S1002/UIC60 tread they differ, and the approach with them (measured 21 %).
    assert mean(ecf, "wheelset[1].left.penetration") == pytest.approx(mean(ccf, "wheelset[1].left.penetration"), rel=0.3)
    assert ecf["wheelset[1].left.points"][-1] >= 1


@pytest.mark.parametrize("name,value,words", [
    ("wheel.profile", "S1003", ["wheel.profile", "S1003"]),
    ("rail.profile", "/nonexistent/rail.prr", ["rail.profile", "rail.prr"]),
    ("wheel.profile", "UIC60", ["not a Wheel profile"]),
    ("contact.formulation", "XCF", ["CCF", "ECF"]),
    ("creep.law", "magic", ["magic", "polach"]),
    ("track.gauge", 1.30, ["gauge"]),
])
def test_bad_profile_settings_fail_initialization_clearly(make_wheelset, name, value, words):
    w = make_wheelset()
    start = {**PROFILES, name: value}
    with pytest.raises(Exception):
        w.init(start)
    text = " ".join(r.message for r in w.log())
    assert all(word in text for word in words), text


def test_garbled_profile_file_is_reported(make_wheelset, tmp_path):
    bad = tmp_path / "bad.prw"
    bad.write_text("header.begin\n type = 1\nheader.end\nspline.begin\n point.begin\n 1.0 x\n")
    w = make_wheelset()
    with pytest.raises(Exception):
        w.init({**PROFILES, "wheel.profile": str(bad)})
    assert "bad.prw" in " ".join(r.message for r in w.log())


def test_flange_climb_ends_the_run_with_discard(make_wheelset):
    """16 m/s² uncompensated on a 100 m curve: the outer flange climbs until the
    wheelset passes limit.y (20 mm: the contact then rides on the flange's rounded
    tip, angle below 15°); the step is discarded, terminally, with a message."""
    w = make_wheelset()
    w.init({**PROFILES, "speed": 40.0, "track.radius": 100.0, "creep.law": "polach"})
    status = 0
    for _ in range(2000):
        status = w.do_step(1e-3)
        if status != 0:
            break
    assert status == 2, "fmi2Discard expected"
    assert w.fmu.getBooleanStatus(fmi2Terminated) is True
    text = " ".join(r.message for r in w.log())
    assert "limit.y" in text or "derailment" in text, text
    assert abs(w.get1(Y)) > 0.019
