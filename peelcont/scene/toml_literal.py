"""TOML spelling of scalar values, shared by the scene writer and the error messages.

Error messages quote values the way a user writes them in a scene file
(``true``, ``"force"``, ``1e-07``), so the writer and the messages use one function.
The output is plain ASCII: non-ASCII characters in strings are written as TOML
``\\uXXXX`` / ``\\UXXXXXXXX`` escapes, so printing a scene never depends on the
terminal's encoding.
"""

from __future__ import annotations

import math

_ESCAPES = {'"': '\\"', "\\": "\\\\", "\b": "\\b", "\t": "\\t", "\n": "\\n",
            "\f": "\\f", "\r": "\\r"}


def toml_string(text: str) -> str:
    """Return ``text`` as a TOML basic string (double-quoted, escaped, ASCII only)."""
    out = []
    for ch in text:
        code = ord(ch)
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif code < 0x20 or 0x7F <= code <= 0xFFFF:
            out.append(f"\\u{code:04X}")
        elif code > 0xFFFF:
            out.append(f"\\U{code:08X}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def toml_literal(value: object) -> str:
    """Return the TOML spelling of a scalar, array or table value.

    Floats use :func:`repr`, the shortest text that reads back to the same double,
    so a written scene loads back equal to itself. Values TOML cannot hold (for
    example ``None``) fall back to their :func:`str`, which is enough for messages.
    """
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return toml_string(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_literal(v) for v in value) + "]"
    if isinstance(value, dict):
        inner = ", ".join(f"{k} = {toml_literal(v)}" for k, v in value.items())
        return "{" + inner + "}"
    return str(value)
