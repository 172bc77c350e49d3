//! The boundary by bisection on the classifier (`pair::boundary::edge`) against the
//! locus of relative equilibria of identical swimmers: at u = λ = 1 the edge of the
//! cohesive set of the Δθ = 0 diagram is the curve ω₁(Δx, Δy) = 0 (paper eq. 13),
//! found here independently by bisection of ω₁ from the model's kinematics.

use cohesion_model::{Kernel3d, ModelKind, PairParameters, PlanarPair};
use cohesion_studies::classify::ClassifyOptions;
use cohesion_studies::pair::boundary::edge::{EdgeOptions, cohesion_edge};

/// The root of ω₁(·, dy, 0) in [a, b] by bisection to 1e-13.
fn locus(dy: f64, mut a: f64, mut b: f64) -> f64 {
    let pair = PlanarPair::<Kernel3d>::new();
    let w = |x: f64| pair.kinematics(&[x, dy, 0.0]).omega1;
    let wa = w(a);
    assert!(wa * w(b) < 0.0, "no sign change in [{a}, {b}]");
    while (b - a).abs() > 1e-13 {
        let m = 0.5 * (a + b);
        if (w(m) > 0.0) == (wa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn the_bisected_edge_of_identical_swimmers_is_the_continued_locus() {
    let o = EdgeOptions {
        dy: vec![1.5],
        step: 0.25,
        max_dx: 5.0,
        tol: 1e-6,
        classify: ClassifyOptions::default(),
    };
    let edge = cohesion_edge(ModelKind::ThreeD, &o).unwrap();
    assert_eq!(edge.len(), 2, "{edge:?}");
    for p in &edge {
        assert!(p.note.is_empty(), "{p:?}");
        let s = f64::from(p.side);
        let [lo, hi] = p.bracket;
        let x = locus(1.5, lo - s * 0.25, hi + s * 0.25);
        assert!((p.dx - x).abs() <= 1e-6, "{p:?} vs the locus {x}");
    }
}

#[test]
fn unequal_swimmers_take_the_ratios_and_the_rings_refuse_them() {
    let mut o = EdgeOptions {
        dy: vec![1.5],
        step: 0.5,
        max_dx: 3.0,
        ..EdgeOptions::default()
    };
    o.classify.pair = PairParameters::new(1.1, 1.0).unwrap();
    // The faster swimmer breaks the braids (`unequal_classifier.rs`): at u = 1.1 no
    // cohesive point of this ray is followed by a divergence.
    let e = cohesion_edge(ModelKind::ThreeD, &o).unwrap();
    assert!(e.is_empty(), "{e:?}");
    let err = cohesion_edge(ModelKind::Ring, &o).unwrap_err().to_string();
    assert!(err.starts_with("speed_ratio"), "{err}");
}
