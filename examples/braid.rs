//! Refine the braid of the paper's Fig. 8c (a relative periodic orbit through
//! (Δx, Δy, Δθ) = (1, 1, 0)) and print its period and Floquet multipliers.
//!
//! Run: `cargo run --release --example braid`

use cohesion::model::ModelKind;
use cohesion::studies::StudyError;
use cohesion::studies::orbit::{RefineOptions, refine_model};

fn main() -> Result<(), StudyError> {
    let orbit = refine_model(
        ModelKind::ThreeD,
        [1.0, 1.0, 0.0],
        &RefineOptions::default(),
    )?;
    println!(
        "{} through ({:.9}, {:.9}, {:.6}), {:?}-symmetric",
        orbit.kind, orbit.state[0], orbit.state[1], orbit.state[2], orbit.symmetry
    );
    println!(
        "period T = {:.10} ℓ/U, residual {:.1e}",
        orbit.period, orbit.residual
    );
    for [re, im] in &orbit.multipliers {
        println!(
            "  multiplier {re:+.9} {im:+.9}i  (|μ| = {:.9})",
            re.hypot(*im)
        );
    }
    println!("stability: {:?}", orbit.stability);
    Ok(())
}
