"""Scenes: what to peel and how, as validated frozen dataclasses loaded from TOML.

A scene file has optional top-level ``name`` and ``description`` and the tables
``[geometry]``, ``[material]``, ``[adhesion]``, ``[mesh]``, ``[beam]``,
``[loading]``, ``[continuation]`` and ``[output]``; every key has a default, a
unit (SPEC §2) and an allowed range, documented on its section class.

Errors are :class:`peelcont.errors.SceneError` with a one-line message naming the
key path, e.g. ``material.nu = 0.7: must satisfy -1 < nu < 0.5``.
"""

from peelcont.scene.adhesion import Adhesion
from peelcont.scene.beam import Beam
from peelcont.scene.continuation import STOPS, Continuation
from peelcont.scene.geometry import Geometry
from peelcont.scene.loading import CONTROLS, Loading
from peelcont.scene.material import Material
from peelcont.scene.mesh import Mesh
from peelcont.scene.output import Output
from peelcont.scene.parameter import SceneValueError
from peelcont.scene.scene import SECTION_TYPES, Scene

__all__ = [
    "Adhesion", "Beam", "CONTROLS", "Continuation", "Geometry", "Loading", "Material", "Mesh",
    "Output", "SECTION_TYPES", "STOPS", "Scene", "SceneValueError",
]
