"""Duck-typed scenes for the analytic tests (the Scene class lives elsewhere)."""

from types import SimpleNamespace

#: The docs/theory.md §3 gecko strip.
GECKO = {"length": 200.0, "height": 10.0, "adhesive_length": 150.0,
         "E": 2.0, "nu": 0.2, "shear_factor": 5.0 / 6.0, "hamaker": 0.1, "r0": 0.4}


def make_scene(**changes):
    """A scene-like namespace: the gecko strip with ``changes`` applied."""
    p = {**GECKO, **changes}
    return SimpleNamespace(
        name="test",
        geometry=SimpleNamespace(length=p["length"], height=p["height"],
                                 adhesive_length=p["adhesive_length"]),
        material=SimpleNamespace(E=p["E"], nu=p["nu"], shear_factor=p["shear_factor"]),
        adhesion=SimpleNamespace(hamaker=p["hamaker"], r0=p["r0"]),
    )
