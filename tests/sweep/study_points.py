"""Point functions that compute a study's row of one scene the study's own way.

A sweep worker imports this module and calls the function with the point's scene
(:func:`peelcont.sweep.point.execute`); the study's module is loaded in the worker with
:func:`peelcont.studies_cli.load_study`, so the row is computed by the study's code,
not a copy of it.
"""

from __future__ import annotations

from peelcont import studies_cli


def table1_row(scene) -> dict:
    """peeling-work's Table 1 row of the gecko strip with this scene's E and mesh."""
    study = studies_cli.load_study("peeling-work")
    import _branches  # on sys.path once a study is loaded
    strip = _branches.fig8a_strip(scene.material.E / _branches.E0, scene.mesh.elements)
    return study.work_row(_branches.trace_to_snap_off(strip))


def max_force_row(scene) -> dict:
    """max-force's Fig 10 row of the gecko strip with this scene's E and mesh.

    The study stops a branch early once its force has dropped (its status then stays
    "running"), which is a finished point here; the branch's status is kept as
    ``branch_status``."""
    study = studies_cli.load_study("max-force")
    row = study.maximum_force(scene.material.E / study.E0, scene.mesh.elements)
    row["branch_status"] = row.pop("status")
    row["status"] = "finished" if row["branch_status"] in ("running", "finished") else "failed"
    return row
