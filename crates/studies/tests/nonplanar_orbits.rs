//! Non-planar relative periodic orbits and the tilt stability of planar motions.
//!
//! Expected values come from outside the code under test: the full 12-dimensional
//! lab-frame field (`FreeSwimmers`, integrated on its own) for the screw; the planar
//! analytic Jacobian for the transverse spectrum of an in-line equilibrium (rotating
//! by π/2 about the common axis maps the lateral in-plane block onto the out-of-plane
//! one: a hand derivation, see `cohesion_studies::orbit::transverse`); reversibility
//! for the tilt multiplier of a symmetric braid (μ⊥ = ±1); finite differences of the
//! flow for the monodromy's odd block; and the classifier's event-timed returns
//! against the Newton-refined period.

mod common;

use cohesion_model::nalgebra::{Matrix3, Rotation3, Vector3};
use cohesion_model::nonplanar::{lab_state, lift};
use cohesion_model::{FreeSwimmers, Kernel3d, NonPlanarPair, PlanarPair};
use cohesion_studies::classify::ClassifyOptions;
use cohesion_studies::classify::nonplanar::{classify_nonplanar, extended, paper_state};
use cohesion_studies::orbit::{
    RefineOptions, refine, refine_nonplanar, transverse_equilibrium, transverse_orbit,
};

#[test]
fn in_line_transverse_spectrum_equals_the_lateral_one() {
    for dy in [1.5, 2.0, 4.0] {
        let t = transverse_equilibrium([0.0, dy, 0.0]);
        let (_, j) = PlanarPair::<Kernel3d>::new().field_and_jacobian(&[0.0, dy, 0.0]);
        // Lateral block (Δx, Δθ) of the planar Jacobian at the in-line equilibrium.
        let (a, b, c, d) = (j[0][0], j[0][2], j[2][0], j[2][2]);
        let (tr, det) = (a + d, a * d - b * c);
        let disc = 0.25 * tr * tr - det;
        let mut want = if disc >= 0.0 {
            vec![[0.5 * tr + disc.sqrt(), 0.0], [0.5 * tr - disc.sqrt(), 0.0]]
        } else {
            vec![[0.5 * tr, (-disc).sqrt()], [0.5 * tr, -(-disc).sqrt()]]
        };
        let mut got = t.eigenvalues.clone();
        for v in [&mut want, &mut got] {
            v.sort_by(|p, q| (p[0], p[1]).partial_cmp(&(q[0], q[1])).unwrap());
        }
        for (g, w) in got.iter().zip(&want) {
            let scale = 1e-9 * (1.0 + w[0].hypot(w[1]));
            assert!(
                (g[0] - w[0]).abs() < scale && (g[1] - w[1]).abs() < scale,
                "Δy = {dy}: {got:?} vs {want:?}"
            );
        }
    }
}

#[test]
fn planar_braid_is_neutral_to_tilt_and_its_odd_block_matches_differences() {
    let q = [1.0, 1.0, 0.0];
    let r = refine::<Kernel3d>(
        cohesion_model::ModelKind::ThreeD,
        q,
        &RefineOptions::with_rtol(1e-12),
    )
    .unwrap();
    let t = transverse_orbit(r.state, r.period, 1e-12).unwrap();
    // Reversibility: μ⊥ ∈ {±1} for a symmetric orbit.
    assert!((t.multiplier - 1.0).abs() < 1e-9, "{t:?}");
    assert_eq!(t.verdict, "neutral");
    // The odd block against central differences of the flow (tilt of n and of d).
    let x = lift(r.state);
    let h = 1e-6;
    for (col, k) in [(0, 2), (1, 5)] {
        let (mut p, mut m) = (x, x);
        p[k] += h;
        m[k] -= h;
        let (fp, fm) = (
            common::flow(&NonPlanarPair::IDENTICAL, &p, r.period),
            common::flow(&NonPlanarPair::IDENTICAL, &m, r.period),
        );
        for (row, i) in [(0, 2), (1, 5)] {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let an = t.odd_block[row + 2 * col];
            assert!(
                (fd - an).abs() < 1e-5 * (1.0 + an.abs()),
                "M[{row},{col}] {an} vs {fd}"
            );
        }
    }
    assert!(
        t.precession.unwrap().abs() > 1.0,
        "a tilt makes the braid precess: {t:?}"
    );
}

