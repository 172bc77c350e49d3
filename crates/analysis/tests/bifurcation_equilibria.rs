//! Continuation of equilibria in a parameter on test problems with exact
//! bifurcations (`cohesion_analysis::bifurcation::problems`):
//!
//! * ẋ = μ − x²: F = 0 on μ = x², F_x = −2x singular only at x = 0: the fold is
//!   (x, μ) = (0, 0); x > 0 stable, x < 0 unstable; leaving through μ = 2 on the
//!   lower half at x = −√2.
//! * ẋ = μx − x³: the branches x = 0 and μ = x² cross at (0, 0) (F = F_x = F_μ = 0
//!   there); x = 0 has F_x = μ (stable for μ < 0), the parabola F_x = −2μ < 0.
//! * the Bautin form (docstring of `Bautin`): equilibrium x = c₀ + c₁μ, eigenvalues
//!   μ ± iω, so the Hopf point is μ = 0, x = c₀ with frequency ω, and
//!   l₁ = 2a/ω (derived there from Kuznetsov's formula with ⟨q, q⟩ = 1).
//! * ẋ = μx + y, ẏ = x + μy: eigenvalues μ ± 1, λ₁ + λ₂ = 0 at μ = 0 with real
//!   eigenvalues: a neutral saddle, to be rejected.
//! * `QuarticFold` (its docstring): folds at (x₁, x₂, μ) = (−1, 1, ½), (0, 0, 0), (1, 1, ½).

use cohesion_analysis::bifurcation::problems::{
    Bautin, FoldNormalForm, NeutralSaddle, PitchforkNormalForm, QuadraticHopf, QuarticFold,
};
use cohesion_analysis::bifurcation::{
    BifurcationKind, Branch, BranchOptions, ParameterField, continue_equilibria, switch_branches,
};
use cohesion_analysis::{AnalysisError, ContinuationStop};

fn options(lo: f64, hi: f64, direction: f64) -> BranchOptions {
    BranchOptions {
        mu_min: lo,
        mu_max: hi,
        direction,
        ..BranchOptions::default()
    }
}

