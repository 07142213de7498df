"""Solves release the GIL, and Ctrl-C (KeyboardInterrupt) stops a long call promptly."""

import _thread
import threading
import time

import pytest

import tumble

# One run of about a few tenths of a second: a tight tolerance over a long fall.
SLOW = {"run.rtol": 1e-12, "run.atol": 1e-14, "run.duration_s": 50000, "run.output_step_s": 10}


def timed(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def run_slow():
    tumble.run("ariane5-frm", set=SLOW)


def two_at_once():
    threads = [threading.Thread(target=run_slow) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def test_two_threads_solve_in_about_the_time_of_one():
    run_slow()  # warm up
    assert timed(run_slow) > 0.05, "the run is too short to time"
    # Serialised by the GIL, two runs take twice one, always. Other work on a shared machine
    # can take a core away for a while, so each try times one then two at once, and one try
    # in five under 1.7× is enough.
    tries = []
    for _ in range(5):
        one, both = timed(run_slow), timed(two_at_once)
        tries.append(f"{one:.3f} s vs {both:.3f} s")
        if both < 1.7 * one:
            return
    pytest.fail("two runs at once took ≥ 1.7× one in every try: " + ", ".join(tries))


def count_while_alive(worker):
    """How fast the calling thread counts while `worker` runs: it starts and joins `worker`."""
    worker.start()
    start, n = time.perf_counter(), 0
    while worker.is_alive():
        n += 1
    worker.join()
    return n / (time.perf_counter() - start)


def test_python_runs_while_another_thread_solves():
    # Whatever the load on the machine: with the GIL held the main thread would not advance
    # while the solve runs (but for one switch interval, 5 ms); released, it runs about as
    # fast as beside a thread that only sleeps.
    run_slow()
    idle = count_while_alive(threading.Thread(target=time.sleep, args=(0.3,)))
    solving = count_while_alive(threading.Thread(target=run_slow))
    assert solving > 0.1 * idle, f"{solving:.0f} loops/s beside a solve, {idle:.0f} beside a sleep"


def interrupt_after(seconds):
    sent = []

    def fire():
        sent.append(time.perf_counter())
        _thread.interrupt_main()

    timer = threading.Timer(seconds, fire)
    timer.start()
    return timer, sent


def test_keyboard_interrupt_stops_a_huge_sweep_promptly():
    # The largest sweep allowed (a 10⁶-run sweep is refused: MAX_RUNS): minutes of work.
    assert tumble.MAX_RUNS == 100_000
    timer, sent = interrupt_after(1.0)
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        tumble.sweep("ariane5-frm", param="initial.alpha_deg", range=(0, 99_999e-3, 1e-3))
    stopped = time.perf_counter()
    timer.join()
    assert sent, "the sweep ended before the interrupt"
    assert stopped - sent[0] < 0.5, f"{stopped - sent[0]:.3f} s from Ctrl-C to the exception"
    assert stopped - start < 3.0
    # The package still works afterwards.
    assert tumble.run("ariane5-om").summary["mode"]["kind"] == "OM"


def test_keyboard_interrupt_stops_one_long_run_promptly():
    long = dict(SLOW, **{"run.rtol": 1e-13, "run.atol": 1e-20, "run.duration_s": 1e5,
                         "run.output_step_s": 1e3})
    timer, sent = interrupt_after(0.3)
    with pytest.raises(KeyboardInterrupt):
        tumble.run("ariane5-frm", set=long)
    stopped = time.perf_counter()
    timer.join()
    assert sent and stopped - sent[0] < 0.5


def test_a_sweep_in_another_thread_runs_beside_the_main_one():
    results = {}
    worker = threading.Thread(
        target=lambda: results.setdefault(
            "sweep", tumble.sweep("ariane5-om", param="initial.alpha_deg", range="0:20:5")
        )
    )
    worker.start()
    run = tumble.run("ariane5-frm")
    worker.join()
    assert len(results["sweep"]) == 5 and run.summary["mode"]["kind"] == "FRM"


def test_keyboard_interrupt_stops_a_long_dispersion_promptly():
    # A million samples: many minutes of work on any machine.
    timer, sent = interrupt_after(1.0)
    with pytest.raises(KeyboardInterrupt):
        tumble.mc("ariane5-frm", samples=1_000_000)
    stopped = time.perf_counter()
    timer.join()
    assert sent, "the dispersion ended before the interrupt"
    assert stopped - sent[0] < 0.5, f"{stopped - sent[0]:.3f} s from Ctrl-C to the exception"
    assert tumble.mc("ariane5-om", samples=10).summary["samples"] == 10


def test_python_runs_while_another_thread_runs_a_dispersion():
    done = []
    dispersion = threading.Thread(
        target=lambda: done.append(tumble.mc("ariane5-frm", samples=2000).summary))
    idle = count_while_alive(threading.Thread(target=time.sleep, args=(0.3,)))
    running = count_while_alive(dispersion)
    assert done and done[0]["samples"] == 2000
    assert running > 0.1 * idle, f"{running:.0f} loops/s beside mc, {idle:.0f} beside a sleep"
