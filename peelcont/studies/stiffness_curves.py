"""Fig 8a: peeling force P(u) of the gecko strip for E/E0 = 0.1, 0.3, 1, 3, 10, 100, 1e3, 1e4.

The gecko scene (docs/theory.md §3: L = 200 nm, h = 10 nm, L_c = 150 nm, E0 = 2 GPa,
A_H = A_H0 = 0.1 GPa·nm³, r0 = 0.4 nm, 300 elements, Δu ≤ 0.25 nm) with E = ratio · E0,
its right end lifted by u under displacement control (docs/theory.md §8). Stable branch
solid, unstable dashed, snap-off point (first loss of stability) starred.

Each branch is traced from u = 0 to a little past its snap-off point: on along the
unstable branch for 10 % of the snap-off u in arc length, which shows the fold turning
back. The whole branch (through every later fold, back to u = 0 or to where the strip
stands on its free end) is what ``snap-energy`` traces; drawn here it would overlay
eight loops back to u = 0 on the stable curves this figure is about, at 2 to 6 times the
cost.

Axes are logarithmic, as in the paper: P spans two decades across the family and u
three. Forces ≤ 0 do not show on them: the middle panel repeats the curves with a linear
symmetric-logarithmic P axis (linear for |P| < 1e-3 N/m), where the stiffest strip's
snap-off (standing on its free end, P < 0) shows too. On these axes the soft strips'
snap-offs (E/E0 ≤ 3, u_s from 111 to 185 nm) lie a few hundredths of a decade apart,
under one another's stars, and the part past each snap-off spans well under 1 % of its
u: the right panel shows the snap-offs at u ≥ 90 nm on linear axes, and the bottom row
each snap-off zoomed (u − u_s from −2 d to d, d the farthest the branch past it gets from
u_s), where the stable branch visibly folds back into the unstable one, dashed.

What to read off (the checks of ``tests/studies/test_fe_studies.py``): as E → 0 the
peak tends to Kendall's 90° force (docs/theory.md §6, 30.641 mN/m; 1.02 times it at E0/10);
as E → ∞ it rises towards the free rigid strip's P∞,free = 5.529 N/m (S8b) and its u
shrinks towards that limit's 0.133 nm. Strips with E ≥ 1e3 E0 also trace the lowest
eigenvalue of K_qq, so that a near-singular point (docs/theory.md §8) before the snap-off is
reported: at 1e4 E0 the path passes a near-fold at u ≈ 1.7 nm without snapping, and the
first loss of stability is only where the strip, pivoting on its free corner, stands up
on its free end (u ≈ 195 nm).

Soft strips need fine meshes (docs/theory.md §8): with 150 elements E0/10 snaps early,
element by element, at u ≈ 42 nm, right at its peak; 300 elements resolve it (600 elements
move its peak by −0.2 % and its snap-off u by −0.005 %).

Quick mode: E/E0 = 0.1 (300 elements, traced only to u = 60 nm, past its peak at 47 nm:
tracing on to its snap-off is the long part of the full run), 1 and 1e4 (150 elements).

Run: ``peelcont study stiffness-curves [--quick]`` or
``python studies/stiffness_curves.py [--quick] [--out DIR]``; writes
``stiffness-curves.csv`` (one row per strip), ``.json`` (key numbers) and ``.png``.
"""

from __future__ import annotations

import math
import sys
from dataclasses import asdict

import numpy as np

from peelcont.analytic import kendall_force, rigid_free_strip, work_of_adhesion
from peelcont.studies._branches import (A_H0, E0, FIG8A_RATIOS, branch_numbers, cell,
                                        fig8a_strip, rounded, stability_pieces, stable_part,
                                        trace_to_snap_off)
from peelcont.studies._common import figure, study_main, write_study

NAME = "stiffness-curves"

#: Strip geometry (docs/theory.md §3), nm: for the analytic limits.
LENGTH, HEIGHT, ADHESIVE_LENGTH = 200.0, 10.0, 150.0

#: The strips: Fig 8a's E/E0 on the reference mesh.
STRIPS = tuple(fig8a_strip(r) for r in FIG8A_RATIOS)
QUICK_STRIPS = (fig8a_strip(0.1, 300, lambda_max=60.0), fig8a_strip(1.0, 150),
                fig8a_strip(1e4, 150))

#: Lower end of the logarithmic u axis, nm.
U_MIN = 0.01

#: The right panel's P axis is logarithmic beyond ± this force and linear inside [N/m].
SYMLOG_LINEAR = 1e-3

#: Size of the snap-off stars, points.
STAR_SIZE = 10

#: Snap-offs at u ≥ this [nm] (the soft strips', a few hundredths of a decade apart on
#: the log–log axes) are repeated in a panel with linear axes.
CROWD_FROM_U = 90.0

