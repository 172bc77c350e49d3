//! The complete search for unequal swimmers at its default settings
//! (`pair::equilibria::search`): the refinement check passes, and the root set has
//! the structure the field's symmetries force.
//!
//! Expected values from outside the code under test:
//! * the mirror M(Δx, Δy, Δθ) = (−Δx, Δy, −Δθ) and the reversor
//!   T(Δx, Δy, Δθ) = (−Δx, −Δy, Δθ), F(Tq) = −T F(q), map roots to roots, so the set
//!   found must be closed under both (to 1e-9), and T negates the eigenvalues
//!   (∂F(Tq) = −T ∂F(q) T);
//! * equal lengths, any speed ratio: the in-line pair (Δx = 0, Δθ = 0) at separation
//!   D balances where A(D) = 1/(D − 1)^(p−1) − 1/(D + 1)^(p−1) = 2 — 2D (p = 2):
//!   D = √2; 3D (p = 3): (D² − 1)² = 2D, solved here by bisection (1.683771565);
//! * the three roots near contact (|Δx, Δy| ≈ 0.75) of the 3D pair at u = 1.1 that
//!   deflation alone lost at the default seeds: their mirror/reversor images.

use cohesion_model::{Kernel2d, Kernel3d, PairParameters, PlanarPair};
use cohesion_studies::pair::equilibria::{PairField, Search, SearchOptions, search};
use std::f64::consts::PI;

mod common;
use common::bisect;

fn run(three_d: bool, u: f64, l: f64) -> Search {
    let p = PairParameters::new(u, l).unwrap();
    let o = SearchOptions::default();
    if three_d {
        search(
            &PairField::new(PlanarPair::<Kernel3d>::with_parameters(p)),
            &o,
        )
        .unwrap()
    } else {
        search(
            &PairField::new(PlanarPair::<Kernel2d>::with_parameters(p)),
            &o,
        )
        .unwrap()
    }
}

fn gap(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let dt = (a[2] - b[2] + PI).rem_euclid(2.0 * PI) - PI;
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + dt * dt).sqrt()
}

/// Sorted (re, im) pairs.
fn sorted(e: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut v = e.to_vec();
    v.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    v
}

fn check_symmetric(s: &Search, what: &str) {
    for r in &s.roots {
        let q = r.state;
        let m = [-q[0], q[1], -q[2]];
        let t = [-q[0], -q[1], q[2]];
        assert!(
            s.roots.iter().any(|o| gap(&o.state, &m) < 1e-9),
            "{what}: no M-image of {q:?}"
        );
        let image = s.roots.iter().find(|o| gap(&o.state, &t) < 1e-9);
        let image = image.unwrap_or_else(|| panic!("{what}: no T-image of {q:?}"));
        let negated: Vec<[f64; 2]> = r
            .spectrum
            .eigenvalues
            .iter()
            .map(|z| [-z[0], -z[1]])
            .collect();
        for (a, b) in sorted(&negated)
            .iter()
            .zip(sorted(&image.spectrum.eigenvalues))
        {
            let scale = 1.0 + a[0].abs() + a[1].abs();
            assert!(
                (a[0] - b[0]).abs() < 1e-7 * scale
                    && (a[1].abs() - b[1].abs()).abs() < 1e-7 * scale,
                "{what}: eigenvalues at {q:?} and its T-image: {:?} vs {:?}",
                r.spectrum.eigenvalues,
                image.spectrum.eigenvalues
            );
        }
    }
}

