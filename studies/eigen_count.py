"""Time per continuation point against the number k of lowest eigenvalues asked for.

Not a figure of the paper: the measurement behind issue 18's "eigenvalues at a bounded
price" — asking for k of the lowest eigenvalues should cost at most about k/3 times as
much as asking for 3. Each scene's branch is traced short (``continuation.max_steps``
= ``STEPS``) with ``continuation.eigenvalues`` = k for k = 0, 1, …, 10, ``ROUNDS``
times in rounds (every k once per round, so that the load of a shared machine falls on
all alike); the table gives per k the median continuation time per point
(``branch.wall_time`` / points), its ratio to that of k = 3 against k/3, the same ratio
for the eigenvalue share alone (time per point minus that of k = 0), and which method
of :mod:`peelcont.linalg.eigen` answered the calls (an
:class:`~peelcont.linalg.eigensolver.EigenSolver` in place of the engine's calls; the
counts are deterministic).

Scenes: the built-in ``gecko`` and :data:`CLIFF`, the scene of issue 18 (shear-rigid,
494 elements, cutoff 7.78 nm: a penalty-stiff tangent, whose lowest eigenvalues are
about 1e-12 of ‖K‖∞), by default; ``--scenes`` names others (built-in names or TOML
files).

Run: ``python studies/eigen_count.py [--quick] [--scenes gecko kendall-angle …]
[--steps N] [--rounds R] [--ks 0 3 5 10]`` (``--steps 100000`` traces whole branches).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

import peelcont.continuation.pseudo_arclength as pseudo_arclength
from peelcont.linalg.eigensolver import METHODS, EigenSolver

#: The scene of issue 18 that asked for 5 eigenvalues instead of 4.
CLIFF = """\
name = "cliff"

[geometry]
length = 124.03
height = 10.0
adhesive_length = 124.03

[material]
E = 11419.85
nu = 0.3826
shear_factor = 0.6625

[adhesion]
hamaker = 0.0441
r0 = 0.5154
gauss_points = 4
section_rotation = false
upper_face = true
cutoff = 7.78

[mesh]
elements = 494

[beam]
shear = false

[continuation]
max_steps = 100
eigenvalues = 5
"""
#: Points per branch (``continuation.max_steps``), and in the quick run.
STEPS = 100
STEPS_QUICK = 30
#: Rounds (traces of each scene and k), and in the quick run.
ROUNDS = 3
ROUNDS_QUICK = 1
#: The numbers of eigenvalues.
KS = tuple(range(11))
#: The reference k of the bound.
K_REF = 3


def _trace(source, k: int, steps: int):
    """(branch, solver) of one short trace with k eigenvalues per point."""
    from peelcont.continuation import continuation
    from peelcont.model import PeelingProblem
    from peelcont.runner import options_from_scene
    from peelcont.scene import load_scene

    scene = load_scene(source, [f"continuation.max_steps={steps}"])
    options = options_from_scene(scene).with_changes(n_eigenvalues=k)
    solver = EigenSolver()
    saved = pseudo_arclength.lowest_eigenpairs, pseudo_arclength.factored_lowest_eigenpairs

    def counted(ab, k, counts=None, **kw):  # the solver keeps the counts of every call
        return solver(ab, k, **kw)

    def counted_factored(fact, k, counts=None, **kw):  # (the engine's call with K's LDLᵀ)
        return solver(fact.ab, k, lt=fact.lt, negative=fact.negative_count, **kw)

    pseudo_arclength.lowest_eigenpairs = counted
    pseudo_arclength.factored_lowest_eigenpairs = counted_factored
    try:
        branch = continuation(PeelingProblem(scene), options)
    finally:
        pseudo_arclength.lowest_eigenpairs, pseudo_arclength.factored_lowest_eigenpairs = saved
    return branch, solver


def scan(source, ks=KS, steps: int = STEPS, rounds: int = ROUNDS) -> dict:
    """k → {"ms_per_point", "points", "counts"} for one scene (medians over rounds)."""
    _trace(source, K_REF, min(steps, 10))  # kernels loaded
    times = {k: [] for k in ks}
    out = {}
    for r in range(rounds):
        order = list(ks) if r % 2 == 0 else list(ks)[::-1]
        for k in order:
            branch, solver = _trace(source, k, steps)
            times[k].append(1e3 * branch.wall_time / len(branch))
            out[k] = {"points": len(branch), "counts": solver.counts.to_dict()}
    for k in ks:
        out[k]["ms_per_point"] = statistics.median(times[k])
    return out


def format_scan(name: str, res: dict) -> str:
    ref = res[K_REF]["ms_per_point"]
    base = res[0]["ms_per_point"] if 0 in res else float("nan")
    methods = [m for m in METHODS if any(r["counts"][m] for r in res.values())]
    head = (f"{'k':>3s} {'ms/point':>9s} {'/ k=3':>6s} {'k/3':>5s} {'eig /k=3':>9s} "
            f"{'points':>6s} {'BII steps/call':>14s} " + " ".join(f"{m:>12s}" for m in methods))
    lines = [f"{name}: median time per point over the rounds", head]
    for k, r in res.items():
        c = r["counts"]
        eig = (r["ms_per_point"] - base) / (ref - base) if ref > base else float("nan")
        steps = c["block_iterations"] / c["calls"] if c["calls"] else 0.0
        lines.append(f"{k:3d} {r['ms_per_point']:9.2f} {r['ms_per_point'] / ref:6.2f} "
                     f"{k / K_REF:5.2f} {eig:9.2f} {r['points']:6d} {steps:14.2f} "
                     + " ".join(f"{c[m]:12d}" for m in methods))
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="short branches, one round")
    ap.add_argument("--scenes", nargs="+", default=["gecko", "cliff"],
                    help="built-in scene names, TOML files, or 'cliff' (issue 18's)")
    ap.add_argument("--steps", type=int, help=f"points per branch (default {STEPS})")
    ap.add_argument("--rounds", type=int, help=f"rounds (default {ROUNDS})")
    ap.add_argument("--ks", type=int, nargs="+", help="the k to trace (default 0..10)")
    args = ap.parse_args(argv)
    steps = args.steps or (STEPS_QUICK if args.quick else STEPS)
    rounds = args.rounds or (ROUNDS_QUICK if args.quick else ROUNDS)
    ks = tuple(args.ks) if args.ks else KS
    if K_REF not in ks:
        ks = tuple(sorted(set(ks) | {K_REF}))
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.scenes:
            source = name
            if name == "cliff":
                source = Path(tmp) / "cliff.toml"
                source.write_text(CLIFF)
            print(format_scan(name, scan(source, ks, steps, rounds)), flush=True)
            print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
