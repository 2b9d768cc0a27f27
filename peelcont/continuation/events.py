"""Everything special on a branch is an :class:`Event`: a test function, a locate rule,
a terminal flag (the idea of scipy's ``solve_ivp`` events, extended).

An event has a scalar test function ψ of a solved :class:`~peelcont.continuation.point.
Point` and one of three **locate rules** (``Event.locate``):

``"root"``
    ψ changes sign between two accepted points (``crossed``); the root is located on the
    branch re-solved at intermediate arc lengths (:mod:`~peelcont.continuation.
    special_points`, Brent's method).
``"minimum"``
    A positive local minimum of ψ over two steps, located by safeguarded parabolic
    interpolation (the near-singular points).
``"point"``
    A condition of an accepted point (``ψ(point) > 0``): nothing to locate, the point
    where it first holds is the event (a problem's end of the branch, e.g. a strip that
    is detached).

``terminal`` events end the branch: a terminal root ends it *at the root* (the branch's
last point is the located state) unless ``ends_at_root`` is False (then at the end of
the step that holds it, e.g. "stop at the first loss of stability"); a terminal
condition ends it at the accepted point. ``once`` events fire at most once per branch
(and only if :meth:`Event.armed` at the start). Every located or bracketed root and
minimum with ``record`` is reported in the one list ``Branch.special_points`` with its
``status`` "located" or "bracketed".

=======================  ==================================  ==============================
event                    test function ψ                     special point (theory §8)
=======================  ==================================  ==============================
FoldEvent                dλ/ds (λ-part of the unit tangent)  fold in λ (K_qq singular)
BranchPointEvent         crossing eigenvalue μ_m of K_qq;    simple branch point: det of
                         detected by the sign of det of the  the bordered matrix changes
                         bordered matrix                     sign while dλ/ds keeps it
ReactionExtremumEvent    d(reaction)/ds                      peak (or valley) of the
                                                             reaction
StabilityLossEvent       lowest eigenvalue μ_0               first loss of stability
NearSingularEvent        lowest eigenvalue μ_0 (minimum)     near-singular point
LambdaBoundEvent         λ − bound                           end of the branch (terminal)
StopCondition            a problem's condition               end of the branch (terminal)
=======================  ==================================  ==============================

Why the branch-point test is a determinant *sign* but its location uses an eigenvalue:
det M of the bordered matrix [[K, R_λ], [tᵀW², w_λ² t_λ]] is, up to a positive factor,
⟨t, t⟩ times the orientation-relative determinant of [K R_λ]; it changes sign exactly at
simple branch points and not at folds, and its sign comes free with the LDLᵀ. Its
magnitude, however, is a product of n pivots, useless for root finding; the eigenvalue of
K_qq that crosses zero there (index m = the smaller of the two inertias) is a smooth
test function with a simple root at the same point.

Ripples: a problem may state a rule (``problem.ripple(detection)``, docs/protocol.md)
that classifies a detected reaction extremum or near-singular minimum, before it is
located, as a ripple of its discretization (e.g. one per element the peel front
crosses). Unless ``ContinuationOptions.locate_ripples`` is set, such a detection is
counted (``Counters.ripple_extrema``, ``ripple_minima``) and not located: it costs no
solve and is not a special point. The rule sees a :class:`Detection`, built from the
accepted points alone (:func:`extremum_detection`, :func:`minimum_detection`).

User events: any callable ``f(point) -> float`` with optional attributes ``kind`` (str),
``terminal`` (bool) and ``direction`` (+1: only increasing crossings, −1: only
decreasing, 0: both) is wrapped in a :class:`UserEvent`; its roots are located and
recorded like the built-in ones. A problem's own events come from ``problem.events()``.
"""

from __future__ import annotations

import dataclasses
import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

from peelcont.continuation.pairs import slope_roots
from peelcont.continuation.special_points import locate_minimum, locate_root


