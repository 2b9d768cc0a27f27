"""A symmetric two-degree-of-freedom problem with a simple (pitchfork) branch point.

    Π(q; λ) = ½ c (q₂ − λ)² + ½ q₂² + ½ q₁² (1 − q₂) + ¼ q₁⁴      (kinematic control λ)

On the primary branch q₁ = 0 (exactly, by symmetry q₁ → −q₁), q₂ = cλ/(1 + c) and the
reaction P = ∂Π/∂λ = c(λ − q₂) = cλ/(1 + c). K_qq = diag(1 − q₂, 1 + c) there, so the
branch loses stability at the branch point q₂ = 1, λ = (1 + c)/c, P = 1, where the
secondary branch q₁² = q₂ − 1 bifurcates; dλ/ds ≠ 0 there (not a fold). The crossing
eigenvalue is 1 − q₂.
"""

import numpy as np

from tests.problems.base import DenseProblem, Expected


class Pitchfork(DenseProblem):
    size = 2
    bandwidth = 1
    control_kind = "kinematic"
    q0 = np.zeros(2)

    def __init__(self, c=1.0):
        super().__init__()
        self.c = c

    def energy(self, q, lam):
        q1, q2 = q
        return (0.5 * self.c * (q2 - lam) ** 2 + 0.5 * q2 ** 2 + 0.5 * q1 ** 2 * (1 - q2)
                + 0.25 * q1 ** 4)

    def gradient(self, q, lam):
        q1, q2 = q
        return np.array([q1 * (1 - q2) + q1 ** 3,
                         self.c * (q2 - lam) + q2 - 0.5 * q1 ** 2])

    def hessian(self, q, lam):
        q1, q2 = q
        return np.array([[1 - q2 + 3 * q1 ** 2, -q1], [-q1, self.c + 1]])

    def dR_dlam(self, q, lam):
        return np.array([0.0, -self.c])

    def reaction(self, q, lam):
        return float(self.c * (lam - q[1]))

    def path_error(self, q, lam):
        return max(abs(q[0]), abs(q[1] - self.c * lam / (1 + self.c)))

    @property
    def expected(self):
        return (Expected("branch-point", (1 + self.c) / self.c, 1.0, 0.0),)

    @property
    def snap_off(self):
        return Expected("snap-off", (1 + self.c) / self.c, 1.0)

    @property
    def lambda_max(self):
        return 2 * (1 + self.c) / self.c
