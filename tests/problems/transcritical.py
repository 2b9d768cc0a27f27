"""A two-degree-of-freedom problem with a transcritical branch point.

    Π(q; λ) = ½ λ q₁² − ⅓ q₁³ + ½ (q₂ − q₁)²

R = (λ q₁ − q₁² − (q₂ − q₁), q₂ − q₁): the trivial branch q = 0 and the branch
q₁ = q₂ = λ cross transversally at the branch point q = 0, λ = 0, where
K = [[λ − 2q₁ + 1, −1], [−1, 1]] (det K = λ − 2q₁) is singular and R_λ = (q₁, 0) = 0.
The reaction is P = ∂Π/∂λ = q₁²/2. Started at λ = −1 on the trivial branch.
"""

import numpy as np

from tests.problems.base import DenseProblem, Expected


class Transcritical(DenseProblem):
    size = 2
    bandwidth = 1
    control_kind = "kinematic"
    q0 = np.zeros(2)
    lam0 = -1.0

    def energy(self, q, lam):
        q1, q2 = q
        return 0.5 * lam * q1**2 - q1**3 / 3 + 0.5 * (q2 - q1) ** 2

    def gradient(self, q, lam):
        q1, q2 = q
        return np.array([lam * q1 - q1**2 - (q2 - q1), q2 - q1])

    def hessian(self, q, lam):
        q1, _ = q
        return np.array([[lam - 2 * q1 + 1, -1.0], [-1.0, 1.0]])

    def dR_dlam(self, q, lam):
        return np.array([q[0], 0.0])

    def reaction(self, q, lam):
        return 0.5 * float(q[0]) ** 2

    def reaction_gradient(self, q, lam):
        return np.array([q[0], 0.0]), 0.0

    def path_error(self, q, lam):
        return float(np.max(np.abs(q)))

    @property
    def expected(self):
        return (Expected("branch-point", 0.0, 0.0),)

    @property
    def lambda_max(self):
        return 1.0
