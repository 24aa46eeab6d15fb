"""Running a study: serially in this process or on Dask distributed.

Dask does the scheduling (a ``LocalCluster`` of single-threaded worker processes
by default, or an existing scheduler such as ``tcp://host:8786``). A worker plugin
carries the FMU's bytes to every worker, which extracts and instantiates it once
(railfmu.simulator) and reuses it for every run it is given; a worker that joins
later, or replaces a killed one, gets the plugin too. The client stores every
finished run at once (railfmu.store), so the workers need no shared file system.

A run that ends with fmi2Discard or fmi2Error is a result (its status and the FMU's
reason are stored); a Python exception in a run is stored as an error with its
message; a run whose worker died is rescheduled by Dask on another worker, and
after Dask's allowed failures it is stored as 'lost', to be tried again on the
next start. None of these stops the study.
"""

from __future__ import annotations

import hashlib
import json
import os
import socket
import sys
import time
import traceback

from distributed import WorkerPlugin

from .metrics import evaluate
from .simulator import Simulator, file_digest
from .store import Store


def measure(sim: Simulator, metrics, case, save_series: bool):
    """Run one case on the simulator: the table row and, if wanted, the series."""
    try:
        result = sim.run(case.values)
        t = result["time"]
        row = {m.name: (evaluate(m, t, result["series"]) if len(t) else float("nan")) for m in metrics}
        row |= {"status": result["status"], "reason": result["reason"],
                "t_end": float(t[-1]) if len(t) else float("nan"), "elapsed": result["elapsed"]}
        series = ({"time": t} | result["series"]) if save_series else None
    except Exception as e:  # a defect of this run must not stop the study
        row = {m.name: float("nan") for m in metrics}
        row |= {"status": "error", "reason": f"{type(e).__name__}: {e} ({traceback.format_exc(limit=-1).strip()})",
                "t_end": float("nan"), "elapsed": float("nan")}
        series = None
    head = {"case": case.id, "index": case.index} | case.values
    return head | row | {"worker": f"{socket.gethostname()}:{os.getpid()}"}, series


class StudyPlugin(WorkerPlugin):
    """The FMU and the run spec, made into one Simulator per worker on its first task."""

    def __init__(self, name, fmu_bytes, start, run, outputs, metrics):
        self.name = name
        self.fmu_bytes, self.start, self.run, self.outputs, self.metrics = fmu_bytes, start, run, outputs, metrics
        self.sim = None
        self.folder = None

    def setup(self, worker):
        self.folder = worker.local_directory

    def simulator(self) -> Simulator:
        if self.sim is None:
            path = os.path.join(self.folder, f"{self.name}.fmu")
            with open(path, "wb") as f:
                f.write(self.fmu_bytes)
            self.sim = Simulator(path, self.start, self.run, self.outputs, workdir=self.folder)
        return self.sim

    def teardown(self, worker):
        if self.sim is not None:
            self.sim.close()


def plugin_name(fingerprint: dict) -> str:
    """The plugin's name and the prefix of the task keys: from the study's
    fingerprint, so that two studies on one cluster (another FMU, other start values,
    run or metrics) never share a plugin or a cached result."""
    text = json.dumps(fingerprint, sort_keys=True)
    return f"railfmu-{hashlib.sha256(text.encode()).hexdigest()[:16]}"


def _run_on_worker(plugin_name, case, save_series):
    from distributed import get_worker

    plugin = get_worker().plugins[plugin_name]
    return measure(plugin.simulator(), plugin.metrics, case, save_series)


def _lost_row(study, case, reason):
    return ({"case": case.id, "index": case.index} | case.values | {m.name: float("nan") for m in study.metrics}
            | {"status": "lost", "reason": reason, "t_end": float("nan"), "elapsed": float("nan"), "worker": ""})


class Progress:
    """A tqdm bar of the runs: done, failed, remaining and the time left."""

    def __init__(self, total, name, enabled):
        from tqdm import tqdm

        self.bar = tqdm(total=total, desc=name, unit="run", disable=not enabled, file=sys.stderr, dynamic_ncols=True)
        self.failed = 0

    def update(self, row):
        if row["status"] != "ok":
            self.failed += 1
        self.bar.update(1)
        self.bar.set_postfix(failed=self.failed, remaining=self.bar.total - self.bar.n, refresh=False)

    def close(self):
        self.bar.close()


def execute(study, scheduler: str | None = None, workers: int | None = None, serial: bool = False,
            max_runs: int | None = None, progress: bool = True, client=None) -> dict:
    """Run what is missing of the study and store it. Returns counts and the wall
    time of the runs (cluster start-up excluded)."""
    if not study.fmu.is_file():
        raise FileNotFoundError(f"{study.fmu}: no such FMU (build it with `cargo xtask fmu`)")
    fingerprint = study.fingerprint(file_digest(study.fmu))
    store = Store(study.results, fingerprint)
    cases = study.cases()
    done = store.done()
    todo = [c for c in cases if c.id not in done]
    if max_runs is not None:
        todo = todo[:max_runs]
    stored = sum(c.id in done for c in cases)
    print(f"{study.name}: {len(cases)} runs, {stored} stored, {len(todo)} to run", file=sys.stderr)
    bar = Progress(len(todo), study.name, progress)
    save = study.run.save_series
    t0 = time.perf_counter()
    if serial or not todo:
        sim = Simulator(study.fmu, study.start, study.run, study.outputs) if todo else None
        try:
            t0 = time.perf_counter()
            for case in todo:
                row, series = measure(sim, study.metrics, case, save)
                store.write_run(row, series)
                bar.update(row)
        finally:
            if sim is not None:
                sim.close()
    else:
        own = client is None
        if own:
            client = _client(scheduler, workers)
        try:
            from distributed import as_completed
            from distributed.scheduler import KilledWorker

            name = plugin_name(fingerprint)
            plugin = StudyPlugin(name, study.fmu.read_bytes(), study.start, study.run, study.outputs, study.metrics)
            client.register_plugin(plugin, name=name)
            t0 = time.perf_counter()
            futures = {client.submit(_run_on_worker, name, case, save, key=f"{name}-{case.id}", pure=False): case
                       for case in todo}
            for fut in as_completed(futures):
                case = futures[fut]
                try:
                    row, series = fut.result()
                except KilledWorker as e:
                    row, series = _lost_row(study, case, f"worker lost: {e}"), None
                except Exception as e:
                    row, series = _lost_row(study, case, f"{type(e).__name__}: {e}"), None
                    row["status"] = "error"
                store.write_run(row, series)
                bar.update(row)
                fut.release()
        finally:
            if own:
                cluster = client.cluster
                client.close()
                if cluster is not None:
                    cluster.close()
    wall = time.perf_counter() - t0
    bar.close()
    table = store.table([c.id for c in cases])
    store.write_table(table)
    return {"runs": len(cases), "stored": stored, "ran": len(todo), "failed": bar.failed, "wall": wall, "table": table}


def _client(scheduler, workers):
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler)
    cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster)
