"""PantographCatenary.fmu at any communication step.

A communication step H is integrated in ceil(H / solver.step) equal substeps with the
inputs ramped linearly over it, and the statistics are sampled every solver.step
whatever the step (the contact force resampled between the substeps). The EN 50318
statistics of the 20 Hz contact force at 300 km/h (preset EN50318-2002, solver.step
2 ms) through fmpy at 1 ms, 0.5 ms and 3 ms communication steps and at a step that
changes at every communication point:

* mean and maximum agree with those at 2 ms within 1 %;
* standard deviation and minimum agree within 1 % with a converged run (solver.step
  0.25 ms), the minimum within 2 %: one extreme sample, it converges only to first
  order (tension-only droppers switch state at step boundaries);
* they do not agree with those at 2 ms within 1 % (strict xfail): the 2 ms default
  itself is off the converged run by -1.1 % in the standard deviation and +5.7 % in
  the minimum (36.4 N against 34.5 N), while the 1 ms, 0.5 ms and 1.5 ms substeps
  are within 0.6 %, 0.5 % and 1.1 % of it.
"""

from __future__ import annotations

import pathlib

import fmpy
import pytest

from conftest import fmu_dir

NAME = "PantographCatenary"
SPEED = 300 / 3.6
# The contact point leaves the evaluated spans (240-360 m) with a 5 m margin.
STOP = round(365.0 / SPEED / 0.01) * 0.01
STATISTICS = ["stats.mean", "stats.std", "stats.min", "stats.max"]
# Steps that change at every communication point: substeps of 1, 1.5, 0.5, 2 and
# 1.3 ms, each factorised once and found again in the FMU's cache.
VARYING = [1e-3, 3e-3, 0.5e-3, 2e-3, 1.3e-3]


@pytest.fixture(scope="module")
def fmu() -> pathlib.Path:
    path = fmu_dir() / f"{NAME}.fmu"
    assert path.is_file(), f"{path} is missing: build it with `cargo xtask fmu`"
    return path


def at_fixed_step(fmu, step: float, **start) -> dict:
    r = fmpy.simulate_fmu(str(fmu), stop_time=STOP, output_interval=step, start_values={"speed": SPEED, **start},
                          output=STATISTICS + ["contact.position"])
    assert r["contact.position"][-1] > 360.0, "the run ended before the evaluated spans did"
    return {n: float(r[n][-1]) for n in STATISTICS}


def at_varying_step(fmu) -> dict:
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    d = extract(str(fmu))
    md = read_model_description(d)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=NAME, instanceName="varying")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["speed"]], [SPEED])
    s.exitInitializationMode()
    t, k = 0.0, 0
    while t < STOP - 1e-12:
        h = min(VARYING[k % len(VARYING)], STOP - t)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        k += 1
    values = s.getReal([vr[n] for n in STATISTICS + ["contact.position"]])
    s.terminate()
    s.freeInstance()
    assert values[-1] > 360.0
    return dict(zip(STATISTICS, values[:-1]))


RUNS: dict = {}


def statistics(fmu, step) -> dict:
    """The statistics at communication step `step` (or "varying", or "converged":
    solver.step = 0.25 ms at 0.25 ms steps), each run once per session."""
    if step not in RUNS:
        if step == "varying":
            RUNS[step] = at_varying_step(fmu)
        elif step == "converged":
            RUNS[step] = at_fixed_step(fmu, 0.25e-3, **{"solver.step": 0.25e-3})
        else:
            RUNS[step] = at_fixed_step(fmu, step)
    return RUNS[step]


def report(s: dict, reference: dict, label: str) -> str:
    return ", ".join(f"{n} {s[n]:.3f} N ({label}: {reference[n]:.3f} N)" for n in STATISTICS)


STEPS = [1e-3, 0.5e-3, 3e-3, "varying"]


@pytest.mark.parametrize("step", STEPS)
def test_mean_and_maximum_agree_with_those_at_2_ms(fmu, step):
    s, ref = statistics(fmu, step), statistics(fmu, 2e-3)
    print(f"communication step {step}: {report(s, ref, '2 ms')}")
    for n in ("stats.mean", "stats.max"):
        assert abs(s[n] - ref[n]) <= 0.01 * abs(ref[n]), f"at {step} s: {report(s, ref, '2 ms')}"


@pytest.mark.parametrize("step", STEPS)
def test_every_statistic_agrees_with_a_converged_run(fmu, step):
    s, ref = statistics(fmu, step), statistics(fmu, "converged")
    for n in STATISTICS:
        tolerance = 0.02 if n == "stats.min" else 0.01
        assert abs(s[n] - ref[n]) <= tolerance * abs(ref[n]), f"at {step} s: {report(s, ref, '0.25 ms')}"


@pytest.mark.xfail(strict=True, reason="the 2 ms default is not converged in std (-1.1 %) and min (+5.7 %)")
@pytest.mark.parametrize("step", STEPS)
def test_std_and_minimum_agree_with_those_at_2_ms(fmu, step):
    s, ref = statistics(fmu, step), statistics(fmu, 2e-3)
    for n in ("stats.std", "stats.min"):
        assert abs(s[n] - ref[n]) <= 0.01 * abs(ref[n]), f"at {step} s: {report(s, ref, '2 ms')}"


def test_the_last_bits_of_a_step_do_not_matter(fmu):
    """fmpy's 1 ms steps are differences of communication points and vary in their
    last bits; a run at exactly 1 ms steps gives the same results bit for bit."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    d = extract(str(fmu))
    md = read_model_description(d)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    refs = [vr[n] for n in ("contact.force", "pantograph.head_z", "stats.std")]
    runs = []
    for exact in (True, False):
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=NAME, instanceName="bits")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        out, t = [], 0.0
        for k in range(500):
            t1 = (k + 1) * 1e-3
            h = 1e-3 if exact else t1 - t
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t = t + h if exact else t1
            out.append(s.getReal(refs))
        runs.append(out)
        s.terminate()
        s.freeInstance()
    assert runs[0] == runs[1]
