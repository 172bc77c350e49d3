//! Helpers shared by the integration tests.
// Each test file uses a subset of the helpers.
#![allow(dead_code)]

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
use cohesion_model::VectorField;

/// φ_t(x₀) of `f` by DOP853 at rtol 1e-12 (atol 1e-14).
pub fn flow<F: VectorField>(f: &F, x0: &[f64], t: f64) -> Vec<f64> {
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let tr = integrate(
        f,
        &mut s,
        0.0,
        x0,
        t,
        &[],
        IntegrateOptions {
            max_steps: 10_000_000,
            sampling: Sampling::Ends,
        },
    )
    .unwrap();
    tr.final_state().to_vec()
}

/// The root of `f` in [a, b] (a sign change required) by 200 bisections: an
/// independent root finder for the expected values of the tests.
pub fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    assert!(f(a) * f(b) < 0.0, "no bracket [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (f(a) > 0.0) {
            a = m
        } else {
            b = m
        }
    }
    0.5 * (a + b)
}

/// `x` rounded to the decimals of `shown` is `shown`, the digits that `doc` prints
/// (a negative zero reads as 0).
pub fn shown_in(doc: &str, what: &str, x: f64, shown: &str) {
    let decimals = shown.split('.').nth(1).map_or(0, str::len);
    let got = format!("{x:.decimals$}");
    let zero = got
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    let got = if zero {
        got.trim_start_matches('-').to_string()
    } else {
        got
    };
    assert_eq!(got, shown, "{what}: computed {x:e}, {doc} shows {shown}");
}

/// The boundary Δx(Δy) of identical swimmers from the paper's equation (13),
/// 2/|(Δx, Δy)|³ = 1/|(Δx, Δy − 1)|³ + 1/|(Δx, Δy + 1)|³, solved by bisection.
pub fn paper_boundary_dx(dy: f64) -> f64 {
    let h = |dx: f64| {
        let p = |a: f64| (dx * dx + a * a).powf(1.5);
        2.0 / p(dy) - 1.0 / p(dy - 1.0) - 1.0 / p(dy + 1.0)
    };
    bisect(h, 1e-3, 10.0 * dy)
}

/// The in-line balance v₂ − v₁ of swimmer 2 (speed u, length l, kernel r/|r|^p)
/// directly ahead of swimmer 1 at separation d: dΔ/dt = u − 1 + ½[w₁(f₂) + w₁(b₂)] −
/// ½[w₂(f₁) + w₂(b₁)] (docs/model.md, "In-line pair"; the derivation of
/// `crates/model/tests/unequal_pair.rs`).
pub fn inline_rate(p: i32, u: f64, l: f64, d: f64) -> f64 {
    let k = |r: f64| r.signum() / r.abs().powi(p - 1);
    let s = u * l.powi(p - 1);
    // Swimmer 1: source at +1/2, sink at −1/2; swimmer 2 centred at d.
    let w1 = |x: f64| k(x - 0.5) - k(x + 0.5);
    let w2 = |x: f64| s * (k(x - d - l / 2.0) - k(x - d + l / 2.0));
    u - 1.0 + 0.5 * (w1(d + l / 2.0) + w1(d - l / 2.0)) - 0.5 * (w2(0.5) + w2(-0.5))
}
