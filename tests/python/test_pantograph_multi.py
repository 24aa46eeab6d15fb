"""PantographCatenary.fmu with two pantographs (pantograph.count = 2).

The trailing pantograph, pantograph[2].offset behind the first, runs over the same
line, solved together with it, in the waves that the first leaves. The first keeps
the variables without an index; the trailing one has pantograph[2].*. Both are
evaluated over the same spans (stats.first_span, stats.last_span), each as its own
contact point crosses them.

* Far apart (480 m, eight spans, at 100 km/h) on a line damped so that its waves die
  out over the spacing (damping.alpha = 2 1/s: e^-4 over the 4 s a wave takes), each
  pantograph's statistics are those of a single pantograph started where it starts,
  within 0.5 % (the support uplift within 1 %): the joint solve adds nothing where
  the two do not interact. (With the line's own damping, 0.0125 1/s, the waves of
  the first reach the trailing one all the same: its standard deviation is 6.6 %
  above the single one's at this spacing.)
* At 200 m and 250 km/h (EN50318-2002, double traction) the trailing pantograph's
  standard deviation exceeds that of a single pantograph from the same start (by
  3.5 %: 34.6 N against 33.4 N), as the literature on multiple pantographs reports
  for usual spacings (the leading one's waves add to the trailing one's excitation).
"""

from __future__ import annotations

import pathlib

import fmpy
import pytest

from conftest import fmu_dir

NAME = "PantographCatenary"
STATISTICS = ["mean", "std", "max", "min", "support_uplift_max"]


@pytest.fixture(scope="module")
def fmu() -> pathlib.Path:
    path = fmu_dir() / f"{NAME}.fmu"
    assert path.is_file(), f"{path} is missing: build it with `cargo xtask fmu`"
    return path


def run(fmu, kmh: float, spans: int, evaluated: tuple[int, int], start: float, end: float, offset: float | None = None,
        **extra) -> dict:
    """Statistics of each pantograph after the first has run from `start` to `end` [m]."""
    speed = kmh / 3.6
    start_values = {"speed": speed, "catenary.spans": spans, "stats.first_span": evaluated[0],
                    "stats.last_span": evaluated[1], "pantograph.start_position": start, **extra}
    prefixes = [""]
    if offset is not None:
        start_values.update({"pantograph.count": 2, "pantograph[2].offset": offset})
        prefixes.append("pantograph[2].")
    outputs = [f"{p}stats.{s}" for p in prefixes for s in STATISTICS] + [f"{p}contact.position" for p in prefixes]
    r = fmpy.simulate_fmu(str(fmu), stop_time=round((end - start) / speed / 0.01) * 0.01, output_interval=0.01,
                          start_values=start_values, output=outputs)
    first, last = evaluated
    for p in prefixes:
        # Every pantograph has left the evaluated spans (60 m each in this line).
        assert r[f"{p}contact.position"][-1] > 60.0 * last, p
    return {p or "first": {s: float(r[f"{p}stats.{s}"][-1]) for s in STATISTICS} for p in prefixes}


def test_far_apart_each_pantograph_is_a_single_one(fmu):
    damped = {"damping.alpha": 2.0}
    # Evaluated spans 10-11 (540-660 m) of 20; the first starts at 480 m, the
    # trailing one at 0 m, and the run ends when the trailing one reaches 665 m.
    two = run(fmu, 100, 20, (10, 11), 480.0, 1145.0, offset=480.0, **damped)
    single = {"first": run(fmu, 100, 20, (10, 11), 480.0, 665.0, **damped)["first"],
              "pantograph[2].": run(fmu, 100, 20, (10, 11), 0.0, 665.0, **damped)["first"]}
    for who in ("first", "pantograph[2]."):
        for s in STATISTICS:
            tol = 0.01 if s == "support_uplift_max" else 0.005
            a, b = two[who][s], single[who][s]
            assert abs(a / b - 1) < tol, f"{who} {s}: {a} with two pantographs, {b} alone"


def test_the_trailing_pantograph_rides_on_the_leading_ones_waves(fmu):
    # Evaluated spans 8-9 (420-540 m) of 16; the trailing one starts at 100 m.
    two = run(fmu, 250, 16, (8, 9), 300.0, 745.0, offset=200.0)
    single = run(fmu, 250, 16, (8, 9), 100.0, 545.0)["first"]
    trailing = two["pantograph[2]."]
    assert trailing["std"] > 1.02 * single["std"], (trailing, single)
    # The mean force is the static uplift plus the aerodynamic term either way.
    assert abs(trailing["mean"] / single["mean"] - 1) < 0.01, (trailing, single)
