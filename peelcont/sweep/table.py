"""The sweep's summary table: one row per point, every swept key and the results.

Rows are plain dicts (the swept values under their scene keys, e.g. ``"material.E"``,
then :data:`COLUMNS`), in sweep order. :func:`as_table` turns them into a pandas
DataFrame where pandas is installed, else a numpy record array (pandas stays optional);
:func:`write_summary` writes ``summary.csv`` and ``summary.json`` atomically.
"""

from __future__ import annotations

import csv
import io
import json

from peelcont.io import atomic_write_text, jsonable

#: Result columns after the swept keys, in order.
COLUMNS = ("status", "stop_reason", "peak_force", "peak_u", "snap_off_u", "snap_off_force",
           "peeling_work", "peeling_work_energy", "work_agreement", "folds", "points",
           "newton_iterations", "rejected_steps", "wall_time", "setup_time", "jit_compiles",
           "attempts", "skipped", "message", "key")

#: Numeric columns (None becomes NaN in a record array).
FLOAT_COLUMNS = ("peak_force", "peak_u", "snap_off_u", "snap_off_force", "peeling_work",
                 "peeling_work_energy", "wall_time", "setup_time")
INT_COLUMNS = ("folds", "points", "newton_iterations", "rejected_steps", "jit_compiles",
               "attempts")


def make_row(values: dict, result: dict, *, key: str, skipped: bool,
             attempts: int | None) -> dict:
    """One table row from a point's swept values and result (a point function's own
    fields, :func:`peelcont.sweep.point.execute`, follow :data:`COLUMNS`)."""
    from peelcont.sweep.point import RESULT_FIELDS
    row = dict(values)
    for c in COLUMNS:
        row[c] = result.get(c)
    row.update(key=key, skipped=skipped, attempts=attempts)
    for c, v in result.items():
        if c not in RESULT_FIELDS and c not in row:
            row[c] = v
    return row


def columns_of(rows: list[dict], keys: tuple[str, ...]) -> list[str]:
    """The swept keys, :data:`COLUMNS`, then any other field of the rows (first seen first)."""
    columns = list(keys) + list(COLUMNS)
    known = set(columns)
    for r in rows:
        for c in r:
            if c not in known:
                columns.append(c)
                known.add(c)
    return columns


def as_table(rows: list[dict], keys: tuple[str, ...]):
    """A pandas DataFrame of ``rows`` if pandas is installed, else a numpy record array."""
    columns = columns_of(rows, keys)
    try:
        import pandas as pd
    except ImportError:
        pd = None
    if pd is not None:
        return pd.DataFrame([{c: r.get(c) for c in columns} for r in rows], columns=columns)
    import numpy as np

    def dtype(c):
        if c in FLOAT_COLUMNS:
            return float
        if c in INT_COLUMNS:
            return float  # an absent count is NaN
        if c in ("work_agreement", "skipped"):
            return object
        vals = [r.get(c) for r in rows]
        if vals and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                        for v in vals):
            return float
        return object

    types = [(c, dtype(c)) for c in columns]
    data = [tuple((float("nan") if r.get(c) is None else r.get(c)) if t is float
                  else r.get(c) for c, t in types) for r in rows]
    return np.rec.fromrecords(data, dtype=types) if data else np.recarray(0, dtype=types)


def csv_text(rows: list[dict], keys: tuple[str, ...]) -> str:
    """The table as CSV (empty cells where a value is absent)."""
    columns = columns_of(rows, keys)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow(["" if r.get(c) is None else
                    (repr(r[c]) if isinstance(r[c], float) else r[c]) for c in columns])
    return buf.getvalue()


def write_summary(folder, rows: list[dict], keys: tuple[str, ...], extra: dict) -> None:
    """``summary.csv`` and ``summary.json`` (the rows and ``extra``) in ``folder``."""
    from pathlib import Path
    folder = Path(folder)
    atomic_write_text(folder / "summary.csv", csv_text(rows, keys))
    atomic_write_text(folder / "summary.json",
                      json.dumps(jsonable(dict(extra, points=rows)), indent=1,
                                 allow_nan=False) + "\n")
