"""The accuracy-cost study's logic on synthetic data: Richardson references, errors with
the reference's uncertainty, failed runs, the Pareto front, the cheapest setting and its
ties, combined settings, labels, the base mesh and the figure's failed row.

No branch is traced here: the references are closed forms (Q(n) = Q* + C n^-p), the
rows are made up; the scene checks use only the process-zone rule of docs/mesh.md.
"""

from __future__ import annotations

import math

import pytest

from peelcont.model.adequacy import check_mesh
from peelcont.scene import load_scene
from peelcont.studies import accuracy_cost as ac

Q = ac.QUANTITIES


def series(n, p, exact=(2.0, 100.0, 5.0), c=(3.0, -40.0, 7.0)):
    """Results on n elements converging at order p to ``exact``."""
    return {"elements": n, **{q: e + k * n**-p for q, e, k in zip(Q, exact, c)}}


def test_richardson_recovers_the_limit_of_a_second_order_series():
    ref = ac.richardson([series(n, 2.0) for n in (100, 200, 400)])
    for q, exact in zip(Q, (2.0, 100.0, 5.0)):
        assert ref[q]["method"] == "richardson"
        assert ref[q]["observed_order"] == pytest.approx(2.0, rel=1e-9)
        assert ref[q]["value"] == pytest.approx(exact, rel=1e-12)
        # δ = |d2|/3: the finest run's own error
        assert ref[q]["uncertainty"] * exact == pytest.approx(
            abs(series(400, 2.0)[q] - exact), rel=1e-9)


def test_richardson_falls_back_to_the_finest_run():
    """First order is outside the slack of the formal order 2; two runs give no order."""
    for runs in ([series(n, 1.0) for n in (100, 200, 400)],
                 [series(n, 2.0) for n in (200, 400)]):
        ref = ac.richardson(runs)
        for q in Q:
            assert ref[q]["method"] == "finest"
            assert ref[q]["value"] == runs[-1][q]
            assert ref[q]["uncertainty"] == pytest.approx(
                abs(runs[-1][q] - runs[-2][q]) / abs(runs[-1][q]))
    assert ac.richardson([series(n, 1.0) for n in (100, 200, 400)])[Q[0]][
        "observed_order"] == pytest.approx(1.0)


def test_richardson_of_non_monotone_differences_has_no_order():
    runs = [series(100, 2.0), series(200, 2.0), series(400, 2.0)]
    runs[1] = dict(runs[1], peak_force=runs[2]["peak_force"] - 1e-3)  # overshoot
    ref = ac.richardson(runs)
    assert ref["peak_force"]["observed_order"] is None
    assert ref["peak_force"]["method"] == "finest"


def _reference(delta=1e-5):
    return {q: {"value": v, "uncertainty": delta} for q, v in zip(Q, (2.0, 100.0, 5.0))}


def test_errors_are_relative_and_a_failed_run_has_none():
    run = {"peak_force": 2.002, "snap_off_u": 100.0, "peeling_work": 4.99}
    out = ac.with_errors(run, _reference())
    assert out["error_peak_force"] == pytest.approx(1e-3)
    assert out["error_snap_off_u"] == 0.0
    assert out["error_peeling_work"] == pytest.approx(2e-3)
    assert out["error"] == pytest.approx(2e-3)
    assert out["error_bound"] == pytest.approx(2e-3 + 1e-5)
    failed = ac.with_errors({q: None for q in Q}, _reference())
    assert failed["error"] is None and failed["error_bound"] is None
    assert not ac.meets(failed, 1.0)


def row(label, error, time, spread=0.0, delta=0.0, **knobs):
    r = {"label": label, "error": error,
         "error_bound": None if error is None else error + delta,
         "wall_time": time, "wall_time_min": time - spread, "wall_time_max": time + spread,
         "wall_time_q1": time - spread / 2, "wall_time_q3": time + spread / 2}
    return r | knobs


def test_pareto_front_keeps_the_undominated_runs_by_time():
    runs = [row("a", 1e-2, 1.0), row("b", 2e-2, 2.0), row("c", 1e-3, 3.0),
            row("d", 1e-3, 4.0), row("e", 1e-5, 5.0), row("f", None, 0.1)]
    assert [r["label"] for r in ac.pareto_front(runs)] == ["a", "c", "e"]


