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
