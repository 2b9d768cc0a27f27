"""The straightforward peer of the performance benchmark (issue 6).

Issue 6 asks how much faster peelcont is than *the same model written the way a
competent user would write it without a code generator*. This module is that peer:
the gecko strip of docs/theory.md §3 with the Reissner beam of §4 (S1–S2, one-point
integration) and the Lennard-Jones adhesion of §5 (S6–S7, 4 Gauss points per element on
[0, L_c], section_rotation and upper_face on), with the boundary conditions of the
displacement control: u_x(L) = 0, u_y(L) = u prescribed, θ(L) free, left end free; the
reference axis is at y0 = r_eq + h/2 with r_eq = 15^(−1/6) r0.

It shares no numerical code with peelcont, only the *sympy expressions* of
``symbolic/`` (so that both solve the same discrete equations):

- ``sympy.lambdify`` of the beam element's residual and the lower triangle of its
  tangent (``symbolic.beam.derivatives(True)``) and of W's value, gradient and Hessian
  (``symbolic.adhesion.expressions("adhesion_full")``, the closed form (S6) only) to
  numpy, evaluated once per Newton iteration on arrays of all elements and all Gauss
  points. The production kernel switches to a thickness series where
  h |cos θ| / (2 r_M) < 0.05 (sections near vertical); up to u = 60 nm no Gauss point
  comes near it (the smallest value is 0.14, cos θ ≥ 0.75). Further along the stable
  branch, towards snap-off at u ≈ 148 nm, far-lifted points do cross it; the closed form
  is still accurate there (with s = h |cos θ| / (2 r_M) ≥ 0.014 its θθ-derivative loses
  ≈ ε / s³ ≈ 1e-10 relative to cancellation) and the reactions keep agreeing;
- assembly of the full residual and of the lower banded tangent by a vectorised scatter,
  :func:`numpy.bincount` with weights (it does what :func:`numpy.add.at` does, and
  faster at these sizes); no dense matrix anywhere;
- the two prescribed DOFs eliminated by the textbook trick (their rows and columns
  replaced by the identity, residual zero), so the system keeps its size and bandwidth;
- one :func:`scipy.linalg.solve_banded` per Newton step;
- displacement control with plain Newton (full steps, no line search) at fixed steps
  Δu from u = 0, started from the secant extrapolation of the last two converged
  states (:data:`PREDICTOR`), over the stable part of the E0 curve.

``lambdify`` is called with ``cse=True`` (:data:`LAMBDIFY_CSE`): it is one documented
keyword, a competent user would find it, and without it the numpy evaluation is many
times slower, which would make the ratio of issue 6 a comparison against a straw man.
Deriving and lambdifying the expressions is paid once per process and is reported
separately (:attr:`PeerKernels.derive_time`, :attr:`PeerKernels.lambdify_time`), not
in :attr:`PeerResult.wall_time`.

:func:`compare_with_production` checks the peer against the production
:class:`~peelcont.model.PeelingProblem` solved by :func:`peelcont.model.newton_at` at
the same u: it is the same discrete model, so the reactions must agree to within the
Newton tolerances (:data:`AGREEMENT_RTOL`; about 1e-10 with :data:`TOL`, 4e-14 with a
residual tolerance of 1e-12 N/m, where 300 elements reach their round-off floor before
snap-off).

Run from the repository root (``symbolic`` is not an installed package)::

    python -m studies.benchmark_peer [--elements 300] [--u-max 60]
"""

from __future__ import annotations

import argparse
import functools
import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import cholesky_banded, LinAlgError, solve_banded

log = logging.getLogger(__name__)

