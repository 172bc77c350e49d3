//! The `--json` documents of the pair and flow commands (`speed`, `boundary`,
//! `streamlines`, `heteroclinic`), checked against values from outside the
//! computation:
//! * `speed`: the paper's in-line speed v = 1 + 2Δy/(Δy² − 1)² (3D, exact for the
//!   source–sink pair) and its asymptotes 1/(2(Δy − 1)²) and 2/Δy³, evaluated here;
//! * `boundary`: every point of the Δθ = 0 locus re-evaluated with the model's field
//!   F is an equilibrium, and its eigenvalues are `[re, im]` pairs;
//! * `streamlines`: the lines stay in the window, the singular points are the 3D
//!   swimmer's source and sink at z = ±½.

mod common;

use cohesion_model::{Kernel3d, PlanarPair};
use common::json;
use serde_json::Value;

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn speed_json_reproduces_the_inline_formula_and_asymptotes() {
    let v = json(&["speed", "--model", "3d", "--points", "20", "--json"]);
    assert_eq!(v["model"], "3d");
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 20);
    assert!((num(&samples[0]["dy"]) - 1.001).abs() < 1e-12);
    assert!((num(&samples[19]["dy"]) - 100.0).abs() < 1e-9);
    for s in samples {
        let (dy, speed) = (num(&s["dy"]), num(&s["speed"]));
        let formula = 1.0 + 2.0 * dy / (dy * dy - 1.0).powi(2);
        assert!(
            (speed - formula).abs() < 1e-12 * formula,
            "Δy = {dy}: {speed} vs {formula}"
        );
        assert!((num(&s["near"]) - 0.5 / (dy - 1.0).powi(2)).abs() < 1e-12 * num(&s["near"]));
        assert!((num(&s["far"]) - 2.0 / dy.powi(3)).abs() < 1e-15);
    }
    // Coaxial rings have no near-contact asymptote: `near` is null.
    let v = json(&["speed", "--model", "ring", "--points", "3", "--json"]);
    assert!(v["samples"][0]["near"].is_null());
}

#[test]
fn boundary_json_points_are_equilibria_of_the_field() {
    let v = json(&[
        "boundary",
        "--model",
        "3d",
        "--max-separation",
        "10",
        "--json",
    ]);
    let pair = PlanarPair::<Kernel3d>::new();
    let branches = v["branches"].as_array().unwrap();
    assert_eq!(branches.len(), 4);
    for br in branches {
        assert_eq!(br["stop"], "left_box");
        for p in br["points"].as_array().unwrap() {
            let q = [num(&p["dx"]), num(&p["dy"]), 0.0];
            let f = pair.field(&q);
            let n = f.iter().map(|c| c * c).sum::<f64>().sqrt();
            assert!(n < 1e-9, "|F| = {n} at {q:?}");
            let e = p["eigenvalues"].as_array().unwrap();
            assert_eq!(e.len(), 3);
            assert!(
                e.iter().all(|z| z.as_array().unwrap().len() == 2),
                "[re, im]"
            );
        }
    }
}

#[test]
fn streamlines_json_stays_in_the_window() {
    let v = json(&[
        "streamlines",
        "--model",
        "3d",
        "--seeds",
        "4",
        "--extent",
        "1.5",
        "--json",
    ]);
    assert_eq!(v["plane"], "side");
    let lines = v["lines"].as_array().unwrap();
    assert!(!lines.is_empty());
    for l in lines {
        for p in l.as_array().unwrap() {
            assert!(num(&p[0]).abs() <= 1.5 && num(&p[1]).abs() <= 1.5);
        }
    }
    let s = v["singularities"].as_array().unwrap();
    assert_eq!(s.len(), 2);
    assert_eq!(s[0]["kind"], "source");
    assert_eq!(s[0]["point"][1], 0.5);
    assert_eq!(s[1]["kind"], "sink");
    let v = json(&[
        "streamlines",
        "--model",
        "3d",
        "--plane",
        "z=0.5",
        "--seeds",
        "3",
        "--json",
    ]);
    assert_eq!(v["plane"]["cross"]["z"], 0.5);
}
