"""Benchmark of issue 15: throughput of a sweep on the process pool and on Dask.

Not a figure of the paper: the numbers behind docs/sweep.md's performance paragraph.
One invocation, one machine, every configuration side by side.

The sweep: 16 values of E, log-spaced over five decades (``0.2:20000:16:log`` GPa, the
range of Table 1 / Fig 8a, docs/theory.md §10), of the gecko scene (300 elements,
Δu ≤ 0.25 nm), each branch traced to its snap-off point without eigenvalues
(``continuation.stop = "snap-off"``, ``continuation.eigenvalues = 0``); quick mode: 150
elements. Each configuration (pool with 1 and 2 workers, LocalCluster with 1 and 2
worker processes) runs the whole sweep in a new folder (nothing reused), ``repeats``
times, the configurations interleaved round by round so that the load of a shared
machine falls on all alike; the table shows medians.

- *points time*: from the first point handed out to the last result written
  (``SweepResult.wall_time``); the executor's start-up (worker processes started and
  the model imported, :func:`peelcont.sweep.executors.preload`) is shown apart, as
  *start-up*: it is paid once per sweep, not per point;
- *branches/s*: 16 / points time;
- *efficiency* on 2 workers: T(1 worker) / (2 T(2 workers)), same executor;
- *Dask overhead per point*: (T_dask − T_pool) / 16 at the same worker count, and as a
  fraction of the pool's time per point, T_pool / 16;
- *idle/point*: worker time per point not spent in a point, (workers × points time −
  sum of points) / 16: dispatch and result transfer, and on 2 workers the tail of the
  sweep where one worker waits for the other. The difference Dask − pool of this is
  Dask's overhead per point measured apart from the machine's load (which slows the
  points themselves, and is subtracted with them);
- *compiled*: numba functions compiled from scratch in the workers, summed over the
  points (0: every worker loaded the kernels from the disk cache).

- *sum of points*: the points' own times added up. On two idle cores it is the same
  for 1 and 2 workers; where it grows with the workers, the workers were not each
  given a core (other load on the machine), and the efficiency measures that load,
  not the sweep.

The 16 branches differ in cost (a stiff strip's branch to snap-off is many times a
soft one's), so two workers also lose to imbalance at the end of the sweep: the last
point may run alone. *longest point* shows the largest single point's time.

Run: ``python studies/benchmark_sweep.py [--quick] [--repeats N]``. It prints the table
and the machine's load average before and after (on a shared machine the numbers are
only as good as the load allows).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
from pathlib import Path

from peelcont.sweep.executors import ProcessPool
from peelcont.sweep.options import SweepOptions
from peelcont.sweep.run import run_sweep
from peelcont.sweep.spec import SweepSpec

VALUES = "material.E=0.2:20000:16:log"
FIXED = ('continuation.stop="snap-off"', "continuation.eigenvalues=0")
QUICK_FIXED = FIXED + ("mesh.elements=150",)

#: (label, scheduler, workers)
CONFIGS = (("pool", None, 1), ("pool", None, 2), ("dask LocalCluster", "local", 1),
           ("dask LocalCluster", "local", 2))


def measure(spec, scheduler, workers, folder) -> dict:
    """One sweep in a new folder; its times and the workers' compilations."""
    import json
    options = SweepOptions(workers=workers, scheduler=scheduler, figures=(), progress=False)
    # a one-worker pool is a worker process too (workers=1 alone would run in-process)
    executor = ProcessPool(workers) if scheduler is None else None
    result = run_sweep(spec, folder, options, executor=executor)
    if result.failed:
        raise RuntimeError(f"{result.failed} points failed in {folder}")
    records = [json.loads((folder / "points" / f"{r['key']}.json").read_text())["result"]
               for r in result.rows]
    return {"points_time": result.wall_time, "startup": result.startup_time,
            "compiled": sum(r["jit_compiles"] for r in records),
            "sum_of_points": sum(r["total_time"] for r in records),
            "longest": max(r["total_time"] for r in records)}


