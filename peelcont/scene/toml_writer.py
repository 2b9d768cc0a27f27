"""Write a :class:`Scene` as TOML text, every key, with its unit and range as a comment.

The text reads back equal: ``load_scene(path) == scene`` for a file holding
``scene_to_toml(scene)``. TOML has no null, so an absent optional key (``cutoff``,
``rotation_length``) is written as a comment saying what its absence means.
"""

from __future__ import annotations

from peelcont.scene.parameter import Param
from peelcont.scene.scene import SECTION_TYPES, Scene
from peelcont.scene.toml_literal import toml_literal, toml_string

_COMMENT_COLUMN = 28


def _comment(name: str, param: Param) -> str:
    parts = [param.label + (f" [{param.unit}]" if param.unit else "")]
    if param.kind == "choice":
        parts.append("one of " + ", ".join(param.choices))
    elif param.kind != "bool":
        parts.append(param.range_text(name))
    if param.relation:
        parts.append(param.relation)
    if param.optional:
        parts.append(f"absent: {param.absent}")
    return "; ".join(p for p in parts if p)


def _line(assignment: str, comment: str) -> str:
    return f"{assignment:<{_COMMENT_COLUMN - 1}} # {comment}"


def scene_to_toml(scene: Scene) -> str:
    """Return the scene as TOML text with every key (ASCII, ends with a newline).

    Parameters
    ----------
    scene : Scene

    Returns
    -------
    str
        ``name`` and ``description``, then one table per section in the order of
        :data:`~peelcont.scene.scene.SECTION_TYPES`.
    """
    lines = ["# peelcont scene. Units (docs/theory.md section 2): nm, GPa, N/m, nN, GPa*nm^3.",
             f"name = {toml_string(scene.name)}",
             f"description = {toml_string(scene.description)}"]
    for section_name, cls in SECTION_TYPES.items():
        section = getattr(scene, section_name)
        lines += ["", f"[{section_name}]"]
        for name, param in cls.params().items():
            value = getattr(section, name)
            if value is None:
                assignment = f"# {name} (absent)"
            else:
                assignment = f"{name} = {toml_literal(value)}"
            lines.append(_line(assignment, _comment(name, param)))
    return "\n".join(lines) + "\n"
