"""Bad input raises InputError and a failed run RunError, each with the binary's message."""

import pytest

import tumble
from conftest import REPO, cli_message

FIXTURE = "tests/fixtures/invalid/unknown_key.toml"

# The command line's bad-input list (tests/cli.rs) that concerns runs, sweeps and maps:
# (preset, --set assignments). Its flag-parsing cases (--format xml, --bogus, a missing
# --param) have no counterpart in a Python call, and the package has no `atmosphere`.
BAD_RUNS = [
    ("ariane5-frm", ["rocket.mass_kg=abc"]),
    ("ariane5-frm", ["initial.speed_m_s=NaN"]),
    ("ariane5-frm", ["rocket.radius_m=0"]),
    ("ariane5-frm", ["rocket.mass_kg=-1"]),
    ("ariane5-frm", ["rocket.colour=red"]),
    ("ariane5-frm", ["run.model=planer"]),
    ("ariane5-frm", ["initial.altitude_m=1000001"]),
    ("ariane5-frm", ["initial.altitude_m=-5"]),
    ("ariane5-frm", ["run.output_step_s=1e-12"]),
    ("ariane5-frm", ["run.duration_s=1e300"]),
    ("ariane5-frm", ["run.stop_at_ground=yes"]),
    ("ariane5-frm", ["rocket.mass_kg"]),
    ("ariane5-frm", ["initial.alpha_deg=inf"]),
    ("missing-preset.toml", []),
    ("no-such-preset", []),
    (FIXTURE, []),
]


@pytest.mark.parametrize("preset,assignments", BAD_RUNS)
def test_bad_run_input_raises_input_error_with_the_binarys_message(
    tumble_bin, monkeypatch, preset, assignments
):
    flags = [f for a in assignments for f in ("--set", a)]
    code, message = cli_message(tumble_bin, "run", preset, *flags)
    assert code == 2
    # The binary ran in the repository root; a relative path means the same from there.
    monkeypatch.chdir(REPO)
    with pytest.raises(tumble.InputError) as raised:
        tumble.run(preset, set=assignments)
    assert str(raised.value) == message
    assert isinstance(raised.value, ValueError)


# (key, the value in Python, the same value as --set text)
BAD_VALUES = [
    ("rocket.mass_kg", "abc", "abc"),
    ("initial.speed_m_s", float("nan"), "NaN"),
    ("rocket.radius_m", 0, "0"),
    ("rocket.mass_kg", -1.5, "-1.5"),
    ("rocket.colour", "red", "red"),
    ("run.model", "planer", "planer"),
    ("initial.altitude_m", 1000001, "1000001"),
    ("run.output_step_s", 1e-12, "1e-12"),
    ("run.stop_at_ground", "yes", "yes"),
    ("run.stop_at_ground", 1, "1"),
    ("initial.alpha_deg", float("inf"), "inf"),
]


@pytest.mark.parametrize("key,value,text", BAD_VALUES)
def test_with_values_checks_like_set(tumble_bin, key, value, text):
    _, message = cli_message(tumble_bin, "run", "--set", f"{key}={text}")
    base = tumble.Inputs.load("ariane5-frm")
    with pytest.raises(tumble.InputError) as raised:
        base.with_values({key: value})
    assert str(raised.value) == message
    assert base == tumble.Inputs.load("ariane5-frm"), "unchanged"


def test_overrides_are_all_or_nothing():
    base = tumble.Inputs.load("ariane5-frm")
    with pytest.raises(tumble.InputError):
        base.with_values({"rocket.mass_kg": 5000, "rocket.radius_m": -1})
    assert base["rocket.mass_kg"] == 780000


