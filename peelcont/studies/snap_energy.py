"""Snap energy: the energy each Fig 8a strip releases when it snaps at its snap-off point.

Beyond the paper. For E/E0 = 0.1, 0.3, 1, 3, 10, 100, 1e3, 1e4 (the gecko scene of
docs/theory.md §3, A_H = A_H0, 300 elements, 600 for E0/10 (see :data:`ELEMENTS`),
Δu ≤ 0.25 nm): under displacement control the strip cannot follow its branch past the
snap-off point u_s (a fold: the first loss of stability, docs/theory.md §8); it jumps at
fixed u = u_s to another stable equilibrium, and the energy released (into vibration,
eventually heat) is

    ΔΠ = Π(snap-off state) − Π(stable state after, at u = u_s),   Π = Π_int + Π_c.

The state after is looked for on the whole branch (``_branches.trace_whole``: through
every fold, until the branch returns to u = 0, the strip detaches, or it stands on its
free end and turns over, beyond which the branch only mirrors the states before): the
first stable point of a later part of the branch at λ = u_s, bracketed by two stable
branch points and re-solved at exactly u_s by Newton (:func:`peelcont.model.newton_at`)
from the nearer one, its stability confirmed by the lowest eigenvalue of K_qq. Every
such crossing is listed (``candidates``); the first along the branch, the one its
unstable part leads to from the fold, is reported (which valley a real snap reaches
only a dynamic simulation could tell; here every strip has at most one).

If the branch holds none, the strip is given as detached, hanging straight down from
its pulled end (Π_int = 0, Π_c of that state, evaluated): a detached strip is a
mechanism (it can swing about its pulled end), its tangent singular, so it is an end
state, not a failure. Hanging straight, a strip of length L reaches below the
substrate unless u_s > L − y0; when it would touch (gap of its free end below
:data:`DETACHED_GAP`), Newton relaxes the straight strip standing on its free end
instead, and that state is reported if it converges and is stable.

Check (the energy identity along the branch, docs/theory.md §8): the system is conservative,
so Π(after) − Π(snap-off) also equals the work ∫ P du along the branch from the snap-off
point to the state after (unstable part included; the released energy is the area
the branch encloses between u_s and its return). ``area_difference_over_peeling_work``
compares the two, relative to the peeling work: the quadrature error of a work integral
scales with the work integrated, not with a small difference of it.

What is found (full mode): E/E0 = 0.3 to 1e3 snap onto a later stable part of their own
branch, where only the free end region still adheres (P within 1e-3 of 0 N/m for
E ≤ 10 E0; 0.005 and 0.07 N/m for 100 and 1e3 E0, whose stiff arm pivots on its
adhered corner). ΔΠ is 6–20 % of the peeling work (3 % at 1e4 E0): most of the
adhesion is paid for quasi-statically before the snap. 1e4 E0, which passes its
near-fold at u ≈ 1.7 nm without snapping, snaps only when standing on its free end
(u_s ≈ 195 nm); its branch holds no stable state at u_s, and the state after is the
straight strip standing on its end face (found from the hanging strip, stable). E0/10
has neither: its tip-adhered stable part ends at u ≈ 157 nm, below u_s ≈ 185 nm, and
hanging straight it would reach 10 nm below the substrate; no state after is reported
(a curled strip with its end lying on the substrate may exist on another branch).

Quick mode: E/E0 = 1 and 1e4 on 150 elements. In full mode E0/10 on 600
elements is the longest trace. The whole branch of 1e3 E0 (and of
1e4 E0 on 150 elements) fails near the turn-over, the strip standing on its free end
(see ``ended_by``), after the part that holds the state after its snap.

Run: ``peelcont study snap-energy [--quick]`` or
``python studies/snap_energy.py [--quick] [--out DIR]``; writes ``snap-energy.csv``
(one row per strip), ``.json`` and ``.png``.
"""

from __future__ import annotations

import math
import sys
from dataclasses import asdict

import numpy as np

from peelcont.studies._branches import (FIG8A_RATIOS, Strip, cell, rounded,
                                        stability_pieces, state_at, trace_whole)
from peelcont.studies._common import study_main, write_study

NAME = "snap-energy"

#: Elements per E/E0 where the reference mesh's 300 do not resolve the snap: on 300
#: elements E0/10 snaps first by one element (its branch loops u = 184.749 → 184.744 →
#: 184.778 nm, so the "state after" would be the snap-off state's neighbour); on 450
#: and 600 elements the loop is gone and the branch turns straight back after the fold.
ELEMENTS = {0.1: 600}

#: The strips: Fig 8a's (no eigenvalues: the whole branch is long, and the LDLᵀ
#: inertia decides stability).
STRIPS = tuple(Strip(E_ratio=r, elements=ELEMENTS.get(r, 300)) for r in FIG8A_RATIOS)
QUICK_STRIPS = (Strip(E_ratio=1.0, elements=150), Strip(E_ratio=1e4, elements=150))

