//! Sweeps of the classifier over grids and lists of configurations (the phase
//! diagrams of the paper, Figs. 9, 11a, 13, 16, 17, and the non-planar slices of
//! §III.D).
//!
//! * The points: [`PlanarGrid`] (Δθ outermost, then Δx, then Δy), a list of planar
//!   points, or a [`NonPlanarSlice`] in the paper's parameters; [`Axis`] is a grid
//!   axis `start:stop:count`.
//! * The engine [`sweep`] runs a job over the points in parallel (rayon, on a pool
//!   of [`SweepOptions::threads`]), with a shard selection ([`Shard`]: the points
//!   with index ≡ k − 1 mod n), a skip list of points already done (resume) and a
//!   budget; it returns the typed results in index order and hands each one, as it
//!   finishes, to a caller's [`Sink`] (a file, for a resumable run). Every result is
//!   a pure function of its point: nothing depends on the number of threads.
//! * [`sweep_planar`] and [`sweep_nonplanar`] are the engine with the classifier
//!   ([`crate::classify`]); [`ClassCounts`] counts the classes of a result set.
//! * [`sweep_orbits`] is the engine over orbits: a point is computed or filled from
//!   the result of its representative ([`Orbits`]). [`sweep_planar`] does so with
//!   the symmetries of the planar pair ([`symmetry`]: the mirror, and on Δθ = 0 the
//!   time reversal, for identical swimmers only) unless [`SweepOptions::symmetry`] is off; the filled points go to
//!   the sink and the results like computed ones, and every result is still a pure
//!   function of the point list (a representative outside the shard, or done by an
//!   interrupted run, is computed again).
//! * [`SweepDescription`] describes a sweep (model, points, options, version,
//!   count): the identity of a sweep for resuming and merging.

mod axis;
mod counts;
mod description;
mod engine;
mod grid;
mod orbits;
mod run;
mod sink;
pub mod symmetry;

pub use axis::{Axis, MAX_POINTS, describe, product};
pub use counts::{ClassCounts, ClassFractions, Classified};
pub use description::{
    AxisLabel, DthetaDescription, GridDescription, ListDescription, NONPLANAR_CONVENTION,
    NonPlanarDescription, PointsDescription, SweepDescription,
};
pub use engine::{Shard, SweepItem, SweepOptions, SweepResult};
pub use grid::{
    NonPlanarSlice, PlanarGrid, SliceParameter, bytes_per_point, dtheta_slices, planar_size,
};
pub use orbits::{Identity, Orbits};
pub use run::{sweep, sweep_orbits};
pub use sink::{Discard, Sink};

use cohesion_model::ModelKind;

use crate::classify::{
    Classification, ClassifyOptions, NonPlanarClassification, PaperParameters, classify_model,
    classify_nonplanar, paper_state,
};
use crate::error::Result;
use crate::progress::Progress;

/// Classifies planar points [Δx, Δy, Δθ] of `model` ([`classify_model`]) with
/// [`sweep`], or, with [`SweepOptions::symmetry`] (the default), with
/// [`sweep_orbits`] over the symmetry orbits of the points
/// ([`symmetry::PlanarOrbits`]): [`SweepResult::computed`] counts the orbits.
///
/// ```
/// use cohesion_model::ModelKind;
/// use cohesion_studies::sweep::{Axis, Discard, PlanarGrid, SweepOptions, sweep_planar};
/// use cohesion_studies::{ClassifyOptions, Silent};
/// let grid = PlanarGrid { dx: Axis::new(-1.0, 1.0, 3), dy: Axis::new(0.5, 1.5, 3), dtheta: vec![0.0] };
/// let points = grid.points()?;
/// let run = |threads| {
///     let o = SweepOptions { threads: Some(threads), ..SweepOptions::default() };
///     sweep_planar(ModelKind::ThreeD, &points, &ClassifyOptions::default(), &o, &Silent, &Discard)
/// };
/// // Every result is a function of its point: the thread count changes nothing, and
/// // the mirror (Δx → −Δx at Δθ = 0) maps each class to itself.
/// let (one, two) = (run(1)?, run(2)?);
/// assert_eq!(format!("{:?}", one.items), format!("{:?}", two.items)); // NaN == NaN here
/// let class = |i: usize| one.items[i].result.as_ref().unwrap().class;
/// for k in 0..3 {
///     assert_eq!(class(k), class(6 + k));
/// }
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn sweep_planar(
    model: ModelKind,
    points: &[[f64; 3]],
    classify: &ClassifyOptions,
    options: &SweepOptions,
    progress: &dyn Progress,
    sink: &dyn Sink<[f64; 3], Classification>,
) -> Result<SweepResult<[f64; 3], Classification>> {
    classify.validate()?;
    crate::classify::check_pair_model(model, classify.pair)?;
    options.validate()?;
    let job = |q: &[f64; 3]| classify_model(model, *q, classify);
    if options.symmetry {
        let orbits = symmetry::PlanarOrbits::with_parameters(model, classify.pair, points);
        sweep_orbits(points, &orbits, job, options, progress, sink)
    } else {
        sweep(points, job, options, progress, sink)
    }
}

/// Classifies non-planar points of the 3D model, in the paper's parameters
/// ([`paper_state`], [`classify_nonplanar`]), with [`sweep`].
pub fn sweep_nonplanar(
    points: &[PaperParameters],
    classify: &ClassifyOptions,
    options: &SweepOptions,
    progress: &dyn Progress,
    sink: &dyn Sink<PaperParameters, NonPlanarClassification>,
) -> Result<SweepResult<PaperParameters, NonPlanarClassification>> {
    classify.validate()?;
    sweep(
        points,
        |p| paper_state((*p).into()).and_then(|x0| classify_nonplanar(x0, classify)),
        options,
        progress,
        sink,
    )
}
