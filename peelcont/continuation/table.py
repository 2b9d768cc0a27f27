"""A branch's accepted points as one table: a pandas DataFrame, or a numpy record array.

One row per accepted point, the columns of the branch's CSV file (``Branch.csv_text``) in
its order: ``index``, the per-point arrays (:data:`~peelcont.continuation.branch.
POINT_ARRAYS`), ``energy_NAME`` per energy and ``eigenvalue_J`` per reported
eigenvalue. pandas is optional: where it is not installed the same columns come as a
:class:`numpy.recarray` (``table.lam``, ``table["reaction"]``), so code that only reads
columns works with either.
"""

from __future__ import annotations

import importlib

import numpy as np

#: Columns kept as integers (the rest are floats, ``stable`` a boolean).
_INTEGER = ("inertia", "newton_iterations", "det_sign")


def branch_columns(branch) -> dict:
    """Column name → (N,) array, in the CSV's order."""
    from peelcont.continuation.branch import POINT_ARRAYS

    columns = {"index": np.arange(len(branch))}
    for name in POINT_ARRAYS:
        value = np.asarray(getattr(branch, name))
        if name == "stable":
            value = value.astype(bool)
        elif name in _INTEGER:
            value = value.astype(np.int64)
        else:
            value = value.astype(float)
        columns[name] = value
    for name, values in branch.energies.items():
        columns[f"energy_{name}"] = np.asarray(values, dtype=float)
    eig = np.asarray(branch.lowest_eigenvalues, dtype=float)
    for j in range(eig.shape[1] if eig.ndim == 2 else 0):
        columns[f"eigenvalue_{j}"] = eig[:, j]
    return columns


def _pandas():
    """The pandas module, or None where it is not installed."""
    try:
        return importlib.import_module("pandas")
    except ImportError:
        return None


def branch_table(branch):
    """The branch's points as a ``pandas.DataFrame`` (indexed by ``index``) if pandas is
    installed, else as a ``numpy.recarray`` with the same columns (``index`` included)."""
    columns = branch_columns(branch)
    pd = _pandas()
    if pd is not None:
        return pd.DataFrame(columns).set_index("index")
    return np.rec.fromarrays(list(columns.values()), names=list(columns))
