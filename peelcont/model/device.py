r"""A compliant loading device: the strip's end pulled through a linear spring.

A device (a seta, a cantilever, a testing machine) of stiffness k per unit width sits in
series between the controlled displacement λ and the strip's end, whose vertical
displacement w = u_y(L) is now free. The total energy is

.. math::

    \Pi_k(q, w; \lambda) = \Pi(q, w) + \tfrac12 k (\lambda - w)^2,

so its equilibria are the displacement-controlled ones, (q, w) with P(q, w) = ∂Π/∂w
equal to the spring force k(λ − w): the same states, reached at the device
displacement λ = w + P/k. Their stability differs: the tangent of Π_k is K with k added
to the w-diagonal, and the strip loses stability where λ(s) = w(s) + P(s)/k has a fold
along the branch, i.e. where dP/dw = −k on the displacement branch (the Schur
complement S = K_ww − K_wq K_qq⁻¹ K_qw is dP/dw along it).

Two ways to the snap points, which must agree:

* :class:`SpringProblem`, the continuation problem with the spring in it (unknowns
  (q, w), parameter λ; the reaction is the spring force) — the engine finds its
  snap-off fold like any other;
* :func:`spring_snap_off`, post-processing of a traced displacement branch for any k:
  the first root of S(w) + k on its stable part, located by Brent's method on w, each
  evaluation a Newton solve at fixed w from the nearest branch state and one bordered
  solve for S.

k → ∞ is displacement control (the snap at the fold of u); k → 0 is force control (the
snap at the force maximum, S = 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import SimpleNamespace

import numpy as np

from peelcont.continuation.events import StopCondition, UserEvent
from peelcont.continuation.problem import ContinuationProblem, Linearization
from peelcont.model.boundary import Control
from peelcont.model.branch import PeelingBranch
from peelcont.model.mesh import BANDWIDTH


def displacement_scene(scene):
    """The same scene under rigid displacement control."""
    from peelcont.scene import load_scene

    return load_scene(scene, {"loading.control": "displacement"})


def problem_for(scene):
    """The continuation problem of a scene: :class:`SpringProblem` under a spring device,
    else :class:`~peelcont.model.problem.PeelingProblem`."""
    from peelcont.model.problem import PeelingProblem

    if scene.loading.control == "spring":
        return SpringProblem(scene)
    return PeelingProblem(scene)


class SpringProblem(ContinuationProblem):
    """The strip pulled through a spring of stiffness ``scene.loading.stiffness``.

    Unknowns ``Q = (q, w)``: the displacement-controlled problem's free DOFs and the
    end's vertical displacement w appended last (it couples only to the last element's
    DOFs, so the half-bandwidth stays 5). λ is the device displacement [nm]; the
    reaction is the spring force P = k (λ − w) [N/m].
    """

    bandwidth = BANDWIDTH
    control_kind = "kinematic"

    def __init__(self, scene):
        from peelcont.model.problem import PeelingProblem

        self.scene = scene
        self.k = float(scene.loading.stiffness)
        self.base = PeelingProblem(displacement_scene(scene))
        self.size = self.base.size + 1
        b = self.base.control
        self.control = Control("spring", "kinematic", b.fixed, -1, None, "u_device", "nm",
                               "P", "N/m")
        self.mesh, self.h = self.base.mesh, self.base.h
        self._events = None

    # --- the protocol ----------------------------------------------------------------

    def split(self, Q):
        """(q, w) of the unknowns."""
        Q = np.asarray(Q, dtype=float)
        return Q[:-1], float(Q[-1])

    def initial_state(self):
        """The displacement problem's initial state with the end's w solved so that the
        spring is in equilibrium with the end's reaction at λ = 0 (Newton: the reaction
        of the initial state is at round-off but not zero, and the spring, soft, turns
        it into a w whose reaction error would dominate the first steps' small P)."""
        from peelcont.linalg import factor_symmetric_banded

        q0, _ = self.base.initial_state()
        Q = np.append(q0, 0.0)
        for _ in range(10):
            lin = self.linearize(Q, 0.0)
            dQ = factor_symmetric_banded(lin.tangent).solve(lin.residual)
            Q = Q - dQ
            if np.max(np.abs(dQ)) <= 1e-14 * self.h:
                break
        return Q, 0.0

    @property
    def initial(self):
        return self.base.initial

    def linearize(self, Q, lam) -> Linearization:
        q, w = self.split(Q)
        lam = float(lam)
        lb = self.base.linearize(q, w)
        if not lb.admissible:
            return Linearization(admissible=False)
        n, k = self.base.size, self.k
        stretch = lam - w
        R = np.empty(n + 1)
        R[:n] = lb.residual
        R[n] = lb.reaction - k * stretch
        ab = np.zeros((BANDWIDTH + 1, n + 1))
        ab[:, :n] = lb.tangent
        col = lb.dR_dlam  # K_qw: nonzero on the last element's DOFs only
        first = n - BANDWIDTH
        if np.any(col[:max(first, 0)] != 0.0):
            raise RuntimeError("the end DOF couples beyond the band (mesh ordering?)")
        for j in range(max(first, 0), n):
            ab[n - j, j] = col[j]
        ab[0, n] = lb.reaction_dlam + k
        dR = np.zeros(n + 1)
        dR[n] = -k
        energies = dict(lb.energies)
        energies["spring"] = 0.5 * k * stretch * stretch
        energies["total"] = energies["total"] + energies["spring"]
        rmax = float(np.max(np.abs(R))) if np.all(np.isfinite(R)) else math.nan
        return Linearization(True, R, ab, dR, rmax, energies, k * stretch, dR.copy(), k,
                             {"end_displacement": w})

    def norm_weights(self):
        return np.append(self.base.norm_weights(), 1.0)

    def force_scale(self):
        return self.base.force_scale()

    def residual_floor(self):
        return self.base.residual_floor()

    def ripple(self, detection):
        """The strip's ripple rule, with λ the device's end (at most the strip's u plus
        the spring's stretch, so the rule only errs towards locating)."""
        return self.base.ripple(detection)

    def events(self):
        """The peeling model's events, on the strip's own state (q, w)."""
        if self._events is None:
            base = self.base

            def on_strip(point):
                q, w = self.split(point.q)
                return SimpleNamespace(q=q, lam=w, energies=point.energies,
                                       reaction=point.reaction)

            self._events = [
                StopCondition("detached", lambda p: base._detached(on_strip(p))),
                UserEvent(lambda p: base._standing_on_end(on_strip(p)),
                          kind="standing_on_end", terminal=True, direction=-1)]
        return list(self._events)

    def terminal_events(self):
        return [e for e in self.events() if not isinstance(e, StopCondition)]

    def result(self, branch):
        return SpringBranch.from_branch(branch, self)

    def lower_face_gaps(self, Q, lam):
        q, w = self.split(Q)
        return self.base.lower_face_gaps(q, w)


