"""The eigen studies at a cheap resolution: what they count, not what they time."""

import numpy as np
import pytest

from peelcont.linalg.small_eigen import _reduce


def test_eigen_count_study_takes_no_fallback_on_the_issue_18_scene(tmp_path):
    """The cliff scene of issue 18 (penalty-stiff) and gecko, a few points with k = 3,
    5 and 10: every call answered by an iterative method, none by the LAPACK fallback,
    a few block-iteration steps per call."""
    from studies import eigen_count

    cliff = tmp_path / "cliff.toml"
    cliff.write_text(eigen_count.CLIFF)
    for source in ("gecko", cliff):
        res = eigen_count.scan(source, ks=(3, 5, 10), steps=4, rounds=1)
        for k, r in res.items():
            c = r["counts"]
            assert r["points"] == 5 and c["calls"] >= r["points"]
            assert c["fallback"] == 0 and c["dense"] == 0
            assert c["warm"] + c["second_guess"] >= r["points"] - 1
            assert c["block_iterations"] <= 5 * c["calls"]
            assert r["ms_per_point"] > 0
        text = eigen_count.format_scan("x", res)
        assert "ms/point" in text and len(text.splitlines()) == 2 + len(res)


@pytest.mark.parametrize("p", [1, 3, 5, 12])
def test_the_pencil_study_solves_the_same_pencils(p):
    """The study's ``scipy.linalg.eigh`` variant against the hand-written kernel: the same
    Ritz values, M-orthonormal coefficients, and the same rank test."""
    from studies.eigen_pencil import reduce_eigh

    rng = np.random.default_rng(p)
    X = rng.standard_normal((p, p + 4)) * np.logspace(0, 4, p)[:, None]
    M = X @ X.T
    G = rng.standard_normal((p, p))
    H = (G + G.T) * np.outer(np.logspace(0, 4, p), np.logspace(0, 4, p))
    th1, C1 = np.zeros(p), np.zeros((p, p + 1))
    th2, C2 = np.zeros(p), np.zeros((p, p + 1))
    assert _reduce(np.triu(M), np.triu(H), th1, C1)
    assert reduce_eigh(np.triu(M), np.triu(H), th2, C2)
    np.testing.assert_allclose(th2, th1, rtol=1e-10, atol=1e-12 * np.abs(th1).max())
    np.testing.assert_allclose(C2[:, :p].T @ M @ C2[:, :p], np.eye(p), atol=1e-9)
    if p > 1:
        X[-1] = X[0] * (1 + 1e-12)
        Ms = X @ X.T
        assert not reduce_eigh(np.triu(Ms), np.triu(Ms), th2, C2)
        assert not _reduce(np.triu(Ms), np.triu(Ms), th1, C1)
