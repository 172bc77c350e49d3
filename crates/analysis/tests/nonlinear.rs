//! Newton's method, pseudo-arclength continuation and branch switching on test
//! problems with known answers (`cohesion_analysis::problems`):
//! * x² + y² = 4, x = y has the root (√2, √2), reached quadratically;
//! * x² + 1 = 0 has no real root: an error, not a panic;
//! * the circle x² + y² = r² is traced through its two folds at (±r, 0);
//! * the pitchfork x(λ − x²) = 0 has its branch point at the origin, with the branch
//!   tangents (0, 1) and (1, 0), and the second branch is the parabola λ = x².

use cohesion_analysis::problems::{Circle, CircleAndLine, Pitchfork};
use cohesion_analysis::{
    ContinuationOptions, ContinuationStop, NewtonOptions, NewtonStop, SpecialKind,
    branch_directions, continue_curve, newton,
};
use cohesion_model::Map;

#[test]
fn newton_converges_quadratically_to_the_known_root() {
    let r = newton(&CircleAndLine, &[3.0, 0.5], NewtonOptions::default()).unwrap();
    let s = 2f64.sqrt();
    assert!(
        (r.x[0] - s).abs() < 1e-14 && (r.x[1] - s).abs() < 1e-14,
        "{:?}",
        r.x
    );
    assert!(r.stop.converged());
    // Quadratic convergence: e_{k+1} ≤ C e_k² once close.
    let res = &r.residuals;
    let k = res.len() - 2;
    assert!(
        res[k] < 1e-4 && res[k + 1] <= 10.0 * res[k] * res[k] + 1e-15,
        "{res:?}"
    );
}

struct NoRealRoot;
impl Map for NoRealRoot {
    fn inputs(&self) -> usize {
        1
    }
    fn outputs(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g[0] = x[0] * x[0] + 1.0;
    }
    fn jacobian(&self, x: &[f64], j: &mut [f64]) {
        j[0] = 2.0 * x[0];
    }
}

#[test]
fn newton_reports_failure_as_an_error() {
    let e = newton(&NoRealRoot, &[0.5], NewtonOptions::default()).unwrap_err();
    assert!(e.to_string().contains("Newton's method failed"), "{e}");
    let r =
        cohesion_analysis::newton_report(&NoRealRoot, &[0.0], NewtonOptions::default()).unwrap();
    assert_eq!(r.stop, NewtonStop::SingularJacobian);
}

#[test]
fn circle_is_traced_through_both_folds() {
    let r = 1.5;
    let opts = ContinuationOptions {
        step: 0.05,
        max_step: 0.2,
        fold_coordinates: vec![0],
        max_arclength: 0.99 * std::f64::consts::TAU * r,
        ..Default::default()
    };
    let c = continue_curve(&Circle { r }, &[0.01, r], &[1.0, 0.0], &opts).unwrap();
    assert_eq!(c.stop, ContinuationStop::MaxArclength);
    for p in &c.points {
        assert!((p.x[0].hypot(p.x[1]) - r).abs() < 1e-12);
    }
    let folds: Vec<_> = c
        .special
        .iter()
        .filter(|s| matches!(s.kind, SpecialKind::Fold { coordinate: 0 }))
        .collect();
    assert_eq!(folds.len(), 2, "{:?}", c.special);
    assert!(
        (folds[0].x[0] - r).abs() < 1e-10 && folds[0].x[1].abs() < 1e-9,
        "{:?}",
        folds[0].x
    );
    assert!(
        (folds[1].x[0] + r).abs() < 1e-10 && folds[1].x[1].abs() < 1e-9,
        "{:?}",
        folds[1].x
    );
    assert!(!c.special.iter().any(|s| s.kind == SpecialKind::BranchPoint));
}

#[test]
fn pitchfork_branch_point_is_located_and_switched() {
    let opts = ContinuationOptions {
        step: 0.03,
        lower: vec![-2.0, -1.0],
        upper: vec![2.0, 1.0],
        ..Default::default()
    };
    let c = continue_curve(&Pitchfork, &[0.0, -0.8], &[0.0, 1.0], &opts).unwrap();
    assert_eq!(c.stop, ContinuationStop::LeftBox);
    let last = c.points.last().unwrap();
    assert!(
        (last.x[1] - 1.0).abs() < 1e-12,
        "ends on the bound λ = 1: {:?}",
        last.x
    );
    let bps: Vec<_> = c
        .special
        .iter()
        .filter(|s| s.kind == SpecialKind::BranchPoint)
        .collect();
    assert_eq!(bps.len(), 1, "{:?}", c.special);
    assert!(
        bps[0].x[0].abs() < 1e-12 && bps[0].x[1].abs() < 1e-10,
        "{:?}",
        bps[0].x
    );
    let dirs = branch_directions(&Pitchfork, &bps[0].x).unwrap();
    let along = |d: &[f64], e: [f64; 2]| (d[0] * e[0] + d[1] * e[1]).abs();
    assert!(
        dirs.iter().any(|d| along(d, [1.0, 0.0]) > 1.0 - 1e-6),
        "{dirs:?}"
    );
    assert!(
        dirs.iter().any(|d| along(d, [0.0, 1.0]) > 1.0 - 1e-6),
        "{dirs:?}"
    );
    // Follow the new branch: the parabola λ = x².
    let new = dirs.iter().find(|d| along(d, [1.0, 0.0]) > 0.5).unwrap();
    let start = [0.05 * new[0].signum(), 0.0025];
    let p = continue_curve(
        &Pitchfork,
        &start,
        new,
        &ContinuationOptions {
            branch_points: false,
            ..opts
        },
    )
    .unwrap();
    assert_eq!(p.stop, ContinuationStop::LeftBox);
    for q in &p.points {
        assert!((q.x[1] - q.x[0] * q.x[0]).abs() < 1e-12, "{:?}", q.x);
    }
}

#[test]
fn a_start_a_rounding_error_outside_the_box_is_not_an_exit() {
    // The circle x² + y² = r² in the box |y| ≤ 1, started at y = 1 + 4ε (a corrected
    // start can land there) and heading inside: the curve runs down to y = −1, where
    // it leaves the box at x = √(r² − 1).
    let r: f64 = 1.5;
    let y0 = 1.0 + 4.0 * f64::EPSILON;
    let opts = ContinuationOptions {
        step: 0.05,
        max_step: 0.1,
        lower: vec![f64::NEG_INFINITY, -1.0],
        upper: vec![f64::INFINITY, 1.0],
        ..Default::default()
    };
    let x0 = (r * r - y0 * y0).sqrt();
    let c = continue_curve(&Circle { r }, &[x0, y0], &[0.0, -1.0], &opts).unwrap();
    assert_eq!(c.stop, ContinuationStop::LeftBox);
    let last = c.points.last().unwrap();
    assert!((last.x[1] + 1.0).abs() < 1e-10, "{:?}", last.x);
    assert!(
        (last.x[0] - (r * r - 1.0).sqrt()).abs() < 1e-10,
        "{:?}",
        last.x
    );
}
