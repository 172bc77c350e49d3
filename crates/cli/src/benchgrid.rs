//! `cohesion bench phase|volume`: the Δθ = 0 diagram on an n × n grid over [−5, 5]²,
//! or n × n × m voxels over [−3, 3]² × [−π/2, π/2], classified in memory on all cores
//! by the studies' sweep engine, with the symmetry reduction of `cohesion phase`
//! unless `--no-symmetry` (`cohesion_studies::sweep::symmetry`). The axes are the
//! studies' [`Axis`] values, symmetric about 0 to the bit, so every image is found.

use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::Instant;

use crate::fieldcost::FieldCost;
use anyhow::Result;
use serde_json::json;

use crate::counted::{Counted, Counts};
use cohesion_studies::classify::classify_pair;
use cohesion_studies::sweep::symmetry::PlanarOrbits;
use cohesion_studies::sweep::{Axis, Discard, SweepOptions, sweep, sweep_orbits};
use cohesion_studies::{ClassifyOptions, Silent};

/// What `cohesion bench phase|volume` measures (the flags of `cohesion bench`).
pub struct Grid<'a> {
    /// `phase` or `volume`.
    pub what: &'a str,
    /// The model.
    pub model: cohesion_model::ModelKind,
    /// Points per axis (Δx, Δy).
    pub n: usize,
    /// Δθ slices of the volume.
    pub m: usize,
    /// One configuration per symmetry orbit classified, the rest filled.
    pub symmetry: bool,
}

/// The CPU time of the process so far, all threads (`CLOCK_PROCESS_CPUTIME_ID`).
pub fn process_cpu_seconds() -> f64 {
    let t = rustix::time::clock_gettime(rustix::time::ClockId::ProcessCPUTime);
    t.tv_sec as f64 + 1e-9 * t.tv_nsec as f64
}

/// Refuses, before any work, a grid of `n × n × slices` points of `dim` numbers
/// that does not fit in the memory budget (`docs/cli.md`, "Limits"), naming `--n`
/// or `--m`.
pub fn check_points(n: usize, m: usize, slices: usize, dim: u128) -> Result<()> {
    let points = (n as u128)
        .saturating_mul(n as u128)
        .saturating_mul(slices as u128);
    let (option, value) = if slices > 1 && m > n {
        ("m", m)
    } else {
        ("n", n)
    };
    crate::limits::budget()
        .check(option, value, points, dim * 8)
        .map_err(crate::flags::to_cli)
}

/// The points of the benchmark grid, Δθ outermost, then Δx, then Δy.
fn points(a: &Grid) -> Vec<[f64; 3]> {
    let half = if a.what == "volume" { 3.0 } else { 5.0 };
    let axis = Axis::new(-half, half, a.n).values();
    let thetas = if a.what == "phase" || a.m == 1 {
        vec![0.0]
    } else {
        let h = std::f64::consts::FRAC_PI_2;
        Axis::new(-h, h, a.m).values()
    };
    let mut points = Vec::with_capacity(thetas.len() * axis.len() * axis.len());
    for &t in &thetas {
        for &x in &axis {
            for &y in &axis {
                points.push([x, y, t]);
            }
        }
    }
    points
}

/// Runs the benchmark and prints its JSON; `cost` is that of one reduced-field
/// evaluation measured in this process.
pub fn grid(a: &Grid, cost: FieldCost) -> Result<()> {
    let slices = if a.what == "volume" { a.m } else { 1 };
    check_points(a.n, a.m, slices, 3)?;
    let points = points(a);
    let opts = ClassifyOptions::default();
    let evaluations = AtomicUsize::new(0);
    let calls: [AtomicU64; 3] = Default::default();
    let job = |q: &[f64; 3]| {
        let before = Counts::of_this_thread();
        let c =
            cohesion_studies::with_pair!(a.model, pair => classify_pair(&Counted(pair), *q, &opts));
        let n = Counts::of_this_thread().since(before);
        for (total, n) in calls
            .iter()
            .zip([n.field, n.field_and_kinematics, n.kinematics])
        {
            total.fetch_add(n, Ordering::Relaxed);
        }
        if let Ok(c) = &c {
            evaluations.fetch_add(c.evaluations, Ordering::Relaxed);
        }
        c
    };
    let so = SweepOptions::default();
    let (start, cpu_start) = (Instant::now(), process_cpu_seconds());
    let result = if a.symmetry {
        let orbits = PlanarOrbits::new(a.model, &points);
        sweep_orbits(&points, &orbits, job, &so, &Silent, &Discard)?
    } else {
        sweep(&points, job, &so, &Silent, &Discard)?
    };
    let wall = start.elapsed().as_secs_f64();
    let cpu = process_cpu_seconds() - cpu_start;
    let threads = so.threads.unwrap_or_else(rayon::current_num_threads);
    let evals = evaluations.into_inner();
    let [field, field_and_kinematics, kinematics] = calls.map(AtomicU64::into_inner);
    let calls = Counts {
        field,
        field_and_kinematics,
        kinematics,
    };
    crate::json::print_json(&json!({
        "benchmark": a.what,
        "model": a.model,
        "configurations": points.len(),
        "classified": result.computed,
        "symmetry": a.symmetry,
        "threads": threads,
        "wall_seconds": wall,
        "configurations_per_second": points.len() as f64 / wall,
        "field_evaluation_ns": cost.independent * 1e9,
        "field_evaluation_chained_ns": cost.chained * 1e9,
        "reconstruction_chained_ns": cost.reconstruction * 1e9,
        "kinematics_chained_ns": cost.kinematics * 1e9,
        "field_evaluations": evals,
        "model_calls": {
            "field": calls.field,
            "field_and_kinematics": calls.field_and_kinematics,
            "kinematics": calls.kinematics,
        },
        "field_share_of_cpu_time": cost.seconds(calls) / (wall * threads as f64),
        "cpu_seconds": cpu,
        "field_share_of_process_cpu_time": cost.seconds(calls) / cpu,
        "field_share_of_process_cpu_time_throughput_bound": cost.seconds_throughput_bound(calls) / cpu,
        "seconds_per_configuration_over_field_evaluation": (wall * threads as f64 / result.computed.max(1) as f64) / cost.independent,
    }))
}
