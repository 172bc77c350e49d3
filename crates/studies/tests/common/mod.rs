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
