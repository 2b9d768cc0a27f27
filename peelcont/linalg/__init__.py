"""Linear algebra of the continuation engine: banded symmetric K_qq and its bordered systems.

* :mod:`~peelcont.linalg.banded` — the storage (LAPACK lower banded) and small helpers;
* :mod:`~peelcont.linalg.ldlt` — numba LDLᵀ without pivoting, inertia by Sylvester;
* :mod:`~peelcont.linalg.factorization` — one factorization for solves, inertia and
  det sign, with banded LU as the fallback on breakdown;
* :mod:`~peelcont.linalg.bordered` — block elimination and its deflated variants that
  stay accurate at an exact fold;
* :mod:`~peelcont.linalg.eigen` — lowest eigenpairs, only when asked: block inverse
  iteration from a warm start (:mod:`~peelcont.linalg.subspace`, with its pieces
  :mod:`~peelcont.linalg.start_vectors`, :mod:`~peelcont.linalg.orthonormal`,
  :mod:`~peelcont.linalg.shifted_ldlt`, :mod:`~peelcont.linalg.shifts`,
  :mod:`~peelcont.linalg.block_solve`, :mod:`~peelcont.linalg.block_product`,
  :mod:`~peelcont.linalg.rayleigh_ritz`, :mod:`~peelcont.linalg.small_eigen`),
  shift-invert Lanczos (:mod:`~peelcont.linalg.lanczos`), LAPACK; each iterative result
  certified by an inertia count (:mod:`~peelcont.linalg.certify`).

Nothing here knows about continuation or beams.
"""

from peelcont.linalg.banded import (banded_matvec, banded_norm_inf, banded_to_dense,
                                    dense_to_banded)
from peelcont.linalg.bordered import DEFLATION_THRESHOLD, BorderedSolution, solve_bordered
from peelcont.linalg.eigen import (count_negative_eigenvalues, eigenvalue, eigenvalue_range,
                                   lowest_eigenvalues)
from peelcont.linalg.eigensolver import EigenCounts, EigenSolver
from peelcont.linalg.factorization import (GROWTH_LIMIT, BandedLUFactorization,
                                           LDLTFactorization, factor_symmetric_banded)

__all__ = [
    "BandedLUFactorization", "BorderedSolution", "DEFLATION_THRESHOLD", "EigenCounts",
    "EigenSolver", "GROWTH_LIMIT", "LDLTFactorization", "banded_matvec", "banded_norm_inf", "banded_to_dense",
    "count_negative_eigenvalues", "dense_to_banded", "eigenvalue", "eigenvalue_range",
    "factor_symmetric_banded", "lowest_eigenvalues", "solve_bordered",
]
