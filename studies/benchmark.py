"""Performance benchmark of issue 6: where a branch's time goes, against the peer and the floor.

Not a figure of the paper: the table behind the README's performance section. Every
number is measured on this machine in one invocation, warm (the numba cache populated
and the kernels loaded) unless the row says otherwise, as the median over
``repeats`` runs (``long_repeats`` for the runs that take seconds). Each part:

*Per Newton iteration* (gecko scene, :attr:`Settings.elements`, states sampled along the
stable part of the E0 branch). The engine's unit of work is one linearize–factor–solve
cycle: every call of ``problem.linearize`` is followed by one LDLᵀ of K_qq and one
bordered solve (a Newton correction; at the accepted iterate also the tangent, from the
same factor), so the engine's time per iteration is its wall time over
``counters.linearizations`` of the
snap-off branch without eigenvalues. The parts are timed call by call with the
production functions, in rounds interleaved with those traces (so that the load of a
shared machine falls on all alike; differences are taken round by round):

- assembly, beam: ``assemble_full`` of the scene with ``adhesion.cutoff`` so small
  (:data:`NO_ADHESION_CUTOFF`) that no quadrature point is evaluated (each point's gap
  is still computed, so that little stays in this row); adhesion: the full assembly
  minus that;
- extraction: ``linearize`` minus ``assemble_full`` (the state scattered to all
  DOFs, restriction to the free DOFs, the column ∂R/∂λ and max|R|);
- factorization: ``factor_symmetric_banded``, the numba LDLᵀ. The inertia comes with it
  (Sylvester: the negative pivots are counted while factoring), so it costs nothing
  extra; the row *inertia* shows what an independent count (LAPACK bisection,
  ``count_negative_eigenvalues``) would cost instead;
- bordered solve: ``solve_bordered`` as the corrector calls it (both right-hand sides,
  R and ∂R/∂λ, in one fused sweep over the factor);
- energies: the engine's copy of the record's energies once per converged point (Π_int
  and Π_c come with every linearization's assembly; what is left is the dict), shown
  per iteration (times points / linearizations);
- eigenvalues, per call: the 3 lowest by shift-invert Lanczos (``lowest_eigenvalues``,
  what the engine uses) and by LAPACK (``eigenvalue_range``); their share of the
  default branch is (wall with 3 eigenvalues − wall with none) / eigen solves;
- Python overhead: the engine's time per iteration minus assembly, extraction,
  factorization, bordered solve and energies (predictor and vector arithmetic in numpy,
  step control, events, bookkeeping).

*Gecko branch*: the default scene (300 elements, Δu ≤ 0.25 nm) to snap-off
(``continuation.stop="snap-off"``) and to the end of the whole branch (the scene's
stop), with the default 3 eigenvalues per point and with none
(``n_eigenvalues=0``): time = problem set-up and initial equilibrium plus the
continuation (``branch.wall_time``, also shown alone), points, Newton iterations.

*Table 1 set*: the 8 branches E/E0 = 0.1 … 1e4 to snap-off, mapped over a pool of 1 and
of 2 worker processes (``fork``, started and warmed before the clock starts; the
start-up is shown separately): wall time of the whole set.

*Start-up*: a fresh interpreter (a subprocess) imports peelcont, builds the default
problem and traces its branch to snap-off; cold with ``NUMBA_CACHE_DIR`` an empty
temporary folder (every kernel compiles), warm with the same folder populated. Like
``peelcont run`` it first calls :func:`peelcont.compilation.compile_ahead`, which on
the cold cache compiles in two processes (and on the warm one does nothing). The
time is the subprocess's wall time, interpreter start included.

*Peak memory*: the high-water mark of the resident set (``VmHWM``; ``ru_maxrss`` where
``/proc`` is missing) of a subprocess that traces the default branch to snap-off at 300
and 3000 elements, with the marks of the bare interpreter, after import and after
set-up, and the bytes of the states the branch keeps (``output.state_stride = 1``: every
point's q, held once: the branch's array is the history's own store).

*Scaling*: time per point of the default scene up to u = :attr:`Settings.scaling_u_max`
at 100, 300, 1000 and 3000 elements; the ratio to linear is
(t(N)/N) / (t(N₀)/N₀) with N₀ the smallest mesh (1: linear; below 1: a fixed cost per
point is being amortized; above 1: worse than linear), per point and per iteration (a
coarse mesh needs more Newton iterations per point).

*Peer*: :func:`benchmark_peer.run_peer` (lambdify, vectorized numpy, ``solve_banded``,
plain Newton at Δu = 0.25 nm) over the stable part of the E0 curve, u ≤ 60 nm, and the
production engine over the same range (``continuation.lambda_max=60``,
``stop="lambda_max"``), with 3 eigenvalues per point and with none: the ratio of their
times per converged point (the peer's lambdify is paid once and excluded).

*Floor*: flops of one Newton iteration (assembly, banded LDLᵀ, two solves;
:func:`benchmark_floor.newton_iteration_flops`) over the measured single-core rate of
that operation mix (:func:`benchmark_floor.measured_flop_rate`), against the engine's
time per iteration and against the numerical parts alone.

*Targets* of issue 6, each reported met or not met with its number and, beside it,
the measurement that bounds it (mostly: the same iterations, each at the floor).
``--quick`` uses
smaller meshes and fewer repeats: its numbers check the machinery, not the targets, so
its target rows say ``quick`` instead.

Run (from a source checkout: the peer needs its ``symbolic`` package, and this is a
developer's tool, not a study): ``python studies/benchmark.py [--quick]
[--out DIR]``; prints the table, writes ``benchmark.json`` (the table as rows, the key
numbers, the machine), ``benchmark.csv`` (the table) and ``benchmark.png`` (the split
of an iteration and the scaling) to ``studies/output``.
"""

from __future__ import annotations

import concurrent.futures
import datetime
import json
import logging
import math
import multiprocessing
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

# The peer derives its expressions with the repository's ``symbolic`` package, which is
# not installed: the repository root must be importable (appended, so the installed
# peelcont keeps precedence).
_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:
    sys.path.append(_ROOT)

from peelcont.studies._common import (figure, output_dir, write_csv, write_json,  # noqa: E402
                                      write_png)
