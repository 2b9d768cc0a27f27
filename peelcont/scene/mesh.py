"""The ``[mesh]`` section: the finite-element discretisation of the strip (SPEC §4)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import integer
from peelcont.scene.section import Section


@dataclass(frozen=True)
class Mesh(Section):
    """Uniform mesh of two-node beam elements.

    Parameters
    ----------
    elements : int
        Number of elements over the strip length, ``elements >= 2``. Default 300,
        with which L_c = 150 nm of the reference strip falls on a node. A soft
        strip needs more: its process zone shrinks, and too coarse a mesh snaps
        early, element by element (SPEC §8).

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "mesh"

    elements: int = integer(300, "two-node elements over the length", ge=2)
