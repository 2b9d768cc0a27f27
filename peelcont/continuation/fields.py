"""The per-point fields of a branch, named once.

One schema says what each per-point array of a :class:`~peelcont.continuation.branch.
Branch` is: its name (the attribute, the CSV column, the npz key), its type, a short
label (the plot's axes) and a description (the JSON summary's ``fields``). The CSV and
JSON writers, the loader, the plot and the summary all read it; nothing else lists the
fields. Besides these, a branch has the named columns of a dictionary: the energies
(``energy_<name>``), the problem's named point values (``value_<name>``) and the lowest
eigenvalues (``eigenvalue_<j>``).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Field:
    """One per-point field: ``name``, ``kind`` ("float", "int" or "bool"), ``label`` for
    axes and ``description`` (with its unit, which for λ and the reaction is the
    problem's)."""

    name: str
    kind: str
    label: str
    description: str


#: The per-point fields, in CSV column order after ``index``.
POINT_FIELDS = (
    Field("lam", "float", "λ", "control parameter λ (the problem's unit)"),
    Field("reaction", "float", "reaction",
          "the quantity conjugate to λ (the problem's unit; nan without one)"),
    Field("arc_length", "float", "s", "pseudo-arclength from the start (scaled norm)"),
    Field("stable", "bool", "stable", "1 if K_qq is positive definite (inertia 0)"),
    Field("inertia", "int", "inertia", "number of negative eigenvalues of K_qq"),
    Field("newton_iterations", "int", "Newton iterations",
          "Newton corrections that reached the point"),
    Field("step", "float", "Δs", "arc-length step that reached the point (0 at the start)"),
    Field("work", "float", "work",
          "work of the control from the start (∫ reaction dλ, or ∫ λ d(reaction) for a "
          "load), Hermite quadrature"),
    Field("tangent_lambda", "float", "dλ/ds", "λ-part of the unit tangent (fold test)"),
    Field("reaction_rate", "float", "d(reaction)/ds",
          "rate of the reaction along the unit tangent (reaction-extremum test)"),
    Field("det_sign", "int", "sign det", "sign of the bordered determinant (branch-point "
          "test)"),
)

FIELDS = {f.name: f for f in POINT_FIELDS}

#: Fields stored as arrays (``stable`` is derived from ``inertia``).
STORED = tuple(f.name for f in POINT_FIELDS if f.name != "stable")

#: Prefixes of the named columns (CSV and npz keys).
ENERGY_PREFIX, VALUE_PREFIX, EIGENVALUE_PREFIX = "energy_", "value_", "eigenvalue_"


def descriptions() -> dict:
    """name → description of every field and named column family (for the summary)."""
    out = {f.name: f.description for f in POINT_FIELDS}
    out.update({f"{ENERGY_PREFIX}<name>": "stored-energy part <name> ('total': the energy "
                                          "whose change equals the work)",
                f"{VALUE_PREFIX}<name>": "the problem's named per-point value <name>",
                f"{EIGENVALUE_PREFIX}<j>": "j-th lowest eigenvalue of K_qq"})
    return out
