"""The graded Gauss–Legendre rule of the rigid-strip integrals against 30-digit quadrature."""

import mpmath as mp
import numpy as np
import pytest

from peelcont.analytic import traction
from peelcont.analytic.gap_quadrature import gap_quadrature


@pytest.mark.parametrize("slope", [0.0, 1e-7, 5e-4, 1e-2, 0.3, 10.0])
@pytest.mark.parametrize("r_start", [0.22, 0.2547, 1.0])
def test_lennard_jones_moment_integral(r_start, slope):
    """∫_0^150 T(r_start + slope x)(200 − x) dx, the (S8b) moment, against mpmath.

    Near r_eq the two terms of T cancel, so the tolerance is round-off relative to the
    integral of their magnitudes, not to the (smaller) result.
    """
    x_end, lever = 150.0, 200.0
    x, w = gap_quadrature(x_end, r_start, slope)
    value = np.dot(w, traction(r_start + slope * x) * (lever - x))

    mp.mp.dps = 30
    k, r0 = mp.mpf("0.1") / (2 * mp.pi * mp.mpf("0.4") ** 3), mp.mpf("0.4")
    rs, sl = mp.mpf(r_start), mp.mpf(slope)

    def f(t):
        q = r0 / (rs + sl * t)
        return k * (q**9 / 45 - q**3 / 3) * (lever - t)

    nodes = [0] + [d / slope for d in (0.01, 0.1, 1.0, 10.0) if slope and d / slope < x_end]
    expected = float(mp.quad(f, nodes + [x_end]))
    q = 0.4 / (r_start + slope * x)
    magnitude = np.dot(w, float(k) * (q**9 / 45 + q**3 / 3) * (lever - x))
    assert abs(value - expected) <= 1e-12 * abs(expected) + 1e-14 * magnitude


@pytest.mark.parametrize("k", [0, 1, 5])
def test_polynomials_exact(k):
    x, w = gap_quadrature(3.0, 0.3, 2.0)
    assert np.all(w > 0) and np.all((x > 0) & (x < 3.0))
    assert np.dot(w, x**k) == pytest.approx(3.0 ** (k + 1) / (k + 1), rel=1e-14)


@pytest.mark.parametrize("args", [(0.0, 0.3, 1.0), (1.0, 0.0, 1.0), (1.0, 0.3, -1.0)])
def test_rejects_bad_arguments(args):
    with pytest.raises(ValueError):
        gap_quadrature(*args)
