"""Fig 8b: P(u) for A_H/A_H0 = 10, 3.33, 1, 0.333, 0.1 at E = E0, and the scaling identity.

The gecko scene (docs/theory.md §3, 300 elements, Δu ≤ 0.25 nm) at E = E0 with the Hamaker
constant A_H = ratio · A_H0, traced like Fig 8a (``stiffness-curves``): from u = 0 to a
little past the snap-off point (10 % of its u in arc length), stable solid, unstable
dashed, snap-off starred, logarithmic axes.

Scaling identity (docs/theory.md §8, exact): Π_int is linear in E and Π_c in A_H, so
Π(γE, A_H) = γ Π(E, A_H/γ): the two strips have the same equilibria at every u and
P(γE, A_H) = γ P(E, A_H/γ). The Fig 8b strip A_H/A_H0 = 1/γ is therefore the Fig 8a
strip E/E0 = γ with forces divided by γ (3.33 and 0.333 are 1/0.3 and 1/3 exactly).
Both families are traced independently and compared:

- on the curve: at up to 200 points u_i of each Fig 8b stable branch (the peak and the
  snap-off region included), the Fig 8a strip's state at exactly u_i, re-solved by
  Newton from its own nearest branch state, gives P_a(u_i); reported is
  max |P_a − γ P_b| / (γ P_b,peak) (relative to the peak, as P → 0 at u = 0);
- at the located points: peak force and its u, snap-off u and force, peeling work
  (W scales like P).

(γ = 1 is the reference strip on both sides, one trace: its differences are zero by
construction.) The differences are set by the Newton tolerance (relative 1e-9 of the
force scale) and the location tolerance of the special points, not by the meshes or
steps, which are the same (the engine's tolerances scale with the force scale, so both
traces take the same steps): the check fails only if the energies do not scale as they
should or one of the traces left its branch. Measured: 5e-11.

Quick mode: A_H/A_H0 = 0.1, 1/3, 1 (against E/E0 = 10, 3, 1) on 150 elements.
The full mode traces the Fig 8a partners too.

Run: ``peelcont study adhesion-curves [--quick]`` or
``python studies/adhesion_curves.py [--quick] [--out DIR]``; writes
``adhesion-curves.csv`` (one row per strip), ``.json`` and ``.png``.
"""

from __future__ import annotations

import sys

import numpy as np

from peelcont.studies._branches import (A_H0, E0, Strip, branch_numbers, cell, fig8a_strip,
                                        rounded, stability_pieces, stable_part, state_at,
                                        trace_to_snap_off)
from peelcont.studies._common import figure, study_main, write_study

NAME = "adhesion-curves"

#: A_H/A_H0 of Fig 8b, each the image 1/γ of the Fig 8a strip E/E0 = γ.
GAMMAS = (0.1, 0.3, 1.0, 3.0, 10.0)
QUICK_GAMMAS = (1.0, 3.0, 10.0)

#: Mesh elements (docs/theory.md §3), and in quick mode.
ELEMENTS = 300
QUICK_ELEMENTS = 150

#: Points per curve at which the families are compared (evenly spread over the stable
#: branch, plus the last stable point).
CHECK_POINTS = 200


def pair(gamma: float, elements: int):
    """The Fig 8b strip A_H/A_H0 = 1/γ and its Fig 8a partner E/E0 = γ."""
    return Strip(A_ratio=1.0 / gamma, elements=elements), fig8a_strip(gamma, elements)


def compare(trace_b, trace_a, gamma: float) -> dict:
    """The scaling check of one pair (module docstring)."""
    b, a = trace_b.branch, trace_a.branch
    last_b, last_a = stable_part(b), stable_part(a)
    u_end = min(b.lam[last_b], a.lam[last_a])
    candidates = np.flatnonzero(b.lam[:last_b + 1] <= u_end)
    picks = np.unique(np.concatenate([
        candidates[np.linspace(0, candidates.size - 1, min(CHECK_POINTS, candidates.size))
                   .round().astype(int)],
        [int(np.argmax(b.reaction[:last_b + 1]))]]))
    peak_b = gamma * b.peak_reaction
    worst, worst_u, iterations = 0.0, 0.0, 0
    for i in picks:
        u = float(b.lam[i])
        eq = state_at(trace_a.problem, a, u, 0, last_a)
        diff = abs(eq.reaction - gamma * float(b.reaction[i])) / peak_b
        iterations = max(iterations, eq.iterations)
        if diff > worst:
            worst, worst_u = diff, u
    nb, na = branch_numbers(trace_b), branch_numbers(trace_a)

    def rel(x_a, x_b, scale=1.0):
        return abs(x_a - scale * x_b) / abs(x_a)

    return {
        "gamma": gamma,
        "curve_max_relative_difference": worst,
        "curve_worst_u": worst_u,
        "points_compared": int(picks.size),
        "max_newton_iterations": iterations,
        "peak_force": rel(na["peak_force"], nb["peak_force"], gamma),
        "peak_u": rel(na["peak_u"], nb["peak_u"]),
        "snap_off_u": rel(na["snap_off_u"], nb["snap_off_u"]),
        "snap_off_force": rel(na["snap_off_force"], nb["snap_off_force"], gamma),
        "peeling_work": rel(na["peeling_work"], nb["peeling_work"], gamma),
    }


