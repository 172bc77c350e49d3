//! The baseline of `cohesion bench`: the cost of one evaluation of the model, measured
//! in the same process.
//!
//! - **Independent** evaluations of the reduced field (each input is known before the
//!   previous output): the processor overlaps consecutive evaluations, so this is the
//!   field's throughput, a lower bound on its cost anywhere.
//! - **Chained** evaluations, x ← x + ε f(x): each evaluation waits for the one
//!   before, as the stages of a Runge–Kutta step do (stage i is evaluated at
//!   x + h Σⱼ aᵢⱼ kⱼ, which needs every kⱼ before it). This is the cost of an
//!   evaluation inside the integrator, its latency, measured for each kind of call
//!   that [`crate::counted`] counts: the reduced field, the reconstruction field and
//!   the kinematics.
//!
//! The field's share of a sweep's CPU time is Σ calls × cost / CPU time: with the
//! chained costs (`field_share_*`), and with the independent cost of the reduced field
//! for every field call (`*_throughput_bound`).

use std::hint::black_box;
use std::time::Instant;

use cohesion_model::{ModelKind, PairModel, ReconstructedPair, VectorField};

use crate::counted::Counts;

/// The costs of one evaluation of each kind, in seconds.
#[derive(Clone, Copy, Debug)]
pub struct FieldCost {
    /// The reduced field, independent evaluations (throughput).
    pub independent: f64,
    /// The reduced field, chained (latency: the cost inside an integrator).
    pub chained: f64,
    /// The reconstruction field (the reduced field extended by swimmer 1's lab
    /// heading and position, [`ReconstructedPair`]: one call of the field with the
    /// kinematics, and their rotation into the lab frame), chained.
    pub reconstruction: f64,
    /// The kinematics alone, chained.
    pub kinematics: f64,
}

impl FieldCost {
    /// Measures each for `model`: the least of five alternating rounds (about 0.4 s in
    /// all), so that a round slowed by the machine does not count.
    pub fn measure(model: ModelKind) -> FieldCost {
        cohesion_studies::with_pair!(model, pair => measure_pair(pair))
    }

    /// The seconds that `counts` calls cost (chained costs).
    pub fn seconds(&self, counts: Counts) -> f64 {
        counts.field as f64 * self.chained
            + counts.field_and_kinematics as f64 * self.reconstruction
            + counts.kinematics as f64 * self.kinematics
    }

    /// The seconds that `counts` calls cost at the reduced field's throughput.
    pub fn seconds_throughput_bound(&self, counts: Counts) -> f64 {
        (counts.field + counts.field_and_kinematics) as f64 * self.independent
    }
}

fn measure_pair<P: PairModel>(pair: P) -> FieldCost {
    // A ring-pair evaluation costs ~100 times a source–sink one.
    let reps = if pair.name() == "ring" {
        6_000
    } else {
        600_000
    };
    let field = |q: &[f64; 3]| pair.field(q);
    let ext = ReconstructedPair::new(pair);
    let reconstruction = |x: &[f64; 6]| {
        let mut f = [0.0; 6];
        ext.eval(0.0, x, &mut f);
        f
    };
    let kinematics = |q: &[f64; 3]| {
        let k = pair.kinematics(q);
        [k.v1.x + k.v2.x, k.v1.y + k.v2.y, k.omega1 + k.omega2]
    };
    let mut cost = [f64::INFINITY; 4];
    for _ in 0..5 {
        cost[0] = cost[0].min(independent(&field, reps));
        cost[1] = cost[1].min(chained(&field, reps));
        cost[2] = cost[2].min(chained(&reconstruction, reps));
        cost[3] = cost[3].min(chained(&kinematics, reps));
    }
    FieldCost {
        independent: cost[0],
        chained: cost[1],
        reconstruction: cost[2],
        kinematics: cost[3],
    }
}

/// The typical reduced state of the measurements.
const Q0: [f64; 3] = [0.7, 1.3, 0.2];

/// Seconds per evaluation of `reps` independent evaluations.
fn independent(field: &impl Fn(&[f64; 3]) -> [f64; 3], reps: usize) -> f64 {
    let start = Instant::now();
    let mut acc = 0.0;
    for k in 0..reps {
        let q = [Q0[0] + 1e-9 * k as f64, Q0[1], Q0[2]];
        acc += field(black_box(&q))[0];
    }
    black_box(acc);
    start.elapsed().as_secs_f64() / reps as f64
}

/// Seconds per evaluation of `reps` chained evaluations x ← x + 10⁻⁹ f(x) (over all
/// of them the state moves by less than 10⁻²), from the typical reduced state (the
/// lab frame, if any, at the origin).
fn chained<const N: usize>(field: &impl Fn(&[f64; N]) -> [f64; N], reps: usize) -> f64 {
    let mut x = [0.0; N];
    x[..3].copy_from_slice(&Q0);
    chained_from(field, x, reps)
}

/// The chained cost of the extended non-planar field (the reduced state, swimmer 1's
/// orientation and position: what the non-planar classifier integrates) from the
/// extended state `x0`: the least of five rounds.
pub fn chained_nonplanar(x0: [f64; 18]) -> f64 {
    let ext = cohesion_model::ReconstructedNonPlanar::IDENTICAL;
    let field = |x: &[f64; 18]| {
        let mut f = [0.0; 18];
        ext.eval(0.0, x, &mut f);
        f
    };
    (0..5)
        .map(|_| chained_from(&field, x0, 200_000))
        .fold(f64::INFINITY, f64::min)
}

/// [`chained`] from the state `x`.
fn chained_from<const N: usize>(
    field: &impl Fn(&[f64; N]) -> [f64; N],
    mut x: [f64; N],
    reps: usize,
) -> f64 {
    let start = Instant::now();
    for _ in 0..reps {
        let f = field(black_box(&x));
        for (x, f) in x.iter_mut().zip(f) {
            *x += 1e-9 * f;
        }
    }
    black_box(x);
    start.elapsed().as_secs_f64() / reps as f64
}
