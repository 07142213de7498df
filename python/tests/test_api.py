"""The shape of the package: presets, inputs, runs, frames, docstrings and typing."""

import importlib.resources
import pathlib

import numpy as np
import pytest

import tumble


def test_presets_name_and_describe_the_embedded_presets():
    presets = tumble.presets()
    assert list(presets) == [
        "ariane5-frm", "ariane5-om", "ariane5-frm-planar", "light-debris-65km"]
    assert "tumbles" in presets["ariane5-frm"]
    assert tumble.DEFAULT_PRESET == "ariane5-frm"


def test_inputs_load_read_and_change():
    inputs = tumble.Inputs.load("ariane5-frm")
    assert inputs.name == "ariane5-frm"
    assert inputs["rocket.mass_kg"] == 780000.0
    assert inputs["run.model"] == "reduced"
    assert inputs["run.stop_at_ground"] is False
    assert inputs["rocket.inertia_kg_m2"] is None
    heavier = inputs.with_values({"rocket.mass_kg": 5000, "rocket.inertia_kg_m2": 1e7,
                                  "run.stop_at_ground": True})
    assert heavier["rocket.mass_kg"] == 5000.0 and heavier["run.stop_at_ground"] is True
    assert heavier.with_values({"rocket.inertia_kg_m2": None})["rocket.inertia_kg_m2"] is None
    assert inputs["rocket.mass_kg"] == 780000.0, "with_values copies"
    assert heavier != inputs


def test_inputs_round_trip_through_toml_and_dict(tmp_path):
    inputs = tumble.Inputs.load("ariane5-om").with_values({"initial.alpha_deg": 0.1 + 0.2})
    path = tmp_path / "mine.toml"
    path.write_text(inputs.to_toml())
    assert tumble.Inputs.load(path) == inputs
    assert tumble.Inputs.load(str(path)) == inputs
    d = inputs.to_dict()
    assert d["initial"]["alpha_deg"] == 0.1 + 0.2
    assert set(d) == {"name", "description", "rocket", "initial", "run", "aero", "atmosphere"}


def test_keys_describe_every_key():
    keys = tumble.keys()
    assert keys["rocket.mass_kg"]["unit"] == "kg"
    assert "must be > 0" in keys["rocket.mass_kg"]["rule"]
    assert keys["run.model"]["rule"] == "one of reduced, direct, planar"


def test_run_gives_series_events_and_a_frame():
    run = tumble.run()
    assert run.inputs.name == "ariane5-frm"
    series = run.series
    assert list(series) == ["t_s", "alpha_deg", "alpha_rate_deg_s", "alpha_acc_rad_s2",
                            "speed_m_s", "gamma_deg", "x_m", "altitude_m"]
    t = series["t_s"]
    assert t[0] == 0.0 and t[-1] == 200.0 and np.all(np.diff(t) > 0)
    assert run.series is run.series, "built once"
    pandas = pytest.importorskip("pandas")
    frame = run.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == list(series) and len(frame) == len(t)
    assert "FRM" in repr(run)


def test_sweep_rows_and_frame():
    sweep = tumble.sweep(param="initial.alpha_deg", values=[5, 85])
    assert [r["summary"]["mode"]["kind"] for r in sweep.rows] == ["OM", "FRM"]
    assert sweep.param == "initial.alpha_deg" and sweep.failed == 0
    pytest.importorskip("pandas")
    frame = sweep.to_pandas()
    assert list(frame["mode"]) == ["OM", "FRM"]
    assert frame["value"].tolist() == [5.0, 85.0]


def test_a_dispersion_runs_without_pyarrow_and_says_what_its_records_need():
    # In a fresh interpreter where `import pyarrow` fails, as where it is not installed.
    import subprocess
    import sys

    script = """
import sys
sys.modules["pyarrow"] = None
import tumble
d = tumble.mc("ariane5-om", samples=5)
assert d.summary["samples"] == 5 and len(d) == 5
for get in (lambda: d.records, d.to_pandas):
    try:
        get()
    except ImportError as e:
        assert "pip install pyarrow" in str(e), e
    else:
        raise AssertionError("no ImportError")
print("ok")
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout == "ok\n", out.stdout + out.stderr


def test_everything_has_a_docstring():
    for name in tumble.__all__:
        obj = getattr(tumble, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
    for cls in (tumble.Inputs, tumble.Run, tumble.Sweep, tumble.Map, tumble.Dispersion):
        for attr, member in vars(cls).items():
            if not attr.startswith("_"):
                assert member.__doc__, f"{cls.__name__}.{attr}"


def test_the_package_ships_its_types():
    root = pathlib.Path(tumble.__file__).parent
    assert (root / "py.typed").is_file()
    assert (root / "__init__.pyi").is_file()


def test_the_stubs_match_the_module():
    pytest.importorskip("mypy")
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "mypy.stubtest", "tumble", "--ignore-missing-stub"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
