"""``peelcont run``: trace one scene's branch, write its files, print a summary.

The scene is loaded and validated before anything is created, so bad input leaves no
folder behind. The numba kernels are compiled (or loaded from numba's cache) while the
initial equilibrium is solved, before the continuation's clock starts: ``wall_time`` is
the continuation alone and ``compile_time`` numba's compilation (0 on a warm cache).

SIGINT, SIGTERM and SIGHUP stop the run after the step under way (partial branch and
checkpoint written, a line saying how to resume); a write that fails stops it with one
line, the summary of what was computed and the last good checkpoint kept. The default
output folder is the scene's name followed by the overrides that changed it
(``gecko-E20``), so runs of different scenes do not overwrite each other.
"""

from __future__ import annotations

import json
import logging
import math
import re
import shlex
import sys
import time
from pathlib import Path

import numpy as np

from peelcont.api import OutputError

log = logging.getLogger(__name__)

#: Keys of the ``--json`` line (docs/theory.md §8 quantities under their user-facing names).
SUMMARY_KEYS = ("status", "peak_force", "peak_u", "snap_off_u", "snap_off_force",
                "peeling_work", "peeling_work_energy", "points", "newton_iterations",
                "wall_time", "compile_time")

#: What λ and the reaction are under each control, as the summary's names call them.
QUANTITIES = {"displacement": ("u", "force"), "force": ("force", "u"),
              "rotation": ("rotation", "moment")}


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


def summarize(branch, problem, *, wall_time=None, compile_time=0.0) -> dict:
    """The run's key numbers (names of theory §8), each named by what it is under the
    problem's control: under displacement control λ is the end displacement ``u`` and the
    reaction a ``force``, under force control the other way round, under rotation control
    a ``rotation`` and a ``moment``. Keys that name a quantity the control does not have
    (``snap_off_u`` under rotation control) are None; ``snap_off_lambda`` and
    ``snap_off_reaction`` are there under every control."""
    so = branch.snap_off
    lam_q, reac_q = QUANTITIES.get(problem.control.name, ("lambda", "reaction"))
    n = len(branch)
    fold = _last_fold(branch)
    out = {
        "status": branch.status,
        "stop_reason": branch.stop_reason,
        "message": branch.message,
        "control": problem.control.name,
        "lambda_quantity": lam_q,
        "reaction_quantity": reac_q,
    }
    for q in ("force", "u", "moment", "rotation"):
        out[f"peak_{q}"] = None
        out[f"snap_off_{q}"] = None
        out[f"final_{q}"] = None
        out[f"last_fold_{q}"] = None

    def put(prefix, lam, reaction):
        out[f"{prefix}_{lam_q}"] = lam
        out[f"{prefix}_{reac_q}"] = reaction

    if problem.control.kind == "load" and n:
        # under a dead load the force is λ itself: its maximum and the displacement there
        i = int(np.argmax(branch.lam))
        put("peak", float(branch.lam[i]), float(branch.reaction[i]))
    elif n:
        put("peak", float(branch.peak_lambda), float(branch.peak_reaction))
    if so is not None:
        put("snap_off", float(so.lam), float(so.reaction))
    if n:
        put("final", float(branch.lam[-1]), float(branch.reaction[-1]))
    if fold[0] is not None:
        put("last_fold", fold[0], fold[1])
    out.update({
        "snap_off_lambda": None if so is None else float(so.lam),
        "snap_off_reaction": None if so is None else float(so.reaction),
        "snap_off_status": None if so is None else so.status,
        "peeling_work": branch.peeling_work,
        "peeling_work_energy": branch.peeling_work_energy,
        "work_agreement": branch.work_agreement,
        "work_relative_difference": branch.work_relative_difference,
        "points": n,
        "newton_iterations": branch.counters.newton_iterations,
        "rejected_steps": branch.counters.rejected_steps,
        # every work counter of the run (linearizations, location solves, ripples, ...)
        "counters": branch.counters.to_dict(),
        "wall_time": branch.wall_time if wall_time is None else wall_time,
        "compile_time": compile_time,
        "initial_gap": problem.initial.gap,
        # how much of the initial adhesion energy is left where the branch ends, and at
        # its last fold (where the last adhered part lets go)
        "adhesion_left_at_end": _adhesion_fraction(branch, -1),
        "adhesion_left_at_last_fold": fold[2],
        "special_points": [(sp.kind, sp.status, sp.lam, sp.reaction)
                           for sp in branch.special_points],
    })
    from peelcont.model.adequacy import run_report
    from peelcont.model.identity import identity_message
    out["mesh_adequacy"] = run_report(branch, problem.scene, log_warnings=False)
    out["identity_warning"] = identity_message(branch, problem=problem)
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in out.items()}


