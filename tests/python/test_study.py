"""The study tool (python/railfmu): metrics and statistics against closed forms,
resumable and distributed runs that give the same table, and the Wheelset's
critical speed from a bifurcation study against the independent linear model of
test_wheelset_physics.py."""

from __future__ import annotations

import math
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from conftest import REPO_ROOT, fmu_dir
from test_wheelset_physics import creep_coefficients, critical_speed

from railfmu import montecarlo
from railfmu.metrics import evaluate
from railfmu.runner import plugin_name
from railfmu.simulator import file_digest
from railfmu.study import run_study
from railfmu.studyfile import Metric, StudyError, load_study

STUDIES = REPO_ROOT / "examples" / "studies"

# A Wheelset study whose runs take a noticeable time (S1002 on UIC60, Polach creep,
# 0.1-0.2 s each), so that a worker or the whole study can be killed in its middle.
PROFILES_STUDY = """
[study]
name = "profiles"
fmu = "{fmu}"
[start]
"wheel.profile" = "S1002"
"creep.law" = "polach"
"init.y" = 0.004
[[axes]]
name = "speed"
range = [30.0, 85.0, 12]
[run]
stop_time = 6.0
step = 0.01
[[metrics]]
name = "amplitude"
kind = "amplitude"
variable = "wheelset[1].y"
last = 1.0
[[metrics]]
name = "YQ"
kind = "max_abs"
variables = ["wheelset[1].left.YQ", "wheelset[1].right.YQ"]
[[metrics]]
name = "sumY"
kind = "max_abs"
variable = "wheelset[1].sumY"
"""


