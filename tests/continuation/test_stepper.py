"""The stepper's state machine, stop conditions, guards, events and interruption."""

import math

import numpy as np
import pytest

from peelcont.continuation import Stepper, continuation
from tests.continuation.options_exact import exact_options
from tests.problems.adhesive_spring import AdhesiveSpring
from tests.problems.domain import Barrier, FoldStart
from tests.problems.multi_fold import MultiFold
from tests.problems.pitchfork import Pitchfork
from tests.problems.snap_through import SnapThrough1D


def test_step_iteration_status_and_counters():
    p = MultiFold(lambda_max=3.0)
    st = Stepper(p, exact_options(lambda_max=3.0))
    assert st.status == "running" and st.n_points == 1
    pts = list(st)
    assert st.status == "finished" and st.stop_reason == "lambda_max"
    assert len(pts) == st.n_points - 1
    assert pts[-1].lam == pytest.approx(3.0, abs=1e-12)  # ends exactly at the bound
    c = st.counters
    assert c.steps == len(pts) and c.newton_iterations > 0
    assert c.factorizations >= c.newton_iterations + c.steps
    with pytest.raises(RuntimeError):
        st.step()
    b = st.result()
    assert b.success and b.counters.steps == c.steps and b.wall_time > 0


def test_progress_callback_sees_every_point():
    seen = []
    b = continuation(MultiFold(lambda_max=5.0), exact_options(lambda_max=5.0),
                     progress=seen.append)
    assert [s.index for s in seen] == list(range(1, len(b)))
    assert any("snap-off" in s.special_points for s in seen)
    assert seen[-1].status == "finished"


def test_stop_after_snap_off():
    p = AdhesiveSpring()
    b = continuation(p, exact_options(stop="snap-off"))
    assert b.stop_reason == "snap-off" and b.success
    assert b.snap_off is not None and b.snap_off.index == len(b) - 2
    assert b.lam[-1] < p.expected[2].lam + 2  # stopped right after it


def test_terminal_ends_branch_unless_stop_lambda_max():
    p = AdhesiveSpring()
    b = continuation(p, exact_options())
    assert b.stop_reason == "detached" and b.state(len(b) - 1)[0] > 5
    b2 = continuation(AdhesiveSpring(), exact_options(stop="lambda_max", lambda_max=8.0))
    # located to location_tolerance (1e-10 in arc length, |dλ/ds| <= 1)
    assert b2.stop_reason == "lambda_max" and b2.lam[-1] == pytest.approx(8.0, abs=1e-10)


def test_max_steps():
    b = continuation(MultiFold(), exact_options(max_steps=5))
    assert b.stop_reason == "max_steps" and len(b) == 6


def test_lambda_cap_is_strict():
    b = continuation(MultiFold(lambda_max=6.0), exact_options(lambda_max=6.0,
                                                                    max_lambda_step=0.1))
    assert np.abs(np.diff(b.lam)).max() <= 0.1 * (1 + 1e-12)
    assert b.counters.rejected_steps <= len(b) // 10


def test_failure_is_reported_not_raised():
    # Newton allowed one iteration with a tiny tolerance cannot converge
    b = continuation(MultiFold(), exact_options(max_iterations=1, target_iterations=1,
                                                      tolerance=1e-15, max_retries=3))
    assert b.status == "failed" and not b.success
    assert "retries" in b.message or "min_step" in b.message
    assert len(b) >= 1


def test_domain_is_never_left():
    p = Barrier()
    b = continuation(p, exact_options(lambda_max=50.0, max_step=5.0, initial_step=2.0))
    assert b.success and b.lam[-1] == pytest.approx(50.0)
    assert b.state(len(b) - 1)[0] == pytest.approx(50 / 51, rel=1e-12)
    assert b.counters.rejected_steps > 0  # predictors past q = 1 were cut


def test_start_exactly_at_a_fold():
    p = FoldStart()
    opts = exact_options(lambda_max=4.0, n_eigenvalues=1)
    b = continuation(p, opts)
    assert b.success
    q = b.states[:, 0]
    assert np.all(q >= 0) and q[-1] == pytest.approx(2.0, rel=1e-10)
    # the path error is the residual |λ − q²|, accepted at tolerance · force scale (1 here)
    assert max(p.path_error(b.state(i), b.lam[i]) for i in b.state_indices) <= opts.tolerance
    assert b.tangent_lambda[0] == pytest.approx(0.0, abs=1e-15)
    assert not b.special("fold")  # a start at a fold is not a fold crossing


@pytest.mark.parametrize("direction", [1, -1])
def test_a_start_at_a_fold_is_reported_alike_in_both_directions(direction):
    """dλ/ds at the start is rounding (±1e-15); its sign must not decide whether the
    first step holds a fold: in both directions it is exactly 0 and no fold is
    reported, the branch leaving along q > 0 or q < 0 (λ = q² grows either way)."""
    p = FoldStart()
    b = continuation(p, exact_options(lambda_max=4.0, n_eigenvalues=1,
                                      initial_direction=direction))
    assert b.status == "finished" and b.stop_reason == "lambda_max"
    assert b.tangent_lambda[0] == 0.0
    assert not b.special("fold")
    assert np.sign(b.states[-1, 0]) == direction
    assert abs(b.states[-1, 0]) == pytest.approx(2.0, rel=1e-10)


