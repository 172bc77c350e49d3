//! `cohesion school`: a run interrupted at a checkpoint and resumed writes the same
//! metrics as a run straight through (RK4 restarts exactly at the chunk ends); every
//! swimmer number in the files and the JSON lies in 1..=N; bad input is a one-line
//! error. (The ring's symmetry, a library test, is in `crates/studies/tests`.)

use std::path::PathBuf;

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
    assert!(String::from_utf8_lossy(&o.stderr).contains("--spacing is 2 here, 1.5 in the run"));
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

/// Swimmers are numbered from 1 in `collisions.csv`, in every snapshot and in the
/// JSON summary (`stopped_by`).
#[test]
fn every_swimmer_number_is_from_one_to_n() {
    let n = 21;
    let in_range = |v: &str| {
        let i: usize = v.parse().unwrap();
        assert!((1..=n).contains(&i), "swimmer {i} outside 1..={n}");
        i
    };
    let d = dir("ids-remove");
    let args = |policy: &'static str, out: &PathBuf| {
        vec![
            "school".to_string(),
            "--arrangement".into(),
            "triangle".into(),
            "--rows".into(),
            "6".into(),
            "--spacing".into(),
            "2".into(),
            "--t-end".into(),
            "20".into(),
            "--snapshot-dt".into(),
            "2".into(),
            "--on-collision".into(),
            policy.into(),
            "--json".into(),
            "--out".into(),
            out.to_str().unwrap().into(),
        ]
    };
    let run = |v: Vec<String>| cohesion(&v.iter().map(String::as_str).collect::<Vec<_>>());
    let o = run(args("remove", &d));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let col = std::fs::read_to_string(d.join("collisions.csv")).unwrap();
    assert!(col.lines().count() > 1);
    for l in col.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        assert_ne!(in_range(f[1]), in_range(f[2]));
    }
    let mut snapshots = 0;
    for e in std::fs::read_dir(d.join("snapshots")).unwrap() {
        let text = std::fs::read_to_string(e.unwrap().path()).unwrap();
        let ids: Vec<usize> = text
            .lines()
            .skip(1)
            .map(|l| in_range(l.split(',').next().unwrap()))
            .collect();
        assert!(ids.windows(2).all(|w| w[0] < w[1]), "distinct: {ids:?}");
        snapshots += 1;
    }
    assert!(snapshots > 2);
    let first = std::fs::read_to_string(d.join("snapshots").join("t000000.000.csv")).unwrap();
    assert_eq!(first.lines().nth(1).unwrap().split(',').next(), Some("1"));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["swimmers"], n);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary, v);
    // Stopped by a collision: the pair in the JSON.
    let s = dir("ids-stop");
    let o = run(args("stop", &s));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let pair = v["stopped_by"]["swimmers"].as_array().unwrap();
    for i in pair {
        in_range(&i.to_string());
    }
    assert!(
        v["stopped"]
            .as_str()
            .unwrap()
            .contains("collision of swimmers")
    );
    for p in [d, s] {
        let _ = std::fs::remove_dir_all(p);
    }
}

/// Row k of `metrics.csv` is at t = k·metrics_dt, computed from k (no accumulated
/// drift, no extra row before t_end), and a run leaves other files in its
/// directory alone, even one named like a temporary of another program.
#[test]
fn metric_rows_sit_on_their_grid_and_other_files_stay() {
    let d = dir("grid-rows");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join(".notes.txt.42.tmp"), "mine\n").unwrap();
    let out = d.to_str().unwrap();
    let args = [
        "school",
        "--model",
        "2d",
        "--arrangement",
        "ring",
        "--n",
        "3",
        "--radius",
        "5",
        "--metrics-dt",
        "0.1",
        "--t-end",
        "100",
        "--out",
        out,
    ];
    let o = cohesion(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(d.join("metrics.csv")).unwrap();
    let times: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), 1001, "t = 0, 0.1, …, 100");
    for (k, t) in times.iter().enumerate() {
        assert_eq!(*t, (k as f64 * 0.1).min(100.0), "row {k}");
    }
    assert_eq!(
        std::fs::read_to_string(d.join(".notes.txt.42.tmp")).unwrap(),
        "mine\n"
    );
}
