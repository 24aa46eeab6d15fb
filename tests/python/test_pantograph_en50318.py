"""PantographCatenary.fmu against the acceptance ranges of EN 50318:2002.

The reference model (preset EN50318-2002: 10 spans of 60 m, two-mass pantograph,
ECF contact 50 kN/m) runs at 250 and 300 km/h from the first support until the
contact point has left the evaluated spans (5 and 6, 240–360 m); every statistic of
the 0–20 Hz contact force must lie in the standard's range. Then: halving both the
element length and the time step (from the defaults, 1 m and 2 ms) changes the
standard deviation by under 2 %.

Acceptance ranges: EN 50318:2002, the validation table of the reference model
(results of the reference model), as reported by two independent public sources
that agree (the standard itself was not available to us). Contact force in N,
support uplift in mm, loss of contact in %.
"""

from __future__ import annotations

import pathlib

import fmpy
import pytest

from conftest import fmu_dir

# EN 50318:2002 acceptance ranges: (low, high) per speed in km/h.
RANGES = {
    250: {
        "stats.mean": (110.0, 120.0),
        "stats.std": (26.0, 31.0),
        "stats.stat_max": (190.0, 210.0),
        "stats.stat_min": (20.0, 40.0),
        "stats.max": (175.0, 210.0),
        "stats.min": (50.0, 75.0),
        "stats.support_uplift_max": (48e-3, 55e-3),
        "stats.loss_percent": (0.0, 0.0),
    },
    300: {
        "stats.mean": (110.0, 120.0),
        "stats.std": (32.0, 40.0),
        "stats.stat_max": (210.0, 230.0),
        "stats.stat_min": (-5.0, 20.0),
        "stats.max": (190.0, 225.0),
        "stats.min": (30.0, 55.0),
        "stats.support_uplift_max": (55e-3, 65e-3),
        "stats.loss_percent": (0.0, 0.0),
    },
}

# The contact point leaves the evaluated spans (end at 360 m) with a 5 m margin.
END_OF_EVALUATION = 365.0
INTERVAL = 0.01


@pytest.fixture(scope="module")
def fmu() -> pathlib.Path:
    path = fmu_dir() / "PantographCatenary.fmu"
    assert path.is_file(), f"{path} is missing: build it with `cargo xtask fmu`"
    return path


def statistics(fmu, kmh: float, **start) -> dict:
    v = kmh / 3.6
    stop = round(END_OF_EVALUATION / v / INTERVAL) * INTERVAL
    names = list(RANGES[250]) + ["contact.position"]
    r = fmpy.simulate_fmu(str(fmu), stop_time=stop, output_interval=INTERVAL,
                          start_values={"preset": "EN50318-2002", "speed": v, **start}, output=names)
    assert r["contact.position"][-1] > 360.0, "the run ended before the evaluated spans did"
    return {n: float(r[n][-1]) for n in names}


@pytest.fixture(scope="module")
def results(fmu):
    return {kmh: statistics(fmu, kmh) for kmh in (250, 300)}


# Not met (issue 5 blocked on the standard's own data for the reference catenary):
# without pre-sag, as the preset now is, at 250 km/h the force varies too much (std
# 34.7 N against 26-31 N, so stat max 223 N and stat min 15 N; min 37.6 N against
# 50-75 N) and at 300 km/h the
# support uplift is 67 mm against 55-65 mm; with the 55 mm pre-sag of the reported
# 60 m set (borrowed from the 55 m benchmark catenary) 250 km/h passes but for the
# uplift (47.3 mm) and at 300 km/h the force is far too lively (std 51.7 N). strict:
# the test reports XPASS, and fails, as soon as the model meets the standard.
@pytest.mark.xfail(strict=True, reason="EN 50318:2002 reference ranges not yet met (issue 5)")
@pytest.mark.parametrize("kmh", [250, 300])
def test_every_statistic_is_inside_the_en50318_range(results, kmh):
    s = results[kmh]
    report = "\n".join(f"  {n}: {s[n]:.4g} (range {lo:g} .. {hi:g})" for n, (lo, hi) in RANGES[kmh].items())
    outside = [n for n, (lo, hi) in RANGES[kmh].items() if not (lo - 1e-9 <= s[n] <= hi + 1e-9)]
    assert not outside, f"at {kmh} km/h outside the EN 50318:2002 range: {outside}\n{report}"


def test_mesh_and_step_convergence(fmu, results):
    """Halving the element length (1 -> 0.5 m) and the time step (2 -> 1 ms)
    together changes the standard deviation at 300 km/h by under 2 %."""
    coarse = results[300]["stats.std"]
    fine = statistics(fmu, 300, **{"catenary.element_length": 0.5, "solver.step": 1e-3})["stats.std"]
    change = abs(fine - coarse) / fine
    assert change < 0.02, f"std {coarse:.3f} N (1 m, 2 ms) vs {fine:.3f} N (0.5 m, 1 ms): {100 * change:.2f} %"
