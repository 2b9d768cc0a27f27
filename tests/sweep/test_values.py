"""Values of a swept key: lists, linear and log ranges, each checked by the key's rule."""

from __future__ import annotations

import math

import pytest

from peelcont.scene import SECTION_TYPES
from peelcont.sweep.errors import SweepError
from peelcont.sweep.values import parse_values, range_values

E = SECTION_TYPES["material"].params()["E"]
ELEMENTS = SECTION_TYPES["mesh"].params()["elements"]
STOP = SECTION_TYPES["continuation"].params()["stop"]
SHEAR = SECTION_TYPES["beam"].params()["shear"]


def test_a_list_is_read_as_toml_values_and_normalised():
    assert parse_values("material.E", "0.2,2,20", E) == [0.2, 2.0, 20.0]
    assert all(isinstance(v, float) for v in parse_values("material.E", "1,2", E))
    assert parse_values("mesh.elements", "100,200", ELEMENTS) == [100, 200]
    assert parse_values("beam.shear", "true,false", SHEAR) == [True, False]
    assert parse_values("continuation.stop", "snap-off,detached", STOP) == [
        "snap-off", "detached"]


def test_a_log_range_is_a_geometric_sequence_with_the_written_ends():
    # 0.2 to 2000 in 5 values: a ratio of 10 between neighbours, exactly as written
    assert range_values("0.2:2000:5:log", "x") == [0.2, 2.0, 20.0, 200.0, 2000.0]
    v = range_values("1:1000:7:log", "x")
    ratios = [b / a for a, b in zip(v, v[1:])]
    assert all(math.isclose(r, math.sqrt(10.0), rel_tol=1e-11) for r in ratios)


def test_a_linear_range_is_evenly_spaced():
    assert range_values("0:1:5", "x") == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert range_values("3:3:1", "x") == [3.0]
    assert parse_values("mesh.elements", "100:400:4", ELEMENTS) == [100, 200, 300, 400]


@pytest.mark.parametrize("key,text,param,fragment", [
    ("material.E", "-1,2", E, "1e-09 <= E <= 1e+09"),
    ("material.E", "1:2:x", E, "count"),
    ("material.E", "1:2", E, "START:STOP:COUNT"),
    ("material.E", "0:2:3:log", E, "log range needs START > 0"),
    ("material.E", "1:2:3:cubic", E, "spacing"),
    ("material.E", "1,,2", E, "empty item"),
    ("material.E", "", E, "no values"),
    ("mesh.elements", "100:200:3:log", ELEMENTS, "integers"),
    ("mesh.elements", "100.5,200", ELEMENTS, "integer"),
    ("continuation.stop", "snap-of", STOP, 'did you mean "snap-off"'),
    ("beam.shear", "yes", SHEAR, "true or false"),
])
def test_bad_values_name_the_key_and_what_is_allowed(key, text, param, fragment):
    with pytest.raises(SweepError) as info:
        parse_values(key, text, param)
    msg = str(info.value)
    assert "\n" not in msg and fragment in msg and msg.startswith(f"--param {key}=")
