"""Reaction extrema are located to the width their rate resolves, not further.

Where d(reaction)/ds is flat at its root (a flat reaction maximum or minimum), the
σ-width over which it changes by ``RATE_RESOLUTION`` of the reaction can be far wider
than ``location_tolerance``; inside it the rate is rounding and the reaction the same to
rounding. The root finder stops there (and says how wide its bracket is) instead of
following the rounding down to the tolerance.
"""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from peelcont.continuation.events import RATE_RESOLUTION, Event, ReactionExtremumEvent
from peelcont.continuation.point import Point
from peelcont.continuation.special_points import _bracket, _root, resolution

TOL = 1e-10


def _point(P, dP, step):
    return Point(q=np.zeros(1), lam=step, tq=np.ones(1), tl=0.0, reaction=P,
                 reaction_rate=dP, energies={"total": 0.0}, inertia=0, det_sign=1,
                 step=step)


class _PlainRate(Event):
    """d(reaction)/ds without a resolution: located to the tolerance."""

    def __call__(self, point):
        return point.reaction_rate


def _locate(event, rate, h, P=0.05):
    """(root, bracket width, evaluations) of ``rate`` on [0, h] by the stepper's root
    finding (no first guess)."""
    a, b = _point(P, rate(0.0), 0.0), _point(P, rate(h), h)
    memo = {0.0: (rate(0.0), a), h: (rate(h), b)}
    calls = []

    def f(s):
        if s not in memo:
            calls.append(s)
            memo[s] = (rate(s), _point(P, rate(s), s))
        return memo[s][0]

    ctx = SimpleNamespace(options=SimpleNamespace(location_tolerance=TOL,
                                                  max_location_iterations=200))
    root, _, status, why = _root(event, a, b, f, memo, ctx, estimate=False)
    assert status == "located", why
    lo, hi = _bracket(memo, np.sign(memo[0.0][0]), 0.0, h)
    return root, hi - lo, len(calls)


def test_resolution_is_the_width_of_the_rate_change():
    # ψ from +2e-6 to −2e-6 over h = 0.8: a change of 4e-6; reactions 0.05 and 0.07
    a, b = _point(0.05, 2e-6, 0.0), _point(0.07, -2e-6, 0.8)
    memo = {0.0: (2e-6, a), 0.8: (-2e-6, b)}
    expected = 2 * RATE_RESOLUTION * (0.05 + 0.07) * 0.8 / 4e-6
    assert resolution(ReactionExtremumEvent(), a, b, memo, 0.0, 0.8) == pytest.approx(
        expected, rel=1e-14)
    assert resolution(_PlainRate(), a, b, memo, 0.0, 0.8) == 0.0
    same = {0.0: (0.0, a), 0.8: (0.0, b)}  # no change: no width
    assert resolution(ReactionExtremumEvent(), a, b, same, 0.0, 0.8) == 0.0


def _noisy_rate(slope, root, amplitude):
    """A linear rate with a deterministic rounding-like scatter of ``amplitude``."""
    def rate(s):
        return slope * (s - root) + amplitude * math.sin(1e9 * s)
    return rate


def test_a_flat_extremum_stops_at_its_resolution():
    # the gecko peak's scale: the rate falls by 5e-6 over a step of 0.87, with a
    # scatter of 4e-13 (about what the shear-rigid beam's tangents give)
    h, root = 0.87, 0.61
    rate = _noisy_rate(-5e-6 / h, root, 4e-13)
    width = resolution(ReactionExtremumEvent(), _point(0.05, 0, 0), _point(0.05, 0, h),
                       {0.0: (rate(0.0), None), h: (rate(h), None)}, 0.0, h)
    assert width > 100 * TOL
    x, bracket, n = _locate(ReactionExtremumEvent(), rate, h)
    x_plain, bracket_plain, n_plain = _locate(_PlainRate(), rate, h)
    # the σ-width of the scatter: the sign change moves by at most amplitude / slope
    noise = 4e-13 * h / 5e-6
    # the stated resolution, or the scatter showing in the bracket's end values
    # (brent_root's own test), stops it: whichever comes first
    assert bracket <= max(width, 2 * noise)
    assert abs(x - root) <= bracket + noise
    assert n <= n_plain
    # without a stated resolution it goes on until the tolerance or the scatter stops
    # it, with the root inside the bracket
    assert bracket_plain <= 2 * noise
    assert abs(x_plain - root) <= bracket_plain + noise


def test_a_steep_extremum_is_located_to_the_tolerance():
    # a rate of order one: its resolution is far below the tolerance
    h, root = 0.5, 0.2
    rate = _noisy_rate(-1.0, root, 0.0)
    x, bracket, _ = _locate(ReactionExtremumEvent(), rate, h, P=1.0)
    assert bracket <= TOL + 1e-15
    assert abs(x - root) <= TOL
