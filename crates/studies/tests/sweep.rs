//! The sweep engine in memory: the same results for any thread count, shards whose
//! union is the whole sweep, a sink that sees every computed point once, resume by
//! a skip list, budgets, cancellation, sink failures, the grids' order and checks;
//! and the description serialised exactly as the sidecars written before it was
//! typed (literal files of the old `cohesion phase`).

use std::collections::BTreeSet;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use cohesion_model::ModelKind;
use cohesion_studies::sweep::{
    Axis, AxisLabel, ClassCounts, Discard, DthetaDescription, GridDescription,
    NonPlanarDescription, NonPlanarSlice, PlanarGrid, PointsDescription, Shard, SliceParameter,
    SweepDescription, SweepOptions, sweep, sweep_nonplanar, sweep_planar,
};
use cohesion_studies::{ClassifyOptions, MotionClass, Progress, Silent, StudyError};

fn grid() -> Vec<[f64; 3]> {
    PlanarGrid {
        dx: Axis::new(-3.0, 3.0, 5),
        dy: Axis::new(-3.0, 3.0, 5),
        dtheta: vec![std::f64::consts::PI / 12.0],
    }
    .points()
    .unwrap()
}

fn run(points: &[[f64; 3]], options: &SweepOptions) -> Vec<(usize, Option<MotionClass>)> {
    let o = ClassifyOptions::default();
    sweep_planar(ModelKind::ThreeD, points, &o, options, &Silent, &Discard)
        .unwrap()
        .items
        .into_iter()
        .map(|it| (it.index, it.result.ok().map(|c| c.class)))
        .collect()
}

#[test]
fn results_do_not_depend_on_threads_and_shards_cover_the_sweep() {
    let points = grid();
    let o = ClassifyOptions::default();
    let with = |threads| SweepOptions {
        threads: Some(threads),
        ..SweepOptions::default()
    };
    let one = sweep_planar(ModelKind::ThreeD, &points, &o, &with(1), &Silent, &Discard).unwrap();
    let two = sweep_planar(ModelKind::ThreeD, &points, &o, &with(2), &Silent, &Discard).unwrap();
    assert_eq!(one, two, "1 and 2 threads differ");
    assert_eq!(one.items.len(), points.len());
    assert!(one.items.iter().enumerate().all(|(k, it)| it.index == k));
    let mut union = Vec::new();
    for k in 1..=3 {
        let shard = SweepOptions {
            shard: Some(Shard { k, n: 3 }),
            ..SweepOptions::default()
        };
        let part = run(&points, &shard);
        assert!(part.iter().all(|(i, _)| i % 3 == k - 1));
        union.extend(part);
    }
    union.sort_by_key(|p| p.0);
    assert_eq!(union, run(&points, &SweepOptions::default()));
    let counts = ClassCounts::of(&one.items);
    assert_eq!(counts.total, points.len());
    assert_eq!(
        counts.classes.values().sum::<usize>() + counts.failed,
        counts.total
    );
    assert!(counts.fractions().cohesive > 0.0);
}

#[test]
fn the_sink_sees_every_point_once_and_resume_skips() {
    let points = grid();
    let seen = Mutex::new(Vec::new());
    let sink = |i: usize, q: &[f64; 3], r: &cohesion_studies::Result<_>| {
        assert_eq!(*q, grid()[i]);
        let _: &cohesion_studies::classify::Classification = r.as_ref().unwrap();
        seen.lock().unwrap().push(i);
        Ok(())
    };
    let skip: BTreeSet<usize> = [0, 3, 7, 24].into();
    let options = SweepOptions {
        threads: Some(2),
        skip: skip.clone(),
        ..SweepOptions::default()
    };
    let o = ClassifyOptions::default();
    let r = sweep_planar(ModelKind::ThreeD, &points, &o, &options, &Silent, &sink).unwrap();
    let mut seen = seen.into_inner().unwrap();
    seen.sort();
    let want: Vec<usize> = (0..points.len()).filter(|i| !skip.contains(i)).collect();
    assert_eq!(seen, want);
    assert_eq!(r.items.iter().map(|it| it.index).collect::<Vec<_>>(), want);
    assert_eq!((r.skipped, r.remaining), (4, 0));
    // A budget computes the first points still to do and leaves the others.
    let limited = SweepOptions {
        limit: Some(5),
        ..options
    };
    let r = sweep_planar(ModelKind::ThreeD, &points, &o, &limited, &Silent, &Discard).unwrap();
    assert_eq!(
        r.items.iter().map(|it| it.index).collect::<Vec<_>>(),
        want[..5]
    );
    assert_eq!(r.remaining, want.len() - 5);
}

struct CancelAfter(usize, AtomicUsize);
impl Progress for CancelAfter {
    fn advance(&self, n: usize) {
        self.1.fetch_add(n, Ordering::SeqCst);
    }
    fn cancelled(&self) -> bool {
        self.1.load(Ordering::SeqCst) >= self.0
    }
}

