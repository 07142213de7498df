#!/usr/bin/env bash
# The Python package on a clean clone: builds it into a fresh virtual environment (maturin
# from PyPI), builds the release binary it is compared against, runs the pytest suite and
# every example. Exits non-zero on any failure, including a pytest run that collects nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

python=${PYTHON:-python3}
if ! "$python" -c 'import sys; sys.exit(sys.version_info < (3, 9))'; then
    echo "python/ci.sh: needs Python 3.9 or newer ($python)" >&2
    exit 1
fi
target=${CARGO_TARGET_DIR:-$root/target}
export CARGO_TARGET_DIR=$target
venv=${TUMBLE_VENV:-$target/python-ci-venv}

"$python" -m venv --clear "$venv"
# As if activated: the build backend runs the `maturin` command from here.
export PATH="$venv/bin:$PATH"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    maturin numpy pandas pyarrow pytest mypy
# maturin is in the environment already, so the build needs no isolated copy of it.
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-build-isolation ./python

cargo build --release --bin tumble
export TUMBLE_BIN=$target/release/tumble

# From python/, so `tumble` comes from the environment, not from the source folder.
(cd python && "$venv/bin/python" -m pytest -q -p no:cacheprovider tests)

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for example in examples/python/*.py; do
    echo "== $example"
    (cd "$out" && "$venv/bin/python" "$root/$example")
done