from studies.benchmark_floor import measured_flop_rate, newton_iteration_flops  # noqa: E402
from studies.benchmark_peer import DU as PEER_DU  # noqa: E402
from studies.benchmark_peer import run_peer  # noqa: E402

log = logging.getLogger(__name__)

#: Default output folder: ``studies/output`` of the checkout.
OUTPUT = Path(__file__).resolve().parent / "output"

NAME = "benchmark"

#: The scene every measurement starts from (docs/theory.md §3).
SCENE = "gecko"
#: Override that ends a branch at its snap-off point.
SNAP_OFF = 'continuation.stop="snap-off"'
#: ``adhesion.cutoff`` [nm] below every gap: the assembly then evaluates no adhesion.
NO_ADHESION_CUTOFF = 1e-9
#: Eigenvalues per point of the default scene (``continuation.eigenvalues``).
DEFAULT_EIGENVALUES = 3
#: E/E0 of Fig 8a and Table 1 (docs/theory.md §10).
TABLE1_RATIOS = (0.1, 0.3, 1.0, 3.0, 10.0, 100.0, 1e3, 1e4)
#: Worker counts of the Table 1 set.
WORKERS = (1, 2)
#: Start method of the worker pool: ``fork`` shares the parent's loaded kernels, and
#: it is the only one that can pickle this module's functions by reference when the
#: module is loaded by ``peelcont study`` under a private name.
START_METHOD = "fork"
#: End of the peer comparison [nm]: the stable part of the E0 curve (see
#: :data:`benchmark_peer.U_MAX`).
PEER_U_MAX = 60.0
#: Mesh of the warm-up branch that loads the kernels before anything is timed.
WARM_UP_ELEMENTS = 40


@dataclass(frozen=True)
class Settings:
    """Sizes and repeats of one benchmark run.

    Parameters
    ----------
    repeats, long_repeats : int
        Runs per median: of the measurements that take up to a second or two, and of
        those that take several seconds (the whole branch, the Table 1 set, cold start).
    elements : int
        Mesh of the gecko branches, the split of an iteration, start-up and the floor.
    micro_rounds, calls : int
        Interleaved rounds of the parts of an iteration after each of the ``repeats``
        traces of the engine, and calls per part and round (a tenth of them for the
        slow LAPACK calls).
    sample_states : int
        States along the stable branch that the parts are timed at (cycled, so that
        ``linearize``'s cache never hits).
    table1_elements : int
        Mesh of the Table 1 branches.
    memory_elements, scaling_elements : tuple of int
        Meshes of the peak-memory and scaling rows.
    scaling_u_max : float
        End of the scaling branches [nm].
    peer_elements : int
        Mesh of the peer comparison.
    peer_u_max : float
        End of the peer comparison [nm].
    floor_repeats, floor_peak_sweeps, floor_mix_sweeps : int
        Arguments of :func:`benchmark_floor.measured_flop_rate`.
    """

    repeats: int
    long_repeats: int
    elements: int
    micro_rounds: int
    calls: int
    sample_states: int
    table1_elements: int
    memory_elements: tuple
    scaling_elements: tuple
    scaling_u_max: float
    peer_elements: int
    peer_u_max: float
    floor_repeats: int
    floor_peak_sweeps: int
    floor_mix_sweeps: int

    def __post_init__(self):
        if (min(self.repeats, self.long_repeats, self.micro_rounds, self.calls) < 1
                or self.sample_states < 2):
            raise ValueError("repeats, long_repeats, micro_rounds and calls must be >= 1, "
                             "sample_states >= 2")
        if not (self.scaling_u_max > 0 and self.peer_u_max > 0):
            raise ValueError("scaling_u_max and peer_u_max must be positive")


#: Paper resolution, the sizes issue 6 names.
FULL = Settings(repeats=5, long_repeats=3, elements=300, micro_rounds=5, calls=80,
                sample_states=8, table1_elements=300, memory_elements=(300, 3000),
                scaling_elements=(100, 300, 1000, 3000), scaling_u_max=PEER_U_MAX,
                peer_elements=300, peer_u_max=PEER_U_MAX, floor_repeats=7,
                floor_peak_sweeps=4000, floor_mix_sweeps=400)
#: A quick run: few repeats, a coarse mesh, short micro-benchmarks (a cold start alone
#: is a large part of it).
QUICK = Settings(repeats=2, long_repeats=1, elements=40, micro_rounds=2, calls=20,
                 sample_states=3, table1_elements=40, memory_elements=(40, 300),
                 scaling_elements=(50, 100, 200), scaling_u_max=5.0, peer_elements=40,
                 peer_u_max=5.0, floor_repeats=2, floor_peak_sweeps=400,
                 floor_mix_sweeps=40)

#: Targets of issue 6: key → (what, bound, unit, "<=" or ">=").
TARGETS = {
    "gecko_snap_off": ("default gecko branch to snap-off", 0.3, "s", "<="),
    "peer_speedup": ("time per converged point, peer / production", 100.0, "×", ">="),
    "iteration_vs_floor": ("one Newton iteration / floor", 3.0, "×", "<="),
    "table1_two_workers": ("Table 1 set with 2 workers", 3.0, "s", "<="),
    "cold_start": ("cold start (import + compile + first branch)", 20.0, "s", "<="),
    "memory_3000": ("peak memory at 3000 elements", 100.0, "MB", "<="),
}


# --- helpers ------------------------------------------------------------------------------


def _median(values) -> float:
    return float(statistics.median(values))


def _scene(*overrides):
    from peelcont.scene import load_scene

    return load_scene(SCENE, list(overrides))


def _trace(overrides, n_eigenvalues=None):
    """Set up and trace one branch of the gecko scene, warm.

    Returns ``(problem, branch, setup)``: ``setup`` is the time of building the problem
    and solving its initial equilibrium [s], ``branch.wall_time`` the continuation's.
    """
    from peelcont.continuation import continuation
    from peelcont.model import PeelingProblem
    from peelcont.runner import options_from_scene

    scene = _scene(*overrides)
    options = options_from_scene(scene)
    if n_eigenvalues is not None:
        options = options.with_changes(n_eigenvalues=n_eigenvalues)
    t0 = time.perf_counter()
    problem = PeelingProblem(scene)
    problem.initial_state()
    setup = time.perf_counter() - t0
    return problem, continuation(problem, options), setup


