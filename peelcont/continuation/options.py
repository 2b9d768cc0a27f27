"""Options of the pseudo-arclength continuation: one frozen, validated dataclass.

Change options with :func:`dataclasses.replace`, which re-runs the validation. Steps and
tolerances are relative to the scales of the problem (:mod:`~peelcont.continuation.
scales`): arc lengths are measured in

    ds² = Σ_i (w_i dq_i)² + (w_λ dλ)²,

with w_i from ``problem.norm_weights()`` where the problem states them (the peeling
model: 1 for lengths, a length for rotations, so that a rotation and a displacement of
the same geometric size count the same; for the beam, docs/theory.md §2, every length is in
nm, so arc lengths are nm too) and w_λ = ``lambda_weight``; where it states none, w_i = 1/Q
and w_λ = ``lambda_weight``/Λ with Q and Λ taken from its initial state, so that the
unknowns' and λ's units do not matter. ``max_lambda_step`` is then in units of Λ, the
residual test relative to the force scale F. The λ bounds are always in λ's units.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from peelcont.defaults import CoreOptions
from peelcont.errors import PeelcontError

#: What ends a branch besides failure and ``max_steps``:
#: ``"detached"`` — the problem's ``terminal(q, λ)`` (or a λ bound);
#: ``"snap-off"`` — as soon as the snap-off point (first loss of stability) is located
#: (or earlier by terminal / λ bounds);
#: ``"lambda_max"`` — only the λ bounds ``lambda_min``/``lambda_max`` (terminal ignored).
STOP_CONDITIONS = ("detached", "snap-off", "lambda_max")

#: Bordered solvers of :mod:`peelcont.linalg.bordered` the corrector may use.
BORDERED_SOLVERS = ("deflated", "elimination")

#: Predictors: the tangent line, or the tangent plus the curvature of the last step.
PREDICTORS = ("hermite", "quadratic", "tangent")

#: Factorizations of K_qq: "auto" (LDLᵀ, banded LU on breakdown) or "lu" (always LU).
FACTORIZATIONS = ("auto", "lu")

#: Special points the stepper can locate (docs/theory.md §8); ``locate`` selects a subset.
LOCATE_KINDS = ("fold", "branch-point", "reaction-extremum", "snap-off", "near-singular")


class OptionsError(PeelcontError, ValueError):
    """Invalid continuation options; the message names the field and what is allowed."""


def _inf_to_str(v):
    if isinstance(v, float) and not math.isfinite(v):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")
    return v


@dataclass(frozen=True)
class ContinuationOptions(CoreOptions):
    """Settings of :class:`peelcont.continuation.Stepper`.

    The options a scene can state (``initial_step`` … ``n_eigenvalues``) are declared,
    with their defaults, by :class:`peelcont.defaults.CoreOptions`, from which the scene's
    ``[continuation]`` section takes its defaults too: ``ContinuationOptions()`` and a
    scene that states nothing trace alike. They come first, in the order below.

    Parameters
    ----------
    initial_step : float
        First arc-length step (clipped to ``max_step``), in the scaled norm below. The
        step then adapts, so this only matters for the first few points. Default 0.05.
    min_step : float
        The run fails (status "failed") when the step has to fall below this: a step that
        small means the corrector cannot follow the branch, and going on would only
        hide the problem. It also floors the length the increment test of ``tolerance``
        is relative to. Default 1e-7.
    max_step : float
        Upper bound on the arc-length step. The arc length is the scaled 2-norm over
        every unknown, so on a beam of many elements one step of modest Δλ already
        measures several units: ``max_lambda_step``, not this bound, then sets the output
        density (on the gecko strip Δu = 0.25 nm is about 3; a bound of 2 cost its
        branch 50 % more points). Default 50.
    max_lambda_step : float
        Cap on |Δλ| between consecutive points, in units of the λ scale Λ (λ's own unit
        for a problem that states its weights, such as the peeling model; see the
        module docstring) ("dense output", for the gecko strip: Δu ≤
        0.25 nm for the paper's curves, docs/theory.md §3). The predictor aims at 0.97 of
        the cap so the corrected point rarely exceeds it; one that does is rejected and
        retried shorter, so the cap holds strictly. Default 0.25.
    target_iterations : int
        Newton iterations per step the step control aims at: fewer → the step grows
        (up to ``max_growth``), more → it shrinks. A handful keeps the predictor inside
        Newton's quadratic basin with a margin, which is what prevents branch jumps.
        Default 4.
    max_iterations : int
        Newton iterations before a step is rejected and retried shorter. Default 15.
    tolerance : float
        What a converged point satisfies, both of: the residual's largest entry
        ``‖R(q, λ)‖∞ <= max(tolerance · force_scale, residual_floor)`` (the problem's
        typical nodal force, 1 if it states none, and its round-off level of the
        residual, 0 if it states none), and the Newton correction computed at that iterate,
        ``‖(δq, δλ)‖_W <= tolerance · max(h, min_step)``, measured in the scaled
        arc-length 2-norm above and relative to the step h (or to the bracketing step
        while a special point is located): the first asks for equilibrium, the second
        for a converged state, since small residuals can hide a soft direction. The
        correction estimates the accepted iterate's error (the next one's is of its
        square). An iterate whose correction has stalled at rounding level
        (≤ 100 ε ‖(q, λ)‖_W after two iterations) is accepted too. The initial state is
        polished to the residual test alone. Default 1e-8: on the gecko branches
        (E/E0 = 0.1, 1, 1e4) it changes the peak force, snap-off point and peeling work
        by less than 2e-9 relative against 1e-10, far below their discretization error
        (2.5e-4 at 300 elements, ``peelcont study accuracy-cost``).
    max_steps : int
        Accepted steps before the run stops (status "finished", stop reason
        "max_steps"). Default 100000.
    lambda_max, lambda_min : float
        The branch ends where λ leaves [lambda_min, lambda_max]; the crossing point is
        located and becomes the last point. Defaults 400 and 0 (in the unit of λ; for
        the gecko strip 400 nm is twice its length, and below its starting value λ = 0
        a branch has left the physical range: the pulled end below its initial height).
        ``math.inf`` / ``-math.inf`` remove a bound.
    stop : str
        One of :data:`STOP_CONDITIONS`. Default "detached".
    lambda_weight : float
        w_λ in the arc-length norm. For a kinematic control with λ a length, 1 is
        natural; a larger weight makes steps shorter in λ relative to q. Default 1.
    n_eigenvalues : int
        Lowest eigenvalues of K_qq reported at every accepted point (0: none). Stability
        comes from the inertia of the factorization whatever this is; the near-singular
        points need at least 1, and 0 saves the banded eigensolver. Default 3.
    locate_ripples : bool
        Locate also the reaction extrema and near-singular minima that the problem's
        ripple rule (``problem.ripple``, docs/protocol.md) classifies as ripples of its
        discretization. Default False: those are counted (``Counters.ripple_extrema``,
        ``ripple_minima``) and not located, which saves their location solves; the
        peeling model's rule (:meth:`peelcont.model.problem.PeelingProblem.ripple`)
        never classifies a maximum above every reaction before it, so the peak force
        stays located.
    max_retries : int
        Rejections allowed for one step before the run fails.
    jump_factor : float
        Branch-jump guard: a converged point farther than ``jump_factor · step`` from its
        predictor is rejected, because Newton landing far from the tangent line is what
        a jump to another branch looks like; symmetrically, the previous point must lie
        within ``jump_factor`` (relative) of the new point's backward tangent line. The
        ratio is the tangent of the angle between the chord and the tangent, so 0.3
        allows about 17°. Along a branch of curvature κ it is about κ·step/2, so the guard
        also bounds κ·step.
    max_angle : float
        Second guard [rad]: the tangent may turn at most this much in one step. It keeps
        tight folds resolved by several points instead of being cut across.
    max_growth : float
        Largest factor by which the step may grow from one accepted step to the next.
    state_stride : int
        Every ``state_stride``-th state vector is kept in the result (plus the first, the
        last and those of special points).
    checkpoint_every : int
        Write the full stepper state every this many accepted steps (0: never).
    checkpoint_path : str or None
        Where the checkpoint goes (required when ``checkpoint_every > 0``).
    bordered_solver : str
        ``"deflated"`` (default; accurate at and next to an exact fold) or
        ``"elimination"`` (plain block elimination, for comparison), see
        :mod:`peelcont.linalg.bordered`.
    predictor : str
        ``"hermite"`` (default): the Hermite polynomial through the last three points and
        their tangents, extrapolated by the step (degree 5, error O(h⁶) along a smooth
        branch; :meth:`~peelcont.continuation.pseudo_arclength.PseudoArclength.predict_hermite`).
        On the gecko branch it needs 1288 linearizations to snap-off where
        ``"quadratic"`` needs 1905. ``"quadratic"``: the tangent predictor plus the
        branch's curvature estimated from the last two tangents (error O(h³)).
        ``"tangent"``: the classical Euler predictor. All are projected onto the step's
        constraint; the branch-jump guards always measure from the tangent line,
        whichever predictor starts Newton.
    factorization : str
        ``"auto"`` (banded LDLᵀ, LU only on breakdown) or ``"lu"`` (always LAPACK's
        banded LU, with the inertia counted from eigenvalues: slower, for verification).
    locate : tuple of str
        Which of :data:`LOCATE_KINDS` are detected and located.
    location_tolerance : float
        Special points are located to this arc-length precision (bracket width); their
        ``precision`` field reports what was reached. A reaction extremum whose rate is
        flat is located to the wider width over which d(reaction)/ds changes by
        :data:`~peelcont.continuation.events.RATE_RESOLUTION` of the reaction (inside
        it the rate is rounding and the reaction the same to rounding).
    max_location_iterations : int
        Root-finder iterations before a special point is reported as only "bracketed".
    minimum_tolerance : float
        Near-singular points (local minima of the lowest eigenvalue μ) are located to
        this fraction of the two steps around them. μ is flat at its minimum, so the
        reported eigenvalue is off by about ½ μ'' δ² — relative to μ's variation over the
        steps, about the square of this fraction (1e-10 at the default). The computed μ
        itself scatters by ~1e-11 relative (the eigensolver, not the Newton tolerance),
        which in the flattest minima of the E0/10 branch is the variation of μ over ~1e-4
        of the bracket: there the minimizer's last evaluations, and the position it
        reports, are decided by that scatter, while the eigenvalue stays exact to it.
        Past that resolution the minimizer only closes its bracket with steps of the
        tolerance (:func:`~peelcont.continuation.special_points.parabolic_minimum`), so
        a tighter value costs little: on E0/10, 6.4 solves per minimum at 1e-5, 6.6 at
        1e-10. A soft strip has one minimum per element its peel front crosses.
    near_singular_ratio : float or None
        A local minimum μ of the lowest eigenvalue on a stable part is reported as a
        near-singular point when μ <= ratio · (largest lowest-eigenvalue seen so far);
        None reports every local minimum.
    work_tolerance : float
        Relative difference between the peeling work integral and the energy identity
        above which ``Branch.work_agreement`` is False.
    reaction_tolerance : float
        Resolution of the reaction curve: a step is rejected (and the next one limited)
        when the reaction is not represented by its end values and slopes, i.e. when
        ``|ΔP − h (P'_a + P'_b)/2| > reaction_tolerance · max(|P_a|, |P_b|, max |P|)`` (the
        trapezoid-rule error of ∫ P' dσ, of order h³ P‴). The arc-length norm measures
        the state, not the reaction: on a stiff strip the state turns slowly while P
        halves within 0.5 nm, and without this guard those steps are too long for the
        work integral. It is what the energy identity of the peeling work needs (not the
        Newton ``tolerance``: docs/theory.md §8, "What limits the energy identity"): its
        quadrature error falls as about the 5/3 power of this tolerance. Default 3e-6,
        which keeps the identity within 1e-8 on the gecko strips from E/E0 = 1/30 to 1e4
        (``python studies/identity_scan.py``); above that stiffness the reaction's own
        rounding error sets the identity's floor. On the soft strip (E0/10), whose
        reaction ripples by ~0.4 % each time the peel front crosses an element, it sets
        the output density; it also keeps each ripple resolved by enough points that
        every reaction extremum is detected.
    initial_direction : int
        +1: start with dλ/ds > 0; −1: with dλ/ds < 0. (At an exact fold, where dλ/ds = 0,
        the sign instead makes the largest scaled component of the tangent positive.)
    """

    max_retries: int = 12
    jump_factor: float = 0.3
    max_angle: float = 0.5
    max_growth: float = 2.0
    state_stride: int = 1
    checkpoint_every: int = 0
    checkpoint_path: str | None = None
    bordered_solver: str = "deflated"
    predictor: str = "hermite"
    factorization: str = "auto"
    locate: tuple = field(default=LOCATE_KINDS)
    location_tolerance: float = 1e-10
    max_location_iterations: int = 60
    minimum_tolerance: float = 1e-5
    near_singular_ratio: float | None = 0.1
    work_tolerance: float = 1e-6
    initial_direction: int = 1

    def __post_init__(self):
        _coerce_numbers(self)
        _check_ranges(self)
        _check_choices(self)

    def _fail(self, name, what):
        raise OptionsError(f"continuation.{name} = {getattr(self, name)!r}: {what}")

    def to_dict(self) -> dict:
        """JSON-safe dict (infinities as the strings "inf"/"-inf")."""
        d = dataclasses.asdict(self)
        d["locate"] = list(self.locate)
        return {k: _inf_to_str(v) for k, v in d.items()}

    @classmethod
    def from_dict(cls, d: dict) -> "ContinuationOptions":
        """Inverse of :meth:`to_dict`; unknown keys raise :class:`OptionsError`."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            raise OptionsError(f"unknown continuation option(s): {', '.join(unknown)}")
        d = dict(d)
        if "locate" in d and isinstance(d["locate"], list):
            d["locate"] = tuple(d["locate"])
        return cls(**d)

    def with_changes(self, **changes) -> "ContinuationOptions":
        """``dataclasses.replace(self, **changes)`` (validated)."""
        return dataclasses.replace(self, **changes)

    #: Fields that do not change the computed path (they may differ on resume).
    PATH_NEUTRAL = ("max_steps", "checkpoint_every", "checkpoint_path", "stop",
                    "lambda_max", "lambda_min")


def _coerce_numbers(opts: ContinuationOptions) -> None:
    """Floats and integers of the options as numbers of their type (strings of numbers,
    integral floats accepted), or an OptionsError naming the field."""
    floats = ("initial_step", "min_step", "max_step", "max_lambda_step", "tolerance",
              "lambda_max", "lambda_min", "lambda_weight", "jump_factor", "max_angle",
              "max_growth", "location_tolerance", "work_tolerance", "reaction_tolerance",
              "minimum_tolerance")
    for name in floats:
        v = getattr(opts, name)
        if isinstance(v, str):
            try:
                v = float(v)
            except ValueError:
                opts._fail(name, "must be a number")
        if isinstance(v, bool) or not isinstance(v, (int, float)) or math.isnan(v):
            opts._fail(name, "must be a number")
        object.__setattr__(opts, name, float(v))
    ints = ("target_iterations", "max_iterations", "max_steps", "n_eigenvalues",
            "max_retries", "state_stride", "checkpoint_every", "max_location_iterations",
            "initial_direction")
    for name in ints:
        v = getattr(opts, name)
        if isinstance(v, bool) or not isinstance(v, int):
            if isinstance(v, float) and v.is_integer():
                object.__setattr__(opts, name, int(v))
            else:
                opts._fail(name, "must be an integer")


def _check_ranges(opts: ContinuationOptions) -> None:
    """Every number within its range (OptionsError naming the field otherwise)."""
    positive = ("initial_step", "min_step", "max_step", "max_lambda_step", "tolerance",
                "lambda_weight", "jump_factor", "max_angle", "location_tolerance",
                "work_tolerance", "reaction_tolerance", "minimum_tolerance")
    for name in positive:
        if not getattr(opts, name) > 0:
            opts._fail(name, "must be > 0")
    for name in ("initial_step", "min_step", "max_step", "tolerance", "lambda_weight",
                 "jump_factor", "max_angle", "location_tolerance", "work_tolerance"):
        if not math.isfinite(getattr(opts, name)):
            opts._fail(name, "must be finite")
    if not opts.min_step <= opts.max_step:
        opts._fail("min_step", f"must be <= max_step = {opts.max_step}")
    if not opts.min_step <= opts.initial_step:
        opts._fail("initial_step", f"must be >= min_step = {opts.min_step}")
    if not opts.tolerance < 1:
        opts._fail("tolerance", "must be < 1 (it is relative)")
    if not opts.minimum_tolerance < 1:
        opts._fail("minimum_tolerance", "must be < 1 (it is relative)")
    if not opts.max_angle < math.pi:
        opts._fail("max_angle", "must be < pi")
    if not opts.max_growth >= 1.0 or not math.isfinite(opts.max_growth):
        opts._fail("max_growth", "must be a finite number >= 1")
    if not 1 <= opts.target_iterations <= opts.max_iterations:
        opts._fail("target_iterations", "must lie in [1, max_iterations]")
    for name in ("max_steps", "state_stride", "max_location_iterations"):
        if getattr(opts, name) < 1:
            opts._fail(name, "must be >= 1")
    for name in ("n_eigenvalues", "max_retries", "checkpoint_every"):
        if getattr(opts, name) < 0:
            opts._fail(name, "must be >= 0")
    if not opts.lambda_min < opts.lambda_max:
        opts._fail("lambda_min", f"must be < lambda_max = {opts.lambda_max}")


def _check_choices(opts: ContinuationOptions) -> None:
    """The choices (stop, solvers, predictor, factorization, locate, ...) among their
    allowed values and consistent with each other."""
    if opts.stop not in STOP_CONDITIONS:
        opts._fail("stop", f"must be one of {', '.join(STOP_CONDITIONS)}")
    if opts.bordered_solver not in BORDERED_SOLVERS:
        opts._fail("bordered_solver", f"must be one of {', '.join(BORDERED_SOLVERS)}")
    if opts.predictor not in PREDICTORS:
        opts._fail("predictor", f"must be one of {', '.join(PREDICTORS)}")
    if opts.factorization not in FACTORIZATIONS:
        opts._fail("factorization", f"must be one of {', '.join(FACTORIZATIONS)}")
    if not isinstance(opts.locate_ripples, bool):
        opts._fail("locate_ripples", "must be true or false")
    if opts.initial_direction not in (1, -1):
        opts._fail("initial_direction", "must be +1 or -1")
    if opts.checkpoint_every > 0 and not opts.checkpoint_path:
        opts._fail("checkpoint_path", "is required when checkpoint_every > 0")
    if opts.checkpoint_path is not None:
        object.__setattr__(opts, "checkpoint_path", str(opts.checkpoint_path))
    if isinstance(opts.locate, str):
        object.__setattr__(opts, "locate", (opts.locate,))
    locate = tuple(opts.locate)
    unknown = [k for k in locate if k not in LOCATE_KINDS]
    if unknown:
        opts._fail("locate", f"unknown kinds {unknown}; allowed: {', '.join(LOCATE_KINDS)}")
    object.__setattr__(opts, "locate", locate)
    if opts.stop == "snap-off" and "snap-off" not in locate:
        opts._fail("stop", "'snap-off' needs 'snap-off' in locate")
    if opts.near_singular_ratio is not None:
        v = opts.near_singular_ratio
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
            opts._fail("near_singular_ratio", "must be > 0 or None")
        object.__setattr__(opts, "near_singular_ratio", float(v))
