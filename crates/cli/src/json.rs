//! JSON on stdout: one document per command (`docs/data.md`).

use std::io::Write as _;

use serde::Serialize;
use serde_json::Value;

/// Prints `v` as one pretty JSON document on stdout. Refused when an output file
/// already went to standard output (`--out -`): the two would mix. A failed write
/// (a closed pipe) is an error, not a panic.
pub fn print_json<T: Serialize + ?Sized>(v: &T) -> anyhow::Result<()> {
    if crate::files::stdout_used() {
        anyhow::bail!(
            "--json and an output written to standard output (-) would mix: give the output a file name"
        );
    }
    let text = serde_json::to_string_pretty(v)? + "\n";
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| anyhow::anyhow!("cannot write the JSON document to standard output: {e}"))
}

/// The `paper_parameters` object of a non-planar configuration.
pub fn paper_parameters(p: [f64; 5]) -> Value {
    serde_json::to_value(cohesion_studies::classify::PaperParameters::from(p))
        .expect("plain numbers serialise")
}
