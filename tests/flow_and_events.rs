//! The flow field and the swimmer events against independent computations.
//!
//! * The induced flow u = Σ ±r/|r|ᵖ is incompressible away from the charges in its
//!   own dimension (∇·(r/|r|³) = 0 in 3D, ∇·(r/|r|²) = 0 in 2D), and it is the
//!   velocity the field adds to the self-propulsion at the other swimmers' beads.
//! * Divergence event time: co-linear swimmers facing away separate at
//!   d|Δy|/dt = 2 − 4|Δy|/(Δy² − 1)² (3D) or 2 − 2/(Δy² − 1) (2D)
//!   (Mabrouk & Floryan §III.B–C), so they reach the separation R at
//!   t = ∫ dy / rate(y) from the start, computed here by Simpson's rule.
//! * Collision event: the state at the event is in contact at exactly the contact
//!   distance, and tightening the tolerance changes the event time by less than the
//!   looser tolerance.

use cohesion::analysis::{Dop853, IntegrateOptions, Termination, integrate};
use cohesion::model::nalgebra::{Vector2, Vector3};
use cohesion::model::{
    Contact, Divergence, EventFunction, FreeSwimmers, Kernel, Kernel2d, Kernel3d, Swimmer,
    VectorField, flow_velocity, pack, planar_pair,
};

#[test]
fn flow_is_divergence_free_in_its_own_dimension() {
    let s3 = [
        Swimmer::new(0, Vector3::new(0.0, 0.0, 0.0), Vector3::new(0.0, 1.0, 0.0)).unwrap(),
        Swimmer::new(
            1,
            Vector3::new(1.3, -0.4, 0.7),
            Vector3::new(1.0, 0.2, -0.3),
        )
        .unwrap(),
    ];
    let h = 1e-4;
    for p in [Vector3::new(0.7, 0.9, -0.4), Vector3::new(-2.0, 1.0, 3.0)] {
        let mut div = 0.0;
        for k in 0..3 {
            let mut e = Vector3::zeros();
            e[k] = h;
            div += (flow_velocity::<Kernel3d, 3>(&s3, &(p + e))[k]
                - flow_velocity::<Kernel3d, 3>(&s3, &(p - e))[k])
                / (2.0 * h);
        }
        assert!(div.abs() < 1e-7, "3D divergence {div} at {p:?}");
    }
    let s2: Vec<Swimmer<2>> = planar_pair::<2>([1.2, 0.4, 0.8]).unwrap().to_vec();
    let p = Vector2::new(-0.6, 1.1);
    let mut div = 0.0;
    for k in 0..2 {
        let mut e = Vector2::zeros();
        e[k] = h;
        div += (flow_velocity::<Kernel2d, 2>(&s2, &(p + e))[k]
            - flow_velocity::<Kernel2d, 2>(&s2, &(p - e))[k])
            / (2.0 * h);
    }
    assert!(div.abs() < 1e-7, "2D divergence {div}");
}

#[test]
fn field_is_self_propulsion_plus_the_others_flow() {
    let pair = planar_pair::<2>([1.2, 0.4, 0.8]).unwrap();
    let x = pack(&pair);
    let f = FreeSwimmers::<Kernel3d, 2>::new(2);
    let mut beads = vec![0.0; 8];
    f.bead_velocities(&x, &mut beads);
    for (i, other) in [(0usize, 1usize), (1, 0)] {
        let s = &pair[i];
        let others = [pair[other]];
        let vf = s.orientation + flow_velocity::<Kernel3d, 2>(&others, &s.source());
        let vb = s.orientation + flow_velocity::<Kernel3d, 2>(&others, &s.sink());
        for k in 0..2 {
            assert!((beads[4 * i + k] - vf[k]).abs() < 1e-14);
            assert!((beads[4 * i + 2 + k] - vb[k]).abs() < 1e-14);
        }
    }
}

fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for k in 1..n {
        s += f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

fn divergence_time<K: Kernel>(rate: impl Fn(f64) -> f64) {
    let (y0, radius) = (2.5, 20.0);
    let expected = simpson(|y| 1.0 / rate(y), y0, radius, 20_000);
    let x0 = pack(&planar_pair::<2>([0.0, -y0, std::f64::consts::PI]).unwrap());
    let f = FreeSwimmers::<K, 2>::new(2);
    let ev = Divergence::<2>::new(radius).unwrap();
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let tr = integrate(
        &f,
        &mut s,
        0.0,
        &x0,
        100.0,
        &[&ev as &dyn EventFunction],
        IntegrateOptions::default(),
    )
    .unwrap();
    assert_eq!(tr.termination, Termination::Event(0));
    let t = tr.events[0].t;
    assert!(
        (t - expected).abs() < 1e-9,
        "{}: divergence at {t}, quadrature {expected}",
        K::NAME
    );
}

#[test]
fn divergence_event_time_matches_quadrature() {
    divergence_time::<Kernel3d>(|y| 2.0 - 4.0 * y / (y * y - 1.0).powi(2));
    divergence_time::<Kernel2d>(|y| 2.0 - 2.0 / (y * y - 1.0));
}

#[test]
fn collision_event_is_located_at_contact() {
    // Paper Fig. 8a configuration.
    let x0 = pack(&planar_pair::<2>([0.5, 0.0, 0.0]).unwrap());
    let f = FreeSwimmers::<Kernel3d, 2>::new(2);
    let contact = Contact::default();
    let ev = contact.event::<2>();
    let run = |rtol: f64| {
        let mut s = Dop853::with_tolerances(rtol, rtol * 1e-2).unwrap();
        integrate(
            &f,
            &mut s,
            0.0,
            &x0,
            10.0,
            &[&ev as &dyn EventFunction],
            IntegrateOptions::default(),
        )
        .unwrap()
    };
    let (loose, tight) = (run(1e-8), run(1e-12));
    assert_eq!(tight.termination, Termination::Event(0));
    let g = contact.gap::<2>(tight.final_state());
    assert!(g.value.abs() < 1e-10, "gap at the event {}", g.value);
    assert!((loose.events[0].t - tight.events[0].t).abs() < 1e-7);
    let mut dx = vec![0.0; 8];
    f.eval(0.0, tight.final_state(), &mut dx);
    assert!(dx.iter().all(|v| v.is_finite()));
}
