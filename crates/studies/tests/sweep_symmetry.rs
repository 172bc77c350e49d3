//! Phase diagrams filled from symmetry images (`sweep_planar` with
//! `SweepOptions::symmetry`) against fully computed ones: the same classes, the same
//! evidence up to the map of the module `sweep::symmetry` and the integration's
//! accuracy, one classifier call per orbit (counted independently of the code, from
//! the grid's index arithmetic), and the engine's guarantees (shards, resume, sink).

use std::f64::consts::PI;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use cohesion_model::ModelKind;
use cohesion_studies::classify::{Classification, classify_model};
use cohesion_studies::sweep::symmetry::PlanarOrbits;
use cohesion_studies::sweep::{
    Axis, Discard, PlanarGrid, Shard, SweepOptions, SweepResult, sweep_orbits, sweep_planar,
};
use cohesion_studies::{ClassifyOptions, Result, Silent};

/// Relative tolerance of the continuous evidence (times, angles, displacements): a
/// filled point and its direct classification are two integrations (rtol 1e-10)
/// whose events are located to ~1e-7 relative (observed at most 2e-6 on these grids).
const TOL: f64 = 1e-5;

type Run = SweepResult<[f64; 3], Classification>;

fn grid(dx: Axis, dy: Axis, dtheta: &[f64]) -> Vec<[f64; 3]> {
    let dtheta = dtheta.to_vec();
    PlanarGrid { dx, dy, dtheta }.points().unwrap()
}

fn diagram(model: ModelKind, points: &[[f64; 3]], options: &SweepOptions) -> Run {
    let o = ClassifyOptions::default();
    sweep_planar(model, points, &o, options, &Silent, &Discard).unwrap()
}

fn symmetry(on: bool) -> SweepOptions {
    SweepOptions {
        symmetry: on,
        ..SweepOptions::default()
    }
}

fn close(a: Option<f64>, b: Option<f64>, what: &str) {
    match (a, b) {
        (None, None) => {}
        (Some(a), Some(b)) => {
            let d = (a - b).abs();
            assert!(d <= TOL * b.abs().max(1.0), "{what}: {a} vs {b}");
        }
        _ => panic!("{what}: {a:?} vs {b:?}"),
    }
}

/// A filled classification against the direct one at the same point.
fn same(f: &Classification, c: &Classification, at: [f64; 3]) {
    let at = format!("{at:?}");
    assert_eq!(f.class, c.class, "class at {at}");
    assert_eq!(f.reason, c.reason, "reason at {at}");
    // Recomputed at the point, as the classifier does: the same bits.
    assert_eq!(
        f.residual.to_bits(),
        c.residual.to_bits(),
        "residual at {at}"
    );
    assert_eq!(f.self_intersections, c.self_intersections, "at {at}");
    assert_eq!(f.heading_reversals, c.heading_reversals, "at {at}");
    assert_eq!(f.mutual_crossings, c.mutual_crossings, "at {at}");
    close(f.t_event, c.t_event, &format!("t_event at {at}"));
    close(f.period, c.period, &format!("period at {at}"));
    // A heading change of ±π may wrap either way.
    let wrapped = |r: Option<f64>| r.map(|r| (r + PI).rem_euclid(2.0 * PI) - PI);
    close(
        wrapped(f.rotation),
        wrapped(c.rotation),
        &format!("rotation at {at}"),
    );
    assert_eq!(f.crossings.len(), c.crossings.len(), "crossings at {at}");
    for (a, b) in f.crossings.iter().zip(&c.crossings) {
        close(Some(*a), Some(*b), &format!("crossing at {at}"));
    }
    for (a, b) in [(f.windings, c.windings), (f.translation, c.translation)] {
        assert_eq!(a.is_some(), b.is_some(), "evidence at {at}");
        for k in 0..2 {
            close(
                a.map(|v| v[k]),
                b.map(|v| v[k]),
                &format!("pair {k} at {at}"),
            );
        }
    }
}

/// The filled diagram against the computed one; returns the points computed.
fn filled_equals_computed(model: ModelKind, points: &[[f64; 3]]) -> usize {
    let (filled, computed) = (
        diagram(model, points, &symmetry(true)),
        diagram(model, points, &symmetry(false)),
    );
    assert_eq!(computed.computed, points.len());
    assert_eq!(filled.items.len(), points.len());
    for (f, c) in filled.items.iter().zip(&computed.items) {
        assert_eq!((f.index, f.point), (c.index, c.point));
        same(
            f.result.as_ref().unwrap(),
            c.result.as_ref().unwrap(),
            c.point,
        );
    }
    filled.computed
}

