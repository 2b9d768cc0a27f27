"""Scenes: what to peel and how, as validated frozen dataclasses loaded from TOML.

A scene file has optional top-level ``name`` and ``description`` and the tables
``[geometry]``, ``[material]``, ``[adhesion]``, ``[mesh]``, ``[beam]``,
``[loading]``, ``[continuation]`` and ``[output]``; every key has a default, a
unit (docs/theory.md §2) and an allowed range, documented on its section class.

>>> from peelcont.scene import load_scene
>>> scene = load_scene("gecko", ["material.E=20"])
>>> scene.EA                      # N/m, E h
200.0

Errors are :class:`peelcont.errors.SceneError` with a one-line message naming the
key path, e.g. ``material.nu = 0.7: must satisfy -1 < nu < 0.5``.
"""

from peelcont.scene.adhesion import Adhesion
from peelcont.scene.beam import Beam
from peelcont.scene.builtin_scenes import builtin_names
from peelcont.scene.continuation import STOPS, Continuation
from peelcont.scene.geometry import Geometry
from peelcont.scene.load import DEFAULT_SCENE, load_scene
from peelcont.scene.loading import CONTROLS, Loading
from peelcont.scene.mapping import scene_from_dict, scene_to_dict
from peelcont.scene.material import Material
from peelcont.scene.mesh import Mesh
from peelcont.scene.output import Output
from peelcont.scene.overrides import Override, apply_overrides, parse_override
from peelcont.scene.parameter import SceneValueError
from peelcont.scene.scene import SECTION_TYPES, Scene
from peelcont.scene.toml_writer import scene_to_toml

__all__ = [
    "Adhesion", "Beam", "CONTROLS", "Continuation", "DEFAULT_SCENE", "Geometry", "Loading",
    "Material", "Mesh", "Output", "Override", "SECTION_TYPES", "STOPS", "Scene",
    "SceneValueError", "apply_overrides", "builtin_names", "load_scene", "parse_override",
    "scene_from_dict", "scene_to_dict", "scene_to_toml",
]
