"""Fold pairs inside one step: the dips of dλ/ds that the end signs do not show.

The fold test (:class:`~peelcont.continuation.events.FoldEvent`) compares the sign of
dλ/ds at the two ends of a step, so a step that holds *two* folds (a maximum and a
minimum of λ, closer together than the step) shows no sign change at all. What the
engine already has at both ends of an accepted step a → b is enough to see most of
them without one extra solve: λ and its rate along the path, dλ/dσ = t_λ / ⟨t_a, t⟩_W
(σ the pseudo-arclength of the step from a, the coordinate of its locators). The cubic
Hermite interpolant of λ(σ) through those four numbers has a quadratic derivative; if
that dips below zero (two roots inside the step) while both end rates have the same
sign, the step is suspected of holding a fold pair (:func:`dip`).

A suspected step is then examined on the branch itself (:func:`examine`): the state at
the interpolant's deepest point is solved (the same re-solve the locators use) and
its dλ/ds compared with the ends'. A sign change there is a fold pair: the stepper
retries the step up to that point, so that each fold gets a step with one sign change
of its own and is located, and classified (snap-off, stability), by the ordinary
machinery. Where the sampled state keeps the sign, the two halves are interpolated
again (now with the sampled point's rate), up to :data:`MAX_SAMPLES` solves; a dip that
persists after that is *ambiguous* and is reported as a bracketed fold with a warning
(logging), never dropped.

Which pairs are always seen. Near a pair of folds λ(σ) is to leading order a cubic,
which the cubic Hermite interpolant reproduces exactly; the detection fails only through
the interpolant's error, which grows like (h/L)² relative to the rates (L the length
over which the branch turns). On the close-fold cubic x³ − μx − λ (L ≈ 1) every pair of
separation δ inside a step h, anywhere in it, is seen when h ≤ 0.05 and δ ≥ 0.005 h,
h ≤ 0.1 and δ ≥ 0.02 h, or h ≤ 0.2 and δ ≥ 0.1 h (tests/continuation/test_fold_pairs.py,
docs/protocol.md). Closer pairs need the second source of evidence.

The second source of evidence is the lowest eigenvalue: the near-singular locator
(:func:`~peelcont.continuation.special_points.locate_minimum`) solves interior states
of the two steps around a small local minimum of μ₀; one whose inertia differs from
both ends is a pair of sign changes of μ₀ that the end inertias hide, and
:func:`~peelcont.continuation.special_points.locate_pair` locates both.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

logger = logging.getLogger(__name__)

#: Branch states solved to examine one suspected step before it is called ambiguous.
MAX_SAMPLES = 3

#: A dip of the interpolated dλ/dσ shallower than this fraction of the larger end rate
#: is rounding of the interpolant, not a pair.
DIP_NOISE = 1e-12


def slope_roots(s0: float, v0: float, d0: float, s1: float, v1: float, d1: float):
    """The zeros inside (s0, s1) of the derivative of the cubic Hermite interpolant of
    v(σ) with values v0, v1 and slopes d0, d1 at s0 < s1, ascending; with the
    interpolated slope at its extremum as a second value (nan without an extremum)."""
    H = s1 - s0
    if not H > 0:
        return [], math.nan
    # dv/dσ = A t² + B t + C at t = (σ − s0)/H
    A = 6.0 * (v0 - v1) / H + 3.0 * (d0 + d1)
    B = 6.0 * (v1 - v0) / H - 4.0 * d0 - 2.0 * d1
    C = d0
    roots = []
    if abs(A) <= 1e-14 * (abs(B) + abs(C)):
        if B != 0.0:
            roots = [-C / B]
        extremum = math.nan
    else:
        t_ext = -B / (2.0 * A)
        extremum = C - B * B / (4.0 * A) if 0.0 < t_ext < 1.0 else math.nan
        disc = B * B - 4.0 * A * C
        if disc >= 0.0:
            q = -0.5 * (B + math.copysign(math.sqrt(disc), B))
            roots = [q / A] + ([C / q] if q != 0.0 else [])
    inside = []  # (a loop and an in-place sort: this runs at every step)
    for t in roots:
        if 0.0 < t < 1.0:
            inside.append(s0 + H * t)
    inside.sort()
    return inside, extremum


def lambda_rate(metric, a, p, c=None) -> float:
    """dλ/dσ at the solved point p, σ the pseudo-arclength along a's tangent (nan if p's
    tangent does not point forward along a's); ``c`` = ⟨t_a, t_p⟩_W if known."""
    if c is None:
        c = 1.0 if p is a else metric.inner(a.tq, a.tl, p.tq, p.tl)
    return p.tl / c if c > 0 else math.nan


def dip(metric, a, s0, p0, s1, p1, c1=None):
    """(σ₁, σ₂): the two zeros of the interpolated dλ/dσ between the solved points p0
    (at σ = s0 from a) and p1 (at s1, ``c1`` = ⟨t_a, t_p1⟩_W if known) whose end rates
    have the same sign, or None."""
    d0 = p0.tl if p0 is a else lambda_rate(metric, a, p0)  # (⟨t_a, t_a⟩ = 1)
    d1 = lambda_rate(metric, a, p1, c1)
    if not (math.isfinite(d0) and math.isfinite(d1)) or d0 * d1 <= 0.0:
        return None
    roots, extremum = slope_roots(s0, p0.lam, d0, s1, p1.lam, d1)
    if len(roots) != 2:
        return None
    if not abs(extremum) > DIP_NOISE * max(abs(d0), abs(d1)):
        return None
    return roots[0], roots[1]


@dataclass
class Examination:
    """What :func:`examine` found in a suspected step.

    Attributes
    ----------
    verdict : str
        "none" (the branch has no dip there), "pair" (dλ/ds changes sign at ``sigma``) or
        "ambiguous" (the interpolant still dips after :data:`MAX_SAMPLES` samples).
    sigma : float
        Where the sign change was found (pair), or the last suspected σ (ambiguous).
    point : Point or None
        The solved state at ``sigma``.
    samples : int
        Branch states solved.
    """

    verdict: str
    sigma: float = math.nan
    point: object = None
    samples: int = 0


#: The examination of the usual step, whose interpolant has no dip (read, never changed).
_NO_DIP = Examination("none")


def examine(a, b, ctx, cosine=None) -> Examination:
    """Examine the step a → b (b solved from a with step b.step; ``cosine`` = ⟨t_a, t_b⟩_W
    if known) for a fold pair: solve the branch at the interpolated dλ/dσ's deepest
    point, compare signs, and repeat on the half that still dips (see the module
    docstring). Solves nothing if the ends' interpolant has no dip."""
    metric = ctx.algorithm.metric
    h = b.step
    known = [(0.0, a), (h, b)]
    sign = math.copysign(1.0, a.tl)
    samples = 0
    suspect = dip(metric, a, 0.0, a, h, b, cosine)
    while suspect is not None:
        if samples >= MAX_SAMPLES:
            return Examination("ambiguous", 0.5 * (suspect[0] + suspect[1]), None, samples)
        sigma = 0.5 * (suspect[0] + suspect[1])
        p = ctx.solve(a, sigma, h, end=b, reported=False)
        samples += 1
        if math.copysign(1.0, p.tl) != sign or p.tl == 0.0:
            return Examination("pair", sigma, p, samples)
        known.append((sigma, p))
        known.sort(key=lambda t: t[0])
        suspect = None
        for (s0, p0), (s1, p1) in zip(known, known[1:]):
            suspect = dip(metric, a, s0, p0, s1, p1)
            if suspect is not None:
                break
    return _NO_DIP if samples == 0 else Examination("none", samples=samples)