def warm_up() -> int:
    """Trace a small branch to snap-off (loads every kernel of the engine's usual path
    from the numba cache, or compiles it), so that no measurement pays for that; returns
    the process id (it is also the warm-up task of each pool worker)."""
    if not getattr(warm_up, "done", False):
        _trace((SNAP_OFF, f"mesh.elements={WARM_UP_ELEMENTS}"))
        warm_up.done = True
    return os.getpid()


def _branch_numbers(overrides, n_eigenvalues, repeats) -> dict:
    """Medians of ``repeats`` traces of one branch (the counts are deterministic)."""
    walls, setups = [], []
    for _ in range(repeats):
        _, branch, setup = _trace(overrides, n_eigenvalues)
        walls.append(branch.wall_time)
        setups.append(setup)
    c = branch.counters
    so = branch.snap_off
    return {"time": _median(np.add(walls, setups)), "wall_time": _median(walls),
            "setup": _median(setups), "points": len(branch),
            "newton_iterations": c.newton_iterations, "linearizations": c.linearizations,
            "eigen_solves": c.eigen_solves, "status": branch.status,
            "u_end": float(branch.lam[-1]),
            "snap_off_u": None if so is None else float(so.lam)}


def _interleaved(fns: dict, items, rounds: int, calls: int) -> dict:
    """Per-call times [s] of each of ``fns`` (name → ``fn(item)``), items cycled.

    Every round times ``calls`` calls of each function in turn (the order rotated from
    round to round), so that a change in the machine's load falls on all of them alike
    and differences between them can be taken round by round. Returns name → list of
    per-call times, one per round.
    """
    for fn in fns.values():
        fn(items[0])
    names = list(fns)
    out = {name: [] for name in names}
    for r in range(rounds):
        for name in names[r % len(names):] + names[:r % len(names)]:
            fn = fns[name]
            t0 = time.perf_counter()
            for i in range(calls):
                fn(items[i % len(items)])
            out[name].append((time.perf_counter() - t0) / calls)
    return out


# --- the parts ----------------------------------------------------------------------------


def gecko_branches(s: Settings) -> dict:
    """The default gecko branch to snap-off and to its end, with 3 and with 0 eigenvalues.

    Returns ``{"snap_off": {3: …, 0: …}, "whole": {3: …, 0: …}}`` of
    :func:`_branch_numbers` dicts (keys as strings in the result, for JSON).
    """
    mesh = f"mesh.elements={s.elements}"
    out = {}
    for name, overrides, repeats in (("snap_off", (mesh, SNAP_OFF), s.repeats),
                                     ("whole", (mesh,), s.long_repeats)):
        out[name] = {str(k): _branch_numbers(overrides, k, repeats)
                     for k in (DEFAULT_EIGENVALUES, 0)}
        log.info("gecko %s: %.3f s", name, out[name][str(DEFAULT_EIGENVALUES)]["time"])
    return out


