//! The complete search of relative equilibria (`pair::equilibria::search`).
//!
//! Expected values from outside the code under test:
//! * a synthetic field with known zeros, run through the same code path (the
//!   `SearchField` trait): F = (g·(x − 2), g·y, −sin θ), g = x² + y² − 1, whose zeros
//!   are the isolated roots (2, 0, 0) (eigenvalues 3, 3, −1: a saddle) and (2, 0, π)
//!   (3, 3, 1: an unstable node) and the circles g = 0 at θ = 0 and θ = π; on the
//!   circle at angle φ the eigenvalues are 2(1 − 2 cos φ), 0 and ∓1, so the type
//!   changes at cos φ = 1/2: (1/2, ±√3/2, 0 or π), by hand;
//! * identical swimmers: every sample of the Δθ = 0 families solves the paper's
//!   eq. 13 (3D) / 14 (2D), solved here by bisection in Δx at the sample's Δy; the
//!   in-line families are Δx = Δθ = 0 from contact (|Δy| = 1 + 0.05) to the box; the
//!   isolated roots are the facing pairs at the root of 2y = (y² − 1)² (3D,
//!   bisection) and √2 (2D); the in-line branch point where c₂ (the sum of the
//!   principal minors of a central-difference Jacobian) vanishes, by bisection;
//! * unequal swimmers (u = 1.1, λ = 1.3): the in-line roots are the zeros of the
//!   hand-derived balance dD/dt = v₂ − v₁ (crates/model/tests/unequal_pair.rs),
//!   found here by bisection;
//! * eigenvalues against central-difference Jacobians (through the characteristic
//!   polynomial's invariants).

use cohesion_model::{Kernel, Kernel2d, Kernel3d, PairModel, PairParameters, PlanarPair};
use cohesion_studies::StudyError;
use cohesion_studies::pair::equilibria::field::Jac3;
use cohesion_studies::pair::equilibria::{
    ChangeKind, FamilyEnd, Search, SearchField, SearchOptions, search, search_pair,
};

mod common;
use common::bisect;

struct Synthetic {
    /// The radius of a contact disc about (2, 0) (0: none).
    contact: f64,
}

impl SearchField for Synthetic {
    fn field_and_jacobian(&self, q: &[f64; 3]) -> ([f64; 3], Jac3) {
        let (x, y, t) = (q[0], q[1], q[2]);
        let g = x * x + y * y - 1.0;
        let f = [g * (x - 2.0), g * y, -t.sin()];
        let j = [
            [g + 2.0 * x * (x - 2.0), 2.0 * y * (x - 2.0), 0.0],
            [2.0 * x * y, g + 2.0 * y * y, 0.0],
            [0.0, 0.0, -t.cos()],
        ];
        (f, j)
    }
    fn gap(&self, q: &[f64; 3]) -> f64 {
        if self.contact == 0.0 {
            return 1.0;
        }
        ((q[0] - 2.0).powi(2) + q[1] * q[1]).sqrt() - self.contact
    }
}

fn real_sorted(s: &[[f64; 2]]) -> Vec<f64> {
    let mut v: Vec<f64> = s.iter().map(|z| z[0]).collect();
    v.sort_by(f64::total_cmp);
    v
}

#[test]
fn synthetic_roots_circles_and_located_changes() {
    let s = search(&Synthetic { contact: 0.0 }, &SearchOptions::default()).unwrap();
    let pi = std::f64::consts::PI;
    assert_eq!(s.roots.len(), 2, "{:?}", s.roots);
    for (r, th, eig, kind) in [
        (&s.roots[0], 0.0, [-1.0, 3.0, 3.0], "saddle"),
        (&s.roots[1], pi, [1.0, 3.0, 3.0], "unstable node"),
    ] {
        assert!((r.state[0] - 2.0).abs() < 1e-12 && r.state[1].abs() < 1e-12);
        assert!((r.state[2] - th).abs() < 1e-12, "{:?}", r.state);
        let got = real_sorted(&r.spectrum.eigenvalues);
        assert!(
            got.iter().zip(eig).all(|(a, b)| (a - b).abs() < 1e-10),
            "{got:?}"
        );
        assert_eq!(r.spectrum.kind, kind);
    }
    assert_eq!(s.families.len(), 2);
    let c = 3f64.sqrt() / 2.0;
    for f in &s.families {
        assert_eq!(f.ends, [FamilyEnd::Closed; 2]);
        assert!((f.length - 2.0 * pi).abs() < 1e-3, "length {}", f.length);
        let th = f.points[0].state[2];
        assert!(th.abs() < 1e-12 || (th.abs() - pi).abs() < 1e-12);
        for p in &f.points {
            let (x, y) = (p.state[0], p.state[1]);
            assert!((x * x + y * y - 1.0).abs() < 1e-11);
            let mu = 2.0 * (1.0 - 2.0 * x);
            let e = real_sorted(&p.spectrum.eigenvalues);
            let mut want = vec![mu, 0.0, -th.cos()];
            want.sort_by(f64::total_cmp);
            assert!(
                e.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-9),
                "{e:?} {want:?}"
            );
        }
        assert_eq!(f.changes.len(), 2, "{:?}", f.changes);
        for ch in &f.changes {
            assert_eq!(ch.kind, ChangeKind::ZeroEigenvalue);
            let (x, y) = (ch.state[0], ch.state[1]);
            assert!(
                (x - 0.5).abs() < 1e-9 && (y.abs() - c).abs() < 1e-9,
                "{:?}",
                ch.state
            );
        }
    }
    let r = s.refinement.as_ref().unwrap();
    assert_eq!((r.new_roots, r.new_families), (0, 0));
    // The same field with the roots in a contact disc: discarded and counted.
    let t = search(&Synthetic { contact: 0.1 }, &SearchOptions::default()).unwrap();
    assert!(t.roots.is_empty() && t.coverage.discarded_in_contact > 0);
}

