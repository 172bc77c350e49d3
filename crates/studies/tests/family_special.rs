//! The special points and the per-member multipliers of a family of symmetric orbits
//! (`cohesion_studies::orbit::family_model` with `multipliers`).
//!
//! Expected values from outside the continuation:
//! * the extremum of the period of the R-family through (1, 1, 0) of the 3D pair is
//!   the vertex of the parabola through the periods of three orbits refined on their
//!   own (half-period shooting) around it;
//! * every member of a reversible family is neutral: its three multipliers are 1
//!   (the flow, the family and their reversible partner; Muñoz-Almaraz et al. 2003),
//!   to the tolerance the Jordan block allows.

use cohesion_model::ModelKind;
use cohesion_studies::orbit::{
    FamilyOptions, FamilySpecial, OrbitStability, RefineOptions, family_model, refine_model,
};

#[test]
fn the_period_extremum_is_the_vertex_of_the_refined_periods() {
    let o = FamilyOptions {
        multipliers: true,
        ..FamilyOptions::default()
    };
    let f = family_model(ModelKind::ThreeD, [1.0, 1.0, 0.0], &o).unwrap();
    let ext: Vec<_> = f
        .members
        .iter()
        .filter(|m| m.special == Some(FamilySpecial::PeriodExtremum))
        .collect();
    assert_eq!(
        ext.len(),
        1,
        "{:?}",
        f.members
            .iter()
            .filter_map(|m| m.special)
            .collect::<Vec<_>>()
    );
    let x_star = ext[0].state[0];
    // Three orbits refined independently on Fix(R) at Δx* + (−h, 0, h), Δy = 1; the
    // vertex of the parabola through their periods is Δx* + O(h²), so the Richardson
    // extrapolation of h = 10⁻² and 10⁻³ must give the located Δx*.
    let r = RefineOptions::default();
    let period = |x: f64| {
        let o = refine_model(ModelKind::ThreeD, [x, 1.0, 0.0], &r).unwrap();
        assert!((o.state[0] - x).abs() < 1e-9, "{:?}", o.state);
        o.period
    };
    let t1 = period(x_star);
    let vertex = |h: f64| {
        let (a, c) = (period(x_star - h), period(x_star + h));
        assert!(a > t1 && c > t1, "a minimum: {a} {t1} {c}");
        x_star + h * (a - c) / (2.0 * (a - 2.0 * t1 + c))
    };
    let (v1, v2) = (vertex(1e-2), vertex(1e-3));
    let extrapolated = v2 + (v2 - v1) / 99.0;
    assert!(
        (extrapolated - x_star).abs() < 1e-8,
        "vertex {extrapolated} (h = 1e-2: {v1}, 1e-3: {v2}) vs located {x_star}"
    );
    assert!(
        (ext[0].period - t1).abs() < 1e-8,
        "{} vs {t1}",
        ext[0].period
    );
    // The members on either side are no lower.
    for m in &f.members {
        assert!(
            m.period >= ext[0].period - 1e-9,
            "{} below {}",
            m.period,
            ext[0].period
        );
    }
}

#[test]
fn every_member_of_a_reversible_family_is_neutral() {
    let o = FamilyOptions {
        points: 30,
        multipliers: true,
        ..FamilyOptions::default()
    };
    for model in [ModelKind::ThreeD, ModelKind::TwoD] {
        let f = family_model(model, [1.0, 1.0, 0.0], &o).unwrap();
        assert!(f.members.len() > 20);
        for m in &f.members {
            assert_eq!(
                m.stability,
                Some(OrbitStability::NeutralFamily),
                "{model} u = {}",
                m.u
            );
            let mm = m.multipliers.as_ref().unwrap();
            assert_eq!(mm.len(), 3);
            for [re, im] in mm {
                assert!((re - 1.0).abs() < 1e-3 && im.abs() < 1e-3, "{model} {mm:?}");
            }
        }
    }
}
