"""The derivative of the tangent along a vector, for the fold system (docs/folds.md).

The minimally augmented fold system needs, at a state with (approximate) null vector v
of the tangent K = Π'', the contraction

    g_i = Σ_jk ∂³Π / ∂u_i ∂u_j ∂u_k  v_j v_k  =  d/dε [K(u + ε v) v]_i  at ε = 0,

the gradient of the fold test function σ (σ_u = −g with the bordered normalisation, see
docs/folds.md). It is generated here from the *same* sympy energies as the residual and
tangent kernels: the beam element energy of :mod:`symbolic.beam` and the section line
energy W(r_M, θ) of :mod:`symbolic.adhesion` (both imported, not restated).

Beam: ``beam_<tag>_dtangent(le, EA, GA, EI, ux1 … t2, vx1 … vt2, g)`` writes the six
entries ``g_a = ∂(vᵀ K_e v)/∂q_a`` of one element.

Adhesion: ``<stem>_third(rM, th, hamaker, r0, h)`` returns the four third derivatives
(W_rrr, W_rrθ, W_rθθ, W_θθθ), with the thickness series of the full kernel on the same
switch as the other adhesion kernels (the series is differentiated term by term; its
truncation error in a third θ-derivative is of the same order in s as in the Hessian).

Loops: ``dtangent_<beam>_<stem>(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker,
r0, h, cutoff, g)`` sum both over all elements and quadrature points into ``g`` (all
nodal DOFs), with the assembly's admissibility test. Returns whether every contribution
was finite. A cutoff is not represented (the fold system refuses a scene with one:
peelcont/codim2/fold_system.py); the loop's ``cutoff`` argument only skips points
beyond it, as the hard cutoff did.
"""

from __future__ import annotations

import sympy as sp

from symbolic import adhesion, beam

V_DOFS = sp.symbols("vx1 vy1 vt1 vx2 vy2 vt2", real=True)


def beam_dtangent(shear: bool):
    """The six entries ∂(vᵀ K_e v)/∂q_a of one element."""
    _, _, tan = beam.derivatives(shear)
    quad = sum(tan[6 * a + b] * V_DOFS[a] * V_DOFS[b] for a in range(6) for b in range(6))
    return [sp.diff(quad, d) for d in beam.DOFS]


def third_derivatives(w):
    """(W_rrr, W_rrθ, W_rθθ, W_θθθ) of an expression in (r_M, θ)."""
    rM, th = adhesion.rM, adhesion.th
    wrr = sp.diff(w, rM, 2)
    wtt = sp.diff(w, th, 2)
    return [sp.diff(wrr, rM), sp.diff(wrr, th), sp.diff(wtt, rM), sp.diff(wtt, th)]


def effects():
    """Adhesion kernel stem → (cos_factor, moment, upper_face): ``adhesion.EFFECTS`` where
    symbolic/adhesion.py has the separate switches, else its ``COMBINATIONS`` (where
    ``section_rotation`` turns the 1/cos θ factor and the rotated heights together)."""
    if hasattr(adhesion, "EFFECTS"):
        return dict(adhesion.EFFECTS)
    return {s: (r, r, u) for s, (r, u) in adhesion.COMBINATIONS.items()}


def closed_form(cos_factor, moment, upper):
    """W in closed form of one effect combination, from symbolic/adhesion.py."""
    if hasattr(adhesion, "EFFECTS"):
        return adhesion.closed_form(cos_factor, upper, cos_factor=cos_factor, moment=moment)
    assert cos_factor == moment
    return adhesion.closed_form(cos_factor, upper)


