"""``load_scene``: from a built-in name or a TOML file, with overrides, to a valid Scene.

Every failure is a :class:`~peelcont.errors.SceneError` with a one-line message
that starts with where the problem is: the file, the built-in scene, or the
``--set`` override that supplied the bad value.
"""

from __future__ import annotations

import os
import re
import tomllib
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from peelcont.errors import SceneError
from peelcont.scene.builtin_scenes import builtin_names, builtin_text
from peelcont.scene.mapping import scene_from_dict, scene_to_dict
from peelcont.scene.overrides import Override, apply_overrides, parse_override
from peelcont.scene.parameter import SceneValueError
from peelcont.scene.scene import Scene
from peelcont.scene.suggest import did_you_mean
from peelcont.scene.toml_literal import toml_literal

DEFAULT_SCENE = "gecko"
"""The scene used when none is named."""


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _name_from_stem(stem: str) -> str:
    """A valid scene name from a file name: other characters become '-'."""
    name = re.sub(r"[^A-Za-z0-9._-]+", "-", stem).lstrip("._-")
    return name or "scene"


def _read_source(source: str | os.PathLike | None) -> tuple[str, str, str]:
    """Return (TOML text, label for messages, default scene name)."""
    if source is None:
        source = DEFAULT_SCENE
    is_path_like = isinstance(source, os.PathLike)
    text_source = os.fspath(source)
    path = Path(text_source)
    if path.is_file():
        try:
            text = path.read_bytes().decode("utf-8")
        except OSError as exc:
            raise SceneError(f"cannot read scene file {text_source}: "
                             f"{exc.strerror or exc}") from None
        except UnicodeDecodeError as exc:
            raise SceneError(f"{text_source}: not UTF-8 text ({exc.reason} at byte "
                             f"{exc.start})") from None
        return text, text_source, _name_from_stem(path.stem)
    if (is_path_like or text_source.endswith(".toml") or "/" in text_source
            or os.sep in text_source):
        what = " (a directory)" if path.is_dir() else ""
        raise SceneError(f"scene file not found: {text_source}{what}")
    names = builtin_names()
    if text_source in names:
        return builtin_text(text_source), f"built-in scene {text_source}", text_source
    raise SceneError(f"unknown scene {text_source!r}{did_you_mean(text_source, names)}: "
                     f"not a file and not a built-in scene; built-in scenes: "
                     f"{', '.join(names)}")


def load_scene(source: str | os.PathLike | Scene | None = None,
               overrides: Iterable[str] | Mapping[str, Any] = ()) -> Scene:
    """Load, override and validate a scene.

    Parameters
    ----------
    source : Scene, str, path or None
        A :class:`Scene`: that scene (overridden, if overrides are given).
        None: the built-in ``gecko`` scene. A string naming an existing file, or
        any path object: that TOML file (its name defaults to the file name
        without extension). A string ending in ``.toml`` or containing a ``/``
        that is not a file: an error. Otherwise the name of a built-in scene
        (see :func:`~peelcont.scene.builtin_scenes.builtin_names`).
    overrides : iterable of str, or mapping
        ``section.key=value`` strings, applied in order (see
        :mod:`peelcont.scene.overrides`); also ``name=...`` and ``description=...``.
        A mapping ``{"material.E": 20}`` means the same as ``["material.E=20"]``.

    Returns
    -------
    Scene

    Raises
    ------
    SceneError
        Missing file, unknown scene, invalid TOML (with tomllib's line and
        column), unknown section or key, malformed override, wrong type or value
        out of range. The message is one line and names the key path.
    """
    if isinstance(source, Scene):
        document, label, default_name = scene_to_dict(source), f"scene {source.name}", source.name
    else:
        text, label, default_name = _read_source(source)
        try:
            document = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise SceneError(f"{label}: invalid TOML: {_one_line(exc)}") from None
    if isinstance(overrides, str):
        overrides = (overrides,)
    elif isinstance(overrides, Mapping):
        overrides = [f"{path}={toml_literal(value)}" for path, value in overrides.items()]
    parsed = [parse_override(text) for text in (overrides or ())]
    return _validate(apply_overrides(document, parsed), parsed, label, default_name)


def _validate(document: dict[str, Any], overrides: list[Override], label: str,
              default_name: str) -> Scene:
    """Build the scene; blame a bad value on the override that set it, if one did."""
    from peelcont.scene.resources import check_memory

    try:
        scene = scene_from_dict(document, default_name=default_name)
        check_memory(scene)
        return scene
    except SceneValueError as exc:
        setters = [o for o in overrides if o.path == exc.path]
        if setters:
            raise SceneError(f"--set {setters[-1].text}: {_one_line(exc.requirement)}") from None
        # a relation broken by a key the user set, against one they did not: blame theirs
        related = [o for o in overrides if o.path in exc.related]
        if related:
            raise SceneError(f"--set {related[-1].text}: conflicts with {exc.path} = "
                             f"{toml_literal(exc.value)} of {label}: "
                             f"{_one_line(exc.requirement)}") from None
        raise SceneError(f"{label}: {_one_line(exc)}") from None
    except SceneError as exc:
        raise SceneError(f"{label}: {_one_line(exc)}") from None
