"""Long calls from Python: Ctrl-C stops a sweep promptly, progress is reported, the
thread count does not change the result, and the GIL is released while Rust works.
"""

import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import cohesion

# A sweep of many seconds on one thread (the 3d model, 160 801 points, every one
# classified: about 16 s on one core; the signal comes a second into it, so only a
# failure to stop costs the time).
N_LONG = 401
LONG = f"cohesion.phase(cohesion.axis(-5, 5, {N_LONG}), cohesion.axis(-5, 5, {N_LONG}), threads=1, symmetry=False, progress=seen.append_pair)"

CHILD = r"""
import sys, time
import cohesion
class Seen(list):
    def append_pair(self, done, total): self.append((done, total))
seen = Seen()
print("START", flush=True)
t = time.monotonic()
try:
    {call}
    print("FINISHED", time.monotonic() - t, flush=True)
except KeyboardInterrupt:
    print("INTERRUPTED", time.monotonic() - t, flush=True)
    print("SEEN", seen[-1] if seen else None, flush=True)
    # The library is still usable after the interruption.
    print("AFTER", cohesion.classify(1.0, 1.0, 0.0).motion, flush=True)
"""


def _start(call: str) -> subprocess.Popen:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", PYTHONFAULTHANDLER="1")
    return subprocess.Popen(
        [sys.executable, "-c", CHILD.replace("{call}", call)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


#: One integration of minutes: the Fig. 8c braid (bounded) to t = 10⁶ at a tight
#: tolerance, sampled sparsely.
ONE_LONG_RUN = "cohesion.simulate(1.0, 1.0, 0.0, t_end=1e6, rtol=1e-13, output_dt=1e3, max_steps=10**9)"


def _interrupt(call: str) -> tuple:
    """Starts `call` in a child, sends SIGINT a second into it; returns the child's
    output lines (as a dict keyed by their first word), its stderr and the seconds
    from the signal to its end."""
    p = _start(call)
    try:
        assert p.stdout.readline().strip() == "START"
        time.sleep(1.0)  # under way (progress is reported every 0.5 s)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=30)
        waited = time.monotonic() - sent
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert p.returncode == 0, (p.returncode, err)
    assert "Fatal" not in err and "panicked" not in err, err
    return dict(line.split(" ", 1) for line in out.strip().splitlines()), err, waited


@pytest.mark.skipif(not hasattr(signal, "SIGINT") or os.name != "posix", reason="needs POSIX signals")
def test_ctrl_c_stops_a_single_long_integration_promptly():
    lines, err, waited = _interrupt(ONE_LONG_RUN)
    assert "INTERRUPTED" in lines and "FINISHED" not in lines, (lines, err)
    assert waited < 3.0, waited
    assert lines["AFTER"].strip() == "braid"


@pytest.mark.skipif(not hasattr(signal, "SIGINT") or os.name != "posix", reason="needs POSIX signals")
def test_ctrl_c_stops_a_sweep_promptly():
    lines, err, waited = _interrupt(LONG)
    assert "INTERRUPTED" in lines, (lines, err)
    # Promptly: within a few seconds of the signal, not after the whole grid.
    assert waited < 3.0, waited
    done, total = eval(lines["SEEN"])
    assert total == N_LONG * N_LONG and done < total, (done, total)
    assert lines["AFTER"].strip() == "braid"


@pytest.mark.skipif(os.name != "posix", reason="needs POSIX signals")
def test_uncaught_ctrl_c_ends_the_interpreter_as_python_does():
    code = "import cohesion\nprint('START', flush=True)\n" + LONG.replace("progress=seen.append_pair", "progress=None")
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        assert p.stdout.readline().strip() == "START"
        time.sleep(1.0)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    # CPython ends an uncaught KeyboardInterrupt by SIGINT (exit status −2), traceback on stderr.
    assert p.returncode in (-signal.SIGINT, 130, 1), (p.returncode, err)
    assert "KeyboardInterrupt" in err and "Fatal" not in err and "panicked" not in err, err


def test_progress_callable_is_called_with_done_and_total():
    calls = []
    g = cohesion.axis(-3, 3, 41)
    d = cohesion.phase(g, g, threads=1, progress=lambda done, total: calls.append((done, total)))
    assert calls, "never called"
    assert all(isinstance(a, int) and isinstance(b, int) for a, b in calls)
    dones = [a for a, _ in calls]
    assert dones == sorted(dones)  # non-decreasing
    assert {b for _, b in calls} == {d.codes.size}
    assert calls[-1] == (41 * 41, 41 * 41)


def test_progress_true_writes_a_line_to_stderr(capsys):
    cohesion.phase(cohesion.axis(-1, 1, 3), cohesion.axis(1, 2, 2), progress=True)
    err = capsys.readouterr().err
    assert "phase: 6/6 (100 %)" in err and err.endswith("\n"), repr(err)
    cohesion.phase(cohesion.axis(-1, 1, 3), cohesion.axis(1, 2, 2), progress=False)
    assert capsys.readouterr().err == ""


def test_thread_count_does_not_change_the_result():
    g = cohesion.axis(-3, 3, 21)
    a = cohesion.phase(g, g, [0.0, 0.4], threads=1)
    b = cohesion.phase(g, g, [0.0, 0.4], threads=2)
    np.testing.assert_array_equal(a.codes, b.codes)
    np.testing.assert_array_equal(a.periods, b.periods)  # bit for bit (NaN where none)
    np.testing.assert_array_equal(a.t_event, b.t_event)


def test_gil_is_released_during_a_sweep():
    def spin(counter, stop):
        while not stop.is_set():
            counter[0] += 1

    def count_during(work):
        counter, stop = [0], threading.Event()
        th = threading.Thread(target=spin, args=(counter, stop))
        th.start()
        t = time.monotonic()
        work()
        elapsed = time.monotonic() - t
        stop.set()
        th.join()
        return counter[0], elapsed

    # Every configuration classified (no symmetry fill), about a second of work.
    g = cohesion.axis(-3, 3, 101)
    during, elapsed = count_during(lambda: cohesion.phase(g, g, threads=1, symmetry=False))
    assert elapsed > 0.3, "the sweep is too short to tell"
    idle, _ = count_during(lambda: time.sleep(elapsed))  # the GIL free the whole time
    # Held by the sweep, the loop would run only in the 100 ms polls' gaps, if at all.
    assert during > 0.2 * idle, (during, idle, elapsed)


@pytest.mark.skipif(not hasattr(signal, "SIGINT") or os.name != "posix", reason="needs POSIX signals")
def test_ctrl_c_stops_a_family_of_orbits_without_a_panic():
    # Every integration of the continuation fails once cancelled: the solvers must
    # stop on it (a NaN Jacobian), not panic in an SVD (checked in _interrupt).
    lines, err, waited = _interrupt("cohesion.orbit_family(1.0, 1.0, 0.0, points=100000, step=1e-4, rtol=1e-13)")
    assert "INTERRUPTED" in lines and "FINISHED" not in lines, (lines, err)
    assert waited < 3.0, waited


FORK = r"""
import multiprocessing as mp
import cohesion

def work(_):
    s = cohesion.school("sphere", n=300, t_end=0.2, metrics_dt=0.1, snapshot_dt=0.1)
    return cohesion.classify(1.0, 1.0, 0.0).motion, int(s.summary["swimmers"])

if __name__ == "__main__":
    before = work(0)          # the parent uses the parallel sums first
    with mp.get_context("fork").Pool(2) as pool:
        print("CHILDREN", pool.map(work, [0, 1]) == [before, before], flush=True)
"""


@pytest.mark.skipif(os.name != "posix", reason="needs fork")
def test_a_forked_child_runs_studies_after_its_parent(tmp_path):
    # multiprocessing's `fork` copies a process whose thread pools are gone: every
    # call has a pool of its own, so the child does not wait for the parent's.
    script = tmp_path / "fork.py"
    script.write_text(FORK)
    p = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "CHILDREN True", (p.stdout, p.stderr)
