"""All analytic reference values of docs/theory.md §6 for one scene, and their table.

``peelcont analytic`` calls :func:`reference_values` and prints
:func:`format_reference_table` (or the dict as JSON). The scene is duck-typed: only
``geometry.length``, ``geometry.height``, ``geometry.adhesive_length``, ``material.E``
and ``adhesion.hamaker``, ``adhesion.r0`` are read; ν and the shear factor do not
enter any of these models (they are rigid, inextensible or shear-free).
"""

from __future__ import annotations

import logging
import math
from types import SimpleNamespace

from peelcont.analytic.flat_film import (
    equilibrium_gap,
    equilibrium_gap_finite_h,
    limit_work,
    max_tension,
    work_of_adhesion,
    work_of_adhesion_finite_h,
)
from peelcont.analytic.kendall import kendall_force
from peelcont.analytic.partial_work import partial_work
from peelcont.analytic.pure_bending import pure_bending_moment, pure_bending_radius
from peelcont.analytic.reference_rows import REFERENCE_ROWS
from peelcont.analytic.rigid_fixed_rotation import rigid_fixed_rotation_force
from peelcont.analytic.rigid_free_rotation import rigid_free_rotation
from peelcont.analytic.rigid_free_strip import rigid_free_strip

logger = logging.getLogger(__name__)


def reference_values(scene):
    """Analytic reference values of docs/theory.md §6 for ``scene``, as plain floats.

    Parameters
    ----------
    scene : object
        Anything with ``scene.geometry.{length, height, adhesive_length}`` (nm),
        ``scene.material.E`` (GPa) and ``scene.adhesion.{hamaker, r0}``
        (GPa·nm³, nm).

    Returns
    -------
    dict of str to float
        Keyed as in :data:`peelcont.analytic.reference_rows.REFERENCE_ROWS`, each in
        the unit named there; JSON-serialisable. A rigid-strip maximum that does not
        exist for this geometry (e.g. a hinged strip much thicker than long, whose force
        grows until the lever L* of (S8) vanishes) is NaN, with a logged warning.
    """
    geometry, E = scene.geometry, float(scene.material.E)
    hamaker, r0 = float(scene.adhesion.hamaker), float(scene.adhesion.r0)
    length, h = float(geometry.length), float(geometry.height)
    adhesive_length = float(geometry.adhesive_length)

    w = work_of_adhesion(hamaker, r0)
    radius = pure_bending_radius(E, h, w)
    partial = partial_work(h, radius, math.pi / 2, hamaker, r0)
    hinged = _or_nan(rigid_free_rotation, ("force", "angle"), length=length, height=h,
                     adhesive_length=adhesive_length, hamaker=hamaker, r0=r0)
    free = _or_nan(rigid_free_strip, ("force", "u", "v", "angle"), length=length,
                   adhesive_length=adhesive_length, hamaker=hamaker, r0=r0)
    values = {
        "equilibrium_gap": equilibrium_gap(r0),
        "equilibrium_gap_finite_h": equilibrium_gap_finite_h(h, hamaker, r0),
        "work_of_adhesion": w,
        "work_of_adhesion_finite_h": work_of_adhesion_finite_h(h, hamaker, r0),
        "work_of_adhesion_over_Eh": w / (E * h),
        "max_tension": max_tension(hamaker, r0),
        "kendall_force_90": kendall_force(E, h, w, math.pi / 2),
        "pure_bending_moment": pure_bending_moment(E, h, w),
        "pure_bending_radius": radius,
        "partial_work_T": partial.w_T,
        "partial_work_M": partial.w_M,
        "rigid_fixed_rotation_force": rigid_fixed_rotation_force(adhesive_length, hamaker, r0),
        "rigid_free_rotation_force": hinged.force,
        "rigid_free_rotation_angle": hinged.angle,
        "rigid_free_strip_force": free.force,
        "rigid_free_strip_u": free.u,
        "rigid_free_strip_v": free.v,
        "rigid_free_strip_angle": free.angle,
        "limit_work": limit_work(adhesive_length, hamaker, r0),
    }
    return {key: float(value) for key, value in values.items()}


def _or_nan(model, fields, **kwargs):
    """``model(**kwargs)``, or NaN in each field if it finds no interior maximum."""
    try:
        return model(**kwargs)
    except RuntimeError as exc:
        logger.warning("%s: %s; reported as NaN", model.__name__, exc)
        return SimpleNamespace(**dict.fromkeys(fields, math.nan))


def format_reference_table(values):
    """Aligned text table of :func:`reference_values` output, with symbols and units.

    Keys not in :data:`~peelcont.analytic.reference_rows.REFERENCE_ROWS` are appended
    under their own name, so nothing is silently dropped.
    """
    known = {row[0]: row[1:] for row in REFERENCE_ROWS}
    rows = [(known[key][1], known[key][0], values[key], known[key][2])
            for key, *_ in REFERENCE_ROWS if key in values]
    rows += [(key, "", value, "") for key, value in values.items() if key not in known]
    cells = [(desc, sym, f"{value:.7g}", unit) for desc, sym, value, unit in rows]
    if not cells:
        return ""
    widths = [max(len(c[i]) for c in cells) for i in range(3)]
    lines = [f"{desc:<{widths[0]}}  {sym:<{widths[1]}}  {val:>{widths[2]}}  {unit}".rstrip()
             for desc, sym, val, unit in cells]
    return "\n".join(lines)
