//! The school benchmark proper ([`bench_school`]).

use std::hint::black_box;
use std::time::Instant;

use cohesion_model::fmm::{FmmParams, FmmSwimmers};
use cohesion_model::tree::TreeSwimmers;
use cohesion_model::{FreeSwimmers, Kernel3d, VectorField};

use super::measure::{error, rk4_step, time, tree_induced};
use super::observer::BenchObserver;
use super::rows::{FmmSettings, SchoolBench, SchoolBenchRow};
use crate::budget::Budget;
use crate::error::{Result, StudyError, at_least};

/// The random ball of the benchmark.
pub(super) fn group(n: usize, seed: u64) -> Result<Vec<f64>> {
    Ok(cohesion_model::pack(&cohesion_model::school::sphere(
        n, 0.05, 1.05, 0.2, seed,
    )?))
}

/// The largest group of the benchmark.
pub const MAX_SWIMMERS: usize = 1_000_000;
/// Bytes per swimmer of the benchmark at its largest size, about (the FMM's tree and
/// the RK4 stages).
pub const BYTES_PER_SWIMMER: u128 = 4096;

/// Runs the school benchmark for the sizes 10², 10³, … 10⁶ within
/// `min_swimmers..=max_swimmers` (`max_swimmers` within 100..=[`MAX_SWIMMERS`],
/// `min_swimmers` at most `max_swimmers`) with the FMM at `accuracy` (in (0, 1)); the
/// largest size's memory is checked against `budget` first.
pub fn bench_school(
    min_swimmers: usize,
    max_swimmers: usize,
    accuracy: f64,
    budget: Budget,
    observer: &mut dyn BenchObserver,
) -> Result<SchoolBench> {
    if !(accuracy.is_finite() && accuracy > 0.0 && accuracy < 1.0) {
        return Err(StudyError::invalid("accuracy", accuracy, "in (0, 1)"));
    }
    at_least("max_swimmers", max_swimmers, 100)?;
    if max_swimmers > MAX_SWIMMERS {
        return Err(StudyError::TooLarge {
            option: "max_swimmers",
            value: max_swimmers.to_string(),
            requested: max_swimmers as u128,
            unit: "swimmers (the benchmark's sizes are 10² … 10⁶)",
            limit: MAX_SWIMMERS as u128,
        });
    }
    if min_swimmers > max_swimmers {
        return Err(StudyError::invalid(
            "min_swimmers",
            min_swimmers,
            format!("at most --max-swimmers ({max_swimmers})"),
        ));
    }
    budget.check(
        "max_swimmers",
        max_swimmers,
        max_swimmers as u128,
        BYTES_PER_SWIMMER,
    )?;
    let prm = FmmParams::for_accuracy(accuracy);
    let theta = 0.3;
    let mut rows = Vec::new();
    // The baseline: the direct sum at N = 10² (always measured).
    let x100 = group(100, 1)?;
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
        observer.size(n);
        let row = measure(n, prm, theta, b, &mut last_direct, observer)?;
        observer.row(&row);
        rows.push(row);
    }
    Ok(SchoolBench {
        benchmark: "school".into(),
        threads: rayon::current_num_threads(),
        baseline_direct_eval_n100_seconds: b,
        fmm: FmmSettings {
            accuracy,
            order: prm.order,
            theta: prm.theta,
            leaf: prm.leaf,
            newton: prm.newton,
        },
        tree_theta: theta,
        rows,
    })
}

/// The measurements at size `n` (`b`: the baseline; `last_direct`: the largest
/// direct evaluation measured so far, for the extrapolation). One long function:
/// the measurements in the order of the row.
fn measure(
    n: usize,
    prm: FmmParams,
    theta: f64,
    b: f64,
    last_direct: &mut Option<(usize, f64)>,
    observer: &dyn BenchObserver,
) -> Result<SchoolBenchRow> {
    let x = group(n, 1)?;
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
        *last_direct = Some((n, t));
    }
    let td_extrapolated = match (td, *last_direct) {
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
    let fmm = FmmSwimmers::new(n, prm);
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
        let tf_tree = TreeSwimmers::new(n, theta);
        let t = time(&|| {
            let mut o = vec![0.0; x.len()];
            tf_tree.eval(0.0, black_box(&x), &mut o);
        });
        (Some(t), Some(error(&x, &tree_induced(&x, theta), sample)))
    } else {
        (None, None)
    };
    Ok(SchoolBenchRow {
        n,
        direct_eval_seconds: td,
        direct_eval_seconds_extrapolated_n2: td_extrapolated,
        direct_rk4_step_seconds: td_step,
        fmm_eval_seconds: tf,
        fmm_rk4_step_seconds: tf_step,
        fmm_rk4_start_seconds: tf_start,
        fmm_rk4_steps_per_minute: 60.0 / tf_step,
        rk4_steps_timed: steps,
        rk4_evaluations_per_step: 4,
        fmm_relative_error: ef,
        fmm_error_over: if sample.is_some() {
            "1000 random charges"
        } else {
            "all charges"
        }
        .into(),
        fmm_cells: cells,
        fmm_m2l_translations: m2l,
        fmm_direct_pairs: pairs,
        fmm_direct_pairs_computed: computed,
        tree_eval_seconds: tt,
        tree_relative_error: et,
        fmm_over_direct: td.map(|d| tf / d),
        direct_eval_over_n100: td.map(|d| d / b),
        fmm_eval_over_n100_direct: tf / b,
        peak_memory_kib: observer.peak_memory_kib(),
    })
}
