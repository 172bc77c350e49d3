//! `cohesion bench phase`: the model calls it counts (by a wrapper around the model)
//! agree with the integrator's own count of right-hand-side evaluations, an
//! independent counter: every classification evaluates F(q₀) once outside the
//! integrator, and every other field call is an integrator's.

mod common;
use common::cohesion;

#[test]
fn counted_model_calls_agree_with_the_integrators_evaluations() {
    let out = cohesion(&["bench", "phase", "--n", "7", "--no-symmetry"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let n = |k: &str| v[k].as_u64().unwrap();
    let calls = |k: &str| v["model_calls"][k].as_u64().unwrap();
    assert_eq!(n("classified"), 49);
    assert_eq!(
        calls("field") + calls("field_and_kinematics"),
        n("field_evaluations") + n("classified")
    );
    // Periodic orbits are on this grid: their reconstruction and heading reversals ran.
    assert!(calls("field_and_kinematics") > 0 && calls("kinematics") > 0);
    for k in [
        "field_evaluation_ns",
        "field_evaluation_chained_ns",
        "reconstruction_chained_ns",
        "kinematics_chained_ns",
    ] {
        let ns = v[k].as_f64().unwrap();
        assert!(ns > 0.0 && ns < 1e5, "{k} = {ns}");
    }
    let share = v["field_share_of_process_cpu_time"].as_f64().unwrap();
    let bound = v["field_share_of_process_cpu_time_throughput_bound"]
        .as_f64()
        .unwrap();
    assert!(bound > 0.0 && share > 0.0, "{share}, {bound}");
}

/// `cohesion bench nonplanar` costs its evaluations by the chained cost of the
/// extended field that its classifier integrates, and reports the throughput bound of
/// the reduced field; with no configuration in a plane (an even grid: no Δx = 0) the
/// two shares are in the ratio of the two costs.
#[test]
fn the_nonplanar_bench_costs_its_evaluations_by_the_extended_field() {
    let out = cohesion(&["bench", "nonplanar", "--n", "4"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f = |k: &str| v[k].as_f64().unwrap();
    assert_eq!(v["configurations"].as_u64(), Some(16));
    assert_eq!(v["planar_configurations"].as_u64(), Some(0));
    assert!(v["field_evaluations"].as_u64().unwrap() > 0);
    for k in ["reconstruction_chained_ns", "nonplanar_field_evaluation_ns"] {
        assert!(f(k) > 0.0 && f(k) < 1e5, "{k} = {}", f(k));
    }
    let shares = f("field_share_of_process_cpu_time")
        / f("field_share_of_process_cpu_time_throughput_bound");
    let costs = f("reconstruction_chained_ns") / f("nonplanar_field_evaluation_ns");
    assert!((shares / costs - 1.0).abs() < 1e-9, "{shares} vs {costs}");
    // An odd grid has its Δx = 0 column in a plane: those are counted apart (on
    // −3, 0, 3: Δy = ±3; at Δy = 0 the swimmers overlap, a class before any motion).
    let out = cohesion(&["bench", "nonplanar", "--n", "3"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["planar_configurations"].as_u64(), Some(2), "{v}");
    assert!(v["planar_field_evaluations"].as_u64().unwrap() > 0, "{v}");
}
