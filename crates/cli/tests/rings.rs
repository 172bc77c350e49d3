//! The vortex-ring swimmer through the classifier, against the paper's §III.E
//! (Fig. 14): (i) the cohesive set is much smaller than for source–sink swimmers,
//! (ii) cohesive configurations have small vertical separations, (iii) rings collide
//! only when Δy = 0 (every collision of the grid on its row Δy = 0), and their bounded motion is "oscillatory" (braid-like, but the
//! paths do not cross). Also the convergence in M of the ring-pair field that
//! justifies M = 64.

use cohesion_model::{CoreModel, Kernel3d, RingModel, RingPair};
use cohesion_studies::classify::{ClassifyOptions, classify, classify_pair};
use cohesion_studies::ring_pair;

#[test]
fn ring_phase_diagram_has_the_papers_features() {
    let o = ClassifyOptions::default();
    let ring = ring_pair();
    let axis: Vec<f64> = (0..9).map(|k| -2.4 + 0.6 * k as f64).collect();
    let (mut ring_cohesive, mut ss_cohesive) = (Vec::new(), Vec::new());
    let mut collisions = Vec::new();
    for &x in &axis {
        for &y in &axis {
            let q = [x, y, 0.0];
            let c = classify_pair(&ring, q, &o).unwrap().class.as_str();
            if matches!(
                c,
                "oscillatory" | "braid" | "complex-braid" | "orbit" | "complex-orbit"
            ) {
                ring_cohesive.push(y.abs());
                assert_eq!(c, "oscillatory", "bounded ring motion at {q:?} is {c}");
            }
            if c == "collision" {
                collisions.push(q);
            }
            let s = classify::<Kernel3d>(q, &o).unwrap().class.as_str();
            if matches!(s, "braid" | "complex-braid" | "orbit" | "complex-orbit") {
                ss_cohesive.push(y.abs());
            }
        }
    }
    assert!(!ring_cohesive.is_empty());
    assert!(
        ring_cohesive.len() * 2 < ss_cohesive.len(),
        "rings {} vs source–sink {}",
        ring_cohesive.len(),
        ss_cohesive.len()
    );
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    assert!(
        mean(&ring_cohesive) < 0.5 * mean(&ss_cohesive),
        "{} vs {}",
        mean(&ring_cohesive),
        mean(&ss_cohesive)
    );
    // "the vortex rings collide only when Δy = 0" (§III.E): on this grid (step 0.6
    // in Δy) every collision lies on the row Δy = 0, and there are some.
    eprintln!("ring collisions at {collisions:?}");
    assert!(!collisions.is_empty(), "no ring collision on the grid");
    let off_axis: Vec<&[f64; 3]> = collisions.iter().filter(|q| !only_at_dy_zero(q)).collect();
    assert!(
        off_axis.is_empty(),
        "ring collisions away from Δy = 0: {off_axis:?}"
    );
}

/// Whether a collision at `q` is on the row Δy = 0 of a grid with step 0.6 in Δy
/// (within half a step: |Δy| < 0.3, whatever Δx).
fn only_at_dy_zero(q: &[f64; 3]) -> bool {
    q[1].abs() < 0.3
}

#[test]
fn rings_collide_in_a_narrow_band_about_dy_zero_and_never_above_it() {
    // The paper's claim at a finer Δy than the grid above: collisions on Δy = 0 at
    // every Δx sampled, none at |Δy| ≥ 0.48 for any Δx ∈ [0, 2.4] (Δx → −Δx is a
    // mirror symmetry at Δθ = 0, Δy → −Δy too). The model's band is not exactly
    // Δy = 0: on a 0.12 grid its collisions reach |Δy| = 0.36, under the 0.48 here
    // (and under the rings' radius 1/2).
    let o = ClassifyOptions::default();
    let ring = ring_pair();
    let class = |q: [f64; 3]| classify_pair(&ring, q, &o).unwrap().class.as_str();
    for x in [1.2, 1.8, 2.4] {
        assert_eq!(class([x, 0.0, 0.0]), "collision", "Δx = {x}, Δy = 0");
    }
    let mut above = Vec::new();
    for k in 0..=10 {
        let x = 0.24 * k as f64;
        for y in [0.48, 0.6, 0.84, 1.2, 1.8, 2.4] {
            if class([x, y, 0.0]) == "collision" {
                above.push([x, y]);
            }
        }
    }
    assert!(
        above.is_empty(),
        "ring collisions at |Δy| ≥ 0.48: {above:?}"
    );
}

#[test]
fn the_collision_band_is_a_band_in_dy() {
    // The band of the test above rejects a collision at large |Δy| at any Δx,
    // including Δx ≈ 0 (the old check let any |Δx| < 0.7 through).
    assert!(only_at_dy_zero(&[2.4, 0.0, 0.0]));
    assert!(only_at_dy_zero(&[-0.6, 0.0, 0.0]));
    for q in [[0.0, 1.8, 0.0], [0.6, -2.4, 0.0], [0.0, 0.6, 0.0]] {
        assert!(!only_at_dy_zero(&q), "{q:?}");
    }
}

#[test]
fn ring_pair_field_does_not_depend_on_the_least_number_of_fitting_points() {
    // The fit is the trapezoidal rule of the continuous ring's, with as many points as
    // the distance needs: a larger minimum changes nothing but round-off.
    let f = |m: usize, q: &[f64; 3]| {
        RingPair {
            model: RingModel::new(m, 0.1, CoreModel::Uniform).unwrap(),
        }
        .field(q)
    };
    for q in [[1.6, 0.4, 0.3], [1.1, 0.05, 0.0], [3.0, -4.0, 2.0]] {
        let (a, b) = (f(16, &q), f(512, &q));
        let d = (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max);
        assert!(d < 1e-13, "{q:?}: {a:?} vs {b:?}");
    }
}

#[test]
fn coaxial_ring_speed_approaches_the_dipole_formula() {
    // Far apart, each ring moves at 1 + (on-axis dipole velocity of the other),
    // 2m/(4πΔy³) with m = Γπa²: 1 + Γa²/(2Δy³).
    let c = cohesion_cli::speed::curve(cohesion_model::ModelKind::Ring, 1.5, 60.0, 12).unwrap();
    let last = c.last().unwrap();
    let ring = ring_pair();
    let dipole = ring.model.circulation * 0.25 / (2.0 * last.dy.powi(3));
    assert!(
        ((last.speed - 1.0) - dipole).abs() < 2e-3 * dipole,
        "{} vs {dipole}",
        last.speed - 1.0
    );
    // Closer, the rings speed each other up more.
    assert!(c.windows(2).all(|w| w[0].speed > w[1].speed));
}