#: A strip hanging straight from its pulled end counts as detached when its free end
#: is at least this far from the substrate, nm (ten Lennard-Jones distances r0: the
#: film energy there is below 1 % of w∞ per unit area).
DETACHED_GAP = 4.0

#: u range of the branch panels (logarithmic: the stiff strips snap within 10 nm), nm.
U_RANGE = (0.05, 250.0)


def hanging_state(problem, u: float) -> np.ndarray:
    """q of the strip hanging straight down from its pulled end at lift u: θ = π/2,
    x = L, y = y0 + u − (L − X); unstrained (Γ1 = Γ2 = κ = 0 in S1)."""
    X = problem.mesh.X
    L = problem.scene.geometry.length
    full = np.zeros((X.size, 3))
    full[:, 0] = L - X
    full[:, 1] = u - (L - X)
    full[:, 2] = 0.5 * math.pi
    return full.ravel()[problem.free_dofs]


def candidates(problem, branch) -> list[dict]:
    """Stable states at u = u_s on the branch after the snap-off point (module docstring),
    in branch order, one per stable part of the branch, each re-solved at exactly u_s."""
    sp = branch.snap_off
    u_s, lam, stable = sp.lam, branch.lam, branch.stable
    found, seen = [], set()
    for i in range(sp.index + 1, len(branch) - 1):
        if not (stable[i] and stable[i + 1]) or (lam[i] - u_s) * (lam[i + 1] - u_s) > 0.0:
            continue
        first, last = _stable_run(stable, i)
        if first in seen:
            continue
        start = i if abs(lam[i] - u_s) <= abs(lam[i + 1] - u_s) else i + 1
        try:
            eq = state_at(problem, branch, u_s, start, start)
        except RuntimeError:
            continue
        if not eq.stable:
            continue
        seen.add(first)
        # work along the branch from the snap-off point to eq: the Hermite work up to
        # the nearer bracketing point, then the trapezoid over the rest of the way to u_s
        work = (branch.work[start] - sp.work
                + 0.5 * (branch.reaction[start] + eq.reaction) * (u_s - lam[start]))
        found.append({"segment_u": [float(lam[first]), float(lam[last])],
                      "equilibrium": eq, "branch_work": float(work)})
    return found


def _stable_run(stable, i) -> tuple[int, int]:
    """First and last index of the run of stable points that holds point i."""
    first, last = i, i
    while first > 0 and stable[first - 1]:
        first -= 1
    while last + 1 < len(stable) and stable[last + 1]:
        last += 1
    return first, last


def off_branch_state(problem, u_s: float):
    """The detached (hanging) strip at u_s, or the strip standing on its free end if the
    hanging one would touch the substrate; (kind, q, lowest eigenvalue or None)."""
    q = hanging_state(problem, u_s)
    gap = float(problem.lower_face_gaps(q, u_s)[0])
    if gap >= DETACHED_GAP and problem.admissible(q, u_s):
        return "detached (hanging from its pulled end)", q, None
    try:
        eq = state_at(problem, None, u_s, q_start=q)
    except (RuntimeError, np.linalg.LinAlgError, ValueError):
        return "none found (the hanging strip would touch the substrate)", None, None
    if not eq.stable:
        return "none found (standing on its free end is unstable)", None, None
    return "standing on its free end (off the traced branch)", eq.q, eq.lowest_eigenvalue


def snap(trace) -> dict:
    """The snap of one traced whole branch (module docstring)."""
    problem, branch = trace.problem, trace.branch
    sp = branch.snap_off
    if sp is None:
        raise RuntimeError(f"{trace.strip}: no snap-off point ({trace.ended_by})")
    u_s, before = sp.lam, sp.energies
    found = candidates(problem, branch)
    out = {"E_over_E0": trace.strip.E_ratio, "elements": trace.strip.elements,
           "snap_off_u": u_s, "snap_off_force": sp.reaction,
           "snap_off_kind": sp.coincides_with or "stability loss",
           "energy_before": before["total"], "adhesion_before": before["adhesion"],
           "peeling_work": branch.peeling_work, "ended_by": trace.ended_by,
           "points": len(branch), "wall_time": trace.wall_time,
           "candidates": [{"segment_u": c["segment_u"],
                           "released": before["total"] - c["equilibrium"].energies["total"],
                           "force_after": c["equilibrium"].reaction}
                          for c in found]}
    if found:
        first = found[0]
        eq = first["equilibrium"]
        after, force_after, eigenvalue = eq.energies, eq.reaction, eq.lowest_eigenvalue
        out["state_after"] = "on the branch"
        out["segment_u"] = first["segment_u"]
        released_by_area = -first["branch_work"]
        q_after = eq.q
    else:
        kind, q_after, eigenvalue = off_branch_state(problem, u_s)
        out["state_after"] = kind
        out["segment_u"] = None
        released_by_area = None
        if q_after is None:
            after, force_after = None, None
        else:
            after, force_after = (problem.energies(q_after, u_s),
                                  problem.reaction(q_after, u_s))
    if after is None:
        out.update(released=None, energy_after=None, adhesion_after=None,
                   internal_after=None, force_after=None, lowest_eigenvalue_after=None,
                   released_by_area=None, area_difference_over_peeling_work=None,
                   released_over_peeling_work=None)
        return out
    released = before["total"] - after["total"]
    out.update(released=released, energy_after=after["total"],
               adhesion_after=after["adhesion"], internal_after=after["internal"],
               force_after=force_after, lowest_eigenvalue_after=eigenvalue,
               released_by_area=released_by_area,
               area_difference_over_peeling_work=(
                   None if released_by_area is None
                   else abs(released_by_area - released) / branch.peeling_work),
               released_over_peeling_work=released / branch.peeling_work)
    return out


