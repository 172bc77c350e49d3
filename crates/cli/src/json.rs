//! JSON on stdout: one document per command (`docs/data.md`).

use serde::Serialize;
use serde_json::Value;

/// Prints `v` as one pretty JSON document on stdout.
pub fn print_json<T: Serialize + ?Sized>(v: &T) -> anyhow::Result<()> {
    println!("{}", serde_json::to_string_pretty(v)?);
    Ok(())
}

/// The `paper_parameters` object of a non-planar configuration.
pub fn paper_parameters(p: [f64; 5]) -> Value {
    serde_json::to_value(cohesion_studies::classify::PaperParameters::from(p))
        .expect("plain numbers serialise")
}
