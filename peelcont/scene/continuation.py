"""The ``[continuation]`` section: options of the arc-length engine, as a scene states them.

Only types and ranges are checked here; what the numbers do is the engine's
business (docs/theory.md §8), and their defaults are the engine's too (one table,
:mod:`peelcont.defaults`). Step lengths are measured in the engine's scaled norm,
‖(Δu, ℓ Δθ, w Δλ)‖, with displacements in nm, rotations multiplied by the length
ℓ = ``rotation_length`` and Δλ by ``lambda_weight``: without the scaling a step
would mix nm and rad and its size would depend on the units.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from peelcont.defaults import CONTINUATION_DEFAULTS as _DEFAULT
from peelcont.defaults import SCENE_OPTION_NAMES
from peelcont.scene.parameter import SceneValueError, choice, flag, integer, real
from peelcont.scene.section import Section

MIN_TOLERANCE = 1e-15
"""Smallest Newton tolerance: a relative residual below a few rounding errors cannot be
reached in double precision, and every step would fail after max_iterations."""

MAX_ITERATIONS = 200
"""Most Newton iterations per step: a step that needs more is rejected and shortened
anyway; a million made a run of a dozen elements take minutes per step."""

MAX_TOLERANCE = 0.01
"""Largest Newton tolerance: with a coarser one the reaction is not resolved and a run
fails with "reaction unresolved" (above 1e-3 a run is warned, peelcont.scene.advice)."""

STOPS = ("detached", "snap-off", "lambda_max")
"""Allowed values of ``continuation.stop``."""

SCENE_ONLY = ("rotation_length",)
"""Keys of the section that are not engine options: the problem's, read by the model."""


