"""Studies as sweeps: Table 1 and Fig 10 run their strips through the sweep machinery
(:func:`peelcont.studies._sweep.sweep_rows`); on a process pool of two workers they
give the numbers of the same rows computed serially in this process, number for
number."""

from __future__ import annotations

import pytest

from peelcont.studies import max_force, peeling_work
from peelcont.studies._branches import Strip, trace_to_snap_off
from peelcont.studies._sweep import sweep_rows

#: Columns that are timings (they differ from run to run).
TIMES = ("wall_time", "refine_time", "total_time")


def _same(row, expected):
    assert row.keys() == expected.keys()
    for k, v in expected.items():
        if k not in TIMES:
            assert row[k] == v, k


def test_table1_on_a_pool_gives_the_serial_numbers():
    strips = peeling_work.QUICK_STRIPS
    expected = [peeling_work.work_row(trace_to_snap_off(s)) for s in strips]
    rows = sweep_rows(strips, "peelcont.studies.peeling_work:table1_point", workers=2)
    for row, ref in zip(rows, expected):
        _same(row, ref)


@pytest.mark.slow  # the same machinery as Table 1's; max-force's own rows are slower
def test_max_force_on_a_pool_gives_the_serial_numbers():
    ratios = max_force.QUICK_RATIOS[:3]
    strips = [Strip(E_ratio=r, elements=max_force.elements_for(
        r, max_force.QUICK_SOFT_ELEMENTS)) for r in ratios]
    expected = [max_force.maximum_force(s.E_ratio, s.elements) for s in strips]
    rows = sweep_rows(strips, "peelcont.studies.max_force:max_force_point", workers=2)
    for row, ref in zip(rows, expected):
        _same(row, ref)


def no_snap_off(scene):
    """A point function whose strip fails the way work_row fails without a snap-off."""
    raise RuntimeError(f"E = {scene.material.E}: no snap-off point on the traced branch")


def test_a_strip_that_fails_is_an_error_naming_it():
    with pytest.raises(RuntimeError, match=r"1 of 1 strips did not finish: E = 2.0: "
                                           r"RuntimeError: E = 2.0: no snap-off"):
        sweep_rows([Strip(E_ratio=1.0, elements=20)], f"{__name__}:no_snap_off", workers=1)


def test_a_point_function_that_cannot_be_imported_is_refused():
    from peelcont.sweep.errors import SweepError
    from peelcont.sweep.spec import SweepSpec
    with pytest.raises(SweepError, match="cannot import"):
        SweepSpec.from_mapping("gecko", {"material.E": [1]}, point="tests.sweep.nope:f")
    with pytest.raises(SweepError, match="MODULE:FUNCTION"):
        SweepSpec.from_mapping("gecko", {"material.E": [1]}, point="justaname")
