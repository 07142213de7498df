"""Shared helpers: the `tumble` binary the package is compared against, and how to call it."""

import csv
import io
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def binary() -> pathlib.Path:
    """$TUMBLE_BIN, else the workspace's release build (`cargo build --release`)."""
    given = os.environ.get("TUMBLE_BIN")
    if given:
        return pathlib.Path(given)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    return target / "release" / "tumble"


@pytest.fixture(scope="session")
def tumble_bin() -> pathlib.Path:
    path = binary()
    if not path.is_file():
        pytest.fail(f"no tumble binary at {path}: run `cargo build --release` or set TUMBLE_BIN")
    return path


def cli(tumble_bin, *args):
    """Runs the binary from the repository root; returns (exit code, stdout, stderr)."""
    out = subprocess.run(
        [str(tumble_bin), *args], cwd=REPO, capture_output=True, text=True, timeout=300
    )
    return out.returncode, out.stdout, out.stderr


def cli_json(tumble_bin, *args):
    code, out, err = cli(tumble_bin, *args, "--format", "json")
    assert code == 0, err
    return json.loads(out)


def cli_message(tumble_bin, *args):
    """The one-line message of a failing command, without the `tumble: ` prefix."""
    code, out, err = cli(tumble_bin, *args)
    assert code != 0 and out == "", (args, code, out)
    lines = err.rstrip("\n").split("\n")
    assert len(lines) == 1 and lines[0].startswith("tumble: "), err
    return code, lines[0][len("tumble: "):]


def cli_csv(tumble_bin, *args):
    """A run's CSV time series as {column: float64 array}."""
    code, out, err = cli(tumble_bin, *args, "--format", "csv")
    assert code == 0, err
    rows = list(csv.reader(io.StringIO(out)))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[k]) for r in body]) for k, name in enumerate(header)}


def set_flags(values):
    """A dict of overrides as the binary's --set flags, values as the package spells them."""
    flags = []
    for key, value in values.items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif value is None:
            text = "default"
        else:
            text = repr(value) if isinstance(value, float) else str(value)
        flags += ["--set", f"{key}={text}"]
    return flags
