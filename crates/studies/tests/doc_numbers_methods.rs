//! The numbers `docs/methods.md` states about the swimmers (not the checks of the
//! numerical methods, which their own tests assert), computed through the library and
//! asserted to the digits shown there. Sections covered:
//! * "Periodic orbits": the quadratic convergence of the Fig. 8c refinement
//!   (|σ| 1.2e-7 → 1.7e-18);
//! * "Heteroclinic connections": the source Δy at which the family of connections
//!   ends (3D 0.633863, 2D 0.646162);
//! * "Relative equilibria: the complete search", "Found": the type change of the
//!   in-line line at |Δy| = 1.719086925904 (3D) and 1.272019649514 (2D), and at
//!   u = 1.1, λ = 1.3 the in-line pair at 3.252834062767 and the facing pair at
//!   1.953635430010;
//! * "Fast multipole summation", "Accuracy": p = 15 for ε = 1e-6 (the rule
//!   0.04 · 0.48^p ≤ ε, a closed form).
//!
//! Unless a comment names an independent source, each expected value is the value
//! docs/methods.md states: a regression value, computed by this code.

mod common;

use cohesion_model::{Jacobian, Kernel, Kernel2d, Kernel3d, ModelKind, PairParameters, PlanarPair};
use cohesion_studies::orbit::{RefineOptions, refine};
use cohesion_studies::pair::heteroclinic::{SourceCurve, connections};

/// `x` rounded to the decimals of `shown` is `shown` (the digits the doc prints).
fn shown(what: &str, x: f64, shown: &str) {
    let decimals = shown.split('.').nth(1).map_or(0, str::len);
    let got = format!("{x:.decimals$}");
    assert_eq!(
        got, shown,
        "{what}: computed {x:e}, docs/methods.md shows {shown}"
    );
}

/// The sum of the principal 2 × 2 minors of the Jacobian at q: on a curve of
/// equilibria (one zero eigenvalue) the others solve μ² − τμ + c₂ = 0, so the type
/// changes where c₂ changes sign.
fn c2<P: Jacobian>(p: &P, q: [f64; 3]) -> f64 {
    let mut j = [0.0; 9];
    p.jacobian(0.0, &q, &mut j);
    let a = |r: usize, c: usize| j[r + 3 * c];
    a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)
        + a(1, 1) * a(2, 2)
        - a(1, 2) * a(2, 1)
}

#[test]
fn in_line_type_changes() {
    let y3 = common::bisect(
        |y| c2(&PlanarPair::<Kernel3d>::new(), [0.0, y, 0.0]),
        1.5,
        2.0,
    );
    shown("3D in-line branch point", y3, "1.719086925904");
    let y2 = common::bisect(
        |y| c2(&PlanarPair::<Kernel2d>::new(), [0.0, y, 0.0]),
        1.1,
        1.4,
    );
    shown("2D in-line branch point", y2, "1.272019649514");
}

fn field_norm<K: Kernel>(p: PairParameters, q: [f64; 3]) -> f64 {
    PlanarPair::<K>::with_parameters(p)
        .field(&q)
        .iter()
        .map(|v| v.abs())
        .fold(0.0, f64::max)
}

#[test]
fn unequal_in_line_and_facing_pairs() {
    let p = PairParameters::new(1.1, 1.3).unwrap();
    // The hand balance (an independent formula) and the field vanish together.
    let d = common::bisect(|d| common::inline_rate(3, 1.1, 1.3, d), 1.3, 6.0);
    shown("u = 1.1, λ = 1.3: in-line", d, "3.252834062767");
    assert!(field_norm::<Kernel3d>(p, [0.0, d, 0.0]) < 1e-12);
    // The facing pair: on the co-linear line with Δθ = π only F_y can be non-zero.
    let pair = PlanarPair::<Kernel3d>::with_parameters(p);
    let pi = std::f64::consts::PI;
    let y = common::bisect(|y| pair.field(&[0.0, y, pi])[1], 1.5, 2.5);
    shown("u = 1.1, λ = 1.3: facing", y, "1.953635430010");
    assert!(field_norm::<Kernel3d>(p, [0.0, y, pi]) < 1e-12);
}

#[test]
fn fig8c_refinement_converges_quadratically() {
    let r = refine::<Kernel3d>(
        ModelKind::ThreeD,
        [1.0, 1.0, 0.0],
        &RefineOptions::default(),
    )
    .unwrap();
    let h = &r.residual_history;
    assert!(h.len() >= 2, "{h:?}");
    // 1.2e-7 → 1.7e-18: the first as shown; the second is round-off, asserted below
    // 1e-16 only.
    assert_eq!(format!("{:.1e}", h[0]), "1.2e-7", "{h:?}");
    assert!(h[1] < 1e-16, "{h:?}");
}

/// Whether a branch of the unstable manifold of the branch-I saddle at `dy` connects.
fn connects<K: Kernel>(model: ModelKind, dy: f64) -> bool {
    // Below the end the connecting branch reaches contact instead.
    let pair = PlanarPair::<K>::new();
    let (_, cs) = connections(model, pair, dy, Some(SourceCurve::Boundary)).unwrap();
    let yes = cs.iter().any(|c| c.outcome == "connection");
    assert!(
        yes || cs.iter().any(|c| c.outcome == "collision"),
        "Δy = {dy}: {cs:?}"
    );
    yes
}

#[test]
fn heteroclinic_family_ends() {
    // The end lies within 1e-6 of the value shown (`family_end` bisects to 1e-6):
    // it connects just above and not just below.
    assert!(connects::<Kernel3d>(ModelKind::ThreeD, 0.6338640));
    assert!(!connects::<Kernel3d>(ModelKind::ThreeD, 0.6338620));
    assert!(connects::<Kernel2d>(ModelKind::TwoD, 0.6461630));
    assert!(!connects::<Kernel2d>(ModelKind::TwoD, 0.6461610));
}

#[test]
fn fmm_order_for_one_in_a_million() {
    // Closed form: the smallest p with 0.04 · 0.48^p ≤ 1e-6 is 15.
    let p = (0..40).find(|&p| 0.04 * 0.48f64.powi(p) <= 1e-6).unwrap();
    assert_eq!(p, 15);
    assert_eq!(cohesion_model::fmm::FmmParams::for_accuracy(1e-6).order, 15);
}
