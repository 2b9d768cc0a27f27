"""Worst finite-difference errors of correct tangents across scenes: the numbers behind
the tolerance of :mod:`peelcont.verify.finite_difference`.

``python -m peelcont.verify.survey [--quick]`` verifies the gecko strip over the kernel
combinations, Gauss-point counts, a cutoff and stiffnesses E/E0 = 1/30 … 1e6, and the
built-in scenes, and prints per configuration the verdict and the worst normalised error
of each check over its states (initial, branch, stress), with the state it occurred at.
"""

from __future__ import annotations

import argparse
import time

QUICK = [
    ("full, 30 el.", "gecko", ["mesh.elements=30"]),
    ("E/E0=1e6, 30 el.", "gecko", ["mesh.elements=30", "material.E=2e6"]),
]
FULL = [
    *QUICK,
    ("thick, 30 el.", "gecko", ["mesh.elements=30", "adhesion.upper_face=false"]),
    ("flat, 30 el.", "gecko", ["mesh.elements=30", "adhesion.section_rotation=false"]),
    ("shear-rigid, 30 el.", "gecko", ["mesh.elements=30", "beam.shear=false"]),
    ("Gauss 1, 30 el.", "gecko", ["mesh.elements=30", "adhesion.gauss_points=1"]),
    ("Gauss 16, 30 el.", "gecko", ["mesh.elements=30", "adhesion.gauss_points=16"]),
    ("cutoff 10 nm, 150 el.", "gecko", ["mesh.elements=150", "adhesion.cutoff=10.0"]),
    ("E/E0=1/30", "gecko", ["material.E=0.0666667"]),
    ("E/E0=100", "gecko", ["material.E=200"]),
    ("E/E0=1e6", "gecko", ["material.E=2e6"]),
    ("gecko", "gecko", []),
    ("pure-bending", "pure-bending", []),
    ("kendall-angle", "kendall-angle", []),
]
CHECKS = [("gradient", "total"), ("gradient", "adhesion"), ("tangent", "total"),
          ("tangent", "adhesion"), ("dR/dλ", "free"), ("restriction", "free")]


def main(argv=None) -> int:
    from peelcont.scene import load_scene
    from peelcont.verify.check import verify_scene

    ap = argparse.ArgumentParser(prog="python -m peelcont.verify.survey")
    ap.add_argument("--quick", action="store_true", help="two small configurations")
    ap.add_argument("--points", type=int, default=3)
    args = ap.parse_args(argv)
    rows = QUICK if args.quick else FULL
    print(f"{'configuration':24s} verdict  time  " + "  ".join(
        f"{c[:4]}/{p[:4]:4s}" for c, p in CHECKS) + "  worst at")
    for label, name, sets in rows:
        t0 = time.perf_counter()
        report = verify_scene(load_scene(name, sets), points=args.points)
        dt = time.perf_counter() - t0
        worst = {}
        for s in report.states:
            for c in s.checks:
                k = (c.name, c.part)
                if k not in worst or c.worst.error > worst[k][0]:
                    worst[k] = (c.worst.error, s.name)
        ws = report.worst()
        at = "-" if ws is None else f"{ws[1].name} ({ws[1].part}) at {ws[0].name}"
        print(f"{label:24s} {'pass' if report.passed else 'FAIL':7s} {dt:5.0f}s " +
              "  ".join(f"{worst.get(k, (float('nan'),))[0]:9.1e}" for k in CHECKS) +
              f"  {at}  [{report.branch}]", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
