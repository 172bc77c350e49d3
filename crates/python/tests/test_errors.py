"""Bad input: a ValueError (or a RuntimeError for a computation that failed) with a
clear one-line message naming the value — never a crash of the interpreter.

The riskiest calls run in a fresh interpreter (conftest.run_python), so that a
segfault or an abort of the extension shows up as a return code, not as a dead
test run. Sizes are refused before any work: the refusals are timed, and their
peak memory is read from the child's rusage.
"""

import math

import numpy as np
import pytest

import cohesion
from conftest import run_python


def _raises(exc, call, *needles):
    with pytest.raises(exc) as e:
        call()
    msg = str(e.value)
    assert "\n" not in msg.strip(), msg
    for n in needles:
        assert n in msg, (n, msg)
    return msg


def test_unknown_model():
    for f in (
        lambda: cohesion.classify(1, 1, 0, model="4d"),
        lambda: cohesion.phase([1.0], [1.0], model="4d"),
        lambda: cohesion.equilibria(model="4d"),
        lambda: cohesion.boundary(model="4d"),
        lambda: cohesion.simulate(1, 1, 0, model="4d"),
        lambda: cohesion.refine_orbit(1, 1, 0, model="4d"),
    ):
        _raises(ValueError, f, '"4d"', "3d", "2d", "ring")


def test_unknown_option_is_named():
    msg = _raises(ValueError, lambda: cohesion.classify(1, 1, 0, t_mx=3), "t_mx")
    assert "t_max" in msg  # lists the options it knows
    _raises(ValueError, lambda: cohesion.phase([1.0], [1.0], rtl=1e-9), "rtl")
    _raises(ValueError, lambda: cohesion.simulate(1, 1, 0, out_dt=0.1), "out_dt")
    _raises(ValueError, lambda: cohesion.school("triangle", t_ed=1), "t_ed")
    _raises(ValueError, lambda: cohesion.defaults("classfy"), "classfy", "classify")


def test_wrong_type_of_an_option_is_named():
    _raises(ValueError, lambda: cohesion.classify(1, 1, 0, t_max="a"), "t_max")
    _raises(ValueError, lambda: cohesion.classify(1, 1, 0, samples_per_period=3.5), "samples_per_period")
    _raises(ValueError, lambda: cohesion.simulate(1, 1, 0, dt="x"), "dt")
    _raises(ValueError, lambda: cohesion.simulate(1, 1, 0, integrator="euler"), "integrator", "euler")
    _raises(ValueError, lambda: cohesion.heteroclinic(2.0, curve="x"), "curve", "in-line")
    _raises(ValueError, lambda: cohesion.classify("a", 1, 0), "dx", "'a'")
    _raises(ValueError, lambda: cohesion.phase([1.0], [1.0], threads=1.5), "threads", "1.5")
    _raises(ValueError, lambda: cohesion.classify(1, 1, 0, samples_per_period=-1), "samples_per_period")
    _raises(ValueError, lambda: cohesion.classify(1, 1, 0, samples_per_period=2**70), "samples_per_period")


def test_string_for_a_bool_option_is_refused():
    _raises(ValueError, lambda: cohesion.simulate(5.0, 0.5, 0.0, no_divergence="no", t_end=300), "no_divergence")


def test_bool_for_a_number_option_is_refused():
    _raises(ValueError, lambda: cohesion.classify(1.0, 1.0, 0.0, t_max=True), "t_max")


@pytest.mark.parametrize("kw", [{"rows": -1}, {"spacing": "x"}])
def test_bad_arrangement_parameter_is_named(kw):
    (name,) = kw
    msg = _raises(ValueError, lambda: cohesion.school("triangle", t_end=1, **kw), name)
    assert "missing" not in msg