#: Resolution of d(reaction)/ds (per unit arc length) relative to the reaction: a
#: reaction extremum is located to the σ-width over which its rate changes by this much
#: of the reaction, where that is wider than ``location_tolerance`` (a flat extremum;
#: inside that width the reaction is the same to rounding, and the rate follows the
#: rounding of the tangent solve rather than its root). Relative, so that units do not
#: matter.
RATE_RESOLUTION = 1e-12


def _sign(v: float) -> int:
    return (v > 0) - (v < 0)


class Event(ABC):
    """Base class: ψ(point), its locate rule, and what the event does to the branch.

    Attributes
    ----------
    kind : str
        Kind of the special point (a subclass may refine it per crossing).
    locate : str
        "root", "minimum" or "point" (see the module docstring).
    terminal : bool
        If True the branch ends at the event.
    ends_at_root : bool
        For a terminal root: the branch ends at the located root (True) or at the end of
        the step that holds it (False).
    once : bool
        The event fires at most once per branch.
    direction : int
        +1, −1 or 0 (see module docstring).
    record : bool
        Whether located roots become entries of ``Branch.special_points``.
    stop_message : str
        The branch's message when it ends at this event ("" : a generic one).
    """

    kind = "event"
    locate = "root"
    terminal = False
    ends_at_root = True
    once = False
    direction = 0
    record = True
    stop_message = ""

    @abstractmethod
    def __call__(self, point) -> float:
        """ψ at a solved point."""

    def armed(self, start) -> bool:
        """Whether a ``once`` event can still fire on a branch that starts at ``start``."""
        return True

    @property
    def stop_reason(self) -> str:
        """The branch's ``stop_reason`` when it ends at this event."""
        return self.kind

    def message(self) -> str:
        return self.stop_message or f"the problem reports: {self.kind}"

    def locatable(self, a, b) -> bool:
        """False if the root cannot be located in this step (reported bracketed)."""
        return True

    def estimate(self, a, b, metric):
        """A first guess of the root's σ in the step a → b, or None."""
        return None

    def find(self, a, b, ctx, found):
        """The special point of the step a → b (the locate rule of a root event);
        ``found`` are the special points already found in the step."""
        return locate_root(self, a, b, ctx)

    def noise(self, a, b) -> float:
        """|ψ| below this at both ends is rounding, not a sign change."""
        return 0.0

    def resolution(self, a, b) -> float:
        """Changes of ψ below this on the step a → b are not resolved: its root is located
        to ``location_tolerance`` or to the σ-width over which ψ changes by this,
        whichever is wider (0: to ``location_tolerance``)."""
        return 0.0

    def crossed(self, a, b) -> bool:
        """True if ψ changes sign strictly between the accepted points a and b."""
        return self._crossed_values(a, b, self(a), self(b))

    def _crossed_values(self, a, b, fa, fb) -> bool:
        """:meth:`crossed` from ψ(a) = fa and ψ(b) = fb."""
        if not (math.isfinite(fa) and math.isfinite(fb)):
            return False
        if not (fa < 0.0 < fb or fb < 0.0 < fa):  # (no strict sign change)
            return False
        if max(abs(fa), abs(fb)) <= self.noise(a, b):
            return False
        return self.direction == 0 or self.direction == _sign(fb - fa)

    def test_function(self, a, b, ctx):
        """ψ as a function of a solved point, valid on the step from a to b."""
        return self

    def eigen_index(self, a, b):
        """Index of the eigenvalue the test function needs on this step, or None."""
        return None

    def classify(self, a, b) -> tuple[str, str]:
        """(kind, detail) of the special point in the step from a to b."""
        return self.kind, ""


class FoldEvent(Event):
    """Fold (limit point) in λ: dλ/ds changes sign."""

    kind = "fold"

    def __call__(self, point) -> float:
        return point.tl

    def crossed(self, a, b) -> bool:
        fa, fb = a.tl, b.tl  # (ψ without its calls; most steps: no sign change)
        return (fa < 0.0 < fb or fb < 0.0 < fa) and self._crossed_values(a, b, fa, fb)

    def noise(self, a, b) -> float:
        return 1e-14

    def classify(self, a, b):
        return "fold", ("maximum of lambda" if a.tl > 0 else "minimum of lambda")


