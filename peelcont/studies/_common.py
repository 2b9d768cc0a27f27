"""What every study shares: its output folder, its writers, a figure, a ``main``.

A study (see :mod:`peelcont.studies` for the contract) computes a result dict in
``run`` and hands it to :func:`write_study`, which writes ``NAME.csv`` (the result's
``table``), ``NAME.json`` (everything else) and ``NAME.png`` (its plot). Every file is
written with :mod:`peelcont.io`'s atomic writers, so an interrupted study never leaves a
truncated file behind and a reader never sees a half-written one. Unlike
:func:`peelcont.io.atomic_write_json`, which writes a non-finite number as null, a
study's JSON and CSV refuse one: a study's numbers are its result, and a NaN in them is
a failure to report, not a value.

Nothing here knows about peeling.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import time
from pathlib import Path

from peelcont.io import atomic_open, atomic_write_text
from peelcont.studies_cli import format_key_numbers


def output_dir(out=None) -> Path:
    """The folder ``out`` (default: the current folder), created if missing."""
    path = Path.cwd() if out is None else Path(out)
    path.mkdir(parents=True, exist_ok=True)
    return path


def write_json(path, obj) -> Path:
    """Write ``obj`` as indented JSON atomically; NaN or infinity is an error."""
    return atomic_write_text(path, json.dumps(obj, indent=2, allow_nan=False) + "\n")


def write_csv(path, columns: dict) -> Path:
    """Write equal-length ``columns`` (header → sequence of numbers) as CSV atomically.

    Floats keep 12 significant digits; a NaN or infinity is an error, as in JSON.
    """
    names = list(columns)
    lengths = {len(columns[n]) for n in names}
    if len(lengths) > 1:
        raise ValueError(f"columns of unequal length: { {n: len(columns[n]) for n in names} }")
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(names)
    for row in zip(*(columns[n] for n in names)):
        writer.writerow([_cell(v) for v in row])
    return atomic_write_text(path, buffer.getvalue())


def _cell(value):
    if isinstance(value, str):
        return value
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value {value} in a CSV column")
    return f"{value:.12g}"


def write_png(path, fig, dpi: int = 120) -> Path:
    """Save the matplotlib figure ``fig`` as PNG atomically."""
    with atomic_open(path, "wb") as f:
        fig.savefig(f, format="png", dpi=dpi)
    return Path(path)


def figure(ncols: int = 1, nrows: int = 1, *, width: float = 5.0, height: float = 4.0):
    """A figure with ``nrows × ncols`` axes of ``width × height`` inches each.

    Built on :class:`matplotlib.figure.Figure`, not pyplot: no backend or display is
    involved (the figure renders with Agg when saved), and nothing global is left open.

    Returns
    -------
    fig, axes
        ``axes`` is a single Axes for 1 × 1, else a flat list.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width * ncols, height * nrows), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel().tolist()
    return fig, axes[0] if len(axes) == 1 else axes


def write_study(name: str, result: dict, out_dir, plot) -> list[Path]:
    """Write ``NAME.csv``, ``NAME.json`` and ``NAME.png`` of a study's ``result``.

    ``result["table"]`` (header → column) goes to the CSV, all other entries to the
    JSON, and ``plot(result)`` must return the figure for the PNG.
    """
    out = output_dir(out_dir)
    summary = {key: value for key, value in result.items() if key != "table"}
    paths = [write_csv(out / f"{name}.csv", result["table"]),
             write_json(out / f"{name}.json", summary)]
    paths.append(write_png(out / f"{name}.png", plot(result)))
    return paths


def study_main(module_doc: str, run, write, argv=None) -> int:
    """The ``main`` of a study script: parse ``--quick`` and ``--out``, run, write, print."""
    parser = argparse.ArgumentParser(description=module_doc.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="coarse settings, seconds")
    parser.add_argument("--out", default=None,
                        help="output folder (default: the current folder)")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    result = run(quick=args.quick)
    elapsed = time.perf_counter() - start
    paths = write(result, args.out)
    print("\n".join(format_key_numbers(result["key"])))
    print(f"run: {elapsed:.2f} s; wrote " + ", ".join(str(p) for p in paths))
    return 0
