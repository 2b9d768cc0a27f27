"""A study's strips as a parameter sweep: each strip is one point of
:func:`peelcont.sweep.run_sweep`, computed by the study's own row function.

A study whose table is a set of independent branches (Table 1, Fig 10) hands its
strips to :func:`sweep_rows`: the sweep machinery runs them on a local process pool
(one worker per core) or, with ``workers=1``, in this process, and gives back the rows
the study's point function computed, in the strips' order. The sweep's folder is a
temporary one: a study's result is its returned dict, written by the study itself.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from peelcont.studies._branches import E0


def sweep_rows(strips, point: str, workers: int | None = None) -> list[dict]:
    """The rows of ``strips`` (gecko strips with their E and mesh) by ``point``.

    Parameters
    ----------
    strips : sequence of Strip
        Each strip's ``E`` and ``elements`` become one zipped point of the sweep.
    point : str
        ``"module:function"`` of a point function that takes the point's scene and
        returns ``{"status": ..., "row": dict}`` (:func:`strip_ratio` recovers E/E0).
    workers : int or None
        Worker processes (None: one per core); 1 runs the strips in this process.

    Raises
    ------
    RuntimeError
        If a strip did not finish, with its message.
    """
    from peelcont.sweep import SweepOptions, SweepSpec, run_sweep

    spec = SweepSpec.from_mapping(
        "gecko", {"material.E": [s.E for s in strips],
                  "mesh.elements": [s.elements for s in strips]}, "zip", point=point)
    with tempfile.TemporaryDirectory() as folder:
        result = run_sweep(spec, Path(folder) / "sweep",
                           SweepOptions(workers=workers, progress=False, figures=()))
    bad = [r for r in result.rows if r["status"] != "finished"]
    if bad:
        raise RuntimeError(f"{len(bad)} of {len(result.rows)} strips did not finish: "
                           f"E = {bad[0]['material.E']}: {bad[0]['message']}")
    return [r["row"] for r in result.rows]


def strip_ratio(scene) -> float:
    """E/E0 of a point's scene (E0 = 2 GPa, a power of two: the ratio is exact)."""
    return scene.material.E / E0
