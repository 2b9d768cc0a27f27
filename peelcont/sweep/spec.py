"""What a sweep is: a base scene, the swept keys and their values, grid or zip.

A :class:`SweepSpec` comes from the command line (``--param KEY=VALUES``) or from a
sweep file (:func:`load_sweep_file`). Building its points validates every value and
every point's whole scene (rules between keys, such as ``adhesive_length <= length``,
included) before anything is written, so a bad sweep is one line on stderr and no
folder.

Grid: every combination, the first parameter varying slowest (as nested loops written
in the order given). Zip: the i-th values of every parameter together; every parameter
then has the same number of values.
"""

from __future__ import annotations

import itertools
import os
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from peelcont.errors import SceneError
from peelcont.scene import SECTION_TYPES, load_scene
from peelcont.scene.toml_literal import toml_literal
from peelcont.sweep.errors import SweepError
from peelcont.sweep.values import check_values, parse_values

MODES = ("grid", "zip")
"""How the values of several parameters combine into points."""


def param_of(path: str, where: str):
    """The :class:`~peelcont.scene.parameter.Param` of scene key ``path``, or SweepError."""
    section, dot, key = path.partition(".")
    if not dot:
        raise SweepError(f"{where}: expected SECTION.KEY (e.g. material.E); allowed "
                         f"sections: {', '.join(SECTION_TYPES)}")
    if section not in SECTION_TYPES:
        raise SweepError(f"{where}: unknown section [{section}]; allowed sections: "
                         f"{', '.join(SECTION_TYPES)}")
    params = SECTION_TYPES[section].params()
    if key not in params:
        raise SweepError(f"{where}: unknown key {path}; allowed keys in [{section}]: "
                         f"{', '.join(params)}")
    return params[key]


@dataclass(frozen=True)
class Parameter:
    """One swept scene key and its values (already checked)."""

    key: str
    values: tuple

    @classmethod
    def parse(cls, text: str) -> "Parameter":
        """From ``KEY=VALUES`` (see :mod:`peelcont.sweep.values`)."""
        where = f"--param {text}"
        if "=" not in text:
            raise SweepError(f"{where}: no '=' (expected KEY=VALUES, e.g. "
                             "material.E=0.2:2000:9:log)")
        key, _, values = text.partition("=")
        key = key.strip()
        return cls(key, tuple(parse_values(key, values, param_of(key, where), where)))

    @classmethod
    def from_toml(cls, key: str, value: Any, where: str) -> "Parameter":
        """From a sweep file: an array of values or a string list/range."""
        here = f"{where}: parameters.{key}"
        param = param_of(key, here)
        if isinstance(value, str):
            return cls(key, tuple(parse_values(key, value, param, here)))
        if isinstance(value, list):
            return cls(key, tuple(check_values(key, value, param, here)))
        raise SweepError(f"{here}: expected an array of values or a string "
                         "such as \"0.2:2000:9:log\"")


@dataclass(frozen=True)
class SweepSpec:
    """A sweep: base scene, fixed overrides, swept parameters and how they combine.

    Parameters
    ----------
    scene : str or None
        Base scene: a built-in name or a TOML file (None: ``gecko``).
    parameters : tuple of Parameter
        Swept keys in order; each key once.
    mode : {"grid", "zip"}
    fixed : tuple of str
        ``section.key=value`` overrides of the base scene (as ``--set``).
    point : str or None
        ``"module:function"`` computing each point from its scene instead of
        :func:`peelcont.sweep.point.run_point` (see
        :func:`peelcont.sweep.point.execute`); the module must be importable by the
        workers.
    """

    scene: str | None
    parameters: tuple[Parameter, ...]
    mode: str = "grid"
    fixed: tuple[str, ...] = ()
    point: str | None = None

    def __post_init__(self) -> None:
        if self.point is not None:
            check_point(self.point)
        if self.mode not in MODES:
            raise SweepError(f"sweep mode {self.mode!r}: must be one of {', '.join(MODES)}")
        if not self.parameters:
            raise SweepError("no parameter to sweep (give --param KEY=VALUES)")
        keys = [p.key for p in self.parameters]
        for k in keys:
            if keys.count(k) > 1:
                raise SweepError(f"--param {k}: the key is swept twice")
        if self.mode == "grid":  # zipped lists may repeat a value; a grid's would not
            for p in self.parameters:
                repeated = [v for i, v in enumerate(p.values) if v in p.values[:i]]
                if repeated:
                    raise SweepError(f"--param {p.key}: the value {repeated[0]!r} is given "
                                     "twice")
        if self.mode == "zip":
            counts = {p.key: len(p.values) for p in self.parameters}
            if len(set(counts.values())) > 1:
                raise SweepError("--zip: every parameter needs as many values; got "
                                 + ", ".join(f"{k}: {n}" for k, n in counts.items()))

    @classmethod
    def from_strings(cls, scene, params: Sequence[str], mode: str = "grid",
                     fixed: Sequence[str] = (), point: str | None = None) -> "SweepSpec":
        """From the command line's ``--param`` texts."""
        return cls(scene, tuple(Parameter.parse(t) for t in params), mode, tuple(fixed),
                   point)

    @classmethod
    def from_mapping(cls, scene, params: Mapping[str, Any], mode: str = "grid",
                     fixed: Sequence[str] | Mapping[str, Any] = (),
                     point: str | None = None) -> "SweepSpec":
        """From Python: ``{"material.E": [0.2, 2, 20]}`` or ``{"material.E": "0.2:20:3"}``."""
        parameters = tuple(Parameter.from_toml(k, v, "sweep") for k, v in params.items())
        if isinstance(fixed, Mapping):
            fixed = tuple(f"{k}={toml_literal(v)}" for k, v in fixed.items())
        return cls(scene, parameters, mode, tuple(fixed), point)

    def replace_parameters(self, params: Sequence[str]) -> "SweepSpec":
        """This sweep with ``--param`` texts added (a key given again is replaced)."""
        new = {p.key: p for p in self.parameters}
        for t in params:
            p = Parameter.parse(t)
            new[p.key] = p
        return SweepSpec(self.scene, tuple(new.values()), self.mode, self.fixed, self.point)

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(p.key for p in self.parameters)

    def base_scene(self):
        """The base scene with the fixed overrides (SceneError if invalid)."""
        return load_scene(self.scene, list(self.fixed))

    def combinations(self) -> list[dict[str, Any]]:
        """The points' values, ``{key: value}``, in sweep order (module docstring)."""
        lists = [p.values for p in self.parameters]
        rows = itertools.product(*lists) if self.mode == "grid" else zip(*lists)
        return [dict(zip(self.keys, row)) for row in rows]

    def scenes(self) -> list[tuple[dict[str, Any], Any]]:
        """``(values, scene)`` of every point, each scene validated.

        Raises
        ------
        SweepError
            A point's scene is invalid (a rule between keys); the message names the point.
        """
        out = []
        for values in self.combinations():
            overrides = list(self.fixed) + [f"{k}={toml_literal(v)}" for k, v in values.items()]
            try:
                scene = load_scene(self.scene, overrides)
            except SceneError as exc:
                point = ", ".join(f"{k}={toml_literal(v)}" for k, v in values.items())
                text = str(exc)
                setter = next((o for o in overrides if text.startswith(f"--set {o}: ")), None)
                if setter is not None:  # load_scene blames the override; name the point
                    text = text[len(f"--set {setter}: "):]
                raise SweepError(f"sweep point {point}: {text}") from None
            out.append((values, scene))
        return out


