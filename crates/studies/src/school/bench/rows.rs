//! The results of the school benchmark.

/// The FMM's parameters of a benchmark.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FmmSettings {
    /// The requested relative accuracy.
    pub accuracy: f64,
    /// Expansion degree p.
    pub order: usize,
    /// Acceptance parameter θ.
    pub theta: f64,
    /// Largest number of charges in a leaf.
    pub leaf: usize,
    /// Newton steps of 1/r in the direct sums.
    pub newton: usize,
}

/// The measurements at one group size.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SchoolBenchRow {
    /// Group size.
    pub n: usize,
    /// Seconds per direct evaluation (to N = 10⁵).
    pub direct_eval_seconds: Option<f64>,
    /// Beyond: the N² extrapolation from the largest measured N.
    pub direct_eval_seconds_extrapolated_n2: Option<f64>,
    /// Seconds per RK4 step on the direct sum (to N = 10⁴).
    pub direct_rk4_step_seconds: Option<f64>,
    /// Seconds per FMM evaluation.
    pub fmm_eval_seconds: f64,
    /// Seconds per RK4 step on the FMM.
    pub fmm_rk4_step_seconds: f64,
    /// Seconds for the start of an RK4 run on the FMM.
    pub fmm_rk4_start_seconds: f64,
    /// 60 / `fmm_rk4_step_seconds`.
    pub fmm_rk4_steps_per_minute: f64,
    /// RK4 steps timed.
    pub rk4_steps_timed: usize,
    /// Field evaluations per RK4 step.
    pub rk4_evaluations_per_step: usize,
    /// Relative L2 error of the FMM's induced velocities.
    pub fmm_relative_error: f64,
    /// Over which charges (`"all charges"` or `"1000 random charges"`).
    pub fmm_error_over: String,
    /// Cells of the FMM's octree.
    pub fmm_cells: usize,
    /// M2L translations.
    pub fmm_m2l_translations: usize,
    /// Direct pairs listed.
    pub fmm_direct_pairs: usize,
    /// Direct pairs computed (a pair summed mutually counts once).
    pub fmm_direct_pairs_computed: usize,
    /// Seconds per Barnes–Hut evaluation (to N = 10⁵).
    pub tree_eval_seconds: Option<f64>,
    /// Its relative error.
    pub tree_relative_error: Option<f64>,
    /// FMM time over direct time.
    pub fmm_over_direct: Option<f64>,
    /// Direct time over the direct time at N = 10².
    pub direct_eval_over_n100: Option<f64>,
    /// FMM time over the direct time at N = 10².
    pub fmm_eval_over_n100_direct: f64,
    /// Peak resident memory so far (KiB), from the observer.
    pub peak_memory_kib: Option<u64>,
}

/// The school benchmark's result.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SchoolBench {
    /// `"school"`.
    pub benchmark: String,
    /// Worker threads.
    pub threads: usize,
    /// Seconds per direct evaluation at N = 10² (the baseline of the ratios).
    pub baseline_direct_eval_n100_seconds: f64,
    /// The FMM's parameters.
    pub fmm: FmmSettings,
    /// θ of Barnes–Hut.
    pub tree_theta: f64,
    /// One row per group size.
    pub rows: Vec<SchoolBenchRow>,
}
