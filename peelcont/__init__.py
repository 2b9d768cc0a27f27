"""peelcont: arc-length continuation and stability of thin films peeled by van der Waals adhesion.

Units throughout (docs/theory.md §2): nm, GPa, N/m (force per width), nN (moment per width),
nJ/m (energy per width), J/m² (energy per area), GPa·nm³ (Hamaker constant).

>>> import peelcont
>>> branch = peelcont.trace("gecko", {"material.E": 20})     # doctest: +SKIP
>>> branch.to_dataframe()                                    # doctest: +SKIP

Importing the package compiles nothing and imports neither numpy nor the engine: the
names below are imported on first use (numba kernels compile on first call).
"""

__version__ = "0.1.0"

#: Public name → the module that defines it, imported when the name is first used.
_LAZY = {
    "trace": "peelcont.api",
    "trace_scene": "peelcont.api",
    "load_scene": "peelcont.scene",
    "Scene": "peelcont.scene",
    "Branch": "peelcont.continuation",
    "ContinuationOptions": "peelcont.continuation",
}

__all__ = ["__version__", *_LAZY]


def __getattr__(name):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'peelcont' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__():
    return sorted({*globals(), *_LAZY})
