"""A solved point on the branch with everything the engine learned there.

A :class:`Point` is produced by the algorithm (:mod:`~peelcont.continuation.
pseudo_arclength`) at every accepted step and at every intermediate state visited while
locating a special point. It holds the state (q, λ), the unit tangent (orientation by
continuity), the stability diagnostics of the same factorization, and the scalar
outputs. Points are plain data: :meth:`to_arrays` / :meth:`from_arrays` round-trip them
bit for bit (checkpoints).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np


@dataclass(eq=False)
class Point:
    """An equilibrium point (q, λ) with its tangent and diagnostics.

    Attributes
    ----------
    q : (n,) ndarray
    lam : float
    tq : (n,) ndarray
        q-part of the unit tangent (unit in the scaled arc-length norm).
    tl : float
        dλ/ds, the λ-part of the unit tangent: the fold test function.
    reaction : float
    reaction_rate : float
        d(reaction)/ds along the tangent: the reaction-extremum test function.
    energies : dict of str to float
    inertia : int
        Number of negative eigenvalues of K_qq (negative LDLᵀ pivots).
    det_sign : int
        Sign of det of the bordered matrix [[K, R_λ], [t_prevᵀW², w_λ² t_prev,λ]] with
        the tangent orientation of the branch: the branch-point test function.
    eigenvalues : (k,) ndarray
        Lowest eigenvalues of K_qq (k may be 0).
    eigenvectors : (m, n) ndarray
        Their eigenvectors as rows (empty if none were computed), m ≥ k: the first k
        rows; any further rows are the eigensolver's guard vectors (approximations of
        the next eigenvectors, not converged). All are the start of the next point's
        eigensolver, which is why a checkpoint keeps them.
    newton_iterations : int
        Corrections Newton needed to reach this point.
    step : float
        Arc-length step from the previous point (pseudo-arclength, 0 for the first).
    arc_length : float
        Pseudo-arclength from the start: the sum of the steps.
    factorization : str
        "ldlt" or "lu" (the LU fallback was needed at this point).
    deflated : int
        Pivots deflated in the tangent solve (> 0 next to an exact fold).
    values : dict of str to float
        The problem's named per-point values (``Linearization.values``).
    """

    q: np.ndarray
    lam: float
    tq: np.ndarray
    tl: float
    reaction: float
    reaction_rate: float
    energies: dict
    inertia: int
    det_sign: int
    eigenvalues: np.ndarray = field(default_factory=lambda: np.empty(0))
    eigenvectors: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    newton_iterations: int = 0
    step: float = 0.0
    arc_length: float = 0.0
    factorization: str = "ldlt"
    deflated: int = 0
    values: dict = field(default_factory=dict)

    @classmethod
    def solved(cls, *, q, lam, tq, tl, reaction, reaction_rate, energies, inertia, det_sign,
               eigenvalues, eigenvectors, newton_iterations, step, arc_length,
               factorization, deflated, values) -> "Point":
        """A point with every field given, filled into the instance dict (the engine makes
        one per solved state; the generated ``__init__`` costs twice as much)."""
        p = cls.__new__(cls)
        p.__dict__.update(q=q, lam=lam, tq=tq, tl=tl, reaction=reaction,
                          reaction_rate=reaction_rate, energies=energies, inertia=inertia,
                          det_sign=det_sign, eigenvalues=eigenvalues,
                          eigenvectors=eigenvectors, newton_iterations=newton_iterations,
                          step=step, arc_length=arc_length, factorization=factorization,
                          deflated=deflated, values=values)
        return p

    @property
    def stable(self) -> bool:
        """Stable iff K_qq is positive definite: no negative eigenvalue (theory §8)."""
        return self.inertia == 0

    @property
    def lowest_eigenvalue(self) -> float:
        return float(self.eigenvalues[0]) if self.eigenvalues.size else float("nan")

    _SCALARS = ("lam", "tl", "reaction", "reaction_rate", "step", "arc_length")
    _INTS = ("inertia", "det_sign", "newton_iterations", "deflated")

    def to_arrays(self, prefix: str) -> dict:
        """Flat dict of numpy arrays (exact float64 round trip), keys prefixed."""
        out = {f"{prefix}q": np.asarray(self.q, dtype=float),
               f"{prefix}tq": np.asarray(self.tq, dtype=float),
               f"{prefix}eigenvalues": np.asarray(self.eigenvalues, dtype=float),
               f"{prefix}eigenvectors": np.asarray(self.eigenvectors, dtype=float),
               f"{prefix}scalars": np.array([getattr(self, k) for k in self._SCALARS],
                                            dtype=float),
               f"{prefix}ints": np.array([getattr(self, k) for k in self._INTS],
                                         dtype=np.int64),
               f"{prefix}energy_keys": np.array(json.dumps(list(self.energies))),
               f"{prefix}energy_values": np.array(list(self.energies.values()), dtype=float),
               f"{prefix}factorization": np.array(self.factorization),
               f"{prefix}value_keys": np.array(json.dumps(list(self.values))),
               f"{prefix}value_values": np.array(list(self.values.values()), dtype=float)}
        return out

    @classmethod
    def from_arrays(cls, data, prefix: str) -> "Point":
        scal = data[f"{prefix}scalars"]
        ints = data[f"{prefix}ints"]
        keys = json.loads(str(data[f"{prefix}energy_keys"]))
        vals = data[f"{prefix}energy_values"]
        kw = {k: float(v) for k, v in zip(cls._SCALARS, scal)}
        kw.update({k: int(v) for k, v in zip(cls._INTS, ints)})
        if f"{prefix}value_keys" in data:
            kw["values"] = {k: float(v) for k, v in zip(
                json.loads(str(data[f"{prefix}value_keys"])), data[f"{prefix}value_values"])}
        return cls(q=np.array(data[f"{prefix}q"]), tq=np.array(data[f"{prefix}tq"]),
                   eigenvalues=np.array(data[f"{prefix}eigenvalues"]),
                   eigenvectors=(np.array(data[f"{prefix}eigenvectors"])
                                 if f"{prefix}eigenvectors" in data else np.empty((0, 0))),
                   energies={k: float(v) for k, v in zip(keys, vals)},
                   factorization=str(data[f"{prefix}factorization"]), **kw)
