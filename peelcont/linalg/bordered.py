r"""Bordered systems with a banded symmetric block, solved in O(n).

The Riks/pseudo-arclength corrector and the tangent predictor solve

.. math::

    M \begin{bmatrix} x \\ y \end{bmatrix}
    = \begin{bmatrix} K & B \\ C^T & E \end{bmatrix}
      \begin{bmatrix} x \\ y \end{bmatrix}
    = \begin{bmatrix} f \\ g \end{bmatrix},

with K = K_qq (n × n, symmetric banded), B = R_λ, C = W t_q and E = w_λ² t_λ (border
width p = 1; wider borders work the same way). M is nonsingular on a regular branch,
through folds included, while K is singular *at* a fold. Three methods share one
factorization of K:

``"elimination"``
    Classic block elimination: V = K⁻¹[B f] (two solves), y = S⁻¹(g − Cᵀ K⁻¹ f) with the
    Schur complement S = E − Cᵀ K⁻¹ B, x = K⁻¹ f − K⁻¹ B y. Cheapest, but as K becomes
    singular K⁻¹B and K⁻¹f grow like 1/μ (μ the small eigenvalue) and x is their
    difference: the error grows like eps·cond(K) and the method fails outright at an
    exact fold.

``"deflated"``
    With the LDLᵀ factor, change variables z = Lᵀx. Then M is congruent to the
    *arrowhead* matrix [[D, L⁻¹B], [(L⁻¹C)ᵀ, E]]. Pivots d_i that are not small are
    eliminated exactly as above (this part is perfectly conditioned: it divides only by
    large pivots); the few pivots with |d_i| <= τ max|d| (τ = ``deflation_threshold``) are
    *kept* together with the border in a small dense system of size (#deflated + p),
    solved by LU with partial pivoting. At an exact fold the zero pivot sits in that
    small system next to the border that makes it nonsingular, so nothing is divided by
    it. Cost: three forward and one backward banded sweep, i.e. the same O(n kd) as plain
    elimination; with no pivot deflated the arithmetic *is* block elimination. Pivots
    that are small but above τ are followed by one step of iterative refinement (see
    :data:`REFINE_BELOW`), so accuracy does not dip between "regular" and "deflated". When the
    factorization is the LU fallback (no D to deflate), ``"deflated"`` uses Govaerts'
    BED instead.

``"bed"``
    Govaerts' deflated block elimination (W. Govaerts, SIAM J. Matrix Anal. Appl. 12
    (1991) 541–553), which needs only a backward-stable solver for K and Kᵀ (= K here):
    a first solution y₁ from the transposed Schur complement, then one correction
    (x, y₂) that restores accuracy. Four solves, any factorization.

Each call also returns the sign of det M, obtained from the same arithmetic (the product
of the signs of the eliminated pivots and of the determinant of the small system). It is
the branch-point test function of the continuation (docs/theory.md §8).

The choice: ``"deflated"`` is the engine's default because it costs the same as plain
elimination, stays accurate at and next to an exact fold (tested against dense solves
with exactly singular K), and gives det M without cancellation; BED is kept as the path
for the LU fallback and as an independent cross-check in the tests.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from peelcont.linalg.banded import banded_matvec
from peelcont.linalg.factorization import (GROWTH_LIMIT, LDLTFactorization,
                                           factor_symmetric_banded)
from peelcont.linalg.ldlt import (_all_finite, ldlt_bordered_scalar, ldlt_factor_bordered_scalar,
                                  ldlt_unit_corner)

#: Pivots with |d_i| <= DEFLATION_THRESHOLD · max|d| are kept in the small dense system.
#: Block elimination loses about log10(1/τ) digits in the directions of the eliminated
#: pivots; with τ = 1e-8 ≈ √eps every eliminated division keeps at least half the digits
#: *and* the loss is confined to components that the small system does not determine,
#: so in practice the solves stay accurate to ~1e-14 relative near a fold (tests).
DEFLATION_THRESHOLD = 1e-8

#: When the pivot ratio min|d|/max|d| is below REFINE_BELOW, the deflated solve is followed
#: by one step of iterative refinement (residual by a banded product, O(n kd)). Pivots
#: between τ and REFINE_BELOW are eliminated with a relative error up to eps/ratio (≤ 1e-8);
#: one refinement step squares that error away. Far from folds the ratio is above the
#: bound and the refinement costs nothing.
REFINE_BELOW = 1e-4

#: At most this many pivots are deflated (the smallest ones); the dense system stays tiny.
MAX_DEFLATED = 8

_EPS = np.finfo(float).eps


@dataclass(frozen=True)
class BorderedSolution:
    """Solution of a bordered system and what the solve learned about M.

    Attributes
    ----------
    x : (n,) ndarray
    y : (p,) ndarray
    det_sign : int
        Sign of det M (0 if the small system is exactly singular).
    rcond : float
        Reciprocal condition estimate of the small (Schur / deflated) system, relative
        to the size of the terms that formed it: ~eps means M is numerically singular.
    deflated : int
        Number of pivots kept in the small system (0: plain elimination arithmetic).
    method : str
        The method actually used ("elimination", "deflated" or "bed").
    """

    x: np.ndarray
    y: np.ndarray
    det_sign: int
    rcond: float
    deflated: int
    method: str
    known_finite: bool | None = field(default=None, repr=False, compare=False)
    #: (b̂, S): the forward sweep of the border column and the Schur complement of the
    #: fused solve (:func:`factor_solve_bordered`), with which :func:`solve_unit_corner`
    #: solves the same matrix for [0; 1]; None from any other path
    forward: tuple | None = field(default=None, repr=False, compare=False)
    #: The :class:`Deflation` of a deflated solve (what it learned of M, independent of
    #: the right-hand side), with which :func:`solve_unit_corner` solves the same matrix
    #: for [0; 1]; None from any other path
    deflation: "Deflation | None" = field(default=None, repr=False, compare=False)

    @classmethod
    def scalar(cls, x, y: float, det_sign: int, rcond: float, known_finite: bool,
               forward=None) -> "BorderedSolution":
        """A width-1 solution of the fused paths (nothing deflated, method "deflated"),
        filled into the instance dict: the frozen dataclass's own ``__init__`` sets each
        field through ``object.__setattr__``, and this runs up to three times a Newton
        step."""
        out = object.__new__(cls)
        out.__dict__.update(x=x, y=np.array([y]), det_sign=int(det_sign), rcond=float(rcond),
                            deflated=0, method="deflated", known_finite=bool(known_finite),
                            forward=forward, deflation=None)
        return out

    @property
    def finite(self) -> bool:
        """True if the solution is finite (``known_finite`` if the solver checked)."""
        if self.known_finite is not None:
            return self.known_finite
        return bool(np.all(np.isfinite(self.x)) and np.all(np.isfinite(self.y)))

    @property
    def singular(self) -> bool:
        """True if M is singular to working precision (rcond below 100 eps) or the
        solution is not finite. Next to a simple branch point M itself is singular, yet
        its solve may still be the best available (Newton, which re-evaluates the
        residual, decides): the corrector therefore only rejects non-finite solves."""
        return not (self.rcond > 100 * _EPS) or not self.finite


def _borders(B, C, E, G):
    B = np.asarray(B, dtype=float)
    C = np.asarray(C, dtype=float)
    B = B.reshape(B.shape[0], -1)
    C = C.reshape(C.shape[0], -1)
    p = B.shape[1]
    if C.shape != B.shape:
        raise ValueError("border column B and border row C must have the same shape")
    E = np.asarray(E, dtype=float).reshape(p, p)
    G = np.asarray(G, dtype=float).reshape(p)
    return B, C, E, G, p


def _scalar(v) -> bool:
    return type(v) is float or np.ndim(v) == 0


def _plain_vector(a) -> bool:
    """A 1-D C-contiguous float64 ndarray (what the fused kernels take as is)."""
    return (type(a) is np.ndarray and a.ndim == 1 and a.dtype == np.float64
            and a.flags.c_contiguous)


def _small_solve(S, rhs, scale):
    """Solve the small dense system; sign of its det and a relative rcond."""
    sign, rc = _small_factor(S, scale)
    return _small_apply(S, rhs, sign), sign, rc


def _small_factor(S, scale):
    """(sign of det S, relative rcond) of the small dense system: (0, 0.0) where it is
    not finite or LAPACK finds it singular."""
    m = S.shape[0]
    if not np.all(np.isfinite(S)):
        return 0, 0.0
    if m == 1:
        s = S[0, 0]
        return int(np.sign(s)), (abs(s) / scale if scale > 0 else (1.0 if s != 0 else 0.0))
    try:
        lu_sign, logdet = np.linalg.slogdet(S)
        rc = 1.0 / np.linalg.cond(S, 1)
    except np.linalg.LinAlgError:
        return 0, 0.0
    return (int(lu_sign) if np.isfinite(logdet) else 0), float(rc)


def _small_apply(S, rhs, sign):
    """S⁻¹ rhs for the small system of :func:`_small_factor` with the ``sign`` it found:
    nan where S is not finite, or (larger than 1 × 1) where the sign is 0 (singular to
    LAPACK)."""
    m = S.shape[0]
    if m == 1:
        if not np.isfinite(S[0, 0]):
            return np.full(m, np.nan)
        with np.errstate(divide="ignore", invalid="ignore"):
            return rhs / S[0, 0]
    if sign == 0:
        return np.full(m, np.nan)
    return np.linalg.solve(S, rhs)


def _elimination(fact, B, C, E, F, G, p):
    V = fact.solve(np.column_stack([B, F]))
    VB, VF = V[:, :p], V[:, p]
    CtVB = C.T @ VB
    S = E - CtVB
    scale = float(np.abs(E).sum() + np.abs(CtVB).sum())
    y, s_sign, rc = _small_solve(S, G - C.T @ VF, scale)
    x = VF - VB @ y
    return BorderedSolution(x, y, int(fact.det_sign * s_sign), rc, 0, "elimination")


def _deflated_ldlt(fact, B, C, E, F, G, p, threshold):
    if p == 1 and fact.pivot_ratio > threshold and not fact.regularized:
        # the common case, fused in one numba kernel: nothing to deflate
        x, y, det_sign, rc = ldlt_bordered_scalar(fact.lt, np.ascontiguousarray(B[:, 0]),
                                                  np.ascontiguousarray(C[:, 0]),
                                                  float(E[0, 0]), F, float(G[0]))
        return BorderedSolution(x, np.array([y]), int(det_sign), float(rc), 0, "deflated")
    H = fact.forward(np.column_stack([B, C, F]))
    dfl = _deflation(fact, B, C, E, H[:, :p], H[:, p:2 * p], p, threshold)
    return _deflated_solve(fact, dfl, H[:, 2 * p], G)


@dataclass(frozen=True)
class Deflation:
    """What the deflated solve of M = [[K, B], [Cᵀ, E]] (an LDLᵀ of K) learns of M alone:
    the forward sweeps B̂ = L⁻¹B, Ĉ = L⁻¹C, the pivots kept in the small system and that
    system with its determinant's sign and condition. Another right-hand side of the same
    M then costs its own sweeps only (:func:`_deflated_solve`)."""

    B: np.ndarray
    C: np.ndarray
    E: np.ndarray
    p: int
    Bh: np.ndarray
    Ch: np.ndarray
    small: np.ndarray
    keep: np.ndarray | None
    dk: np.ndarray
    Bk: np.ndarray
    Ck: np.ndarray
    system: np.ndarray  # the small system (the Schur complement S if nothing is kept)
    sign: int  # of det of the small system
    rcond: float
    n_negative: int  # negative eliminated pivots


def _deflation(fact, B, C, E, Bh, Ch, p, threshold) -> Deflation:
    d = fact.pivots
    ad = np.abs(d)
    dmax = ad.max() if ad.size else 0.0
    small = np.flatnonzero(ad <= threshold * dmax)
    if fact.regularized:
        small = np.union1d(small, fact.zero_pivots)
    if small.size > MAX_DEFLATED:
        small = small[np.argsort(ad[small], kind="stable")[:MAX_DEFLATED]]
    keep = None
    if small.size:
        keep = np.ones(d.size, dtype=bool)
        keep[small] = False
        dk, Bk, Ck = d[keep], Bh[keep], Ch[keep]
    else:
        dk, Bk, Ck = d, Bh, Ch
    Bs = Bk / dk[:, None]
    CtB = Ck.T @ Bs
    S = E - CtB
    m = small.size
    if m:
        Red = np.zeros((m + p, m + p))
        Red[np.arange(m), np.arange(m)] = d[small]
        Red[:m, m:] = Bh[small]
        Red[m:, :m] = Ch[small].T
        Red[m:, m:] = S
        system, scale = Red, 1.0
    else:
        system, scale = S, float(np.abs(E).sum() + np.abs(CtB).sum())
    sign, rc = _small_factor(system, scale)
    return Deflation(B, C, E, p, Bh, Ch, small, keep, dk, Bk, Ck, system, sign, rc,
                     int(np.count_nonzero(dk < 0.0)))


def _deflated_solve(fact, dfl: Deflation, Fh, G) -> BorderedSolution:
    """The deflated solve of M [x; y] = [F; G] from its :class:`Deflation` and the
    forward sweep Fh = L⁻¹F."""
    m = dfl.small.size
    Fk = Fh[dfl.keep] if m else Fh
    r = G - dfl.Ck.T @ (Fk / dfl.dk)
    if m:
        sol = _small_apply(dfl.system, np.concatenate([Fh[dfl.small], r]), dfl.sign)
        zs, y = sol[:m], sol[m:]
    else:
        y = _small_apply(dfl.system, r, dfl.sign)
    z = np.empty(fact.pivots.size)
    if m:
        z[dfl.keep] = (Fk - dfl.Bk @ y) / dfl.dk
        z[dfl.small] = zs
    else:
        z[:] = (Fh - dfl.Bh @ y) / dfl.dk
    x = fact.backward(z.reshape(-1, 1))[:, 0]
    det_sign = (-1 if dfl.n_negative % 2 else 1) * dfl.sign
    return BorderedSolution(x, np.asarray(y, dtype=float), int(det_sign), float(dfl.rcond),
                            int(m), "deflated", deflation=dfl)


def _bed(fact, B, C, E, F, G, p):
    # Step 1 (from the left): y1 from the transposed Schur complement (K symmetric).
    VW = fact.solve(np.column_stack([C, B]))
    V, W = VW[:, :p], VW[:, p:]
    d_star = E - V.T @ B
    scale_star = float(np.abs(E).sum() + np.abs(V.T @ B).sum())
    y1, _, rc1 = _small_solve(d_star, G - V.T @ F, scale_star)
    F1 = F - B @ y1
    G1 = G - E @ y1
    # Step 2 (from the right): correct with ordinary block elimination on the new rhs.
    xi = fact.solve(F1)
    CtW = C.T @ W
    delta = E - CtW
    scale = float(np.abs(E).sum() + np.abs(CtW).sum())
    y2, s_sign, rc = _small_solve(delta, G1 - C.T @ xi, scale)
    x = xi - W @ y2
    return BorderedSolution(x, y1 + y2, int(fact.det_sign * s_sign), float(min(rc, rc1)), 0,
                            "bed")


def solve_bordered(fact, B, C, E, F, G, *, method: str = "deflated",
                   deflation_threshold: float = DEFLATION_THRESHOLD) -> BorderedSolution:
    """Solve [[K, B], [Cᵀ, E]] [x; y] = [F; G] with a factorization of K.

    Parameters
    ----------
    fact : LDLTFactorization or BandedLUFactorization
        From :func:`peelcont.linalg.factor_symmetric_banded`.
    B, C : (n,) or (n, p) array_like
        Border column and (transposed) border row.
    E : float or (p, p) array_like
        Corner block.
    F : (n,) array_like
    G : float or (p,) array_like
    method : {"deflated", "elimination", "bed"}
        See the module docstring.
    deflation_threshold : float
        Relative pivot size below which "deflated" keeps a pivot in the small system.

    Returns
    -------
    BorderedSolution
    """
    if (method == "deflated" and fact.method == "ldlt" and not fact.regularized
            and fact.pivot_ratio >= REFINE_BELOW and _plain_vector(B) and _plain_vector(C)
            and _plain_vector(F) and _scalar(E) and _scalar(G)):
        # the common case without the generic wrapper: border width 1, nothing to
        # deflate or refine (the same kernel _deflated_ldlt calls; e.g. every tangent)
        x, y, det_sign, rc = ldlt_bordered_scalar(fact.lt, B, C, float(E), F, float(G))
        return BorderedSolution.scalar(x, y, det_sign, rc, _all_finite(x, y))
    B, C, E, G, p = _borders(B, C, E, G)
    F = np.asarray(F, dtype=float).reshape(-1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if method == "elimination":
            return _elimination(fact, B, C, E, F, G, p)
        if method == "bed":
            return _bed(fact, B, C, E, F, G, p)
        if method == "deflated":
            if fact.method != "ldlt":
                return _bed(fact, B, C, E, F, G, p)
            sol = _deflated_ldlt(fact, B, C, E, F, G, p, deflation_threshold)
            return _refined(fact, sol, B, C, E, F, G, p, deflation_threshold)
    raise ValueError(f"unknown bordered method {method!r}")


def _refined(fact, sol, B, C, E, F, G, p, threshold):
    """``sol`` of the deflated solve of M [x; y] = [F; G], followed by one step of
    iterative refinement where K's pivot ratio is below :data:`REFINE_BELOW` (the
    correction with the solve's own :class:`Deflation` where it has one: the same
    arithmetic as a new deflated solve, without its sweeps of B and C)."""
    if not (fact.pivot_ratio < REFINE_BELOW and not sol.singular):
        return sol
    rx = F - banded_matvec(fact.ab, sol.x) - B @ sol.y
    ry = G - C.T @ sol.x - E @ sol.y
    if sol.deflation is not None:
        corr = _deflated_solve(fact, sol.deflation, fact.forward(rx.reshape(-1, 1))[:, 0], ry)
    else:
        corr = _deflated_ldlt(fact, B, C, E, rx, ry, p, threshold)
    return replace(sol, x=sol.x + corr.x, y=sol.y + corr.y)


def factor_solve_bordered(ab, b, c, e: float, f, g: float, *, method: str = "deflated",
                          factorization: str = "auto"):
    """Factor K and solve one bordered system with it: ``(fact, solution)``.

    The same result as :func:`~peelcont.linalg.factor_symmetric_banded` followed by
    :func:`solve_bordered` with a border of width 1 — bit for bit — but the common case
    (an LDLᵀ with no pivot below ``REFINE_BELOW`` of the largest, so nothing to deflate or
    refine) is a single numba call: this is the hot path of every Newton iteration.

    Parameters
    ----------
    ab : (kd + 1, n) ndarray
        K in lower banded storage, C-contiguous float64 (not modified).
    b, c : (n,) ndarray
        Border column and row (C-contiguous float64).
    e, g : float
        Corner and last right-hand side entry.
    f : (n,) ndarray
    method, factorization : str
        As for :func:`solve_bordered` and :func:`~peelcont.linalg.factor_symmetric_banded`.
    """
    if method == "deflated" and factorization == "auto":
        (lt, status, norm, neg, zeros, dmin, dmax, solved, x, y, sign, rc, finite, bh,
         S) = ldlt_factor_bordered_scalar(ab, GROWTH_LIMIT, b, c, float(e), f, float(g),
                                          REFINE_BELOW)
        if solved:
            fact = LDLTFactorization(lt, norm, ab, neg, zeros, dmin, dmax)
            return fact, BorderedSolution.scalar(x, y, sign, rc, finite, (bh, float(S)))
    fact = factor_symmetric_banded(ab, method=factorization)
    return fact, solve_bordered(fact, b, c, e, f, g, method=method)


def solve_unit_corner(fact, sol: BorderedSolution) -> BorderedSolution | None:
    """The same bordered matrix as ``sol``'s solved for [f; g] = [0; 1]: the tangent of a
    corrector's converged iterate, from the forward sweep its last Newton correction
    kept (``sol.forward``), with only the backward sweep left.

    Bit for bit what :func:`solve_bordered` (fact, b, c, e, 0, 1) gives with the b, c, e
    of ``sol``, wherever that takes its fused path (an LDLᵀ with nothing regularized and
    ``pivot_ratio >= REFINE_BELOW``) or its deflated one (pivots kept in the small
    system: then from ``sol.deflation``, with its refinement); None elsewhere: then
    solve in full.
    """
    dfl = sol.deflation
    if dfl is not None and dfl.p == 1 and fact.method == "ldlt":
        # the deflated path's solve for [0; 1] (the forward sweep of 0 is 0) and its
        # refinement, from what the first solve learned of M
        F, G = np.zeros(fact.pivots.size), np.ones(1)
        first = _deflated_solve(fact, dfl, F, G)
        return _refined(fact, first, dfl.B, dfl.C, dfl.E, F, G, dfl.p, DEFLATION_THRESHOLD)
    if (sol.forward is None or fact.method != "ldlt" or fact.regularized
            or not fact.pivot_ratio >= REFINE_BELOW):
        return None
    bh, S = sol.forward
    x, y, finite = ldlt_unit_corner(fact.lt, bh, S)
    return BorderedSolution.scalar(x, y, sol.det_sign, sol.rcond, finite)
