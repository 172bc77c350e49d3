//! `cohesion school`: a run interrupted at a checkpoint and resumed writes the same
//! metrics as a run straight through (RK4 restarts exactly at the chunk ends); the
//! ring of swimmers keeps its N-fold symmetry under RK4 to round-off (the symmetry
//! of the physics); bad input is a one-line error.

use std::path::PathBuf;

use cohesion_analysis::{IntegrateOptions, Rk4, Sampling, integrate};
use cohesion_model::school::ring;
use cohesion_model::{FreeSwimmers, Kernel2d, pack};

mod common;
use common::cohesion;

fn dir(name: &str) -> PathBuf {
    common::dir("school", name)
}

#[test]
fn resumed_run_equals_straight_run() {
    let (a, c) = (dir("a"), dir("c"));
    let args = |out: &PathBuf| -> Vec<String> {
        [
            "school",
            "--arrangement",
            "diamond",
            "--rows",
            "2",
            "--snapshot-dt",
            "5",
            "--t-end",
            "30",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain([out.to_str().unwrap().to_string()])
        .collect()
    };
    let run = |v: Vec<String>| cohesion(&v.iter().map(String::as_str).collect::<Vec<_>>());
    let o = run(args(&a));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Interrupted after the checkpoint at t = 15 (as a kill would leave it) ...
    let mut v = args(&c);
    v.extend(["--stop-at".into(), "15".into()]);
    let o = run(v);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--resume"));
    let partial = std::fs::read_to_string(c.join("metrics.csv")).unwrap();
    assert_eq!(
        partial.lines().last().unwrap().split(',').next(),
        Some("15")
    );
    // ... and resumed: the same file as the run straight through.
    let mut v = args(&c);
    v.push("--resume".into());
    let o = run(v);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read_to_string(c.join("metrics.csv")).unwrap(),
        std::fs::read_to_string(a.join("metrics.csv")).unwrap()
    );
    // A checkpoint of a run with other options is refused.
    let mut v = args(&c);
    v.extend(["--resume".into(), "--spacing".into(), "2".into()]);
    let o = run(v);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("other options"));
}

#[test]
fn ring_keeps_its_symmetry() {
    let n = 8;
    let x0 = pack(&ring::<2>(n, 2.5).unwrap());
    let f = FreeSwimmers::<Kernel2d, 2>::new(n);
    let tr = integrate(
        &f,
        &mut Rk4::new(0.01).unwrap(),
        0.0,
        &x0,
        3.0,
        &[],
        IntegrateOptions {
            max_steps: 1_000_000,
            sampling: Sampling::Ends,
        },
    )
    .unwrap();
    let x = tr.final_state();
    // Rotating swimmer k by 2π/n gives swimmer k + 1.
    let (s, c) = (std::f64::consts::TAU / n as f64).sin_cos();
    for k in 0..n {
        let a = &x[4 * k..4 * k + 4];
        let b = &x[4 * ((k + 1) % n)..4 * ((k + 1) % n) + 4];
        let rot = [
            c * a[0] - s * a[1],
            s * a[0] + c * a[1],
            c * a[2] - s * a[3],
            s * a[2] + c * a[3],
        ];
        for i in 0..4 {
            assert!(
                (rot[i] - b[i]).abs() < 1e-12,
                "swimmer {k}: {rot:?} vs {b:?}"
            );
        }
    }
}

#[test]
fn bad_school_input() {
    let d = dir("bad");
    for (args, needle) in [
        (
            vec!["school", "--arrangement", "blob"],
            "unknown arrangement",
        ),
        (
            vec!["school", "--model", "2d", "--arrangement", "octahedron"],
            "three-dimensional",
        ),
        (vec!["school", "--t-end=-1"], "--t-end must be positive"),
        (
            vec!["school", "--summation", "fmm", "--accuracy", "2"],
            "--accuracy must lie in (0, 1)",
        ),
        (
            vec!["school", "--model", "2d", "--summation", "fmm"],
            "is for the 3d model",
        ),
        (
            vec![
                "school",
                "--arrangement",
                "triangle",
                "--spacing",
                "0.5",
                "--rows",
                "3",
            ],
            "overlap",
        ),
    ] {
        let mut v = args.clone();
        v.extend(["--out", d.to_str().unwrap()]);
        let o = cohesion(&v);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{v:?}: {err}");
        assert!(err.contains(needle), "{v:?}: {err}");
    }
}

