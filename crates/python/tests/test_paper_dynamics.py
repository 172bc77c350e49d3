"""Reference values of Mabrouk & Floryan (arXiv 2404.13152) through the Python API:
the dynamics (orbits and their families, schools and rings, simulations, non-planar
orbits and slices).

Expected values: the paper's captions (Figs. 8, 10), its closed forms (co-linear
speed, facing equilibrium, boundary equations 13–14 and their slopes 1/2 and 1/√3),
symmetries of the reduced field (mirror M, the invariant line Δx = Δθ = 0,
reversibility), the reduced field written in conftest from docs/model.md (its
finite-difference Jacobian), and finite differences of the lab-frame flow.
"""

import math

import numpy as np
import pytest

import cohesion

PI = math.pi

# -------------------------------------------------------------------- orbits


def test_refined_braid_of_fig8c():
    o = cohesion.refine_orbit(1.0, 1.0, 0.0)
    assert o.kind == "braid" and o.symmetry == "R"
    assert o.period > 0 and o.residual < 1e-10
    # A reversible family: every multiplier is 1 (a Jordan block splits them ~√ε).
    assert o.multipliers.shape == (3,) and o.multipliers.dtype == np.complex128
    assert np.all(np.abs(o.multipliers - 1) < 1e-4), o.multipliers
    assert o.monodromy.shape == (3, 3)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(o.monodromy)), np.sort_complex(o.multipliers), atol=1e-6)
    # det M = exp ∫ div F dt > 0, and reversibility makes M similar to M⁻¹: det M = 1.
    assert abs(np.linalg.det(o.monodromy) - 1) < 1e-8
    # The period is the classifier's return time (event location, tighter tolerance).
    c = cohesion.classify(1.0, 1.0, 0.0, rtol=1e-12)
    assert abs(o.period - c.period) < 1e-8
    assert abs(o.period - cohesion.refine_orbit(1.0, 1.0, 0.0, rtol=1e-10).period) < 1e-8


def test_monodromy_and_drift_agree_with_the_lab_frame_flow():
    o = cohesion.refine_orbit(1.0, 1.0, 0.0)
    T, h, cols = o.period, 1e-5, []
    tight = dict(t_end=T, rtol=1e-13, atol=1e-15, output_dt=T / 4)
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        a = cohesion.simulate(*(o.state + e), **tight).reduced[-1]
        b = cohesion.simulate(*(o.state - e), **tight).reduced[-1]
        cols.append((a - b) / (2 * h))
    np.testing.assert_allclose(o.monodromy, np.column_stack(cols), atol=1e-6)
    s = cohesion.simulate(*o.state, **tight)
    assert s.t[-1] == T
    np.testing.assert_allclose(s.reduced[-1], o.state, atol=1e-9)  # periodic
    # Swimmer 1 starts at the origin along +y: its lab displacement is the drift.
    np.testing.assert_allclose(s.positions(1)[-1] - s.positions(1)[0], o.drift["translation"], atol=1e-8)
    assert abs(o.drift["rotation"]) < 1e-8


def test_orbit_family_of_the_braid():
    f = cohesion.orbit_family(1.0, 1.0, 0.0, points=10, multipliers=True)
    assert len(f) == 10 and f.states.shape == (10, 3) and f.periods.shape == (10,)
    assert all(k == "braid" for k in f.kinds)
    assert np.ptp(f.periods) > 0.1  # the period changes along the family (shear)
    # R-family: the start moves along Δθ = 0 at fixed Δy.
    assert np.all(f.states[:, 1] == 1.0) and np.all(f.states[:, 2] == 0.0)
    assert np.all(np.abs(f.states[:, 0] - 1.0) < 0.2)
    assert f.periods[np.argmin(np.abs(f.u))] == pytest.approx(f.base.period, abs=1e-9)
    assert f.multipliers.shape == (10, 3) and np.all(np.abs(f.multipliers - 1) < 1e-3)
    for k in (0, 9):
        c = cohesion.classify(*f.states[k], rtol=1e-12)
        assert c.motion == "braid" and abs(c.period - f.periods[k]) < 1e-7


