"""The study file (TOML or JSON) and its expansion into runs.

A study names the FMU, the fixed start values, the axes, the run and the metrics:

    [study]                       # name, fmu (relative to this file), results folder
    [start]                       # fixed start values, by FMU variable name
    [[axes]]                      # one per varied start value; the runs are their product
    [run]                         # stop_time, step, outputs, save_series
    [run.ramp]                    # optional: an input ramped linearly during the run
    [[metrics]]                   # computed per run (railfmu.metrics)
    [analysis.critical_speed]     # optional analyses of the final table
    [analysis.monte_carlo]

An axis gives its values in one of four ways:

    values = [20.0, 30.0]                          # a grid
    range = [20.0, 60.0, 9]                        # numpy.linspace(start, stop, num)
    random = {uniform = [0.1, 0.3]}, samples = 8, seed = 1      # or normal = [mean, sd]
    template = "FRA4:seed={i}", samples = 8        # strings made from the sample index i

Every run is identified by a hash of its own start values, not by its position,
so that a study file whose axes grow keeps the runs already done.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import pathlib
import tomllib
from dataclasses import dataclass, field

import numpy as np

from .metrics import METRICS


# The columns of the results table besides the axes and the metrics.
RESERVED = ("case", "index", "status", "reason", "t_end", "elapsed", "worker")


class StudyError(ValueError):
    """A study file that cannot be run, with the reason."""


@dataclass(frozen=True)
class Axis:
    name: str  # the FMU variable it sets
    values: tuple

    @staticmethod
    def parse(spec: dict) -> "Axis":
        name = spec.get("name")
        if not isinstance(name, str) or not name:
            raise StudyError(f"an axis without a name: {spec}")
        ways = [k for k in ("values", "range", "random", "template") if k in spec]
        if len(ways) != 1:
            raise StudyError(f"axis {name!r}: give exactly one of values, range, random, template (got {ways})")
        way = ways[0]
        if way == "values":
            values = list(spec["values"])
        elif way == "range":
            start, stop, num = spec["range"]
            values = [float(v) for v in np.linspace(float(start), float(stop), int(num))]
        elif way == "random":
            samples, rng = _samples(spec, name), np.random.default_rng(int(spec.get("seed", 0)))
            dist = spec["random"]
            if "uniform" in dist:
                lo, hi = dist["uniform"]
                values = [float(v) for v in rng.uniform(float(lo), float(hi), samples)]
            elif "normal" in dist:
                mean, sd = dist["normal"]
                values = [float(v) for v in rng.normal(float(mean), float(sd), samples)]
            else:
                raise StudyError(f"axis {name!r}: random needs uniform = [low, high] or normal = [mean, sd]")
        else:
            template = spec["template"]
            values = [template.format(i=i) for i in range(_samples(spec, name))]
        if not values:
            raise StudyError(f"axis {name!r} has no values")
        if any(isinstance(v, float) for v in values) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            values = [float(v) for v in values]  # one column type in the table
        if len({json.dumps(v) for v in values}) != len(values):
            raise StudyError(f"axis {name!r} repeats a value: {values}")
        return Axis(name, tuple(values))


def _samples(spec: dict, name: str) -> int:
    n = spec.get("samples")
    if not isinstance(n, int) or n < 1:
        raise StudyError(f"axis {name!r}: samples must be a positive integer")
    return n


@dataclass(frozen=True)
class Metric:
    name: str
    kind: str
    variables: tuple
    last: float | None = None  # only the last `last` seconds of the run
    after: float | None = None  # only from this time on
    reference: float | None = None  # the static value of `unloading` (default: at the start)
    threshold: float | None = None  # of `last_above`
    along: str | None = None  # of `last_above`: the series whose value it returns

    @staticmethod
    def parse(spec: dict) -> "Metric":
        name, kind = spec.get("name"), spec.get("kind")
        if kind not in METRICS:
            raise StudyError(f"metric {name!r}: kind {kind!r} is not one of {sorted(METRICS)}")
        variables = spec.get("variables", [spec["variable"]] if "variable" in spec else [])
        if not variables:
            raise StudyError(f"metric {name!r} names no variable (variable = ... or variables = [...])")
        if kind == "last_above" and ("threshold" not in spec or "along" not in spec):
            raise StudyError(f"metric {name!r}: last_above needs threshold and along")
        return Metric(name, kind, tuple(variables), spec.get("last"), spec.get("after"), spec.get("reference"),
                      spec.get("threshold"), spec.get("along"))


@dataclass(frozen=True)
class Ramp:
    """An input held at its start value for `hold` seconds, then changed linearly to
    `to` at the stop time (the slow speed ramp-down from a hunting limit cycle). The
    value set at each communication point is recorded under the variable's name."""

    variable: str
    to: float
    hold: float = 0.0

    def value(self, t: float, start: float, run: "Run") -> float:
        t1 = run.start_time + self.hold
        if t <= t1:
            return start
        return start + (self.to - start) * (t - t1) / (run.stop_time - t1)


