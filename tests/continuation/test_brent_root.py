"""Brent's root finder of the special points, on closed-form functions."""

import math

import pytest

from peelcont.continuation.special_points import brent_root


def _run(f, a, b, tol, max_iter=200):
    calls = []

    def g(x):
        calls.append(x)
        return f(x)

    x, n, ok = brent_root(g, a, b, f(a), f(b), tol, max_iter)
    assert n == len(calls)
    return x, n, ok, calls


@pytest.mark.parametrize("f, a, b, root", [
    (lambda x: x * x - 2.0, 0.0, 3.0, math.sqrt(2.0)),
    (lambda x: math.cos(x) - x, 0.0, 1.0, 0.7390851332151607),  # the Dottie number
    (lambda x: x ** 3 - 2 * x - 5, 2.0, 3.0, 2.0945514815423265),  # Wallis' cubic
    (lambda x: math.exp(x) - 10.0, 4.0, 0.0, math.log(10.0)),  # b < a
    (lambda x: (x - 0.3) ** 5, -1.0, 1.0, 0.3),  # flat root: no fast convergence
])
def test_root_to_the_tolerance(f, a, b, root):
    tol = 1e-10
    x, n, ok, calls = _run(f, a, b, tol)
    assert ok
    assert abs(x - root) <= tol + 1e-15
    # the bracket closes: evaluated points of opposite signs at most tol apart, around x
    pts = sorted({a, b, *calls})
    pairs = [(p, q) for p, q in zip(pts, pts[1:]) if f(p) * f(q) <= 0]
    assert any(q - p <= tol * (1 + 1e-6) and p <= x <= q for p, q in pairs)


def test_smooth_root_converges_superlinearly():
    f = lambda x: math.cos(x) - x  # noqa: E731
    x, n, ok, _ = _run(f, 0.0, 1.0, 1e-12)
    assert ok and n <= 8  # bisection alone would take 40
    x, n, ok, _ = _run(lambda x: (x - 0.3) ** 5, -1.0, 1.0, 1e-10)
    assert ok and n <= 120  # a quintuple root: the bisection safeguard bounds it


def test_exact_zeros_and_the_iteration_limit():
    f = lambda x: x - 0.25  # noqa: E731
    assert brent_root(f, 0.25, 1.0, 0.0, 0.75, 1e-9, 10) == (0.25, 0, True)
    assert brent_root(f, 0.0, 0.25, -0.25, 0.0, 1e-9, 10) == (0.25, 0, True)
    x, n, ok = brent_root(f, 0.0, 0.5, -0.25, 0.25, 1e-9, 10)  # secant: exact at once
    assert ok and x == 0.25
    x, n, ok = brent_root(lambda x: math.atan(x - 0.1) ** 3, -1.0, 1.0,
                          math.atan(-1.1) ** 3, math.atan(0.9) ** 3, 1e-14, 3)
    assert not ok and n == 3 and -1.0 < x < 1.0


def _final_bracket(f, a, b, calls):
    """The sign-change bracket the evaluations leave, as the root finder keeps it."""
    lo, hi = (a, b) if a < b else (b, a)
    f_lo = f(lo)
    for x in calls:
        if (f(x) > 0) == (f_lo > 0):
            lo = x
        else:
            hi = x
    return lo, hi


def test_a_noisy_root_stops_at_its_scatter():
    # a curved test function whose values scatter by 3e-10 at a slope of 7e-3 at the root
    # (a fold's dλ/ds on the shear-rigid gecko branch): below a σ-width of about
    # scatter / slope its sign is rounding, and the finder stops there instead of
    # following it down to the tolerance
    slope, scatter, tol = 7e-3, 3e-10, 1e-10
    width = scatter / slope
    total = 0
    for root in (0.3, 0.4567, 0.5, 0.61, 0.739544662, 0.81):
        def f(x, root=root):
            return slope * (root - x) * (1 + 2 * (root - x)) + scatter * math.sin(1e12 * x)
        x, n, ok, calls = _run(f, 0.0, 0.9, tol)
        lo, hi = _final_bracket(f, 0.0, 0.9, calls)
        assert ok and lo <= x <= hi
        assert hi - lo <= 4 * width  # not stopped before the scatter shows
        assert abs(x - root) <= width  # the root where the scatter lets it be
        total += n
    # (following the scatter down to the tolerance takes over half again as many)
    assert total <= 70


@pytest.mark.parametrize("f, a, b", [
    (lambda x: math.tanh(100 * x), -0.3, 0.2),
    (lambda x: math.atan(1e3 * x) + 0.01 * x, -0.1, 0.5),
    (lambda x: x ** 3 + 1e-4 * x, -0.5, 0.7),
    (lambda x: math.expm1(30 * x), -0.2, 0.1),
    (lambda x: math.sinh(50 * x), -0.4, 0.05),
])
def test_smooth_steep_roots_are_not_taken_for_noise(f, a, b):
    # the secant slope of a smooth function changes with the bracket until the bracket is
    # small enough for f to be linear: none of these stops before the tolerance
    tol = 1e-12
    x, n, ok, calls = _run(f, a, b, tol)
    assert ok and abs(x) <= tol + 1e-15