#[test]
fn cancellation_sink_errors_and_bad_options_stop_the_sweep() {
    let points: Vec<usize> = (0..100).collect();
    let options = SweepOptions {
        threads: Some(1),
        ..SweepOptions::default()
    };
    let cancel = CancelAfter(10, AtomicUsize::new(0));
    let e = sweep(&points, |&p| Ok(p * 2), &options, &cancel, &Discard).unwrap_err();
    assert_eq!(
        e,
        StudyError::Cancelled {
            done: 10,
            total: 100
        }
    );
    let failing = |i: usize, _: &usize, _: &cohesion_studies::Result<usize>| {
        if i == 3 {
            Err(StudyError::Sink("disk full".into()))
        } else {
            Ok(())
        }
    };
    let e = sweep(&points, |&p| Ok(p), &options, &Silent, &failing).unwrap_err();
    assert_eq!(e, StudyError::Sink("disk full".into()));
    // A failed point is a result, not an error of the sweep.
    let r = sweep(
        &points,
        |&p| {
            if p == 5 {
                Err(StudyError::failed("job", "no"))
            } else {
                Ok(p)
            }
        },
        &options,
        &Silent,
        &Discard,
    )
    .unwrap();
    assert!(r.items[5].result.is_err() && r.items[6].result == Ok(6));
    for bad in [
        SweepOptions {
            threads: Some(0),
            ..SweepOptions::default()
        },
        SweepOptions {
            shard: Some(Shard { k: 4, n: 3 }),
            ..SweepOptions::default()
        },
    ] {
        let e = sweep(&points, |&p| Ok(p), &bad, &Silent, &Discard).unwrap_err();
        assert!(e.option().is_some(), "{e}");
    }
    let none: [usize; 0] = [];
    assert_eq!(
        sweep(&none, |&p| Ok(p), &options, &Silent, &Discard)
            .unwrap_err()
            .option(),
        Some("points")
    );
}

#[test]
fn grids_keep_their_order_and_are_checked() {
    let g = PlanarGrid {
        dx: Axis::new(0.0, 1.0, 2),
        dy: Axis::new(5.0, 6.0, 2),
        dtheta: vec![0.1, 0.2],
    };
    let p = g.points().unwrap();
    assert_eq!(p[0], [0.0, 5.0, 0.1]);
    assert_eq!(p[1], [0.0, 6.0, 0.1]);
    assert_eq!(p[2], [1.0, 5.0, 0.1]);
    assert_eq!(p[4], [0.0, 5.0, 0.2]);
    let huge = PlanarGrid {
        dx: Axis::new(0.0, 1.0, 1 << 20),
        dy: Axis::new(0.0, 1.0, 1 << 20),
        dtheta: vec![0.0],
    };
    assert!(matches!(huge.points(), Err(StudyError::TooLarge { .. })));
    // Distinct values, but 2⁴⁰ × 2⁴⁰ points: a product beyond usize.
    let overflow = PlanarGrid {
        dx: Axis::new(0.0, 1.0, 1 << 40),
        dy: Axis::new(0.0, 1.0, 1 << 40),
        dtheta: vec![0.0; 1],
    };
    assert!(matches!(
        overflow.validate(),
        Err(StudyError::TooLarge { .. })
    ));
    for (axis, needle) in [
        (Axis::new(5.0, 5.0, 0), "empty"),
        (Axis::new(5.0, -5.0, 10), "reversed"),
        (Axis::new(f64::NAN, 1.0, 3), "finite"),
        (Axis::new(1.0, 2.0, 1), "single point"),
    ] {
        let e = axis.validate("dx").unwrap_err();
        assert!(
            e.to_string().contains(needle) && e.option() == Some("dx"),
            "{e}"
        );
    }
    let slice = NonPlanarSlice {
        dx: SliceParameter::Value(1.5),
        dy: SliceParameter::Value(1.0),
        dz: 0.0,
        dalpha_deg: SliceParameter::Grid(Axis::new(-30.0, 30.0, 2)),
        dbeta_deg: SliceParameter::Grid(Axis::new(-30.0, 30.0, 2)),
    };
    let p = slice.points().unwrap();
    assert_eq!(
        (p[1].dalpha_deg, p[1].dbeta_deg, p[2].dalpha_deg),
        (-30.0, 30.0, 30.0)
    );
    let r = sweep_nonplanar(
        &p,
        &ClassifyOptions::default(),
        &SweepOptions::default(),
        &Silent,
        &Discard,
    )
    .unwrap();
    // The classes of the old `cohesion phase --nonplanar` (tests/data/sweep_baseline/np.csv).
    let classes: Vec<&str> = r
        .items
        .iter()
        .map(|it| it.result.as_ref().unwrap().class.as_str())
        .collect();
    assert_eq!(
        classes,
        [
            "divergence",
            "divergence",
            "relative-periodic",
            "relative-periodic"
        ]
    );
    let three = NonPlanarSlice {
        dx: SliceParameter::Grid(Axis::new(0.0, 1.0, 3)),
        ..slice
    };
    assert!(
        three
            .varied()
            .unwrap_err()
            .to_string()
            .contains("exactly two")
    );
}

