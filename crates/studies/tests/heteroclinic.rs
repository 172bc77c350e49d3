//! Heteroclinic connections between relative equilibria of the Δθ = 0 locus.
//!
//! Expected relations from outside the computation: both ends are equilibria of the
//! field (|F| < 1e-10); the orbit leaves along the unstable eigenvector and arrives
//! along the stable one; the mirror M and the reversor R are symmetries of the flow,
//! so M∘R maps a connection onto a connection (here onto itself reversed, since the
//! target is the mirror image of the source, which the refinement finds without
//! being told); the refined (projection boundary condition) target agrees with the
//! plain manifold integration's closest approach; and the refinement is insensitive
//! to the start distance ε (error estimate).

use cohesion_model::ModelKind;
use cohesion_model::{Kernel2d, Kernel3d, PlanarPair};
use cohesion_studies::pair::heteroclinic::connections;

fn check<K: cohesion_model::Kernel>(dy: f64) {
    let (_, cs) = connections(ModelKind::ThreeD, PlanarPair::<K>::new(), dy, None).unwrap();
    assert_eq!(cs.len(), 2);
    let c = cs
        .iter()
        .find(|c| c.outcome == "connection")
        .expect("one branch connects");
    assert!(
        cs.iter().any(|c| c.outcome == "divergence"),
        "the other branch leaves the cohesive region"
    );
    let (from, to) = (c.from, c.to.unwrap());
    let f = PlanarPair::<K>::new();
    for q in [from, to] {
        let n: f64 = f.field(&q).iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(n < 1e-10, "|F| = {n} at {q:?}");
    }
    // The target is the mirror image M(p_a) = (−Δx, Δy, 0).
    assert!(
        (to[0] + from[0]).abs() < 1e-8 && (to[1] - from[1]).abs() < 1e-8,
        "{from:?} → {to:?}"
    );
    assert!(c.error_estimate.unwrap() < 1e-8);
    assert!(c.residual.unwrap() < 1e-5);
    assert!(
        c.arrival_alignment.unwrap() > 0.99,
        "arrives along the stable eigenvector: {:?}",
        c.arrival_alignment
    );
    // Leaves along the unstable eigenvector: the first step is parallel to the start offset.
    let p = &c.path;
    let d0: Vec<f64> = (0..3).map(|i| p[0][i] - from[i]).collect();
    let d1: Vec<f64> = (0..3).map(|i| p[3][i] - p[0][i]).collect();
    let cos = d0.iter().zip(&d1).map(|(a, b)| a * b).sum::<f64>()
        / (d0.iter().map(|a| a * a).sum::<f64>().sqrt()
            * d1.iter().map(|a| a * a).sum::<f64>().sqrt());
    assert!(cos > 1.0 - 1e-6, "cos {cos}");
    // M∘R maps the connection onto itself: (Δx, Δy, Δθ) ↦ (−[R(−Δθ)d]_x, [R(−Δθ)d]_y, Δθ).
    let mr = |q: &[f64; 3]| {
        let (s, co) = (-q[2]).sin_cos();
        let (x, y) = (co * q[0] - s * q[1], s * q[0] + co * q[1]);
        [-x, y, q[2]]
    };
    // Distance from a point to the sampled path (as a polyline).
    let seg = |a: &[f64; 3], u: &[f64; 3], v: &[f64; 3]| {
        let d: Vec<f64> = (0..3).map(|i| v[i] - u[i]).collect();
        let w: Vec<f64> = (0..3).map(|i| a[i] - u[i]).collect();
        let dd: f64 = d.iter().map(|x| x * x).sum();
        let t = if dd > 0.0 {
            (w.iter().zip(&d).map(|(x, y)| x * y).sum::<f64>() / dd).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (0..3)
            .map(|i| (w[i] - t * d[i]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let dist = |a: &[f64; 3]| {
        p.windows(2)
            .map(|w| seg(a, &w[0], &w[1]))
            .fold(f64::INFINITY, f64::min)
    };
    // Away from the ends (the truncated ends are not symmetric: ε = 1e-6 at the
    // source, the approach distance ~1e-5 at the target).
    let far = |q: &[f64; 3], e: &[f64; 3]| {
        ((q[0] - e[0]).powi(2) + (q[1] - e[1]).powi(2) + (q[2] - e[2]).powi(2)).sqrt() > 1e-2
    };
    // Tolerance: the polyline's own chord error, measured as the largest distance of a
    // sample from the chord of its neighbours (an upper bound on the sagitta).
    let chord = p
        .windows(3)
        .map(|w| seg(&w[1], &w[0], &w[2]))
        .fold(0.0, f64::max);
    let tol = 2.0 * chord + 1e-6;
    for q in p.iter().filter(|q| far(q, &from) && far(q, &to)) {
        assert!(
            dist(&mr(q)) < tol,
            "M∘R image off the connection by {} (tolerance {tol})",
            dist(&mr(q))
        );
    }
    // Manifold shooting (the unrefined branch) passes the refined target closely.
    assert!(c.end_distance.unwrap() < 1e-3);
}

#[test]
fn connections_3d_join_mirror_equilibria() {
    check::<Kernel3d>(1.0);
    check::<Kernel3d>(2.0);
}

#[test]
fn connections_2d_join_mirror_equilibria() {
    check::<Kernel2d>(1.5);
}

#[test]
fn below_the_branch_point_is_an_error() {
    let e = connections(ModelKind::ThreeD, PlanarPair::<Kernel3d>::new(), 0.3, None).unwrap_err();
    assert!(e.to_string().contains("branch point"), "{e}");
}
