"""Analytic reference models of SPEC §6, in SPEC §2 units.

Lennard-Jones laws (S3–S5); the flat film's gap, work of adhesion and maximum tension;
Kendall's force; pure-bending peel.
"""

from peelcont.analytic.flat_film import (
    equilibrium_gap,
    equilibrium_gap_finite_h,
    limit_work,
    max_tension,
    max_tension_gap,
    work_of_adhesion,
    work_of_adhesion_finite_h,
)
from peelcont.analytic.kendall import kendall_force
from peelcont.analytic.lennard_jones import (
    body_force,
    traction,
    traction_derivative,
    traction_potential,
    traction_star,
)
from peelcont.analytic.pure_bending import pure_bending_moment, pure_bending_radius

__all__ = [
    "body_force",
    "equilibrium_gap",
    "equilibrium_gap_finite_h",
    "kendall_force",
    "limit_work",
    "max_tension",
    "max_tension_gap",
    "pure_bending_moment",
    "pure_bending_radius",
    "traction",
    "traction_derivative",
    "traction_potential",
    "traction_star",
    "work_of_adhesion",
    "work_of_adhesion_finite_h",
]
