//! Multi-start Newton with deflation: every seed of the grid not in contact is a
//! start of damped Newton (`cohesion_analysis::newton`), twice:
//!
//! 1. on F itself: the seeds in a root's own basin reach it, whatever was found
//!    before, so the roots found contain every root that plain multi-start Newton
//!    from the same grid finds;
//! 2. unless that gave a new isolated root or a family point, on the deflated field
//!    M(q) F(q) (`cohesion_analysis::deflation`, Farrell, Birkisson & Funke 2015), M
//!    built from the isolated roots known (with the one step 1 reached), so that a
//!    known root is not found again and the start may reach another.
//!
//! Step 1 is there because deflation changes the Newton direction everywhere, not
//! only near the deflated roots (Farrell et al. §2: the deflated step is the
//! undeflated one scaled by 1/(1 − ∇M·δ/M), and the line search runs on |M F|):
//! with deflation alone, 32 of 5240 starts converged for the 3D pair at u = 1.1
//! against 544 of plain Newton, and three roots near contact (|Δx, Δy| ≈ 0.75,
//! eigenvalues ≈ ±12), each reached by plain Newton from one seed of the default
//! grid, were lost to the deflation of the roots found earlier.
//!
//! A converged iterate is polished by undeflated Newton, its angle wrapped, and
//! sorted: outside the box or in contact (discarded, counted), on a family
//! (σ_min(∂F/∂q) ≤ `rank_tol` · max(1, σ_max)) or an isolated root (new unless within
//! `merge_tol` of one found).
//!
//! The starts run in batches of [`BATCH`] in parallel, each batch deflated by the
//! roots known when it begins and merged in seed order: the result does not depend
//! on the number of threads.

use cohesion_analysis::{Deflation, NewtonOptions, newton_report};
use cohesion_model::pair::wrap_angle;
use rayon::prelude::*;

use super::field::{AsMap, SearchField, distance, norm, singular};
use super::options::SearchOptions;
use super::types::Coverage;

/// Starts per batch.
pub const BATCH: usize = 64;

/// Where one start ended.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Landing {
    Root([f64; 3]),
    Family([f64; 3]),
    Contact,
    Outside,
    Failed,
}

/// The isolated roots (with their start counts) and the family points found.
#[derive(Clone, Debug, Default)]
pub struct Found {
    /// Isolated roots and how many starts ended at each.
    pub roots: Vec<([f64; 3], usize)>,
    /// Converged points on families (rank-deficient), in seed order.
    pub family_points: Vec<[f64; 3]>,
    /// The counts.
    pub coverage: Coverage,
}

fn newton_options(o: &SearchOptions, max_iter: usize) -> NewtonOptions {
    NewtonOptions {
        residual_tol: o.tol,
        max_iter,
        ..NewtonOptions::default()
    }
}

/// One start: plain Newton, then (unless it found a new root or a family point, or
/// nothing is known to deflate) deflated Newton by the known roots.
fn start<F: SearchField>(
    field: &F,
    deflation: &Deflation,
    q0: &[f64; 3],
    o: &SearchOptions,
) -> [(Landing, usize); 2] {
    let plain = run(field, None, q0, o);
    let known = |q: &[f64; 3]| {
        let near = |r: &Vec<f64>| distance(&[r[0], r[1], r[2]], q) < o.merge_tol;
        deflation.roots.iter().any(near)
    };
    let done = match plain.0 {
        Landing::Root(q) => !known(&q),
        Landing::Family(_) => true,
        _ => false,
    };
    if done || deflation.roots.is_empty() {
        [plain, (Landing::Failed, 0)]
    } else {
        [plain, run(field, Some(deflation), q0, o)]
    }
}

/// One Newton run (deflated by `deflation` if given), then a polish of F.
fn run<F: SearchField>(
    field: &F,
    deflation: Option<&Deflation>,
    q0: &[f64; 3],
    o: &SearchOptions,
) -> (Landing, usize) {
    let map = AsMap(field);
    let report = match deflation {
        Some(d) => newton_report(&d.apply(&map), q0, newton_options(o, o.max_iter)),
        None => newton_report(&map, q0, newton_options(o, o.max_iter)),
    };
    let Ok(r) = report else {
        return (Landing::Failed, 0);
    };
    let mut iterations = r.iterations;
    if !r.stop.converged() {
        return (Landing::Failed, iterations);
    }
    let mut q = [r.x[0], r.x[1], r.x[2]];
    if let Ok(p) = newton_report(&map, &q, newton_options(o, 4)) {
        iterations += p.iterations;
        if p.stop.converged() && distance(&[p.x[0], p.x[1], p.x[2]], &q) < 1e-6 {
            q = [p.x[0], p.x[1], p.x[2]];
        }
    }
    q[2] = wrap_angle(q[2]);
    let (f, j) = field.field_and_jacobian(&q);
    let landing = if !q.iter().all(|v| v.is_finite()) || norm(&f) > o.tol.sqrt() {
        Landing::Failed
    } else if q[0].abs() > o.dx_max || q[1].abs() > o.dy_max {
        Landing::Outside
    } else if field.gap(&q) <= 0.0 {
        Landing::Contact
    } else if singular(&j).0[2] <= o.rank_tol * singular(&j).0[0].max(1.0) {
        Landing::Family(q)
    } else {
        Landing::Root(q)
    };
    (landing, iterations)
}

/// Runs every start of `seeds` (see the module).
pub fn multistart<F: SearchField>(field: &F, seeds: &[[f64; 3]], o: &SearchOptions) -> Found {
    let mut found = Found::default();
    let mut deflation = Deflation::new(vec![false, false, true]);
    deflation.power = o.deflation[0];
    deflation.shift = o.deflation[1];
    let starts: Vec<[f64; 3]> = seeds
        .iter()
        .copied()
        .filter(|q| field.gap(q) > 0.0)
        .collect();
    let c = &mut found.coverage;
    c.grid_points = seeds.len();
    c.starts = starts.len();
    c.skipped_in_contact = seeds.len() - starts.len();
    for batch in starts.chunks(BATCH) {
        let landings: Vec<[(Landing, usize); 2]> = batch
            .par_iter()
            .map(|q0| start(field, &deflation, q0, o))
            .collect();
        for pair in landings {
            let converged = pair.iter().any(|(l, _)| *l != Landing::Failed);
            found.coverage.converged += usize::from(converged);
            for (landing, iterations) in pair {
                found.coverage.iterations += iterations;
                merge(&mut found, &mut deflation, landing, o.merge_tol);
            }
        }
    }
    found
}

fn merge(found: &mut Found, deflation: &mut Deflation, landing: Landing, merge_tol: f64) {
    let c = &mut found.coverage;
    match landing {
        Landing::Root(q) => {
            c.to_roots += 1;
            match found
                .roots
                .iter_mut()
                .find(|(r, _)| distance(r, &q) < merge_tol)
            {
                Some((_, n)) => *n += 1,
                None => {
                    found.roots.push((q, 1));
                    deflation.roots.push(q.to_vec());
                }
            }
        }
        Landing::Family(q) => {
            c.to_families += 1;
            found.family_points.push(q);
        }
        Landing::Contact => c.discarded_in_contact += 1,
        Landing::Outside => c.discarded_outside += 1,
        Landing::Failed => {}
    }
}
