//! Reading a bounded non-planar motion off its section points Pₖ (in the
//! S¹-invariants of the 4D reduced space): relative periodic, quasi-periodic (an
//! invariant circle of the return map, `cohesion_analysis::torus`) or bounded.

use cohesion_analysis::{EventRecord, torus};
use cohesion_model::nalgebra::{Matrix3, Rotation3};
use cohesion_model::nonplanar::Invariants;

use super::classification::{
    CIRCLE_ROUGHNESS, DRIFT_TOL, NonPlanarClassification, PERIODIC_TOL, TORUS_TURNS,
};
use super::events::pair_frame;
use crate::MotionClass;

/// Classifies the motion from its section points (module doc of [`super`]).
pub(super) fn classify(sections: &[&EventRecord]) -> NonPlanarClassification {
    let n = sections.len();
    if n < 12 {
        return NonPlanarClassification::new(
            MotionClass::Bounded,
            format!("bounded up to t_max with only {n} returns to the section"),
        );
    }
    let pts: Vec<[f64; 4]> = sections
        .iter()
        .map(|e| Invariants::of(&e.state[..6]).to_array())
        .collect();
    let seps: Vec<f64> = sections
        .iter()
        .map(|e| (e.state[0].powi(2) + e.state[1].powi(2) + e.state[2].powi(2)).sqrt())
        .collect();
    let range = [
        seps.iter().copied().fold(f64::INFINITY, f64::min),
        seps.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ];
    let times: Vec<f64> = sections.iter().map(|e| e.t).collect();
    let (per_return, rate) = lab_rotation(sections, &times);
    let scale = 1.0 + range[1];
    let tail = 10.min(n / 2);
    let errs = repeat_errors(&pts, tail);
    let periodic = |k: usize, err: f64, note: &str| {
        let m = (tail / k).max(1);
        let period = (times[n - 1] - times[n - 1 - k * m]) / m as f64;
        let mut r = NonPlanarClassification::new(
            if k == 1 {
                MotionClass::RelativePeriodic
            } else {
                MotionClass::ComplexRelativePeriodic
            },
            format!(
                "the section point repeats after {k} return(s) to {err:.1e}{note}: a relative periodic orbit of the reduced space"
            ),
        );
        r.returns = Some(k);
        r.period = Some(period);
        r.frequencies = vec![std::f64::consts::TAU / period];
        r
    };
    let strict = errs.iter().find(|(_, e)| *e < PERIODIC_TOL * scale);
    let mut c = if let Some(&(k, e)) = strict {
        periodic(k, e, "")
    } else {
        let v: Vec<Vec<f64>> = pts.iter().map(|p| p.to_vec()).collect();
        let mean_return = (times[n - 1] - times[0]) / (n - 1) as f64;
        let w1 = std::f64::consts::TAU / mean_return;
        let fit = torus::circle_fit(&v);
        let loose = errs
            .iter()
            .copied()
            .filter(|(_, e)| *e < DRIFT_TOL * scale)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        match (fit, loose) {
            (Some(f), _)
                if n >= 30
                    && f.roughness < CIRCLE_ROUGHNESS
                    && f.rotation_number * n as f64 >= TORUS_TURNS =>
            {
                let mut r = NonPlanarClassification::new(
                    MotionClass::QuasiPeriodic,
                    format!(
                        "the section points lie on an invariant circle (roughness {:.1}, rotation number {:.6}, {:.1} turns): a 2-torus of the reduced flow",
                        f.roughness,
                        f.rotation_number,
                        f.rotation_number * n as f64
                    ),
                );
                r.frequencies = vec![w1, f.rotation_number * w1];
                r.rotation_number = Some(f.rotation_number);
                r.roughness = Some(f.roughness);
                r
            }
            (_, Some((k, e))) => periodic(
                k,
                e,
                " (a slow drift along the family at the integration tolerance; a smaller rtol sharpens it)",
            ),
            (fit, None) => {
                let mut r = NonPlanarClassification::new(
                    MotionClass::Bounded,
                    format!(
                        "bounded, neither periodic nor on a smooth invariant circle after {n} returns"
                    ),
                );
                r.frequencies = vec![w1];
                r.roughness = fit.map(|f| f.roughness);
                r
            }
        }
    };
    c.lab_rotation_per_return = Some(per_return);
    c.lab_rotation_rate = Some(rate);
    c.separation_range = Some(range);
    c
}

/// The mean rotation of the pair's frame per return and per unit time. The pair's
/// frame (swimmer 1's axis, the direction of swimmer 2's centre across it, their cross
/// product) in the lab is independent of the S¹ gauge of the body frame, so for a
/// relative periodic orbit its rotation per period is the screw's.
fn lab_rotation(sections: &[&EventRecord], times: &[f64]) -> (f64, f64) {
    let n = times.len();
    let frames: Vec<Matrix3<f64>> = sections.iter().map(|e| pair_frame(&e.state)).collect();
    let angles: Vec<f64> = frames
        .windows(2)
        .map(|w| Rotation3::from_matrix_unchecked(w[1] * w[0].transpose()).angle())
        .collect();
    let per_return = angles.iter().sum::<f64>() / angles.len() as f64;
    let rate = angles.iter().sum::<f64>() / (times[n - 1] - times[0]);
    (per_return, rate)
}

/// err[k − 1] = (k, the largest |P_i − P_{i+k}| over the last `tail` returns), for
/// k = 1..8 as far as the points reach.
fn repeat_errors(pts: &[[f64; 4]], tail: usize) -> Vec<(usize, f64)> {
    let n = pts.len();
    let dist = |a: &[f64; 4], b: &[f64; 4]| {
        a.iter()
            .zip(b)
            .map(|(p, q)| (p - q).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    (1..=8usize)
        .take_while(|&k| n >= k + tail)
        .map(|k| {
            let e = (n - tail - k..n - k)
                .map(|i| dist(&pts[i], &pts[i + k]))
                .fold(0.0, f64::max);
            (k, e)
        })
        .collect()
}
