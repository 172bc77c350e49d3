//! Coloured points as a map: the grid they lie on, inferred from their distinct
//! coordinates, and the image of one cell per grid point (a PNG, base64-encoded for
//! an SVG `data:` URI).
//!
//! How a set of points is drawn ([`Layout`]):
//! - on a regular grid in both coordinates (equal gaps between the distinct values,
//!   to 10⁻⁶ of the gap; missing points are transparent cells): one PNG pixel per grid
//!   point, [`Layout::Raster`];
//! - on a non-uniform grid (distinct values with unequal gaps, e.g. a sweep of a
//!   points file on a refined lattice): one rectangle per cell, bounded half-way to
//!   the neighbouring values (runs of equal cells along a row merged),
//!   [`Layout::Cells`];
//! - scattered (fewer than a quarter of the grid's cells occupied, or a grid of more
//!   than 4 million cells): one small disc per point, [`Layout::Markers`].

use crate::error::{PlotError, Result};

/// An RGB colour of a point.
pub type Rgb = [u8; 3];

/// The cells of one axis: the distinct values and the cell edges around them.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisCells {
    /// The distinct values, increasing.
    pub values: Vec<f64>,
    /// The `values.len() + 1` cell edges, increasing.
    pub edges: Vec<f64>,
    /// Whether the gaps are equal.
    pub uniform: bool,
}

impl AxisCells {
    /// The cells of the distinct values among `v` (values closer than 10⁻⁹ of the
    /// span are one); a single value gets a cell of width `lone`.
    pub fn of(mut v: Vec<f64>, lone: f64) -> AxisCells {
        v.retain(|x| x.is_finite());
        v.sort_by(f64::total_cmp);
        let span = v.last().zip(v.first()).map_or(0.0, |(a, b)| a - b);
        let tol = 1e-9 * span.max(1e-300);
        v.dedup_by(|a, b| (*a - *b).abs() <= tol);
        let n = v.len();
        let gaps: Vec<f64> = v.windows(2).map(|w| w[1] - w[0]).collect();
        let mean = if gaps.is_empty() {
            lone
        } else {
            span / gaps.len() as f64
        };
        let uniform = gaps.iter().all(|g| (g - mean).abs() <= 1e-6 * mean);
        let mut edges = Vec::with_capacity(n + 1);
        if n > 0 {
            edges.push(v[0] - gaps.first().unwrap_or(&lone) / 2.0);
            edges.extend(v.windows(2).map(|w| (w[0] + w[1]) / 2.0));
            edges.push(v[n - 1] + gaps.last().unwrap_or(&lone) / 2.0);
        }
        AxisCells {
            values: v,
            edges,
            uniform,
        }
    }

    /// The index of the value nearest `x`.
    pub fn index(&self, x: f64) -> usize {
        match self.values.binary_search_by(|v| v.total_cmp(&x)) {
            Ok(i) => i,
            Err(0) => 0,
            Err(i) if i >= self.values.len() => self.values.len() - 1,
            Err(i) => i - usize::from(x - self.values[i - 1] < self.values[i] - x),
        }
    }
}

/// How a set of coloured points is drawn (module doc).
#[derive(Clone, Debug, PartialEq)]
pub enum Layout {
    /// One pixel per point of a regular grid.
    Raster,
    /// One rectangle per cell of a non-uniform grid.
    Cells,
    /// One disc per point.
    Markers,
}

/// Coloured points arranged on their grid.
#[derive(Clone, Debug)]
pub struct Map {
    /// The x cells.
    pub x: AxisCells,
    /// The y cells.
    pub y: AxisCells,
    /// The colour of each cell, row-major from the lowest y (`None`: no point).
    pub cells: Vec<Option<Rgb>>,
    /// How to draw it.
    pub layout: Layout,
}

