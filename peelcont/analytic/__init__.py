"""Analytic reference models of docs/theory.md §6, in docs/theory.md §2 units.

Lennard-Jones laws (S3–S5) and the inclined section (S6); the flat film's gap, work of
adhesion and maximum tension; Kendall's force; pure-bending peel; the rigid-strip limits
P∞,1, P∞,2 (S8) and P∞,free (S8b); the partial works of adhesion (S9); and
:func:`reference_values` collecting them for a scene.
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
from peelcont.analytic.partial_work import PartialWork, partial_work
from peelcont.analytic.pure_bending import pure_bending_moment, pure_bending_radius
from peelcont.analytic.reference import format_reference_table, reference_values
from peelcont.analytic.rigid_fixed_rotation import rigid_fixed_rotation_force
from peelcont.analytic.rigid_free_rotation import (
    RigidFreeRotation,
    free_rotation_force,
    rigid_free_rotation,
)
from peelcont.analytic.rigid_free_strip import (
    FreeStripState,
    free_strip_branch,
    rigid_free_strip,
)
from peelcont.analytic.section_adhesion import section_adhesion

__all__ = [
    "FreeStripState",
    "PartialWork",
    "RigidFreeRotation",
    "body_force",
    "equilibrium_gap",
    "equilibrium_gap_finite_h",
    "format_reference_table",
    "free_rotation_force",
    "free_strip_branch",
    "kendall_force",
    "limit_work",
    "max_tension",
    "max_tension_gap",
    "partial_work",
    "pure_bending_moment",
    "pure_bending_radius",
    "reference_values",
    "rigid_fixed_rotation_force",
    "rigid_free_rotation",
    "rigid_free_strip",
    "section_adhesion",
    "traction",
    "traction_derivative",
    "traction_potential",
    "traction_star",
    "work_of_adhesion",
    "work_of_adhesion_finite_h",
]
