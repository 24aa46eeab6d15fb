"""FMI 2.0 conformance of every FMU, checked against its own modelDescription.xml.

Direct feedthrough: an importer that looks for algebraic loops reads the
`<ModelStructure>` dependencies of each output; an output that changes with an
input at the same communication point, without listing it, hides a loop (FMI 2.0
§2.2.8). The test perturbs each input in turn after a step and reads every output
without stepping: an output that changed and does not declare the input fails;
a declared dependency that did not show is only reported (it may be real but
invisible at this operating point).
"""

from __future__ import annotations

import math
import pathlib
import warnings
import xml.etree.ElementTree as ET

import fmpy
import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import fmu_dir

MODELS = ["Wheelset", "PantographCatenary", "RailVehicle"]


@pytest.fixture(scope="module", params=MODELS)
def unzipped(request, tmp_path_factory) -> tuple[str, pathlib.Path]:
    path = fmu_dir() / f"{request.param}.fmu"
    assert path.is_file(), f"{path} is missing: build it with `cargo xtask fmu`"
    target = tmp_path_factory.mktemp(request.param)
    fmpy.extract(str(path), str(target))
    return request.param, target


def declared_dependencies(unzipdir: pathlib.Path) -> dict[str, set[str] | None]:
    """Output name -> names of the inputs it declares (None: attribute omitted, i.e. all)."""
    root = ET.parse(unzipdir / "modelDescription.xml").getroot()
    variables = root.find("ModelVariables").findall("ScalarVariable")
    deps = {}
    for u in root.find("ModelStructure").find("Outputs").findall("Unknown"):
        name = variables[int(u.get("index")) - 1].get("name")
        d = u.get("dependencies")
        deps[name] = None if d is None else {variables[int(i) - 1].get("name") for i in d.split()}
    return deps


def perturbed(v, k: int) -> float:
    """The k-th of two values near the start value, inside the declared range."""
    x = float(v.start)
    lo = float(v.min) if v.min is not None else -math.inf
    hi = float(v.max) if v.max is not None else math.inf
    if x != 0.0:
        d = 0.1 * abs(x)
    elif math.isfinite(hi - lo):
        d = 1e-3 * (hi - lo)
    else:
        d = {"N": 10.0, "N.m": 10.0}.get(v.unit or (v.declaredType.unit if v.declaredType else ""), 1e-3)
    return x + k * d if x + 2 * d <= hi else x - k * d


def test_every_direct_feedthrough_is_declared(unzipped):
    name, unzipdir = unzipped
    md = read_model_description(str(unzipdir))
    declared = declared_dependencies(unzipdir)
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert inputs and outputs
    s = FMU2Slave(guid=md.guid, unzipDirectory=str(unzipdir), modelIdentifier=name, instanceName="feedthrough")
    s.instantiate()
    try:
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.doStep(0.0, float(md.defaultExperiment.stepSize))

        def read():
            out = {}
            for kind, get in (("Real", s.getReal), ("Integer", s.getInteger), ("Boolean", s.getBoolean)):
                vs = [v for v in outputs if v.type == kind]
                if vs:
                    out.update(zip((v.name for v in vs), get([v.valueReference for v in vs])))
            return out

        base = read()
        missing, unseen = [], []
        for u in inputs:
            assert u.type == "Real", f"{u.name}: perturbation of {u.type} inputs is not implemented"
            # What an importer sees: the outputs of the step against those after a
            # change of the input; and two perturbed values against each other.
            s.setReal([u.valueReference], [perturbed(u, 1)])
            first = read()
            s.setReal([u.valueReference], [perturbed(u, 2)])
            second = read()
            changed = {k for k in second if not (base[k] == first[k] == second[k])}
            s.setReal([u.valueReference], [float(u.start)])
            assert read() == base, f"{name}: outputs do not return with {u.name} at its start value"
            for out, deps in declared.items():
                if deps is None:
                    continue
                if out in changed and u.name not in deps:
                    missing.append(f"{out} changes with {u.name}")
                if out not in changed and u.name in deps:
                    unseen.append(f"{out} on {u.name}")
        if unseen:
            warnings.warn(f"{name}: {len(unseen)} declared dependencies not seen at this operating point, "
                          f"e.g. " + "; ".join(unseen[:5]))
        assert not missing, f"{name}: undeclared direct feedthrough: " + "; ".join(missing)
    finally:
        s.terminate()
        s.freeInstance()
