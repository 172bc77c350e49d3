//! The lab-frame evidence of a periodic orbit and its final class (criteria 5 of the
//! module doc of [`super`]).

use cohesion_analysis::{IntegrateOptions, Sampling, Trajectory, integrate};
use cohesion_model::pair::wrap_angle;
use cohesion_model::{PairModel, ReconstructedPair};

use super::classification::{Classification, solver};
use crate::error::Result;
use crate::{ClassifyOptions, MotionClass};

/// Sign changes of dθ/dt of each swimmer (from the kinematics) over the samples
/// `0..=last` of `tr`.
fn heading_reversals<P: PairModel>(model: P, tr: &Trajectory, last: usize) -> [usize; 2] {
    let mut reversals = [0usize; 2];
    let mut previous = [0.0f64; 2];
    for k in 0..=last {
        let x = tr.state(k);
        let kin = model.kinematics(&[x[0], x[1], x[2]]);
        for (i, w) in [kin.omega1, kin.omega2].into_iter().enumerate() {
            if w.abs() > 1e-12 {
                if previous[i] != 0.0 && (w > 0.0) != (previous[i] > 0.0) {
                    reversals[i] += 1;
                }
                previous[i] = w;
            }
        }
    }
    reversals
}

/// Lab-frame evidence over two periods and the final class of a periodic orbit.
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
    let tr = integrate(
        &ext,
        &mut s,
        0.0,
        &[q0[0], q0[1], q0[2], 0.0, 0.0, 0.0],
        2.0 * period,
        &[],
        IntegrateOptions {
            max_steps: 2_000_000,
            sampling: Sampling::Every(period / n as f64),
        },
    )?;
    let evaluations = tr.stats.evaluations;
    let lab: Vec<[f64; 6]> = (0..tr.len())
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
    let reversals = heading_reversals(model, &tr, at_period);
    // The swimmers' paths over two periods.
    let mut paths: [Vec<(f64, f64)>; 2] = std::array::from_fn(|_| Vec::with_capacity(lab.len()));
    for l in &lab {
        paths[0].push((l[0], l[1]));
        paths[1].push((l[3], l[4]));
    }
    let (self_intersections, mutual) =
        crate::classify::geometry::path_crossings(&paths[0], &paths[1]);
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