class ReactionExtremumEvent(Event):
    """Extremum of the reaction along the branch: d(reaction)/ds changes sign."""

    kind = "reaction-extremum"

    def __call__(self, point) -> float:
        return point.reaction_rate

    def crossed(self, a, b) -> bool:
        fa, fb = a.reaction_rate, b.reaction_rate
        return (fa < 0.0 < fb or fb < 0.0 < fa) and self._crossed_values(a, b, fa, fb)

    def noise(self, a, b) -> float:
        # a reaction that is constant up to rounding (e.g. zero on a detached strip)
        return 1e-12 * (1.0 + abs(a.reaction) + abs(b.reaction))

    def resolution(self, a, b) -> float:
        """:data:`RATE_RESOLUTION` of the reaction at the step's ends."""
        return RATE_RESOLUTION * (abs(a.reaction) + abs(b.reaction))

    def classify(self, a, b):
        return ("reaction-max", "") if a.reaction_rate > 0 else ("reaction-min", "")

    def estimate(self, a, b, metric):
        """First guess of the root's σ in the step a → b: the zero of dP/dσ of the cubic
        Hermite interpolant of the reaction from P and its slopes at both ends (the
        slope at b per σ is P'_b / ⟨t_a, t_b⟩_W, as in the work's quadrature); None if
        it has no zero inside."""
        h = b.step
        c = metric.inner(a.tq, a.tl, b.tq, b.tl)
        if not (h > 0 and c > 0):
            return None
        roots, _ = slope_roots(0.0, a.reaction, a.reaction_rate, h, b.reaction,
                               b.reaction_rate / c)
        return roots[0] if len(roots) == 1 else None


class BranchPointEvent(Event):
    """Simple branch point: the sign of det of the bordered matrix changes."""

    kind = "branch-point"

    def __call__(self, point) -> float:
        return float(point.det_sign)

    def crossed(self, a, b) -> bool:
        return a.det_sign * b.det_sign < 0

    def locatable(self, a, b) -> bool:
        """One eigenvalue crosses (the inertia changes by one)."""
        return abs(a.inertia - b.inertia) == 1

    def eigen_index(self, a, b):
        return min(a.inertia, b.inertia)

    def test_function(self, a, b, ctx):
        m = self.eigen_index(a, b)
        return lambda p: ctx.eigenvalue(p, m)

    def classify(self, a, b):
        if b.inertia > a.inertia:
            return "branch-point", "stability lost"
        if b.inertia < a.inertia:
            return "branch-point", "stability regained"
        return "branch-point", ""


class StabilityLossEvent(Event):
    """The first loss of stability: the inertia of K_qq leaves 0 (once per branch, and
    only if the branch starts stable).

    When the inertia rises by one in a step that holds exactly one located fold or
    branch point, the loss of stability *is* that point (on a regular branch K_qq is
    singular only at folds and branch points: if K φ = 0 then φᵀR_λ t_λ = 0, so either
    t_λ = 0, a fold, or φᵀR_λ = 0 and [K R_λ] is rank deficient, a branch point), and it
    is recorded as such (same state, no extra solves). Otherwise it is located on its
    own as the root of the lowest eigenvalue.

    Parameters
    ----------
    kind : str
        The name of the point (``ContinuationOptions.locate`` calls it "snap-off").
    terminal : bool
        End the branch at the end of the step that holds it.
    tolerance : float
        Arc-length tolerance within which it coincides with a fold or branch point
        located on its own.
    """

    once = True
    ends_at_root = False

    def __init__(self, kind: str = "stability-loss", terminal: bool = False,
                 tolerance: float = 0.0):
        self.kind = kind
        self.terminal = bool(terminal)
        self.tolerance = float(tolerance)
        self.stop_message = f"the {kind} point (first loss of stability) is located"

    def __call__(self, point) -> float:
        return 1.0 if point.inertia == 0 else -1.0

    def armed(self, start) -> bool:
        return bool(start.stable)

    def crossed(self, a, b) -> bool:
        return a.inertia == 0 and b.inertia > 0

    def eigen_index(self, a, b):
        return 0

    def test_function(self, a, b, ctx):
        return lambda p: ctx.eigenvalue(p, 0)

    def find(self, a, b, ctx, found):
        partners = [sp for sp in found if sp.kind in ("fold", "branch-point")]
        if len(partners) == 1 and partners[0].located and b.inertia == a.inertia + 1:
            sp = partners[0]
            return dataclasses.replace(sp, kind=self.kind, coincides_with=sp.kind,
                                       order=sp.arc_length, state=sp.state.copy(),
                                       energies=dict(sp.energies), detail="")
        point = super().find(a, b, ctx, found)
        for sp in partners:
            if abs(sp.arc_length - point.arc_length) <= \
                    1e3 * self.tolerance + sp.precision + point.precision:
                point.coincides_with = sp.kind
                point.order = sp.arc_length
                break
        return point


