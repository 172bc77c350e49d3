//! The parallel loop of the engine, over orbits: each point to do is either computed
//! or filled from the result of its *representative* ([`Orbits`]), a point whose
//! result determines it exactly (its image under a symmetry of the problem, see
//! [`super::symmetry`]).
//!
//! The points to do (the shard, minus the skip list, up to the limit) are grouped
//! by representative; each group computes its representative once, whether or not
//! the representative itself is to be done (it may belong to another shard or have
//! been done by an interrupted run: every result is a pure function of its point,
//! so computing it again gives the same bits), and hands every member of the group
//! to the sink as soon as the representative is done. A result is thus a pure
//! function of the point list, whatever the threads, shards or resumes.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;

use super::engine::{SweepItem, SweepOptions, SweepResult, todo};
use super::orbits::{Identity, Orbits, groups};
use super::sink::Sink;
use crate::error::{Result, StudyError};
use crate::progress::Progress;
use cohesion_analysis::AnalysisError;

/// What every group shares: the points, the job, the observers and the stop state.
struct Loop<'a, P, R, J> {
    points: &'a [P],
    job: J,
    orbits: &'a dyn Orbits<R>,
    progress: &'a dyn Progress,
    sink: &'a dyn Sink<P, R>,
    stop: AtomicBool,
    failure: Mutex<Option<StudyError>>,
    computed: AtomicUsize,
}

impl<'a, P, R, J> Loop<'a, P, R, J>
where
    P: Clone + Send + Sync,
    R: Send,
    J: Fn(&P) -> Result<R> + Sync,
{
    /// The loop of `job` over `points`, filled by `orbits`.
    fn new(
        points: &'a [P],
        job: J,
        orbits: &'a dyn Orbits<R>,
        progress: &'a dyn Progress,
        sink: &'a dyn Sink<P, R>,
    ) -> Self {
        Loop {
            points,
            job,
            orbits,
            progress,
            sink,
            stop: AtomicBool::new(false),
            failure: Mutex::new(None),
            computed: AtomicUsize::new(0),
        }
    }

    /// Runs the points `todo` (on the current rayon pool); returns the items done,
    /// in index order, and the number of points computed. Errors: the first of the
    /// sink, or [`StudyError::Cancelled`].
    fn run(self, todo: &[usize]) -> Result<(Vec<SweepItem<P, R>>, usize)> {
        let (members, groups) = groups(todo, self.orbits);
        let done: Vec<Vec<SweepItem<P, R>>> = groups
            .par_iter()
            .map(|g| self.group(g.rep, &members[g.range.clone()]))
            .collect();
        if let Some(e) = self
            .failure
            .into_inner()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
        {
            return Err(e);
        }
        let mut items: Vec<SweepItem<P, R>> = done.into_iter().flatten().collect();
        if items.len() < todo.len() {
            return Err(StudyError::Cancelled {
                done: items.len(),
                total: todo.len(),
            });
        }
        items.sort_unstable_by_key(|it| it.index);
        Ok((items, self.computed.into_inner()))
    }

    /// Computes `rep` and hands each of `members` to the sink; the items given.
    fn group(&self, rep: usize, members: &[usize]) -> Vec<SweepItem<P, R>> {
        let Some(result) = self.compute(rep) else {
            return Vec::new();
        };
        let mut items = Vec::with_capacity(members.len());
        for &i in members {
            let r = match (&result, i == rep) {
                (Ok(v), false) => Ok(self.orbits.fill(i, v)),
                (Err(e), false) => Err(e.clone()),
                // The representative's own result is moved in last (below).
                (_, true) => continue,
            };
            if !self.emit(i, r, &mut items) {
                return items;
            }
        }
        if members.contains(&rep) {
            self.emit(rep, result, &mut items);
        }
        items
    }

    /// The result of point `i`, or `None` if the sweep stopped before or during it.
    fn compute(&self, i: usize) -> Option<Result<R>> {
        if self.stop.load(Ordering::Relaxed) || self.progress.cancelled() {
            return None;
        }
        let result = match self.progress.cancel_flag() {
            Some(f) => cohesion_analysis::cancel::with_cancel(f, || (self.job)(&self.points[i])),
            None => (self.job)(&self.points[i]),
        };
        // An item stopped by the caller is not done: not given to the sink.
        if self.progress.cancelled()
            && matches!(
                result,
                Err(StudyError::Analysis(AnalysisError::Cancelled { .. }))
            )
        {
            return None;
        }
        self.computed.fetch_add(1, Ordering::Relaxed);
        Some(result)
    }

    /// Gives point `i` to the sink and keeps it; `false` if the sink failed (the
    /// sweep stops).
    fn emit(&self, i: usize, result: Result<R>, items: &mut Vec<SweepItem<P, R>>) -> bool {
        if let Err(e) = self.sink.accept(i, &self.points[i], &result) {
            self.stop.store(true, Ordering::Relaxed);
            self.failure
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .get_or_insert(e);
            return false;
        }
        self.progress.advance(1);
        items.push(SweepItem {
            index: i,
            point: self.points[i].clone(),
            result,
        });
        true
    }
}

/// [`sweep`] over orbits: the points selected by `options` are computed
/// or filled as `orbits` says (see the module doc).
pub fn sweep_orbits<P, R>(
    points: &[P],
    orbits: &dyn Orbits<R>,
    job: impl Fn(&P) -> Result<R> + Sync,
    options: &SweepOptions,
    progress: &dyn Progress,
    sink: &dyn Sink<P, R>,
) -> Result<SweepResult<P, R>>
where
    P: Clone + Send + Sync,
    R: Send,
{
    let (todo, skipped, remaining) = todo(points.len(), options)?;
    progress.start(skipped + todo.len(), skipped);
    let run = || Loop::new(points, &job, orbits, progress, sink).run(&todo);
    let done = crate::progress::with_threads(options.threads, run);
    progress.finish();
    let (items, computed) = done??;
    Ok(SweepResult {
        items,
        skipped,
        remaining,
        computed,
    })
}

/// Runs `job` on the points selected by `options` (the shard, minus the skip list,
/// up to the limit), on `options.threads` workers, telling `progress` and `sink`
/// about each finished point. Every point is computed ([`SweepOptions::symmetry`]
/// is for [`super::sweep_planar`]; [`sweep_orbits`] fills points from others).
///
/// Errors: invalid options or no points; the first error of the sink; or
/// [`StudyError::Cancelled`] when `progress` cancels (the points finished before
/// were given to the sink). A failed point is not an error of the sweep: its
/// result is an `Err`.
pub fn sweep<P, R>(
    points: &[P],
    job: impl Fn(&P) -> Result<R> + Sync,
    options: &SweepOptions,
    progress: &dyn Progress,
    sink: &dyn Sink<P, R>,
) -> Result<SweepResult<P, R>>
where
    P: Clone + Send + Sync,
    R: Clone + Send,
{
    sweep_orbits(points, &Identity, job, options, progress, sink)
}
