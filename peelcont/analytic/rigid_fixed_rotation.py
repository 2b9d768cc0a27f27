"""Rigid strip lifted without rotation: P∞,1 = −L_c T_min (docs/theory.md §6).

A rigid strip kept parallel to the substrate detaches all at once; the force needed is
the whole adhesive length times the maximum tension (S4), reached when the gap is
5^(−1/6) r0 everywhere at once. Rotation spreads the gaps and lowers the peak force
to P∞,2 (S8) or P∞,free (S8b).
"""

from __future__ import annotations

from peelcont.analytic.defaults import HAMAKER, LJ_DISTANCE
from peelcont.analytic.flat_film import max_tension


def rigid_fixed_rotation_force(adhesive_length, hamaker=HAMAKER, r0=LJ_DISTANCE):
    """P∞,1 = −L_c T_min in N/m for the adhesive length ``adhesive_length`` (nm)."""
    return -adhesive_length * max_tension(hamaker, r0)
