//! A back-to-back pair on a line (Δx = 0, Δy = −1.5, Δθ = π: swimmer 2 behind
//! swimmer 1, heading the other way) is drawn together below the separation of its
//! in-line equilibrium (~1.65) until the rear charges meet, where the field is
//! singular (ḋ ~ (d − d_c)⁻²). The collision with a contact distance far below what
//! DOP853 can resolve (10⁻¹²) must be reported as a collision, not a step-size
//! underflow, at the time an independent computation gives: by the mirror symmetry
//! the motion stays on the line, so the separation obeys ḋ = g(d) (g from the field
//! of the pair) and the time to contact is the quadrature t* = ∫ dd / |g(d)| from
//! the contact separation d_c to the start (composite Simpson; the integrand vanishes
//! like (d − d_c)² at contact, so the last 10⁻⁴ of separation take ~10⁻¹² time).

use cohesion_model::{Contact, FreeSwimmers, Kernel3d, ModelKind, VectorField};
use cohesion_studies::simulate::{EventKind, Initial, RunOptions, simulate};

/// The start separation (swimmer 2 at Δy = −START).
const START: f64 = 1.5;

/// The planar lab state of the head-on pair at separation `d`.
fn state(d: f64) -> Vec<f64> {
    Initial::planar(ModelKind::ThreeD, [0.0, -d, std::f64::consts::PI])
        .unwrap()
        .x0
}

/// ḋ at separation `d`, from the field of the pair.
fn closing_rate(field: &FreeSwimmers<Kernel3d, 2>, d: f64) -> f64 {
    let x = state(d);
    let mut v = vec![0.0; x.len()];
    field.eval(0.0, &x, &mut v);
    let r = [x[4] - x[0], x[5] - x[1]];
    let w = [v[4] - v[0], v[5] - v[1]];
    (r[0] * w[0] + r[1] * w[1]) / r[0].hypot(r[1])
}

/// t* by composite Simpson over [d_c, START].
fn quadrature_time() -> f64 {
    let field = FreeSwimmers::<Kernel3d, 2>::new(2);
    let gap = Contact::new(1e-12, 1e-12).unwrap().gap::<2>(&state(START));
    let d_c = START - gap.distance; // the charge distance falls one for one with d
    let n = 20_000;
    let h = (START - d_c) / n as f64;
    let f = |d: f64| {
        if d - d_c < 1e-9 {
            0.0
        } else {
            1.0 / closing_rate(&field, d).abs()
        }
    };
    let sum: f64 = (0..=n)
        .map(|k| {
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(d_c + k as f64 * h)
        })
        .sum();
    sum * h / 3.0
}

#[test]
fn a_contact_below_resolution_is_a_collision_at_the_quadrature_time() {
    let t_star = quadrature_time();
    let run = RunOptions {
        t_end: 1.0,
        charge_contact: 1e-12,
        body_contact: 1e-12,
        ..RunOptions::default()
    };
    let init = Initial::planar(ModelKind::ThreeD, [0.0, -START, std::f64::consts::PI]).unwrap();
    let out = simulate(init, &run).expect("a collision, not a step-size underflow");
    let e = out.events.last().expect("an event");
    assert_eq!(e.kind, EventKind::Collision);
    assert!(
        (e.t - t_star).abs() < 1e-8,
        "collision at {}, quadrature {t_star}",
        e.t
    );
    assert!(e.distance < 1e-3, "closest charges {}", e.distance);
}
