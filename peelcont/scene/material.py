"""The ``[material]`` section: linear elastic, isotropic strip (docs/theory.md §3, §4)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import real
from peelcont.scene.section import Section


@dataclass(frozen=True)
class Material(Section):
    """Elastic constants of the strip.

    Parameters
    ----------
    E : float
        Young's modulus in GPa, ``1e-9 <= E <= 1e9`` (1 Pa to far beyond any solid: the
        stiff end reaches the rigid-strip limits of the studies, E/E0 = 1e8, and the
        stiffnesses and analytic limits stay inside double precision with every Hamaker
        constant and height allowed). Default 2 (E0 of docs/theory.md §3). It enters
        EA = E h and EI = E h³/12 as it is, not as the plane-strain modulus
        E/(1 − ν²): the reference Kendall value assumes EA = E h (docs/theory.md §3).
    nu : float
        Poisson's ratio, ``-1 < nu < 0.5``. Default 0.2. It enters the shear
        modulus only.
    shear_factor : float
        Shear correction factor k_s of GA_s = k_s G h, ``0.01 <= shear_factor <= 10``.
        Default 5/6 (rectangular section).

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "material"

    E: float = real(2.0, "Young's modulus", "GPa", ge=1e-9, le=1e9)
    nu: float = real(0.2, "Poisson's ratio (shear modulus only)", gt=-1, lt=0.5)
    shear_factor: float = real(5 / 6, "shear correction factor k_s", ge=0.01, le=10)

    @property
    def G(self) -> float:
        """Shear modulus G = E / (2 (1 + ν)) in GPa."""
        return self.E / (2.0 * (1.0 + self.nu))
