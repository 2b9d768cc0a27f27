"""Checkpoint and resume: a resumed run gives the same branch, bit for bit."""

import numpy as np
import pytest

from peelcont.continuation import (CheckpointError, Stepper,
                                   continuation)
from tests.continuation.options_exact import exact_options
from tests.problems.adhesive_spring import AdhesiveSpring
from tests.problems.multi_fold import Embedded, MultiFold

ARRAYS = ("lam", "reaction", "arc_length", "tangent_lambda", "reaction_rate", "inertia",
          "det_sign", "newton_iterations", "step", "work", "lowest_eigenvalues",
          "state_indices", "states")


def assert_identical(a, b):
    for name in ARRAYS:
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape and x.tobytes() == y.tobytes(), name
    assert a.energies.keys() == b.energies.keys()
    for k in a.energies:
        assert a.energies[k].tobytes() == b.energies[k].tobytes()
    assert a.values.keys() == b.values.keys()
    for k in a.values:
        assert a.values[k].tobytes() == b.values[k].tobytes()
    assert len(a.special_points) == len(b.special_points)
    for s, t in zip(a.special_points, b.special_points):
        assert s.summary() == t.summary()
        assert s.state.tobytes() == t.state.tobytes()
    assert a.counters == b.counters
    for k in ("status", "stop_reason", "peeling_work", "peeling_work_energy"):
        assert getattr(a, k) == getattr(b, k) or (np.isnan(getattr(a, k)) and
                                                   np.isnan(getattr(b, k)))


@pytest.mark.parametrize("make,stop_after", [
    (lambda: Embedded(MultiFold()), 17),
    (AdhesiveSpring, 23),
], ids=["embedded-multi-fold", "adhesive-spring"])
def test_resume_is_bit_identical(tmp_path, make, stop_after):
    ck = tmp_path / "run.ck.npz"
    opts = exact_options(lambda_max=13.0, n_eigenvalues=2, state_stride=3,
                               checkpoint_every=5, checkpoint_path=str(ck))
    reference = continuation(make(), opts)
    # a run that stops (is killed) after some steps, leaving its last checkpoint behind
    st = Stepper(make(), opts)
    for _ in range(stop_after):
        st.step()
    del st
    resumed = continuation(make(), opts, resume=ck)
    assert_identical(reference, resumed)
    assert resumed.wall_time > 0


def test_resume_after_interrupt_and_after_max_steps(tmp_path):
    ck = tmp_path / "ck.npz"
    opts = exact_options(lambda_max=13.0, checkpoint_every=1000, checkpoint_path=str(ck))
    reference = continuation(MultiFold(), opts)
    short = continuation(MultiFold(), opts.with_changes(max_steps=20))
    assert short.stop_reason == "max_steps"
    # max_steps is path-neutral: raise it and go on
    resumed = continuation(MultiFold(), opts, resume=ck)
    assert_identical(reference, resumed)
    st = Stepper.resume(MultiFold(), ck)
    assert st.status == "finished"  # nothing left to do


def test_resume_rejects_other_options_and_problems(tmp_path):
    ck = tmp_path / "ck.npz"
    opts = exact_options(max_steps=3, checkpoint_every=1, checkpoint_path=str(ck))
    continuation(MultiFold(), opts)
    with pytest.raises(CheckpointError, match="max_step"):
        Stepper.resume(MultiFold(), ck, opts.with_changes(max_step=1.0))
    with pytest.raises(CheckpointError, match="problem"):
        Stepper.resume(Embedded(MultiFold()), ck)
    (tmp_path / "junk.npz").write_bytes(b"not a checkpoint")
    with pytest.raises(Exception):
        Stepper.resume(MultiFold(), tmp_path / "junk.npz")


def test_checkpoint_leaves_no_temporary_files(tmp_path):
    ck = tmp_path / "ck.npz"
    continuation(MultiFold(), exact_options(max_steps=10, checkpoint_every=2,
                                                  checkpoint_path=str(ck)))
    assert [p.name for p in tmp_path.iterdir()] == ["ck.npz"]
