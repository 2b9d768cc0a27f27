"""One factorization of the banded tangent that serves every use of it.

The corrector factors K_qq once per Newton iteration (and once at each accepted point);
that one factorization gives the two bordered solves, the inertia (stability, theory §8)
and the sign of det K (branch-point test). :func:`factor_symmetric_banded` returns

* :class:`LDLTFactorization` — the banded LDLᵀ of :mod:`peelcont.linalg.ldlt`, normally;
* :class:`BandedLUFactorization` — LAPACK's partially pivoted banded LU (``dgbtrf``)
  when the LDLᵀ reports a breakdown (a zero or tiny pivot with entries left to
  eliminate, i.e. large element growth). Its inertia is then counted from the
  eigenvalues (``eig_banded`` restricted to (−∞, 0]), which costs more but only happens
  on this rare path.

Both expose the same small interface: ``n``, ``kd``, ``method``, ``negative_count``,
``det_sign``, ``pivot_ratio``, ``solve(b)`` and ``null_vector()``.
"""

from __future__ import annotations

import logging

import numpy as np
from scipy.linalg import lapack

from peelcont.linalg.banded import bandwidth_of, symmetric_to_general_banded
from peelcont.linalg.eigen import count_negative_eigenvalues
from peelcont.linalg.ldlt import (band_norm_inf, ldlt_backward_inplace, ldlt_factor_banded,
                                  ldlt_forward_inplace, ldlt_solve_inplace)

logger = logging.getLogger(__name__)

#: Element growth ``w² / |d|`` of one LDLᵀ elimination step above ``GROWTH_LIMIT · ‖K‖∞``
#: counts as a breakdown. For a positive definite K the growth never exceeds ‖K‖∞, and a
#: mildly indefinite tangent (a few negative eigenvalues past a snap) stays within a few
#: orders of magnitude; 1e8 leaves the backward error of the solves around 1e-8 relative
#: in the worst accepted case, which Newton absorbs, while a genuinely tiny pivot in the
#: middle of the band (growth ~ 1/eps) is caught.
GROWTH_LIMIT = 1e8


def _as_rhs(b):
    b = np.array(b, dtype=float, copy=True)
    vector = b.ndim == 1
    return (b.reshape(-1, 1) if vector else np.ascontiguousarray(b)), vector


class LDLTFactorization:
    """K = L D Lᵀ of a symmetric banded matrix, no pivoting.

    Attributes
    ----------
    ab : (kd + 1, n) ndarray
        The factored matrix (a reference, kept for residuals in iterative refinement;
        it must not be modified while the factorization is in use).
    lt : (n, kd + 1) ndarray
        The factor: ``lt[j, 0] = d_j``, ``lt[j, i] = L[j + i, j]``.
    pivots : (n,) ndarray
        The diagonal D (a view of ``lt[:, 0]``).
    negative_count : int
        Number of negative pivots = number of negative eigenvalues of K (Sylvester).
    zero_pivots : ndarray of int
        Indices of exactly zero pivots (K exactly singular, with nothing left to
        eliminate below them); ``regularized`` is their number. They were replaced by
        ``eps · ‖K‖∞`` (eps if K = 0), as in the LU fallback: the factorization is then
        exact for a matrix within rounding of K, solves stay finite, and the deflated
        bordered solvers stay accurate (they always deflate these pivots).
    det_sign : int
        Sign of det of the factored matrix, (−1)^negative_count.
    pivot_ratio : float
        min |d_j| / max |d_j| (0 if a pivot was regularized): a cheap indicator of
        near-singularity (≈ 1/cond(K) when L is well conditioned); the bordered solver
        deflates pivots below a threshold.
    """

    method = "ldlt"

    def __init__(self, lt, norm, ab, negative, zero_pivots, dmin, dmax):
        self.ab = ab
        self.lt = lt
        self.n = lt.shape[0]
        self.kd = lt.shape[1] - 1
        self.norm = norm
        self.pivots = lt[:, 0]
        self.zero_pivots = np.asarray(zero_pivots, dtype=np.int64)
        self.regularized = int(self.zero_pivots.size)
        self.negative_count = int(negative)
        self.det_sign = -1 if negative % 2 else 1
        self.pivot_ratio = (float(dmin / dmax) if dmax > 0 and not self.regularized
                            else 0.0)

    def forward(self, b: np.ndarray) -> np.ndarray:
        """L⁻¹ b for b of shape (n, k) (a new array)."""
        out = np.array(b, dtype=float, copy=True, order="C")
        ldlt_forward_inplace(self.lt, out)
        return out

    def backward(self, z: np.ndarray) -> np.ndarray:
        """L⁻ᵀ z for z of shape (n, k) (a new array)."""
        out = np.array(z, dtype=float, copy=True, order="C")
        ldlt_backward_inplace(self.lt, out)
        return out

    def solve(self, b: np.ndarray) -> np.ndarray:
        """K⁻¹ b for b of shape (n,) or (n, k) (huge when K is nearly singular: the
        bordered solver's deflation is what copes with that)."""
        out, vector = _as_rhs(b)
        ldlt_solve_inplace(self.lt, out)
        return out[:, 0] if vector else out

    def null_vector(self) -> np.ndarray:
        """Approximate null vector φ = L⁻ᵀ e_j at the smallest pivot j, unit 2-norm.

        K φ = d_j L e_j, so ‖K φ‖ = |d_j| ‖L e_j‖: small exactly when K is nearly singular.
        """
        j = int(np.argmin(np.abs(self.pivots)))
        e = np.zeros((self.n, 1))
        e[j, 0] = 1.0
        ldlt_backward_inplace(self.lt, e)
        phi = e[:, 0]
        return phi / np.linalg.norm(phi)


