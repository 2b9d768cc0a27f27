"""The second parameter of a fold curve: a numeric scene key and its coordinate.

The fold system's residual depends on the parameter p only through the scene: the
problem is rebuilt at each p (:meth:`SceneParameter.problem_at`, a small cache keeps
the last ones). The coordinate followed is s = ln p with ``log`` (several decades of E
in even steps) or s = p.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass, field

#: Keys on which the residual depends linearly through the beam stiffness alone
#: (EA, GA_s, EI are all proportional to E): their p-derivative is exact (docs/folds.md).
LINEAR_STIFFNESS_KEYS = ("material.E",)


@dataclass(eq=False)
class SceneParameter:
    """A scene key followed along a fold curve.

    Parameters
    ----------
    scene : Scene
        The base scene (every other key as it is).
    key : str
        A numeric scene key, e.g. ``"material.E"``.
    log : bool
        Follow s = ln p instead of p (p > 0 required).
    """

    scene: object
    key: str
    log: bool = False
    _cache: OrderedDict = field(default_factory=OrderedDict, repr=False)

    def __post_init__(self):
        section, _, name = self.key.partition(".")
        value = getattr(getattr(self.scene, section, None), name, None)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"{self.key!r} is not a numeric scene key")
        if self.log and not value > 0:
            raise ValueError(f"--log needs a positive {self.key}, the scene has {value}")

    @property
    def value(self) -> float:
        """The base scene's value of the key."""
        section, _, name = self.key.partition(".")
        return float(getattr(getattr(self.scene, section), name))

    @property
    def linear_stiffness(self) -> bool:
        """True if p scales the beam's stiffness alone (the exact derivative applies)."""
        return self.key in LINEAR_STIFFNESS_KEYS

    def to_coordinate(self, p: float) -> float:
        return math.log(p) if self.log else float(p)

    def from_coordinate(self, s: float) -> float:
        return math.exp(s) if self.log else float(s)

    def dp_ds(self, s: float) -> float:
        return math.exp(s) if self.log else 1.0

    def problem_at(self, p: float):
        """The peeling problem of the scene with the key set to p (cached)."""
        from peelcont.model import PeelingProblem
        from peelcont.scene import load_scene

        p = float(p)
        if p in self._cache:
            self._cache.move_to_end(p)
            return self._cache[p]
        prob = PeelingProblem(load_scene(self.scene, {self.key: p}))
        self._cache[p] = prob
        while len(self._cache) > 8:
            self._cache.popitem(last=False)
        return prob
