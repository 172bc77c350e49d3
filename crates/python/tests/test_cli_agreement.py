"""The CLI and the package on the same inputs: the same classes, periods, reports and
error messages.

Both front ends call the same library (cohesion-studies) on bit-identical inputs
(`cohesion.axis` reproduces the CLI's grid bits; decimal strings written with
`repr` parse back to the same f64), each point is computed independently of the
thread schedule (the CLI's own tests: a different thread count gives the same
bytes), and the CLI writes the shortest decimal that reads back to the same f64
(docs/data.md). So periods and event times agree *exactly*, not just to 1e-12:
any difference would mean the two front ends computed something different.
"""

import csv
import json
import math

import numpy as np
import pytest

import cohesion
from conftest import cli_error, cli_json, run_cli


def _plain(x):
    """A result as the JSON types (tuples → lists, NumPy → lists)."""
    return json.loads(json.dumps(x, default=lambda a: a.tolist()))


def _num(text: str) -> float:
    return math.nan if text == "" else float(text)


def _cli_phase(cli, tmp_path, *args):
    out = tmp_path / "phase.csv"
    p = run_cli(cli, "phase", *args, "--out", str(out))
    assert p.returncode == 0, p.stderr
    with open(out, newline="") as f:
        return list(csv.DictReader(f))


def _same_diagram(rows, d):
    """Every CSV row has the class, period and event time of the package's point."""
    ix = {v: k for k, v in enumerate(d.dx)}
    iy = {v: k for k, v in enumerate(d.dy)}
    it = {v: k for k, v in enumerate(d.dtheta)}
    codes = d.codes.reshape(len(d.dtheta), len(d.dy), len(d.dx))
    periods = d.periods.reshape(codes.shape)
    t_event = d.t_event.reshape(codes.shape)
    assert len(rows) == codes.size
    seen = set()
    for r in rows:
        k = (it[float(r["dtheta"])], iy[float(r["dy"])], ix[float(r["dx"])])  # exact bits
        seen.add(k)
        assert d.names[codes[k]] == r["class"], (r, d.names[codes[k]])
        for mine, theirs in ((periods[k], _num(r["period"])), (t_event[k], _num(r["t_event"]))):
            assert (math.isnan(mine) and math.isnan(theirs)) or mine == theirs, (r, mine)
    assert len(seen) == codes.size


def test_phase_3d_grid(cli, tmp_path):
    rows = _cli_phase(cli, tmp_path, "--model", "3d", "--dx=-3:3:13", "--dy=-3:3:13")
    d = cohesion.phase(cohesion.axis(-3, 3, 13), cohesion.axis(-3, 3, 13))
    assert len(d.counts()) >= 4
    _same_diagram(rows, d)


def test_phase_2d_grid_at_a_nonzero_dtheta(cli, tmp_path):
    rows = _cli_phase(cli, tmp_path, "--model", "2d", "--dx=-3:3:11", "--dy=-3:3:11", "--dtheta", "0.5")
    d = cohesion.phase(cohesion.axis(-3, 3, 11), cohesion.axis(-3, 3, 11), 0.5, model="2d")
    _same_diagram(rows, d)


def test_phase_dtheta_slices(cli, tmp_path):
    rows = _cli_phase(cli, tmp_path, "--dx=-2:2:7", "--dy=-2:2:7", "--dtheta-slices", "3")
    ts = sorted({float(r["dtheta"]) for r in rows})
    np.testing.assert_allclose(ts, [math.pi / 3, 2 * math.pi / 3, math.pi], rtol=1e-15)  # kπ/N
    d = cohesion.phase(cohesion.axis(-2, 2, 7), cohesion.axis(-2, 2, 7), ts)
    assert d.codes.shape == (3, 7, 7)
    _same_diagram(rows, d)


def test_phase_points_file_of_arbitrary_values(cli, tmp_path):
    xs, ys, ts = [-1.3, 0.0, 0.7, 2.1], [0.9, 1.6, -2.35], [0.2, -0.4]
    pts = tmp_path / "points.csv"
    pts.write_text("dx,dy,dtheta\n" + "".join(f"{x!r},{y!r},{t!r}\n" for t in ts for y in ys for x in xs))
    rows = _cli_phase(cli, tmp_path, "--points", str(pts))
    _same_diagram(rows, cohesion.phase(xs, ys, ts))


