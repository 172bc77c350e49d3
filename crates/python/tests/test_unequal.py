"""Unequal swimmers (swimmer 2's speed ratio u = U₂/U₁ and length ratio λ = ℓ₂/ℓ₁)
and continuation in a ratio.

The expected values come from outside the code under test: identical swimmers'
results (ratios of 1 must change nothing), the closed form of the in-line relative
equilibrium of equal lengths (written here from docs/model.md), a cycle's period
computed before (docs/unequal.md), and the CLI on the same inputs.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import cohesion
from conftest import cli_json


def _inline_separation(p: int) -> float:
    """D with A(D) = 1/(D−1)^(p−1) − 1/(D+1)^(p−1) = 2 (bisection on (1, 10)): the
    separation of the in-line relative equilibrium of equal lengths, whatever the
    speed ratio (docs/model.md, "Unequal swimmers"; the brief of the issue)."""
    a = lambda d: 1 / (d - 1) ** (p - 1) - 1 / (d + 1) ** (p - 1) - 2  # noqa: E731
    lo, hi = 1.0 + 1e-12, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if a(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def test_the_closed_forms_of_the_inline_separation():
    assert _inline_separation(2) == pytest.approx(math.sqrt(2), abs=1e-14)
    d = _inline_separation(3)
    assert d == pytest.approx(1.683771565, abs=1e-9)
    assert (d * d - 1) ** 2 == pytest.approx(2 * d, abs=1e-12)


# ------------------------------------------------------- (a) ratios of 1 change nothing

ONES = {"speed_ratio": 1.0, "length_ratio": 1.0}


def test_ratios_of_one_are_identical_swimmers():
    assert cohesion.classify(1.0, 1.0, 0.0, **ONES).to_dict() == cohesion.classify(1.0, 1.0, 0.0).to_dict()
    a, b = cohesion.simulate(1.0, 1.0, 0.2, t_end=5, **ONES), cohesion.simulate(1.0, 1.0, 0.2, t_end=5)
    np.testing.assert_array_equal(a.states, b.states)
    x = cohesion.axis(-2, 2, 5)
    np.testing.assert_array_equal(cohesion.phase(x, x, **ONES).codes, cohesion.phase(x, x).codes)
    e1, e0 = cohesion.equilibria(model="2d", **ONES), cohesion.equilibria(model="2d")
    assert [e.kind for e in e1] == [e.kind for e in e0]
    np.testing.assert_array_equal([e.state for e in e1], [e.state for e in e0])
    assert cohesion.refine_orbit(1.0, 1.0, 0.0, **ONES).period == cohesion.refine_orbit(1.0, 1.0, 0.0).period
    b1, b0 = cohesion.boundary(max_separation=3, **ONES), cohesion.boundary(max_separation=3)
    np.testing.assert_array_equal(b1["I"].points, b0["I"].points)
    assert len(cohesion.orbit_family(1.0, 1.0, 0.0, points=3, **ONES)) == 3


# ------------------------------------------- (b) the in-line equilibrium of unequal speeds


@pytest.mark.parametrize("model, p", [("2d", 2), ("3d", 3)])
def test_the_inline_equilibrium_of_unequal_speeds_is_at_the_closed_form(model, p):
    d = _inline_separation(p)
    eq = cohesion.equilibria(model=model, speed_ratio=1.1, seeds=[11, 11, 6], refine=False)
    assert all(e.isolated for e in eq)
    for sign in (1, -1):
        near = [e for e in eq if np.max(np.abs(e.state - [0.0, sign * d, 0.0])) < 1e-9]
        assert len(near) == 1, [e.state for e in eq]
        assert near[0].kind == "inline"


# -------------------------------------------------------------- (c) continuation in u


def test_continuation_in_the_speed_ratio_has_a_branch_point_at_one():
    b = cohesion.continue_pair(0.0, 1.42, 0.0, model="2d", parameter="speed_ratio", at=1.1, to=0.9)
    assert b.parameter == "speed_ratio" and len(b) >= 3
    bps = b.of_kind("branch_point")
    assert len(bps) == 1
    assert bps[0]["value"] == pytest.approx(1.0, abs=1e-8)
    assert b.labels[bps[0]["index"]] == "branch_point"
    # Flat at D = √2: the in-line equilibrium does not move with u.
    np.testing.assert_allclose(b.states[:, 1], math.sqrt(2), atol=1e-9)
    np.testing.assert_allclose(b.states[:, [0, 2]], 0.0, atol=1e-9)
    assert b.values.min() <= 0.9 + 1e-12 or b.values.max() >= 1.1 - 1e-2
    assert b.eigenvalues.shape == (len(b), 3) and b.periods is None


# -------------------------------------------------------------- (d) a saddle cycle


def test_a_saddle_cycle_of_the_2d_pair():
    c = cohesion.refine_orbit(0.9465, 0.8129, -1.4331, model="2d", speed_ratio=0.5, length_ratio=1.49, period=1.3)
    assert isinstance(c, cohesion.Cycle)
    # Regression value: a separate shooting at rtol 1e-13 (docs/unequal.md); the Rust
    # tests check the cycle by Liouville's formula and its symmetries.
    assert c.period == pytest.approx(1.307167224609, abs=1e-8)
    assert c.stability == "saddle"
    assert abs(c.multipliers[c.trivial] - 1) < 1e-6
    assert c.pair == {"speed_ratio": 0.5, "length_ratio": 1.49}


def test_the_saddle_cycle_continued_in_the_length_ratio():
    args = dict(model="2d", parameter="length_ratio", at=1.49, to=1.45, speed_ratio=0.5, orbit=True, period=1.3, max_points=5)
    b = cohesion.continue_pair(0.9465, 0.8129, -1.4331, **args)
    assert b.parameter == "length_ratio" and b.other == 0.5 and len(b) == 5
    assert b.values[0] == pytest.approx(1.49, abs=1e-6)
    assert b.periods[0] == pytest.approx(1.307167224609, abs=1e-8)
    assert b.eigenvalues is None and b.multipliers.shape == (5, 3)
    assert np.all(b.unstable == 1)  # a saddle: one multiplier outside the unit circle


# ------------------------------------------------------------ (e) the CLI agrees


def _plain(x):
    return json.loads(json.dumps(x, default=lambda a: a.tolist()))


def test_classify_agrees_with_the_cli(cli):
    c = cohesion.classify(0.0, 2.0, 0.3, model="2d", speed_ratio=1.2)
    theirs = cli_json(cli, "classify", "--model", "2d", "--dx", "0", "--dy", "2", "--dtheta", "0.3", "--speed-ratio", "1.2")
    assert _plain(c.to_dict()) == theirs


def test_equilibria_agree_with_the_cli(cli):
    eq = cohesion.equilibria(model="2d", speed_ratio=1.1, seeds=[11, 11, 6], refine=False)
    theirs = cli_json(cli, "equilibria", "--model", "2d", "--speed-ratio", "1.1", "--seeds", "11,11,6", "--no-refine")
    assert len(eq) == len(theirs["equilibria"])
    for e, t in zip(eq, theirs["equilibria"]):
        assert e.kind == t["kind"] and e.stability == t["stability"]
        assert list(e.state) == t["state"]


def test_the_cycle_agrees_with_the_cli(cli):
    c = cohesion.refine_orbit(0.9465, 0.8129, -1.4331, model="2d", speed_ratio=0.5, length_ratio=1.49, period=1.3)
    args = ["--model", "2d", "--speed-ratio", "0.5", "--length-ratio", "1.49", "--period", "1.3"]
    theirs = cli_json(cli, "orbit", *args, "--dx", "0.9465", "--dy", "0.8129", "--dtheta=-1.4331")
    assert _plain(c.report) == theirs


def test_the_continuation_agrees_with_the_cli(cli):
    b = cohesion.continue_pair(0.0, 1.42, 0.0, model="2d", parameter="speed_ratio", at=1.1, to=0.9)
    theirs = cli_json(cli, "continue", "--model", "2d", "--parameter", "speed-ratio", "--from", "0,1.42,0", "--at", "1.1", "--to", "0.9")
    assert _plain(b.report) == theirs


def test_the_orbit_continuation_agrees_with_the_cli(cli):
    args = dict(model="2d", parameter="length_ratio", at=1.49, to=1.45, speed_ratio=0.5, orbit=True, period=1.3, max_points=5)
    b = cohesion.continue_pair(0.9465, 0.8129, -1.4331, **args)
    theirs = cli_json(cli, "continue", "--model", "2d", "--orbit", "--parameter", "length-ratio", "--speed-ratio", "0.5",
                      "--from=0.9465,0.8129,-1.4331", "--at", "1.49", "--to", "1.45", "--period", "1.3", "--max-points", "5")
    assert _plain(b.report) == theirs


def test_the_phase_diagram_agrees_with_the_cli(cli, tmp_path):
    from test_cli_agreement import _cli_phase, _same_diagram

    rows = _cli_phase(cli, tmp_path, "--model", "2d", "--dx=-2:2:5", "--dy=-2:2:5", "--dtheta", "0.4", "--speed-ratio", "1.1")
    d = cohesion.phase(cohesion.axis(-2, 2, 5), cohesion.axis(-2, 2, 5), 0.4, model="2d", speed_ratio=1.1)
    _same_diagram(rows, d)


def test_the_edge_agrees_with_the_cli(cli):
    e = cohesion.boundary(model="2d", speed_ratio=1.2, max_separation=3, edge_dy=[1.0], edge_tol=1e-3)
    assert isinstance(e, cohesion.CohesionEdge)
    args = ["--model", "2d", "--speed-ratio", "1.2", "--max-separation", "3", "--edge-dy", "1:1:1", "--edge-tol", "1e-3"]
    theirs = cli_json(cli, "boundary", *args)["edge"]
    assert len(e) == len(theirs)
    for k, t in enumerate(theirs):
        assert (e.dy[k], e.side[k], e.dx[k], e.inner[k]) == (t["dy"], t["side"], t["dx"], t["inner"])


def test_the_simulation_agrees_with_the_cli(cli):
    s = cohesion.simulate(1.0, 1.5, 0.1, model="2d", t_end=5, speed_ratio=0.8, length_ratio=1.3)
    theirs = cli_json(cli, "simulate", "--model", "2d", "--dx", "1", "--dy", "1.5", "--dtheta", "0.1", "--t-end", "5",
                      "--speed-ratio", "0.8", "--length-ratio", "1.3")
    last = np.concatenate([np.r_[w["centre"], w["orientation"]] for w in theirs["final_state"]])
    np.testing.assert_array_equal(s.states[-1], last)
    assert len(s.t) == theirs["samples"] and s.summary["configuration"] == theirs["configuration"]
    assert [w["speed"] for w in theirs["initial_state"]] == [1.0, 0.8]


# ------------------------------------------------------------ (f) bad values


@pytest.mark.parametrize("keyword, value", [("speed_ratio", 0.0), ("speed_ratio", 200.0), ("length_ratio", -1.0),
                                            ("length_ratio", math.nan), ("speed_ratio", math.inf)])
@pytest.mark.parametrize(
    "call",
    [
        lambda **k: cohesion.classify(1.0, 1.0, 0.0, **k),
        lambda **k: cohesion.simulate(1.0, 1.0, 0.0, t_end=1, **k),
        lambda **k: cohesion.phase([1.0], [1.0], **k),
        lambda **k: cohesion.equilibria(model="2d", **k),
        lambda **k: cohesion.boundary(model="2d", **k),
        lambda **k: cohesion.refine_orbit(1.0, 1.0, 0.0, **k),
        lambda **k: cohesion.orbit_family(1.0, 1.0, 0.0, **k),
    ],
    ids=["classify", "simulate", "phase", "equilibria", "boundary", "refine_orbit", "orbit_family"],
)
def test_a_bad_ratio_is_a_value_error_naming_it(call, keyword, value):
    with pytest.raises(ValueError, match=keyword):
        call(**{keyword: value})


@pytest.mark.parametrize("value", ["1.2", True, None, 1j])
def test_a_ratio_must_be_a_number(value):
    with pytest.raises(ValueError, match="speed_ratio must be a number"):
        cohesion.classify(1.0, 1.0, 0.0, speed_ratio=value)


def test_refusals_name_the_keyword():
    with pytest.raises(ValueError, match='speed_ratio must be 1 for the vortex rings .*model="3d" or "2d"'):
        cohesion.classify(1.0, 1.0, 0.0, model="ring", speed_ratio=1.1)
    with pytest.raises(ValueError, match="length_ratio must be 1 for the vortex rings"):
        cohesion.simulate(1.0, 1.0, 0.0, model="ring", length_ratio=0.5)
    with pytest.raises(ValueError, match="length_ratio = 0.5: families of orbits"):
        cohesion.orbit_family(1.0, 1.0, 0.0, length_ratio=0.5)
    with pytest.raises(ValueError, match="period"):
        cohesion.refine_orbit(1.0, 1.0, 0.0, period=5.0)
    with pytest.raises(ValueError, match="speed_ratio"):
        cohesion.simulate_swimmers([[0, 0], [1, 1]], [[0, 1], [0, 1]], model="2d", speed_ratio=2.0)
    with pytest.raises(ValueError, match="dx_max"):
        cohesion.equilibria(dx_max=3.0)
    with pytest.raises(ValueError, match="pair"):
        cohesion.classify(1.0, 1.0, 0.0, pair={"speed_ratio": 1.1, "length_ratio": 1.0})


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"parameter": "speed"}, "parameter must be"),
        ({"at": 0.0}, "^at "),
        ({"to": 1000.0}, "^to "),
        ({"to": 1.1}, "^to "),
        ({"speed_ratio": 1.2}, "speed_ratio = 1.2 conflicts"),
        ({"length_ratio": 0.0}, "length_ratio"),
        ({"model": "ring"}, "model"),
        ({"max_points": 1}, "max_points"),
        ({"step": 2.0}, "step"),
        ({"period": -1.0, "orbit": True}, "period"),
    ],
)
def test_continuation_refusals_name_the_keyword(kw, match):
    args = dict(model="2d", parameter="speed_ratio", at=1.1, to=0.9)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        cohesion.continue_pair(0.0, 1.42, 0.0, **args)


def test_the_new_results_pickle():
    import pickle

    b = cohesion.continue_pair(0.0, 1.42, 0.0, model="2d", parameter="speed-ratio", at=1.1, to=0.9)
    c = cohesion.refine_orbit(0.9465, 0.8129, -1.4331, model="2d", speed_ratio=0.5, length_ratio=1.49, period=1.3)
    b2, c2 = pickle.loads(pickle.dumps(b)), pickle.loads(pickle.dumps(c))
    np.testing.assert_array_equal(b2.states, b.states)
    assert b2.labels == b.labels and c2.period == c.period and c2.stability == c.stability


def test_the_in_line_speeds_of_unequal_swimmers(cli):
    # Equal lengths (3D): v₁ = 1 + u A/2, v₂ = u + A/2, A(d) = 1/(d − 1)² − 1/(d + 1)²,
    # by hand from the source–sink pairs on the axis (docs/cli.md, `cohesion speed`).
    u = 1.2
    c = cohesion.speed(speed_ratio=u, min_separation=1.5, max_separation=20.0, points=9)
    d = c.dy
    a = 1.0 / (d - 1.0) ** 2 - 1.0 / (d + 1.0) ** 2
    np.testing.assert_allclose(c.speed, 1.0 + u * a / 2.0, rtol=1e-12)
    np.testing.assert_allclose(c.speed_2, u + a / 2.0, rtol=1e-12)
    assert cohesion.speed().speed_2 is None
    doc = cli_json(cli, "speed", "--speed-ratio", "1.2", "--min-separation", "1.5", "--max-separation", "20", "--points", "9")
    np.testing.assert_array_equal(c.speed_2, [s["speed_2"] for s in doc["samples"]])
    # A longer swimmer 2 moves the default first separation beyond contact.
    assert cohesion.speed(length_ratio=3.0, points=3).dy[0] == pytest.approx(2.001)
    with pytest.raises(ValueError, match="min_separation"):
        cohesion.speed(length_ratio=3.0, min_separation=1.5)
    with pytest.raises(ValueError, match="speed_ratio"):
        cohesion.speed(speed_ratio=0.0)
