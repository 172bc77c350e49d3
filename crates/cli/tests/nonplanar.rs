//! Non-planar pairs (paper §III.D) through the reduced-space tools: the
//! reconstruction and the classifier (the orbits, their screw and the tilt stability
//! are tested in `cohesion-studies`, `tests/nonplanar_orbits.rs`).
//!
//! Expected values come from outside the code under test: the full 12-dimensional
//! lab-frame field (`FreeSwimmers`, integrated on its own) for the reconstruction; and
//! the reflection z → −z (Δβ → −Δβ) for the classifier.

mod common;

use cohesion_model::nonplanar::{extended_state, lab_state};
use cohesion_model::{FreeSwimmers, Kernel3d, ReconstructedNonPlanar, nonplanar_pair, pack};
use cohesion_studies::classify::ClassifyOptions;
use cohesion_studies::classify::nonplanar::{classify_nonplanar, paper_state};
use common::flow as run;

#[test]
fn reconstruction_reproduces_the_full_simulation() {
    // Fig. 15b in the paper's convention.
    let sw = nonplanar_pair(1.5, 1.0, 0.0, -15.0, -15.0).unwrap();
    let full0 = pack(&sw);
    let full = run(&FreeSwimmers::<Kernel3d, 3>::new(2), &full0, 20.0);
    let ext0 = extended_state(
        &sw[0].centre,
        &sw[0].orientation,
        &sw[1].centre,
        &sw[1].orientation,
    );
    let ext = run(&ReconstructedNonPlanar::IDENTICAL, &ext0, 20.0);
    let lab = lab_state(&ext);
    let err = lab
        .iter()
        .zip(&full)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        err < 1e-8,
        "reconstruction differs from the full field by {err}"
    );
}

#[test]
fn fig15_classes_and_the_mirror() {
    let o = ClassifyOptions::default();
    // (a) is planar in a tilted plane, handed to the planar classifier.
    let a = classify_nonplanar(paper_state([2.0, 0.0, 0.0, -30.0, -15.0]).unwrap(), &o).unwrap();
    assert!(a.planar && a.class == "braid", "{a:?}");
    let b = classify_nonplanar(paper_state([1.5, 1.0, 0.0, -15.0, -15.0]).unwrap(), &o).unwrap();
    assert_eq!(b.class, "relative-periodic", "{b:?}");
    let c = classify_nonplanar(paper_state([1.0, 0.5, 0.0, -18.0, -18.0]).unwrap(), &o).unwrap();
    assert_eq!(c.class, "complex-relative-periodic", "{c:?}");
    assert_eq!(c.returns, Some(2));
    // z → −z maps the configuration with Δβ to the one with −Δβ (and Δz → −Δz).
    let bm = classify_nonplanar(paper_state([1.5, 1.0, 0.0, -15.0, 15.0]).unwrap(), &o).unwrap();
    assert_eq!(bm.class, b.class);
    assert!((bm.period.unwrap() - b.period.unwrap()).abs() < 1e-6);
}