# ------------------------------------------------------------- schools, rings


def test_milling_rings_grow_and_turn_rigidly():
    m = cohesion.milling((3, 8))
    assert list(m.n) == [3, 4, 5, 6, 7, 8] and m.failed == []
    assert np.all(np.diff(m.radius) > 0)
    assert np.all(np.abs(m.tilt) < 1e-12)  # tangent headings: the ring's reflection symmetry
    np.testing.assert_allclose(m.period, 2 * PI / m.omega, rtol=1e-12)
    # Independent check: the ring simulated in the lab frame turns rigidly by Ω t.
    n, R, w = 6, m.radius[3], m.omega[3]
    phi = 2 * PI * np.arange(n) / n
    c = R * np.column_stack([np.cos(phi), np.sin(phi)])
    t = m.period[3] / 4
    s = cohesion.simulate_swimmers(c, np.column_stack([-np.sin(phi), np.cos(phi)]), t_end=t, rtol=1e-12, atol=1e-14)
    rot = np.array([[math.cos(w * t), -math.sin(w * t)], [math.sin(w * t), math.cos(w * t)]])
    x = np.stack([s.positions(k)[-1] for k in range(1, n + 1)])
    np.testing.assert_allclose(x, c @ rot.T, atol=1e-9)


def test_school_metrics_of_an_aligned_lattice():
    s = cohesion.school("triangle", rows=3, spacing=2.0, t_end=5, snapshots=True, snapshot_dt=1)
    N = 6
    m = s.metrics
    assert {len(v) for v in m.values()} == {len(s.sizes)} and len(s.t) >= 3
    assert m["t"][0] == 0.0 and m["polarisation"][0] == pytest.approx(1.0, abs=1e-15)
    assert m["milling"][0] == pytest.approx(0.0, abs=1e-12)  # mirror-symmetric lattice
    assert s.summary["swimmers"] == N and list(s.swimmers) == list(range(1, N + 1))
    np.testing.assert_allclose(m["diverged_fraction"], 1 - m["largest"] / N, atol=1e-15)
    assert all(sum(z) == a for z, a in zip(s.sizes, m["alive"]))
    assert all(1 <= k <= N for c in s.collisions for k in c["swimmers"])
    # Polarisation |Σ n|/N and milling |Σ r̂ × n|/N recomputed from the snapshots.
    rows = {t: i for i, t in enumerate(m["t"])}
    checked = 0
    for snap in s.snapshots:
        assert list(snap["swimmers"]) == list(range(1, N + 1))
        i = rows.get(snap["t"])
        if i is None or snap["t"] == s.summary["t_final"]:
            continue
        c, n = snap["state"][:, : s.dim], snap["state"][:, s.dim :]
        assert m["polarisation"][i] == pytest.approx(np.linalg.norm(n.sum(0)) / N, abs=1e-12)
        r = c - c.mean(0)
        r /= np.linalg.norm(r, axis=1)[:, None]
        assert m["milling"][i] == pytest.approx(np.linalg.norm(np.cross(r, n).sum(0)) / N, abs=1e-12)
        checked += 1
    assert checked >= 2


# RK4's samples between steps and the states it locates at events are projected like
# its steps (HLW, Geometric Numerical Integration, §IV.4): unit orientations.


def test_school_final_orientations_are_unit():
    s = cohesion.school("triangle", rows=3, spacing=2.0, t_end=5)
    assert s.collisions, "precondition: the run ends at a located collision"
    np.testing.assert_allclose(np.linalg.norm(s.state[:, s.dim :], axis=1), 1.0, atol=1e-6)


def test_rk4_orientations_are_unit_up_to_the_collision():
    s = cohesion.simulate(0.5, 0.0, 0.0, integrator="rk4", t_end=5)
    assert s.outcome == "collision", "precondition: Fig. 8a collides"
    for k in (1, 2):
        np.testing.assert_allclose(np.linalg.norm(s.orientations(k), axis=1), 1.0, atol=1e-6)


# ---------------------------------------------------------------- simulate


