"""The result objects: pickling, dicts, shapes and dtypes of the phase diagram, and
the grid axis against the CLI's bits and checks.
"""

import csv
import math
import pickle

import numpy as np
import pytest

import cohesion
from conftest import cli_error, deep_equal, run_cli

#: Classes whose periods are those of a proven periodic orbit (docs/classifier.md).
PERIODIC = {"braid", "complex-braid", "oscillatory", "orbit", "complex-orbit"}


@pytest.fixture(scope="module")
def diagram():
    return cohesion.phase(cohesion.axis(-3, 3, 13), cohesion.axis(-3, 3, 13), [0.0, math.pi / 6])


# ------------------------------------------------------------------- pickle


RESULTS = {
    "classify": lambda: cohesion.classify(1.0, 1.0, 0.0),
    "classify_nonplanar": lambda: cohesion.classify_nonplanar(1.5, 1.0, 0.0, -15, -15),
    "phase": lambda: cohesion.phase(cohesion.axis(-2, 2, 5), cohesion.axis(-2, 2, 5), [0.0, 0.3]),
    "simulate": lambda: cohesion.simulate(1.0, 1.0, 0.0, t_end=3.0),
    "refine_orbit": lambda: cohesion.refine_orbit(1.0, 1.0, 0.0),
    "orbit_family": lambda: cohesion.orbit_family(1.0, 1.0, 0.0, points=4, multipliers=True),
    "equilibria": lambda: cohesion.equilibria(model="2d"),
    "boundary": lambda: cohesion.boundary(max_separation=5.0),
    "heteroclinic": lambda: cohesion.heteroclinic(2.0),
    "school": lambda: cohesion.school("triangle", t_end=2, snapshots=True, snapshot_dt=1),
    "milling": lambda: cohesion.milling((3, 5), stability=True),
    "speed": lambda: cohesion.speed(points=5),
    "phase_nonplanar": lambda: cohesion.phase_nonplanar([1.0, 1.5], [0.5, 1.0], 0.0, -15, [-15, 0]),
    "refine_orbit_nonplanar": lambda: cohesion.refine_orbit_nonplanar(1.5, 1.0, 0.0, -15, -15),
}


@pytest.mark.parametrize("name", sorted(RESULTS))
def test_results_pickle_and_unpickle_equal(name):
    r = RESULTS[name]()
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is type(r) and back is not r
    assert deep_equal(r, back)
    # The comparison can fail: a changed array is seen.
    if isinstance(r, list):
        r, back = r[0], back[0]
    arrays = [k for k, v in vars(r).items() if isinstance(v, np.ndarray) and v.size and v.dtype.kind == "f"]
    if arrays:
        changed = getattr(back, arrays[0]).copy()
        changed.flat[0] += 1.0
        object.__setattr__(back, arrays[0], changed)
        assert not deep_equal(r, back)


def test_classification_to_dict_and_equality():
    c = cohesion.classify(0.5, 1.0, 0.0)
    d = c.to_dict()
    assert d["class"] == c.motion == "complex-braid"
    assert (d["period"], d["t_event"], d["reason"], d["model"]) == (c.period, c.t_event, c.reason, "3d")
    assert d["state"] == [0.5, 1.0, 0.0]
    assert set(c.evidence) <= set(d) and all(d[k] == v for k, v in c.evidence.items())
    assert c == pickle.loads(pickle.dumps(c)) and c != cohesion.classify(1.0, 1.0, 0.0)


# -------------------------------------------------------------- PhaseDiagram


def test_phase_diagram_shapes_and_dtypes(diagram):
    assert diagram.codes.shape == (2, 13, 13)  # (len(dtheta), len(dy), len(dx))
    assert diagram.periods.shape == diagram.t_event.shape == diagram.codes.shape
    assert np.issubdtype(diagram.codes.dtype, np.integer) and diagram.codes.dtype == np.int16  # as documented
    one = cohesion.phase(cohesion.axis(-3, 3, 13), cohesion.axis(-1, 1, 5), 0.0)
    assert one.codes.shape == (5, 13)  # squeezed for one Δθ
    # Rows are Δy, columns Δx: the point codes[j, k] is (dx[k], dy[j]).
    j, k = 4, 11
    assert one.names[one.codes[j, k]] == cohesion.classify(one.dx[k], one.dy[j], 0.0).motion
    np.testing.assert_array_equal(
        cohesion.phase(cohesion.axis(-3, 3, 13), cohesion.axis(-3, 3, 13), 0.0).codes, diagram.codes[0]
    )


