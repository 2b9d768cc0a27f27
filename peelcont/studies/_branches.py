"""What the FE studies share: a strip of the gecko family, its traced branches, its shapes.

A :class:`Strip` is the gecko scene (docs/theory.md §3) with E = ``E_ratio`` E0 and
A_H = ``A_ratio`` A_H0 on a mesh of ``elements`` elements. Two traces of its
displacement-controlled branch (docs/theory.md §8, the scene's Δu ≤ 0.25 nm; the inertia of
the LDLᵀ factorization decides stability at no extra cost, eigenvalues are traced only when
the strip asks for them), both by :func:`peelcont.api.trace_scene`, so a branch ends
where ``peelcont run`` ends the same scene, and a re-solve:

:func:`trace_to_snap_off`
    from u = 0 to a little past the snap-off point: on along the unstable branch after
    it by :data:`PAST_FRACTION` of the snap-off u in arc length, enough to show the
    fold's turn, or to the strip's ``lambda_max`` (a quick run that only needs the
    peak);
:func:`trace_whole`
    from u = 0 through every fold until the branch returns to u = 0 (the scene's
    ``lambda_min``), the strip detaches, or it stands on its free end (the problem's
    terminal event ``standing_on_end``, docs/theory.md §9), short of turning over: rolling
    over its pulled end, the strip would retrace the mirror images of the states
    before it, at the same u and energy (measured: the E ≥ 3 E0 branches return through
    them to the flat strip, folds in reverse order), so that part carries nothing new, and
    a search along it would find the snap-off state's own mirror image as a "later" state;
:func:`state_at`
    the equilibrium at an exact u, by plain Newton (:func:`peelcont.model.newton_at`)
    from the nearest kept state of a given part of a branch.

Traces to the snap-off point are cached per process (a test session reuses the
branches of one study in the next; a branch is read-only by convention). Whole branches
are not: only ``snap-energy`` uses them, and they are long (a whole E0/10 branch on
600 elements keeps 70 MB of states).

:func:`shape_numbers` and :func:`draw_shapes` describe and draw deformed strips
(Figs 7 and 9). Nothing here writes files or creates figures.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from peelcont.api import trace_scene
from peelcont.linalg import lowest_eigenvalues
from peelcont.model import PeelingProblem, newton_at

#: Young's modulus E0 [GPa] and Hamaker constant A_H0 [GPa·nm³] of the reference strip
#: (docs/theory.md §3); the gecko scene's values.
E0 = 2.0
A_H0 = 0.1

#: E/E0 of Fig 8a (docs/theory.md §10); the Fig 8b strips (E0, A_H/A_H0 = 1/γ) are their
#: images under the scaling identity.
FIG8A_RATIOS = (0.1, 0.3, 1.0, 3.0, 10.0, 100.0, 1e3, 1e4)

#: Strips this stiff also trace the lowest eigenvalue of K_qq, so that a near-singular
#: point (docs/theory.md §8: the path passing close to a fold without snapping) is reported;
#: it costs an eigenvalue solve per point, which the softer strips, far from any such
#: point, are spared.
NEAR_SINGULAR_FROM = 1e3

#: :func:`trace_to_snap_off` goes on past the snap-off point by this fraction of the
#: snap-off u, in arc length (nm): long enough to draw the unstable branch turning back,
#: short against the branch (about 1 % of the E0 branch's points).
PAST_FRACTION = 0.1


@dataclass(frozen=True)
class Strip:
    """The gecko strip with E = ``E_ratio`` E0, A_H = ``A_ratio`` A_H0.

    Parameters
    ----------
    E_ratio, A_ratio : float
        E/E0 and A_H/A_H0.
    elements : int
        Mesh elements (docs/theory.md §3: 300).
    lambda_max : float or None
        If set, traces end at this u [nm] (a quick run that needs only the start of the
        branch); None: :func:`trace_to_snap_off` ends past the snap-off point and
        :func:`trace_whole` at the scene's bound (400 nm).
    """

    E_ratio: float = 1.0
    A_ratio: float = 1.0
    elements: int = 300
    lambda_max: float | None = None
    eigenvalues: int = 0

    @property
    def E(self) -> float:
        return E0 * self.E_ratio

    @property
    def hamaker(self) -> float:
        return A_H0 * self.A_ratio

    def overrides(self, stop: str) -> list[str]:
        out = [f"material.E={self.E!r}", f"adhesion.hamaker={self.hamaker!r}",
               f"mesh.elements={self.elements}", f'continuation.stop="{stop}"']
        if self.lambda_max is not None:
            out.append(f"continuation.lambda_max={float(self.lambda_max)!r}")
        return out


@dataclass(eq=False)
class Trace:
    """A traced branch with its problem, and the wall time of the continuation [s]."""

    strip: Strip
    problem: PeelingProblem
    branch: object
    wall_time: float
    ended_by: str


def fig8a_strip(ratio: float, elements: int = 300, **changes) -> Strip:
    """The Fig 8a strip E/E0 = ``ratio``, tracing eigenvalues from
    :data:`NEAR_SINGULAR_FROM` on."""
    return Strip(E_ratio=ratio, elements=elements,
                 eigenvalues=1 if ratio >= NEAR_SINGULAR_FROM else 0, **changes)


def _trace(strip: Strip, stop: str, until=None):
    """The strip's branch by :func:`peelcont.api.trace_scene`, the pipeline of
    ``peelcont run`` (with the problem's terminal events)."""
    return trace_scene("gecko", strip.overrides(stop),
                       options={"n_eigenvalues": strip.eigenvalues}, until=until)


def _past_snap_off(stepper, point):
    """``until`` of :func:`trace_to_snap_off`: :data:`PAST_FRACTION` past the snap-off."""
    snap = next((sp for sp in stepper.state.special_points if sp.kind == "snap-off"), None)
    if snap is not None and (point.arc_length - snap.arc_length
                             >= PAST_FRACTION * max(snap.lam, 1.0)):
        return "past snap-off"
    return None


@functools.cache
def trace_to_snap_off(strip: Strip) -> Trace:
    """The branch from u = 0 to :data:`PAST_FRACTION` past its snap-off point (module
    docstring); ``ended_by`` says why it ended ("past snap-off", "lambda_max", …)."""
    t = _trace(strip, "detached", _past_snap_off)
    return Trace(strip, t.problem, t.branch, t.wall_time, t.ended_by)


def trace_whole(strip: Strip) -> Trace:
    """The whole branch from u = 0 (module docstring); ``ended_by`` is the engine's stop
    reason ("lambda_min", "detached", "standing_on_end", …) or "failed"."""
    t = _trace(strip, "detached")
    return Trace(strip, t.problem, t.branch, t.wall_time, t.ended_by)


def stable_part(branch) -> int:
    """Index of the last point of the stable branch from u = 0 (before the snap-off)."""
    snap = branch.snap_off
    return snap.index if snap is not None else len(branch) - 1


def nearest_state(branch, lam: float, first: int = 0, last: int | None = None):
    """(index, q) of the kept state nearest to ``lam`` among points ``first..last``."""
    last = len(branch) - 1 if last is None else last
    kept = branch.state_indices[(branch.state_indices >= first) &
                                (branch.state_indices <= last)]
    i = int(kept[np.argmin(np.abs(branch.lam[kept] - lam))])
    return i, branch.state(i)


@dataclass(frozen=True)
class Equilibrium:
    """A state re-solved at an exact u: q, reaction, energies, lowest eigenvalue of K_qq."""

    u: float
    q: np.ndarray
    reaction: float
    energies: dict
    lowest_eigenvalue: float
    iterations: int
    start_index: int

    @property
    def stable(self) -> bool:
        return self.lowest_eigenvalue > 0.0


def state_at(problem, branch, u: float, first: int = 0, last: int | None = None,
             q_start=None) -> Equilibrium:
    """The equilibrium at u exactly, by Newton from the nearest kept state of points
    ``first..last`` (or from ``q_start``).

    Raises
    ------
    RuntimeError
        If Newton does not converge (the nearest state lies outside its basin).
    """
    index = -1
    if q_start is None:
        index, q_start = nearest_state(branch, u, first, last)
    q, converged, iterations = newton_at(problem, u, q_start)
    if not converged:
        raise RuntimeError(f"Newton at u = {u} from point {index} did not converge")
    lin = problem.linearize(q, u)
    ab = lin.tangent
    return Equilibrium(u=float(u), q=q, reaction=float(lin.reaction),
                       energies=dict(lin.energies),
                       lowest_eigenvalue=float(lowest_eigenvalues(ab, 1)[0]),
                       iterations=int(iterations), start_index=index)


def outline(problem, q, lam):
    """The strip's outline to scale: bottom face then top face reversed, closed, [nm].

    The faces are the axis ± (h/2) n with the director n = (−sin θ, cos θ) (theory §4).
    """
    x, y, th = problem.deformed_axis(q, lam)
    dx, dy = -0.5 * problem.h * np.sin(th), 0.5 * problem.h * np.cos(th)
    xs = np.concatenate([x - dx, (x + dx)[::-1], [x[0] - dx[0]]])
    ys = np.concatenate([y - dy, (y + dy)[::-1], [y[0] - dy[0]]])
    return xs, ys


def peel_front(problem, q, lam, gap: float = 1.0) -> float:
    """Material coordinate X [nm] of the peel front: the largest X of the adhesive part
    up to which every bottom-face gap is below ``gap`` [nm] (0 if the left end is
    already lifted, L_c if nothing is peeled)."""
    gaps = problem.lower_face_gaps(q, lam)
    X = problem.mesh.X
    adhesive = X <= problem.scene.geometry.adhesive_length + 1e-9
    lifted = np.flatnonzero(adhesive & (gaps > gap))
    if lifted.size == 0:
        return float(problem.scene.geometry.adhesive_length)
    first = int(lifted[0])
    return float(X[first - 1]) if first > 0 else 0.0


def finite_or_none(value):
    """``value`` as a float, or None when it is NaN or infinite (strict JSON)."""
    value = float(value)
    return value if math.isfinite(value) else None


def stability_pieces(branch, last: int | None = None):
    """The curve (λ, reaction) of points ``0..last`` cut where the stability changes:
    a list of ``(lam, reaction, stable)``, each piece ending at the first point of the
    next so that the drawn pieces join."""
    last = len(branch) - 1 if last is None else last
    lam, P, stable = branch.lam[:last + 1], branch.reaction[:last + 1], branch.stable
    pieces, start = [], 0
    for i in range(1, last + 2):
        if i == last + 1 or stable[i] != stable[start]:
            end = min(i, last)
            pieces.append((lam[start:end + 1], P[start:end + 1], bool(stable[start])))
            start = i
    return pieces


def branch_numbers(trace: Trace) -> dict:
    """Key numbers of a traced branch (docs/theory.md §8), JSON-safe (None where undefined).

    ``near_singular`` lists the near-singular points before the snap-off point (only
    found when the strip traces eigenvalues).
    """
    b = trace.branch
    snap = b.snap_off
    near = [sp for sp in b.special("near-singular")
            if snap is None or sp.arc_length < snap.arc_length]
    return {
        "peak_force": finite_or_none(b.peak_reaction),
        "peak_u": finite_or_none(b.peak_lambda),
        "snap_off_u": None if snap is None else snap.lam,
        "snap_off_force": None if snap is None else snap.reaction,
        "snap_off_kind": None if snap is None else (snap.coincides_with or "stability loss"),
        "snap_off_status": None if snap is None else snap.status,
        "peeling_work": finite_or_none(b.peeling_work),
        "peeling_work_energy": finite_or_none(b.peeling_work_energy),
        "work_relative_difference": finite_or_none(b.work_relative_difference),
        "peeling_work_until": b.peeling_work_until,
        "near_singular": [{"u": sp.lam, "force": sp.reaction, "eigenvalue": sp.eigenvalue}
                          for sp in near],
        "points": len(b),
        "ended_by": trace.ended_by,
        "wall_time": trace.wall_time,
    }


def cell(value):
    """A CSV cell: the number, or "" where it is undefined."""
    return "" if value is None else value


def rounded(values, digits: int = 7) -> list:
    """``values`` as a list of floats rounded to ``digits`` significant digits (curves in
    a JSON summary: the figure needs no more, and the file stays small)."""
    return [float(f"{v:.{digits}g}") for v in np.asarray(values, dtype=float)]


def arm_statics(problem, q, lam) -> dict:
    """Statics of the non-adhesive arm X ∈ [L_c, L]: what its sections carry.

    No adhesion acts on the arm, so every section of it carries exactly what the pulled
    end carries: the force resultant F = N d1 + Q d2 (N = EA Γ1, Q = GA_s Γ2 of (S1) with
    d1 = (cos θ, sin θ), d2 = (−sin θ, cos θ)) equals (0, P), since the end's horizontal
    reaction is zero (frictionless substrate), and the bending moment M = EI κ equals
    P (x(L) − x), the moment of the end force about the section (the end rotation is
    free). Evaluated at the element midpoints with the midpoint rule of the elements.

    Returns
    -------
    dict
        ``horizontal``: max |F_x| / |P|; ``vertical``: max |F_y − P| / |P|;
        ``moment``: max |M − P (x(L) − x)| / (|P| (L − L_c)).
    """
    EA, GA, EI = problem.stiffness
    P = problem.reaction(q, lam)
    u = problem.full_displacement(q, lam).reshape(-1, 3)
    X, le = problem.mesh.X, problem.mesh.element_length
    du = np.diff(u, axis=0) / le
    th = 0.5 * (u[1:, 2] + u[:-1, 2])
    c, s = np.cos(th), np.sin(th)
    N = EA * ((1.0 + du[:, 0]) * c + du[:, 1] * s - 1.0)
    Q = GA * (-(1.0 + du[:, 0]) * s + du[:, 1] * c)
    M = EI * du[:, 2]
    x = X + u[:, 0]
    x_mid = 0.5 * (x[1:] + x[:-1])
    geometry = problem.scene.geometry
    arm = 0.5 * (X[1:] + X[:-1]) > geometry.adhesive_length
    scale = abs(P)
    return {"horizontal": float(np.abs(N * c - Q * s)[arm].max() / scale),
            "vertical": float(np.abs(N * s + Q * c - P)[arm].max() / scale),
            "moment": float(np.abs(M - P * (x[-1] - x_mid))[arm].max()
                            / (scale * (geometry.length - geometry.adhesive_length)))}


def shape_numbers(problem, q, lam, name: str, adhered_gap: float = 1.0) -> dict:
    """What one deformed strip looks like, and its outline to draw.

    Keys: ``u``, ``P``; ``end_rotation_deg`` θ(L); ``peel_front_X`` (see
    :func:`peel_front`, with ``adhered_gap``); ``free_end_x`` and ``free_end_gap`` (the
    free end X = 0 slides on the frictionless substrate); ``min_gap``;
    ``max_abs_rotation_deg``; ``end_x``, ``end_y`` (the pulled end: L and y0 + u by the
    boundary conditions); ``min_curvature_radius`` 1/max κ (the sharpest bend, at the
    peel front); the energies; for u > 0 the statics of the arm (:func:`arm_statics`);
    ``outline`` (to scale, with the point X = L_c).
    """
    x, y, th = problem.deformed_axis(q, lam)
    gaps = problem.lower_face_gaps(q, lam)
    energies = problem.energies(q, lam)
    kappa = np.diff(th) / problem.mesh.element_length
    out = {"name": name, "u": float(lam), "P": float(problem.reaction(q, lam)),
           "end_rotation_deg": math.degrees(th[-1]),
           "peel_front_X": peel_front(problem, q, lam, adhered_gap),
           "free_end_x": float(x[0]), "free_end_gap": float(gaps[0]),
           "min_gap": float(gaps.min()),
           "max_abs_rotation_deg": math.degrees(float(np.abs(th).max())),
           "end_x": float(x[-1]), "end_y": float(y[-1]),
           "min_curvature_radius": finite_or_none(1.0 / np.abs(kappa).max())
           if np.abs(kappa).max() > 0 else None,
           "internal_energy": energies["internal"], "adhesion_energy": energies["adhesion"]}
    if lam > 0:
        out["arm_statics"] = arm_statics(problem, q, lam)
    xs, ys = outline(problem, q, lam)
    lc = int(np.argmin(np.abs(problem.mesh.X - problem.scene.geometry.adhesive_length)))
    out["outline"] = {"x": rounded(xs, 6), "y": rounded(ys, 6),
                      "L_c": [float(x[lc]), float(y[lc])]}
    return out


#: The shapes' legend prints u to this step [nm].
U_PRINT_STEP = 0.01


def force_resolution(branch) -> float:
    """The smallest force [N/m] the shapes' legend tells from zero: the force of a lift
    of half its printed u step (:data:`U_PRINT_STEP`) at the branch's initial stiffness
    (the secant dP/du over its first step). A smaller force belongs to a state whose u
    prints as 0.00 nm; the flat strip's own (the end held at the thick-film gap while the
    finite-h film settles a little higher) is far below it."""
    slope = (branch.reaction[1] - branch.reaction[0]) / (branch.lam[1] - branch.lam[0])
    return abs(float(slope)) * 0.5 * U_PRINT_STEP


def shape_label(name: str, u: float, P: float, resolution: float | None = None) -> str:
    """A shape's legend entry: its name (a shape named for its u, ``u=50``, by that u
    alone), u and P in mN/m; a force below ``resolution`` [N/m] as 0, with the bound."""
    if resolution is not None and abs(P) < resolution:
        force = f"P = 0 (|P| < {1e3 * resolution:.2g} mN/m)"
    else:
        force = f"P = {1e3 * P:.3g} mN/m"
    if name.startswith("u="):
        return f"u = {u:g} nm: {force}"
    return f"{name}: u = {u:.2f} nm, {force}"


def draw_shapes(ax, shapes, title: str, resolution: float | None = None):
    """Draw ``shapes`` (name → :func:`shape_numbers` dict) to scale on ``ax``: filled
    outlines, X = L_c marked by a bar, above a hatched substrate y ≤ 0; legend entries by
    :func:`shape_label` with the force ``resolution`` [N/m]."""
    for i, (name, s) in enumerate(shapes.items()):
        o, color = s["outline"], f"C{i}"
        ax.fill(o["x"], o["y"], color=color, alpha=0.18, lw=0)
        ax.plot(o["x"], o["y"], color=color, lw=1.2,
                label=shape_label(name, s["u"], s["P"], resolution))
        ax.plot(*o["L_c"], "|", color="k", ms=8, mew=1.2)
    x_lo, x_hi = ax.get_xlim()
    ax.axhspan(-12.0, 0.0, facecolor="0.88", edgecolor="0.55", hatch="////", lw=0.0)
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_aspect("equal")
    ax.set(xlim=(min(x_lo, -5.0), max(x_hi, 210.0)), ylim=(-12.0, None),
           xlabel="x (nm)", ylabel="y (nm)", title=title)
    ax.legend(fontsize="small", loc="upper left")
