"""``peelcont run``: trace one scene's branch, write its files, print a summary.

The scene is loaded and validated before anything is created, so bad input leaves no
folder behind. The numba kernels are compiled (or loaded from numba's cache) while the
initial equilibrium is solved, before the continuation's clock starts: ``wall_time`` is
the continuation alone.
"""

from __future__ import annotations

import json
import logging
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from peelcont.api import OutputError, require_checkpoint

log = logging.getLogger(__name__)

#: Keys of the ``--json`` line (SPEC §8 quantities under their user-facing names).
SUMMARY_KEYS = ("status", "peak_force", "peak_u", "snap_off_u", "snap_off_force",
                "peeling_work", "peeling_work_energy", "points", "newton_iterations",
                "wall_time")


def options_from_scene(scene, checkpoint_path=None):
    """The engine's :class:`ContinuationOptions` from a scene's ``[continuation]`` and
    ``[output]`` sections (:meth:`peelcont.scene.Continuation.option_values`; the
    options a scene does not state keep ``ContinuationOptions``'s defaults)."""
    from peelcont.continuation import ContinuationOptions

    o = scene.output
    return ContinuationOptions(
        **scene.continuation.option_values(),
        state_stride=max(o.state_stride, 1),
        checkpoint_every=o.checkpoint_every if checkpoint_path else 0,
        checkpoint_path=str(checkpoint_path) if checkpoint_path else None)


def summarize(branch, problem) -> dict:
    """The run's key numbers (names of SPEC §8, with λ = u for displacement control)."""
    so = branch.snap_off
    last_fold_u, last_fold_adhesion = _last_fold(branch)
    peak_force, peak_u = branch.peak_reaction, branch.peak_lambda
    if problem.control.kind == "load" and len(branch):
        # under a dead load the force is λ itself; its maximum and the displacement there
        i = int(np.argmax(branch.lam))
        peak_force, peak_u = float(branch.lam[i]), float(branch.reaction[i])
    out = {
        "status": branch.status,
        "stop_reason": branch.stop_reason,
        "message": branch.message,
        "control": problem.control.name,
        "peak_force": peak_force,
        "peak_u": peak_u,
        "snap_off_u": None if so is None else so.lam,
        "snap_off_force": None if so is None else so.reaction,
        "snap_off_status": None if so is None else so.status,
        "peeling_work": branch.peeling_work,
        "peeling_work_energy": branch.peeling_work_energy,
        "work_agreement": branch.work_agreement,
        "points": len(branch),
        "newton_iterations": branch.counters.newton_iterations,
        "rejected_steps": branch.counters.rejected_steps,
        "wall_time": branch.wall_time,
        "initial_gap": problem.initial.gap,
        "final_u": float(branch.lam[-1]) if len(branch) else None,
        # how much of the initial adhesion energy is left where the branch ends, and at
        # its last fold (where the last adhered part lets go)
        "adhesion_left_at_end": _adhesion_fraction(branch, -1),
        "last_fold_u": last_fold_u,
        "adhesion_left_at_last_fold": last_fold_adhesion,
        "special_points": [(sp.kind, sp.status, sp.lam, sp.reaction)
                           for sp in branch.special_points],
    }
    from peelcont.model.adequacy import run_report
    from peelcont.model.identity import identity_message
    out["mesh_adequacy"] = run_report(branch, problem.scene, log_warnings=False)
    out["identity_warning"] = identity_message(branch)
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in out.items()}


def _adhesion_fraction(branch, i):
    e = branch.energies.get("adhesion")
    if e is None or len(e) == 0 or e[0] == 0:
        return None
    return float(e[i] / e[0])


def _last_fold(branch):
    folds = branch.special("fold")
    e = branch.energies.get("adhesion")
    if not folds or e is None or not len(e) or e[0] == 0 or not folds[-1].energies:
        return None, None
    f = folds[-1]
    return float(f.lam), float(f.energies["adhesion"] / e[0])