@pytest.mark.parametrize(
    "q, model, opts, flags",
    [
        ((1.0, 1.0, 0.0), "3d", {}, []),
        ((0.5, 1.0, 0.0), "3d", {}, []),
        ((5.0, 0.5, 0.0), "3d", {}, []),
        ((-0.5, 1.5, math.pi / 4), "3d", {}, []),
        ((1.0, 1.0, 0.0), "2d", {"rtol": 1e-12, "t_max": 500.0}, ["--classify-rtol", "1e-12", "--t-max", "500"]),
        ((0.0, 3.0, math.pi), "3d", {"samples_per_period": 64}, ["--samples-per-period", "64"]),
    ],
)
def test_classify_json(cli, q, model, opts, flags):
    doc = cli_json(cli, "classify", "--model", model, *(f"--{n}={v!r}" for n, v in zip(("dx", "dy", "dtheta"), q)), *flags)
    c = cohesion.classify(*q, model=model, **opts)
    assert _plain(c.to_dict()) == doc


@pytest.mark.parametrize("p", [(1.5, 1.0, 0.0, -15.0, -15.0), (1.0, 1.0, 0.5, 0.0, 0.0)])
def test_classify_nonplanar_json(cli, p):
    flags = [f"--{n}={v!r}" for n, v in zip(("dx", "dy", "dz", "dalpha", "dbeta"), p)]
    doc = cli_json(cli, "classify", *flags)
    c = cohesion.classify_nonplanar(*p)
    assert _plain(c.to_dict()) == doc


def test_the_model_is_named_as_the_cli_names_it(cli):
    # The parse is case-blind in both; the name written back is the canonical one.
    doc = cli_json(cli, "classify", "--model", "2D", "--dx", "1", "--dy", "1")
    c = cohesion.classify(1.0, 1.0, 0.0, model="2D")
    assert c.model == doc["model"] == "2d" and _plain(c.to_dict()) == doc


def test_orbit_json(cli):
    doc = cli_json(cli, "orbit", "--dx", "1", "--dy", "1", "--dtheta", "0")
    o = cohesion.refine_orbit(1.0, 1.0, 0.0)
    assert _plain(o.report) == doc
    assert o.period == doc["period"]
    np.testing.assert_array_equal(o.monodromy, np.reshape(doc["monodromy"], (3, 3), order="F"))  # column-major
    np.testing.assert_array_equal(o.multipliers, [complex(*z) for z in doc["multipliers"]])


def test_orbit_family_json(cli):
    doc = cli_json(cli, "orbit-family", "--from", "1,1,0", "--points", "12")
    f = cohesion.orbit_family(1.0, 1.0, 0.0, points=12, multipliers=True)
    ms = doc["members"]
    np.testing.assert_array_equal(f.periods, [m["period"] for m in ms])
    np.testing.assert_array_equal(f.u, [m["u"] for m in ms])
    np.testing.assert_array_equal(f.states, [m["state"] for m in ms])
    assert f.kinds == [m["kind"] for m in ms]
    np.testing.assert_array_equal(f.multipliers, [[complex(*z) for z in m["multipliers"]] for m in ms])
    assert _plain(f.summary) == doc["summary"]


def test_equilibria_json(cli):
    for model in ("3d", "2d"):
        doc = cli_json(cli, "equilibria", "--model", model)["equilibria"]
        eqs = cohesion.equilibria(model=model)
        assert [e.kind for e in eqs] == [d["kind"] for d in doc]
        for e, d in zip(eqs, doc):
            np.testing.assert_array_equal(e.state, d["state"])
            np.testing.assert_array_equal(e.eigenvalues, [complex(*z) for z in d["eigenvalues"]])
            assert (e.stability, e.residual, e.isolated) == (d["stability"], d["residual"], d["isolated"])


def test_boundary_json(cli):
    doc = cli_json(cli, "boundary", "--model", "3d", "--max-separation", "10")
    b = cohesion.boundary(max_separation=10.0)
    assert _plain(b.branch_points) == doc["branch_points"] and b.paper_slope == doc["paper_slope"]
    for br, d in zip(b, doc["branches"]):
        assert br.name == d["name"] and br.end_slope == d["end_slope"] and br.stop == d["stop"]
        np.testing.assert_array_equal(br.points[:, :2], [[p["dx"], p["dy"]] for p in d["points"]])


