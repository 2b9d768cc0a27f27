"""Independent references for the generated kernels: the same sympy expressions
evaluated with mpmath at 50 significant digits, and the theory §5 laws written out."""

from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import sympy as sp

from symbolic import adhesion, beam

DPS = 50


@functools.lru_cache(maxsize=None)
def adhesion_reference(stem: str, branch: str = "closed"):
    """mpmath function (rM, th, hamaker, r0, h) -> 6 outputs, exact to ~50 digits."""
    exprs = adhesion.expressions(stem, branch)
    f = sp.lambdify(adhesion.ARGS, exprs, modules="mpmath")

    def ref(*args):
        # The closed form cancels like 1/cos³θ in its second θ-derivative: near a
        # vertical section carry enough digits to absorb that.
        c = abs(math.cos(float(args[1])))
        dps = DPS + int(3 * max(0.0, -math.log10(c + 1e-300)))
        with mpmath.workdps(dps):
            out = f(*[mpmath.mpf(float(a)) for a in args])
            return np.array([float(v) for v in out])

    return ref


@functools.lru_cache(maxsize=None)
def beam_reference(shear: bool):
    pi, res, tan = beam.derivatives(shear)
    args = beam.stiffness_args(shear) + beam.DOFS
    f = sp.lambdify(args, [pi] + res + tan, modules="mpmath")

    def ref(*a):
        with mpmath.workdps(DPS):
            out = f(*[mpmath.mpf(float(x)) for x in a])
            v = np.array([float(x) for x in out])
            return v[0], v[1:7], v[7:].reshape(6, 6)

    return ref


# docs/theory.md §5 laws written out independently of symbolic/ (numpy, double precision).
def T(r, A=0.1, r0=0.4):
    q = r0 / r
    return A / (2 * math.pi * r0**3) * (q**9 / 45 - q**3 / 3)


def T_star(r, A=0.1, r0=0.4):
    q = r0 / r
    return A / (2 * math.pi * r0**3) * (q**8 / 40 - q**2 / 2)


def V(r, A=0.1, r0=0.4):
    q = r0 / r
    return A / (2 * math.pi * r0**2) * (-(q**8) / 360 + q**2 / 6)


def relerr(a, b, floor=0.0):
    """Norm-wise relative error of a against b."""
    a, b = np.atleast_1d(np.asarray(a, float)), np.atleast_1d(np.asarray(b, float))
    return float(np.linalg.norm(a - b) / max(np.linalg.norm(b), floor))
