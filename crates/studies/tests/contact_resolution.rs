//! The classifier at a contact distance far below what DOP853 resolves: the
//! configuration (Δx, Δy, Δθ) = (−1.35, 0, 0) collides, and with contact distances
//! of 10⁻¹² the adaptive step underflows before the event function changes sign.
//! That is the collision the event stands for, not a failure. Near contact the gap
//! closes like (t* − t)^{1/3} (ḋ ~ gap⁻²), so the collision time converges as the
//! contact distance falls: the reference is the same configuration at a contact
//! distance the integrator resolves (10⁻⁴), whose time differs from t* by ~10⁻¹².

use cohesion_model::ModelKind;
use cohesion_studies::classify::classify_model;
use cohesion_studies::{ClassifyOptions, MotionClass};

fn collision_time(contact: f64) -> f64 {
    let o = ClassifyOptions {
        charge_contact: contact,
        body_contact: contact,
        ..Default::default()
    };
    let c = classify_model(ModelKind::ThreeD, [-1.35, 0.0, 0.0], &o).unwrap();
    assert_eq!(c.class, MotionClass::Collision, "contact {contact}");
    c.t_event.unwrap()
}

#[test]
fn a_contact_below_the_resolution_is_the_collision() {
    let resolved = collision_time(1e-4);
    let tiny = collision_time(1e-12);
    assert!((tiny - resolved).abs() < 1e-9, "{tiny} vs {resolved}");
    // The contact is reached later at the smaller distance, never earlier.
    assert!(tiny >= resolved);
}

/// A step-size underflow far from contact has another cause (here a tolerance the
/// arithmetic cannot meet) and stays an error: it is not a collision.
#[test]
fn an_underflow_far_from_contact_is_not_a_collision() {
    let o = ClassifyOptions {
        rtol: 1e-300,
        ..Default::default()
    };
    let c = classify_model(ModelKind::ThreeD, [1.0, 1.0, 0.0], &o);
    assert!(
        c.as_ref()
            .is_err_and(|e| e.to_string().contains("underflow")),
        "{c:?}"
    );
}
