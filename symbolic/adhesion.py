"""Adhesion line energy W(r_M, θ) of a cross-section (theory.md S6), per effect combination.

A section with axis height ``r_M`` and rotation ``θ`` has its fibres ``ξ ∈ [−h/2, h/2]``
at heights ``r_M + ξ cos θ``; integrating T (S4) through the thickness gives (S6)::

    W(r_M, θ) = ∫ T(r_M + ξ c) dξ = [V(r2) − V(r1)] / c,   c = cos θ,
    r1 = r_M − (h/2) c,   r2 = r_M + (h/2) c.

Effects (docs/theory.md §5), each combination its own kernel:

=================  ================  ==============  =====================================
kernel             section_rotation  upper_face      W
=================  ================  ==============  =====================================
adhesion_full      on                on              [V(r2) − V(r1)] / c
adhesion_thick     on                off             −V(r1) / c
adhesion_flat      off               on              V(r_M + h/2) − V(r_M − h/2)
adhesion_flat_thick off              off             −V(r_M − h/2)
=================  ================  ==============  =====================================

Separate switches (``adhesion.cos_factor``, ``adhesion.moment``, each defaulting to
``section_rotation``) select four more kernels: ``adhesion_cos`` (1/cos θ factor, fibres
at r_M + ξ): [V(r_M + h/2) − V(r_M − h/2)] / c; ``adhesion_moment`` (fibres at the
rotated heights, no factor): V(r2) − V(r1); and their ``_thick`` forms without the upper
face. The ``_cos`` kernels, like the thick one, have no finite limit at c → 0 (a
vertical section then counts infinitely often); the ``_moment`` ones tend to 0 there.

Vertical sections. For ``adhesion_full`` the closed form is 0/0 as c → 0; its limit is
``h T(r_M)``. With the small parameter ``s = h |c| / (2 r_M)`` (half the thickness's
vertical extent over the axis height) the closed form loses about ``ε / s³`` relative in
its second θ-derivative to cancellation, while the thickness series::

    W = Σ_{k=0}^{N} h^{2k+1} c^{2k} T^{(2k)}(r_M) / (4^k (2k+1)!)

has a truncation error of order ``C(2k+9, 2k) s^{2k} / (2k+1)`` at ``k = N+1`` (the
r⁻⁹ term dominates). With ``SERIES_SWITCH = 0.05`` and ``N = SERIES_ORDER = 6`` both
are below ~2e-12 at the switch, so value, gradient and Hessian are continuous across it
to far better than 1e-9. Switching on ``s`` rather than on ``c`` alone keeps both errors
bounded for every axis height, down to strong repulsion.

The thick-film kernel (``upper_face`` off) keeps only the bottom face: ``−V(r1)/c`` is
the energy of a half-space turned by θ, which has no finite limit as c → 0 (a vertical
half-space has infinite interaction). There is no series branch to switch to; the kernel
returns an infinite or very large value there, and the model treats a non-finite energy
as an inadmissible state. Use it only where sections stay far from vertical or far from
the substrate (docs/theory.md §5 uses it as the thick-film limit h > 3.5 nm).

Block kernels. ``<stem>_block(wk, m, hamaker, r0, h)`` evaluate the closed form for the
quadrature points j < m of an assembly at once, from ``r_M``, cos θ and sin θ in rows
``BLOCK_ROWS`` of ``wk`` into rows ``BLOCK_OUT …`` (W, W_r, W_θ, W_rr, W_rθ, W_θθ): the
same expressions with cos θ, sin θ as arguments, in a loop without calls or branches
that the compiler vectorizes (the trigonometric functions, which it cannot vectorize,
are evaluated by the caller). The caller overwrites the columns on the series branch.
"""

from __future__ import annotations

import sympy as sp

from symbolic.lennard_jones import energy_density, hamaker, potential, r, r0

#: Switch to the thickness series where h|cos θ| / (2 r_M) is below this.
SERIES_SWITCH = sp.Rational(1, 20)
#: Highest power of cos θ in the series is 2·SERIES_ORDER.
SERIES_ORDER = 6

