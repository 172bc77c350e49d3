//! Co-linear pairs: the closed-form results of Mabrouk & Floryan, arXiv 2404.13152,
//! §III.B (3D model) and §III.C (2D model).
//!
//! * Same orientation (Δx = 0, Δθ = 0, |Δy| > 1): both swimmers move at
//!   v = 1 + 2|Δy|/(Δy² − 1)² (3D) or v = 1 + 1/(Δy² − 1) (2D) and their separation
//!   is constant.
//! * Facing (Δx = 0, Δθ = π, Δy > 1): dΔy/dt = −2 + 4Δy/(Δy² − 1)² (3D),
//!   −2 + 2/(Δy² − 1) (2D), with the stable equilibrium Δy ≈ 1.684 (3D: the root of
//!   2Δy = (Δy² − 1)², found here by bisection) and Δy = √2 (2D).
//! * Facing away (Δy < −1): the separation grows at 2 − 4|Δy|/(Δy² − 1)² (3D),
//!   2 − 2/(Δy² − 1) (2D) (the paper writes the rate of the separation |Δy|).
//!
//! Asserted to 1e-12 relative, the precision of the closed forms in double precision.

use cohesion::model::{
    FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind, PlanarPair, VectorField, pack, planar_pair,
};

const SEPARATIONS: [f64; 8] = [1.05, 1.3, 1.684, 2.0, 3.7, 10.0, -1.2, -4.5];

fn speed_formula(model: ModelKind, dy: f64) -> f64 {
    let s = dy * dy - 1.0;
    match model {
        ModelKind::ThreeD => 1.0 + 2.0 * dy.abs() / (s * s),
        ModelKind::TwoD => 1.0 + 1.0 / s,
        ModelKind::Ring => f64::NAN, // no closed form; not used here
    }
}

fn approach_formula(model: ModelKind, dy: f64) -> f64 {
    let s = dy * dy - 1.0;
    match model {
        ModelKind::ThreeD => -2.0 + 4.0 * dy / (s * s),
        ModelKind::TwoD => -2.0 + 2.0 / s,
        ModelKind::Ring => f64::NAN, // no closed form; not used here
    }
}

fn assert_close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * b.abs().max(1.0),
        "{what}: {a} vs formula {b}"
    );
}

fn full_field<K: Kernel>(q: [f64; 3]) -> Vec<f64> {
    let x = pack(&planar_pair::<2>(q).unwrap());
    let mut f = vec![0.0; 8];
    FreeSwimmers::<K, 2>::new(2).eval(0.0, &x, &mut f);
    f
}

fn same_orientation<K: Kernel>(model: ModelKind) {
    for dy in SEPARATIONS {
        let f = full_field::<K>([0.0, dy, 0.0]);
        let v = speed_formula(model, dy);
        for (i, name) in [(0, "swimmer 1"), (4, "swimmer 2")] {
            assert_close(
                f[i].abs(),
                0.0,
                &format!("{name} lateral velocity, Δy = {dy}"),
            );
            assert_close(f[i + 1], v, &format!("{model} {name} speed, Δy = {dy}"));
            assert_close(f[i + 2].abs() + f[i + 3].abs(), 0.0, "no rotation");
        }
        let r = PlanarPair::<K>::new().field(&[0.0, dy, 0.0]);
        for c in r {
            assert_close(
                c.abs(),
                0.0,
                &format!("{model} reduced field at (0, {dy}, 0)"),
            );
        }
    }
}

#[test]
fn colinear_same_orientation_speed_3d() {
    same_orientation::<Kernel3d>(ModelKind::ThreeD);
}

#[test]
fn colinear_same_orientation_speed_2d() {
    same_orientation::<Kernel2d>(ModelKind::TwoD);
}

fn facing<K: Kernel>(model: ModelKind) {
    let pi = std::f64::consts::PI;
    for dy in SEPARATIONS {
        let r = PlanarPair::<K>::new().field(&[0.0, dy, pi]);
        // sin(π) is 1.2e-16 in floating point, amplified by the near field ~ 1/(|Δy| − 1)³.
        let zero_tol = 1e-12 * (1.0 + 1.0 / (dy.abs() - 1.0).powi(3));
        assert!(r[0].abs() < zero_tol, "lateral drift {} at Δy = {dy}", r[0]);
        assert!(
            r[2].abs() < zero_tol,
            "relative rotation {} at Δy = {dy}",
            r[2]
        );
        if dy > 1.0 {
            assert_close(
                r[1],
                approach_formula(model, dy),
                &format!("{model} facing, Δy = {dy}"),
            );
        } else {
            // Facing away: the separation |Δy| grows at the formula's rate with |Δy|.
            let rate = -r[1];
            assert_close(
                rate,
                -approach_formula(model, dy.abs()),
                &format!("{model} away, Δy = {dy}"),
            );
        }
    }
}

#[test]
fn colinear_facing_rate_3d() {
    facing::<Kernel3d>(ModelKind::ThreeD);
}

#[test]
fn colinear_facing_rate_2d() {
    facing::<Kernel2d>(ModelKind::TwoD);
}

/// Root of 2y = (y² − 1)² on (1, 2) by bisection, independent of the model code.
fn facing_root_3d() -> f64 {
    let g = |y: f64| 2.0 * y - (y * y - 1.0).powi(2);
    let (mut a, mut b) = (1.0 + 1e-9, 2.0);
    assert!(g(a) > 0.0 && g(b) < 0.0);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if g(m) > 0.0 { a = m } else { b = m }
    }
    0.5 * (a + b)
}

#[test]
fn facing_equilibria_and_their_stability() {
    let pi = std::f64::consts::PI;
    let y3 = facing_root_3d();
    assert!(
        (y3 - 1.684).abs() < 5e-4,
        "paper: Δy ≈ 1.684, bisection gives {y3}"
    );
    let y2 = 2f64.sqrt();
    for (name, y, f) in [
        (
            "3d",
            y3,
            PlanarPair::<Kernel3d>::new().field(&[0.0, y3, pi]),
        ),
        (
            "2d",
            y2,
            PlanarPair::<Kernel2d>::new().field(&[0.0, y2, pi]),
        ),
    ] {
        assert!(
            f.iter().all(|c| c.abs() < 1e-12),
            "{name}: F = {f:?} at Δy = {y}"
        );
    }
    // Stable along the line: dΔy/dt changes from + to − through the root.
    let h = 1e-3;
    let p3 = PlanarPair::<Kernel3d>::new();
    assert!(p3.field(&[0.0, y3 - h, pi])[1] > 0.0 && p3.field(&[0.0, y3 + h, pi])[1] < 0.0);
    let p2 = PlanarPair::<Kernel2d>::new();
    assert!(p2.field(&[0.0, y2 - h, pi])[1] > 0.0 && p2.field(&[0.0, y2 + h, pi])[1] < 0.0);
}
