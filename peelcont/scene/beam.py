"""The ``[beam]`` section: which beam theory (docs/theory.md §4)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import flag
from peelcont.scene.section import Section


@dataclass(frozen=True)
class Beam(Section):
    """Beam theory of the strip.

    Parameters
    ----------
    shear : bool
        True: geometrically exact shear-flexible (Reissner) beam, (S1)–(S2).
        False: the shear-rigid (Euler–Bernoulli) limit GA_s → ∞. Default true.

    Raises
    ------
    SceneValueError
        A value has the wrong type.
    """

    section_name = "beam"

    shear: bool = flag(True, "true: Reissner (shear-flexible); false: shear-rigid")
