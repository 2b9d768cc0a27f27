"""The two-bar (von Mises) truss: limit points in the load and, through a spring, in the
displacement (snap-back), all in closed form.

Two linear springs of stiffness k and rest length L0 = √(a² + h0²) join the supports
(∓a, 0) to the apex, which starts at (0, h0). Unknowns: the apex displacement (u, w), u
horizontal, w downward. With h = h0 − w and bar lengths ℓ₁,₂ = √((a ± u)² + h²),

    Π_int = ½ k (ℓ₁ − L0)² + ½ k (ℓ₂ − L0)².

On the symmetric path u = 0, ℓ = √(a² + h²) and the vertical force that holds the apex is

    F(w) = 2 k h (L0/ℓ − 1),      dF/dw = 2k (1 − L0 a²/ℓ³).

*Load control* (a dead load λ downward): λ = F(w); limit points in λ where ℓ³ = L0 a²,
h = ±h*, with λ = ±2k h*(L0/ℓ* − 1).

*Displacement control of a spring-connected point*: a spring k_s joins the apex to a point
moved down by λ, Π = Π_int + ½ k_s (λ − w)²; then λ = w + F(w)/k_s with limit points in λ
(snap-back) where dF/dw = −k_s, i.e. ℓ³ = L0 a² / (1 + k_s/(2k)), and the reaction
P = k_s (λ − w) = F(w) has its extrema at the load-control limit points ℓ³ = L0 a².

For a shallow truss (a = 1, h0 = 0.5) the horizontal stiffness stays positive: no
bifurcation. For a steep truss (h0 = 4) the symmetric path loses stability at a simple
(pitchfork) branch point before the limit point, where K_uu = 2k[a²/ℓ² − (L0 − ℓ)h²/ℓ³]
vanishes: (L0 − ℓ) h² = a² ℓ (solved for h to machine precision by brentq).
"""

import math

import numpy as np
import scipy.optimize

from tests.problems.base import DenseProblem, Expected


def _bar(d, L0, k):
    """Energy, gradient and Hessian of a spring with end-to-end vector d."""
    ell = math.hypot(d[0], d[1])
    e = 0.5 * k * (ell - L0) ** 2
    g = k * (ell - L0) / ell * d
    nn = np.outer(d, d) / ell ** 2
    H = k * (nn + (ell - L0) / ell * (np.eye(2) - nn))
    return e, g, H


class _Truss(DenseProblem):
    size = 2
    bandwidth = 1
    q0 = np.zeros(2)

    def __init__(self, a=1.0, h0=0.5, k=1.0):
        super().__init__()
        self.a, self.h0, self.k = a, h0, k
        self.L0 = math.hypot(a, h0)
        self._J = np.diag([1.0, -1.0])  # apex position (u, h0 - w) per (u, w)

    def _bars(self, q):
        u, w = q
        h = self.h0 - w
        b1 = _bar(np.array([self.a + u, h]), self.L0, self.k)
        b2 = _bar(np.array([u - self.a, h]), self.L0, self.k)
        J = self._J
        return (b1[0] + b2[0], J @ (b1[1] + b2[1]), J @ (b1[2] + b2[2]) @ J)

    # exact symmetric path
    def force(self, w):
        h = self.h0 - w
        ell = math.hypot(self.a, h)
        return 2 * self.k * h * (self.L0 / ell - 1)

    def h_at(self, ell_cubed):
        return math.sqrt(ell_cubed ** (2 / 3) - self.a ** 2)

    def pitchfork_h(self):
        a, L0 = self.a, self.L0

        def f(h):
            ell = math.hypot(a, h)
            return (L0 - ell) * h * h - a * a * ell
        return scipy.optimize.brentq(f, 0.5 * (self.h0 + self.h_at(L0 * a * a)), self.h0 * (1 - 1e-9),
                                     xtol=1e-15, rtol=1e-15)


class VonMisesLoad(_Truss):
    """Dead load λ downward on the apex; reaction = w."""

    control_kind = "load"

    def energy(self, q, lam):
        return self._bars(q)[0]

    def gradient(self, q, lam):
        return self._bars(q)[1] - lam * np.array([0.0, 1.0])

    def hessian(self, q, lam):
        return self._bars(q)[2]

    def dR_dlam(self, q, lam):
        return np.array([0.0, -1.0])

    def reaction(self, q, lam):
        return float(q[1])

    def path_error(self, q, lam):
        return max(abs(q[0]), abs(lam - self.force(q[1])))

    @property
    def expected(self):
        hs = self.h_at(self.L0 * self.a ** 2)
        return (Expected("fold", self.force(self.h0 - hs), self.h0 - hs),
                Expected("fold", self.force(self.h0 + hs), self.h0 + hs))

    @property
    def snap_off(self):
        e = self.expected[0]
        return Expected("snap-off", e.lam, e.reaction)

    @property
    def lambda_max(self):
        return 2 * self.expected[0].lam


class VonMisesSpring(_Truss):
    """A spring k_s from the apex to a point moved down by λ (kinematic control)."""

    control_kind = "kinematic"

    def __init__(self, a=1.0, h0=0.5, k=1.0, ks=0.1):
        super().__init__(a, h0, k)
        self.ks = ks

    def energy(self, q, lam):
        return self._bars(q)[0] + 0.5 * self.ks * (lam - q[1]) ** 2

    def gradient(self, q, lam):
        return self._bars(q)[1] + np.array([0.0, self.ks * (q[1] - lam)])

    def hessian(self, q, lam):
        return self._bars(q)[2] + np.diag([0.0, self.ks])

    def dR_dlam(self, q, lam):
        return np.array([0.0, -self.ks])

    def reaction(self, q, lam):
        return float(self.ks * (lam - q[1]))

    def path_error(self, q, lam):
        w = q[1]
        return max(abs(q[0]), abs(lam - (w + self.force(w) / self.ks)))

    def _at_h(self, h):
        w = self.h0 - h
        return w + self.force(w) / self.ks, self.force(w)

    @property
    def expected(self):
        hf = self.h_at(self.L0 * self.a ** 2 / (1 + self.ks / (2 * self.k)))
        hr = self.h_at(self.L0 * self.a ** 2)
        pts = [("reaction-max", hr), ("fold", hf), ("fold", -hf), ("reaction-min", -hr)]
        return tuple(Expected(kind, *self._at_h(h)) for kind, h in pts)

    @property
    def snap_off(self):
        e = self.expected[1]
        return Expected("snap-off", e.lam, e.reaction)

    @property
    def lambda_max(self):
        return self._at_h(-0.45)[0]

    def exact_energy_at_h(self, h):
        w = self.h0 - h
        ell = math.hypot(self.a, h)
        return self.k * (ell - self.L0) ** 2 + self.force(w) ** 2 / (2 * self.ks)


class SteepVonMisesLoad(VonMisesLoad):
    """A steep truss (h0 = 4): a pitchfork on the symmetric path before the limit point."""

    def __init__(self):
        super().__init__(a=1.0, h0=4.0, k=1.0)

    @property
    def expected(self):
        h = self.pitchfork_h()
        return (Expected("branch-point", self.force(self.h0 - h), self.h0 - h),)

    @property
    def snap_off(self):
        e = self.expected[0]
        return Expected("snap-off", e.lam, e.reaction)

    @property
    def lambda_max(self):
        return 0.5 * (self.expected[0].lam + self.force(self.h0 - self.h_at(self.L0)))
