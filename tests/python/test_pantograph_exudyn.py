"""Cross-verification of the catenary against Exudyn, an independent multibody code.

The same line in both codes: 5 spans of 60 m with the wires, droppers and supports
of the EN 50318:2002 reference catenary (no pre-sag), 1 m elements with a node at
every support and dropper, no damping, linear (bilateral) droppers. railfmu's form
finding fixes the line as built: the unstretched dropper lengths and the messenger
supports' preloads (`railfmu catenary FILE`). Exudyn (ObjectANCFCable2D, the planar
ANCF cable of Gerstmayr's group) then solves the static equilibrium of that built
line by itself, and its dynamics under a moving constant force of 120 N at 250 km/h
(the generalised-α method with spectral radius 1 = the trapezoidal rule, as railfmu's
ECF default), the force entering through the cable's cubic Hermite shape functions
as in railfmu's ANCF elements.

Differences kept on purpose:
* railfmu's "moving force" is its pantograph reduced to one free mass of 10 g with
  the static uplift of 120 N and no spring to the roof, on the penalty contact: its
  contact force has the mean 120 N (asserted within 0.5 N) and a ripple of 2.7 N
  standard deviation, the undamped mode of the 10 g head on the 50 kN/m contact
  spring, too fast (360 Hz) to move the wire measurably.
* the axial anchoring: both pin the anchors; Exudyn's initial axial strain of each
  wire is found by the secant method until its anchor holds the design tension.
* the uplift is compared twice: under the moving force while it crosses the central
  span (the FMU's `contact_wire.uplift`), and at the fixed mid-span point of the
  central span over the whole run (`probe.uplift` with `probe.position` there): the
  wave that reaches it before the force, the force passing, and the wave it leaves.

Needs exudyn (pinned in requirements.txt); skipped, with the reason, where it
cannot be imported.
"""

from __future__ import annotations

import json
import pathlib
import re
import subprocess

import fmpy
import numpy as np
import pytest

from conftest import REPO_ROOT, fmu_dir

exu = pytest.importorskip("exudyn", reason="exudyn is not installed in this environment (pip install -r requirements.txt)")

SPANS, SPAN = 5, 60.0
DROPPERS = [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]
CW = dict(mass_per_length=1.35, tension=20_000.0, EA=1.5e7, EI=195.0)
MW = dict(mass_per_length=1.07, tension=16_000.0, EA=1.2e7, EI=131.7)
HEIGHT, ENCUMBRANCE = 5.3, 1.2
K_DROPPER, K_STEADY_ARM, K_MESSENGER_SUPPORT = 1.0e5, 300.0, 5.0e4
ELEMENT, STEP, G = 1.0, 2e-3, 9.80665  # standard gravity, as the engine
SPEED, FORCE = 250 / 3.6, 120.0
HEAD_MASS = 0.01
CENTRAL = (2 * SPAN, 3 * SPAN)  # the central span, 120 m to 180 m
MID = 0.5 * (CENTRAL[0] + CENTRAL[1])  # its mid-span


def line() -> dict:
    return {
        "name": "Exudyn cross-check",
        "source": "EN 50318:2002 wires and droppers, 5 spans, undamped, bilateral droppers",
        "contact_wire": CW,
        "messenger_wire": MW,
        "contact_wire_height": HEIGHT,
        "spans": [{"count": SPANS, "length": SPAN, "droppers": DROPPERS, "presag": 0.0}],
        "supports": [{"count": SPANS + 1, "encumbrance": ENCUMBRANCE, "stagger": 0.0}],
        "droppers": {"mass_per_length": 0.0, "stiffness": K_DROPPER, "slack": False},
        "clamps": {"contact_wire": 0.0, "messenger_wire": 0.0},
        "steady_arm": {"mass": 0.0, "stiffness": K_STEADY_ARM},
        "messenger_support": {"stiffness": K_MESSENGER_SUPPORT},
        "damping": {"alpha": 0.0, "beta": 0.0},
        "element_length": ELEMENT,
        "evaluated_spans": [3, 3],
    }


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict:
    d = tmp_path_factory.mktemp("exudyn")
    line_file = d / "line.json"
    line_file.write_text(json.dumps(line()))
    panto = d / "force.json"
    panto.write_text(json.dumps({"name": "moving force", "masses": [{"mass": HEAD_MASS, "stiffness": 0.0, "damping": 0.0}],
                                 "static_uplift": FORCE, "aero_coefficient": 0.0}))
    return {"line": line_file, "pantograph": panto}


