//! A school run cancelled by its observer between chunks checkpoints the state at the
//! chunk end where it stopped (also off the `snapshot_dt` schedule) and fails with
//! `StudyError::Cancelled`; resumed from that checkpoint it repeats the run straight
//! through: the same metrics rows, collisions, scheduled snapshots and end.

use std::sync::atomic::{AtomicUsize, Ordering};

use cohesion_model::ModelKind;
use cohesion_studies::school::{
    Arrangement, CollisionPolicy, Recorder, SchoolOptions, Start, initial_group, run_school,
};
use cohesion_studies::{Progress, Silent, StudyError};

/// Cancels once `after` chunks are done.
struct CancelAfter {
    after: usize,
    done: AtomicUsize,
}

impl Progress for CancelAfter {
    fn advance(&self, n: usize) {
        self.done.fetch_add(n, Ordering::Relaxed);
    }
    fn cancelled(&self) -> bool {
        self.done.load(Ordering::Relaxed) >= self.after
    }
}

fn options() -> SchoolOptions {
    SchoolOptions {
        snapshot_dt: 5.0,
        t_end: 12.0,
        on_collision: CollisionPolicy::Remove,
        ..SchoolOptions::default()
    }
}

fn start() -> Vec<f64> {
    let triangle = Arrangement::Triangle {
        rows: 6,
        spacing: 2.0,
    };
    initial_group(ModelKind::ThreeD, &triangle).unwrap()
}

#[test]
fn a_cancelled_run_checkpoints_and_resumes_into_the_straight_run() {
    let o = options();
    let mut straight = Recorder::default();
    let end = run_school(Start::Fresh(start()), &o, &mut straight, &Silent).unwrap();
    // metrics_dt = 1: rows at t = 0, 1, …, 12.
    assert_eq!(straight.metrics.len(), 13);
    // Cancelled after 7 chunks (t = 7, between the checkpoints at 5 and 10).
    let cancel = CancelAfter {
        after: 7,
        done: AtomicUsize::new(0),
    };
    let mut first = Recorder::default();
    let e = run_school(Start::Fresh(start()), &o, &mut first, &cancel).unwrap_err();
    assert!(
        matches!(e, StudyError::Cancelled { done: 7, total: 12 }),
        "{e}"
    );
    let (ckpt, _, checkpoint) = first.snapshots.last().unwrap().clone();
    assert!(checkpoint, "the stop is a checkpoint");
    assert_eq!(ckpt.t, 7.0);
    let times: Vec<f64> = first.snapshots.iter().map(|(s, _, _)| s.t).collect();
    assert_eq!(times, [0.0, 5.0, 7.0]);
    // Rows t = 0 … 7 were written before the stop.
    assert_eq!(first.metrics[..], straight.metrics[..8]);
    let mut resumed = Recorder::default();
    let again = run_school(Start::Resume(ckpt), &o, &mut resumed, &Silent).unwrap();
    assert_eq!(resumed.metrics[..], straight.metrics[8..]);
    let mut collisions = first.collisions.clone();
    collisions.extend(resumed.collisions.iter().cloned());
    assert_eq!(collisions, straight.collisions);
    assert!(!straight.collisions.is_empty(), "the triangle collides");
    // The snapshots of both parts without the stop's are the straight run's.
    let mut snaps = first.snapshots[..2].to_vec();
    snaps.extend(resumed.snapshots.iter().cloned());
    assert_eq!(snaps, straight.snapshots);
    assert_eq!(again.summary, end.summary);
    assert_eq!(again.state, end.state);
}

#[test]
fn a_run_cancelled_on_a_checkpoint_writes_no_other() {
    let o = options();
    let cancel = CancelAfter {
        after: 5,
        done: AtomicUsize::new(0),
    };
    let mut rec = Recorder::default();
    let e = run_school(Start::Fresh(start()), &o, &mut rec, &cancel).unwrap_err();
    assert!(matches!(e, StudyError::Cancelled { done: 5, .. }), "{e}");
    let times: Vec<(f64, bool)> = rec.snapshots.iter().map(|(s, _, c)| (s.t, *c)).collect();
    assert_eq!(times, [(0.0, true), (5.0, true)]);
}