def test_cheapest_meets_the_target_with_the_reference_uncertainty():
    runs = [row("coarse", 9e-4, 1.0, delta=2e-4),   # 9e-4 measured, 1.1e-3 with δ
            row("fine", 5e-4, 2.0, spread=0.1, delta=2e-4),
            row("tie", 1e-4, 2.04, spread=0.15, delta=2e-4),
            row("overlap", 1e-4, 2.2, spread=0.15, delta=2e-4),
            row("slow", 1e-5, 3.0, spread=0.1, delta=2e-4),
            row("failed", None, 0.5)]
    best, ties = ac.cheapest(runs, 1e-3)
    assert best["label"] == "fine"
    # tie: its median 2.04 below the cheapest's upper quartile 2.05; overlap: only the
    # ranges overlap
    assert [t["label"] for t in ties] == ["tie"]
    assert ac.cheapest(runs, 1e-4) == (None, [])  # δ = 2e-4 cannot resolve 1e-4


def test_combined_setting_joins_the_knobs_that_stay_within_the_share():
    shipped = ac.shipped_default()
    base = dict(shipped, axis="shipped", base=True, error=2e-4, error_bound=2e-4,
                wall_time=1.0, peak_force=1.0, snap_off_u=1.0, peeling_work=1.0)

    def knob(axis, value, time, change):
        return dict(base, axis=axis, base=False, **{axis: value}, wall_time=time,
                    peak_force=1.0 + change)

    runs = [base,
            dict(base, axis="elements", base=False, elements=100, error=5e-3,
                 error_bound=5e-3, wall_time=0.3),
            knob("gauss_points", 2, 0.8, 5e-4),       # joins at 1e-2 only
            knob("gauss_points", 1, 0.7, 5e-3),       # faster but moves P too far
            knob("eigenvalues", 0, 0.6, 0.0),          # joins
            knob("tolerance", 1e-12, 1.5, 0.0),        # slower than the base: never
            dict(knob("cutoff", 2.0, 0.5, 0.0), peak_force=None, error=None)]  # failed
    s = ac.combined_setting(runs, base, 1e-2)
    assert s["elements"] == 100 and s["gauss_points"] == 2 and s["eigenvalues"] == 0
    assert s["tolerance"] == shipped["tolerance"] and s["cutoff"] == shipped["cutoff"]
    s = ac.combined_setting(runs, base, 1e-3)       # 100 elements miss it: the base mesh
    assert s["elements"] == shipped["elements"] and s["gauss_points"] == shipped[
        "gauss_points"] and s["eigenvalues"] == 0   # 5e-4 > 1e-3/4: gauss 2 left out
    assert ac.combined_setting(runs, base, 1e-5) is None  # no mesh meets it


def test_labels_name_the_shipped_default_and_the_changes():
    shipped = ac.shipped_default()
    assert ac.label(shipped, shipped) == ac.SHIPPED == "shipped default"
    s = shipped | {"elements": "auto", "max_lambda_step": 400.0, "cutoff": 5.0}
    assert ac.label(s, shipped, 644) == "n=auto (644), no Δu cap, cutoff 5 nm"


def test_shipped_default_is_the_scene_file():
    """Read from the built-in TOML here, independently of the scene loader."""
    import tomllib
    from importlib import resources

    with resources.files("peelcont.scene.builtin").joinpath("gecko.toml").open("rb") as f:
        toml = tomllib.load(f)
    c = toml["continuation"]
    assert ac.shipped_default() == {
        "elements": toml["mesh"]["elements"],
        "gauss_points": toml["adhesion"]["gauss_points"],
        "max_step": c["max_step"], "max_lambda_step": c["max_lambda_step"],
        "tolerance": c["tolerance"], "cutoff": toml["adhesion"].get("cutoff"),
        "eigenvalues": c["eigenvalues"]}


def test_ratio_labels():
    assert [ac.ratio_label(r) for r in ac.RATIOS] == ["1/30", "1", "100", "1e+06"]


def _scene(ratio):
    return load_scene("gecko", ac.overrides(ratio, ac.shipped_default(),
                                            ac.shipped_default()))


