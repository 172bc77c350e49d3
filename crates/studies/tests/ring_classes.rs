//! The closed-form ring model against the discretised one it replaced (M = 64 material
//! points, an M² double sum, Γ calibrated on the discretised ring): the classes of the
//! Δθ = 0 diagram over Fig. 14's range [−3, 3]² agree point for point, because the
//! 6e-4 to 4e-3 error of the discretisation decides no class there. On the figure's
//! 101 × 101 grid all 10201 classes agree (`cohesion phase --model ring
//! --dx=-3:3:101 --dy=-3:3:101` before and after the change); this test checks a
//! 9 × 9 subgrid at a few seconds' cost.

use cohesion_model::RingPair;
use cohesion_model::ring::discrete::DiscreteRingPair;
use cohesion_model::ring::{CoreModel, RingModel};
use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::classify_pair;

#[test]
fn closed_form_and_discretised_rings_classify_alike() {
    let closed = RingPair {
        model: RingModel::standard(),
    };
    let discrete = DiscreteRingPair::new(64, 0.1, CoreModel::Uniform).unwrap();
    let o = ClassifyOptions::default();
    let axis: Vec<f64> = (0..9).map(|k| -3.0 + 0.75 * k as f64).collect();
    let mut differ = Vec::new();
    let mut classes = std::collections::BTreeSet::new();
    for &x in &axis {
        for &y in &axis {
            let q = [x, y, 0.0];
            let a = classify_pair(&closed, q, &o).unwrap().class;
            let b = classify_pair(&discrete, q, &o).unwrap().class;
            classes.insert(format!("{a:?}"));
            if a != b {
                differ.push((q, a, b));
            }
        }
    }
    assert!(differ.is_empty(), "classes differ at {differ:?}");
    // The subgrid is not trivial: it holds several classes.
    assert!(classes.len() >= 3, "{classes:?}");
}