#: Elements of the paper resolution (docs/theory.md §3).
ELEMENTS = 300
#: Output density of docs/theory.md §3: the step of the prescribed end lift [nm].
DU = 0.25
#: End of the run [nm]: past the force peak of the E0 curve (P = 0.05533 N/m at
#: u = 21.5 nm with 300 elements) and well before it loses stability (the lowest
#: eigenvalue of the production tangent falls to zero near u ≈ 148 nm; at 60 nm the
#: tangent is positive definite, see :func:`compare_with_production`).
U_MAX = 60.0
#: Newton converges when max |R| over the free DOFs is below this [N/m; nN for the
#: rotation DOFs, which is N/m times nm]. Reactions are O(0.01–0.1) N/m.
TOL = 1e-10
#: A Newton solve that has not converged after this many steps has failed.
MAX_ITERATIONS = 30
#: Start of each Newton solve: ``"secant"`` extrapolates the last two converged states
#: linearly to the new u (free of cost, and what a user does once they see the
#: alternative), ``"previous"`` starts from the last converged state with only the end
#: lifted, which at Δu = 0.25 nm and 300 elements strains the last element so much that
#: Newton needs up to 15 steps per point instead of 3–4.
PREDICTOR = "secant"
#: ``sympy.lambdify(..., cse=True)``: see the module docstring.
LAMBDIFY_CSE = True
#: Half-bandwidth of the tangent with node-wise DOF ordering (u_x, u_y, θ per node).
KD = 5
#: The peer and the production model must give the same reaction to this relative error.
AGREEMENT_RTOL = 1e-8


@dataclass(frozen=True)
class Strip:
    """The gecko spatula strip of docs/theory.md §3 (units of theory §2: nm, GPa, N/m).

    Parameters
    ----------
    length, height, adhesive_length : float
        L, h, L_c [nm].
    E, nu, shear_factor : float
        Young's modulus [GPa], Poisson's ratio, k_s.
    hamaker, r0 : float
        A_H [GPa·nm³] and the Lennard-Jones distance r0 [nm].
    gauss_points : int
        Adhesion quadrature points per element (S7).
    """

    length: float = 200.0
    height: float = 10.0
    adhesive_length: float = 150.0
    E: float = 2.0
    nu: float = 0.2
    shear_factor: float = 5.0 / 6.0
    hamaker: float = 0.1
    r0: float = 0.4
    gauss_points: int = 4

    def __post_init__(self):
        if not (self.length > 0 and self.height > 0 and 0 < self.adhesive_length <= self.length):
            raise ValueError("need 0 < adhesive_length <= length and height > 0")
        if not (self.E > 0 and self.hamaker > 0 and self.r0 > 0 and self.gauss_points >= 1):
            raise ValueError("E, hamaker, r0 must be positive and gauss_points >= 1")

    @property
    def EA(self) -> float:
        """E h [N/m] (E itself, not E/(1 − ν²); docs/theory.md §3)."""
        return self.E * self.height

    @property
    def GA_s(self) -> float:
        """k_s G h with G = E / (2 (1 + ν)) [N/m]."""
        return self.shear_factor * self.E / (2.0 * (1.0 + self.nu)) * self.height

    @property
    def EI(self) -> float:
        """E h³ / 12 [nN·nm]."""
        return self.E * self.height**3 / 12.0

    @property
    def y0(self) -> float:
        """Height of the reference axis, r_eq + h/2 with r_eq = 15^(−1/6) r0 [nm]."""
        return 15.0 ** (-1.0 / 6.0) * self.r0 + 0.5 * self.height


#: The strip of docs/theory.md §3, the one the production ``gecko`` scene describes.
GECKO = Strip()


@dataclass(frozen=True)
class PeerKernels:
    """The lambdified expressions and what they cost to make.

    Attributes
    ----------
    beam : callable
        ``beam(le, EA, GA, EI, ux1, uy1, t1, ux2, uy2, t2)`` → 27 arrays: the residual
        (6) and the lower triangle of the tangent (21, row by row, ``(a, b)`` with
        ``b <= a``) of the element of ``symbolic.beam``.
    adhesion : callable
        ``adhesion(rM, th, hamaker, r0, h)`` → (W, W_r, W_θ, W_rr, W_rθ, W_θθ), the
        closed form (S6) with both effects on.
    derive_time, lambdify_time : float
        Seconds spent differentiating in sympy and in ``lambdify``.
    cse : bool
        Whether lambdify eliminated common subexpressions.
    """

    beam: object = field(repr=False)
    adhesion: object = field(repr=False)
    derive_time: float
    lambdify_time: float
    cse: bool


#: Lower-triangle entries (a, b), b <= a, of a 6×6 element matrix, row by row.
_LOWER6 = [(a, b) for a in range(6) for b in range(a + 1)]
#: The same for the adhesion's 4 local DOFs (u_y1, θ1, u_y2, θ2).
_LOWER4 = [(a, b) for a in range(4) for b in range(a + 1)]


def peer_kernels(cse: bool = LAMBDIFY_CSE) -> PeerKernels:
    """Differentiate (symbolic/) and lambdify to numpy, once per process and option."""
    return _build_kernels(bool(cse))


