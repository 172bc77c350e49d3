//! Helpers shared by the integration tests.
// Each test file uses a subset of the helpers.
#![allow(dead_code)]

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
use cohesion_model::VectorField;
use serde_json::Value;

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

/// Runs the `cohesion` binary with `args`.
pub fn cohesion(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs `cohesion args` and asserts success (the error on stderr in the message).
pub fn run_ok(args: &[&str]) {
    let out = cohesion(args);
    assert!(
        out.status.success(),
        "cohesion {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Runs `cohesion args`, asserts success, and returns the one JSON document it
/// printed on stdout.
pub fn json(args: &[&str]) -> Value {
    let out = cohesion(args);
    assert!(
        out.status.success(),
        "cohesion {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON document")
}

/// A fresh (removed) temporary directory named after the test file's `prefix`, the
/// process and `name`.
pub fn dir(prefix: &str, name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("cohesion-{prefix}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

// The data model of docs/data.md, checked on a JSON document.

/// Keys that hold an angle in radians (or a list of them).
const ANGLE_KEYS: [&str; 9] = [
    "dtheta",
    "rotation",
    "screw_angle",
    "angle",
    "lab_rotation_per_return",
    "heading",
    "theta",
    "rotation_per_period",
    "tilt",
];

/// Keys that hold swimmer numbers (from 1).
const ID_KEYS: [&str; 6] = ["i", "j", "swimmer", "id", "ids", "swimmers_removed"];

/// The rule violations found under `v` (at `path`).
pub fn violations(path: &str, v: &Value, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = format!("{path}.{k}");
                check_key(&p, k, x, m, out);
                violations(&p, x, out);
            }
        }
        Value::Array(a) => {
            for (n, x) in a.iter().enumerate() {
                violations(&format!("{path}[{n}]"), x, out);
            }
        }
        _ => {}
    }
}

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Number(n) => vec![n.as_f64().unwrap()],
        Value::Array(a) => a.iter().flat_map(numbers).collect(),
        _ => Vec::new(),
    }
}

fn check_key(
    p: &str,
    k: &str,
    x: &Value,
    siblings: &serde_json::Map<String, Value>,
    out: &mut Vec<String>,
) {
    if (k.contains("deg") && !k.ends_with("_deg")) || k == "dalpha" || k == "dbeta" {
        out.push(format!("{p}: a degree field must end in _deg"));
    }
    if let Some(base) = k.strip_suffix("_deg")
        && let (Some(r), Some(d)) = (siblings.get(base).and_then(Value::as_f64), x.as_f64())
        && (r.to_degrees() - d).abs() > 1e-9 * (1.0 + d.abs())
    {
        out.push(format!("{p}: {d} is not {base} = {r} rad in degrees"));
    }
    if ANGLE_KEYS.contains(&k)
        && let Some(bad) = numbers(x)
            .into_iter()
            .find(|a| a.abs() > std::f64::consts::TAU + 1e-9)
    {
        out.push(format!("{p}: angle {bad} is not in radians (|a| > 2π)"));
    }
    if ID_KEYS.contains(&k)
        && let Some(bad) = numbers(x)
            .into_iter()
            .find(|&i| i < 1.0 || i.fract() != 0.0)
    {
        out.push(format!("{p}: swimmer number {bad} is not counted from 1"));
    }
    if (k == "eigenvalues" || k == "multipliers")
        && !x.as_array().is_some_and(|a| {
            a.iter().all(|z| {
                z.as_array()
                    .is_some_and(|c| c.len() == 2 && c.iter().all(Value::is_number))
            })
        })
    {
        out.push(format!("{p}: complex numbers must be [re, im] pairs"));
    }
    if k == "paper_parameters" {
        let keys: Vec<&str> = x
            .as_object()
            .map_or(Vec::new(), |m| m.keys().map(String::as_str).collect());
        if keys != ["dx", "dy", "dz", "dalpha_deg", "dbeta_deg"] {
            out.push(format!(
                "{p}: must be {{dx, dy, dz, dalpha_deg, dbeta_deg}}, got {x}"
            ));
        }
    }
    if k == "events"
        && !x.as_array().is_some_and(|a| {
            a.iter()
                .all(|e| e.get("kind").is_some_and(Value::is_string) && e.get("t").is_some())
        })
    {
        out.push(format!("{p}: every event has a kind and a t"));
    }
    if k == "state"
        && x.as_array().is_some_and(|a| a.iter().all(Value::is_number))
        && x.as_array().unwrap().len() != 3
    {
        out.push(format!("{p}: a planar state is [dx, dy, dtheta]"));
    }
}

/// Every file under `d` (relative path → bytes), `summary.json` without its peak
/// memory.
pub fn run_files(d: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for sub in ["", "snapshots"] {
        for e in std::fs::read_dir(d.join(sub)).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                continue;
            }
            let name = format!("{sub}/{}", p.file_name().unwrap().to_str().unwrap());
            let mut bytes = std::fs::read(&p).unwrap();
            if name == "/summary.json" {
                let mut v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
                v.as_object_mut().unwrap().remove("peak_memory_kib");
                bytes = v.to_string().into_bytes();
            }
            out.push((name, bytes));
        }
    }
    out.sort();
    out
}
