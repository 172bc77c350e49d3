//! The Δθ = 0 locus of relative equilibria of two vortex rings, and the heteroclinic
//! question for rings.
//!
//! Expected values from outside the continuation: the locus crosses the side-by-side
//! axis where G(Δx, 0) = F_θ(Δx, 0, 0) changes sign, located here by plain bisection of
//! the ring field; far away the ring is the same 3D dipole as the source–sink swimmer
//! and, the far flow being irrotational, ∂u_y/∂x = ∂u_x/∂y, so the locus tends to the
//! swimmers' asymptote |Δy| = |Δx|/2 (derived in `cohesion_studies::pair::boundary`); every
//! point is an equilibrium (|F| = 0); reversibility pairs the non-zero eigenvalues as
//! ±λ, and the mirror M(Δx, Δy, Δθ) = (−Δx, Δy, −Δθ) maps the locus and the flow onto
//! themselves.

use cohesion_model::ModelKind;
use cohesion_studies::pair::BoundaryOptions;
use cohesion_studies::pair::boundary::{StartKind, boundary};
use cohesion_studies::pair::heteroclinic::{SourceCurve, connections};
use cohesion_studies::ring_pair;

/// Distance from `p` to the polyline `line`.
fn distance_to(line: &[[f64; 2]], p: [f64; 2]) -> f64 {
    nearest_segment(line, p).0
}

/// The distance from p to a polyline and the index of the nearest segment.
fn nearest_segment(line: &[[f64; 2]], p: [f64; 2]) -> (f64, usize) {
    line.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let e = [b[0] - a[0], b[1] - a[1]];
            let l2 = e[0] * e[0] + e[1] * e[1];
            let t =
                (((p[0] - a[0]) * e[0] + (p[1] - a[1]) * e[1]) / l2.max(1e-300)).clamp(0.0, 1.0);
            (p[0] - a[0] - t * e[0]).hypot(p[1] - a[1] - t * e[1])
        })
        .enumerate()
        .fold(
            (f64::INFINITY, 0),
            |b, (k, d)| if d < b.0 { (d, k) } else { b },
        )
}

#[test]
fn ring_locus_crosses_the_side_by_side_axis_and_tends_to_the_dipole_slope() {
    let ring = ring_pair();
    let g = |x: f64| ring.field(&[x, 0.0, 0.0])[2];
    let (mut lo, mut hi) = (0.9, 1.1);
    assert!(g(lo) * g(hi) < 0.0);
    while hi - lo > 1e-12 {
        let mid = 0.5 * (lo + hi);
        if g(mid) * g(lo) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let b = boundary(
        ModelKind::Ring,
        &BoundaryOptions {
            max_separation: 50.0,
        },
    )
    .unwrap();
    assert!(b.branch_points.is_empty(), "{:?}", b.branch_points);
    assert_eq!(b.axis_crossings.len(), 2, "{:?}", b.axis_crossings);
    for c in &b.axis_crossings {
        assert!((c[0].abs() - lo).abs() < 1e-9, "{c:?} vs {lo}");
    }
    assert_eq!(b.branches.len(), 4);
    for br in &b.branches {
        assert_eq!(br.start_kind, StartKind::AxisCrossing);
        assert!((br.end_slope - 0.5).abs() < 1e-3, "slope {}", br.end_slope);
        assert!(br.end_separation > 50.0);
        for p in &br.points {
            let f = ring.field(&[p.dx, p.dy, 0.0]);
            let n = f.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!(n < 1e-9, "|F| = {n} at ({}, {})", p.dx, p.dy);
            // Eigenvalues (iω, −iω, 0), with the exact Jacobian at a point within the
            // continuation's tolerance of the locus: the ring boundary consists of
            // centres.
            let re = p.eigenvalues.iter().map(|e| e[0].abs()).fold(0.0, f64::max);
            let im = p.eigenvalues.iter().map(|e| e[1].abs()).fold(0.0, f64::max);
            assert!(re < 1e-8 * (1.0 + im), "{:?}", p.eigenvalues);
        }
    }
    // The mirror image of branch I is branch II.
    let (one, two) = (&b.branches[0], &b.branches[1]);
    assert_eq!((one.name.as_str(), two.name.as_str()), ("I", "II"));
    let line: Vec<[f64; 2]> = one.points.iter().map(|p| [p.dx, p.dy]).collect();
    for q in two.points.iter().filter(|q| q.dy < 10.0) {
        // Chords of the polyline are within ~1e-3 of the curve at these steps.
        let d = distance_to(&line, [-q.dx, q.dy]);
        assert!(d < 2e-3, "M({}, {}) is {d} from branch I", q.dx, q.dy);
    }
}

#[test]
fn ring_in_line_saddles_have_no_connections_and_the_boundary_has_centres() {
    let ring = ring_pair();
    let (curve, cs) = connections(ModelKind::Ring, ring, 2.0, None).unwrap();
    assert_eq!(curve, SourceCurve::InLine);
    assert_eq!(cs.len(), 2);
    for c in &cs {
        assert_eq!(c.outcome, "divergence");
        assert!(c.unstable_eigenvalue > 0.1);
    }
    // The two branches are mirror images of each other (M is a symmetry of the flow
    // and M fixes the source). Their samples are at different times (the integrator's
    // steps differ at round-off and then by more), so a sample of one is compared
    // with the polyline of the other, allowing the chord's sagitta there, bounded by a
    // quarter of the polyline's second difference.
    let a: Vec<[f64; 2]> = cs[0].path.iter().map(|q| [q[0], q[1]]).collect();
    let sagitta = |k: usize| -> f64 {
        (k.max(1)..(k + 2).min(a.len() - 1))
            .map(|i| {
                (a[i - 1][0] - 2.0 * a[i][0] + a[i + 1][0])
                    .hypot(a[i - 1][1] - 2.0 * a[i][1] + a[i + 1][1])
            })
            .fold(0.0, f64::max)
            / 4.0
    };
    for q in cs[1].path.iter().filter(|q| q[1] < 4.0) {
        let (d, k) = nearest_segment(&a, [-q[0], q[1]]);
        assert!(
            d < 1e-4 * (1.0 + q[0].abs()) + sagitta(k),
            "M({q:?}) is {d} from the other branch (sagitta {})",
            sagitta(k)
        );
    }
    let e = connections(ModelKind::Ring, ring, 2.0, Some(SourceCurve::Boundary)).unwrap_err();
    assert!(format!("{e:#}").contains("centre"), "{e:#}");
}
