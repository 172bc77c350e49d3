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