class BandedLUFactorization:
    """Partially pivoted banded LU (LAPACK ``dgbtrf``) of a symmetric banded matrix.

    The fallback when the LDLᵀ breaks down. An exactly zero diagonal entry of U (LAPACK
    ``info > 0``) is replaced by ``eps · ‖K‖∞`` so that solves stay finite: the result is
    then the exact factorization of a matrix within rounding of K, which is all the
    deflated bordered solver (Govaerts' BED, :mod:`peelcont.linalg.bordered`) needs to stay
    accurate at an exactly singular K. ``det_sign`` is the sign of det of that factored
    matrix (U's diagonal and the row interchanges), consistent with the solves.
    """

    method = "lu"

    def __init__(self, ab: np.ndarray, norm: float):
        self.kd = bandwidth_of(ab)
        self.n = ab.shape[1]
        self.norm = norm
        self.ab = ab
        gen = symmetric_to_general_banded(ab)
        lub, piv, info = lapack.dgbtrf(gen, self.kd, self.kd, overwrite_ab=1)
        if info < 0:  # pragma: no cover - an argument error is a bug
            raise ValueError(f"dgbtrf: illegal argument {-info}")
        diag_row = 2 * self.kd
        udiag = lub[diag_row]
        self.regularized = int(np.count_nonzero(udiag == 0.0))
        if self.regularized:
            udiag[udiag == 0.0] = np.finfo(float).eps * (norm if norm > 0 else 1.0)
        self.lub, self.piv = lub, piv
        a = np.abs(udiag)
        self.pivot_ratio = (float(a.min() / a.max()) if a.max() > 0 and not self.regularized
                            else 0.0)
        swaps = int(np.count_nonzero(piv != np.arange(self.n)))  # scipy: 0-based
        u_neg = int(np.count_nonzero(udiag < 0.0))
        # sign of det of the (regularized) factored matrix: U's diagonal and the row swaps
        self.det_sign = -1 if (swaps + u_neg) % 2 else 1
        self._negative = None

    @property
    def negative_count(self) -> int:
        """Number of negative eigenvalues, counted from ``eig_banded`` (O(n² kd), rare)."""
        if self._negative is None:
            self._negative = count_negative_eigenvalues(self.ab)
        return self._negative

    def solve(self, b: np.ndarray) -> np.ndarray:
        """K⁻¹ b for b of shape (n,) or (n, k)."""
        out, vector = _as_rhs(b)
        x, info = lapack.dgbtrs(self.lub, self.kd, self.kd, out, self.piv)
        if info != 0:  # pragma: no cover - an argument error is a bug
            raise ValueError(f"dgbtrs: illegal argument {-info}")
        return x[:, 0] if vector else x

    def null_vector(self) -> np.ndarray:
        """Approximate null vector by two steps of inverse iteration from a fixed start."""
        x = np.linspace(1.0, 2.0, self.n)
        for _ in range(2):
            x = self.solve(x)
            x /= np.linalg.norm(x)
        return x


def factor_symmetric_banded(ab: np.ndarray, *, growth_limit: float = GROWTH_LIMIT,
                            method: str = "auto"):
    """Factor a symmetric banded matrix for solves, inertia and det sign.

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
        K in lower banded storage (not modified).
    growth_limit : float
        Relative element-growth bound of the LDLᵀ (see :data:`GROWTH_LIMIT`).
    method : {"auto", "ldlt", "lu"}
        "auto" tries LDLᵀ and falls back to LU on breakdown; "lu" forces the fallback
        (for tests and comparisons); "ldlt" raises on breakdown.

    Returns
    -------
    LDLTFactorization or BandedLUFactorization
    """
    if method not in ("auto", "lu", "ldlt"):
        raise ValueError(f"unknown factorization method {method!r}")
    ab = np.ascontiguousarray(ab, dtype=float)
    if ab.ndim != 2:
        raise ValueError("banded storage must be a 2-D array (kd + 1, n)")
    if method != "lu":
        lt, status, norm, neg, zeros, dmin, dmax = ldlt_factor_banded(ab, growth_limit)
        if status == -1:
            return LDLTFactorization(lt, norm, ab, neg, zeros, dmin, dmax)
        if status == -2:
            raise FloatingPointError("the tangent has non-finite entries")
        if method == "ldlt":
            raise np.linalg.LinAlgError(f"LDLᵀ breakdown at column {status}")
        logger.debug("LDLT breakdown at column %d of %d; falling back to banded LU", status,
                     ab.shape[1])
    norm = float(band_norm_inf(ab))
    return BandedLUFactorization(ab, norm)

