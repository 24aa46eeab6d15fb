"""Command line: ``python -m railfmu study STUDY.toml`` and ``python -m railfmu bench``."""

from __future__ import annotations

import argparse
import json
import sys


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m railfmu", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("study", help="run a study file (TOML or JSON) and write its table and plots")
    s.add_argument("file")
    where = s.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    where.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    s.add_argument("--workers", type=int, help="workers of the local cluster (default: the CPU count)")
    s.add_argument("--results", help="results folder (default: the study file's, or STUDY.results beside it)")
    s.add_argument("--fmu", help="the FMU to use instead of the study file's")
    s.add_argument("--max-runs", type=int, help="run at most this many of the missing runs, then stop")
    s.add_argument("--no-progress", action="store_true")
    b = sub.add_parser("bench", help="scaling of 1 and 2 workers and the overhead per run")
    b.add_argument("--fmu", required=True, help="the Wheelset FMU")
    b.add_argument("--runs", type=int, default=40)
    b.add_argument("--out", default="target/bench/study", help="scratch folder for the results")
    args = p.parse_args(argv)
    if args.command == "study":
        from .study import run_study

        summary = run_study(args.file, scheduler=args.scheduler, workers=args.workers, serial=args.serial,
                            results=args.results, max_runs=args.max_runs, progress=not args.no_progress,
                            fmu=args.fmu)
        print(json.dumps(summary, indent=1, default=str))
        return 0
    from .bench import bench

    print(json.dumps(bench(args.fmu, args.runs, args.out), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