@functools.lru_cache(maxsize=None)
def _build_kernels(cse: bool) -> PeerKernels:
    import sympy as sp

    from symbolic import adhesion, beam

    t0 = time.perf_counter()
    _, res, tan = beam.derivatives(True)
    lower = [tan[6 * a + b] for a, b in _LOWER6]
    adh = adhesion.expressions("adhesion_full", "closed")
    t1 = time.perf_counter()
    f_beam = sp.lambdify(beam.stiffness_args(True) + beam.DOFS, res + lower, "numpy", cse=cse)
    f_adh = sp.lambdify(adhesion.ARGS, adh, "numpy", cse=cse)
    t2 = time.perf_counter()
    return PeerKernels(f_beam, f_adh, t1 - t0, t2 - t1, cse)


@dataclass(frozen=True)
class PeerResult:
    """One run of the peer.

    Attributes
    ----------
    u, P : ndarray
        Converged end lifts [nm] and peeling forces P = ∂Π/∂u_y(L) [N/m], from u = 0.
    newton_iterations : ndarray of int
        Newton steps (linear solves) of each point.
    wall_time : float
        Seconds for the whole run (set-up of the index arrays, every Newton iteration,
        every point), without deriving and lambdifying the expressions.
    points : int
        Converged points, ``u.size``.
    status : str
        ``"finished"`` (reached u_max) or ``"failed"`` (Newton did not converge at the
        next step; the arrays end at the last converged point).
    peak_index : int
        Index of the largest P; the peak is passed if it is not the last point.
    setup_time : float
        Deriving plus lambdifying, paid once per process (see :class:`PeerKernels`).
    displacements : ndarray
        All nodal DOFs (u_x, u_y, θ node by node) of the last converged point.
    elements, du, tol : int, float, float
        The options of the run.
    """

    u: np.ndarray
    P: np.ndarray
    newton_iterations: np.ndarray
    wall_time: float
    points: int
    status: str
    peak_index: int
    setup_time: float
    displacements: np.ndarray = field(repr=False)
    elements: int
    du: float
    tol: float

    @property
    def time_per_point(self) -> float:
        """Wall time per converged point [s]: the quantity issue 6 compares."""
        return self.wall_time / max(self.points, 1)

    @property
    def peak_passed(self) -> bool:
        return self.peak_index < self.points - 1