def _adhesion_fraction(branch, i):
    e = branch.energies.get("adhesion")
    if e is None or len(e) == 0 or e[0] == 0:
        return None
    return float(e[i] / e[0])


def _last_fold(branch):
    """(λ, reaction, adhesion fraction) at the last fold, or Nones."""
    folds = branch.special("fold")
    e = branch.energies.get("adhesion")
    if not folds or e is None or not len(e) or e[0] == 0 or not folds[-1].energies:
        return None, None, None
    f = folds[-1]
    return float(f.lam), float(f.reaction), float(f.energies["adhesion"] / e[0])


def format_summary(s: dict, problem) -> str:
    """The summary as the text ``peelcont run`` prints: what a run found, and what it
    did not (no snap-off, peeling works that disagree or were not computed)."""
    c = problem.control
    lam_q, reac_q = s["lambda_quantity"], s["reaction_quantity"]
    lines = [f"status: {s['status']} ({s['message']})",
             f"initial gap: {s['initial_gap']:.6f} nm"]

    def num(v, fmt):
        return "—" if v is None else format(v, fmt)

    def at(prefix):
        return (f"{c.lambda_name} = {num(s[f'{prefix}_{lam_q}'], '.6g')} {c.lambda_unit}",
                f"{c.reaction_name} = {num(s[f'{prefix}_{reac_q}'], '.6g')} {c.reaction_unit}")

    lam_text, reac_text = at("peak")
    if c.kind == "load":
        lines.append(f"peak {lam_text} at {reac_text}")
    else:
        lines.append(f"peak {reac_text} at {lam_text}")
    if s["snap_off_lambda"] is None:
        lines.append("snap-off: none on the traced branch (no loss of stability found)")
    else:
        lam_text, reac_text = at("snap_off")
        lines.append(f"snap-off ({s['snap_off_status']}): {lam_text}, {reac_text}")
    if s["peeling_work"] is None and s["peeling_work_energy"] is None:
        lines.append("peeling work: not computed (it needs a snap-off point)")
    else:
        from peelcont.model.identity import IDENTITY_TOLERANCE

        rel = s.get("work_relative_difference")
        if not s["work_agreement"]:
            agree = "DISAGREE (work_agreement: false; refine max_lambda_step or the mesh)"
        elif s.get("identity_warning"):  # within work_tolerance, not within the identity's
            agree = (f"off by {rel:.2e} relative, above the identity's "
                     f"{IDENTITY_TOLERANCE:g} (see the warning)")
        else:
            agree = "agree"
        lines.append(f"peeling work: {num(s['peeling_work'], '.7g')} nJ/m (integral), "
                     f"{num(s['peeling_work_energy'], '.7g')} nJ/m (energy identity): {agree}")
    if s[f"last_fold_{lam_q}"] is not None:
        lines.append(f"last fold at {at('last_fold')[0]}, adhesion energy left there: "
                     f"{100 * s['adhesion_left_at_last_fold']:.3g}% of the initial")
    if s["adhesion_left_at_end"] is not None:
        lines.append(f"branch ends at {at('final')[0]} ({s['stop_reason'] or s['status']}), adhesion "
                     f"energy left: {100 * s['adhesion_left_at_end']:.3g}% of the initial")
    mesh = s.get("mesh_adequacy") or {}
    est, target = mesh.get("estimated_error"), mesh.get("target_error")
    if est is not None and target is not None and est > target and mesh.get("adequate"):
        # (an inadequate mesh has had its warning before the run)
        lines.append(f"mesh: {mesh['elements']} elements, for which the mesh rule "
                     f"estimates W to {est:.1e} (target {target:g}; mesh.elements = "
                     f"\"auto\" gives {mesh['elements_for_target']}, docs/mesh.md)")
    compile_text = (f", {s['compile_time']:.1f} s compiling the kernels"
                    if s.get("compile_time") else "")
    lines.append(f"{s['points']} points, {s['newton_iterations']} Newton iterations, "
                 f"{s['rejected_steps']} rejected steps, {s['wall_time']:.3f} s"
                 f"{compile_text}")
    kinds = {}
    for kind, status, lam, _ in s["special_points"]:
        kinds.setdefault(kind, []).append(f"{lam:.4g}" + ("" if status == "located" else "?"))
    for kind, lams in kinds.items():
        shown = lams if len(lams) <= 8 else lams[:4] + ["…"] + lams[-2:]
        count = "" if len(lams) <= 8 else f" ({len(lams)} in all)"
        lines.append(f"  {kind}: {c.lambda_name} = {', '.join(shown)}{count}")
    return "\n".join(lines)