class NearSingularEvent(Event):
    """A positive local minimum of the lowest eigenvalue μ_0 on the stable branch: a near
    miss of a fold (locate rule "minimum", over the two steps around the discrete
    minimum).

    Parameters
    ----------
    ratio : float or None
        Only minima below ``ratio`` times the largest μ_0 seen so far (and at the
        neighbours) count; None: every positive minimum.
    """

    kind = "near-singular"
    locate = "minimum"

    def __init__(self, ratio):
        self.ratio = ratio

    def __call__(self, point) -> float:
        return point.lowest_eigenvalue

    def detected(self, p0, p1, p2, mu_max: float) -> bool:
        """True if the accepted p0, p1, p2 (stable, with eigenvalues) bracket a minimum."""
        # (asked at every point of a run with eigenvalues: Point.stable, inertia 0, and
        # the three values read without property calls or a generator)
        if not (p0.inertia == 0 and p1.inertia == 0 and p2.inertia == 0):
            return False
        e0, e1, e2 = p0.eigenvalues, p1.eigenvalues, p2.eigenvalues
        if not (e0.size and e1.size and e2.size):
            return False
        m0, m1, m2 = float(e0[0]), float(e1[0]), float(e2[0])
        if not (m1 < m0 and m1 <= m2 and m1 > 0):
            return False
        return self.ratio is None or m1 <= self.ratio * max(mu_max, m0, m2)

    def find_minimum(self, p0, p1, p2, ctx):
        return locate_minimum(p0, p1, p2, ctx)


class StopCondition(Event):
    """A condition of an accepted point that ends the branch there (locate rule
    "point"): ``test(point)`` true. ``ContinuationOptions.stop = "lambda_max"`` ignores
    the problem's stop conditions.

    Parameters
    ----------
    kind : str
        The branch's ``stop_reason`` when it ends here.
    test : callable
        ``test(point) -> bool``.
    message : str, optional
    """

    locate = "point"
    terminal = True
    record = False

    def __init__(self, kind: str, test, message: str = ""):
        self.kind = kind
        self.test = test
        self.stop_message = message

    def __call__(self, point) -> float:
        return 1.0 if self.test(point) else -1.0


class LambdaBoundEvent(Event):
    """λ reaches ``lambda_max`` (direction +1) or ``lambda_min`` (−1): the branch ends."""

    terminal = True
    record = False

    def __init__(self, bound: float, direction: int):
        self.bound = float(bound)
        self.direction = direction
        self.kind = "lambda-max" if direction > 0 else "lambda-min"
        self.stop_message = f"lambda reached {self.stop_reason}"

    @property
    def stop_reason(self) -> str:
        return self.kind.replace("-", "_")

    def __call__(self, point) -> float:
        return point.lam - self.bound

    def crossed(self, a, b) -> bool:
        fa, fb = a.lam - self.bound, b.lam - self.bound  # (ψ without its calls)
        return (fa < 0 <= fb) if self.direction > 0 else (fa > 0 >= fb)