class PeerModel:
    """The discrete strip written out in numpy: residual and banded tangent.

    Parameters
    ----------
    elements : int
        Two-node elements of equal length on [0, L].
    strip : Strip
        Geometry, material and adhesion constants.
    kernels : PeerKernels
        The lambdified expressions.

    Notes
    -----
    Element e couples the global DOFs 3e … 3e+5. Its adhesive fraction
    ``f_e = clamp((L_c − X_e)/ℓ, 0, 1)`` carries ``gauss_points`` Gauss–Legendre points
    at ξ = f_e x_g (x_g on [0, 1]) with weights ℓ f_e w_g (S7). At a point, the axis
    height is ``y0 + (1 − ξ) u_y1 + ξ u_y2`` and the rotation ``(1 − ξ) θ1 + ξ θ2``;
    W acts on (u_y1, θ1, u_y2, θ2) only (frictionless, flat substrate).
    """

    def __init__(self, elements: int, strip: Strip = GECKO, kernels: PeerKernels | None = None):
        if elements < 1:
            raise ValueError("elements must be >= 1")
        self.strip = strip
        self.kernels = kernels if kernels is not None else peer_kernels()
        self.elements = elements
        self.le = strip.length / elements
        self.n = 3 * (elements + 1)
        X = np.linspace(0.0, strip.length, elements + 1)
        frac = np.clip((strip.adhesive_length - X[:-1]) / self.le, 0.0, 1.0)
        frac[frac < 1e-12] = 0.0
        n_adh = int(np.count_nonzero(frac))
        x, w = np.polynomial.legendre.leggauss(strip.gauss_points)
        self.xi = frac[:n_adh, None] * (0.5 * (x + 1.0))[None, :]
        self.w = (self.le * frac[:n_adh])[:, None] * (0.5 * w)[None, :]
        e = np.arange(elements)
        self.beam_dofs = 3 * e[:, None] + np.arange(6)[None, :]
        a6, b6 = np.array(_LOWER6).T
        # entry (a, b) of element e goes to band[a − b, 3e + b] (lower banded storage),
        # addressed in the flattened (KD + 1) × n array so that one np.bincount scatters it
        self.beam_band = (a6 - b6)[None, :] * self.n + (3 * e[:, None] + b6[None, :])
        ea = np.arange(n_adh)
        self.adh_dofs = 3 * ea[:, None] + np.array([1, 2, 4, 5])[None, :]
        a4, b4 = np.array(_LOWER4).T
        rows, cols = self.adh_dofs[:, a4], self.adh_dofs[:, b4]
        self.adh_band = (rows - cols) * self.n + cols
        # shape functions of the local DOFs, their products for the lower entries, and
        # which second derivative of W each entry takes: 0 = W_rr, 1 = W_rθ, 2 = W_θθ
        n1, n2 = 1.0 - self.xi, self.xi
        self.shp = np.stack([n1, n1, n2, n2], axis=-1)       # (n_adh, g, 4)
        self.shp2 = self.shp[..., a4] * self.shp[..., b4]    # (n_adh, g, 10)
        self.hess_kind = (a4 % 2) + (b4 % 2)
        self.driven = self.n - 2                             # u_y(L)
        self.prescribed = np.array([self.n - 3, self.n - 2])  # u_x(L), u_y(L)
        self.free = np.setdiff1d(np.arange(self.n), self.prescribed)

    def assemble(self, u: np.ndarray):
        """Full residual ∂Π/∂u (n) and lower banded tangent ((KD + 1) × n) at ``u``."""
        s = self.strip
        ue = u[self.beam_dofs]
        out = self.kernels.beam(self.le, s.EA, s.GA_s, s.EI, *ue.T)
        vals = np.stack(np.broadcast_arrays(*out), axis=1)   # (elements, 27)
        m = (KD + 1) * self.n
        R = np.bincount(self.beam_dofs.ravel(), vals[:, :6].ravel(), self.n)
        band = np.bincount(self.beam_band.ravel(), vals[:, 6:].ravel(), m)
        if self.xi.size:
            d = self.adh_dofs
            n1, n2 = 1.0 - self.xi, self.xi
            rM = s.y0 + n1 * u[d[:, 0], None] + n2 * u[d[:, 2], None]
            th = n1 * u[d[:, 1], None] + n2 * u[d[:, 3], None]
            W, Wr, Wt, Wrr, Wrt, Wtt = np.broadcast_arrays(
                *self.kernels.adhesion(rM, th, s.hamaker, s.r0, s.height))
            grad = np.stack([Wr, Wt, Wr, Wt], axis=-1)      # (n_adh, g, 4)
            r_e = np.einsum("eg,ega->ea", self.w, self.shp * grad)
            hess = np.stack([Wrr, Wrt, Wtt], axis=-1)[..., self.hess_kind]
            k_e = np.einsum("eg,egk->ek", self.w, self.shp2 * hess)
            R += np.bincount(d.ravel(), r_e.ravel(), self.n)
            band += np.bincount(self.adh_band.ravel(), k_e.ravel(), m)
        return R, band.reshape(KD + 1, self.n)

    def newton_step(self, R: np.ndarray, band: np.ndarray) -> np.ndarray:
        """Solve K du = −R with the prescribed DOFs' rows and columns set to identity."""
        n = self.n
        R = R.copy()
        R[self.prescribed] = 0.0
        for p in self.prescribed:
            band[:, p] = 0.0
            band[0, p] = 1.0
            for d in range(1, KD + 1):
                if p - d >= 0:
                    band[d, p - d] = 0.0
        ab = np.zeros((2 * KD + 1, n))
        ab[KD:] = band
        for d in range(1, KD + 1):
            ab[KD - d, d:] = band[d, :-d]
        return solve_banded((KD, KD), ab, -R)

    def residual_norm(self, R: np.ndarray) -> float:
        """max |R| over the free DOFs (inf if any entry is not finite)."""
        r = np.abs(R[self.free]).max()
        return float(r) if np.isfinite(r) else math.inf

    def solve(self, u: np.ndarray, lift: float, tol: float,
              max_iterations: int = MAX_ITERATIONS):
        """Plain Newton at u_y(L) = ``lift`` from ``u``; returns (u, P, steps, converged)."""
        u = u.copy()
        u[self.prescribed] = (0.0, lift)
        for it in range(max_iterations + 1):
            R, band = self.assemble(u)
            res = self.residual_norm(R)
            if res <= tol:
                return u, float(R[self.driven]), it, True
            if not math.isfinite(res) or it == max_iterations:
                break
            u += self.newton_step(R, band)
        return u, math.nan, it, False


