"""The discretised peeling problem (theory §3–§5, §8): mesh, kernels, assembly, controls."""

from peelcont.model.branch import PeelingBranch
from peelcont.model.equilibrium import EquilibriumError, InitialEquilibrium, newton_at, solve_initial
from peelcont.model.mesh import BANDWIDTH, Mesh
from peelcont.model.problem import PeelingProblem

__all__ = ["BANDWIDTH", "EquilibriumError", "InitialEquilibrium", "Mesh", "PeelingBranch",
           "PeelingProblem",
           "newton_at", "solve_initial"]