rM = sp.Symbol("rM", positive=True)
th = sp.Symbol("th", real=True)
h = sp.Symbol("h", positive=True)
ARGS = (rM, th, hamaker, r0, h)
cos_th = sp.Symbol("c", real=True)
sin_th = sp.Symbol("s", real=True)

#: Rows of a block kernel's work array: r_M, θ, cos θ, sin θ (θ for the series branch,
#: which the caller evaluates with the pointwise kernel), then the six outputs.
BLOCK_ROWS = {"rM": 0, "th": 1, "c": 2, "s": 3}
BLOCK_OUT = 4

#: kernel stem → (section_rotation, upper_face): the four combinations of the
#: ``section_rotation`` switch, which turns the 1/cos θ factor and the moment together.
COMBINATIONS = {
    "adhesion_full": (True, True),
    "adhesion_thick": (True, False),
    "adhesion_flat": (False, True),
    "adhesion_flat_thick": (False, False),
}

#: kernel stem → (cos_factor, moment, upper_face), all eight: the four above and the
#: ones with only the 1/cos θ factor (``_cos``) or only the rotated fibre heights, the
#: adhesion moment's source (``_moment``).
EFFECTS = {
    "adhesion_full": (True, True, True),
    "adhesion_thick": (True, True, False),
    "adhesion_flat": (False, False, True),
    "adhesion_flat_thick": (False, False, False),
    "adhesion_cos": (True, False, True),
    "adhesion_cos_thick": (True, False, False),
    "adhesion_moment": (False, True, True),
    "adhesion_moment_thick": (False, True, False),
}


def closed_form(section_rotation: bool, upper_face: bool, *, cos_factor=None, moment=None):
    """W of (S6) in closed form for one effect combination [nJ/m per nm = GPa·nm].

    ``cos_factor`` (the 1/cos θ factor) and ``moment`` (fibres at the rotated heights
    r_M + ξ cos θ) default to ``section_rotation``."""
    cos_factor = section_rotation if cos_factor is None else cos_factor
    moment = section_rotation if moment is None else moment
    c = sp.cos(th)
    ch = c if moment else sp.Integer(1)
    r1 = rM - h / 2 * ch
    r2 = rM + h / 2 * ch
    top = potential(r2) if upper_face else sp.Integer(0)
    bottom = potential(r1)
    if not moment:
        # (V(r2) − V(r1)) / cos θ with unrotated heights: the integral of T over ξ
        return (top - bottom) / (c if cos_factor else sp.Integer(1))
    if cos_factor:
        return (top - bottom) / c
    return top - bottom  # ∫ T(r_M + ξ c) dξ times c: no 1/cos θ


def series(order: int = SERIES_ORDER):
    """Thickness series of W for the full kernel, exact to O(c^(2·order+2))."""
    c = sp.cos(th)
    t = energy_density(r)
    total = sp.Integer(0)
    for k in range(order + 1):
        dt = sp.diff(t, r, 2 * k).subs(r, rM)
        total += h ** (2 * k + 1) * c ** (2 * k) * dt / (4**k * sp.factorial(2 * k + 1))
    return total


def series_condition(cos: str = "math.cos(th)") -> str:
    """The switch as source code on the kernel's argument names (``cos``: how cos θ is
    written there)."""
    return f"abs({cos}) * h < {2 * float(SERIES_SWITCH)!r} * rM"


def has_series(stem: str) -> bool:
    """Whether the kernel of ``stem`` switches to the thickness series."""
    return stem == "adhesion_full"


def value_gradient_hessian(w):
    """(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of an expression in (r_M, θ)."""
    wr, wt = sp.diff(w, rM), sp.diff(w, th)
    return [w, wr, wt, sp.diff(wr, rM), sp.diff(wr, th), sp.diff(wt, th)]


def expressions(stem: str, branch: str = "closed"):
    """The six outputs of one kernel on one branch ("closed" or "series")."""
    cos_factor, moment, upper_face = EFFECTS[stem]
    if branch == "series":
        if not has_series(stem):
            raise ValueError(f"{stem} has no series branch")
        return value_gradient_hessian(series())
    return value_gradient_hessian(closed_form(cos_factor, upper_face, cos_factor=cos_factor,
                                              moment=moment))


