//! The classifier for unequal swimmers (`docs/classifier.md`, "Unequal swimmers"):
//! which symmetries survive (checked against finite differences of the maps), the
//! section method on a field with a known limit cycle (the Hopf normal form: period
//! 2π, cycle |d − (0, 3)| = 1), an unequal collision against a plain integration,
//! and a symmetry-filled unequal diagram against the computed one.

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
use cohesion_model::symmetry::{exchange, mirror, reversor, time_reversal};
use cohesion_model::{
    Contact, Kernel, Kernel2d, Kernel3d, ModelKind, PairKinematics, PairModel, PairParameters,
    PlanarPair, VectorField,
};
use cohesion_studies::Silent;
use cohesion_studies::classify::{ClassifyOptions, MotionClass, classify_model, classify_pair};
use cohesion_studies::sweep::{Discard, PlanarGrid, SweepOptions, sweep_planar};

const P: PairParameters = PairParameters {
    speed_ratio: 1.1,
    length_ratio: 1.2,
};
const POINTS: [[f64; 3]; 4] = [
    [0.9, 1.7, 0.5],
    [-1.6, 0.8, -2.2],
    [2.3, -1.1, 1.3],
    [0.4, -2.5, 3.0],
];

/// The Jacobian of a map g at q by central differences (h = 1e-6), applied to v.
fn dmap(g: fn([f64; 3]) -> [f64; 3], q: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    let h = 1e-6;
    let mut out = [0.0; 3];
    for j in 0..3 {
        let (mut a, mut b) = (q, q);
        a[j] += h;
        b[j] -= h;
        let (ga, gb) = (g(a), g(b));
        for i in 0..3 {
            out[i] += (ga[i] - gb[i]) / (2.0 * h) * v[j];
        }
    }
    out
}

