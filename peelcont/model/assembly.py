"""Banded assembly of the strip's residual, tangent and energies (docs/theory.md S2, S7),
in numba.

The loops over elements and quadrature points are generated per kernel combination
(``peelcont._generated.assembly``, from ``symbolic/assembly.py``, chosen by
:func:`peelcont.model.kernels.assembly_variant`); this module documents what they
compute and holds the restriction to the free DOFs and the cutoff bound.

The full tangent (all 3·n_nodes DOFs) is assembled in LAPACK lower symmetric banded
storage, ``band[i − j, j] = K[i, j]`` for ``0 ≤ i − j ≤ 5``; no dense matrix exists
anywhere. Cost is O(elements): one beam kernel call per element and one adhesion kernel
call per quadrature point on the adhesive part.

Adhesion of element e at a quadrature point ξ (element-local, linear shape functions
N1 = 1 − ξ, N2 = ξ) sees the axis height ``r_M = y0 + N1 u_y1 + N2 u_y2`` and rotation
``θ = N1 θ1 + N2 θ2``; it contributes ``w W(r_M, θ)`` to Π_c and acts on
``(u_y1, θ1, u_y2, θ2)`` only: no horizontal force (frictionless, flat substrate).

With a cutoff d_c the line energy is ``S(r_M − h/2) W`` with the smooth switch S of
symbolic/adhesion.py: 1 below d_c/2, 0 from d_c on, C³ in between, so energy, force
and tangent stay continuous and the energy identity holds. Quadrature points with
``r_M − h/2 ≥ d_c`` contribute nothing and are skipped before any kernel is evaluated.
Only points with ``r_M − h/2 > d_c/2`` are changed; every fibre of such a section is
farther than d_c/2 from the substrate, where ``|T(r)| ≤ A_H / (6π r³)`` (r ≥ r0), so
each changes by at most ``w h A_H / (6π (d_c/2)³)`` of energy and ``Π_c`` by at most
``L_c h A_H / (6π (d_c/2)³)`` in total (see :func:`cutoff_energy_bound`, also for the
thick film).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: The cutoff's switch starts at this fraction of the cutoff (SWITCH_START of
#: symbolic/adhesion.py, which the generated loops use).
SWITCH_START = 0.5


@njit(cache=True)
def same_values(a, b):
    """True if the 1-D float arrays ``a`` and ``b`` are equal entry by entry (the
    assembly cache's key test; jitted, because numpy's comparison pays a dispatch and a
    temporary at every call)."""
    if a.size != b.size:
        return False
    for i in range(a.size):
        if a[i] != b[i]:
            return False
    return True


@njit(cache=True)
def scatter_state(q, lam, free_dofs, driven, u):
    """All nodal DOFs ``u`` from the unknowns q and λ (zeros where prescribed, λ at the
    driven DOF ``driven`` if ``driven >= 0``); returns whether q and λ are finite."""
    u[:] = 0.0
    finite = np.isfinite(lam)
    for jf in range(free_dofs.size):
        v = q[jf]
        if not np.isfinite(v):
            finite = False
        u[free_dofs[jf]] = v
    if driven >= 0:
        u[driven] = lam
    return finite


def regular_columns(free_dofs, free_of, kd):
    """Free columns whose band window maps unchanged: every DOF j … j + kd below the
    diagonal of column j = ``free_dofs[jf]`` is free with free index jf … jf + kd, or
    past the end of the system. :func:`extract_free` copies those columns whole."""
    n = free_of.size
    out = np.zeros(free_dofs.size, dtype=np.bool_)
    for jf, j in enumerate(free_dofs):
        out[jf] = all(j + d >= n or free_of[j + d] == jf + d for d in range(kd + 1))
    return out


@njit(cache=True)
def extract_free(R, band, free_of, free_dofs, regular, p, R_out, ab_out, col_out):
    """Restrict the full system to the free DOFs.

    ``free_of[i]`` is the free index of global DOF i (−1 if prescribed), ``free_dofs``
    its inverse, ``regular`` marks the columns copied whole (:func:`regular_columns`).
    Writes the free residual, the free banded tangent, and the column ``K[free, p]`` of
    the DOF ``p`` that λ prescribes (zeros when ``p < 0``). Returns ``max |R_out|``, or
    nan if an entry of ``R_out`` is not finite.
    """
    n = R.size
    kd = band.shape[0] - 1
    nf = free_dofs.size
    rmax = 0.0
    for jf in range(nf):
        v = R[free_dofs[jf]]
        R_out[jf] = v
        if not np.isfinite(v):
            rmax = np.nan
        elif abs(v) > rmax:
            rmax = abs(v)
    # the regular columns diagonal by diagonal (a gather along each row of the band),
    # then the few next to a prescribed DOF entry by entry
    for d in range(kd + 1):
        row, out = band[d], ab_out[d]
        for jf in range(nf):
            j = free_dofs[jf]
            out[jf] = row[j] if (regular[jf] and j + d < n) else 0.0
    for jf in range(nf):
        if regular[jf]:
            continue
        j = free_dofs[jf]
        for d in range(kd + 1):
            i = j + d
            if i >= n:
                break
            fi = free_of[i]
            if fi >= 0:
                ab_out[fi - jf, jf] = band[d, j]
    for jf in range(nf):
        j = free_dofs[jf]
        v = 0.0
        if p >= 0:
            if j >= p and j - p <= kd:
                v = band[j - p, p]
            elif p > j and p - j <= kd:
                v = band[p - j, j]
        col_out[jf] = v
    return rmax


def cutoff_energy_bound(adhesive_length: float, height: float, hamaker: float,
                        cutoff: float, upper_face: bool = True, cos_min: float = 1.0) -> float:
    """Upper bound on |Π_c(cut) − Π_c(full)| [nJ/m] for a cutoff distance ``cutoff`` [nm].

    The switch changes only sections with ``r_M − h/2 > d_on = d_c/2``
    (``SWITCH_START``), whose fibres are all farther than d_on. For r ≥ r_eq,
    ``0 ≤ −T(r) ≤ A_H / (6π r³)``, so with both faces ``|W| ≤ h A_H / (6π d_on³)``; for
    the thick film (``upper_face`` off) ``|W| ≤ A_H / (12π d_on² |cos θ|)``. Summed
    over the adhesive length: ``L_c`` times that. ``cos_min`` is the smallest
    |cos θ| among the changed points (thick film only). Valid for ``d_on ≥ r_eq``.
    """
    on = SWITCH_START * cutoff
    if upper_face:
        return adhesive_length * height * hamaker / (6 * math.pi * on**3)
    return adhesive_length * hamaker / (12 * math.pi * on**2 * cos_min)
