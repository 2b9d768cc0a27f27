"""Lennard-Jones laws between a material point and a half-space (docs/theory.md S3–S5).

All four are written in the reduced distance ``q = r0 / r`` with the prefactor
``A_H / (2 π r0^k)`` so that each is a short polynomial in ``q``; the generator turns the
integer powers into products.

Sign convention (docs/theory.md §5): positive ``B`` is repulsive; ``T(r) = ∫_r^∞ B ds`` is
the interaction energy per unit volume; ``V' = T``; ``T*`` is the first moment used in the
adhesion line moment ``M_c``.
"""

from __future__ import annotations

import sympy as sp

#: Symbols shared by every adhesion expression (units: nm, GPa·nm³).
r = sp.Symbol("r", positive=True)
hamaker = sp.Symbol("hamaker", positive=True)
r0 = sp.Symbol("r0", positive=True)


def body_force(x, A=hamaker, s0=r0):
    """B(r) of (S3): body force per undeformed volume, positive = repulsive [GPa/nm]."""
    q = s0 / x
    return A / (2 * sp.pi * s0**4) * (sp.Rational(1, 5) * q**10 - q**4)


def energy_density(x, A=hamaker, s0=r0):
    """T(r) of (S4): interaction energy per unit volume [GPa]; T = ∫_r^∞ B ds."""
    q = s0 / x
    return A / (2 * sp.pi * s0**3) * (sp.Rational(1, 45) * q**9 - sp.Rational(1, 3) * q**3)


def first_moment(x, A=hamaker, s0=r0):
    """T*(r) of theory §5, entering M_c = (r_M T_c − r0 T_c*) tan θ / cos θ [GPa]."""
    q = s0 / x
    return A / (2 * sp.pi * s0**3) * (sp.Rational(1, 40) * q**8 - sp.Rational(1, 2) * q**2)


def potential(x, A=hamaker, s0=r0):
    """V(r) of (S5), with V' = T [GPa·nm]."""
    q = s0 / x
    return A / (2 * sp.pi * s0**2) * (-sp.Rational(1, 360) * q**8 + sp.Rational(1, 6) * q**2)


def kernels():
    """The scalar laws as generated kernels ``f(r, hamaker, r0)``."""
    from symbolic.codegen import Kernel

    args = (r, hamaker, r0)
    return [
        Kernel("lj_body_force", args, [body_force(r)], doc="B(r) of (S3) [GPa/nm]."),
        Kernel("lj_energy_density", args, [energy_density(r)], doc="T(r) of (S4) [GPa]."),
        Kernel("lj_first_moment", args, [first_moment(r)], doc="T*(r) of theory §5 [GPa]."),
        Kernel("lj_potential", args, [potential(r)], doc="V(r) of (S5) [GPa·nm]."),
    ]