#[test]
fn unequal_pairs_pass_the_refinement_check_with_symmetric_root_sets() {
    let d3 = bisect(|d| (d * d - 1.0f64).powi(2) - 2.0 * d, 1.2, 3.0);
    assert!((d3 - 1.683771565).abs() < 1e-9);
    let cases: Vec<(bool, f64, f64)> = [true, false]
        .into_iter()
        .flat_map(|d| [(0.9, 1.0), (1.1, 1.0), (1.0, 0.9), (1.0, 1.1)].map(|(u, l)| (d, u, l)))
        .collect();
    // The cases on threads of their own: each search's batches leave cores idle.
    let searches: Vec<Search> = std::thread::scope(|scope| {
        let handles: Vec<_> = cases
            .iter()
            .map(|&(d, u, l)| scope.spawn(move || run(d, u, l)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (&(three_d, u, l), s) in cases.iter().zip(&searches) {
        let what = format!("{} u = {u} λ = {l}", if three_d { "3D" } else { "2D" });
        assert!(s.complete, "{what}: {}", s.verdict);
        assert_eq!(s.refinements.len(), 1, "{what}: {}", s.verdict);
        let r = s.refinement.as_ref().unwrap();
        assert_eq!((r.new_roots, r.new_families), (0, 0), "{what}");
        assert!(s.verdict.starts_with("complete"), "{what}: {}", s.verdict);
        assert!(s.families.is_empty() && !s.roots.is_empty(), "{what}");
        check_symmetric(s, &what);
        if three_d && u == 1.1 {
            check_near_contact(s);
        }
        if l == 1.0 {
            let d = if three_d { d3 } else { 2f64.sqrt() };
            for y in [d, -d] {
                let inline = [0.0, y, 0.0];
                assert!(
                    s.roots.iter().any(|r| gap(&r.state, &inline) < 1e-9),
                    "{what}: no in-line root at Δy = {y}"
                );
            }
        }
    }
}

/// 3D, u = 1.1: before plain Newton ran first from every start, the default grid
/// found one of these four and its refinement the other three.
fn check_near_contact(s: &Search) {
    assert_eq!(s.roots.len(), 16, "{:?}", s.roots);
    let near: Vec<_> = s
        .roots
        .iter()
        .filter(|r| (r.state[0].hypot(r.state[1]) - 0.7530).abs() < 1e-3)
        .collect();
    assert_eq!(near.len(), 4, "{near:?}");
    let q = near[0].state;
    for image in [
        [-q[0], q[1], -q[2]],
        [-q[0], -q[1], q[2]],
        [q[0], -q[1], -q[2]],
    ] {
        assert!(
            near.iter().any(|r| gap(&r.state, &image) < 1e-9),
            "{image:?}"
        );
    }
    assert!(near.iter().all(|r| r.residual < 1e-10));
}

#[test]
fn refinement_repeats_until_nothing_new_within_its_limits() {
    let p = PairParameters::new(1.1, 1.0).unwrap();
    let field = PairField::new(PlanarPair::<Kernel3d>::with_parameters(p));
    let coarse = |max_refinements, max_iter| SearchOptions {
        seeds: [5, 5, 4],
        max_refinements,
        max_iter,
        ..SearchOptions::default()
    };
    // One level allowed: it finds new roots, so the search is not shown complete.
    let s = search(&field, &coarse(1, 60)).unwrap();
    assert!(!s.complete && s.refinements.len() == 1, "{}", s.verdict);
    assert!(s.refinements[0].new_roots > 0);
    assert!(
        s.verdict.contains("max_refinements = 1 was reached"),
        "{}",
        s.verdict
    );
    // Up to six: the grid is doubled until a level finds nothing new; the roots of
    // every level are kept: the 16 of the default search, closed under M and T.
    let s = search(&field, &coarse(6, 60)).unwrap();
    assert!(s.complete, "{}", s.verdict);
    let last = s.refinement.as_ref().unwrap();
    assert_eq!((last.new_roots, last.new_families), (0, 0));
    assert!(s.refinements.len() >= 2);
    assert_eq!(s.roots.len(), 16);
    check_symmetric(&s, "3D u = 1.1 from 5 × 5 × 4");
    // The budget: with max_iter = 1000 (2008 iterations a start in the worst case)
    // from 7 × 7 × 6 the third level (49 × 49 × 48) would pass 10⁸ iterations.
    let mut o = coarse(6, 1000);
    o.seeds = [7, 7, 6];
    let s = search(&field, &o).unwrap();
    assert!(!s.complete && s.refinements.len() == 2, "{}", s.verdict);
    assert!(s.verdict.contains("budget"), "{}", s.verdict);
}
