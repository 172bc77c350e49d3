//! The school benchmark: the N-swimmer field of random spherical groups (density
//! 0.05, alignment noise 0.2, seeded) for N = 10² … `max_swimmers`: the direct sum
//! (evaluations to N = 10⁵, RK4 steps to 10⁴, an N² extrapolation beyond), the FMM
//! at the requested `accuracy` and Barnes–Hut at θ = 0.3 (to N = 10⁵). Reported:
//! seconds per field evaluation and per RK4 step of a school run (four evaluations,
//! the projection and the contact event; the start of the run, one evaluation, timed
//! apart; three steps, two at N = 10⁶), the relative L2 error of the induced
//! velocities against the direct sum (all charges to N = 10⁴, 1 000 random charges
//! beyond), the FMM's work (M2L translations, direct pairs listed and computed: a
//! pair summed mutually counts once), the peak memory so far (from the caller's
//! [`BenchObserver`]), and every time as a ratio to the direct evaluation at N = 10²
//! in this process. [`calibrate_fmm`] measures the FMM's accuracy rule.

mod calibrate;
mod measure;
mod observer;
mod rows;
mod school;

pub use calibrate::{CalibrationRow, ErrorFit, FmmCalibration, calibrate_fmm};
pub use observer::BenchObserver;
pub use rows::{FmmSettings, SchoolBench, SchoolBenchRow};
pub use school::{BYTES_PER_SWIMMER, MAX_SWIMMERS, bench_school};