@pytest.fixture(scope="module")
def railfmu_statics(files) -> dict:
    """The form finding: dropper rows and the messenger supports' preloads."""
    exe = REPO_ROOT / "target" / "release" / "railfmu"
    assert exe.is_file(), f"{exe} is missing: build it with `cargo xtask fmu`"
    out = subprocess.run([str(exe), "catenary", str(files["line"])], capture_output=True, text=True, check=True).stdout
    preload = {}
    for m in re.finditer(r"# support \d+: x ([\d.]+) m.*messenger support ([-\d.]+) N", out):
        preload[round(float(m.group(1)), 6)] = float(m.group(2))
    rows = [l.split(",") for l in out.splitlines() if l and not l.startswith("#")]
    head, rows = rows[0], rows[1:]
    col = {k: i for i, k in enumerate(head)}
    table = {k: np.array([float(r[col[k]]) for r in rows]) for k in ("x", "length", "force", "contact_wire_z", "messenger_z")}
    assert len(table["x"]) == SPANS * len(DROPPERS) and len(preload) == SPANS - 1, out
    return {"droppers": table, "preload": preload}


def mesh_x() -> np.ndarray:
    """railfmu's mesh: a node at every support and dropper, the intervals between them
    divided evenly into elements no longer than ELEMENT."""
    keys = sorted({round(s * SPAN, 9) for s in range(SPANS + 1)} | {round(s * SPAN + d, 9) for s in range(SPANS) for d in DROPPERS})
    xs = [keys[0]]
    for a, b in zip(keys[:-1], keys[1:]):
        n = max(1, int(np.ceil((b - a) / ELEMENT - 1e-9)))
        xs.extend(a + (b - a) * k / n for k in range(1, n + 1))
    return np.array(xs)


def hermite(xi: float, length: float) -> np.ndarray:
    """Cubic Hermite shape functions of a planar ANCF cable (position, slope, position, slope)."""
    return np.array([1 - 3 * xi**2 + 2 * xi**3, length * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3, length * (-xi**2 + xi**3)])


