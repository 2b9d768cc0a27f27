"""Table 1: peeling work up to the snap-off point for each E/E0 of Fig 8a, both ways.

The strips of Fig 8a (``stiffness-curves``: the gecko scene of docs/theory.md §3 with
E/E0 = 0.1, 0.3, 1, 3, 10, 100, 1e3, 1e4, A_H = A_H0, 300 elements, Δu ≤ 0.25 nm),
each traced from u = 0 to its snap-off point (docs/theory.md §8: the first loss of
stability), and the peeling work computed two ways:

- ``W_integral`` = ∫_0^{u_s} P du along the stable branch (Hermite quadrature of each
  step from its end values and slopes, up to the located snap-off point);
- ``W_energy`` = Π(snap-off state) − Π(initial state), Π = Π_int + Π_c (S2, S7): the
  system is conservative, so the two must agree; their relative difference measures the
  quadrature error of the integral and the consistency of energy, residual and reaction.

Also listed: the snap-off u, the work over the limit work w∞ L_c = 4.5997 nJ/m (theory
§6: the adhesion energy of the whole adhesive length), and the split of W_energy into
the adhesion released, Π_c(s) − Π_c(0), and the elastic energy stored at the snap-off,
Π_int(s) (Π_int(0) = 0: the initial strip is flat and unstrained). The initial adhesion
energy Π_c(0) is checked against the flat film's −w_h L_c (docs/theory.md §6, finite h).

The work exceeds w∞ L_c for 0.3 ≤ E/E0 ≤ 100: the stored elastic energy outweighs the
adhesion still held at the snap-off. At E/E0 = 1e4 the snap-off is where the strip,
having passed a near-fold at u ≈ 1.7 nm without snapping, stands on its free end (see
``stiffness-curves``); the work up to that near-singular point is listed too, as the
work a solver that jumped there would report.

Quick mode: E/E0 = 1, 10, 1e4 on 150 elements.

Run: ``peelcont study peeling-work [--quick]`` or
``python studies/peeling_work.py [--quick] [--out DIR]``; writes ``peeling-work.csv``
(Table 1), ``.json`` (key numbers and the table as Markdown under ``markdown``) and
``.png``.
"""

from __future__ import annotations

import sys

from peelcont.analytic import limit_work, work_of_adhesion_finite_h
from peelcont.studies._branches import A_H0, FIG8A_RATIOS, cell, fig8a_strip, trace_to_snap_off
from peelcont.studies._common import figure, study_main, write_study
from peelcont.studies._sweep import strip_ratio, sweep_rows

NAME = "peeling-work"

#: Thickness and adhesive length of the strip, nm (docs/theory.md §3).
HEIGHT, ADHESIVE_LENGTH = 10.0, 150.0

#: The strips: Fig 8a's (same settings as ``stiffness-curves``, so a test session
#: traces each only once).
STRIPS = tuple(fig8a_strip(r) for r in FIG8A_RATIOS)
QUICK_STRIPS = (fig8a_strip(1.0, 150), fig8a_strip(10.0, 150), fig8a_strip(1e4, 150))


def work_row(trace) -> dict:
    """Table 1's numbers for one traced strip (module docstring)."""
    b = trace.branch
    snap = b.snap_off
    if snap is None:
        raise RuntimeError(f"{trace.strip}: no snap-off point on the traced branch "
                           f"({trace.ended_by})")
    initial = {k: float(v[0]) for k, v in b.energies.items()}
    near = [sp for sp in b.special("near-singular") if sp.arc_length < snap.arc_length]
    return {
        "E_over_E0": trace.strip.E_ratio,
        "elements": trace.strip.elements,
        "snap_off_u": snap.lam,
        "W_integral": b.peeling_work,
        "W_energy": b.peeling_work_energy,
        "relative_difference": b.work_relative_difference,
        "W_over_limit_work": b.peeling_work / limit_work(ADHESIVE_LENGTH, A_H0),
        "adhesion_released": snap.energies["adhesion"] - initial["adhesion"],
        "elastic_energy_at_snap_off": snap.energies["internal"],
        "initial_internal_energy": initial["internal"],
        "initial_adhesion_energy": initial["adhesion"],
        "near_singular_u": near[0].lam if near else None,
        "W_to_near_singular": near[0].work if near else None,
        "wall_time": trace.wall_time,
    }


