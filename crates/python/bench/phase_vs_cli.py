"""The speed check of the Python package: ``cohesion.phase`` on an N × N grid takes
within 10 % of ``cohesion phase`` on the same grid, both measured in one run.

In one process, R times and interleaved (the order swapped every repeat, so that a
drift of the machine's load hits both alike), it times

* the CLI, ``cohesion phase --model M --dx=-5:5:N --dy=-5:5:N --out TMP.csv``, as a
  subprocess (wall time: start, sweep, CSV), and
* ``cohesion.phase(cohesion.axis(-5, 5, N), cohesion.axis(-5, 5, N), model=M)``
  (wall time of the call),

both on all cores (or ``--threads T``; a run that got fewer cores than the others,
the machine being busy, is pointed out), checks that every point gets the same class
in both after every repeat (the CSV's ``dx``, ``dy``, ``class`` columns, matched to
the axis bit for bit; docs/data.md), and prints each run's wall and CPU time, the
medians of the wall times and their ratio Python / CLI with a verdict against 1.10.

Run (after ``cargo build --release -p cohesion-cli`` and ``pip install ./crates/python``):

    python crates/python/bench/phase_vs_cli.py                  # 201 × 201, 3 repeats: a minute on 2 cores
    python crates/python/bench/phase_vs_cli.py --n 51 --repeats 5 --model 2d

Exit status: 0 within 10 %, 1 slower, 2 the classes differ (or the CLI is missing or failed).
"""

import argparse
import csv
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import cohesion

LIMIT = 1.10
ROOT = Path(__file__).resolve().parents[3]  # crates/python/bench/ → the workspace


def fail(message):
    """Stops with `message` on stderr and exit status 2."""
    sys.stdout.flush()
    print(message, file=sys.stderr)
    sys.exit(2)


def run_cli(cli, model, n, threads, out):
    """Wall and CPU seconds of one ``cohesion phase`` run writing `out`."""
    cmd = [str(cli), "phase", "--model", model, f"--dx=-5:5:{n}", f"--dy=-5:5:{n}", "--out", str(out)]
    if threads:
        cmd += ["--threads", str(threads)]
    env = dict(os.environ, COHESION_PROGRESS_SECONDS="0")
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        fail(f"the CLI failed ({' '.join(cmd)}): {p.stderr.strip()}")
    return wall, (after.ru_utime - cpu.ru_utime) + (after.ru_stime - cpu.ru_stime)


def run_python(model, n, threads):
    """Wall and CPU seconds of one ``cohesion.phase`` call, and its diagram."""
    ax = cohesion.axis(-5.0, 5.0, n)
    cpu = resource.getrusage(resource.RUSAGE_SELF)
    t = time.perf_counter()
    d = cohesion.phase(ax, ax, model=model, threads=threads)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_SELF)
    return wall, (after.ru_utime - cpu.ru_utime) + (after.ru_stime - cpu.ru_stime), d


