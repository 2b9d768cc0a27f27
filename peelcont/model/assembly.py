"""Banded assembly of the strip's residual, tangent and energies (SPEC S2, S7), in numba.

The full tangent (all 3·n_nodes DOFs) is assembled in LAPACK lower symmetric banded
storage, ``band[i − j, j] = K[i, j]`` for ``0 ≤ i − j ≤ 5``; no dense matrix exists
anywhere. Cost is O(elements): one beam kernel call per element and one adhesion kernel
call per quadrature point on the adhesive part.

Adhesion of element e at a quadrature point ξ (element-local, linear shape functions
N1 = 1 − ξ, N2 = ξ) sees the axis height ``r_M = y0 + N1 u_y1 + N2 u_y2`` and rotation
``θ = N1 θ1 + N2 θ2``; it contributes ``w W(r_M, θ)`` to Π_c and acts on
``(u_y1, θ1, u_y2, θ2)`` only: no horizontal force (frictionless, flat substrate).

With a cutoff d_c, quadrature points whose lower face is farther than d_c from the
substrate are skipped. Every fibre of such a section is at least d_c away, where
``|T(r)| ≤ A_H / (6π r³)`` (r ≥ r0), so each skipped point drops at most
``w h A_H / (6π d_c³)`` of energy and ``Π_c`` changes by at most
``L_c h A_H / (6π d_c³)`` in total (see :func:`cutoff_energy_bound`, also for the
thick film).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def _lower_face_gap(rM, th, h, rotated):
    c = abs(math.cos(th)) if rotated else 1.0
    return rM - 0.5 * h * c


@njit(cache=True, error_model="numpy")
def assemble(beam_rt, adh_all, le, y0, u, EA, GA, EI, gauss_xi, gauss_w,
             hamaker, r0, h, rotated, cutoff, R, band, re, ke):
    """Full residual ``R`` and banded tangent ``band`` at displacements ``u``.

    Returns ``(admissible, min_gap)``: admissible is False if a quadrature point on the
    adhesive part has a non-positive lower-face gap (penetration, where T is undefined)
    or a non-finite kernel value; ``R`` and ``band`` are then not to be used.
    """
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        beam_rt(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], re, ke)
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    loc = np.empty(4, np.int64)
    shp = np.empty(4)
    grad = np.empty(4)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        loc[0], loc[1], loc[2], loc[3] = o + 1, o + 2, o + 4, o + 5
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1, n2 = 1.0 - xi, xi
            rM = y0 + n1 * u[o + 1] + n2 * u[o + 4]
            th = n1 * u[o + 2] + n2 * u[o + 5]
            gap = _lower_face_gap(rM, th, h, rotated)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adh_all(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wtt)
                    and math.isfinite(Wrt)):
                ok = False
                continue
            shp[0], shp[1], shp[2], shp[3] = n1, n1, n2, n2
            grad[0], grad[1], grad[2], grad[3] = Wr, Wt, Wr, Wt
            for a in range(4):
                R[loc[a]] += w * shp[a] * grad[a]
                ra = a % 2 == 0
                for b in range(4):
                    if loc[b] > loc[a]:
                        continue
                    rb = b % 2 == 0
                    if ra and rb:
                        hab = Wrr
                    elif ra or rb:
                        hab = Wrt
                    else:
                        hab = Wtt
                    band[loc[a] - loc[b], loc[b]] += w * shp[a] * shp[b] * hab
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies(beam_e, adh_e, le, y0, u, EA, GA, EI, gauss_xi, gauss_w,
             hamaker, r0, h, rotated, cutoff):
    """(Π_int, Π_c, admissible) of (S2) and (S7) at displacements ``u`` [nJ/m]."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_e(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1, n2 = 1.0 - xi, xi
            rM = y0 + n1 * u[o + 1] + n2 * u[o + 4]
            th = n1 * u[o + 2] + n2 * u[o + 5]
            gap = _lower_face_gap(rM, th, h, rotated)
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adh_e(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True)
def extract_free(R, band, free_of, free_dofs, p, R_out, ab_out, col_out):
    """Restrict the full system to the free DOFs.

    ``free_of[i]`` is the free index of global DOF i (−1 if prescribed), ``free_dofs``
    its inverse. Writes the free residual, the free banded tangent, and the column
    ``K[free, p]`` of the DOF ``p`` that λ prescribes (zeros when ``p < 0``).
    """
    n = R.size
    kd = band.shape[0] - 1
    ab_out[:, :] = 0.0
    for jf in range(free_dofs.size):
        j = free_dofs[jf]
        R_out[jf] = R[j]
        for d in range(kd + 1):
            i = j + d
            if i >= n:
                break
            fi = free_of[i]
            if fi >= 0:
                ab_out[fi - jf, jf] = band[d, j]
        col_out[jf] = 0.0
        if p >= 0:
            if j >= p and j - p <= kd:
                col_out[jf] = band[j - p, p]
            elif p > j and p - j <= kd:
                col_out[jf] = band[p - j, j]


def cutoff_energy_bound(adhesive_length: float, height: float, hamaker: float,
                        cutoff: float, upper_face: bool = True, cos_min: float = 1.0) -> float:
    """Upper bound on |Π_c(cut) − Π_c(full)| [nJ/m] for a cutoff distance ``cutoff`` [nm].

    For r ≥ r_eq, ``0 ≤ −T(r) ≤ A_H / (6π r³)``. A skipped section has every fibre at
    least ``d_c`` away, so with both faces ``|W| ≤ h A_H / (6π d_c³)``; for the thick film
    (``upper_face`` off) ``|W| ≤ A_H / (12π d_c² |cos θ|)``. Summed over the adhesive
    length: ``L_c`` times that. ``cos_min`` is the smallest |cos θ| among the skipped
    points (thick film only). Valid for ``cutoff ≥ r_eq``.
    """
    if upper_face:
        return adhesive_length * height * hamaker / (6 * math.pi * cutoff**3)
    return adhesive_length * hamaker / (12 * math.pi * cutoff**2 * cos_min)
