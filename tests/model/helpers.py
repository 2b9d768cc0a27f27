"""Scenes and deformed states for the model tests."""

from __future__ import annotations

import dataclasses

import numpy as np

from peelcont.model import PeelingProblem
from peelcont.scene import load_scene


def scene(control="displacement", elements=40, **sections):
    """The gecko scene with a coarse mesh, a control, and section overrides
    ``section={"key": value}``."""
    sc = load_scene("gecko", [f"mesh.elements={elements}", f'loading.control="{control}"'])
    for name, values in sections.items():
        sc = dataclasses.replace(sc, **{name: dataclasses.replace(getattr(sc, name), **values)})
    return sc


def problem(control="displacement", elements=40, **sections):
    return PeelingProblem(scene(control, elements, **sections))


def deformed_state(p, rng, amplitude=1.0):
    """A smooth admissible state: lifted towards the right end, rotated, stretched."""
    X = p.mesh.X
    L = X[-1]
    s = X / L
    uy = amplitude * (0.05 + 3.0 * s**3 + 0.02 * rng.standard_normal(X.size) ** 2)
    th = amplitude * (0.6 * s**2 + 0.05 * rng.standard_normal(X.size))
    ux = amplitude * 0.01 * rng.standard_normal(X.size)
    u = np.column_stack([ux, uy, th]).ravel()
    lam = float(u[p.control.driven]) if p.control.driven >= 0 else 0.7 * amplitude
    q = u[p.free_dofs]
    return q, lam


def dense(ab):
    """Dense symmetric matrix from lower banded storage (tests only)."""
    kd, n = ab.shape[0] - 1, ab.shape[1]
    K = np.zeros((n, n))
    for d in range(kd + 1):
        idx = np.arange(n - d)
        K[idx + d, idx] = ab[d, : n - d]
        K[idx, idx + d] = ab[d, : n - d]
    return K