@dataclass(eq=False)
class SpringBranch(PeelingBranch):
    """A branch under a spring device: :class:`PeelingBranch` whose ``snap_off`` reports
    the strip end's displacement as ``lam`` (what an experiment reads at its strip),
    the device's displacement in ``snap_off_device_u``."""

    @property
    def snap_off(self):
        sp = super().snap_off
        if sp is None or sp.state is None:
            return sp
        return replace(sp, lam=float(sp.state[-1]),
                       detail=f"{sp.detail}; device displacement {sp.lam:.10g} nm")

    @property
    def snap_off_device_u(self) -> float:
        sp = super().snap_off
        return math.nan if sp is None else float(sp.lam)


@dataclass(frozen=True)
class SpringSnap:
    """A snap point under a spring device, read from a displacement branch.

    Attributes
    ----------
    stiffness : float
        k [GPa].
    u : float
        The strip end's displacement w there [nm].
    device_u : float
        The device displacement λ = w + P/k [nm].
    force : float
        P [N/m].
    peeling_work : float
        Π(snap) − Π(0) of the strip alone [nJ/m] (the work done on the strip; the
        spring's own energy ½P²/k is returned with it by the device).
    slope : float
        dP/dw there (= −k when located).
    iterations : int
    """

    stiffness: float
    u: float
    device_u: float
    force: float
    peeling_work: float
    slope: float
    iterations: int
    state: np.ndarray | None = None


