"""Hypothesis strategies drawn from the scene schema (each key's :class:`Param`).

Valid values are drawn inside each key's range (log-uniform across a positive range,
so that every decade is visited, bounds included), invalid ones just outside it or of
the wrong type. The relations between keys (``min_step <= initial_step <= max_step``,
``target_iterations <= max_iterations``, ``adhesive_length <= length``) are repaired
after drawing rather than filtered, so that few draws are thrown away.
"""

from __future__ import annotations

import math
import os

from hypothesis import strategies as st

from peelcont.scene.scene import SECTION_TYPES
from peelcont.scene.toml_literal import toml_literal


#: How many more examples than the default suite's a test draws: 25 under the ``slow``
#: hypothesis profile (HYPOTHESIS_PROFILE=slow), else PEELCONT_FUZZ_SCALE or 1.
SCALE = int(os.environ.get("PEELCONT_FUZZ_SCALE")
            or (25 if os.environ.get("HYPOTHESIS_PROFILE") == "slow" else 1))


def examples(n: int) -> int:
    """``n`` examples in the default suite, ``SCALE n`` in a slow run."""
    return n * SCALE


def _bounds(p):
    lo = p.ge if p.ge is not None else p.gt
    hi = p.le if p.le is not None else p.lt
    return lo, hi


def valid_value(p):
    """A strategy of valid values of the parameter ``p``."""
    if p.kind == "bool":
        return st.booleans()
    if p.kind == "choice":
        return st.sampled_from(p.choices)
    lo, hi = _bounds(p)
    if p.kind == "int":
        lo = int(lo if p.ge is not None else (lo + 1 if lo is not None else -10))
        hi = int(hi if p.le is not None else (hi - 1 if hi is not None else 10**6))
        return st.integers(lo, hi)
    if lo is not None and hi is not None and lo >= 0:
        low = max(lo, 1e-300) if lo > 0 or p.ge is None else max(lo, 1e-300)
        exps = st.floats(math.log10(low), math.log10(hi))
        return exps.map(lambda e: min(max(10.0 ** e, low), hi)).filter(
            lambda v: p._in_range(v))
    if lo is None and hi is not None:  # e.g. lambda_min <= 0
        return st.floats(-1e3, hi).filter(p._in_range)
    if lo is not None and hi is None:
        return st.floats(lo, lo + 1e6).filter(p._in_range)
    return st.floats(lo, hi, exclude_min=p.gt is not None, exclude_max=p.lt is not None)


def invalid_value(p):
    """A strategy of values the parameter ``p`` refuses."""
    wrong_type = st.sampled_from(["abc", [1, 2], {"x": 1}] +
                                 ([True] if p.kind in ("float", "int") else [1.5]))
    if p.kind in ("bool", "choice"):
        return st.one_of(wrong_type, st.just("nonsense") if p.kind == "choice" else st.just(2))
    lo, hi = _bounds(p)
    outside = []
    if lo is not None:
        below = (lo - max(abs(lo), 1.0)) if p.kind == "int" else None
        outside.append(st.just(int(below) if p.kind == "int" else lo - max(abs(lo), 1e-300)))
        if p.kind == "float":
            outside.append(st.just(lo / 10 if lo > 0 else lo - 1.0))
            if p.gt is not None:
                outside.append(st.just(lo))
    if hi is not None:
        outside.append(st.just(int(hi) + 1 if p.kind == "int" else
                               (hi * 10 if hi > 0 else hi + 1.0)))
        if p.kind == "float" and p.lt is not None:
            outside.append(st.just(hi))
        if p.kind == "float":
            outside.append(st.just(1e300))
    if p.kind == "float":
        outside += [st.just(math.inf), st.just(-math.inf), st.just(math.nan)]
        if lo is not None and lo > 0:
            outside += [st.just(1e-300), st.just(1e-100)]
    if p.kind == "int":
        outside.append(st.just(2.5))
    return st.one_of(wrong_type, *outside)


def all_params():
    """``[(path, Param), ...]`` of every scene key."""
    return [(f"{section}.{key}", p) for section, cls in SECTION_TYPES.items()
            for key, p in cls.params().items()]


def literal(value) -> str:
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    if isinstance(value, float) and math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return toml_literal(value)


@st.composite
def invalid_override(draw):
    """``(path, "path=literal")`` with a value the key refuses."""
    path, p = draw(st.sampled_from(all_params()))
    value = draw(invalid_value(p))
    return path, f"{path}={literal(value)}"


#: Keys held fixed in the runnable scenes, so a run stays small and short.
RUN_LIMITS = {"mesh.elements": st.integers(2, 12), "continuation.max_steps": st.integers(1, 25),
              "continuation.eigenvalues": st.integers(0, 2),
              "output.checkpoint_every": st.just(0), "output.plot": st.just(False),
              "output.state_stride": st.integers(0, 3)}


@st.composite
def valid_overrides(draw, physics_only=False):
    """A dict of overrides that makes a valid scene: every key drawn from its range
    (the run-size keys from :data:`RUN_LIMITS`), relations repaired."""
    values = {}
    for path, p in all_params():
        if path in RUN_LIMITS:
            if not physics_only:
                values[path] = draw(RUN_LIMITS[path])
            continue
        if physics_only and not path.startswith(("geometry.", "material.", "adhesion.")):
            continue
        if p.optional and draw(st.booleans()):
            continue  # absent
        values[path] = draw(valid_value(p))
    if "geometry.adhesive_length" in values:
        values["geometry.adhesive_length"] = min(values["geometry.adhesive_length"],
                                                 values["geometry.length"])
    if "continuation.min_step" in values:
        lo, hi = sorted((values["continuation.min_step"], values["continuation.max_step"]))
        values["continuation.min_step"], values["continuation.max_step"] = lo, hi
        values["continuation.initial_step"] = min(max(values["continuation.initial_step"], lo), hi)
        ti, mi = values["continuation.target_iterations"], values["continuation.max_iterations"]
        values["continuation.target_iterations"] = min(ti, mi)
    return values
