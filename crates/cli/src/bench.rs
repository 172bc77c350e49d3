//! `cohesion bench`: speed measurements reported as ratios against a baseline run in
//! the same process (the cost of one reduced-field evaluation).
//!
//! `cohesion bench phase` sweeps the Δθ = 0 diagram on an n × n grid over
//! [−5, 5]² in memory (no files) on all cores, as `cohesion phase` does (one
//! configuration per symmetry orbit classified, the others filled; `--no-symmetry`
//! classifies all), and reports configurations per second, field evaluations, and
//! the share of the CPU time spent evaluating the reduced field (evaluations ×
//! baseline cost / (wall time × threads)), and the same share of the process's CPU
//! time over the sweep (`cpu_seconds`: the measure that holds when other processes
//! share the cores, and wall time × threads does not). The baseline cost is measured
//! two ways ([`crate::fieldcost`]): chained, the cost inside an integrator, for the
//! shares, and independent, the field's throughput, for the lower bounds.

use std::hint::black_box;

use crate::benchgrid::check_points;
use std::time::Instant;

use crate::fieldcost::FieldCost;
use anyhow::Result;
use cohesion_model::ModelKind;
use rayon::prelude::*;
use serde_json::json;

use cohesion_studies::ClassifyOptions;

/// Arguments of `cohesion bench`.
#[derive(Clone, Debug, clap::Args)]
pub struct BenchArgs {
    /// What to measure: `phase` (the Δθ = 0 diagram), `volume` (n × n × m voxels),
    /// `orbit` (refine the Fig. 8c braid, then continue a family of 100 orbits) or
    /// `nonplanar` (an n × n (Δx, Δy) slice at Δα = Δβ = −15°, 3d), `school` (field
    /// evaluations and RK4 steps by direct sum, FMM and tree, N = 10² … 10⁶, 3d) or
    /// `fmm` (the FMM's error against the direct sum for degrees p = 2 … 20: the
    /// calibration of its accuracy rule).
    #[arg(default_value = "phase")]
    pub what: String,
    /// Model.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Grid points per axis in (Δx, Δy).
    #[arg(long, default_value_t = 201)]
    pub n: usize,
    /// Δθ slices for `volume` (over [−π/2, π/2]).
    #[arg(long, default_value_t = 25)]
    pub m: usize,
    /// `school`: the largest group (10² … 10⁶ swimmers, by decades).
    #[arg(long, default_value_t = 100_000)]
    pub max_swimmers: usize,
    /// `school`: the smallest group (the baseline is the direct sum at 10² either way).
    #[arg(long, default_value_t = 100)]
    pub min_swimmers: usize,
    /// `school`: the FMM's requested relative accuracy.
    #[arg(long, default_value_t = 1e-6)]
    pub accuracy: f64,
    /// `fmm`: the acceptance parameter θ (default: the accuracy rule's).
    #[arg(long)]
    pub theta: Option<f64>,
    /// JSON on stdout: what every benchmark prints anyway (accepted for uniformity).
    #[arg(long)]
    pub json: bool,
    /// `phase`, `volume`: classify every configuration (by default one per symmetry
    /// orbit is classified and the rest filled, as `cohesion phase` does).
    #[arg(long)]
    pub no_symmetry: bool,
}

/// `cohesion bench`: the measurements are printed as one JSON document on stdout
/// (with or without `--json`: a benchmark's output is its data).
pub fn run(a: &BenchArgs) -> Result<()> {
    if a.n < 2 || a.m < 1 {
        anyhow::bail!("--n must be at least 2 and --m at least 1");
    }
    match a.what.as_str() {
        "school" => crate::schoolbench::run(a.min_swimmers, a.max_swimmers, a.accuracy),
        "fmm" => crate::schoolbench::calibrate(a.theta),
        "orbit" => orbit(a, FieldCost::measure(a.model).independent),
        "nonplanar" => nonplanar(a, FieldCost::measure(ModelKind::ThreeD)),
        "phase" | "volume" => crate::benchgrid::grid(
            &crate::benchgrid::Grid {
                what: &a.what,
                model: a.model,
                n: a.n,
                m: a.m,
                symmetry: !a.no_symmetry,
            },
            FieldCost::measure(a.model),
        ),
        other => anyhow::bail!(
            "unknown benchmark {other:?} (phase, volume, orbit, nonplanar, school or fmm)"
        ),
    }
}