def test_the_soft_strip_varies_its_knobs_from_an_adequate_mesh():
    """E/E0 = 1/30: the shipped mesh is below the 6 elements per zone of docs/mesh.md, so
    the base takes "auto"; at E0 the base is the shipped default itself."""
    shipped = ac.shipped_default()
    soft = _scene(1 / 30)
    assert not check_mesh(soft).adequate
    base, why = ac.base_setting(soft, shipped)
    assert base == shipped | {"elements": "auto"} and "auto" in why
    assert ac.base_setting(_scene(1.0), shipped) == (shipped, ac.SHIPPED)


@pytest.mark.parametrize("ratio", ac.RATIOS)
def test_reference_meshes_double_and_resolve_the_zone(ratio):
    scene = _scene(ratio)
    meshes = ac.reference_meshes(scene)
    assert 2 <= len(meshes) <= 3 and meshes[-1] <= ac.MAX_REFERENCE_ELEMENTS
    assert all(b == 2 * a for a, b in zip(meshes, meshes[1:]))
    assert all(n % 4 == 0 for n in meshes)  # L_c = 3L/4 on a node
    assert meshes[0] >= check_mesh(scene).elements_needed


def test_overrides_change_only_what_differs_from_the_shipped_default():
    shipped = ac.shipped_default()
    e = ac.overrides(100.0, shipped | {"gauss_points": 2}, shipped)
    assert e == {"material.E": 100.0 * ac.e0(), "continuation.stop": "snap-off",
                 "adhesion.gauss_points": 2}


def _synthetic_result():
    shipped = ac.shipped_default()
    ref = {q: {"value": 1.0, "uncertainty": 1e-6, "method": "finest", "meshes": [1, 2]}
           for q in Q}

    def run(axis, label, error, time, status="finished"):
        r = dict(shipped, E_ratio=1.0, E_ratio_label="1", axis=axis, label=label,
                 shipped=axis == "shipped", error=error, error_bound=error,
                 wall_time=time, wall_time_min=0.9 * time, wall_time_max=1.1 * time,
                 wall_time_q1=0.95 * time, wall_time_q3=1.05 * time,
                 status=status)
        return r

    runs = [run("shipped", ac.SHIPPED, 2e-4, 1.0), run("elements", "n=100", 3e-3, 0.4),
            run("cutoff", "cutoff 2 nm", None, 0.7, status="failed")]
    info = {"E": 2.0, "reference": ref, "pareto": ac.pareto_front(runs)}
    return {"runs": runs, "stiffness": {"1": info}}


def test_figure_draws_a_failed_run_in_its_own_row_never_at_an_error():
    result = _synthetic_result()
    fig = ac.plot(result)
    main, failed = fig.axes[0], fig.axes[1]
    assert failed.get_ylabel() == "failed"
    xs = [x for line in failed.get_lines() for x in line.get_xdata()]
    assert xs == [0.7]
    drawn = [(x, y) for line in main.get_lines() for x, y in zip(line.get_xdata(),
                                                               line.get_ydata())]
    assert all(not math.isclose(x, 0.7) for x, _ in drawn)
    texts = [t.get_text() for t in main.texts]
    assert ac.SHIPPED in texts and {"1", "2"} <= set(texts)  # both on the front, numbered
    key = next(t for t in texts if t.startswith("Pareto front"))
    assert "1  n=100  (0.4 s, 3.0e-03)" in key and "2  shipped default" in key
    assert "cutoff 2 nm: failed" in [t.get_text() for t in failed.texts]


def test_markdown_table_has_a_row_per_target():
    shipped = ac.shipped_default()
    rows = [dict(shipped, E_ratio=1.0, E_ratio_label="1", shipped=True, base=True,
                 label=ac.SHIPPED, elements_resolved=300, error=2e-4, error_bound=3e-4,
                 wall_time=1.0, wall_time_min=0.9, wall_time_max=1.2, wall_time_q1=0.95,
                 wall_time_q3=1.1, repeats=3,
                 points=10, status="finished", **{f"error_{q}": 1e-4 for q in Q})]
    recs = ac.recommendations(rows, [1.0])
    assert recs["1"]["1e-03"]["setting"]["label"] == ac.SHIPPED
    assert recs["1"]["1e-04"]["setting"] is None
    lines = ac.markdown(recs, rows).splitlines()
    assert len(lines) == 2 + len(ac.TARGETS)
    assert lines[3].startswith("| 1 | 1e-03 | shipped default | 300 | 2.0e-04 | 1 s")
    assert "not resolved" in lines[4]
