//! Relative periodic orbits of the swimmer pair.
//!
//! Expected values from outside the refinement: the return time measured by event
//! location in the classifier at a tighter tolerance; tolerance invariance of the
//! period; the Floquet theory of a family in a reversible system (every multiplier 1,
//! split numerically by at most the derived tolerance ε^(1/j) for a Jordan block of
//! size j, ε the trivial-multiplier error); the mirror symmetry of braids started on
//! Δθ = 0 (their half-period point is the mirror image of the start); and the
//! paper's classes for Figs. 8c, 8d and 10a; for the rings, the classifier's return
//! time of their oscillatory orbit.

use cohesion_model::{Kernel3d, ModelKind};
use cohesion_studies::classify::{ClassifyOptions, classify, classify_pair};
use cohesion_studies::orbit::{
    FamilyOptions, FixedSet, RefineOptions, family, refine, refine_pair,
};
use cohesion_studies::ring_pair;

fn rtol(r: f64) -> RefineOptions {
    RefineOptions::with_rtol(r)
}

#[test]
fn braid_of_fig8c_is_periodic_with_unit_multipliers() {
    let r = refine::<Kernel3d>(ModelKind::ThreeD, [1.0, 1.0, 0.0], &rtol(1e-12)).unwrap();
    assert_eq!(r.kind, "braid");
    assert_eq!(r.symmetry, FixedSet::R);
    assert!(r.residual < 1e-10, "periodicity residual {}", r.residual);
    assert!(r.floquet.trivial_multiplier_error < 1e-9);
    for z in &r.multipliers {
        assert!(
            (z[0] - 1.0).hypot(z[1]) <= r.floquet.unit_multiplier_tolerance,
            "{z:?} vs tolerance {}",
            r.floquet.unit_multiplier_tolerance
        );
    }
    // A Jordan block: the period changes along the family (shear ≠ 0).
    assert!(r.floquet.jordan_block >= 2 && r.period_shear.abs() > 1.0);
    // Braids translate: no rotation per period.
    assert!(r.drift.rotation.abs() < 1e-8 && r.drift.centre.is_none());
    // Newton converges at once from the located return (quadratic tail).
    assert!(r.residual_history.last().unwrap() < &1e-14);
    // Full-period shooting (no symmetry used) finds the same period.
    let fp = r.full_period_check.unwrap();
    assert!(
        (fp[0] - r.period).abs() < 1e-8 && fp[1] < 1e-9,
        "{fp:?} vs {}",
        r.period
    );
    assert_eq!(r.monodromy.len(), 9);
    // The half-period point is the mirror image (−Δx, Δy, −Δθ) of the start.
    assert!(r.mirror_defect.unwrap() < 1e-9, "{:?}", r.mirror_defect);
}

#[test]
fn period_matches_the_return_time_and_is_tolerance_independent() {
    for q in [
        [1.0, 1.0, 0.0],
        [0.5, 1.0, 0.0],
        [-1.0, 2.0, std::f64::consts::PI / 6.0],
    ] {
        let a = refine::<Kernel3d>(ModelKind::ThreeD, q, &rtol(1e-10)).unwrap();
        let b = refine::<Kernel3d>(ModelKind::ThreeD, q, &rtol(1e-13)).unwrap();
        assert!(
            (a.period - b.period).abs() < 1e-8,
            "{q:?}: {} vs {}",
            a.period,
            b.period
        );
        let c = classify::<Kernel3d>(
            q,
            &ClassifyOptions {
                rtol: 1e-13,
                ..ClassifyOptions::default()
            },
        )
        .unwrap();
        let t = c.period.unwrap();
        assert!(
            (b.period - t).abs() < 1e-9,
            "{q:?}: shooting {} vs event location {t}",
            b.period
        );
    }
}

