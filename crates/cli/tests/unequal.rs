//! `simulate --swimmers` with unequal swimmers (docs/data.md, swimmer files): the
//! per-swimmer speed and length reach the field and the summary.
//!
//! Expected values from outside the code: two swimmers 10⁴ body lengths apart move,
//! to within their mutual influence (|induced| ≤ s ℓ / r³ ≈ 1e-12 per unit time),
//! at their own speeds U along their headings; the summary records U and ℓ as the
//! file gives them.

mod common;

#[test]
fn far_apart_swimmers_move_at_their_own_speeds() {
    let d = common::dir("unequal", "far");
    std::fs::create_dir_all(&d).unwrap();
    let file = d.join("s.toml");
    std::fs::write(
        &file,
        "[[swimmer]]\ncentre = [0, 0, 0]\norientation = [0, 1, 0]\n\
         [[swimmer]]\ncentre = [10000, 0, 0]\norientation = [0, 0, 1]\nspeed = 2.5\nlength = 0.6\n",
    )
    .unwrap();
    let out = d.join("o.csv");
    let v = common::json(&[
        "simulate",
        "--swimmers",
        file.to_str().unwrap(),
        "--t-end",
        "2",
        "--no-divergence",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let fin = &v["final_state"];
    let c = |i: usize, k: usize| fin[i]["centre"][k].as_f64().unwrap();
    assert!((c(0, 1) - 2.0).abs() < 1e-9, "{}", c(0, 1));
    assert!((c(1, 2) - 5.0).abs() < 1e-9, "{}", c(1, 2));
    assert!((c(1, 0) - 10000.0).abs() < 1e-9);
    assert_eq!(v["initial_state"][1]["speed"].as_f64(), Some(2.5));
    assert_eq!(v["initial_state"][1]["length"].as_f64(), Some(0.6));
    assert_eq!(v["initial_state"][0]["speed"].as_f64(), Some(1.0));
    let _ = std::fs::remove_dir_all(&d);
}

/// Identical swimmers' summaries carry no speed or length (as before the change).
#[test]
fn identical_swimmers_record_no_species() {
    let d = common::dir("unequal", "same");
    std::fs::create_dir_all(&d).unwrap();
    let file = d.join("s.json");
    std::fs::write(
        &file,
        r#"{"swimmers": [{"centre": [0, 0], "orientation": [0, 1]}, {"centre": [3, 0], "orientation": [0, 1], "speed": 1, "length": 1}]}"#,
    )
    .unwrap();
    let out = d.join("o.csv");
    let v = common::json(&[
        "simulate",
        "--swimmers",
        file.to_str().unwrap(),
        "--t-end",
        "0.5",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(v["initial_state"][0].get("speed").is_none());
    assert!(v["initial_state"][1].get("length").is_none());
    let _ = std::fs::remove_dir_all(&d);
}
