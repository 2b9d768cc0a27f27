"""A path with several folds and reaction extrema, and its near-singular cousin.

A unit of 'lattice peeling': a degree of freedom q in a periodic potential, pulled by a
spring k from the control point λ (kinematic control),

    Π(q; λ) = α (1 − cos q) + ½ k (λ − q)²,   R = α sin q − k (λ − q),   K = k + α cos q.

The path is λ(q) = q + (α/k) sin q with q increasing; the reaction is P = k(λ − q) =
α sin q. For α > k there are folds in λ at cos q = −k/α (q = ±arccos(−k/α) + 2πm, λ
maxima then minima), the branch losing stability at the first (snap-off) and regaining it
at the second, over and over; the reaction has maxima at q = π/2 + 2πm and minima at
q = 3π/2 + 2πm. For α < k there is no fold, but K = k + α cos q has positive minima
k − α at q = π + 2πm: near-singular points with that exact eigenvalue.

:class:`Embedded` adds m auxiliary unknowns z_j in a chain,
Π_aux = ½ Σ c (z_j − φ(z_{j−1}))² with z_0 = q and φ(x) = 0.5 sin x + 0.3 x, which is
zero and minimal on z_j = φ(z_{j−1}): the path in (q, λ), the folds, the reaction
and the inertia are those of the one-DOF problem, while K_qq becomes an (m+1)×(m+1)
tridiagonal matrix (half-bandwidth 1) that exercises the banded machinery.
"""

import math

import numpy as np

from tests.problems.base import DenseProblem, Expected


class MultiFold(DenseProblem):
    size = 1
    bandwidth = 0
    control_kind = "kinematic"
    q0 = np.zeros(1)

    def __init__(self, alpha=2.0, k=1.0, lambda_max=13.0):
        super().__init__()
        self.alpha, self.k, self.lambda_max = alpha, k, lambda_max

    def energy(self, q, lam):
        return self.alpha * (1 - math.cos(q[0])) + 0.5 * self.k * (lam - q[0]) ** 2

    def gradient(self, q, lam):
        return np.array([self.alpha * math.sin(q[0]) - self.k * (lam - q[0])])

    def hessian(self, q, lam):
        return np.array([[self.k + self.alpha * math.cos(q[0])]])

    def dR_dlam(self, q, lam):
        return np.array([-self.k])

    def reaction(self, q, lam):
        return float(self.k * (lam - q[0]))

    def reaction_gradient(self, q, lam):
        """Exact (∂P/∂q, ∂P/∂λ) (the record's optional reaction gradient)."""
        return np.array([-self.k]), self.k

    # exact answers ----------------------------------------------------------------------
    def lam_of(self, x):
        return x + self.alpha / self.k * math.sin(x)

    def path_error(self, q, lam):
        return abs(lam - self.lam_of(q[0]))

    def _points(self):
        pts = []
        if self.alpha > self.k:
            f = math.acos(-self.k / self.alpha)
            for m in range(10):
                pts += [("fold", f + 2 * math.pi * m), ("fold", 2 * math.pi * (m + 1) - f)]
        for m in range(10):
            pts += [("reaction-max", math.pi / 2 + 2 * math.pi * m),
                    ("reaction-min", 1.5 * math.pi + 2 * math.pi * m)]
        if self.alpha < self.k:
            for m in range(10):
                pts.append(("near-singular", math.pi * (2 * m + 1)))
        pts.sort(key=lambda p: p[1])
        out = []
        for kind, x in pts:
            lam = self.lam_of(x)
            if lam > self.lambda_max:
                break
            eig = self.k + self.alpha * math.cos(x)
            out.append(Expected(kind, lam, self.alpha * math.sin(x), eig))
        return tuple(out)

    @property
    def expected(self):
        return self._points()

    @property
    def snap_off(self):
        folds = [e for e in self.expected if e.kind == "fold"]
        return Expected("snap-off", folds[0].lam, folds[0].reaction) if folds else None


class Embedded(DenseProblem):
    """Any one-DOF problem with a chain of m auxiliary unknowns (see module docstring)."""

    bandwidth = 1

    def __init__(self, inner, m=9, c=3.0):
        super().__init__()
        self.inner, self.m, self.c = inner, m, c
        self.size = 1 + m
        self.control_kind = inner.control_kind
        z = [float(inner.q0[0])]
        for _ in range(m):
            z.append(self.phi(z[-1]))
        self.q0 = np.array(z)
        self.lambda_max = inner.lambda_max

    @staticmethod
    def phi(x):
        return 0.5 * math.sin(x) + 0.3 * x

    @staticmethod
    def dphi(x):
        return 0.5 * math.cos(x) + 0.3

    @staticmethod
    def d2phi(x):
        return -0.5 * math.sin(x)

    def _aux(self, q):
        c, n = self.c, self.size
        E, g, H = 0.0, np.zeros(n), np.zeros((n, n))
        for j in range(1, n):
            r = q[j] - self.phi(q[j - 1])
            gr = np.zeros(n)
            gr[j], gr[j - 1] = 1.0, -self.dphi(q[j - 1])
            E += 0.5 * c * r * r
            g += c * r * gr
            H += c * np.outer(gr, gr)
            H[j - 1, j - 1] += c * r * (-self.d2phi(q[j - 1]))
        return E, g, H

    def energy(self, q, lam):
        return self.inner.energy(q[:1], lam) + self._aux(q)[0]

    def gradient(self, q, lam):
        g = self._aux(q)[1]
        g[0] += self.inner.gradient(q[:1], lam)[0]
        return g

    def hessian(self, q, lam):
        H = self._aux(q)[2]
        H[0, 0] += self.inner.hessian(q[:1], lam)[0, 0]
        return H

    def dR_dlam(self, q, lam):
        out = np.zeros(self.size)
        out[0] = self.inner.dR_dlam(q[:1], lam)[0]
        return out

    def reaction(self, q, lam):
        return self.inner.reaction(q[:1], lam)

    def path_error(self, q, lam):
        chain = max((abs(q[j] - self.phi(q[j - 1])) for j in range(1, self.size)),
                    default=0.0)
        return max(self.inner.path_error(q[:1], lam), chain)

    @property
    def expected(self):
        # eigenvalues of the embedded K differ from the one-DOF ones: not compared
        return tuple(Expected(e.kind, e.lam, e.reaction) for e in self.inner.expected
                     if e.kind != "near-singular")

    @property
    def snap_off(self):
        return self.inner.snap_off
