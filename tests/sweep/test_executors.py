"""Process pool and Dask LocalCluster: the same numbers as single runs, no recompilation.

The reference of each point is what ``peelcont run`` computes for its scene in this
process (:func:`peelcont.runner.run_scene`); the sweep's workers are other processes,
so equality here means a point's numbers depend on its scene only, not on where, with
what or next to which other points it ran. The numbers are compared exactly (every
digit, not only the printed ones).
"""

from __future__ import annotations

import pytest

from peelcont.sweep.options import SweepOptions
from peelcont.sweep.run import run_sweep
from peelcont.sweep.spec import SweepSpec
from tests.sweep.common import QUICK_E, QUICK_FIXED, numbers, single_run

E0 = 2.0
#: Table 1 (docs/theory.md §10): E/E0 of Fig 8a, 300 elements; the stiff strips trace
#: the lowest eigenvalue too (as studies/peeling_work.py does, for near-singular points).
TABLE1_RATIOS = (0.1, 0.3, 1.0, 3.0, 10.0, 100.0, 1e3, 1e4)


@pytest.fixture(scope="module")
def quick_reference():
    return [single_run([*QUICK_FIXED, f"material.E={e!r}"]) for e in QUICK_E]


def _quick_spec():
    return SweepSpec.from_strings("gecko", ["material.E=" + ",".join(map(repr, QUICK_E))],
                                  "grid", QUICK_FIXED)


def _check_against(result, reference):
    assert result.failed == 0
    for row, ref in zip(result.rows, reference):
        assert numbers(row) == numbers(ref), row["material.E"]


def _check_no_recompilation(result, same_kernels=True):
    """Every worker loads the kernels from numba's disk cache and compiles nothing; where
    every point uses the same kernels (``same_kernels``), it loads them on its first point
    and its later points load nothing (a point that traces eigenvalues first loads the
    eigensolver's kernels when it needs them)."""
    by_worker = {}
    for row, rec in zip(result.rows, _records(result)):
        assert rec["jit_compiles"] == 0, rec
        by_worker.setdefault(rec["worker"], []).append(rec)
    if same_kernels:
        for recs in by_worker.values():
            assert all(r["jit_cache_loads"] == 0 for r in recs[1:])


def _records(result):
    import json
    return [json.loads((result.folder / "points" / f"{r['key']}.json").read_text())["result"]
            for r in result.rows]


def test_process_pool_gives_the_single_runs_numbers(tmp_path, quick_reference):
    result = run_sweep(_quick_spec(), tmp_path / "pool",
                       SweepOptions(workers=2, figures=(), progress=False))
    assert result.executor == "process pool" and result.workers == 2
    _check_against(result, quick_reference)
    _check_no_recompilation(result)
    assert len({r["worker"] for r in _records(result)}) == 2


def test_dask_local_cluster_gives_the_single_runs_numbers(tmp_path, quick_reference):
    pytest.importorskip("distributed")
    result = run_sweep(_quick_spec(), tmp_path / "dask",
                       SweepOptions(workers=2, scheduler="local", figures=(),
                                    progress=False))
    assert result.executor == "dask" and result.workers == 2
    _check_against(result, quick_reference)
    _check_no_recompilation(result)


def test_in_process_gives_the_single_runs_numbers(tmp_path, quick_reference):
    result = run_sweep(_quick_spec(), tmp_path / "one",
                       SweepOptions(workers=1, figures=(), progress=False))
    _check_against(result, quick_reference)


def _table1_spec():
    ratios = ",".join(repr(E0 * r) for r in TABLE1_RATIOS)
    eig = ",".join("1" if r >= 1e3 else "0" for r in TABLE1_RATIOS)
    return SweepSpec.from_strings(
        "gecko", [f"material.E={ratios}", f"continuation.eigenvalues={eig}"], "zip",
        ['continuation.stop="snap-off"'])


@pytest.mark.slow
@pytest.mark.parametrize("scheduler", [None, "local"])
def test_table1_sweep_gives_the_single_runs_numbers(tmp_path, scheduler):
    if scheduler:
        pytest.importorskip("distributed")
    reference = [single_run(['continuation.stop="snap-off"', f"material.E={E0 * r!r}",
                             f"continuation.eigenvalues={1 if r >= 1e3 else 0}"])
                 for r in TABLE1_RATIOS]
    result = run_sweep(_table1_spec(), tmp_path / "t1",
                       SweepOptions(workers=2, scheduler=scheduler, figures=(),
                                    progress=False))
    _check_against(result, reference)
    _check_no_recompilation(result, same_kernels=False)


def _worker_wakeups(dask_worker):
    """The worker's periodic callbacks that wake its event loop, with their periods [ms]."""
    return {name: pc.callback_time for name, pc in dask_worker.periodic_callbacks.items()}


def test_local_cluster_workers_run_without_the_profiler_and_fast_ticks():
    """A point shares its worker process with the event loop; the local cluster's workers
    run without the statistical profiler and with slow ticks and system monitor
    (docs/sweep.md), so that the loop does not keep taking the interpreter lock."""
    pytest.importorskip("distributed")
    from peelcont.sweep.executors import Dask

    with Dask("local", 1) as executor:
        (wakeups,) = executor.client.run(_worker_wakeups).values()
    assert "profile" not in wakeups and "profile-cycle" not in wakeups
    assert wakeups["tick"] >= 1000 and wakeups["monitor"] >= 5000
