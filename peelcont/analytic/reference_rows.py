"""Rows of the analytic reference table (docs/theory.md §6): key, symbol, description, unit.

Pure data, in the order :func:`peelcont.analytic.reference.format_reference_table`
prints them. Every value is in the docs/theory.md §2 unit named here.
"""

REFERENCE_ROWS = (
    ("equilibrium_gap", "r_eq", "equilibrium gap, thick film", "nm"),
    ("equilibrium_gap_finite_h", "r1(h)", "equilibrium gap, film of height h", "nm"),
    ("work_of_adhesion", "w_inf", "work of adhesion, thick film", "J/m^2"),
    ("work_of_adhesion_finite_h", "w(h)", "work of adhesion, film of height h", "J/m^2"),
    ("work_of_adhesion_over_Eh", "w_inf/(E h)", "work of adhesion over axial stiffness", "1"),
    ("max_tension", "T_min", "maximum tension", "GPa"),
    ("kendall_force_90", "F(90deg)", "Kendall force at 90 degrees", "N/m"),
    ("pure_bending_moment", "M", "pure-bending peel moment", "nN"),
    ("pure_bending_radius", "R0", "pure-bending radius", "nm"),
    ("partial_work_T", "w_T", "partial work of the force at R0, pi/2 (S9)", "J/m^2"),
    ("partial_work_M", "w_M", "partial work of the moment at R0, pi/2 (S9)", "J/m^2"),
    ("rigid_fixed_rotation_force", "P_inf,1", "rigid strip, fixed rotation", "N/m"),
    ("rigid_free_rotation_force", "P_inf,2", "rigid strip, free rotation (S8)", "N/m"),
    ("rigid_free_rotation_angle", "alpha", "  angle at P_inf,2", "rad"),
    ("rigid_free_strip_force", "P_inf,free", "rigid strip, free left end (S8b)", "N/m"),
    ("rigid_free_strip_u", "u", "  lift of the load point at P_inf,free", "nm"),
    ("rigid_free_strip_v", "v", "  lift of the left corner at P_inf,free", "nm"),
    ("rigid_free_strip_angle", "alpha", "  angle at P_inf,free", "rad"),
    ("limit_work", "w_inf L_c", "limit work", "nJ/m"),
)
