"""The ``[geometry]`` section: the strip's length, height and adhesive part (theory §3)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import SceneValueError, real
from peelcont.scene.section import Section


@dataclass(frozen=True)
class Geometry(Section):
    """Undeformed strip, per unit width (docs/theory.md §3).

    The strip occupies X ∈ [0, length]; its bottom face adheres to the substrate over
    X ∈ [0, adhesive_length], and the right end X = length carries the control.

    Parameters
    ----------
    length : float
        Strip length L in nm, ``0.1 <= length <= 1e6`` (a tenth of a nanometre to a
        millimetre). Default 200.
    height : float
        Strip height (thickness) h in nm, ``0.01 <= height <= 1e5``: below, the
        Lennard-Jones integrals over the section lose every digit (a height of 1e-100
        made the analytic limits loop); above, nothing is a thin film. Default 10.
    adhesive_length : float
        Length L_c of the adhesive part of the bottom face in nm,
        ``0.01 <= adhesive_length <= length``. Default 150.

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "geometry"

    length: float = real(200.0, "strip length L", "nm", ge=0.1, le=1e6)
    height: float = real(10.0, "strip height h", "nm", ge=0.01, le=1e5)
    adhesive_length: float = real(150.0, "adhesive length L_c, from X = 0", "nm", ge=0.01,
                                  relation="adhesive_length <= length")

    def _check_relations(self) -> None:
        if self.adhesive_length > self.length:
            raise SceneValueError(
                "geometry.adhesive_length", self.adhesive_length,
                f"must satisfy 0.01 <= adhesive_length <= geometry.length = {self.length!r} (nm)",
                related=("geometry.length",))