def format_summary(s: dict, problem) -> str:
    c = problem.control
    lines = [f"status: {s['status']} ({s['message']})",
             f"initial gap: {s['initial_gap']:.6f} nm"]

    def num(v, fmt):
        return "—" if v is None else format(v, fmt)

    if c.kind == "load":
        lines.append(f"peak {c.lambda_name} = {num(s['peak_force'], '.6g')} {c.lambda_unit} "
                     f"at {c.reaction_name} = {num(s['peak_u'], '.6g')} {c.reaction_unit}")
    else:
        lines.append(f"peak {c.reaction_name} = {num(s['peak_force'], '.6g')} {c.reaction_unit} "
                     f"at {c.lambda_name} = {num(s['peak_u'], '.6g')} {c.lambda_unit}")
    if s["snap_off_u"] is None:
        lines.append("snap-off: none on the traced branch")
    else:
        lines.append(f"snap-off ({s['snap_off_status']}): {c.lambda_name} = "
                     f"{s['snap_off_u']:.6g} {c.lambda_unit}, {c.reaction_name} = "
                     f"{s['snap_off_force']:.6g} {c.reaction_unit}")
        agree = "agree" if s["work_agreement"] else "DISAGREE"
        lines.append(f"peeling work: {num(s['peeling_work'], '.7g')} nJ/m (integral), "
                     f"{num(s['peeling_work_energy'], '.7g')} nJ/m (energy identity): {agree}")
    if s["last_fold_u"] is not None:
        lines.append(f"last fold at {c.lambda_name} = {s['last_fold_u']:.6g} {c.lambda_unit}, "
                     f"adhesion energy left there: {100 * s['adhesion_left_at_last_fold']:.3g}% "
                     f"of the initial")
    if s["adhesion_left_at_end"] is not None:
        lines.append(f"branch ends at {c.lambda_name} = {s['final_u']:.6g} {c.lambda_unit} "
                     f"({s['stop_reason']}), adhesion energy left: "
                     f"{100 * s['adhesion_left_at_end']:.3g}% of the initial")
    lines.append(f"{s['points']} points, {s['newton_iterations']} Newton iterations, "
                 f"{s['rejected_steps']} rejected steps, {s['wall_time']:.3f} s")
    kinds = {}
    for kind, status, lam, _ in s["special_points"]:
        kinds.setdefault(kind, []).append(f"{lam:.4g}" + ("" if status == "located" else "?"))
    for kind, lams in kinds.items():
        shown = lams if len(lams) <= 8 else lams[:4] + ["…"] + lams[-2:]
        count = "" if len(lams) <= 8 else f" ({len(lams)} in all)"
        lines.append(f"  {kind}: {c.lambda_name} = {', '.join(shown)}{count}")
    return "\n".join(lines)


class _ProgressBar:
    """One self-overwriting status line on a terminal; silent otherwise."""

    def __init__(self, stream=sys.stderr, every=0.1):
        self.stream = stream
        self.enabled = stream.isatty()
        self.every = every
        self.last = 0.0
        self.c = None

    def attach(self, problem):
        self.c = problem.control

    def __call__(self, p):
        if not self.enabled or self.c is None:
            return
        now = time.monotonic()
        if now - self.last < self.every and p.status == "running":
            return
        self.last = now
        state = "stable  " if p.stable else "unstable"
        self.stream.write(f"\r{self.c.lambda_name} = {p.lam:9.4f} {self.c.lambda_unit}  "
                          f"{self.c.reaction_name} = {p.reaction:11.5g} {self.c.reaction_unit}  "
                          f"{state}  step {p.step:8.3g}  points {p.index + 1:6d}")
        self.stream.flush()

    def close(self):
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def _prepare_output(path: Path) -> None:
    if path.exists() and not path.is_dir():
        raise OutputError(f"--out {path}: exists and is not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"--out {path}: cannot create the folder ({exc.strerror})") from None
    if not os.access(path, os.W_OK):
        raise OutputError(f"--out {path}: the folder is not writable")


def run_scene(scene, out=None, *, plot=True, progress=None, resume=False):
    """Trace ``scene`` with :func:`peelcont.api.trace_scene` and (if ``out``) write its
    files. Returns ``(branch, problem, summary)``.

    ``progress`` is called with each accepted point's
    :class:`~peelcont.continuation.Progress`, or, if it has an ``attach`` method, first
    attached to the problem (the terminal progress bar uses that for units).
    """
    from peelcont.api import trace_scene

    traced = trace_scene(scene, out=out, plot=plot, progress=progress, resume=resume)
    return traced.branch, traced.problem, summarize(traced.branch, traced.problem)


def write_plot(branch, problem, path):
    """The branch as a PNG (written atomically)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from peelcont.io import atomic_write_bytes
    import io

    c = problem.control
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    branch.plot(ax=ax)
    ax.set_xlabel(f"{c.lambda_name} [{c.lambda_unit}]")
    ax.set_ylabel(f"{c.reaction_name} [{c.reaction_unit}]")
    ax.set_title(problem.scene.name)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    atomic_write_bytes(path, buf.getvalue())


def run_command(args) -> int:
    from peelcont.scene import load_scene

    scene = load_scene(args.scene, args.overrides)
    out = Path(args.out) if args.out else Path(scene.name)
    if args.resume:
        require_checkpoint(out / f"{scene.name}.checkpoint")
    _prepare_output(out)
    bar = _ProgressBar()
    t0 = time.perf_counter()
    try:
        branch, problem, summary = run_scene(
            scene, out, plot=scene.output.plot and not args.no_plot,
            progress=bar, resume=args.resume)
    finally:
        bar.close()
    log.info("run took %.2f s including compilation", time.perf_counter() - t0)
    print(format_summary(summary, problem))
    print(f"wrote {out}/{scene.name}.{{npz,csv,json,scene.toml"
          f"{',png' if scene.output.plot and not args.no_plot else ''}}}")
    if args.json:
        print(json.dumps(summary, allow_nan=False))
    if branch.status == "interrupted":
        return 130
    if getattr(args, "strict", False):
        from peelcont.model.identity import identity_message
        msg = identity_message(branch)
        if msg is not None:  # --strict: the warning is an error (the files stay written)
            print(f"peelcont: error: {msg}", file=sys.stderr)
            return 1
    return 0 if branch.status == "finished" else 1
