//! The closed-form ring model against independent computations:
//! * the closed-form velocity against the M-point Biot–Savart sum (the trapezoidal
//!   rule of the same integral) as M grows from 64 to 4096;
//! * the reduced pair field against its M → ∞ limit (the fit over 2048 points), and
//!   against the discretised double-sum model, which converges to the same limit;
//! * the forward-mode Jacobian against central differences, on and off the axis of
//!   the other ring;
//! * the distance between core circles against a brute-force search.

use cohesion_model::nalgebra::Vector3;
use cohesion_model::ring::discrete::DiscreteRingPair;
use cohesion_model::ring::{CoreModel, RingModel};
use cohesion_model::{RingCollision, RingPair};

fn pair(m: usize) -> RingPair {
    RingPair {
        model: RingModel::new(m, 0.1, CoreModel::Uniform).unwrap(),
    }
}

/// |a − b| relative to |b|, or to the swimming speed U = 1 where |b| < 1 (the
/// coaxial pair is a relative equilibrium, F = 0).
fn rel(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let d = (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt();
    d / b.iter().map(|v| v * v).sum::<f64>().sqrt().max(1.0)
}

#[test]
fn closed_form_velocity_is_the_limit_of_the_discrete_sum() {
    let r = RingModel::standard();
    let (c, n) = (
        Vector3::new(0.3, -0.2, 0.1),
        Vector3::new(0.2, 0.9, -0.3).normalize(),
    );
    let (e1, e2) = cohesion_model::ring::ring_frame(&n);
    // Points at distance 0.1 … 3 from the core circle, on the axis, in the plane, far.
    let on_circle = |phi: f64| c + (e1 * phi.cos() + e2 * phi.sin()) * 0.5;
    let targets = [
        c + n * 0.7,
        c,
        on_circle(0.4) + n * 0.1,
        on_circle(1.1) * 1.0 + (on_circle(1.1) - c) * 0.3,
        on_circle(2.0) + (n + e1) * 1.5,
        c + e2 * 4.0 + n * 2.0,
        on_circle(0.3) + n * 0.02, // inside the cut-off scale μ ≈ 0.047
    ];
    for x in targets {
        let exact = r.velocity(&c, &n, &x);
        let errs: Vec<f64> = [64usize, 256, 1024, 4096]
            .iter()
            .map(|&m| {
                let d = RingModel { points: m, ..r };
                (d.discrete_velocity(&d.points(&c, &n), &x) - exact).norm() / exact.norm()
            })
            .collect();
        eprintln!("{x:?}: relative difference by M = 64 … 4096: {errs:?}");
        assert!(errs[3] < 1e-8, "{x:?}: {errs:?}");
        for w in errs.windows(2) {
            assert!(w[1] < 0.5 * w[0] || w[1] < 1e-12, "{x:?}: {errs:?}");
        }
    }
}

#[test]
fn pair_field_converges_and_beats_the_discrete_model() {
    let limit = pair(2048);
    let discrete = DiscreteRingPair::new(64, 0.1, CoreModel::Uniform).unwrap();
    let fine = DiscreteRingPair::new(2048, 0.1, CoreModel::Uniform).unwrap();
    let standard = RingPair {
        model: RingModel::standard(),
    };
    // Far apart, at moderate distances, and near contact: side by side with the cores
    // 0.07 apart, coaxial 0.1 apart, and overlapping discs 0.1 apart.
    for q in [
        [1.6, 0.4, 0.3],
        [0.9, 1.3, 0.4],
        [-1.2, 0.2, -0.7],
        [0.3, -2.5, 2.0],
        [2.0, 2.0, 0.0],
        [6.0, -3.0, 1.0],
        [1.07, 0.0, 0.0],
        [0.0, 0.1, 0.0],
        [0.3, 0.1, 0.0],
    ] {
        let f = limit.field(&q);
        // The M → ∞ limit: the fit over 1024 and 2048 points agree to round-off.
        assert!(rel(&pair(1024).field(&q), &f) < 1e-13, "{q:?}");
        // The discretised model converges to the same limit (Γ, velocity and fit),
        // slowest at contact, where its spacing 2πa/2048 is 0.03 of the cut-off.
        let fine_err = rel(&fine.field(&q), &f);
        assert!(fine_err < 1e-7, "{q:?}: {fine_err:.2e}");
        let (new, old) = (rel(&standard.field(&q), &f), rel(&discrete.field(&q), &f));
        eprintln!(
            "{q:?}: {} fitting points; error of the closed form {new:.2e}, of the M = 64 double sum {old:.2e}",
            standard.model.fit_points(q[0].hypot(q[1]))
        );
        assert!(new < 1e-12, "{q:?}: {new}");
        // (Both are exact for the coaxial pair, whose field is zero by symmetry.)
        assert!(new < 0.1 * old || old < 1e-14, "{q:?}: {new} vs {old}");
    }
}

#[test]
fn jacobian_matches_central_differences() {
    let p = RingPair {
        model: RingModel::standard(),
    };
    // [0.5, 1.5, 0] puts a material point of ring 2 on ring 1's axis.
    for q in [
        [1.6, 0.4, 0.3],
        [0.5, 1.5, 0.0],
        [-0.8, -1.1, 2.5],
        [0.0, 2.0, 0.0],
    ] {
        let (f, jac) = p.field_and_jacobian(&q);
        assert_eq!(f, p.field(&q));
        for j in 0..3 {
            let h = 1e-5;
            let (mut a, mut b) = (q, q);
            a[j] += h;
            b[j] -= h;
            let (fa, fb) = (p.field(&a), p.field(&b));
            for i in 0..3 {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                let scale = jac.iter().flatten().map(|v| v.abs()).fold(0.0, f64::max);
                assert!(jac[i][j].is_finite(), "{q:?}");
                assert!(
                    (jac[i][j] - fd).abs() < 1e-8 * scale,
                    "{q:?} ∂F{i}/∂q{j}: {} vs {fd}",
                    jac[i][j]
                );
            }
        }
    }
}

#[test]
fn circle_distance_matches_brute_force() {
    let ev = RingCollision {
        model: RingModel::standard(),
        distance: 0.05,
    };
    let circle = |c: Vector3<f64>, n: Vector3<f64>, k: usize| -> Vec<Vector3<f64>> {
        let (e1, e2) = cohesion_model::ring::ring_frame(&n);
        (0..k)
            .map(|j| {
                let p = std::f64::consts::TAU * j as f64 / k as f64;
                c + (e1 * p.cos() + e2 * p.sin()) * 0.5
            })
            .collect()
    };
    let cases = [
        (Vector3::new(0.9, 0.3, 0.0), Vector3::new(0.0, 1.0, 0.0)),
        (
            Vector3::new(0.2, 0.1, 0.15),
            Vector3::new(1.0, 0.4, 0.2).normalize(),
        ),
        (
            Vector3::new(-1.5, 2.0, 0.7),
            Vector3::new(-0.3, 0.1, 0.9).normalize(),
        ),
    ];
    for (c2, n2) in cases {
        let one = (Vector3::zeros(), Vector3::y());
        let d = ev.circle_distance(one, (c2, n2));
        let (a, b) = (circle(one.0, one.1, 3000), circle(c2, n2, 3000));
        let brute = a
            .iter()
            .flat_map(|p| b.iter().map(move |q| (p - q).norm()))
            .fold(f64::INFINITY, f64::min);
        // The sampled minimum exceeds the true one by O(h²/a), h = πa/1500 ≈ 1e-3 the
        // spacing of the samples on each circle: about 2e-6.
        assert!(
            d <= brute + 1e-12 && brute - d < 5e-6,
            "{c2:?}: {d} vs {brute}"
        );
    }
}
