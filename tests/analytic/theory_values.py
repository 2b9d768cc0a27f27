"""The numbers of docs/theory.md §6, transcribed as printed (strings keep their precision).

Each entry: key of :func:`peelcont.analytic.reference_values`, the value as printed,
the factor to the key's unit, and whether docs/theory.md §6 marks it as approximate ("≈",
or a value quoted to fewer digits in the running text). Exact rows are checked to relative
1e-4; approximate ones to half a unit in their last printed digit.
"""

from decimal import Decimal

#: docs/theory.md §6 table (A_H = 0.1 GPa·nm³, r0 = 0.4 nm, E = 2 GPa, h = 10 nm,
#: L_c = 150 nm).
THEORY_TABLE = (
    ("equilibrium_gap", "0.254709", 1.0, False),
    ("work_of_adhesion", "30.6648", 1e-3, False),          # mJ/m² → J/m²
    ("work_of_adhesion_over_Eh", "1.53324e-3", 1.0, False),
    ("max_tension", "-0.123570", 1.0, False),
    ("pure_bending_moment", "3.1971", 1.0, False),
    ("pure_bending_radius", "52.130", 1.0, False),
    ("kendall_force_90", "30.641", 1e-3, False),           # mN/m → N/m
    ("rigid_fixed_rotation_force", "18.5355", 1.0, False),
    ("rigid_free_rotation_force", "6.5062", 1.0, False),
    ("rigid_free_rotation_angle", "5.12e-4", 1.0, True),
    ("limit_work", "4.5997", 1.0, False),
    ("rigid_free_strip_force", "5.529", 1.0, True),
    ("rigid_free_strip_u", "0.133", 1.0, True),
    ("rigid_free_strip_v", "-0.028", 1.0, True),           # (S8b) text
)

#: (S9) check values: h = 10 nm, R0 = 50 nm, α_d = π/2, as ratios to w∞.
PARTIAL_WORK_CHECK = {"h": 10.0, "R0": 50.0, "w_T": "0.9136", "w_M": "0.0856"}

RELATIVE_TOLERANCE = 1e-4


def half_unit(stated):
    """Half a unit in the last printed digit of ``stated``."""
    return 0.5 * 10.0 ** Decimal(stated).as_tuple().exponent


def assert_matches_theory(value, stated, factor=1.0, approximate=False):
    """Assert ``value`` agrees with the number ``stated`` as printed in docs/theory.md §6
    (module docstring)."""
    expected = float(stated) * factor
    if approximate:
        tol = half_unit(stated) * factor
        assert abs(value - expected) <= tol, f"{value} vs {stated} (±{tol})"
    else:
        assert abs(value - expected) <= RELATIVE_TOLERANCE * abs(expected), \
            f"{value} vs {stated} (rel {value / expected - 1:.2e})"