def table1_point(scene) -> dict:
    """A sweep's point: Table 1's row of the Fig 8a strip with this scene's E and mesh."""
    strip = fig8a_strip(strip_ratio(scene), scene.mesh.elements)
    return {"status": "finished", "row": work_row(trace_to_snap_off(strip))}


def markdown(rows) -> str:
    """Table 1 as a Markdown table."""
    lines = ["| E/E0 | u_s (nm) | W, ∫P du (nJ/m) | W, ΔΠ (nJ/m) | rel. difference "
             "| W / (w∞ L_c) |",
             "|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['E_over_E0']:g} | {r['snap_off_u']:.3f} | {r['W_integral']:.6f} "
                     f"| {r['W_energy']:.6f} | {r['relative_difference']:.1e} "
                     f"| {r['W_over_limit_work']:.4f} |")
    return "\n".join(lines) + "\n"


def run(quick: bool = False) -> dict:
    """Trace every strip to its snap-off point and compute Table 1 (module docstring)."""
    strips = QUICK_STRIPS if quick else STRIPS
    # quick: three short strips, in this process (a pool's start-up would cost more
    # than it saves, and a test session then shares the traces with other studies)
    rows = sweep_rows(strips, f"{__name__}:table1_point", workers=1 if quick else None)
    key = {
        "limit_work": limit_work(ADHESIVE_LENGTH, A_H0),
        "flat_film_adhesion_energy": -work_of_adhesion_finite_h(HEIGHT, A_H0) * ADHESIVE_LENGTH,
        "max_relative_difference": max(r["relative_difference"] for r in rows),
        "strips": {f"E/E0={r['E_over_E0']:g}": r for r in rows},
    }
    table = {column: [cell(r[column]) for r in rows] for column in rows[0]}
    parameters = {"E_over_E0": [s.E_ratio for s in strips],
                  "elements": [s.elements for s in strips], "A_H": A_H0}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "markdown": markdown(rows), "table": table}


def plot(result):
    """W both ways against E/E0 (left), their relative difference (right)."""
    rows = list(result["key"]["strips"].values())
    ratios = [r["E_over_E0"] for r in rows]
    fig, (left, right) = figure(2, width=5.5, height=4.2)
    left.semilogx(ratios, [r["W_integral"] for r in rows], "o-", label="∫ P du")
    left.semilogx(ratios, [r["W_energy"] for r in rows], "x", ms=9, color="k",
                  label="Π(snap-off) − Π(0)")
    left.semilogx(ratios, [r["adhesion_released"] for r in rows], "s--", ms=4,
                  label="adhesion released Π_c(s) − Π_c(0)")
    left.semilogx(ratios, [r["elastic_energy_at_snap_off"] for r in rows], "^--", ms=4,
                  label="elastic energy stored Π_int(s)")
    left.axhline(result["key"]["limit_work"], color="k", ls=":", lw=1,
                 label="w∞ L_c (docs/theory.md §6)")
    left.set(xlabel="E / E0", ylabel="energy (nJ/m)",
             title="Table 1: peeling work up to the snap-off point")
    right.loglog(ratios, [max(r["relative_difference"], 1e-16) for r in rows], "o-")
    right.set(xlabel="E / E0", ylabel="|∫P du − ΔΠ| / |ΔΠ|",
              title="energy identity (docs/theory.md §8)")
    for ax in (left, right):
        ax.grid(alpha=0.3, which="both")
    left.legend(fontsize="small")
    return fig


def write(result, out_dir=None):
    """Write peeling-work.csv, .json (with the Markdown table) and .png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
