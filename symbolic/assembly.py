"""Assembly loops specialised per kernel combination, printed as source (SPEC S2, S7).

The loops themselves are the model's (see :mod:`peelcont.model.assembly` for what they
compute); they are generated rather than written once with the kernels as arguments
because numba cannot cache a jitted function that takes other jitted functions as
arguments: such a function is recompiled in every process (its cache key holds a
reference to a dispatcher object that does not survive pickling). With the kernels
called by name, each variant is an ordinary cached function, and a scene compiles only
its own variant and the two kernels that variant calls.

Variants: beam element (Reissner or shear-rigid) × adhesion kernel (four effect
combinations of :mod:`symbolic.adhesion`), named ``assemble_<beam>_<adhesion>`` and
``energies_<beam>_<adhesion>``.
"""

from __future__ import annotations

from symbolic.adhesion import COMBINATIONS

BEAMS = {
    "reissner": ("beam_reissner_energy_residual_tangent(le, EA, GA, EI, {dofs}, ee, re, ke)",
                 "beam_reissner_energy(le, EA, GA, EI, {dofs})"),
    "rigid": ("beam_rigid_energy_residual_tangent(le, EA, EI, {dofs}, ee, re, ke)",
              "beam_rigid_energy(le, EA, EI, {dofs})"),
}

DOFS = "u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5]"

ASSEMBLE = '''
@njit(cache=True, error_model="numpy")
def assemble_{beam}_{stem}(le, y0, u, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, R, band, re, ke, energy):
    """Residual R and banded tangent of the {beam} beam with {stem}, and its energies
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
        {beam_rt}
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
            gap = rM - 0.5 * h * {cos_abs}
            if gap < min_gap:
                min_gap = gap
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            W, Wr, Wt, Wrr, Wrt, Wtt = {stem}(rM, th, hamaker, r0, h)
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
            if gap > cutoff:
                continue
            W = {stem}_energy(rM, th, hamaker, r0, h)
            if not math.isfinite(W):
                ok = False
                continue
            pi_c += gauss_w[e, g] * W
    return pi_int, pi_c, ok
'''


def variants():
    """(beam, adhesion stem) pairs, in a fixed order."""
    return [(b, s) for b in BEAMS for s in COMBINATIONS]


def render() -> str:
    """The body of ``peelcont/_generated/assembly.py`` after the header."""
    beam_names = sorted({n for rt, e in BEAMS.values() for n in (rt.split("(")[0], e.split("(")[0])})
    adh_names = sorted({n for s in COMBINATIONS for n in (s, f"{s}_energy")})
    out = ["import math", "", "import numpy as np", "from numba import njit", "",
           f"from peelcont._generated.adhesion import {', '.join(adh_names)}",
           f"from peelcont._generated.beam import {', '.join(beam_names)}", ""]
    names = [f"{kind}_{b}_{s}" for b, s in variants() for kind in ("assemble", "energies")]
    out.append("__all__ = [" + ", ".join(f'"{n}"' for n in names) + "]")
    text = "\n".join(out) + "\n"
    for b, s in variants():
        rotated = COMBINATIONS[s][0]
        rt, e = BEAMS[b]
        text += "\n" + ASSEMBLE.format(
            beam=b, stem=s, beam_rt=rt.format(dofs=DOFS), beam_e=e.format(dofs=DOFS),
            cos_abs="abs(math.cos(th))" if rotated else "1.0")
    return text
