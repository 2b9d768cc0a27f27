"""Adhesion energy, line force and line moment of one inclined cross-section (S6, §5).

A section of thickness h with axis height r_M and rotation θ has its faces at
r1,2 = r_M ∓ (h/2) c, c = cos θ. Its adhesion energy per reference length and the loads
conjugate to r_M and θ are (docs/theory.md §5)

.. math::

    W = \\frac{V(r_2) - V(r_1)}{c}, \\qquad
    F = -\\frac{\\partial W}{\\partial r_M} = \\frac{T_c}{c}, \\qquad
    M_c = -\\frac{\\partial W}{\\partial \\theta}
        = (r_M T_c - r_0 T_c^*) \\frac{\\tan\\theta}{c},

with T_c = T(r1) − T(r2), T_c* = T*(r1) − T*(r2). As c → 0 all three are 0/0 and the
closed forms lose relative accuracy like ε/ρ, ε/ρ and ε/ρ³, where ρ = h|c| / (2 r_M) is
the half-extent of the section over its distance to the substrate. For ρ < 0.01 the
even Taylor series in c is used instead,

.. math:: W = \\sum_{k\\ge0} \\frac{h^{2k+1} c^{2k}}{4^k (2k+1)!} T^{(2k)}(r_M),

with F and M_c = sin θ ∂W/∂c from the same series. With four terms (k ≤ 3) the
truncation error at the switch is below 1e-13 for W and F and about 1e-11 for M_c (its
series starts one power of c later), the same as the round-off of the closed forms
there; both branches stay within about 1e-11 of a 40-digit quadrature of (S6).
"""

from __future__ import annotations

import math

import numpy as np

from peelcont.analytic.defaults import HAMAKER, LJ_DISTANCE
from peelcont.analytic.lennard_jones import (
    traction,
    traction_derivative,
    traction_potential,
    traction_star,
)

#: Switch to the series below this ρ = h|cos θ| / (2 r_M) (see module docstring).
SERIES_THRESHOLD = 1e-2

#: Highest k of the even series in cos θ.
_SERIES_ORDER = 3


def _series_coefficients(h):
    return [h ** (2 * k + 1) / (4**k * math.factorial(2 * k + 1))
            for k in range(_SERIES_ORDER + 1)]


def _closed_form(r_m, c, s, h, hamaker, r0):
    r1 = r_m - 0.5 * h * c
    r2 = r_m + 0.5 * h * c
    energy = (traction_potential(r2, hamaker, r0) - traction_potential(r1, hamaker, r0)) / c
    t_c = traction(r1, hamaker, r0) - traction(r2, hamaker, r0)
    t_c_star = traction_star(r1, hamaker, r0) - traction_star(r2, hamaker, r0)
    force = t_c / c
    moment = (r_m * t_c - r0 * t_c_star) * s / (c * c)
    return energy, force, moment


def _series(r_m, c, s, h, hamaker, r0):
    coeff = _series_coefficients(h)
    energy = np.zeros_like(r_m)
    force = np.zeros_like(r_m)
    dw_dc = np.zeros_like(r_m)
    for k, a_k in enumerate(coeff):
        c_pow = c ** (2 * k)
        energy = energy + a_k * c_pow * traction_derivative(r_m, 2 * k, hamaker, r0)
        force = force - a_k * c_pow * traction_derivative(r_m, 2 * k + 1, hamaker, r0)
        if k:
            dw_dc = dw_dc + a_k * 2 * k * c ** (2 * k - 1) * traction_derivative(
                r_m, 2 * k, hamaker, r0)
    return energy, force, s * dw_dc


def section_adhesion(r_m, theta, h, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Energy W, vertical line force F and line moment M_c of inclined sections (S6).

    Parameters
    ----------
    r_m : array_like
        Axis height above the substrate, nm; the bottom face r_M − (h/2)|cos θ| must
        stay > 0.
    theta : array_like
        Section rotation, rad (any value; cos θ < 0 is legal).
    h : float
        Section thickness, nm.
    hamaker, r0 : float
        Lennard-Jones parameters, GPa·nm³ and nm.

    Returns
    -------
    energy, force, moment : ndarray
        W in J/m² per reference length (GPa·nm), F = −∂W/∂r_M in N/m per length (GPa),
        positive up, and M_c = −∂W/∂θ in nN per length (GPa·nm), broadcast over
        ``r_m`` and ``theta``. Finite at cos θ = 0, where W = h T(r_M).
    """
    r_m, theta = np.broadcast_arrays(np.asarray(r_m, dtype=float),
                                     np.asarray(theta, dtype=float))
    c, s = np.cos(theta), np.sin(theta)
    use_series = 0.5 * h * np.abs(c) < SERIES_THRESHOLD * r_m
    energy = np.empty_like(r_m)
    force = np.empty_like(r_m)
    moment = np.empty_like(r_m)
    for mask, branch in ((use_series, _series), (~use_series, _closed_form)):
        if np.any(mask):
            e, f, m = branch(r_m[mask], c[mask], s[mask], h, hamaker, r0)
            energy[mask], force[mask], moment[mask] = e, f, m
    return energy, force, moment
