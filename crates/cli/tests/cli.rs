//! End-to-end tests of the `cohesion` binary: outputs, physics through the CLI, and
//! bad input (one-line error, exit code 2, no panic).
//!
//! Expected values come from the paper's closed forms (co-linear speed
//! v = 1 + 2|Δy|/(Δy² − 1)², Mabrouk & Floryan §III.B), from an independent
//! integrator (RK4 against DOP853) and from the input itself.

mod common;

use std::path::PathBuf;

use common::{cohesion, json};
use serde_json::Value;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cohesion-cli-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn inline_pair_moves_at_the_papers_speed() {
    // Δy = 2: v = 1 + 2·2/(4 − 1)² = 1 + 4/9.
    let v = json(&[
        "simulate", "--dx", "0", "--dy", "2", "--dtheta", "0", "--t-end", "10", "--json",
    ]);
    assert_eq!(v["outcome"], "end_time");
    assert_eq!(v["t_end"], 10.0);
    let speed = 1.0 + 4.0 / 9.0;
    for s in 0..2 {
        let y = v["final_state"][s]["centre"][1].as_f64().unwrap();
        let y0 = if s == 0 { 0.0 } else { 2.0 };
        assert!((y - y0 - 10.0 * speed).abs() < 1e-8, "swimmer {s}: y = {y}");
    }
    assert!(v["events"].as_array().unwrap().is_empty());
}

#[test]
fn collision_is_reported_as_an_event() {
    // Paper Fig. 8a: (0.5, 0, 0) collides (the rears suck each other in).
    let v = json(&["simulate", "--dx", "0.5", "--dy", "0", "--json"]);
    assert_eq!(v["outcome"], "collision");
    let e = &v["events"][0];
    assert_eq!(e["kind"], "collision");
    let t = e["t"].as_f64().unwrap();
    assert!(t > 0.0 && t < 1.0);
    assert_eq!(v["t_end"].as_f64().unwrap(), t);
    assert!(
        (e["distance"].as_f64().unwrap() - 0.05).abs() < 1e-9,
        "contact at the charge distance"
    );
}

#[test]
fn rk4_agrees_with_dop853_on_a_braid() {
    let args = [
        "simulate", "--dx", "1", "--dy", "1", "--dtheta", "0", "--t-end", "10", "--json",
    ];
    let a = json(&args);
    let mut rk = args.to_vec();
    rk.extend(["--integrator", "rk4", "--dt", "0.002"]);
    let b = json(&rk);
    assert_eq!(b["integrator"], "rk4");
    for k in 0..3 {
        let (x, y) = (
            a["final_reduced"][k].as_f64().unwrap(),
            b["final_reduced"][k].as_f64().unwrap(),
        );
        assert!((x - y).abs() < 1e-8, "component {k}: {x} vs {y}");
    }
}

