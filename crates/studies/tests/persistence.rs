//! Which identical-swimmer equilibria persist for unequal swimmers
//! (`cohesion_studies::pair::persistence`).
//!
//! Expected values from outside the code under test:
//! - on the in-line line with λ = 1 the balance of speeds is, by hand (see
//!   crates/model/tests/unequal_pair.rs), dD/dt = (u − 1)(1 − A(D)/2) with A the
//!   interaction sum of swimmer 1; its zero A(D) = 2 does not depend on u, so the
//!   persistent in-line point is the root of the hand formula, found here by
//!   bisection;
//! - every predicted point is checked by Newton on the perturbed field (an
//!   independent computation): an equilibrium exists within O(ε) of it at 1 ± ε.

use cohesion_model::ModelKind;
use cohesion_studies::pair::{PairParameter, PersistenceOptions, persistence::persistence};

/// The in-line balance: swimmer 2 a distance D straight ahead, charges on the axis,
/// k(x) = sign(x)/|x|^(p−1). With λ = 1 swimmer 1's interaction sum is
/// A(D) = k(−D) − k(1 − D) + k(−1 − D) − k(−D) = 1/(D−1)^(p−1) − 1/(D+1)^(p−1), and
/// dD/dt = (u − 1)(1 − A(D)/2): the persistent point solves A(D) = 2, i.e.
/// D² − 1 = 1 (2D: D = √2) and (D² − 1)² = 2D (3D), solved here by bisection.
fn hand_root(p: f64) -> f64 {
    let a = |d: f64| 1.0 / (d - 1.0).powf(p - 1.0) - 1.0 / (d + 1.0).powf(p - 1.0) - 2.0;
    let (mut lo, mut hi) = (1.05, 10.0);
    assert!(a(lo) * a(hi) < 0.0);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if a(lo) * a(m) <= 0.0 {
            hi = m;
        } else {
            lo = m;
        }
    }
    lo
}

/// The in-line rate dD/dt for u = 1 and length ratio λ (the general hand formula of
/// crates/model/tests/unequal_pair.rs).
fn inline_rate(d: f64, l: f64, p: f64) -> f64 {
    let k = |x: f64| x.signum() / x.abs().powf(p - 1.0);
    let s = l.powf(p - 1.0);
    let (f2, b2) = (d + l / 2.0, d - l / 2.0);
    let v1 = 1.0 + s / 2.0 * (k(0.5 - f2) - k(0.5 - b2) + k(-0.5 - f2) - k(-0.5 - b2));
    let v2 = 1.0 + 0.5 * (k(-0.5 - f2) - k(0.5 - f2) + k(-0.5 - b2) - k(0.5 - b2));
    v2 - v1
}

#[test]
fn the_persistent_in_line_point_is_the_hand_derived_balance() {
    assert!((hand_root(2.0) - 2f64.sqrt()).abs() < 1e-12);
    for (model, p) in [(ModelKind::ThreeD, 3.0), (ModelKind::TwoD, 2.0)] {
        let o = PersistenceOptions::default();
        let r = persistence(model, PairParameter::SpeedRatio, &o).unwrap();
        let d = hand_root(p);
        for sign in [1.0, -1.0] {
            let on_line: Vec<_> = r
                .points
                .iter()
                .filter(|pt| pt.curve == "in-line" && pt.state[1] * sign > 0.0)
                .collect();
            assert_eq!(on_line.len(), 1, "{model}: {on_line:?}");
            let y = on_line[0].state[1] * sign;
            assert!((y - d).abs() < 1e-9, "{model}: {y} vs {d}");
        }
        // A change of length alone keeps no in-line equilibrium: the hand formula at
        // λ = 1 ± 0.01 has no zero from contact to the maximum separation.
        for l in [0.99, 1.01] {
            let n = 4000;
            let at =
                |k: usize| (1.0 + l) / 2.0 + 0.02 + (o.max_separation - 1.02) * k as f64 / n as f64;
            let signs =
                (0..n).filter(|&k| inline_rate(at(k), l, p) * inline_rate(at(k + 1), l, p) < 0.0);
            assert_eq!(signs.count(), 0, "{model} λ = {l}");
        }
        let r = persistence(model, PairParameter::LengthRatio, &o).unwrap();
        assert!(
            r.points.iter().all(|pt| pt.curve != "in-line"),
            "{model}: {:?}",
            r.points
        );
    }
}

#[test]
fn every_predicted_point_has_an_equilibrium_nearby_at_both_perturbed_ratios() {
    for model in [ModelKind::ThreeD, ModelKind::TwoD] {
        for parameter in [PairParameter::SpeedRatio, PairParameter::LengthRatio] {
            let o = PersistenceOptions::default();
            let r = persistence(model, parameter, &o).unwrap();
            assert!(!r.points.is_empty(), "{model} {parameter:?}");
            for pt in &r.points {
                assert!(pt.residual < 1e-9, "{pt:?}");
                assert_eq!(pt.perturbed.len(), 2, "{model} {parameter:?} {pt:?}");
                for e in &pt.perturbed {
                    assert!(
                        e.distance < 10.0 * o.epsilon,
                        "{model} {parameter:?} {pt:?}"
                    );
                }
            }
        }
    }
}
