//! Continuation of a pair's relative equilibria in its speed ratio
//! (`cohesion_studies::continuation`).
//!
//! Expected values from outside the code under test: with equal lengths the in-line
//! equilibrium of unequal speeds solves A(D) = 2 whatever u (the hand derivation in
//! crates/studies/tests/persistence.rs: dD/dt = (u − 1)(1 − A(D)/2)), so its branch
//! in u is the line D = D* (2D: D* = √2); at u = 1 it crosses the in-line family of
//! identical swimmers (every D is an equilibrium there), a branch point at u = 1
//! exactly.

use cohesion_analysis::bifurcation::BifurcationKind;
use cohesion_model::ModelKind;
use cohesion_studies::continuation::{ContinueOptions, continue_pair};

#[test]
fn the_in_line_branch_is_flat_and_meets_the_identical_family_at_u_equal_one() {
    let d = 2f64.sqrt();
    let o = ContinueOptions {
        start: [0.0, d + 0.01, 0.0],
        from: 1.1,
        to: 0.9,
        ..ContinueOptions::default()
    };
    let b = continue_pair(ModelKind::TwoD, &o).unwrap();
    let pts = &b.branch.points;
    assert!(pts.len() > 10, "{}", b.stop);
    for p in pts {
        assert!(p.x[0].abs() < 1e-10 && p.x[2].abs() < 1e-10, "{:?}", p.x);
        assert!(
            (p.x[1] - d).abs() < 1e-9,
            "{:?} at u = {}",
            p.x,
            p.parameter
        );
    }
    let (lo, hi) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.parameter), b.max(p.parameter))
        });
    assert!(lo < 0.901 && hi > 1.09, "{lo} … {hi}");
    let bp = b.branch.of_kind(BifurcationKind::BranchPoint);
    assert_eq!(bp.len(), 1, "{:?}", b.branch.special().collect::<Vec<_>>());
    assert!((bp[0].parameter - 1.0).abs() < 1e-8, "{}", bp[0].parameter);
}