class UserEvent(Event):
    """Adapter for a plain callable ``f(point) -> float``: its attributes ``kind``,
    ``terminal`` and ``direction`` (optional), or the same as keywords."""

    def __init__(self, fn, *, kind=None, terminal=None, direction=None):
        self.fn = fn
        self.kind = str(kind if kind is not None else
                        getattr(fn, "kind", getattr(fn, "__name__", "event")))
        self.terminal = bool(terminal if terminal is not None else
                             getattr(fn, "terminal", False))
        self.direction = int(direction if direction is not None else
                             getattr(fn, "direction", 0))

    def __call__(self, point) -> float:
        return float(self.fn(point))

    def crossed(self, a, b) -> bool:
        """:meth:`Event.crossed`, calling the user's function once per accepted point:
        a step starts where the step before ended, whose value at its end is kept."""
        last = self.__dict__.get("_last")
        fa = last[1] if last is not None and last[0] is a else self(a)
        fb = self(b)
        self._last = (b, fb)
        return self._crossed_values(a, b, fa, fb)


#: Accepted points searched back for the previous turn of a detection's quantity.
TURN_LOOKBACK = 400


@dataclass(frozen=True)
class Detection:
    """A reaction extremum or a positive minimum of the lowest eigenvalue as detected on
    the accepted points, before it is located: what a problem's ``ripple`` rule sees.

    Attributes
    ----------
    kind : str
        "reaction-max", "reaction-min" or "near-singular".
    lam, value : float
        λ and the quantity (the reaction, or the lowest eigenvalue) at the accepted
        point of the turn: the more extreme end of the step, or the minimum's point.
    neighbours : tuple of float
        The quantity at the accepted points around it (the step's other end; or both
        neighbours of a minimum).
    previous_lam, previous_value : float
        The previous turn of the same quantity on the accepted points (an extremum of
        either kind, or a discrete minimum), nan if there is none within
        :data:`TURN_LOOKBACK` points.
    reaction_max : float
        The largest reaction on the accepted points before the step (before the
        minimum's point): −inf where there are none.
    """

    kind: str
    lam: float
    value: float
    neighbours: tuple
    previous_lam: float
    previous_value: float
    reaction_max: float


def _previous_turn(lam, values, minimum: bool):
    """(λ, value) of the last discrete turn of ``values`` before their last entry (a
    local minimum if ``minimum``, else any extremum), or (nan, nan)."""
    n = len(values)
    lo = max(1, n - 1 - TURN_LOOKBACK)
    for i in range(n - 2, lo - 1, -1):
        left, mid, right = values[i - 1], values[i], values[i + 1]
        turn = (mid < left and mid <= right) if minimum else \
            (mid - left) * (right - mid) < 0
        if turn:
            return float(lam[i]), float(mid)
    return math.nan, math.nan


def _top(reaction) -> float:
    """The largest of ``reaction`` but its last entry (−inf where there is none)."""
    return float(max(reaction[:-1])) if len(reaction) > 1 else -math.inf


def extremum_detection(kind: str, a, b, history) -> Detection:
    """The :class:`Detection` of a reaction extremum of ``kind`` in the accepted step
    a → b (a the last point of ``history``)."""
    pick_b = (b.reaction > a.reaction) if kind == "reaction-max" else (b.reaction < a.reaction)
    at, other = (b, a) if pick_b else (a, b)
    prev = _previous_turn(history.lam, history.reaction, minimum=False)
    return Detection(kind, float(at.lam), float(at.reaction), (float(other.reaction),),
                     prev[0], prev[1], _top(history.reaction))


def minimum_detection(p0, p1, p2, history) -> Detection:
    """The :class:`Detection` of a near-singular minimum at the accepted p1 between p0
    and p2 (p1 the last point of ``history``)."""
    mu = [float(e[0]) if e.size else math.nan for e in
          history.eigenvalues[-TURN_LOOKBACK - 2:]]
    lam = history.lam[-len(mu):] if mu else []
    prev = _previous_turn(lam, mu, minimum=True)
    return Detection("near-singular", float(p1.lam), float(p1.eigenvalues[0]),
                     (float(p0.eigenvalues[0]), float(p2.eigenvalues[0])), prev[0], prev[1],
                     _top(history.reaction))