def test_a_start_at_a_branch_point_says_so_in_one_line():
    """The pitchfork's primary branch started exactly at its branch point (q₂ = 1,
    λ = (1 + c)/c): the branch fails at once with a one-line message that names it."""
    class AtBranchPoint(Pitchfork):
        q0 = np.array([0.0, 1.0])
        lam0 = 2.0

    b = continuation(AtBranchPoint(), exact_options())
    assert b.status == "failed" and len(b) == 0
    assert "branch point" in b.message and "\n" not in b.message
    assert "peelcont.codim2.switch_branch" in b.message


def test_a_failure_message_always_names_its_reason():
    """A step control that asks for less than min_step on the first try (here: the
    initial step below min_step after the Δλ cap) says what made the step short."""
    p = MultiFold()
    b = continuation(p, exact_options(max_lambda_step=1e-12, min_step=1e-10))
    assert b.status == "failed"
    assert "last rejection: )" not in b.message and "()" not in b.message
    assert "max_lambda_step caps the step" in b.message


def test_initial_direction():
    p = MultiFold(lambda_max=13.0)
    b = continuation(p, exact_options(initial_direction=-1, lambda_min=-6.0))
    assert b.stop_reason == "lambda_min" and b.lam[-1] == pytest.approx(-6.0, abs=1e-12)
    assert b.special("fold") and b.snap_off.lam == pytest.approx(-p.snap_off.lam, abs=1e-9)


def test_unstable_start_has_no_snap_off():
    # past its branch point the pitchfork's primary branch is unstable
    class Late(Pitchfork):
        lam0 = 3.0
        q0 = np.array([0.0, 1.5])
    b = continuation(Late(), exact_options(lambda_max=4.0))
    assert b.snap_off is None and b.inertia[0] == 1
    assert math.isnan(b.peeling_work) and "unstable" in b.peeling_work_until


def test_user_events_are_located():
    def half(point):
        return point.lam - 0.5
    half.kind = "lambda-half"

    def stop_at_q(point):
        return point.q[0] - 2.2
    stop_at_q.terminal = True
    stop_at_q.kind = "q=2.2"
    b = continuation(SnapThrough1D(), exact_options(lambda_max=1.0),
                     events=[half, stop_at_q])
    # λ = 0.5 is above the first fold (0.385): it is crossed once, after the second fold
    halves = b.special("lambda-half")
    # located to location_tolerance (1e-10 in arc length, |dλ/ds| <= 1)
    assert len(halves) == 1 and halves[0].lam == pytest.approx(0.5, abs=1e-10)
    assert b.stop_reason == "q=2.2" and b.states[-1][0] == pytest.approx(2.2, abs=1e-10)


def test_keyboard_interrupt_returns_partial_branch(tmp_path):
    class Impatient(MultiFold):
        calls = 0

        def linearize(self, q, lam):
            Impatient.calls += 1
            if Impatient.calls == 60:
                raise KeyboardInterrupt
            return super().linearize(q, lam)
    ck = tmp_path / "ck.npz"
    b = continuation(Impatient(), exact_options(checkpoint_every=1000,
                                                      checkpoint_path=str(ck)))
    assert b.status == "interrupted" and not b.success and len(b) > 2
    assert ck.exists()  # the state at interruption was checkpointed
    assert np.all(np.isfinite(b.lam))


def test_interrupt_inside_the_commit_leaves_no_half_committed_point(monkeypatch):
    from peelcont.continuation import state as state_module

    stepper = Stepper(MultiFold(), exact_options())
    for _ in range(5):
        stepper.step()
    st = stepper.state
    before = (len(st.history), st.history.lam[:], st.recent[-1], st.next_step,
              st.counters.steps)
    real_append = state_module.History.append

    def append_then_interrupt(self, *args, **kwargs):
        real_append(self, *args, **kwargs)  # the point is half in ...
        raise KeyboardInterrupt              # ... when Ctrl-C arrives

    monkeypatch.setattr(state_module.History, "append", append_then_interrupt)
    with pytest.raises(KeyboardInterrupt):
        stepper.step()
    monkeypatch.undo()
    h = st.history
    assert (len(h), h.lam, st.recent[-1], st.next_step, st.counters.steps) == before
    assert all(len(getattr(h, k)) == len(h) for k in h.SCALARS + h.INTS + ("eigenvalues",))
    assert all(len(v) == len(h) for v in h.energies.values())
    assert max(h.states) < len(h)
    stepper.step()  # and it goes on from there
    assert len(st.history) == before[0] + 1


def test_invalid_initial_state_gives_failed_branch():
    class Bad(MultiFold):
        q0 = np.array([0.3])  # not an equilibrium at λ = 0, but Newton can fix it
    b = continuation(Bad(), exact_options(max_steps=3))
    assert b.success and abs(b.reaction[0]) < 1e-10

    class Outside(Barrier):
        q0 = np.array([2.0])
    b = continuation(Outside(), exact_options())
    assert b.status == "failed" and "domain" in b.message and len(b) == 0


@pytest.mark.parametrize("direction, bound, reason", [(1, 3.0, "lambda_max"),
                                                       (-1, -2.0, "lambda_min")])
def test_each_lambda_bound_ends_the_branch_with_both_set(direction, bound, reason):
    # both bounds finite: the step inside the window asks neither, the step that
    # crosses one ends exactly on it
    b = continuation(MultiFold(), exact_options(lambda_max=3.0, lambda_min=-2.0,
                                                initial_direction=direction))
    assert b.stop_reason == reason
    assert b.lam[-1] == pytest.approx(bound, abs=1e-12)
    assert np.all((b.lam[:-1] > -2.0) & (b.lam[:-1] < 3.0))
