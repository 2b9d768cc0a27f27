"""``--set section.key=value`` overrides of a scene document.

The value is read as a TOML value, so ``true``, ``20``, ``1e-3`` and ``"force"``
mean what they mean in a scene file. A value TOML cannot read is taken as a number
if Python can read it as one (``.5``), else as a bare string (``force``), so the
common cases need no shell quoting. Overrides are applied to the parsed document
before validation: an override may repair a file, and its value is checked by the
same rules as a value written in the file.
"""

from __future__ import annotations

import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from peelcont.errors import SceneError
from peelcont.scene.mapping import TOP_LEVEL_KEYS, unknown_key_message, unknown_section_message
from peelcont.scene.scene import SECTION_TYPES


@dataclass(frozen=True)
class Override:
    """One parsed ``--set`` override.

    Parameters
    ----------
    text : str
        The override as given, for messages.
    section : str or None
        Section name; None for a top-level key (``name``, ``description``).
    key : str
        Key inside the section.
    value : object
        Parsed value.
    """

    text: str
    section: str | None
    key: str
    value: Any

    @property
    def path(self) -> str:
        """Key path, ``section.key`` (or ``key`` at top level)."""
        return self.key if self.section is None else f"{self.section}.{self.key}"


def parse_value(text: str) -> Any:
    """Read an override's value: TOML value, else a number, else the bare string."""
    try:
        document = tomllib.loads(f"value = {text}")
    except tomllib.TOMLDecodeError:
        pass
    else:
        if list(document) == ["value"]:
            return document["value"]
    try:
        return float(text)
    except ValueError:
        return text


def parse_override(text: str) -> Override:
    """Parse ``section.key=value`` (or ``name=...``, ``description=...``).

    Raises
    ------
    SceneError
        No ``=``, an empty value, or an unknown section or key; the message starts
        with ``--set TEXT:``.
    """
    where = f"--set {text}"
    if not isinstance(text, str) or "=" not in text:
        raise SceneError(f"{where}: no '=' (expected SECTION.KEY=VALUE, e.g. material.E=20)")
    path, _, raw = text.partition("=")
    path, raw = path.strip(), raw.strip()
    if not raw:
        raise SceneError(f"{where}: empty value (expected SECTION.KEY=VALUE)")
    section, dot, key = path.rpartition(".")
    section, key = section.strip(), key.strip()
    if not dot:
        if path not in TOP_LEVEL_KEYS:
            raise SceneError(f"{where}: expected SECTION.KEY=VALUE; "
                             f"allowed sections: {', '.join(SECTION_TYPES)}")
        return Override(text, None, path, parse_value(raw))
    if section not in SECTION_TYPES:
        raise SceneError(f"{where}: {unknown_section_message(section)}")
    if key not in SECTION_TYPES[section].params():
        raise SceneError(f"{where}: {unknown_key_message(section, key)}")
    return Override(text, section, key, parse_value(raw))


def apply_overrides(data: Mapping[str, Any], overrides: Iterable[Override]) -> dict[str, Any]:
    """Return a copy of the scene document with the overrides applied, in order.

    A later override of the same key wins. ``data`` itself is not changed.

    Raises
    ------
    SceneError
        The document's section is not a table, so it has no key to set.
    """
    out = {key: dict(value) if isinstance(value, Mapping) else value
           for key, value in data.items()}
    for override in overrides:
        if override.section is None:
            out[override.key] = override.value
            continue
        table = out.setdefault(override.section, {})
        if not isinstance(table, dict):
            raise SceneError(f"--set {override.text}: [{override.section}] is not a table "
                             "in the scene, so it has no keys to set")
        table[override.key] = override.value
    return out
