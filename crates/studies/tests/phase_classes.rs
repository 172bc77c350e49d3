//! The classifier on the configurations of the phase diagrams (moved from the CLI's
//! tests).
//!
//! Expected values: the paper's classifications of its Fig. 8 and Fig. 10a
//! configurations (Mabrouk & Floryan §III.B); symmetries (the mirror M maps the
//! Δθ diagram onto the −Δθ one reflected across Δx = 0; at Δθ = 0 the reversor M∘T
//! reflects across Δy = 0, and orbits from Δθ = 0 are R-symmetric so forward and
//! backward classes agree); the boundary equation (13), solved by bisection here.

mod common;

use cohesion_model::Kernel3d;
use cohesion_studies::classify::{ClassifyOptions, classify};

fn class(q: [f64; 3]) -> &'static str {
    classify::<Kernel3d>(q, &ClassifyOptions::default())
        .unwrap()
        .class
        .as_str()
}

#[test]
fn papers_configurations_are_classified_as_in_the_paper() {
    let pi = std::f64::consts::PI;
    assert_eq!(class([0.5, 0.0, 0.0]), "collision", "Fig. 8a");
    assert_eq!(class([5.0, 0.5, 0.0]), "divergence", "Fig. 8b");
    assert_eq!(class([1.0, 1.0, 0.0]), "braid", "Fig. 8c");
    assert_eq!(class([0.5, 1.0, 0.0]), "complex-braid", "Fig. 8d");
    assert_eq!(class([-0.5, 1.5, pi / 4.0]), "orbit", "Fig. 10a");
    let c = classify::<Kernel3d>([1.0, 1.0, 0.0], &ClassifyOptions::default()).unwrap();
    assert!(c.period.unwrap() > 0.0 && c.rotation.unwrap().abs() < 1e-6);
    assert_eq!(c.self_intersections, Some([0, 0]));
    let d = classify::<Kernel3d>([0.5, 1.0, 0.0], &ClassifyOptions::default()).unwrap();
    assert!(d.self_intersections.unwrap().iter().all(|&n| n > 0));
}

/// A periodic class is decided at the second return to the fixed set of a reversor
/// (the integration stops there), and its period T = 2(t_b − t_a) closes the orbit:
/// the reduced state integrated over T (at a tighter tolerance) returns to its start.
#[test]
fn periodic_orbits_are_decided_at_the_second_return_and_close() {
    use cohesion_analysis::{Dop853, IntegrateOptions, integrate};
    use cohesion_model::PlanarPair;
    let pi = std::f64::consts::PI;
    for q0 in [[1.0, 1.0, 0.0], [0.5, 1.0, 0.0], [-0.5, 1.5, pi / 4.0]] {
        let c = classify::<Kernel3d>(q0, &ClassifyOptions::default()).unwrap();
        assert_eq!(c.crossings.len(), 2, "{q0:?}: {:?}", c.crossings);
        assert_eq!(c.t_event, Some(c.crossings[1]), "{q0:?}");
        let period = c.period.unwrap();
        assert_eq!(period, 2.0 * (c.crossings[1] - c.crossings[0]));
        if q0[2] == 0.0 {
            assert_eq!(c.crossings[0], 0.0, "{q0:?} starts on Fix(R)");
        }
        let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
        let pair = PlanarPair::<Kernel3d>::new();
        let tr = integrate(
            &pair,
            &mut s,
            0.0,
            &q0,
            period,
            &[],
            IntegrateOptions::default(),
        );
        let end = tr.unwrap().final_state().to_vec();
        let miss = (0..3).map(|i| (end[i] - q0[i]).abs()).fold(0.0, f64::max);
        assert!(miss < 1e-6, "{q0:?}: the orbit misses its start by {miss}");
    }
}

#[test]
fn colinear_configurations_follow() {
    let pi = std::f64::consts::PI;
    for q in [
        [0.0, 2.0, 0.0],
        [0.0, -3.5, 0.0],
        [0.0, 1.5, 0.0],
        [0.0, 3.0, pi],
        [0.0, 1.3, pi],
    ] {
        assert_eq!(class(q), "following", "{q:?}");
    }
}

#[test]
fn just_inside_the_boundary_is_cohesive_and_just_outside_diverges() {
    // Near the boundary the period grows without bound (the orbits pass near the
    // saddles of the locus): at Δy = 8 it is about 3200, beyond the default t_max,
    // where the classifier honestly says `undetermined`.
    let long = ClassifyOptions {
        t_max: 20_000.0,
        ..ClassifyOptions::default()
    };
    assert_eq!(
        class([0.9 * common::paper_boundary_dx(8.0), 8.0, 0.0]),
        "undetermined"
    );
    for dy in [4.0, 8.0] {
        let dx = common::paper_boundary_dx(dy);
        let inside = classify::<Kernel3d>([0.9 * dx, dy, 0.0], &long)
            .unwrap()
            .class;
        assert!(
            inside == "braid" || inside == "complex-braid",
            "Δy = {dy}: inside {inside}"
        );
        assert_eq!(
            classify::<Kernel3d>([1.1 * dx, dy, 0.0], &long)
                .unwrap()
                .class,
            "divergence",
            "Δy = {dy}"
        );
    }
}

#[test]
fn diagrams_have_the_mirror_symmetries() {
    let opts = ClassifyOptions::default();
    let axis = [-3.7, -2.3, -1.1, 1.3, 2.6, 3.9];
    for &x in &axis {
        for &y in &axis {
            let c = classify::<Kernel3d>([x, y, 0.0], &opts).unwrap().class;
            assert_eq!(
                c,
                classify::<Kernel3d>([-x, y, 0.0], &opts).unwrap().class,
                "Δx mirror at ({x}, {y}, 0)"
            );
            assert_eq!(
                c,
                classify::<Kernel3d>([x, -y, 0.0], &opts).unwrap().class,
                "Δy mirror at ({x}, {y}, 0)"
            );
            let t = std::f64::consts::PI / 6.0;
            assert_eq!(
                classify::<Kernel3d>([x, y, t], &opts).unwrap().class,
                classify::<Kernel3d>([-x, y, -t], &opts).unwrap().class,
                "Δθ < 0 is the mirror of Δθ > 0 at ({x}, {y})"
            );
        }
    }
}