@pytest.mark.parametrize("threads", [-1, 2**70])
def test_out_of_range_threads_is_a_value_error(threads):
    _raises(ValueError, lambda: cohesion.phase([1.0], [1.0], threads=threads), "threads")


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nonfinite_values(bad):
    _raises(ValueError, lambda: cohesion.classify(1.0, bad, 0.0), "finite", repr(bad).replace("nan", "NaN"))
    _raises(ValueError, lambda: cohesion.simulate(bad, 1.0, 0.0), "finite")
    _raises(ValueError, lambda: cohesion.refine_orbit(1.0, 1.0, bad), "finite")
    _raises(ValueError, lambda: cohesion.classify_nonplanar(1.5, 1.0, bad, -15, -15), "finite")
    _raises(ValueError, lambda: cohesion.phase([1.0, bad], [1.0]), "dx[1]", "finite")
    _raises(ValueError, lambda: cohesion.phase([1.0], [1.0], [0.0, 0.1, bad]), "dtheta[2]", "finite")
    _raises(ValueError, lambda: cohesion.simulate_swimmers([[0, 0], [bad, 1]], [[0, 1], [0, 1]]), "centres", "finite")


def test_bad_arrays_for_phase():
    _raises(ValueError, lambda: cohesion.phase([], [1.0]), "dx", "at least one")
    _raises(ValueError, lambda: cohesion.phase([1.0], np.zeros(0)), "dy", "at least one")
    _raises(ValueError, lambda: cohesion.phase(np.zeros((2, 2)), [1.0]), "dx", "1-D", "(2, 2)")
    _raises(ValueError, lambda: cohesion.phase([1.0], [1.0], [[0.0]]), "dtheta", "1-D")
    _raises(ValueError, lambda: cohesion.phase(["a"], [1.0]), "dx")
    _raises(ValueError, lambda: cohesion.phase([1.0], [1.0], threads=0), "threads", "0")
    _raises(ValueError, lambda: cohesion.axis(0, 1, 0), "count", "0")
    # Views, other dtypes: converted, not refused.
    d = cohesion.phase(np.arange(6.0)[::3] + 1.0, np.array([1], dtype=np.int32))
    assert d.codes.shape == (1, 2)


def test_start_in_contact_and_non_periodic_start():
    _raises(ValueError, lambda: cohesion.classify(0.0, 1.0, 0.0), "overlap", "charge_contact")
    _raises(ValueError, lambda: cohesion.classify(0.005, 0.0, 0.0), "overlap")
    _raises(ValueError, lambda: cohesion.simulate(0.0, 1.0, 0.0), "overlap")
    _raises(RuntimeError, lambda: cohesion.refine_orbit(5.0, 0.5, 0.0), "no periodic orbit", "divergence", "(5, 0.5, 0)")
    _raises(RuntimeError, lambda: cohesion.refine_orbit(0.0, 1.0, 0.0), "no periodic orbit", "overlap")
    _raises(ValueError, lambda: cohesion.heteroclinic(0.3), "dy", "branch point", "0.3")


