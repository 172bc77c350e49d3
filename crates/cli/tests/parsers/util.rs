//! Helpers of the parser properties: temporary files, file layouts, strategies.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;

/// Cases per property (the properties run in about a second each).
const CASES: u32 = 300;

/// The configuration of every property: [`CASES`] cases, no regression files.
pub fn config() -> ProptestConfig {
    ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::with_cases(CASES)
    }
}

/// A fresh file `name` (with a unique prefix) holding `bytes`, removed on drop.
pub fn temp(name: &str, bytes: &[u8]) -> Temp {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let path = std::env::temp_dir().join(format!(
        "cohesion-parsers-{}-{n}-{name}",
        std::process::id()
    ));
    std::fs::write(&path, bytes).unwrap();
    Temp(path)
}

/// A temporary file, removed on drop.
pub struct Temp(PathBuf);

impl std::ops::Deref for Temp {
    type Target = std::path::Path;

    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// Checks that `result` is `Ok` or a one-line error naming `path`.
pub fn ok_or_names<T>(result: anyhow::Result<T>, path: &std::path::Path) -> Result<(), String> {
    match result {
        Ok(_) => Ok(()),
        Err(e) => {
            let m = format!("{e:#}");
            if !m.contains(&path.display().to_string()) {
                return Err(format!("the error does not name the file: {m}"));
            }
            if m.contains('\n') {
                return Err(format!("the error is not one line: {m:?}"));
            }
            Ok(())
        }
    }
}

/// The lines `lines` as a file: optionally with a byte-order mark and CRLF.
pub fn layout(lines: &[String], bom: bool, crlf: bool) -> Vec<u8> {
    let end = if crlf { "\r\n" } else { "\n" };
    let mut s = String::new();
    if bom {
        s.push('\u{feff}');
    }
    for l in lines {
        s.push_str(l);
        s.push_str(end);
    }
    s.into_bytes()
}

/// Any finite `f64`, the extremes and zeros often.
pub fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
        Just(0.0),
        Just(-0.0),
        Just(f64::MAX),
        Just(f64::MIN_POSITIVE),
        Just(5e-324),
        -10.0..10.0f64,
    ]
}

/// Text that looks like the files, to reach past the first line.
pub fn file_like(tokens: &'static str) -> impl Strategy<Value = Vec<u8>> {
    prop_oneof![
        prop::collection::vec(any::<u8>(), 0..300),
        tokens.prop_map(String::into_bytes),
    ]
}

/// `true` if `a` and `b` hold the same bits.
pub fn same(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}
