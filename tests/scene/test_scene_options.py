"""One source of continuation options: a scene's ``[continuation]`` is ContinuationOptions.

The scene section and the engine's options take their defaults from one table
(peelcont.defaults); these tests check the mapping covers every key, that a scene that
states nothing gives ``ContinuationOptions()``, and that the prose defaults in both
docstrings say what the code does.
"""

import dataclasses
import re

import pytest

from peelcont.continuation import ContinuationOptions
from peelcont.defaults import CONTINUATION_DEFAULTS, SCENE_OPTION_NAMES
from peelcont.runner import options_from_scene
from peelcont.scene import Continuation, Scene, load_scene
from peelcont.scene.continuation import SCENE_ONLY

OPTION_FIELDS = {f.name: f for f in dataclasses.fields(ContinuationOptions)}


def test_every_scene_key_but_the_norm_length_is_an_option():
    keys = set(Continuation.params()) - set(SCENE_ONLY)
    names = {SCENE_OPTION_NAMES.get(k, k) for k in keys}
    assert names == set(CONTINUATION_DEFAULTS)
    assert names <= set(OPTION_FIELDS)


def test_a_scene_that_states_nothing_gives_the_default_options():
    scene_options = options_from_scene(Scene())
    # only what the [output] section decides may differ
    differ = {k for k, v in dataclasses.asdict(ContinuationOptions()).items()
              if dataclasses.asdict(scene_options)[k] != v}
    assert differ <= {"state_stride", "checkpoint_every", "checkpoint_path"}
    for name, value in CONTINUATION_DEFAULTS.items():
        assert OPTION_FIELDS[name].default == value
        assert getattr(scene_options, name) == value


def test_stated_keys_reach_the_options():
    scene = load_scene("gecko", ["continuation.tolerance=1e-9", "continuation.eigenvalues=0",
                                 "continuation.max_step=7", "continuation.rotation_length=3"])
    options = options_from_scene(scene)
    assert (options.tolerance, options.n_eigenvalues, options.max_step) == (1e-9, 0, 7.0)
    assert "rotation_length" not in scene.continuation.option_values()
    assert scene.rotation_length == 3.0


def _documented_defaults(doc: str) -> dict:
    """``name -> "Default X"`` text of a numpydoc Parameters section."""
    found = {}
    for block in re.split(r"\n    (?=\w[\w, ]* : )", doc):
        names, _, text = block.partition(" : ")
        m = re.search(r'Defaults? `*([-+\w."]+)`*(?: and ([-+\w."]+))?', text)
        if m:
            values = [v for v in m.groups() if v]
            for name, value in zip([n.strip() for n in names.split(",")], values):
                found[name] = value.rstrip(".").strip('"')
    return found


@pytest.mark.parametrize("cls,rename", [(ContinuationOptions, {}),
                                        (Continuation, dict(SCENE_OPTION_NAMES))])
def test_docstring_defaults_are_the_table(cls, rename):
    documented = {rename.get(k, k): v for k, v in _documented_defaults(cls.__doc__).items()}
    for name, value in CONTINUATION_DEFAULTS.items():
        assert name in documented, f"{cls.__name__}: no 'Default' stated for {name}"
        text = documented[name]
        if isinstance(value, bool):  # "Default False" (the engine) or "false" (TOML)
            assert text.lower() == str(value).lower(), f"{cls.__name__}.{name}: {text}"
            continue
        assert (text == value if isinstance(value, str) else float(text) == value), \
            f"{cls.__name__}.{name}: documented {text}, default {value}"
