"""Problems at the edges of what the engine must handle.

:class:`Barrier` — a dead load driving q towards the edge of its domain q < 1,
Π = −q − log(1 − q) − λq, path λ = q/(1 − q). A long step's predictor lands outside the
domain; the engine must cut the step, never evaluate there (the base class asserts it).

:class:`FoldStart` — the start is exactly at a fold: R = q² − λ (stored energy q³/3,
dead load λ), at (0, 0) K = 0 exactly. The first tangent must come from the null vector
of K; the path is λ = q² with q > 0 (the orientation rule makes the largest component of
the tangent positive), stable.
"""

import math

import numpy as np

from tests.problems.base import DenseProblem


class Barrier(DenseProblem):
    size = 1
    bandwidth = 0
    control_kind = "load"
    q0 = np.zeros(1)
    lambda_max = 50.0
    expected = ()
    snap_off = None

    def energy(self, q, lam):
        return -q[0] - math.log1p(-q[0])

    def gradient(self, q, lam):
        return np.array([q[0] / (1 - q[0]) - lam])

    def hessian(self, q, lam):
        return np.array([[1 / (1 - q[0]) ** 2]])

    def dR_dlam(self, q, lam):
        return np.array([-1.0])

    def reaction(self, q, lam):
        return float(q[0])

    def admissible(self, q, lam):
        return bool(np.all(np.isfinite(q)) and math.isfinite(lam) and q[0] < 1.0)

    def path_error(self, q, lam):
        return abs(q[0] - lam / (1 + lam))


class FoldStart(DenseProblem):
    size = 1
    bandwidth = 0
    control_kind = "load"
    q0 = np.zeros(1)
    lambda_max = 4.0
    expected = ()
    snap_off = None

    def energy(self, q, lam):
        return q[0] ** 3 / 3

    def gradient(self, q, lam):
        return np.array([q[0] ** 2 - lam])

    def hessian(self, q, lam):
        return np.array([[2 * q[0]]])

    def dR_dlam(self, q, lam):
        return np.array([-1.0])

    def reaction(self, q, lam):
        return float(q[0])

    def path_error(self, q, lam):
        return abs(lam - q[0] ** 2) + (0.0 if q[0] >= 0 else 1.0)