def run(quick: bool = False) -> dict:
    """Trace both families and compare them (module docstring)."""
    gammas = QUICK_GAMMAS if quick else GAMMAS
    elements = QUICK_ELEMENTS if quick else ELEMENTS
    strips, checks, numbers, curves = [], {}, {}, {}
    for gamma in gammas:
        strip_b, strip_a = pair(gamma, elements)
        trace_b, trace_a = trace_to_snap_off(strip_b), trace_to_snap_off(strip_a)
        label = f"A_H/A_H0={1.0 / gamma:.3g}"
        strips.append(strip_b)
        numbers[label] = branch_numbers(trace_b)
        checks[label] = compare(trace_b, trace_a, gamma)
        curves[label] = {
            "pieces": [{"u": rounded(lam), "P": rounded(P), "stable": st}
                       for lam, P, st in stability_pieces(trace_b.branch)],
            "partner_u": rounded(trace_a.branch.lam[:stable_part(trace_a.branch) + 1]),
            "partner_P_over_gamma": rounded(
                trace_a.branch.reaction[:stable_part(trace_a.branch) + 1] / gamma)}
    worst = max(max(c[k] for k in ("curve_max_relative_difference", "peak_force",
                                    "peak_u", "snap_off_u", "snap_off_force",
                                    "peeling_work"))
                for c in checks.values())
    key = {"scaling_max_relative_difference": worst, "scaling": checks, "strips": numbers}
    table = {"A_H_over_A_H0": [s.A_ratio for s in strips],
             "partner_E_over_E0": list(gammas)}
    for column in ("peak_force", "peak_u", "snap_off_u", "snap_off_force", "peeling_work"):
        table[column] = [cell(n[column]) for n in numbers.values()]
    table["scaling_curve_max_relative_difference"] = [
        c["curve_max_relative_difference"] for c in checks.values()]
    parameters = {"E": E0, "A_H0": A_H0, "A_H_over_A_H0": [s.A_ratio for s in strips],
                  "elements": elements, "check_points": CHECK_POINTS}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "curves": curves, "table": table}


def plot(result):
    """Fig 8b (left) and Fig 8a's partners scaled by 1/γ on top of it (right)."""
    fig, (left, right) = figure(2, width=6.0, height=4.8)
    numbers = result["key"]["strips"]
    for i, (label, curve) in enumerate(result["curves"].items()):
        color = f"C{i}"
        name = label.replace("A_H/A_H0=", "A_H/A_H0 = ")
        for piece in curve["pieces"]:
            for ax in (left, right):
                ax.plot(piece["u"], piece["P"], "-" if piece["stable"] else "--",
                        color=color, lw=1.3,
                        label=name if piece is curve["pieces"][0] else None)
        n = numbers[label]
        if n["snap_off_u"] is not None:
            left.plot([n["snap_off_u"]], [n["snap_off_force"]], "*", ms=11, color=color,
                      mec="k", mew=0.5)
        u, P = np.asarray(curve["partner_u"]), np.asarray(curve["partner_P_over_gamma"])
        marks = np.unique(np.searchsorted(u, np.geomspace(max(u[1], 1e-2), u[-1], 30)))
        marks = marks[marks < u.size]
        gamma = result["key"]["scaling"][label]["gamma"]
        right.plot(u[marks], P[marks], "o", ms=4, mfc="none", color=color,
                   label=f"E/E0 = {gamma:g}, P/γ")
    worst = result["key"]["scaling_max_relative_difference"]
    left.set(title="Fig 8b: P(u) at E = E0; ★ snap-off")
    right.set(title=f"Fig 8a partners E = γE0 as P/γ (○): max rel. diff {worst:.1e}")
    for ax in (left, right):
        ax.set(xscale="log", yscale="log", xlim=(0.01, 300.0), ylim=(1e-4, 1.0),
               xlabel="u (nm)", ylabel="P (N/m)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize="small", loc="lower right" if ax is left else "upper left")
    return fig


def write(result, out_dir=None):
    """Write adhesion-curves.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
