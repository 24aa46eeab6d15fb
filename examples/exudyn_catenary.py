"""Side-by-side timing: the EN 50318:2002 catenary in Exudyn and in railfmu.

The same mesh (contact and messenger wire, 10 spans of 60 m, ANCF cable elements
of 1 m by default: Exudyn's ObjectANCFCable2D, 4 coordinates per node, as railfmu's planar
ANCF), the same droppers, supports and steady arms, the same Rayleigh-free
trapezoidal rule (Newmark β = 1/4, γ = 1/2; generalised-α with spectral radius 1 in
Exudyn) and the same time step (2 ms by default), for the run at 300 km/h from the first
support to the end of the line.

What differs, in Exudyn's favour: its pantograph is a moving constant force of
120 N (distributed linearly on the two nodes of the element under the contact
point, updated before every step), its droppers are linear (bilateral) springs
(a tension-only law needs a Python user function per dropper and evaluation, which
would measure Python, not Exudyn), and there is no Rayleigh damping. railfmu runs
its full FMU through fmpy: pantograph, ECF contact, slack droppers, damping and
statistics. The static solve is timed separately and left out of both figures.
Its wires start at the strain -T/EA and both anchors are fixed, so the sagging
messenger carries more than its design tension: good enough for timing; the
cross-verification of the same line (form-found tensions, dropper lengths and
support preloads, a moving force in both codes) is tests/python/test_pantograph_exudyn.py.

    python examples/exudyn_catenary.py [--fmu target/fmu/PantographCatenary.fmu] [--end-time 7.1] [--element 1.0] [--step 0.002]

needs `pip install exudyn fmpy numpy`.
"""

from __future__ import annotations

import argparse
import pathlib
import time

import numpy as np

# EN 50318:2002 reference catenary, as the preset EN50318-2002 (src/catenary/design.rs).
SPANS, SPAN = 10, 60.0
DROPPERS = [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]
CW = dict(rhoA=1.35, T=20_000.0, EA=1.5e7, EI=195.0)
MW = dict(rhoA=1.07, T=16_000.0, EA=1.2e7, EI=131.7)
ENCUMBRANCE = 1.2
K_DROPPER = 1.0e5
K_STEADY_ARM = 300.0
K_MESSENGER_SUPPORT = 5.0e4
G = 9.80665  # standard gravity (CGPM 1901), as the engine
# Mesh and step: the FMU's defaults (converged: halving both changes the contact
# force's standard deviation by 0.2 %); --element and --step change them for both.
ELEMENT = 1.0
STEP = 2e-3
SPEED = 300.0 / 3.6
UPLIFT = 120.0


def build_exudyn():
    import exudyn as exu
    from exudyn.itemInterface import (
        CoordinateConstraint, CoordinateSpringDamper, LoadCoordinate, MarkerNodeCoordinate,
        NodePointGround, NodePoint2DSlope1, ObjectANCFCable2D, ObjectConnectorSpringDamper,
        MarkerNodePosition, MarkerBodyMass, LoadMassProportional,
    )

    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    ground = mbs.AddNode(NodePointGround(referenceCoordinates=[0, 0, 0]))
    m_ground = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    length = SPANS * SPAN
    # railfmu's mesh (catenary::mesh): a node at every support and dropper, the
    # intervals between them divided evenly into elements no longer than ELEMENT.
    keys = sorted({round(s * SPAN, 9) for s in range(SPANS + 1)} | {round(s * SPAN + d, 9) for s in range(SPANS) for d in DROPPERS})
    xs = [keys[0]]
    for a, b in zip(keys[:-1], keys[1:]):
        n = max(1, int(np.ceil((b - a) / ELEMENT - 1e-9)))
        xs.extend(a + (b - a) * k / n for k in range(1, n + 1))
    xs = np.array(xs)
    n_el = len(xs) - 1

    def wire(y, p):
        nodes = [mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[x, y, 1.0, 0.0])) for x in xs]
        for a, b, la in zip(nodes[:-1], nodes[1:], np.diff(xs)):
            el = mbs.AddObject(ObjectANCFCable2D(
                length=float(la), massPerLength=p["rhoA"], bendingStiffness=p["EI"],
                axialStiffness=p["EA"], referenceAxialStrain=-p["T"] / p["EA"],
                nodeNumbers=[a, b]))
            mbs.AddLoad(LoadMassProportional(markerNumber=mbs.AddMarker(MarkerBodyMass(bodyNumber=el)),
                                             loadVector=[0, -G, 0]))
        # Tension held by the end anchors (balance weights in reality): fixed axially.
        for n in (nodes[0], nodes[-1]):
            mbs.AddObject(CoordinateConstraint(markerNumbers=[m_ground, mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n, coordinate=0))]))
        return nodes

    cw = wire(0.0, CW)
    mw = wire(ENCUMBRANCE, MW)
    index = {round(x, 6): i for i, x in enumerate(xs)}
    for s in range(SPANS + 1):
        i = index[round(s * SPAN, 6)]
        for n, k in ((cw[i], K_STEADY_ARM), (mw[i], K_MESSENGER_SUPPORT)):
            mbs.AddObject(CoordinateSpringDamper(
                markerNumbers=[m_ground, mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n, coordinate=1))],
                stiffness=k, damping=0.0))
    for s in range(SPANS):
        for d in DROPPERS:
            i = index[round(s * SPAN + d, 6)]
            mbs.AddObject(ObjectConnectorSpringDamper(
                markerNumbers=[mbs.AddMarker(MarkerNodePosition(nodeNumber=cw[i])),
                               mbs.AddMarker(MarkerNodePosition(nodeNumber=mw[i]))],
                referenceLength=ENCUMBRANCE, stiffness=K_DROPPER, damping=0.0))
    # The moving force: one vertical nodal load per contact-wire node, set before each step.
    loads = [mbs.AddLoad(LoadCoordinate(markerNumber=mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n, coordinate=1)), load=0.0))
             for n in cw]
    state = {"active": []}

    def pre_step(mbs, t):
        x = SPEED * t
        i = min(int(np.searchsorted(xs, x, side="right")) - 1, n_el - 1)
        xi = (x - xs[i]) / (xs[i + 1] - xs[i])
        for j in state["active"]:
            mbs.SetLoadParameter(loads[j], "load", 0.0)
        mbs.SetLoadParameter(loads[i], "load", UPLIFT * (1.0 - xi))
        mbs.SetLoadParameter(loads[i + 1], "load", UPLIFT * xi)
        state["active"] = [i, i + 1]
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    return exu, mbs, mbs.systemData.ODE2Size()