#[test]
fn fig15b_relative_periodic_orbit_and_its_screw() {
    let r = refine_nonplanar(
        [1.5, 1.0, 0.0, -15.0, -15.0].into(),
        &RefineOptions::with_rtol(1e-12),
    )
    .unwrap();
    assert!(r.residual < 1e-10, "{}", r.residual);
    // The classifier's event-timed returns give the same period.
    let c = classify_nonplanar(
        paper_state([1.5, 1.0, 0.0, -15.0, -15.0]).unwrap(),
        &ClassifyOptions {
            rtol: 1e-12,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        (c.period.unwrap() - r.period).abs() < 1e-6,
        "{} vs {}",
        c.period.unwrap(),
        r.period
    );
    // ... and the rotation of the pair's frame between its returns is the screw angle.
    let per_return = c.lab_rotation_per_return.unwrap();
    assert!(
        (per_return - r.screw.angle).abs() < 1e-6,
        "{per_return} vs {}",
        r.screw.angle
    );
    // Three periods of the full 12-dimensional field from the orbit's lab state move
    // swimmer 1 by the screw applied three times.
    let x: [f64; 6] = r.state;
    let lab0 = lab_state(&extended(x));
    let lab = common::flow(&FreeSwimmers::<Kernel3d, 3>::new(2), &lab0, 3.0 * r.period);
    let u = Vector3::from(r.screw.axis);
    let q = Rotation3::from_axis_angle(
        &cohesion_model::nalgebra::Unit::new_normalize(u),
        r.screw.angle,
    )
    .into_inner();
    let xt = Vector3::from(r.screw.translation);
    let mut p = Vector3::zeros();
    let mut rot = Matrix3::identity();
    for _ in 0..3 {
        p = q * p + xt;
        rot = q * rot;
    }
    let c1 = Vector3::new(lab[0], lab[1], lab[2]);
    let n1 = Vector3::new(lab[3], lab[4], lab[5]);
    assert!(
        (c1 - p).norm() < 1e-7,
        "swimmer 1 at {c1:?}, screw³ gives {p:?}"
    );
    assert!((n1 - rot * Vector3::y()).norm() < 1e-7);
    // Along the axis the pair advances by the pitch per period.
    assert!(((c1.dot(&u)) - 3.0 * r.screw.pitch).abs() < 1e-7);
    // A first integral (|n|), the flow and the S¹ give multipliers at 1.
    let near_one = r
        .multipliers
        .iter()
        .filter(|z| (z[0] - 1.0).hypot(z[1]) < 1e-3)
        .count();
    assert!(near_one >= 3, "{:?}", r.multipliers);
}

#[test]
fn nonplanar_report_round_trips_with_its_screw_at_the_top_level() {
    let r = refine_nonplanar(
        [1.5, 1.0, 0.0, -15.0, -15.0].into(),
        &RefineOptions::default(),
    )
    .unwrap();
    let v = serde_json::to_value(&r).unwrap();
    let (rad, deg) = (
        v["screw_angle"].as_f64().unwrap(),
        v["screw_angle_deg"].as_f64().unwrap(),
    );
    assert_eq!(rad, r.screw.angle);
    assert!((deg - rad.to_degrees()).abs() < 1e-12 * deg.abs());
    assert!(v["paper_parameters"].is_object());
    let back: cohesion_studies::orbit::NonPlanarOrbitReport = serde_json::from_value(v).unwrap();
    assert_eq!(back, r);
}