/// `cohesion bench orbit`: refine the Fig. 8c braid (an oscillation for rings, whose
/// family is benchmarked over fewer members: a ring orbit costs ~1 s), then continue
/// its family; the baseline is one reduced-field evaluation.
fn orbit(a: &BenchArgs, t_eval: f64) -> Result<()> {
    let (guess, points) = match a.model {
        ModelKind::Ring => ([2.0, 0.3, 0.0], 20),
        _ => ([1.0, 1.0, 0.0], 100),
    };
    let start = Instant::now();
    let r = cohesion_studies::orbit::refine_model(a.model, guess, &Default::default())?;
    let refine = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let fo = cohesion_studies::orbit::FamilyOptions::with_points(points);
    let members = cohesion_studies::orbit::family_model(a.model, guess, &fo)?.members;
    let fam = start.elapsed().as_secs_f64();
    crate::json::print_json(&json!({
        "benchmark": "orbit",
        "model": a.model,
        "field_evaluation_ns": t_eval * 1e9,
        "refine_seconds": refine,
        "refine_over_field_evaluation": refine / t_eval,
        "newton_residual_history": r.residual_history,
        "family_members": members.len(),
        "family_seconds": fam,
        "family_seconds_per_member": fam / members.len().max(1) as f64,
    }))
}

/// `cohesion bench nonplanar`: the (Δx, Δy) ∈ [−3, 3]² slice at Δz = 0,
/// Δα = Δβ = −15° (the Fig. 15b angles), classified in memory on all cores. The
/// baselines, measured in this process, are one evaluation of the non-planar field
/// (independent: its throughput) and one of the extended field that the classifier
/// integrates, chained as inside the integrator ([`crate::fieldcost`]); the field's
/// share is costed with the second, as for `phase`. The configurations of the grid
/// that lie in a plane (Δx = 0, on an odd grid) go to the planar classifier, and
/// their evaluations are costed as the planar field's (`planar`).
fn nonplanar(a: &BenchArgs, planar: FieldCost) -> Result<()> {
    check_points(a.n, a.m, 1, 5)?;
    let reps = 2_000_000;
    let x = cohesion_studies::classify::nonplanar::paper_state([1.5, 1.0, 0.0, -15.0, -15.0])?;
    let start = Instant::now();
    let mut acc = 0.0;
    for k in 0..reps {
        let mut y = x;
        y[0] += 1e-9 * k as f64;
        acc += cohesion_model::NonPlanarPair::IDENTICAL.field(black_box(&y))[0];
    }
    black_box(acc);
    let t_eval = start.elapsed().as_secs_f64() / reps as f64;
    let t_chained =
        crate::fieldcost::chained_nonplanar(cohesion_studies::classify::nonplanar::extended(x));
    let axis: Vec<f64> = (0..a.n)
        .map(|k| -3.0 + 6.0 * k as f64 / (a.n - 1) as f64)
        .collect();
    let points: Vec<[f64; 5]> = axis
        .iter()
        .flat_map(|&px| axis.iter().map(move |&py| [px, py, 0.0, -15.0, -15.0]))
        .collect();
    let (start, cpu_start) = (Instant::now(), crate::benchgrid::process_cpu_seconds());
    let [spatial, in_plane, planar_points] = nonplanar_evaluations(&points);
    let wall = start.elapsed().as_secs_f64();
    let cpu = crate::benchgrid::process_cpu_seconds() - cpu_start;
    let threads = rayon::current_num_threads();
    let costed = spatial as f64 * t_chained + in_plane as f64 * planar.chained;
    let bound = spatial as f64 * t_eval + in_plane as f64 * planar.independent;
    let out = json!({
        "benchmark": "nonplanar",
        "configurations": points.len(),
        "planar_configurations": planar_points,
        "threads": threads,
        "wall_seconds": wall,
        "configurations_per_second": points.len() as f64 / wall,
        "nonplanar_field_evaluation_ns": t_eval * 1e9,
        "planar_field_evaluation_ns": planar.independent * 1e9,
        "nonplanar_over_planar_field": t_eval / planar.independent,
        "reconstruction_chained_ns": t_chained * 1e9,
        "field_evaluations": spatial + in_plane,
        "planar_field_evaluations": in_plane,
        "field_share_of_cpu_time": costed / (wall * threads as f64),
        "cpu_seconds": cpu,
        "field_share_of_process_cpu_time": costed / cpu,
        "field_share_of_process_cpu_time_throughput_bound": bound / cpu,
        "seconds_per_configuration_over_field_evaluation": (wall * threads as f64 / points.len() as f64) / t_eval,
    });
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}

/// Classifies the non-planar `points` on all cores: the field evaluations of the
/// non-planar classifications, those of the configurations that lie in a plane
/// (classified as planar), and the number of the latter.
fn nonplanar_evaluations(points: &[[f64; 5]]) -> [usize; 3] {
    let opts = ClassifyOptions::default();
    points
        .par_iter()
        .map(|&p| {
            let c = cohesion_studies::classify::nonplanar::paper_state(p)
                .and_then(|x| cohesion_studies::classify::nonplanar::classify_nonplanar(x, &opts));
            match c {
                Ok(c) if c.planar => [0, c.evaluations, 1],
                Ok(c) => [c.evaluations, 0, 0],
                Err(_) => [0; 3],
            }
        })
        .reduce(|| [0; 3], |a, b| [a[0] + b[0], a[1] + b[1], a[2] + b[2]])
}
