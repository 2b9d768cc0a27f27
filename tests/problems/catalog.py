"""The exact problems, by name, for parametrized tests."""

from tests.problems.adhesive_spring import AdhesiveSpring
from tests.problems.domain import Barrier, FoldStart
from tests.problems.hard_cases import CloseFoldCubic, Scaled, SineLoad
from tests.problems.multi_fold import Embedded, MultiFold
from tests.problems.pitchfork import Pitchfork
from tests.problems.snap_through import SnapThrough1D
from tests.problems.von_mises import SteepVonMisesLoad, VonMisesLoad, VonMisesSpring

#: Problems with special points to locate (name -> factory).
WITH_EVENTS = {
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

#: The hard cases of tests/problems/test_hard_cases.py (their fixtures checked here).
HARD = {"close-fold-cubic": CloseFoldCubic, "sine-load": lambda: SineLoad(1.01),
        "sine-load-scaled": lambda: Scaled(SineLoad(1.5), 1e-3, 1e2)}

ALL = {**WITH_EVENTS, **EDGE, **HARD}