class _ProgressBar:
    """Progress on stderr: one self-overwriting status line on a terminal, else (a batch
    job's log) one line every :attr:`log_every` seconds; a notice when the kernels are
    being compiled."""

    #: Seconds between two progress lines when stderr is not a terminal.
    log_every = 10.0

    def __init__(self, stream=None, every=0.1):
        self.stream = sys.stderr if stream is None else stream
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.enabled = self.tty
        self.every = every
        self.t0 = time.monotonic()
        self.last = self.t0
        self.c = None
        self.drawn = False

    def attach(self, problem):
        self.c = problem.control
        self.t0 = self.last = time.monotonic()

    def compiling(self):
        self._line("peelcont: compiling the numba kernels (a cold cache: once after an "
                   "install or a code change; later runs load them in a second)…")

    def _line(self, text):
        if self.drawn:
            self.stream.write("\n")
            self.drawn = False
        self.stream.write(text + "\n")
        self.stream.flush()

    def __call__(self, p):
        if self.c is None:
            return
        now = time.monotonic()
        c = self.c
        if not self.tty:
            if now - self.last >= self.log_every:
                self.last = now
                self._line(f"peelcont: progress: {p.index + 1} points, {c.lambda_name} = "
                           f"{p.lam:.6g} {c.lambda_unit}, {c.reaction_name} = "
                           f"{p.reaction:.6g} {c.reaction_unit}, "
                           f"{'stable' if p.stable else 'unstable'}, {now - self.t0:.0f} s")
            return
        if now - self.last < self.every and p.status == "running":
            return
        self.last = now
        state = "stable  " if p.stable else "unstable"
        self.stream.write(f"\r{c.lambda_name} = {p.lam:9.4f} {c.lambda_unit}  "
                          f"{c.reaction_name} = {p.reaction:11.5g} {c.reaction_unit}  "
                          f"{state}  step {p.step:8.3g}  points {p.index + 1:6d}")
        self.stream.flush()
        self.drawn = True

    def close(self):
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()
            self.drawn = False


def run_scene(scene, out=None, *, plot=True, progress=None, resume=False):
    """Trace ``scene`` with :func:`peelcont.api.trace_scene` and (if ``out``) write its
    files. Returns ``(branch, problem, summary)``.

    ``progress`` is called with each accepted point's
    :class:`~peelcont.continuation.Progress`, or, if it has an ``attach`` method, first
    attached to the problem (the terminal progress bar uses that for units).
    """
    from peelcont.api import trace_scene

    traced = trace_scene(scene, out=out, plot=plot, progress=progress, resume=resume)
    return traced.branch, traced.problem, summarize_traced(traced)


def summarize_traced(traced) -> dict:
    """:func:`summarize` of a :class:`~peelcont.api.TracedScene`, with its stepping and
    compile times."""
    return summarize(traced.branch, traced.problem, wall_time=traced.wall_time,
                     compile_time=traced.compile_time)


def plot_title(name: str, changed=()) -> str:
    """A figure's title: the scene's name and the keys that differ from it."""
    if not changed:
        return name
    from peelcont.scene.toml_literal import toml_literal
    parts = [f"{key} = {toml_literal(value)}" for key, value in changed]
    lines, line = [], name + ":"
    for part in parts:
        if len(line) + len(part) > 70 and line:
            lines.append(line)
            line = "  " + part
        else:
            line = f"{line} {part}" if line.endswith(":") else f"{line}, {part}"
    lines.append(line)
    return "\n".join(lines)