#[test]
fn orbit_of_fig10a_rotates_and_complex_braid_of_fig8d_crosses_itself() {
    let o = refine::<Kernel3d>(
        ModelKind::ThreeD,
        [-0.5, 1.5, std::f64::consts::FRAC_PI_4],
        &rtol(1e-12),
    )
    .unwrap();
    assert_eq!(o.kind, "orbit");
    assert_eq!(o.symmetry, FixedSet::MR);
    assert!(o.drift.rotation.abs() > 0.1 && o.drift.centre.is_some());
    assert!(o.residual < 1e-10);
    let d = refine::<Kernel3d>(ModelKind::ThreeD, [0.5, 1.0, 0.0], &rtol(1e-12)).unwrap();
    assert_eq!(d.kind, "complex-braid");
    assert!(d.residual < 1e-10);
}

#[test]
fn family_periods_agree_with_event_location() {
    let a = FamilyOptions {
        points: 30,
        step: 0.02,
        max_half_period: 200.0,
        rtol: 1e-11,
        multipliers: false,
    };
    let members = family::<Kernel3d>(ModelKind::ThreeD, [1.0, 1.0, 0.0], &a)
        .unwrap()
        .members;
    assert!(members.len() >= 20, "{}", members.len());
    for m in members.iter().step_by(7) {
        let c = classify::<Kernel3d>(
            m.state,
            &ClassifyOptions {
                rtol: 1e-12,
                ..ClassifyOptions::default()
            },
        )
        .unwrap();
        assert!(
            (c.period.unwrap() - m.period).abs() < 1e-7,
            "{:?}: {} vs {}",
            m.state,
            c.period.unwrap(),
            m.period
        );
    }
    // Along the family the start moves on Δθ = 0 at fixed Δy.
    assert!(
        members
            .iter()
            .all(|m| m.state[1] == 1.0 && m.state[2] == 0.0)
    );
}

#[test]
fn non_periodic_guess_is_an_error() {
    let e = refine::<Kernel3d>(ModelKind::ThreeD, [5.0, 0.5, 0.0], &rtol(1e-12)).unwrap_err();
    assert!(
        e.to_string().contains("no periodic orbit") && e.to_string().contains("divergence"),
        "{e}"
    );
}

#[test]
fn ring_oscillatory_orbit_is_refined_with_its_multipliers() {
    let r = refine_pair(
        cohesion_model::ModelKind::Ring,
        ring_pair(),
        [2.0, 0.3, 0.0],
        &rtol(1e-9),
    )
    .unwrap();
    assert_eq!(r.kind, "oscillatory");
    assert!(r.residual < 1e-8, "{}", r.residual);
    // The period equals the return time located by the classifier at a tighter tolerance.
    let c = classify_pair(
        &ring_pair(),
        [2.0, 0.3, 0.0],
        &ClassifyOptions {
            rtol: 1e-12,
            ..ClassifyOptions::default()
        },
    )
    .unwrap();
    assert!(
        (r.period - c.period.unwrap()).abs() < 1e-8,
        "{} vs {}",
        r.period,
        c.period.unwrap()
    );
    for z in &r.multipliers {
        assert!(
            (z[0] - 1.0).hypot(z[1]) <= r.floquet.unit_multiplier_tolerance,
            "{z:?}"
        );
    }
    assert!(r.drift.rotation.abs() < 1e-6);
}

#[test]
fn reports_round_trip_through_json() {
    let r = refine::<Kernel3d>(ModelKind::ThreeD, [1.0, 1.0, 0.0], &rtol(1e-12)).unwrap();
    let text = serde_json::to_string(&r).unwrap();
    let back: cohesion_studies::orbit::OrbitReport = serde_json::from_str(&text).unwrap();
    assert_eq!(back, r);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["kind"], "braid");
    assert_eq!(v["stability"], "neutral (family)");
    let o = FamilyOptions::default();
    assert_eq!(
        serde_json::from_str::<FamilyOptions>(&serde_json::to_string(&o).unwrap()).unwrap(),
        o
    );
    assert!(
        FamilyOptions { points: 1, ..o }
            .validate()
            .unwrap_err()
            .option()
            == Some("points")
    );
}
