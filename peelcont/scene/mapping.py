"""Scene ↔ plain dictionary (the parsed TOML document), with unknown names rejected.

A misspelt key must not be silently ignored (the run would use the default and
nobody would notice), so every unknown section or key is an error that suggests
the close match.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from peelcont.errors import SceneError
from peelcont.scene.parameter import SceneValueError
from peelcont.scene.scene import SECTION_TYPES, Scene
from peelcont.scene.suggest import close_match, did_you_mean

TOP_LEVEL_KEYS = ("name", "description")
"""Keys allowed outside the section tables."""


def unknown_section_message(name: str) -> str:
    """Return the message for an unknown section ``name``, with a suggestion."""
    return (f"unknown section [{name}]{did_you_mean(name, SECTION_TYPES, '[{}]')}; "
            f"allowed sections: {', '.join(SECTION_TYPES)}")


def unknown_key_message(section: str, key: str) -> str:
    """Return the message for an unknown ``section.key``, with a suggestion."""
    keys = SECTION_TYPES[section].params()
    return (f"unknown key {section}.{key}{did_you_mean(key, keys, section + '.{}')}; "
            f"allowed keys in [{section}]: {', '.join(keys)}")


def scene_from_dict(data: Mapping[str, Any], *, default_name: str = "scene") -> Scene:
    """Build and validate a :class:`Scene` from a parsed TOML document.

    Parameters
    ----------
    data : mapping
        Top-level ``name`` and ``description`` and one table per section; absent
        sections and keys take their defaults.
    default_name : str
        Name used when ``data`` has no ``name`` key.

    Returns
    -------
    Scene

    Raises
    ------
    SceneError
        An unknown section or key, a section that is not a table, or (as
        :class:`SceneValueError`) a value of the wrong type or out of range.
    """
    for key, value in data.items():
        if key in TOP_LEVEL_KEYS or key in SECTION_TYPES:
            continue
        if isinstance(value, Mapping):
            raise SceneError(unknown_section_message(key))
        match = close_match(key, (*TOP_LEVEL_KEYS, *SECTION_TYPES))
        hint = f" (did you mean {match}?)" if match else ""
        raise SceneError(f"unknown top-level key {key}{hint}; allowed: "
                         f"{', '.join(TOP_LEVEL_KEYS)} and the sections "
                         + ", ".join(f"[{s}]" for s in SECTION_TYPES))
    sections = {}
    for name, cls in SECTION_TYPES.items():
        table = data.get(name, {})
        if not isinstance(table, Mapping):
            raise SceneValueError(name, table, f"must be a table [{name}]")
        params = cls.params()
        for key in table:
            if key not in params:
                raise SceneError(unknown_key_message(name, key))
        sections[name] = cls(**table)
    return Scene(name=data.get("name", default_name),
                 description=data.get("description", ""), **sections)


def scene_to_dict(scene: Scene) -> dict[str, Any]:
    """Return the scene as a TOML-shaped dictionary (absent optional keys left out).

    ``scene_from_dict(scene_to_dict(scene)) == scene``.
    """
    out: dict[str, Any] = {"name": scene.name, "description": scene.description}
    for name in SECTION_TYPES:
        out[name] = getattr(scene, name).to_dict()
    return out