def test_heteroclinic_json(cli):
    doc = cli_json(cli, "heteroclinic", "--dy", "2")
    h = cohesion.heteroclinic(2.0)
    assert h.curve == doc["curve"]
    for c, d in zip(h.branches, doc["branches"]):
        assert (c.outcome, c.side, c.time, c.residual) == (d["outcome"], d["side"], d["time"], d["residual"])
        np.testing.assert_array_equal(c.path, d["path"])
        assert (c.target is None) == (d["to"] is None)
        if c.target is not None:
            np.testing.assert_array_equal(c.target, d["to"])


def test_milling_json(cli):
    doc = cli_json(cli, "milling", "--n", "3:6", "--stability")
    m = cohesion.milling((3, 6), stability=True)
    for key in ("n", "radius", "tilt", "omega", "period", "growth_symmetric", "growth_asymmetric", "fastest_mode"):
        np.testing.assert_array_equal(getattr(m, key), [r[key] for r in doc["rows"]], err_msg=key)


def test_simulate_json(cli):
    doc = cli_json(cli, "simulate", "--dx", "1", "--dy", "1", "--dtheta", "0.3", "--t-end", "5")
    s = cohesion.simulate(1.0, 1.0, 0.3, t_end=5.0)
    assert len(s.t) == doc["samples"] and s.outcome == doc["outcome"] and s.t[-1] == doc["t_end"]
    last = np.concatenate([np.r_[w["centre"], w["orientation"]] for w in doc["final_state"]])
    np.testing.assert_array_equal(s.states[-1], last)
    np.testing.assert_array_equal(s.reduced[-1], doc["final_reduced"])
    assert s.summary["max_unit_norm_error"] == doc["max_unit_norm_error"]


def test_school_json(cli, tmp_path):
    doc = cli_json(cli, "school", "--rows", "3", "--spacing", "2", "--t-end", "5", "--out", str(tmp_path / "s"))
    s = cohesion.school("triangle", rows=3, spacing=2.0, t_end=5)
    doc.pop("peak_memory_kib")
    assert _plain(s.summary) == doc




def test_phase_nonplanar_slice(cli, tmp_path):
    rows = _cli_phase(cli, tmp_path, "--nonplanar", "--dx=-3:3:9", "--dy=-3:3:9", "--dalpha=-15", "--dbeta=-15")
    d = cohesion.phase_nonplanar(cohesion.axis(-3, 3, 9), cohesion.axis(-3, 3, 9), 0.0, -15.0, -15.0)
    assert d.axes == ("dy", "dx") and len(rows) == d.codes.size and len(d.counts()) >= 4
    ix = {v: k for k, v in enumerate(d.dx)}
    iy = {v: k for k, v in enumerate(d.dy)}
    for r in rows:
        k = (iy[float(r["dy"])], ix[float(r["dx"])])
        assert d.names[d.codes[k]] == r["class"], r
        p = _num(r["period"])
        assert (math.isnan(p) and math.isnan(d.periods[k])) or p == d.periods[k], r


def test_nonplanar_orbit_json(cli):
    doc = cli_json(cli, "orbit", "--dx", "1.5", "--dy", "1", "--dz", "0", "--dalpha=-15", "--dbeta=-15")
    o = cohesion.refine_orbit_nonplanar(1.5, 1.0, 0.0, -15.0, -15.0)
    assert _plain(o.report) == doc
    assert o.period == doc["period"] and o.screw["screw_angle"] == doc["screw_angle"]


@pytest.mark.parametrize("model", ["3d", "2d"])
def test_speed_json(cli, model):
    doc = cli_json(cli, "speed", "--model", model, "--points", "20")
    s = cohesion.speed(model=model, points=20)
    for key in ("dy", "speed", "near", "far"):
        np.testing.assert_array_equal(getattr(s, key), [r[key] for r in doc["samples"]], err_msg=key)


# ----------------------------------------------------------- error messages


def _kw(line: str, flag, keyword) -> str:
    """The CLI's line with each flag spelt as its keyword (one or a tuple of each)."""
    flags, keywords = (flag, keyword) if isinstance(flag, tuple) else ((flag,), (keyword,))
    for f, k in zip(flags, keywords):
        assert f in line, line
        line = line.replace(f, k)
    return line


