"""Small scenes for the verifier's tests."""

from __future__ import annotations

from peelcont.scene import load_scene

#: A coarse gecko strip: 24 elements (L_c on node 18), snap-off within a few dozen points.
SMALL = ["mesh.elements=24", "continuation.max_lambda_step=2.0"]


def small_scene(*sets, control="displacement"):
    return load_scene("gecko", [*SMALL, f'loading.control="{control}"', *sets])


def worst_by_check(report):
    """{(check, part): largest error over the states}."""
    out = {}
    for s in report.states:
        for c in s.checks:
            key = (c.name, c.part)
            out[key] = max(out.get(key, 0.0), c.worst.error)
    return out