def test_invalid_ranges_and_conflicts():
    _raises(ValueError, lambda: cohesion.milling((10, 3)), "3 ≤ lo ≤ hi", "10")
    _raises(ValueError, lambda: cohesion.milling((2, 5)), "3 ≤ lo ≤ hi")
    _raises(ValueError, lambda: cohesion.milling((3, 30000)), "30000", "20000")
    _raises(ValueError, lambda: cohesion.school("triangle", model="2d", summation="fmm", t_end=1), "summation", "model", "fmm")
    _raises(ValueError, lambda: cohesion.school("hexagon"), "arrangement", "hexagon")
    _raises(ValueError, lambda: cohesion.school("swimmers", t_end=1), "centres", "orientations")
    _raises(ValueError, lambda: cohesion.simulate(1, 1, 0.3, dz=0.0), "dtheta", "dz")
    _raises(ValueError, lambda: cohesion.simulate(1, 1, model="2d", dalpha_deg=10), "2d")
    _raises(ValueError, lambda: cohesion.classify_nonplanar(1.5, 1, 0, -15, -15, model="2d"), "3d", "2d")
    _raises(ValueError, lambda: cohesion.refine_orbit_nonplanar(1.5, 1, 0, -15, -15, model="2d"), "3d", "2d")
    _raises(ValueError, lambda: cohesion.phase_nonplanar([1.0], [math.nan]), "dy", "finite")
    _raises(ValueError, lambda: cohesion.speed(min_separation=0.5), "min_separation", "0.5")
    # What is not a real number is refused, not converted.
    _raises(ValueError, lambda: cohesion.phase(None, [1.0]), "dx", "real numbers")
    _raises(ValueError, lambda: cohesion.phase(["1", "2"], [1.0]), "dx", "real numbers")
    _raises(ValueError, lambda: cohesion.phase(np.array([1 + 1j]), [1.0]), "dx", "real numbers")
    _raises(ValueError, lambda: cohesion.classify(1, 1, 0, model=None), "model", "None")
    _raises(ValueError, lambda: cohesion.milling(-3), "n", "-3")
    # A school takes the parameters of its arrangement only, and one array shape.
    _raises(ValueError, lambda: cohesion.school("diamond", rows=2, n=999), "n", "diamond")
    _raises(ValueError, lambda: cohesion.school("triangle", centres=[[0, 0]], orientations=[[0, 1]]), "centres", "triangle")
    two = dict(centres=[[0, 0], [3, 0]], orientations=[[0, 1]], model="2d", t_end=1)
    _raises(ValueError, lambda: cohesion.school("swimmers", **two), "shape")
    _raises(ValueError, lambda: cohesion.school("triangle", snapshots="yes"), "snapshots")
    # No option that defaults to None takes a truth value.
    _raises(ValueError, lambda: cohesion.heteroclinic(2.0, family=True), "family", "True")
    _raises(ValueError, lambda: cohesion.simulate(1, 1, 0, t_end=3, output_dt=True), "output_dt", "True")
    _raises(ValueError, lambda: cohesion.simulate_swimmers([[0, 0], [1, 1]], [[0, 0], [0, 1]]), "zero length", "swimmer 1")
    _raises(ValueError, lambda: cohesion.simulate_swimmers([[0, 0], [1, 1]], [[0, 1, 0], [0, 1, 0]]), "shape")
    _raises(ValueError, lambda: cohesion.orbit_family(1, 1, 0, points=10**6), "points", "100000")
    _raises(ValueError, lambda: cohesion.simulate(1, 1, 0, max_steps=10), "max_steps")
    _raises(ValueError, lambda: cohesion.school("triangle", metrics_dt=1e-15, t_end=1), "metrics_dt")


def test_exception_of_a_progress_callback_propagates():
    def bad(done, total):
        raise ZeroDivisionError("from the callback")

    g = cohesion.axis(-3, 3, 31)
    with pytest.raises(ZeroDivisionError, match="from the callback"):
        cohesion.phase(g, g, progress=bad, threads=1)
    assert cohesion.classify(1.0, 1.0, 0.0).motion == "braid"  # still usable


# ------------------------------------------------- in a fresh interpreter

CHILD = r"""
import resource, sys, time
import numpy as np, cohesion
def peak_mib(): return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
before = peak_mib(); t = time.monotonic()
try:
    {call}
except {exc} as e:
    print("MESSAGE", str(e))
    print("SECONDS", time.monotonic() - t)
    print("GROWTH_MIB", peak_mib() - before)
    sys.exit(0)
print("NO ERROR")
sys.exit(3)
"""

