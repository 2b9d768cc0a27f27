"""Figures of a sweep: any summary field against any swept parameter.

One PNG per (field, parameter): the field against the parameter, one line per
combination of the other swept parameters (a grid), on logarithmic axes where the
values are positive and span at least :data:`DECADES` decades. A point without the field
(it failed, or its branch has no snap-off point) is drawn as a red cross on the axis's
bottom edge at its parameter value, so a hole in a curve is never mistaken for a
smooth one.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

#: Fields drawn by default.
DEFAULT_FIELDS = ("peak_force", "snap_off_u", "peeling_work")

#: A positive axis spanning this many decades or more is logarithmic.
DECADES = 2.0

#: Units of the fields of a displacement-controlled peel (docs/theory.md §2).
UNITS = {"peak_force": "N/m", "peak_u": "nm", "snap_off_u": "nm", "snap_off_force": "N/m",
         "peeling_work": "nJ/m", "peeling_work_energy": "nJ/m", "wall_time": "s",
         "setup_time": "s"}

#: At most this many lines per figure; beyond it the points are drawn unconnected.
MAX_LINES = 10


def _number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def spans_decades(values) -> bool:
    """True if every value is positive and max/min >= 10**DECADES."""
    vals = [v for v in values if _number(v)]
    return bool(vals) and min(vals) > 0 and max(vals) / min(vals) >= 10 ** DECADES


def plot_field(rows, x: str, y: str, keys, ax=None):
    """Draw field ``y`` of the sweep's ``rows`` against swept key ``x`` on ``ax``."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 4.4), dpi=110)
    others = [k for k in keys if k != x]
    groups: dict[tuple, list] = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in others), []).append(r)
    numeric_x = all(_number(r[x]) for r in rows)
    connect = len(groups) <= MAX_LINES
    missing = []
    for label, members in groups.items():
        members = sorted(members, key=lambda r: r[x]) if numeric_x else members
        good = [(r[x], r[y]) for r in members if r["status"] == "finished" and _number(r[y])]
        missing += [r for r in members if not (r["status"] == "finished" and _number(r[y]))]
        if not good:
            continue
        text = ", ".join(f"{k} = {v:g}" if _number(v) else f"{k} = {v}"
                         for k, v in zip(others, label)) or None
        xs, ys = zip(*good)
        ax.plot(xs, ys, "o-" if connect else "o", ms=4, label=text if connect else None)
    if missing:
        failed = [r for r in missing if r["status"] != "finished"]
        absent = [r for r in missing if r["status"] == "finished"]
        trans = ax.get_xaxis_transform()
        if failed:
            ax.plot([r[x] for r in failed], [0.02] * len(failed), "x", color="red", ms=9,
                    mew=2, transform=trans, clip_on=False, label="failed")
        if absent:
            ax.plot([r[x] for r in absent], [0.02] * len(absent), "|", color="0.4", ms=9,
                    transform=trans, clip_on=False, label=f"no {y}")
    if numeric_x and spans_decades([r[x] for r in rows]):
        ax.set_xscale("log")
    if spans_decades([r[y] for r in rows if r["status"] == "finished"]):
        ax.set_yscale("log")
    unit = UNITS.get(y)
    x_unit = _scene_unit(x)
    ax.set(xlabel=f"{x} [{x_unit}]" if x_unit else x,
           ylabel=f"{y} [{unit}]" if unit else y, title=f"{y} against {x}")
    ax.grid(alpha=0.3, which="both")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize="small")
    return ax


def _scene_unit(path: str) -> str:
    from peelcont.scene import SECTION_TYPES
    section, _, key = path.partition(".")
    param = SECTION_TYPES.get(section, None)
    param = param.params().get(key) if param else None
    return param.unit if param else ""


def figure_name(y: str, x: str) -> str:
    """File name of the figure of ``y`` against ``x``."""
    return f"{y}-vs-{x}.png"


def write_figures(folder, rows, keys, fields=DEFAULT_FIELDS) -> list[Path]:
    """One PNG per field and swept key in ``folder`` (atomically); returns the paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from peelcont.io import atomic_write_bytes

    paths = []
    for y in fields:
        for x in keys:
            fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=110)
            plot_field(rows, x, y, keys, ax)
            fig.tight_layout()
            buf = io.BytesIO()
            fig.savefig(buf, format="png")
            plt.close(fig)
            paths.append(atomic_write_bytes(Path(folder) / figure_name(y, x), buf.getvalue()))
    return paths
