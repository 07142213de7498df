"""The package says exactly what the binary says: summaries, time series, sweeps and maps."""

import math

import numpy as np
import pytest

import tumble
from conftest import REPO, cli, cli_csv, cli_json, set_flags

CASES = [
    ("ariane5-frm", {}),
    ("ariane5-om", {}),
    ("ariane5-frm", {"initial.alpha_deg": 45}),
    ("ariane5-frm", {"run.root": "minus"}),
    ("ariane5-frm", {"run.model": "direct"}),
    ("ariane5-frm", {"run.solver": "rosenbrock23"}),
    ("ariane5-frm", {"run.stop_at_ground": True}),
    ("ariane5-frm", {"aero.model": "small-angle"}),
    ("ariane5-frm", {"atmosphere.model": "constant", "atmosphere.density_kg_m3": 0.5}),
    ("ariane5-frm", {"rocket.inertia_kg_m2": 1.67e8}),
    ("ariane5-frm", {"initial.alpha_rate_deg_s": -1, "run.output_step_s": 0.1}),
    ("ariane5-frm", {"rocket.cp_cm_offset_m": 1.5, "initial.alpha_deg": 80}),
    ("ariane5-om", {"run.rtol": 1e-6, "run.atol": 1e-9}),
    ("ariane5-om", {"initial.alpha_deg": 0.1 + 0.2, "rocket.mass_kg": 5000}),
    ("ariane5-om", {"initial.speed_m_s": 400, "initial.flight_path_deg": -30}),
    ("ariane5-om", {"run.model": "direct", "run.duration_s": 50}),
]


def case_id(case):
    preset, values = case
    return preset + "".join(f",{k}={v}" for k, v in values.items())


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_summary_and_series_equal_the_binary(tumble_bin, case):
    preset, values = case
    run = tumble.run(preset, set=values)
    flags = ["run", preset, *set_flags(values)]
    assert run.summary == cli_json(tumble_bin, *flags)
    expected = cli_csv(tumble_bin, *flags)
    assert list(run.series) == list(expected)
    for column, values_ in expected.items():
        got = run.series[column]
        assert got.dtype == np.float64 and got.shape == values_.shape, column
        assert np.array_equal(got, values_), column


def test_set_as_strings_equals_set_as_a_dict():
    a = tumble.run("ariane5-frm", set={"initial.alpha_deg": 30, "run.root": "minus"})
    b = tumble.run("ariane5-frm", set=["initial.alpha_deg=30", "run.root=minus"])
    c = tumble.run(tumble.Inputs.load("ariane5-frm").with_values({"initial.alpha_deg": 30.0,
                                                                  "run.root": "minus"}))
    assert a.summary == b.summary == c.summary


def test_a_preset_file_runs_like_the_binary(tumble_bin):
    path = REPO / "presets" / "ariane5-om.toml"
    assert tumble.run(path).summary == cli_json(tumble_bin, "run", str(path))


def test_sweep_rows_equal_the_binary(tumble_bin):
    sweep = tumble.sweep(
        "ariane5-frm", param="initial.alpha_deg", range="0:90:15", roots=["plus", "minus"],
        models="reduced,direct",
    )
    expected = cli_json(tumble_bin, "sweep", "ariane5-frm", "--param", "initial.alpha_deg",
                        "--range", "0:90:15", "--roots", "plus,minus",
                        "--models", "reduced,direct")
    assert sweep.rows == expected
    assert len(sweep) == len(expected) == 7 * 3


def test_sweep_values_as_a_list_equal_values_as_text(tumble_bin):
    a = tumble.sweep("ariane5-om", param="rocket.mass_kg", values=[1e5, 7.8e5, 2e6])
    expected = cli_json(tumble_bin, "sweep", "ariane5-om", "--param", "rocket.mass_kg",
                        "--values", "100000,780000,2000000")
    assert a.rows == expected


def test_a_failed_sweep_run_keeps_its_row_with_the_binarys_error(tumble_bin):
    args = dict(param="initial.speed_m_s", values=[150, 3000], set={"initial.flight_path_deg": 90})
    sweep = tumble.sweep("ariane5-frm", **args)
    code, out, _ = cli(tumble_bin, "sweep", "ariane5-frm", "--param", "initial.speed_m_s",
                       "--values", "150,3000", "--set", "initial.flight_path_deg=90",
                       "--format", "json")
    assert code == 1
    import json
    assert sweep.rows == json.loads(out)
    assert sweep.failed == 1 and sweep.rows[1]["summary"] is None
    assert "diverged" in sweep.rows[1]["error"]


def test_sweep_to_pandas_equals_the_binarys_csv(tumble_bin, tmp_path):
    pandas = pytest.importorskip("pandas")
    sweep = tumble.sweep("ariane5-frm", param="initial.alpha_deg", range="0:90:30", roots="plus,minus")
    code, out, err = cli(tumble_bin, "sweep", "ariane5-frm", "--param", "initial.alpha_deg",
                         "--range", "0:90:30", "--roots", "plus,minus", "--format", "csv")
    assert code == 0, err
    path = tmp_path / "sweep.csv"
    path.write_text(out)
    expected = pandas.read_csv(path)
    got = sweep.to_pandas()
    assert list(got.columns) == list(expected.columns)
    for column in expected.columns:
        e, g = expected[column], got[column]
        if e.dtype.kind == "f" and g.dtype.kind == "f":
            assert np.array_equal(g.to_numpy(), e.to_numpy(), equal_nan=True), column
        elif column == "error":
            assert e.isna().all() and g.isna().all()
        else:
            assert list(g) == list(e), column


def test_map_cells_equal_the_binary(tumble_bin):
    m = tumble.map("ariane5-frm", x="initial.alpha_deg", xs="0:90:30",
                   y="initial.alpha_rate_deg_s", ys=[2, -1, 0, 2])
    expected = cli_json(tumble_bin, "map", "ariane5-frm", "--x", "initial.alpha_deg",
                        "--xs", "0:90:30", "--y", "initial.alpha_rate_deg_s", "--ys", "2,-1,0,2")
    assert m.cells == expected["cells"]
    assert m.x == expected["x"] and m.y == expected["y"]
    assert m.y["values"] == [-1.0, 0.0, 2.0], "sorted, duplicates dropped"
    frame = m.to_pandas()
    assert len(frame) == len(m) == 12
    assert list(frame.columns[:2]) == ["initial.alpha_deg", "initial.alpha_rate_deg_s"]


def test_events_are_points_of_the_series():
    run = tumble.run("ariane5-om")
    events = run.events
    kinds = {e["kind"] for e in events}
    assert {"turning_point", "moment_zero", "impact"} <= kinds
    times = set(run.series["t_s"].tolist())
    for e in events:
        assert e["t_s"] in times
        assert set(e) == {"kind", *run.series}
    turning = [e for e in events if e["kind"] == "turning_point"]
    assert all(abs(e["alpha_rate_deg_s"]) < 1e-9 for e in turning)
    impact = next(e for e in events if e["kind"] == "impact")
    assert math.isclose(impact["t_s"], run.summary["impact"]["time_s"])