fn fd_jacobian<P: PairModel>(p: &P, q: [f64; 3]) -> Jac3 {
    let h = 1e-6;
    let mut j = [[0.0; 3]; 3];
    for k in 0..3 {
        let (mut a, mut b) = (q, q);
        a[k] += h;
        b[k] -= h;
        let (fa, fb) = (p.field(&a), p.field(&b));
        for i in 0..3 {
            j[i][k] = (fa[i] - fb[i]) / (2.0 * h);
        }
    }
    j
}

/// τ, c₂ and det of a Jacobian, and the same from eigenvalues.
fn invariants(j: &Jac3) -> [f64; 3] {
    let tr = j[0][0] + j[1][1] + j[2][2];
    let m = |a: usize, b: usize| j[a][a] * j[b][b] - j[a][b] * j[b][a];
    let det = j[0][0] * m(1, 2) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
        + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    [tr, m(0, 1) + m(0, 2) + m(1, 2), det]
}

fn check_eigenvalues<P: PairModel>(p: &P, q: [f64; 3], e: &[[f64; 2]]) {
    let z: Vec<(f64, f64)> = e.iter().map(|v| (v[0], v[1])).collect();
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let tr = z.iter().map(|v| v.0).sum::<f64>();
    let c2 = mul(z[0], z[1]).0 + mul(z[0], z[2]).0 + mul(z[1], z[2]).0;
    let det = mul(mul(z[0], z[1]), z[2]).0;
    let fd = invariants(&fd_jacobian(p, q));
    let scale = 1.0 + e.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
    for (a, b) in [tr, c2, det].iter().zip(fd) {
        assert!((a - b).abs() < 1e-5 * scale.powi(3), "{q:?}: {a} vs {b}");
    }
}

/// Eq. 13/14 at (dx, dy): 2Δx/r₀^p − Δx/r₋^p − Δx/r₊^p.
fn paper(p: i32, dx: f64, dy: f64) -> f64 {
    let r = |y: f64| (dx * dx + y * y).sqrt().powi(p);
    2.0 * dx / r(dy) - dx / r(dy - 1.0) - dx / r(dy + 1.0)
}

fn identical<K: Kernel>(p: i32, facing: f64, branch: (f64, f64)) {
    let pair = PlanarPair::<K>::new();
    let s = search_pair(pair, &SearchOptions::default()).unwrap();
    let r = s.refinement.as_ref().unwrap();
    assert_eq!((r.new_roots, r.new_families), (0, 0), "refinement");
    assert_eq!(s.roots.len(), 2, "{:?}", s.roots);
    for (r, y) in s.roots.iter().zip([-facing, facing]) {
        let want = [0.0, y, std::f64::consts::PI];
        assert!(
            r.state.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12),
            "{:?}",
            r.state
        );
        check_eigenvalues(&pair, r.state, &r.spectrum.eigenvalues);
    }
    let aligned: Vec<_> = s
        .families
        .iter()
        .filter(|f| f.shape.starts_with("aligned"))
        .collect();
    assert_eq!(aligned.len(), 4, "the four branches of the Δθ = 0 boundary");
    for f in &aligned {
        for q in f
            .points
            .iter()
            .map(|x| x.state)
            .filter(|q| q[0].abs() > 0.02)
        {
            let dx = bisect(|x| paper(p, x, q[1]), q[0] - 2e-3, q[0] + 2e-3);
            assert!(
                (dx - q[0]).abs() < 1e-9,
                "eq. 13/14 at Δy = {}: {dx} vs {}",
                q[1],
                q[0]
            );
        }
        for x in f.points.iter().step_by(17) {
            check_eigenvalues(&pair, x.state, &x.spectrum.eigenvalues);
        }
    }
    let c2 = |d: f64| invariants(&fd_jacobian(&pair, [0.0, d, 0.0]))[1];
    let d_star = bisect(c2, branch.0, branch.1);
    let inline: Vec<_> = s
        .families
        .iter()
        .filter(|f| f.shape.starts_with("in-line"))
        .collect();
    assert_eq!(inline.len(), 2);
    for f in inline {
        let ends: Vec<f64> = [&f.points[0], f.points.last().unwrap()]
            .iter()
            .map(|p| p.state[1].abs())
            .collect();
        assert!(
            ends.iter().any(|y| (y - 1.05).abs() < 1e-9)
                && ends.iter().any(|y| (y - 5.0).abs() < 1e-9),
            "{ends:?}"
        );
        let b: Vec<_> = f
            .changes
            .iter()
            .filter(|c| c.kind == ChangeKind::BranchPoint)
            .collect();
        assert_eq!(b.len(), 1, "{:?}", f.changes);
        assert!(
            (b[0].state[1].abs() - d_star).abs() < 1e-8,
            "{:?} vs {d_star}",
            b[0].state
        );
    }
}

