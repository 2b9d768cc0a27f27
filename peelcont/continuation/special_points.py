"""Special points: records, and their location on the re-solved branch (docs/theory.md §8).

A sign change of a test function ψ (see :mod:`~peelcont.continuation.events`) between
accepted points a and b brackets a special point. It is located by root finding in the
pseudo-arclength σ ∈ (0, h) of the step from a: every evaluation re-runs the corrector
from a with its tangent and the shorter step σ (the branch itself, not an interpolant
of it), so the located state is an equilibrium to the corrector's tolerance and ψ is
the test function of that state. Because the step from a to b *was* the corrector at
σ = h, ψ(0) = ψ(a) and ψ(h) = ψ(b) exactly: the bracket is consistent. Brent's method
(:func:`brent_root`) is used; its bracket always consists of evaluated points,
and the final bracket width is reported as the point's ``precision`` (arc length).
Each evaluation starts Newton from the cubic Hermite interpolant of the two solved
points nearest to σ on either side (the step's ends at first, then the root finder's own
points), so once the bracket is narrow a start is already converged: its residual and
its own Newton correction pass the corrector's test, which costs one linearization.
Intermediate evaluations skip the eigensolver unless ψ is an eigenvalue (an eigensolve
costs about two linearizations, a root about five evaluations); the reported state gets
the lowest eigenvalues of an accepted point from the factorization its evaluation kept.

Near-singular points (local minima of the lowest eigenvalue that stay positive) are
located the same way, by safeguarded parabolic interpolation
(:func:`parabolic_minimum`) over the two steps around the discrete minimum.

A point whose location failed (the corrector did not converge at an intermediate σ,
two eigenvalues crossing in one step, a test function that jumps instead of passing
through zero, too many iterations) makes the stepper retry the step shorter (a few
times); if that does not help it is still reported, with
``status = "bracketed"``, at the better end of its bracket and the bracket width as
precision: the user learns that there is a special point and how well it is known.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

from peelcont.linalg import eigenvalue_range

logger = logging.getLogger(__name__)

_EPS = np.finfo(float).eps


@dataclass(eq=False)
class SpecialPoint:
    """A located (or bracketed) special point of the branch.

    Attributes
    ----------
    kind : str
        "fold", "branch-point", "reaction-max", "reaction-min", "snap-off",
        "near-singular", or a user event's kind.
    status : str
        "located" (root found to ``location_tolerance``) or "bracketed".
    index : int
        Index of the accepted point that starts the step containing it.
    lam, reaction, arc_length : float
        Where it is.
    precision : float
        Width of the final bracket in arc length.
    test_value : float
        The test function at the reported point (≈ 0 when located; for near-singular
        points the eigenvalue itself).
    inertia : int
        Negative eigenvalues of K_qq at the reported point.
    eigenvalue : float
        Lowest eigenvalue of K_qq there (nan if not computed).
    energies : dict
    state : (n,) ndarray
        q at the point.
    work : float
        Work of the control from the start of the branch to this point (Hermite
        quadrature along the branch, see :mod:`~peelcont.continuation.work`).
    detail : str
        Human-readable detail ("maximum of lambda", "stability lost", why bracketed, …).
    coincides_with : str or None
        For the snap-off point: the kind of the fold or branch point at the same place.
    iterations : int
        Root-finder iterations.
    order : float
        Sort key along the branch: the arc length, or for a snap-off point that of the
        fold or branch point it coincides with (it is listed right after it).
    """

    kind: str
    status: str
    index: int
    lam: float
    reaction: float
    arc_length: float
    precision: float
    test_value: float
    inertia: int
    eigenvalue: float
    energies: dict
    state: np.ndarray
    work: float = math.nan
    detail: str = ""
    coincides_with: str | None = None
    iterations: int = 0
    order: float = math.nan
    point: object = field(default=None, repr=False)
    sigma: float = 0.0
    #: For a near-singular search: (σ, state) of an interior state whose inertia differs
    #: from both ends (σ on the minimizer's axis, negative in the step before), or None.
    evidence: object = field(default=None, repr=False)

    @property
    def located(self) -> bool:
        return self.status == "located"

    @property
    def sort_key(self):
        return (self.order if math.isfinite(self.order) else self.arc_length,
                1 if self.kind == "snap-off" else 0)

    def summary(self) -> dict:
        """JSON-safe dict without the state vector."""
        def f(x):
            return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else x
        return {"kind": self.kind, "status": self.status, "index": int(self.index),
                "lam": f(float(self.lam)), "reaction": f(float(self.reaction)),
                "arc_length": f(float(self.arc_length)), "precision": f(float(self.precision)),
                "test_value": f(float(self.test_value)), "inertia": int(self.inertia),
                "eigenvalue": f(float(self.eigenvalue)),
                "energies": {k: f(float(v)) for k, v in self.energies.items()},
                "work": f(float(self.work)), "detail": self.detail,
                "coincides_with": self.coincides_with, "iterations": int(self.iterations),
                "order": f(float(self.order))}

    @classmethod
    def from_summary(cls, d: dict, state) -> "SpecialPoint":
        def f(x):
            return math.nan if x is None else float(x)
        return cls(kind=d["kind"], status=d["status"], index=int(d["index"]), lam=f(d["lam"]),
                   reaction=f(d["reaction"]), arc_length=f(d["arc_length"]),
                   precision=f(d["precision"]), test_value=f(d["test_value"]),
                   inertia=int(d["inertia"]), eigenvalue=f(d["eigenvalue"]),
                   energies={k: f(v) for k, v in d["energies"].items()},
                   state=np.asarray(state, dtype=float), work=f(d["work"]),
                   detail=d.get("detail", ""), coincides_with=d.get("coincides_with"),
                   iterations=int(d.get("iterations", 0)), order=f(d.get("order")))


#: A located root must have a bracket end where |ψ| is below this fraction of |ψ| at the
#: step's ends. A sign change across a bracket of width ~1e-10 with both values O(1) is a
#: discontinuity, not a root: the re-solved branch switched between two solutions of the
#: same constraint (a fold or turn inside the step that the step did not resolve).
JUMP_FRACTION = 1e-3


class LocationFailed(Exception):
    """The corrector failed at an intermediate arc length."""


class LocationContext:
    """What location needs from the stepper: re-solving the branch, eigenvalues on demand.

    Parameters
    ----------
    algorithm : PseudoArclength
    counters : Counters
        The step's counters (location work is counted too).
    options : ContinuationOptions
    """

    def __init__(self, algorithm, counters, options):
        self.algorithm = algorithm
        self.counters = counters
        self.options = options
        self._eig = {}
        self.n_eigenvalues = options.n_eigenvalues
        # id(base) -> (base, {σ: point}): the points re-solved from each base, whose
        # interpolant starts the next solve in their bracket
        self._solved = {}
        # id(point) -> (point, base, K, its LDLᵀ) of the last RESULTS_KEPT points solved
        # with fewer than the reported eigenvalues: their factorization gives those
        # without a re-solve; older ones keep (point, base, σ, h_ref, start) in _starts,
        # to be re-solved from the same start (the same state, bit for bit)
        self._results = {}
        self._starts = {}

    def solve(self, base, sigma: float, h_ref: float, n_eigenvalues: int = 0, end=None,
              reported: bool = True):
        """The branch point at pseudo-arclength σ from ``base`` (σ = 0: base itself).

        ``end``: the solved point at the end of the step from ``base`` that σ lies in;
        Newton then starts from the cubic interpolant of the two solved points of the
        step nearest to σ on either side (``base``, ``end`` or points solved before from
        ``base``) instead of the tangent line.
        ``reported``: the point may become a special point (or the end of the branch), so
        it gets the lowest eigenvalues every accepted point has; otherwise (an
        intermediate evaluation of a root finder or minimizer) only the ``n_eigenvalues``
        its test function needs (none for most test functions, the lowest one for a
        minimum of μ_0), and :meth:`reported` adds the others from the factorization
        kept with it if it is reported after all.
        """
        if sigma == 0.0:
            return base
        self.counters.location_solves += 1
        n_eig = max(n_eigenvalues, self.n_eigenvalues) if reported else n_eigenvalues
        known = self._solved.setdefault(id(base), (base, {}))[1]
        start = None if end is None else self.algorithm.interpolate(
            base, end, sigma, *self._neighbours(known, sigma, end.step))
        point, res = self.algorithm.solve_step(base, sigma, h_ref, self.counters,
                                               n_eigenvalues=n_eig, start=start)
        if point is None:
            raise LocationFailed(res.reason)
        known[sigma] = point
        if n_eig < self.n_eigenvalues:
            self._results[id(point)] = (point, base, res.ab, res.fact)
            self._starts[id(point)] = (point, base, sigma, h_ref, start)
            if len(self._results) > RESULTS_KEPT:  # bounded memory on a fine mesh
                del self._results[next(iter(self._results))]
        return point

    @staticmethod
    def _neighbours(known: dict, sigma: float, h: float):
        """(lower, upper): the solved (σ', point) nearest to σ below and above it inside
        (0, h), None where the step's own end (base or end) is nearer."""
        lower = upper = None
        for s, p in known.items():
            if sigma > s > 0.0 and (lower is None or s > lower[0]):
                lower = (s, p)
            elif sigma < s < h and (upper is None or s < upper[0]):
                upper = (s, p)
        return lower, upper

    def reported(self, point):
        """``point`` (solved by :meth:`solve`) with the lowest eigenpairs every accepted
        point has: computed from the factorization its solve kept, warm-started as the
        solve would have (from its base's eigenvectors); for a point solved more than
        ``RESULTS_KEPT`` solves ago, by re-solving it from the same start."""
        n = self.n_eigenvalues
        if point.eigenvalues.size >= n:
            return point
        if id(point) in self._results:
            _, base, ab, fact = self._results.pop(id(point))
            guess = base.eigenvectors if base.eigenvectors.size else None
            point.eigenvalues, point.eigenvectors = self.algorithm.eigenpairs(
                ab, fact, n, guess, self.counters)
            return point
        if id(point) not in self._starts:
            return point
        _, base, sigma, h_ref, start = self._starts[id(point)]
        self.counters.location_solves += 1
        again, res = self.algorithm.solve_step(base, sigma, h_ref, self.counters,
                                               n_eigenvalues=n, start=start)
        if again is None:  # it converged before from this start: only a changed problem
            logger.warning("re-solving the point at lambda=%.12g failed: %s", point.lam,
                           res.reason)
            return point
        return again

    def eigenvalue(self, point, m: int) -> float:
        """Eigenvalue of ascending index m of K_qq at ``point`` (computed if not stored)."""
        if point.eigenvalues.size > m:
            return float(point.eigenvalues[m])
        key = (id(point), m)
        if key not in self._eig:
            ab = self.algorithm.linearize(point.q, point.lam, self.counters).tangent
            self.counters.eigen_solves += 1
            self._eig[key] = (point, float(eigenvalue_range(ab, m, m)[0]))
        return self._eig[key][1]


def _bracket(memo, f0_sign, lo_end=0.0, hi_end=math.inf):
    """(σ_lo, σ_hi) of the tightest sign-change bracket among the evaluated points in
    [lo_end, hi_end] (zero width if the test function vanished exactly at an evaluated
    point)."""
    items = [(s, v) for s, (v, _) in memo.items() if lo_end <= s <= hi_end]
    exact = [s for s, v in items if v == 0.0]
    if exact:
        return exact[0], exact[0]
    lo = max((s for s, v in items if np.sign(v) == f0_sign), default=lo_end)
    hi = min((s for s, v in items if np.sign(v) != f0_sign and s > lo),
             default=max(s for s, _ in items))
    return lo, hi


def locate_root(event, a, b, ctx: LocationContext, within=None) -> SpecialPoint:
    """Locate the root of ``event``'s test function on the step from a to b.

    ``b`` must be the point the corrector reached from ``a`` with step ``b.step``.
    ``within`` = ((σ_lo, p_lo), (σ_hi, p_hi)): locate inside that part of the step only,
    between two states solved from ``a`` (or a and b themselves), e.g. one half of a
    step that holds a pair of roots (:func:`locate_pair`).
    """
    h = b.step
    (s_lo, p_lo), (s_hi, p_hi) = within if within is not None else ((0.0, a), (h, b))
    kind, detail = event.classify(p_lo, p_hi)
    if not event.locatable(p_lo, p_hi):
        return _bracketed(kind, a, b, "inertia changes by more than one in the step",
                          detail)
    psi = event.test_function(p_lo, p_hi, ctx)
    m = event.eigen_index(p_lo, p_hi)
    need = 0 if m is None else m + 1
    memo = {s_lo: (psi(p_lo), p_lo), s_hi: (psi(p_hi), p_hi)}

    def f(sigma):
        if sigma in memo:
            return memo[sigma][0]
        p = ctx.solve(a, sigma, h, n_eigenvalues=need, end=b, reported=False)
        v = psi(p)
        memo[sigma] = (v, p)
        return v

    f0 = np.sign(memo[s_lo][0])
    try:
        root, iters, status, why = _root(event, a, b, f, memo, ctx, s_lo, s_hi,
                                         within is None)
        lo, hi = _bracket(memo, f0, s_lo, s_hi)
    except LocationFailed as exc:
        lo, hi = _bracket(memo, f0, s_lo, s_hi)
        # report the better end of the bracket
        root = lo if abs(memo[lo][0]) <= abs(memo[hi][0]) else hi
        status, why, iters = "bracketed", f"location failed: {exc}", 0
    value, point = memo[root]
    if 0.0 < root < h:
        # the reported state with the eigenvalues its evaluation skipped (~5 evaluations
        # per root; an eigensolve costs about two linearizations)
        point = ctx.reported(point)
    d = "; ".join(x for x in (detail, why) if x)
    sp = SpecialPoint(kind=kind, status=status, index=-1, lam=point.lam,
                      reaction=point.reaction, arc_length=a.arc_length + root,
                      precision=float(hi - lo), test_value=float(value),
                      inertia=point.inertia, eigenvalue=point.lowest_eigenvalue,
                      energies=dict(point.energies), state=point.q.copy(), detail=d,
                      iterations=iters, point=point, sigma=float(root))
    logger.debug("%s %s at lambda=%.12g (precision %.2g)", kind, status, sp.lam, sp.precision)
    return sp


def locate_pair(events, a, b, sigma: float, inner, ctx: LocationContext) -> list:
    """Both roots of a pair hidden in the step a → b: ``inner`` (solved from a at σ)
    has an inertia (or a sign of dλ/ds) that differs from both ends, so the test
    function changes sign once in (0, σ) and once in (σ, h).

    ``events`` = (fold event, branch-point event): the fold test dλ/ds where it changes
    sign at ``inner`` (a fold pair), otherwise the crossing eigenvalue (a pair of branch
    points). Returns the two :class:`SpecialPoint` s (located or bracketed)."""
    fold, branch = events
    h = b.step
    flips = (inner.tl > 0) != (a.tl > 0) and (inner.tl > 0) != (b.tl > 0)
    event = fold if flips else branch
    if event is None:
        return []
    out = []
    for within in (((0.0, a), (sigma, inner)), ((sigma, inner), (h, b))):
        try:
            out.append(locate_root(event, a, b, ctx, within=within))
        except LocationFailed as exc:  # a test function zero at an end of a half
            out.append(_bracketed(event.kind, a, b, f"location failed: {exc}"))
    return out


def _root(event, a, b, f, memo, ctx, lo=0.0, hi=None, estimate=True):
    """The root finding of :func:`locate_root` on the evaluated test function ``f`` (its
    values so far in ``memo``) in [lo, hi] (default the step): (σ, iterations, status,
    why not located). Raises :class:`LocationFailed` where the end values admit no
    root."""
    h, tol = b.step, ctx.options.location_tolerance
    hi = h if hi is None else hi
    s_lo, s_hi = lo, hi
    f0 = np.sign(memo[lo][0])
    if memo[lo][0] == 0.0 or memo[hi][0] == 0.0:
        raise LocationFailed("test function is zero at an end of the step")
    if f0 == np.sign(memo[hi][0]):
        # detected from the points' stored signs, but the re-evaluated test function
        # does not change sign (a start exactly at its root, e.g. at a fold)
        raise LocationFailed("the re-evaluated test function keeps its sign")
    guess = event.estimate(a, b, ctx.algorithm.metric) if estimate else None
    if guess is not None and tol < guess < h - tol:
        # one evaluation at the interpolant's root narrows the bracket to the side of
        # the sign change, where Brent's first secant step lands next to the root
        if f(guess) == 0.0:
            lo = hi = guess
        elif np.sign(f(guess)) == f0:
            lo = guess
        else:
            hi = guess
    converged, iters, root = True, 0, lo
    if lo != hi:
        root, iters, converged = brent_root(f, lo, hi, f(lo), f(hi),
                                            max(tol, resolution(event, a, b, memo, s_lo, s_hi)),
                                            ctx.options.max_location_iterations)
    f(root)
    lo, hi = _bracket(memo, f0, s_lo, s_hi)
    if not converged:
        return root, iters, "bracketed", "root finder did not converge"
    scale = max(abs(memo[s_lo][0]), abs(memo[s_hi][0]))
    if lo != hi and min(abs(memo[lo][0]), abs(memo[hi][0])) > JUMP_FRACTION * scale:
        # a sign change without a small value: the re-solved branch jumps there
        return root, iters, "bracketed", "test function jumps across the final bracket"
    return root, iters, "located", ""


def resolution(event, a, b, memo, lo, hi) -> float:
    """The width in σ over which ψ changes by its resolution (``event.resolution``) on
    the step a → b, at ψ's mean slope between the evaluated ends σ = lo, hi of the
    bracket: 2 resolution (hi − lo) / |ψ(hi) − ψ(lo)|; 0 for an event without one. A
    root finder that narrowed the bracket below it would follow ψ's rounding, not its
    root."""
    level = float(event.resolution(a, b))
    change = abs(memo[hi][0] - memo[lo][0])
    if not level > 0.0 or not change > 0.0:
        return 0.0
    return 2.0 * level * (hi - lo) / change


def _bracketed(kind, a, b, why, detail=""):
    d = "; ".join(x for x in (detail, why) if x)
    return SpecialPoint(kind=kind, status="bracketed", index=-1, lam=b.lam,
                        reaction=b.reaction, arc_length=b.arc_length, precision=b.step,
                        test_value=math.nan, inertia=b.inertia,
                        eigenvalue=b.lowest_eigenvalue, energies=dict(b.energies),
                        state=b.q.copy(), detail=d, point=b, sigma=b.step)


#: Location solves whose factorization is kept for the eigenpairs of a reported point
#: (older ones are re-solved if reported: the reported one is nearly always among them).
RESULTS_KEPT = 3

#: Relative part of the root finder's tolerance (a few units of rounding in σ).
_RTOL = 4 * np.finfo(float).eps


#: Two nested root brackets whose secant slopes agree to this fraction show the test
#: function linear at their scale (:func:`brent_root`).
LINEAR_AGREE = 0.25
#: ... when the outer one is at least this many times as wide.
LINEAR_SCALES = 10.0
#: A root bracket whose secant slope exceeds the linear one by this factor holds end
#: values that the linear function cannot have at its width: they are its rounding.
NOISE_SLOPE = 2.0


def brent_root(f, a, b, fa, fb, tol: float, max_iter: int):
    """The root of f in [a, b] (f(a), f(b) of opposite signs, given) by Brent's method:
    returns (x, iterations, converged), converged when the sign-change bracket around x
    is at most ``tol`` (+ a few ulp of x) wide or f(x) = 0.

    Each iteration keeps the best point b, the previous one a and the contrapoint c
    (f(b), f(c) of opposite signs). It tries inverse quadratic interpolation through the
    three (the secant when a = c) and takes that step only if it lands well inside the
    bracket and shrinks faster than the step before last; otherwise it bisects. A step
    shorter than the tolerance is lengthened to it, so the last evaluation closes the
    bracket. Brent (1973), *Algorithms for Minimization without Derivatives*, ch. 4.

    It also stops (converged) where f's rounding, not its root, would decide the next
    steps: once a bracket has had the secant slope |f(b) − f(c)| / |b − c| of the last
    one at least :data:`LINEAR_SCALES` times as wide, to :data:`LINEAR_AGREE` (f is
    linear over that range of scales), a bracket whose secant slope exceeds
    :data:`NOISE_SLOPE` times that slope has end values that its width cannot explain:
    its rounding does. The bracket at the stop is the root's honest width.
    """
    if fa == 0.0:
        return a, 0, True
    if fb == 0.0:
        return b, 0, True
    c, fc = a, fa
    d = e = b - a
    brackets, slope_linear = [], math.inf
    for it in range(1, max_iter + 1):
        if (fb > 0) == (fc > 0):  # the root is between a and b: a is the contrapoint
            c, fc = a, fa
            d = e = b - a
        if abs(fc) < abs(fb):  # b is the best of the three
            a, fa = b, fb
            b, fb = c, fc
            c, fc = a, fa
        tol1 = 0.5 * (tol + _RTOL * abs(b))
        m = 0.5 * (c - b)
        if abs(m) <= tol1 or fb == 0.0:
            return b, it - 1, True
        width = abs(c - b)
        slope = abs(fb - fc) / width
        if slope > NOISE_SLOPE * slope_linear:
            return b, it - 1, True
        for w_out, s_out in reversed(brackets):
            if width * LINEAR_SCALES <= w_out:
                if abs(slope - s_out) <= LINEAR_AGREE * s_out:
                    slope_linear = slope
                break
        brackets.append((width, slope))
        if abs(e) >= tol1 and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:  # secant
                p, q = 2.0 * m * s, 1.0 - s
            else:  # inverse quadratic
                qa, r = fa / fc, fb / fc
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0))
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0:
                q = -q
            else:
                p = -p
            if 2.0 * p < min(3.0 * m * q - abs(tol1 * q), abs(e * q)):
                e, d = d, p / q
            else:
                d = e = m
        else:
            d = e = m
        a, fa = b, fb
        b += d if abs(d) > tol1 else (tol1 if m > 0 else -tol1)
        fb = f(b)
    return b, max_iter, False


