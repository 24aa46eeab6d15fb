"""PantographCatenary.fmu with line files and pantograph files (catenary.file, pantograph.file).

* The presets ship as files in the FMU's resources/; the 2002 line and pantograph read
  from them give the preset's EN 50318 statistics exactly (the preset reads the same
  text).
* A modified line (spans of 60, 48 and 52 m, another dropper layout and pre-sag in the
  shorter spans, a registration arm) and a four-mass pantograph run, with a mean
  contact force at the uplift.
* A bad line file fails the initialisation.
"""

from __future__ import annotations

import json
import math
import pathlib
import zipfile

import fmpy
import pytest

from conftest import fmu_dir

NAME = "PantographCatenary"
SPEED = 300 / 3.6
STATISTICS = ["stats.mean", "stats.std", "stats.min", "stats.max", "stats.support_uplift_max"]


@pytest.fixture(scope="module")
def fmu() -> pathlib.Path:
    path = fmu_dir() / f"{NAME}.fmu"
    assert path.is_file(), f"{path} is missing: build it with `cargo xtask fmu`"
    return path


def shipped(fmu: pathlib.Path, name: str) -> dict:
    with zipfile.ZipFile(fmu) as z:
        return json.loads(z.read(f"resources/{name}"))


def run(fmu, stop: float, **start) -> dict:
    r = fmpy.simulate_fmu(str(fmu), stop_time=stop, output_interval=0.01, start_values={"speed": SPEED, **start},
                          output=STATISTICS + ["contact.position"])
    return {n: float(r[n][-1]) for n in STATISTICS + ["contact.position"]}


def test_shipped_files_give_the_preset(fmu):
    stop = round(365.0 / SPEED / 0.01) * 0.01
    preset = run(fmu, stop)
    files = run(fmu, stop, **{"catenary.file": "lines/EN50318-2002.json", "pantograph.file": "pantographs/EN50318-2002.json"})
    assert preset["contact.position"] > 360.0
    assert files == preset
    # And the other preset's files are there, valid JSON with the keys documented.
    for name in ["lines/EN50318-2018-simple.json", "pantographs/EN50318-2018.json"]:
        assert shipped(fmu, name)["name"].startswith("EN50318-2018")


def test_a_modified_line_and_a_four_mass_pantograph_run(fmu, tmp_path):
    line = shipped(fmu, "lines/EN50318-2002.json")
    regular = line["spans"][0] | {"count": 4}
    line["spans"] = [
        regular,
        {"length": 48.0, "droppers": [4.0, 10.0, 17.0, 24.0, 31.0, 38.0, 44.0], "presag": 0.02},
        {"length": 52.0, "droppers": [4.5, 13.0, 21.5, 30.5, 39.0, 47.5], "presag": 0.03},
        regular,
    ]
    line["registration_arm"] = {"mass": 1.5, "stiffness": 2.0e4}
    line_path = tmp_path / "short_spans.json"
    line_path.write_text(json.dumps(line))
    pantograph = {"name": "four masses", "masses": [
        {"mass": 6.0, "stiffness": 8000.0, "damping": 20.0}, {"mass": 4.0, "stiffness": 20000.0, "damping": 0.0},
        {"mass": 5.0, "stiffness": 12000.0, "damping": 10.0}, {"mass": 9.0, "stiffness": 60.0, "damping": 80.0}],
        "static_uplift": 110.0, "aero_coefficient": 0.002}
    pantograph_path = tmp_path / "four.json"
    pantograph_path.write_text(json.dumps(pantograph))
    # Spans 5 and 6 are the 48 m and 52 m ones: 240 m to 340 m.
    stop = round(345.0 / SPEED / 0.01) * 0.01
    r = run(fmu, stop, **{"catenary.file": str(line_path), "pantograph.file": str(pantograph_path)})
    assert r["contact.position"] > 340.0
    uplift = 110.0 + 0.002 * SPEED ** 2
    assert all(math.isfinite(v) for v in r.values()), r
    assert abs(r["stats.mean"] - uplift) < 0.05 * uplift, r
    assert 0.0 < r["stats.std"] < 0.5 * uplift and r["stats.max"] > r["stats.mean"] > r["stats.min"], r
    assert 0.0 < r["stats.support_uplift_max"] < 0.2, r


def test_a_bad_line_file_fails_the_initialisation(fmu, tmp_path):
    line = shipped(fmu, "lines/EN50318-2002.json")
    line["clamps"]["contact_wire"] = -0.2
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(line))
    with pytest.raises(Exception):
        run(fmu, 0.02, **{"catenary.file": str(path)})
