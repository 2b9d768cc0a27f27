"""The shifts of the block iteration: row shifts above the wanted Ritz values and a low
shift below the spectrum.

Each block vector is inverted with the factorization whose shift is nearest its Ritz
value (:mod:`peelcont.linalg.block_solve`). Besides the origin (the engine's LDLᵀ of K):

* *row shifts* just above wanted Ritz values, factored after the first step: σ_i =
  θ_i + ``ROW_SHIFT_FRACTION`` (θ_{i+1} − θ_i) for the k-th pair, and for any other wanted
  pair that the shifts so far serve slowly (``ROW_SHIFT_RATE``). A pair then converges
  at about |λ_i − σ_i| / |λ_j − σ_i|, λ_j the nearest eigenvalue outside the block: a
  few per cent of the rate from the origin alone on the gecko tangent. The shift above
  the k-th pair is τ: its factorization also counts the eigenvalues below τ, which
  certifies the result (:mod:`peelcont.linalg.certify`);
* a *low* shift just below the lowest Ritz value, certified below the spectrum by an
  LDLᵀ without negative pivot — only when K has a negative eigenvalue far below the
  others (past a snap the lowest one is about −0.2 while the next ones are ~1e-4: seen
  from any single shift below the spectrum those would all look alike).
"""

from __future__ import annotations

import math

from numba import njit

from peelcont.linalg.shifted_ldlt import _GROWTH, _eliminate5

#: Row shifts σ_i = θ_i + ROW_SHIFT_FRACTION (θ_{i+1} − θ_i) after the first step: near θ_i
#: for fast convergence, well below θ_{i+1}; for i = k − 1 (τ) below θ_k, an upper bound
#: of λ_k, so that K − τI counts k eigenvalues below τ and certifies the result.
ROW_SHIFT_FRACTION = 0.02
#: After the first step, a wanted pair that no shift serves at a rate below this (its
#: distance to the nearest shift over that of the largest Ritz value of the block) gets
#: a shift of its own, θ_i + ROW_SHIFT_FRACTION (θ_{i+1} − θ_i): one factorization, about
#: half a step's solves. Along the gecko branch 0.03 needs a quarter fewer of
#: these factorizations than 0.01 for a few more steps (at 0.05 the extra steps eat the
#: savings). This is the threshold for a block whose guards are fixed vectors.
ROW_SHIFT_RATE = 0.03
#: The threshold of ``ROW_SHIFT_RATE`` for a block whose guards the guess carried (kept
#: from the previous call, :mod:`peelcont.linalg.subspace`). The largest Ritz value is
#: then a guard's near λ_k, well below the first eigenvalue outside the block that sets
#: the actual rate, so the measured rate overstates it: along the gecko branch pairs
#: below the k-th then need no shift of their own for the same steps, and with this
#: threshold τ's factorization is mostly the only one. (With fixed guards the largest
#: Ritz value lies far up the spectrum, and the measured rate is the one to act on.)
KEPT_GUARD_SHIFT_RATE = 0.3
#: Trial factorizations of K − σI while looking for a low shift below the spectrum.
LOW_SHIFT_TRIALS = 6
#: The low shift is used when the lowest Ritz value is negative and farther from zero
#: than the largest wanted one: the factorization of K itself would then favour the
#: eigenvalues just above the wanted ones over it.
LOW_SHIFT_RATIO = 1.0
#: Up to this growth an indefinite factorization still stands in for products with K
#: (K x = v + σ x): its backward error, about kd · ε · growth · ‖K‖, stays well below the
#: residual floor. The final test on explicit products catches any excess.
EXACT_GROWTH = 100.0
_EPS = 2.220446049250313e-16


@njit(cache=True, error_model="numpy")
def _low_shift(ab, norm, theta0, gap, lt):
    """σ < λ_min(K) with the LDLᵀ of K − σI (into ``lt``) certifying it; NaN if not found.

    θ0 is the lowest Ritz value of the guess, an upper bound of λ_min, and ``gap`` the
    distance to the next one. The search starts at σ = θ0 − 1e-3 gap — the lowest pair
    then converges at about 1e-3 per step — and moves 10× farther down after each
    failure. (A Ritz value from a guess within an angle δ of the eigenvector is within
    about δ² of it, far closer than its residual suggests: that weighs the guess's error
    in the stiff modes with their eigenvalues.) K has half-bandwidth 5, n > 10.
    """
    delta = 1e-3 * gap
    for _ in range(LOW_SHIFT_TRIALS):
        sigma = theta0 - delta
        scale = norm + abs(sigma)  # (shifted_ldlt's elimination, kd = 5)
        if not scale > 0.0:
            scale = 1.0
        neg, _ = _eliminate5(ab, sigma, _GROWTH * scale, lt)
        if neg == 0:
            return sigma
        delta *= 10.0
    return math.nan


@njit(cache=True, error_model="numpy")
def _add_row_shifts(ab, norm, theta, k, lts, sigmas, exact, nshift, shift_fraction,
                    shift_rate, tau_out, guards_bound):
    """Factor K − σ_i I just above the wanted Ritz values θ_i that the existing shifts
    serve slowly (always for i = k − 1: that σ is τ), unless θ_{i+1} − θ_i is at the
    rounding level, into the slots from ``nshift`` on. τ, its negative count (−1 if not
    factored or broken down) and its growth go into ``tau_out`` (three floats); returns
    the new number of shifts.

    ``guards_bound=False``: the guards' Ritz values are those of the block itself, not
    yet inverted (fixed vectors, possibly far up the spectrum), so the gap above the
    k-th pair is taken no wider than the one below it: σ_{k−1} then stays near θ_{k−1}
    and below λ_k, where it serves that pair and can certify it.
    """
    tiny = 1e3 * _EPS * norm
    last = theta[theta.size - 1]
    for i in range(k):
        gap = theta[i + 1] - theta[i]
        if not guards_bound and i == k - 1 and k >= 2 and theta[i] - theta[i - 1] > tiny:
            gap = min(gap, theta[i] - theta[i - 1])
        if not gap > tiny:
            continue
        t = theta[i]
        near = sigmas[0]
        for j in range(1, nshift):
            if abs(t - sigmas[j]) < abs(t - near):
                near = sigmas[j]
        rate = abs(t - near) / max(abs(last - near), tiny)
        if i < k - 1 and rate <= shift_rate:
            continue
        s = t + shift_fraction * gap
        scale = norm + abs(s)
        neg, growth = _eliminate5(ab, s, _GROWTH * scale, lts[nshift])
        growth = max(growth / scale, 1.0)
        if i == k - 1:
            tau_out[0], tau_out[1], tau_out[2] = s, neg, growth
        if neg >= 0:
            sigmas[nshift], exact[nshift] = s, growth <= EXACT_GROWTH
            nshift += 1
    return nshift
