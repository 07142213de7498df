"""Dispersion runs: the summary equals `tumble mc --format json` and the records, a
pyarrow.Table, equal pyarrow's own reading of the Parquet file `tumble mc --out` writes."""

import json
import math

import pytest

import tumble
from conftest import REPO, cli, cli_message

pa = pytest.importorskip("pyarrow")
pq = pytest.importorskip("pyarrow.parquet")

# Lower bound at mean + 3σ: a draw is kept with probability 1.35e-3, so about one sample in
# four exhausts its 1000 redraws and fails, and is kept with its error.
SCARCE = 'initial.speed_m_s={ dist = "normal", sigma = 10, min = 180 }'

# (preset, options as tumble.mc takes them, the same options as flags)
CASES = [
    ("ariane5-om", {"samples": 300, "seed": 3}, ["--samples", "300", "--seed", "3"]),
    ("ariane5-frm", {"samples": 200, "seed": 12345678901234567890},
     ["--samples", "200", "--seed", "12345678901234567890"]),
    ("ariane5-om", {"samples": 200, "disperse": [SCARCE]},
     ["--samples", "200", "--disperse", SCARCE]),
    # Too short a flight to land: every impact field is null.
    ("ariane5-om", {"samples": 50, "set": {"run.duration_s": 5}},
     ["--samples", "50", "--set", "run.duration_s=5"]),
    ("ariane5-frm", {"samples": 301, "shard": "1/3", "set": ["run.model=direct"]},
     ["--samples", "301", "--shard", "1/3", "--set", "run.model=direct"]),
    ("tests/fixtures/mc/dispersed.toml", {"samples": 100}, ["--samples", "100"]),
]
IDS = ["om-seed3", "frm-seed2^64", "failed-samples", "not-landed", "shard-1of3", "preset-file"]


def binary_run(tumble_bin, tmp_path, preset, flags):
    """The binary's JSON summary and its Parquet records of the same run."""
    out = tmp_path / "records.parquet"
    code, stdout, stderr = cli(tumble_bin, "mc", preset, *flags, "--format", "json",
                               "--out", str(out))
    assert code == 0, stderr
    return json.loads(stdout), pq.read_table(out)


def without_timing(summary):
    """The summary but for the wall-clock numbers, which differ from run to run."""
    summary = dict(summary)
    stats = dict(summary.pop("stats"))
    assert stats["runs_per_s"] > 0 and stats["wall_s"] > 0
    return summary, stats["rhs_evals"]


@pytest.mark.parametrize("preset,options,flags", CASES, ids=IDS)
def test_summary_and_records_equal_the_binarys(tumble_bin, tmp_path, monkeypatch, preset,
                                              options, flags):
    expected_summary, expected_records = binary_run(tumble_bin, tmp_path, preset, flags)
    monkeypatch.chdir(REPO)
    d = tumble.mc(preset, **options)

    summary, rhs_evals = without_timing(d.summary)
    expected, expected_rhs_evals = without_timing(expected_summary)
    assert summary == expected
    assert list(summary) == list(expected), "the same keys in the same order"
    assert rhs_evals == expected_rhs_evals > 0

    records = d.records
    assert isinstance(records, pa.Table)
    assert records.schema.equals(expected_records.schema, check_metadata=True)
    assert dict(records.schema.metadata) == dict(expected_records.schema.metadata)
    assert records.equals(expected_records)
    assert len(d) == records.num_rows == expected_records.num_rows


def test_the_cases_cover_failed_and_unlanded_samples(tmp_path, monkeypatch):
    failed = tumble.mc("ariane5-om", samples=200, disperse=[SCARCE])
    assert 0 < failed.summary["failed"] < 200
    errors = failed.records.column("error").drop_null()
    assert len(errors) == failed.summary["failed"]
    assert failed.records.column("mode").null_count == failed.summary["failed"]

    short = tumble.mc("ariane5-om", samples=50, set={"run.duration_s": 5})
    assert short.summary["not_landed"] == 50
    for column in ("impact_x_m", "impact_energy_j", "tumbled_before_impact"):
        assert short.records.column(column).null_count == 50, column


