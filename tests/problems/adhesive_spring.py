"""One-degree-of-freedom peeling: a particle held by a Lennard-Jones-like wall and pulled
away by a spring (kinematic control), until it is detached.

    V(q) = ε (q⁻⁸/8 − q⁻²/2),   V'(q) = ε (q⁻³ − q⁻⁹),   V''(q) = ε (9 q⁻¹⁰ − 3 q⁻⁴),
    Π(q; λ) = V(q) + ½ k (1 + λ − q)²,      q > 0 (the wall's domain).

At λ = 0 the particle sits at q = 1 (V' = 0). Along the path λ(q) = q − 1 + V'(q)/k the
pulling force P = k(1 + λ − q) = V'(q) peaks at the inflection V'' = 0, q = 3^(1/6), with
P = 2ε/(3√3); the path has limit points in λ where V''(q) = −k (roots of a closed-form
function, found to machine precision by brentq): the first is the snap-off point (the
particle jumps off), the second the end of the unstable branch. The peeling work up to
the snap-off point is Π(snap-off) − Π(0). Its stop condition "detached" holds once q > 5.
"""

import math

import numpy as np
import scipy.optimize

from peelcont.continuation import StopCondition
from tests.problems.base import DenseProblem, Expected


class AdhesiveSpring(DenseProblem):
    size = 1
    bandwidth = 0
    control_kind = "kinematic"
    q0 = np.ones(1)

    def __init__(self, eps=1.0, k=0.1):
        super().__init__()
        self.eps, self.k = eps, k

    def norm_weights(self):
        """Stated, not taken from the start (scales.py): q and λ are both lengths in one
        unit, and the closed-form checks of these tests were set in that metric (from the
        start alone, the stiff wall would make the λ scale 61 times the gap's)."""
        return np.ones(1)

    def force_scale(self):
        return 1.0

    def V(self, x):
        return self.eps * (x ** -8 / 8 - x ** -2 / 2)

    def dV(self, x):
        return self.eps * (x ** -3 - x ** -9)

    def d2V(self, x):
        return self.eps * (9 * x ** -10 - 3 * x ** -4)

    def energy(self, q, lam):
        return self.V(q[0]) + 0.5 * self.k * (1 + lam - q[0]) ** 2

    def gradient(self, q, lam):
        return np.array([self.dV(q[0]) - self.k * (1 + lam - q[0])])

    def hessian(self, q, lam):
        return np.array([[self.d2V(q[0]) + self.k]])

    def dR_dlam(self, q, lam):
        return np.array([-self.k])

    def reaction(self, q, lam):
        return float(self.k * (1 + lam - q[0]))

    def admissible(self, q, lam):
        return bool(np.all(np.isfinite(q)) and math.isfinite(lam) and q[0] > 0)

    def events(self):
        return [StopCondition("detached", lambda point: point.q[0] > 5.0)]

    # exact answers ----------------------------------------------------------------------
    lambda_max = math.inf

    def lam_of(self, x):
        return x - 1 + self.dV(x) / self.k

    def path_error(self, q, lam):
        return abs(lam - self.lam_of(q[0]))

    def folds(self):
        f = lambda x: self.d2V(x) + self.k  # noqa: E731
        x_star = 7.5 ** (1 / 6)  # where −V'' is largest
        a = scipy.optimize.brentq(f, 3 ** (1 / 6), x_star, xtol=1e-15, rtol=1e-15)
        b = scipy.optimize.brentq(f, x_star, 10.0, xtol=1e-15, rtol=1e-15)
        return a, b

    @property
    def expected(self):
        a, b = self.folds()
        xp = 3 ** (1 / 6)
        return (Expected("reaction-max", self.lam_of(xp), self.dV(xp)),
                Expected("fold", self.lam_of(a), self.dV(a)),
                Expected("fold", self.lam_of(b), self.dV(b)))

    @property
    def snap_off(self):
        e = self.expected[1]
        return Expected("snap-off", e.lam, e.reaction)

    def peeling_work_exact(self):
        a = self.folds()[0]
        lam = self.lam_of(a)
        return self.energy(np.array([a]), lam) - self.energy(self.q0, 0.0)
