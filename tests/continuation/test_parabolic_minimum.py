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


@pytest.mark.parametrize("x0", [0.2, -0.1, 0.05])
def test_a_minimum_at_the_resolution_of_f_closes_in_a_few_steps(x0):
    """As an eigenvalue minimum of the soft strip (the shape fitted to one on the
    E/E0 = 0.1 branch): μ varies by 1e-3 relative over the bracket, asymmetrically, and
    the values scatter by 1e-11 relative. Once the two best values agree to that
    resolution the minimizer closes the bracket with steps of tol instead of narrowing
    the far side by golden sections (which takes up to 18 evaluations here)."""
    tol = 6e-6
    worst = 0
    for seed in range(12):
        rng = np.random.default_rng(seed)

        def f(x):
            d = x - x0
            return 1.5e-6 * (1.0 + 3e-3 * d * d - 3.6e-4 * d ** 3
                             + 1e-11 * rng.standard_normal())

        x, n, ok, calls = _run(f, -0.7, 0.0, 0.62, tol)
        assert ok
        worst = max(worst, n)
        assert abs(x - x0) <= 1e-3  # within the noise-flat part: √(2e-11/3e-3) ≈ 8e-5
        pts = [-0.7, 0.0, 0.62] + calls
        assert min(p for p in pts if p > x) - x <= 2 * tol
        assert x - max(p for p in pts if p < x) <= 2 * tol
    assert worst <= 10


def test_reports_no_convergence_after_max_iter():
    x, n, ok, _ = _run(lambda x: math.cosh(x - 0.37), -1.0, 0.0, 1.0, 1e-12, max_iter=3)
    assert not ok and n == 3 and -1.0 < x < 1.0
