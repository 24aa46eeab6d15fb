"""Critical speed from a bifurcation study (the method of True, "On the theory of
nonlinear dynamics and its applications in vehicle systems dynamics", Vehicle System
Dynamics 31, 1999; Polach, "On non-linear methods of bogie stability assessment using
computer simulations", Proc. IMechE F 220, 2006; Shabana 2021, Section 1.4).

The study runs the vehicle from a disturbed start at each speed of a grid and
measures the oscillation at the end of the run:

- the **linear critical speed** is where the small-disturbance solution loses its
  stability, the amplitude leaves zero: the zero of the growth rate σ(V) of a small
  disturbance (the real part of the least damped eigenvalue, metric kind
  ``growth_rate``), interpolated linearly between the grid speeds that bracket it;
  without a growth-rate metric, the first grid speed whose amplitude exceeds the
  threshold;
- the **nonlinear critical speed** is where the limit-cycle branch ends: the lowest
  grid speed at which the large disturbance still ends in a limit cycle (amplitude
  above the threshold, or a run that ended with fmi2Discard at the model's limits:
  flange climb, wheel lift), with the grid
  speed below it as the other end of its bracket. Below the linear critical speed
  the branch exists when the Hopf bifurcation is subcritical (flange contact of real
  profiles), so the nonlinear critical speed is the lower, the relevant one.

The disturbance axis (e.g. ``init.y`` with a small and a large value) separates the
two families; without one, every run serves both. Every other axis (conicity,
stiffness...) gives its own diagram line and its own critical speeds.

    [analysis.critical_speed]
    speed = "speed"                 # the speed axis
    amplitude = "amplitude"         # a metric: the limit-cycle amplitude
    growth = "growth"               # optional metric of kind growth_rate
    disturbance = "init.y"          # optional axis
    threshold = 0.5e-3              # amplitude of a limit cycle, in the metric's unit
    speed_unit = "km/h"             # plot units: m/s or km/h; amplitude_unit: m or mm
"""

from __future__ import annotations

import csv
import math
import pathlib

import numpy as np

UNITS = {"m/s": 1.0, "km/h": 3.6, "m": 1.0, "mm": 1e3, "1": 1.0}


def linear_critical_speed(v, growth):
    """The zero crossing of σ(V) from below, linearly interpolated: (V, V_lo, V_hi);
    NaN where σ does not change sign on the grid. A run that ended early (σ = +inf)
    counts as unstable."""
    for i in range(1, len(v)):
        if growth[i - 1] < 0 <= growth[i]:
            if math.isfinite(growth[i]):
                vc = v[i - 1] - growth[i - 1] * (v[i] - v[i - 1]) / (growth[i] - growth[i - 1])
            else:
                vc = 0.5 * (v[i - 1] + v[i])
            return vc, v[i - 1], v[i]
    return math.nan, math.nan, math.nan


def branch_end(v, hunting):
    """The lowest speed of the hunting branch that reaches the top of the grid, and
    the grid speed below it: (V, V_lo). NaN when the top speed does not hunt."""
    if not len(v) or not hunting[-1]:
        return math.nan, math.nan
    i = len(v) - 1
    while i > 0 and hunting[i - 1]:
        i -= 1
    return v[i], (v[i - 1] if i > 0 else math.nan)


def analyse(table, spec: dict, axes: list[str], out: pathlib.Path) -> list[dict]:
    """Critical speeds of every combination of the other axes, a CSV and the diagram."""
    rows = table.to_pylist()
    speed, amp, growth = spec.get("speed", "speed"), spec["amplitude"], spec.get("growth")
    dist, threshold = spec.get("disturbance"), float(spec["threshold"])
    others = [a for a in axes if a not in (speed, dist)]
    groups: dict[tuple, list] = {}
    for r in rows:
        if r["status"] in ("ok", "discard"):
            groups.setdefault(tuple(r[a] for a in others), []).append(r)
    results = []
    for key, group in groups.items():
        levels = sorted({r[dist] for r in group}) if dist else [None]
        small = sorted((r for r in group if dist is None or r[dist] == levels[0]), key=lambda r: r[speed])
        large = sorted((r for r in group if dist is None or r[dist] == levels[-1]), key=lambda r: r[speed])
        res = dict(zip(others, key))
        vs = np.array([r[speed] for r in small])
        if growth:
            g = np.array([math.inf if r["status"] == "discard" else r[growth] for r in small])
            res["v_linear"], res["v_linear_lo"], res["v_linear_hi"] = linear_critical_speed(vs, g)
        else:
            res["v_linear"], res["v_linear_lo"] = branch_end(vs, [_hunts(r, amp, threshold) for r in small])
            res["v_linear_hi"] = res["v_linear"]
        vl = np.array([r[speed] for r in large])
        res["v_nonlinear"], res["v_nonlinear_lo"] = branch_end(vl, [_hunts(r, amp, threshold) for r in large])
        res["_small"], res["_large"] = small, large
        results.append(res)
    fields = others + ["v_linear", "v_linear_lo", "v_linear_hi", "v_nonlinear", "v_nonlinear_lo"]
    with open(out / "critical_speed.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(results)
    _plot(results, spec, speed, amp, growth, others, out / "bifurcation.png")
    return [{k: v for k, v in r.items() if not k.startswith("_")} for r in results]


def _hunts(row, amp, threshold):
    return row["status"] == "discard" or row[amp] > threshold


def _plot(results, spec, speed, amp, growth, others, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    su, au = spec.get("speed_unit", "m/s"), spec.get("amplitude_unit", "m")
    fs, fa = UNITS[su], UNITS[au]
    panels = 2 if growth else 1
    fig, axs = plt.subplots(panels, 1, figsize=(8, 4.5 * panels), sharex=True, squeeze=False)
    ax = axs[0, 0]
    discard_label = "ended with fmi2Discard (flange climb, wheel lift)"
    for k, res in enumerate(results):
        label = ", ".join(f"{a} = {res[a]}" for a in others)
        color = f"C{k}"
        for family, marker, name in ((res["_large"], "o-", "large disturbance"), (res["_small"], "s--", "small disturbance")):
            if family is res["_small"] and res["_small"] == res["_large"]:
                continue
            v = np.array([r[speed] for r in family]) * fs
            a = np.array([r[amp] for r in family]) * fa
            ax.plot(v, a, marker, color=color, mfc="none" if "s" in marker else color, label=f"{name} {label}".strip())
            d = [i for i, r in enumerate(family) if r["status"] == "discard"]
            if d:
                ax.plot(v[d], a[d], "x", color="k", ms=9, label=discard_label)
                discard_label = None
        for vc, style, name in ((res["v_linear"], ":", "linear"), (res["v_nonlinear"], "-.", "nonlinear")):
            if math.isfinite(vc):
                ax.axvline(vc * fs, color=color, ls=style, label=f"{name} critical speed {vc * fs:.1f} {su}")
        if growth:
            v = np.array([r[speed] for r in res["_small"]]) * fs
            axs[1, 0].plot(v, [r[growth] for r in res["_small"]], "s-", color=color, label=label or None)
    ax.axhline(float(spec["threshold"]) * fa, color="0.6", lw=0.8)
    ax.set_ylabel(f"limit-cycle amplitude {amp} [{au}]")
    ax.set_title("Bifurcation diagram")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    if growth:
        axs[1, 0].axhline(0.0, color="k", lw=0.8)
        axs[1, 0].set_ylabel(f"growth rate {growth} [1/s]")
        axs[1, 0].grid(alpha=0.3)
    axs[-1, 0].set_xlabel(f"{speed} [{su}]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