#: A snap-off zoom shows u − u_s from −ZOOM_BEFORE d to d, d the farthest the branch
#: past the snap-off gets from u_s (:func:`snap_window`).
ZOOM_BEFORE = 2.0


def limits() -> dict:
    """The analytic limits of the family (docs/theory.md §6): Kendall at 90° and P∞,free."""
    free = rigid_free_strip(length=LENGTH, adhesive_length=ADHESIVE_LENGTH, hamaker=A_H0)
    return {"kendall_force_90": float(kendall_force(E0, HEIGHT, work_of_adhesion(A_H0),
                                                    math.pi / 2)),
            "P_inf_free": free.force, "P_inf_free_u": free.u}


def run(quick: bool = False) -> dict:
    """Trace every strip to a little past its snap-off (module docstring)."""
    strips = QUICK_STRIPS if quick else STRIPS
    traces = [trace_to_snap_off(s) for s in strips]
    ref = limits()
    numbers = {f"E/E0={s.E_ratio:g}": branch_numbers(t) for s, t in zip(strips, traces)}
    softest, stiffest = numbers[f"E/E0={strips[0].E_ratio:g}"], \
        numbers[f"E/E0={strips[-1].E_ratio:g}"]
    key = {
        **ref,
        "softest_peak_over_kendall": softest["peak_force"] / ref["kendall_force_90"],
        "stiffest_peak_over_rigid": stiffest["peak_force"] / ref["P_inf_free"],
        "strips": numbers,
    }
    curves = {}
    for s, t in zip(strips, traces):
        b = t.branch
        curves[f"E/E0={s.E_ratio:g}"] = [{"u": rounded(lam), "P": rounded(P), "stable": st}
                                         for lam, P, st in stability_pieces(b)]
    table = {"E_over_E0": [s.E_ratio for s in strips], "elements": [s.elements for s in strips]}
    for column in ("peak_force", "peak_u", "snap_off_u", "snap_off_force", "snap_off_kind",
                   "peeling_work", "wall_time"):
        table[column] = [cell(numbers[f"E/E0={s.E_ratio:g}"][column]) for s in strips]
    table["near_singular_u"] = [cell(n["near_singular"][0]["u"] if n["near_singular"]
                                     else None) for n in numbers.values()]
    table["near_singular_eigenvalue"] = [
        cell(n["near_singular"][0]["eigenvalue"] if n["near_singular"] else None)
        for n in numbers.values()]
    parameters = {"E0": E0, "A_H": A_H0, "strips": [asdict(s) for s in strips],
                  "trace": "to 10 % of the snap-off u past it (arc length)",
                  "stable_points": [stable_part(t.branch) + 1 for t in traces]}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "curves": curves, "table": table}


def _draw_strip(ax, pieces, numbers, color, label=None, scale=1.0, shift=0.0):
    """One strip's curve (stable solid, unstable dashed), its snap-off star and near-folds;
    u is drawn shifted by ``shift`` [nm], P multiplied by ``scale``."""
    for piece in pieces:
        style = "-" if piece["stable"] else "--"
        ax.plot(np.subtract(piece["u"], shift), scale * np.asarray(piece["P"]), style,
                color=color, lw=1.3, label=label if piece is pieces[0] else None)
    if numbers["snap_off_u"] is not None:
        u_s, P_s = numbers["snap_off_u"], numbers["snap_off_force"]
        if P_s > 0 or ax.get_yscale() != "log":
            ax.plot([u_s - shift], [scale * P_s], "*", ms=STAR_SIZE, color=color, mec="k",
                    mew=0.5)
    for near in numbers["near_singular"]:
        ax.plot([near["u"] - shift], [scale * near["force"]], "D", ms=6, color=color,
                mec="k", mew=0.5)


def snap_window(pieces, u_s: float):
    """Limits of a strip's snap-off zoom, in (u − u_s [nm], P [N/m]).

    The pieces after the first (the branch past the snap-off) reach at most ``d`` from
    u_s in u; the window is u − u_s ∈ [−ZOOM_BEFORE d, d], so that the part past the
    snap-off spans at least 1/(ZOOM_BEFORE + 1) of the width, and P spans the points
    inside it, padded by 8 %.
    """
    after = [u for piece in pieces[1:] for u in piece["u"]]
    d = max((abs(u - u_s) for u in after), default=0.0) or 1e-3 * max(u_s, 1.0)
    lo, hi = -ZOOM_BEFORE * d, d
    P = [p for piece in pieces for u, p in zip(piece["u"], piece["P"]) if lo <= u - u_s <= hi]
    pad = 0.08 * (max(P) - min(P)) or 0.05 * abs(max(P)) or 1e-6
    return (lo, hi), (min(P) - pad, max(P) + pad)