def branch_slope(problem, q, w):
    """(dP/dw along the displacement branch at (q, w), its linearization): the Schur
    complement K_ww − K_wq K_qq⁻¹ K_qw."""
    from peelcont.linalg import factor_symmetric_banded

    lin = problem.linearize(q, w)
    fact = factor_symmetric_banded(lin.tangent)
    x = fact.solve(lin.dR_dlam)
    return float(lin.reaction_dlam - lin.dR_dlam @ x), lin


#: Newton at fixed w stops when ‖R‖∞ is below this fraction of the force scale (a
#: residual test: next to the fold K is nearly singular and the update itself does not
#: shrink below its round-off, amplified by 1/μ).
RESIDUAL_TOLERANCE = 1e-10


def solve_at(problem, w, q_start, max_iterations: int = 40):
    """The displacement problem's equilibrium at u = w by Newton from ``q_start``."""
    from peelcont.linalg import factor_symmetric_banded

    q = np.array(q_start, dtype=float)
    tol = max(RESIDUAL_TOLERANCE * problem.force_scale(), problem.residual_floor())
    for _ in range(max_iterations):
        lin = problem.linearize(q, w)
        if not lin.admissible:
            raise RuntimeError(f"Newton at u = {w} left the admissible domain")
        if lin.residual_norm <= tol:
            return q
        q = q - factor_symmetric_banded(lin.tangent).solve(lin.residual)
    raise RuntimeError(f"Newton at u = {w} did not converge")


def spring_snap_off(branch, problem, k: float, *, xtol: float = 1e-12) -> SpringSnap | None:
    """The first snap point under a spring of stiffness k, from a displacement branch.

    ``branch`` is a traced displacement-control branch of ``problem`` (a PeelingProblem)
    with its states kept. On its stable part (up to the snap-off fold) S(w) = dP/dw
    falls from positive through 0 (the force maximum) to −∞ at the fold, so for every
    k > 0 there is a first w with S(w) = −k; bracketed by the branch points' secant
    slopes and refined by Brent's method on w. None if the branch has no such point, or
    if it lies closer to the displacement fold than 1e-6 of the last branch interval (a
    spring that stiff snaps at the fold of u itself, within that distance; the
    continuation with :class:`SpringProblem` locates it).
    """
    from scipy.optimize import brentq

    so = branch.snap_off
    end = so.index if so is not None else len(branch) - 1
    lam, P = branch.lam, branch.reaction
    kept = np.asarray(branch.state_indices)
    iters = [0]

    def state_near(w):
        i = int(kept[kept <= end + 1][np.argmin(np.abs(lam[kept[kept <= end + 1]] - w))])
        return branch.state(i)

    def f(w):
        iters[0] += 1
        q = solve_at(problem, w, state_near(w))
        return branch_slope(problem, q, w)[0] + k

    # bracket: from the first branch interval whose secant slope drops below −k, the
    # branch points on until S + k < 0 (S → −∞ at the fold, so one is reached)
    start = next((i for i in range(end) if lam[i + 1] > lam[i]
                  and (P[i + 1] - P[i]) / (lam[i + 1] - lam[i]) < -k), None)
    if start is None:  # a stiff spring: S = −k only next to the fold
        start = max(end - 1, 0)
    a, hi = None, None
    for j in range(max(start - 1, 0), end + 1):
        x = float(lam[j])
        if f(x) >= 0:
            a = x
        elif a is not None:
            hi = x
            break
    if a is None:
        return None
    if hi is None:
        # between the last branch point and the located fold
        b = float(so.lam) if so is not None else float(lam[end])
        for frac in (0.5, 0.9, 0.99, 0.999, 0.9999, 1 - 1e-6):
            x = a + frac * (b - a)
            try:
                fx = f(x)
            except RuntimeError:  # Newton next to the fold: the branch does not resolve it
                return None
            if fx < 0:
                hi = x
                break
            a = x
        else:
            return None
    w = brentq(f, a, hi, xtol=xtol * max(1.0, abs(hi)), rtol=1e-15, maxiter=200)
    q = solve_at(problem, w, state_near(w))
    slope, lin = branch_slope(problem, q, w)
    e0 = float(branch.energies["total"][0])
    return SpringSnap(k, w, w + lin.reaction / k, lin.reaction,
                      float(lin.energies["total"]) - e0, slope, iters[0], q)
