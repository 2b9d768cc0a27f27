"""The Hermite predictor: its weights, its order on a known curve, and its fallbacks.

References are closed forms: polynomials evaluated by numpy, and a helix in (q, λ)
whose arc-length parametrization is exact, so that the extrapolation error can be
measured and its order read from halving the step.
"""

import math

import numpy as np
import pytest

from peelcont.continuation import ContinuationOptions, ContinuationProblem, continuation
from tests.continuation.options_exact import exact_options
from peelcont.continuation.point import Point
from peelcont.continuation.pseudo_arclength import (PseudoArclength, extrapolated_eigenvectors,
                                                    hermite_weights)
from tests.problems.multi_fold import MultiFold


@pytest.mark.parametrize("nodes", [(0.0, -1.0), (0.0, -0.7, -1.9), (0.0, -3.4, -7.1)])
def test_weights_reproduce_polynomials_of_degree_2m_minus_1(nodes):
    s = np.array(nodes)
    m = s.size
    rng = np.random.default_rng(m)
    for x in (0.3, 1.0, 3.5):
        wv, wt = map(np.asarray, hermite_weights(s, x))
        dwv, dwt = map(np.asarray, hermite_weights(s, x, derivative=True))
        assert wv.sum() == pytest.approx(1.0, abs=1e-10)  # constants are reproduced
        assert dwv.sum() == pytest.approx(0.0, abs=1e-10)
        for _ in range(3):
            c = rng.standard_normal(2 * m)
            dc = np.polyder(c)
            values, slopes = np.polyval(c, s), np.polyval(dc, s)
            assert wv @ values + wt @ slopes == pytest.approx(np.polyval(c, x), rel=1e-11,
                                                              abs=1e-11)
            assert dwv @ values + dwt @ slopes == pytest.approx(np.polyval(dc, x),
                                                                rel=1e-11, abs=1e-11)
    # one degree more is not reproduced (the weights are not trivially exact)
    c = np.zeros(2 * m + 1)
    c[0] = 1.0
    wv, wt = map(np.asarray, hermite_weights(s, 1.0))
    assert abs(wv @ np.polyval(c, s) + wt @ np.polyval(np.polyder(c), s) - 1.0) > 1e-3


class _Metric2(ContinuationProblem):
    """Just what PseudoArclength needs to build: two unknowns q, the default unit weights
    and force scale."""

    size = 2
    bandwidth = 1


R_HELIX, C_HELIX = 2.0, 0.6  # radius, pitch: x(s) = (R cos ωs, R sin ωs, c ωs)
OMEGA = 1.0 / math.hypot(R_HELIX, C_HELIX)  # unit speed


def helix(s):
    a = OMEGA * s
    q = np.array([R_HELIX * math.cos(a), R_HELIX * math.sin(a)])
    t = OMEGA * np.array([-R_HELIX * math.sin(a), R_HELIX * math.cos(a)])
    return q, C_HELIX * a, t, C_HELIX * OMEGA


def helix_point(s):
    q, lam, tq, tl = helix(s)
    return Point(q=q, lam=lam, tq=tq, tl=tl, reaction=0.0, reaction_rate=0.0,
                 energies={"total": 0.0}, inertia=0, det_sign=1)


def _algorithm(**changes):
    return PseudoArclength(_Metric2(), exact_options(**changes))


def _error(algo, h, m):
    """Distance of the prediction from the helix point on the same constraint plane."""
    history = [helix_point(-j * h) for j in reversed(range(m))]
    base = history[-1]
    q, lam = algo.predict_hermite(base, h, history)
    # on the constraint ⟨t₀, x − x₀⟩ = h (the prediction is projected onto it)
    assert algo.metric.inner(base.tq, base.tl, q - base.q, lam - base.lam) == \
        pytest.approx(h, rel=1e-12)
    # the helix point on that plane: solve ⟨t₀, x(s) − x₀⟩ = h for s by Newton
    s = h
    for _ in range(50):
        qs, ls, tqs, tls = helix(s)
        g = algo.metric.inner(base.tq, base.tl, qs - base.q, ls - base.lam) - h
        s -= g / algo.metric.inner(base.tq, base.tl, tqs, tls)
    qs, ls, _, _ = helix(s)
    return algo.metric.norm(q - qs, lam - ls)


@pytest.mark.parametrize("m, order", [(2, 4), (3, 6)])
def test_extrapolation_error_has_the_hermite_order(m, order):
    """Degree 2m − 1 through m points: the error at one step ahead is O(h^{2m})."""
    algo = _algorithm()
    e1, e2 = _error(algo, 0.2, m), _error(algo, 0.1, m)
    assert e1 < 1e-3
    assert math.log2(e1 / e2) == pytest.approx(order, abs=0.3)
    # and better than the tangent line by orders of magnitude
    base = helix_point(0.0)
    qt, lt = algo.predict(base, 0.1)
    assert e2 < 1e-3 * _error_of(algo, base, 0.1, qt, lt)


def _error_of(algo, base, h, q, lam):
    qs, ls, _, _ = helix(h)
    return algo.metric.norm(q - qs, lam - ls)


