//! The lab-frame evidence of a periodic orbit and its final class (criteria 5 of the
//! module doc of [`super`]).

use cohesion_analysis::integrate_samples;
use cohesion_model::pair::wrap_angle;
use cohesion_model::{PairModel, ReconstructedPair};

use super::classification::{Classification, solver};
use crate::error::Result;
use crate::{ClassifyOptions, MotionClass};

/// The lab frame over the second period: the samples of the first, `first` (after
/// t = 0), moved by the drift over one period, the lab state `end` at T. The reduced
/// state is periodic and the reconstruction equation left-invariant, so
/// g(t + T) = g(T) g(t): each centre **X**(t + T) = **X**₁(T) + R(θ₁(T)) **X**(t),
/// each heading θ(t + T) = θ₁(T) + θ(t) (module doc of
/// [`cohesion_model::reconstruction`]).
fn second_period<'a>(
    first: &'a [[f64; 6]],
    end: &'a [f64; 6],
) -> impl Iterator<Item = [f64; 6]> + 'a {
    let (s, c) = end[2].sin_cos();
    let moved = move |x: f64, y: f64| (end[0] + c * x - s * y, end[1] + s * x + c * y);
    first.iter().map(move |l| {
        let ((x1, y1), (x2, y2)) = (moved(l[0], l[1]), moved(l[3], l[4]));
        [x1, y1, end[2] + l[2], x2, y2, end[2] + l[5]]
    })
}

/// Lab-frame evidence over two periods and the final class of a periodic orbit: one
/// period integrated, the second its image under the drift ([`second_period`]).
pub(super) fn evidence<P: PairModel>(
    model: P,
    q0: [f64; 3],
    period: f64,
    crossings: Vec<f64>,
    residual: f64,
    o: &ClassifyOptions,
) -> Result<Classification> {
    let ext = ReconstructedPair::new(model);
    let n = o.samples_per_period;
    let mut s = solver(o)?;
    // The step control aims at 2T, as when the second period was integrated too.
    let tr = integrate_samples(
        &ext,
        &mut s,
        (0.0, &[q0[0], q0[1], q0[2], 0.0, 0.0, 0.0]),
        2.0 * period,
        (period / n as f64, n),
        2_000_000,
    )?;
    let evaluations = tr.stats.evaluations;
    let mut lab: Vec<[f64; 6]> = (0..tr.len())
        .map(|k| cohesion_model::reconstruction::lab(tr.state(k)))
        .collect();
    let at_period = n.min(lab.len() - 1);
    let (l0, l1) = (lab[0], lab[at_period]);
    let windings = [
        (l1[2] - l0[2]) / std::f64::consts::TAU,
        (l1[5] - l0[5]) / std::f64::consts::TAU,
    ];
    let rotation = wrap_angle(l1[2] - l0[2]);
    let translation = [l1[0] - l0[0], l1[1] - l0[1]];
    let second: Vec<[f64; 6]> = second_period(&lab[1..=at_period], &l1).collect();
    lab.extend(second);
    // dθ/dt of each swimmer from the kinematics, over one period.
    let field = model;
    let mut reversals = [0usize; 2];
    let mut last = [0.0f64; 2];
    for k in 0..=at_period {
        let x = tr.state(k);
        let kin = field.kinematics(&[x[0], x[1], x[2]]);
        for (i, w) in [kin.omega1, kin.omega2].into_iter().enumerate() {
            if w.abs() > 1e-12 {
                if last[i] != 0.0 && (w > 0.0) != (last[i] > 0.0) {
                    reversals[i] += 1;
                }
                last[i] = w;
            }
        }
    }
    let path =
        |i: usize| -> Vec<(f64, f64)> { lab.iter().map(|l| (l[3 * i], l[3 * i + 1])).collect() };
    let self_intersections = [
        crate::classify::geometry::self_intersections(&path(0)),
        crate::classify::geometry::self_intersections(&path(1)),
    ];
    let mutual = crate::classify::geometry::crossings_between(&path(0), &path(1));
    let translating = rotation.abs() <= o.rotation_tol;
    let (class, reason) = if translating {
        if self_intersections.iter().any(|&c| c > 0) {
            (
                MotionClass::ComplexBraid,
                "periodic (two returns to a reversor's fixed set), translating, a swimmer's path crosses itself",
            )
        } else {
            (
                MotionClass::Braid,
                "periodic (two returns to a reversor's fixed set), translating",
            )
        }
    } else if reversals.iter().all(|&r| r > 0) {
        (
            MotionClass::ComplexOrbit,
            "periodic (two returns to a reversor's fixed set), rotating, dθ/dt changes sign for each swimmer",
        )
    } else {
        (
            MotionClass::Orbit,
            "periodic (two returns to a reversor's fixed set), rotating",
        )
    };
    Ok(Classification {
        class,
        t_event: crossings.last().copied(),
        period: Some(period),
        crossings,
        windings: Some(windings),
        rotation: Some(rotation),
        translation: Some(translation),
        self_intersections: Some(self_intersections),
        heading_reversals: Some(reversals),
        mutual_crossings: Some(mutual),
        residual,
        evaluations,
        reason: reason.to_string(),
    })
}