def run_peer(elements: int = ELEMENTS, du: float = DU, u_max: float = U_MAX,
             tol: float = TOL, strip: Strip = GECKO, cse: bool = LAMBDIFY_CSE,
             predictor: str = PREDICTOR) -> PeerResult:
    """The peer's branch: plain Newton at u = 0, du, 2 du, … up to ``u_max``.

    Parameters
    ----------
    elements : int
        Mesh resolution (300 is the paper's).
    du : float
        Step of the end lift [nm]; also the output density.
    u_max : float
        Last end lift [nm] (the run stops earlier if Newton fails).
    tol : float
        Newton tolerance on max |R| of the free DOFs [N/m].
    strip : Strip
        Model constants.
    cse : bool
        Forwarded to ``sympy.lambdify``.
    predictor : {"secant", "previous"}
        Start of each Newton solve (see :data:`PREDICTOR`).

    Returns
    -------
    PeerResult
        The curve, Newton steps per point and the wall time (without lambdify).
    """
    if not (du > 0 and tol > 0 and u_max >= 0):
        raise ValueError("need du > 0, tol > 0 and u_max >= 0")
    if predictor not in ("secant", "previous"):
        raise ValueError(f"unknown predictor {predictor!r}")
    kernels = peer_kernels(cse)
    t0 = time.perf_counter()
    model = PeerModel(elements, strip, kernels)
    u_state = np.zeros(model.n)
    u_last = None
    n_steps = int(math.floor(u_max / du + 1e-9))
    us, Ps, its = [], [], []
    status = "finished"
    for k in range(n_steps + 1):
        lift = k * du
        start = u_state if u_last is None or predictor == "previous" else 2 * u_state - u_last
        new, P, it, ok = model.solve(start, lift, tol)
        if not ok:
            status = "failed"
            log.info("peer: Newton failed at u = %.4g nm after %d steps", lift, it)
            break
        u_last, u_state = u_state, new
        us.append(lift)
        Ps.append(P)
        its.append(it)
    wall = time.perf_counter() - t0
    P = np.array(Ps)
    return PeerResult(u=np.array(us), P=P, newton_iterations=np.array(its, dtype=np.int64),
                      wall_time=wall, points=len(us), status=status,
                      peak_index=int(np.argmax(P)) if P.size else -1,
                      setup_time=kernels.derive_time + kernels.lambdify_time,
                      displacements=u_state, elements=elements, du=du, tol=tol)


def production_problem(elements: int):
    """The production ``gecko`` scene at ``elements`` and its PeelingProblem."""
    from peelcont.model import PeelingProblem
    from peelcont.scene import load_scene

    return PeelingProblem(load_scene("gecko", [f"mesh.elements={elements}"]))


def _check_same_strip(problem, strip: Strip):
    """The scene must describe the strip the peer uses, or a comparison means nothing."""
    sc = problem.scene
    g, m, a = sc.geometry, sc.material, sc.adhesion
    pairs = {"length": (g.length, strip.length), "height": (g.height, strip.height),
             "adhesive_length": (g.adhesive_length, strip.adhesive_length),
             "EA": (sc.EA, strip.EA), "GA_s": (sc.GA_s, strip.GA_s), "EI": (sc.EI, strip.EI),
             "hamaker": (a.hamaker, strip.hamaker), "r0": (a.r0, strip.r0),
             "y0": (problem.y0, strip.y0)}
    bad = [k for k, (x, y) in pairs.items() if not math.isclose(x, y, rel_tol=1e-14)]
    if (bad or a.gauss_points != strip.gauss_points or not a.section_rotation
            or not a.upper_face or not sc.beam.shear or a.cutoff is not None
            or sc.loading.control != "displacement"):
        raise ValueError(f"the gecko scene is not the peer's strip (differs in {bad or 'options'})")


