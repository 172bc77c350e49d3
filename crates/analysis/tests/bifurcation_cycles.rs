//! Continuation of periodic orbits in a parameter on flows with exact cycle
//! bifurcations (`cohesion_analysis::bifurcation::{problems, tubes}`):
//!
//! * the Bautin form with a = 1, b = −1, ω = 1 (ṙ = r(μ + r² − r⁴), θ̇ = 1): cycles
//!   r = R with R² = (1 ± √(1 + 4μ))/2, period 2π, non-trivial multiplier
//!   exp(2π(2R² − 4R⁴)); the two meet in a fold of cycles at μ = −1/4, R² = 1/2
//!   (where 2R² − 4R⁴ = 0); the outer cycle is stable, the inner unstable;
//! * the twisted tube: multipliers 1, −e^{2πμ}, −e^{−2π} (derived in `tubes`): a
//!   period doubling at μ = 0;
//! * the rotating tube with β = 0.3: multipliers 1, e^{2π(μ ± iβ)}: a
//!   Neimark–Sacker point at μ = 0 with the angle 2πβ = 0.6π.

use std::f64::consts::{PI, TAU};

use cohesion_analysis::bifurcation::problems::Bautin;
use cohesion_analysis::bifurcation::tubes::{RotatingTube, TwistedTube};
use cohesion_analysis::bifurcation::{BifurcationKind, Branch, CycleOptions, continue_cycles};
use cohesion_analysis::{AnalysisError, BranchPoint};

fn options(lo: f64, hi: f64, direction: f64) -> CycleOptions {
    let mut o = CycleOptions::default();
    (o.branch.mu_min, o.branch.mu_max, o.branch.direction) = (lo, hi, direction);
    o
}

fn only(branch: &Branch, kind: BifurcationKind) -> &BranchPoint {
    let v = branch.of_kind(kind);
    assert_eq!(
        v.len(),
        1,
        "expected one {kind}: {:?}",
        branch.special().collect::<Vec<_>>()
    );
    v[0]
}

#[test]
fn the_fold_of_cycles_of_the_bautin_form_is_at_minus_a_quarter() {
    let f = Bautin::plain(1.0, 1.0, -1.0);
    let mu0 = -0.1f64;
    let r0 = ((1.0 + (1.0 + 4.0 * mu0).sqrt()) / 2.0).sqrt();
    let b = continue_cycles(&f, &[r0, 0.0], TAU, mu0, &options(-0.5, -0.05, -1.0)).unwrap();
    let p = only(&b, BifurcationKind::CycleFold);
    let radius = p.x[0].hypot(p.x[1]);
    eprintln!(
        "cycle fold: μ + 1/4 = {:e}, R − √½ = {:e}, T − 2π = {:e}",
        p.parameter + 0.25,
        radius - 0.5f64.sqrt(),
        p.period.unwrap() - TAU
    );
    assert!((p.parameter + 0.25).abs() < 1e-8, "{p:?}");
    assert!((radius - 0.5f64.sqrt()).abs() < 1e-6);
    assert!((p.period.unwrap() - TAU).abs() < 1e-8);
    // Every regular point: on a cycle of the family, with its exact multiplier.
    let mut worst: f64 = 0.0;
    for q in b.points.iter().filter(|q| q.special.is_none()) {
        let r2 = q.x[0] * q.x[0] + q.x[1] * q.x[1];
        assert!((q.parameter + r2 - r2 * r2).abs() < 1e-9, "{q:?}");
        let exact = (TAU * (2.0 * r2 - 4.0 * r2 * r2)).exp();
        let m = q.multipliers.as_ref().unwrap();
        let (near, far) = if (m[0][0] - 1.0).abs() < (m[1][0] - 1.0).abs() {
            (m[0], m[1])
        } else {
            (m[1], m[0])
        };
        worst = worst
            .max((far[0] - exact).abs() / exact)
            .max((near[0] - 1.0).abs());
        assert_eq!(q.unstable, usize::from(exact > 1.0 + 1e-6), "{q:?}");
    }
    eprintln!("worst multiplier error {worst:e}");
    assert!(worst < 1e-7);
    assert_eq!(b.stability_changes.len(), 1);
    assert_eq!(b.stability_changes[0].unstable, (0, 1));
    assert!(b.stability_changes[0].special.is_some());
    let last = b.points.last().unwrap();
    assert!(
        (last.parameter + 0.05).abs() < 1e-12,
        "stops on the interval's end: {last:?}"
    );
}

#[test]
fn the_period_doubling_of_the_twisted_tube_is_at_zero() {
    let b = continue_cycles(
        &TwistedTube,
        &[1.0, 0.0, 0.0],
        TAU,
        -0.3,
        &options(-0.3, 0.3, 1.0),
    )
    .unwrap();
    let p = only(&b, BifurcationKind::PeriodDoubling);
    eprintln!("period doubling at μ = {:e}", p.parameter);
    assert!(p.parameter.abs() < 1e-8, "{p:?}");
    assert!(
        b.of_kind(BifurcationKind::NeimarkSacker).is_empty()
            && b.of_kind(BifurcationKind::CycleFold).is_empty()
    );
    for q in b.points.iter().filter(|q| q.special.is_none()) {
        let m = q.multipliers.as_ref().unwrap();
        let lead = m.iter().find(|z| z[0] < -0.01).unwrap();
        assert!((lead[0] + (TAU * q.parameter).exp()).abs() < 1e-7, "{q:?}");
        assert_eq!(q.unstable, usize::from(q.parameter > 1e-6));
    }
    assert_eq!(b.stability_changes.len(), 1);
}

#[test]
fn the_neimark_sacker_point_of_the_rotating_tube_is_at_zero() {
    let f = RotatingTube { beta: 0.3 };
    let b = continue_cycles(&f, &[1.0, 0.0, 0.0], TAU, 0.25, &options(-0.3, 0.3, -1.0)).unwrap();
    let p = only(&b, BifurcationKind::NeimarkSacker);
    let angle = p.special.as_ref().unwrap().omega.unwrap();
    eprintln!(
        "Neimark–Sacker at μ = {:e}, angle − 0.6π = {:e}",
        p.parameter,
        angle - 0.6 * PI
    );
    assert!(p.parameter.abs() < 1e-8, "{p:?}");
    assert!((angle - 0.6 * PI).abs() < 1e-8);
    assert!(b.of_kind(BifurcationKind::PeriodDoubling).is_empty());
    assert_eq!(b.stability_changes.len(), 1);
    assert_eq!(b.stability_changes[0].unstable, (2, 0));
}

#[test]
fn bad_cycle_input_is_an_error() {
    let f = Bautin::plain(1.0, 1.0, -1.0);
    let e = continue_cycles(&f, &[1.0, 0.0], -1.0, -0.1, &options(-0.5, 0.0, 1.0)).unwrap_err();
    assert!(
        matches!(e, AnalysisError::BadOption { name: "period", .. }),
        "{e}"
    );
    let e = continue_cycles(&f, &[1.0, 0.0], TAU, -0.1, &options(0.5, 0.0, 1.0)).unwrap_err();
    assert!(matches!(e, AnalysisError::EmptyInterval { .. }), "{e}");
    let mut o = options(-0.5, 0.0, 1.0);
    o.rtol = f64::NAN;
    let e = continue_cycles(&f, &[1.0, 0.0], TAU, -0.1, &o).unwrap_err();
    assert!(matches!(e, AnalysisError::BadOption { .. }), "{e}");
}