/// max_k |F(g q) − s Dg(q) F(q)|_k over the points: 0 for a symmetry (s = 1) or a
/// reversor (s = −1).
fn defect<K: Kernel>(p: PairParameters, g: fn([f64; 3]) -> [f64; 3], s: f64) -> f64 {
    let pair = PlanarPair::<K>::with_parameters(p);
    POINTS
        .iter()
        .map(|&q| {
            let (fg, dg) = (pair.field(&g(q)), dmap(g, q, pair.field(&q)));
            (0..3)
                .map(|k| (fg[k] - s * dg[k]).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

fn mirror_after_reversal(q: [f64; 3]) -> [f64; 3] {
    mirror(time_reversal(q))
}

#[test]
fn the_mirror_and_the_time_reversal_survive_the_exchange_does_not() {
    for (name, d) in [
        (
            "3d",
            [
                defect::<Kernel3d>(P, mirror, 1.0),
                defect::<Kernel3d>(P, time_reversal, -1.0),
            ],
        ),
        (
            "2d",
            [
                defect::<Kernel2d>(P, mirror, 1.0),
                defect::<Kernel2d>(P, time_reversal, -1.0),
            ],
        ),
    ] {
        assert!(d[0] < 1e-8 && d[1] < 1e-8, "{name}: M, T defects {d:?}");
    }
    // E (a symmetry) and R = E∘T (a reversor) hold for identical swimmers only.
    let id = PairParameters::IDENTICAL;
    assert!(defect::<Kernel3d>(id, exchange, 1.0) < 1e-8);
    assert!(defect::<Kernel3d>(id, reversor, -1.0) < 1e-8);
    assert!(defect::<Kernel3d>(P, exchange, 1.0) > 1e-3);
    assert!(defect::<Kernel3d>(P, reversor, -1.0) > 1e-3);
    assert!(defect::<Kernel2d>(P, reversor, -1.0) > 1e-3);
    // M∘T, a reversor, fixes (Δx, 0, 0) (and Δθ = π): its fixed set is a line.
    let q = [0.7, 0.0, 0.0];
    assert_eq!(mirror_after_reversal(q), q);
    assert!(defect::<Kernel3d>(P, mirror_after_reversal, -1.0) < 1e-8);
    let moved = [0.7, 1e-3, 0.0];
    assert_ne!(mirror_after_reversal(moved), moved);
    // The classifier's own probe agrees.
    use cohesion_studies::classify::planar::reversible::exchange_symmetric;
    assert!(exchange_symmetric(&PlanarPair::<Kernel3d>::new()));
    assert!(exchange_symmetric(&PlanarPair::<Kernel2d>::new()));
    assert!(exchange_symmetric(&cohesion_studies::ring_pair()));
    assert!(!exchange_symmetric(
        &PlanarPair::<Kernel2d>::with_parameters(P)
    ));
    assert!(!exchange_symmetric(
        &PlanarPair::<Kernel3d>::with_parameters(P)
    ));
}

/// The Hopf normal form about (0, 3) in (Δx, Δy), Δθ decaying: the attracting cycle
/// |d − (0, 3)| = 1 of period 2π (ω = 1); swimmer 1 does not turn.
#[derive(Clone, Copy)]
struct Hopf;
impl VectorField for Hopf {
    fn dim(&self) -> usize {
        3
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt.copy_from_slice(&PairModel::field(self, &[x[0], x[1], x[2]]));
    }
}
impl PairModel for Hopf {
    fn name(&self) -> &'static str {
        "hopf"
    }
    fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        let (x, y) = (q[0], q[1] - 3.0);
        let r2 = x * x + y * y;
        [x * (1.0 - r2) - y, y * (1.0 - r2) + x, -q[2]]
    }
    fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        let f = PairModel::field(self, q);
        PairKinematics {
            v1: [0.0, 1.0].into(),
            v2: [f[0], 1.0 + f[1]].into(),
            omega1: 0.0,
            omega2: f[2],
        }
    }
    fn gap(&self, _: &Contact, q: &[f64; 3]) -> f64 {
        q[0].hypot(q[1]) - 1.0
    }
}

#[test]
fn a_limit_cycle_is_found_and_closes() {
    // Options of unequal swimmers select the section method (the Hopf field has no
    // reversor either).
    let o = ClassifyOptions {
        pair: PairParameters::new(1.1, 1.0).unwrap(),
        ..ClassifyOptions::default()
    };
    use cohesion_studies::classify::planar::reversible::exchange_symmetric;
    assert!(!exchange_symmetric(&Hopf));
    let c = classify_pair(&Hopf, [0.5, 3.0, 0.3], &o).unwrap();
    assert!(
        matches!(c.class, MotionClass::Braid | MotionClass::ComplexBraid),
        "{c:?}"
    );
    assert!(c.reason.contains("limit cycle"), "{}", c.reason);
    let cycle = c.cycle.expect("the cycle");
    assert_eq!(cycle.returns, 1);
    assert!(cycle.contraction.unwrap() < 1e-2); // exp(−4π) per period
    let period = c.period.unwrap();
    assert!((period - std::f64::consts::TAU).abs() < 1e-6, "{period}");
    // The maximum of |d| on the cycle is at (0, 4), Δθ → 0.
    let p = cycle.point;
    assert!(p[0].abs() < 1e-6 && (p[1] - 4.0).abs() < 1e-6, "{p:?}");
    // Independent: integrate from the point over the period at a tighter tolerance.
    let mut s = Dop853::with_tolerances(1e-13, 1e-15).unwrap();
    let opts = IntegrateOptions {
        max_steps: 1_000_000,
        sampling: Sampling::Ends,
    };
    let tr = integrate(&Hopf, &mut s, 0.0, &p, period, &[], opts).unwrap();
    let end = tr.final_state();
    for k in 0..2 {
        assert!((end[k] - p[k]).abs() < 1e-6, "{end:?} vs {p:?}");
    }
}

#[test]
fn the_faster_swimmer_runs_into_the_braid_partner() {
    // The Fig. 8c braid start with u = 1.1: a collision, at the first time the
    // contact gap of a plain integration (no events, fine samples) reaches zero.
    let p = PairParameters::new(1.1, 1.0).unwrap();
    let o = ClassifyOptions {
        pair: p,
        ..ClassifyOptions::default()
    };
    let c = classify_model(ModelKind::ThreeD, [1.0, 1.0, 0.0], &o).unwrap();
    assert_eq!(c.class, MotionClass::Collision, "{c:?}");
    let pair = PlanarPair::<Kernel3d>::with_parameters(p);
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let dt = 1e-4;
    let opts = IntegrateOptions {
        max_steps: 1_000_000,
        sampling: Sampling::Every(dt),
    };
    let tr = integrate(&pair, &mut s, 0.0, &[1.0, 1.0, 0.0], 4.46, &[], opts).unwrap();
    let contact = Contact::default();
    let first = (0..tr.len())
        .find(|&k| {
            let x = tr.state(k);
            pair.gap(&contact, &[x[0], x[1], x[2]]) <= 0.0
        })
        .expect("contact before t = 4.46");
    let t_contact = tr.t[first];
    let t_event = c.t_event.unwrap();
    assert!(
        (t_event - t_contact).abs() <= dt + 1e-9,
        "{t_event} vs {t_contact}"
    );
}

#[test]
fn a_filled_unequal_diagram_equals_the_computed_one() {
    let o = ClassifyOptions {
        pair: PairParameters::new(1.1, 1.0).unwrap(),
        t_max: 300.0,
        ..ClassifyOptions::default()
    };
    let ax = cohesion_studies::sweep::Axis::new(-2.0, 2.0, 9);
    // The mirror orbits: at Δθ = 0 the columns Δx ≥ 0 (5 of 9), on ±0.7 one slice.
    for (dtheta, orbits) in [(vec![0.0], 5 * 9), (vec![-0.7, 0.7], 81)] {
        let grid = PlanarGrid {
            dx: ax,
            dy: ax,
            dtheta,
        };
        let points = grid.points().unwrap();
        let run = |symmetry| {
            let so = SweepOptions {
                symmetry,
                threads: Some(2),
                ..SweepOptions::default()
            };
            sweep_planar(ModelKind::ThreeD, &points, &o, &so, &Silent, &Discard).unwrap()
        };
        let (filled, computed) = (run(true), run(false));
        // Only the mirror (with the exchange, Δθ = 0 would need 5 · 5 = 25).
        assert_eq!(filled.computed, orbits);
        assert_eq!(computed.computed, points.len());
        for (a, b) in filled.items.iter().zip(&computed.items) {
            let (a, b) = (a.result.as_ref().unwrap(), b.result.as_ref().unwrap());
            assert_eq!(a.class, b.class, "{:?}", points);
            match (a.t_event, b.t_event) {
                (Some(x), Some(y)) => assert!((x - y).abs() <= 1e-6 * (1.0 + y), "{x} vs {y}"),
                (x, y) => assert_eq!(x, y),
            }
        }
    }
    // The exchange images may not be used: at Δθ = 0 the class of (Δx, Δy) and of
    // (−Δx, −Δy) differ somewhere (the faster swimmer behind or ahead).
    let at = |q| classify_model(ModelKind::ThreeD, q, &o).unwrap().class;
    assert_ne!(at([0.0, -2.0, 0.0]), at([0.0, 2.0, 0.0]));
}