ERRORS = [
    (["classify", "--dx", "1", "--dy", "1", "--t-max=-1"], "--t-max", "t_max", lambda: cohesion.classify(1, 1, 0, t_max=-1)),
    (["classify", "--dx", "1", "--dy", "1", "--classify-rtol=-1"], "--classify-rtol", "rtol", lambda: cohesion.classify(1, 1, 0, rtol=-1)),
    (["classify", "--dx", "1", "--dy", "1", "--samples-per-period", "3"], "--samples-per-period", "samples_per_period", lambda: cohesion.classify(1, 1, 0, samples_per_period=3)),
    (["classify", "--dx", "1", "--dy", "1", "--equilibrium-tol", "0"], "--equilibrium-tol", "equilibrium_tol", lambda: cohesion.classify(1, 1, 0, equilibrium_tol=0)),
    (["classify", "--dx", "1", "--dy", "1", "--divergence-radius", "nan"], "--divergence-radius", "divergence_radius", lambda: cohesion.classify(1, 1, 0, divergence_radius=math.nan)),
    (["classify", "--dx", "0", "--dy", "1"], ("--charge-contact", "--body-contact"), ("charge_contact", "body_contact"), lambda: cohesion.classify(0, 1, 0)),
    (["simulate", "--dx", "1", "--dy", "1", "--t-end=-5"], "--t-end", "t_end", lambda: cohesion.simulate(1, 1, 0, t_end=-5)),
    (["simulate", "--dx", "1", "--dy", "1", "--integrator", "rk4", "--dt", "0"], "--dt", "dt", lambda: cohesion.simulate(1, 1, 0, integrator="rk4", dt=0)),
    (["orbit-family", "--from", "1,1,0", "--points", "1"], "--points", "points", lambda: cohesion.orbit_family(1, 1, 0, points=1)),
    (["boundary", "--max-separation", "0.5"], "--max-separation", "max_separation", lambda: cohesion.boundary(max_separation=0.5)),
    (["heteroclinic", "--dy", "0.3"], "--dy", "dy", lambda: cohesion.heteroclinic(0.3)),
    (["heteroclinic", "--dy=-1"], "--dy", "dy", lambda: cohesion.heteroclinic(-1)),
    (["phase", "--dx=1:1:1", "--dy=1:1:1", "--threads", "0", "--out", "/nonexistent/x.csv"], "--threads", "threads", lambda: cohesion.phase([1.0], [1.0], threads=0)),
]


@pytest.mark.parametrize("args, flag, keyword, call", ERRORS, ids=[f"{e[0][0]}-{e[2] if isinstance(e[2], str) else 'overlap'}" for e in ERRORS])
def test_value_error_is_the_cli_line_with_the_keyword(cli, args, flag, keyword, call):
    want = _kw(cli_error(cli, *args), flag, keyword)
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == want


def test_school_conflict_names_both_keywords(cli, tmp_path):
    line = cli_error(cli, "school", "--model", "2d", "--summation", "fmm", "--t-end", "1", "--out", str(tmp_path / "s"))
    with pytest.raises(ValueError) as e:
        cohesion.school("triangle", model="2d", summation="fmm", t_end=1)
    assert str(e.value) == line.replace("--summation", "summation").replace("--model", "model")


def test_failed_orbit_is_a_runtime_error_with_the_cli_message(cli):
    line = cli_error(cli, "orbit", "--dx", "5", "--dy", "0.5")
    with pytest.raises(RuntimeError) as e:
        cohesion.refine_orbit(5.0, 0.5, 0.0)
    assert str(e.value) == line and "divergence" in line


@pytest.mark.parametrize("flag, q", [("--dx", (math.nan, 1.0, 0.0)), ("--dy", (1.0, math.inf, 0.0)), ("--dtheta", (1.0, 1.0, math.inf))])
def test_nonfinite_coordinate_named_as_the_cli_names_it(cli, flag, q):
    args = ["classify", *(f"--{n}={v!r}" for n, v in zip(("dx", "dy", "dtheta"), q))]
    want = _kw(cli_error(cli, *args), flag, flag[2:])
    with pytest.raises(ValueError) as e:
        cohesion.classify(*q)
    assert str(e.value) == want


@pytest.mark.parametrize("spec, n", [("10:3", (10, 3)), ("3:30000", (3, 30000))])
def test_milling_errors_name_the_keyword_n(cli, spec, n):
    want = _kw(cli_error(cli, "milling", "--n", spec), "--n", "n")
    with pytest.raises(ValueError) as e:
        cohesion.milling(n)
    assert str(e.value).replace('"', "") == want.replace('"', "")
