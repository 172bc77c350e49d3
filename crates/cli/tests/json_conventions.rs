//! Every command's `--json` follows `docs/data.md`: one JSON document on stdout,
//! angles in radians (degrees only in `_deg` fields, consistent with their radian
//! twin), swimmers numbered from 1, complex numbers as `[re, im]`, one shape for
//! `paper_parameters`, `state` and `events`.

mod common;

use common::{cohesion, dir, violations};
use serde_json::Value;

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
        &format!("ensemble-merge {ens} --out {} --json", f("ens.csv")),
        "milling --n 3:4 --json",
        "state-space --model 3d --json",
        "figure 7 --quick --json --out FIGDIR",
        "report --model 2d --quick --json --out REPORT",
        "bench phase --n 5 --json",
    ]
    .iter()
    .map(|c| {
        c.replace("FIGDIR", &f("fig"))
            .replace("REPORT", &f("report.md"))
            .split_whitespace()
            .map(String::from)
            .collect()
    })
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
