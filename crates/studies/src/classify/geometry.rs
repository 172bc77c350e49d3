//! Plane geometry for the classifier: self-intersections of a polyline and crossings
//! of two polylines.
//!
//! Two segments cross when each one's end points lie strictly on opposite sides of
//! the other's line (orientation tests). Segments that cross have overlapping
//! bounding boxes, so only the pairs of overlapping boxes are tested, found from the
//! paths' monotone chains ([`super::chains`]). For finite points whose orientation
//! products do not overflow, the count is that of a test of every pair; otherwise
//! (a product of ±∞, where the test can claim a crossing of disjoint segments) it is
//! that of the pairs whose boxes overlap.

use super::chains::overlapping_pairs;

/// Whether the segments [a, b] and [c, d] cross at a point interior to both
/// (orientation tests; touching and collinear overlaps do not count, so a crossing
/// that falls exactly on a sample point is missed: a set of measure zero).
fn cross(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> bool {
    let orient = |p: (f64, f64), q: (f64, f64), r: (f64, f64)| {
        (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0)
    };
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
}

/// Number of crossings between non-adjacent segments of the polyline `p` (the
/// candidate pairs from its monotone chains, [`super::chains`]: about O(n) for a
/// sampled path).
pub fn self_intersections(p: &[(f64, f64)]) -> usize {
    path_crossings(p, &[]).0[0]
}

/// Number of crossings between the polylines `a` and `b` (candidates as in
/// [`self_intersections`]).
pub fn crossings_between(a: &[(f64, f64)], b: &[(f64, f64)]) -> usize {
    path_crossings(a, b).1
}

/// The self-intersections of the polylines `a` and `b` and their crossings with each
/// other, from one sweep over the chains of both.
pub fn path_crossings(a: &[(f64, f64)], b: &[(f64, f64)]) -> ([usize; 2], usize) {
    let paths = [a, b];
    let (mut own, mut mutual) = ([0, 0], 0);
    overlapping_pairs(&paths, |pi, i, pj, j| {
        let (p, q) = (paths[pi], paths[pj]);
        if cross(p[i], p[i + 1], q[j], q[j + 1]) {
            if pi == pj {
                own[pi] += 1;
            } else {
                mutual += 1;
            }
        }
    });
    (own, mutual)
}

#[cfg(test)]
mod tests {
    use super::{cross, crossings_between, path_crossings, self_intersections};

    /// The reference: every pair of non-adjacent segments tested, O(n²).
    fn brute_self(p: &[(f64, f64)]) -> usize {
        let n = p.len().saturating_sub(1);
        let mut c = 0;
        for i in 0..n {
            for j in i + 2..n {
                c += usize::from(cross(p[i], p[i + 1], p[j], p[j + 1]));
            }
        }
        c
    }

    /// Whether the closed boxes of the segments [a, b] and [c, d] overlap.
    fn boxes(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> bool {
        a.0.min(b.0) <= c.0.max(d.0)
            && c.0.min(d.0) <= a.0.max(b.0)
            && a.1.min(b.1) <= c.1.max(d.1)
            && c.1.min(d.1) <= a.1.max(b.1)
    }

    /// Every pair of non-adjacent segments whose closed boxes overlap, tested.
    fn brute_self_boxed(p: &[(f64, f64)]) -> usize {
        let n = p.len().saturating_sub(1);
        let mut c = 0;
        for i in 0..n {
            for j in i + 2..n {
                let (a, b, e, f) = (p[i], p[i + 1], p[j], p[j + 1]);
                c += usize::from(boxes(a, b, e, f) && cross(a, b, e, f));
            }
        }
        c
    }

    /// Every pair of segments of `a` and `b` whose closed boxes overlap, tested.
    fn brute_between_boxed(a: &[(f64, f64)], b: &[(f64, f64)]) -> usize {
        let mut c = 0;
        for i in 0..a.len().saturating_sub(1) {
            for j in 0..b.len().saturating_sub(1) {
                let (p, q, r, s) = (a[i], a[i + 1], b[j], b[j + 1]);
                c += usize::from(boxes(p, q, r, s) && cross(p, q, r, s));
            }
        }
        c
    }

    fn brute_between(a: &[(f64, f64)], b: &[(f64, f64)]) -> usize {
        let mut c = 0;
        for i in 0..a.len().saturating_sub(1) {
            for j in 0..b.len().saturating_sub(1) {
                c += usize::from(cross(a[i], a[i + 1], b[j], b[j + 1]));
            }
        }
        c
    }

    /// A deterministic pseudo-random polyline: `n` points, each a step of length up to
    /// `step` from the last (a random walk), or uniform in the unit square (`step` 0).
    fn polyline(seed: u64, n: usize, step: f64) -> Vec<(f64, f64)> {
        let mut s = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let mut next = move || {
            // xorshift64*
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            (s.wrapping_mul(2685821657736338717) >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut p = vec![(next(), next())];
        for _ in 1..n {
            let last = p[p.len() - 1];
            p.push(if step == 0.0 {
                (next(), next())
            } else {
                (
                    last.0 + step * (next() - 0.5),
                    last.1 + step * (next() - 0.3),
                )
            });
        }
        p
    }

    #[test]
    fn the_chains_count_as_every_pair_does_on_random_polylines() {
        let mut total = 0;
        for seed in 0..40u64 {
            for (n, step) in [
                (2, 0.0),
                (5, 0.0),
                (60, 0.0),
                (300, 0.1),
                (513, 0.4),
                (200, 3.0),
            ] {
                let (a, b) = (polyline(seed, n, step), polyline(seed + 1000, n + 7, step));
                let s = brute_self(&a);
                total += s;
                assert_eq!(self_intersections(&a), s, "seed {seed}, n {n}");
                let m = brute_between(&a, &b);
                assert_eq!(path_crossings(&a, &b), ([s, brute_self(&b)], m));
                assert_eq!(
                    crossings_between(&a, &b),
                    brute_between(&a, &b),
                    "seed {seed}, n {n}"
                );
            }
        }
        // The polylines do cross themselves (the test is not vacuous).
        assert!(total > 1000, "{total}");
    }

    /// Sampled smooth curves, the classifier's kind of path: long monotone chains
    /// that cross themselves and each other many times (loops drifting sideways,
    /// like braids and rotating orbits), with axis-parallel runs and repeated points.
    #[test]
    fn the_chains_count_as_every_pair_does_on_smooth_curves() {
        let curve = |n: usize, r: f64, w: f64, drift: f64, phase: f64| -> Vec<(f64, f64)> {
            (0..n)
                .map(|k| {
                    let t = phase + std::f64::consts::TAU * 2.0 * k as f64 / n as f64;
                    (drift * t + r * (w * t).cos(), 0.3 * t + r * (w * t).sin())
                })
                .collect()
        };
        let mut total = 0;
        for (n, r, w, drift) in [
            (513, 1.0, 3.0, 0.2),
            (257, 0.5, 1.0, 0.05),
            (400, 2.0, 5.0, 1.0),
        ] {
            for phase in [0.0, 0.37, 1.1] {
                let (a, b) = (
                    curve(n, r, w, drift, phase),
                    curve(n + 3, r * 0.8, w, drift, phase + 0.5),
                );
                let (sa, sb, m) = (brute_self(&a), brute_self(&b), brute_between(&a, &b));
                assert_eq!(
                    path_crossings(&a, &b),
                    ([sa, sb], m),
                    "n {n}, phase {phase}"
                );
                total += sa + m;
            }
        }
        assert!(total > 100, "{total}");
        // Axis-parallel runs and repeated points: a staircase walked back over itself,
        // and a square spiral.
        let mut stairs: Vec<(f64, f64)> = (0..40)
            .map(|k| ((k / 2) as f64, ((k + 1) / 2) as f64))
            .collect();
        // Back down, half a step off: each of its runs crosses one of the way up.
        stairs.extend((0..40).map(|k| (19.5 - ((k + 1) / 2) as f64, 19.5 - (k / 2) as f64)));
        stairs.insert(10, stairs[10]);
        let mut spiral = vec![(0.0, 0.0)];
        for k in 1..30 {
            let (x, y) = spiral[spiral.len() - 1];
            let l = k as f64 * 0.5;
            spiral.push(match k % 4 {
                0 => (x + l, y),
                1 => (x, y + l),
                2 => (x - l, y),
                _ => (x, y - l),
            });
        }
        spiral.push((0.2, 0.1));
        for p in [&stairs, &spiral] {
            assert_eq!(self_intersections(p), brute_self(p));
            assert_eq!(crossings_between(p, &stairs), brute_between(p, &stairs));
        }
        assert!(brute_self(&stairs) > 5 && brute_self(&spiral) > 0);
    }

    #[test]
    fn degenerate_polylines() {
        let vertical: Vec<(f64, f64)> = (0..50).map(|k| (1.0, k as f64)).collect();
        assert_eq!(self_intersections(&vertical), 0);
        let zigzag: Vec<(f64, f64)> = (0..50)
            .map(|k| ((k % 2) as f64, (k / 2) as f64 * 0.1))
            .collect();
        assert_eq!(self_intersections(&zigzag), brute_self(&zigzag));
        assert_eq!(self_intersections(&[(0.0, 0.0); 9]), 0);
        let mut p = polyline(7, 100, 0.0);
        assert!(brute_self(&p) > 0);
        // A NaN crosses nothing, for the orientation tests either.
        p[40] = (f64::NAN, 0.5);
        assert_eq!(self_intersections(&p), brute_self(&p));
        assert_eq!(
            crossings_between(&p, &vertical),
            brute_between(&p, &vertical)
        );
        assert_eq!(crossings_between(&[], &p), 0);
        // Infinite points: the orientation tests of ∞ are not those of the real line
        // (∞ − ∞ is NaN), and the count is that of every pair whose closed boxes
        // overlap (the candidates), tested.
        p[70] = (f64::INFINITY, 0.5);
        p[71] = (3.0, f64::NEG_INFINITY);
        assert_eq!(self_intersections(&p), brute_self_boxed(&p));
        assert_eq!(
            crossings_between(&p, &vertical),
            brute_between_boxed(&p, &vertical)
        );
        // Overflowing products: the test alone claims a crossing of segments whose
        // boxes are disjoint (in y); it is not counted.
        let (a, b) = ([(1e308, 1.0), (3.0, 0.5)], [(-1e308, -0.0), (1.0, 5e-324)]);
        assert_eq!((brute_between(&a, &b), crossings_between(&a, &b)), (1, 0));
    }

    #[test]
    fn two_lines_cross_once() {
        let a = [(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)];
        let b = [(0.0, 2.0), (1.0, 1.5), (2.0, 0.0)];
        assert_eq!(crossings_between(&a, &b), 1);
        assert_eq!(crossings_between(&a, &[(0.0, 5.0), (2.0, 5.0)]), 0);
    }

    #[test]
    fn figure_eight_crosses_once_and_a_circle_never() {
        // An odd sample count keeps the crossing at t = π off the vertices (a crossing
        // exactly at a vertex touches and is not counted).
        let n = 399;
        let eight: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                // Start off the crossing point so that it is met inside two segments.
                let t = 0.3 + std::f64::consts::TAU * k as f64 / n as f64;
                (t.sin(), (t.sin() * t.cos()))
            })
            .collect();
        assert_eq!(self_intersections(&eight), 1);
        let arc: Vec<(f64, f64)> = (0..n)
            .map(|k| {
                let t = 0.99 * std::f64::consts::TAU * k as f64 / n as f64;
                (t.cos(), t.sin())
            })
            .collect();
        assert_eq!(self_intersections(&arc), 0);
    }
}