#[test]
fn a_filled_3d_diagram_equals_the_computed_one() {
    // n × n at Δθ = 0: the orbits of (i, j) under i → n−1−i, j → n−1−j.
    let a = Axis::new(-3.0, 3.0, 9);
    let points = grid(a, a, &[0.0]);
    assert_eq!(filled_equals_computed(ModelKind::ThreeD, &points), 5 * 5);
    // The slices ±π/6: (i, j, +) ↔ (n−1−i, j, −), no fixed point.
    let points = grid(a, a, &[-PI / 6.0, PI / 6.0]);
    assert_eq!(filled_equals_computed(ModelKind::ThreeD, &points), 9 * 9);
}

#[test]
fn a_filled_ring_diagram_equals_the_computed_one() {
    let a = Axis::new(-2.0, 2.0, 5);
    let points = grid(a, a, &[0.0]);
    assert_eq!(filled_equals_computed(ModelKind::Ring, &points), 3 * 3);
    let points = grid(a, Axis::new(1.0, 2.0, 2), &[-PI / 4.0, PI / 4.0]);
    assert_eq!(filled_equals_computed(ModelKind::Ring, &points), 5 * 2);
}

#[test]
fn the_classifier_is_called_once_per_orbit() {
    let a = Axis::new(-3.0, 3.0, 7);
    let points = grid(a, a, &[0.0, PI / 2.0, -PI / 2.0]);
    let orbits = PlanarOrbits::new(ModelKind::ThreeD, &points);
    // 4 × 4 on Δθ = 0, 7 × 7 for the pair ±π/2.
    let expected = 16 + 49;
    assert_eq!(orbits.count(), expected);
    let calls = AtomicUsize::new(0);
    let o = ClassifyOptions::default();
    let job = |q: &[f64; 3]| {
        calls.fetch_add(1, Ordering::Relaxed);
        classify_model(ModelKind::ThreeD, *q, &o)
    };
    let r = sweep_orbits(&points, &orbits, job, &symmetry(true), &Silent, &Discard).unwrap();
    assert_eq!(calls.load(Ordering::Relaxed), expected);
    assert_eq!((r.computed, r.items.len()), (expected, points.len()));
}

#[test]
fn an_asymmetric_grid_computes_what_has_no_image() {
    // −3:2:12 has no value whose negative is a value: everything computed, the
    // same bits as without symmetry.
    let a = Axis::new(-3.0, 2.0, 12);
    let points = grid(a, a, &[0.0]);
    let (on, off) = (
        diagram(ModelKind::ThreeD, &points, &symmetry(true)),
        diagram(ModelKind::ThreeD, &points, &symmetry(false)),
    );
    assert_eq!(on.computed, points.len());
    assert_eq!(format!("{:?}", on.items), format!("{:?}", off.items));
    // −3:2:11 holds −2:2 in steps of 0.5: the classes of x are −3, −2.5, 0 and the
    // four pairs ±0.5 … ±2, so 7 × 7 orbits on Δθ = 0.
    let a = Axis::new(-3.0, 2.0, 11);
    let points = grid(a, a, &[0.0]);
    assert_eq!(PlanarOrbits::new(ModelKind::ThreeD, &points).count(), 49);
}

#[test]
fn shards_resume_and_the_sink_see_the_same_results() {
    let a = Axis::new(-3.0, 3.0, 7);
    let points = grid(a, a, &[0.0]);
    let full = diagram(ModelKind::ThreeD, &points, &symmetry(true));
    let text = |r: &Run| format!("{:?}", r.items);
    // Shards: each recomputes the representatives of its points; the union is the
    // whole run, bit for bit.
    let mut union = Vec::new();
    for k in 1..=3 {
        let o = SweepOptions {
            shard: Some(Shard { k, n: 3 }),
            threads: Some(k),
            ..SweepOptions::default()
        };
        union.extend(diagram(ModelKind::ThreeD, &points, &o).items);
    }
    union.sort_by_key(|it| it.index);
    assert_eq!(format!("{union:?}"), text(&full));
    // Resume: the even indices done before (among them representatives).
    let seen = Mutex::new(Vec::new());
    let sink = |i: usize, _: &[f64; 3], _: &Result<Classification>| {
        seen.lock().unwrap().push(i);
        Ok(())
    };
    let o = SweepOptions {
        skip: (0..points.len()).step_by(2).collect(),
        ..SweepOptions::default()
    };
    let c = ClassifyOptions::default();
    let rest = sweep_planar(ModelKind::ThreeD, &points, &c, &o, &Silent, &sink).unwrap();
    let odd: Vec<_> = full.items.iter().filter(|it| it.index % 2 == 1).collect();
    assert_eq!(
        format!("{:?}", rest.items.iter().collect::<Vec<_>>()),
        format!("{odd:?}")
    );
    let mut seen = seen.into_inner().unwrap();
    seen.sort_unstable();
    assert_eq!(seen, (1..points.len()).step_by(2).collect::<Vec<_>>());
    assert_eq!(rest.skipped, points.len().div_ceil(2));
}

