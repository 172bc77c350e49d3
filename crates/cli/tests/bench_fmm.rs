//! `cohesion bench fmm`, the calibration of the FMM's accuracy rule: its errors come
//! from comparing the FMM with the direct sum (an independent O(N²) computation), so
//! the test checks what the rule promises — the rule's bound a · b^p lies above every
//! measured error — and that the error falls at least 8× per four degrees (θ⁴ ≈ 1/11
//! at the rule's θ = 0.55, the truncation error O(θ^{p+1})). A bad θ is refused by
//! name.

mod common;
use common::cohesion;

#[test]
fn calibration_errors_lie_below_the_rule_and_fall_with_the_degree() {
    let out = cohesion(&["bench", "fmm"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (a, b) = (
        v["rule"]["a"].as_f64().unwrap(),
        v["rule"]["b"].as_f64().unwrap(),
    );
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 10);
    let mut worst = Vec::new();
    for r in rows {
        let p = r["order"].as_u64().unwrap() as i32;
        let errs: Vec<f64> = r["relative_errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e.as_f64().unwrap())
            .collect();
        let e = errs.iter().copied().fold(0.0, f64::max);
        assert!(
            e > 0.0 && e < a * b.powi(p),
            "p = {p}: error {e} above the rule {}",
            a * b.powi(p)
        );
        worst.push(e);
    }
    for k in 2..worst.len() {
        assert!(worst[k] < worst[k - 2] / 8.0, "{worst:?}");
    }
}

#[test]
fn a_bad_theta_is_refused() {
    let out = cohesion(&["bench", "fmm", "--theta", "1.5"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("1.5"));
}