def test_the_records_columns_and_first_sample():
    d = tumble.mc("ariane5-om", samples=20, seed=7)
    keys = list(d.summary["dispersed"])
    names = d.records.column_names
    assert names[0] == "sample" and names[1:1 + len(keys)] == keys
    assert names[-3:] == ["tumbled_before_impact", "alpha_acc_max_rad_s2", "error"]
    assert d.records.column("sample").to_pylist() == list(range(20))
    assert d.records.schema.field("sample").nullable is False
    meta = d.records.schema.metadata
    assert meta[b"tumble.seed"] == b"7" and meta[b"tumble.samples"] == b"20"
    assert json.loads(meta[b"tumble.keys"]) == keys


def test_a_shard_holds_its_block_of_the_whole_run():
    whole = tumble.mc("ariane5-om", samples=30, seed=5)
    block = tumble.mc("ariane5-om", samples=30, seed=5, shard="1/3")
    assert block.summary["shard"] == {"block": "1/3", "first_sample": 10, "run_samples": 30}
    assert block.records.column("sample").to_pylist() == list(range(10, 20))
    # Equal values; the metadata differs in `tumble.shard`.
    assert block.records.equals(whole.records.slice(10, 10))
    assert block.records.schema.metadata[b"tumble.shard"] == b"1/3"


def test_disperse_as_dicts_equals_disperse_as_flags():
    text = [
        'initial.speed_m_s={ dist = "normal", sigma = 10.5, min = 100 }',
        'rocket.mass_kg={ dist = "lognormal", sigma_ln = 0.05 }',
    ]
    as_dicts = {
        "initial.speed_m_s": {"dist": "normal", "sigma": 10.5, "min": 100},
        "rocket.mass_kg": {"dist": "lognormal", "sigma_ln": 0.05},
    }
    as_tables = dict(t.split("=", 1) for t in text)
    a = tumble.mc("ariane5-om", samples=40, disperse=text)
    b = tumble.mc("ariane5-om", samples=40, disperse=as_dicts)
    c = tumble.mc("ariane5-om", samples=40, disperse=as_tables)
    assert without_timing(a.summary)[0] == without_timing(b.summary)[0] \
        == without_timing(c.summary)[0]
    assert a.records.equals(b.records) and a.records.equals(c.records)
    assert a.summary["dispersed"]["initial.speed_m_s"]["sigma"] == 10.5


def test_defaults_are_the_presets_and_the_binarys(tumble_bin):
    code, stdout, stderr = cli(tumble_bin, "mc", "--samples", "20", "--format", "json")
    assert code == 0, stderr
    d = tumble.mc(samples=20)
    assert without_timing(d.summary)[0] == without_timing(json.loads(stdout))[0]
    assert d.summary["preset"] == tumble.DEFAULT_PRESET and d.summary["seed"] == 1


def test_the_stream_can_be_read_more_than_once():
    d = tumble.mc("ariane5-om", samples=10)
    first = pa.table(d)
    second = pa.RecordBatchReader.from_stream(d).read_all()
    assert first.equals(second) and first.equals(d.records)
    assert d.records is d.records, "converted once"
    # Both tables view the same buffers, the package's own: handed over, never copied.
    address = lambda t: t.column("impact_x_m").chunks[0].buffers()[1].address  # noqa: E731
    assert address(first) == address(second) == address(d.records)
    # A capsule nobody consumes releases its stream when Python frees it.
    capsule = d.__arrow_c_stream__()
    del capsule
    assert pa.table(d).equals(first)


def test_to_pandas_is_the_records_frame():
    pytest.importorskip("pandas")
    d = tumble.mc("ariane5-om", samples=25, seed=2)
    frame = d.to_pandas()
    assert list(frame.columns) == d.records.column_names
    assert frame["impact_x_m"].tolist() == d.records.column("impact_x_m").to_pylist()
    assert len(frame) == 25


def test_repr_names_the_run():
    d = tumble.mc("ariane5-om", samples=5, seed=9)
    assert repr(d) == '<tumble.Dispersion "ariane5-om": 5 samples, seed 9, 0 failed, 0 not landed>'


def test_the_summary_is_computed_from_the_records():
    d = tumble.mc("ariane5-frm", samples=200, seed=4)
    x = sorted(v for v in d.records.column("impact_x_m").to_pylist() if v is not None)
    stats = d.summary["impact"]["x_m"]
    assert stats["n"] == len(x) and stats["min"] == x[0] and stats["max"] == x[-1]
    assert math.isclose(stats["mean"], sum(x) / len(x), rel_tol=1e-12)
    modes = d.records.column("mode").to_pylist()
    for mode, share in d.summary["modes"].items():
        assert share["count"] == modes.count(mode), mode
