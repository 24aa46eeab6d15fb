"""Benchmark of the study tool: scaling from 1 to 2 Dask workers and the overhead
per run.

- scaling: a study of `runs` Wheelset runs on S1002/UIC60 with Polach creep
  (4 s each, 0.2-0.8 s of computing) on a LocalCluster of 1 and of 2 workers; the
  wall time counts from the first submission to the last stored run (the cluster's
  start-up is left out, the worker's FMU extraction and instantiation are in);
- overhead: what a run costs besides its simulation (Dask's scheduling and
  transfers, the metrics, the Parquet file): the wall time of the scaling study on
  1 worker less the runs' own time in the simulator (reset, start values,
  initialization, steps), per run; and the wall time per run of a study of runs of
  one communication step on conical wheels (whose initialization is a closed form,
  where S1002's builds its contact table), on 1 worker.

The machine's load average is reported with the figures: on a shared machine the
scaling can only be as good as the cores that are free. The workers' utilisation,
the runs' time in the simulator over workers × wall time, tells the tool's own
share: a utilisation u at 2 workers gives 2u times one worker's throughput on two
free cores.
"""

from __future__ import annotations

import os
import pathlib
import shutil

from .runner import execute
from .studyfile import parse_study

STUDY = {
    "study": {"name": "bench"},
    "start": {"wheel.profile": "S1002", "creep.law": "polach", "init.y": 0.004},
    "run": {"stop_time": 4.0, "step": 0.01},
    "metrics": [{"name": "amplitude", "kind": "amplitude", "variable": "wheelset[1].y", "last": 1.0},
                {"name": "YQ", "kind": "max_abs", "variables": ["wheelset[1].left.YQ", "wheelset[1].right.YQ"]}],
}


def _study(fmu, runs, out, stop_time=None):
    raw = STUDY | {"study": STUDY["study"] | {"fmu": str(pathlib.Path(fmu).resolve())},
                   "axes": [{"name": "speed", "range": [30.0, 90.0, runs]}]}
    if stop_time is not None:
        raw = raw | {"run": raw["run"] | {"stop_time": stop_time},
                     "start": raw["start"] | {"wheel.profile": "conical", "creep.law": "she"}}
    shutil.rmtree(out, ignore_errors=True)
    return parse_study(raw, pathlib.Path(out) / "bench.toml", str(out))


def _timed(study, workers):
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        done = execute(study, client=client, progress=False)
    assert done["failed"] == 0, "a benchmark run failed"
    busy = sum(done["table"].column("elapsed").to_pylist())
    return done["wall"], busy


def bench(fmu, runs: int = 40, out="target/bench/study") -> dict:
    out = pathlib.Path(out)
    load = os.getloadavg()
    t1, busy1 = _timed(_study(fmu, runs, out / "one"), 1)
    t2, busy2 = _timed(_study(fmu, runs, out / "two"), 2)
    step = STUDY["run"]["step"]
    t0, busy0 = _timed(_study(fmu, runs, out / "overhead", stop_time=step), 1)
    return {
        "runs": runs,
        "load_average_before": [round(x, 2) for x in load],
        "load_average_after": [round(x, 2) for x in os.getloadavg()],
        "wall_1_worker_s": round(t1, 3),
        "wall_2_workers_s": round(t2, 3),
        "speedup": round(t1 / t2, 3),
        "simulation_per_run_s (1 worker, 2 workers)": [round(busy1 / runs, 4), round(busy2 / runs, 4)],
        "utilisation (1 worker, 2 workers)": [round(busy1 / t1, 3), round(busy2 / (2 * t2), 3)],
        "overhead_per_run_ms (scaling study, wall - simulation, 1 worker)": round(1e3 * (t1 - busy1) / runs, 2),
        "wall_per_run_ms (1-step conical runs, 1 worker)": round(1e3 * t0 / runs, 2),
        "simulation_per_run_ms (1-step conical runs)": round(1e3 * busy0 / runs, 2),
    }