#: Golden-section fraction: the step into the larger part of the bracket when the
#: parabola is of no use.
_GOLDEN = 0.3819660112501051
#: Two values of the minimized function that agree to this (relative) are equal to its
#: resolution: an eigenvalue from the eigensolver scatters by ~1e-11 relative.
FLAT_RELATIVE = 1e-10


def parabolic_minimum(f, a, b, c, fa, fb, fc, tol: float, max_iter: int):
    """The minimum of f in the bracket a < b < c (f(b) <= f(a), f(c)) by Brent's method
    with a closing rule for flat, rounding-limited minima: returns (x, evaluations,
    converged), converged when the bracket around the best point x is at most 2 ``tol``
    on each side.

    Each step evaluates f at the vertex of the parabola through the three best points so
    far if it lies inside the bracket and moves less than half the step before last;
    otherwise it takes a golden-section step into the larger part (Brent). Once the
    vertex is within ``tol`` of the best point, or the last step was at most 2 ``tol``,
    or the two best values agree to ``FLAT_RELATIVE`` (f's resolution), the step is
    exactly ``tol`` into the larger part, and if that does not improve on the best
    point the next is ``tol`` to its other side, which closes the bracket. Near an
    eigenvalue minimum the last vertices follow the eigensolver's scatter of ~1e-11:
    without the resolution test, Brent's own test (scipy's) narrows the far side of
    the bracket by golden sections instead (on E/E0 = 0.1, 7.8 instead of 6.4
    evaluations per minimum).
    """
    it = 0
    x, fx = b, fb
    (w, fw), (v, fv) = sorted(((a, fa), (c, fc)), key=lambda t: t[1])
    last, before_last = c - a, c - a  # the last two steps (large at the start)
    confirm = False  # the last step was a step of tol that did not move the best point
    while max(x - a, c - x) > 2.0 * tol:
        if it >= max_iter:
            return x, it, False
        toward = tol if c - x > x - a else -tol
        # the minimum within tol on that side (confirm): test the other side
        d = toward if confirm else _minimum_step(a, c, x, fx, w, fw, v, fv, tol, last,
                                                 before_last)
        before_last, last = last, d
        u = x + d
        fu = f(u)
        it += 1
        confirm = abs(d) == tol and not fu < fx
        if fu < fx:
            if u < x:
                c = x
            else:
                a = x
            v, fv, w, fw, x, fx = w, fw, x, fx, u, fu
        else:
            if u < x:
                a = u
            else:
                c = u
            if fu <= fw or w == x:
                v, fv, w, fw = w, fw, u, fu
            elif fu <= fv or v == x or v == w:
                v, fv = u, fu
    return x, it, True


