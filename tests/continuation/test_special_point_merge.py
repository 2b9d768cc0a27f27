"""The committed special points stay sorted along the branch, merged, not re-sorted."""

import math
import random

import numpy as np

from peelcont.continuation import continuation
from tests.continuation.options_exact import exact_options
from peelcont.continuation.special_points import SpecialPoint
from peelcont.continuation.stepper import _merged
from tests.problems.multi_fold import MultiFold


def _sp(kind, s, order=math.nan, tag=0):
    return SpecialPoint(kind=kind, status="located", index=0, lam=s, reaction=0.0,
                        arc_length=s, precision=0.0, test_value=0.0, inertia=0,
                        eigenvalue=math.nan, energies={}, state=np.zeros(1), order=order,
                        iterations=tag)


def test_merge_is_the_stable_sort():
    rng = random.Random(3)
    for _ in range(200):
        # few distinct arc lengths: many ties, and snap-off points sorted after a partner
        old = sorted((_sp(rng.choice(["fold", "snap-off", "reaction-max"]),
                          float(rng.randint(0, 6)), tag=i) for i in range(rng.randint(0, 12))),
                     key=lambda s: s.sort_key)
        new = [_sp(rng.choice(["fold", "snap-off"]), float(rng.randint(0, 6)), tag=100 + i)
               for i in range(rng.randint(0, 4))]
        before = list(old)
        got = _merged(old, new)
        assert got == sorted(old + new, key=lambda s: s.sort_key)  # identity, in order
        assert old == before  # the committed list is not modified (the commit can undo)
        if new:
            assert got is not old


def test_branch_special_points_are_in_branch_order():
    b = continuation(MultiFold(lambda_max=13.0), exact_options(lambda_max=13.0,
                                                                    max_step=0.2))
    keys = [sp.sort_key for sp in b.special_points]
    assert len(keys) >= 9 and keys == sorted(keys)
    s = [sp.order if math.isfinite(sp.order) else sp.arc_length for sp in b.special_points]
    assert np.all(np.diff(s) >= 0)
