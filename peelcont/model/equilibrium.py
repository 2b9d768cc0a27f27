"""The initial equilibrium at λ = 0 (theory §8): Newton from the reference configuration.

The reference axis sits at the thick-film gap r_eq; with a finite height the upper face
pulls slightly, so the adhered strip settles at the root of T(r1) − T(r1 + h) = 0, a
little closer to the substrate (docs/theory.md §6). The banded tangent at λ = 0 is positive
definite (a stable, flat strip), so each Newton step is one banded Cholesky solve.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import cho_solve_banded, cholesky_banded, LinAlgError

from peelcont.errors import PeelcontError

log = logging.getLogger(__name__)


class EquilibriumError(PeelcontError):
    """The initial equilibrium could not be found."""


@dataclass(frozen=True)
class InitialEquilibrium:
    """Result of :func:`solve_initial`.

    Attributes
    ----------
    q : ndarray
        Free DOFs at λ = 0.
    iterations : int
        Newton iterations.
    residual_norm : float
        ‖R‖∞ at the solution [N/m].
    gap : float
        Settled gap of the bottom face at the middle of the adhesive part [nm].
    gap_left : float
        Settled gap at the free left end [nm].
    """

    q: np.ndarray = field(repr=False)
    iterations: int
    residual_norm: float
    gap: float
    gap_left: float


def solve_initial(problem, max_iterations: int = 50, tol: float = 1e-13) -> InitialEquilibrium:
    q = np.zeros(problem.size)
    scale = None
    for it in range(1, max_iterations + 1):
        lin = problem.linearize(q, 0.0)
        if not lin.admissible:
            raise EquilibriumError("initial Newton left the admissible domain (penetration)")
        R, ab = lin.residual, lin.tangent
        if scale is None:
            scale = max(float(np.abs(ab[0]).max()), 1e-300)
        try:
            dq = -cho_solve_banded((cholesky_banded(ab, lower=True), True), R)
        except LinAlgError:
            raise EquilibriumError(
                "the tangent at λ = 0 is not positive definite: the flat strip is not "
                "a stable equilibrium of this scene") from None
        # halve until admissible (never step into penetration)
        t = 1.0
        while not problem.admissible(q + t * dq, 0.0) and t > 1e-6:
            t *= 0.5
        q = q + t * dq
        if np.abs(t * dq).max() <= tol * problem.h and t == 1.0:
            break
    else:
        raise EquilibriumError(f"initial Newton did not converge in {max_iterations} iterations")
    R = problem.residual(q, 0.0)
    gaps = problem.lower_face_gaps(q, 0.0)
    n_adh = problem.mesh.n_adhesive_elements
    res = InitialEquilibrium(q, it, float(np.abs(R).max()), float(gaps[n_adh // 2]),
                             float(gaps[0]))
    log.info("initial equilibrium: %d iterations, |R| = %.2e, gap %.6f nm",
             it, res.residual_norm, res.gap)
    return res


def newton_at(problem, lam: float, q_start, max_iterations: int = 30, tol: float = 1e-12):
    """Plain Newton on R(q, λ) = 0 at fixed λ from ``q_start`` (a fixed-λ reference solve).

    Returns ``(q, converged, iterations)``. Steps are halved while they leave the
    admissible domain. No continuation: this is the straightforward displacement-
    controlled solve that the engine is checked against on the stable branch.
    """
    from scipy.linalg import solve_banded

    q = np.array(q_start, dtype=float)
    kd = problem.bandwidth
    for it in range(1, max_iterations + 1):
        lin = problem.linearize(q, lam)
        R, ab = lin.residual, lin.tangent
        full = np.zeros((2 * kd + 1, ab.shape[1]))
        full[kd:] = ab
        for d in range(1, kd + 1):
            full[kd - d, d:] = ab[d, :-d]
        dq = -solve_banded((kd, kd), full, R)
        t = 1.0
        while not problem.admissible(q + t * dq, lam) and t > 1e-8:
            t *= 0.5
        q = q + t * dq
        if t == 1.0 and np.abs(dq).max() <= tol * problem.h:
            return q, True, it
    return q, False, max_iterations