def _minimum_step(a, c, x, fx, w, fw, v, fv, tol, last, before_last):
    """The step of :func:`parabolic_minimum` from its best point x (bracket (a, c), the
    next best w and v): to the parabola's vertex, a golden section, or ``tol`` into the
    larger part to close the bracket."""
    larger_right = c - x > x - a
    r, q = (x - w) * (fx - fv), (x - v) * (fx - fw)
    den = 2.0 * (q - r)
    u = x - ((x - v) * q - (x - w) * r) / den if den != 0.0 else math.nan
    if abs(u - x) < tol or abs(last) <= 2.0 * tol or abs(fw - fx) <= FLAT_RELATIVE * abs(fx):
        # the vertex is the best point, or the last step was already that small, or the
        # two best values agree to the resolution of f (the vertices then follow its
        # rounding): close the bracket
        return tol if larger_right else -tol
    if a + tol < u < c - tol and abs(u - x) < 0.5 * abs(before_last):
        return u - x
    return _GOLDEN * ((c - x) if larger_right else (a - x))


def _pair_evidence(memo):
    """(σ, point) of the solved interior state of lowest μ_0 whose inertia differs from
    both (stable) ends, or None: there μ_0 changes sign twice inside one of the steps, a
    pair the end inertias hide. Evidence, never discarded: the stepper locates both
    roots (:func:`locate_pair`)."""
    unstable = [(s, p) for s, (v, p) in memo.items() if p.inertia != 0]
    if not unstable:
        return None
    return min(unstable, key=lambda t: memo[t[0]][0])


