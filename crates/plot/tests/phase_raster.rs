//! Phase diagrams as maps: the SVG text of `plot_phase` and the non-planar slice,
//! parsed back (size, one image per slice, legend, geometry, the PNG's cells).

use cohesion_model::ModelKind;
use cohesion_plot::classes::style_of;
use cohesion_plot::phase::{PlanarPoint, plot_phase};
use cohesion_studies::MotionClass;

/// The class of a synthetic diagram at (x, y): regions of a few classes.
fn region(x: f64, y: f64) -> Option<MotionClass> {
    if x * x + y * y < 1.0 {
        Some(MotionClass::Collision)
    } else if y > 2.0 {
        Some(MotionClass::Braid)
    } else if y < -2.0 {
        Some(MotionClass::Oscillatory)
    } else if x > 0.0 {
        Some(MotionClass::Divergence)
    } else if x < -3.0 {
        None
    } else {
        Some(MotionClass::ComplexOrbit)
    }
}

/// An n × n grid on [−5, 5]² (x, y), at each Δθ of `slices`.
fn diagram(n: usize, slices: &[f64]) -> Vec<PlanarPoint> {
    let v = |i: usize| -5.0 + 10.0 * i as f64 / (n - 1) as f64;
    let mut out = Vec::new();
    for &t in slices {
        for j in 0..n {
            for i in 0..n {
                out.push(([v(i), v(j), t], region(v(i), v(j))));
            }
        }
    }
    out
}

fn locus() -> Vec<Vec<(f64, f64)>> {
    vec![
        (0..50)
            .map(|k| (0.3 * k as f64, 1.0 + 0.37 * k as f64))
            .collect(),
    ]
}

/// The attribute `name` of an element's text.
fn attr(element: &str, name: &str) -> Option<f64> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let end = start + element[start..].find('"')?;
    element[start..end].parse().ok()
}

/// The elements `<tag ...>` (their opening tag's text).
fn elements<'a>(svg: &'a str, tag: &str) -> Vec<&'a str> {
    let open = format!("<{tag} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap() + 1])
        .collect()
}

/// (x, y, width, height) of an element.
fn rect(element: &str) -> [f64; 4] {
    ["x", "y", "width", "height"].map(|k| attr(element, k).unwrap())
}

fn disjoint(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] + a[2] <= b[0] || b[0] + b[2] <= a[0] || a[1] + a[3] <= b[1] || b[1] + b[3] <= a[1]
}

fn decode(image: &str) -> (u32, u32, Vec<u8>) {
    let b64 = image
        .split("base64,")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    let bytes = unbase64(b64);
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgba);
    (info.width, info.height, buf)
}

fn unbase64(s: &str) -> Vec<u8> {
    const A: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let vals: Vec<u32> = s
        .bytes()
        .filter(|&b| b != b'=')
        .map(|b| A.iter().position(|&a| a == b).unwrap() as u32)
        .collect();
    let mut out = Vec::new();
    for c in vals.chunks(4) {
        let n = c
            .iter()
            .enumerate()
            .fold(0, |n, (k, v)| n | v << (18 - 6 * k));
        out.extend(&[(n >> 16) as u8, (n >> 8) as u8, n as u8][..c.len() - 1]);
    }
    out
}

#[test]
fn a_201_by_201_diagram_is_one_small_image() {
    let svg = plot_phase(ModelKind::ThreeD, &diagram(201, &[0.0]), &locus()).unwrap();
    assert!(svg.len() < 300_000, "{} bytes", svg.len());
    assert_eq!(elements(&svg, "image").len(), 1);
    assert!(elements(&svg, "circle").is_empty());
    assert!(svg.contains("Δθ = 0<") && !svg.contains("0.000000"));
}

