"""The safeguarded parabolic minimizer of near-singular points, on closed-form functions."""

import math

import numpy as np
import pytest

from peelcont.continuation.special_points import parabolic_minimum


def _run(f, a, b, c, tol, max_iter=50):
    calls = []

    def g(x):
        calls.append(x)
        return f(x)

    x, n, ok = parabolic_minimum(g, a, b, c, f(a), f(b), f(c), tol, max_iter)
    assert n == len(calls)
    return x, n, ok, calls


@pytest.mark.parametrize("x0", [0.3, -0.55, 0.02, 0.9])
def test_smooth_minimum_to_the_tolerance_in_a_few_evaluations(x0):
    def f(x):  # minimum at x0 exactly (the cubic term vanishes with its slope there)
        return 1.0 + (x - x0) ** 2 + 0.4 * (x - x0) ** 3

    tol = 1e-5
    x, n, ok, calls = _run(f, -1.0, 0.0 if x0 != 0.0 else 0.5, 1.0, tol)
    assert ok and abs(x - x0) <= 2 * tol
    assert n <= 12
    # the bracket closes around x: evaluated points within 2 tol on both sides
    pts = [-1.0, 0.0, 1.0] + calls
    assert min(p for p in pts if p > x) - x <= 2 * tol
    assert x - max(p for p in pts if p < x) <= 2 * tol


def test_rounding_level_noise_still_closes_the_bracket():
    rng = np.random.default_rng(1)

    def f(x):  # a flat minimum at 0.2 with noise at 1e-11 of the value
        return 1e-6 * (1.0 + 0.01 * (x - 0.2) ** 2 + 1e-11 * rng.standard_normal())

    x, n, ok, _ = _run(f, -0.6, 0.0, 0.6, 1e-5)
    assert ok and n <= 25
    assert abs(x - 0.2) < 0.05  # the noise decides within the flat part only


def test_reports_no_convergence_after_max_iter():
    x, n, ok, _ = _run(lambda x: math.cosh(x - 0.37), -1.0, 0.0, 1.0, 1e-12, max_iter=3)
    assert not ok and n == 3 and -1.0 < x < 1.0