def test_names_fractions_and_periods(diagram):
    assert diagram.names == cohesion.CLASS_NAMES and diagram.names[-1] == "error"
    assert len(set(diagram.names)) == len(diagram.names)
    assert sum(diagram.fraction(n) for n in diagram.names) == pytest.approx(1.0, abs=1e-12)
    assert sum(diagram.counts().values()) == diagram.codes.size
    cls = diagram.classes()
    periodic = np.isin(cls, sorted(PERIODIC))
    assert periodic.any() and (~periodic).any()
    np.testing.assert_array_equal(np.isnan(diagram.periods), ~periodic)
    assert np.all(diagram.periods[periodic] > 0)
    assert np.all(np.isnan(diagram.t_event[diagram.mask("overlap")]))  # nothing integrated
    with pytest.raises(ValueError, match="class name"):
        diagram.mask("bread")


def test_names_and_axis_bits_are_the_clis(diagram, cli, tmp_path):
    # The names are those the CLI writes in its class column.
    out = tmp_path / "p.csv"
    assert run_cli(cli, "phase", "--dx=-3:3:13", "--dy=-3:3:13", "--out", str(out)).returncode == 0
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    written = [r["class"] for r in rows]
    assert set(written) <= set(cohesion.CLASS_NAMES)
    ix = {v: k for k, v in enumerate(diagram.dx)}
    iy = {v: k for k, v in enumerate(diagram.dy)}
    ours = [diagram.names[diagram.codes[0, iy[float(r["dy"])], ix[float(r["dx"])]]] for r in rows]
    assert ours == written
    # cohesion.axis has the CLI's bits (numpy.linspace need not).
    xs = sorted({float(r["dx"]) for r in rows})
    assert [v.hex() for v in xs] == [v.hex() for v in cohesion.axis(-3, 3, 13)]
    ys = sorted({float(r["dy"]) for r in rows})
    assert [v.hex() for v in ys] == [v.hex() for v in cohesion.axis(-3, 3, 13)]


def test_axis_formula():
    a = cohesion.axis(-5, 5, 101)
    k = np.arange(101)
    # x_k = start + (stop − start)·k/(count − 1) in the lower half, counted from stop above.
    want = np.where(2 * k <= 100, -5.0 + 10.0 * k / 100.0, 5.0 - 10.0 * (100 - k) / 100.0)
    np.testing.assert_array_equal(a, want)
    assert a[0] == -5.0 and a[-1] == 5.0 and a[50] == 0.0
    assert (a[::-1] == -a).all()  # symmetric about 0, bit for bit
    np.testing.assert_array_equal(cohesion.axis(2.5, 2.5, 1), [2.5])


@pytest.mark.parametrize("spec, args", [("2.5:9:1", (2.5, 9, 1)), ("1:0:3", (1, 0, 3)), ("0:1:0", (0, 1, 0))])
def test_axis_refuses_what_the_cli_refuses(cli, spec, args):
    # The CLI's message for --dx with the axis named `axis` (the library validates both).
    want = cli_error(cli, "phase", f"--dx={spec}", "--dy=1:1:1", "--out", "-").replace("--dx", "axis")
    with pytest.raises(ValueError) as e:
        cohesion.axis(*args)
    assert str(e.value) == want


def test_numpy_scalars_are_options_like_python_numbers():
    # A value taken from an array is a NumPy scalar: it means what the Python number does.
    plain = cohesion.classify(1.0, 1.0, 0.0, samples_per_period=64, t_max=500)
    same = cohesion.classify(np.float64(1.0), 1.0, 0.0, samples_per_period=np.int64(64), t_max=np.float32(500))
    assert same.to_dict() == plain.to_dict()
    f = cohesion.orbit_family(1.0, 1.0, 0.0, points=np.int64(3))
    np.testing.assert_array_equal(f.periods, cohesion.orbit_family(1.0, 1.0, 0.0, points=3).periods)
    with pytest.raises(ValueError, match="points must be a whole number"):
        cohesion.orbit_family(1.0, 1.0, 0.0, points=np.float64(3.0))


def test_phase_symmetry_is_a_flag():
    g = cohesion.axis(-2, 2, 5)
    filled = cohesion.phase(g, g, [0.0, 0.5, -0.5])
    computed = cohesion.phase(g, g, [0.0, 0.5, -0.5], symmetry=False)
    assert (filled.codes == computed.codes).all()
    with pytest.raises(ValueError, match="symmetry must be True or False"):
        cohesion.phase(g, g, symmetry=1)
