"""The memory a scene's run needs, estimated before anything is allocated.

The working memory of a run grows linearly with the mesh: the banded tangent and its
factorisations, the eigensolver's vectors and the Newton work arrays, about
:data:`BYTES_PER_ELEMENT` per element above the interpreter's and the kernels'
:data:`BASE_BYTES` (measured peak resident sizes of short runs of 2000 and 40000
elements, rounded up). Each kept state adds 3 (elements + 1) doubles per point
(``output.state_stride``), which depends on how long the branch is and is not counted.
"""

from __future__ import annotations

import os

#: Resident memory of a run of a tiny mesh (interpreter, numpy, scipy, kernels).
BASE_BYTES = 200 * 2**20

#: Working memory per element.
BYTES_PER_ELEMENT = 4096


def memory_estimate(scene) -> int:
    """Bytes a run of ``scene`` needs, before its kept states."""
    return BASE_BYTES + BYTES_PER_ELEMENT * int(scene.elements)


def available_memory() -> int | None:
    """Bytes the machine can still give (``MemAvailable`` of /proc/meminfo, else the
    physical memory), or None if unknown."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def check_memory(scene, available: int | None = None) -> None:
    """Raise a :class:`~peelcont.scene.parameter.SceneValueError` on ``mesh.elements``
    if the estimated memory exceeds what is available."""
    from peelcont.scene.parameter import SceneValueError

    need = memory_estimate(scene)
    have = available_memory() if available is None else available
    if have is not None and need > have:
        most = max((have - BASE_BYTES) // BYTES_PER_ELEMENT, 0)
        raise SceneValueError(
            "mesh.elements", scene.mesh.elements,
            f"needs about {need / 2**30:.2g} GB of memory and {have / 2**30:.2g} GB are "
            f"available; at most about {most} elements fit")


__all__ = ["available_memory", "check_memory", "memory_estimate"]
