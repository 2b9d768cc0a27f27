"""Free rigid strip, lift and rotation both free: P∞,free (docs/theory.md §6, S8b).

A rigid strip pulled up at its right end X = L cannot hinge at x = 0: with nothing
holding it there, its left corner presses slightly into the Lennard-Jones wall. With
the bottom face at r1(x) = r_eq + v + α x (small angles, thick film, so the line force
is T(r1)), the load point rises by u = v + α L, and the strip is in equilibrium when
the adhesion has no moment about the load point and balances the pull:

.. math:: \\int_0^{L_c} T(r_1(x))\\,(L - x)\\,dx = 0, \\qquad
          P = -\\int_0^{L_c} T(r_1(x))\\,dx .                           \\tag{S8b}

For each α > 0 the moment condition g(v) = 0 has its root at v < 0: g < 0 at v = 0
(the whole face is attracted, T < 0 beyond r_eq) and g → +∞ as the corner approaches
the substrate, v → −r_eq. The branch from u = 0 is followed in α on a log-spaced scan
(α L_c / r0 ∈ [1e-4, 1e2]); each root is bracketed by stepping down from the previous
v in doubling steps from 1e-6 r0, so the bracket is at most twice as far from v as the
nearest root below it (the one continuous with the branch), and polished with
``brentq``. The peak of P is refined by a bounded optimiser in log α
between the scan neighbours of the largest P. This is the limit the beam tends to as
E → ∞ (docs/theory.md §8), not P∞,2 of (S8), which assumes a hinge (v = 0).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from peelcont.analytic.defaults import HAMAKER, LJ_DISTANCE
from peelcont.analytic.flat_film import equilibrium_gap
from peelcont.analytic.gap_quadrature import gap_quadrature
from peelcont.analytic.lennard_jones import traction

logger = logging.getLogger(__name__)

#: Log-spaced scan of α L_c / r0 along which the branch is followed.
_SCAN = np.logspace(-4.0, 2.0, 61)

#: Tolerance of the peak refinement in log α (relative in α).
_LOG_ALPHA_TOL = 1e-9

#: First downward step of the root bracket, in units of r0.
_FIRST_STEP = 1e-6


@dataclass(frozen=True)
class FreeStripState:
    """One equilibrium of the free rigid strip (S8b)."""

    force: float
    """Pull P at the load point, N/m."""
    u: float
    """Lift of the load point, u = v + α L, nm."""
    v: float
    """Lift of the bottom-left corner, nm (negative: pressed into the wall)."""
    angle: float
    """Rotation α, rad."""


class _FreeStrip:
    """The two integrals of (S8b) for one strip, as functions of (v, α)."""

    def __init__(self, length, adhesive_length, hamaker, r0):
        self.length = length
        self.adhesive_length = adhesive_length
        self.hamaker = hamaker
        self.r0 = r0
        self.gap = equilibrium_gap(r0)

    def _traction(self, v, alpha):
        x, weights = gap_quadrature(self.adhesive_length, self.gap + v, alpha)
        return x, weights, traction(self.gap + v + alpha * x, self.hamaker, self.r0)

    def moment(self, v, alpha):
        """∫ T (L − x) dx, the moment about the load point (zero at equilibrium)."""
        x, weights, t = self._traction(v, alpha)
        return float(np.dot(weights, t * (self.length - x)))

    def force(self, v, alpha):
        """P = −∫ T dx."""
        _, weights, t = self._traction(v, alpha)
        return float(-np.dot(weights, t))

    def solve_v(self, alpha, v_above):
        """Root v of the moment condition just below ``v_above`` (module docstring)."""
        floor = -self.gap
        hi = v_above
        step = _FIRST_STEP * self.r0
        while self.moment(hi, alpha) >= 0.0:  # the root moved up: step up to pass it
            hi += step
            step *= 2.0
        lo, step = hi, _FIRST_STEP * self.r0
        while True:
            lo = hi - step if hi - step > floor else 0.5 * (lo + floor)
            if self.moment(lo, alpha) > 0.0:
                break
            step *= 2.0
        return brentq(self.moment, lo, hi, args=(alpha,), xtol=1e-15, rtol=1e-14)

    def state(self, alpha, v_above):
        v = self.solve_v(alpha, v_above)
        return FreeStripState(force=self.force(v, alpha), u=v + alpha * self.length,
                              v=v, angle=alpha)


def free_strip_branch(*, length, adhesive_length, hamaker=HAMAKER, r0=LJ_DISTANCE,
                      alphas=None):
    """Equilibria of the free rigid strip (S8b) along the branch from u = 0.

    Parameters
    ----------
    length, adhesive_length : float
        L (load point at x = L) and L_c, nm.
    hamaker, r0 : float
        Lennard-Jones parameters, GPa·nm³ and nm.
    alphas : array_like, optional
        Increasing angles (rad, > 0) at which to solve; default the module's scan.

    Returns
    -------
    list of FreeStripState
        One state per angle, each solved from the previous one.
    """
    strip = _FreeStrip(length, adhesive_length, hamaker, r0)
    alphas = _SCAN * r0 / adhesive_length if alphas is None else np.asarray(alphas, float)
    if np.any(alphas <= 0) or np.any(np.diff(alphas) <= 0):
        raise ValueError("alphas must be positive and increasing")
    states, v = [], 0.0
    for alpha in alphas:
        state = strip.state(float(alpha), v)
        states.append(state)
        v = state.v
    return states


def rigid_free_strip(*, length, adhesive_length, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """P∞,free: the peak force along the free rigid strip's branch (S8b).

    Parameters
    ----------
    length, adhesive_length : float
        L and L_c, nm.
    hamaker, r0 : float
        Lennard-Jones parameters, GPa·nm³ and nm.

    Returns
    -------
    FreeStripState
        The state at the peak: 5.529 N/m at u ≈ 0.133 nm, v ≈ −0.028 nm for the
        reference strip.

    Raises
    ------
    RuntimeError
        If the peak is not inside the scan.
    """
    strip = _FreeStrip(length, adhesive_length, hamaker, r0)
    states = free_strip_branch(length=length, adhesive_length=adhesive_length,
                               hamaker=hamaker, r0=r0)
    k = int(np.argmax([s.force for s in states]))
    if not 0 < k < len(states) - 1:
        raise RuntimeError(f"peak of P (S8b) at the end of the scan, alpha={states[k].angle}")
    below = states[k - 1]

    def negative_force(log_alpha):
        return -strip.state(math.exp(log_alpha), below.v).force

    res = minimize_scalar(negative_force,
                          bounds=(math.log(below.angle), math.log(states[k + 1].angle)),
                          method="bounded", options={"xatol": _LOG_ALPHA_TOL})
    peak = strip.state(math.exp(res.x), below.v)
    logger.debug("P_inf,free: scan max %.6g at alpha %.4g, refined %.8g at u %.6g",
                 states[k].force, states[k].angle, peak.force, peak.u)
    return peak