@dataclass(frozen=True)
class Run:
    stop_time: float
    step: float
    start_time: float = 0.0
    outputs: tuple = ()
    save_series: bool = False
    ramp: Ramp | None = None

    @staticmethod
    def parse(spec: dict) -> "Run":
        try:
            ramp = spec.get("ramp")
            ramp = Ramp(ramp["variable"], float(ramp["to"]), float(ramp.get("hold", 0.0))) if ramp else None
            run = Run(float(spec["stop_time"]), float(spec["step"]), float(spec.get("start_time", 0.0)),
                      tuple(spec.get("outputs", ())), bool(spec.get("save_series", False)), ramp)
        except KeyError as e:
            raise StudyError(f"[run] or [run.ramp] needs {e.args[0]}") from None
        if not run.step > 0 or not run.stop_time > run.start_time:
            raise StudyError(f"[run] needs step > 0 and stop_time > start_time: {spec}")
        if ramp and not run.start_time + ramp.hold < run.stop_time:
            raise StudyError("[run.ramp] hold must end before the stop time")
        return run

    @property
    def steps(self) -> int:
        return int(round((self.stop_time - self.start_time) / self.step))


@dataclass(frozen=True)
class Case:
    """One run: its position in the expansion, its id and the axis values."""

    index: int
    id: str
    values: dict = field(hash=False)


@dataclass
class Study:
    name: str
    path: pathlib.Path
    fmu: pathlib.Path
    results: pathlib.Path
    start: dict
    axes: list[Axis]
    run: Run
    metrics: list[Metric]
    analysis: dict

    @property
    def outputs(self) -> list[str]:
        """The variables recorded at every communication point: the run's outputs
        and every metric's variables, in a stable order."""
        names = list(self.run.outputs)
        for m in self.metrics:
            names += [v for v in m.variables + ((m.along,) if m.along else ()) if v not in names]
        if self.run.ramp:  # recorded by the simulator, not read from the FMU
            names = [n for n in names if n != self.run.ramp.variable]
        return names

    def cases(self) -> list[Case]:
        names = [a.name for a in self.axes]
        out = []
        for i, combo in enumerate(itertools.product(*(a.values for a in self.axes))):
            values = dict(zip(names, combo))
            out.append(Case(i, case_id(values), values))
        return out

    def fingerprint(self, fmu_digest: str) -> dict:
        """Everything that makes a stored run valid for this study except its own
        axis values: a results folder written under another fingerprint is refused."""
        return {
            "fmu_sha256": fmu_digest,
            "start": self.start,
            "run": {"stop_time": self.run.stop_time, "step": self.run.step, "start_time": self.run.start_time,
                    "outputs": list(self.outputs), "save_series": self.run.save_series,
                    "ramp": self.run.ramp and self.run.ramp.__dict__},
            "metrics": [m.__dict__ | {"variables": list(m.variables)} for m in self.metrics],
        }


def case_id(values: dict) -> str:
    return hashlib.sha256(json.dumps(values, sort_keys=True).encode()).hexdigest()[:16]


def load_study(path, results: str | None = None, fmu: str | None = None) -> Study:
    path = pathlib.Path(path).resolve()
    text = path.read_bytes()
    try:
        raw = json.loads(text) if path.suffix == ".json" else tomllib.loads(text.decode("utf-8"))
    except (ValueError, UnicodeDecodeError) as e:
        raise StudyError(f"{path}: {e}") from None
    if fmu is not None:
        raw = raw | {"study": raw.get("study", {}) | {"fmu": str(pathlib.Path(fmu).resolve())}}
    return parse_study(raw, path, results)


def parse_study(raw: dict, path: pathlib.Path, results: str | None = None) -> Study:
    head = raw.get("study", {})
    if "fmu" not in head:
        raise StudyError(f"{path}: [study] needs fmu = 'path/to/Model.fmu'")
    base = path.parent
    fmu = (base / head["fmu"]).resolve()
    name = head.get("name", path.stem)
    out = pathlib.Path(results) if results else base / head.get("results", f"{path.stem}.results")
    axes = [Axis.parse(a) for a in raw.get("axes", [])]
    if len({a.name for a in axes}) != len(axes):
        raise StudyError("two axes set the same variable")
    start = dict(raw.get("start", {}))
    clash = [a.name for a in axes if a.name in start]
    if clash:
        raise StudyError(f"{clash} are both fixed start values and axes")
    if "run" not in raw:
        raise StudyError(f"{path}: the study needs a [run] table")
    metrics = [Metric.parse(m) for m in raw.get("metrics", [])]
    names = [m.name for m in metrics] + [a.name for a in axes] + list(RESERVED)
    if len(set(names)) != len(names):
        raise StudyError(f"the metric names must differ from each other, from the axes and from {RESERVED}")
    return Study(name, path, fmu, out.resolve(), start, axes, Run.parse(raw["run"]), metrics, raw.get("analysis", {}))
