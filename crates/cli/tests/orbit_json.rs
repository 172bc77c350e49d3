//! The JSON documents of `cohesion orbit` and `cohesion orbit-family` against the
//! data conventions (`docs/data.md`): angles in radians (a `_deg` field is the same
//! angle times 180/π), `paper_parameters` an object, multipliers `[re, im]`.

mod common;

use common::json;
use serde_json::Value;

fn is_complex_list(v: &Value) -> bool {
    v.as_array().is_some_and(|a| {
        !a.is_empty()
            && a.iter().all(|z| {
                z.as_array()
                    .is_some_and(|z| z.len() == 2 && z.iter().all(|x| x.is_f64()))
            })
    })
}

#[test]
fn nonplanar_orbit_of_fig15b_has_its_screw_angle_in_radians() {
    let v = json(&[
        "orbit",
        "--dx",
        "1.5",
        "--dy",
        "1",
        "--dz",
        "0",
        "--dalpha=-15",
        "--dbeta=-15",
        "--json",
    ]);
    let rad = v["screw_angle"].as_f64().unwrap();
    let deg = v["screw_angle_deg"].as_f64().unwrap();
    // A rotation angle in [0, π] radians, and the degrees field the same angle.
    assert!(rad > 0.0 && rad <= std::f64::consts::PI, "{rad}");
    assert!(
        (deg - rad * 180.0 / std::f64::consts::PI).abs() < 1e-12 * deg.abs().max(1.0),
        "{deg} vs {rad}"
    );
    // One field per quantity: no nested screw object repeating the angle.
    assert!(v.get("screw").is_none(), "{v}");
    let p = &v["paper_parameters"];
    assert!(p.is_object(), "paper_parameters must be an object: {p}");
    for (k, want) in [
        ("dx", 1.5),
        ("dy", 1.0),
        ("dz", 0.0),
        ("dalpha_deg", -15.0),
        ("dbeta_deg", -15.0),
    ] {
        assert_eq!(p[k].as_f64(), Some(want), "{k}: {p}");
    }
    assert_eq!(v["guess_class"], "relative-periodic");
    assert!(is_complex_list(&v["multipliers"]), "{}", v["multipliers"]);
    assert!(v["pitch"].as_f64().unwrap().is_finite());
    assert_eq!(v["axis"].as_array().unwrap().len(), 3);
}

#[test]
fn planar_orbit_json_has_its_class_multipliers_and_tilt() {
    let v = json(&["orbit", "--dx", "1", "--dy", "1", "--transverse", "--json"]);
    assert_eq!(v["kind"], "braid");
    assert_eq!(v["symmetry"], "R");
    assert_eq!(v["stability"], "neutral (family)");
    assert!(is_complex_list(&v["multipliers"]));
    assert_eq!(v["state"].as_array().unwrap().len(), 3);
    assert_eq!(v["transverse"]["verdict"], "neutral");
    assert!(is_complex_list(&v["transverse"]["odd_multipliers"]));
}

#[test]
fn orbit_family_json_lists_members_with_multipliers_and_a_summary() {
    let v = json(&[
        "orbit-family",
        "--from",
        "1,1,0",
        "--points",
        "12",
        "--json",
    ]);
    let members = v["members"].as_array().unwrap();
    assert!(members.len() >= 8, "{}", members.len());
    for m in members {
        assert!(m["period"].as_f64().unwrap() > 0.0);
        assert!(m["kind"].is_string());
        assert_eq!(m["state"].as_array().unwrap().len(), 3);
        assert!(is_complex_list(&m["multipliers"]), "{m}");
    }
    let s = &v["summary"];
    assert_eq!(s["members"].as_u64(), Some(members.len() as u64));
    assert_eq!(s["symmetry"], "R");
    let range = s["period_range"].as_array().unwrap();
    assert!(range[0].as_f64().unwrap() <= range[1].as_f64().unwrap());
    assert_eq!(v["base"]["kind"], "braid");
    assert_eq!(v["model"], "3d");
}