/// A rotating periodic orbit's evidence: swimmer 1 turns by φ about the point c,
/// so over a period it moves by (1 − R(φ)) c and swimmer 2 (at d) by R(φ)(d − c) + c − d.
fn rotating(phi: f64, c: [f64; 2]) -> Classification {
    let (s, co) = phi.sin_cos();
    let rot = |v: [f64; 2]| [co * v[0] - s * v[1], s * v[0] + co * v[1]];
    let r = rot(c);
    Classification {
        class: cohesion_studies::MotionClass::Orbit,
        t_event: Some(4.0),
        period: Some(8.0),
        crossings: vec![0.0, 4.0],
        windings: Some([phi / (2.0 * PI), phi / (2.0 * PI) + 1.0]),
        rotation: Some(phi),
        translation: Some([c[0] - r[0], c[1] - r[1]]),
        self_intersections: Some([1, 2]),
        heading_reversals: Some([3, 4]),
        mutual_crossings: Some(5),
        residual: 0.5,
        evaluations: 1000,
        reason: "periodic".into(),
        cycle: None,
    }
}

#[test]
fn the_evidence_map_follows_the_motion() {
    use cohesion_studies::sweep::symmetry::Image;
    let (phi, c, d) = (0.7, [0.3, -1.1], [1.5, 0.4]);
    let orbit = rotating(phi, c);
    let q = [d[0], d[1], 0.0];
    // The exchange: swimmer 2's evidence, its displacement from the rigid motion.
    let e = Image::Reversal.map(q, &orbit);
    let (s, co) = phi.sin_cos();
    let (ux, uy) = (d[0] - c[0], d[1] - c[1]);
    let moved = [
        co * ux - s * uy + c[0] - d[0],
        s * ux + co * uy + c[1] - d[1],
    ];
    let t = e.translation.unwrap();
    assert!((t[0] - moved[0]).abs() < 1e-14 && (t[1] - moved[1]).abs() < 1e-14);
    assert_eq!(
        e.windings,
        Some([orbit.windings.unwrap()[1], orbit.windings.unwrap()[0]])
    );
    assert_eq!(
        (e.self_intersections, e.heading_reversals),
        (Some([2, 1]), Some([4, 3]))
    );
    let unchanged = |m: &Classification| {
        let (r, x) = (m.reason.clone(), m.crossings.clone());
        (
            m.class,
            m.period,
            m.t_event,
            x,
            m.mutual_crossings,
            m.evaluations,
            r,
        )
    };
    assert_eq!(unchanged(&e), unchanged(&orbit));
    assert_eq!(e.rotation, Some(phi));
    // The mirror: headings and x reversed.
    let m = Image::Mirror.map(q, &orbit);
    assert_eq!(m.rotation, Some(-phi));
    let (w, b) = (orbit.windings.unwrap(), orbit.translation.unwrap());
    assert_eq!(m.windings, Some([-w[0], -w[1]]));
    assert_eq!(m.translation, Some([-b[0], b[1]]));
    assert_eq!(
        (m.self_intersections, m.heading_reversals),
        (Some([1, 2]), Some([3, 4]))
    );
    assert_eq!(Image::Mirror.map(q, &rotating(PI, c)).rotation, Some(PI));
    // MT: the mirror of the exchange.
    assert_eq!(
        Image::MirrorReversal.map(q, &orbit),
        Image::Mirror.map(q, &e)
    );
}

#[test]
fn images_are_found_across_signed_zeros_and_the_wrap_of_pi() {
    use cohesion_studies::sweep::symmetry::Image;
    let points = [
        [0.0, 1.0, PI],
        [-0.0, 1.0, -PI],
        [1.0, 1.0, PI],
        [-1.0, 1.0, PI],
        [2.0, -0.0, 0.0],
        [2.0, 0.0, -0.0],
        [-2.0, 0.0, 0.0],
        [f64::NAN, 1.0, 0.0],
        [f64::NAN, 1.0, 0.0],
    ];
    let orbits = PlanarOrbits::new(ModelKind::ThreeD, &points);
    let of: Vec<(usize, Image)> = (0..points.len()).map(|i| orbits.of(i)).collect();
    assert_eq!(of[1], (0, Image::Same));
    assert_eq!(of[3], (2, Image::Mirror));
    assert_eq!(of[5], (4, Image::Same));
    assert_eq!(of[6], (4, Image::Mirror));
    // Not finite: computed (its error is its own).
    assert_eq!((of[7], of[8]), ((7, Image::Same), (8, Image::Same)));
    assert_eq!(orbits.count(), 5);
}
