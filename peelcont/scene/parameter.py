"""One scene parameter: its type, unit, allowed range and how a value is checked.

Each field of a section dataclass carries a :class:`Param` in its metadata (built by
:func:`real`, :func:`integer`, :func:`flag` or :func:`choice`). The section checks
and normalises its values with it on construction, the writer takes units and
ranges from it for its comments, so the rules are written once.

Type rules, the same whether a value comes from a TOML file, a ``--set`` override
or Python: a boolean is never a number (TOML ``true`` is not ``1``); an integer is
accepted where a float is expected and stored as a float; a float is not accepted
where an integer is expected; floats must be finite.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass
from typing import Any

from peelcont.errors import SceneError
from peelcont.scene.suggest import did_you_mean
from peelcont.scene.toml_literal import toml_literal

PARAM = "peelcont.scene.param"
"""Key of the :class:`Param` in a dataclass field's metadata."""


class SceneValueError(SceneError):
    """A value of a scene key has the wrong type or lies outside its range.

    Parameters
    ----------
    path : str
        Key path, ``section.key``.
    value : object
        The offending value.
    requirement : str
        What is allowed, e.g. ``"must satisfy -1 < nu < 0.5"``.
    related : tuple of str
        The other keys of a broken relation (``continuation.min_step`` for
        ``max_step >= min_step``): when the user set one of them and not ``path``, the
        message blames what the user set.
    """

    def __init__(self, path: str, value: object, requirement: str,
                 related: tuple[str, ...] = ()) -> None:
        self.path = path
        self.value = value
        self.requirement = requirement
        self.related = tuple(related)
        super().__init__(f"{path} = {toml_literal(value)}: {requirement}")


def _type_name(value: object) -> str:
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, numbers.Integral):
        return "an integer"
    if isinstance(value, numbers.Real):
        return "a float"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, (list, tuple)):
        return "an array"
    if isinstance(value, dict):
        return "a table"
    if value is None:
        return "nothing"
    return f"a {type(value).__name__}"


def _number(bound: float) -> str:
    return str(bound) if isinstance(bound, int) else f"{bound:g}"


@dataclass(frozen=True)
class Param:
    """Type, unit and allowed range of one scene key.

    Parameters
    ----------
    kind : {"float", "int", "bool", "choice"}
        Value type.
    label : str
        Short meaning, used in the comments of a written scene.
    unit : str
        Unit (docs/theory.md §2), empty when dimensionless. ASCII, because it is printed.
    gt, ge, lt, le : float or None
        Strict and non-strict lower and upper bounds.
    choices : tuple of str
        Allowed strings of a ``"choice"`` parameter.
    optional : bool
        True if the key may be absent (stored as None).
    absent : str
        What an absent optional key means, e.g. ``"no cutoff"``.
    relation : str
        A rule relating this key to others, checked by its section and shown in
        the comments of a written scene, e.g. ``"adhesive_length <= length"``.
    """

    kind: str
    label: str
    unit: str = ""
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    choices: tuple[str, ...] = ()
    optional: bool = False
    absent: str = ""
    relation: str = ""

    def __post_init__(self) -> None:
        if self.kind not in ("float", "int", "bool", "choice"):
            raise ValueError(f"unknown parameter kind {self.kind!r}")
        if self.gt is not None and self.ge is not None:
            raise ValueError("give at most one lower bound")
        if self.lt is not None and self.le is not None:
            raise ValueError("give at most one upper bound")
        if (self.kind == "choice") != bool(self.choices):
            raise ValueError("choices go with kind 'choice' only")

    def range_text(self, name: str) -> str:
        """Return the allowed range as an inequality, e.g. ``"-1 < nu < 0.5"``."""
        lower = (f"{_number(self.gt)} < " if self.gt is not None
                 else f"{_number(self.ge)} <= " if self.ge is not None else "")
        upper = (f" < {_number(self.lt)}" if self.lt is not None
                 else f" <= {_number(self.le)}" if self.le is not None else "")
        if lower and not upper:
            # "E > 0" reads better than "0 < E".
            op = ">" if self.gt is not None else ">="
            bound = self.gt if self.gt is not None else self.ge
            return f"{name} {op} {_number(bound)}"
        return f"{lower}{name}{upper}" if (lower or upper) else ""

    def allowed(self, name: str) -> str:
        """Return what is allowed, as it follows "must be" in a message."""
        if self.kind == "bool":
            text = "true or false"
        elif self.kind == "choice":
            text = "one of " + ", ".join(toml_literal(c) for c in self.choices)
        else:
            text = "a number" if self.kind == "float" else "an integer"
            rng = self.range_text(name)
            if rng:
                text += f" with {rng}"
            if self.unit:
                text += f" ({self.unit})"
        if self.optional:
            text += f", or absent ({self.absent})"
        return text

    def check(self, path: str, value: Any) -> Any:
        """Return ``value`` normalised (int to float, numpy scalars to Python), or raise.

        Parameters
        ----------
        path : str
            Key path for the message, ``section.key``.
        value : object
            Candidate value.

        Raises
        ------
        SceneValueError
            Wrong type, not finite, out of range or not one of the choices.
        """
        name = path.rpartition(".")[2]
        if value is None and self.optional:
            return None

        def wrong_type() -> SceneValueError:
            return SceneValueError(path, value,
                                   f"must be {self.allowed(name)}, got {_type_name(value)}")

        if self.kind == "bool":
            if not isinstance(value, bool):
                raise wrong_type()
            return value
        if self.kind == "choice":
            if not isinstance(value, str):
                raise wrong_type()
            if value not in self.choices:
                raise SceneValueError(path, value, f"must be {self.allowed(name)}"
                                      + did_you_mean(value, self.choices, '"{}"'))
            return value
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise wrong_type()
        if self.kind == "int":
            if not isinstance(value, numbers.Integral):
                raise wrong_type()
            value = int(value)
        else:
            value = float(value)
            if not math.isfinite(value):
                raise SceneValueError(path, value, f"must be finite: {self.allowed(name)}")
        if not self._in_range(value):
            unit = f" ({self.unit})" if self.unit else ""
            raise SceneValueError(path, value, f"must satisfy {self.range_text(name)}{unit}")
        return value

    def _in_range(self, value: float) -> bool:
        return ((self.gt is None or value > self.gt) and (self.ge is None or value >= self.ge)
                and (self.lt is None or value < self.lt) and (self.le is None or value <= self.le))


def _field(default: Any, param: Param) -> Any:
    return dataclasses.field(default=default, metadata={PARAM: param})


def real(default: float | None, label: str, unit: str = "", *, gt: float | None = None,
         ge: float | None = None, lt: float | None = None, le: float | None = None,
         optional: bool = False, absent: str = "", relation: str = "") -> Any:
    """Declare a float field (an int is accepted and stored as float)."""
    return _field(default, Param("float", label, unit, gt, ge, lt, le, optional=optional,
                                 absent=absent, relation=relation))


def integer(default: int, label: str, unit: str = "", *, gt: int | None = None,
            ge: int | None = None, lt: int | None = None, le: int | None = None,
            relation: str = "") -> Any:
    """Declare an integer field (a float or a boolean is rejected)."""
    return _field(default, Param("int", label, unit, gt, ge, lt, le, relation=relation))


def flag(default: bool, label: str) -> Any:
    """Declare a boolean field."""
    return _field(default, Param("bool", label))


def choice(default: str, label: str, choices: tuple[str, ...]) -> Any:
    """Declare a string field restricted to ``choices``."""
    return _field(default, Param("choice", label, choices=tuple(choices)))
