"""The ``[mesh]`` section: the finite-element discretisation of the strip (SPEC §4)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import integer
from peelcont.scene.section import Section

#: Most elements a scene may ask for: 3 million unknowns, about 4 GB of working memory
#: (:func:`peelcont.scene.resources.memory_estimate`); 10 million elements ran until
#: they were killed. Whether the machine has the memory is checked apart.
MAX_ELEMENTS = 1_000_000


@dataclass(frozen=True)
class Mesh(Section):
    """Uniform mesh of two-node beam elements.

    Parameters
    ----------
    elements : int
        Number of elements over the strip length, ``2 <= elements <= 1000000``, and
        their estimated memory must fit in the machine's available memory. Default 300,
        with which L_c = 150 nm of the reference strip falls on a node. A soft
        strip needs more: its process zone shrinks, and too coarse a mesh snaps
        early, element by element (SPEC §8).

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "mesh"

    elements: int = integer(300, "two-node elements over the length", ge=2, le=MAX_ELEMENTS)
