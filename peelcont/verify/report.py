"""Results of ``peelcont verify``: per state, per check, and the verdict."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from peelcont.verify.finite_difference import EntryError

_COMPONENT = ("u_x", "u_y", "θ")


def _num(x):
    """A float for JSON: None where not finite."""
    return float(x) if x is not None and math.isfinite(x) else None


def dof_name(i: int) -> str:
    """``node 12 u_y`` for global DOF 37."""
    return f"node {i // 3} {_COMPONENT[i % 3]}"


@dataclass(frozen=True)
class Check:
    """One check at one state.

    Attributes
    ----------
    name : str
        ``gradient`` (R against the difference of Π), ``tangent`` (K against the
        difference of R, every entry, also outside the band), ``dR/dλ`` (∂R/∂λ
        against the difference of the free residual in λ), ``restriction`` (the
        engine's free R and K against the full ones restricted).
    part : str
        ``total`` (beam and adhesion), ``adhesion`` (alone) or ``free`` (the
        engine's system).
    worst : EntryError
        The worst entry; rows and columns are global DOFs.
    tolerance : float
    outside_band : bool
        The worst tangent entry lies outside the band.
    """

    name: str
    part: str
    worst: EntryError
    tolerance: float
    outside_band: bool = False

    @property
    def passed(self) -> bool:
        return math.isfinite(self.worst.error) and self.worst.error <= self.tolerance

    def entry(self) -> str:
        """Where the worst entry is, in words."""
        w = self.worst
        if self.name == "gradient":
            return f"row {dof_name(w.row)}" if w.row >= 0 else "-"
        if self.name == "dR/dλ":
            return f"row {dof_name(w.row)}, column λ" if w.row >= 0 else "-"
        if w.row < 0:
            return "-"
        if w.column < 0:
            return f"row {dof_name(w.row)} (residual)"
        where = " (outside the band)" if self.outside_band else ""
        return f"row {dof_name(w.row)}, column {dof_name(w.column)}{where}"

    def summary(self) -> dict:
        w = self.worst
        return {"check": self.name, "part": self.part,
                "error": _num(w.error), "row": w.row, "column": w.column,
                "step": _num(w.step),
                "entry": self.entry(), "tolerance": self.tolerance, "passed": self.passed}


@dataclass(frozen=True)
class StateReport:
    """All checks at one state.

    Attributes
    ----------
    name, kind : str
        ``initial``, ``branch-<i>`` (point i of the branch) or a stress state's name;
        kind ``initial``, ``branch`` or ``stress``.
    lam : float
    exercised : peelcont.verify.states.Exercised
    checks : list of Check
    admissible : bool
        False: the state itself penetrates or a kernel is not finite there (nothing
        could be checked; the state fails).
    """

    name: str
    kind: str
    lam: float
    exercised: object
    checks: list = field(default_factory=list)
    admissible: bool = True

    @property
    def passed(self) -> bool:
        return self.admissible and all(c.passed for c in self.checks)

    def worst(self) -> Check | None:
        """The check with the largest error relative to its tolerance."""
        def ratio(c):
            e = c.worst.error
            return math.inf if not math.isfinite(e) else e / c.tolerance
        return max(self.checks, key=ratio) if self.checks else None

    def line(self) -> str:
        """The one-line verdict."""
        verdict = "pass" if self.passed else "FAIL"
        head = f"{verdict:4s} {self.name:22s} λ={self.lam:<11.5g}"
        if not self.admissible:
            return f"{head} state not admissible (a quadrature point penetrates or a " \
                   f"kernel is not finite): {self.exercised.describe()}"
        by = {(c.name, c.part): c.worst.error for c in self.checks}

        def f(key):
            e = by.get(key)
            return "-" if e is None else ("inf" if not math.isfinite(e) else f"{e:.1e}")

        text = (f"{head} grad {f(('gradient', 'total'))}/{f(('gradient', 'adhesion'))} "
                f"K {f(('tangent', 'total'))}/{f(('tangent', 'adhesion'))} "
                f"dR/dλ {f(('dR/dλ', 'free'))}  [{self.exercised.describe()}]")
        if not self.passed:
            bad = [c for c in self.checks if not c.passed]
            text += "; " + "; ".join(
                f"{c.name} ({c.part}) {c.worst.error:.2e} > {c.tolerance:g} at {c.entry()}"
                for c in bad)
        return text

    def summary(self) -> dict:
        ex = self.exercised
        return {"state": self.name, "kind": self.kind, "lambda": _num(self.lam),
                "passed": self.passed, "admissible": self.admissible,
                "min_gap_r0": _num(ex.min_gap_r0),
                "below_equilibrium_points": ex.below_equilibrium,
                "max_rotation_deg": _num(ex.max_rotation_deg),
                "stretch": [_num(x) for x in ex.stretch],
                "series_points": ex.series_points, "cutoff_skipped_points": ex.skipped_points,
                "cutoff_margin_nm": _num(ex.cutoff_margin),
                "checks": [c.summary() for c in self.checks]}


@dataclass(frozen=True)
class VerifyReport:
    """Every state's checks and the verdict of ``peelcont verify``.

    Attributes
    ----------
    scene : str
    n_dofs, n_free : int
    steps : tuple of float
        Relative FD steps η.
    tolerance : float
    branch : str
        Where the branch states come from (``traced: <status>``, ``saved: DIR`` or
        ``none``).
    states : list of StateReport
    points : int
        Branch states asked for (fewer are checked if the branch has fewer points).
    stopped_short : bool
        Whether the traced branch stopped before the end of the scene's run (failed, or
        the step bound): its states may not reach the hard part of the branch.
    """

    scene: str
    n_dofs: int
    n_free: int
    steps: tuple
    tolerance: float
    branch: str
    states: list
    points: int = 0
    stopped_short: bool = False

    @property
    def branch_states(self) -> int:
        return sum(s.kind == "branch" for s in self.states)

    def _shortfall(self) -> str:
        n = self.branch_states
        if n < self.points:
            return f"; only {n} of {self.points} branch states (branch {self.branch})"
        if self.stopped_short:  # (a wrong tangent can make a trace stop short)
            return f"; branch {self.branch}"
        return ""

    @property
    def passed(self) -> bool:
        return bool(self.states) and all(s.passed for s in self.states)

    def failures(self) -> list:
        """(state, check) of every failed check (and inadmissible states, check None)."""
        out = []
        for s in self.states:
            if not s.admissible:
                out.append((s, None))
            out += [(s, c) for c in s.checks if not c.passed]
        return out

    def worst(self):
        """(state, check) with the largest error relative to its tolerance."""
        best, key = None, -1.0
        for s in self.states:
            c = s.worst()
            if c is None:
                continue
            e = c.worst.error
            r = math.inf if not math.isfinite(e) else e / c.tolerance
            if r > key:
                best, key = (s, c), r
        return best

    def verdict(self) -> str:
        n = len(self.states)
        if self.passed:
            s, c = self.worst()
            return (f"verify {self.scene}: pass ({n} states; worst {c.name} ({c.part}) "
                    f"{c.worst.error:.1e} <= {c.tolerance:g} at {s.name}, {c.entry()})"
                    f"{self._shortfall()}")
        fails = self.failures()
        if not fails:
            return f"verify {self.scene}: FAIL (no state checked)"
        s, c = fails[0]
        first = ("state not admissible" if c is None else
                 f"{c.name} ({c.part}) {c.worst.error:.2e} > {c.tolerance:g} at {c.entry()}")
        bad = len({id(st) for st, _ in fails})
        return (f"verify {self.scene}: FAIL ({bad} of {n} states; first: {first}, state "
                f"{s.name}){self._shortfall()}")

    def format(self) -> str:
        head = (f"verify {self.scene}: {self.n_dofs} DOFs ({self.n_free} free), branch "
                f"{self.branch}; central differences at η = "
                f"{', '.join(f'{e:g}' for e in self.steps)}, tolerance {self.tolerance:g} "
                "(errors: total/adhesion part)")
        return "\n".join([head, *(s.line() for s in self.states), self.verdict()])

    def summary(self) -> dict:
        worst = self.worst()
        w = None
        if worst is not None:
            s, c = worst
            w = {"state": s.name, **c.summary()}
        return {"scene": self.scene, "verdict": "pass" if self.passed else "fail",
                "passed": self.passed, "n_dofs": self.n_dofs, "n_free": self.n_free,
                "steps": list(self.steps), "tolerance": self.tolerance,
                "branch": self.branch, "branch_states": self.branch_states,
                "branch_states_asked": self.points, "stopped_short": self.stopped_short,
                "worst": w,
                "failures": [{"state": s.name, **(c.summary() if c else
                                                   {"check": "admissible"})}
                             for s, c in self.failures()],
                "states": [s.summary() for s in self.states]}