def check_point(point: str) -> None:
    """``point`` names an importable function ``"module:function"``, or SweepError."""
    module, colon, name = point.partition(":") if isinstance(point, str) else ("", "", "")
    if not (colon and module and name):
        raise SweepError(f"--point {point}: expected MODULE:FUNCTION")
    from peelcont.sweep.point import resolve
    try:
        fn = resolve(point)
    except (ImportError, AttributeError) as exc:
        raise SweepError(f"--point {point}: cannot import it ({exc})") from None
    if not callable(fn):
        raise SweepError(f"--point {point}: not a function")


def is_sweep_file(source) -> bool:
    """True if ``source`` is a TOML file with a top-level ``[sweep]`` table."""
    if source is None:
        return False
    path = Path(os.fspath(source))
    if not path.is_file():
        return False
    try:
        return isinstance(tomllib.loads(path.read_text(encoding="utf-8")).get("sweep"), dict)
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return False  # load_scene reports what is wrong with it


def _flatten(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"material": {"E": [..]}}`` (TOML's dotted keys) as ``{"material.E": [..]}``."""
    out = {}
    for k, v in table.items():
        if isinstance(v, Mapping):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


SWEEP_FILE_KEYS = ("scene", "mode", "out", "set", "parameters", "point")
"""Keys of a sweep file's ``[sweep]`` table."""


def load_sweep_file(path) -> tuple[SweepSpec, Path | None]:
    """Read a sweep file; returns the spec and its ``out`` folder (None if not given).

    The file has a ``[sweep]`` table::

        [sweep]
        scene = "peel.toml"          # built-in name, or a file relative to this one
        mode = "grid"                # or "zip"
        out = "peel-sweep"           # folder, relative to this file (optional)

        [sweep.set]                  # fixed overrides of the scene
        mesh.elements = 150

        [sweep.parameters]           # array of values, or a list/range string
        material.E = "0.2:2000:9:log"
        adhesion.hamaker = [0.05, 0.1]

    Raises
    ------
    SweepError
        Unreadable file, unknown key, or a bad value (named by its key).
    """
    path = Path(path)
    where = str(path)
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise SweepError(f"cannot read sweep file {where}: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise SweepError(f"{where}: invalid TOML: {' '.join(str(exc).split())}") from None
    table = doc.get("sweep")
    others = [k for k in doc if k != "sweep"]
    if not isinstance(table, dict) or others:
        raise SweepError(f"{where}: a sweep file holds one [sweep] table only (the scene "
                         "goes in its own file, named by sweep.scene)")
    for k in table:
        if k not in SWEEP_FILE_KEYS:
            raise SweepError(f"{where}: unknown key sweep.{k}; allowed: "
                             f"{', '.join(SWEEP_FILE_KEYS)}")
    scene = table.get("scene")
    if scene is not None:
        if not isinstance(scene, str):
            raise SweepError(f"{where}: sweep.scene must be a string")
        candidate = path.parent / scene
        if candidate.is_file() or scene.endswith(".toml") or "/" in scene:
            scene = str(candidate)
    mode = table.get("mode", "grid")
    fixed = _flatten(table.get("set", {}))
    params = table.get("parameters")
    if not isinstance(params, dict) or not params:
        raise SweepError(f"{where}: sweep.parameters must be a table of swept keys, e.g. "
                         "material.E = [0.2, 2, 20]")
    parameters = tuple(Parameter.from_toml(k, v, where) for k, v in _flatten(params).items())
    out = table.get("out")
    if out is not None and not isinstance(out, str):
        raise SweepError(f"{where}: sweep.out must be a string")
    point = table.get("point")
    if point is not None and not isinstance(point, str):
        raise SweepError(f"{where}: sweep.point must be a string MODULE:FUNCTION")
    spec = SweepSpec(scene, parameters, mode,
                     tuple(f"{k}={toml_literal(v)}" for k, v in fixed.items()), point)
    return spec, (path.parent / out) if out else None
