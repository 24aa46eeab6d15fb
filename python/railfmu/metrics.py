"""Metrics of one run, computed from the recorded outputs.

Each metric reads one or several output variables of the FMU over a window of the
run (``after`` = from this time on, ``last`` = the last seconds reached) and
returns one number; over several variables it returns the largest value (e.g. Y/Q
of the left and right wheels of every wheelset). A run that ended early (fmi2Discard)
is measured over the part it reached.

Kinds:

- ``max_abs``: max |x| (lateral displacement, ΣY, Y/Q as a magnitude)
- ``max`` / ``min``: the extreme of x
- ``amplitude``: the limit-cycle amplitude, half the peak-to-peak value (max − min)/2
- ``rms``: root mean square, sqrt(mean x²) (carbody accelerations, EN 12299 style)
- ``growth_rate``: the exponential growth rate σ [1/s] of the oscillation, the least
  squares slope of ln|x| at its peaks (one peak per half period) against time: the
  real part of the least damped eigenvalue for a linear(ised) system, negative when
  it decays. NaN with fewer than three peaks.
- ``unloading``: the wheel unloading ΔQ/Q = (Q0 − Q)/Q0 of a wheel load Q (EN 14363),
  Q0 the static wheel load given as ``reference``, or else the value at the start of
  the run (the static load only where the run starts in equilibrium on perfect track)
- ``final``: the value at the last point reached
- ``last_above``: the value of the series ``along`` at the last peak of |x| above
  ``threshold``: on a slow ramp-down of the speed from a hunting limit cycle, the
  speed at which the limit cycle dies out, the nonlinear critical speed (Polach
  2006, the ramp method); NaN when no peak exceeds it
"""

from __future__ import annotations

import numpy as np


def _max_abs(t, x):
    return float(np.max(np.abs(x)))


def _max(t, x):
    return float(np.max(x))


def _min(t, x):
    return float(np.min(x))


def _amplitude(t, x):
    return float(0.5 * (np.max(x) - np.min(x)))


def _rms(t, x):
    return float(np.sqrt(np.mean(np.square(x))))


def _final(t, x):
    return float(x[-1])


def peaks(t, x):
    """Times and values of the peaks of |x|: one per half period, the sample of
    largest |x| between two sign changes of x (whole half periods only)."""
    sign = np.signbit(x)
    cuts = np.nonzero(sign[1:] != sign[:-1])[0] + 1
    tp, ap = [], []
    for a, b in zip(cuts[:-1], cuts[1:]):
        k = a + int(np.argmax(np.abs(x[a:b])))
        tp.append(t[k])
        ap.append(abs(x[k]))
    return np.array(tp), np.array(ap)


def _growth_rate(t, x):
    tp, ap = peaks(t, x)
    keep = ap > 0
    tp, ap = tp[keep], ap[keep]
    if len(tp) < 3:
        return float("nan")
    return float(np.polyfit(tp, np.log(ap), 1)[0])


def last_above(t, x, along, threshold):
    tp, ap = peaks(t, x)
    above = np.nonzero(ap > threshold)[0]
    if not len(above):
        return float("nan")
    return float(np.interp(tp[above[-1]], t, along))


def _unloading(t, x, q0):
    return float(np.max((q0 - x) / q0))


METRICS = {
    "max_abs": _max_abs,
    "max": _max,
    "min": _min,
    "amplitude": _amplitude,
    "rms": _rms,
    "growth_rate": _growth_rate,
    "unloading": _unloading,
    "final": _final,
    "last_above": last_above,
}

# The kinds whose combination over several variables is the smallest, not the largest.
_SMALLEST = {"min"}


def window(t, metric) -> np.ndarray:
    """The samples of the metric's window: from `after` on and within the last
    `last` seconds of what the run reached."""
    keep = np.ones(len(t), dtype=bool)
    if metric.after is not None:
        keep &= t >= metric.after - 1e-12
    if metric.last is not None and len(t):
        keep &= t >= t[-1] - metric.last - 1e-12
    return keep


def evaluate(metric, t: np.ndarray, series: dict) -> float:
    """The metric over the recorded series {name: array} at times t."""
    keep = window(t, metric)
    if not keep.any():
        return float("nan")
    f = METRICS[metric.kind]
    values = []
    for name in metric.variables:
        x = np.asarray(series[name], dtype=float)
        if metric.kind == "unloading":
            q0 = x[0] if metric.reference is None else float(metric.reference)
            values.append(f(t[keep], x[keep], q0))
        elif metric.kind == "last_above":
            along = np.asarray(series[metric.along], dtype=float)
            values.append(f(t[keep], x[keep], along[keep], float(metric.threshold)))
        else:
            values.append(f(t[keep], x[keep]))
    values = [v for v in values if not np.isnan(v)]
    if not values:
        return float("nan")
    return min(values) if metric.kind in _SMALLEST else max(values)