def iteration_split(s: Settings, snap: dict) -> dict:
    """Time of one Newton iteration, part by part [s] (module docstring).

    The engine's time per iteration comes from ``s.repeats`` traces of the snap-off
    branch without eigenvalues, each followed by ``s.micro_rounds`` interleaved rounds
    of the parts (see :func:`_interleaved`): engine and parts are measured in the same
    minutes of the machine's load, and the differences (adhesion = assembly − beam,
    extraction = linearize − assembly) are taken round by round.

    Parameters
    ----------
    snap : dict
        :func:`gecko_branches`'s ``"snap_off"``: the wall times with and without
        eigenvalues give the eigenvalues' share of the engine.
    """
    from peelcont.continuation import Counters
    from peelcont.continuation.pseudo_arclength import PseudoArclength
    from peelcont.linalg import (count_negative_eigenvalues, eigenvalue_range,
                                 factor_symmetric_banded, lowest_eigenvalues, solve_bordered)
    from peelcont.model import PeelingProblem
    from peelcont.runner import options_from_scene

    mesh = f"mesh.elements={s.elements}"
    overrides = (mesh, SNAP_OFF)
    problem, branch, _ = _trace(overrides, 0)
    beam_only = PeelingProblem(_scene(mesh, f"adhesion.cutoff={NO_ADHESION_CUTOFF!r}"))
    options = options_from_scene(problem.scene).with_changes(n_eigenvalues=0)
    algorithm = PseudoArclength(problem, options)
    stable = np.flatnonzero(branch.stable)
    picks = np.unique(np.linspace(1, stable[-1], s.sample_states).round().astype(int))
    states = []
    for i in picks:
        q, lam = branch.state(int(i)), float(branch.lam[i])
        lin = problem.linearize(q, lam)
        R, ab = lin.residual, lin.tangent
        point = algorithm.evaluate(q, lam, lin, np.zeros(problem.size), 1.0, Counters(),
                                   n_eigenvalues=0)
        c, d = algorithm.metric.border(point.tq, point.tl)
        states.append({"q": q, "lam": lam, "u": problem.full_displacement(q, lam), "R": R,
                       "ab": ab, "fact": factor_symmetric_banded(ab),
                       "Rl": lin.dR_dlam, "c": c, "d": d, "lin": lin})
    n_dofs = problem.mesh.n_dofs
    full_R, full_band = np.empty(n_dofs), np.empty((problem.bandwidth + 1, n_dofs))
    k = DEFAULT_EIGENVALUES
    parts = {
        "assembly": lambda x: problem.assemble_full(x["u"], full_R, full_band),
        "beam": lambda x: beam_only.assemble_full(x["u"], full_R, full_band),
        "linearize": lambda x: problem.linearize(x["q"], x["lam"]),
        "factorization": lambda x: factor_symmetric_banded(x["ab"]),
        "bordered_solve": lambda x: solve_bordered(x["fact"], x["Rl"], x["c"], x["d"],
                                                   -x["R"], 0.0,
                                                   method=options.bordered_solver),
        "energies": lambda x: dict(x["lin"].energies),
    }
    rounds = {name: [] for name in parts}
    engine = []
    for _ in range(s.repeats):
        _, traced, _ = _trace(overrides, 0)
        engine.append(traced.wall_time)
        for name, times in _interleaved(parts, states, s.micro_rounds, s.calls).items():
            rounds[name] += times
    t = {name: _median(times) for name, times in rounds.items()}
    t["adhesion"] = _median(np.subtract(rounds["assembly"], rounds["beam"]))
    t["extraction"] = _median(np.subtract(rounds["linearize"], rounds["assembly"]))
    t["energies_per_point"] = t["energies"]
    extras = {
        "inertia_lapack": lambda x: count_negative_eigenvalues(x["ab"]),
        "eigenvalues_lanczos": lambda x: lowest_eigenvalues(x["ab"], k),
        "eigenvalues_lapack": lambda x: eigenvalue_range(x["ab"], 0, k - 1),
    }
    for name, times in _interleaved(extras, states, s.repeats,
                                    max(1, s.calls // 10)).items():
        t[name] = _median(times)
    c = traced.counters
    cycles, points = c.linearizations, len(traced)
    t["energies"] = t["energies_per_point"] * points / cycles
    t["engine"] = _median(engine) / cycles
    t["engine_per_correction"] = _median(engine) / c.newton_iterations
    t["numerical"] = t["assembly"] + t["factorization"] + t["bordered_solve"]
    t["python"] = t["engine"] - (t["numerical"] + t["extraction"] + t["energies"])
    with_eig, none = snap[str(DEFAULT_EIGENVALUES)], snap["0"]
    extra = with_eig["wall_time"] - none["wall_time"]
    t["eigenvalues_in_engine"] = extra / with_eig["eigen_solves"] if with_eig["eigen_solves"] \
        else 0.0
    t["eigenvalues_per_iteration"] = extra / with_eig["linearizations"]
    t.update(elements=s.elements, n=problem.size, states=len(states), cycles=cycles,
             points=points)
    return t


def _table1_branch(task) -> dict:
    """One Table 1 branch in a worker: E = ratio·E0 to snap-off at ``elements``."""
    ratio, elements, e0 = task
    t0 = time.perf_counter()
    _, branch, _ = _trace((SNAP_OFF, f"mesh.elements={elements}",
                           f"material.E={ratio * e0!r}"))
    so = branch.snap_off
    return {"ratio": ratio, "time": time.perf_counter() - t0, "points": len(branch),
            "linearizations": branch.counters.linearizations, "status": branch.status,
            "snap_off_u": None if so is None else float(so.lam),
            "peeling_work": (float(branch.peeling_work)
                             if math.isfinite(branch.peeling_work) else None)}


def _warm_worker(_) -> int:
    """:func:`warm_up` in a pool worker; returns its pid."""
    pid = warm_up()
    time.sleep(0.05)  # so that one worker cannot take every warm-up task
    return pid


def table1_set(s: Settings) -> dict:
    """Wall time of the 8 Table 1 branches over 1 and 2 warm worker processes."""
    e0 = _scene().material.E
    tasks = [(r, s.table1_elements, e0) for r in TABLE1_RATIOS]
    context = multiprocessing.get_context(START_METHOD)
    out = {}
    for workers in WORKERS:
        t0 = time.perf_counter()
        with concurrent.futures.ProcessPoolExecutor(workers, mp_context=context) as pool:
            pids = set()
            for _ in range(50):
                pids |= set(pool.map(_warm_worker, range(workers)))
                if len(pids) >= workers:
                    break
            startup = time.perf_counter() - t0
            walls, sums = [], []
            for _ in range(s.long_repeats):
                t1 = time.perf_counter()
                branches = list(pool.map(_table1_branch, tasks))
                walls.append(time.perf_counter() - t1)
                sums.append(sum(b["time"] for b in branches))
        out[str(workers)] = {"time": _median(walls), "startup": startup,
                             "elements": s.table1_elements, "sum_of_branches": _median(sums),
                             "branches": branches}
        log.info("Table 1 set, %d workers: %.3f s", workers, out[str(workers)]["time"])
    return out


#: The script a fresh interpreter runs for the start-up and memory rows: import, set up,
#: trace to snap-off; prints one JSON line (times [s], VmHWM [bytes]).
_CHILD = r'''
import json, sys, time

def peak_rss():
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return 1024 * int(line.split()[1])
    except OSError:
        pass
    import resource
    scale = 1 if sys.platform == "darwin" else 1024
    return scale * resource.getrusage(resource.RUSAGE_SELF).ru_maxrss

rss_start = peak_rss()
t0 = time.perf_counter()
from peelcont.compilation import compile_ahead
from peelcont.continuation import continuation
from peelcont.model import PeelingProblem
from peelcont.runner import options_from_scene
from peelcont.scene import load_scene
t1 = time.perf_counter()
rss_import = peak_rss()
scene = load_scene(sys.argv[1], json.loads(sys.argv[2]))
compile_ahead(scene)  # as peelcont run does: on a cold cache, in two processes
t1a = time.perf_counter()
problem = PeelingProblem(scene)
problem.initial_state()
t2 = time.perf_counter()
rss_setup = peak_rss()
branch = continuation(problem, options_from_scene(scene))
t3 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "ahead": t1a - t1, "setup": t2 - t1a, "branch": t3 - t2,
                  "wall_time": branch.wall_time, "points": len(branch),
                  "status": branch.status, "states_bytes": int(branch.states.nbytes),
                  "rss_start": rss_start, "rss_import": rss_import, "rss_setup": rss_setup,
                  "rss_peak": peak_rss()}))
'''


def _child(elements: int, cache_dir=None) -> dict:
    """Run :data:`_CHILD` in a fresh interpreter; adds its wall time ``total`` [s]."""
    env = dict(os.environ)
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = str(cache_dir)
    overrides = json.dumps([SNAP_OFF, f"mesh.elements={elements}"])
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", _CHILD, SCENE, overrides],
                          capture_output=True, text=True, env=env, timeout=1800)
    total = time.perf_counter() - t0
    if done.returncode != 0:
        raise RuntimeError(f"benchmark subprocess failed:\n{done.stderr}")
    out = json.loads(done.stdout.strip().splitlines()[-1])
    out["total"] = total
    return out


def _median_runs(runs) -> dict:
    keys = ("total", "import", "ahead", "setup", "branch")
    return {k: _median(r[k] for r in runs) for k in keys} | {"runs": len(runs)}


def startup(s: Settings) -> dict:
    """Cold (empty numba cache) and warm start of a fresh interpreter to a first branch."""
    cold, warm = [], []
    for i in range(s.long_repeats):
        with tempfile.TemporaryDirectory(prefix="peelcont-numba-") as cache:
            cold.append(_child(s.elements, cache))
            if i == s.long_repeats - 1:
                warm = [_child(s.elements, cache) for _ in range(s.repeats)]
    out = {"cold": _median_runs(cold), "warm": _median_runs(warm)}
    log.info("start-up: cold %.2f s, warm %.2f s", out["cold"]["total"], out["warm"]["total"])
    return out


#: A fresh interpreter that imports numpy and numba and runs one trivial jitted function:
#: the least any process running numba kernels holds (prints VmHWM [bytes]).
_NUMBA_FLOOR = r'''
import numpy, numba
f = numba.njit(lambda x: x + 1.0)
f(1.0)
with open("/proc/self/status") as fh:
    print(next(1024 * int(l.split()[1]) for l in fh if l.startswith("VmHWM:")))
'''


def numba_floor() -> float | None:
    """VmHWM of :data:`_NUMBA_FLOOR` [bytes]; None where /proc is not there."""
    done = subprocess.run([sys.executable, "-c", _NUMBA_FLOOR], capture_output=True,
                          text=True, timeout=600)
    return float(done.stdout.split()[-1]) if done.returncode == 0 and done.stdout else None


def memory(s: Settings) -> dict:
    """Peak resident memory of a process tracing the default branch to snap-off [bytes],
    and of a process that only runs one trivial numba function (``numba_floor``)."""
    out = {}
    for elements in s.memory_elements:
        r = _child(elements)
        out[str(elements)] = {k: r[k] for k in ("rss_peak", "rss_start", "rss_import",
                                                "rss_setup", "states_bytes", "points")}
        log.info("memory, %d elements: %.1f MB", elements, r["rss_peak"] / 1e6)
    floor_bytes = numba_floor()
    for r in out.values():
        r["numba_floor"] = floor_bytes
    log.info("memory of a trivial numba process: %s MB",
             "n/a" if floor_bytes is None else f"{floor_bytes / 1e6:.1f}")
    return out


def scaling(s: Settings) -> dict:
    """Time per point up to ``s.scaling_u_max`` against the number of elements."""
    stop = (f"continuation.lambda_max={s.scaling_u_max!r}", 'continuation.stop="lambda_max"')
    rows = {}
    for elements in s.scaling_elements:
        r = _branch_numbers((f"mesh.elements={elements}",) + stop, None, s.repeats)
        rows[str(elements)] = {"per_point": r["wall_time"] / r["points"],
                               "per_iteration": r["wall_time"] / r["linearizations"],
                               "points": r["points"],
                               "iterations_per_point": r["linearizations"] / r["points"]}
    base = str(min(s.scaling_elements))
    for elements in s.scaling_elements:
        row = rows[str(elements)]
        for kind in ("per_point", "per_iteration"):
            ref = rows[base][kind] / int(base)
            row[f"{kind}_ratio_to_linear"] = row[kind] / (ref * elements)
        row["ratio_to_linear"] = row["per_point_ratio_to_linear"]
    return rows


def peer(s: Settings) -> dict:
    """The peer and the production engine over u ≤ ``s.peer_u_max``: time per point."""
    runs = [run_peer(s.peer_elements, PEER_DU, s.peer_u_max) for _ in range(s.repeats)]
    res = runs[-1]
    if res.status != "finished":
        raise RuntimeError(f"the peer failed at u = {res.u[-1] + PEER_DU} nm")
    out = {"peer": {"per_point": _median(r.time_per_point for r in runs),
                    "points": res.points,
                    "newton_iterations": int(res.newton_iterations.sum()),
                    "setup": res.setup_time, "u_end": float(res.u[-1])}}
    stop = (f"mesh.elements={s.peer_elements}", f"continuation.lambda_max={s.peer_u_max!r}",
            'continuation.stop="lambda_max"')
    for k in (DEFAULT_EIGENVALUES, 0):
        r = _branch_numbers(stop, k, s.repeats)
        out[f"production_{k}"] = {"per_point": r["wall_time"] / r["points"],
                                  "points": r["points"],
                                  "newton_iterations": r["newton_iterations"],
                                  "linearizations": r["linearizations"],
                                  "u_end": r["u_end"], "elements": s.peer_elements}
        out[f"speedup_{k}"] = out["peer"]["per_point"] / out[f"production_{k}"]["per_point"]
    return out


def floor(s: Settings, split: dict) -> dict:
    """Flops of one iteration over the measured rate, against the measured iteration."""
    flops = newton_iteration_flops(s.elements)
    rates = measured_flop_rate(s.floor_repeats, s.floor_peak_sweeps, s.floor_mix_sweeps)
    seconds = {part: flops[part] / rates["realistic"]
               for part in ("beam", "adhesion", "factorization", "solves", "total")}
    measured = {"beam": split["beam"], "adhesion": split["adhesion"],
                "factorization": split["factorization"], "solves": split["bordered_solve"],
                "total": split["numerical"]}
    return {"flops": {p: flops[p] for p in seconds}, "rate": rates["realistic"],
            "peak_rate": rates["peak"], "floor": seconds,
            "ratio": {p: measured[p] / seconds[p] for p in seconds},
            "engine_ratio": split["engine"] / seconds["total"],
            "peak_floor": flops["total"] / rates["peak"]}


# --- targets, table, study contract ---------------------------------------------------


def targets(parts: dict, quick: bool) -> dict:
    """Each target of issue 6: measured value, bound, and met / not met (``quick``: the
    sizes differ from the target's, so no verdict)."""
    mem = parts["memory"]
    largest = str(max(int(k) for k in mem))
    values = {
        "gecko_snap_off": parts["gecko"]["snap_off"][str(DEFAULT_EIGENVALUES)]["time"],
        "peer_speedup": parts["peer"][f"speedup_{DEFAULT_EIGENVALUES}"],
        "iteration_vs_floor": parts["floor"]["engine_ratio"],
        "table1_two_workers": parts["table1"][str(max(WORKERS))]["time"],
        "cold_start": parts["startup"]["cold"]["total"],
        "memory_3000": mem[largest]["rss_peak"] / 1e6,
    }
    why = _why(parts)
    out = {}
    for key, (what, bound, unit, sense) in TARGETS.items():
        v = values[key]
        met = v <= bound if sense == "<=" else v >= bound
        out[key] = {"what": what, "value": float(v), "bound": bound, "unit": unit,
                    "sense": sense, "met": None if quick else bool(met),
                    "status": "quick" if quick else ("met" if met else "not met"),
                    "note": why[key]}
    return out


def _why(parts: dict) -> dict:
    """Per target, the measurement that bounds it: mostly what the same work would cost
    if every Newton iteration ran at the floor (iterations × floor of one iteration, the
    floor scaled linearly in the elements where a mesh differs: its flops are linear)."""
    it, fl = parts["iteration"], parts["floor"]
    per_element = fl["floor"]["total"] / it["elements"]
    snap = parts["gecko"]["snap_off"][str(DEFAULT_EIGENVALUES)]
    at_floor = snap["linearizations"] * fl["floor"]["total"]
    prod = parts["peer"][f"production_{DEFAULT_EIGENVALUES}"]
    prod_floor = prod["linearizations"] / prod["points"] * per_element * prod["elements"]
    # the same per point with only the measured LDLᵀ and bordered solve of each iteration
    # (scaled linearly to the peer's mesh)
    lin_solve = (prod["linearizations"] / prod["points"]
                 * (it["factorization"] + it["bordered_solve"]) * prod["elements"]
                 / it["elements"])
    t1 = parts["table1"][str(max(WORKERS))]
    t1_iterations = [b["linearizations"] for b in t1["branches"]]
    slowest = max(t1["branches"], key=lambda b: b["linearizations"])
    t1_floor = per_element * t1["elements"]
    t1_bound = max(sum(t1_iterations) / max(WORKERS), max(t1_iterations)) * t1_floor
    cold = parts["startup"]["cold"]
    mem = parts["memory"][str(max(int(k) for k in parts["memory"]))]
    return {
        "gecko_snap_off": f"at the floor: {snap['linearizations']} iterations × "
                          f"{1e6 * fl['floor']['total']:.1f} µs = {at_floor:.2f} s",
        "peer_speedup": f"with every iteration at the floor: "
                        f"{parts['peer']['peer']['per_point'] / prod_floor:.1f} × "
                        f"({prod['linearizations'] / prod['points']:.2f} iterations per "
                        f"point); with an assembly that cost nothing, the factorization "
                        f"and bordered solve alone as measured: "
                        f"{parts['peer']['peer']['per_point'] / lin_solve:.0f} ×",
        "iteration_vs_floor": f"numerical parts {fl['ratio']['total']:.2f} × the floor; "
                              f"Python overhead {100 * it['python'] / it['engine']:.0f} % "
                              f"of the iteration",
        "table1_two_workers": f"at the floor on {max(WORKERS)} ideal cores: {t1_bound:.2f} s "
                              f"(E/E0 = {slowest['ratio']:g} alone: "
                              f"{slowest['linearizations']} iterations = "
                              f"{slowest['linearizations'] * t1_floor:.2f} s)",
        "cold_start": f"compiling ahead in two processes {cold['ahead']:.1f} s + set-up "
                      f"{cold['setup']:.1f} s + first branch {cold['branch']:.1f} s; "
                      f"import {cold['import']:.1f} s",
        "memory_3000": (f"a process running one trivial numba function peaks at "
                        f"{mem['numba_floor'] / 1e6:.0f} MB; " if mem.get("numba_floor")
                        else "") +
                       f"{mem['rss_import'] / 1e6:.0f} MB after importing numpy, scipy, "
                       f"numba, {mem['rss_setup'] / 1e6:.0f} MB once the kernels are "
                       f"loaded, before any step; the branch's states "
                       f"{mem['states_bytes'] / 1e6:.0f} MB",
    }


def _row(section, quantity, value, unit, note="", target="", status=""):
    return {"section": section, "quantity": quantity, "value": float(value), "unit": unit,
            "target": target, "status": status, "note": note}


def iteration_rows(split: dict) -> list:
    """Rows of the split of one Newton iteration [µs]."""
    sec, us = "iteration", 1e6
    e = split["engine"]
    share = lambda v: f"{100 * v / e:.0f} % of the engine's iteration"  # noqa: E731
    rows = [_row(sec, "engine, per linearize-factor-solve cycle", us * e, "µs",
                 f"{split['cycles']} cycles, {split['points']} points, "
                 f"{split['elements']} elements, n = {split['n']}, no eigenvalues"),
            _row(sec, "engine, per counted Newton correction", us * split["engine_per_correction"],
                 "µs", "same wall time over corrections only (convergence checks excluded)")]
    for key, name, note in (
            ("beam", "assembly: beam", "adhesion skipped by a tiny cutoff (gaps still computed)"),
            ("adhesion", "assembly: adhesion", "full assembly minus the beam-only one"),
            ("extraction", "state scatter and free-DOF extraction",
             "linearize() minus the assembly"),
            ("factorization", "factorization (banded LDLᵀ, numba)", "inertia included"),
            ("bordered_solve", "bordered solve (R and ∂R/∂λ in one sweep)", ""),
            ("energies", "energies (once per point, per iteration)", ""),
            ("python", "Python overhead", "engine minus the rows above")):
        rows.append(_row(sec, name, us * split[key], "µs", "; ".join(
            x for x in (share(split[key]), note) if x)))
    rows += [
        _row(sec, "inertia", us * split["inertia_lapack"], "µs",
             "0 extra in the engine: negative pivots counted by the LDLᵀ (Sylvester); "
             "this is an independent LAPACK bisection count"),
        _row(sec, "eigenvalues, 3 lowest, Lanczos (per call)", us * split["eigenvalues_lanczos"],
             "µs", "shift-invert on an LDLᵀ of K − σI from a fixed start: the engine's first "
             "point and its fallback"),
        _row(sec, "eigenvalues, 3 lowest, LAPACK (per call)", us * split["eigenvalues_lapack"],
             "µs", "dsbevx: banded reduction to tridiagonal"),
        _row(sec, "eigenvalues in the default branch (per point)",
             us * split["eigenvalues_in_engine"], "µs",
             f"warm: block inverse iteration from the previous point's eigenvectors, "
             f"certified by one count; (wall 3 eigenvalues − wall none) / eigen solves; "
             f"{us * split['eigenvalues_per_iteration']:.1f} µs per iteration"),
    ]
    return rows


def gecko_rows(gecko: dict, elements: int) -> list:
    rows = []
    for name, label in (("snap_off", "to snap-off"), ("whole", "whole branch")):
        none = gecko[name]["0"]
        for k in (str(DEFAULT_EIGENVALUES), "0"):
            r = gecko[name][k]
            sec = f"gecko branch, {label}, {k} eigenvalues"
            end = (f"snap-off at u = {r['snap_off_u']:.2f} nm" if name == "snap_off"
                   and r["snap_off_u"] is not None else f"ends at u = {abs(r['u_end']):.2f} nm")
            eig = ""
            if r["eigen_solves"]:
                extra = r["wall_time"] - none["wall_time"]
                eig = (f"; eigenvalues {extra:.2f} s, {1e6 * extra / r['eigen_solves']:.0f} µs "
                       f"per solve")
            rows += [_row(sec, "time (set-up + continuation)", r["time"], "s",
                          f"{elements} elements; continuation alone {r['wall_time']:.3f} s, "
                          f"set-up {1e3 * r['setup']:.1f} ms; {end}{eig}"),
                     _row(sec, "points", r["points"], ""),
                     _row(sec, "Newton iterations", r["newton_iterations"], "",
                          f"{r['linearizations']} linearizations")]
    return rows


def table1_rows(t1: dict, elements: int) -> list:
    rows = []
    for w in WORKERS:
        r = t1[str(w)]
        rows.append(_row("Table 1 set", f"{w} worker{'s' if w > 1 else ''}", r["time"], "s",
                         f"8 branches to snap-off, {elements} elements; sum of branch times "
                         f"{r['sum_of_branches']:.2f} s; pool start-up {r['startup']:.2f} s "
                         f"(not included)"))
    slowest = max(t1[str(WORKERS[0])]["branches"], key=lambda b: b["time"])
    rows.append(_row("Table 1 set", "slowest branch (1 worker)", slowest["time"], "s",
                     f"E/E0 = {slowest['ratio']:g}: {slowest['points']} points, "
                     f"{slowest['linearizations']} linearizations"))
    return rows


def startup_rows(st: dict, elements: int) -> list:
    rows = []
    for kind, label in (("cold", "cold (empty numba cache)"), ("warm", "warm (cache populated)")):
        r = st[kind]
        rows.append(_row("start-up", label, r["total"], "s",
                         f"fresh interpreter to a first branch to snap-off, {elements} "
                         f"elements: import {r['import']:.2f} s, compiling ahead "
                         f"{r['ahead']:.2f} s, set-up {r['setup']:.2f} s, "
                         f"branch {r['branch']:.2f} s; median of {r['runs']}"))
    return rows


def memory_rows(mem: dict) -> list:
    rows = []
    floor_bytes = next(iter(mem.values())).get("numba_floor")
    if floor_bytes:
        rows.append(_row("peak memory", "numba's own floor", floor_bytes / 1e6, "MB",
                         "VmHWM of a fresh interpreter that imports numpy and numba and "
                         "runs one trivial jitted function"))
    for elements, r in mem.items():
        rows.append(_row("peak memory", f"{elements} elements, to snap-off", r["rss_peak"] / 1e6,
                         "MB", f"VmHWM of the process: {r['rss_start'] / 1e6:.0f} MB bare "
                         f"interpreter, {r['rss_import'] / 1e6:.0f} MB after import (numpy, "
                         f"scipy, numba), {r['rss_setup'] / 1e6:.0f} MB after set-up; stored "
                         f"states {r['states_bytes'] / 1e6:.1f} MB ({r['points']} points, "
                         f"held once)"))
    return rows


def scaling_rows(sc: dict, u_max: float) -> list:
    rows = []
    for elements, r in sc.items():
        rows.append(_row("scaling", f"{elements} elements, per point", 1e3 * r["per_point"], "ms",
                         f"ratio to linear {r['ratio_to_linear']:.3f}; "
                         f"{1e6 * r['per_iteration']:.0f} µs per iteration (ratio to linear "
                         f"{r['per_iteration_ratio_to_linear']:.3f}), "
                         f"{r['iterations_per_point']:.2f} per point; {r['points']} points "
                         f"to u = {u_max:g} nm"))
    return rows


def peer_rows(p: dict, elements: int) -> list:
    pr = p["peer"]
    rows = [_row("peer", "peer, per point", 1e3 * pr["per_point"], "ms",
                 f"{pr['points']} points to u = {pr['u_end']:g} nm, {elements} elements, "
                 f"{pr['newton_iterations']} Newton iterations; derive + lambdify "
                 f"{pr['setup']:.2f} s excluded")]
    for k in (DEFAULT_EIGENVALUES, 0):
        r = p[f"production_{k}"]
        rows += [_row("peer", f"production, per point, {k} eigenvalues", 1e3 * r["per_point"],
                      "ms", f"{r['points']} points, {r['newton_iterations']} Newton iterations"),
                 _row("peer", f"speed-up, {k} eigenvalues", p[f"speedup_{k}"], "×",
                      "peer time per point / production time per point")]
    return rows


def floor_rows(fl: dict) -> list:
    rows = [_row("floor", "floor of one iteration", 1e6 * fl["floor"]["total"], "µs",
                 f"{fl['flops']['total']} flops at {fl['rate'] / 1e9:.2f} Gflop/s (this "
                 f"mix, one core); at the SIMD peak {fl['peak_rate'] / 1e9:.1f} Gflop/s: "
                 f"{1e6 * fl['peak_floor']:.1f} µs"),
            _row("floor", "engine iteration / floor", fl["engine_ratio"], "×",
                 "the whole cycle, Python included"),
            _row("floor", "numerical parts / floor", fl["ratio"]["total"], "×",
                 "assembly + factorization + bordered solve")]
    for part in ("beam", "adhesion", "factorization", "solves"):
        rows.append(_row("floor", f"{part} / its floor", fl["ratio"][part], "×",
                         f"{fl['flops'][part]} flops, floor {1e6 * fl['floor'][part]:.1f} µs"))
    return rows


def target_rows(tg: dict) -> list:
    return [_row("targets", t["what"], t["value"], t["unit"], t["note"],
                 f"{'≤' if t['sense'] == '<=' else '≥'} {t['bound']:g} {t['unit']}",
                 t["status"]) for t in tg.values()]


def table_rows(parts: dict, s: Settings, tg: dict) -> list:
    """Every row of the table, section by section."""
    return (iteration_rows(parts["iteration"]) + gecko_rows(parts["gecko"], s.elements)
            + table1_rows(parts["table1"], s.table1_elements)
            + startup_rows(parts["startup"], s.elements) + memory_rows(parts["memory"])
            + scaling_rows(parts["scaling"], s.scaling_u_max)
            + peer_rows(parts["peer"], s.peer_elements) + floor_rows(parts["floor"])
            + target_rows(tg))


def machine() -> dict:
    """What the numbers were measured on."""
    import numba
    import scipy

    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f
                         if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return {"date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "cpu": model, "cores": os.cpu_count(), "platform": platform.platform(),
            "python": platform.python_version(), "numpy": np.__version__,
            "scipy": scipy.__version__, "numba": numba.__version__,
            "load_average": list(os.getloadavg()) if hasattr(os, "getloadavg") else None}


def measure(s: Settings) -> dict:
    """Every part of the benchmark at the settings ``s``."""
    warm_up()
    parts = {"gecko": gecko_branches(s)}
    snap = parts["gecko"]["snap_off"]
    parts["iteration"] = iteration_split(s, snap)
    parts["peer"] = peer(s)
    parts["scaling"] = scaling(s)
    parts["floor"] = floor(s, parts["iteration"])
    parts["table1"] = table1_set(s)
    parts["memory"] = memory(s)
    parts["startup"] = startup(s)
    return parts


def assemble(parts: dict, s: Settings, quick: bool, info: dict) -> dict:
    """The study's result from the measured ``parts``: targets, rows, key numbers."""
    tg = targets(parts, quick)
    rows = table_rows(parts, s, tg)
    it = parts["iteration"]
    snap = parts["gecko"]["snap_off"][str(DEFAULT_EIGENVALUES)]
    key = {
        "targets": {k: {"value": t["value"], "status": t["status"]} for k, t in tg.items()},
        "iteration_us": {k: 1e6 * it[k] for k in (
            "engine", "beam", "adhesion", "extraction", "factorization", "bordered_solve",
            "energies", "python")},
        "gecko_snap_off_s": snap["time"],
        "gecko_whole_s": parts["gecko"]["whole"][str(DEFAULT_EIGENVALUES)]["time"],
        "peer_speedup": parts["peer"][f"speedup_{DEFAULT_EIGENVALUES}"],
        "floor_ratio": parts["floor"]["engine_ratio"],
    }
    columns = ("section", "quantity", "value", "unit", "target", "status", "note")
    return {"name": NAME, "quick": quick, "settings": asdict(s), "machine": info,
            "key": key, "targets": tg, "rows": rows, "parts": parts,
            "table": {c: [r[c] for r in rows] for c in columns}}


def run(quick: bool = False) -> dict:
    """Every part of the benchmark at the FULL (or QUICK) settings, and the table."""
    s = QUICK if quick else FULL
    info = machine()
    parts = measure(s)
    info["load_average_end"] = list(os.getloadavg()) if hasattr(os, "getloadavg") else None
    return assemble(parts, s, quick, info)


def format_table(result: dict) -> str:
    """The table as aligned text, one section after another."""
    rows = result["rows"]
    width = max(len(r["quantity"]) for r in rows)
    m = result["machine"]
    lines = [f"peelcont benchmark{' (quick)' if result['quick'] else ''}, {m['date']}: "
             f"{m['cpu']}, {m['cores']} cores, load average {m['load_average']}"]
    section = None
    for r in rows:
        if r["section"] != section:
            section = r["section"]
            lines.append(f"\n[{section}]")
        v = r["value"]
        value = f"{int(v)}" if v == int(v) and abs(v) >= 10 else f"{v:.4g}"
        extra = "  ".join(x for x in (r["target"], r["status"].upper() if r["status"] else "",
                                      r["note"]) if x)
        lines.append(f"  {r['quantity']:<{width}}  {value:>10} {r['unit']:<3} {extra}".rstrip())
    return "\n".join(lines)


def plot(result):
    """Left: one Newton iteration part by part. Right: time per point against elements."""
    it = result["parts"]["iteration"]
    fig, (left, right) = figure(2, width=6.0)
    parts = {"beam": "assembly: beam", "adhesion": "assembly: adhesion",
             "extraction": "extraction", "factorization": "LDLᵀ", "bordered_solve":
             "bordered solve", "energies": "energies", "python": "Python overhead"}
    left.barh(list(parts.values())[::-1], [1e6 * it[k] for k in list(parts)[::-1]])
    left.set(xlabel="µs per iteration",
             title=f"one Newton iteration ({1e6 * it['engine']:.0f} µs, "
                   f"{it['elements']} elements)")
    sc = result["parts"]["scaling"]
    n = np.array([int(k) for k in sc])
    t = np.array([1e3 * sc[k]["per_point"] for k in sc])
    right.loglog(n, t, "o-", label="measured")
    right.loglog(n, t[0] * n / n[0], "--", color="0.5", label="linear")
    right.set(xlabel="elements", ylabel="ms per point", title="scaling of time per point")
    right.legend()
    for ax in (left, right):
        ax.grid(alpha=0.3)
    return fig


def write(result, out_dir=None):
    """Write benchmark.csv (the table), benchmark.json (everything) and benchmark.png."""
    out = output_dir(OUTPUT if out_dir is None else out_dir)
    summary = {k: v for k, v in result.items() if k != "table"}
    return [write_csv(out / f"{NAME}.csv", result["table"]),
            write_json(out / f"{NAME}.json", summary),
            write_png(out / f"{NAME}.png", plot(result))]


def main(argv=None):
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes, few repeats")
    parser.add_argument("--out", default=None, help="output folder (default studies/output)")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    log.setLevel(logging.INFO)  # this study's progress, not the engine's
    start = time.perf_counter()
    result = run(quick=args.quick)
    elapsed = time.perf_counter() - start
    paths = write(result, args.out)
    print(format_table(result))
    print(f"\nrun: {elapsed:.1f} s; wrote " + ", ".join(str(p) for p in paths))
    return 0


if __name__ == "__main__":
    sys.exit(main())
