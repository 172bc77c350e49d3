//! The cohesion boundary at Δθ = 0: Mabrouk & Floryan, arXiv 2404.13152, eq. (13)
//! (3D model) and eq. (14) (2D model). The paper derives it as the locus where the
//! swimmers do not rotate,
//!
//! ```text
//!   2Δx/ρ₀ᵖ − Δx/ρ₋ᵖ − Δx/ρ₊ᵖ = 0,   ρ₀² = Δx² + Δy²,  ρ±² = Δx² + (Δy ± 1)²,
//! ```
//!
//! with p = 3 (3D) or p = 2 (2D), and states that it is a locus of relative
//! equilibria whose large-separation slope |Δy|/|Δx| is 1/2 (3D) and 1/√3 (2D).
//! Here the equation is solved by bisection in the test, written from the paper,
//! and the reduced field must vanish at its roots.

use cohesion::model::{Kernel, Kernel2d, Kernel3d, PlanarPair};

/// The paper's boundary function divided by Δx.
fn paper_boundary(p: i32, dx: f64, dy: f64) -> f64 {
    let r0 = (dx * dx + dy * dy).sqrt();
    let rm = (dx * dx + (dy - 1.0).powi(2)).sqrt();
    let rp = (dx * dx + (dy + 1.0).powi(2)).sqrt();
    2.0 / r0.powi(p) - 1.0 / rm.powi(p) - 1.0 / rp.powi(p)
}

/// The root Δx > 0 of the boundary equation at a given Δy (|Δy| > 1), by bisection.
fn boundary_dx(p: i32, dy: f64) -> f64 {
    let g = |dx: f64| paper_boundary(p, dx, dy);
    let (mut a, mut b) = (1e-6, 10.0 * dy.abs() + 10.0);
    assert!(g(a) < 0.0 && g(b) > 0.0, "no bracket at Δy = {dy}");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if g(m) < 0.0 { a = m } else { b = m }
    }
    0.5 * (a + b)
}

fn vanishes_on_boundary<K: Kernel>(p: i32) {
    let f = PlanarPair::<K>::new();
    for dy in [1.2, 1.5, 2.0, 3.0, 5.0, 12.0, -1.5, -2.5, -7.0] {
        let dx = boundary_dx(p, dy);
        for sx in [1.0, -1.0] {
            let q = [sx * dx, dy, 0.0];
            let v = f.field(&q);
            assert!(
                v.iter().all(|c| c.abs() < 1e-12),
                "{}: F{q:?} = {v:?} on the paper's boundary",
                K::NAME
            );
        }
        // Off the boundary the field does not vanish: the test can fail.
        let off = f.field(&[1.1 * dx, dy, 0.0]);
        assert!(off.iter().any(|c| c.abs() > 1e-8));
    }
}

#[test]
fn reduced_field_vanishes_on_the_3d_boundary() {
    vanishes_on_boundary::<Kernel3d>(3);
}

#[test]
fn reduced_field_vanishes_on_the_2d_boundary() {
    vanishes_on_boundary::<Kernel2d>(2);
}

#[test]
fn boundary_slopes_approach_the_papers_asymptotes() {
    // At |Δy| = 200 the slope is within 1e-3 of its limit (the correction is O(1/Δy²)).
    let dy = 200.0;
    let s3 = dy / boundary_dx(3, dy);
    let s2 = dy / boundary_dx(2, dy);
    assert!((s3 - 0.5).abs() < 1e-3, "3D slope {s3}");
    assert!((s2 - 1.0 / 3f64.sqrt()).abs() < 1e-3, "2D slope {s2}");
}
