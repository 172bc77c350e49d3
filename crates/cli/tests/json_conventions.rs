//! Every command's `--json` follows `docs/data.md`: one JSON document on stdout,
//! angles in radians (degrees only in `_deg` fields, consistent with their radian
//! twin), swimmers numbered from 1, complex numbers as `[re, im]`, one shape for
//! `paper_parameters`, `state` and `events`.

mod common;

use common::{cohesion, dir};
use serde_json::Value;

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
fn violations(path: &str, v: &Value, out: &mut Vec<String>) {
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

/// Runs `args`, asserts exit 0 and one JSON document on stdout, and returns it.
fn run_json(args: &[&str]) -> Value {
    let o = cohesion(args);
    assert!(
        o.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = String::from_utf8(o.stdout).unwrap();
    let mut docs = serde_json::Deserializer::from_str(&text).into_iter::<Value>();
    let v = docs
        .next()
        .unwrap_or_else(|| panic!("{args:?}: no JSON on stdout"))
        .unwrap_or_else(|e| panic!("{args:?}: stdout is not JSON ({e}): {text}"));
    assert!(
        docs.next().is_none(),
        "{args:?}: more than one JSON document"
    );
    v
}

#[test]
fn the_walker_finds_every_kind_of_violation() {
    // The checks can fail: a document breaking each rule is caught.
    let bad: Value = serde_json::json!({
        "screw_angle": 57.0,
        "rotation": 0.5, "rotation_deg": 40.0,
        "dalpha": -15.0,
        "collisions": [{"i": 0, "j": 2, "t": 1.0}],
        "multipliers": [1.0, 0.5],
        "paper_parameters": [1.5, 1.0, 0.0, -15.0, -15.0],
        "events": [{"t": 1.0}],
        "state": [1.0, 2.0],
    });
    let mut v = Vec::new();
    violations("$", &bad, &mut v);
    assert_eq!(v.len(), 8, "{v:#?}");
    let good: Value = serde_json::json!({
        "screw_angle": -0.26, "screw_angle_deg": -0.26f64.to_degrees(),
        "collisions": [{"i": 1, "j": 2, "t": 1.0}],
        "multipliers": [[1.0, 0.0], [0.2, -0.1]],
        "paper_parameters": {"dx": 1.5, "dy": 1.0, "dz": 0.0, "dalpha_deg": -15.0, "dbeta_deg": -15.0},
        "events": [{"kind": "collision", "t": 1.0}],
        "state": [1.0, 2.0, 0.0],
    });
    let mut v = Vec::new();
    violations("$", &good, &mut v);
    assert!(v.is_empty(), "{v:#?}");
}

#[test]
fn every_command_prints_one_json_document_that_follows_the_data_model() {
    let d = dir("json", "all");
    std::fs::create_dir_all(&d).unwrap();
    let f = |name: &str| d.join(name).to_str().unwrap().to_string();
    let (phase, vol, part) = (f("phase.csv"), f("vol.csv"), f("merged.csv"));
    let (school, ens) = (f("school"), f("ens"));
    let cases: Vec<Vec<String>> = [
        "simulate --dx 1 --dy 1 --t-end 5 --json",
        "simulate --dx 1.5 --dy 1 --dalpha -15 --dbeta -15 --t-end 5 --json",
        "classify --dx 1 --dy 1 --json",
        "classify --dx 1.5 --dy 1 --dz 0 --dalpha -15 --dbeta -15 --json",
        &format!("phase --dx=-2:2:5 --dy=0.5:2:4 --out {phase} --json"),
        &format!("volume --dx=-2:2:3 --dy=0.5:2:3 --dtheta=-0.5:0.5:3 --out {vol} --json"),
        &format!("merge {phase} --out {part} --json"),
        "orbit --dx 1 --dy 1 --json",
        "orbit --dx 1.5 --dy 1 --dalpha -15 --dbeta -15 --json",
        "orbit-family --from 1,1,0 --points 4 --json",
        "equilibria --model 3d --json",
        "boundary --model 2d --max-separation 5 --json",
        "speed --model 3d --points 10 --json",
        "heteroclinic --model 3d --dy 1 --json",
        "streamlines --model 3d --seeds 3 --json",
        &format!(
            "school --arrangement diamond --rows 3 --spacing 2 --t-end 2 --out {school} --json"
        ),
        &format!(
            "ensemble --arrangement sphere --sizes 8 --seeds 1:2 --t-end 1 --out {ens} --json"
        ),
        "milling --n 3:4 --json",
    ]
    .iter()
    .map(|c| c.split_whitespace().map(String::from).collect())
    .collect();
    let mut all = Vec::new();
    for c in &cases {
        let args: Vec<&str> = c.iter().map(String::as_str).collect();
        let v = run_json(&args);
        let mut found = Vec::new();
        violations("$", &v, &mut found);
        all.extend(found.into_iter().map(|e| format!("{}: {e}", args[0])));
    }
    assert!(all.is_empty(), "{all:#?}");
}
