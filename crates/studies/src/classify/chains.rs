//! Monotone chains of polylines, and the pairs of segments whose bounding boxes
//! overlap: the candidates of a crossing test.
//!
//! # Algorithm
//! A polyline is cut into *monotone chains*: maximal runs of consecutive segments
//! along which neither coordinate changes direction (every Δx of one sign or zero,
//! and every Δy). This is the structure of the JTS Topology Suite's noder
//! (`MonotoneChainBuilder`; M. Davis, *JTS Topology Suite Technical
//! Specifications*, 2003, §"Monotone chains"), with two properties used here:
//! - the box of a chain is the box of its two end points;
//! - two segments of one chain never cross. If segment i comes before segment
//!   j ≥ i + 2, every point of segment i is ≤ p_{i+1} ≤ p_j ≤ every point of segment j
//!   in the chain's order of both coordinates, so their closed boxes meet only when
//!   p_{i+1} = … = p_j, at that point, which is an end point of segment i lying on
//!   segment j: the orientation test of [`super::geometry`] is then exactly 0, or NaN
//!   where a product overflows or holds ∞ (the products of orient(a, b, b) are the
//!   same two floating-point products), and neither is a crossing.
//!
//! The chains of all paths are sorted by the low x of their boxes and swept
//! (sort and sweep: C. Ericson, *Real-Time Collision Detection*, 2005, §7.5.1), so
//! only chains whose boxes overlap are compared. Two chains are compared by a variant
//! of JTS's `MonotoneChain.computeOverlaps` (which halves both runs at once): by the
//! first property the box of any run of a chain's segments costs two points, so the
//! two runs' boxes are compared and, while they overlap, the longer run is halved,
//! down to pairs of single segments, whose boxes are compared too.
//! On a sampled smooth path the chains are long and few and meet in few places, and
//! the work is about proportional to the number of segments plus a logarithm per
//! meeting. (On the classifier's paths, 2 × 513 points, about 3× faster than the
//! bounding-box tree over runs of segments that this replaces, with the same counts.)
//!
//! Every pair of segments from two different chains whose closed boxes overlap is
//! reported exactly once, and no pair within one chain (they never cross, above).
//! Adjacent segments of one path (which always touch) are left out. A segment with
//! a NaN end point, or whose Δx or Δy is NaN (∞ − ∞), is in no chain: its
//! orientation tests hold that NaN (a NaN point, or the factor b − a of
//! orient(a, b, ·)), and a NaN is never a crossing.

use std::ops::Range;

/// A run `start..end` of the segments of path `path` (segment s joins points s and
/// s + 1), monotone in both coordinates, with the box of its end points.
#[derive(Clone, Copy, Debug)]
struct Chain {
    path: usize,
    start: usize,
    end: usize,
    lo: (f64, f64),
    hi: (f64, f64),
}

/// The direction of a coordinate along a segment: −1, 0 or 1 (`None` for NaN).
fn direction(d: f64) -> Option<i8> {
    if d > 0.0 {
        Some(1)
    } else if d < 0.0 {
        Some(-1)
    } else if d == 0.0 {
        Some(0)
    } else {
        None
    }
}

/// Whether a run going `run` (0: not yet known) can take a segment going `d`.
fn fits(run: i8, d: i8) -> bool {
    run == 0 || d == 0 || run == d
}

