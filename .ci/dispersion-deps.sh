#!/usr/bin/env bash
# The engines the dispersion tests run shards on: GNU parallel, and a one-node Slurm cluster
# (slurm-wlm with munge for its authentication). The tests start and stop the cluster
# themselves; this only installs the packages. Under CI=true a test whose packages are
# missing fails instead of skipping.
set -euo pipefail
missing=()
command -v parallel >/dev/null || missing+=(parallel)
command -v slurmctld >/dev/null || missing+=(slurm-wlm)
command -v munged >/dev/null || missing+=(munge)
if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi
if ! command -v apt-get >/dev/null; then
    echo "dispersion-deps: no apt-get; install ${missing[*]} by hand" >&2
    exit 0
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