BAD_SWEEPS = [
    (dict(param="run.model", values="1,2"), ["--param", "run.model", "--values", "1,2"]),
    (dict(param="rocket.colour", values="1"), ["--param", "rocket.colour", "--values", "1"]),
    (dict(param="initial.alpha_deg", range="0:10"), ["--param", "initial.alpha_deg", "--range", "0:10"]),
    (dict(param="initial.alpha_deg", range=(0, 10, 0)), ["--param", "initial.alpha_deg", "--range", "0:10:0"]),
    (dict(param="initial.alpha_deg", range="0:1e9:1"), ["--param", "initial.alpha_deg", "--range", "0:1e9:1"]),
    (dict(param="initial.alpha_deg", values="1,x"), ["--param", "initial.alpha_deg", "--values", "1,x"]),
    (dict(param="rocket.mass_kg", values=[1, -5]), ["--param", "rocket.mass_kg", "--values", "1,-5"]),
    (dict(param="initial.alpha_deg", values="1", roots="plus,sideways"),
     ["--param", "initial.alpha_deg", "--values", "1", "--roots", "plus,sideways"]),
    (dict(param="initial.alpha_deg", values="1", models=["ballistic"]),
     ["--param", "initial.alpha_deg", "--values", "1", "--models", "ballistic"]),
    (dict(param="initial.alpha_deg", range="0:60000:1", roots="plus,minus"),
     ["--param", "initial.alpha_deg", "--range", "0:60000:1", "--roots", "plus,minus"]),
]


@pytest.mark.parametrize("kwargs,flags", BAD_SWEEPS, ids=[" ".join(f) for _, f in BAD_SWEEPS])
def test_bad_sweep_options_raise_input_error_with_the_binarys_message(tumble_bin, kwargs, flags):
    code, message = cli_message(tumble_bin, "sweep", "ariane5-frm", *flags)
    assert code == 2
    with pytest.raises(tumble.InputError) as raised:
        tumble.sweep("ariane5-frm", **kwargs)
    assert str(raised.value) == message


BAD_MAPS = [
    (dict(x="initial.alpha_deg", xs="0,1", y="initial.alpha_deg", ys="0,1"),
     ["--x", "initial.alpha_deg", "--xs", "0,1", "--y", "initial.alpha_deg", "--ys", "0,1"]),
    (dict(x="run.root", xs="0,1", y="initial.alpha_deg", ys="0,1"),
     ["--x", "run.root", "--xs", "0,1", "--y", "initial.alpha_deg", "--ys", "0,1"]),
    (dict(x="initial.alpha_deg", xs="0:1", y="initial.alpha_rate_deg_s", ys="0,1"),
     ["--x", "initial.alpha_deg", "--xs", "0:1", "--y", "initial.alpha_rate_deg_s", "--ys", "0,1"]),
    (dict(x="initial.alpha_deg", xs="0:999:1", y="initial.alpha_rate_deg_s", ys="0:999:1"),
     ["--x", "initial.alpha_deg", "--xs", "0:999:1", "--y", "initial.alpha_rate_deg_s", "--ys", "0:999:1"]),
    (dict(x="rocket.mass_kg", xs="-1,1", y="initial.alpha_deg", ys="0,1"),
     ["--x", "rocket.mass_kg", "--xs", "-1,1", "--y", "initial.alpha_deg", "--ys", "0,1"]),
]


@pytest.mark.parametrize("kwargs,flags", BAD_MAPS, ids=[" ".join(f) for _, f in BAD_MAPS])
def test_bad_map_options_raise_input_error_with_the_binarys_message(tumble_bin, kwargs, flags):
    code, message = cli_message(tumble_bin, "map", "ariane5-frm", *flags)
    assert code == 2
    with pytest.raises(tumble.InputError) as raised:
        tumble.map("ariane5-frm", **kwargs)
    assert str(raised.value) == message


def test_a_diverging_run_raises_run_error_with_the_binarys_message(tumble_bin):
    # Straight up at 3 km/s: in `reduced` the speed follows the falling density without bound.
    assignments = ["initial.flight_path_deg=90", "initial.speed_m_s=3000"]
    code, message = cli_message(tumble_bin, "run", *[f for a in assignments for f in ("--set", a)])
    assert code == 1
    with pytest.raises(tumble.RunError) as raised:
        tumble.run(set=assignments)
    assert str(raised.value) == message
    assert isinstance(raised.value, RuntimeError)
    assert "diverged at t =" in message


def test_an_unknown_key_read_is_a_key_error():
    with pytest.raises(KeyError):
        tumble.Inputs.load("ariane5-frm")["rocket.colour"]


def test_a_value_of_the_wrong_type_is_a_type_error():
    with pytest.raises(TypeError):
        tumble.run(set={"rocket.mass_kg": [1, 2]})
    with pytest.raises(TypeError):
        tumble.run(set="rocket.mass_kg=5")
