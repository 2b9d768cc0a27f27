"""The engine's eigenpairs from its own factorization (factored_lowest_eigenpairs): the
results of lowest_eigenpairs bit for bit, and a non-finite guess gives no wrong answer."""

import numpy as np
import pytest

from peelcont.linalg import factor_symmetric_banded
from peelcont.linalg.eigen import factored_lowest_eigenpairs, lowest_eigenpairs
from peelcont.linalg.eigensolver import EigenCounts
from tests.linalg.matrices import banded, beam_like, random_banded


def _case(shift=None):
    """K of a beam-like band (definite) or a random indefinite band, its LDLᵀ
    factorization and guesses from a nearby matrix (k rows and k + 1 with a guard)."""
    if shift is None:
        A = beam_like(300, seed=11)
        B = A + 1e-3 * (beam_like(300, 12) - beam_like(300, 13))
    else:
        A = random_banded(200, 5, 3, shift)
        B = A + 1e-3 * random_banded(200, 5, 10)
    ab, near = banded(B, 5), banded(A, 5)
    fact = factor_symmetric_banded(ab)
    _, guess = lowest_eigenpairs(near, 3, with_guards=True)
    return ab, fact, guess


@pytest.mark.parametrize("shift", [None, 0.0])
@pytest.mark.parametrize("with_guards", [False, True])
def test_the_same_bits_as_lowest_eigenpairs(shift, with_guards):
    ab, fact, guess = _case(shift)
    assert fact.method == "ldlt"
    for g, second in ((guess, None), (guess[:3], guess), (None, None)):
        c1, c2 = EigenCounts(), EigenCounts()
        v1, w1 = lowest_eigenpairs(ab, 3, lt=fact.lt, negative=fact.negative_count,
                                   guess=g, second_guess=second, counts=c1,
                                   with_guards=with_guards)
        v2, w2 = factored_lowest_eigenpairs(fact, 3, guess=g, second_guess=second,
                                            counts=c2, with_guards=with_guards)
        assert np.array_equal(v1, v2) and np.array_equal(w1, w2)
        assert c1.to_dict() == c2.to_dict()


def test_the_factorization_norm_is_the_checked_one():
    """‖K‖∞ from the factorization is the norm lowest_eigenpairs computes itself (both
    add in band_norm_inf's order): the residual floor, and with it every result, is
    the same."""
    from peelcont.linalg.eigen import _check_inputs

    for shift in (None, 0.0):
        ab, fact, guess = _case(shift)
        assert _check_inputs(ab, 3, fact.lt, fact.negative_count, guess)[5] == fact.norm


def test_a_non_finite_guess_falls_back_to_a_certified_start():
    ab, fact, guess = _case()
    bad = guess.copy()
    bad[0, 5] = np.nan
    counts = EigenCounts()
    values, _ = factored_lowest_eigenpairs(fact, 3, guess=bad, counts=counts)
    reference, _ = lowest_eigenpairs(ab, 3)
    assert np.all(np.isfinite(values))
    np.testing.assert_allclose(values, reference, rtol=0, atol=1e-12 * fact.norm)
    assert counts.calls == 1 and counts.fallback == 0


def test_an_empty_guess_is_a_cold_start():
    ab, fact, guess = _case()
    c1, c2 = EigenCounts(), EigenCounts()
    v1, _ = factored_lowest_eigenpairs(fact, 3, guess=guess[:0], counts=c1)
    v2, _ = lowest_eigenpairs(ab, 3, lt=fact.lt, negative=fact.negative_count, counts=c2)
    assert np.array_equal(v1, v2) and c1.to_dict() == c2.to_dict()


@pytest.mark.parametrize("rows", [[0, 0, 1, 2], [0, 0, 0]])
def test_a_collapsing_block_takes_the_repairing_path_with_the_same_bits(rows):
    """A guess with a repeated row collapses the block: the stable point's direct
    iteration (definite_warm) hands it to the general driver, which repairs it, and the
    result is still lowest_eigenpairs' bit for bit."""
    from peelcont.linalg.eigen import TOLERANCE
    from peelcont.linalg.subspace import GENERAL, definite_warm

    ab, fact, guess = _case()
    g = np.ascontiguousarray(guess[rows])
    assert definite_warm(fact.ab, float(fact.norm), fact.lt, g, 3, TOLERANCE) is GENERAL
    c1, c2 = EigenCounts(), EigenCounts()
    v1, w1 = lowest_eigenpairs(ab, 3, lt=fact.lt, negative=fact.negative_count, guess=g,
                               counts=c1, with_guards=True)
    v2, w2 = factored_lowest_eigenpairs(fact, 3, guess=g, counts=c2, with_guards=True)
    assert np.array_equal(v1, v2) and np.array_equal(w1, w2)
    assert c1.to_dict() == c2.to_dict()


def test_the_stable_direct_iteration_is_the_driver_s():
    """definite_warm gives warm_prepared's arrays, iterations and count bit for bit."""
    from peelcont.linalg.eigen import TOLERANCE
    from peelcont.linalg.subspace import definite_warm, warm_prepared

    ab, fact, guess = _case()
    direct = definite_warm(fact.ab, float(fact.norm), fact.lt, guess, 3, TOLERANCE)
    full = warm_prepared(fact.ab, 3, guess, (fact.lt, 0.0, 0), fact.norm, TOLERANCE)
    expected = (full.values, full.vectors, full.rows, full.iterations, full.residuals,
                full.next_value, full.tau, full.tau_count, full.tau_growth)
    for a, b in zip(direct, expected):
        assert np.array_equal(a, b)