#[test]
fn writes_csv_and_svg() {
    let (csv, svg) = (tmp("braid.csv"), tmp("braid.svg"));
    let out = cohesion(&[
        "simulate",
        "--dx",
        "1",
        "--dy",
        "1",
        "--dtheta",
        "pi/12",
        "--t-end",
        "2",
        "--output-dt",
        "0.5",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "t,x1,y1,nx1,ny1,x2,y2,nx2,ny2,dx,dy,dtheta");
    assert_eq!(lines.len(), 1 + 5, "t = 0, 0.5, 1, 1.5, 2");
    let first: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(&first[9..], &[1.0, 1.0, std::f64::consts::PI / 12.0]);
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(svg_text.contains("<svg") && svg_text.contains("swimmer 1"));
}

#[test]
fn nonplanar_pair_runs_in_three_dimensions() {
    let v = json(&[
        "simulate", "--dx", "1.5", "--dy", "1", "--dz", "0", "--dalpha", "-15", "--dbeta", "-15",
        "--t-end", "5", "--json",
    ]);
    assert_eq!(v["dimension"], 3);
    // n₂ = R_z(−15°) R_y(−15°) e_x = (cos α cos β, sin α cos β, −sin β).
    let (a, b) = (-15f64.to_radians(), -15f64.to_radians());
    let n2 = &v["initial_state"][1]["orientation"];
    for (k, e) in [a.cos() * b.cos(), a.sin() * b.cos(), -b.sin()]
        .iter()
        .enumerate()
    {
        assert!((n2[k].as_f64().unwrap() - e).abs() < 1e-15);
    }
}

#[test]
fn swimmer_files_in_toml_and_json() {
    let toml = tmp("three.toml");
    std::fs::write(
        &toml,
        "model = \"2d\"\n[[swimmer]]\ncentre = [0, 0]\norientation = [0, 2]\n\
         [[swimmer]]\ncentre = [3, 0]\norientation = [0, 1]\n\
         [[swimmer]]\ncentre = [0, 4]\norientation = [1, 1]\n",
    )
    .unwrap();
    let v = json(&[
        "simulate",
        "--swimmers",
        toml.to_str().unwrap(),
        "--t-end",
        "1",
        "--json",
    ]);
    assert_eq!(v["model"], "2d");
    assert_eq!(v["swimmers"], 3);
    // Orientations are normalised on reading.
    assert_eq!(v["initial_state"][0]["orientation"][1], 1.0);
    let js = tmp("two.json");
    std::fs::write(
        &js,
        r#"{"swimmers": [{"centre": [0,0,0], "orientation": [0,1,0]}, {"centre": [0,3,1], "orientation": [0,1,0]}]}"#,
    )
    .unwrap();
    let v = json(&[
        "simulate",
        "--swimmers",
        js.to_str().unwrap(),
        "--t-end",
        "1",
        "--json",
    ]);
    assert_eq!(v["model"], "3d");
    assert_eq!(v["dimension"], 3);
}

/// Runs a command that must fail with one line on stderr naming `needle`.
fn rejects(args: &[&str], needle: &str) {
    let out = cohesion(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected {needle:?} in {err:?}"
    );
    // Our own errors are one line; clap's parse errors name the value on their first line
    // and add a hint to try --help.
    if !err.contains("For more information") {
        assert_eq!(err.trim_end().lines().count(), 1, "one-line error: {err:?}");
    }
}

#[test]
fn bad_input_gets_a_clear_error_and_exit_code_2() {
    rejects(
        &["simulate", "--dx", "nan", "--dy", "1"],
        "dx must be finite",
    );
    rejects(
        &["simulate", "--dx", "1", "--dy", "inf"],
        "dy must be finite",
    );
    rejects(&["simulate", "--dx", "0.005", "--dy", "0"], "overlap");
    rejects(
        &["simulate", "--dx", "0", "--dy", "1", "--dtheta", "0"],
        "overlap",
    );
    rejects(
        &["simulate", "--dx", "1", "--dy", "1", "--t-end", "-5"],
        "--t-end must be positive",
    );
    rejects(
        &[
            "simulate",
            "--dx",
            "1",
            "--dy",
            "1",
            "--integrator",
            "rk4",
            "--dt",
            "0",
        ],
        "--dt must be positive",
    );
    rejects(
        &["simulate", "--dx", "1", "--dy", "1", "--rtol", "-1"],
        "--rtol",
    );
    rejects(
        &["simulate", "--dx", "1", "--dy", "1", "--dtheta", "pie"],
        "invalid angle",
    );
    rejects(
        &[
            "simulate", "--model", "2d", "--dx", "1", "--dy", "1", "--dalpha", "10",
        ],
        "2d model is planar",
    );
    rejects(
        &["simulate", "--model", "4d", "--dx", "1", "--dy", "1"],
        "4d",
    );
    rejects(&["simulate"], "give the configuration");
    rejects(
        &[
            "simulate",
            "--dx",
            "1",
            "--dy",
            "1",
            "--charge-contact",
            "0",
        ],
        "charge contact distance",
    );
    rejects(
        &["simulate", "--swimmers", "/nonexistent/s.toml"],
        "cannot read swimmer file",
    );

    let bad = tmp("bad.toml");
    std::fs::write(&bad, "[[swimmer]]\ncentre = [0, 0]\norientation = [0, 0]\n[[swimmer]]\ncentre = [3, 0]\norientation = [0, 1]\n").unwrap();
    rejects(
        &["simulate", "--swimmers", bad.to_str().unwrap()],
        "orientation of swimmer 1 has zero length",
    );
    std::fs::write(&bad, "[[swimmer]]\ncentre = [0, 0\n").unwrap();
    rejects(
        &["simulate", "--swimmers", bad.to_str().unwrap()],
        "malformed swimmer file",
    );
    std::fs::write(&bad, "[[swimmer]]\ncentre = [0, 0]\norientation = [0, 1]\n[[swimmer]]\ncentre = [3, 0, 1]\norientation = [0, 1, 0]\n").unwrap();
    rejects(
        &["simulate", "--swimmers", bad.to_str().unwrap()],
        "same number",
    );
    std::fs::write(&bad, "[[swimmer]]\ncentre = [0, 0]\norientation = [0, 1]\ncolour = 3\n[[swimmer]]\ncentre = [3, 0]\norientation = [0, 1]\n").unwrap();
    rejects(
        &["simulate", "--swimmers", bad.to_str().unwrap()],
        "unknown field",
    );
    std::fs::write(&bad, "[[swimmer]]\ncentre = [0, 0, 1]\norientation = [0, 1, 0]\n[[swimmer]]\ncentre = [3, 0, 0]\norientation = [0, 1, 0]\n").unwrap();
    rejects(
        &[
            "simulate",
            "--model",
            "2d",
            "--swimmers",
            bad.to_str().unwrap(),
        ],
        "non-zero z component",
    );
    let js = tmp("bad.json");
    std::fs::write(&js, "{\"swimmers\": [}").unwrap();
    rejects(
        &["simulate", "--swimmers", js.to_str().unwrap()],
        "malformed swimmer file",
    );
}

#[test]
fn demo_writes_plots_and_data() {
    let dir = tmp("demo");
    let out = cohesion(&["demo", "--out", dir.to_str().unwrap(), "--quick", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // `--json`: one document on stdout, the same notes as summary.json, following
    // docs/data.md.
    let printed: Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut found = Vec::new();
    common::violations("$", &printed, &mut found);
    assert!(found.is_empty(), "{found:#?}");
    for case in [
        "fig8a", "fig8c", "fig10a", "fig15b", "fig9", "fig14", "fig4",
    ] {
        // The demo's data are gzipped (crates/cli/tests/demo_files.rs).
        assert!(
            dir.join(format!("{case}.csv.gz")).is_file(),
            "{case}.csv.gz"
        );
        assert!(dir.join(format!("{case}.svg")).is_file(), "{case}.svg");
    }
    for f in [
        "orbit_fig15b.json",
        "boundary_ring.svg",
        "family_3d-transverse.svg",
        "index.md",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let figs = s["figures"].as_array().unwrap();
    assert_eq!(figs.len(), 24);
    assert_eq!(printed["figures"], s["figures"]);
    let note = |id: &str| figs.iter().find(|f| f["id"] == id).unwrap().clone();
    // The classifier decides agreement with the captions: Fig. 8a is a collision as the
    // paper says; Fig. 10b collides where the paper shows a complex orbit, and Fig. 15a
    // is planar (bounded) where the paper says it diverges (docs/model.md).
    assert_eq!(note("8a")["agrees"], true);
    assert_eq!(note("8c")["agrees"], true);
    assert_eq!(note("10b")["agrees"], false);
    assert_eq!(note("15a")["agrees"], false);
    assert_eq!(note("15b")["agrees"], true);
}

#[test]
fn figure_and_report_commands() {
    let dir = tmp("figure");
    let o = cohesion(&["figure", "7", "--out", dir.to_str().unwrap(), "--quick"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(dir.join("fig7.svg").is_file() && dir.join("fig7.csv").is_file());
    let idx: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    assert_eq!(idx["figures"][0]["id"], "7");
    rejects(
        &["figure", "99", "--out", dir.to_str().unwrap()],
        "unknown figure",
    );
    let md = dir.join("report.md");
    let o = cohesion(&[
        "report",
        "--model",
        "2d",
        "--out",
        md.to_str().unwrap(),
        "--json",
        "--quick",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // `--json` prints the report's data on stdout (docs/data.md), and writes no file.
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(!dir.join("report.md.json").exists());
    let text = std::fs::read_to_string(&md).unwrap();
    for section in [
        "Relative equilibria",
        "cohesion boundary",
        "Relative periodic orbits",
        "Heteroclinic",
        "Volume fractions",
        "Unequal swimmers",
        "isolated limit cycles",
    ] {
        assert!(text.contains(section), "{section}");
    }
    // Section 6's cycles of the 2D pair: a saddle at u = 0.5, λ = 1.49 and the
    // attracting image under the reversor T at λ = 1.50787 (crates/studies/tests/
    // unequal_cycles.rs checks them by Liouville's formula and the symmetries).
    let cycles = v["unequal"]["cycles"].as_array().unwrap();
    let kinds: Vec<&str> = cycles
        .iter()
        .map(|c| c["stability"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["saddle", "attracting"]);
    // The 2D facing equilibrium is at Δy = √2 exactly (paper, 2D model).
    let facing = v["equilibria"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["kind"] == "facing")
        .unwrap()
        .clone();
    assert!((facing["state"][1].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-12);
    // The locus tends to the paper's 1/√3 ("|Δy| ≈ |Δx|/√3", §III.C after eq. 14).
    let slope = v["locus"]["branches"][0]["end_slope"].as_f64().unwrap();
    assert!((slope - 1.0 / 3f64.sqrt()).abs() < 1e-3);
    // The report prints the computed slope beside the quoted one, labelled as quoted.
    let line = text
        .lines()
        .find(|l| l.contains("Far-field slope"))
        .expect("the far-field slope line");
    assert!(
        line.contains(&format!(
            "computed at the branches' ends {slope:.6} (branch"
        )) && line.contains("expected 0.577350 (quoted from the paper, §III.C"),
        "{line}"
    );
}

#[test]
fn equilibria_command_lists_states_and_eigenvalues() {
    let v = json(&["equilibria", "--model", "2d", "--json"]);
    // The complete search: the two facing roots, families, the refinement check.
    let search = &v["search"];
    assert_eq!(search["roots"].as_array().unwrap().len(), 2);
    assert!(search["families"].as_array().unwrap().len() >= 6);
    assert_eq!(search["refinement"]["new_roots"], 0);
    let list = v["equilibria"].as_array().unwrap();
    let facing = list.iter().find(|e| e["kind"] == "facing").unwrap();
    let s = &facing["state"];
    assert!((s[1].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-14);
    assert!((s[2].as_f64().unwrap() - std::f64::consts::PI).abs() < 1e-14);
    assert_eq!(facing["eigenvalues"].as_array().unwrap().len(), 3);
    assert_eq!(
        facing["eigenvalues"][0].as_array().unwrap().len(),
        2,
        "[re, im]"
    );
    // The in-line members are listed because they were checked: |F| = 0 there and
    // ∂F/∂q has the family's zero eigenvalue (crates/cli/tests/inline_equilibria.rs
    // checks them against finite differences).
    let inline: Vec<&Value> = list.iter().filter(|e| e["kind"] == "inline").collect();
    assert_eq!(inline.len(), 2);
    for e in inline {
        assert!(e["residual"].as_f64().unwrap() < 1e-12, "{e}");
        assert!(e["zero_eigenvalues"].as_u64().unwrap() >= 1, "{e}");
        assert_eq!(e["state"][0], 0.0);
        assert_eq!(e["state"][2], 0.0);
    }
    assert!(list.iter().any(|e| e["kind"] == "boundary_branch_point"));
}

#[test]
fn boundary_command_writes_csv_svg_and_json() {
    let (csv, svg) = (tmp("boundary.csv"), tmp("boundary.svg"));
    let v = json(&[
        "boundary",
        "--model",
        "3d",
        "--max-separation",
        "20",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["branches"].as_array().unwrap().len(), 4);
    // The computed far-field slope against the paper's: "At large separations, the
    // boundary is given by |Δy| ≈ ½|Δx|" (Mabrouk & Floryan §III.B, after eq. 13).
    // Eq. 13's correction is O(Δy⁻²), ≈ 0.075/Δy²: 1.9e-4 above ½ at |Δy| = 20, so a
    // 5e-4 band fails for any other asymptote (1/√3 in 2D, say). `paper_slope` is the
    // quoted value the code carries (not computed), not compared with itself.
    for br in v["branches"].as_array().unwrap() {
        let slope = br["end_slope"].as_f64().unwrap();
        assert!(
            (slope - 0.5).abs() < 5e-4,
            "branch {}: computed slope {slope}",
            br["name"]
        );
        assert!(br["end_separation"].as_f64().unwrap() > 20.0);
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "branch,dx,dy,dtheta,arclength,eig1_re,eig1_im,eig2_re,eig2_im,eig3_re,eig3_im,stability"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    for q in ["I", "II", "III", "IV"] {
        assert!(rows.iter().any(|r| r[0] == q));
    }
    // The paper's eq. (13) holds at every row.
    for r in &rows {
        let (dx, dy): (f64, f64) = (r[1].parse().unwrap(), r[2].parse().unwrap());
        let p = |a: f64| (dx * dx + a * a).powf(1.5);
        let res = 2.0 * dx / p(dy) - dx / p(dy - 1.0) - dx / p(dy + 1.0);
        assert!(res.abs() < 1e-10, "{r:?}");
    }
    assert!(std::fs::read_to_string(&svg).unwrap().contains("branch I"));
}

#[test]
fn speed_command_reproduces_the_inline_formula() {
    let csv = tmp("speed.csv");
    let out = cohesion(&[
        "speed",
        "--model",
        "3d",
        "--points",
        "20",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let text = std::fs::read_to_string(&csv).unwrap();
    for l in text.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        let (dy, speed) = (v[0], v[1]);
        let formula = 1.0 + 2.0 * dy / (dy * dy - 1.0).powi(2);
        assert!(
            (speed - formula).abs() < 1e-12 * formula,
            "Δy = {dy}: {speed} vs {formula}"
        );
    }
}

#[test]
fn analysis_commands_reject_bad_options() {
    rejects(&["boundary", "--max-separation", "nan"], "--max-separation");
    rejects(&["boundary", "--max-separation", "0.5"], "--max-separation");
    rejects(&["speed", "--min-separation", "0.9"], "--min-separation");
    rejects(&["speed", "--points", "1"], "--points");
    rejects(&["equilibria", "--model", "5d"], "5d");
}

#[test]
fn orbit_commands_report_and_plot() {
    let svg = tmp("orbit.svg");
    let v = json(&[
        "orbit",
        "--dx",
        "1",
        "--dy",
        "1",
        "--dtheta",
        "0",
        "--json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    for key in [
        "kind",
        "state",
        "period",
        "residual",
        "multipliers",
        "drift",
        "newton_iterations",
    ] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    assert_eq!(v["kind"], "braid");
    assert_eq!(v["multipliers"].as_array().unwrap().len(), 3);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let (csv, fsvg) = (tmp("family.csv"), tmp("family.svg"));
    let out = cohesion(&[
        "orbit-family",
        "--from",
        "1,1,0",
        "--points",
        "20",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        fsvg.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("member,u,dx,dy,dtheta,period,kind,m1_re,m1_im,m2_re,m2_im,m3_re,m3_im,stability,special\n") && text.lines().count() > 10);
    rejects(&["orbit", "--dx", "5", "--dy", "0.5"], "no periodic orbit");
    rejects(&["orbit-family", "--from", "1,1"], "three values");
}

#[test]
fn heteroclinic_and_state_space_commands() {
    let v = json(&["heteroclinic", "--model", "3d", "--dy", "1", "--json"]);
    let c = v["branches"]
        .as_array()
        .unwrap()
        .iter()
        .find(|b| b["outcome"] == "connection")
        .unwrap();
    for key in ["from", "to", "unstable_eigenvalue", "residual", "path"] {
        assert!(!c[key].is_null(), "missing {key}");
    }
    let svg = tmp("state.svg");
    let out = cohesion(&[
        "state-space",
        "--model",
        "3d",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        std::fs::read_to_string(&svg)
            .unwrap()
            .contains("heteroclinic connection")
    );
    rejects(&["heteroclinic", "--dy", "0.2"], "branch point");
    rejects(&["heteroclinic", "--dy", "nan"], "--dy");
}

#[test]
fn ring_model_through_the_cli() {
    let v = json(&[
        "classify", "--model", "ring", "--dx", "2", "--dy", "0.3", "--json",
    ]);
    assert_eq!(v["class"], "oscillatory");
    assert_eq!(v["mutual_crossings"], 0);
    let v = json(&[
        "simulate", "--model", "ring", "--dx", "2", "--dy", "0.3", "--t-end", "5", "--json",
    ]);
    assert_eq!(v["model"], "ring");
    assert_eq!(v["dimension"], 3);
    rejects(
        &["simulate", "--model", "ring", "--dx", "0.5", "--dy", "0"],
        "rings overlap",
    );
    let v = json(&[
        "boundary",
        "--model",
        "ring",
        "--max-separation",
        "3",
        "--json",
    ]);
    assert_eq!(v["branches"].as_array().unwrap().len(), 4);
    assert_eq!(v["branches"][0]["start_kind"], "axis_crossing");
    let v = json(&["heteroclinic", "--model", "ring", "--dy", "2", "--json"]);
    assert_eq!(v["curve"], "in-line");
    // The boundary equilibria of rings are centres: no unstable manifold to follow.
    rejects(
        &[
            "heteroclinic",
            "--model",
            "ring",
            "--dy",
            "2",
            "--curve",
            "boundary",
        ],
        "is a centre",
    );
    let v = json(&["equilibria", "--model", "ring", "--json"]);
    // Rings are not searched: the list of the symmetric sets only.
    assert!(v["search"].is_null());
    // The antiparallel ring pair near (±0.1658, ±0.0803, π) is an isolated equilibrium.
    assert!(
        v["equilibria"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["isolated"] == true && e["overlapping"] == false)
    );
    let v = json(&[
        "orbit", "--model", "ring", "--dx", "2", "--dy", "0.3", "--json",
    ]);
    assert_eq!(v["kind"], "oscillatory");
}

#[test]
fn streamlines_for_swimmer_and_ring() {
    for (model, plane) in [
        ("3d", "side"),
        ("3d", "z=0.5"),
        ("2d", "side"),
        ("ring", "side"),
        ("ring", "z=0.2"),
    ] {
        let svg = tmp(&format!("stream-{model}-{plane}.svg"));
        let out = cohesion(&[
            "streamlines",
            "--model",
            model,
            "--plane",
            plane,
            "--seeds",
            "6",
            "--plot",
            svg.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{model} {plane}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            std::fs::read_to_string(&svg).unwrap().contains("<polyline")
                || std::fs::read_to_string(&svg).unwrap().contains("<path")
        );
    }
    rejects(
        &[
            "streamlines",
            "--plane",
            "sideways",
            "--plot",
            tmp("x.svg").to_str().unwrap(),
        ],
        "invalid plane",
    );
    rejects(
        &[
            "streamlines",
            "--model",
            "2d",
            "--plane",
            "z=0.5",
            "--plot",
            tmp("x.svg").to_str().unwrap(),
        ],
        "2d model",
    );
}

#[test]
fn nonplanar_commands() {
    let v = json(&[
        "classify",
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
    assert_eq!(v["class"], "relative-periodic");
    assert_eq!(v["planar"], false);
    let v = json(&[
        "orbit",
        "--dx",
        "1.5",
        "--dy",
        "1",
        "--dalpha=-15",
        "--dbeta=-15",
        "--json",
    ]);
    assert!(v["screw_angle"].as_f64().unwrap() > 0.0);
    assert!(v["pitch"].as_f64().unwrap().is_finite());
    let v = json(&["orbit", "--dx", "1", "--dy", "1", "--transverse", "--json"]);
    assert_eq!(v["transverse"]["verdict"], "neutral");
    let out = tmp("np_slice.csv");
    let plot = tmp("np_slice.svg");
    let o = cohesion(&[
        "phase",
        "--nonplanar",
        "--dx",
        "1.5",
        "--dy",
        "1",
        "--dalpha=-30:30:5",
        "--dbeta=-30:30:5",
        "--out",
        out.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.starts_with("index,dx,dy,dz,dalpha_deg,dbeta_deg,class"));
    assert_eq!(text.lines().count(), 26);
    assert!(std::fs::read_to_string(&plot).unwrap().contains("<svg"));
    // The slice is symmetric under z → −z (Δβ → −Δβ): the class of (α, β) and (α, −β)
    // agree.
    let rows: Vec<Vec<String>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    for r in &rows {
        let twin = rows
            .iter()
            .find(|s| s[4] == r[4] && s[5].parse::<f64>().unwrap() == -r[5].parse::<f64>().unwrap())
            .unwrap();
        assert_eq!(twin[6], r[6], "{r:?} vs {twin:?}");
    }
    rejects(
        &[
            "phase",
            "--nonplanar",
            "--dx=0:1:3",
            "--dy=0:1:3",
            "--dalpha=0:1:3",
            "--out",
            out.to_str().unwrap(),
        ],
        "exactly two",
    );
    rejects(
        &[
            "classify", "--model", "2d", "--dx", "1", "--dy", "1", "--dalpha", "10",
        ],
        "need --model 3d",
    );
    rejects(
        &[
            "orbit",
            "--model",
            "2d",
            "--dx",
            "1",
            "--dy",
            "1",
            "--transverse",
        ],
        "--transverse needs --model 3d",
    );
}

/// `cohesion args` must fail before any work: exit 2, one line on stderr with every
/// needle, and the file `file` (the output it was asked for) not created.
fn refused_without_output(args: &[&str], needles: &[&str], file: &std::path::Path) {
    let out = cohesion(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: expected {n:?} in {err}");
    }
    assert!(!file.exists(), "{args:?} wrote {}", file.display());
}

/// Outputs whose size follows from the flags are estimated before any work: 10⁹
/// plotted periods (200 samples each), samples every 10⁻⁹ to t = 100 (10¹¹), 10¹⁰
/// streamline seeds and 10⁸ speed samples are refused naming the flag; 10⁶ samples
/// of a few bytes fit in no 1 MiB budget.
#[test]
fn oversized_outputs_are_refused_before_any_work() {
    let svg = tmp("limits-orbit.svg");
    let _ = std::fs::remove_file(&svg);
    let p = svg.to_str().unwrap();
    refused_without_output(
        &[
            "orbit",
            "--dx",
            "1",
            "--dy",
            "1",
            "--periods",
            "1e9",
            "--plot",
            p,
        ],
        &["--periods = 1000000000", "of memory"],
        &svg,
    );
    let csv = tmp("limits-sim.csv");
    let _ = std::fs::remove_file(&csv);
    let c = csv.to_str().unwrap();
    refused_without_output(
        &[
            "simulate",
            "--dx",
            "0",
            "--dy",
            "3",
            "--output-dt",
            "1e-9",
            "--out",
            c,
        ],
        &["--output-dt", "of memory"],
        &csv,
    );
    refused_without_output(
        &[
            "--max-memory",
            "1M",
            "simulate",
            "--dx",
            "0",
            "--dy",
            "3",
            "--output-dt",
            "1e-4",
            "--out",
            c,
        ],
        &["--output-dt", "of memory"],
        &csv,
    );
    refused_without_output(
        &["streamlines", "--seeds", "100000", "--plot", p],
        &["--seeds = 100000"],
        &svg,
    );
    refused_without_output(
        &["speed", "--points", "100000000", "--plot", p],
        &["--points"],
        &svg,
    );
}

/// Negative numbers reach the validation (not clap's "unexpected argument"); options
/// that exclude each other are named together; an overlapping start is an error.
#[test]
fn negative_values_conflicts_and_overlaps_are_named() {
    let none = tmp("none.svg");
    for cmd in ["heteroclinic", "state-space"] {
        refused_without_output(
            &[cmd, "--dy", "-1"],
            &["--dy must be positive", "-1"],
            &none,
        );
    }
    refused_without_output(
        &[
            "classify", "--dx", "1", "--dy", "1", "--dtheta", "0.1", "--dalpha", "3",
        ],
        &["--dtheta", "--dalpha"],
        &none,
    );
    refused_without_output(
        &["classify", "--dx", "0", "--dy", "1", "--json"],
        &["overlap at the start"],
        &none,
    );
}

/// RK4 with dt = 0.01 to t = 1000 takes exactly t_end/dt = 100000 steps: a step limit
/// of 100000 reaches t_end (it used to stop one step short), 99999 is refused up
/// front naming --max-steps and the steps needed.
#[test]
fn rk4_reaches_t_end_in_t_end_over_dt_steps() {
    let base = [
        "simulate",
        "--dx",
        "0",
        "--dy",
        "3",
        "--integrator",
        "rk4",
        "--dt",
        "0.01",
        "--t-end",
        "1000",
        "--no-divergence",
    ];
    let v = json(&[&base[..], &["--max-steps", "100000", "--json"]].concat());
    assert_eq!(v["outcome"], "end_time");
    assert_eq!(v["t_end"], 1000.0);
    assert_eq!(v["stats"]["accepted"], 100_000);
    refused_without_output(
        &[&base[..], &["--max-steps", "99999"]].concat(),
        &["--max-steps must be at least 100000"],
        &tmp("none.csv"),
    );
}

/// A contact distance of 10⁻¹², below what DOP853 resolves near the singular
/// coincidence of charges, ends a back-to-back pair's run as a collision (it used to
/// fail with a step-size underflow) at the time of the run with a resolvable contact
/// distance 10⁻³: the last 10⁻³ of separation, at a closing speed ~ s⁻², take ~10⁻⁹.
#[test]
fn a_contact_below_resolution_is_a_collision() {
    let run = |contact: &str| {
        json(&[
            "simulate",
            "--dx",
            "0",
            "--dy",
            "-1.5",
            "--dtheta",
            "pi",
            "--charge-contact",
            contact,
            "--body-contact",
            contact,
            "--json",
        ])
    };
    let (tiny, resolved) = (run("1e-12"), run("1e-3"));
    assert_eq!(tiny["outcome"], "collision");
    let t = |v: &Value| v["events"][0]["t"].as_f64().unwrap();
    assert!(
        (t(&tiny) - t(&resolved)).abs() < 1e-8,
        "{} vs {}",
        t(&tiny),
        t(&resolved)
    );
}
