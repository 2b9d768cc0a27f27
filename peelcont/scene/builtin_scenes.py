"""The built-in scenes: TOML files shipped in ``peelcont/scene/builtin/``.

Adding a scene is adding a file; its name is the file name without ``.toml``.
"""

from __future__ import annotations

from importlib import resources

from peelcont.errors import SceneError

_FOLDER = "builtin"
_SUFFIX = ".toml"


def _folder():
    return resources.files("peelcont.scene").joinpath(_FOLDER)


def builtin_names() -> list[str]:
    """Return the names of the built-in scenes, sorted."""
    return sorted(entry.name[: -len(_SUFFIX)] for entry in _folder().iterdir()
                  if entry.name.endswith(_SUFFIX) and entry.is_file())


def builtin_text(name: str) -> str:
    """Return the TOML text of the built-in scene ``name``.

    Raises
    ------
    SceneError
        ``name`` is not a built-in scene.
    """
    if name not in builtin_names():
        raise SceneError(f"unknown built-in scene {name!r}; "
                         f"built-in scenes: {', '.join(builtin_names())}")
    return _folder().joinpath(name + _SUFFIX).read_text(encoding="utf-8")
