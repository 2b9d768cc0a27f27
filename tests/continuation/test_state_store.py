"""The history's store of states: one copy of them, whatever the order they came in."""

import numpy as np
import pytest

from peelcont.continuation.state import History


def _filled(n_points, n, skip=()):
    h = History()
    for i in range(n_points):
        if i not in skip:
            h.keep_state(i, np.full(n, float(i)))
    return h


def test_consecutive_states_are_handed_over_without_a_copy():
    h = _filled(50, 7)
    idx, states = h.take_states(7)
    assert idx.tolist() == list(range(50))
    assert np.array_equal(states[:, 0], np.arange(50.0))
    assert not states.flags.writeable
    assert all(np.shares_memory(states, h.states[i]) for i in idx)
    with pytest.raises(ValueError):
        states[0, 0] = 1.0
    # a state kept again for the same point is not stored twice
    h.keep_state(3, np.zeros(7))
    assert h.states[3][0] == 3.0


def test_after_a_truncation_the_states_are_copied_once_and_shared():
    h = _filled(20, 5)
    h.truncate(12)
    for i in range(12, 16):  # re-accepted points after an undo: other rows of the chunk
        h.keep_state(i, np.full(5, 100.0 + i))
    h.keep_state(16, np.full(5, 0.5))
    idx, states = h.take_states(5)
    assert idx.tolist() == list(range(17))
    want = np.r_[np.arange(12.0), 100.0 + np.arange(12, 16), 0.5]
    assert np.array_equal(states[:, 0], want)
    # the history now keeps views of the returned array: no second copy remains
    assert all(np.shares_memory(states, h.states[i]) for i in idx)
    # and goes on storing new states, which the next hand-over includes
    h.keep_state(17, np.full(5, 17.0))
    idx2, states2 = h.take_states(5)
    assert idx2.tolist() == list(range(18)) and states2[-1, 0] == 17.0
    assert np.array_equal(states2[:17], states)


def test_states_loaded_from_elsewhere_and_strided_ones():
    h = History()
    h.states = {0: np.ones(3), 4: np.full(3, 2.0)}  # as a checkpoint restores them
    idx, states = h.take_states(3)
    assert idx.tolist() == [0, 4] and np.array_equal(states[:, 0], [1.0, 2.0])
    h = _filled(10, 4, skip=(1, 2, 5))  # a state stride keeps only some points
    idx, states = h.take_states(4)
    assert idx.tolist() == [0, 3, 4, 6, 7, 8, 9]
    assert np.array_equal(states[:, 0], idx.astype(float))
    empty = History().take_states(4)
    assert empty[0].size == 0 and empty[1].shape == (0, 4)


def test_states_stored_out_of_order_come_back_in_index_order():
    h = History()
    for i in (5, 3, 8):  # consecutive rows of one chunk, but not in the order of i
        h.keep_state(i, np.full(4, float(i)))
    idx, states = h.take_states(4)
    assert idx.tolist() == [3, 5, 8]
    assert np.array_equal(states[:, 0], [3.0, 5.0, 8.0])


def test_a_chunk_is_its_own_mapping_and_holds_what_is_written():
    from peelcont.continuation.state import HUGE_PAGE, _state_chunk

    c = _state_chunk(10, 6)
    assert c.shape == (10, 6) and c.dtype == float and c.flags.c_contiguous
    assert c[4].base is c  # (take_states slices the chunk through a row's base)
    if not isinstance(c.base, np.ndarray):  # a mapping of its own: huge-page aligned
        assert c.ctypes.data % HUGE_PAGE == 0
    c[:] = np.arange(60.0).reshape(10, 6)
    assert c[9, 5] == 59.0
