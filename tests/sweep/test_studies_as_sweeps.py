"""Studies as sweeps: Table 1 and Fig 10 rows computed point by point in a process pool
(each by the study's own code, :mod:`tests.sweep.study_points`) equal the study's own
serial run, number for number."""

from __future__ import annotations

import pytest

from peelcont import studies_cli
from peelcont.sweep.options import SweepOptions
from peelcont.sweep.run import run_sweep
from peelcont.sweep.spec import SweepSpec

#: Columns that are timings (they differ from run to run).
TIMES = ("wall_time", "refine_time", "total_time")


def _sweep(tmp_path, point, E, elements):
    spec = SweepSpec.from_mapping("gecko", {"material.E": E, "mesh.elements": elements},
                                  "zip", point=point)
    result = run_sweep(spec, tmp_path / "s", SweepOptions(workers=2, figures=(),
                                                          progress=False))
    assert result.failed == 0
    return result.rows


def _same(row, study_row):
    for k, v in study_row.items():
        if k == "status" and "branch_status" in row:
            k = "branch_status"  # see study_points.max_force_row
        if k not in TIMES:
            assert row[k] == v, k


def test_table1_as_a_sweep_gives_the_studys_numbers(tmp_path):
    study = studies_cli.load_study("peeling-work")
    import _branches
    strips = study.QUICK_STRIPS
    expected = [study.work_row(_branches.trace_to_snap_off(s)) for s in strips]
    rows = _sweep(tmp_path, "tests.sweep.study_points:table1_row",
                  [s.E for s in strips], [s.elements for s in strips])
    for row, ref in zip(rows, expected):
        _same(row, ref)


@pytest.mark.slow  # the same machinery as Table 1's; max-force's own loop is slower
def test_max_force_as_a_sweep_gives_the_studys_numbers(tmp_path):
    study = studies_cli.load_study("max-force")
    ratios = study.QUICK_RATIOS[:3]
    elements = [study.elements_for(r, study.QUICK_SOFT_ELEMENTS) for r in ratios]
    expected = [study.maximum_force(r, n) for r, n in zip(ratios, elements)]
    rows = _sweep(tmp_path, "tests.sweep.study_points:max_force_row",
                  [study.E0 * r for r in ratios], elements)
    for row, ref in zip(rows, expected):
        _same(row, ref)


def test_a_point_function_that_cannot_be_imported_is_refused():
    from peelcont.sweep.errors import SweepError
    with pytest.raises(SweepError, match="cannot import"):
        SweepSpec.from_mapping("gecko", {"material.E": [1]}, point="tests.sweep.nope:f")
    with pytest.raises(SweepError, match="MODULE:FUNCTION"):
        SweepSpec.from_mapping("gecko", {"material.E": [1]}, point="justaname")
