"""Rigid limits: P∞,1 and the hinged strip's P∞,2(α) (S8) with its maximum; P∞,free (S8b).

The reference strip (docs/theory.md §3: L = 200 nm, h = 10 nm, L_c = 150 nm,
A_H = 0.1 GPa·nm³, r0 = 0.4 nm) made rigid, in three ways (docs/theory.md §6):

- lifted without rotating, P∞,1 = −L_c T_min: the whole adhesive length at the maximum
  tension at once;
- hinged at its bottom-left corner and rotated by α, P(α) of (S8), whose maximum over α
  is P∞,2 (docs/theory.md §6: 6.5062 N/m at α ≈ 5.12e-4 rad);
- free, lift v and rotation α both free (S8b): its branch from u = 0 and its peak
  P∞,free (theory §6: 5.529 N/m at u ≈ 0.133 nm), the limit the beam tends to as E → ∞.

Curves over α log-spaced in 1e-6…1e-1 rad (121 angles; 26 in quick mode); the maxima
are refined by the models themselves, so the key numbers do not depend on the grid.
The right panel plots both branches against the lift of the load point: u = v + α L for
the free strip (S8b) and u = L sin α − (h/2)(1 − cos α) for the hinged one, the rise of
the axis point at X = L rotating about the corner (S8's lever L* is its abscissa).

Run: ``peelcont study rigid-limits [--quick]`` or
``python studies/rigid_limits.py [--quick] [--out DIR]``.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from peelcont.analytic import (
    free_rotation_force,
    free_strip_branch,
    rigid_fixed_rotation_force,
    rigid_free_rotation,
    rigid_free_strip,
)
from peelcont.studies._common import figure, study_main, write_study

NAME = "rigid-limits"

#: Strip length, thickness and adhesive length, nm (docs/theory.md §3).
LENGTH = 200.0
HEIGHT = 10.0
ADHESIVE_LENGTH = 150.0

#: Rotations of the curves, rad.
ANGLES = np.logspace(-6.0, -1.0, 121)
QUICK_ANGLES = np.logspace(-6.0, -1.0, 26)

#: Range of the force–lift panel, nm.
LIFT_RANGE = (0.0, 2.0)


def hinged_lift(alpha):
    """Lift of the axis point at X = L of the strip hinged at its corner (module docstring)."""
    return LENGTH * math.sin(alpha) - 0.5 * HEIGHT * (1.0 - math.cos(alpha))


def run(quick: bool = False) -> dict:
    """P(α) of the hinged and the free rigid strip, and the three limits (module docstring)."""
    angles = QUICK_ANGLES if quick else ANGLES
    geometry = dict(length=LENGTH, adhesive_length=ADHESIVE_LENGTH)
    hinged_force = [free_rotation_force(a, height=HEIGHT, **geometry) for a in angles]
    free = free_strip_branch(alphas=angles, **geometry)
    table = {
        "alpha": angles.tolist(),
        "P_hinged": hinged_force,
        "u_hinged": [hinged_lift(a) for a in angles],
        "P_free": [s.force for s in free],
        "u_free": [s.u for s in free],
        "v_free": [s.v for s in free],
    }
    fixed = rigid_fixed_rotation_force(ADHESIVE_LENGTH)
    hinged = rigid_free_rotation(height=HEIGHT, **geometry)
    peak = rigid_free_strip(**geometry)
    key = {
        "P_inf_1": fixed,
        "P_inf_2": {"force": hinged.force, "angle": hinged.angle,
                    "u": hinged_lift(hinged.angle)},
        "P_inf_free": {"force": peak.force, "u": peak.u, "v": peak.v, "angle": peak.angle},
        "P_inf_2_over_P_inf_1": hinged.force / fixed,
        "P_inf_free_over_P_inf_2": peak.force / hinged.force,
    }
    parameters = {"L": LENGTH, "h": HEIGHT, "L_c": ADHESIVE_LENGTH,
                  "angles": [float(angles[0]), float(angles[-1]), len(angles)]}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "table": table}


def plot(result):
    """P against α (left, log) and against the lift u (right), limits marked."""
    table, key = result["table"], result["key"]
    fig, (left, right) = figure(2)
    hinged, peak = key["P_inf_2"], key["P_inf_free"]
    for ax, x, x_hinged, x_free in ((left, "alpha", hinged["angle"], peak["angle"]),
                                    (right, "u", hinged["u"], peak["u"])):
        ax.axhline(key["P_inf_1"], color="k", lw=1,
                   label=f"P∞,1 = {key['P_inf_1']:.4g} N/m (no rotation)")
        column = "alpha" if x == "alpha" else "u_hinged"
        line, = ax.plot(table[column], table["P_hinged"], label="hinged at x = 0 (S8)")
        ax.plot(x_hinged, hinged["force"], "o", color=line.get_color(),
                label=f"P∞,2 = {hinged['force']:.4f} N/m")
        column = "alpha" if x == "alpha" else "u_free"
        line, = ax.plot(table[column], table["P_free"], label="free (S8b)")
        ax.plot(x_free, peak["force"], "s", color=line.get_color(),
                label=f"P∞,free = {peak['force']:.4f} N/m")
        ax.set_ylabel("force P (N/m)")
        ax.set_ylim(0, 1.1 * key["P_inf_1"])
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    left.set_xscale("log")
    left.set(xlabel="rotation α (rad)", title="rigid strip: force against rotation")
    right.set(xlabel="lift of the load point u (nm)", xlim=LIFT_RANGE,
              title="force against lift")
    return fig


def write(result, out_dir=None):
    """Write rigid-limits.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
