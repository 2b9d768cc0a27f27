"""One degree of freedom under a dead load: a cubic snap-through with closed-form limit
points.

    Π(q; λ) = q⁴/4 − q³ + q² − λ q,      R = q³ − 3q² + 2q − λ,      K = 3q² − 6q + 2.

The path is λ(q) = q³ − 3q² + 2q (q increasing along it); K = dλ/dq, so the limit points
in λ are at q = 1 ∓ 1/√3 with λ = ±2/(3√3): a maximum (the snap-off point under load
control) and a minimum. Stable iff q < 1 − 1/√3 or q > 1 + 1/√3. The reaction is q (the
displacement along the load), monotone along the path: no reaction extremum.
"""

import math

import numpy as np

from tests.problems.base import DenseProblem, Expected

Q1 = 1 - 1 / math.sqrt(3)
Q2 = 1 + 1 / math.sqrt(3)
LAM1 = 2 / (3 * math.sqrt(3))


class SnapThrough1D(DenseProblem):
    size = 1
    bandwidth = 0
    control_kind = "load"
    q0 = np.zeros(1)

    def energy(self, q, lam):
        x = q[0]
        return x ** 4 / 4 - x ** 3 + x ** 2  # stored energy (the load's potential excluded)

    def gradient(self, q, lam):
        x = q[0]
        return np.array([x ** 3 - 3 * x ** 2 + 2 * x - lam])

    def hessian(self, q, lam):
        x = q[0]
        return np.array([[3 * x ** 2 - 6 * x + 2]])

    def dR_dlam(self, q, lam):
        return np.array([-1.0])

    def reaction(self, q, lam):
        return float(q[0])

    # exact answers ----------------------------------------------------------------------
    lambda_max = 1.0

    @staticmethod
    def path_error(q, lam):
        x = q[0]
        return abs(lam - (x ** 3 - 3 * x ** 2 + 2 * x))

    expected = (Expected("fold", LAM1, Q1), Expected("fold", -LAM1, Q2))
    snap_off = Expected("snap-off", LAM1, Q1)

    @staticmethod
    def exact_energy(q):
        return q ** 4 / 4 - q ** 3 + q ** 2
