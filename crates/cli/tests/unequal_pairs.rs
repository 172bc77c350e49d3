//! Unequal swimmers through `classify`, `phase`, `simulate` and `orbit`: ratios of 1 give the bytes of the
//! runs without the flags; other ratios are recorded in the sidecar and the `--json`
//! summary, and a resume with other ratios is refused.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cohesion-unequal-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(args)
        .output()
        .unwrap()
}

fn phase(extra: &[&str], out: &Path) -> Output {
    let mut args = vec!["phase", "--dx=-2:2:9", "--dy=-2:2:9", "--json"];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", out.to_str().unwrap()]);
    run(&args)
}

fn ok(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap()
}

#[test]
fn ratios_of_one_are_the_identical_swimmers_byte_for_byte() {
    let (a, b) = (tmp("plain.csv"), tmp("ones.csv"));
    ok(&phase(&[], &a));
    ok(&phase(&["--speed-ratio", "1", "--length-ratio", "1"], &b));
    assert_eq!(read(&a), read(&b));
    let side = |p: &Path| String::from_utf8(read(&p.with_extension("csv.json"))).unwrap();
    assert_eq!(side(&a), side(&b));
    assert!(!side(&a).contains("speed_ratio"));
    let c = run(&["classify", "--dx", "1", "--dy", "1", "--json"]);
    let d = run(&[
        "classify",
        "--dx",
        "1",
        "--dy",
        "1",
        "--json",
        "--speed-ratio",
        "1",
    ]);
    assert_eq!(c.stdout, d.stdout);
    assert!(!String::from_utf8_lossy(&c.stdout).contains("pair"));
}

#[test]
fn unequal_ratios_are_recorded_and_a_resume_with_others_is_refused() {
    let out = tmp("u11.csv");
    let s = ok(&phase(&["--speed-ratio", "1.1"], &out));
    assert_eq!(s["pair"]["speed_ratio"], 1.1);
    assert_eq!(s["pair"]["length_ratio"], 1.0);
    let side: serde_json::Value =
        serde_json::from_slice(&read(&out.with_extension("csv.json"))).unwrap();
    assert_eq!(side["spec"]["options"]["pair"]["speed_ratio"], 1.1);
    // The swimmers differ: the Fig. 8c braid of identical swimmers is lost (the
    // faster swimmer 2 runs into swimmer 1, `unequal_classifier.rs`).
    let c = ok(&run(&[
        "classify",
        "--dx",
        "1",
        "--dy",
        "1",
        "--json",
        "--speed-ratio",
        "1.1",
    ]));
    assert_eq!(c["class"], "collision");
    assert_eq!(c["pair"]["speed_ratio"], 1.1);
    // An interrupted run resumes with its own ratios only.
    let part = tmp("part.csv");
    let stopped = phase(&["--speed-ratio", "1.1", "--stop-after", "10"], &part);
    assert!(!stopped.status.success());
    for other in [&["--speed-ratio", "1.2"][..], &[]] {
        let again = phase(&[other, &["--resume"]].concat(), &part);
        assert_eq!(again.status.code(), Some(2));
        let err = String::from_utf8_lossy(&again.stderr);
        assert!(err.contains("different sweep"), "{err}");
    }
    ok(&phase(&["--speed-ratio", "1.1", "--resume"], &part));
    assert_eq!(read(&part), read(&out));
}

#[test]
fn orbit_refines_an_isolated_cycle_and_simulate_draws_it() {
    // A saddle cycle of the 2D pair at u = 0.5, λ = 1.49 (docs/unequal.md), from a
    // rounded guess; the plotted run of `--plot` is the lab-frame pair with the
    // ratios (simulate's path), which must return to the cycle's reduced state.
    let svg = tmp("cycle.svg");
    let args = [
        "orbit",
        "--model",
        "2d",
        "--speed-ratio",
        "0.5",
        "--length-ratio",
        "1.49",
        "--dx",
        "0.9465",
        "--dy",
        "0.8129",
        "--dtheta=-1.4331",
        "--period",
        "1.3",
        "--json",
        "--plot",
        svg.to_str().unwrap(),
        "--periods",
        "1",
    ];
    let c = ok(&run(&args));
    assert_eq!(c["stability"], "saddle");
    let period = c["period"].as_f64().unwrap();
    // Regression value: the period of a separate shooting at rtol 1e-13 (the search
    // of docs/unequal.md); the return of the `simulate` run below is the independent
    // check, and crates/studies/tests/unequal_cycles.rs adds Liouville's formula.
    assert!((period - 1.307167224609).abs() < 1e-8, "{period}");
    assert!(std::fs::metadata(&svg).unwrap().len() > 1000);
    let q: Vec<f64> = (0..3).map(|i| c["state"][i].as_f64().unwrap()).collect();
    let t = format!("{period}");
    let (dx, dy, dth) = (
        format!("{}", q[0]),
        format!("{}", q[1]),
        format!("{}", q[2]),
    );
    let sim = [
        "simulate",
        "--model",
        "2d",
        "--speed-ratio",
        "0.5",
        "--length-ratio",
        "1.49",
        "--dx",
        &dx,
        "--dy",
        &dy,
        "--dtheta",
        &dth,
        "--t-end",
        &t,
        "--rtol",
        "1e-12",
        "--atol",
        "1e-14",
        "--json",
    ];
    let s = ok(&run(&sim));
    assert_eq!(s["outcome"], "end_time", "{s}");
    let end = &s["final_reduced"];
    for i in 0..3 {
        let v = end[i].as_f64().unwrap_or(f64::NAN);
        assert!((v - q[i]).abs() < 1e-7, "reduced end {end} vs {q:?}");
    }
    // Families are for identical swimmers; the refusal names the flag.
    let f = run(&["orbit-family", "--from", "1,1,0", "--speed-ratio", "1.1"]);
    assert_eq!(f.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&f.stderr).contains("--speed-ratio 1.1"));
}
