"""A whole study: load the file, run what is missing, write the table and the analyses."""

from __future__ import annotations

from . import critical_speed, montecarlo
from .runner import execute
from .studyfile import load_study


def run_study(path, scheduler=None, workers=None, serial=False, results=None, max_runs=None, progress=True,
              client=None, fmu=None) -> dict:
    study = load_study(path, results, fmu)
    done = execute(study, scheduler=scheduler, workers=workers, serial=serial, max_runs=max_runs,
                   progress=progress, client=client)
    table = done.pop("table")
    summary = done | {"results": str(study.results / "results.parquet")}
    complete = table.num_rows == len(study.cases())
    axes = [a.name for a in study.axes]
    if complete and "critical_speed" in study.analysis:
        summary["critical_speed"] = critical_speed.analyse(table, study.analysis["critical_speed"], axes,
                                                           study.results)
    if complete and "monte_carlo" in study.analysis:
        stats = montecarlo.analyse(table, study.analysis["monte_carlo"], [m.name for m in study.metrics],
                                   study.results)
        summary["monte_carlo"] = str(study.results / "montecarlo.csv") if len(stats) > 20 else stats
    return summary
