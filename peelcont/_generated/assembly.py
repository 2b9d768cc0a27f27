# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/assembly.py.
# source sha256 symbolic/assembly.py: f58af622e3974bcd98a2ba609000c967736bb27bd7119cd938b61dcdd7a3a967
# source sha256 symbolic/beam.py: 8b174f763443c257b968a52f922fd115ad7aa2e97aecf809c4338e4462de3629
# source sha256 symbolic/adhesion.py: c3a1e04fc5d8ceceabff8bd3936e39948cc7dabdc861e983b743b638e44276f7
# source sha256 symbolic/lennard_jones.py: f5549634a78e193b5d587c4ef415011250a06f4419597a23196b357e2eb9c4ee
# source sha256 symbolic/codegen.py: 35895f86e4f73eac856ae926bb9f191ee9b64142ea6c35e519b967099222cbec
# Edit symbolic/assembly.py and regenerate; `python -m symbolic --check` verifies.
"""Generated numba code of symbolic/assembly.py (see its docstring)."""

import math

import numpy as np
from numba import njit

from peelcont._generated.adhesion import adhesion_cos, adhesion_cos_block, adhesion_cos_energy, adhesion_cos_thick, adhesion_cos_thick_block, adhesion_cos_thick_energy, adhesion_flat, adhesion_flat_block, adhesion_flat_energy, adhesion_flat_thick, adhesion_flat_thick_block, adhesion_flat_thick_energy, adhesion_full, adhesion_full_block, adhesion_full_energy, adhesion_moment, adhesion_moment_block, adhesion_moment_energy, adhesion_moment_thick, adhesion_moment_thick_block, adhesion_moment_thick_energy, adhesion_switch, adhesion_thick, adhesion_thick_block, adhesion_thick_energy
from peelcont._generated.beam import beam_reissner_block, beam_reissner_energy, beam_rigid_block, beam_rigid_energy

