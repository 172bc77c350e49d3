//! The generic line charts, read back from their SVG text: sub-pixel curves, the
//! legend beside the data, dashed series dashed, equal units per pixel.

use cohesion_plot::chart::{Axes, Panel, Series, Stroke, line_chart, panels};
use plotters::style::RGBColor;

fn series(name: &str, points: Vec<(f64, f64)>, dashed: bool, markers: bool) -> Series {
    Series {
        name: name.into(),
        points,
        colour: RGBColor(0, 114, 178),
        stroke: match (dashed, markers) {
            (_, true) => Stroke::Markers,
            (true, false) => Stroke::Dashed,
            _ => Stroke::Solid,
        },
    }
}

fn curve(n: usize, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let x = 0.1 + 3.7 * k as f64 / (n - 1) as f64;
            (x, f(x))
        })
        .collect()
}

fn attr(el: &str, name: &str) -> f64 {
    let key = format!(" {name}=\"");
    let i = el.find(&key).unwrap_or_else(|| panic!("{name} in {el}")) + key.len();
    el[i..].split('"').next().unwrap().parse().unwrap()
}

/// The elements `<tag …>` whose text contains `marker`.
fn elements<'a>(svg: &'a str, tag: &str, marker: &str) -> Vec<&'a str> {
    svg.match_indices(&format!("<{tag} "))
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .filter(|e| e.contains(marker))
        .collect()
}

type Rect = (f64, f64, f64, f64);

fn rect(el: &str) -> Rect {
    let (x, y) = (attr(el, "x"), attr(el, "y"));
    (x, y, x + attr(el, "width"), y + attr(el, "height"))
}

fn disjoint(a: Rect, b: Rect) -> bool {
    a.2 <= b.0 || b.2 <= a.0 || a.3 <= b.1 || b.3 <= a.1
}

fn legend(svg: &str) -> &str {
    let l = &svg[svg.find("<g class=\"legend\"").unwrap()..];
    &l[..l.find("</g>").unwrap()]
}

fn figure(axes: Axes, size: (u32, u32)) -> String {
    let s = [
        series("sine", curve(200, |x| x.sin() + 1.5), false, false),
        series("asymptote", curve(50, |x| 0.3 * x + 0.7), true, false),
        series("samples", curve(9, |x| x.cos() + 1.5), false, true),
    ];
    line_chart("a chart", ("x", "y"), &s, axes, size).unwrap()
}

#[test]
fn curves_are_drawn_at_sub_pixel_precision() {
    for axes in [Axes::Linear(false), Axes::Linear(true), Axes::LogLog] {
        let svg = figure(axes, (800, 600));
        let curves = elements(&svg, "polyline", "class=\"curve\"");
        assert!(curves.len() >= 2, "{axes:?}: {} curves", curves.len());
        for c in curves {
            let pts = c.split("points=\"").nth(1).unwrap();
            let pts = pts.split('"').next().unwrap();
            let all_integer = pts
                .split([' ', ','])
                .filter(|v| !v.is_empty())
                .all(|v| v.parse::<f64>().unwrap().fract() == 0.0);
            assert!(!all_integer, "{axes:?}: {c}");
        }
        let markers = elements(&svg, "circle", "class=\"marker\"");
        assert_eq!(markers.len(), 9, "{axes:?}");
        assert!(markers.iter().any(|m| attr(m, "cy").fract() != 0.0));
    }
}

#[test]
fn the_legend_is_beside_the_data_and_names_every_series() {
    for (axes, size) in [
        (Axes::Linear(false), (800, 600)),
        (Axes::LogLog, (800, 600)),
        (Axes::Linear(true), (420, 600)),
    ] {
        let svg = figure(axes, size);
        let area = rect(elements(&svg, "rect", "class=\"plot-area\"")[0]);
        let key = rect(elements(&svg, "rect", "class=\"legend-box\"")[0]);
        assert!(disjoint(area, key), "{axes:?} {size:?}: {area:?} {key:?}");
        assert!(key.2 <= size.0 as f64 && key.3 <= size.1 as f64);
        for name in ["sine", "asymptote", "samples"] {
            assert!(legend(&svg).contains(name), "{name}");
        }
        assert!(legend(&svg).contains("stroke-dasharray"));
        assert!(legend(&svg).contains("<circle "));
    }
}

#[test]
fn a_dashed_series_is_drawn_dashed_and_a_solid_one_solid() {
    let svg = figure(Axes::Linear(false), (800, 600));
    let curves = elements(&svg, "polyline", "class=\"curve\"");
    assert!(curves.iter().any(|c| c.contains("stroke-dasharray")));
    assert!(curves.iter().any(|c| !c.contains("stroke-dasharray")));
}

#[test]
fn equal_axes_have_equal_units_per_pixel() {
    let unit = vec![(0.0, 0.0), (4.0, 0.0), (0.0, 1.0)];
    for size in [(900, 500), (500, 900), (700, 700)] {
        let s = [
            series("", curve(30, |x| x.sin()), false, false),
            series("unit", unit.clone(), false, true),
        ];
        let p = Panel {
            title: "equal".into(),
            labels: ("x".into(), "y".into()),
            series: s.to_vec(),
            glyphs: Vec::new(),
            ramp: None,
            axes: Axes::Linear(true),
        };
        for svg in [
            line_chart("t", ("x", "y"), &s, Axes::Linear(true), size).unwrap(),
            panels("t", &[p.clone(), p], (2 * size.0, size.1)).unwrap(),
        ] {
            let m: Vec<(f64, f64)> = elements(&svg, "circle", "class=\"marker\"")
                .iter()
                .map(|e| (attr(e, "cx"), attr(e, "cy")))
                .collect();
            assert!(m.len() >= 3);
            let (sx, sy) = ((m[1].0 - m[0].0) / 4.0, m[0].1 - m[2].1);
            assert!(sx > 0.0 && sy > 0.0);
            assert!(
                (sx / sy - 1.0).abs() < 0.01,
                "{size:?}: {sx} vs {sy} px per unit"
            );
        }
    }
}

#[test]
fn tick_labels_have_no_pointless_decimals() {
    let svg = figure(Axes::Linear(false), (800, 600));
    let texts: Vec<&str> = svg
        .split("<text")
        .skip(1)
        .map(|t| t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()].trim())
        .collect();
    assert!(texts.iter().any(|t| *t == "1" || *t == "2"), "{texts:?}");
    assert!(!texts.iter().any(|t| t.ends_with(".0")), "{texts:?}");
}

#[test]
fn a_degenerate_or_reversed_window_draws_finite_coordinates() {
    let s = [series("c", curve(20, |x| x.cos()), false, false)];
    for w in [
        ((1.0, 1.0), (0.0, 0.0)),
        ((1.0, -1.0), (2.0, -2.0)),
        ((f64::NAN, 1.0), (0.0, 1.0)),
    ] {
        let svg = line_chart("w", ("x", "y"), &s, Axes::Window(w.0, w.1), (600, 500)).unwrap();
        assert!(!svg.contains("NaN") && !svg.contains("inf"), "{w:?}");
        let area = elements(&svg, "rect", "class=\"plot-area\"");
        assert_eq!(area.len(), 1, "{w:?}");
        assert!(attr(area[0], "width") > 0.0 && attr(area[0], "height") > 0.0);
    }
}