def write_plot(branch, problem, path, *, changed=(), identity=None):
    """The branch as a PNG (written atomically); its title names the scene and the keys
    that differ from it, its metadata the scene's hash and the code version."""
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
    ax.set_title(plot_title(problem.scene.name, changed), fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    metadata = {"Software": (identity or {}).get("code_version", "peelcont")}
    if identity:
        metadata["Description"] = f"scene sha256 {identity.get('scene_sha256')}"
    fig.savefig(buf, format="png", metadata=metadata)
    plt.close(fig)
    atomic_write_bytes(path, buf.getvalue())


#: Longest default output folder name; longer override lists are named by their hash.
MAX_FOLDER_NAME = 80


def default_out(scene, changed=()) -> Path:
    """The default output folder: the scene's name, then each key the overrides changed
    as its last part and value (``gecko-E20``, ``gecko-E20-elements600``)."""
    if not changed:
        return Path(scene.name)
    from peelcont.scene.toml_literal import toml_literal
    parts = []
    for key, value in changed:
        if isinstance(value, str):
            text = value
        elif isinstance(value, float):
            text = format(value, ".12g")
        else:
            text = toml_literal(value)
        parts.append(key.rsplit(".", 1)[-1] + re.sub(r"[^A-Za-z0-9._+-]+", "_", text))
    name = "-".join([scene.name, *parts])
    if len(name) > MAX_FOLDER_NAME:
        from peelcont.provenance import scene_hash
        name = f"{scene.name}-{scene_hash(scene)[:10]}"
    return Path(name)


#: Exit status after each stop signal (128 + its number, as a shell reports it).
SIGNAL_EXIT = {"SIGINT": 130, "SIGHUP": 129, "SIGTERM": 143}


def _resume_command(args, out: Path) -> str:
    argv = ["peelcont", "run"]
    if args.scene is not None:
        argv.append(str(args.scene))
    for o in args.overrides:
        argv += ["--set", o]
    argv += ["--out", str(out)]
    if getattr(args, "no_plot", False):
        argv.append("--no-plot")
    return shlex.join([*argv, "--resume"])


def _say(text):
    print(f"peelcont: {text}", file=sys.stderr, flush=True)


def run_command(args) -> int:
    from peelcont import interrupts
    from peelcont.api import changed_keys, trace_scene
    from peelcont.scene import load_scene
    from peelcont.scene.advice import scene_warnings

    scene = load_scene(args.scene, args.overrides)
    changed = changed_keys(args.scene, args.overrides, scene)
    out = Path(args.out) if args.out else default_out(scene, changed)
    if args.out and len(str(out)) > 4096:
        raise OutputError(f"--out: {len(str(out))} characters, longer than a path can be")
    for warning in scene_warnings(scene):
        _say(f"warning: {warning}")
    plot = scene.output.plot and not args.no_plot
    bar = _ProgressBar()
    t0 = time.perf_counter()
    # the handlers stay until the last line is printed: a signal after the stepping (the
    # files are being written) is noted and the run ends normally, never half-printed
    with interrupts.handled():
        try:
            traced = trace_scene(args.scene, args.overrides, out=out, plot=plot,
                                 progress=bar, resume=args.resume,
                                 force=getattr(args, "force", False), compile_ahead=True)
        except KeyboardInterrupt as exc:
            bar.close()
            name = getattr(exc, "signal_name", "SIGINT")
            _say(f"interrupted by {name} before the continuation started: nothing computed, "
                 f"nothing written")
            return SIGNAL_EXIT.get(name, 130)
        finally:
            bar.close()
        with interrupts.deferring():
            return _report(args, traced, out, plot, t0)


def _report(args, traced, out, plot, t0) -> int:
    scene = traced.scene
    log.info("run took %.2f s including compilation", time.perf_counter() - t0)
    branch, problem = traced.branch, traced.problem
    summary = summarize_traced(traced)
    print(format_summary(summary, problem), flush=True)
    if traced.write_error is None:
        print(f"wrote {out}/{scene.name}.{{npz,csv,json,scene.toml"
              f"{',png' if plot and len(branch) > 1 else ''}}}")
    if args.json:
        print(json.dumps(summary, allow_nan=False))
    checkpoint = out / f"{scene.name}.checkpoint"
    if traced.write_error is not None:
        kept = (f"the last good checkpoint {checkpoint} is kept: free space (or fix the "
                f"folder) and resume with: {_resume_command(args, out)}"
                if checkpoint.exists() else "no checkpoint was written yet")
        _say(f"error: {traced.write_error}; stopped after {len(branch)} points; {kept}")
        return 1
    if traced.stop_signal is not None:
        _say(f"interrupted by {traced.stop_signal} after {len(branch)} points: the partial "
             f"branch is in {out}/ and its checkpoint in {checkpoint}; resume with: "
             f"{_resume_command(args, out)}")
        return SIGNAL_EXIT.get(traced.stop_signal, 130)
    if branch.status == "interrupted":
        return 130
    if getattr(args, "strict", False) and summary["identity_warning"] is not None:
        from peelcont.model.identity import IDENTITY_TOLERANCE

        # --strict: the warning (already on stderr) is an error; the files stay written
        print(f"peelcont: error: --strict: the energy identity is off by "
              f"{summary['work_relative_difference']:.2e} relative (> "
              f"{IDENTITY_TOLERANCE:g})", file=sys.stderr)
        return 1
    return 0 if branch.status == "finished" else 1
