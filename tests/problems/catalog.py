"""The exact problems, by name, for parametrized tests."""

from tests.problems.adhesive_spring import AdhesiveSpring
from tests.problems.domain import Barrier, FoldStart
from tests.problems.multi_fold import Embedded, MultiFold
from tests.problems.pitchfork import Pitchfork
from tests.problems.snap_through import SnapThrough1D
from tests.problems.von_mises import SteepVonMisesLoad, VonMisesLoad, VonMisesSpring

#: Problems with special points to locate (name -> factory).
SPECIAL = {
    "snap-through-1dof": SnapThrough1D,
    "von-mises-load": VonMisesLoad,
    "von-mises-spring": VonMisesSpring,
    "von-mises-steep-pitchfork": SteepVonMisesLoad,
    "pitchfork": Pitchfork,
    "multi-fold": MultiFold,
    "multi-fold-embedded": lambda: Embedded(MultiFold()),
    "near-singular": lambda: MultiFold(alpha=0.9),
    "adhesive-spring": AdhesiveSpring,
}

#: Problems at the edge of the domain.
EDGE = {"barrier": Barrier, "fold-start": FoldStart}

ALL = {**SPECIAL, **EDGE}