#: The cutoff's switch (see :func:`switch`) starts at this fraction of the cutoff d_c.
SWITCH_START = sp.Rational(1, 2)
#: Arguments of the switch kernel: the lower face's height ``r_M − h/2`` of the
#: unrotated section, where the switch starts and where it ends (the cutoff).
sg = sp.Symbol("sg", real=True)
s_on = sp.Symbol("on", positive=True)
s_off = sp.Symbol("off", positive=True)


def switch():
    """(S, S', S'') of the cutoff's switching function of ``sg`` on ``[on, off]``.

    The cutoff multiplies the line energy by ``S(r_M − h/2)``: ``S = 1`` below ``on``,
    ``S = 0`` from ``off = d_c`` on, and in between the septic smoothstep
    ``1 − t⁴ (35 − 84 t + 70 t² − 20 t³)``, ``t = (sg − on) / (off − on)``, whose first
    three derivatives vanish at both ends. So ``S·W`` is a line energy whose value,
    gradient (the force), Hessian (the tangent) and the Hessian's derivative are
    continuous everywhere: the reaction along a branch has a continuous second
    derivative, which the work quadrature's O(h⁴) error needs (with the quintic
    smoothstep, C² only, every step in which a quadrature point crosses the band's ends
    has a trapezoid-size error, and at a 2 nm cutoff the energy identity then follows
    ``reaction_tolerance`` instead of beating it; docs/cutoff.md). A quadrature
    point whose section has ``r_M − h/2 ≥ d_c`` contributes exactly nothing and is
    skipped. ``r_M − h/2`` rather than the lower face's gap ``r_M − (h/2)|cos θ|``:
    it is linear in the DOFs (|cos θ| has a kink at vertical sections) and a lower
    bound of every fibre's height, so a skipped section is at least d_c away."""
    t = (sg - s_on) / (s_off - s_on)
    S = 1 - t**4 * (35 - 84 * t + 70 * t**2 - 20 * t**3)
    S1 = sp.diff(S, sg)
    return [S, S1, sp.diff(S1, sg)]


def kernels():
    from symbolic.codegen import Kernel

    out = [Kernel("adhesion_switch", (sg, s_on, s_off), switch(),
                  doc="(S, S', S'') of the cutoff's switch on [on, off] (see switch()).")]
    parts = {
        "energy": (slice(0, 1), "W [GPa·nm]"),
        "gradient": (slice(1, 3), "(∂W/∂r_M, ∂W/∂θ)"),
        "hessian": (slice(3, 6), "(∂²W/∂r_M², ∂²W/∂r_M∂θ, ∂²W/∂θ²)"),
        "all": (slice(0, 6), "(W, W_r, W_θ, W_rr, W_rθ, W_θθ)"),
    }
    for stem, (cosf, mom, upper) in EFFECTS.items():
        closed = expressions(stem, "closed")
        ser = expressions(stem, "series") if has_series(stem) else None
        if stem in COMBINATIONS:
            effects = (f"section_rotation={'on' if cosf else 'off'}, "
                       f"upper_face={'on' if upper else 'off'}")
        else:
            effects = (f"cos_factor={'on' if cosf else 'off'}, moment={'on' if mom else 'off'}, "
                       f"upper_face={'on' if upper else 'off'}")
        for part, (sl, what) in parts.items():
            name = stem if part == "all" else f"{stem}_{part}"
            piece = None
            if ser is not None:
                piece = (series_condition(), ser[sl])
            out.append(Kernel(name, ARGS, closed[sl], piecewise=piece,
                              doc=f"{what} of (S6) with {effects}."))
        trig = {sp.cos(th): cos_th, sp.sin(th): sin_th}
        block = [e.subs(trig) for e in closed]
        assert not any(e.has(th) for e in block)
        out.append(Kernel(
            f"{stem}_block", (rM, cos_th, sin_th, hamaker, r0, h), block,
            rows=tuple((k, BLOCK_ROWS[k]) for k in ("rM", "c", "s")), out_row=BLOCK_OUT,
            doc=f"(W, W_r, W_θ, W_rr, W_rθ, W_θθ) of (S6), closed form, with {effects}, "
                f"for columns j < m of wk (see the module docstring)."))
    return out