def kernels():
    from symbolic.codegen import Kernel

    out = []
    for shear, tag in ((True, "reissner"), (False, "rigid")):
        args = beam.stiffness_args(shear) + beam.DOFS + V_DOFS
        kind = "shear-flexible (Reissner)" if shear else "shear-rigid (penalty)"
        out.append(Kernel(f"beam_{tag}_dtangent", args, beam_dtangent(shear),
                          out_arrays=("g",),
                          doc=f"∂(vᵀ K_e v)/∂q (6) of one {kind} element, into g."))
    for stem, (cos_factor, moment, upper) in effects().items():
        closed = third_derivatives(closed_form(cos_factor, moment, upper))
        piece = None
        if adhesion.has_series(stem):
            piece = (adhesion.series_condition(), third_derivatives(adhesion.series()))
        out.append(Kernel(f"{stem}_third", adhesion.ARGS, closed, piecewise=piece,
                          doc=f"(W_rrr, W_rrθ, W_rθθ, W_θθθ) of (S6) for {stem}."))
    return out


BEAM_CALL = {
    "reissner": "beam_reissner_dtangent(le, EA, GA, EI, {dofs}, {vdofs}, ge)",
    "rigid": "beam_rigid_dtangent(le, EA, EI, {dofs}, {vdofs}, ge)",
}
DOFS = "u[o], u[o + 1], u[o + 2], u[o + 3], u[o + 4], u[o + 5]"
VDOFS = "v[o], v[o + 1], v[o + 2], v[o + 3], v[o + 4], v[o + 5]"

LOOP = '''
@njit(cache=True, error_model="numpy")
def dtangent_{beam}_{stem}(le, y0, u, v, EA, GA, EI, gauss_xi, gauss_w, hamaker, r0, h,
        cutoff, g):
    """g = d/dε [K(u + ε v) v] over all nodal DOFs for the {beam} beam with {stem}
    (see symbolic/fold.py); returns whether every term was finite."""
    g[:] = 0.0
    ge = np.empty(6)
    n_el = u.size // 3 - 1
    for e in range(n_el):
        o = 3 * e
        {beam_call}
        for a in range(6):
            g[o + a] += ge[a]
    ok = True
    for e in range(gauss_xi.shape[0]):
        o = 3 * e
        for k in range(gauss_xi.shape[1]):
            xi = gauss_xi[e, k]
            n1 = 1.0 - xi
            rM = y0 + n1 * u[o + 1] + xi * u[o + 4]
            th = n1 * u[o + 2] + xi * u[o + 5]
            gap = rM - 0.5 * h * {cos_abs}
            if not gap > 0.0:
                ok = False
                continue
            if gap > cutoff:
                continue
            Wrrr, Wrrt, Wrtt, Wttt = {stem}_third(rM, th, hamaker, r0, h)
            dr = n1 * v[o + 1] + xi * v[o + 4]
            dt = n1 * v[o + 2] + xi * v[o + 5]
            fr = Wrrr * dr * dr + 2.0 * Wrrt * dr * dt + Wrtt * dt * dt
            ft = Wrrt * dr * dr + 2.0 * Wrtt * dr * dt + Wttt * dt * dt
            if not (math.isfinite(fr) and math.isfinite(ft)):
                ok = False
                continue
            w = gauss_w[e, k]
            g[o + 1] += w * n1 * fr
            g[o + 2] += w * n1 * ft
            g[o + 4] += w * xi * fr
            g[o + 5] += w * xi * ft
    return ok
'''


def render() -> str:
    """The body of ``peelcont/_generated/fold.py`` after the header."""
    from symbolic.codegen import render_kernel

    ks = kernels()
    eff = effects()
    loops = [(b, s) for b in BEAM_CALL for s in eff]
    names = [k.name for k in ks] + [f"dtangent_{b}_{s}" for b, s in loops]
    text = "\n".join(["import math", "", "import numpy as np", "from numba import njit", "",
                      "__all__ = [" + ", ".join(f'"{n}"' for n in names) + "]", ""])
    for k in ks:
        text += "\n\n" + render_kernel(k)
    for b, s in loops:
        rotated = eff[s][1]  # the gap sees the rotated section where fibres are rotated
        text += "\n" + LOOP.format(
            beam=b, stem=s, beam_call=BEAM_CALL[b].format(dofs=DOFS, vdofs=VDOFS),
            cos_abs="abs(math.cos(th))" if rotated else "1.0")
    return text
