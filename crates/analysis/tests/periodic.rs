//! Periodic orbits on test models with known answers (`cohesion_analysis::problems`):
//! * the Hopf normal form: period 2π/ω, multipliers 1 and exp(−4πμ/ω);
//! * the twist system (a family of circles with T(r) = 2π/(1 + r²)): shooting lands on
//!   a member of the family with the right period, and the monodromy matrix is the
//!   exact Jordan block [[1, 0], [2r²T, 1]];
//! * the twist system's reversor (x, y) ↦ (x, −y) has the fixed set y = 0: the
//!   return problem gives the half period T(r)/2, and continuing it in r traces
//!   τ(r) = π/(1 + r²).

use cohesion_analysis::problems::{HopfNormalForm, Twist};
use cohesion_analysis::{
    ContinuationOptions, NewtonOptions, ReturnProblem, ShootingOptions, continue_curve, newton,
    shoot,
};
use nalgebra::DMatrix;

#[test]
fn hopf_cycle_period_and_multipliers() {
    let f = HopfNormalForm {
        mu: 0.3,
        omega: 1.7,
    };
    let o = shoot(
        &f,
        &[0.8, 0.1],
        1.1 * f.period(),
        ShootingOptions::default(),
    )
    .unwrap();
    assert!(
        (o.period - f.period()).abs() < 1e-10,
        "{} vs {}",
        o.period,
        f.period()
    );
    assert!((o.x0[0].hypot(o.x0[1]) - f.mu.sqrt()).abs() < 1e-10);
    assert!(o.residual < 1e-10);
    let m = &o.floquet.multipliers;
    assert!(
        (m[0][0] - 1.0).abs() < 1e-9 && m[0][1].abs() < 1e-9,
        "{m:?}"
    );
    assert!(
        (m[1][0] - f.multiplier()).abs() < 1e-9,
        "{m:?} vs {}",
        f.multiplier()
    );
    assert!(o.floquet.trivial_multiplier_error < 1e-9);
    // Quadratic convergence near the solution.
    let h = &o.residual_history;
    assert!(h.len() >= 3 && h[h.len() - 1] < 1e-10);
}

#[test]
fn twist_family_member_and_its_jordan_block() {
    let opts = ShootingOptions {
        fixed: [Some(0), None, None, None],
        ..ShootingOptions::default()
    };
    let o = shoot(&Twist, &[0.7, 0.05], 1.05 * Twist::period(0.7), opts).unwrap();
    assert!(
        (o.x0[0] - 0.7).abs() < 1e-12,
        "the family coordinate is held"
    );
    let r = o.x0[0].hypot(o.x0[1]);
    assert!(
        (o.period - Twist::period(r)).abs() < 1e-10,
        "{} vs T({r}) = {}",
        o.period,
        Twist::period(r)
    );
    // Rotate the exact monodromy at (r, 0) to the orbit's point.
    let (c, s) = (o.x0[0] / r, o.x0[1] / r);
    let rot = DMatrix::from_row_slice(2, 2, &[c, -s, s, c]);
    let exact = &rot * DMatrix::from_column_slice(2, 2, &Twist::monodromy(r)) * rot.transpose();
    let m = DMatrix::from_column_slice(2, 2, &o.monodromy);
    assert!((m - exact).norm() < 1e-8);
    // Double multiplier 1 in one 2 × 2 Jordan block: split by about √ε.
    assert_eq!(o.floquet.jordan_block, 2);
    for z in &o.floquet.multipliers {
        assert!(
            (z[0] - 1.0).hypot(z[1]) < o.floquet.unit_multiplier_tolerance,
            "{z:?} vs {}",
            o.floquet.unit_multiplier_tolerance
        );
    }
}

#[test]
fn twist_half_periods_by_return_to_the_fixed_set() {
    let section = |x: &[f64]| (x[1], vec![0.0, 1.0]);
    let fixed_r = |_: &[f64]| (vec![0.9, 0.0], DMatrix::zeros(2, 0));
    let p = ReturnProblem::new(Twist, 0, &fixed_r, &section, 1e-12);
    let r = newton(
        &p,
        &[0.9 * Twist::period(0.9) / 2.0 * 1.02],
        NewtonOptions {
            residual_tol: 1e-13,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        (r.x[0] - Twist::period(0.9) / 2.0).abs() < 1e-11,
        "{} vs {}",
        r.x[0],
        Twist::period(0.9) / 2.0
    );
    // The family: τ(r) = π/(1 + r²).
    let along = |u: &[f64]| {
        (
            vec![u[0], 0.0],
            DMatrix::from_column_slice(2, 1, &[1.0, 0.0]),
        )
    };
    let fam = ReturnProblem::new(Twist, 1, &along, &section, 1e-12);
    let opts = ContinuationOptions {
        step: 0.05,
        max_step: 0.2,
        lower: vec![0.2, 0.1],
        upper: vec![2.0, 10.0],
        ..Default::default()
    };
    let c = continue_curve(&fam, &[0.5, Twist::period(0.5) / 2.0], &[1.0, 0.0], &opts).unwrap();
    assert!(c.points.len() > 5);
    for q in &c.points {
        assert!(
            (q.x[1] - std::f64::consts::PI / (1.0 + q.x[0] * q.x[0])).abs() < 1e-10,
            "{:?}",
            q.x
        );
    }
}