class ExudynLine:
    def __init__(self, statics: dict):
        from exudyn.itemInterface import (
            CoordinateConstraint, CoordinateSpringDamper, LoadCoordinate, LoadMassProportional, MarkerBodyMass,
            MarkerNodeCoordinate, MarkerNodePosition, NodePoint2DSlope1, NodePointGround, ObjectANCFCable2D,
            ObjectConnectorSpringDamper)

        self.sc = exu.SystemContainer()
        mbs = self.mbs = self.sc.AddSystem()
        ground = mbs.AddNode(NodePointGround(referenceCoordinates=[0, 0, 0]))
        m_ground = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
        self.xs = xs = mesh_x()
        drop = statics["droppers"]
        # A start near the static state: the messenger through railfmu's heights at its
        # supports and droppers (Exudyn's own Newton then finds its equilibrium).
        kx = np.concatenate([np.arange(SPANS + 1) * SPAN, drop["x"]])
        kz = np.concatenate([np.full(SPANS + 1, HEIGHT + ENCUMBRANCE), drop["messenger_z"]])
        order = np.argsort(kx)
        mz = np.interp(xs, kx[order], kz[order])

        def coordinate(node, c):
            return mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=node, coordinate=c))

        def wire(y_ref, y0, p):
            slope = np.gradient(y0 - y_ref, xs)
            nodes = [mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[x, y_ref, 1.0, 0.0],
                                                   initialCoordinates=[0.0, float(dy), 0.0, float(s)]))
                     for x, dy, s in zip(xs, y0 - y_ref, slope)]
            elements = []
            for a, b, la in zip(nodes[:-1], nodes[1:], np.diff(xs)):
                elements.append(el := mbs.AddObject(ObjectANCFCable2D(length=float(la), massPerLength=p["mass_per_length"],
                                                     bendingStiffness=p["EI"], axialStiffness=p["EA"],
                                                     referenceAxialStrain=-p["tension"] / p["EA"], nodeNumbers=[a, b])))
                mbs.AddLoad(LoadMassProportional(markerNumber=mbs.AddMarker(MarkerBodyMass(bodyNumber=el)), loadVector=[0, -G, 0]))
            # Anchors: both ends pinned, as in railfmu; the initial axial strain is found
            # in solve_static so that the horizontal tension is the design value.
            for n in (nodes[0], nodes[-1]):
                mbs.AddObject(CoordinateConstraint(markerNumbers=[m_ground, coordinate(n, 1)]))
            mbs.AddObject(CoordinateConstraint(markerNumbers=[m_ground, coordinate(nodes[0], 0)]))
            anchor = mbs.AddObject(CoordinateConstraint(markerNumbers=[m_ground, coordinate(nodes[-1], 0)]))
            self.wires.append((p, elements, anchor))
            return nodes

        self.wires = []
        self.cw = cw = wire(HEIGHT, np.full(len(xs), HEIGHT), CW)
        mw = wire(HEIGHT + ENCUMBRANCE, mz, MW)
        index = {round(x, 6): i for i, x in enumerate(xs)}
        for s in range(1, SPANS):
            i = index[round(s * SPAN, 6)]
            mbs.AddObject(CoordinateSpringDamper(markerNumbers=[m_ground, coordinate(cw[i], 1)], stiffness=K_STEADY_ARM, damping=0.0))
            mbs.AddObject(CoordinateSpringDamper(markerNumbers=[m_ground, coordinate(mw[i], 1)], stiffness=K_MESSENGER_SUPPORT, damping=0.0))
            mbs.AddLoad(LoadCoordinate(markerNumber=coordinate(mw[i], 1), load=statics["preload"][round(s * SPAN, 6)]))
        self.droppers = []
        for x, length in zip(drop["x"], drop["length"]):
            i = index[round(x, 6)]
            self.droppers.append((i, mbs.AddObject(ObjectConnectorSpringDamper(
                markerNumbers=[mbs.AddMarker(MarkerNodePosition(nodeNumber=cw[i])), mbs.AddMarker(MarkerNodePosition(nodeNumber=mw[i]))],
                referenceLength=float(length), stiffness=K_DROPPER, damping=0.0))))
        # The moving force: generalised forces on the height and height-slope coordinates
        # of the two nodes of the element under it, set before each step.
        self.loads = [[mbs.AddLoad(LoadCoordinate(markerNumber=coordinate(n, c), load=0.0)) for c in (1, 3)] for n in cw]
        mbs.Assemble()
        self.settings = s = exu.SimulationSettings()
        s.linearSolver.solverType = exu.LinearSolverType.EigenSparse
        s.solution.file.write = False
        s.timeIntegration.verboseMode = 0
        s.staticSolver.verboseMode = 0
        s.staticSolver.newton.relativeTolerance = 1e-8
        s.staticSolver.newton.maxIterations = 50

    def element(self, x: float) -> tuple[int, float, float]:
        i = min(int(np.searchsorted(self.xs, x, side="right")) - 1, len(self.xs) - 2)
        la = self.xs[i + 1] - self.xs[i]
        return i, (x - self.xs[i]) / la, la

    def height(self, q: np.ndarray, x: float) -> float:
        """Displacement of the contact wire at x (Hermite interpolation)."""
        i, xi, la = self.element(x)
        idx = [self.mbs.GetNodeODE2Index(self.cw[k]) for k in (i, i + 1)]
        return float(hermite(xi, la) @ np.array([q[idx[0] + 1], q[idx[0] + 3], q[idx[1] + 1], q[idx[1] + 3]]))

    def solve_static(self) -> None:
        """Static equilibrium, with the wires' initial strain found by the secant method
        so that each anchor holds the design tension horizontally (as railfmu's form
        finding does with its wires' initial stress)."""
        mbs = self.mbs
        history = [[] for _ in self.wires]
        for _ in range(8):
            mbs.SolveStatic(self.settings)
            worst = 0.0
            for w, (p, elements, anchor) in enumerate(self.wires):
                h = abs(float(np.ravel(mbs.GetObjectOutput(anchor, exu.OutputVariableType.Force))[0]))
                eps = mbs.GetObjectParameter(elements[0], "referenceAxialStrain")
                history[w].append((eps, h))
                worst = max(worst, abs(h - p["tension"]) / p["tension"])
                if len(history[w]) > 1:
                    (e0, h0), (e1, h1) = history[w][-2:]
                    slope = (h1 - h0) / (e1 - e0) if e1 != e0 else -p["EA"]
                else:
                    slope = -p["EA"]
                new = eps + (p["tension"] - h) / slope
                for el in elements:
                    mbs.SetObjectParameter(el, "referenceAxialStrain", new)
            if worst < 1e-6:
                break
            mbs.Assemble()
            mbs.systemData.SetODE2Coordinates(mbs.systemData.GetODE2Coordinates(), exu.ConfigurationType.Initial)
        assert worst < 1e-6, f"Exudyn: the wire tensions did not converge ({history})"
        self.q_static = np.array(self.mbs.systemData.GetODE2Coordinates())

    def dropper_forces(self) -> np.ndarray:
        """Dropper tensions: the connector's force vector, signed by its stretch."""
        out = []
        for _, o in self.droppers:
            stretch = self.mbs.GetObjectOutput(o, exu.OutputVariableType.Distance) - self.mbs.GetObjectParameter(o, "referenceLength")
            out.append(np.sign(stretch) * np.linalg.norm(self.mbs.GetObjectOutput(o, exu.OutputVariableType.Force)))
        return np.array(out)

    def contact_heights(self) -> np.ndarray:
        q = self.q_static
        return np.array([HEIGHT + q[self.mbs.GetNodeODE2Index(self.cw[i]) + 1] for i, _ in self.droppers])

    def moving_force(self, end_time: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Uplift of the contact wire under the force and at MID, sampled every step."""
        mbs = self.mbs
        mbs.systemData.SetODE2Coordinates(self.q_static.tolist(), exu.ConfigurationType.Initial)
        times, uplift, at_mid, active = [], [], [], []

        def pre_step(mbs, t):
            q = np.array(mbs.systemData.GetODE2Coordinates())
            times.append(t)
            uplift.append(self.height(q - self.q_static, SPEED * t))
            at_mid.append(self.height(q - self.q_static, MID))
            # The force where it is at the end of the step, where the step's equations hold.
            i, xi, la = self.element(SPEED * (t + STEP))
            for load in active:
                mbs.SetLoadParameter(load, "load", 0.0)
            active.clear()
            for k, f in zip(((i, 0), (i, 1), (i + 1, 0), (i + 1, 1)), FORCE * hermite(xi, la)):
                load = self.loads[k[0]][k[1]]
                mbs.SetLoadParameter(load, "load", float(f))
                active.append(load)
            return True

        mbs.SetPreStepUserFunction(pre_step)
        ti = self.settings.timeIntegration
        ti.endTime = end_time
        ti.numberOfSteps = int(round(end_time / STEP))
        ti.generalizedAlpha.spectralRadius = 1.0
        ti.newton.useModifiedNewton = True
        ti.reuseConstantMassMatrix = True
        mbs.SolveDynamic(self.settings)
        return np.array(times), np.array(uplift), np.array(at_mid)


@pytest.fixture(scope="module")
def moving_force_runs(files, exudyn_line) -> dict:
    """Both codes under the moving force, from the start to 5 m past the central span."""
    end = (CENTRAL[1] + 5.0) / SPEED
    fmu = fmu_dir() / "PantographCatenary.fmu"
    assert fmu.is_file(), f"{fmu} is missing: build it with `cargo xtask fmu`"
    res = fmpy.simulate_fmu(str(fmu), stop_time=end, output_interval=STEP, start_values={
        "catenary.file": str(files["line"]), "pantograph.file": str(files["pantograph"]), "speed": SPEED,
        "solver.step": STEP, "solver.rho_inf": 1.0, "contact.formulation": "ECF", "probe.position": MID},
        output=["contact.position", "contact.force", "contact_wire.uplift", "probe.uplift"])
    t_exu, u_exu, mid_exu = exudyn_line.moving_force(end)
    return {"railfmu": res, "time": t_exu, "uplift": u_exu, "mid": mid_exu}


@pytest.fixture(scope="module")
def exudyn_line(railfmu_statics) -> ExudynLine:
    model = ExudynLine(railfmu_statics)
    model.solve_static()
    return model


def test_static_sag_and_dropper_forces_agree(railfmu_statics, exudyn_line):
    ours = railfmu_statics["droppers"]
    heights = exudyn_line.contact_heights()
    forces = exudyn_line.dropper_forces()
    dz = heights - ours["contact_wire_z"]
    df = (forces - ours["force"]) / ours["force"]
    print(f"\nstatic contact-wire height at the droppers: largest difference {1e3 * np.abs(dz).max():.3f} mm")
    print(f"dropper forces: largest relative difference {100 * np.abs(df).max():.3f} % "
          f"(railfmu {ours['force'].min():.1f}..{ours['force'].max():.1f} N)")
    assert np.abs(dz).max() < 1e-3
    assert np.abs(df).max() < 0.01


def test_moving_force_uplift_agrees(moving_force_runs):
    res, t_exu, u_exu = moving_force_runs["railfmu"], moving_force_runs["time"], moving_force_runs["uplift"]
    inside = (res["contact.position"] >= CENTRAL[0]) & (res["contact.position"] <= CENTRAL[1])
    force = res["contact.force"][inside]
    print(f"\nrailfmu's contact force over the central span: mean {force.mean():.2f} N, std {force.std():.2f} N")
    assert abs(force.mean() - FORCE) < 0.5
    ours = res["contact_wire.uplift"][inside]
    theirs = np.interp(res["time"][inside], t_exu, u_exu)
    peak = np.abs(ours).max()
    diff = np.abs(ours - theirs).max()
    print(f"\nuplift under the force across the central span: peak railfmu {1e3 * peak:.2f} mm, "
          f"Exudyn {1e3 * np.abs(theirs).max():.2f} mm, largest difference {1e3 * diff:.3f} mm = {100 * diff / peak:.2f} % of the peak")
    assert diff < 0.03 * peak


def test_mid_span_uplift_over_time_agrees(moving_force_runs):
    """The uplift of the central span's mid-span point over the whole run."""
    res = moving_force_runs["railfmu"]
    ours = res["probe.uplift"]
    theirs = np.interp(res["time"], moving_force_runs["time"], moving_force_runs["mid"])
    peak = np.abs(ours).max()
    diff = np.abs(ours - theirs).max()
    at = res["time"][np.argmax(np.abs(ours - theirs))]
    print(f"\nuplift at the mid-span x = {MID:.0f} m over {res['time'][-1]:.2f} s: peak railfmu {1e3 * peak:.2f} mm, "
          f"Exudyn {1e3 * np.abs(theirs).max():.2f} mm, largest difference {1e3 * diff:.3f} mm = {100 * diff / peak:.2f} % "
          f"of the peak (at t = {at:.3f} s, the force at {SPEED * at:.1f} m)")
    # The force passes the point: the peak is the uplift under 120 N there, not noise.
    assert peak > 1e-3
    assert diff < 0.03 * peak