def compare_with_production(elements: int = 40, u_values=(1.0, 2.5, 5.0), du: float = DU,
                            tol: float = TOL, strip: Strip = GECKO) -> dict:
    """The peer against the production model at equal end lifts.

    Both march from u = 0 in steps ``du`` (the production side with
    :func:`peelcont.model.newton_at` from its own
    :meth:`~peelcont.model.PeelingProblem.initial_state`, each solve starting from the
    secant extrapolation of the previous two, like the peer), so neither borrows the
    other's states. At each u of ``u_values``
    (multiples of ``du``, u > 0) the reactions are compared, and the production tangent
    is tested for positive definiteness (a banded Cholesky), which is what says the
    point is on the stable part of the curve (docs/theory.md §8).

    Returns
    -------
    dict
        ``u``, ``P_peer``, ``P_production``, ``rel_diff`` (|ΔP| / |P_production|),
        ``max_rel_diff``, ``max_state_diff`` (max |Δu| over all DOFs [nm], at the last
        u), ``positive_definite`` (per u), ``agree`` (max_rel_diff ≤ AGREEMENT_RTOL).
    """
    from peelcont.model import newton_at

    u_values = np.asarray(u_values, dtype=float)
    steps = np.rint(u_values / du).astype(int)
    if np.any(steps <= 0) or not np.allclose(steps * du, u_values, rtol=0, atol=1e-12):
        raise ValueError("u_values must be positive multiples of du")
    peer = run_peer(elements, du, float(u_values.max()), tol, strip)
    if peer.status != "finished":
        raise RuntimeError(f"the peer failed at u = {peer.u[-1] + du} nm")
    problem = production_problem(elements)
    _check_same_strip(problem, strip)
    q, _ = problem.initial_state()
    q_last = None
    P_prod, pd = [], []
    wanted = set(steps.tolist())
    for k in range(1, int(steps.max()) + 1):
        start = q if q_last is None else 2 * q - q_last
        q_last = q
        q, ok, _ = newton_at(problem, k * du, start)
        if not ok:
            raise RuntimeError(f"production Newton failed at u = {k * du} nm")
        if k in wanted:
            P_prod.append(problem.reaction(q, k * du))
            ab = problem.linearize(q, k * du).tangent
            try:
                cholesky_banded(ab, lower=True)
                pd.append(True)
            except LinAlgError:
                pd.append(False)
    P_prod = np.array(P_prod)[np.argsort(np.argsort(steps))]
    pd = np.array(pd)[np.argsort(np.argsort(steps))]
    P_peer = peer.P[steps]
    rel = np.abs(P_peer - P_prod) / np.abs(P_prod)
    state = np.abs(problem.full_displacement(q, steps.max() * du) - peer.displacements).max()
    return {"u": u_values, "P_peer": P_peer, "P_production": P_prod, "rel_diff": rel,
            "max_rel_diff": float(rel.max()), "max_state_diff": float(state),
            "positive_definite": pd, "agree": bool(rel.max() <= AGREEMENT_RTOL)}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elements", type=int, default=ELEMENTS)
    parser.add_argument("--u-max", type=float, default=U_MAX)
    parser.add_argument("--du", type=float, default=DU)
    args = parser.parse_args(argv)
    res = run_peer(args.elements, args.du, args.u_max)
    k = peer_kernels()
    print(f"peer, {args.elements} elements, du = {args.du} nm: {res.status} at "
          f"u = {res.u[-1]:.2f} nm; {res.points} points, "
          f"{int(res.newton_iterations.sum())} Newton iterations")
    print(f"  wall {res.wall_time:.3f} s, {1e3 * res.time_per_point:.3f} ms/point, "
          f"{1e3 * res.wall_time / max(res.newton_iterations.sum(), 1):.3f} ms/iteration; "
          f"derive {k.derive_time:.2f} s + lambdify {k.lambdify_time:.2f} s (excluded)")
    print(f"  peak P = {res.P[res.peak_index]:.6g} N/m at u = {res.u[res.peak_index]:.2f} nm")
    grid = np.arange(1, int(round(args.u_max / 10)) + 1) * 10.0
    cmp = compare_with_production(args.elements, grid[grid <= res.u[-1]], args.du)
    print(f"  vs production: max rel |ΔP| = {cmp['max_rel_diff']:.2e} over u = "
          f"{list(cmp['u'])}, max |Δu| = {cmp['max_state_diff']:.2e} nm, "
          f"positive definite: {bool(cmp['positive_definite'].all())}")


if __name__ == "__main__":
    main()
