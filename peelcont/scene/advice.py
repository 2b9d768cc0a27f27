"""Warnings about a valid scene that is probably not what the user meant.

Each is legal input the model computes, but outside what it is meant for or what gives
a trustworthy branch; every command prints them before it starts (``peelcont:
warning: ...``), none stops it. Ranges that the model cannot compute at all are errors,
checked by the sections themselves.
"""

from __future__ import annotations

#: Below this length-to-height ratio the strip is no longer slender: a beam model of it
#: (docs/theory.md §3, §4) is an approximation of unknown quality.
MIN_SLENDERNESS = 5.0

#: Above this Newton tolerance the reaction and the stability test are resolved too
#: coarsely to locate a snap-off (the run typically fails with "reaction unresolved").
MAX_ADVISED_TOLERANCE = 1e-3

def scene_warnings(scene) -> list[str]:
    """The warnings for ``scene``, one line each (empty for a sound scene)."""
    g, c = scene.geometry, scene.continuation
    out = []
    if g.height > g.length:
        out.append(f"geometry.height = {g.height:g} nm is more than geometry.length = "
                   f"{g.length:g} nm: a block, not a strip; the beam model does not "
                   f"describe it")
    elif g.length / g.height < MIN_SLENDERNESS:
        out.append(f"geometry.length / geometry.height = {g.length / g.height:.3g} is below "
                   f"{MIN_SLENDERNESS:g}: the strip is not slender and the beam model is "
                   f"only a rough approximation")
    if c.tolerance > MAX_ADVISED_TOLERANCE:
        out.append(f"continuation.tolerance = {c.tolerance:g} is above "
                   f"{MAX_ADVISED_TOLERANCE:g}: the reaction and the stability test are "
                   f"resolved too coarsely; the run may fail or miss the snap-off")
    return out


__all__ = ["MAX_ADVISED_TOLERANCE", "MIN_SLENDERNESS", "scene_warnings"]