def test_falls_back_with_short_or_turning_history():
    algo = _algorithm()
    base = helix_point(0.0)
    # no history: the tangent predictor
    q, lam = algo.predict_hermite(base, 0.1, [base])
    qt, lt = algo.predict(base, 0.1)
    assert np.array_equal(q, qt) and lam == lt
    # a previous point whose tangent points backwards is not used
    back = helix_point(-0.1)
    back.tq, back.tl = -back.tq, -back.tl
    q, lam = algo.predict_hermite(base, 0.1, [back, base])
    assert np.array_equal(q, qt) and lam == lt


def test_hermite_is_the_default_and_costs_fewer_linearizations():
    """Same branch, same exact states, fewer Newton solves than the curvature predictor."""
    p = MultiFold(lambda_max=13.0)
    runs = {}
    for predictor in ("hermite", "quadratic"):
        b = continuation(p, exact_options(lambda_max=13.0, max_lambda_step=0.05,
                                                predictor=predictor))
        assert b.success
        assert max(p.path_error(b.state(i), b.lam[i]) for i in b.state_indices) <= 1e-9
        runs[predictor] = b
    assert ContinuationOptions().predictor == "hermite"
    assert [sp.kind for sp in runs["hermite"].special_points] == \
        [sp.kind for sp in runs["quadratic"].special_points]
    assert runs["hermite"].counters.newton_iterations < \
        runs["quadratic"].counters.newton_iterations


def _with_vectors(vecs, step):
    p = helix_point(0.0)
    p.eigenvectors, p.step = vecs, step
    return p


def test_eigenvectors_are_extrapolated_quadratically_with_aligned_signs():
    """Rows quadratic in the arc length are extrapolated exactly, whatever sign each
    point's eigensolver gave them."""
    rng = np.random.default_rng(3)
    a, b, c = (rng.standard_normal((3, 40)) for _ in range(3))
    a /= 10.0
    rows = lambda s: c + b * s + a * s * s  # noqa: E731
    s_nodes, h = (-0.5, -0.2, 0.0), 0.3
    signs = (np.array([1.0, -1.0, 1.0]), np.array([-1.0, -1.0, 1.0]), np.ones(3))
    steps = (0.0, 0.3, 0.2)
    recent = [_with_vectors(sg[:, None] * rows(s), st)
              for s, sg, st in zip(s_nodes, signs, steps)]
    got = extrapolated_eigenvectors(recent, h)
    assert np.allclose(got, rows(h), rtol=1e-12, atol=1e-12)
    # two points: linear
    got2 = extrapolated_eigenvectors(recent[1:], h)
    lin = rows(0.0) + (rows(0.0) - rows(-0.2)) * (h / 0.2)
    assert np.allclose(got2, lin, rtol=1e-12, atol=1e-12)


def test_eigenvectors_that_turned_are_not_extrapolated():
    rng = np.random.default_rng(4)
    v = np.linalg.qr(rng.standard_normal((30, 3)))[0].T
    swapped = v[[1, 0, 2]]  # two pairs exchanged order: overlaps ~0
    recent = [_with_vectors(swapped, 0.0), _with_vectors(v, 0.1)]
    assert extrapolated_eigenvectors(recent, 0.1) is v
    assert extrapolated_eigenvectors([], 0.1) is None
    assert extrapolated_eigenvectors([_with_vectors(np.empty((0, 0)), 0.0)], 0.1) is None


def _on_plane(algo, base, sigma):
    """s with ⟨t_base, x(s) − x_base⟩ = σ on the helix (Newton), and that point."""
    s = sigma
    for _ in range(50):
        qs, ls, tqs, tls = helix(s)
        g = algo.metric.inner(base.tq, base.tl, qs - base.q, ls - base.lam) - sigma
        s -= g / algo.metric.inner(base.tq, base.tl, tqs, tls)
    return helix_point(s)


def test_location_start_between_solved_points_has_the_hermite_order():
    """The start of a location solve, interpolated between the two solved points nearest
    to σ (σ measured along the base tangent), is O(H⁴) from the branch for points H
    apart, and lies on the constraint plane of σ."""
    algo = _algorithm()
    base = helix_point(0.0)
    end = _on_plane(algo, base, 1.0)
    end.step = 1.0
    sigma = 0.4

    def error(width):
        lower = (sigma - 0.3 * width, _on_plane(algo, base, sigma - 0.3 * width))
        upper = (sigma + 0.7 * width, _on_plane(algo, base, sigma + 0.7 * width))
        q, lam = algo.interpolate(base, end, sigma, lower, upper)
        assert algo.metric.inner(base.tq, base.tl, q - base.q, lam - base.lam) == \
            pytest.approx(sigma, rel=1e-12)
        exact = _on_plane(algo, base, sigma)
        return algo.metric.norm(q - exact.q, lam - exact.lam)

    e1, e2 = error(0.2), error(0.1)
    assert e1 < 1e-4
    assert math.log2(e1 / e2) == pytest.approx(4.0, abs=0.3)
    # narrower than the step, it is far better than the step's own interpolant
    qa, la = algo.interpolate(base, end, sigma)
    exact = _on_plane(algo, base, sigma)
    assert e2 < 1e-2 * algo.metric.norm(qa - exact.q, la - exact.lam)
