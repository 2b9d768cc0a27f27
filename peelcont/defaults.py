"""The one set of continuation defaults, shared by the engine's options and the scene.

:class:`CoreOptions` declares the options a scene's ``[continuation]`` section can state,
with their defaults; :class:`peelcont.continuation.ContinuationOptions` extends it with the
engine's other settings, and the scene section (:class:`peelcont.scene.Continuation`)
takes its defaults from :data:`CONTINUATION_DEFAULTS`, read off it. So a run built from a
scene that states nothing and a run built from ``ContinuationOptions()`` trace the same
branch. The values are the scene's, which every run and every study use (the gecko
strip, docs/theory.md §3: Δu of at most 0.25 nm per point, up to twice the strip
length); what each one bounds is documented on ``ContinuationOptions``.

This module imports only the standard library, so a scene is loaded without importing
the engine (numpy, scipy, the linear algebra): ``peelcont check`` stays cheap.
"""

from dataclasses import dataclass, fields
from types import MappingProxyType


@dataclass(frozen=True)
class CoreOptions:
    """The continuation options a scene can state, with their defaults (documented, and
    validated, by :class:`peelcont.continuation.ContinuationOptions`)."""

    initial_step: float = 0.05
    min_step: float = 1e-7
    max_step: float = 50.0
    max_lambda_step: float = 0.25
    target_iterations: int = 4
    max_iterations: int = 15
    tolerance: float = 1e-8
    reaction_tolerance: float = 3e-6
    max_steps: int = 100000
    lambda_max: float = 400.0
    lambda_min: float = 0.0
    stop: str = "detached"
    lambda_weight: float = 1.0
    n_eigenvalues: int = 3
    locate_ripples: bool = False


#: Option name → default, for every option a scene can state.
CONTINUATION_DEFAULTS = MappingProxyType({f.name: f.default for f in fields(CoreOptions)})

#: Scene key of ``[continuation]`` → option name, where the two differ.
SCENE_OPTION_NAMES = MappingProxyType({"eigenvalues": "n_eigenvalues"})