@pytest.mark.parametrize("model, v", [("3d", 1 + 2 * 2 / 9), ("2d", 1 + 1 / 3)])
def test_inline_pair_stays_on_its_invariant_line_at_the_papers_speed(model, v):
    s = cohesion.simulate(0.0, 2.0, 0.0, model=model, t_end=10.0)
    assert s.outcome == "end_time" and s.events == []
    assert np.max(np.abs(s.reduced[:, 0])) <= 1e-12 and np.max(np.abs(s.reduced[:, 2])) <= 1e-12
    np.testing.assert_allclose(s.reduced[:, 1], 2.0, atol=1e-10)
    # v = 1 + 2|Δy|/(Δy² − 1)² (3D), 1 + 1/(Δy² − 1) (2D), paper §III.B/C.
    np.testing.assert_allclose(s.positions(1)[:, 1], v * s.t, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(s.positions(2)[:, 1], 2.0 + v * s.t, rtol=1e-9, atol=1e-9)


def test_shapes_unit_orientations_and_nonplanar_form():
    s = cohesion.simulate(1.0, 1.0, 0.0, t_end=20.0)
    assert s.dim == 2 and s.swimmers == 2 and s.states.shape == (len(s.t), 2 * 2 * 2)
    assert s.reduced.shape == (len(s.t), 3)
    for k in (1, 2):
        np.testing.assert_allclose(np.linalg.norm(s.orientations(k), axis=1), 1.0, atol=1e-9)
    a, b = math.radians(-15), math.radians(-15)
    n = cohesion.simulate(1.5, 1.0, dz=0.0, dalpha_deg=-15, dbeta_deg=-15, t_end=5.0)
    assert n.dim == 3 and n.states.shape == (len(n.t), 2 * 3 * 2) and n.reduced is None
    np.testing.assert_allclose(n.positions(2)[0], [1.5, 1.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(n.orientations(1)[0], [1.0, 0.0, 0.0], atol=1e-15)
    # n₂ = R_z(Δα) R_y(Δβ) e_x (paper §III.D).
    want = [math.cos(a) * math.cos(b), math.sin(a) * math.cos(b), -math.sin(b)]
    np.testing.assert_allclose(n.orientations(2)[0], want, atol=1e-15)
    for k in (1, 2):
        np.testing.assert_allclose(np.linalg.norm(n.orientations(k), axis=1), 1.0, atol=1e-9)
    three = cohesion.simulate_swimmers([[0, 0], [3, 0], [0, 4]], [[0, 2], [0, 1], [1, 1]], model="2d", t_end=1)
    assert three.states.shape == (len(three.t), 2 * 2 * 3)
    np.testing.assert_allclose(three.orientations(3)[0], [1 / math.sqrt(2)] * 2, atol=1e-15)  # normalised


def test_simulate_swimmers_equals_simulate_for_the_same_pair():
    a = cohesion.simulate(1.0, 1.0, 0.0, t_end=5.0)
    b = cohesion.simulate_swimmers([[0.0, 0.0], [1.0, 1.0]], [[0.0, 1.0], [0.0, 1.0]], t_end=5.0)
    np.testing.assert_array_equal(a.t, b.t)
    np.testing.assert_array_equal(a.states, b.states)
    t = PI / 6
    c = cohesion.simulate(1.0, 1.0, t, t_end=5.0)
    d = cohesion.simulate_swimmers([[0, 0], [1, 1]], [[0, 1], [-math.sin(t), math.cos(t)]], t_end=5.0)
    np.testing.assert_allclose(c.states, d.states, atol=1e-9)


@pytest.mark.parametrize("model", ["3d", "2d"])
def test_time_reversal_returns_to_the_start(model):
    # Flipping every orientation swaps sources and sinks and reverses the flow.
    x0 = cohesion.simulate(1.0, 1.0, 0.0, model=model, t_end=1e-3)
    fwd = cohesion.simulate(1.0, 1.0, 0.0, model=model, t_end=20.0, rtol=1e-12, atol=1e-14)
    end = fwd.states[-1].reshape(2, 4)
    back = cohesion.simulate_swimmers(end[:, :2], -end[:, 2:], model=model, t_end=20.0, rtol=1e-12, atol=1e-14)
    b = back.states[-1].reshape(2, 4)
    np.testing.assert_allclose(np.hstack([b[:, :2], -b[:, 2:]]).ravel(), x0.states[0], atol=1e-8)


def test_nonplanar_orbit_of_fig15b():
    o = cohesion.refine_orbit_nonplanar(1.5, 1.0, 0.0, -15, -15)
    assert o.guess_class == "relative-periodic" and o.returns == 1  # the paper's three-scale braid
    assert o.residual < 1e-10 and o.state.shape == (6,) and o.multipliers.shape == (6,)
    assert np.sum(np.abs(o.multipliers - 1) < 1e-4) >= 3  # the flow, the S¹ symmetry, |n|
    c = cohesion.classify_nonplanar(1.5, 1.0, 0.0, -15, -15, rtol=1e-12)
    assert c.motion == "relative-periodic" and abs(c.period - o.period) < 1e-6
    sc = o.screw
    assert sc["screw_angle_deg"] == pytest.approx(math.degrees(sc["screw_angle"]), rel=1e-12)
    assert np.linalg.norm(sc["axis"]) == pytest.approx(1.0, abs=1e-12)
    assert sc["periods_per_turn"] == pytest.approx(2 * PI / sc["screw_angle"], rel=1e-9)
    # The lab-frame motion repeats its rotation-invariant shape after T.
    s = cohesion.simulate(1.5, 1.0, dz=0.0, dalpha_deg=-15, dbeta_deg=-15, t_end=o.period, rtol=1e-12, atol=1e-14)

    def invariants(k):
        d = s.positions(2)[k] - s.positions(1)[k]
        n1, n2 = s.orientations(1)[k], s.orientations(2)[k]
        return np.array([np.linalg.norm(d), n1 @ n2, d @ n1, d @ n2, np.linalg.det(np.array([d, n1, n2]))])

    assert abs(invariants(0)[4]) > 0.1  # not planar
    np.testing.assert_allclose(invariants(-1), invariants(0), atol=1e-8)


def test_nonplanar_slices_planar_limit_and_z_symmetry():
    xs, ys, a = np.array([0.7, 1.5, 2.2]), np.array([-1.2, 0.5, 1.3]), 20.0
    d = cohesion.phase_nonplanar(xs, ys, 0.0, a, 0.0)
    assert d.axes == ("dy", "dx") and d.codes.shape == (3, 3)
    # Δz = Δβ = 0 is planar: the planar pair (−Δy, Δx, Δα) (swimmer 1 along +x → +y).
    want = [[cohesion.classify(-y, x, math.radians(a)).motion for x in xs] for y in ys]
    assert d.classes().tolist() == want
    # Z: z → −z maps Δβ to −Δβ.
    al, be = np.array([-60.0, -20.0, 10.0, 45.0]), np.array([-50.0, -15.0, 15.0, 50.0])
    e = cohesion.phase_nonplanar(1.5, 1.0, 0.0, al, be)
    assert e.axes == ("dbeta_deg", "dalpha_deg") and len(e.counts()) >= 2
    np.testing.assert_array_equal(e.codes, e.codes[::-1])


def test_a_planar_ring_pair_has_its_reduced_series_and_stays_in_its_plane():
    # The mirror z → −z maps the plane z = 0 to itself: a planar ring pair stays in it,
    # so its reduction starts at the configuration given.
    s = cohesion.simulate(0.5, 2.0, 0.3, model="ring", t_end=0.5)
    assert s.dim == 3 and s.reduced is not None and s.reduced.shape == (len(s.t), 3)
    np.testing.assert_allclose(s.reduced[0], [0.5, 2.0, 0.3], atol=1e-12)
    for k in (1, 2):
        assert np.max(np.abs(s.positions(k)[:, 2])) <= 1e-12
        assert np.max(np.abs(s.orientations(k)[:, 2])) <= 1e-12