@dataclass(frozen=True)
class Continuation(Section):
    """Pseudo-arclength continuation options of a scene (docs/theory.md §8).

    Every key but ``rotation_length`` is an option of
    :class:`peelcont.continuation.ContinuationOptions` under the same name
    (``eigenvalues`` is ``n_eigenvalues``) with the same default, taken from
    :data:`peelcont.defaults.CONTINUATION_DEFAULTS`; what each option bounds and why its
    default is what it is, is documented there. :meth:`option_values` maps a section
    onto the options. Here only types and ranges are checked.

    Parameters
    ----------
    initial_step : float
        First arc-length step in the scaled norm (nm), ``initial_step > 0`` and
        ``min_step <= initial_step <= max_step``. Default 0.05.
    min_step : float
        Smallest arc-length step before the run fails, ``min_step > 0``.
        Default 1e-7.
    max_step : float
        Largest arc-length step, ``max_step >= min_step``. Default 50.
    max_lambda_step : float
        Cap on |Δλ| per step, for dense output of the curve, ``> 0``; in nm for
        displacement control, rad for rotation, N/m for force. Default 0.25
        (Δu ≤ 0.25 nm, docs/theory.md §3).
    target_iterations : int
        Newton iterations per step the step control aims at,
        ``1 <= target_iterations <= max_iterations``. Default 4.
    max_iterations : int
        Newton iterations after which a step is rejected and shortened,
        ``2 <= max_iterations <= 200``. Default 15.
    tolerance : float
        Newton tolerance on the largest residual entry relative to the problem's force
        scale and on the last correction relative to the step, ``1e-15 <= tolerance <= 0.01``
        (above 1e-3 the run is warned).
        Default 1e-8.
    reaction_tolerance : float
        Resolution of the reaction curve between two points, relative to the largest
        reaction, ``0 < reaction_tolerance < 1``: it sets the accuracy of the peeling
        work's integral, and so of the energy identity (docs/theory.md §8).
        Default 3e-6.
    max_steps : int
        Continuation steps after which the run stops, ``max_steps >= 1``.
        Default 100000.
    lambda_max : float
        The run stops when λ exceeds it, ``lambda_max > 0``, in the unit of λ.
        Default 400 (nm of end displacement: twice the strip length).
    lambda_min : float
        The run stops when λ falls below it, ``lambda_min <= 0`` (the start is λ = 0).
        Default 0: a branch that returns below its starting load or lift has left the
        physical range (under displacement control the pulled end would go below its
        initial height, and the non-adhesive part of the strip, which has no contact
        with the substrate, would pass through it).
    stop : {"detached", "snap-off", "lambda_max"}
        What ends a successful run: full detachment of the strip, the first loss
        of stability (snap-off, docs/theory.md §8), or λ > ``lambda_max`` only. Exceeding
        ``lambda_max`` or ``max_steps`` always stops. Default ``"detached"``.
    rotation_length : float or None
        Length ℓ in nm that multiplies rotations in the arc-length norm,
        ``rotation_length > 0``; None (key absent): the strip height. Default None.
        A property of the problem's norm, not an engine option (see
        :attr:`peelcont.scene.Scene.rotation_length`).
    lambda_weight : float
        Weight w of Δλ in the arc-length norm (nm per unit of λ),
        ``lambda_weight > 0``. Default 1.0.
    eigenvalues : int
        How many of the lowest eigenvalues of K_qq to report per point,
        ``0 <= eigenvalues <= 10``. Default 3. Stability comes from the inertia of the
        LDLᵀ whatever this is; 0 saves the eigensolver (no near-singular points then).
    locate_ripples : bool
        Locate every reaction extremum and near-singular minimum, also those the model
        classifies as mesh ripples (one per element the peel front crosses, docs/mesh.md);
        false: those are counted, and reported with their amplitude, not located.
        Default false.

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range, or
        ``min_step <= initial_step <= max_step`` or
        ``target_iterations <= max_iterations`` fails.
    """

    section_name = "continuation"

    initial_step: float = real(_DEFAULT["initial_step"], "first arc-length step (scaled norm)",
                               "nm", gt=0, relation="min_step <= initial_step <= max_step")
    min_step: float = real(_DEFAULT["min_step"], "smallest arc-length step", "nm", gt=0)
    max_step: float = real(_DEFAULT["max_step"], "largest arc-length step", "nm", gt=0,
                           relation="max_step >= min_step")
    max_lambda_step: float = real(_DEFAULT["max_lambda_step"],
                                  "cap on |d lambda| per step, in the unit of lambda", gt=0)
    target_iterations: int = integer(_DEFAULT["target_iterations"],
                                     "Newton iterations the step control aims at", ge=1,
                                     relation="target_iterations <= max_iterations")
    max_iterations: int = integer(_DEFAULT["max_iterations"],
                                  "Newton iterations before a step is rejected", ge=2,
                                  le=MAX_ITERATIONS)
    tolerance: float = real(_DEFAULT["tolerance"],
                            "Newton tolerance, relative residual and correction",
                            ge=MIN_TOLERANCE, le=MAX_TOLERANCE)
    reaction_tolerance: float = real(_DEFAULT["reaction_tolerance"],
                                     "resolution of the reaction, relative", gt=0, lt=1)
    max_steps: int = integer(_DEFAULT["max_steps"], "continuation steps at most", ge=1)
    lambda_max: float = real(_DEFAULT["lambda_max"],
                             "stop when lambda exceeds it, in the unit of lambda", gt=0)
    lambda_min: float = real(_DEFAULT["lambda_min"],
                             "stop when lambda falls below it, in the unit of lambda", le=0)
    stop: str = choice(_DEFAULT["stop"], "what ends the run", STOPS)
    rotation_length: float | None = real(None, "length multiplying rotations in the norm",
                                         "nm", gt=0, optional=True,
                                         absent="the strip height")
    lambda_weight: float = real(_DEFAULT["lambda_weight"], "weight of d lambda in the norm",
                                gt=0)
    eigenvalues: int = integer(_DEFAULT["n_eigenvalues"], "lowest eigenvalues reported per point",
                               ge=0, le=10)
    locate_ripples: bool = flag(_DEFAULT["locate_ripples"],
                                "locate mesh-ripple extrema and minima one by one")

    def option_values(self) -> dict:
        """The section's engine options as ``ContinuationOptions`` keyword arguments:
        every key but ``rotation_length`` (the problem's norm), under its option name."""
        return {SCENE_OPTION_NAMES.get(name, name): value
                for name, value in dataclasses.asdict(self).items()
                if name not in SCENE_ONLY}

    def _check_relations(self) -> None:
        if self.max_step < self.min_step:
            raise SceneValueError("continuation.max_step", self.max_step,
                                  f"must satisfy max_step >= min_step = {self.min_step!r}",
                                  related=("continuation.min_step",))
        if not self.min_step <= self.initial_step <= self.max_step:
            raise SceneValueError(
                "continuation.initial_step", self.initial_step,
                f"must satisfy min_step <= initial_step <= max_step "
                f"(min_step = {self.min_step!r}, max_step = {self.max_step!r})",
                related=("continuation.min_step", "continuation.max_step"))
        if self.target_iterations > self.max_iterations:
            raise SceneValueError(
                "continuation.target_iterations", self.target_iterations,
                f"must satisfy target_iterations <= max_iterations = {self.max_iterations}",
                related=("continuation.max_iterations",))
