"""Reference values of Mabrouk & Floryan (arXiv 2404.13152) through the Python API:
the pair studies (classification, equilibria, boundary, connections, speed).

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
from conftest import (
    bisect,
    facing_root_3d,
    jacobian_fd,
    paper_boundary_dx,
    paper_boundary_residual,
    reduced_field,
)

PI = math.pi

# ------------------------------------------------------------------ classify


@pytest.mark.parametrize(
    "q, motion",
    [
        ((0.5, 0.0, 0.0), "collision"),  # Fig. 8a
        ((5.0, 0.5, 0.0), "divergence"),  # Fig. 8b
        ((1.0, 1.0, 0.0), "braid"),  # Fig. 8c
        ((0.5, 1.0, 0.0), "complex-braid"),  # Fig. 8d
        ((-0.5, 1.5, PI / 4), "orbit"),  # Fig. 10a
        ((10.0, 1.0, 0.0), "divergence"),  # far apart, outside the boundary (slope 1/2)
        ((0.0, 2.0, 0.0), "following"),  # co-linear, same heading (§III.B)
        ((0.0, 3.0, PI), "following"),  # facing: converges to the facing equilibrium
    ],
)
def test_paper_configurations_are_classified_as_in_the_paper(q, motion):
    c = cohesion.classify(*q)
    assert c.motion == motion, c
    assert c.cohesive == (motion not in ("collision", "divergence"))


def test_fig8c_braid_is_periodic_and_translating():
    c = cohesion.classify(1.0, 1.0, 0.0)
    assert c.motion == "braid"
    assert c.period is not None and c.period > 0
    # A braid translates: heading change per period within rotation_tol of 0.
    assert abs(c.evidence["rotation"]) < cohesion.defaults("classify")["rotation_tol"]
    assert tuple(c.evidence["self_intersections"]) == (0, 0)
    # Reversibility: the period is twice the time between returns to Δθ = 0.
    cr = c.evidence["crossings"]
    assert cr[0] == 0.0 and math.isclose(c.period, 2 * (cr[1] - cr[0]), rel_tol=1e-6)


@pytest.mark.parametrize("model, p", [("3d", 3), ("2d", 2)])
@pytest.mark.parametrize("dy", [3.0, 4.0])
def test_inside_the_paper_boundary_is_cohesive_outside_diverges(model, p, dy):
    dx = paper_boundary_dx(p, dy)  # eq. (13)/(14) by bisection
    inside = cohesion.classify(0.9 * dx, dy, 0.0, model=model, t_max=20000)
    outside = cohesion.classify(1.1 * dx, dy, 0.0, model=model, t_max=20000)
    assert inside.motion in ("braid", "complex-braid"), inside
    assert outside.motion == "divergence", outside


XS = np.linspace(-3.9, 3.7, 15) + 0.013
YS = np.linspace(-3.8, 3.6, 15) + 0.007


def test_mirror_maps_classes_to_themselves():
    # M: (Δx, Δy, Δθ) → (−Δx, Δy, −Δθ) is a symmetry of F; at Δθ = 0 the reversor
    # M∘T also reflects across Δy = 0.
    a = cohesion.phase(XS, YS)
    assert len(a.counts()) >= 3  # a non-trivial diagram
    b = cohesion.phase(-XS, YS)
    np.testing.assert_array_equal(a.codes, b.codes)
    np.testing.assert_allclose(a.periods, b.periods, rtol=1e-8, equal_nan=True)
    np.testing.assert_array_equal(a.codes, cohesion.phase(XS, -YS).codes)
    t = PI / 6
    np.testing.assert_array_equal(cohesion.phase(XS, YS, t).codes, cohesion.phase(-XS, YS, -t).codes)


# ---------------------------------------------------------------- equilibria


@pytest.mark.parametrize("model, p", [("3d", 3), ("2d", 2)])
def test_facing_equilibrium(model, p):
    y = facing_root_3d() if model == "3d" else math.sqrt(2.0)
    assert model == "2d" or abs(y - 1.684) < 5e-4  # the paper's "≈ 1.684"
    eqs = cohesion.equilibria(model=model)
    facing = [e for e in eqs if e.kind == "facing"]
    assert len(facing) == 1
    e = facing[0]
    assert e.isolated
    np.testing.assert_allclose(e.state, [0.0, y, PI], atol=1e-12)
    assert e.residual < 1e-13
    assert np.linalg.norm(reduced_field(e.state, p)) < 1e-12
    assert e.eigenvalues.dtype == np.complex128 and e.eigenvalues.shape == (3,)
    # Along the co-linear line: d/dΔy of the paper's approach rate.
    s = y * y - 1
    slope = 4 / s**2 - 16 * y * y / s**3 if p == 3 else -4 * y / s**2
    assert np.min(np.abs(e.eigenvalues - slope)) < 1e-9 * abs(slope)
    # The whole spectrum: that of the finite-difference Jacobian of F.
    fd = np.sort_complex(np.linalg.eigvals(jacobian_fd(e.state, p)))
    np.testing.assert_allclose(np.sort_complex(e.eigenvalues), fd, rtol=1e-6, atol=1e-6)
    # Time reversal: the facing-away equilibrium at −Δy with negated eigenvalues.
    away = [x for x in eqs if x.kind == "facing_away"][0]
    np.testing.assert_allclose(away.state[:2], [0.0, -y], atol=1e-12)
    np.testing.assert_allclose(np.sort(away.eigenvalues.real), np.sort(-e.eigenvalues.real), rtol=1e-9)


def test_equilibria_are_zeros_of_the_field_with_its_eigenvalues():
    for model, p in (("3d", 3), ("2d", 2)):
        for e in cohesion.equilibria(model=model):
            assert np.linalg.norm(reduced_field(e.state, p)) < 1e-10, e
            if e.kind.startswith("boundary_branch"):
                continue  # a bifurcation point: eigenvalues ~ 0, not resolved by differences
            fd = np.linalg.eigvals(jacobian_fd(e.state, p))
            for z in e.eigenvalues:
                assert np.min(np.abs(fd - z)) < 1e-5 * max(1.0, abs(z)), (e, fd)


# ------------------------------------------------------------------ boundary


@pytest.mark.parametrize("model, p, slope", [("3d", 3, 0.5), ("2d", 2, 1 / math.sqrt(3))])
def test_boundary_branches_slopes_and_branch_points(model, p, slope):
    if p == 3:
        y_star = bisect(lambda y: 2 / y**3 - 1 / (1 - y) ** 3 - 1 / (1 + y) ** 3, 0.3, 0.9)
    else:
        y_star = 1 / math.sqrt(3)  # 2/y² = 1/(1 − y)² + 1/(1 + y)²: y² = 1/3
    b = cohesion.boundary(model=model, max_separation=50.0)
    assert [br.name for br in b] == ["I", "II", "III", "IV"] and len(b) == 4
    assert b["III"] is b[2]
    assert math.isclose(b.paper_slope, slope, rel_tol=1e-12)
    assert sorted(y for _, y in b.branch_points) == pytest.approx([-y_star, y_star], abs=1e-10)
    assert all(abs(x) < 1e-12 for x, _ in b.branch_points)
    for br in b:
        m = br.points.shape[0]
        assert br.points.shape == (m, 3) and m > 20
        assert np.all(br.points[:, 2] == 0.0)
        assert br.eigenvalues.shape == (m, 3) and br.arclength.shape == (m,)
        assert np.all(np.diff(br.arclength) > 0)
        for dx, dy, _ in br.points[1:]:
            r, scale = paper_boundary_residual(p, dx, dy)
            assert abs(r) < 1e-10 and abs(r) < 1e-7 * scale, (br.name, dx, dy, r)
        assert abs(abs(br.points[-1, 1]) - 50.0) < 1e-9
        # Within the tolerance of the Rust tests (1e-3 at |Δy| = 50).
        assert abs(br.end_slope - slope) < 1e-3, br.end_slope
        last = br.points[-1]
        assert math.isclose(br.end_slope, abs(last[1]) / abs(last[0]), rel_tol=1e-9)


# -------------------------------------------------------------- heteroclinic


def test_heteroclinic_connection_joins_mirror_equilibria_of_the_boundary():
    h = cohesion.heteroclinic(2.0)
    assert h.curve == "boundary"
    assert sorted(c.side for c in h.branches) == [-1, 1]
    conn = [c for c in h.branches if c.outcome == "connection"]
    assert len(conn) == 1
    c = conn[0]
    for q in (c.source, c.target):
        assert abs(q[2]) < 1e-12  # on Δθ = 0 ...
        r, scale = paper_boundary_residual(3, q[0], q[1])
        assert abs(r) < 1e-10 * max(1, scale)  # ... on the paper's eq. (13)
        assert np.linalg.norm(reduced_field(q)) < 1e-10
    assert c.source[1] == pytest.approx(2.0, abs=1e-12)
    np.testing.assert_allclose(c.target[:2], [-c.source[0], c.source[1]], atol=1e-8)  # M(source)
    assert c.time > 0 and c.path.shape[1] == 3
    assert np.linalg.norm(c.path[0] - c.source) < 1e-3 and np.linalg.norm(c.path[-1] - c.target) < 1e-3
    assert any(x.outcome == "divergence" for x in h.branches)


# ------------------------------------------------------- in-line speed, §III.D



def test_inline_speed_is_the_papers_closed_form():
    s = cohesion.speed(points=30)
    y = s.dy
    assert y[0] == 1.001 and y[-1] == pytest.approx(100.0, rel=1e-12) and np.all(np.diff(y) > 0)
    # 3D: v = 1 + 2Δy/(Δy² − 1)², asymptotes of v − 1: 1/(2(Δy − 1)²) and 2/Δy³.
    np.testing.assert_allclose(s.speed, 1 + 2 * y / (y * y - 1) ** 2, rtol=1e-12)
    np.testing.assert_allclose(s.near, 1 / (2 * (y - 1) ** 2), rtol=1e-12)
    np.testing.assert_allclose(s.far, 2 / y**3, rtol=1e-12)
    s2 = cohesion.speed(model="2d", points=30)
    np.testing.assert_allclose(s2.speed, 1 + 1 / (s2.dy**2 - 1), rtol=1e-12)  # 2D: 1 + 1/(Δy² − 1)
    assert np.all(np.isnan(cohesion.speed(model="ring", points=3).near))  # no near-contact form


