//! `cohesion bench school`: the N-swimmer field of random spherical groups (density
//! 0.05, alignment noise 0.2, seeded) for N = 10² … `--max-swimmers`: the direct sum
//! (evaluations to N = 10⁵, RK4 steps to 10⁴, an N² extrapolation beyond), the FMM
//! at the requested `--accuracy` and Barnes–Hut at θ = 0.3 (to N = 10⁵). Reported:
//! seconds per field evaluation and per RK4 step of `cohesion school` (four
//! evaluations, the projection and the contact event; the start of the run, one
//! evaluation, timed apart; three steps, two at N = 10⁶), the relative L2 error
//! of the induced velocities against the direct sum (all charges to N = 10⁴, 1 000
//! random charges beyond), the FMM's work (M2L translations, direct pairs listed and
//! computed: a pair summed mutually counts once), the peak
//! memory so far, and every time as a ratio to the direct evaluation at N = 10² in
//! this process.

use std::hint::black_box;
use std::time::Instant;

use anyhow::Result;
use cohesion_analysis::{Rk4, Stepper};
use cohesion_model::fmm::{self, FmmParams, FmmSwimmers};
use cohesion_model::nalgebra::Vector3;
use cohesion_model::school::SplitMix64;
use cohesion_model::tree::TreeSwimmers;
use cohesion_model::{Contact, EventFunction, FreeSwimmers, Kernel3d, VectorField};
use rayon::prelude::*;
use serde_json::json;

