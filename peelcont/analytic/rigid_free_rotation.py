"""Rigid strip hinged at its bottom-left corner, free to rotate: P∞,2 (theory §6, S8).

The strip rotates rigidly by α about the corner x = 0, which stays at the gap r_eq,
while its right end is pulled up. The moment balance about the corner gives

.. math:: P(\\alpha) = -\\frac{1}{L^*}\\int_0^{L_c\\cos\\alpha} (x_c T_c + M_c)\\,dx,
          \\quad L^* = L\\cos\\alpha - \\tfrac h2 \\sin\\alpha,\\quad
          x_c = x - \\tfrac h2 \\sin\\alpha,                              \\tag{S8}

with r1 = r_eq + x tan α, r_M = r1 + (h/2) cos α, r2 = r1 + h cos α and T_c, M_c of
§5 (:mod:`peelcont.analytic.section_adhesion`). P∞,2 is the maximum of P over α.

(S8) is the small-angle form of P = (dΠ_c/dα) / (du/dα) with Π_c of (S7): the exact
derivative carries 1/cos α from dX = dx / cos α and another on T_c (the line force is
T_c / cos α). Together they change P by a relative α² + O(α⁴), 2.6e-7 at the maximum
(α ≈ 5.1e-4 rad), so (S8) is implemented as written.

The peak is sharp on a linear scale of α and sits far below 1 (about 0.3 r_eq / L_c),
so it is bracketed by a log-spaced scan over α L_c / r0 ∈ [1e-4, 1e2] and refined by a
bounded scalar optimiser in log α. The scan stops at 1 rad, beyond any small angle, and
before the lever L* vanishes (tan α = 2L/h, short thick strips).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

from peelcont.analytic.defaults import HAMAKER, LJ_DISTANCE
from peelcont.analytic.flat_film import equilibrium_gap
from peelcont.analytic.gap_quadrature import gap_quadrature
from peelcont.analytic.section_adhesion import section_adhesion

logger = logging.getLogger(__name__)

#: Log-spaced scan of α L_c / r0 that brackets the maximum.
_SCAN = np.logspace(-4.0, 2.0, 61)

#: Largest angle scanned, rad.
_MAX_ANGLE = 1.0

#: Tolerance of the refinement in log α (relative in α).
_LOG_ALPHA_TOL = 1e-9


@dataclass(frozen=True)
class RigidFreeRotation:
    """Maximum of (S8): the force P∞,2 (N/m) and the angle at which it occurs (rad)."""

    force: float
    angle: float


def free_rotation_force(alpha, *, length, height, adhesive_length,
                        hamaker=HAMAKER, r0=LJ_DISTANCE):
    """Force P(α) of the hinged rigid strip (S8), N/m.

    Parameters
    ----------
    alpha : float
        Rotation of the strip about its bottom-left corner, rad, 0 < α < π/2.
    length, height, adhesive_length : float
        L (load point at x = L), h and L_c, nm.
    hamaker, r0 : float
        Lennard-Jones parameters, GPa·nm³ and nm.

    Returns
    -------
    float
        P(α) in N/m (positive = pulling away from the substrate).
    """
    c, s = math.cos(alpha), math.sin(alpha)
    lever = length * c - 0.5 * height * s
    if not (0.0 < alpha < math.pi / 2 and lever > 0.0):
        raise ValueError(f"need 0 < alpha < pi/2 and L* = L cos(alpha) - (h/2) sin(alpha) > 0;"
                         f" got alpha={alpha}, L*={lever}")
    gap = equilibrium_gap(r0)
    x, weights = gap_quadrature(adhesive_length * c, gap, math.tan(alpha))
    r1 = gap + x * math.tan(alpha)
    force, moment = section_adhesion(r1 + 0.5 * height * c, alpha, height, hamaker, r0)[1:]
    t_c = force * c
    return float(-np.dot(weights, (x - 0.5 * height * s) * t_c + moment) / lever)


def rigid_free_rotation(*, length, height, adhesive_length, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """P∞,2: the maximum over α of the hinged rigid strip's force (S8).

    Parameters
    ----------
    length, height, adhesive_length : float
        L, h and L_c, nm.
    hamaker, r0 : float
        Lennard-Jones parameters, GPa·nm³ and nm.

    Returns
    -------
    RigidFreeRotation
        The maximum force (N/m) and its angle (rad); 6.5062 N/m at α ≈ 5.12e-4 rad for
        the reference strip.

    Raises
    ------
    RuntimeError
        If the maximum is not inside the scan (module docstring).
    """
    geometry = dict(length=length, height=height, adhesive_length=adhesive_length,
                    hamaker=hamaker, r0=r0)
    alphas = _SCAN * r0 / adhesive_length
    alphas = alphas[alphas < min(_MAX_ANGLE, 0.99 * math.atan(2.0 * length / height))]
    if len(alphas) < 3:  # a strip much thicker than long: L* vanishes before the scan starts
        raise RuntimeError(f"no angle of the scan below atan(2 L / h) = "
                           f"{math.atan(2.0 * length / height):.3g} rad")
    forces = np.array([free_rotation_force(a, **geometry) for a in alphas])
    k = int(np.argmax(forces))
    if not 0 < k < len(alphas) - 1:
        raise RuntimeError(f"maximum of P(alpha) (S8) at the end of the scan, alpha={alphas[k]}")
    res = minimize_scalar(lambda t: -free_rotation_force(math.exp(t), **geometry),
                          bounds=(math.log(alphas[k - 1]), math.log(alphas[k + 1])),
                          method="bounded", options={"xatol": _LOG_ALPHA_TOL})
    logger.debug("P_inf,2: scan max %.6g at %.4g, refined %.8g at %.6g (%d evaluations)",
                 forces[k], alphas[k], -res.fun, math.exp(res.x), res.nfev)
    return RigidFreeRotation(force=float(-res.fun), angle=float(math.exp(res.x)))
