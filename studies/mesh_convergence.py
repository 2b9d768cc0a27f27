"""Mesh convergence of the peeling work across stiffness: the data of docs/mesh.md.

``python studies/mesh_convergence.py [E/E0 n1 n2 ...]``: traces the gecko strip to the
snap-off at each element count and prints snap-off u, W, the peak reaction, the
elements per process zone l_pz/ℓ and |W/W_ref − 1| against the last (finest) count.
Without arguments, the series of docs/mesh.md (some minutes).
"""

from __future__ import annotations

import sys

from peelcont.api import trace_scene
from peelcont.model.adequacy import check_mesh

E0 = 2.0
SERIES = {1 / 30: [300, 400, 450, 500, 600, 644, 1200, 2400],
          1 / 10: [100, 200, 300, 372, 600, 1200, 2400],
          1.0: [50, 100, 150, 188, 300, 600, 1200, 2400],
          100.0: [20, 40, 60, 80, 160, 300, 1200],
          1e6: [8, 16, 50, 300, 448, 1200]}


def series(ratio, counts):
    rows = []
    for n in counts:
        t = trace_scene("gecko", {"material.E": E0 * ratio, "mesh.elements": n,
                                  "continuation.stop": "snap-off"},
                        options={"n_eigenvalues": 0})
        so = t.branch.snap_off
        rows.append((n, so.lam if so else float("nan"), t.branch.peeling_work,
                     t.branch.peak_reaction, check_mesh(t.scene).elements_per_zone))
    ref = rows[-1][2]
    print(f"E/E0 = {ratio:g}")
    print(f"{'elements':>9} {'l_pz/le':>8} {'snap-off u':>11} {'W':>10} {'peak P':>10} {'|W/W_ref-1|':>12}")
    for n, u, w, p, z in rows:
        print(f"{n:9d} {z:8.2f} {u:11.4f} {w:10.6f} {p:10.6f} {abs(w / ref - 1):12.2e}")


def main(argv):
    if argv:
        series(float(argv[0]), [int(a) for a in argv[1:]])
        return
    for ratio, counts in SERIES.items():
        series(ratio, counts)


if __name__ == "__main__":
    main(sys.argv[1:])
