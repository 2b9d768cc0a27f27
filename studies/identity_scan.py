"""The energy identity of the peeling work across stiffness and mesh, with the defaults.

For each gecko strip (docs/theory.md §3: E = E/E0 · E0, the scene's defaults otherwise,
traced to its snap-off point) the table shows the relative difference of the two
peeling works (the Hermite integral of P du and Π(snap-off) − Π(0), docs/theory.md §8),
whether it is within 1e-8, the reaction's rounding floor ε EA u_s / (ℓ P_max) that
bounds it on very stiff strips (PeelingProblem.reaction_rounding), and the cost: the
linearizations, points, location solves and the ripples counted instead of located.

Two settings, traced side by side:

- *default*: the shipped settings (``continuation.reaction_tolerance = 3e-6``, mesh
  ripples counted, not located);
- *before*: ``reaction_tolerance = 3e-5`` and every ripple located
  (``locate_ripples = true``), the settings the defaults replaced.

With ``--tolerance-check`` each strip is also traced with the Newton tolerance 1000
times tighter (1e-11): the identity barely moves, since the Newton tolerance is not what
limits it. With ``--repeats N`` (default 1) every strip is traced N times in each
setting, alternating, and the median wall time is shown.

Run from the repository root: ``python studies/identity_scan.py`` (``--quick``: E/E0 =
1, 100, 1e4 and E/E0 = 1 on 100 elements only).
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from peelcont.api import trace_scene  # noqa: E402
from peelcont.model.identity import IDENTITY_TOLERANCE, rounding_floor  # noqa: E402

#: Young's modulus of the reference strip [GPa] (docs/theory.md §3).
E0 = 2.0

#: (E/E0, elements): the stiffness range on the default mesh (E0/30 on "auto": 300
#: elements do not resolve its peel front, docs/mesh.md), and the default strip on
#: 100 to 3000 elements.
CASES = ((1 / 30, "auto"), (0.1, 300), (1.0, 300), (100.0, 300), (1e4, 300), (1e6, 300),
         (1e8, 300), (1.0, 100), (1.0, 1000), (1.0, 3000))
QUICK_CASES = ((1.0, 300), (100.0, 300), (1e4, 300), (1.0, 100))

SETTINGS = {"default": [],
            "before": ["continuation.reaction_tolerance=3e-5",
                       "continuation.locate_ripples=true"]}
TIGHT = ["continuation.tolerance=1e-11"]


def trace(ratio: float, elements, extra=()):
    """The strip traced to its snap-off point: (branch, problem, wall time)."""
    mesh = '"auto"' if elements == "auto" else str(int(elements))
    t = trace_scene("gecko", [f"material.E={E0 * ratio!r}", f"mesh.elements={mesh}",
                              'continuation.stop="snap-off"', *extra])
    return t.branch, t.problem, t.wall_time


def row(branch, problem, walls) -> dict:
    c = branch.counters
    return {"elements": problem.mesh.n_elements, "rel": branch.work_relative_difference,
            "W": branch.peeling_work, "floor": rounding_floor(branch, problem),
            "lin": c.linearizations, "points": len(branch), "loc": c.location_solves,
            "ripples": c.ripple_extrema + c.ripple_minima,
            "snap": branch.snap_off.lam if branch.snap_off is not None else float("nan"),
            "wall": statistics.median(walls)}


def scan(cases, repeats: int, tolerance_check: bool) -> list:
    out = []
    for ratio, elements in cases:
        rows, walls = {}, {name: [] for name in SETTINGS}
        for _ in range(repeats):  # alternating: default, before, default, before, ...
            for name, extra in SETTINGS.items():
                branch, problem, wall = trace(ratio, elements, extra)
                walls[name].append(wall)
                rows[name] = (branch, problem)
        result = {name: row(*rows[name], walls[name]) for name in SETTINGS}
        if tolerance_check:
            branch, problem, wall = trace(ratio, elements, TIGHT)
            result["tight"] = row(branch, problem, [wall])
        out.append((ratio, elements, result))
        print_row(ratio, elements, result, flush=True)
    return out


HEADER = ("| E/E0 | elements | identity (default) | ≤ 1e-8 | rounding floor | identity "
          "(before) | lin. default / before | points default / before | location solves "
          "default / before | ripples counted | wall s default / before | snap-off u "
          "default − before |")


def print_row(ratio, elements, r, flush=False):
    d, b = r["default"], r["before"]
    ok = "yes" if d["rel"] <= IDENTITY_TOLERANCE else "no (warned)"
    line = (f"| {ratio:.4g} | {d['elements']}{' (auto)' if elements == 'auto' else ''} "
            f"| {d['rel']:.1e} | {ok} | {d['floor']:.1e} | {b['rel']:.1e} "
            f"| {d['lin']} / {b['lin']} ({d['lin'] / b['lin']:.2f}) "
            f"| {d['points']} / {b['points']} | {d['loc']} / {b['loc']} | {d['ripples']} "
            f"| {d['wall']:.2f} / {b['wall']:.2f} | {d['snap'] - b['snap']:+.1e} |")
    if "tight" in r:
        t = r["tight"]
        line += f" tolerance 1e-11: identity {t['rel']:.1e}, lin. {t['lin']}"
    print(line, flush=flush)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--tolerance-check", action="store_true")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error("--repeats must be >= 1")
    trace(1.0, 50)  # compile the kernels before the first timed run
    print(HEADER)
    print("|" + "---|" * (HEADER.count("|") - 1))
    scan(QUICK_CASES if args.quick else CASES, args.repeats, args.tolerance_check)


if __name__ == "__main__":
    main()
