//! `cohesion equilibria` for unequal swimmers: the coverage is stated (the
//! refinement levels and the verdict), and a request beyond the budget of Newton
//! iterations is refused with one line and exit status 2 before any work.
//!
//! Expected values from outside the code: the 3D pair at u = 1.1 has 16 isolated
//! roots in the default box, closed under the mirror (−Δx, Δy, −Δθ) and the
//! reversor (−Δx, −Δy, Δθ) (4 roots near contact, their images; in-line and facing
//! pairs at Δy = ±1.683771565, the root of (D² − 1)² = 2D).

mod common;

#[test]
fn unequal_search_states_complete_coverage() {
    let out = common::cohesion(&[
        "equilibria",
        "--model",
        "3d",
        "--speed-ratio",
        "1.1",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let s = &v["search"];
    assert_eq!(s["roots"].as_array().unwrap().len(), 16);
    assert_eq!(s["complete"], true);
    assert_eq!(s["refinement"]["new_roots"], 0);
    assert_eq!(s["refinements"].as_array().unwrap().len(), 1);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("refinement 1: seeds 41 × 41 × 24")
            && stderr.contains("coverage: complete at the stated refinement"),
        "{stderr}"
    );
}

#[test]
fn huge_seed_grids_are_refused_with_one_line_and_status_2() {
    for args in [
        &["equilibria", "--seeds", "1000,1000,1000"][..],
        &["equilibria", "--seeds", "10000,10000,10000", "--no-refine"][..],
        &["equilibria", "--seeds", "201,201,100"][..],
    ] {
        let out = common::cohesion(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(stderr.trim().lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains("Newton iterations"), "{stderr}");
    }
    let out = common::cohesion(&["equilibria", "--max-refinements", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--max-refinements"));
}
