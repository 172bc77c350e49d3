//! Isolated cycles of unequal swimmers (`cohesion_studies::orbit::refine_cycle`),
//! checked from outside the shooting:
//! * the refined point returns to itself when integrated again at a tighter
//!   tolerance;
//! * Liouville's formula: the product of the multipliers is det M =
//!   exp(∫₀ᵀ div F dt), the divergence from central differences of F alone;
//! * the symmetries: the mirror M(Δx, Δy, Δθ) = (−Δx, Δy, −Δθ) maps a cycle onto a
//!   cycle of the same period and multipliers, and the reversor
//!   T(Δx, Δy, Δθ) = (−Δx, −Δy, Δθ) (F(Tq) = −T F(q)) onto one of the same period
//!   with inverted multipliers — an attracting cycle is the image of a repelling one.
//!
//! The cycles were found near Hopf points of equilibrium branches continued in λ
//! (2D: u = 0.5, λ_H = 1.483188015; 3D: u = 0.3, λ_H = 1.510140424; docs/unequal.md).

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
use cohesion_model::{
    Kernel, Kernel2d, Kernel3d, ModelKind, PairParameters, PlanarPair, VectorField,
};
use cohesion_studies::orbit::{CycleReport, CycleStability, RefineOptions, refine_cycle};

/// The pair field with the running integral of its divergence (central differences).
struct WithDivergence<K: Kernel>(PlanarPair<K>);

impl<K: Kernel> VectorField for WithDivergence<K> {
    fn dim(&self) -> usize {
        4
    }
    fn eval(&self, _t: f64, x: &[f64], f: &mut [f64]) {
        let q = [x[0], x[1], x[2]];
        f[..3].copy_from_slice(&cohesion_model::PairModel::field(&self.0, &q));
        let h = 1e-5;
        f[3] = (0..3)
            .map(|i| {
                let (mut a, mut b) = (q, q);
                a[i] += h;
                b[i] -= h;
                let fa = cohesion_model::PairModel::field(&self.0, &a);
                let fb = cohesion_model::PairModel::field(&self.0, &b);
                (fa[i] - fb[i]) / (2.0 * h)
            })
            .sum();
    }
}

fn ends(rtol: f64) -> (Dop853, IntegrateOptions) {
    let s = Dop853::with_tolerances(rtol, rtol * 1e-2).unwrap();
    let o = IntegrateOptions {
        max_steps: 1_000_000,
        sampling: Sampling::Ends,
    };
    (s, o)
}

fn cycle<K: Kernel>(p: PairParameters, guess: [f64; 3], period: f64) -> CycleReport {
    let model = if K::NAME == "3d" {
        ModelKind::ThreeD
    } else {
        ModelKind::TwoD
    };
    let pair = PlanarPair::<K>::with_parameters(p);
    refine_cycle(
        model,
        pair,
        p,
        guess,
        Some(period),
        &RefineOptions::default(),
    )
    .unwrap()
}

/// Checks the return at rtol 1e-13 and Liouville's formula for `c`.
fn check_outside<K: Kernel>(c: &CycleReport) {
    let pair = PlanarPair::<K>::with_parameters(c.pair);
    let (mut s, o) = ends(1e-13);
    let x0 = [c.state[0], c.state[1], c.state[2], 0.0];
    let tr = integrate(&WithDivergence(pair), &mut s, 0.0, &x0, c.period, &[], o).unwrap();
    let e = tr.final_state();
    let back = (0..3).map(|i| (e[i] - x0[i]).abs()).fold(0.0, f64::max);
    assert!(back < 1e-8, "{:?}: returns to {back:.1e}", c.state);
    let det: f64 = {
        // The product of the multipliers (complex pairs give |m|²).
        let mut re = 1.0;
        let mut im = 0.0;
        for [a, b] in &c.multipliers {
            (re, im) = (re * a - im * b, re * b + im * a);
        }
        assert!(im.abs() < 1e-9 * re.abs().max(1.0));
        re
    };
    let liouville = e[3].exp();
    assert!(
        (det / liouville - 1.0).abs() < 1e-6,
        "det M = {det}, exp ∫ div F = {liouville}"
    );
}

fn moduli(c: &CycleReport) -> Vec<f64> {
    let mut m: Vec<f64> = (0..3)
        .filter(|&k| k != c.trivial)
        .map(|k| c.multipliers[k][0].hypot(c.multipliers[k][1]))
        .collect();
    m.sort_by(f64::total_cmp);
    m
}

#[test]
fn a_saddle_cycle_of_the_2d_pair_and_its_mirror_image() {
    let p = PairParameters::new(0.5, 1.49).unwrap();
    let c = cycle::<Kernel2d>(p, [0.9465, 0.8129, -1.4331], 1.3);
    assert_eq!(c.stability, CycleStability::Saddle);
    assert!((c.multipliers[c.trivial][0] - 1.0).abs() < 1e-6);
    assert!(c.min_gap > 0.1, "{}", c.min_gap);
    check_outside::<Kernel2d>(&c);
    let q = c.state;
    let m = cycle::<Kernel2d>(p, [-q[0], q[1], -q[2]], c.period);
    assert!((m.period - c.period).abs() < 1e-9 * c.period);
    for (a, b) in moduli(&m).iter().zip(moduli(&c)) {
        assert!((a / b - 1.0).abs() < 1e-6, "{a} vs {b}");
    }
}

#[test]
fn the_reversor_maps_a_repelling_cycle_onto_an_attracting_one() {
    let p = PairParameters::new(0.5, 1.50787).unwrap();
    let q = [0.965048207413605, 0.790654598061709, -1.421784411374473];
    let r = cycle::<Kernel2d>(p, q, 1.49);
    let a = cycle::<Kernel2d>(p, [-q[0], -q[1], q[2]], 1.49);
    assert_eq!(r.stability, CycleStability::Repelling);
    assert_eq!(a.stability, CycleStability::Attracting);
    assert!((a.period - r.period).abs() < 1e-9 * r.period);
    let (mr, ma) = (moduli(&r), moduli(&a));
    for (x, y) in mr.iter().zip(ma.iter().rev()) {
        assert!((x * y - 1.0).abs() < 1e-6, "{x} · {y}");
    }
    check_outside::<Kernel2d>(&a);
}

#[test]
fn a_saddle_cycle_of_the_3d_pair() {
    let p = PairParameters::new(0.3, 1.52).unwrap();
    let c = cycle::<Kernel3d>(p, [1.2038, 0.3215, -2.2735], 3.58);
    assert_eq!(c.stability, CycleStability::Saddle);
    check_outside::<Kernel3d>(&c);
}

#[test]
fn identical_swimmers_have_no_isolated_cycle_to_refine() {
    // The braid of Fig. 8c lies in a family: the shooting Jacobian is singular there
    // and the minimal-norm steps pick some member, every multiplier near 1 — the
    // refinement reports it neutral rather than inventing a type.
    let p = PairParameters::IDENTICAL;
    let pair = PlanarPair::<Kernel3d>::with_parameters(p);
    let o = RefineOptions::default();
    if let Ok(c) = refine_cycle(ModelKind::ThreeD, pair, p, [1.0, 1.0, 0.0], Some(6.79), &o) {
        assert_eq!(c.stability, CycleStability::Neutral);
    }
}
