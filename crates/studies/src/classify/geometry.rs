//! Plane geometry for the classifier: self-intersections of a polyline.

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

/// Number of crossings between non-adjacent segments of the polyline `p`
/// (sort-and-sweep on the segments' x extents).
pub fn self_intersections(p: &[(f64, f64)]) -> usize {
    if p.len() < 4 {
        return 0;
    }
    let mut segs: Vec<(usize, f64, f64)> = (0..p.len() - 1)
        .map(|k| (k, p[k].0.min(p[k + 1].0), p[k].0.max(p[k + 1].0)))
        .collect();
    segs.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut count = 0;
    for (u, &(i, _, hi)) in segs.iter().enumerate() {
        for &(j, lo, _) in &segs[u + 1..] {
            if lo > hi {
                break;
            }
            if i.abs_diff(j) > 1 && cross(p[i], p[i + 1], p[j], p[j + 1]) {
                count += 1;
            }
        }
    }
    count
}

/// Number of crossings between the polylines `a` and `b`.
pub fn crossings_between(a: &[(f64, f64)], b: &[(f64, f64)]) -> usize {
    let mut segs: Vec<(bool, usize, f64, f64)> = Vec::with_capacity(a.len() + b.len());
    for (first, p) in [(true, a), (false, b)] {
        for k in 0..p.len().saturating_sub(1) {
            segs.push((first, k, p[k].0.min(p[k + 1].0), p[k].0.max(p[k + 1].0)));
        }
    }
    segs.sort_by(|x, y| x.2.total_cmp(&y.2));
    let mut count = 0;
    for (u, &(fi, i, _, hi)) in segs.iter().enumerate() {
        for &(fj, j, lo, _) in &segs[u + 1..] {
            if lo > hi {
                break;
            }
            if fi != fj {
                let (s, t) = if fi { (i, j) } else { (j, i) };
                if cross(a[s], a[s + 1], b[t], b[t + 1]) {
                    count += 1;
                }
            }
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::{crossings_between, self_intersections};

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