#[test]
fn remove_policy_continues_without_the_pair() {
    let d = dir("remove");
    let o = cohesion(&[
        "school",
        "--arrangement",
        "triangle",
        "--rows",
        "6",
        "--spacing",
        "2",
        "--t-end",
        "20",
        "--on-collision",
        "remove",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let col = std::fs::read_to_string(d.join("collisions.csv")).unwrap();
    let removed = 2 * (col.lines().count() - 1);
    assert!(removed > 0, "the triangle of 21 has collisions by t = 20");
    let m = std::fs::read_to_string(d.join("metrics.csv")).unwrap();
    let last: Vec<&str> = m.lines().last().unwrap().split(',').collect();
    assert_eq!(last[0], "20");
    assert_eq!(last[1].parse::<usize>().unwrap(), 21 - removed);
    // The subgroup sizes add up to the swimmers left.
    let total: usize = last[7]
        .split(' ')
        .map(|v| v.parse::<usize>().unwrap())
        .sum();
    assert_eq!(total, 21 - removed);
}

/// `--summation fmm` follows the direct sum: a 3 000-swimmer sphere (the FMM uses
/// far-field translations at this size) gives the same group metrics at t = 0.5.
#[test]
fn fmm_school_matches_the_direct_one() {
    let (a, b) = (dir("fmm-direct"), dir("fmm-fmm"));
    for (out, summation) in [(&a, "direct"), (&b, "fmm")] {
        let o = cohesion(&[
            "school",
            "--arrangement",
            "sphere",
            "--n",
            "3000",
            "--noise",
            "0.3",
            "--t-end",
            "0.5",
            "--metrics-dt",
            "0.25",
            "--snapshot-dt",
            "0.5",
            "--dt",
            "0.05",
            "--summation",
            summation,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let last = |d: &PathBuf| -> Vec<f64> {
        let s = std::fs::read_to_string(d.join("snapshots").join("t000000.500.csv")).unwrap();
        s.lines()
            .skip(1)
            .flat_map(|l| {
                l.split(',')
                    .skip(1)
                    .take(6)
                    .map(|v| v.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (x, y) = (last(&a), last(&b));
    assert_eq!(x.len(), y.len());
    let d = x
        .iter()
        .zip(&y)
        .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    assert!(d < 1e-6, "largest difference {d}");
    let m = |d: &PathBuf| {
        std::fs::read_to_string(d.join("metrics.csv"))
            .unwrap()
            .lines()
            .last()
            .unwrap()
            .split(',')
            .skip(1)
            .take(4)
            .map(String::from)
            .collect::<Vec<_>>()
    };
    assert_eq!(m(&a), m(&b));
}

/// `--config FILE` gives the same run as the same options as flags, a flag on the
/// command line overrides the file, and an unknown key is an error naming it.
#[test]
fn config_file_equals_flags() {
    let (a, b, d) = (dir("cfg-a"), dir("cfg-b"), dir("cfg"));
    std::fs::create_dir_all(&d).unwrap();
    let cfg = d.join("school.toml");
    std::fs::write(
        &cfg,
        "arrangement = \"diamond\"\nrows = 2\nt_end = 9\nsnapshot_dt = 5\non-collision = \"remove\"\n",
    )
    .unwrap();
    let o = cohesion(&[
        "school",
        "--config",
        cfg.to_str().unwrap(),
        "--t-end",
        "4",
        "--out",
        a.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = cohesion(&[
        "school",
        "--arrangement",
        "diamond",
        "--rows",
        "2",
        "--t-end",
        "4",
        "--snapshot-dt",
        "5",
        "--on-collision",
        "remove",
        "--out",
        b.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m = |p: &PathBuf| std::fs::read_to_string(p.join("metrics.csv")).unwrap();
    assert_eq!(m(&a), m(&b));
    assert!(m(&a).lines().last().unwrap().starts_with("4,"));
    std::fs::write(&cfg, "arrangement = \"diamond\"\nspeed = 3\n").unwrap();
    let o = cohesion(&[
        "school",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        a.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown option \"speed\""));
}
