//! The demo's files (issue 22): every CSV the demo writes is replaced by a
//! reproducible gzip `NAME.csv.gz` whose contents are the bytes `cohesion figure`
//! writes for the same figure; the index and the summary name the files that exist;
//! the folder stays small. The checks run on `demo --quick` (about 3 s; its figures
//! are those of `figure all --quick`); the 15 MB bound is about the full demo
//! (about 13 s), checked by the test at the end.

mod common;

use std::collections::BTreeSet;
use std::io::Read;
use std::path::Path;

use common::dir;
use serde_json::Value;

fn run(args: &[&str]) {
    common::run_ok(args);
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn gunzip(path: &Path) -> Vec<u8> {
    let mut d = flate2::read::GzDecoder::new(std::fs::File::open(path).unwrap());
    let mut bytes = Vec::new();
    d.read_to_end(&mut bytes)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    bytes
}

/// The names of the files in `d`.
fn names(d: &Path) -> BTreeSet<String> {
    std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect()
}

/// The file names listed in `figures[].files` (and in `files`, for the summary).
fn listed(doc: &Value) -> Vec<String> {
    let figures = doc["figures"].as_array().unwrap();
    let of_figures = figures.iter().flat_map(|f| f["files"].as_array().unwrap());
    let others = doc["files"].as_array().into_iter().flatten();
    of_figures
        .chain(others)
        .map(|v| v.as_str().unwrap().to_string())
        .collect()
}

fn total_bytes(d: &Path) -> u64 {
    std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().metadata().unwrap().len())
        .sum()
}

#[test]
fn demo_data_are_reproducible_gzip_of_the_figure_csvs() {
    let (a, b, fig) = (dir("demo", "a"), dir("demo", "b"), dir("demo", "figure"));
    for d in [&a, &b] {
        run(&["demo", "--quick", "--out", d.to_str().unwrap()]);
    }
    run(&["figure", "all", "--quick", "--out", fig.to_str().unwrap()]);
    let files = names(&a);

    // The index and the summary name the files that exist, and every file is named.
    let index = listed(&read_json(&a.join("index.json")));
    let summary = listed(&read_json(&a.join("summary.json")));
    assert_eq!(index.len(), BTreeSet::from_iter(&index).len(), "{index:?}");
    assert!(summary.starts_with(&index), "{summary:?}");
    for f in &summary {
        assert!(files.contains(f), "{f} is listed but not written");
    }
    let index_md = std::fs::read_to_string(a.join("index.md")).unwrap();
    assert!(!index_md.contains(".csv)") && !index_md.contains(".csv "));
    let own = ["index.json", "index.md", "summary.json"];
    for f in &files {
        assert!(
            own.contains(&f.as_str()) || summary.contains(f),
            "{f} is written but not listed"
        );
    }

    // No plain CSV is left; each .csv.gz is a CSV.
    assert!(!files.iter().any(|f| f.ends_with(".csv")), "{files:?}");
    let gz: Vec<&String> = files.iter().filter(|f| f.ends_with(".csv.gz")).collect();
    assert!(gz.len() >= 24 + 5, "{gz:?}");
    for f in &gz {
        let csv = gunzip(&a.join(f));
        let text = String::from_utf8(csv.clone()).unwrap();
        let header = text.lines().next().unwrap_or("");
        assert!(
            header.contains(',') && text.lines().count() > 1,
            "{f}: {header:?}"
        );
        // The figures' data are the bytes `cohesion figure` writes.
        let plain = f.strip_suffix(".gz").unwrap();
        if plain.starts_with("fig") {
            let theirs = std::fs::read(fig.join(plain)).unwrap();
            assert!(csv == theirs, "{f} is not {plain} of `cohesion figure`");
        }
        // The same data give the same bytes (no name, mtime 0).
        let again = std::fs::read(b.join(f)).unwrap();
        assert!(
            std::fs::read(a.join(f)).unwrap() == again,
            "{f} differs between runs"
        );
    }
    // The sidecars keep their names: fig9.csv.json describes fig9.csv.
    assert!(files.contains("fig9.csv.json") && files.contains("fig11a.csv.json"));
    assert!(total_bytes(&a) < 15_000_000);
    for d in [a, b, fig] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

/// The bound of issue 22 for the full demo: its whole output under 15 MB (about
/// 13.3 MB: the sweeps' gzipped CSVs at full precision, the other CSVs gzipped, the
/// SVGs).
#[test]
fn full_demo_is_under_15_mb() {
    let d = dir("demo", "full");
    run(&["demo", "--out", d.to_str().unwrap()]);
    let total = total_bytes(&d);
    assert!(total < 15_000_000, "the demo writes {total} bytes");
    std::fs::remove_dir_all(d).unwrap();
}
