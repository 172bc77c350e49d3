//! `cohesion continue`: the in-line equilibrium of two 2D swimmers continued in the
//! speed ratio. With equal lengths its separation is D = √2 whatever u (the hand
//! derivation in crates/studies/tests/persistence.rs), and the branch crosses the
//! identical swimmers' in-line family at u = 1: the CSV has the columns of the issue,
//! a flat branch, and a `branch_point` row at u = 1. Bad input is refused with exit 2.

mod common;
use common::{cohesion, dir};

#[test]
fn the_in_line_branch_is_written_with_its_branch_point() {
    let d = dir("continue", "inline");
    std::fs::create_dir_all(&d).unwrap();
    let (csv, svg) = (d.join("branch.csv"), d.join("branch.svg"));
    let out = cohesion(&[
        "continue",
        "--model",
        "2d",
        "--parameter",
        "speed-ratio",
        "--from",
        "0,1.42,0",
        "--at",
        "1.1",
        "--to",
        "0.9",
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
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("parameter,dx,dy,dtheta,stability,unstable,special")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.len() > 5);
    for r in &rows {
        let dy: f64 = r[2].parse().unwrap();
        assert!((dy - 2f64.sqrt()).abs() < 1e-9, "{r:?}");
        assert!(r[4] == "stable" || r[4] == "unstable");
    }
    let bp: Vec<_> = rows.iter().filter(|r| r[6] == "branch_point").collect();
    assert_eq!(bp.len(), 1, "{rows:?}");
    assert!((bp[0][0].parse::<f64>().unwrap() - 1.0).abs() < 1e-8);
    let plot = std::fs::read_to_string(&svg).unwrap();
    // The legend names the point in words, its parameter to 7 significant digits.
    assert!(plot.contains("BP1: branch point at u = 1</text>"));
}

#[test]
fn bad_continuations_are_refused_by_name() {
    for (args, needle) in [
        (
            &[
                "--parameter",
                "speed",
                "--from",
                "0,1.4,0",
                "--at",
                "1.1",
                "--to",
                "0.9",
            ][..],
            "--parameter",
        ),
        (
            &[
                "--parameter",
                "speed-ratio",
                "--from",
                "0,1.4",
                "--at",
                "1.1",
                "--to",
                "0.9",
            ],
            "--from",
        ),
        (
            &[
                "--parameter",
                "speed-ratio",
                "--from",
                "0,x,0",
                "--at",
                "1.1",
                "--to",
                "0.9",
            ],
            "dy",
        ),
        (
            &[
                "--parameter",
                "speed-ratio",
                "--from",
                "0,1.4,0",
                "--at",
                "0",
                "--to",
                "0.9",
            ],
            "--at",
        ),
        (
            &[
                "--parameter",
                "speed-ratio",
                "--from",
                "0,1.4,0",
                "--at",
                "1.1",
                "--to",
                "1.1",
            ],
            "--to",
        ),
        (
            &[
                "--parameter",
                "length-ratio",
                "--length-ratio",
                "2",
                "--from",
                "0,1.4,0",
                "--at",
                "1.1",
                "--to",
                "0.9",
            ],
            "--length-ratio",
        ),
        (
            &[
                "--parameter",
                "speed-ratio",
                "--model",
                "ring",
                "--from",
                "0,1.4,0",
                "--at",
                "1.1",
                "--to",
                "0.9",
            ],
            "ring",
        ),
    ] {
        let out = cohesion(&[&["continue"][..], args].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(needle) && err.lines().count() == 1,
            "{args:?}: {err}"
        );
    }
}
