r"""Pseudo-arclength (Riks) continuation: tangent predictor and bordered Newton corrector.

Unknowns x = (q, λ). From an accepted point x₀ with unit tangent t₀ a step of arc length
h predicts x_p = x₀ + h t₀ and corrects by Newton on the extended system (docs/theory.md §8)

.. math::

    F(x) = \begin{bmatrix} R(q, λ) \\ ⟨t_0, x - x_0⟩_W - h \end{bmatrix} = 0,
    \qquad
    \begin{bmatrix} K & R_λ \\ (W^2 t_{0,q})^T & w_λ^2 t_{0,λ} \end{bmatrix}
    \begin{bmatrix} δq \\ δλ \end{bmatrix} = -F,

whose matrix stays nonsingular at folds in λ (where K is singular), so the method passes
limit points in λ (snap-back) and in the reaction (snap-through) alike. Each correction
is one banded factorization of K and one bordered solve
(:func:`peelcont.linalg.solve_bordered`, deflated near folds).

At the converged point the same bordered matrix, with the *previous* tangent as border
row, gives the new tangent: [[K, R_λ], [t₀ᵀW², w_λ² t₀,λ]] τ = [0; 1]. Because its last
row says ⟨t₀, τ⟩_W = 1 > 0, the new tangent is oriented by continuity automatically; the
factorization of that solve also gives the inertia and the sign of the bordered
determinant at no extra cost.

Nothing here knows about beams; all physics comes through the
:class:`~peelcont.continuation.problem.Problem` protocol.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from peelcont.continuation.arclength import (ArcLengthMetric, border_dot, max_abs_or_nan,
                                             weighted_dot)
from peelcont.continuation.counters import Counters
from peelcont.continuation.point import Point
from peelcont.continuation.problem import reaction_rate
from peelcont.continuation.scales import problem_scales
from peelcont.linalg import factor_symmetric_banded, solve_bordered
from peelcont.linalg.bordered import factor_solve_bordered, solve_unit_corner
from peelcont.linalg.eigen import factored_lowest_eigenpairs, lowest_eigenpairs

logger = logging.getLogger(__name__)

_EPS = np.finfo(float).eps

#: Points (with their tangents) the Hermite predictor extrapolates from: degree 2m − 1.
HERMITE_POINTS = 3


def hermite_weights(s, x: float, derivative: bool = False):
    """Weights (wv, wt) with p(x) = Σ wv_j f(s_j) + Σ wt_j f'(s_j) for the Hermite
    polynomial p of degree 2m − 1 through values and slopes at the m ≤ 3 distinct nodes
    s (or of p'(x), with ``derivative``).

    Closed form from the Lagrange basis ℓ_j: the value basis is
    [1 − 2 ℓ_j'(s_j)(x − s_j)] ℓ_j(x)², the slope basis (x − s_j) ℓ_j(x)², with
    ℓ_j'(s_j) = Σ_{i≠j} 1/(s_j − s_i) (:func:`_hermite_basis`; no linear solve).
    """
    nodes = np.zeros(3)
    m = len(s)
    if not 1 <= m <= 3:
        raise ValueError(f"1 to 3 nodes, got {m}")
    nodes[:m] = s
    out = [np.zeros(3) for _ in range(4)]
    _hermite_basis(nodes, m, float(x), *out)
    wv, wt = (out[2], out[3]) if derivative else (out[0], out[1])
    return wv[:m].tolist(), wt[:m].tolist()


@njit(cache=True)
def _hermite_basis(s, m, x, wv, wt, dwv, dwt):
    """:func:`hermite_weights` of the first m nodes of ``s`` at x, values and slopes at
    once, into the four arrays (the same closed form, for :func:`_hermite_predict`)."""
    for j in range(m):
        lj, dlj, c = 1.0, 0.0, 0.0
        for i in range(m):
            if i != j:
                d = s[j] - s[i]
                dlj = dlj * (x - s[i]) / d + lj / d
                lj *= (x - s[i]) / d
                c += 1.0 / d
        dx = x - s[j]
        wv[j] = (1.0 - 2.0 * c * dx) * lj * lj
        wt[j] = dx * lj * lj
        dwv[j] = -2.0 * c * lj * lj + (1.0 - 2.0 * c * dx) * 2.0 * lj * dlj
        dwt[j] = lj * lj + dx * 2.0 * lj * dlj


@njit(cache=True, fastmath={"reassoc", "contract"})
def _hermite_predict(w2, wl2, h, m, q0, l0, t0, u0, q1, l1, t1, u1, q2, l2, t2, u2, out):
    """Kernel of :meth:`PseudoArclength.predict_hermite`: the m ∈ {2, 3} points
    (q_j, λ_j) with unit tangents (t_j, u_j), newest first, give the prediction where
    their Hermite polynomial crosses ⟨t₀, x − x₀⟩_W = h, written to ``out``. Returns
    (points used, λ); fewer than 2 (tangents more than a right angle apart, coincident
    points) means no prediction. One pass for the moments, one for the result."""
    n = q0.size
    # moments: chords and turns between neighbours, ⟨t₀, x_j − x₀⟩ and ⟨t₀, t_j⟩
    k00 = wl2 * u0 * u0
    c01 = wl2 * (l1 - l0) ** 2
    k01 = wl2 * u0 * u1
    a1 = wl2 * u0 * (l1 - l0)
    c12 = wl2 * (l2 - l1) ** 2
    k12 = wl2 * u1 * u2
    a2 = wl2 * u0 * (l2 - l0)
    b2 = wl2 * u0 * u2
    for i in range(n):
        w = w2[i]
        d1 = q1[i] - q0[i]
        k00 += w * t0[i] * t0[i]
        c01 += w * d1 * d1
        k01 += w * t0[i] * t1[i]
        a1 += w * t0[i] * d1
        if m > 2:
            d2 = q2[i] - q1[i]
            c12 += w * d2 * d2
            k12 += w * t1[i] * t2[i]
            a2 += w * t0[i] * (q2[i] - q0[i])
            b2 += w * t0[i] * t2[i]
    s = np.zeros(3)
    m = _hermite_nodes(c01, k01, c12, k12, m, s)
    if m < 2:
        return m, l0
    wv, wt, dwv, dwt = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    sigma = _hermite_sigma(s, m, h, np.array([0.0, a1, a2]), np.array([1.0, k01, b2]),
                           wv, wt, dwv, dwt)
    _hermite_basis(s, m, sigma, wv, wt, dwv, dwt)
    v1, s0, s1 = wv[1], wt[0], wt[1]
    v2, s2 = (wv[2], wt[2]) if m > 2 else (0.0, 0.0)
    lam = l0 + v1 * (l1 - l0) + v2 * (l2 - l0) + s0 * u0 + s1 * u1 + s2 * u2
    # the constraint's residual at x(σ), from the moments (x − x₀ is their combination);
    # the prediction is moved along t₀ onto the constraint
    g = v1 * a1 + v2 * a2 + s0 * k00 + s1 * k01 + s2 * b2 - h
    for i in range(n):
        out[i] = (q0[i] + v1 * (q1[i] - q0[i]) + v2 * (q2[i] - q0[i])
                  + (s0 - g) * t0[i] + s1 * t1[i] + s2 * t2[i])
    return m, lam - g * u0


@njit(cache=True)
def _hermite_nodes(c01, k01, c12, k12, m, s):
    """Arc lengths s_j ≤ 0 of the m points (into ``s``) from the squared chords c and
    the cosines k between neighbours: chord × (θ/2)/sin(θ/2) (exact on a circle).
    Returns how many points are usable (a turn by more than a right angle, or a
    coincident point, ends the list)."""
    used = 1
    for j, (chord2, cos) in enumerate(((c01, k01), (c12, k12))):
        if j + 1 >= m or not (cos > 0.0 and chord2 > 0.0):
            break
        half = 0.5 * math.acos(min(1.0, cos))
        arc = math.sqrt(chord2)
        if half > 1e-8:
            arc *= half / math.sin(half)
        s[j + 1] = s[j] - arc
        used = j + 2
    return used


@njit(cache=True)
def _hermite_sigma(s, m, h, a, b, wv, wt, dwv, dwt):
    """σ where the Hermite polynomial through the nodes s crosses ⟨t₀, x(σ) − x₀⟩_W = h
    (``a``, ``b``: ⟨t₀, x_j − x₀⟩ and ⟨t₀, t_j⟩): one Newton step from σ = h (residual
    O(h³))."""
    _hermite_basis(s, m, h, wv, wt, dwv, dwt)
    g, dg = -h, 0.0
    for j in range(m):
        g += wv[j] * a[j] + wt[j] * b[j]
        dg += dwv[j] * a[j] + dwt[j] * b[j]
    return h - g / dg if dg > 0.0 else h


#: Overlap |⟨v_new, v_old⟩| every eigenvector must keep with its predecessor for the
#: eigenvectors of the last points to be extrapolated (below it the pairs have changed
#: order, or a multiple eigenvalue has rotated its basis: the newest vectors are used).
EIGENVECTOR_OVERLAP = 0.9


@njit(cache=True, fastmath={"reassoc", "contract"})
def _extrapolate_rows(v0, v1, v2, m, s1, s2, h, overlap, out):
    """Kernel of :func:`extrapolated_eigenvectors`: rows of v0 (newest), v1, v2 at arc
    lengths 0, s1, s2 (m of them used) → ``out`` at h; returns how many were used."""
    k, n = v0.shape
    sign1 = np.ones(k)
    sign2 = np.ones(k)
    for r in range(k):
        d1 = 0.0
        d2 = 0.0
        for i in range(n):
            d1 += v0[r, i] * v1[r, i]
            d2 += v1[r, i] * v2[r, i]
        if m >= 2 and not abs(d1) > overlap:
            m = 1
        if m >= 3 and not abs(d2) > overlap:
            m = 2
        sign1[r] = -1.0 if d1 < 0 else 1.0
        sign2[r] = sign1[r] * (-1.0 if d2 < 0 else 1.0)
    if m == 1:
        w0, w1, w2 = 1.0, 0.0, 0.0
    elif m == 2:
        w0, w1, w2 = (h - s1) / (0.0 - s1), (h - 0.0) / (s1 - 0.0), 0.0
    else:
        w0 = (h - s1) * (h - s2) / ((0.0 - s1) * (0.0 - s2))
        w1 = (h - 0.0) * (h - s2) / ((s1 - 0.0) * (s1 - s2))
        w2 = (h - 0.0) * (h - s1) / ((s2 - 0.0) * (s2 - s1))
    for r in range(k):
        a1, a2 = w1 * sign1[r], w2 * sign2[r]
        for i in range(n):
            out[r, i] = w0 * v0[r, i] + a1 * v1[r, i] + a2 * v2[r, i]
    return m


def extrapolated_eigenvectors(recent, h: float):
    """Start of the eigensolver a step ``h`` past ``recent[-1]``: the eigenvectors of the
    last (up to three) points, signs aligned, extrapolated in arc length by the Lagrange
    polynomial through them (quadratic with three points).

    K, and with it each isolated eigenvector, is a smooth function of the arc length, so
    the extrapolation starts the block inverse iteration O(h³) from the new vectors
    instead of O(h): on the gecko branch its steps per point go from 3.3 to 2.1. Rows
    are neither normalized nor orthogonal (the iteration needs only a basis). Uses fewer
    points where a vector has turned (:data:`EIGENVECTOR_OVERLAP`); None without any.

    Where another eigenvalue comes down past the k-th (after the snap-off, a few hundred
    points of the whole gecko branch) the extrapolation converges at once onto the pairs
    it continues, which the count then rejects: the stepper passes the newest vectors as
    the eigensolver's ``second_guess`` for those points.
    """
    if not recent or recent[-1].eigenvectors.size == 0:
        return None
    v0 = recent[-1].eigenvectors
    m, s1, s2 = 1, 0.0, 0.0
    v1 = v2 = v0
    if len(recent) >= 2 and recent[-2].eigenvectors.shape == v0.shape and recent[-1].step > 0:
        m, v1, s1 = 2, recent[-2].eigenvectors, -recent[-1].step
        v2 = v1
        if (len(recent) >= 3 and recent[-3].eigenvectors.shape == v0.shape
                and recent[-2].step > 0):
            m, v2, s2 = 3, recent[-3].eigenvectors, s1 - recent[-2].step
    if m == 1:
        return v0
    v0 = np.ascontiguousarray(v0, dtype=float)
    v1 = np.ascontiguousarray(v1, dtype=float)
    v2 = np.ascontiguousarray(v2, dtype=float)
    out = np.empty(v0.shape)
    if _extrapolate_rows(v0, v1, v2, m, s1, s2, float(h), EIGENVECTOR_OVERLAP, out) == 1:
        return recent[-1].eigenvectors
    return out


#: The eigenpairs of a point solved without them (shared: empty and read-only).
_NO_VALUES = np.empty(0)
_NO_VECTORS = np.empty((0, 0))
_NO_VALUES.flags.writeable = _NO_VECTORS.flags.writeable = False

#: An increment this many ulps of ‖x‖ counts as converged whatever the residual says:
#: Newton cannot improve a state below rounding, and insisting would only reject steps.
ROUNDING_FLOOR = 100.0


@dataclass
class CorrectorResult:
    """Outcome of one Newton solve.

    ``converged`` with the state (q, λ), the problem's :class:`~peelcont.continuation.
    problem.Linearization` there (``lin``), the factorization of its tangent with the
    bordered system it solved (``fact``, the border ``border`` and the solution ``sol``
    of the last correction), and the number of corrections; otherwise ``reason`` says
    why not.
    """

    converged: bool
    q: np.ndarray | None = None
    lam: float = math.nan
    lin: object = None
    iterations: int = 0
    reason: str = ""
    fact: object = None
    border: tuple | None = None
    sol: object = None

    @property
    def ab(self):
        """The tangent K at the converged state (banded)."""
        return self.lin.tangent


class PseudoArclength:
    """The algorithm: predictor, corrector, and evaluation of solved points.

    Parameters
    ----------
    problem : Problem
    options : ContinuationOptions
    """

    def __init__(self, problem, options):
        self.problem = problem
        self.options = options
        self.n = int(problem.size)
        #: the initial state's linearization (and solve) where the scales come from it,
        #: added to the counters of the first point
        self._setup = Counters()
        #: what the run is measured in (scales.py): the problem's own statement, or its
        #: initial state where it states none
        self.scales = problem_scales(problem, options, self._setup)
        self.metric = ArcLengthMetric(self.scales.weights, self.scales.lambda_weight)
        if self.metric.weights.shape != (self.n,):
            raise ValueError(f"norm_weights() has shape {self.metric.weights.shape}, "
                             f"expected ({self.n},)")
        #: the options the step control applies: ``max_lambda_step`` in units of Λ
        self.step_options = options if self.scales.lam == 1.0 else options.with_changes(
            max_lambda_step=options.max_lambda_step * self.scales.lam)
        self.force_scale = self.scales.force
        #: Newton's residual test: ‖R‖∞ <= tolerance · force_scale, but never below the
        #: problem's round-off floor of its residual entries.
        self.residual_tolerance = max(options.tolerance * self.force_scale,
                                      float(problem.residual_floor()))
        self._zeros = np.zeros(self.n)

    # --- linear algebra with bookkeeping --------------------------------------------

    def linearize(self, q, lam, counters: Counters):
        """The problem's :class:`Linearization` at (q, λ), counted."""
        counters.linearizations += 1
        return self.problem.linearize(q, lam)

    @staticmethod
    def residual_norm(lin) -> float:
        """max |R| of an admissible record (nan if not finite)."""
        r = lin.residual_norm
        return float(max_abs_or_nan(lin.residual)) if r is None else float(r)

    def factor(self, ab, counters: Counters):
        counters.factorizations += 1
        fact = factor_symmetric_banded(ab, method=self.options.factorization)
        if fact.method == "lu":
            counters.lu_factorizations += 1
        return fact

    def factor_bordered(self, ab, b, c, d, f, g, counters: Counters):
        """:meth:`factor` then :meth:`bordered` (one numba call in the common case)."""
        counters.factorizations += 1
        fact, sol = factor_solve_bordered(ab, b, c, d, f, g,
                                          method=self.options.bordered_solver,
                                          factorization=self.options.factorization)
        if fact.method == "lu":
            counters.lu_factorizations += 1
        if sol.deflated or fact.method == "lu":
            counters.fallback_solves += 1
        return fact, sol

    def bordered(self, fact, b, c, d, f, g, counters: Counters):
        sol = solve_bordered(fact, b, c, d, f, g, method=self.options.bordered_solver)
        if sol.deflated or fact.method == "lu":
            counters.fallback_solves += 1
        return sol

    # --- predictor / corrector -------------------------------------------------------

    def predict(self, base: Point, h: float):
        """Tangent predictor x₀ + h t₀ (the line the branch-jump guards measure from)."""
        return base.q + h * base.tq, base.lam + h * base.tl

    def predict_curved(self, base: Point, h: float, previous: Point | None):
        """Second-order predictor x₀ + h t₀ + ½ h² κ⊥ (``predictor = "quadratic"``).

        κ ≈ (t₀ − t₋₁)/h₋₁ is the curvature vector from the last two unit tangents; only
        its part W-orthogonal to t₀ is used, so the prediction still lies on the step's
        constraint hyperplane ⟨t₀, x − x₀⟩_W = h. Along a smooth branch it removes the
        O(h²) part of the predictor error, which typically saves one Newton iteration per
        step at dense output. Falls back to the tangent predictor at the first step.
        """
        if (previous is None or self.options.predictor != "quadratic" or base.step <= 0
                or self.metric.inner(previous.tq, previous.tl, base.tq, base.tl) <= 0):
            return self.predict(base, h)
        kq = (base.tq - previous.tq) / base.step
        kl = (base.tl - previous.tl) / base.step
        a = self.metric.inner(base.tq, base.tl, kq, kl)
        kq, kl = kq - a * base.tq, kl - a * base.tl
        c = 0.5 * h * h
        return base.q + h * base.tq + c * kq, base.lam + h * base.tl + c * kl

    def predict_hermite(self, base: Point, h: float, history) -> tuple:
        """Hermite extrapolation through the last points and tangents
        (``predictor = "hermite"``, the default).

        ``history`` are the accepted points, oldest first, ending with ``base``. Through
        the last m ≤ :data:`HERMITE_POINTS` of them, each with its unit tangent as dx/ds,
        passes one polynomial x(s) of degree 2m − 1 in the arc length s; the prediction
        is where it crosses the step's constraint ⟨t₀, x(s) − x₀⟩_W = h (a scalar Newton
        on the polynomial, s = h + O(h³): projecting x(h) along t₀ instead would leave an
        O(h⁴) error off the curve). The arc length between two points is the chord
        times (θ/2)/sin(θ/2), θ the angle between their tangents (exact on a circle).
        Along a smooth branch the error is O(h^{2m}): on the gecko branch at the paper's
        output density (Δu ≤ 0.25 nm) it starts Newton ~15 × closer than the curvature
        predictor, so that most steps need one correction instead of two. Uses fewer
        points where the history is short or turns by more than a right angle, and
        :meth:`predict` with none.
        """
        older = []  # the points before base, newest first (a loop: this runs every step)
        for p in reversed(history):
            if p is not base:
                older.append(p)
                if len(older) == HERMITE_POINTS - 1:
                    break
        if not older:
            return self.predict(base, h)
        p1 = older[0]
        p2 = older[1] if len(older) > 1 else p1
        out = np.empty_like(base.q)
        m, lam = _hermite_predict(self.metric.w2, self.metric.wl2, float(h), len(older) + 1,
                                  base.q, base.lam, base.tq, base.tl, p1.q, p1.lam, p1.tq,
                                  p1.tl, p2.q, p2.lam, p2.tq, p2.tl, out)
        if m < 2:
            return self.predict(base, h)
        return out, float(lam)

    def correct(self, base: Point, h: float, h_ref: float, counters: Counters,
                q=None, lam=None) -> CorrectorResult:
        """Newton on the pseudo-arclength system of a step of length ``h`` from ``base``.

        Parameters
        ----------
        base : Point
            The point the step starts from (its tangent defines the constraint).
        h : float
            Arc-length step.
        h_ref : float
            Length scale of the increment test (the step itself, or the bracketing step
            while locating a special point at a small sub-step).
        q, lam : optional
            Start other than the tangent predictor.
        """
        opts = self.options
        if q is None:
            q, lam = self.predict(base, h)
        metric = self.metric
        border = c, d = metric.border(base.tq, base.tl)
        w2, wl2, q0, lam0 = metric.w2, metric.wl2, base.q, base.lam
        rtol = self.residual_tolerance
        itol = opts.tolerance * max(h_ref, opts.min_step)
        floor = ROUNDING_FLOOR * _EPS
        dx = math.inf
        linearize = self.problem.linearize
        factor_bordered = self.factor_bordered
        # (every Newton iteration of the run passes here: the step's constraint and the
        # correction's norm are the metric's kernels called directly, the norm the same
        # sum as metric.norm, and the correction is not a method of its own)
        for it in range(opts.max_iterations + 1):
            counters.linearizations += 1  # (self.linearize, inline)
            lin = linearize(q, lam)
            if not lin.admissible:
                return CorrectorResult(False, iterations=it, reason=(
                    "predictor outside the problem's domain" if it == 0
                    else "Newton iterate outside the problem's domain"))
            rnorm = lin.residual_norm  # (self.residual_norm(lin), inline)
            if rnorm is None:
                rnorm = float(max_abs_or_nan(lin.residual))
            if not math.isfinite(rnorm):
                return CorrectorResult(False, iterations=it, reason="non-finite residual")
            g = float(border_dot(c, q, q0) + d * (lam - lam0)) - h
            try:
                fact, sol = factor_bordered(lin.tangent, lin.dR_dlam, c, d, -lin.residual,
                                            -g, counters)
            except FloatingPointError:
                return CorrectorResult(False, iterations=it, reason="non-finite tangent")
            if not sol.finite:
                return CorrectorResult(False, iterations=it,
                                       reason="singular bordered matrix")
            dq, dl = sol.x, float(sol.y[0])
            dx_prev, dx = dx, math.sqrt(float(weighted_dot(w2, dq, dq) + wl2 * dl * dl))
            # The Newton correction from this iterate estimates its error (the next
            # iterate's error is O(dx²)): the iterate is accepted when its residual and
            # its own correction are both within tolerance, so that state, residual,
            # factorization and tangent all belong to one point and the step costs no
            # linearization beyond the one that certifies it.
            if (rnorm <= rtol and dx <= itol) or (
                    it >= 2 and dx <= floor * max(1.0, metric.norm(q, lam))):
                if not rnorm <= rtol:
                    logger.debug("corrector stopped at rounding level: |R| = %.3g", rnorm)
                return CorrectorResult(True, q, lam, lin, it, fact=fact, border=border,
                                       sol=sol)
            if it == opts.max_iterations:
                break
            if it >= 1 and dx > dx_prev and dx > itol:
                return CorrectorResult(False, iterations=it + 1, reason="Newton diverging")
            counters.newton_iterations += 1
            q = q + dq
            lam = lam + dl
        return CorrectorResult(False, iterations=opts.max_iterations,
                               reason=f"no convergence in {opts.max_iterations} iterations")

    # --- solved points ----------------------------------------------------------------

    def evaluate(self, q, lam, lin, border_q, border_l, counters: Counters, *,
                 n_eigenvalues: int, iterations: int = 0, step: float = 0.0,
                 arc_length: float = 0.0, orient=None, strict: bool = False,
                 guess: np.ndarray | None = None, fact=None, solved=None):
        """Factor K at a converged state and build its :class:`Point`.

        ``lin`` is the problem's linearization at (q, λ). The tangent solves
        [[K, R_λ], [border_qᵀ, border_l]] τ = [0; 1]. With the border taken from the
        previous tangent (W²t_q, w_λ² t_λ), τ is oriented by continuity. ``orient`` (a
        callable on the unit tangent returning ±1) overrides the sign, for the first
        point. ``fact``, the corrector's factorization of K at this state, saves factoring
        it again; ``solved``, the corrector's last bordered solution with that factor and
        this very border (``border_q`` the same array), saves its forward sweeps, or at
        a deflated pivot what the deflated solve learned of the matrix
        (:func:`~peelcont.linalg.bordered.solve_unit_corner`, the same tangent bit for
        bit). Returns None if the tangent solve is not finite (or, with ``strict``, if
        the bordered matrix is singular to working precision).
        """
        try:
            if fact is None:
                fact, sol = self.factor_bordered(lin.tangent, lin.dR_dlam, border_q,
                                                 border_l, self._zeros, 1.0, counters)
            else:
                sol = None if solved is None else solve_unit_corner(fact, solved)
                if sol is None:
                    sol = self.bordered(fact, lin.dR_dlam, border_q, border_l, self._zeros,
                                        1.0, counters)
                elif sol.deflated:
                    counters.fallback_solves += 1
        except FloatingPointError:
            return None
        if not sol.finite or (strict and sol.singular):
            return None
        # det M = α ⟨border, τ⟩ with α the orientation-relative determinant of [K R_λ]:
        # sign(α) is the branch-point test function, independent of the border used.
        # the reaction's rate from its gradient in the same pass where it has one (the
        # sum Linearization.reaction_rate makes, reassociated), else reaction_rate()
        grad = lin.reaction_gradient
        fused = (type(grad) is np.ndarray and grad.dtype == np.float64
                 and grad.shape == sol.x.shape and math.isfinite(lin.reaction))
        tq, tl, along, rate = self.metric.unit_along(sol.x, sol.y[0], border_q, border_l,
                                                     grad if fused else None)
        if orient is not None and orient(tq, tl) < 0:
            tq, tl, along, rate = -tq, -tl, -along, -rate
        det_sign = int(sol.det_sign * (1 if along > 0 else -1))
        rate = (rate + float(lin.reaction_dlam) * tl if fused else
                reaction_rate(self.problem, lin, q, lam, tq, tl, self.scales.length,
                              self.scales.lam))
        eig, vecs = (self.eigenpairs(lin.tangent, fact, n_eigenvalues, guess, counters)
                     if n_eigenvalues > 0 else (_NO_VALUES, _NO_VECTORS))
        energies = {} if lin.energies is None else dict(lin.energies)
        if energies and "total" not in energies:
            raise KeyError("a Linearization's energies must contain 'total'")
        return Point.solved(
            q=np.array(q, dtype=float), lam=float(lam), tq=tq, tl=float(tl),
            reaction=float(lin.reaction), reaction_rate=rate, energies=energies,
            values={} if lin.values is None else dict(lin.values),
            inertia=int(fact.negative_count), det_sign=det_sign, eigenvalues=eig,
            eigenvectors=vecs, newton_iterations=int(iterations), step=float(step),
            arc_length=float(arc_length), factorization=fact.method,
            deflated=int(sol.deflated))

    def eigenpairs(self, ab, fact, n_eigenvalues: int, guess, counters: Counters,
                   second_guess=None):
        """The ``n_eigenvalues`` lowest eigenpairs of K (banded ``ab``) with the LDLᵀ
        ``fact`` of it, warm-started from ``guess`` (rows: the previous point's vectors,
        or their extrapolation with those as ``second_guess``) where its shape fits;
        empty arrays for ``n_eigenvalues = 0``. The vectors carry the eigensolver's
        guard rows after the k eigenvectors (:attr:`Point.eigenvectors`)."""
        if n_eigenvalues <= 0:
            return _NO_VALUES, _NO_VECTORS
        counters.eigen_solves += 1
        guess, second_guess = self._usable(guess, second_guess)
        ldlt = fact.method == "ldlt"
        if ldlt and fact.ab is ab:  # (the factor of this very K: nothing to check)
            eig, vecs = factored_lowest_eigenpairs(fact, n_eigenvalues, guess=guess,
                                                   second_guess=second_guess,
                                                   counts=counters,
                                                   with_guards=True)
        else:
            eig, vecs = lowest_eigenpairs(ab, n_eigenvalues, lt=fact.lt if ldlt else None,
                                          negative=fact.negative_count if ldlt else None,
                                          guess=guess, second_guess=second_guess,
                                          counts=counters, with_guards=True)
        return np.asarray(eig, dtype=float), np.asarray(vecs, dtype=float)

    def _usable(self, guess, second_guess):
        """Each guess as a warm start of the eigensolver: rows of this problem's size,
        float64 and C-contiguous (the previous points' eigenvectors and their
        extrapolation are), else None."""
        out = []
        for g in (guess, second_guess):
            out.append(np.ascontiguousarray(g, dtype=float) if (
                type(g) is np.ndarray and g.ndim == 2 and g.shape[0] > 0
                and g.shape[1] == self.n) else None)
        return out[0], out[1]

    def interpolate(self, a: Point, b: Point, sigma: float, lower=None, upper=None):
        """Start for re-solving the branch at pseudo-arclength σ ∈ (0, h) inside a solved
        step a → b (h = ``b.step``): the cubic Hermite interpolant of two solved points
        and their tangents, moved along t_a onto the constraint ⟨t_a, x − x_a⟩_W = σ.

        The two points are a and b, or the solved points ``lower`` = (σ_0, p_0) and
        ``upper`` = (σ_1, p_1) of the step with σ_0 < σ < σ_1 (points re-solved from a
        at σ_0, σ_1 while locating). With s the pseudo-arclength along t_a, dx/ds at a
        point p is t_p / ⟨t_a, t_p⟩_W (t_a at a). The interpolant is O(H⁴) from the
        branch for points H apart (the extrapolating predictor is O(h²) or O(h³)), so
        once a root finder has narrowed its bracket its starts need no correction.
        """
        s0, p0 = (0.0, a) if lower is None else lower
        s1, p1 = (b.step, b) if upper is None else upper
        H = s1 - s0
        m = self.metric
        c0 = 1.0 if p0 is a else m.inner(a.tq, a.tl, p0.tq, p0.tl)
        c1 = m.inner(a.tq, a.tl, p1.tq, p1.tl)
        if not (H > 0 and s0 < sigma < s1 and c0 > 0 and c1 > 0):
            return self.predict(a, sigma)
        t = (sigma - s0) / H
        t2, t3 = t * t, t * t * t
        w0, wt0 = 2 * t3 - 3 * t2 + 1, (t3 - 2 * t2 + t) * H / c0
        w1, wt1 = -2 * t3 + 3 * t2, (t3 - t2) * H / c1
        q = w0 * p0.q + wt0 * p0.tq + w1 * p1.q + wt1 * p1.tq
        lam = w0 * p0.lam + wt0 * p0.tl + w1 * p1.lam + wt1 * p1.tl
        g = m.inner(a.tq, a.tl, q - a.q, lam - a.lam) - sigma
        return q - g * a.tq, lam - g * a.tl

    def solve_step(self, base: Point, h: float, h_ref: float, counters: Counters, *,
                   n_eigenvalues: int, previous: Point | None = None, start=None,
                   history=()):
        """Corrector plus evaluation: the point at pseudo-arclength ``h`` from ``base``.

        ``previous`` (the point before ``base``) enables the quadratic predictor,
        ``history`` (the recent points, oldest first, ending with ``base``) the Hermite one;
        ``start`` = (q, λ) replaces the predictor (see :meth:`interpolate`).
        Returns (point or None, CorrectorResult).
        """
        if start is not None:
            q, lam = start
        elif self.options.predictor == "hermite" and history:
            q, lam = self.predict_hermite(base, h, history)
        else:
            q, lam = self.predict_curved(base, h, previous)
        res = self.correct(base, h, h_ref, counters, q=q, lam=lam)
        if not res.converged:
            return None, res
        c, d = res.border  # the corrector's: metric.border(base.tq, base.tl)
        point = self.evaluate(res.q, res.lam, res.lin, c, d, counters,
                              n_eigenvalues=n_eigenvalues, iterations=res.iterations,
                              step=h, arc_length=base.arc_length + h,
                              guess=base.eigenvectors if base.eigenvectors.size else None,
                              fact=res.fact, solved=res.sol)
        if point is None:
            res.converged = False
            res.reason = "singular bordered matrix at the converged point"
        return point, res

    # --- the first point ----------------------------------------------------------------

    def initial_point(self, counters: Counters, n_eigenvalues: int) -> Point:
        """The start (q0, λ0) of the problem, polished if needed, with its first tangent.

        The first tangent solves [[K, R_λ], [e_λᵀ]] τ = [0; 1] (i.e. τ ∝ (−K⁻¹R_λ, 1)) and
        is oriented so that dλ/ds has the sign of ``initial_direction``. If K is singular
        at the start (a start exactly at a fold), that matrix is singular too; the border
        row is then the approximate null vector φ of K, (φ, 0), and the tangent is
        oriented so that its largest scaled component is positive (times
        ``initial_direction``).

        Raises
        ------
        ValueError
            If the start is not admissible or not an equilibrium Newton can polish.
        """
        counters.add(self._setup)
        self._setup = Counters()
        q, lam, lin = self._start_state(counters)
        direction = self.options.initial_direction
        tiny = 1e-12

        def orient(tq, tl):
            if abs(tl) > tiny:
                return direction if tl > 0 else -direction
            scaled = self.metric.weights * tq
            k = int(np.argmax(np.abs(scaled)))
            return direction if scaled[k] > 0 else -direction

        e_q = np.zeros(self.n)
        point = self.evaluate(q, lam, lin, e_q, 1.0, counters, n_eigenvalues=n_eigenvalues,
                              orient=orient, strict=True)
        if point is None:
            fact = self.factor(lin.tangent, counters)
            phi = fact.null_vector()
            point = self.evaluate(q, lam, lin, phi, 0.0, counters,
                                  n_eigenvalues=n_eigenvalues, orient=orient, strict=True)
        if point is None:
            raise ValueError(
                "the initial state is a branch point ([K, dR/dlam] is rank deficient "
                "there: two branches cross and neither tangent is the branch's); start "
                "from a state next to it on the branch you want, or switch branches from "
                "a traced one with peelcont.codim2.switch_branch")
        if abs(point.tl) <= tiny:
            # a start exactly at a fold: dλ/ds is rounding (±1e-15) whose sign would make
            # the fold test fire in one direction only; it is 0, in both directions
            logger.info("the initial state is at a fold (dlambda/ds = %.2g)", point.tl)
            point.tl = 0.0
        return point

    def _start_state(self, counters: Counters):
        """(q0, λ0) of the problem and its linearization, polished by Newton if it is
        not an equilibrium to the tolerance."""
        q0, lam0 = self.problem.initial_state()
        q = np.array(q0, dtype=float).reshape(-1)
        lam = float(lam0)
        if q.shape != (self.n,):
            raise ValueError(f"initial_state() returned q of shape {q.shape}, expected "
                             f"({self.n},)")
        lin = self.linearize(q, lam, counters)
        if not lin.admissible:
            raise ValueError("the initial state is outside the problem's domain")
        if not self.residual_norm(lin) <= self.residual_tolerance:
            q, lin = self._polish(q, lam, lin, counters)
        return q, lam, lin

    def _polish(self, q, lam, lin, counters):
        """Newton at fixed λ (the start of a step of length 0 with border e_λ)."""
        opts = self.options
        rtol = self.residual_tolerance
        e_q = np.zeros(self.n)
        for it in range(opts.max_iterations):
            fact = self.factor(lin.tangent, counters)
            sol = self.bordered(fact, lin.dR_dlam, e_q, 1.0, -lin.residual, 0.0, counters)
            counters.newton_iterations += 1
            q = q + sol.x
            lin = self.linearize(q, lam, counters)
            if not lin.admissible:
                break
            if self.residual_norm(lin) <= rtol:
                logger.info("initial state polished by %d Newton iterations", it + 1)
                return q, lin
        raise ValueError("the initial state is not an equilibrium and Newton at fixed "
                         "lambda did not converge")
