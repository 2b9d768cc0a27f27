"""The one set of continuation defaults, shared by the engine's options and the scene.

:class:`peelcont.continuation.ContinuationOptions` takes these values as its field
defaults and a scene's ``[continuation]`` section (:class:`peelcont.scene.Continuation`)
takes the same values for its keys, so a run built from a scene that states nothing and
a run built from ``ContinuationOptions()`` trace the same branch. The values are the
scene's, which every run and every study use (the gecko strip, docs/theory.md §3: Δu of
at most 0.25 nm per point, up to twice the strip length); what each one bounds is
documented on ``ContinuationOptions``.

This module imports nothing, so a scene is loaded without importing the engine (numpy,
scipy, the linear algebra): ``peelcont check`` and ``peelcont scenes`` stay cheap.
"""

from types import MappingProxyType

#: Option name → default, for every option a scene can state.
CONTINUATION_DEFAULTS = MappingProxyType({
    "initial_step": 0.05,
    "min_step": 1e-7,
    "max_step": 50.0,
    "max_lambda_step": 0.25,
    "target_iterations": 4,
    "max_iterations": 15,
    "tolerance": 1e-8,
    "max_steps": 100000,
    "lambda_max": 400.0,
    "lambda_min": 0.0,
    "stop": "detached",
    "lambda_weight": 1.0,
    "n_eigenvalues": 3,
})

#: Scene key of ``[continuation]`` → option name, where the two differ.
SCENE_OPTION_NAMES = MappingProxyType({"eigenvalues": "n_eigenvalues"})
