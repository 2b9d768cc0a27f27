"""The ``[adhesion]`` section: Lennard-Jones law and which of its effects are on
(docs/theory.md §5)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import Param, _field, flag, integer, real
from peelcont.scene.section import Section


@dataclass(frozen=True)
class Adhesion(Section):
    """Lennard-Jones adhesion between the strip and a rigid half-space (S3–S7).

    Parameters
    ----------
    hamaker : float
        Hamaker constant A_H in GPa·nm³, ``1e-9 <= hamaker <= 1e3`` (real ones are
        0.01–1; 1e300 overflowed the analytic limits). Default 0.1 (1e-19 J, theory §3).
    r0 : float
        Lennard-Jones equilibrium distance r0 in nm, ``0.001 <= r0 <= 10``.
        Default 0.4.
    gauss_points : int
        Gauss points per element for the adhesion energy (S7),
        ``1 <= gauss_points <= 16``. Default 4.
    section_rotation : bool
        True: the adhesion sees the rotated cross-section, with the 1/cos θ
        factor and the line moment M_c (S6). False: the classical approximation
        W = ∫ T(r_M + ξ) dξ. Default true.
    cos_factor : bool or None
        The 1/cos θ "apparent density" factor of the inclined section alone
        (S6). Absent (None): as ``section_rotation``. Default None.
    moment : bool or None
        The fibres at the rotated heights r_M + ξ cos θ alone, the source of the
        adhesion moment M_c (S6); off: at r_M + ξ. With ``cos_factor`` on and this
        off, the only θ-dependence left is the factor, whose moment is W tan θ.
        Absent (None): as ``section_rotation``. Default None.
    upper_face : bool
        True: keep the T(r2)/V(r2) terms of the upper face. False: drop them
        (thick-film limit, accurate for h > 3.5 nm with r0 = 0.4 nm). Default true.
    cutoff : float or None
        Cutoff distance d_c in nm, ``cutoff > 0``: the line energy is switched
        smoothly (C³, energy-consistent) to zero between r_M − h/2 = d_c/2 and d_c,
        and quadrature points beyond d_c are skipped, for speed (docs/cutoff.md).
        None (key absent): no cutoff, every point is evaluated. Default None.

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "adhesion"

    hamaker: float = real(0.1, "Hamaker constant A_H", "GPa*nm^3", ge=1e-9, le=1e3)
    r0: float = real(0.4, "Lennard-Jones equilibrium distance", "nm", ge=1e-3, le=10)
    gauss_points: int = integer(4, "Gauss points per element", ge=1, le=16)
    section_rotation: bool = flag(True, "adhesion sees the rotated section (1/cos, M_c)")
    cos_factor: bool | None = _field(None, Param(
        "bool", "the 1/cos(theta) factor of the inclined section", optional=True,
        absent="as section_rotation"))
    moment: bool | None = _field(None, Param(
        "bool", "fibres at the rotated heights (the adhesion moment)", optional=True,
        absent="as section_rotation"))
    upper_face: bool = flag(True, "keep the upper-face terms T(r2), V(r2)")
    cutoff: float | None = real(None, "skip quadrature points farther than this", "nm",
                                gt=0, optional=True, absent="no cutoff")

    @property
    def uses_cos_factor(self) -> bool:
        """Whether W has the 1/cos θ factor (``cos_factor``, else ``section_rotation``)."""
        return self.section_rotation if self.cos_factor is None else self.cos_factor

    @property
    def uses_moment(self) -> bool:
        """Whether the fibres sit at the rotated heights (``moment``, else
        ``section_rotation``)."""
        return self.section_rotation if self.moment is None else self.moment