def run_exudyn(end_time: float) -> tuple[float, float, int]:
    exu, mbs, ndof = build_exudyn()
    settings = exu.SimulationSettings()
    settings.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    settings.solution.file.write = False
    settings.show.computationTime = False
    settings.timeIntegration.verboseMode = 0
    settings.staticSolver.verboseMode = 0
    settings.staticSolver.newton.relativeTolerance = 1e-8
    t0 = time.perf_counter()
    mbs.SolveStatic(settings) if hasattr(mbs, "SolveStatic") else exu.SolveStatic(mbs, settings)
    t_static = time.perf_counter() - t0
    # Start the dynamics from the static state.
    mbs.systemData.SetODE2Coordinates(mbs.systemData.GetODE2Coordinates(), exu.ConfigurationType.Initial)
    ti = settings.timeIntegration
    ti.endTime = end_time
    ti.numberOfSteps = int(round(end_time / STEP))
    ti.generalizedAlpha.spectralRadius = 1.0  # = trapezoidal Newmark
    ti.newton.useModifiedNewton = True  # Jacobian kept while it converges, as railfmu
    ti.reuseConstantMassMatrix = True
    t0 = time.perf_counter()
    mbs.SolveDynamic(settings) if hasattr(mbs, "SolveDynamic") else exu.SolveDynamic(mbs, settings)
    return time.perf_counter() - t0, t_static, ndof


def run_railfmu(fmu: pathlib.Path, end_time: float) -> tuple[float, float]:
    """Wall time of the whole run, and of the start alone (load, mesh, static solve)."""
    import fmpy
    start = {"preset": "EN50318-2002", "speed": SPEED, "solver.step": STEP, "catenary.element_length": ELEMENT}
    times = []
    for stop in (0.01, end_time):
        t0 = time.perf_counter()
        fmpy.simulate_fmu(str(fmu), stop_time=stop, output_interval=0.01, start_values=start,
                          output=["contact.force", "stats.std"])
        times.append(time.perf_counter() - t0)
    return times[1], times[0]


def main():
    global ELEMENT, STEP
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=pathlib.Path,
                    default=pathlib.Path(__file__).resolve().parents[1] / "target" / "fmu" / "PantographCatenary.fmu")
    ap.add_argument("--end-time", type=float, default=7.1, help="simulated time [s] (7.1 s: 592 m at 300 km/h)")
    ap.add_argument("--element", type=float, default=ELEMENT, help="element length [m] for both codes")
    ap.add_argument("--step", type=float, default=STEP, help="time step [s] for both codes")
    args = ap.parse_args()
    ELEMENT, STEP = args.element, args.step
    print(f"mesh {ELEMENT} m, step {1e3 * STEP:g} ms")
    t_rail, t_start = run_railfmu(args.fmu, args.end_time)
    print(f"railfmu: {t_rail:.2f} s wall for {args.end_time} s simulated ({args.end_time / t_rail:.2f}x real time), "
          f"including {t_start:.2f} s for FMU load, mesh and static solve")
    t_exu, t_static, ndof = run_exudyn(args.end_time)
    print(f"Exudyn:  {t_exu:.2f} s wall for {args.end_time} s simulated ({args.end_time / t_exu:.2f}x real time), "
          f"{ndof} coordinates, static solve {t_static:.2f} s not included")
    print(f"railfmu is {t_exu / t_rail:.1f}x faster ({t_exu / (t_rail - t_start):.1f}x on the dynamics alone)")


if __name__ == "__main__":
    main()
