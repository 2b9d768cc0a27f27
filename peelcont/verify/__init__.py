"""Finite-difference verification of a scene's gradient and tangents (``peelcont verify``).

>>> from peelcont.verify import verify_scene                 # doctest: +SKIP
>>> report = verify_scene("gecko", points=2)                 # doctest: +SKIP
>>> report.passed, report.verdict()                          # doctest: +SKIP

See :mod:`peelcont.verify.check` for what is checked and
:mod:`peelcont.verify.finite_difference` for the error measure and its tolerance. The
names below are imported on first use, so that the command line's parser (which
imports :mod:`peelcont.verify.command`) does not load numpy.
"""

from __future__ import annotations

_EXPORTS = {
    "verify_scene": "peelcont.verify.check",
    "check_state": "peelcont.verify.check",
    "VerifyOptions": "peelcont.verify.options",
    "VerifyOptionError": "peelcont.verify.options",
    "VerifyReport": "peelcont.verify.report",
    "StateReport": "peelcont.verify.report",
    "Check": "peelcont.verify.report",
    "BranchInputError": "peelcont.verify.adapter",
    "ModelAdapter": "peelcont.verify.adapter",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        import importlib
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'peelcont.verify' has no attribute {name!r}")
