"""What the package costs beyond the solve, and a 1000-run sweep against the binary's.

    python python/bench.py [path/to/tumble]

1. One `tumble.run` call against the same solve timed inside Rust (`_solve_seconds`, the
   same build, one thread): the difference is the call's own cost (target ≤ 20 µs).
2. `tumble.sweep` over 1000 values against `tumble sweep … --range` with 1000 values and
   `--format json` (target: within 10 %). Best of several tries of each.
"""

import resource
import subprocess
import sys
import time

import tumble
from bench_timing import default_binary, least_interleaved
from tumble import _tumble

binary = sys.argv[1] if len(sys.argv) > 1 else default_binary()


def best(f, tries):
    out = []
    for _ in range(tries):
        start = time.perf_counter()
        f()
        out.append(time.perf_counter() - start)
    return min(out)


def per_call(f, n=200, batches=40):
    """The least mean time per call over `batches` batches of `n` calls: the noise of a
    shared machine only ever adds time, so the minimum is the cost."""
    return min(best(lambda: [f() for _ in range(n)], 1) / n for _ in range(batches))


# A run that is nearly all overhead (1 ms simulated), and the two presets (200 s).
cases = [("ariane5-om, 1 ms", tumble.Inputs.load("ariane5-om").with_values(
    {"run.duration_s": 1e-3, "run.output_step_s": 1e-3}))]
cases += [(p, tumble.Inputs.load(p)) for p in ("ariane5-om", "ariane5-frm")]
for label, inputs in cases:
    for _ in range(200):
        tumble.run(inputs)
    solve = call = with_summary = float("inf")
    for _ in range(5):  # interleaved, so both see the same load
        solve = min(solve, min(_tumble._solve_seconds(inputs, 200) for _ in range(8)))
        call = min(call, per_call(lambda: tumble.run(inputs), 200, 8))
        with_summary = min(with_summary, per_call(lambda: tumble.run(inputs).summary, 200, 8))
    print(f"{label}: solve {solve * 1e6:.1f} µs, tumble.run {call * 1e6:.1f} µs, "
          f"overhead {(call - solve) * 1e6:.1f} µs; with .summary {with_summary * 1e6:.1f} µs")

args = dict(param="initial.alpha_deg", range="0:99.9:0.1")
assert len(tumble.sweep("ariane5-frm", **args)) == 1000
cmd = [binary, "sweep", "ariane5-frm", "--param", "initial.alpha_deg", "--range", "0:99.9:0.1",
       "--format", "json"]


kinds = {
    "binary": (lambda: subprocess.run(cmd, check=True, capture_output=True), resource.RUSAGE_CHILDREN),
    "tumble.sweep": (lambda: tumble.sweep("ariane5-frm", **args), resource.RUSAGE_SELF),
    "with .rows": (lambda: tumble.sweep("ariane5-frm", **args).rows, resource.RUSAGE_SELF),
}
wall, cpus = least_interleaved(kinds, 15)
print("1000-run sweep, least of 15 (wall; CPU):")
for k in kinds:
    print(f"  {k}: {wall[k] * 1e3:.1f} ms ({(wall[k] / wall['binary'] - 1) * 100:+.1f} %); "
          f"{cpus[k] * 1e3:.1f} ms CPU ({(cpus[k] / cpus['binary'] - 1) * 100:+.1f} %)")
