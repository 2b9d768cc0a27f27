"""Lennard-Jones laws between a material point and a half-space (docs/theory.md §5, S3–S5).

All functions broadcast like numpy ufuncs in the distance ``r`` (nm) and return
quantities in docs/theory.md §2 units. They share the prefactor A_H / (2π r0^k) and differ
only in the powers of r0 / r. T is also kept as a list of ``c (r0/r)^p`` terms, which gives
each of its derivatives exactly; the cos θ → 0 series of S6 needs them
(see :mod:`peelcont.analytic.section_adhesion`).
"""

from __future__ import annotations

import math

import numpy as np

from peelcont.analytic.defaults import HAMAKER, LJ_DISTANCE

# T(r) = A_H / (2π r0³) Σ c (r0/r)^p  (S4)
_TRACTION_TERMS = ((1.0 / 45.0, 9), (-1.0 / 3.0, 3))


def body_force(r, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Body force per undeformed volume at distance ``r`` from the half-space (S3).

    .. math:: B(r) = \\frac{A_H}{2\\pi r_0^4}\\Big[\\tfrac15 (r_0/r)^{10} - (r_0/r)^4\\Big]

    Parameters
    ----------
    r : array_like
        Distance to the substrate surface, nm (> 0).
    hamaker : float
        Hamaker constant A_H, GPa·nm³.
    r0 : float
        Lennard-Jones equilibrium distance, nm.

    Returns
    -------
    ndarray
        B in GPa/nm; positive is repulsive. B = −T'.
    """
    x = r0 / np.asarray(r, dtype=float)
    return hamaker / (2.0 * np.pi * r0**4) * (x**10 / 5.0 - x**4)


def traction(r, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Interaction energy per volume T(r) = ∫_r^∞ B ds (S4).

    .. math::

        T(r) = \\frac{A_H}{2\\pi r_0^3}\\Big[\\tfrac1{45} (r_0/r)^9 - \\tfrac13 (r_0/r)^3\\Big]

    It is also the normal traction (GPa, positive = repulsive) a thick film feels with
    its bottom face at the gap ``r``. Parameters as in :func:`body_force`.
    """
    x = r0 / np.asarray(r, dtype=float)
    return hamaker / (2.0 * np.pi * r0**3) * (x**9 / 45.0 - x**3 / 3.0)


def traction_star(r, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Moment density T*(r) of the inclined section (docs/theory.md §5, under S7).

    .. math::

        T^*(r) = \\frac{A_H}{2\\pi r_0^3}\\Big[\\tfrac1{40} (r_0/r)^8 - \\tfrac12 (r_0/r)^2\\Big]

    It satisfies r0 T* = r T − V, i.e. r0 T* is an antiderivative of r T', which is how
    it enters the line moment M_c. Parameters as in :func:`body_force`; GPa.
    """
    x = r0 / np.asarray(r, dtype=float)
    return hamaker / (2.0 * np.pi * r0**3) * (x**8 / 40.0 - x**2 / 2.0)


def traction_potential(r, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Potential V(r) with V' = T and V(∞) = 0 (S5).

    .. math::

        V(r) = \\frac{A_H}{2\\pi r_0^2}\\Big[-\\tfrac1{360} (r_0/r)^8 + \\tfrac16 (r_0/r)^2\\Big]

    −V(r1) is the adhesion energy per area of a thick film at the gap r1 (S6 without
    its upper face). Parameters as in :func:`body_force`; J/m² (GPa·nm).
    """
    x = r0 / np.asarray(r, dtype=float)
    return hamaker / (2.0 * np.pi * r0**2) * (-(x**8) / 360.0 + x**2 / 6.0)


def traction_derivative(r, order, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """The ``order``-th derivative of T (S4) with respect to r, exact.

    Uses d^n/dr^n r^(−p) = (−1)^n p (p+1) … (p+n−1) r^(−p−n) on each term of T.
    ``order = 0`` is T itself and ``order = 1`` is −B.

    Parameters
    ----------
    r : array_like
        Distance, nm.
    order : int
        Derivative order n ≥ 0.
    hamaker, r0 : float
        As in :func:`body_force`.

    Returns
    -------
    ndarray
        d^n T / dr^n in GPa/nm^n.
    """
    if order < 0:
        raise ValueError(f"order must be >= 0, got {order}")
    x = np.asarray(r, dtype=float)
    total = 0.0
    for c, p in _TRACTION_TERMS:
        rising = math.gamma(p + order) / math.gamma(p)
        total = total + c * (-1) ** order * rising * r0**p * x ** (-(p + order))
    return hamaker / (2.0 * np.pi * r0**3) * total