fn only(branch: &Branch, kind: BifurcationKind) -> &cohesion_analysis::BranchPoint {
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
fn the_fold_of_mu_minus_x_squared_is_at_the_origin() {
    let b = continue_equilibria(&FoldNormalForm, &[1.0], 1.0, &options(-1.0, 2.0, -1.0)).unwrap();
    let f = only(&b, BifurcationKind::Fold);
    eprintln!(
        "fold at x = {:e}, μ = {:e}, residual {:e}",
        f.x[0],
        f.parameter,
        f.special.as_ref().unwrap().residual
    );
    assert!(f.x[0].abs() < 1e-10 && f.parameter.abs() < 1e-10, "{f:?}");
    assert!(
        b.of_kind(BifurcationKind::BranchPoint).is_empty()
            && b.of_kind(BifurcationKind::Hopf).is_empty()
    );
    // Stable on x > 0, unstable on x < 0; the one change of stability is at the fold.
    for p in b
        .points
        .iter()
        .filter(|p| p.special.is_none() && p.x[0].abs() > 1e-6)
    {
        assert_eq!(p.unstable, usize::from(p.x[0] < 0.0), "{p:?}");
        assert!((p.parameter - p.x[0] * p.x[0]).abs() < 1e-11);
    }
    assert_eq!(b.stability_changes.len(), 1);
    let ch = &b.stability_changes[0];
    assert_eq!(ch.unstable, (0, 1));
    assert_eq!(b.points[ch.special.unwrap()].label(), "fold");
    assert_eq!(b.stop, ContinuationStop::LeftBox);
    let last = b.points.last().unwrap();
    assert!((last.parameter - 2.0).abs() < 1e-12 && (last.x[0] + 2f64.sqrt()).abs() < 1e-10);
}

/// The three folds of `QuarticFold` at (x₁, x₂, μ) = (−1, 1, ½), (0, 0, 0), (1, 1, ½).
#[test]
fn three_folds_of_a_quartic_curve() {
    let f = QuarticFold { beta: 0.7 };
    let x1 = -1.5f64;
    let mu0 = x1 * x1 - 0.5 * x1.powi(4);
    let b = continue_equilibria(&f, &[x1, x1 * x1], mu0, &options(-0.3, 1.0, 1.0)).unwrap();
    let folds = b.of_kind(BifurcationKind::Fold);
    assert_eq!(folds.len(), 3, "{folds:?}");
    for (p, (e1, e2, emu)) in folds
        .iter()
        .zip([(-1.0, 1.0, 0.5), (0.0, 0.0, 0.0), (1.0, 1.0, 0.5)])
    {
        let err = (p.x[0] - e1)
            .abs()
            .max((p.x[1] - e2).abs())
            .max((p.parameter - emu).abs());
        eprintln!("fold at ({:.3}, {:.3}; {:.3}): error {err:e}", e1, e2, emu);
        assert!(err < 1e-10, "{p:?}");
    }
    // A Hopf point where det F_x = h′ > 0 and tr F_x = −h′ − 2βx₁ − 1 = 0, i.e. the
    // root of 2x³ − (2 + 2β)x − 1 = 0 in (−1.2, −1) (bisection on the cubic, here),
    // with ω² = h′(x₁).
    let (mut lo, mut hi) = (-1.2f64, -1.0f64);
    let cubic = |x: f64| 2.0 * x.powi(3) - (2.0 + 2.0 * f.beta) * x - 1.0;
    assert!(cubic(lo) * cubic(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if cubic(mid) * cubic(lo) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let xh = 0.5 * (lo + hi);
    let dh = 2.0 * xh - 2.0 * xh.powi(3);
    let hopf = only(&b, BifurcationKind::Hopf);
    let err = (hopf.x[0] - xh)
        .abs()
        .max((hopf.x[1] - xh * xh).abs())
        .max((hopf.parameter - (xh * xh - 0.5 * xh.powi(4))).abs());
    let omega = hopf.special.as_ref().unwrap().omega.unwrap();
    eprintln!(
        "Hopf on the curved branch: error {err:e}, ω error {:e}",
        omega - dh.sqrt()
    );
    assert!(err < 1e-10 && (omega - dh.sqrt()).abs() < 1e-10, "{hopf:?}");
    // Every change of stability is at one of the special points.
    assert_eq!(b.stability_changes.len(), 4);
    assert!(b.stability_changes.iter().all(|c| c.special.is_some()));
}

#[test]
fn the_pitchfork_branch_point_is_located_and_both_branches_found() {
    let b =
        continue_equilibria(&PitchforkNormalForm, &[0.0], -1.0, &options(-1.0, 1.0, 1.0)).unwrap();
    let bp = only(&b, BifurcationKind::BranchPoint);
    eprintln!("branch point at x = {:e}, μ = {:e}", bp.x[0], bp.parameter);
    assert!(
        bp.x[0].abs() < 1e-10 && bp.parameter.abs() < 1e-10,
        "{bp:?}"
    );
    assert_eq!(b.stability_changes.len(), 1);
    assert_eq!(b.stability_changes[0].unstable, (0, 1));
    assert!(b.stability_changes[0].special.is_some());
    let halves = switch_branches(
        &PitchforkNormalForm,
        &bp.x,
        bp.parameter,
        0.05,
        &options(-1.0, 1.0, 1.0),
    )
    .unwrap();
    assert_eq!(halves.len(), 4);
    // Two halves lie on the parabola μ = x² (x > 0 and x < 0), stable, ending at μ = 1.
    let parabola: Vec<&Branch> = halves
        .iter()
        .filter(|h| h.points.iter().all(|p| p.x[0].abs() > 1e-3))
        .collect();
    assert_eq!(parabola.len(), 2);
    let signs: Vec<bool> = parabola.iter().map(|h| h.points[0].x[0] > 0.0).collect();
    assert_ne!(signs[0], signs[1]);
    for h in parabola {
        for p in &h.points {
            assert!((p.parameter - p.x[0] * p.x[0]).abs() < 1e-11, "{p:?}");
            assert_eq!(p.unstable, 0);
        }
        let last = h.points.last().unwrap();
        assert!((last.parameter - 1.0).abs() < 1e-12 && (last.x[0].abs() - 1.0).abs() < 1e-10);
    }
}

fn hopf_case(field: Bautin) {
    let c = |mu: f64| field.centre_at(mu);
    let b = continue_equilibria(&field, &c(-0.5), -0.5, &options(-0.5, 0.5, 1.0)).unwrap();
    let c0 = c(field.mu_h);
    let h = only(&b, BifurcationKind::Hopf);
    let data = h.special.as_ref().unwrap();
    let (omega, l1) = (data.omega.unwrap(), data.first_lyapunov.unwrap());
    eprintln!(
        "Hopf at μ = {:e}, x − c₀ = ({:e}, {:e}), ω − ω₀ = {:e}, l₁ − l₁⁰ = {:e}, residual {:e}",
        h.parameter - field.mu_h,
        h.x[0] - c0[0],
        h.x[1] - c0[1],
        omega - field.omega,
        l1 - field.first_lyapunov(),
        data.residual
    );
    assert!((h.parameter - field.mu_h).abs() < 1e-10, "{h:?}");
    assert!((h.x[0] - c0[0]).abs() < 1e-10 && (h.x[1] - c0[1]).abs() < 1e-10);
    assert!((omega - field.omega).abs() < 1e-10);
    assert!((l1 - field.first_lyapunov()).abs() < 1e-6, "l1 = {l1}");
    assert!(b.rejected.is_empty(), "{:?}", b.rejected);
    // Stable focus for μ < 0, unstable for μ > 0: the change is the Hopf point.
    for p in b
        .points
        .iter()
        .filter(|p| p.special.is_none() && (p.parameter - field.mu_h).abs() > 1e-6)
    {
        assert_eq!(p.unstable, if p.parameter > field.mu_h { 2 } else { 0 });
        let x = c(p.parameter);
        assert!((p.x[0] - x[0]).abs() < 1e-11 && (p.x[1] - x[1]).abs() < 1e-11);
    }
    assert_eq!(b.stability_changes.len(), 1);
    assert_eq!(
        b.points[b.stability_changes[0].special.unwrap()].label(),
        "hopf"
    );
}

#[test]
fn a_supercritical_hopf_point_with_a_moving_centre() {
    let centre = [[0.3, -0.2], [0.5, 0.25], [-0.7, 0.4]];
    hopf_case(Bautin {
        omega: 2.0,
        a: -1.0,
        b: 0.0,
        mu_h: 0.1234,
        k: 0.8,
        centre,
    });
}

#[test]
fn a_subcritical_hopf_point_with_a_quintic_term() {
    hopf_case(Bautin {
        mu_h: -0.0321,
        k: -0.5,
        ..Bautin::plain(1.0, 1.0, -1.0)
    });
}

/// Quadratic and cubic terms: l₁ from Guckenheimer & Holmes' formula
/// (`QuadraticHopf::first_lyapunov`, independent of Kuznetsov's invariant one).
#[test]
fn the_first_lyapunov_coefficient_with_quadratic_terms() {
    let f = QuadraticHopf {
        omega: 1.5,
        p: [0.8, -1.1, 0.4, 0.3, -0.6],
        q: [-0.5, 0.9, 1.2, 0.7, -0.2],
    };
    let b = continue_equilibria(&f, &[0.0, 0.0], -0.37, &options(-0.37, 0.41, 1.0)).unwrap();
    let h = only(&b, BifurcationKind::Hopf);
    let l1 = h.special.as_ref().unwrap().first_lyapunov.unwrap();
    eprintln!(
        "l₁ = {l1}, exact {}, error {:e}; μ error {:e}",
        f.first_lyapunov(),
        l1 - f.first_lyapunov(),
        h.parameter
    );
    assert!(h.parameter.abs() < 1e-10 && h.x[0].abs() < 1e-10 && h.x[1].abs() < 1e-10);
    assert!((l1 - f.first_lyapunov()).abs() < 1e-6);
}

#[test]
fn a_neutral_saddle_is_not_a_hopf_point() {
    let b =
        continue_equilibria(&NeutralSaddle, &[0.0, 0.0], -0.5, &options(-0.5, 0.5, 1.0)).unwrap();
    assert!(
        b.of_kind(BifurcationKind::Hopf).is_empty(),
        "{:?}",
        b.special().collect::<Vec<_>>()
    );
    assert_eq!(b.rejected.len(), 1, "{:?}", b.rejected);
    assert_eq!(b.rejected[0].kind, BifurcationKind::Hopf);
    assert!(b.rejected[0].parameter.abs() < 0.1);
    // A saddle throughout (eigenvalues μ ± 1): one unstable eigenvalue at every point.
    assert!(b.points.iter().all(|p| p.unstable == 1));
}

#[test]
fn known_zero_eigenvalues_are_set_aside() {
    // x' = μ − x², y' = 0: one zero eigenvalue everywhere (a continuum in y).
    struct WithNeutral;
    impl ParameterField for WithNeutral {
        fn dim(&self) -> usize {
            2
        }
        fn eval(&self, x: &[f64], mu: f64, f: &mut [f64]) {
            f[0] = mu - x[0] * x[0];
            f[1] = 0.0;
        }
        fn jacobian(&self, x: &[f64], _mu: f64, j: &mut [f64]) {
            j.copy_from_slice(&[-2.0 * x[0], 0.0, 0.0, 0.0]);
        }
        fn parameter_derivative(&self, _x: &[f64], _mu: f64, d: &mut [f64]) {
            d.copy_from_slice(&[1.0, 0.0]);
        }
    }
    let p = cohesion_analysis::bifurcation::label::equilibrium_point(
        &WithNeutral,
        &[-1.0, 0.0],
        1.0,
        0.0,
        1,
        1e-9,
    )
    .unwrap();
    assert_eq!((p.unstable, p.eigenvalues.len()), (1, 1));
    assert!((p.eigenvalues[0][0] - 2.0).abs() < 1e-14);
    let q = cohesion_analysis::bifurcation::label::equilibrium_point(
        &WithNeutral,
        &[1.0, 0.0],
        1.0,
        0.0,
        1,
        1e-9,
    )
    .unwrap();
    assert_eq!((q.unstable, q.eigenvalues.len()), (0, 1));
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let f = FoldNormalForm;
    let e = continue_equilibria(&f, &[f64::NAN], 1.0, &options(-1.0, 2.0, 1.0)).unwrap_err();
    assert!(matches!(e, AnalysisError::NonFinite { .. }), "{e}");
    let e = continue_equilibria(&f, &[1.0], 1.0, &options(2.0, 2.0, 1.0)).unwrap_err();
    assert!(matches!(e, AnalysisError::EmptyInterval { .. }), "{e}");
    let e = continue_equilibria(&f, &[1.0], 3.0, &options(-1.0, 2.0, 1.0)).unwrap_err();
    assert!(
        matches!(e, AnalysisError::OutsideInterval { value: 3.0, .. }),
        "{e}"
    );
    let e = continue_equilibria(&f, &[1.0], 1.0, &options(-1.0, 2.0, 0.0)).unwrap_err();
    assert!(
        matches!(
            e,
            AnalysisError::BadOption {
                name: "direction",
                ..
            }
        ),
        "{e}"
    );
    let mut o = options(-1.0, 2.0, 1.0);
    o.continuation.step = 0.0;
    let e = continue_equilibria(&f, &[1.0], 1.0, &o).unwrap_err();
    assert!(
        matches!(e, AnalysisError::BadOption { name: "step", .. }),
        "{e}"
    );
    let e = continue_equilibria(&f, &[1.0, 2.0], 1.0, &options(-1.0, 2.0, 1.0)).unwrap_err();
    assert!(matches!(e, AnalysisError::DimensionMismatch { .. }), "{e}");
}

#[test]
fn the_branch_writes_csv_rows() {
    let b = continue_equilibria(&FoldNormalForm, &[1.0], 1.0, &options(-1.0, 2.0, -1.0)).unwrap();
    let csv = b.csv(&["x"]);
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("parameter,x,stability,special"));
    assert_eq!(csv.lines().count(), b.points.len() + 1);
    assert_eq!(csv.lines().filter(|l| l.ends_with(",fold")).count(), 1);
}
