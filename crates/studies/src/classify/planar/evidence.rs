//! The lab-frame evidence of a periodic orbit and its final class (criteria 5 of the
//! module doc of [`super`]).

use cohesion_analysis::{IntegrateOptions, Sampling, Trajectory, integrate};
use cohesion_model::pair::wrap_angle;
use cohesion_model::reconstruction::lab;
use cohesion_model::{PairModel, ReconstructedPair};

use super::classification::Classification;
use crate::classify::options::solver;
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

/// The map of the extended states of the first period onto the second: x ↦ the
/// state x moved by the drift over one period, given the state `end` reached at T,
/// with swimmer 1 at heading θ₁(T) and position **X**₁(T) (both zero at t = 0). On a
/// relative periodic orbit, x(T + t) is this image of x(t): the reduced state
/// repeats, θ₁ gains θ₁(T), **X**₁ is rotated by it and moved by **X**₁(T) (the group
/// action of SE(2); module doc of [`cohesion_model::reconstruction`]).
fn drift(end: &[f64]) -> impl Fn(&[f64]) -> [f64; 6] + '_ {
    let (s, c) = end[3].sin_cos();
    move |x| {
        [
            x[0],
            x[1],
            x[2],
            end[3] + x[3],
            end[4] + c * x[4] - s * x[5],
            end[5] + s * x[4] + c * x[5],
        ]
    }
}

/// Lab-frame evidence over two periods and the final class of a periodic orbit: the
/// motion is integrated over one period, the second is its image under the drift.
pub(super) fn evidence<P: PairModel>(
    model: P,
    q0: [f64; 3],
    period: f64,
    crossings: Vec<f64>,
    residual: f64,
    why: &str,
    o: &ClassifyOptions,
) -> Result<Classification> {
    let ext = ReconstructedPair::new(model);
    let n = o.samples_per_period;
    let mut s = solver::<6>(o.rtol)?;
    let tr = integrate(
        &ext,
        &mut s,
        0.0,
        &[q0[0], q0[1], q0[2], 0.0, 0.0, 0.0],
        period,
        &[],
        IntegrateOptions {
            max_steps: 2_000_000,
            sampling: Sampling::Every(period / n as f64),
        },
    )?;
    let evaluations = tr.stats.evaluations;
    let first: Vec<[f64; 6]> = (0..tr.len()).map(|k| lab(tr.state(k))).collect();
    let at_period = first.len() - 1;
    let (l0, l1) = (first[0], first[at_period]);
    let windings = [
        (l1[2] - l0[2]) / std::f64::consts::TAU,
        (l1[5] - l0[5]) / std::f64::consts::TAU,
    ];
    let rotation = wrap_angle(l1[2] - l0[2]);
    let translation = [l1[0] - l0[0], l1[1] - l0[1]];
    let reversals = heading_reversals(model, &tr, at_period);
    // The swimmers' paths over two periods: the second is the first moved by the
    // drift over one period.
    let moved = drift(tr.final_state());
    let second = (1..tr.len()).map(|k| lab(&moved(tr.state(k))));
    let mut paths: [Vec<(f64, f64)>; 2] =
        std::array::from_fn(|_| Vec::with_capacity(2 * first.len()));
    for l in first.iter().copied().chain(second) {
        paths[0].push((l[0], l[1]));
        paths[1].push((l[3], l[4]));
    }
    let (self_intersections, mutual) =
        crate::classify::geometry::path_crossings(&paths[0], &paths[1]);
    let translating = rotation.abs() <= o.rotation_tol;
    let (class, what) = if translating {
        if self_intersections.iter().any(|&c| c > 0) {
            (
                MotionClass::ComplexBraid,
                "translating, a swimmer's path crosses itself",
            )
        } else {
            (MotionClass::Braid, "translating")
        }
    } else if reversals.iter().all(|&r| r > 0) {
        (
            MotionClass::ComplexOrbit,
            "rotating, dθ/dt changes sign for each swimmer",
        )
    } else {
        (MotionClass::Orbit, "rotating")
    };
    let reason = format!("periodic ({why}), {what}");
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
        reason,
        cycle: None,
    })
}

#[cfg(test)]
mod tests {
    use super::drift;
    use crate::ClassifyOptions;
    use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
    use cohesion_model::reconstruction::lab;
    use cohesion_model::{Kernel3d, PlanarPair, ReconstructedPair};

    /// The second period mapped by the drift equals the second period integrated (an
    /// independent computation, at a tighter tolerance), for the Fig. 8c braid and a
    /// complex braid and a rotating orbit of the Δθ = 0.7 slice.
    #[test]
    fn the_drift_maps_the_first_period_onto_the_second() {
        let pair = PlanarPair::<Kernel3d>::new();
        for q0 in [[1.0, 1.0, 0.0], [-1.0, 0.75, 0.0], [-0.6, 1.4, 0.7]] {
            // The period at the tolerance of the check (the map is exact for the exact
            // period; an error δT in it moves the second period by about |v| δT).
            let o = ClassifyOptions {
                rtol: 1e-13,
                ..ClassifyOptions::default()
            };
            let c = super::super::classify_pair(&pair, q0, &o).unwrap();
            let period = c.period.expect("periodic");
            let mut s = Dop853::with_tolerances(1e-13, 1e-15).unwrap();
            let n = 64;
            let x0 = [q0[0], q0[1], q0[2], 0.0, 0.0, 0.0];
            let opts = IntegrateOptions {
                max_steps: 1_000_000,
                sampling: Sampling::Every(period / n as f64),
            };
            let ext = ReconstructedPair::new(pair);
            let tr = integrate(&ext, &mut s, 0.0, &x0, 2.0 * period, &[], opts).unwrap();
            assert!(tr.len() > 2 * n);
            let end = tr.state(n);
            let scale = 1.0 + end[4].hypot(end[5]);
            let moved = drift(end);
            for k in 0..=n {
                let (mapped, integrated) = (lab(&moved(tr.state(k))), lab(tr.state(n + k)));
                for (a, b) in mapped.iter().zip(integrated) {
                    assert!((a - b).abs() < 1e-8 * scale, "{q0:?} k = {k}: {a} vs {b}");
                }
            }
        }
    }
}
