"""Assembly loops specialised per kernel combination, printed as source (theory.md S2, S7).

The loops themselves are the model's (see :mod:`peelcont.model.assembly` for what they
compute); they are generated rather than written once with the kernels as arguments
because numba cannot cache a jitted function that takes other jitted functions as
arguments: such a function is recompiled in every process (its cache key holds a
reference to a dispatcher object that does not survive pickling). With the kernels
called by name, each variant is an ordinary cached function, and a scene compiles only
its own variant and the two kernels that variant calls.

Variants: beam element (Reissner or shear-rigid) × adhesion kernel (eight effect
combinations of :mod:`symbolic.adhesion`, ``EFFECTS``), named ``assemble_<beam>_<adhesion>`` and
``energies_<beam>_<adhesion>``.
"""

from __future__ import annotations

from symbolic.adhesion import EFFECTS, SWITCH_START, has_series, series_condition

BEAMS = {
    "reissner": ("beam_reissner_block(wb, n_el, le, EA, GA, EI)",
                 "beam_reissner_energy(le, EA, GA, EI, {dofs})"),
    "rigid": ("beam_rigid_block(wb, n_el, le, EA, EI)",
              "beam_rigid_energy(le, EA, EI, {dofs})"),
}

DOFS = "u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5]"

ASSEMBLE = '''
@njit(cache=True, error_model="numpy")
def assemble_{beam}_{stem}(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, energy, wb, wk, which, series):
    """Residual R and banded tangent of the {beam} beam with {stem}, and its energies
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
    {beam_rt}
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
    on = {switch_start} * cutoff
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
            {trig}
            gap = rM - 0.5 * h * {abs_c}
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
            {series_mark}
            m += 1
    # 2. the closed form at all of them in one vectorized pass, the series where it holds
    {stem}_block(wk, m, hamaker, r0, h)
    for k in range(n_series):
        j = series[k]
        W, Wr, Wt, Wrr, Wrt, Wtt = {stem}(wk[0, j], wk[1, j], hamaker, r0, h)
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
def energies_{beam}_{stem}(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff):
    """(Π_int, Π_c, admissible) of the {beam} beam with {stem}."""
    n_el = u.size // 3 - 1
    pi_int = 0.0
    for e in range(n_el):
        o = 3 * e
        pi_int += {beam_e}
    pi_c = 0.0
    ok = True
    on = {switch_start} * cutoff
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for g in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, g]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * {cos_abs}
            if not gap > 0.0:
                ok = False
                continue
            if rM - 0.5 * h >= cutoff:
                continue
            W = {stem}_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            if rM - 0.5 * h > on:
                W *= adhesion_switch(rM - 0.5 * h, on, cutoff)[0]
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok
'''


def variants():
    """(beam, adhesion stem) pairs, in a fixed order."""
    return [(b, s) for b in BEAMS for s in EFFECTS]


def render() -> str:
    """The body of ``peelcont/_generated/assembly.py`` after the header."""
    from symbolic import adhesion, beam

    # the loops above write and read the block kernels' rows by number
    assert adhesion.BLOCK_ROWS == {"rM": 0, "th": 1, "c": 2, "s": 3}
    assert adhesion.BLOCK_OUT == 4
    assert list(beam.BLOCK_ROWS.values()) == list(range(8)) and beam.BLOCK_OUT == 8
    beam_names = sorted({n for rt, e in BEAMS.values() for n in (rt.split("(")[0], e.split("(")[0])})
    adh_names = sorted({n for s in EFFECTS for n in (s, f"{s}_energy", f"{s}_block")}
                       | {"adhesion_switch"})
    out = ["import math", "", "import numpy as np", "from numba import njit", "",
           f"from peelcont._generated.adhesion import {', '.join(adh_names)}",
           f"from peelcont._generated.beam import {', '.join(beam_names)}", ""]
    names = [f"{kind}_{b}_{s}" for b, s in variants() for kind in ("assemble", "energies")]
    out.append("__all__ = [" + ", ".join(f'"{n}"' for n in names) + "]")
    text = "\n".join(out) + "\n"
    indent = "\n" + " " * 12
    for b, s in variants():
        cos_factor, rotated, _ = EFFECTS[s]  # rotated: fibres at the rotated heights
        rt, e = BEAMS[b]
        # (cos and sin together: the compiler computes both in one call)
        trig = f"c = math.cos(th){indent}s = math.sin(th)" if (rotated or cos_factor) else \
            f"c = 1.0{indent}s = 0.0"
        mark = (f"if {series_condition('c')}:{indent}    series[n_series] = m"
                f"{indent}    n_series += 1") if has_series(s) else "# (no series branch)"
        text += "\n" + ASSEMBLE.format(
            beam=b, stem=s, beam_rt=rt.format(dofs=DOFS), beam_e=e.format(dofs=DOFS),
            cos_abs="abs(math.cos(th))" if rotated else "1.0",
            abs_c="abs(c)" if rotated else "1.0", trig=trig, series_mark=mark,
            switch_start=repr(float(SWITCH_START)))
    return text
