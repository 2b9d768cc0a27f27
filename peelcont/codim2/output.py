"""A fold curve's files: ``NAME.csv`` (one row per fold), ``NAME.json`` and ``NAME.png``.

Written atomically (:mod:`peelcont.io`); the figure shows the fold's u and the peeling
work against the parameter, the folds of each sheet (before and after a cusp) as their
own line, the cusps marked, and any sampled branch values given overlaid as points.
"""

from __future__ import annotations

import math
from pathlib import Path

from peelcont.io import atomic_write_json


def table(curve) -> dict:
    """The CSV's columns, one row per fold along the curve."""
    pts = curve.points
    return {
        curve.key: [p.parameter for p in pts],
        "u": [p.u for p in pts],
        "force": [p.force for p in pts],
        "peeling_work": [p.peeling_work for p in pts],
        "sheet": [p.sheet for p in pts],
        "located_at": [p.located_at for p in pts],
        "sigma": [p.sigma for p in pts],
        "residual_norm": [p.residual_norm for p in pts],
        "second_eigenvalue": [float(p.eigenvalues[1]) if len(p.eigenvalues) > 1 else math.nan
                              for p in pts],
    }


def plot(curve, samples=(), scale: float = 1.0, xlabel=None):
    """u (left) and peeling work (right) against p / scale.

    ``curve`` is a FoldCurve or its :meth:`~peelcont.codim2.curve.FoldCurve.summary`;
    ``samples`` are dicts with the key, ``u`` and ``peeling_work`` (sampled branches),
    drawn as points."""
    from peelcont.studies._common import figure

    data = curve if isinstance(curve, dict) else curve.summary()
    key, points, cusps = data["key"], data["points"], data["cusps"]
    fig, (left, right) = figure(2, width=5.5, height=4.2)
    for sheet in sorted({p["sheet"] for p in points}):
        pts = [p for p in points if p["sheet"] == sheet]
        x = [p[key] / scale for p in pts]
        style = "-" if sheet == 0 else "--"
        label = "snap-off fold" if sheet == 0 else f"fold after cusp {sheet}"
        left.plot(x, [p["u"] for p in pts], style, label=label)
        right.plot(x, [p["peeling_work"] for p in pts], style, label=label)
    for c in cusps:
        for ax, y in ((left, c["u"]), (right, c["peeling_work"])):
            ax.plot([c[key] / scale], [y], "r*", ms=12, label="cusp")
    if samples:
        xs = [s[key] / scale for s in samples]
        left.plot(xs, [s["u"] for s in samples], "ko", mfc="none", label="branches")
        right.plot(xs, [s["peeling_work"] for s in samples], "ko", mfc="none",
                   label="branches")
    for ax in (left, right):
        ax.set_xscale("log" if all(p[key] > 0 for p in points) else "linear")
        ax.grid(alpha=0.3, which="both")
        ax.set_xlabel(xlabel or key)
    left.set_yscale("log")
    left.set(ylabel="u at the fold (nm)", title="snap-off point")
    right.set(ylabel="Π(fold) − Π(0) (nJ/m)", title="peeling work to the fold")
    left.legend(fontsize="small")
    return fig


def write(curve, out_dir, name: str, samples=()) -> list[Path]:
    """Write ``NAME.csv``, ``NAME.json`` and ``NAME.png`` into ``out_dir`` (created)."""
    from peelcont.studies._common import write_csv, write_png

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    cols = table(curve)
    # the CSV takes numbers; the text column goes as its own strings
    paths = [write_csv(out / f"{name}.csv", cols),
             atomic_write_json(out / f"{name}.json", curve.summary()),
             write_png(out / f"{name}.png", plot(curve, samples))]
    return paths
