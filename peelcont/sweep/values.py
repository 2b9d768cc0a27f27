"""The values of one swept scene key: a list, a linear range or a logarithmic range.

``0.2,2,20`` is a list; ``0.2:2000:9`` nine values evenly spaced from 0.2 to 2000;
``0.2:2000:9:log`` nine values evenly spaced in log10 (a ratio of 10 between
neighbours here). Every value is checked by the key's own rule
(:class:`peelcont.scene.parameter.Param`), so a sweep refuses at once what a single
``--set`` would refuse.

Range values are rounded to 12 significant digits: ``0.2:2000:5:log`` then gives
0.2, 2, 20, 200, 2000 as written, not 20.000000000000004, and the point's scene (and
with it the name of its result file) does not depend on the last bit of a ``pow``.
"""

from __future__ import annotations

import math

from peelcont.scene.overrides import parse_value
from peelcont.scene.parameter import Param, SceneValueError
from peelcont.sweep.errors import SweepError

#: Significant digits kept of a range's values (module docstring).
RANGE_DIGITS = 12


def _number(text: str, where: str, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise SweepError(f"{where}: {what} {text!r} is not a number") from None
    if not math.isfinite(value):
        raise SweepError(f"{where}: {what} {text!r} is not finite")
    return value


def range_values(text: str, where: str) -> list[float]:
    """``START:STOP:COUNT[:log|:lin]`` as a list of floats (module docstring)."""
    parts = [p.strip() for p in text.split(":")]
    if len(parts) not in (3, 4):
        raise SweepError(f"{where}: a range is START:STOP:COUNT or START:STOP:COUNT:log, "
                         f"got {text!r}")
    spacing = parts[3].lower() if len(parts) == 4 else "lin"
    if spacing not in ("lin", "log"):
        raise SweepError(f"{where}: range spacing {parts[3]!r} is not 'lin' or 'log'")
    start = _number(parts[0], where, "range start")
    stop = _number(parts[1], where, "range stop")
    try:
        count = int(parts[2])
    except ValueError:
        raise SweepError(f"{where}: range count {parts[2]!r} is not an integer") from None
    if count < 1:
        raise SweepError(f"{where}: range count must be at least 1, got {count}")
    if count > 1 and start == stop:
        raise SweepError(f"{where}: a range of {count} values needs START != STOP")
    if spacing == "log" and not (start > 0 and stop > 0):
        raise SweepError(f"{where}: a log range needs START > 0 and STOP > 0")
    if count == 1:
        return [start]
    if spacing == "lin":
        raw = [start + (stop - start) * i / (count - 1) for i in range(count)]
    else:
        a, b = math.log10(start), math.log10(stop)
        raw = [10.0 ** (a + (b - a) * i / (count - 1)) for i in range(count)]
    raw[0], raw[-1] = start, stop
    return [float(f"{v:.{RANGE_DIGITS}g}") for v in raw]


def _integral(values: list[float], where: str) -> list[int]:
    out = []
    for v in values:
        n = round(v)
        if abs(v - n) > 1e-9 * max(1.0, abs(v)):
            raise SweepError(f"{where}: the key takes integers and the range gives {v:g}; "
                             "choose START, STOP and COUNT so that every value is whole, "
                             "or list the values")
        out.append(int(n))
    return out


def parse_values(path: str, text: str, param: Param, where: str | None = None) -> list:
    """The values of key ``path`` written as ``text``, each checked by ``param``.

    Parameters
    ----------
    path : str
        Key path, ``section.key``.
    text : str
        A comma-separated list or a range (module docstring).
    param : Param
        The key's rule.
    where : str, optional
        Prefix of error messages (default ``--param PATH=TEXT``).

    Raises
    ------
    SweepError
        Malformed text or a value the key does not allow.
    """
    where = where or f"--param {path}={text}"
    text = text.strip()
    if not text:
        raise SweepError(f"{where}: no values (expected a list 0.2,2,20 or a range "
                         "0.2:2000:9 or 0.2:2000:9:log)")
    if ":" in text and param.kind in ("float", "int"):
        values = range_values(text, where)
        if param.kind == "int":
            values = _integral(values, where)
    else:
        items = [t.strip() for t in text.split(",")]
        if any(not t for t in items):
            raise SweepError(f"{where}: an empty item in the list")
        values = [parse_value(t) for t in items]
    return check_values(path, values, param, where)


def check_values(path: str, values, param: Param, where: str) -> list:
    """``values`` normalised by ``param.check``."""
    if param.kind not in ("float", "int", "bool", "choice"):  # pragma: no cover - guard
        raise SweepError(f"{where}: {path} cannot be swept")
    out = []
    for v in values:
        try:
            out.append(param.check(path, v))
        except SceneValueError as exc:
            raise SweepError(f"{where}: {' '.join(str(exc).split())}") from None
    if not out:
        raise SweepError(f"{where}: no values")
    return out