def _main_panels(left, right, result, colors):
    strips = result["key"]["strips"]
    for label, pieces in result["curves"].items():
        for ax in (left, right):
            _draw_strip(ax, pieces, strips[label], colors[label], label)
    key = result["key"]
    left.axhline(key["kendall_force_90"], color="k", ls=":", lw=1.0,
                 label="Kendall 90° (E → 0)")
    left.axhline(key["P_inf_free"], color="k", ls="-.", lw=1.0,
                 label="P∞,free (rigid, S8b)")
    left.set(xlim=(U_MIN, 300.0), ylim=(1e-3, 10.0), xlabel="u (nm)", ylabel="P (N/m)",
             title="Fig 8a: P(u); solid stable, dashed unstable, ★ snap-off, ◆ near-fold")
    right.axhline(0.0, color="k", lw=0.6)
    right.set_yscale("symlog", linthresh=SYMLOG_LINEAR)
    right.set(xscale="log", xlim=(U_MIN, 300.0), ylim=(-10.0, 10.0), xlabel="u (nm)",
              ylabel="P (N/m)",
              title=f"same, P symmetric-log (linear for |P| < {SYMLOG_LINEAR:g} N/m)")
    for ax in (left, right):
        ax.grid(alpha=0.3, which="both")
    left.legend(fontsize="small", loc="lower left")
    right.legend(fontsize="small", loc="lower left")


def _crowd_panel(ax, result, colors):
    """The snap-offs at u ≥ CROWD_FROM_U on linear axes, where the soft strips' stars, a
    few hundredths of a decade apart on the log–log axes, no longer overlap."""
    strips = result["key"]["strips"]
    crowd = [label for label, n in strips.items() if n["snap_off_u"] is not None
             and n["snap_off_u"] >= CROWD_FROM_U and n["snap_off_force"] > 0]
    if not crowd:
        ax.set_axis_off()
        return
    for label in crowd:
        _draw_strip(ax, result["curves"][label], strips[label], colors[label], label,
                    scale=1e3)
    u = [strips[label]["snap_off_u"] for label in crowd]
    P = [1e3 * strips[label]["snap_off_force"] for label in crowd]
    ax.set(xlim=(min(u) - 15.0, max(u) + 10.0), ylim=(0.85 * min(P), 1.15 * max(P)),
           xlabel="u (nm)", ylabel="P (mN/m)",
           title=f"snap-offs at u ≥ {CROWD_FROM_U:g} nm, linear axes")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", loc="upper right")


def _zoom_panel(ax, label, pieces, numbers, color):
    """A strip's snap-off zoomed (:func:`snap_window`): the fold turning back, dashed."""
    u_s = numbers["snap_off_u"]
    (x_lo, x_hi), (y_lo, y_hi) = snap_window(pieces, u_s)
    _draw_strip(ax, pieces, numbers, color, scale=1e3, shift=u_s)
    ax.set(xlim=(x_lo, x_hi), ylim=(1e3 * y_lo, 1e3 * y_hi), xlabel="u − u_s (nm)")
    ax.set_title(f"{label}\nu_s = {u_s:.4g} nm", fontsize="small")
    ax.tick_params(labelsize="x-small")
    ax.ticklabel_format(useOffset=False)
    ax.grid(alpha=0.3)


def plot(result):
    """Fig 8a: log–log P(u) (left), the same on a symmetric-log P axis (middle), the
    crowded soft-strip snap-offs on linear axes (right), and below each strip's
    snap-off zoomed, where the unstable part past it shows dashed."""
    from matplotlib.figure import Figure

    colors = {label: f"C{i % 10}" for i, label in enumerate(result["curves"])}
    zoomed = [label for label, n in result["key"]["strips"].items()
              if n["snap_off_u"] is not None]
    fig = Figure(figsize=(15.0, 8.4), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=(1.75, 1.0))
    left, right, crowd = top.subplots(1, 3, width_ratios=(1.0, 1.0, 0.6))
    left.set(xscale="log", yscale="log")
    _main_panels(left, right, result, colors)
    _crowd_panel(crowd, result, colors)
    if zoomed:
        zooms = bottom.subplots(1, len(zoomed), squeeze=False)[0]
        for ax, label in zip(zooms, zoomed):
            _zoom_panel(ax, label, result["curves"][label], result["key"]["strips"][label],
                        colors[label])
        zooms[0].set_ylabel("P (mN/m)")
        bottom.suptitle("each snap-off zoomed: the stable branch (solid) folds back "
                        "unstable (dashed)", fontsize="medium")
    return fig


def write(result, out_dir=None):
    """Write stiffness-curves.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
