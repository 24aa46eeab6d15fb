"""One FMU instance reused for many runs.

The FMU is extracted once and instantiated once; every run then resets it
(fmi2Reset), sets its start values, initializes and steps with the study's
communication step, so that a worker pays the unzip, the library load and the
instantiation once, not per run. A step that returns fmi2Discard or fmi2Error ends
the run; its reason is the FMU's own log message. After an error the instance is
freed and made anew for the next run (FMI 2.0 allows nothing but fmi2Reset or
fmi2FreeInstance then, and a fresh instance is the safe one).
"""

from __future__ import annotations

import ctypes
import hashlib
import pathlib
import shutil
import tempfile
import threading
import time

import numpy as np

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
_STATUS = {OK: "ok", WARNING: "ok", DISCARD: "discard", ERROR: "error", FATAL: "fatal"}

# fmpy's native logger proxy formats the variadic FMI message and calls one Python
# function for every instance of the process; it dispatches on the instance's
# componentEnvironment to that instance's message list.
_LOGS: dict[int, list] = {}
_LOGS_LOCK = threading.Lock()
_LOGGER = None


def _on_message(env, instance, status, category, message):
    text = message.decode("utf-8", "replace") if message else ""
    with _LOGS_LOCK:
        _LOGS.setdefault(env, []).append((int(status), text))


def file_digest(path) -> str:
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


class Simulator:
    """Runs cases of one study on one FMU instance."""

    def __init__(self, fmu_path, start: dict, run, outputs: list[str], workdir=None):
        from fmpy import extract, read_model_description

        self._tmp = tempfile.mkdtemp(prefix="railfmu-", dir=workdir)
        self.unzipdir = extract(str(fmu_path), self._tmp)
        self.md = read_model_description(self.unzipdir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        ramped = [run.ramp.variable] if run.ramp else []
        missing = [n for n in list(start) + list(outputs) + ramped if n not in self.vars]
        if missing:
            raise KeyError(f"{pathlib.Path(fmu_path).name} has no variable {missing}")
        self.start, self.run_spec, self.outputs = dict(start), run, list(outputs)
        real = [n for n in outputs if self.vars[n].type == "Real"]
        other = [n for n in outputs if self.vars[n].type != "Real"]
        self._real = (real, [self.vars[n].valueReference for n in real])
        self._int = (other, [self.vars[n].valueReference for n in other])
        self.slave = None
        self.env = id(self)
        self.instantiations = 0

    # --- life cycle -------------------------------------------------------
    def _instantiate(self):
        global _LOGGER
        from fmpy import calloc, free
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy

        if _LOGGER is None:
            _LOGGER = fmi2CallbackLoggerTYPE(_on_message)
        cb = fmi2CallbackFunctions()
        cb.logger = _LOGGER
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        cb.componentEnvironment = self.env
        addLoggerProxy(ctypes.byref(cb))
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="study")
        self.slave.instantiate(callbacks=cb, loggingOn=True)
        # Every category but the per-call trace: the discard and error messages are the reasons.
        cats = [c.name for c in self.md.logCategories if c.name != "logAll"]
        self.slave.setDebugLogging(True, cats)
        self.instantiations += 1

    def close(self):
        if self.slave is not None:
            try:
                self.slave.freeInstance()
            except Exception:
                pass
            self.slave = None
        shutil.rmtree(self._tmp, ignore_errors=True)

    def _messages(self) -> list:
        with _LOGS_LOCK:
            return _LOGS.pop(self.env, [])

    # --- one run ----------------------------------------------------------
    def _set(self, values: dict):
        s = self.slave
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                s.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                s.setBoolean([v.valueReference], [bool(value)])
            elif v.type in ("Integer", "Enumeration"):
                s.setInteger([v.valueReference], [int(value)])
            else:
                s.setString([v.valueReference], [str(value)])

    def _sample(self) -> list:
        row = self.slave.getReal(self._real[1]) if self._real[1] else []
        if self._int[1]:
            row = list(row) + list(self.slave.getInteger(self._int[1]))
        return list(row)

    def run(self, values: dict) -> dict:
        """Run one case: {'time', 'series' {name: array}, 'status', 'reason', 'elapsed'}."""
        from fmpy.fmi1 import FMICallException

        t_wall = time.perf_counter()
        run = self.run_spec
        if self.slave is None:
            self._instantiate()
        else:
            self.slave.reset()
        self._messages()
        status, reason, rows, times = "ok", "", [], []
        try:
            self.slave.setupExperiment(startTime=run.start_time)
            self._set(self.start)
            self._set(values)
            self.slave.enterInitializationMode()
            self.slave.exitInitializationMode()
        except FMICallException as e:
            status, reason = _STATUS.get(e.status, "error"), self._reason(f"initialization: {e}")
        ramp = run.ramp
        if ramp:
            v0 = float(values.get(ramp.variable, self.start.get(ramp.variable, self.vars[ramp.variable].start)))
            vr = [self.vars[ramp.variable].valueReference]
        if status == "ok":
            rows.append(self._sample())
            times.append(run.start_time)
            dll, comp, h = self.slave.dll, self.slave.component, run.step
            for k in range(run.steps):
                t = run.start_time + k * h
                if ramp:
                    self.slave.setReal(vr, [ramp.value(t, v0, run)])
                rc = dll.fmi2DoStep(comp, t, h, 1)
                if rc not in (OK, WARNING):
                    status = _STATUS.get(rc, "error")
                    reason = self._reason(f"fmi2DoStep(t = {t:.6g} s) returned {status}")
                    break
                rows.append(self._sample())
                times.append(run.start_time + (k + 1) * h)
        if status in ("error", "fatal"):
            # The instance is unusable after fmi2Error; the next run gets a fresh one.
            try:
                self.slave.freeInstance()
            except Exception:
                pass
            self.slave = None
        data = np.array(rows, dtype=float).reshape(len(rows), len(self.outputs))
        names = self._real[0] + self._int[0]
        series = {n: data[:, i] for i, n in enumerate(names)}
        series = {n: series[n] for n in self.outputs}
        if ramp:  # the input's value at each communication point
            series[ramp.variable] = np.array([ramp.value(t, v0, run) for t in times])
        return {"time": np.array(times), "series": series, "status": status,
                "reason": reason, "elapsed": time.perf_counter() - t_wall}

    def _reason(self, fallback: str) -> str:
        """The FMU's discard/error messages of this run, else the fallback."""
        msgs = [m for s, m in self._messages() if s >= DISCARD]
        return "; ".join(msgs) if msgs else fallback
