"""Certification of Ritz pairs as the *lowest* eigenpairs, by an inertia count.

Ritz pairs (θ_i, y_i) with orthonormal y_i and residuals r_i = ‖K y_i − θ_i y_i‖₂ lie
within ρ = (Σ r_i²)^½ of k eigenvalues of K (Kahan's theorem for Rayleigh–Ritz: sorted
θ_i and sorted eigenvalues pair up within ρ). Whether those k are the lowest ones is
not something the residuals can tell — a guess without any component along the lowest
eigenvector converges just as well onto higher pairs —, but an inertia count can: one
LDLᵀ of K − τI with τ above θ_{k−1} + ρ counts the eigenvalues below τ (Sylvester).
"""

from __future__ import annotations

import math
import operator

import numpy as np

from peelcont.linalg.shifted_ldlt import shifted_ldlt

_EPS = 2.220446049250313e-16
#: Counts at most per certification. The first τ is halfway to the upper bound of the
#: (k+1)-th eigenvalue; a count above k there says only that this bound was loose (a
#: guard vector's Ritz value far above λ_k: a guard converges slowest), so the distance
#: d = τ − (θ_{k−1} + ρ) is bisected geometrically between the count's backward error
#: and the last d that counted too many.
CERTIFY_TRIALS = 8


def certify_lowest(ab, values, residuals, next_value, norm, tau=np.nan, tau_count=-1,
                   tau_growth=np.inf) -> bool:
    """Whether the Ritz values ``values`` (ascending; orthonormal Ritz vectors with
    residual norms ``residuals``) approximate the k *lowest* eigenvalues of K.

    With ρ² the sum of the squared residuals, k eigenvalues lie below θ_{k−1} + ρ; if
    K − τI has exactly k negative pivots for a τ above that (by more than the count's
    backward error), they are the lowest. A count already made (``tau``, ``tau_count``,
    ``tau_growth``, as :func:`~peelcont.linalg.shifted_ldlt.shifted_ldlt` returns them) is
    used if its τ qualifies; otherwise one is made halfway between θ_{k−1} + ρ and
    ``next_value``, an upper bound of the (k+1)-th eigenvalue, and where that counts more
    than k, again nearer θ_{k−1} + ρ (``CERTIFY_TRIALS``). Only a count of exactly k
    certifies: a τ too low can only fail, never certify a wrong set.
    """
    k = values.size
    kd = ab.shape[0] - 1
    r = np.asarray(residuals, dtype=float).tolist()
    rho = math.sqrt(math.fsum(map(operator.mul, r, r)))  # (Σ r², no Python loop)
    lo = float(values[-1]) + rho
    if not math.isfinite(lo):
        return False
    if tau_count == k and tau - lo > _margin(kd, norm, tau, tau_growth):
        return True
    hi = float(next_value)
    if not hi > lo:
        return False
    tau = lo + 0.5 * (hi - lo)
    empty = np.zeros((0, kd + 1))
    d_min = _margin(kd, norm, lo, 1.0)  # at or below it no count can certify
    for _ in range(CERTIFY_TRIALS):
        count, growth = shifted_ldlt(ab, tau, norm, empty)
        if count == k:
            return tau - lo > _margin(kd, norm, tau, growth)
        if 0 <= count < k:  # fewer eigenvalues below τ than Ritz values: no lower τ helps
            return False
        d = tau - lo  # more than k (or a breakdown): lower
        if not d > d_min:
            return False
        tau = lo + math.sqrt(d_min * d)
    return False


def _margin(kd: int, norm: float, t: float, growth: float) -> float:
    """The backward error of a count at t: how far above θ_{k−1} + ρ a τ must lie."""
    return (kd + 1) ** 2 * _EPS * growth * (norm + abs(t))
