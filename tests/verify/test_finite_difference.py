"""The entry-by-entry finite-difference machinery on a banded energy with a hand-derived
gradient and tangent (independent of the strip model)."""

from __future__ import annotations

import numpy as np
import pytest

from peelcont.verify.finite_difference import (
    band_column, column_scales, full_checks, pair_error, tangent_checks)

KD = 5
C = np.array([1.0, -0.5, 0.3, 0.7, 0.2, -0.4])


def energy(u):
    """Σ_e (c·u_e)⁴/4 + cos(u_{3e+2} − u_{3e+5}) + Σ_i u_i³/3 over 'elements' e that
    couple DOFs 3e … 3e+5, like the strip's (half-bandwidth 5)."""
    n_el = u.size // 3 - 1
    total = float(np.sum(u**3) / 3)
    for e in range(n_el):
        ue = u[3 * e: 3 * e + 6]
        total += (C @ ue) ** 4 / 4 + np.cos(ue[2] - ue[5])
    return total


def gradient_and_band(u):
    n = u.size
    R = u**2
    K = np.diag(2 * u)
    for e in range(n // 3 - 1):
        sl = slice(3 * e, 3 * e + 6)
        s = C @ u[sl]
        R[sl] += s**3 * C
        K[sl, sl] += 3 * s**2 * np.outer(C, C)
        d = u[3 * e + 2] - u[3 * e + 5]
        R[3 * e + 2] -= np.sin(d)
        R[3 * e + 5] += np.sin(d)
        for i, j, sign in ((2, 2, 1), (5, 5, 1), (2, 5, -1), (5, 2, -1)):
            K[3 * e + i, 3 * e + j] -= sign * np.cos(d)
    band = np.zeros((KD + 1, n))
    for d_ in range(KD + 1):
        band[d_, : n - d_] = np.diag(K, -d_)
    return R, band, K


@pytest.fixture
def state():
    rng = np.random.default_rng(3)
    return rng.uniform(-1, 1, 3 * 9)


def run(u, R, band, evaluate=None):
    evaluate = evaluate or (lambda v: {"total": gradient_and_band(v)[0]})
    return full_checks(evaluate, lambda v: {"total": energy(v)}, u,
                       {"total": (R, band)}, np.ones(u.size))["total"]


def test_band_column_is_the_dense_column(state):
    _, band, K = gradient_and_band(state)
    for j in range(state.size):
        assert np.array_equal(band_column(band, j, state.size), K[:, j])
    assert np.allclose(column_scales(band, np.ones(state.size)), np.abs(K).max(axis=0))


def test_correct_gradient_and_tangent_pass_far_below_tolerance(state):
    R, band, _ = gradient_and_band(state)
    pc = run(state, R, band)
    assert pc.gradient.error < 1e-9
    assert pc.tangent.error < 1e-9
    assert pc.outside_band.error == 0.0


def test_a_wrong_tangent_entry_is_named(state):
    R, band, K = gradient_and_band(state)
    bad = band.copy()
    bad[2, 7] += 1e-4 * np.abs(K[:, 7]).max()  # K[9, 7] and, by symmetry, K[7, 9]
    pc = run(state, R, bad)
    assert pc.tangent.error > 1e-5
    assert {pc.tangent.row, pc.tangent.column} == {7, 9}
    assert pc.gradient.error < 1e-9  # R itself is right


def test_a_wrong_gradient_entry_is_named(state):
    R, band, _ = gradient_and_band(state)
    R = R.copy()
    R[11] += 1e-4 * np.abs(R).max()
    pc = run(state, R, band)
    assert pc.gradient.error > 1e-5 and pc.gradient.row == 11


def test_a_coupling_outside_the_band_is_found_and_named(state):
    """R_3 depends on u_15 (12 DOFs away), which no banded tangent can hold: the colored
    pass sees it as an error of row 3, the column-by-column diagnosis names (3, 15)."""
    R, band, _ = gradient_and_band(state)

    def evaluate(v):
        r = gradient_and_band(v)[0]
        r[3] += 1e-3 * v[15]
        return {"total": r}

    pc = run(state, R, band, evaluate)
    assert pc.tangent.error > 1e-5
    assert (pc.tangent.row, pc.tangent.column) == (3, 15)
    assert (pc.outside_band.row, pc.outside_band.column) == (3, 15)


def test_colored_pass_equals_column_by_column(state):
    """With a correct band the colored differences are those of each column alone."""
    from peelcont.verify.finite_difference import column_by_column
    R, band, _ = gradient_and_band(state)
    ev = lambda v: {"total": gradient_and_band(v)[0]}  # noqa: E731
    eta = np.array([1e-2, 1e-3, 1e-4, 1e-5, 1e-6])
    a = np.ones(state.size)
    colored = tangent_checks(ev, state, {"total": (R, band)}, a, eta, 1e-6)["total"][0]
    single, _ = column_by_column(ev, state, {"total": (R, band)}, a, eta, range(state.size))
    assert colored.error == pytest.approx(single["total"].error, rel=1e-12)


def test_one_coinciding_step_does_not_pass_a_wrong_value():
    """A difference that crosses the wrong value at one step (truncation ∝ h²) does not
    make it pass: the pair rule needs two consecutive steps to agree with it."""
    true, wrong = 1.0, 1.0 + 1e-4
    h = np.array([1e-1, 1e-2, 1e-3, 1e-4])
    est = true + (h / 1e-2) ** 2 * (wrong - true)  # equals `wrong` at h = 1e-2
    est = est[:, None]
    err, _ = pair_error(est, np.array([wrong]))
    assert err[0] > 0.9e-4
    err, _ = pair_error(est, np.array([true]))
    assert err[0] < 1e-7


def test_a_column_below_the_rounding_level_is_measured_against_the_floor(state):
    """A DOF of tiny natural size gives a column of tiny scale (K̃_ij = a_i K_ij a_j),
    whose differences are rounding-limited at its own size: it is measured against
    COLUMN_FLOOR of the largest column instead (a correct tangent passes), and an entry
    wrong by half of a column at 1e-6 of the largest still fails."""
    from peelcont.verify.finite_difference import COLUMN_FLOOR

    R, band, K = gradient_and_band(state)
    a = np.ones(state.size)
    j = 10
    a[j] = 1e-13
    def evaluate(v):
        return {"total": gradient_and_band(v)[0]}
    def energy_(v):
        return {"total": energy(v)}
    ok = full_checks(evaluate, energy_, state, {"total": (R, band)}, a)["total"]
    assert ok.tangent.error < 1e-6
    # the column's own scale is below what its differences resolve: without the floor
    # its error would be far above the tolerance
    s = column_scales(band, a)
    assert s[j] < 1e-3 * COLUMN_FLOOR * s.max()

    a[j] = 1e-6
    bad = band.copy()
    bad[1, j] += 0.5 * np.abs(K[:, j]).max()  # K[j + 1, j], a half of the column's largest
    pc = full_checks(evaluate, energy_, state, {"total": (R, bad)}, a)["total"]
    assert pc.tangent.error > 1e-3
    assert {pc.tangent.row, pc.tangent.column} == {j, j + 1}
