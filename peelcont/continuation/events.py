"""Test functions of special points, as event objects (the idea of scipy's ``solve_ivp``
events: a callable with ``terminal`` and ``direction`` attributes).

An event is a scalar test function ψ of a solved :class:`~peelcont.continuation.point.
Point` that changes sign where the special point is. The stepper checks every accepted
step for a sign change (``crossed``) and then locates the root on the branch re-solved at
intermediate arc lengths (:mod:`~peelcont.continuation.special_points`).

=================  ===================================  =================================
event              test function ψ                      special point (SPEC §8)
=================  ===================================  =================================
FoldEvent          dλ/ds (λ-part of the unit tangent)   fold in λ (K_qq singular)
BranchPointEvent   crossing eigenvalue μ_m of K_qq;     simple branch point: det of the
                   detected by the sign of det of the   bordered matrix changes sign while
                   bordered matrix                      dλ/ds keeps it
ReactionExtremum   d(reaction)/ds                       peak (or valley) of the reaction
SnapOffEvent       lowest eigenvalue μ_0                first loss of stability
LambdaBound        λ − bound                            end of the branch (terminal)
=================  ===================================  =================================

Why the branch-point test is a determinant *sign* but its location uses an eigenvalue:
det M of the bordered matrix [[K, R_λ], [tᵀW², w_λ² t_λ]] is, up to a positive factor,
⟨t, t⟩ times the orientation-relative determinant of [K R_λ]; it changes sign exactly at
simple branch points and not at folds, and its sign comes free with the LDLᵀ. Its
magnitude, however, is a product of n pivots, useless for root finding; the eigenvalue of
K_qq that crosses zero there (index m = the smaller of the two inertias) is a smooth
test function with a simple root at the same point.

User events: any callable ``f(point) -> float`` with optional attributes ``kind`` (str),
``terminal`` (bool) and ``direction`` (+1: only increasing crossings, −1: only
decreasing, 0: both) can be passed to the stepper; its roots are located and recorded
like the built-in ones.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod


def _sign(v: float) -> int:
    return (v > 0) - (v < 0)


class Event(ABC):
    """Base class: ψ(point), a sign-change detector, and the kind of point it produces.

    Attributes
    ----------
    kind : str
        Kind of the special point (a subclass may refine it per crossing).
    terminal : bool
        If True the branch ends at the located root.
    direction : int
        +1, −1 or 0 (see module docstring).
    record : bool
        Whether located roots become entries of ``Branch.special_points``.
    """

    kind = "event"
    terminal = False
    direction = 0
    record = True

    @abstractmethod
    def __call__(self, point) -> float:
        """ψ at a solved point."""

    def noise(self, a, b) -> float:
        """|ψ| below this at both ends is rounding, not a sign change."""
        return 0.0

    def crossed(self, a, b) -> bool:
        """True if ψ changes sign strictly between the accepted points a and b."""
        fa, fb = self(a), self(b)
        if not (math.isfinite(fa) and math.isfinite(fb)):
            return False
        if _sign(fa) * _sign(fb) >= 0:
            return False
        if max(abs(fa), abs(fb)) <= self.noise(a, b):
            return False
        return self.direction == 0 or self.direction == _sign(fb - fa)

    def test_function(self, a, b, ctx):
        """ψ as a function of a solved point, valid on the step from a to b."""
        return self

    def eigen_index(self, a, b):
        """Index of the eigenvalue the test function needs on this step, or None."""
        return None

    def classify(self, a, b) -> tuple[str, str]:
        """(kind, detail) of the special point in the step from a to b."""
        return self.kind, ""


class FoldEvent(Event):
    """Fold (limit point) in λ: dλ/ds changes sign."""

    kind = "fold"

    def __call__(self, point) -> float:
        return point.tl

    def noise(self, a, b) -> float:
        return 1e-14

    def classify(self, a, b):
        return "fold", ("maximum of lambda" if a.tl > 0 else "minimum of lambda")


class ReactionExtremumEvent(Event):
    """Extremum of the reaction along the branch: d(reaction)/ds changes sign."""

    kind = "reaction-extremum"

    def __call__(self, point) -> float:
        return point.reaction_rate

    def noise(self, a, b) -> float:
        # a reaction that is constant up to rounding (e.g. zero on a detached strip)
        return 1e-12 * (1.0 + abs(a.reaction) + abs(b.reaction))

    def classify(self, a, b):
        return ("reaction-max", "") if a.reaction_rate > 0 else ("reaction-min", "")

    def estimate(self, a, b, metric):
        """First guess of the root's σ in the step a → b: the zero of dP/dσ of the cubic
        Hermite interpolant of the reaction from P and its slopes at both ends (the
        slope at b per σ is P'_b / ⟨t_a, t_b⟩_W, as in the work's quadrature); None if
        it has no zero inside."""
        h = b.step
        c = metric.inner(a.tq, a.tl, b.tq, b.tl)
        if not (h > 0 and c > 0):
            return None
        p0, p1 = a.reaction, b.reaction
        d0, d1 = a.reaction_rate, b.reaction_rate / c
        # dP/dσ = (A t² + B t + C) at t = σ/h
        A = 6.0 * (p0 - p1) / h + 3.0 * (d0 + d1)
        B = 6.0 * (p1 - p0) / h - 4.0 * d0 - 2.0 * d1
        C = d0
        roots = []
        if abs(A) <= 1e-14 * (abs(B) + abs(C)):
            if B != 0.0:
                roots = [-C / B]
        else:
            disc = B * B - 4.0 * A * C
            if disc >= 0.0:
                q = -0.5 * (B + math.copysign(math.sqrt(disc), B))
                roots = [q / A] + ([C / q] if q != 0.0 else [])
        inside = [t for t in roots if 0.0 < t < 1.0]
        return h * inside[0] if len(inside) == 1 else None


class BranchPointEvent(Event):
    """Simple branch point: the sign of det of the bordered matrix changes."""

    kind = "branch-point"

    def __call__(self, point) -> float:
        return float(point.det_sign)

    def crossed(self, a, b) -> bool:
        return a.det_sign * b.det_sign < 0

    def locatable(self, a, b) -> bool:
        """One eigenvalue crosses (the inertia changes by one)."""
        return abs(a.inertia - b.inertia) == 1

    def eigen_index(self, a, b):
        return min(a.inertia, b.inertia)

    def test_function(self, a, b, ctx):
        m = self.eigen_index(a, b)
        return lambda p: ctx.eigenvalue(p, m)

    def classify(self, a, b):
        if b.inertia > a.inertia:
            return "branch-point", "stability lost"
        if b.inertia < a.inertia:
            return "branch-point", "stability regained"
        return "branch-point", ""


class SnapOffEvent(Event):
    """First loss of stability: the inertia of K_qq leaves 0 (the stepper arms it once)."""

    kind = "snap-off"

    def __call__(self, point) -> float:
        return 1.0 if point.inertia == 0 else -1.0

    def crossed(self, a, b) -> bool:
        return a.inertia == 0 and b.inertia > 0

    def eigen_index(self, a, b):
        return 0

    def test_function(self, a, b, ctx):
        return lambda p: ctx.eigenvalue(p, 0)


class LambdaBoundEvent(Event):
    """λ reaches ``lambda_max`` (direction +1) or ``lambda_min`` (−1): the branch ends."""

    terminal = True
    record = False

    def __init__(self, bound: float, direction: int):
        self.bound = float(bound)
        self.direction = direction
        self.kind = "lambda-max" if direction > 0 else "lambda-min"

    def __call__(self, point) -> float:
        return point.lam - self.bound

    def crossed(self, a, b) -> bool:
        fa, fb = self(a), self(b)
        return (fa < 0 <= fb) if self.direction > 0 else (fa > 0 >= fb)


class UserEvent(Event):
    """Adapter for a plain callable ``f(point) -> float`` with optional attributes."""

    def __init__(self, fn):
        self.fn = fn
        self.kind = str(getattr(fn, "kind", getattr(fn, "__name__", "event")))
        self.terminal = bool(getattr(fn, "terminal", False))
        self.direction = int(getattr(fn, "direction", 0))

    def __call__(self, point) -> float:
        return float(self.fn(point))