/// Seconds per call of `f`, repeated for at least half a second.
fn time(f: &dyn Fn()) -> f64 {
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
fn rk4_step(f: &(dyn VectorField + Sync), x: &[f64], steps: usize) -> Result<(f64, f64)> {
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
            anyhow::bail!(
                "bench school: a collision at t = {} in the benchmark group",
                rk.t()
            );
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
fn error(x: &[f64], w: &[Vector3<f64>], sample: Option<usize>) -> f64 {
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
fn tree_induced(x: &[f64], theta: f64) -> Vec<Vector3<f64>> {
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

/// `cohesion bench school`.
pub fn run(min_swimmers: usize, max_swimmers: usize, accuracy: f64) -> Result<()> {
    if !(accuracy.is_finite() && accuracy > 0.0 && accuracy < 1.0) {
        anyhow::bail!("--accuracy must lie in (0, 1), got {accuracy}");
    }
    if max_swimmers < 100 {
        anyhow::bail!("--max-swimmers must be at least 100, got {max_swimmers}");
    }
    let prm = FmmParams::for_accuracy(accuracy);
    let theta = 0.3;
    let mut rows = Vec::new();
    // The baseline: the direct sum at N = 10² (always measured).
    let x100 = cohesion_model::pack(&cohesion_model::school::sphere(100, 0.05, 1.05, 0.2, 1)?);
    let f100 = FreeSwimmers::<Kernel3d, 3>::new(100);
    let b = time(&|| {
        let mut o = vec![0.0; x100.len()];
        f100.eval(0.0, black_box(&x100), &mut o);
    });
    let sizes = [100usize, 1_000, 10_000, 100_000, 1_000_000];
    let mut last_direct: Option<(usize, f64)> = None;
    for &n in sizes
        .iter()
        .filter(|&&n| n >= min_swimmers && n <= max_swimmers)
    {
        eprintln!("bench school: N = {n}");
        let x = cohesion_model::pack(&cohesion_model::school::sphere(n, 0.05, 1.05, 0.2, 1)?);
        let sample = (n > 10_000).then_some(1_000);
        // The direct sum: evaluations to 10⁵ (one takes ~40 s there), RK4 steps to
        // 10⁴; beyond, its N² extrapolation from the largest measured N.
        let direct = (n <= 100_000).then(|| FreeSwimmers::<Kernel3d, 3>::new(n));
        let td = direct.as_ref().map(|f| {
            time(&|| {
                let mut o = vec![0.0; x.len()];
                f.eval(0.0, black_box(&x), &mut o);
            })
        });
        if let Some(t) = td {
            last_direct = Some((n, t));
        }
        let td_extrapolated = match (td, last_direct) {
            (None, Some((m, t))) => Some(t * (n as f64 / m as f64).powi(2)),
            _ => None,
        };
        let steps = if n >= 1_000_000 { 2 } else { 3 };
        let td_step = direct
            .as_ref()
            .filter(|_| n <= 10_000)
            .map(|f| rk4_step(f, &x, steps))
            .transpose()?
            .map(|(_, step)| step);
        let fmm = FmmSwimmers { n, params: prm };
        let start = Instant::now();
        let w = fmm.induced(&x);
        let tf = start.elapsed().as_secs_f64();
        let tf = if tf < 0.5 {
            time(&|| {
                black_box(fmm.induced(black_box(&x)));
            })
        } else {
            tf
        };
        let (tf_start, tf_step) = rk4_step(&fmm, &x, steps)?;
        let ef = error(&x, &w, sample);
        let pos = cohesion_model::fmm::charges(&x).0;
        let (cells, m2l, pairs, computed) = cohesion_model::fmm::census(&pos, &prm);
        let (tt, et) = if n <= 100_000 {
            let tf_tree = TreeSwimmers { n, theta };
            let t = time(&|| {
                let mut o = vec![0.0; x.len()];
                tf_tree.eval(0.0, black_box(&x), &mut o);
            });
            (Some(t), Some(error(&x, &tree_induced(&x, theta), sample)))
        } else {
            (None, None)
        };
        let row = json!({
            "n": n,
            "direct_eval_seconds": td,
            "direct_eval_seconds_extrapolated_n2": td_extrapolated,
            "direct_rk4_step_seconds": td_step,
            "fmm_eval_seconds": tf,
            "fmm_rk4_step_seconds": tf_step,
            "fmm_rk4_start_seconds": tf_start,
            "fmm_rk4_steps_per_minute": 60.0 / tf_step,
            "rk4_steps_timed": steps,
            "rk4_evaluations_per_step": 4,
            "fmm_relative_error": ef,
            "fmm_error_over": if sample.is_some() { "1000 random charges" } else { "all charges" },
            "fmm_cells": cells,
            "fmm_m2l_translations": m2l,
            "fmm_direct_pairs": pairs,
            "fmm_direct_pairs_computed": computed,
            "tree_eval_seconds": tt,
            "tree_relative_error": et,
            "fmm_over_direct": td.map(|d| tf / d),
            "direct_eval_over_n100": td.map(|d| d / b),
            "fmm_eval_over_n100_direct": tf / b,
            "peak_memory_kib": crate::school::peak_memory_kib(),
        });
        eprintln!("{}", serde_json::to_string(&row)?);
        rows.push(row);
    }
    println!(
        "{}",
        serde_json::to_string_pretty(&json!({
            "benchmark": "school",
            "threads": rayon::current_num_threads(),
            "baseline_direct_eval_n100_seconds": b,
            "fmm": {"accuracy": accuracy, "order": prm.order, "theta": prm.theta, "leaf": prm.leaf, "newton": prm.newton},
            "tree_theta": theta,
            "rows": rows,
        }))?
    );
    Ok(())
}

/// `cohesion bench fmm`: the relative L2 error of the FMM's induced velocities (all
/// charges) against the direct sum for degrees p = 2, 4, … 20 at acceptance
/// parameter θ (default: that of `FmmParams::for_accuracy`), leaves as the rule
/// sets them, on two random spheres of 3 000 swimmers (density 0.05, alignment noise
/// 0.2, seeds 1 and 2); with the least-squares fit err ≈ a · b^p over both, and the
/// rule's own bound at each p. The fit is the calibration behind the rule.
pub fn calibrate(theta: Option<f64>) -> Result<()> {
    let rule = FmmParams::for_accuracy(1e-6);
    let theta = theta.unwrap_or(rule.theta);
    if !(theta.is_finite() && theta > 0.0 && theta < 1.0) {
        anyhow::bail!("--theta must lie in (0, 1), got {theta}");
    }
    let n = 3_000;
    let mut groups = Vec::new();
    for seed in [1, 2] {
        groups.push(cohesion_model::pack(&cohesion_model::school::sphere(
            n, 0.05, 1.05, 0.2, seed,
        )?));
    }
    let mut rows = Vec::new();
    let (mut sp, mut sy, mut spp, mut spy, mut m) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for order in (2..=20).step_by(2) {
        let params = FmmParams {
            order,
            theta,
            newton: 2,
            ..rule
        };
        let mut errs = Vec::new();
        for x in &groups {
            let w = FmmSwimmers { n, params }.induced(x);
            let e = error(x, &w, None);
            let (p, y) = (order as f64, e.ln());
            (sp, sy, spp, spy, m) = (sp + p, sy + y, spp + p * p, spy + p * y, m + 1.0);
            errs.push(e);
        }
        eprintln!("bench fmm: p = {order}: errors {errs:?}");
        rows.push(json!({ "order": order, "relative_errors": errs }));
    }
    let slope = (m * spy - sp * sy) / (m * spp - sp * sp);
    let intercept = (sy - slope * sp) / m;
    println!(
        "{}",
        serde_json::to_string_pretty(&json!({
            "benchmark": "fmm",
            "swimmers": n,
            "theta": theta,
            "leaf": rule.leaf,
            "rows": rows,
            "fit": {"a": intercept.exp(), "b": slope.exp(), "form": "error ≈ a · b^p"},
            "rule": {"a": fmm::RULE_PREFACTOR, "b": fmm::RULE_RATE, "form": "smallest p with a · b^p ≤ accuracy"},
        }))?
    );
    Ok(())
}
