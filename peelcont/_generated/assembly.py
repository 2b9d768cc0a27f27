# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/assembly.py.
# source sha256 symbolic/assembly.py: 326d256319a4ad2a9c10710f8f529a22c1079c8b5782243d002fce2341e560a1
# source sha256 symbolic/codegen.py: 1464a464c842defcae74d16a5427d3a4b168245d10706b2c59c8762d82280454
# Edit symbolic/assembly.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/assembly.py (see its docstring)."""

import math

import numpy as np
from numba import njit

from peelcont._generated.adhesion import adhesion_flat, adhesion_flat_energy, adhesion_flat_thick, adhesion_flat_thick_energy, adhesion_full, adhesion_full_energy, adhesion_thick, adhesion_thick_energy
from peelcont._generated.beam import beam_reissner_energy, beam_reissner_energy_residual_tangent, beam_rigid_energy, beam_rigid_energy_residual_tangent

__all__ = ["assemble_reissner_adhesion_full", "energies_reissner_adhesion_full", "assemble_reissner_adhesion_thick", "energies_reissner_adhesion_thick", "assemble_reissner_adhesion_flat", "energies_reissner_adhesion_flat", "assemble_reissner_adhesion_flat_thick", "energies_reissner_adhesion_flat_thick", "assemble_rigid_adhesion_full", "energies_rigid_adhesion_full", "assemble_rigid_adhesion_thick", "energies_rigid_adhesion_thick", "assemble_rigid_adhesion_flat", "energies_rigid_adhesion_flat", "assemble_rigid_adhesion_flat_thick", "energies_rigid_adhesion_flat_thick"]


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_full(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the reissner beam with adhesion_full, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_reissner_energy_residual_tangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_full(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_reissner_adhesion_full(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_full."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_full_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the reissner beam with adhesion_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_reissner_energy_residual_tangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_thick(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_reissner_adhesion_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_flat(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the reissner beam with adhesion_flat, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_reissner_energy_residual_tangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_reissner_adhesion_flat(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_flat."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_flat_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_flat_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the reissner beam with adhesion_flat_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_reissner_energy_residual_tangent(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat_thick(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_reissner_adhesion_flat_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_flat_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_flat_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_full(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the rigid beam with adhesion_full, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_rigid_energy_residual_tangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_full(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_rigid_adhesion_full(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_full."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_full_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the rigid beam with adhesion_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_rigid_energy_residual_tangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_thick(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_rigid_adhesion_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * abs(math.cos(th))
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_flat(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the rigid beam with adhesion_flat, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_rigid_energy_residual_tangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_rigid_adhesion_flat(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_flat."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_flat_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_flat_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the rigid beam with adhesion_flat_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap)."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    pi_int = 0.0
    ee = np.empty(1)
    for e in range(n_el):
        o = 3 * e
        beam_rigid_energy_residual_tangent(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5], ee, re, ke)
        pi_int += ee[0]
        for a in range(6):
            R[o + a] += re[a]
            for b in range(a + 1):
                band[a - b, o + b] += ke[6 * a + b]
    ok = True
    min_gap = np.inf
    pi_c = 0.0
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            w = gauss_w[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat_thick(rM, th, hamaker, r0, h)
            if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                    and math.isfinite(Wtt)):
                ok = False
                continue
            pi_c += w * W
            # local DOFs (u_y1, θ1, u_y2, θ2) = global o+1, o+2, o+4, o+5
            a1, a2 = w * n1, w * xi
            R[o + 1] += a1 * Wr
            R[o + 2] += a1 * Wt
            R[o + 4] += a2 * Wr
            R[o + 5] += a2 * Wt
            b11, b12, b22 = w * n1 * n1, w * n1 * xi, w * xi * xi
            band[0, o + 1] += b11 * Wrr
            band[1, o + 1] += b11 * Wrt
            band[0, o + 2] += b11 * Wtt
            band[3, o + 1] += b12 * Wrr
            band[4, o + 1] += b12 * Wrt
            band[2, o + 2] += b12 * Wrt
            band[3, o + 2] += b12 * Wtt
            band[0, o + 4] += b22 * Wrr
            band[1, o + 4] += b22 * Wrt
            band[0, o + 5] += b22 * Wtt
    energy[0] = pi_int
    energy[1] = pi_c
    return ok, min_gap


@njit(cache=True, error_model="numpy")
def energies_rigid_adhesion_flat_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_flat_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * 1.0
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W = adhesion_flat_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok
