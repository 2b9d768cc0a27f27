"""The lowest eigenvalues the engine reports along a gecko branch — warm-started from
the previous point's eigenvectors — are those of the tangent at each state
(docs/theory.md §8), checked against LAPACK's dense-band eigensolver, on the stable part,
past the snap-off (K indefinite) and at the located near-singular points."""

import numpy as np
import scipy.linalg

from tests.branches.common import traced


def _lapack_lowest(problem, q, lam, k):
    ab = problem.linearize(q, lam).tangent
    vals = scipy.linalg.eig_banded(ab, lower=True, eigvals_only=True, select="i",
                                   select_range=(0, k - 1))
    return vals, float(np.abs(ab).sum(axis=0).max())


def test_reported_eigenvalues_are_the_tangents_along_the_branch():
    problem, branch = traced(("mesh.elements=60", "continuation.lambda_max=120.0",
                              'continuation.stop="lambda_max"'), eigenvalues=3)
    assert branch.success
    inertia = np.asarray(branch.inertia)
    assert inertia.min() == 0 and inertia.max() > 0  # both sides of the snap-off
    checked = 0
    for i, q in zip(branch.state_indices[::7], branch.states[::7]):
        exact, norm = _lapack_lowest(problem, q, branch.lam[i], 3)
        assert np.allclose(branch.lowest_eigenvalues[i], exact, rtol=0, atol=1e-9 * norm), i
        assert int(np.count_nonzero(exact < 0)) == min(3, int(inertia[i]))
        checked += 1
    assert checked > 20


def test_near_singular_points_report_the_tangents_lowest_eigenvalue():
    # a soft strip on a coarse mesh: one eigenvalue dip per element the front crosses,
    # each located (ripples are otherwise counted, docs/mesh.md)
    problem, branch = traced(("mesh.elements=60", "material.E=0.2",
                              "continuation.lambda_max=120.0",
                              "continuation.locate_ripples=true",
                              'continuation.stop="lambda_max"'), eigenvalues=3)
    minima = [sp for sp in branch.special_points if sp.kind == "near-singular"]
    assert len(minima) >= 5
    for sp in minima:
        exact, norm = _lapack_lowest(problem, sp.state, sp.lam, 1)
        assert abs(sp.eigenvalue - exact[0]) <= 1e-9 * norm