def locate_minimum(p0, p1, p2, ctx: LocationContext) -> SpecialPoint:
    """Locate the minimum of the lowest eigenvalue around the accepted point p1.

    p0, p1, p2 are consecutive accepted points with μ(p1) < μ(p0), μ(p1) <= μ(p2). The
    branch is parametrized by σ ∈ [−h1, h2] (h1 = p1.step, h2 = p2.step): σ < 0 re-solves
    from p0 with step h1 + σ, σ >= 0 from p1 with step σ. :func:`parabolic_minimum`
    (with the three accepted points as its initial bracket) finds the minimum of μ_0(σ)
    within ± ``minimum_tolerance`` (h1 + h2).

    The returned point's ``index`` is relative: −1 for the step before p1, 0 after it.
    """
    h1, h2 = p1.step, p2.step
    memo = {-h1: (ctx.eigenvalue(p0, 0), p0), 0.0: (ctx.eigenvalue(p1, 0), p1),
            h2: (ctx.eigenvalue(p2, 0), p2)}

    def f(sigma):
        sigma = float(sigma)
        if sigma in memo:
            return memo[sigma][0]
        if sigma < 0:
            p = ctx.solve(p0, h1 + sigma, h1, n_eigenvalues=1, end=p1, reported=False)
        else:
            p = ctx.solve(p1, sigma, h2, n_eigenvalues=1, end=p2, reported=False)
        v = ctx.eigenvalue(p, 0)
        if p.inertia != 0:
            v = -abs(v)  # left the stable part: not a near-singular minimum
        memo[sigma] = (v, p)
        return v

    s_min, iters, status, why = _minimum(f, memo, h1, h2, ctx.options)
    value, point = memo[s_min]
    left = max((s for s in memo if s < s_min), default=s_min)
    right = min((s for s in memo if s > s_min), default=s_min)
    evidence = _pair_evidence(memo)
    if point.inertia != 0 or value <= 0:
        status, why = "bracketed", "the minimum left the stable part"
        value, point, s_min = memo[0.0][0], p1, 0.0
    point = ctx.reported(point)  # (μ_0 of the state stays the one minimized)
    if s_min < 0:
        index, base_s = -1, p0.arc_length + h1 + s_min
    else:
        index, base_s = 0, p1.arc_length + s_min
    return SpecialPoint(kind="near-singular", status=status, index=index, lam=point.lam,
                        reaction=point.reaction, arc_length=base_s,
                        precision=float(right - left), test_value=float(value),
                        inertia=point.inertia, eigenvalue=float(value),
                        energies=dict(point.energies), state=point.q.copy(), detail=why,
                        iterations=iters, point=point,
                        sigma=float(h1 + s_min if s_min < 0 else s_min), evidence=evidence)


def _minimum(f, memo, h1, h2, options):
    """:func:`parabolic_minimum` of ``f`` over [−h1, h2] from the three accepted points
    in ``memo``: (σ of the minimum, evaluations, status, why not located)."""
    try:
        s_min, iters, converged = parabolic_minimum(
            f, -h1, 0.0, h2, memo[-h1][0], memo[0.0][0], memo[h2][0],
            0.5 * options.minimum_tolerance * (h1 + h2),
            options.max_location_iterations)  # (a bracket of ± 2 tol: ± the fraction)
    except LocationFailed as exc:
        return 0.0, 0, "bracketed", f"location failed: {exc}"
    if not converged:
        return s_min, iters, "bracketed", "minimizer did not converge"
    return s_min, iters, "located", ""