/// `cohesion phase --dx=-2:2:3 --dy=-1:1:2 --dtheta pi/12 --stop-after 2 --out part.csv`
/// before the sweeps were typed: `part.csv.partial.json`.
const OLD_PARTIAL_SPEC: &str = r#"{
  "spec": {
    "model": "3d",
    "points": {
      "dx": {
        "spec": "-2:2:3"
      },
      "dy": {
        "spec": "-1:1:2"
      },
      "dtheta": [
        0.2617993877991494
      ]
    },
    "options": {
      "equilibrium_tol": 1e-9,
      "divergence_radius": 10.0,
      "divergence_factor": 3.0,
      "rotation_tol": 1e-6,
      "t_max": 1000.0,
      "rtol": 1e-10,
      "charge_contact": 0.05,
      "body_contact": 0.01,
      "samples_per_period": 256
    },
    "version": "0.1.0",
    "count": 6
  },
  "shard": null
}"#;

/// The `points` of `cohesion phase --nonplanar --dx 1.5 --dy 1 --dalpha=-30:30:2
/// --dbeta=-30:30:2` and of `cohesion volume --dx=-1:1:2 --dy=-1:1:2
/// --dtheta=-pi/4:pi/4:2`, before the sweeps were typed.
const OLD_NONPLANAR_POINTS: &str = r#"{
  "nonplanar": true,
  "dx": {
    "spec": "1.5"
  },
  "dy": {
    "spec": "1"
  },
  "dz": 0.0,
  "dalpha": {
    "spec": "-30:30:2"
  },
  "dbeta": {
    "spec": "-30:30:2"
  },
  "convention": "paper §III.D: swimmer 1 along +x, n2 = Rz(dalpha) Ry(dbeta) n1, degrees"
}"#;
const OLD_VOLUME_POINTS: &str = r#"{
  "dx": {
    "spec": "-1:1:2"
  },
  "dy": {
    "spec": "-1:1:2"
  },
  "dtheta": {
    "spec": "-pi/4:pi/4:2"
  }
}"#;

#[test]
fn descriptions_serialise_as_the_old_sidecars() {
    let spec = SweepDescription {
        model: ModelKind::ThreeD,
        points: PointsDescription::Grid(GridDescription {
            dx: AxisLabel::from("-2:2:3"),
            dy: AxisLabel::from("-1:1:2"),
            dtheta: DthetaDescription::Values(vec![std::f64::consts::PI / 12.0]),
        }),
        options: ClassifyOptions::default(),
        version: "0.1.0".into(),
        count: 6,
        symmetry: false,
    };
    let text =
        serde_json::to_string_pretty(&serde_json::json!({"spec": spec, "shard": null})).unwrap();
    assert_eq!(text, OLD_PARTIAL_SPEC);
    let old: serde_json::Value = serde_json::from_str(OLD_PARTIAL_SPEC).unwrap();
    let back: SweepDescription = serde_json::from_value(old["spec"].clone()).unwrap();
    assert_eq!(back, spec);
    let labels = ["1.5", "1", "-30:30:2", "-30:30:2"].map(AxisLabel::from);
    let np = PointsDescription::NonPlanar(NonPlanarDescription::new(labels, 0.0));
    // The one intended change: the degree fields are named `_deg` (docs/data.md).
    let renamed = OLD_NONPLANAR_POINTS
        .replace("\"dalpha\":", "\"dalpha_deg\":")
        .replace("\"dbeta\":", "\"dbeta_deg\":");
    assert_eq!(serde_json::to_string_pretty(&np).unwrap(), renamed);
    let back: PointsDescription = serde_json::from_str(OLD_NONPLANAR_POINTS).unwrap();
    assert_eq!(back, np);
    let vol = PointsDescription::Grid(GridDescription {
        dx: AxisLabel::from("-1:1:2"),
        dy: AxisLabel::from("-1:1:2"),
        dtheta: DthetaDescription::Axis(AxisLabel::from("-pi/4:pi/4:2")),
    });
    assert_eq!(
        serde_json::to_string_pretty(&vol).unwrap(),
        OLD_VOLUME_POINTS
    );
    assert_eq!(
        serde_json::from_str::<PointsDescription>(OLD_VOLUME_POINTS).unwrap(),
        vol
    );
    let list: PointsDescription = serde_json::from_str(r#"{"file": "pts.csv"}"#).unwrap();
    assert!(matches!(list, PointsDescription::List(l) if l.file == "pts.csv"));
}