impl Map {
    /// The map of `points` (x, y, colour); the last colour given to a cell wins.
    pub fn of(points: &[(f64, f64, Rgb)]) -> Map {
        // The mean cell width of an axis of more than one value: the size of the
        // cells of the other axis when that has a single value.
        let gap = |a: &AxisCells| {
            let n = a.values.len();
            (n > 1).then(|| (a.edges[n] - a.edges[0]) / n as f64)
        };
        let xs = AxisCells::of(points.iter().map(|p| p.0).collect(), 1.0);
        let ys = AxisCells::of(
            points.iter().map(|p| p.1).collect(),
            gap(&xs).unwrap_or(1.0),
        );
        let xs = match gap(&ys) {
            Some(g) if xs.values.len() == 1 => AxisCells::of(vec![xs.values[0]], g),
            _ => xs,
        };
        let (nx, ny) = (xs.values.len(), ys.values.len());
        let cells_count = nx.saturating_mul(ny);
        let mut cells = vec![
            None;
            if cells_count <= 4_000_000 {
                cells_count
            } else {
                0
            }
        ];
        let mut filled = 0usize;
        if !cells.is_empty() {
            for p in points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                let k = ys.index(p.1) * nx + xs.index(p.0);
                filled += usize::from(cells[k].is_none());
                cells[k] = Some(p.2);
            }
        }
        let layout = if cells.is_empty() || 4 * filled < cells_count {
            Layout::Markers
        } else if xs.uniform && ys.uniform {
            Layout::Raster
        } else {
            Layout::Cells
        };
        Map {
            x: xs,
            y: ys,
            cells,
            layout,
        }
    }

    /// The PNG of the cells, `scale` × `scale` pixels each (nearest neighbour, so
    /// that a viewer which smooths images blurs only the cells' edges), the highest
    /// y in the top row.
    pub fn png(&self, scale: usize) -> Result<Vec<u8>> {
        let (nx, ny, k) = (self.x.values.len(), self.y.values.len(), scale.max(1));
        let mut data = Vec::with_capacity(4 * nx * ny * k * k);
        for row in (0..ny).rev() {
            let mut line = Vec::with_capacity(4 * nx * k);
            for c in &self.cells[row * nx..(row + 1) * nx] {
                let px = c.map_or([0, 0, 0, 0], |c| [c[0], c[1], c[2], 255]);
                (0..k).for_each(|_| line.extend(px));
            }
            (0..k).for_each(|_| data.extend(&line));
        }
        encode_png((nx * k) as u32, (ny * k) as u32, &data)
    }
}

fn encode_png(w: u32, h: u32, rgba: &[u8]) -> Result<Vec<u8>> {
    let fail = |e: png::EncodingError| PlotError::Draw(format!("PNG: {e}"));
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, w, h);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(fail)?;
    writer.write_image_data(rgba).map_err(fail)?;
    writer.finish().map_err(fail)?;
    Ok(out)
}

/// Standard base64 (RFC 4648, with padding).
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let b = [c[0], *c.get(1).unwrap_or(&0), *c.get(2).unwrap_or(&0)];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for k in 0..4 {
            s.push(if k <= c.len() {
                A[(n >> (18 - 6 * k) & 63) as usize] as char
            } else {
                '='
            });
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_rfc_examples() {
        assert_eq!(base64(b"Man"), "TWFu");
        assert_eq!(base64(b"Ma"), "TWE=");
        assert_eq!(base64(b"M"), "TQ==");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }

    #[test]
    fn grids_are_recognised() {
        let c = [1, 2, 3];
        let grid: Vec<(f64, f64, Rgb)> = (0..9)
            .map(|k| ((k % 3) as f64 * 0.5, (k / 3) as f64, c))
            .collect();
        assert_eq!(Map::of(&grid).layout, Layout::Raster);
        let uneven: Vec<_> = grid.iter().map(|p| (p.0 * p.0, p.1, c)).collect();
        assert_eq!(Map::of(&uneven).layout, Layout::Cells);
        let scatter: Vec<_> = (0..9).map(|k| (k as f64, (k * k) as f64, c)).collect();
        assert_eq!(Map::of(&scatter).layout, Layout::Markers);
        let m = Map::of(&grid);
        assert_eq!(m.x.edges, vec![-0.25, 0.25, 0.75, 1.25]);
        let row: Vec<_> = grid.iter().filter(|p| p.1 == 0.0).copied().collect();
        let m = Map::of(&row);
        assert_eq!((m.layout, m.y.edges), (Layout::Raster, vec![-0.25, 0.25]));
    }
}
