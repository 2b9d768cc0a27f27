"""The ``[mesh]`` section: the finite-element discretisation of the strip (theory §4)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import SceneValueError, integer, real
from peelcont.scene.section import Section

#: The value of ``elements`` that lets the process-zone rule pick the mesh.
AUTO = "auto"

#: Most elements a scene may ask for: 3 million unknowns, about 4 GB of working memory
#: (:func:`peelcont.scene.resources.memory_estimate`); 10 million elements ran until
#: they were killed. Whether the machine has the memory is checked apart.
MAX_ELEMENTS = 1_000_000


@dataclass(frozen=True)
class Mesh(Section):
    """Uniform mesh of two-node beam elements.

    Parameters
    ----------
    elements : int or "auto"
        Number of elements over the strip length, ``2 <= elements <= 1000000``, and
        their estimated memory must fit in the machine's available memory. Default 300,
        with which L_c = 150 nm of the reference strip falls on a node. A soft
        strip needs more: its process zone shrinks, and too coarse a mesh snaps
        early, element by element (docs/theory.md §8); a run warns when the mesh cannot
        resolve the zone. ``"auto"``: the fewest elements that resolve it and meet
        ``target_error`` by the rule of docs/mesh.md
        (:func:`peelcont.model.adequacy.elements_for`).
    target_error : float
        Relative error of the peeling work W that ``elements = "auto"`` aims at,
        ``0 < target_error < 1``. Default 1e-3.

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "mesh"

    elements: int = integer(300, "two-node elements over the length (or \"auto\")", ge=2,
                            le=MAX_ELEMENTS)
    target_error: float = real(1e-3, "relative error in W that elements = \"auto\" aims at",
                               gt=0, lt=1)

    def __post_init__(self) -> None:
        auto = isinstance(self.elements, str) and self.elements == AUTO
        if auto:
            object.__setattr__(self, "elements", 2)  # the other keys are checked as usual
        try:
            super().__post_init__()
        except SceneValueError as exc:
            if exc.path == "mesh.elements":
                raise SceneValueError(exc.path, exc.value,
                                      exc.requirement + ', or "auto"') from None
            raise
        if auto:
            object.__setattr__(self, "elements", AUTO)

    @property
    def auto(self) -> bool:
        """Whether the element count is picked by the process-zone rule."""
        return self.elements == AUTO
