//! Every figure the CLI draws, read back from its SVG text as a reader of a journal
//! would look at it (issue 22): curves at sub-pixel precision (plotters draws only
//! axes and ticks, as segments), legends outside every plotting area, equal units
//! per pixel on the panels marked equal, file sizes within their bounds, and every
//! class of a phase diagram named in its legend.

mod common;

use std::path::{Path, PathBuf};

use common::dir;

fn run(args: &[&str]) {
    common::run_ok(args);
}

/// The value of attribute `name` of element text `el`.
fn attr<'a>(el: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let i = el.find(&key)? + key.len();
    el[i..].split('"').next()
}

/// The opening tags `<tag …>` of a document.
fn elements<'a>(svg: &'a str, tag: &str) -> Vec<&'a str> {
    let open = format!("<{tag} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap_or(svg.len() - i)])
        .collect()
}

/// Pixel rectangle `[x0, y0, x1, y1]` of a `<rect>`.
fn rect(el: &str) -> [f64; 4] {
    let v = |n: &str| attr(el, n).and_then(|s| s.parse::<f64>().ok()).unwrap();
    let (x, y) = (v("x"), v("y"));
    [x, y, x + v("width"), y + v("height")]
}

fn disjoint(a: [f64; 4], b: [f64; 4]) -> bool {
    a[2] <= b[0] || b[2] <= a[0] || a[3] <= b[1] || b[3] <= a[1]
}

/// The numbers of a `points` list.
fn coordinates(points: &str) -> Vec<f64> {
    points
        .split([' ', ','])
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().unwrap())
        .collect()
}

/// Checks one SVG; returns what is wrong with it.
fn problems(path: &Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).unwrap();
    let mut bad = Vec::new();
    for el in elements(&svg, "polyline")
        .into_iter()
        .chain(elements(&svg, "polygon"))
    {
        let c = coordinates(attr(el, "points").unwrap_or(""));
        let integers = c.iter().all(|v| v.fract() == 0.0);
        // A curve of the data is sub-pixel (a straight piece may be one segment
        // between whole pixels, as where it runs along the frame); plotters' axis
        // lines and tick marks are single segments on whole pixels.
        if integers && c.len() > 4 {
            bad.push(format!(
                "integer-only coordinate list: {}",
                &el[..el.len().min(120)]
            ));
        }
    }
    let areas: Vec<&str> = elements(&svg, "rect")
        .into_iter()
        .filter(|e| attr(e, "class") == Some("plot-area"))
        .collect();
    for legend in elements(&svg, "rect")
        .iter()
        .filter(|e| attr(e, "class") == Some("legend-box"))
    {
        for a in &areas {
            if !disjoint(rect(legend), rect(a)) {
                bad.push(format!(
                    "legend {:?} over plot area {:?}",
                    rect(legend),
                    rect(a)
                ));
            }
        }
    }
    for a in areas
        .iter()
        .filter(|a| attr(a, "data-aspect") == Some("equal"))
    {
        let r = rect(a);
        let x = coordinates(attr(a, "data-x").unwrap());
        let y = coordinates(attr(a, "data-y").unwrap());
        let (ux, uy) = ((x[1] - x[0]) / (r[2] - r[0]), (y[1] - y[0]) / (r[3] - r[1]));
        if (ux / uy - 1.0).abs() > 0.01 {
            bad.push(format!("equal panel {r:?}: {ux} vs {uy} units per pixel"));
        }
    }
    bad
}

/// The SVG files of a directory.
fn svgs(d: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "svg"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_figure_is_drawn_as_a_journal_would_print_it() {
    let d = dir("figure-quality", "all");
    let s = |p: &Path| p.to_str().unwrap().to_string();
    run(&["figure", "all", "--quick", "--out", &s(&d)]);
    let (bif, mill) = (d.join("continuation.svg"), d.join("milling.svg"));
    run(&[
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
        "--plot",
        &s(&bif),
    ]);
    run(&["milling", "--n", "3:8", "--stability", "--plot", &s(&mill)]);
    run(&["boundary", "--plot", &s(&d.join("boundary.svg"))]);
    let school = d.join("school");
    run(&[
        "school",
        "--arrangement",
        "diamond",
        "--rows",
        "2",
        "--t-end",
        "10",
        "--out",
        &s(&school),
    ]);
    let mut files = svgs(&d);
    files.extend(svgs(&school));
    assert!(files.len() >= 25, "{} figures", files.len());
    let mut report = Vec::new();
    for f in &files {
        for p in problems(f) {
            report.push(format!("{}: {p}", f.display()));
        }
        let size = std::fs::metadata(f).unwrap().len();
        // Issue 22: a 201 × 201 phase diagram under 300 KB; no figure over 1 MB.
        if size > 1_000_000 {
            report.push(format!("{}: {size} bytes", f.display()));
        }
    }
    assert!(report.is_empty(), "{}", report.join("\n"));
    // The phase diagrams (planar and by Δθ slices) name every class they contain.
    for id in ["9", "13", "14", "16", "17"] {
        let (csv, svg) = (
            d.join(format!("fig{id}.csv")),
            d.join(format!("fig{id}.svg")),
        );
        assert!(classes_in_legend(&csv, &svg) >= 2, "fig{id}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// Every class in the `class` column of `csv` is named, in words, in the legend of
/// `svg`; the number of classes.
fn classes_in_legend(csv: &Path, svg: &Path) -> usize {
    let svg = std::fs::read_to_string(svg).unwrap();
    let csv = std::fs::read_to_string(csv).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "class").unwrap();
    let classes: std::collections::BTreeSet<&str> =
        lines.map(|l| l.split(',').nth(col).unwrap()).collect();
    let legend = &svg[svg.find("class=\"legend\"").expect("a legend")..];
    let legend = &legend[..legend.find("</g>").unwrap()];
    for c in &classes {
        // The legend names a class in words: `complex-braid` as "complex braid".
        assert!(
            legend.contains(&c.replace('-', " ")),
            "class {c} not in the legend"
        );
    }
    classes.len()
}

#[test]
fn a_full_resolution_phase_diagram_is_small_and_names_its_classes() {
    let d = dir("figure-quality", "fig9");
    run(&["figure", "9", "--out", d.to_str().unwrap()]);
    let svg = std::fs::read_to_string(d.join("fig9.svg")).unwrap();
    assert!(svg.len() < 300_000, "fig9.svg is {} bytes", svg.len());
    assert!(classes_in_legend(&d.join("fig9.csv"), &d.join("fig9.svg")) >= 4);
    assert!(problems(&d.join("fig9.svg")).is_empty());
    let _ = std::fs::remove_dir_all(&d);
}
