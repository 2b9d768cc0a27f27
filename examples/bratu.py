"""Bratu's problem u'' + λ exp(u) = 0 on (0, 1), u(0) = u(1) = 0, through its fold.

A user's own system continued with peelcont: finite differences on N = 200 interior nodes,
written as R = −(u'' + λ eᵘ) so that K = ∂R/∂u is positive definite on the stable
(lower) branch. Run ``python examples/bratu.py``; docs/protocol.md explains each line.
"""
import numpy as np

from peelcont.continuation import ContinuationProblem, Linearization, continuation


class Bratu(ContinuationProblem):
    bandwidth = 1  # tridiagonal

    def __init__(self, n=200):
        self.size, self.h2 = n, 1.0 / (n + 1) ** 2

    def initial_state(self):
        return np.zeros(self.size), 0.0  # u = 0 solves it at λ = 0

    def linearize(self, u, lam):
        e = np.exp(u)
        neighbours = np.r_[0.0, u[:-1]] + np.r_[u[1:], 0.0]
        tangent = np.empty((2, self.size))  # LAPACK lower banded: diagonal, subdiagonal
        tangent[0], tangent[1] = 2.0 / self.h2 - lam * e, -1.0 / self.h2
        return Linearization(bool(np.all(np.isfinite(e))), (2.0 * u - neighbours) / self.h2
                             - lam * e, tangent, -e)


def upper_branch_reached(point):  # a user's stop: max u = 4, past the fold
    return point.q.max() - 4.0


upper_branch_reached.terminal = True

if __name__ == "__main__":
    branch = continuation(Bratu(), events=[upper_branch_reached])
    fold = branch.special("fold")[0]
    print(f"fold ({fold.status}) at lambda = {fold.lam:.10f}, max u = {fold.state.max():.6f}")
