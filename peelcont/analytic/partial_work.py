"""Partial work of adhesion of a section peeled along a circle (docs/theory.md §6, S9).

A section starts on the substrate (bottom face at the gap r_eq, θ = 0) and is peeled
along a circle of radius R0 up to the angle α_d, so that θ = α and

.. math:: r_M(\\alpha) = r_{eq} + R_0 (1 - \\cos\\alpha) + h/2 .

The work done against the line force F = T_c / cos α and against the line moment M_c
(S6 and §5) is split into

.. math:: w_T = -\\int_0^{\\alpha_d} \\frac{T_c}{\\cos\\alpha} R_0 \\sin\\alpha\\, d\\alpha,
          \\qquad w_M = -\\int_0^{\\alpha_d} M_c\\, d\\alpha .    \\tag{S9}

Since F and M_c are the partial derivatives of −W, w_T + w_M = W(α_d) − W(0) exactly:
the split is what the paper studies, the sum is a check. The 0/0 forms of F and M_c at
α → π/2 are evaluated by the series of :mod:`peelcont.analytic.section_adhesion`, so
the integrands are finite and smooth up to α_d = π/2.

Which gap: (S9) in docs/theory.md §6 writes r_eq, the thick-film gap 15^(−1/6) r0, and that
is the default. For h = 10 nm the finite-h gap
(:func:`~peelcont.analytic.flat_film.equilibrium_gap_finite_h`) is larger by 2.6e-6
relative and changes w_T, w_M by 1e-8 and 1.3e-7 relative, far below the digits of
the check values of docs/theory.md §6: both gaps reproduce them. For thin films (h ≲ 1 nm)
the choice matters, since only the finite-h gap is an equilibrium of the flat section;
``gap`` selects it.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy.integrate import quad_vec

from peelcont.analytic.defaults import HAMAKER, LJ_DISTANCE
from peelcont.analytic.flat_film import equilibrium_gap
from peelcont.analytic.section_adhesion import section_adhesion

#: Gap openings (in units of r0) at which the integrand changes character; they become
#: quadrature breakpoints so the adaptive rule does not have to find them.
_OPENINGS = (0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0)

_RTOL = 1e-10


class PartialWork(NamedTuple):
    """Result of :func:`partial_work`, in J/m²."""

    w_T: float
    """Work of the line force, −∫ (T_c / cos α) R0 sin α dα."""
    w_M: float
    """Work of the line moment, −∫ M_c dα."""


def partial_work(h, R0, alpha_d=math.pi / 2, hamaker=HAMAKER, r0=LJ_DISTANCE, *, gap=None):
    """Partial works of adhesion w_T and w_M of (S9).

    Parameters
    ----------
    h : float
        Section thickness, nm.
    R0 : float
        Radius of the peeling circle, nm.
    alpha_d : float
        Final peeling angle, rad, 0 ≤ α_d ≤ π/2.
    hamaker, r0 : float
        Lennard-Jones parameters, GPa·nm³ and nm.
    gap : float, optional
        Bottom-face gap at α = 0, nm. Default: the thick-film r_eq written in (S9)
        (module docstring).

    Returns
    -------
    PartialWork
        ``(w_T, w_M)`` in J/m²; divide by
        :func:`~peelcont.analytic.flat_film.work_of_adhesion` for the paper's ratios.
    """
    if not 0.0 <= alpha_d <= math.pi / 2:
        raise ValueError(f"alpha_d must lie in [0, pi/2], got {alpha_d}")
    if not (h > 0 and R0 > 0):
        raise ValueError(f"h and R0 must be > 0, got h={h}, R0={R0}")
    gap = equilibrium_gap(r0) if gap is None else gap
    if alpha_d == 0.0:
        return PartialWork(0.0, 0.0)

    def integrand(alpha):
        one_minus_cos = 2.0 * math.sin(0.5 * alpha) ** 2
        r_m = gap + R0 * one_minus_cos + 0.5 * h
        _, force, moment = section_adhesion(r_m, alpha, h, hamaker, r0)
        return np.array([-float(force) * R0 * math.sin(alpha), -float(moment)])

    # bottom face r1 = gap + (R0 + h/2)(1 − cos α): the angle of each opening d
    radius = R0 + 0.5 * h
    breaks = [2.0 * math.asin(math.sqrt(d * r0 / (2.0 * radius)))
              for d in _OPENINGS if d * r0 < 2.0 * radius]
    breaks = [a for a in breaks if a < alpha_d]
    values, _ = quad_vec(integrand, 0.0, alpha_d, epsabs=0.0, epsrel=_RTOL, points=breaks)
    return PartialWork(float(values[0]), float(values[1]))