/// The monotone chains of the polyline `p`, appended to `out` (tagged `path`).
fn chains_of(path: usize, p: &[(f64, f64)], out: &mut Vec<Chain>) {
    let close = |start: usize, end: usize, out: &mut Vec<Chain>| {
        if end > start {
            let (lo, hi) = envelope(p, &(start..end));
            out.push(Chain {
                path,
                start,
                end,
                lo,
                hi,
            });
        }
    };
    let (mut start, mut run) = (0, (0i8, 0i8));
    for s in 0..p.len().saturating_sub(1) {
        let (a, b) = (p[s], p[s + 1]);
        match (direction(b.0 - a.0), direction(b.1 - a.1)) {
            (Some(dx), Some(dy)) => {
                if !(fits(run.0, dx) && fits(run.1, dy)) {
                    close(start, s, out);
                    (start, run) = (s, (0, 0));
                }
                run = (
                    if run.0 == 0 { dx } else { run.0 },
                    if run.1 == 0 { dy } else { run.1 },
                );
            }
            // A NaN (or ∞ − ∞) segment: no chain holds it.
            _ => {
                close(start, s, out);
                (start, run) = (s + 1, (0, 0));
            }
        }
    }
    close(start, p.len().saturating_sub(1).max(start), out);
}

/// Calls `visit(path_a, i, path_b, j)` for every pair of segments of the polylines
/// `paths` in different monotone chains whose closed boxes overlap, leaving out the
/// adjacent segments of one path; `(path_a, i) < (path_b, j)`.
pub(crate) fn overlapping_pairs(
    paths: &[&[(f64, f64)]],
    mut visit: impl FnMut(usize, usize, usize, usize),
) {
    let mut chains = Vec::new();
    for (k, p) in paths.iter().enumerate() {
        chains_of(k, p, &mut chains);
    }
    chains.sort_unstable_by(|a, b| a.lo.0.total_cmp(&b.lo.0));
    for (n, a) in chains.iter().enumerate() {
        for b in &chains[n + 1..] {
            if b.lo.0 > a.hi.0 {
                break;
            }
            if a.lo.1 <= b.hi.1 && b.lo.1 <= a.hi.1 {
                let (pa, pb) = (paths[a.path], paths[b.path]);
                overlaps(
                    (a.path, pa, a.start..a.end),
                    (b.path, pb, b.start..b.end),
                    &mut visit,
                );
            }
        }
    }
}

/// The box of the points `p[r.start]` and `p[r.end]`: on a monotone chain, that of
/// the segments `r`.
fn envelope(p: &[(f64, f64)], r: &Range<usize>) -> ((f64, f64), (f64, f64)) {
    let (a, b) = (p[r.start], p[r.end]);
    ((a.0.min(b.0), a.1.min(b.1)), (a.0.max(b.0), a.1.max(b.1)))
}

/// The pairs of segments `ra` of path `a` and `rb` of path `b`, each a run within one
/// monotone chain, whose boxes overlap: the runs' envelopes are compared and the
/// longer run halved while they overlap (a variant of the overlap search of JTS's
/// `MonotoneChain.computeOverlaps`), down to single segments.
fn overlaps(
    (a, pa, ra): (usize, &[(f64, f64)], Range<usize>),
    (b, pb, rb): (usize, &[(f64, f64)], Range<usize>),
    visit: &mut impl FnMut(usize, usize, usize, usize),
) {
    let ((alo, ahi), (blo, bhi)) = (envelope(pa, &ra), envelope(pb, &rb));
    if !(alo.0 <= bhi.0 && blo.0 <= ahi.0 && alo.1 <= bhi.1 && blo.1 <= ahi.1) {
        return;
    }
    match (ra.len(), rb.len()) {
        (1, 1) => {
            let (i, j) = (ra.start, rb.start);
            if a != b || i.abs_diff(j) >= 2 {
                if (a, i) < (b, j) {
                    visit(a, i, b, j);
                } else {
                    visit(b, j, a, i);
                }
            }
        }
        (na, nb) if na >= nb => {
            let mid = ra.start + na / 2;
            overlaps((a, pa, ra.start..mid), (b, pb, rb.clone()), visit);
            overlaps((a, pa, mid..ra.end), (b, pb, rb), visit);
        }
        (_, nb) => {
            let mid = rb.start + nb / 2;
            overlaps((a, pa, ra.clone()), (b, pb, rb.start..mid), visit);
            overlaps((a, pa, ra), (b, pb, mid..rb.end), visit);
        }
    }
}
