//! The measurements of the school benchmark: wall-clock times of field evaluations
//! and RK4 steps, and the error of a fast summation against the exact sum.

use std::hint::black_box;
use std::time::Instant;

use cohesion_analysis::{Rk4, Stepper};
use cohesion_model::nalgebra::Vector3;
use cohesion_model::school::SplitMix64;
use cohesion_model::{Contact, EventFunction, VectorField};
use rayon::prelude::*;

use crate::error::{Result, StudyError};

/// Seconds per call of `f`, repeated for at least half a second.
pub(super) fn time(f: &dyn Fn()) -> f64 {
    let start = Instant::now();
    let mut reps = 0;
    while reps == 0 || start.elapsed().as_secs_f64() < 0.5 {
        f();
        reps += 1;
    }
    start.elapsed().as_secs_f64() / reps as f64
}

/// An RK4 run (dt = 0.01) as `cohesion school` integrates: the start (one field
/// evaluation and the contact event's value) and `steps` steps, each four
/// evaluations, the projection and the contact event at its end (the event is
/// only located within a step when it changes sign, which a benchmark run avoids).
/// Returns (seconds for the start, seconds per step).
pub(super) fn rk4_step(
    f: &(dyn VectorField + Sync),
    x: &[f64],
    steps: usize,
) -> Result<(f64, f64)> {
    let contact = Contact::default().event::<3>();
    let mut rk = Rk4::new(0.01)?;
    let t_end = 0.01 * (steps + 1) as f64;
    let start = Instant::now();
    rk.start(f, 0.0, x, t_end)?;
    black_box(contact.value(0.0, x));
    let t_start = start.elapsed().as_secs_f64();
    let start = Instant::now();
    for _ in 0..steps {
        rk.step(f, t_end)?;
        let g = contact.value(rk.t(), rk.x());
        if g <= 0.0 {
            return Err(StudyError::failed(
                "bench school",
                format!("a collision at t = {} in the benchmark group", rk.t()),
            ));
        }
    }
    Ok((t_start, start.elapsed().as_secs_f64() / steps as f64))
}

/// Sources and sinks of the packed 3D state, with their charges.
fn charges(x: &[f64]) -> Vec<(Vector3<f64>, f64)> {
    let (pos, q) = cohesion_model::fmm::charges(x);
    pos.into_iter().map(Vector3::from).zip(q).collect()
}

/// The induced velocity at charge k by the exact sum over the charges of the other
/// swimmers (k and k ^ 1 belong to one swimmer).
fn exact_at(q: &[(Vector3<f64>, f64)], k: usize) -> Vector3<f64> {
    let p = q[k].0;
    q.iter().enumerate().filter(|&(j, _)| j / 2 != k / 2).fold(
        Vector3::zeros(),
        |acc, (_, &(y, w))| {
            let s = p - y;
            acc + s * (w / s.norm().powi(3))
        },
    )
}

/// Relative L2 error of induced velocities `w` (at every charge) against the exact
/// sum, over all charges or over `sample` random ones.
pub(super) fn error(x: &[f64], w: &[Vector3<f64>], sample: Option<usize>) -> f64 {
    let q = charges(x);
    let ks: Vec<usize> = match sample {
        None => (0..q.len()).collect(),
        Some(m) => {
            let mut rng = SplitMix64::new(99);
            (0..m)
                .map(|_| ((rng.uniform() * q.len() as f64) as usize).min(q.len() - 1))
                .collect()
        }
    };
    let (num, den) = ks
        .par_iter()
        .map(|&k| {
            let e = exact_at(&q, k);
            ((w[k] - e).norm_squared(), e.norm_squared())
        })
        .reduce(|| (0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    (num / den).sqrt()
}

/// The Barnes–Hut induced velocities at every charge (the tree evaluated at the
/// charges, as `TreeSwimmers` does).
pub(super) fn tree_induced(x: &[f64], theta: f64) -> Vec<Vector3<f64>> {
    let q = charges(x);
    let tree = cohesion_model::tree::Tree::new(
        q.iter().map(|c| c.0).collect(),
        q.iter().map(|c| c.1).collect(),
        (0..q.len()).map(|k| k / 2).collect(),
    );
    (0..q.len())
        .into_par_iter()
        .map(|k| tree.velocity(&q[k].0, k / 2, &q[k ^ 1].0, theta))
        .collect()
}