RISKY = [
    # 10⁵ × 10⁵ = 10¹⁰ points from two arrays of 10⁵ values each: the point limit.
    ("cohesion.phase(np.zeros(100_000), np.zeros(100_000))", "ValueError", ["grid", "100000 (dy)", "points"]),
    # 10⁹ points, under the 2³² point limit: refused by memory (~0.9 KiB a point).
    ("cohesion.phase(np.zeros(10_000), np.zeros(10_000), np.zeros(10))", "ValueError", ["grid", "memory"]),
    ("cohesion.phase_nonplanar(np.zeros(100_000), np.zeros(100_000))", "ValueError", ["grid", "points"]),
    ("cohesion.speed(points=10**9)", "ValueError", ["points", "1000000000"]),
    ("cohesion.simulate(1.0, 1.0, 0.0, output_dt=1e-15)", "ValueError", ["output_dt", "memory"]),
    ("cohesion.simulate(1.0, 1.0, 0.0, t_end=1e300)", "ValueError", ["t_end"]),
    ("cohesion.simulate(1.0, 1.0, 0.0, integrator='rk4', dt=1e-12)", "ValueError", ["max_steps"]),
    ("cohesion.school('triangle', rows=100_000, t_end=1)", "ValueError", ["rows", "memory"]),
    ("cohesion.school('sphere', n=10**9, t_end=1)", "ValueError", ["n = 1000000000"]),
    ("cohesion.phase([1.0], [1.0], threads=10**6)", "ValueError", ["threads", "1000000"]),
    ("cohesion.classify(1.0, float('nan'), 0.0)", "ValueError", ["finite", "NaN"]),
    ("cohesion.heteroclinic(2.0, curve='in-line')", "RuntimeError", ["centre", "unstable manifold"]),
    ("cohesion.refine_orbit(5.0, 0.5, 0.0)", "RuntimeError", ["no periodic orbit"]),
]


@pytest.mark.parametrize("call, exc, needles", RISKY, ids=[r[0][:60] for r in RISKY])
def test_refused_in_a_fresh_interpreter_without_work(call, exc, needles):
    p = run_python(CHILD.replace("{call}", call).replace("{exc}", exc), timeout=60)
    assert p.returncode == 0, f"exit {p.returncode}\nstdout: {p.stdout}\nstderr: {p.stderr}"
    out = dict(line.split(" ", 1) for line in p.stdout.strip().splitlines())
    for n in needles:
        assert n in out["MESSAGE"], (n, out["MESSAGE"])
    assert float(out["SECONDS"]) < 2.0, out
    assert float(out["GROWTH_MIB"]) < 64, out  # nothing of the requested size allocated


def test_memory_budget_follows_the_address_space_limit():
    # Under `ulimit -v` (here: what the process maps + 1.5 GiB) the budget is 80 % of
    # the room left: 2000 × 2000 points (~3.3 GiB of results) must be refused up
    # front, not attempted (which would abort the process on allocation).
    code = r"""
import resource, sys
import numpy as np, cohesion
vm = [int(l.split()[1]) * 1024 for l in open('/proc/self/status') if l.startswith('VmSize:')][0]
soft, hard = vm + (3 << 29), resource.getrlimit(resource.RLIMIT_AS)[1]
resource.setrlimit(resource.RLIMIT_AS, (soft if hard == resource.RLIM_INFINITY else min(soft, hard), hard))
try:
    cohesion.phase(np.zeros(2000), np.zeros(2000))
except ValueError as e:
    print(e); sys.exit(0)
sys.exit(3)
"""
    p = run_python(code)
    assert p.returncode == 0, (p.returncode, p.stdout, p.stderr)
    assert "grid" in p.stdout and "2000 (dx)" in p.stdout and "memory" in p.stdout, p.stdout


def test_uncaught_error_exits_normally_with_a_traceback():
    p = run_python("import cohesion; cohesion.classify(0.0, 1.0, 0.0)")
    assert p.returncode == 1, (p.returncode, p.stderr)
    assert p.stderr.strip().splitlines()[-1].startswith("ValueError: the swimmers overlap"), p.stderr
    assert "Fatal Python error" not in p.stderr and "panicked" not in p.stderr