def run(quick: bool = False) -> dict:
    """Trace every strip's whole branch and find its snap (module docstring)."""
    strips = QUICK_STRIPS if quick else STRIPS
    rows, curves = [], {}
    for strip in strips:
        trace = trace_whole(strip)
        row = snap(trace)
        rows.append(row)
        curves[f"E/E0={strip.E_ratio:g}"] = [
            {"u": rounded(lam, 6), "P": rounded(P, 6), "stable": st}
            for lam, P, st in stability_pieces(trace.branch)]
    key = {"strips": {f"E/E0={r['E_over_E0']:g}": r for r in rows}}
    table = {}
    for column in ("E_over_E0", "elements", "snap_off_u", "snap_off_force", "energy_before",
                   "energy_after", "released", "released_by_area", "force_after",
                   "adhesion_before", "adhesion_after", "released_over_peeling_work",
                   "state_after", "ended_by", "wall_time"):
        table[column] = [cell(r[column]) for r in rows]
    parameters = {"strips": [asdict(s) for s in strips], "detached_gap": DETACHED_GAP}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "curves": curves, "table": table}


def plot(result):
    """Each whole branch with its snap (arrow from the snap-off state to the state after),
    and the energy released against E/E0."""
    from matplotlib.figure import Figure

    rows = result["key"]["strips"]
    n = len(rows)
    ncols = min(4, n)
    nrows = -(-n // ncols)
    mosaic = [[f"b{r * ncols + c}" if r * ncols + c < n else "." for c in range(ncols)]
              for r in range(nrows)] + [["summary"] * ncols]
    fig = Figure(figsize=(3.6 * ncols, 2.9 * (nrows + 1.2)), layout="constrained")
    axes = fig.subplot_mosaic(mosaic, height_ratios=[1] * nrows + [1.2])
    for k, (label, row) in enumerate(rows.items()):
        ax = axes[f"b{k}"]
        for piece in result["curves"][label]:
            ax.plot(piece["u"], piece["P"], "-" if piece["stable"] else "--", color="C0",
                    lw=1.0)
        ax.plot([row["snap_off_u"]], [row["snap_off_force"]], "*", ms=11, color="C3",
                mec="k", mew=0.5)
        if row["force_after"] is not None:
            ax.annotate("", xy=(row["snap_off_u"], row["force_after"]),
                        xytext=(row["snap_off_u"], row["snap_off_force"]),
                        arrowprops={"arrowstyle": "->", "color": "C3", "lw": 1.2})
            ax.plot([row["snap_off_u"]], [row["force_after"]], "o", ms=5, color="C3")
        released = ("no stable state after found" if row["released"] is None
                    else f"ΔΠ = {row['released']:.3g} nJ/m")
        ax.set_title(f"{label}: {released}", fontsize="medium")
        # the range of the peak, the snap and the state after; the strip standing on its
        # free end (|P| up to 30 times the peak) would squash the rest
        peak = max(max(piece["P"]) for piece in result["curves"][label])
        ends = [row["snap_off_force"]] + ([row["force_after"]]
                                          if row["force_after"] is not None else [])
        ax.set_ylim(min([-0.25 * peak] + ends) - 0.08 * peak, 1.1 * peak)
        ax.set(xscale="log", xlim=U_RANGE, xlabel="u (nm)", ylabel="P (N/m)")
        ax.grid(alpha=0.3, which="both")
    ax = axes["summary"]
    ratios = [r["E_over_E0"] for r in rows.values()]
    for r in rows.values():
        if r["released"] is None:
            continue
        marker = "o" if r["state_after"] == "on the branch" else "s"
        ax.semilogx([r["E_over_E0"]], [r["released"]], marker, color="C3", ms=7)
    ax.semilogx(ratios, [r["peeling_work"] for r in rows.values()], "^-", color="0.5",
                label="peeling work up to the snap-off (Table 1)")
    ax.semilogx([], [], "o", color="C3", label="ΔΠ, state after on the branch")
    ax.semilogx([], [], "s", color="C3", label="ΔΠ, state after off the branch")
    ax.set(xlabel="E / E0", ylabel="energy (nJ/m)",
           title="energy released in the snap at u_s, ΔΠ = Π(snap-off) − Π(stable after)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize="small")
    return fig


def write(result, out_dir=None):
    """Write snap-energy.csv, .json and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
