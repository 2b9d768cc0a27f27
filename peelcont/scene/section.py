"""Base class of the scene's sections: check every field on construction.

A section is a frozen dataclass whose fields are declared with
:mod:`peelcont.scene.parameter`; constructing one checks and normalises every value
(so an invalid section cannot exist) and then the rules that relate several keys.
Change a section with :func:`dataclasses.replace`, which validates again.
"""

from __future__ import annotations

import dataclasses
from typing import Any, ClassVar

from peelcont.scene.parameter import PARAM, Param


class Section:
    """Mixin of the section dataclasses; ``section_name`` is the TOML table name."""

    section_name: ClassVar[str]

    def __post_init__(self) -> None:
        for name, param in self.params().items():
            value = param.check(f"{self.section_name}.{name}", getattr(self, name))
            object.__setattr__(self, name, value)
        self._check_relations()

    def _check_relations(self) -> None:
        """Check rules between keys; the section raises SceneValueError if one fails."""

    @classmethod
    def params(cls) -> dict[str, Param]:
        """Return the section's keys and their :class:`Param`, in declaration order."""
        return {f.name: f.metadata[PARAM] for f in dataclasses.fields(cls)}

    def to_dict(self) -> dict[str, Any]:
        """Return the keys and values, leaving out absent optional keys (TOML has no null)."""
        return {name: getattr(self, name) for name in self.params()
                if getattr(self, name) is not None}