def run(quick=False, repeats=3):
    """Every configuration ``repeats`` times, interleaved; medians per configuration."""
    spec = SweepSpec.from_strings("gecko", [VALUES], "grid", QUICK_FIXED if quick else FIXED)
    n = len(spec.combinations())
    samples = {c: [] for c in CONFIGS}
    with tempfile.TemporaryDirectory(prefix="peelcont-sweep-bench-") as tmp:
        # warm numba's disk cache (and check the sweep) once, outside the clock
        measure(spec, None, 1, Path(tmp) / "warm")
        for r in range(repeats):
            for c in CONFIGS:
                label, scheduler, workers = c
                folder = Path(tmp) / f"{label.split()[0]}-{workers}-{r}"
                samples[c].append(measure(spec, scheduler, workers, folder))
    med = {c: {k: statistics.median(s[k] for s in samples[c]) for k in samples[c][0]}
           for c in CONFIGS}
    return n, med, samples


def idle(config, m, n) -> float:
    """Worker time per point not spent computing a point: (workers × points time − sum of
    points) / n — dispatch, result transfer and, on 2 workers, the end of the sweep when
    one worker has nothing left to do. Unlike the points time it barely depends on
    the machine's other load (that slows the points, which are subtracted)."""
    return (config[2] * m["points_time"] - m["sum_of_points"]) / n


def table(n, med) -> str:
    lines = [f"{'executor':18s} {'workers':>7s} {'points time':>12s} {'branches/s':>10s} "
             f"{'start-up':>9s} {'longest point':>13s} {'sum of points':>13s} "
             f"{'idle/point':>10s} {'compiled':>8s}"]
    for c in CONFIGS:
        m = med[c]
        lines.append(f"{c[0]:18s} {c[2]:7d} {m['points_time']:11.2f}s "
                     f"{n / m['points_time']:10.2f} {m['startup']:8.2f}s "
                     f"{m['longest']:12.2f}s {m['sum_of_points']:12.2f}s "
                     f"{idle(c, m, n) * 1e3:8.1f}ms {int(m['compiled']):8d}")
    pool1, pool2, dask1, dask2 = (med[c]["points_time"] for c in CONFIGS)
    lines.append("")
    lines.append(f"parallel efficiency on 2 workers: pool {pool1 / (2 * pool2):.1%}, "
                 f"dask {dask1 / (2 * dask2):.1%}")
    for w, tp, td in ((1, pool1, dask1), (2, pool2, dask2)):
        lines.append(f"dask overhead per point, {w} worker(s): {(td - tp) / n * 1e3:+.1f} ms "
                     f"= {(td - tp) / tp:+.1%} of the pool's {tp / n * 1e3:.1f} ms per point")
    for w, cp, cd in ((1, CONFIGS[0], CONFIGS[2]), (2, CONFIGS[1], CONFIGS[3])):
        dp, dd = idle(cp, med[cp], n), idle(cd, med[cd], n)
        tp = med[cp]["points_time"] * w / n
        lines.append(f"dask idle time per point minus the pool's, {w} worker(s): "
                     f"{(dd - dp) * 1e3:+.1f} ms = {(dd - dp) / tp:+.1%} of the pool's "
                     f"{tp * 1e3:.1f} ms of worker time per point")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="150 elements, 1 repeat")
    parser.add_argument("--repeats", type=int, default=None)
    args = parser.parse_args(argv)
    repeats = args.repeats or (1 if args.quick else 3)
    before = os.getloadavg()
    n, med, _ = run(args.quick, repeats)
    after = os.getloadavg()
    print(f"{n}-point E sweep ({VALUES}), {'150' if args.quick else '300'} elements, "
          f"to snap-off; medians of {repeats} runs; {os.cpu_count()} cores")
    print(table(n, med))
    print(f"load average (1, 5, 15 min): before {before[0]:.2f} {before[1]:.2f} "
          f"{before[2]:.2f}, after {after[0]:.2f} {after[1]:.2f} {after[2]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
