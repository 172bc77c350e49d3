//! The numbers `docs/classifier.md` states, computed through the library and asserted
//! to the digits shown there. Sections covered:
//! * "Unequal swimmers", "What it finds": the collision time of the Fig. 8c start at
//!   u = 1.1, the class fractions of its 41 × 41 diagram, no limit cycle in the
//!   slices and ratios listed, and the undetermined fraction at u = 1.001;
//! * "Evidence": the mutual crossings of Fig. 8c's braid;
//! * "Known limits": the period 10 % inside the boundary at Δy = 8.
//!
//! Asserted elsewhere (not repeated here): the reversibility identity to 1e-10
//! (`classify/planar/reversible.rs`'s `TOL`, applied in `unequal_classifier.rs`,
//! `the_mirror_and_the_time_reversal_survive_the_exchange_does_not`), the Hopf normal form's period 2π and closure to
//! 1e-6 (`unequal_classifier.rs`, `a_limit_cycle_is_found_and_closes`), the drift
//! map's 1e-8 (`classify/planar/evidence.rs`,
//! `the_drift_maps_the_first_period_onto_the_second`), and the laws of the section
//! "Outcomes that depend on a threshold" (`crates/cli/tests/threshold.rs`; its digits
//! are labelled there as measurements).
//!
//! Unless a comment names an independent source (the paper, a closed form, a
//! symmetry), each expected value is the value docs/classifier.md states: a
//! regression value, computed by this code.

mod common;

use cohesion_model::{Kernel3d, ModelKind, PairParameters};
use cohesion_studies::Silent;
use cohesion_studies::classify::{
    Classification, ClassifyOptions, MotionClass, classify, classify_model,
};
use cohesion_studies::sweep::{Axis, Discard, PlanarGrid, SweepOptions, sweep_planar};

/// `x` rounded to the decimals of `shown` is `shown` (the digits docs/classifier.md prints).
fn shown(what: &str, x: f64, shown: &str) {
    common::shown_in("docs/classifier.md", what, x, shown);
}

fn faster_2() -> ClassifyOptions {
    ClassifyOptions {
        pair: PairParameters::new(1.1, 1.0).unwrap(),
        ..ClassifyOptions::default()
    }
}

#[test]
fn the_fig8c_start_collides_at_u_1_1() {
    // `unequal_classifier.rs` checks this time against a plain integration's first
    // contact (to 1e-4); here its digits.
    let c = classify_model(ModelKind::ThreeD, [1.0, 1.0, 0.0], &faster_2()).unwrap();
    assert_eq!(c.class, MotionClass::Collision, "{c:?}");
    shown("collision time", c.t_event.unwrap(), "4.455");
}

#[test]
fn the_diagram_at_u_1_1() {
    let d = diagram(1.1, 1.0, 41, 0.0);
    let n = d.len();
    let percent = |class: MotionClass| {
        let k = d.iter().filter(|c| c.class == class).count();
        100.0 * k as f64 / n as f64
    };
    shown("collision %", percent(MotionClass::Collision), "17.2");
    shown("divergence %", percent(MotionClass::Divergence), "81.2");
    shown("following %", percent(MotionClass::Following), "0.8");
    shown("overlap %", percent(MotionClass::Overlap), "0.8");
    // Nothing else: no limit cycle, nothing undetermined.
    let listed = [
        MotionClass::Collision,
        MotionClass::Divergence,
        MotionClass::Following,
        MotionClass::Overlap,
    ];
    assert!(d.iter().all(|c| listed.contains(&c.class)));
}

#[test]
fn the_braid_of_fig8c_crosses_its_partner_ten_times() {
    let c = classify::<Kernel3d>([1.0, 1.0, 0.0], &ClassifyOptions::default()).unwrap();
    assert_eq!(c.class, MotionClass::Braid, "{c:?}");
    assert_eq!(c.mutual_crossings, Some(10), "{c:?}");
}

#[test]
fn the_period_ten_percent_inside_the_boundary_at_dy_8() {
    let q = [0.9 * common::paper_boundary_dx(8.0), 8.0, 0.0];
    // The default t-max does not reach the second return (`phase_classes.rs`).
    let long = ClassifyOptions {
        t_max: 20_000.0,
        ..ClassifyOptions::default()
    };
    let c = classify::<Kernel3d>(q, &long).unwrap();
    let t = c.period.expect("periodic");
    // "T ≈ 3200": two significant digits.
    assert_eq!((t / 100.0).round(), 32.0, "period {t}");
}

type Diagram = Vec<Classification>;

/// The Δθ slice of an n × n diagram over Δx, Δy ∈ [−3, 3] at speed ratio u and
/// length ratio l (symmetry-filled, as `cohesion phase` computes it).
fn diagram(u: f64, l: f64, n: usize, dtheta: f64) -> Diagram {
    let ax = Axis::new(-3.0, 3.0, n);
    let grid = PlanarGrid {
        dx: ax,
        dy: ax,
        dtheta: vec![dtheta],
    };
    let points = grid.points().unwrap();
    let so = SweepOptions {
        symmetry: true,
        threads: Some(2),
        ..SweepOptions::default()
    };
    let o = ClassifyOptions {
        pair: PairParameters::new(u, l).unwrap(),
        ..ClassifyOptions::default()
    };
    let run = sweep_planar(ModelKind::ThreeD, &points, &o, &so, &Silent, &Discard).unwrap();
    assert_eq!(run.items.len(), n * n);
    run.items.into_iter().map(|i| i.result.unwrap()).collect()
}

/// The points whose reason is a limit cycle (section points that converge).
fn limit_cycles(d: &Diagram) -> usize {
    d.iter()
        .filter(|c| c.reason.contains("limit cycle"))
        .count()
}

#[test]
fn no_point_converges_to_a_limit_cycle() {
    for u in [1.1, 1.02] {
        for dtheta in [0.7, 1.5, 2.5, 3.0] {
            let d = diagram(u, 1.0, 41, dtheta);
            assert_eq!(limit_cycles(&d), 0, "u = {u}, Δθ = {dtheta}");
        }
    }
    for u in [0.8, 0.9, 1.2] {
        for l in [0.8, 0.9, 1.1, 1.25] {
            let d = diagram(u, l, 21, 0.0);
            assert_eq!(limit_cycles(&d), 0, "u = {u}, λ = {l}");
        }
    }
}

#[test]
fn close_to_identical_the_braids_break_up_slowly() {
    let d = diagram(1.001, 1.0, 41, 0.0);
    let k = d
        .iter()
        .filter(|c| c.class == MotionClass::Undetermined)
        .count();
    shown(
        "undetermined % at u = 1.001",
        100.0 * k as f64 / d.len() as f64,
        "42",
    );
}