#[test]
fn the_png_holds_each_grid_point_in_its_class_colour_y_up() {
    let n = 41;
    let points = diagram(n, &[0.0]);
    let svg = plot_phase(ModelKind::TwoD, &points, &[]).unwrap();
    let (w, h, rgba) = decode(elements(&svg, "image")[0]);
    let k = w / n as u32; // pixels per cell
    assert!(
        k >= 1 && (w, h) == (k * n as u32, k * n as u32),
        "{w} × {h}"
    );
    let v = |i: usize| -5.0 + 10.0 * i as f64 / (n - 1) as f64;
    for (i, j) in [
        (0, 0),
        (40, 40),
        (20, 20),
        (3, 30),
        (35, 5),
        (30, 20),
        (5, 20),
    ] {
        let row = (n - 1 - j) as u32; // y up: the highest y is the top row
        let k = 4 * (row * k * w + i as u32 * k) as usize;
        let c = style_of(region(v(i), v(j))).0;
        assert_eq!(&rgba[k..k + 4], &[c.0, c.1, c.2, 255], "cell ({i}, {j})");
    }
}

#[test]
fn small_multiples_have_one_image_per_slice_and_readable_titles() {
    let pi = std::f64::consts::PI;
    let slices = [0.0, pi / 4.0, pi / 2.0, 1.0];
    let svg = plot_phase(ModelKind::ThreeD, &diagram(21, &slices), &locus()).unwrap();
    assert_eq!(elements(&svg, "image").len(), 4);
    for t in ["Δθ = 0<", "Δθ = π/4<", "Δθ = π/2<", "Δθ = 1.000 rad<"] {
        assert!(svg.contains(t), "{t}");
    }
    assert!(svg.contains("Δx / ℓ") && svg.contains("Δy / ℓ"));
}

#[test]
fn the_legend_names_every_class_and_lies_outside_every_panel() {
    let pi = std::f64::consts::PI;
    let svg = plot_phase(ModelKind::ThreeD, &diagram(21, &[0.0, pi / 6.0]), &locus()).unwrap();
    let legend = &svg[svg.find("<g class=\"legend\"").unwrap()..];
    let legend = &legend[..legend.find("</g>").unwrap()];
    for c in [
        Some(MotionClass::Collision),
        Some(MotionClass::Braid),
        Some(MotionClass::Oscillatory),
        Some(MotionClass::Divergence),
        Some(MotionClass::ComplexOrbit),
        None,
    ] {
        assert!(legend.contains(&format!(">{}<", style_of(c).1)), "{c:?}");
    }
    let key = rect(elements(legend, "rect")[0]);
    let areas: Vec<[f64; 4]> = elements(&svg, "rect")
        .into_iter()
        .filter(|e| e.contains("class=\"plot-area\""))
        .map(rect)
        .collect();
    assert_eq!(areas.len(), 2);
    for a in areas {
        assert!(disjoint(key, a), "legend {key:?} over panel {a:?}");
    }
}

#[test]
fn the_locus_is_drawn_at_sub_pixel_precision_to_the_frame() {
    let svg = plot_phase(ModelKind::ThreeD, &diagram(21, &[0.0]), &locus()).unwrap();
    let lines = elements(&svg, "polyline");
    let curve = lines
        .iter()
        .find(|l| l.contains("class=\"curve\""))
        .unwrap();
    let pts = curve
        .split("points=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    let coords: Vec<f64> = pts.split([' ', ',']).map(|v| v.parse().unwrap()).collect();
    assert!(coords.iter().any(|v| v.fract() != 0.0));
    let area = elements(&svg, "rect")
        .into_iter()
        .find(|e| e.contains("class=\"plot-area\""))
        .map(rect)
        .unwrap();
    // The locus leaves through the top edge: its last point is on the frame.
    let last_y = coords[coords.len() - 1];
    assert!((last_y - area[1]).abs() < 0.01, "{last_y} vs {}", area[1]);
}

#[test]
fn the_panels_have_equal_units_per_pixel() {
    let n = 21;
    let mut points = diagram(n, &[0.0]);
    points.retain(|p| p.0[1] <= 2.0); // a wide strip: 10 × 7 data units
    let svg = plot_phase(ModelKind::ThreeD, &points, &[]).unwrap();
    let img = rect(elements(&svg, "image")[0]);
    let h = 10.0 / (n - 1) as f64;
    let (ux, uy) = ((10.0 + h) / img[2], (7.0 + h) / img[3]);
    assert!((ux / uy - 1.0).abs() < 0.01, "{ux} vs {uy} units per pixel");
}
