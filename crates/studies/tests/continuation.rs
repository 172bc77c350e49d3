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

/// The 3 × 3 Jacobian of the pair field at `q` by central differences (F alone).
fn fd_jacobian(p: cohesion_model::PairParameters, q: [f64; 3]) -> [[f64; 3]; 3] {
    use cohesion_model::{Kernel2d, PlanarPair};
    let pair = PlanarPair::<Kernel2d>::with_parameters(p);
    let h = 1e-6;
    let mut j = [[0.0; 3]; 3];
    for c in 0..3 {
        let (mut a, mut b) = (q, q);
        a[c] += h;
        b[c] -= h;
        let (fa, fb) = (pair.field(&a), pair.field(&b));
        for r in 0..3 {
            j[r][c] = (fa[r] - fb[r]) / (2.0 * h);
        }
    }
    j
}

#[test]
fn a_hopf_point_in_the_length_ratio_meets_the_routh_hurwitz_condition() {
    // The foci of the 2D pair at u = 0.5 lose stability in λ (docs/unequal.md). At a
    // Hopf point of a 3 × 3 Jacobian with characteristic polynomial
    // s³ + c₁s² + c₂s + c₃, the pair ±iω satisfies c₁c₂ = c₃ and ω² = c₂: checked on
    // a finite-difference Jacobian, no eigenvalue solver involved.
    use cohesion_studies::pair::PairParameter;
    let o = ContinueOptions {
        parameter: PairParameter::LengthRatio,
        other: 0.5,
        start: [0.88394, 0.89650, -1.35052],
        from: 1.47,
        to: 1.5,
        ..ContinueOptions::default()
    };
    let b = continue_pair(ModelKind::TwoD, &o).unwrap();
    let h = b.branch.of_kind(BifurcationKind::Hopf);
    assert_eq!(h.len(), 1, "{:?}", b.branch.special().collect::<Vec<_>>());
    let (lam, x) = (h[0].parameter, &h[0].x);
    let p = cohesion_model::PairParameters::new(0.5, lam).unwrap();
    let j = fd_jacobian(p, [x[0], x[1], x[2]]);
    let c1 = -(j[0][0] + j[1][1] + j[2][2]);
    let c2 = j[0][0] * j[1][1] - j[0][1] * j[1][0] + j[0][0] * j[2][2] - j[0][2] * j[2][0]
        + j[1][1] * j[2][2]
        - j[1][2] * j[2][1];
    let det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1])
        - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
        + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    let c3 = -det;
    assert!(
        (c1 * c2 - c3).abs() < 1e-6 * (c1 * c2).abs().max(c3.abs()),
        "c1 c2 = {}, c3 = {c3}",
        c1 * c2
    );
    let omega = h[0].special.as_ref().unwrap().omega.unwrap();
    assert!(
        (omega - c2.sqrt()).abs() < 1e-6 * omega,
        "ω {omega} vs √c₂ {}",
        c2.sqrt()
    );
}
