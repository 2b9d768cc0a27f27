"""The engine's free system against the full one, restricted (no finite differences).

The continuation engine solves ``R_q(q, λ) = 0`` with the tangent ``K_qq``: the full
gradient and tangent restricted to the free DOFs (and, under a dead load, minus λ times
the load). Both are copies of the full arrays' entries, so they agree to rounding; a
difference means the restriction maps an entry to the wrong place.
"""

from __future__ import annotations

import numpy as np

from peelcont.verify.finite_difference import NO_ERROR, EntryError, band_column

#: Largest accepted difference, relative to the column's (or the gradient's) scale: the
#: entries are copies, the dead load's subtraction rounds once; 1e-12 leaves room for a
#: restriction that sums the same contributions in another order.
RESTRICTION_TOLERANCE = 1e-12


def restriction_error(free_dofs, full_R, full_band, free_R, free_band, load_term,
                      scales, gradient_scale) -> EntryError:
    """Worst entry of ``free_R − (full_R[free] + load_term)`` and of
    ``free_band − full_band restricted``, scaled by the DOF sizes ``scales`` (global)
    and normalised by ``gradient_scale`` (R) and each column's scale (K). Rows and
    columns are global DOFs."""
    free_dofs = np.asarray(free_dofs)
    n, nf = full_R.size, free_dofs.size
    a = scales[free_dofs]
    worst = NO_ERROR
    expect = (full_R[free_dofs] + load_term) * a
    diff = np.abs(np.asarray(free_R) * a - expect)
    diff[~np.isfinite(diff)] = np.inf
    if nf:
        i = int(np.argmax(diff))
        e = diff[i] / gradient_scale if gradient_scale > 0 else (0.0 if diff[i] == 0 else np.inf)
        worst = worst.worse(EntryError(float(e), int(free_dofs[i])))
    for jf in range(nf):
        j = int(free_dofs[jf])
        full = band_column(full_band, j, n)[free_dofs] * a * a[jf]
        mine = band_column(free_band, jf, nf) * a * a[jf]
        d = np.abs(mine - full)
        d[~np.isfinite(d)] = np.inf
        i = int(np.argmax(d))
        s = float(np.max(np.abs(full)))
        e = d[i] / s if s > 0 else (0.0 if d[i] == 0 else np.inf)
        worst = worst.worse(EntryError(float(e), int(free_dofs[i]), j))
    return worst