#[test]
fn identical_3d_families_are_the_paper_boundary_and_the_inline_lines() {
    let facing = bisect(|y| 2.0 * y - (y * y - 1.0).powi(2), 1.0 + 1e-9, 2.0);
    identical::<Kernel3d>(3, facing, (1.3, 2.5));
}

#[test]
fn identical_2d_families_are_the_paper_boundary_and_the_inline_lines() {
    identical::<Kernel2d>(2, 2f64.sqrt(), (1.1, 1.6));
}

/// dD/dt = v₂ − v₁ of the in-line pair (derived in crates/model/tests/unequal_pair.rs).
fn inline_rate(d: f64, u: f64, l: f64, p: f64) -> f64 {
    let s = u * l.powf(p - 1.0);
    let k = |x: f64| x.signum() / x.abs().powf(p - 1.0);
    let (f2, b2) = (d + l / 2.0, d - l / 2.0);
    let v1 = 1.0 + s / 2.0 * (k(0.5 - f2) - k(0.5 - b2) + k(-0.5 - f2) - k(-0.5 - b2));
    let v2 = u + 0.5 * (k(-0.5 - f2) - k(0.5 - f2) + k(-0.5 - b2) - k(0.5 - b2));
    v2 - v1
}

fn unequal<K: Kernel>(u: f64, l: f64) -> Search {
    let pair = PlanarPair::<K>::with_parameters(PairParameters::new(u, l).unwrap());
    let s = search_pair(pair, &SearchOptions::default()).unwrap();
    // The hand balance on the axis beyond contact (charges 0.05 apart), by a scan
    // and bisection, ahead and behind.
    let lo = (1.0 + l) / 2.0 + 0.05 + 1e-9;
    let f = |d: f64| inline_rate(d, u, l, K::EXPONENT);
    let mut want = Vec::new();
    for sign in [-1.0, 1.0] {
        let grid: Vec<f64> = (0..=2000)
            .map(|i| sign * (lo + (5.0 - lo) * i as f64 / 2000.0))
            .collect();
        for w in grid.windows(2) {
            if f(w[0]) * f(w[1]) < 0.0 {
                want.push(bisect(f, w[0], w[1]));
            }
        }
    }
    let mut got: Vec<f64> = s
        .roots
        .iter()
        .filter(|r| r.state[0].abs() < 1e-9 && r.state[2].abs() < 1e-9)
        .map(|r| r.state[1])
        .collect();
    got.sort_by(f64::total_cmp);
    want.sort_by(f64::total_cmp);
    assert!(!want.is_empty());
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for (a, b) in got.iter().zip(&want) {
        assert!((a - b).abs() < 1e-10, "{a} vs {b}");
    }
    for r in &s.roots {
        check_eigenvalues(&pair, r.state, &r.spectrum.eigenvalues);
    }
    s
}

#[test]
fn unequal_inline_roots_are_the_hand_balance() {
    let s = unequal::<Kernel3d>(1.1, 1.3);
    let r = s.refinement.as_ref().unwrap();
    assert_eq!((r.new_roots, r.new_families), (0, 0));
    unequal::<Kernel2d>(1.1, 1.3);
}

#[test]
fn absurd_requests_are_refused_naming_the_option() {
    let big = SearchOptions {
        seeds: [1000, 1000, 100],
        ..SearchOptions::default()
    };
    let e = search(&Synthetic { contact: 0.0 }, &big).unwrap_err();
    assert!(
        matches!(
            e,
            StudyError::TooLarge {
                option: "seeds",
                ..
            }
        ),
        "{e}"
    );
    let bad = SearchOptions {
        dx_max: -1.0,
        ..SearchOptions::default()
    };
    let e = search(&Synthetic { contact: 0.0 }, &bad).unwrap_err();
    assert!(e.to_string().starts_with("dx_max"), "{e}");
}