def cli_codes(path, n):
    """The CLI's classes as codes of shape (dy, dx), from its CSV."""
    ax = cohesion.axis(-5.0, 5.0, n)
    codes = np.full((n, n), -1, dtype=np.int16)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            x, y = float(row["dx"]), float(row["dy"])
            k, j = np.searchsorted(ax, x), np.searchsorted(ax, y)
            if k >= n or j >= n or ax[k] != x or ax[j] != y:
                fail(f"the CLI's point ({row['dx']}, {row['dy']}) is not on cohesion.axis(-5, 5, {n}) bit for bit")
            if codes[j, k] != -1:
                fail(f"the CLI wrote the point ({row['dx']}, {row['dy']}) twice")
            if row["class"] not in cohesion.CLASS_NAMES:
                fail(f"the CLI wrote the unknown class {row['class']!r}")
            codes[j, k] = cohesion.CLASS_NAMES.index(row["class"])
    if (codes == -1).any():
        fail(f"the CLI's CSV misses {np.count_nonzero(codes == -1)} points")
    return codes


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--n", type=int, default=201, help="grid points per axis on [-5, 5] (default 201)")
    p.add_argument("--repeats", "-r", type=int, default=3, help="timed runs of each (default 3)")
    p.add_argument("--model", default="3d", choices=["3d", "2d", "ring"])
    p.add_argument("--cli", type=Path, default=ROOT / "target" / "release" / "cohesion",
                   help="the cohesion binary (default: target/release/cohesion of this workspace)")
    p.add_argument("--threads", type=int, default=None, help="threads of both (default: one per core)")
    a = p.parse_args()
    if a.n < 2 or a.repeats < 1:
        p.error(f"--n must be at least 2 and --repeats at least 1, got {a.n} and {a.repeats}")
    if not a.cli.is_file():
        fail(f"no CLI at {a.cli}: build it with `cargo build --release -p cohesion-cli` or pass --cli PATH")
    version = subprocess.run([str(a.cli), "--version"], capture_output=True, text=True).stdout.strip()
    print(f"{a.n} × {a.n} grid on [-5, 5]², model {a.model}, {a.repeats} repeats, "
          f"threads {a.threads or 'all'} of {os.cpu_count()} cores")
    print(f"CLI {a.cli} ({version}); Python package cohesion {cohesion.__version__} ({Path(cohesion.__file__).parent})")
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")

    with tempfile.TemporaryDirectory(prefix="phase-vs-cli-") as tmp:
        # Warm-up of both on a small grid (page cache, thread pools), not timed.
        run_cli(a.cli, a.model, 11, a.threads, Path(tmp) / "warm.csv")
        run_python(a.model, 11, a.threads)
        cli_t, py_t, cli_c, py_c = [], [], [], []
        for r in range(a.repeats):
            out = Path(tmp) / f"phase-{r}.csv"
            for which in (("cli", "python") if r % 2 == 0 else ("python", "cli")):
                if which == "cli":
                    wall, cpu = run_cli(a.cli, a.model, a.n, a.threads, out)
                    cli_t.append(wall)
                    cli_c.append(cpu)
                else:
                    wall, cpu, d = run_python(a.model, a.n, a.threads)
                    py_t.append(wall)
                    py_c.append(cpu)
                print(f"  repeat {r + 1}: {which:<6} {wall:8.3f} s wall, {cpu:8.3f} s CPU", flush=True)
            codes = cli_codes(out, a.n)
            differ = np.count_nonzero(codes != d.codes)
            if differ:
                j, k = np.argwhere(codes != d.codes)[0]
                fail(f"the classes differ at {differ} of {codes.size} points, e.g. (dx, dy) = "
                     f"({float(d.dx[k])!r}, {float(d.dy[j])!r}): CLI {cohesion.CLASS_NAMES[codes[j, k]]}, "
                     f"Python {d.names[d.codes[j, k]]}")
    print(f"  same classes at all {a.n * a.n} points in every repeat: {d.counts()}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    cli_m, py_m = statistics.median(cli_t), statistics.median(py_t)
    ratio = py_m / cli_m
    print(f"median CPU time: CLI {statistics.median(cli_c):.3f} s, Python {statistics.median(py_c):.3f} s")
    # CPU/wall of each run: runs that got fewer cores than the others met other work.
    used = [c / w for c, w in zip(cli_c + py_c, cli_t + py_t)]
    if min(used) < 0.75 * max(used):
        print(f"note: the machine was busy during some runs (cores used {min(used):.2f} to {max(used):.2f}); "
              "rerun on an idle machine for a fair verdict")
    print(f"median: CLI {cli_m:.3f} s, Python {py_m:.3f} s; ratio Python/CLI {ratio:.3f}")
    if ratio <= LIMIT:
        print(f"PASS: cohesion.phase is within 10 % of cohesion phase ({ratio:.3f} ≤ {LIMIT:.2f})")
        return 0
    print(f"FAIL: cohesion.phase is {100 * (ratio - 1):.0f} % slower than cohesion phase ({ratio:.3f} > {LIMIT:.2f})")
    return 1


if __name__ == "__main__":
    sys.exit(main())