def comparable(table):
    """The rows without what depends on where and when a run ran, NaN made equal."""
    rows = table.drop(["elapsed", "worker"]).to_pylist()
    return [{k: ("nan" if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()} for r in rows]


@pytest.fixture(scope="module")
def profiles_study(wheelset_fmu, tmp_path_factory) -> pathlib.Path:
    path = tmp_path_factory.mktemp("study") / "profiles.toml"
    path.write_text(PROFILES_STUDY.format(fmu=wheelset_fmu))
    return path


@pytest.fixture(scope="module")
def serial_table(profiles_study, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    s = run_study(profiles_study, serial=True, results=out, progress=False)
    assert s["ran"] == 12 and s["failed"] == 0
    from railfmu.store import read_table

    return read_table(out)


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


# --- the study file ------------------------------------------------------------


def test_axes_expand_to_their_product_with_stable_ids(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text("""
[study]
fmu = "x.fmu"
[[axes]]
name = "speed"
values = [20, 30.5]
[[axes]]
name = "track.irregularities"
template = "FRA4:seed={i}"
samples = 3
[[axes]]
name = "wheel.conicity"
random = {uniform = [0.1, 0.3]}
samples = 2
seed = 7
[run]
stop_time = 1.0
step = 0.01
""")
    study = load_study(f)
    cases = study.cases()
    assert len(cases) == 2 * 3 * 2 and len({c.id for c in cases}) == 12
    # The same study as JSON.
    import json
    import tomllib

    j = tmp_path / "s.json"
    j.write_text(json.dumps(tomllib.loads(f.read_text())))
    assert [c.values for c in load_study(j).cases()] == [c.values for c in cases]
    assert cases[0].values == {"speed": 20.0, "track.irregularities": "FRA4:seed=0",
                               "wheel.conicity": pytest.approx(np.random.default_rng(7).uniform(0.1, 0.3, 2)[0])}
    # An id depends on the run's own values only: a longer axis keeps the runs done.
    f.write_text(f.read_text().replace("values = [20, 30.5]", "values = [20, 30.5, 40]"))
    assert {c.id for c in cases} < {c.id for c in load_study(f).cases()}
    f.write_text(f.read_text().replace('template = "FRA4:seed={i}"', 'values = [1.0, 1.0]'))
    with pytest.raises(StudyError, match="repeats"):
        load_study(f)


# --- metrics and statistics against closed forms ----------------------------------


def test_metrics_of_a_growing_sine():
    t = np.arange(0.0, 5.0, 1e-3)
    sigma, omega, a = -0.7, 2 * math.pi * 3.0, 2e-3
    x = a * np.exp(sigma * t) * np.sin(omega * t)
    m = lambda kind, **kw: evaluate(Metric("m", kind, ("x",), **kw), t, {"x": x})
    # The peaks of e^{σt} sin ωt lie on e^{σt}·cos(atan(σ/ω)): the slope of ln|x| is σ.
    assert m("growth_rate") == pytest.approx(sigma, rel=1e-3)
    y = a * np.sin(omega * t)
    m = lambda kind, **kw: evaluate(Metric("m", kind, ("y",), **kw), t, {"y": y})
    assert m("amplitude", last=1.0) == pytest.approx(a, rel=1e-5)
    assert m("rms", after=1.0) == pytest.approx(a / math.sqrt(2), rel=1e-3)
    q = 50e3 - 5e3 * np.sin(omega * t) ** 2
    assert evaluate(Metric("m", "unloading", ("q",)), t, {"q": q}) == pytest.approx(0.1, rel=1e-6)
    assert evaluate(Metric("m", "unloading", ("q",), reference=45e3), t, {"q": q}) == pytest.approx(0.0, abs=1e-9)


def test_order_statistic_interval_of_the_median_and_the_9985_quantile():
    x = np.arange(1.0, 11.0)
    # The classical distribution-free 95 % interval of the median of n = 10 is
    # [x(2), x(9)] (coverage 1 − 2·11/1024 = 97.9 %; [x(3), x(8)] covers 89 %).
    assert montecarlo.order_statistic_interval(x, 0.5, 0.95) == (2.0, 9.0)
    # The 99.85 % quantile: the upper end needs n ≥ ln(0.025)/ln(0.9985) = 2458.
    # Of n = 100, P(B ≤ 98) = 1 − p¹⁰⁰ − 100 p⁹⁹ (1 − p) = 0.0102 ≤ 2.5 % < P(B ≤ 99):
    # the lower end is x(99), the second largest.
    lo, hi = montecarlo.order_statistic_interval(np.arange(100.0), 0.9985, 0.95)
    assert lo == 98.0 and math.isnan(hi)
    rng = np.random.default_rng(1)
    n = 2458 + 200
    s = np.sort(rng.normal(size=n))
    lo, hi = montecarlo.order_statistic_interval(s, 0.9985, 0.95)
    assert math.isfinite(hi) and lo <= np.quantile(s, 0.9985) <= hi
    est, qlo, qhi = montecarlo.normal_quantile(s, 0.9985, 0.95)
    assert qlo < 2.9677 < qhi and est == pytest.approx(2.9677, abs=0.15)


# --- the Wheelset's critical speed ------------------------------------------------


def test_linear_critical_speed_equals_the_linear_model(wheelset_fmu, tmp_path):
    """Soft suspension, linear creep, conical wheels: the zero of the growth rate of a
    small disturbance over the study's speed grid is the speed where the linear
    model's least damped eigenvalue crosses the imaginary axis."""
    s = run_study(STUDIES / "wheelset_linear.toml", serial=True, results=tmp_path, progress=False, fmu=wheelset_fmu)
    (res,) = s["critical_speed"]
    vc = critical_speed(*creep_coefficients(wheelset_fmu))
    assert res["v_linear_lo"] < vc < res["v_linear_hi"]
    assert res["v_linear"] == pytest.approx(vc, rel=0.02)
    assert (tmp_path / "bifurcation.png").stat().st_size > 10_000
    # The runs beyond the critical speed grow into the flange-climb limit: a Discard
    # with the FMU's reason, stored like any other result.
    from railfmu.store import read_table

    rows = read_table(tmp_path).to_pylist()
    discarded = [r for r in rows if r["status"] == "discard"]
    assert discarded and all(r["speed"] > vc for r in discarded)
    assert all("exceeds" in r["reason"] and r["t_end"] < 3.0 for r in discarded)


def test_a_run_the_fmu_rejects_is_an_error_with_its_reason(wheelset_fmu, tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text(f"""
[study]
fmu = "{wheelset_fmu}"
[[axes]]
name = "wheel.profile"
values = ["conical", "no-such-profile"]
[run]
stop_time = 0.1
step = 0.01
[[metrics]]
name = "y"
kind = "max_abs"
variable = "wheelset[1].y"
""")
    s = run_study(f, serial=True, progress=False)
    from railfmu.store import read_table

    ok, bad = read_table(f.with_suffix(".results")).to_pylist()
    assert s["failed"] == 1 and ok["status"] == "ok" and bad["status"] == "error"
    assert "no-such-profile" in bad["reason"] and "neither a built-in profile" in bad["reason"]


# --- resumable and distributed ----------------------------------------------------


def test_killed_study_restarts_with_only_the_missing_runs(profiles_study, serial_table, tmp_path):
    env = os.environ | {"PYTHONPATH": str(REPO_ROOT / "python")}
    cmd = [sys.executable, "-m", "railfmu", "study", str(profiles_study), "--serial", "--no-progress",
           "--results", str(tmp_path)]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    runs = tmp_path / "runs"
    deadline = time.monotonic() + 60
    while len(list(runs.glob("*.parquet"))) < 3 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    stored = len(list(runs.glob("*.parquet")))
    assert 3 <= stored < 12, "the study was not killed in its middle"
    s = run_study(profiles_study, serial=True, results=tmp_path, progress=False)
    assert (s["stored"], s["ran"]) == (stored, 12 - stored)
    from railfmu.store import read_table

    assert comparable(read_table(tmp_path)) == comparable(serial_table)


def test_two_workers_give_the_serial_table_bit_for_bit(profiles_study, serial_table, client, tmp_path, wheelset_fmu):
    # Through the scheduler's address, as --scheduler tcp://host:8786 does.
    s = run_study(profiles_study, results=tmp_path, progress=False, scheduler=client.scheduler.address)
    assert s["ran"] == 12
    from railfmu.store import read_table

    table = read_table(tmp_path)
    assert comparable(table) == comparable(serial_table)
    assert len(set(table.column("worker").to_pylist())) == 2
    # Each worker instantiated its FMU once and reset it for every further run.
    name = plugin_name(load_study(profiles_study).fingerprint(file_digest(wheelset_fmu)))
    counts = client.run(lambda dask_worker: dask_worker.plugins[name].sim.instantiations)
    assert sorted(counts.values()) == [1, 1]


def test_a_killed_worker_loses_no_run(profiles_study, serial_table, client, tmp_path):
    pids = list(client.run(os.getpid).values())
    runs = tmp_path / "runs"

    def kill_one():
        deadline = time.monotonic() + 60
        while not list(runs.glob("*.parquet")) and time.monotonic() < deadline:
            time.sleep(0.01)
        os.kill(pids[0], signal.SIGKILL)

    killer = threading.Thread(target=kill_one)
    killer.start()
    s = run_study(profiles_study, results=tmp_path, progress=False, client=client)
    killer.join()
    assert s["ran"] == 12 and s["failed"] == 0
    from railfmu.store import read_table

    table = read_table(tmp_path)
    assert sorted(table.column("case").to_pylist()) == sorted(serial_table.column("case").to_pylist())
    assert comparable(table) == comparable(serial_table)
    # The worker did die (its nanny started another in its place).
    assert pids[0] not in client.run(os.getpid).values()


def test_a_rail_vehicle_study_with_its_series(tmp_path):
    """Any FMU: the RailVehicle, its metrics over several outputs, and the series of
    each run stored beside the table."""
    fmu = fmu_dir() / "RailVehicle.fmu"
    f = tmp_path / "vehicle.toml"
    wheels = [f"wheelset[{i}].{side}.dQQ" for i in (1, 4) for side in ("left", "right")]
    f.write_text(f"""
[study]
fmu = "{fmu}"
[start]
"track.irregularities" = "ERRI-low:seed=3"
[[axes]]
name = "speed"
values = [40.0]
[run]
stop_time = 0.3
step = 0.01
save_series = true
[[metrics]]
name = "dQQ"
kind = "max"
variables = {wheels!r}
after = 0.1
[[metrics]]
name = "acc"
kind = "rms"
variable = "carbody.acc_y.centre"
""".replace("'", '"'))
    s = run_study(f, serial=True, progress=False)
    assert s["failed"] == 0
    import pyarrow.parquet as pq

    from railfmu.store import read_table

    (row,) = read_table(f.with_suffix(".results")).to_pylist()
    series = pq.read_table(f.with_suffix(".results") / "series" / f"{row['case']}.parquet").to_pydict()
    t = np.array(series["time"])
    assert len(t) == 31 and t[-1] == pytest.approx(0.3)
    late = t >= 0.1 - 1e-12
    assert row["dQQ"] == max(np.max(np.array(series[w])[late]) for w in wheels) > 0
    assert row["acc"] == pytest.approx(np.sqrt(np.mean(np.square(series["carbody.acc_y.centre"]))), rel=1e-12)


def test_ramp_down_ends_where_the_grid_finds_the_branch_end(wheelset_fmu, tmp_path):
    """The two ways of finding the nonlinear critical speed agree: the speed at which
    a slow ramp-down (1 m/s²) from a limit cycle loses it, and the end of the branch
    from large disturbances at fixed speeds (S1002, Polach, the demo's suspension).
    The ramp lags a little behind the fixed-speed decay; 2 % allows for it."""
    common = f"""
[study]
fmu = "{wheelset_fmu}"
[start]
"wheel.profile" = "S1002"
"creep.law" = "polach"
"primary.kx" = 5e6
"primary.ky" = 2e6
"init.y" = 0.006
"""
    grid = tmp_path / "grid.toml"
    grid.write_text(common + """
[[axes]]
name = "speed"
values = [50.0, 55.0, 60.0]
[run]
stop_time = 8.0
step = 0.01
[[metrics]]
name = "amplitude"
kind = "amplitude"
variable = "wheelset[1].y"
last = 2.0
[analysis.critical_speed]
amplitude = "amplitude"
threshold = 0.1e-3
""")
    ramp = tmp_path / "ramp.toml"
    ramp.write_text(common + """
[[axes]]
name = "speed"
values = [70.0]
[run]
stop_time = 27.0
step = 0.01
[run.ramp]
variable = "speed"
to = 45.0
hold = 2.0
[[metrics]]
name = "v_end"
kind = "last_above"
variable = "wheelset[1].y"
along = "speed"
threshold = 0.1e-3
""")
    (res,) = run_study(grid, serial=True, progress=False)["critical_speed"]
    assert (res["v_nonlinear_lo"], res["v_nonlinear"]) == (55.0, 60.0)
    run_study(ramp, serial=True, progress=False)
    from railfmu.store import read_table

    (row,) = read_table(ramp.with_suffix(".results")).to_pylist()
    assert 0.98 * res["v_nonlinear_lo"] < row["v_end"] < res["v_nonlinear"]
