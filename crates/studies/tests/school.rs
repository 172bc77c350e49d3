//! School runs as a library: the ring of swimmers keeps its N-fold symmetry under
//! RK4 to round-off (the symmetry of the physics); a run resumed from a checkpointed
//! state repeats the metrics of the run straight through (RK4 restarts exactly at the
//! chunk ends); swimmers are numbered from 1 in every collision and snapshot; bad
//! options are refused by name.

use cohesion_analysis::{IntegrateOptions, Rk4, Sampling, integrate};
use cohesion_model::school::ring;
use cohesion_model::{FreeSwimmers, Kernel2d, ModelKind, pack};
use cohesion_studies::school::{
    Arrangement, CollisionPolicy, Recorder, SchoolOptions, Start, Summation, initial_group,
    run_school,
};
use cohesion_studies::{Silent, StudyError};

#[test]
fn ring_keeps_its_symmetry() {
    let n = 8;
    let x0 = pack(&ring::<2>(n, 2.5).unwrap());
    let f = FreeSwimmers::<Kernel2d, 2>::new(n);
    let tr = integrate(
        &f,
        &mut Rk4::new(0.01).unwrap(),
        0.0,
        &x0,
        3.0,
        &[],
        IntegrateOptions {
            max_steps: 1_000_000,
            sampling: Sampling::Ends,
        },
    )
    .unwrap();
    let x = tr.final_state();
    // Rotating swimmer k by 2π/n gives swimmer k + 1.
    let (s, c) = (std::f64::consts::TAU / n as f64).sin_cos();
    for k in 0..n {
        let a = &x[4 * k..4 * k + 4];
        let b = &x[4 * ((k + 1) % n)..4 * ((k + 1) % n) + 4];
        let rot = [
            c * a[0] - s * a[1],
            s * a[0] + c * a[1],
            c * a[2] - s * a[3],
            s * a[2] + c * a[3],
        ];
        for i in 0..4 {
            assert!(
                (rot[i] - b[i]).abs() < 1e-12,
                "swimmer {k}: {rot:?} vs {b:?}"
            );
        }
    }
}

#[test]
fn resumed_run_repeats_the_straight_run() {
    let options = SchoolOptions {
        snapshot_dt: 5.0,
        t_end: 30.0,
        ..SchoolOptions::default()
    };
    let x = initial_group(
        ModelKind::ThreeD,
        &Arrangement::Diamond {
            rows: 2,
            spacing: 1.5,
        },
    )
    .unwrap();
    let mut straight = Recorder::default();
    let end = run_school(Start::Fresh(x), &options, &mut straight, &Silent).unwrap();
    assert_eq!(end.summary.t_final, 30.0);
    assert_eq!(straight.metrics.len(), 31, "t = 0, 1, … 30");
    let (ckpt, _, _) = straight
        .snapshots
        .iter()
        .find(|(s, _, checkpoint)| *checkpoint && s.t == 15.0)
        .expect("a checkpoint at t = 15")
        .clone();
    let mut resumed = Recorder::default();
    let again = run_school(Start::Resume(ckpt), &options, &mut resumed, &Silent).unwrap();
    assert_eq!(resumed.metrics[..], straight.metrics[16..]);
    assert_eq!(again.summary, end.summary);
    assert_eq!(again.state, end.state);
}

#[test]
fn swimmers_are_numbered_from_one() {
    let options = SchoolOptions {
        t_end: 20.0,
        on_collision: CollisionPolicy::Remove,
        ..SchoolOptions::default()
    };
    let x = initial_group(
        ModelKind::ThreeD,
        &Arrangement::Triangle {
            rows: 6,
            spacing: 2.0,
        },
    )
    .unwrap();
    let mut rec = Recorder::default();
    let end = run_school(Start::Fresh(x), &options, &mut rec, &Silent).unwrap();
    let n = 21;
    assert_eq!(end.summary.swimmers, n);
    assert!(!rec.collisions.is_empty());
    for c in &rec.collisions {
        assert!(c.swimmers.iter().all(|i| (1..=n).contains(i)), "{c:?}");
    }
    assert_eq!(rec.snapshots[0].0.swimmers, (1..=n).collect::<Vec<_>>());
    for (s, groups, _) in &rec.snapshots {
        assert_eq!(s.swimmers.len(), groups.len());
        assert!(s.swimmers.iter().all(|i| (1..=n).contains(i)));
        assert!(
            s.swimmers.windows(2).all(|w| w[0] < w[1]),
            "distinct, in order"
        );
    }
    assert_eq!(end.summary.alive, n - 2 * rec.collisions.len());
}

#[test]
fn bad_options_are_named() {
    let two = SchoolOptions {
        model: ModelKind::TwoD,
        summation: Summation::Fmm,
        ..SchoolOptions::default()
    };
    assert_eq!(two.validate().unwrap_err().option(), Some("summation"));
    let e = SchoolOptions {
        t_end: -1.0,
        ..SchoolOptions::default()
    }
    .validate()
    .unwrap_err();
    assert!(matches!(
        e,
        StudyError::InvalidOption {
            option: "t_end",
            ..
        }
    ));
    let e = initial_group(
        ModelKind::TwoD,
        &Arrangement::Octahedron {
            layers: 2,
            spacing: 1.5,
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("three-dimensional"), "{e}");
}
