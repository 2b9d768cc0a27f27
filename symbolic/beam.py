"""Two-node geometrically exact Reissner beam element (docs/theory.md S1–S2).

Nodal unknowns ``q = (u_x1, u_y1, θ1, u_x2, u_y2, θ2)``; linear interpolation; one-point
(midpoint) integration of all three strain energies, which removes shear locking.

Strains (S1) at the midpoint, with ``u' = (u_2 − u_1)/ℓ``, ``θ_m = (θ1 + θ2)/2``::

    Γ1 = (1 + u_x') cos θ_m + u_y' sin θ_m − 1
    Γ2 = −(1 + u_x') sin θ_m + u_y' cos θ_m
    κ  = (θ2 − θ1)/ℓ

Energy (S2): ``Π_e = ℓ/2 (EA Γ1² + GA_s Γ2² + EI κ²)``. A rigid motion (translation, or
rotation by any angle α: u' = (cos α − 1, sin α), θ = α) gives Γ1 = Γ2 = κ = 0 exactly.

Shear-rigid variant (docs/theory.md §4): the same element with the shear term replaced by
the penalty ``GA_pen = SHEAR_PENALTY · EA``, so that a shear strain costs a hundred times
what the same axial strain does. The residual shear compliance then changes the
deflection over a length ℓ_d by a relative ``EI / (GA_pen ℓ_d²) = (h / ℓ_d)² /
(12 SHEAR_PENALTY)``, a fixed fraction ``κ G / (SHEAR_PENALTY E)`` of what the
shear-flexible beam's own shear changes (independent of the mesh). A penalty tied to
``EI / ℓ²`` instead grows with the mesh as 1/ℓ², and with it the round-off of the
penalty's residual entries (``ε GA_pen`` times the displacement gradients): on the gecko
strip ``1000 EI / ℓ²`` puts that round-off above the Newton tolerance, so that every
step needs a correction beyond the converged one.
"""

from __future__ import annotations

import sympy as sp

#: Shear penalty of the shear-rigid element, in units of EA (see the module docstring).
SHEAR_PENALTY = 100

le, EA, GA, EI = sp.symbols("le EA GA EI", positive=True)
ux1, uy1, t1, ux2, uy2, t2 = sp.symbols("ux1 uy1 t1 ux2 uy2 t2", real=True)
DOFS = (ux1, uy1, t1, ux2, uy2, t2)


def strains():
    """Midpoint strains (Γ1, Γ2, κ) of (S1)."""
    dux = (ux2 - ux1) / le
    duy = (uy2 - uy1) / le
    tm = (t1 + t2) / 2
    g1 = (1 + dux) * sp.cos(tm) + duy * sp.sin(tm) - 1
    g2 = -(1 + dux) * sp.sin(tm) + duy * sp.cos(tm)
    kappa = (t2 - t1) / le
    return g1, g2, kappa


def element_energy(shear: bool = True):
    """Element energy Π_e of (S2) with one-point integration [nJ/m].

    ``shear=False`` gives the shear-rigid (penalty) element; its stiffness arguments are
    then ``(le, EA, EI)``.
    """
    g1, g2, kappa = strains()
    ga = GA if shear else SHEAR_PENALTY * EA
    return le / 2 * (EA * g1**2 + ga * g2**2 + EI * kappa**2)


def stiffness_args(shear: bool = True):
    return (le, EA, GA, EI) if shear else (le, EA, EI)


def derivatives(shear: bool = True):
    """(energy, residual (6), tangent (6×6) as a flat row-major list)."""
    pi = element_energy(shear)
    res = [sp.diff(pi, d) for d in DOFS]
    tan = [sp.diff(ri, d) for ri in res for d in DOFS]
    return pi, res, tan


#: Rows of a block kernel's work array: the six nodal DOFs of an element, then cos θ_m and
#: sin θ_m; the outputs follow from BLOCK_OUT: Π_e, the residual (6), the lower triangle
#: of the tangent by rows (k_00, k_10, k_11, k_20, …: 21).
BLOCK_ROWS = {str(d): i for i, d in enumerate(DOFS)} | {"c": 6, "s": 7}
BLOCK_OUT = 8
cos_m = sp.Symbol("c", real=True)
sin_m = sp.Symbol("s", real=True)


def block_outputs(shear: bool = True):
    """Π_e, residual and lower tangent with cos θ_m, sin θ_m as symbols ``c``, ``s``."""
    pi, res, tan = derivatives(shear)
    low = [tan[6 * a + b] for a in range(6) for b in range(a + 1)]
    tm = (t1 + t2) / 2
    trig = {sp.cos(tm): cos_m, sp.sin(tm): sin_m}
    out = [e.subs(trig) for e in [pi] + res + low]
    assert not any(e.has(sp.sin, sp.cos) for e in out)
    return out


def kernels():
    from symbolic.codegen import Kernel

    out = []
    for shear, tag in ((True, "reissner"), (False, "rigid")):
        args = stiffness_args(shear) + DOFS
        pi, res, tan = derivatives(shear)
        kind = "shear-flexible (Reissner)" if shear else "shear-rigid (penalty)"
        out += [
            Kernel(f"beam_{tag}_energy", args, [pi],
                   doc=f"Energy (S2) of one {kind} element [nJ/m]."),
            Kernel(f"beam_{tag}_residual", args, res, out_arrays=("r",),
                   doc=f"Residual ∂Π_e/∂q (6) of one {kind} element, written into r."),
            Kernel(f"beam_{tag}_tangent", args, tan, out_arrays=("k",),
                   doc=f"Tangent ∂²Π_e/∂q² (6×6 row-major) of one {kind} element, into k."),
            Kernel(f"beam_{tag}_energy_residual_tangent", args, [pi] + res + tan,
                   out_arrays=("e", "r", "k"), split=(1, 7),
                   doc=f"Energy (into e, 1), residual (into r, 6) and tangent (into k, 36) "
                       f"of one {kind} element."),
            Kernel(f"beam_{tag}_block", args + (cos_m, sin_m), block_outputs(shear),
                   rows=tuple(BLOCK_ROWS.items()), out_row=BLOCK_OUT,
                   doc=f"Energy, residual and lower tangent of {kind} elements j < m from "
                       f"their DOFs, cos θ_m, sin θ_m in the rows of wk (see BLOCK_ROWS in "
                       f"symbolic/beam.py): one vectorized loop."),
        ]
    return out