__all__ = ["assemble_reissner_adhesion_full", "energies_reissner_adhesion_full", "assemble_reissner_adhesion_thick", "energies_reissner_adhesion_thick", "assemble_reissner_adhesion_flat", "energies_reissner_adhesion_flat", "assemble_reissner_adhesion_flat_thick", "energies_reissner_adhesion_flat_thick", "assemble_reissner_adhesion_cos", "energies_reissner_adhesion_cos", "assemble_reissner_adhesion_cos_thick", "energies_reissner_adhesion_cos_thick", "assemble_reissner_adhesion_moment", "energies_reissner_adhesion_moment", "assemble_reissner_adhesion_moment_thick", "energies_reissner_adhesion_moment_thick", "assemble_rigid_adhesion_full", "energies_rigid_adhesion_full", "assemble_rigid_adhesion_thick", "energies_rigid_adhesion_thick", "assemble_rigid_adhesion_flat", "energies_rigid_adhesion_flat", "assemble_rigid_adhesion_flat_thick", "energies_rigid_adhesion_flat_thick", "assemble_rigid_adhesion_cos", "energies_rigid_adhesion_cos", "assemble_rigid_adhesion_cos_thick", "energies_rigid_adhesion_cos_thick", "assemble_rigid_adhesion_moment", "energies_rigid_adhesion_moment", "assemble_rigid_adhesion_moment_thick", "energies_rigid_adhesion_moment_thick"]


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_full(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_full, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            if abs(c) * h < 0.1 * rM:
                series[n_series] = m
                n_series += 1
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_full_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_full(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_full_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_flat(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_flat, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = 1.0
            s = 0.0
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_flat_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_flat_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_flat_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_flat_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = 1.0
            s = 0.0
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_flat_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_flat_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_cos(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_cos, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_cos_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_cos(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_reissner_adhesion_cos(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_cos."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_cos_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_cos_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_cos_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_cos_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_cos_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_reissner_adhesion_cos_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_cos_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_cos_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_moment(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_moment, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_moment_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_moment(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_reissner_adhesion_moment(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_moment."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_moment_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_reissner_adhesion_moment_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the reissner beam with adhesion_moment_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_reissner_block(wb, n_el, le, EA, GA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_moment_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_moment_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_reissner_adhesion_moment_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the reissner beam with adhesion_moment_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_reissner_energy(le, EA, GA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_moment_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_full(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_full, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            if abs(c) * h < 0.1 * rM:
                series[n_series] = m
                n_series += 1
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_full_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_full(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_full_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_flat(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_flat, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = 1.0
            s = 0.0
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_flat_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_flat_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_flat_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_flat_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = 1.0
            s = 0.0
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_flat_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_flat_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_flat_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_cos(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_cos, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_cos_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_cos(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_rigid_adhesion_cos(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_cos."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_cos_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_cos_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_cos_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * 1.0
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_cos_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_cos_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_rigid_adhesion_cos_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_cos_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_cos_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_moment(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_moment, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_moment_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_moment(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_rigid_adhesion_moment(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_moment."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_moment_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok


@njit(cache=True, error_model="numpy")
def assemble_rigid_adhesion_moment_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the rigid beam with adhesion_moment_thick, and its energies
    (Π_int, Π_c) into ``energy`` (the adhesion's from the W the tangent's kernel gives
    with its derivatives: an accepted state needs no second pass); returns
    (admissible, min_gap). ``wb`` (36, n_el) is the beam's work array (see
    symbolic/beam.py), ``wk`` (10, n_q), ``which`` and ``series`` (n_q, int64) are work
    arrays for the n_q quadrature points."""
    R[:] = 0.0
    band[:, :] = 0.0
    n_el = u.size // 3 - 1
    # the beam: DOFs and cos, sin of θ_m into wb's columns, one vectorized pass for every
    # element's energy, residual and tangent, then the scatter
    for e in range(n_el):
        o = 3 * e
        for a in range(6):
            wb[a, e] = u[o + a]
        tm = 0.5 * u[o + 2] + 0.5 * u[o + 5]
        wb[6, e] = math.cos(tm)
        wb[7, e] = math.sin(tm)
    beam_rigid_block(wb, n_el, le, EA, EI)
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += wb[8, e]
        for a in range(6):
            R[o + a] += wb[9 + a, e]
        i = 15
        for a in range(6):
            for b in range(a + 1):
                band[a - b, o + b] += wb[i, e]
                i += 1
    ok = True
    min_gap = np.inf
    # the cutoff's switch acts on r_M − h/2 in [on, cutoff] (symbolic/adhesion.py)
    on = 0.5 * cutoff
    # 1. the quadrature points to evaluate: r_M, θ, cos θ, sin θ into wk's columns
    n_g = gauss_xi.shape[1]
    # (int64 from the start: a literal 0 would have numba compile the block kernels
    # a second time, for a literal count)
    m = np.int64(0)
    n_series = np.int64(0)
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(n_g):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            c = math.cos(th)
            s = math.sin(th)
            gap = rM - 0.5 * h * abs(c)
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            wk[0, m] = rM
            wk[1, m] = th
            wk[2, m] = c
            wk[3, m] = s
            which[m] = e * n_g + g
            # (no series branch)
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    adhesion_moment_thick_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = adhesion_moment_thick(wk[0, j], wk[1, j], hamaker, r0, h)
        wk[4, j] = W
        wk[5, j] = Wr
        wk[6, j] = Wt
        wk[7, j] = Wrr
        wk[8, j] = Wrt
        wk[9, j] = Wtt
    # 3. scatter, in the order of the quadrature points
    pi_c = 0.0
    for j in range(m):
        W, Wr, Wt, Wrr, Wrt, Wtt = wk[4, j], wk[5, j], wk[6, j], wk[7, j], wk[8, j], wk[9, j]
        if not (math.isfinite(W) and math.isfinite(Wrr) and math.isfinite(Wrt)
                and math.isfinite(Wtt)):
            ok = False
            continue
        sg = wk[0, j] - 0.5 * h
        if sg > on:
            S, S1, S2 = adhesion_switch(sg, on, cutoff)
            W, Wr, Wt, Wrr, Wrt, Wtt = (S * W, S1 * W + S * Wr, S * Wt,
                                        S2 * W + 2.0 * S1 * Wr + S * Wrr, S1 * Wt + S * Wrt,
                                        S * Wtt)
        e = which[j] // n_g
        g = which[j] - e * n_g
        o = 3 * e
        xi = gauss_xi[e, g]
        w = gauss_w[e, g]
        n1 = 1.0 - xi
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
def energies_rigid_adhesion_moment_thick(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the rigid beam with adhesion_moment_thick."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += beam_rigid_energy(le, EA, EI, u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5])
    pi_c = 0.0
    ok = True
    on = 0.5 * cutoff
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
            if rM - 0.5 * h >= cutoff:
                continue
            W = adhesion_moment_thick_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok
