"""Reliability harness: builds the C host (fuzz_host.c) with the system C compiler and
drives an FMU's binary with it (issue 15). Used by tests/python/test_harness.py, and
from the command line for long campaigns:

    .venv/bin/python tests/harness/harness.py fuzz target/fmu/Wheelset.fmu -n 100000 -j 2
    .venv/bin/python tests/harness/harness.py long target/fmu/Wheelset.fmu -T 3600 -h 0.001
    .venv/bin/python tests/harness/harness.py valgrind target/fmu/PantographCatenary.fmu

Any other mode of the host (cycles, dlclose, threads) takes the same arguments; the
host's own options follow the FMU (see the comment at the top of fuzz_host.c).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE / "fuzz_host.c"
SUPPRESSIONS = HERE / "valgrind.supp"


def compiler() -> str | None:
    return shutil.which(os.environ.get("CC", "cc"))


def build(out_dir: pathlib.Path) -> pathlib.Path:
    """Compiles the host into out_dir (warning-free with gcc 12 -Wall -Wextra -Werror; not
    made an error here, for other compilers); returns its path."""
    cc = compiler()
    if cc is None:
        raise FileNotFoundError("no C compiler (cc) on PATH")
    exe = out_dir / "fuzz_host"
    subprocess.run([cc, "-O2", "-g", "-std=gnu11", "-Wall", "-Wextra", "-o", str(exe), str(SOURCE), "-ldl", "-lpthread", "-lm"],
                   check=True, capture_output=True, text=True)
    return exe


class Fmu:
    """An FMU extracted into a folder, with the variable list the host reads."""

    def __init__(self, fmu: pathlib.Path, into: pathlib.Path):
        into.mkdir(parents=True, exist_ok=True)
        with zipfile.ZipFile(fmu) as z:
            z.extractall(into)
        root = ET.parse(into / "modelDescription.xml").getroot()
        self.guid = root.get("guid")
        self.identifier = root.find("CoSimulation").get("modelIdentifier")
        self.binary = into / "binaries" / "linux64" / f"{self.identifier}.so"
        self.resources = (into / "resources").resolve().as_uri()
        self.step = float(root.find("DefaultExperiment").get("stepSize", "0.001"))
        self.vars = into / "variables.txt"
        lines = []
        for sv in root.iter("ScalarVariable"):
            kind = next(iter(sv))
            letter = {"Real": "R", "Integer": "I", "Boolean": "B", "String": "S", "Enumeration": "I"}[kind.tag]
            start = kind.get("start")
            if start is None or start == "" or any(c.isspace() for c in start) or len(start) > 500:
                start = "-"
            lines.append(f"{letter} {sv.get('valueReference')} {sv.get('causality', 'local')} {sv.get('variability', 'continuous')} {start} {sv.get('name')}")
        self.vars.write_text("\n".join(lines) + "\n")
        self.fifo = into / "fifo"
        if not self.fifo.exists():
            os.mkfifo(self.fifo)

    def args(self, host: pathlib.Path, mode: str) -> list[str]:
        return [str(host), mode, str(self.binary), str(self.vars), self.guid, self.resources, "-d", repr(self.step), "-f", str(self.fifo)]


def parse(stdout: str) -> dict:
    """The host's "key value" lines; "status <function> <counts...>" lines as lists."""
    out: dict = {"status": {}, "events": []}
    for line in stdout.splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "status":
            out["status"][parts[1]] = [int(x) for x in parts[2:]]
        elif parts[0] in ("crash", "hang", "exit"):
            out["events"].append(line)
        elif len(parts) == 2:
            try:
                out[parts[0]] = float(parts[1]) if any(c in parts[1] for c in ".e") else int(parts[1])
            except ValueError:
                out[parts[0]] = parts[1]
    return out


def valgrind_args() -> list[str]:
    return ["valgrind", "--error-exitcode=99", "--leak-check=full", "--show-leak-kinds=definite,indirect", "--errors-for-leak-kinds=definite,indirect",
            f"--suppressions={SUPPRESSIONS}", "-q"]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["fuzz", "cycles", "dlclose", "threads", "long", "valgrind"])
    p.add_argument("fmu", type=pathlib.Path)
    args, host_args = p.parse_known_args()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        host = build(tmp)
        fmu = Fmu(args.fmu, tmp / "fmu")
        if args.mode == "valgrind":
            cmd = valgrind_args() + fmu.args(host, "cycles") + (host_args or ["-n", "3", "-k", "20"])
        else:
            cmd = fmu.args(host, args.mode) + host_args
        print(" ".join(cmd), file=sys.stderr)
        return subprocess.run(cmd).returncode


if __name__ == "__main__":
    sys.exit(main())
