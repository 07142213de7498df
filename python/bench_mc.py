"""A dispersion from Python against the binary's, same preset, same samples, same machine.

    python python/bench_mc.py [SAMPLES [TRIES]]    (default 100000 samples, 3 tries)

Times, interleaved so each sees the same load, the least of TRIES of:
`tumble mc ariane5-frm --samples N --format json` (summary only) and with `--out x.parquet`
(records written), `tumble.mc("ariane5-frm", samples=N)` and the same with `.records` read
into a pyarrow.Table. Wall and CPU seconds (CPU over every thread; it counts no waiting for a
core, so it is the steadier of the two on a shared machine).
"""

import pathlib
import resource
import subprocess
import sys
import tempfile

import tumble
from bench_timing import default_binary, least_interleaved

try:
    import pyarrow  # noqa: F401  imported once here, so its import is not timed
except ImportError:
    sys.exit("bench_mc.py needs pyarrow: pip install pyarrow")

binary = default_binary()
samples = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
tries = int(sys.argv[2]) if len(sys.argv) > 2 else 3
out = pathlib.Path(tempfile.mkdtemp()) / "records.parquet"
cmd = [binary, "mc", "ariane5-frm", "--samples", str(samples), "--format", "json"]


kinds = {
    "binary, summary": (lambda: subprocess.run(cmd, check=True, capture_output=True),
                        resource.RUSAGE_CHILDREN),
    "binary, --out .parquet": (
        lambda: subprocess.run(cmd + ["--out", str(out), "--force"], check=True,
                               capture_output=True), resource.RUSAGE_CHILDREN),
    "tumble.mc": (lambda: tumble.mc("ariane5-frm", samples=samples), resource.RUSAGE_SELF),
    "tumble.mc + .records": (lambda: tumble.mc("ariane5-frm", samples=samples).records,
                             resource.RUSAGE_SELF),
}
wall, cpus = least_interleaved(kinds, tries)
base = "binary, --out .parquet"
print(f"{samples} samples of ariane5-frm, least of {tries} (wall; CPU), against `{base}`:")
for k in kinds:
    print(f"  {k}: {wall[k]:.2f} s ({(wall[k] / wall[base] - 1) * 100:+.1f} %); "
          f"{cpus[k]:.2f} s CPU ({(cpus[k] / cpus[base] - 1) * 100:+.1f} %)")
