"""What the two benchmarks share: where the binary is, and wall and CPU time taken interleaved."""

import os
import pathlib
import resource
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def default_binary():
    """$TUMBLE_BIN, else the release build under $CARGO_TARGET_DIR or target/."""
    return os.environ.get("TUMBLE_BIN", str(
        pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "tumble"))


def cpu(who):
    r = resource.getrusage(who)
    return r.ru_utime + r.ru_stime


def measure(f, who):
    """(wall, CPU) seconds of one call; CPU counts every thread, and no waiting for a core."""
    c, w = cpu(who), time.perf_counter()
    f()
    return time.perf_counter() - w, cpu(who) - c


def least_interleaved(kinds, tries):
    """For `kinds` = {name: (call, RUSAGE_SELF or RUSAGE_CHILDREN)}: the least wall and the
    least CPU seconds of each over `tries` rounds, interleaved so each sees the same load."""
    times = {k: [] for k in kinds}
    for _ in range(tries):
        for k, (f, who) in kinds.items():
            times[k].append(measure(f, who))
    wall = {k: min(t[0] for t in v) for k, v in times.items()}
    cpus = {k: min(t[1] for t in v) for k, v in times.items()}
    return wall, cpus
