//! Where the continuation of the Δθ = 0 locus starts: sign changes on the symmetry
//! axes, and whether a seed already lies on a traced branch.

use super::types::Branch;

/// The sign changes of `f` on the grid `ts`, refined by Brent's method
/// (`cohesion_analysis::brent`, Brent 1973); a sign change across a pole (where |f|
/// grows instead of vanishing at the refined point) is dropped.
pub(crate) fn roots(f: impl Fn(f64) -> f64, ts: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for w in ts.windows(2) {
        let (fa, fb) = (f(w[0]), f(w[1]));
        if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 || (fa == 0.0 && fb == 0.0) {
            continue;
        }
        let r = cohesion_analysis::brent::brent_root(&f, w[0], w[1], fa, fb, 1e-14);
        if f(r).abs() <= 1e-6 * fa.abs().min(fb.abs()).max(1e-300) || fa == 0.0 || fb == 0.0 {
            out.push(r);
        }
    }
    out.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    out
}

/// Grid along an axis: symmetric, step 0.005 up to 6, then geometric (×1.02) to `max`.
pub(crate) fn axis_grid(max: f64) -> Vec<f64> {
    let mut pos = Vec::new();
    let mut t = 0.0025;
    while t <= max {
        pos.push(t);
        t = if t < 6.0 { t + 0.005 } else { t * 1.02 };
    }
    let mut ts: Vec<f64> = pos.iter().rev().map(|t| -t).collect();
    ts.extend(pos);
    ts
}

/// Whether a traced branch passes through `p` (within the chord error of its points).
pub(crate) fn traced(branches: &[Branch], p: [f64; 2]) -> bool {
    branches.iter().any(|br| {
        br.points.windows(2).any(|w| {
            let (a, b) = ((w[0].dx, w[0].dy), (w[1].dx, w[1].dy));
            let (ex, ey) = (b.0 - a.0, b.1 - a.1);
            let len2 = ex * ex + ey * ey;
            let t = (((p[0] - a.0) * ex + (p[1] - a.1) * ey) / len2.max(1e-300)).clamp(0.0, 1.0);
            let d = (p[0] - a.0 - t * ex).hypot(p[1] - a.1 - t * ey);
            d <= 1e-2 * len2.sqrt() + 1e-8
        })
    })
}

/// The quadrant of (Δx, Δy): "I" (Δx ≥ 0, Δy ≥ 0), "II", "III" or "IV".
pub(crate) fn quadrant(dx: f64, dy: f64) -> &'static str {
    match (dx >= 0.0, dy >= 0.0) {
        (true, true) => "I",
        (false, true) => "II",
        (false, false) => "III",
        (true, false) => "IV",
    }
}
