"""A flat film resting on the substrate: gap, work of adhesion, maximum tension (theory §6).

The thick-film values are closed forms of the Lennard-Jones laws (S4, S5): the gap is the
zero of T, the work of adhesion is −W of (S6) at θ = 0 without the upper face, i.e.
V(r_eq), and the maximum tension is the minimum of T. For a finite thickness h the upper
face pulls too; the film then rests where the net traction vanishes,
T(r1) − T(r1 + h) = 0, a root bracketed in [r_eq, r_T] (r_T the minimum of T), since
T(r1 + h) < 0 pushes the root to T(r1) < 0.
"""

from __future__ import annotations

import math

from scipy.optimize import brentq

from peelcont.analytic.defaults import HAMAKER, LJ_DISTANCE
from peelcont.analytic.lennard_jones import traction, traction_potential


def equilibrium_gap(r0=LJ_DISTANCE):
    """Thick-film equilibrium gap r_eq = 15^(−1/6) r0, the zero of T (S4); nm."""
    return 15.0 ** (-1.0 / 6.0) * r0


def work_of_adhesion(hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Thick-film work of adhesion w∞ = V(r_eq) = 15^(1/3) A_H / (16π r0²) (S5); J/m²."""
    return 15.0 ** (1.0 / 3.0) * hamaker / (16.0 * math.pi * r0**2)


def max_tension(hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Maximum tension T_min = T(5^(−1/6) r0) = −√5 A_H / (9π r0³) (S4); GPa, negative."""
    return -math.sqrt(5.0) * hamaker / (9.0 * math.pi * r0**3)


def max_tension_gap(r0=LJ_DISTANCE):
    """Gap at which T (S4) is minimal, 5^(−1/6) r0 (the zero of B, S3); nm."""
    return 5.0 ** (-1.0 / 6.0) * r0


def equilibrium_gap_finite_h(h, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Equilibrium gap of a film of thickness ``h``: root of T(r1) − T(r1 + h) = 0.

    This is dW/dr1 = 0 for W = V(r1 + h) − V(r1) ((S6) at θ = 0). The root lies in
    [r_eq, 5^(−1/6) r0] (module docstring); ``brentq`` finds it to 1e-15, absolute (nm)
    and relative.

    Parameters
    ----------
    h : float
        Film thickness, nm (> 0).
    hamaker, r0 : float
        Lennard-Jones parameters, GPa·nm³ and nm.

    Returns
    -------
    float
        The gap r1 in nm; it tends to r_eq as h → ∞ and to 5^(−1/6) r0 as h → 0.
    """
    if not h > 0:
        raise ValueError(f"thickness h must be > 0, got {h}")

    def net_traction(r1):
        return traction(r1, hamaker, r0) - traction(r1 + h, hamaker, r0)

    lo, hi = equilibrium_gap(r0), max_tension_gap(r0)
    if net_traction(lo) <= 0.0:  # upper face out of double-precision reach
        return lo
    return float(brentq(net_traction, lo, hi, xtol=1e-15, rtol=1e-15))


def work_of_adhesion_finite_h(h, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Work of adhesion of a film of thickness ``h``: −W of (S6) at θ = 0 at its gap.

    w_h = V(r1) − V(r1 + h) with r1 from :func:`equilibrium_gap_finite_h`; J/m².
    It is below w∞ and tends to it as h → ∞.
    """
    r1 = equilibrium_gap_finite_h(h, hamaker, r0)
    return float(traction_potential(r1, hamaker, r0) - traction_potential(r1 + h, hamaker, r0))


def limit_work(adhesive_length, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Adhesion energy of the whole adhesive length, w∞ L_c (docs/theory.md §6); nJ/m.

    The energy released when the thick-film strip detaches completely from
    X ∈ [0, L_c]; the reference scale for the peeling work of docs/theory.md §8.
    """
    return work_of_adhesion(hamaker, r0) * adhesive_length
