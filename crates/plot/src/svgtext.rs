//! The few SVG primitives drawn without plotters, at sub-pixel precision (plotters'
//! SVG backend rounds to whole pixels): curves clipped to a plotting area, images,
//! rectangles, text (the legend: [`crate::legend`]); and the splicing of them into
//! plotters' document.

use plotters::style::RGBColor;

/// A plotting area: data ranges and the pixel rectangle they map to (y up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Data range in x.
    pub x: (f64, f64),
    /// Data range in y.
    pub y: (f64, f64),
    /// Pixel x of the left and right edges.
    pub px: (f64, f64),
    /// Pixel y of the top and bottom edges.
    pub py: (f64, f64),
}

impl Frame {
    /// The pixel position of a data point.
    pub fn pixel(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (
            self.px.0 + (x - self.x.0) / (self.x.1 - self.x.0) * (self.px.1 - self.px.0),
            self.py.1 - (y - self.y.0) / (self.y.1 - self.y.0) * (self.py.1 - self.py.0),
        )
    }

    /// The pixel rectangle of data `[x0, x1] × [y0, y1]`: `x="…" y="…" width="…"
    /// height="…"`.
    pub fn rect_attrs(&self, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> String {
        let (a, b) = (self.pixel((x0, y1)), self.pixel((x1, y0)));
        format!(
            r#"x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}""#,
            a.0,
            a.1,
            b.0 - a.0,
            b.1 - a.1
        )
    }

    /// The frame of the plotting area: a black outline marked `class="plot-area"`,
    /// with its data ranges (`data-x="x₀ x₁" data-y="y₀ y₁"`, so that a reader of the
    /// SVG can map pixels back to data) and, for equal scales, `data-aspect="equal"`.
    pub fn outline(&self, equal: bool) -> String {
        format!(
            r##"<rect class="plot-area" {} data-x="{} {}" data-y="{} {}"{} fill="none" stroke="#000000" stroke-width="1"/>"##,
            self.rect_attrs(self.x, self.y),
            self.x.0,
            self.x.1,
            self.y.0,
            self.y.1,
            if equal { r#" data-aspect="equal""# } else { "" }
        )
    }

    /// The parameter interval of segment `a`–`b` inside the data range
    /// (Liang–Barsky), if any.
    fn clip(&self, a: (f64, f64), b: (f64, f64)) -> Option<(f64, f64)> {
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        for (p, q) in [
            (-dx, a.0 - self.x.0),
            (dx, self.x.1 - a.0),
            (-dy, a.1 - self.y.0),
            (dy, self.y.1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else if p < 0.0 {
                t0 = t0.max(q / p);
            } else {
                t1 = t1.min(q / p);
            }
        }
        (t0 <= t1).then_some((t0, t1))
    }

    /// A curve through data `points`, clipped to the plotting area (pieces where it
    /// leaves and re-enters): `<polyline class="curve">` elements, 2 decimals.
    pub fn polylines(&self, points: &[(f64, f64)], colour: RGBColor, width: f64) -> String {
        let at =
            |a: (f64, f64), b: (f64, f64), t: f64| (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut open = false;
        for w in points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if !(a.0.is_finite() && a.1.is_finite() && b.0.is_finite() && b.1.is_finite()) {
                open = false;
                continue;
            }
            match self.clip(a, b) {
                Some((t0, t1)) => {
                    if !open || t0 > 0.0 {
                        pieces.push(vec![at(a, b, t0)]);
                    }
                    if let Some(p) = pieces.last_mut() {
                        p.push(at(a, b, t1));
                    }
                    open = t1 >= 1.0;
                }
                None => open = false,
            }
        }
        let mut s = String::new();
        for piece in pieces.iter().filter(|p| p.len() > 1) {
            let px = thinned(piece.iter().map(|&p| self.pixel(p)));
            if px.iter().all(|q| q == &px[0]) {
                continue; // a piece of no length draws nothing
            }
            let pts: Vec<String> = px
                .iter()
                .map(|q| format!("{:.2},{:.2}", q.0, q.1))
                .collect();
            s += &format!(
                r#"<polyline class="curve" fill="none" stroke="{}" stroke-width="{width}" stroke-linejoin="round" stroke-linecap="round" points="{}"/>"#,
                hex(colour),
                pts.join(" ")
            );
            s.push('\n');
        }
        s
    }
}

/// The tolerance, pixels, of [`thinned`].
pub const THIN: f64 = 0.2;

/// A polyline of pixel points simplified by the Ramer–Douglas–Peucker algorithm
/// (U. Ramer, *Comput. Graph. Image Process.* 1, 244, 1972; D. Douglas & T. Peucker,
/// *Cartographica* 10, 112, 1973): the points kept are such that every dropped
/// point lies within [`THIN`] pixels of the kept segment that spans it, so the
/// drawn curve moves by less than [`THIN`] pixels while smooth, finely sampled
/// curves shrink to a few points per bend. The first and last points are kept.
pub fn thinned(points: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    let p: Vec<(f64, f64)> = points.collect();
    if p.len() < 3 {
        return p;
    }
    let mut keep = vec![false; p.len()];
    let (first, last) = (0, p.len() - 1);
    keep[first] = true;
    keep[last] = true;
    let mut stack = vec![(first, last)];
    while let Some((i, j)) = stack.pop() {
        let far = (i + 1..j)
            .map(|k| (k, off_segment(p[k], p[i], p[j])))
            .fold((i, 0.0), |m, x| if x.1 > m.1 { x } else { m });
        if far.1 > THIN {
            keep[far.0] = true;
            stack.push((i, far.0));
            stack.push((far.0, j));
        }
    }
    p.into_iter()
        .zip(keep)
        .filter(|x| x.1)
        .map(|x| x.0)
        .collect()
}

/// The distance from `q` to the segment `a`–`b`.
fn off_segment(q: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = match len2 > 0.0 {
        true => (((q.0 - a.0) * dx + (q.1 - a.1) * dy) / len2).clamp(0.0, 1.0),
        false => 0.0,
    };
    (q.0 - a.0 - t * dx).hypot(q.1 - a.1 - t * dy)
}

/// `#rrggbb`.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Text escaped for SVG.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A text element at pixel `(x, y)` (baseline), `anchor` start/middle/end.
pub fn text(x: f64, y: f64, size: u32, anchor: &str, s: &str) -> String {
    format!(
        r#"<text x="{x:.2}" y="{y:.2}" font-family="sans-serif" font-size="{size}" text-anchor="{anchor}">{}</text>"#,
        escape(s)
    ) + "\n"
}

/// Plotters' document with `below` drawn first (after the opening tag) and `above`
/// last.
pub fn splice(doc: &str, below: &str, above: &str) -> String {
    let open = doc
        .find("<svg")
        .and_then(|i| doc[i..].find('>').map(|j| i + j + 1));
    let (head, rest) = doc.split_at(open.unwrap_or(0));
    let close = rest.rfind("</svg>").unwrap_or(rest.len());
    format!("{head}\n{below}{}{above}{}", &rest[..close], &rest[close..])
}
