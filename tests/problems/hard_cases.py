"""Hard cases with closed-form folds: fold pairs closer than a step, and rescaled units.

:class:`CloseFoldCubic`: a dead load λ on one unknown in a double well,

    Π = x⁴/4 − μ x²/2 − λ x,    R = x³ − μ x − λ,    K = 3x² − μ,

traced from x = −1 (λ = μ − 1) to x = 1 by load control (the reaction is the
displacement x along the load). The path is λ(x) = x³ − μx; its two folds are at
x = ∓√(μ/3) with λ = ±(2/3)μ√(μ/3): a maximum then a minimum of λ, |Δx| = 2√(μ/3)
apart, closer than any reasonable step once μ is small. K < 0 between them (the branch
loses stability at the first, regains it at the second).

:class:`SineLoad`: x + a sin(bx) = λ, Π = x²/2 − (a/b) cos(bx) − λx under load
control. Folds where cos(bx) = −1/(ab); each pair around bx = π(2m + 1) is
2(π − arccos(−1/(ab)))/b apart, 0.028/b at ab = 1.0001.

:class:`Scaled`: any of these in other units, y = s x, ℓ = r λ (energy unchanged):
R' = R/s, K' = K/s², ∂R'/∂ℓ = ∂R/∂λ/(s r), reaction' = reaction/r. The branch is the
same curve; its folds are at y = s x*, ℓ = r λ*.
"""

import math

import numpy as np

from tests.problems.base import DenseProblem, Expected


class _LoadOnX(DenseProblem):
    """A dead load λ on one unknown x whose path is λ = ``_lam(x)``: the reaction is
    x itself (the displacement along the load)."""

    size = 1
    bandwidth = 0
    control_kind = "load"

    def dR_dlam(self, q, lam):
        return np.array([-1.0])

    def reaction(self, q, lam):
        return float(q[0])

    def reaction_gradient(self, q, lam):
        return np.array([1.0]), 0.0

    def path_error(self, q, lam):
        return abs(lam - self._lam(q[0]))


class CloseFoldCubic(_LoadOnX):
    def __init__(self, mu=1e-4, x0=-1.0, x_end=1.0):
        super().__init__()
        self.mu = float(mu)
        self.q0 = np.array([float(x0)])
        self.lam0 = x0 ** 3 - self.mu * x0
        self.x_end = float(x_end)
        self.lambda_max = x_end ** 3 - self.mu * x_end

    def energy(self, q, lam):
        """The stored energy (the load's potential −λx is not stored: under load
        control the work ∫ λ dx equals its change)."""
        x = q[0]
        return 0.25 * x ** 4 - 0.5 * self.mu * x * x

    def gradient(self, q, lam):
        x = q[0]
        return np.array([x ** 3 - self.mu * x - lam])

    def hessian(self, q, lam):
        return np.array([[3.0 * q[0] ** 2 - self.mu]])

    def _lam(self, x):
        return x ** 3 - self.mu * x

    @property
    def fold_x(self):
        r = math.sqrt(self.mu / 3.0)
        return (-r, r)

    @property
    def expected(self):
        return tuple(Expected("fold", x ** 3 - self.mu * x, x, 3 * x * x - self.mu)
                     for x in self.fold_x)


class SineLoad(_LoadOnX):
    """x + a sin(bx) = λ, load control from x = x0 to x = x_end: with c = ab,
    R = x + a sin(bx) − λ, K = 1 + c cos(bx), folds at bx = ±arccos(−1/c) + 2πm for
    c > 1 (the pairs around bx = π(2m + 1) are 2(π − arccos(−1/c))/b apart). ``a`` is
    the product c = ab, so that b changes only the branch's length scale."""

    def __init__(self, a=1.01, x_end=12 * math.pi + 1.0, x0=0.5, b=1.0):
        super().__init__()
        self.c, self.b = float(a), float(b)
        self.a = self.c / self.b
        self.q0 = np.array([float(x0) / self.b])
        self.lam0 = self._lam(self.q0[0])
        self.x_end = float(x_end) / self.b
        self.lambda_max = self._lam(self.x_end)

    def _lam(self, x):
        return x + self.a * math.sin(self.b * x)

    def energy(self, q, lam):
        """The stored energy (without the load's potential, as above)."""
        x = q[0]
        return 0.5 * x * x - self.a / self.b * math.cos(self.b * x)

    def gradient(self, q, lam):
        return np.array([self._lam(q[0]) - lam])

    def hessian(self, q, lam):
        return np.array([[1.0 + self.c * math.cos(self.b * q[0])]])


    def lam_of(self, x):
        return self._lam(x)

    @property
    def fold_x(self):
        if self.c <= 1.0:
            return ()
        f = math.acos(-1.0 / self.c)
        xs = []
        for m in range(50):
            xs += [(f + 2 * math.pi * m) / self.b, (2 * math.pi * (m + 1) - f) / self.b]
        return tuple(x for x in xs if self.q0[0] < x < self.x_end)

    @property
    def expected(self):
        return tuple(Expected("fold", self._lam(x), x, 0.0) for x in self.fold_x)


class Scaled(DenseProblem):
    """``inner`` in other units: y = s q, ℓ = r λ (see the module docstring)."""

    def __init__(self, inner, s=1.0, r=1.0):
        super().__init__()
        self.inner, self.s, self.r = inner, float(s), float(r)
        self.size, self.bandwidth = inner.size, inner.bandwidth
        self.control_kind = inner.control_kind
        self.q0 = self.s * np.asarray(inner.q0, float)
        self.lam0 = self.r * inner.lam0
        self.lambda_max = self.r * inner.lambda_max

    def _x(self, q, lam):
        return np.asarray(q, float) / self.s, lam / self.r

    def energy(self, q, lam):
        return self.inner.energy(*self._x(q, lam))

    def gradient(self, q, lam):
        return self.inner.gradient(*self._x(q, lam)) / self.s

    def hessian(self, q, lam):
        return self.inner.hessian(*self._x(q, lam)) / self.s ** 2

    def dR_dlam(self, q, lam):
        return np.asarray(self.inner.dR_dlam(*self._x(q, lam)), float) / (self.s * self.r)

    def reaction(self, q, lam):
        return self.inner.reaction(*self._x(q, lam)) / self.r

    def reaction_gradient(self, q, lam):
        g = self.inner.reaction_gradient(*self._x(q, lam))
        return None if g is None else (np.asarray(g[0]) / (self.r * self.s),
                                       g[1] / self.r ** 2)

    def path_error(self, q, lam):
        return self.inner.path_error(*self._x(q, lam)) * self.r

    @property
    def expected(self):
        return tuple(Expected(e.kind, self.r * e.lam, e.reaction / self.r,
                              e.eigenvalue / self.s ** 2) for e in self.inner.expected)
