"""Lowest eigenvalues of a symmetric banded matrix (stability diagnostics, SPEC §8).

The inertia decides stability and comes free with the LDLᵀ; the eigenvalues tell *how*
stable a state is (how close the path comes to a fold: the near-singular points of SPEC
§8). LAPACK's banded path (``dsbevx`` behind :func:`scipy.linalg.eig_banded` with
``select='i'``) first reduces the band to tridiagonal form, which costs O(n² kd) — about
6 ms at n = 900, kd = 5 — so the few lowest eigenvalues come from shift-invert Lanczos on
the LDLᵀ (:mod:`peelcont.linalg.lanczos`, about 0.4 ms at n = 900), with LAPACK as the
fallback where Lanczos does not converge and for small matrices.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from peelcont.linalg.lanczos import lowest_eigenvalues_lanczos

#: Below this size LAPACK is as fast and Lanczos has too little room.
LANCZOS_MIN_SIZE = 60
#: Lanczos is used for at most this many lowest eigenvalues.
LANCZOS_MAX_COUNT = 10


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
    if n >= LANCZOS_MIN_SIZE and k <= LANCZOS_MAX_COUNT and ab.shape[0] > 1:
        vals = lowest_eigenvalues_lanczos(ab, k)
        if vals is not None:
            return vals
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
    if index < LANCZOS_MAX_COUNT:
        return float(lowest_eigenvalues(ab, index + 1)[index])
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
