"""Finite-difference checks of a gradient and a banded tangent, entry by entry.

What is compared
----------------
At nodal displacements ``u`` the model gives an energy Π(u), its gradient R(u) and the
tangent K(u) in lower banded storage (half-bandwidth ``kd``). Every column of K is
compared with the central difference of R along its DOF, *every* row of it, so that an
entry outside the band (which the storage cannot hold) shows as an error as well
(:func:`tangent_checks` does this in ``2 kd + 1`` colored passes and re-checks a failing
color column by column to name the entry); every entry of R is compared with the
central difference of Π along its DOF alone (:func:`gradient_checks`).

Scaling
-------
DOFs are measured in their natural sizes ``a_i`` (a length for displacements, an angle
for rotations, see :func:`peelcont.verify.states.dof_scales`), i.e. the checks are done
on the scaled Jacobian ``K̃_ij = a_i K_ij a_j`` and gradient ``R̃_i = a_i R_i``, whose
entries all carry the unit of energy. The error of entry (i, j) is reported relative to
its column's scale ``S_j = max_i |K̃_ij|`` (or the differences', if larger: a column the
tangent misses entirely is not measured against zero), the gradient's relative to
``S_R = max(max_i |R̃_i|, max_j S_j)``: at an equilibrium R is small and the tangent's
scale is the size of the forces a natural displacement causes.

The step: best of several, two at a time
----------------------------------------
Each entry is differenced at the relative steps ``η_k`` (default 1e-1 … 1e-8, step
``η_k a_j``). A central difference errs by truncation ``≈ η² a² |∂³|/6`` and by
rounding ``≈ ε_R / (η a)``; no single step suits every entry (the Lennard-Jones law
varies on ``gap/9`` at a compressed gap; rounding dominates small steps where R is a
sum of large cancelling terms). The error of an entry is the smallest over *pairs* of
consecutive estimates, each pair counted by its worse member::

    e_ij = min over pairs (P, P') of max(|K̃_ij − P|, |K̃_ij − P'|) / S_j

where the pairs are consecutive central differences ``(D_k, D_k+1)`` and consecutive
Richardson extrapolations of them (``X_k = D_k+1 + (D_k+1 − D_k)/99``, the h² term
removed: at the larger steps, where rounding is smallest, truncation then no longer
limits). Taking the best *single* estimate instead would let a wrong entry pass when a
difference's truncation error happens to cross it at one step; requiring two estimates a
decade apart to agree with K excludes that: their truncation differs a hundredfold
(ten-thousandfold for X), so if both are within ``e`` of K, K is within about ``2 e``
of the derivative. Steps at which a perturbed state is inadmissible (a quadrature point
would penetrate) or not finite count as infinitely wrong.

Tolerance
---------
:data:`DEFAULT_TOLERANCE` = 1e-6 on ``e_ij``. Why a correct tangent stays below it:
with ``ε = 2.2e-16`` and a cancellation factor κ (how much larger the terms summed into
an entry of R are than the column's scale), rounding at step η is ``κ ε / η``;
truncation of the Richardson estimate is ``O(η⁴ (a/ℓ_f)⁴)`` with ``ℓ_f`` the length on
which the law varies (at the smallest gap checked, 0.6 r0, ``ℓ_f ≈ 0.6 r0 / 9``; with
``a = r0`` and η = 1e-3 this is ~1e-7 for the plain difference, ~1e-9 extrapolated).
For κ up to 1e4 some pair in 1e-2 … 1e-8 is good to ~1e-8. The step 1e-1 is there for
the columns where κ is far larger: a node whose sections are almost all beyond a
cutoff has an adhesion column many orders below the forces summed into its rows (the
neighbouring element's, still inside the band), so every step small enough for the
plain difference is rounding-limited; the Richardson pair from 1e-1 and 1e-2 is not. The largest κ met is at
near-vertical sections of a stiff strip, where the closed-form adhesion divides
differences of V by cos θ (docs/theory.md §5): the measured worst correct-tangent error
there is 1.3e-7 (an E = 1e6·E0 strip of 30 elements standing on its end); over the 8
kernel combinations, Gauss points 1 and 16, a 10 nm cutoff, E/E0 = 1/30 … 1e6 and the
built-in scenes it is at most 1.8e-8 elsewhere (``python -m peelcont.verify.survey``).
Columns below the rounding level
--------------------------------
A column's scale is taken no smaller than ``COLUMN_FLOOR`` = 1e-8 of the largest column
scale of its part (total or adhesion): with the tolerance 1e-6, an entry is then checked
to an absolute 1e-14 of the part's largest column at least, a few dozen ulps of its
largest entries, below which no Newton step, inertia or eigenvalue can tell a tangent
from another. Without the floor a column whose adhesion part almost vanishes would be
checked against its own size, which differences of the assembled residual cannot
resolve where a quadrature point lies very close to the far end of a cutoff's switch
band: the switch vanishes there with four derivatives and varies on that distance, so
that every step long enough to escape rounding has a truncation error of the column's
size (docs/verify.md). A wrong formula still fails wherever its entry is more than
``COLUMN_FLOOR`` of the largest column, which for every kernel includes its states
inside the band.

Why 1e-6 is strict enough: an entry wrong by 2e-6 of its column's scale fails, while a
wrong formula errs by O(1) of an entry; entries below 1e-6 of their column do not
change a Newton step measurably. The same tolerance serves the gradient (one
derivative lower: the truncation of Π's difference is the tangent's, its rounding is
``ε |Π| / (η a)`` against ``S_R``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Relative FD steps η (times each DOF's natural size), largest first.
DEFAULT_STEPS = (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)
#: Largest accepted normalised error of an entry (argued in the module docstring).
DEFAULT_TOLERANCE = 1e-6
#: A column's scale is at least this fraction of the largest column scale of its part
#: (module docstring, "Columns below the rounding level").
COLUMN_FLOOR = 1e-8


@dataclass(frozen=True)
class EntryError:
    """The worst entry of one check.

    Attributes
    ----------
    error : float
        Its normalised error (``inf`` if no pair of steps gave a finite difference).
    row, column : int
        Global DOF indices (−1 where not applicable: the gradient has no column, the
        ∂R/∂λ column is λ's).
    step : float
        The larger relative step η of the pair that gave ``error`` (nan if none).
    """

    error: float
    row: int = -1
    column: int = -1
    step: float = math.nan

    def worse(self, other: "EntryError") -> "EntryError":
        """The larger of the two (``inf`` and nan rank highest)."""
        a = self.error if math.isfinite(self.error) else math.inf
        b = other.error if math.isfinite(other.error) else math.inf
        return other if b > a else self


NO_ERROR = EntryError(0.0)


def band_column(band: np.ndarray, j: int, n: int) -> np.ndarray:
    """Column j of the symmetric matrix stored as lower band ``band[i − j, j] = K_ij``."""
    kd = band.shape[0] - 1
    col = np.zeros(n)
    lo, hi = max(j - kd, 0), min(j + kd, n - 1)
    col[j:hi + 1] = band[: hi + 1 - j, j]
    for i in range(lo, j):
        col[i] = band[j - i, i]
    return col


def pair_error(estimates: np.ndarray, exact: np.ndarray):
    """Per entry, the best two-step error and the index k of its larger step.

    ``estimates`` is (n_steps, n): central differences at steps a decade apart (non-
    finite entries count as infinitely wrong), ``exact`` (n,). The candidates are the
    pairs of consecutive differences ``(D_k, D_k+1)`` and of consecutive Richardson
    extrapolations ``(X_k, X_k+1)`` with ``X_k = D_k+1 + (D_k+1 − D_k)/99`` (the h²
    term removed); each pair counts by its worse member, the best pair wins.
    """
    e = np.abs(estimates - exact[None, :])
    e[~np.isfinite(e)] = np.inf
    pair = np.maximum(e[:-1], e[1:])
    if estimates.shape[0] >= 3:
        with np.errstate(invalid="ignore"):
            x = estimates[1:] + (estimates[1:] - estimates[:-1]) / 99.0
        ex = np.abs(x - exact[None, :])
        ex[~np.isfinite(ex)] = np.inf
        pair_x = np.maximum(ex[:-1], ex[1:])  # X_k, X_k+1 use D_k … D_k+2: step k
        pair[: pair_x.shape[0]] = np.minimum(pair[: pair_x.shape[0]], pair_x)
    k = np.argmin(pair, axis=0)
    return pair[k, np.arange(exact.size)], k


@dataclass(frozen=True)
class PartCheck:
    """Checks of one part (``"total"`` or ``"adhesion"``) at one state.

    Attributes
    ----------
    part : str
    gradient : EntryError
        R against the difference of Π.
    tangent : EntryError
        K against the difference of R, every row of every column.
    outside_band : EntryError
        The worst entry outside a column's band (the tangent holds zero there) found
        by the column-by-column diagnosis; zero when the colored pass found nothing
        (see :func:`tangent_checks`).
    gradient_scale : float
        ``S_R`` (scaled, energy units).
    """

    part: str
    gradient: EntryError
    tangent: EntryError
    outside_band: EntryError
    gradient_scale: float


def column_scales(band: np.ndarray, a: np.ndarray) -> np.ndarray:
    """``max_i |a_i K_ij a_j|`` of every column j of the lower-banded ``band``."""
    kd, n = band.shape[0] - 1, band.shape[1]
    s = np.zeros(n)
    for d in range(kd + 1):
        m = n - d
        v = np.abs(band[d, :m]) * a[:m] * a[d:]   # K[j + d, j] = K[j, j + d]
        s[:m] = np.maximum(s[:m], v)
        s[d:] = np.maximum(s[d:], v)
    return s


def _differences(evaluate, u0, direction, eta, parts):
    """Scaled central differences ``a_i (R_i(u0 + η d) − R_i(u0 − η d)) / (2 η)`` at
    every step η for every part, nan where a perturbed state is not admissible."""
    n = u0.size
    d = {p: np.full((eta.size, n), np.nan) for p in parts}
    for k, e in enumerate(eta):
        plus = evaluate(u0 + e * direction)
        minus = evaluate(u0 - e * direction)
        for p in parts:
            if plus[p] is not None and minus[p] is not None:
                d[p][k] = (plus[p] - minus[p]) / (2 * e)
    return d


def _normalised(err, scale):
    """``err / scale`` entry by entry; 0 where both the error and the scale are 0."""
    out = np.full(err.shape, np.inf)
    pos = scale > 0
    out[pos] = err[pos] / scale[pos]
    out[~pos & (err == 0)] = 0.0
    return out


def column_by_column(evaluate, u0, base, a, eta, columns):
    """Exhaustive check of the given tangent columns: each differenced alone, every row.

    Returns ``({part: worst EntryError}, {part: worst EntryError outside the band})``.
    """
    n = u0.size
    parts = list(base)
    worst = {p: NO_ERROR for p in parts}
    outside = {p: NO_ERROR for p in parts}
    rows = np.arange(n)
    for j in columns:
        direction = np.zeros(n)
        direction[j] = a[j]
        d = _differences(evaluate, u0, direction, eta, parts)
        for p in parts:
            band = base[p][1]
            kd = band.shape[0] - 1
            kcol = band_column(band, j, n) * a * a[j]
            dcol = d[p] * a[None, :]
            finite = np.all(np.isfinite(dcol), axis=1)
            s = float(np.max(np.abs(kcol)))
            if finite.any():
                s = max(s, float(np.median(np.max(np.abs(dcol[finite]), axis=1))))
            s = max(s, COLUMN_FLOOR * float(np.max(column_scales(band, a))))
            err, k = pair_error(dcol, kcol)
            err = _normalised(err, np.full(n, s))
            i = int(np.argmax(err))
            worst[p] = worst[p].worse(EntryError(float(err[i]), i, int(j), float(eta[k[i]])))
            ef = np.where(np.abs(rows - j) > kd, err, -1.0)
            i = int(np.argmax(ef))
            if ef[i] >= 0:
                outside[p] = outside[p].worse(
                    EntryError(float(ef[i]), i, int(j), float(eta[k[i]])))
    return worst, outside


def tangent_checks(evaluate, u0, base, a, eta, tolerance):
    """Every tangent column against differences of R, in ``2 kd + 1`` colored passes.

    Columns ``j ≡ c (mod 2 kd + 1)`` are perturbed together. Row i of R depends only on
    DOFs within ``kd`` of i if the tangent's band is right, and exactly one column of a
    color is that close to each row (its *owner*), so row i of the colored difference
    is the difference of the single entry (i, owner): the same numbers as differencing
    each column alone, for ``2 kd + 1`` instead of ``n`` perturbations. An entry
    outside the band (a coupling the storage cannot hold) adds to some row's
    difference and shows as an error there; every color with an error above
    ``tolerance`` is then re-checked column by column (:func:`column_by_column`), which
    names the entry exactly.

    Returns ``{part: (worst EntryError, worst outside-band EntryError, column scales)}``.
    """
    n = u0.size
    parts = list(base)
    kd = base[parts[0]][1].shape[0] - 1
    period = 2 * kd + 1
    rows = np.arange(n)
    scales = {p: column_scales(base[p][1], a) for p in parts}
    worst = {p: NO_ERROR for p in parts}
    failing = {p: [] for p in parts}
    for c in range(min(period, n)):
        members = np.arange(c, n, period)
        direction = np.zeros(n)
        direction[members] = a[members]
        d = _differences(evaluate, u0, direction, eta, parts)
        # the member of the color nearest to each row (ties cannot occur: period odd)
        owner = members[np.clip(np.rint((rows - c) / period).astype(int), 0,
                                members.size - 1)]
        near = np.abs(rows - owner) <= kd
        for p in parts:
            band = base[p][1]
            lo = np.minimum(rows, owner)
            dist = np.abs(rows - owner)
            exact = np.where(near, band[np.minimum(dist, kd), lo], 0.0) * a * a[owner]
            est = d[p] * a[None, :]
            # each owner's scale: its column's, or its rows' differences if larger
            # (median over the steps with finite differences)
            fd = np.full((eta.size, n), np.nan)
            for k in range(eta.size):
                if np.all(np.isfinite(est[k])):
                    m = np.zeros(n)
                    np.maximum.at(m, owner, np.abs(est[k]))
                    fd[k] = m
            s = scales[p].copy()
            ok = np.all(np.isfinite(fd), axis=1)
            if ok.any():
                s = np.maximum(s, np.median(fd[ok], axis=0))
            s = np.maximum(s, COLUMN_FLOOR * float(np.max(scales[p], initial=0.0)))
            err, k = pair_error(est, exact)
            err = _normalised(err, s[owner])
            i = int(np.argmax(err))
            e = EntryError(float(err[i]), i, int(owner[i]), float(eta[k[i]]))
            worst[p] = worst[p].worse(e)
            if not e.error <= tolerance:
                failing[p].append(members)
    out = {}
    for p in parts:
        outside = NO_ERROR
        if failing[p]:
            cols = np.unique(np.concatenate(failing[p]))
            w, o = column_by_column(evaluate, u0, {p: base[p]}, a, eta, cols)
            worst[p], outside = w[p], o[p]
        out[p] = (worst[p], outside, scales[p])
    return out


def gradient_checks(energy, u0, gradients, a, eta, scales):
    """Each entry of R against central differences of Π along its DOF alone.

    ``energy(u) -> {part: Π or None}``; ``gradients`` ``{part: R}`` at ``u0``;
    ``scales`` ``{part: S_R}``. Returns ``{part: worst EntryError}``.
    """
    n = u0.size
    parts = list(gradients)
    est = {p: np.full((eta.size, n), np.nan) for p in parts}
    u = u0.copy()
    for j in range(n):
        for k, e in enumerate(eta):
            h = e * a[j]
            u[j] = u0[j] + h
            plus = energy(u)
            u[j] = u0[j] - h
            minus = energy(u)
            for p in parts:
                if plus[p] is not None and minus[p] is not None:
                    est[p][k, j] = (plus[p] - minus[p]) / (2 * e)
        u[j] = u0[j]
    out = {}
    for p in parts:
        err, k = pair_error(est[p], np.asarray(gradients[p], dtype=float) * a)
        err = _normalised(err, np.full(n, scales[p]))
        i = int(np.argmax(err))
        out[p] = EntryError(float(err[i]), i, -1, float(eta[k[i]]))
    return out


def full_checks(evaluate, energy, u0, base, scales, steps=DEFAULT_STEPS,
                tolerance=DEFAULT_TOLERANCE):
    """Gradient and tangent checks of every part at ``u0``.

    Parameters
    ----------
    evaluate : callable
        ``evaluate(u) -> {part: R or None}``: the gradient (a copy) of each part at
        ``u``, None where ``u`` is not admissible.
    energy : callable
        ``energy(u) -> {part: Π or None}``.
    u0 : (n,) ndarray
    base : dict
        ``{part: (R, band)}`` at ``u0``: the gradient and lower banded tangent to check.
    scales : (n,) ndarray
        Natural size ``a_j`` of each DOF.
    steps : sequence of float
        Relative steps η, at least two.
    tolerance : float
        Above it, a color of the tangent check is re-checked column by column.

    Returns
    -------
    dict of part to :class:`PartCheck`
    """
    u0 = np.asarray(u0, dtype=float)
    a = np.asarray(scales, dtype=float)
    eta = np.asarray(steps, dtype=float)
    tangents = tangent_checks(evaluate, u0, base, a, eta, tolerance)
    g_scale = {p: max(float(np.max(np.abs(base[p][0] * a))), float(np.max(tangents[p][2])))
               for p in base}
    grads = gradient_checks(energy, u0, {p: base[p][0] for p in base}, a, eta, g_scale)
    return {p: PartCheck(p, grads[p], tangents[p][0], tangents[p][1], g_scale[p])
            for p in base}


def column_check(fun, x0, exact, row_scales, x_scale, steps=DEFAULT_STEPS):
    """One column ``exact ≈ d fun / dx`` at ``x0`` (e.g. ∂R/∂λ), rows scaled by
    ``row_scales`` and x by ``x_scale``; ``fun`` returns None where not admissible.

    Returns the worst :class:`EntryError` (row = index into ``exact``).
    """
    eta = np.asarray(steps, dtype=float)
    exact = np.asarray(exact, dtype=float) * row_scales * x_scale
    est = np.full((eta.size, exact.size), np.nan)
    for k, e in enumerate(eta):
        h = e * x_scale
        plus, minus = fun(x0 + h), fun(x0 - h)
        if plus is not None and minus is not None:
            est[k] = (plus - minus) / (2 * h) * row_scales * x_scale
    finite = np.all(np.isfinite(est), axis=1)
    s = float(np.max(np.abs(exact))) if exact.size else 0.0
    if finite.any():
        s = max(s, float(np.median(np.max(np.abs(est[finite]), axis=1))))
    err, k = pair_error(est, exact)
    err = err / s if s > 0 else np.where(np.isfinite(err), 0.0, np.inf)
    if not err.size:
        return NO_ERROR
    i = int(np.argmax(err))
    return EntryError(float(err[i]), i, -1, float(eta[k[i]]))
