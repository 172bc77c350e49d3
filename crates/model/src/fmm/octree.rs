//! The adaptive octree of the FMM, cells in breadth-first order.
//!
//! Cells of one level are contiguous and the children of a cell are contiguous, so
//! the upward pass runs level by level in parallel over disjoint slices; the
//! charges of a cell are a contiguous range of the tree order. Each cell stores its
//! geometric centre and the radius of the smallest ball about that centre holding
//! its charges (the radius the acceptance criterion uses).

use std::ops::Range;

use rayon::prelude::*;

/// A cell of the octree.
#[derive(Clone, Debug)]
pub struct Cell {
    /// Geometric centre (expansion centre).
    pub centre: [f64; 3],
    /// Largest distance from the centre to a charge of the cell.
    pub radius: f64,
    /// Charges of the cell, in tree order.
    pub start: usize,
    /// End of the range of charges.
    pub end: usize,
    /// Index of the first child.
    pub child: usize,
    /// Number of children (0 for a leaf).
    pub children: usize,
}

impl Cell {
    /// Whether the cell is a leaf.
    pub fn is_leaf(&self) -> bool {
        self.children == 0
    }
    /// Number of charges.
    pub fn count(&self) -> usize {
        self.end - self.start
    }
    /// The children's index range.
    pub fn kids(&self) -> Range<usize> {
        self.child..self.child + self.children
    }
}

/// The octree: cells and the permutation of the charges into tree order.
#[derive(Clone, Debug)]
pub struct Octree {
    /// Cells, breadth first; `cells[0]` is the root.
    pub cells: Vec<Cell>,
    /// Cell index ranges of the levels, root first.
    pub levels: Vec<Range<usize>>,
    /// `order[k]` is the input index of the k-th charge in tree order.
    pub order: Vec<usize>,
    /// Half side of the smallest cell: every difference of two cell centres is an
    /// integer multiple of it.
    pub quantum: f64,
}

impl Octree {
    /// Builds the tree over `pos` with at most `leaf` charges per leaf (cells are
    /// split while they hold more and are larger than 1e-9 of the root).
    pub fn new(pos: &[[f64; 3]], leaf: usize) -> Self {
        let n = pos.len();
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for p in pos {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let centre = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        let half0 =
            (0..3).map(|k| 0.5 * (hi[k] - lo[k])).fold(0.0, f64::max) * (1.0 + 1e-12) + 1e-300;
        let mut order: Vec<usize> = (0..n).collect();
        let mut cells = vec![Cell {
            centre,
            radius: 0.0,
            start: 0,
            end: n,
            child: 0,
            children: 0,
        }];
        let mut halves = vec![half0];
        let mut levels: Vec<Range<usize>> = Vec::new();
        levels.push(0..1);
        loop {
            let level = levels.last().cloned().unwrap_or(0..0);
            // The charges of the level's cells are disjoint, increasing ranges of
            // `order`: sort each into octants in parallel.
            let mut parts = Vec::with_capacity(level.len());
            let (mut rest, mut offset) = (&mut order[..], 0);
            for id in level.clone() {
                let (s, e) = (cells[id].start, cells[id].end);
                let (_, tail) = std::mem::take(&mut rest).split_at_mut(s - offset);
                let (mine, tail) = tail.split_at_mut(e - s);
                let split = e - s > leaf && halves[id] >= 1e-9 * half0;
                parts.push((id, mine, split));
                (rest, offset) = (tail, e);
            }
            let offsets: Vec<Option<[usize; 9]>> = parts
                .into_par_iter()
                .map(|(id, mine, split)| split.then(|| octants(pos, cells[id].centre, mine)))
                .collect();
            let first = cells.len();
            for (id, offs) in level.zip(offsets) {
                let Some(offs) = offs else { continue };
                let (c, s, h) = (cells[id].centre, cells[id].start, 0.5 * halves[id]);
                cells[id].child = cells.len();
                for o in 0..8 {
                    if offs[o + 1] == offs[o] {
                        continue;
                    }
                    let sgn = |b: usize| if o & b != 0 { h } else { -h };
                    cells.push(Cell {
                        centre: [c[0] + sgn(1), c[1] + sgn(2), c[2] + sgn(4)],
                        radius: 0.0,
                        start: s + offs[o],
                        end: s + offs[o + 1],
                        child: 0,
                        children: 0,
                    });
                    halves.push(h);
                }
                cells[id].children = cells.len() - cells[id].child;
            }
            if cells.len() == first {
                break;
            }
            levels.push(first..cells.len());
        }
        cells.par_iter_mut().for_each(|cell| {
            cell.radius = order[cell.start..cell.end]
                .iter()
                .map(|&i| {
                    let p = pos[i];
                    let d = [
                        p[0] - cell.centre[0],
                        p[1] - cell.centre[1],
                        p[2] - cell.centre[2],
                    ];
                    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
                })
                .fold(0.0, f64::max);
        });
        let quantum = halves.iter().copied().fold(half0, f64::min);
        Octree {
            cells,
            levels,
            order,
            quantum,
        }
    }
}

/// Sorts the charges `ids` into the octants about `c` (stable within an octant) and
/// returns the octants' offsets (octant o holds `ids[offs[o]..offs[o + 1]]`).
fn octants(pos: &[[f64; 3]], c: [f64; 3], ids: &mut [usize]) -> [usize; 9] {
    let oct = |p: &[f64; 3]| {
        usize::from(p[0] > c[0]) | usize::from(p[1] > c[1]) << 1 | usize::from(p[2] > c[2]) << 2
    };
    let mut offs = [0usize; 9];
    for &i in ids.iter() {
        offs[oct(&pos[i]) + 1] += 1;
    }
    for o in 0..8 {
        offs[o + 1] += offs[o];
    }
    let mut fill = offs;
    let mut sorted = vec![0usize; ids.len()];
    for &i in ids.iter() {
        let o = oct(&pos[i]);
        sorted[fill[o]] = i;
        fill[o] += 1;
    }
    ids.copy_from_slice(&sorted);
    offs
}
