"""The results folder of a study: one Parquet file per finished run, written at once.

    <results>/study.json             the study's fingerprint (FMU digest, start values,
                                     run, metrics): a folder of another study is refused
    <results>/runs/<id>.parquet      one row: case index and id, axes, metrics, status,
                                     reason, time reached, wall time, worker
    <results>/series/<id>.parquet    the recorded outputs of the run (save_series = true)
    <results>/results.parquet, .csv  the final table, one row per run in case order

Each file is written to a temporary name and renamed, so a study killed at any
moment leaves only whole files, and the next start runs exactly the cases without
one (and those lost with their worker, whose cause was transient).
"""

from __future__ import annotations

import json
import os
import pathlib

import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

# Statuses whose cause lies outside the run: such a run is tried again on the next start.
TRANSIENT = {"lost"}


def _atomic(path: pathlib.Path, write):
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    write(tmp)
    os.replace(tmp, path)


class Store:
    def __init__(self, folder, fingerprint: dict):
        self.folder = pathlib.Path(folder)
        self.runs = self.folder / "runs"
        self.series = self.folder / "series"
        self.runs.mkdir(parents=True, exist_ok=True)
        stamp = self.folder / "study.json"
        text = json.dumps(fingerprint, indent=1, sort_keys=True)
        if stamp.exists():
            if json.loads(stamp.read_text()) != json.loads(text):
                raise RuntimeError(
                    f"{self.folder} holds the results of another study (FMU, start values, run or metrics differ): "
                    "remove it or give another results folder")
        else:
            _atomic(stamp, lambda p: p.write_text(text))

    def done(self) -> set[str]:
        """The ids of the runs stored with a final status."""
        out = set()
        for f in self.runs.glob("*.parquet"):
            status = pq.read_table(f, columns=["status"]).column("status")[0].as_py()
            if status not in TRANSIENT:
                out.add(f.stem)
        return out

    def write_run(self, row: dict, series: dict | None = None):
        if series is not None:
            self.series.mkdir(exist_ok=True)
            table = pa.table({k: pa.array(v) for k, v in series.items()})
            _atomic(self.series / f"{row['case']}.parquet", lambda p: pq.write_table(table, p))
        table = pa.Table.from_pylist([row])
        _atomic(self.runs / f"{row['case']}.parquet", lambda p: pq.write_table(table, p))

    def table(self, ids: list[str]) -> pa.Table:
        """The stored rows of these runs, in this order (missing ones left out)."""
        rows = []
        for i in ids:
            f = self.runs / f"{i}.parquet"
            if f.exists():
                rows += pq.read_table(f).to_pylist()
        return pa.Table.from_pylist(rows)

    def write_table(self, table: pa.Table) -> pathlib.Path:
        out = self.folder / "results.parquet"
        _atomic(out, lambda p: pq.write_table(table, p))
        _atomic(self.folder / "results.csv", lambda p: pacsv.write_csv(table, p))
        return out


def read_table(folder) -> pa.Table:
    return pq.read_table(pathlib.Path(folder) / "results.parquet")
