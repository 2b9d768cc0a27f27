"""Lowest eigenvalues of a symmetric banded matrix (stability diagnostics, SPEC §8).

The inertia decides stability and comes free with the LDLᵀ; the eigenvalues tell *how*
stable a state is (how close the path comes to a fold: the near-singular points of SPEC
§8). LAPACK's banded path (``dsbevx`` behind :func:`scipy.linalg.eig_banded` with
``select='i'``) first reduces the band to tridiagonal form, which costs O(n² kd) — about
6 ms at n = 900, kd = 5 — so the engine computes eigenvalues only when asked
(``ContinuationOptions.n_eigenvalues``) and during the location of special points.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg


def lowest_eigenvalues(ab: np.ndarray, k: int) -> np.ndarray:
    """The ``k`` lowest eigenvalues (ascending) of K in lower banded storage.

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
    k : int
        Number of eigenvalues; clipped to n. ``k = 0`` returns an empty array.
    """
    n = ab.shape[1]
    k = min(int(k), n)
    if k <= 0:
        return np.empty(0)
    return eigenvalue_range(ab, 0, k - 1)


def eigenvalue_range(ab: np.ndarray, first: int, last: int) -> np.ndarray:
    """Eigenvalues with ascending indices ``first..last`` (0-based) of K."""
    ab = np.asarray(ab, dtype=float)
    if ab.shape[0] == 1:  # diagonal matrix: LAPACK's banded path needs kd >= 0 anyway
        return np.sort(ab[0])[first:last + 1]
    return scipy.linalg.eig_banded(ab, lower=True, eigvals_only=True, select="i",
                                   select_range=(first, last), check_finite=False)


def eigenvalue(ab: np.ndarray, index: int) -> float:
    """The eigenvalue of ascending index ``index`` (0 = lowest)."""
    return float(eigenvalue_range(ab, index, index)[0])


def count_negative_eigenvalues(ab: np.ndarray) -> int:
    """Number of negative eigenvalues by bisection in LAPACK (an independent check of the
    LDLᵀ inertia, and the inertia of the LU fallback)."""
    ab = np.asarray(ab, dtype=float)
    if ab.shape[0] == 1:
        return int(np.count_nonzero(ab[0] < 0.0))
    w = scipy.linalg.eig_banded(ab, lower=True, eigvals_only=True, select="v",
                                select_range=(-np.inf, 0.0), check_finite=False)
    return int(np.count_nonzero(w < 0.0))
