"""The validated, frozen :class:`Scene`: one peeling problem and how to trace it."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from peelcont.scene.adhesion import Adhesion
from peelcont.scene.beam import Beam
from peelcont.scene.continuation import Continuation
from peelcont.scene.geometry import Geometry
from peelcont.scene.loading import Loading
from peelcont.scene.material import Material
from peelcont.scene.mesh import Mesh
from peelcont.scene.output import Output
from peelcont.scene.parameter import SceneValueError
from peelcont.scene.section import Section

_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]*")


@dataclass(frozen=True)
class Scene:
    """A complete scene: the strip, its adhesion, the control and the engine options.

    Every section validates itself on construction, so a Scene that exists is
    valid. The defaults are the gecko spatula strip of docs/theory.md §3 under displacement
    control. Change a scene with :func:`dataclasses.replace`.

    Parameters
    ----------
    name : str
        Scene name; it names the output folder of a run, so it is letters, digits,
        ``.``, ``_`` and ``-``, starting with a letter or digit.
    description : str
        One-line description shown by ``peelcont scenes``.
    geometry, material, adhesion, mesh, beam, loading, continuation, output
        The sections; see their classes for keys, units and ranges.

    Raises
    ------
    SceneValueError
        The name or description is invalid, or a section has the wrong type.
    """

    name: str = "scene"
    description: str = ""
    geometry: Geometry = field(default_factory=Geometry)
    material: Material = field(default_factory=Material)
    adhesion: Adhesion = field(default_factory=Adhesion)
    mesh: Mesh = field(default_factory=Mesh)
    beam: Beam = field(default_factory=Beam)
    loading: Loading = field(default_factory=Loading)
    continuation: Continuation = field(default_factory=Continuation)
    output: Output = field(default_factory=Output)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not _NAME.fullmatch(self.name):
            raise SceneValueError(
                "name", self.name,
                "must be a non-empty string of letters, digits, '.', '_' or '-' starting "
                "with a letter or digit (it names the output folder)")
        if not isinstance(self.description, str):
            raise SceneValueError("description", self.description, "must be a string")
        try:
            self.description.encode("utf-8")
        except UnicodeEncodeError:
            raise SceneValueError("description", self.description,
                                  "must be valid text (no lone surrogates)") from None
        for name, cls in SECTION_TYPES.items():
            if not isinstance(getattr(self, name), cls):
                raise SceneValueError(name, getattr(self, name),
                                      f"must be a {cls.__name__} section")

    # --- section stiffnesses per unit width (docs/theory.md §3) ---------------------------

    @property
    def G(self) -> float:
        """Shear modulus G = E / (2 (1 + ν)) in GPa."""
        return self.material.G

    @property
    def EA(self) -> float:
        """Axial stiffness EA = E h in N/m (E itself, not E/(1 − ν²); docs/theory.md §3)."""
        return self.material.E * self.geometry.height

    @property
    def EI(self) -> float:
        """Bending stiffness EI = E h³/12 in nN·nm."""
        return self.material.E * self.geometry.height ** 3 / 12.0

    @property
    def GA_s(self) -> float:
        """Shear stiffness GA_s = k_s G h in N/m."""
        return self.material.shear_factor * self.material.G * self.geometry.height

    # --- discretisation and engine --------------------------------------------------

    @property
    def elements(self) -> int:
        """The element count: ``mesh.elements``, or for ``"auto"`` the one the
        process-zone rule picks (:func:`peelcont.model.adequacy.elements_for`)."""
        if self.mesh.auto:
            from peelcont.model.adequacy import elements_for
            return elements_for(self)
        return self.mesh.elements

    @property
    def element_length(self) -> float:
        """Length of one element, L / elements, in nm."""
        return self.geometry.length / self.elements

    @property
    def rotation_length(self) -> float:
        """Length in nm multiplying rotations in the arc-length norm.

        ``continuation.rotation_length`` when given, else the strip height h: a
        rotation θ then weighs like the displacement (h θ) it causes across the
        section.
        """
        given = self.continuation.rotation_length
        return self.geometry.height if given is None else given


SECTION_TYPES: dict[str, type[Section]] = {
    cls.section_name: cls
    for cls in (Geometry, Material, Adhesion, Mesh, Beam, Loading, Continuation, Output)
}
"""Section name → section class, in the order of the :class:`Scene` fields and of a file."""
