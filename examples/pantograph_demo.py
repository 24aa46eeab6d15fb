#!/usr/bin/env python3
"""railfmu demo: a pantograph under the EN 50318:2002 reference catenary.

Run by ``cargo xtask demo`` as

    .venv/bin/python examples/pantograph_demo.py --fmu target/fmu/PantographCatenary.fmu --out target/demo

Scenarios: the PantographCatenary FMU with its preset EN50318-2002 (10 spans of
60 m, two-mass pantograph, 120 N uplift) at 250 and 300 km/h with the penalty
contact (ECF, 50 kN/m), and at 300 km/h with the constraint contact (CCF), each
from the first support until the contact point has left the evaluated spans (5 and
6). For every run a CSV file (time, position, contact force raw and 20 Hz filtered,
head height, contact-wire uplift) is written, one PNG plots the filtered contact
force and the uplift along the line, and a table compares the statistics with the
EN 50318:2002 acceptance ranges. A fourth run at 300 km/h (ECF) raises a second
pantograph at the default spacing (pantograph[2].offset, 200 m behind the first) and
plots the contact force of each over its own position: the trailing one rides on the
wave that the leading one left on the line.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import fmpy  # noqa: E402

RECORDED = ["contact.position", "contact.force", "contact.force_filtered", "pantograph.head_z", "contact_wire.uplift"]
STATS = [
    ("stats.mean", "mean", 1.0, "N"),
    ("stats.std", "std", 1.0, "N"),
    ("stats.stat_max", "mean+3s", 1.0, "N"),
    ("stats.stat_min", "mean-3s", 1.0, "N"),
    ("stats.max", "max", 1.0, "N"),
    ("stats.min", "min", 1.0, "N"),
    ("stats.support_uplift_max", "uplift", 1e3, "mm"),
    ("stats.loss_percent", "loss", 1.0, "%"),
]
# EN 50318:2002 acceptance ranges (as in tests/python/test_pantograph_en50318.py).
RANGES = {
    250: [(110, 120), (26, 31), (190, 210), (20, 40), (175, 210), (50, 75), (48, 55), (0, 0)],
    300: [(110, 120), (32, 40), (210, 230), (-5, 20), (190, 225), (30, 55), (55, 65), (0, 0)],
}
END_OF_EVALUATION = 365.0  # m: the evaluated spans end at 360 m


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--interval", type=float, default=0.002, help="output interval [s], a multiple of solver.step")
    return ap.parse_args(argv)


def run(fmu_dir, kmh: float, formulation: str, interval: float) -> dict:
    v = kmh / 3.6
    stop = round(END_OF_EVALUATION / v / interval) * interval
    r = fmpy.simulate_fmu(fmu_dir, stop_time=stop, output_interval=interval,
                          start_values={"preset": "EN50318-2002", "speed": v, "contact.formulation": formulation},
                          output=RECORDED + [s[0] for s in STATS])
    return {"label": f"en50318_2002_{kmh:g}kmh_{formulation}", "kmh": kmh, "formulation": formulation, "result": r}


TRAILING = ["pantograph[2].contact.position", "pantograph[2].contact.force_filtered", "pantograph[2].stats.mean", "pantograph[2].stats.std"]


def run_two(fmu_dir, kmh: float, interval: float) -> dict:
    """Two pantographs, the second at its default offset (200 m): the first starts
    that far along the line, so that both are on it, and the run lasts until the
    trailing one has left the evaluated spans."""
    from fmpy import read_model_description
    offset = next(float(v.start) for v in read_model_description(fmu_dir).modelVariables if v.name == "pantograph[2].offset")
    v = kmh / 3.6
    stop = round(END_OF_EVALUATION / v / interval) * interval
    r = fmpy.simulate_fmu(fmu_dir, stop_time=stop, output_interval=interval,
                          start_values={"preset": "EN50318-2002", "speed": v, "pantograph.count": 2,
                                        "pantograph.start_position": offset},
                          output=RECORDED + [s[0] for s in STATS] + TRAILING)
    return {"label": f"en50318_2002_{kmh:g}kmh_two_pantographs", "kmh": kmh, "offset": offset, "result": r}


def plot_two(out: str, two: dict) -> str:
    r = two["result"]
    fig, ax = plt.subplots(figsize=(11, 4))
    ax.plot(r["contact.position"], r["contact.force_filtered"], lw=0.8, label="leading pantograph")
    ax.plot(r["pantograph[2].contact.position"], r["pantograph[2].contact.force_filtered"], lw=0.8,
            label=f"trailing pantograph, {two['offset']:g} m behind")
    ax.axvspan(240.0, 360.0, color="0.9", zorder=0)
    for s in range(0, 601, 60):
        ax.axvline(s, color="0.7", lw=0.5)
    ax.grid(alpha=0.3)
    ax.set_xlim(0.0, END_OF_EVALUATION + two["offset"])
    ax.set_xlabel("position of each contact point along the catenary [m] (grey: the evaluated spans)")
    ax.set_ylabel("contact force, 0-20 Hz [N]")
    ax.set_title(f"Two pantographs at {two['kmh']:g} km/h, ECF: std over spans 5-6 "
                 f"{float(r['stats.std'][-1]):.1f} N leading, {float(r['pantograph[2].stats.std'][-1]):.1f} N trailing")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(out, "en50318_2002_two_pantographs.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def write_csv(out: str, run: dict) -> str:
    r = run["result"]
    path = os.path.join(out, run["label"] + ".csv")
    cols = ["time"] + RECORDED
    np.savetxt(path, np.column_stack([r[c] for c in cols]), delimiter=",", header=",".join(cols), comments="", fmt="%.9g")
    return path


def plot(out: str, runs: list[dict]) -> str:
    fig, (ax_f, ax_u) = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for run in runs:
        r = run["result"]
        label = f"{run['kmh']:g} km/h, {run['formulation']}"
        ax_f.plot(r["contact.position"], r["contact.force_filtered"], lw=0.8, label=label)
        ax_u.plot(r["contact.position"], 1e3 * r["contact_wire.uplift"], lw=0.8, label=label)
    for ax in (ax_f, ax_u):
        ax.axvspan(240.0, 360.0, color="0.9", zorder=0)
        for s in range(0, 361, 60):
            ax.axvline(s, color="0.7", lw=0.5)
        ax.grid(alpha=0.3)
    ax_f.set_ylabel("contact force, 0-20 Hz [N]")
    ax_u.set_ylabel("contact-wire uplift at the head [mm]")
    ax_u.set_xlabel("position along the catenary [m] (grey: the evaluated spans; lines: supports)")
    ax_f.legend(fontsize=8)
    ax_f.set_title("PantographCatenary FMU, preset EN50318-2002")
    fig.tight_layout()
    path = os.path.join(out, "en50318_2002_contact_force.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def print_table(runs: list[dict]) -> None:
    print()
    print("EN 50318:2002 statistics over spans 5-6 (range of the standard in brackets)")
    print(f"{'run':<26}" + "".join(f"{name + ' [' + unit + ']':>22}" for _, name, _, unit in STATS))
    for run in runs:
        r, ranges = run["result"], RANGES[int(run["kmh"])]
        cells = []
        for (key, _, scale, _), (lo, hi) in zip(STATS, ranges):
            value = float(r[key][-1]) * scale
            mark = " " if lo - 1e-9 <= value <= hi + 1e-9 else "*"
            cells.append(f"{value:9.1f}{mark}({lo:g}..{hi:g})")
        print(f"{run['label']:<26}" + "".join(f"{c:>22}" for c in cells))
    print("* outside the range: the reference catenary's data of the standard itself could not be")
    print("  established (see src/catenary/design.rs); the ranges are reported for orientation.")


def main(argv=None) -> int:
    args = parse_args(argv)
    if not os.path.isfile(args.fmu):
        print(f"error: FMU not found: {args.fmu} (build it with `cargo xtask fmu`)", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    fmu_dir = fmpy.extract(args.fmu)
    runs = []
    for kmh, formulation in [(250, "ECF"), (300, "ECF"), (300, "CCF")]:
        print(f"  running {kmh} km/h, {formulation} ...", flush=True)
        try:
            runs.append(run(fmu_dir, kmh, formulation, args.interval))
        except Exception as e:  # report, keep the other runs
            print(f"  {kmh} km/h {formulation} failed: {e}", file=sys.stderr)
    if not runs:
        print("error: no run produced any data", file=sys.stderr)
        return 1
    files = [write_csv(args.out, r) for r in runs] + [plot(args.out, runs)]
    print_table(runs)
    print("  running 300 km/h, ECF, two pantographs ...", flush=True)
    try:
        two = run_two(fmu_dir, 300, args.interval)
        files.append(plot_two(args.out, two))
        r = two["result"]
        print(f"two pantographs {two['offset']:g} m apart at 300 km/h over spans 5-6: mean {float(r['stats.mean'][-1]):.1f} / "
              f"{float(r['pantograph[2].stats.mean'][-1]):.1f} N, std {float(r['stats.std'][-1]):.1f} / "
              f"{float(r['pantograph[2].stats.std'][-1]):.1f} N (leading / trailing)")
    except Exception as e:  # report, keep the other runs
        print(f"  two pantographs failed: {e}", file=sys.stderr)
    print("Files written to %s:" % args.out)
    for f in files:
        print("  " + os.path.relpath(f, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
