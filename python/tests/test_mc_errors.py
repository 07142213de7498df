"""Bad options of `tumble.mc` raise InputError with `tumble mc`'s message, before any sample
runs; values of the wrong Python type raise TypeError."""

import pytest

import tumble
from conftest import REPO, cli_message

# (options as tumble.mc takes them, the same options as flags)
BAD = [
    ({"shard": "4/4"}, ["--shard", "4/4"]),
    ({"shard": "0/0"}, ["--shard", "0/0"]),
    ({"shard": "1"}, ["--shard", "1"]),
    ({"shard": "a/b"}, ["--shard", "a/b"]),
    ({"samples": 0}, ["--samples", "0"]),
    ({"disperse": ['initial.speed_m_s={ dist = "normal" }']},
     ["--disperse", 'initial.speed_m_s={ dist = "normal" }']),
    ({"disperse": ['initial.speed_m_s={ dist = "gauss", sigma = 1 }']},
     ["--disperse", 'initial.speed_m_s={ dist = "gauss", sigma = 1 }']),
    ({"disperse": ['initial.speed_m_s={ dist = normal }']},
     ["--disperse", 'initial.speed_m_s={ dist = normal }']),
    ({"disperse": ['initial.speed_m_s={ dist = "uniform", min = 5, max = 1 }']},
     ["--disperse", 'initial.speed_m_s={ dist = "uniform", min = 5, max = 1 }']),
    ({"disperse": ['initial.speed_m_s={ dist = "normal", sigma = 10, min = 200 }']},
     ["--disperse", 'initial.speed_m_s={ dist = "normal", sigma = 10, min = 200 }']),
    ({"disperse": ['rocket.colour={ dist = "normal", sigma = 1 }']},
     ["--disperse", 'rocket.colour={ dist = "normal", sigma = 1 }']),
    ({"disperse": ['run.model={ dist = "normal", sigma = 1 }']},
     ["--disperse", 'run.model={ dist = "normal", sigma = 1 }']),
    ({"disperse": ["nokey"]}, ["--disperse", "nokey"]),
    ({"set": ["rocket.mass_kg=-1"]}, ["--set", "rocket.mass_kg=-1"]),
    ({"set": {"run.model": "planer"}}, ["--set", "run.model=planer"]),
]


@pytest.mark.parametrize("options,flags", BAD, ids=[" ".join(f) for _, f in BAD])
def test_bad_options_raise_input_error_with_the_binarys_message(tumble_bin, options, flags):
    code, message = cli_message(tumble_bin, "mc", *flags)
    assert code == 2
    with pytest.raises(tumble.InputError) as raised:
        tumble.mc(**options)
    assert str(raised.value) == message


@pytest.mark.parametrize("preset", ["no-such-preset", "missing-preset.toml",
                                    "tests/fixtures/invalid/unknown_key.toml"])
def test_bad_presets_raise_input_error_with_the_binarys_message(tumble_bin, monkeypatch,
                                                                preset):
    _, message = cli_message(tumble_bin, "mc", preset)
    monkeypatch.chdir(REPO)
    with pytest.raises(tumble.InputError) as raised:
        tumble.mc(preset)
    assert str(raised.value) == message


def test_a_preset_with_nothing_to_disperse_is_refused_as_the_binary_refuses_it(
    tumble_bin, tmp_path
):
    # A preset file written back from its inputs has no [dispersion] table.
    path = tmp_path / "plain.toml"
    path.write_text(tumble.Inputs.load("ariane5-om").to_toml())
    _, message = cli_message(tumble_bin, "mc", str(path))
    assert message.startswith("nothing to disperse")
    with pytest.raises(tumble.InputError) as raised:
        tumble.mc(path)
    assert str(raised.value) == message


def test_the_shard_is_checked_before_the_preset_as_on_the_command_line(tumble_bin):
    _, message = cli_message(tumble_bin, "mc", "no-such-preset", "--shard", "4/4")
    with pytest.raises(tumble.InputError) as raised:
        tumble.mc("no-such-preset", shard="4/4")
    assert str(raised.value) == message


def test_a_bad_distribution_as_a_dict_names_it_as_the_flag_would(tumble_bin):
    _, message = cli_message(tumble_bin, "mc", "--disperse",
                             'initial.speed_m_s={ dist = "normal", sigma = -1 }')
    with pytest.raises(tumble.InputError) as raised:
        tumble.mc(disperse={"initial.speed_m_s": {"dist": "normal", "sigma": -1}})
    assert str(raised.value) == message


@pytest.mark.parametrize("options", [
    {"disperse": 'initial.speed_m_s={ dist = "normal", sigma = 1 }'},
    {"disperse": {"initial.speed_m_s": 10}},
    {"disperse": {"initial.speed_m_s": {"dist": "normal", "sigma": None}}},
    {"disperse": {"initial.speed_m_s": {"dist": "normal", "sigma": [1]}}},
    {"set": "rocket.mass_kg=5"},
    {"samples": "10"},
    {"shard": 1},
])
def test_values_of_the_wrong_type_raise_type_error(options):
    with pytest.raises(TypeError):
        tumble.mc("ariane5-om", **options)


def test_inputs_are_refused_for_the_preset_whose_dispersion_table_mc_reads():
    with pytest.raises(TypeError, match="set="):
        tumble.mc(tumble.Inputs.load("ariane5-om"))


def test_a_negative_sample_count_or_seed_is_refused():
    for options in ({"samples": -1}, {"seed": -1}, {"seed": 2**64}):
        with pytest.raises(OverflowError):
            tumble.mc("ariane5-om", **options)
