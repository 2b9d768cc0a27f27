"""The ``[loading]`` section: what the continuation parameter λ controls (theory §3)."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import choice, real
from peelcont.scene.section import Section

CONTROLS = ("displacement", "rotation", "force", "spring")
"""Allowed values of ``loading.control``."""


@dataclass(frozen=True)
class Loading(Section):
    """The control at the right end X = L, and so the meaning of λ (docs/theory.md §3).

    Parameters
    ----------
    control : {"displacement", "rotation", "force"}
        ``"displacement"``: λ is the vertical displacement u_y(L) in nm, with
        u_x(L) = 0; the reaction is the peeling force P in N/m.
        ``"rotation"``: λ is the end rotation θ(L) in rad (pure-bending peel),
        with u_x(0) = 0; the reaction is the end moment in nN.
        ``"force"``: λ is the magnitude in N/m of a dead force at X = L at
        ``angle`` to the substrate, with u_x(0) = 0; the reaction is the
        displacement of X = L along the force. ``"spring"``: λ is the
        displacement in nm of a device pulling the end X = L up through a linear
        spring of stiffness ``stiffness`` (u_x(L) = 0); the reaction is the spring
        force P = k (λ − u_y(L)) in N/m (peelcont/model/device.py).
        Default ``"displacement"``.
    angle : float
        Angle α of the dead force to the substrate in degrees,
        ``0 < angle <= 180``: the force is λ (cos α, sin α), α = 90 pulls straight
        up and α → 0 along the strip, away from the adhered part. Used by
        ``"force"`` only. Default 90.
    stiffness : float
        Spring constant k of the loading device per unit width of the strip, in
        N/m of force per width per nm of stretch (= GPa), ``stiffness > 0``. Used by
        ``"spring"`` only. Default 0.01.

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "loading"

    control: str = choice("displacement", "meaning of lambda at X = L", CONTROLS)
    angle: float = real(90.0, "force angle to the substrate (control = force)", "degrees",
                        gt=0, le=180)
    stiffness: float = real(0.01, "device spring constant per width (control = spring)",
                            "GPa", gt=0)
