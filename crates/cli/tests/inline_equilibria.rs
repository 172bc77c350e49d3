//! The co-linear in-line equilibria that `cohesion equilibria` and `cohesion report`
//! list (`kind: inline`), against what is known of them independently of the list:
//!
//! * the paper (Mabrouk & Floryan §III.B, and §III.C for 2D): co-linear swimmers with
//!   the same orientation that do not intersect (|Δy| > 1) "move at equal steady
//!   speeds, causing their separation Δy to remain constant, no matter its value",
//!   so F(0, Δy, 0) = 0 for every |Δy| > 1 — checked at many Δy, for the 3D, 2D and
//!   ring models (for the rings by the same fore–aft symmetry of the coaxial pair);
//! * being a continuum, ∂F/∂Δy = 0 along it (a zero eigenvalue), checked by central
//!   differences of the field;
//! * the listed eigenvalues against the characteristic polynomial of the
//!   central-difference Jacobian of the field (trace, sum of principal 2×2 minors,
//!   determinant: no eigensolver involved);
//! * and the check that admits a state to the list rejects one off the family.

use cohesion_model::{Kernel2d, Kernel3d, ModelKind, PlanarPair};
use cohesion_studies::pair::equilibria::{EquilibriumKind, equilibria, member};
use cohesion_studies::ring_pair;

/// Separations along the family, both sides, from near contact to far.
const DYS: [f64; 8] = [1.05, 1.3, 1.7, 2.0, 2.5, 4.0, 8.0, 20.0];

fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

/// The central-difference Jacobian ∂F_i/∂q_j, row-major.
fn fd_jacobian(f: &dyn Fn(&[f64; 3]) -> [f64; 3], q: [f64; 3]) -> [[f64; 3]; 3] {
    let h = 1e-5;
    let mut j = [[0.0; 3]; 3];
    for c in 0..3 {
        let (mut a, mut b) = (q, q);
        a[c] += h;
        b[c] -= h;
        let (fa, fb) = (f(&a), f(&b));
        for r in 0..3 {
            j[r][c] = (fa[r] - fb[r]) / (2.0 * h);
        }
    }
    j
}

/// The coefficients (tr J, Σ principal 2×2 minors, det J) of J's characteristic
/// polynomial λ³ − c₁λ² + c₂λ − c₃.
fn invariants(j: &[[f64; 3]; 3]) -> [f64; 3] {
    let m = |a: usize, b: usize| j[a][a] * j[b][b] - j[a][b] * j[b][a];
    let det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1])
        - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
        + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    [
        j[0][0] + j[1][1] + j[2][2],
        m(0, 1) + m(0, 2) + m(1, 2),
        det,
    ]
}

/// The same coefficients from eigenvalues given as [re, im].
fn invariants_of(eigs: &[[f64; 2]]) -> [f64; 3] {
    type C = (f64, f64);
    let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let z: Vec<C> = eigs.iter().map(|e| (e[0], e[1])).collect();
    let s1 = z[0].0 + z[1].0 + z[2].0;
    let s2 = mul(z[0], z[1]).0 + mul(z[0], z[2]).0 + mul(z[1], z[2]).0;
    let s3 = mul(mul(z[0], z[1]), z[2]).0;
    [s1, s2, s3]
}

/// The reduced field F(Δx, Δy, Δθ) of a model.
type Field = Box<dyn Fn(&[f64; 3]) -> [f64; 3]>;

fn field_of(model: ModelKind) -> Field {
    match model {
        ModelKind::ThreeD => Box::new(|q| PlanarPair::<Kernel3d>::new().field(q)),
        ModelKind::TwoD => Box::new(|q| PlanarPair::<Kernel2d>::new().field(q)),
        ModelKind::Ring => Box::new(|q| ring_pair().field(q)),
    }
}

#[test]
fn colinear_aligned_states_are_equilibria_at_every_separation() {
    for model in [ModelKind::ThreeD, ModelKind::TwoD, ModelKind::Ring] {
        let f = field_of(model);
        for dy in DYS.iter().flat_map(|&d| [d, -d]) {
            let q = [0.0, dy, 0.0];
            let r = norm(&f(&q));
            assert!(r < 1e-13, "{model}: |F(0, {dy}, 0)| = {r:e}");
            // The family's tangent: ∂F/∂Δy = 0 along it.
            let j = fd_jacobian(&*f, q);
            let col = [j[0][1], j[1][1], j[2][1]];
            assert!(norm(&col) < 1e-8, "{model}: ∂F/∂Δy at Δy = {dy}: {col:?}");
        }
        // Off the family (Δx ≠ 0 or Δθ ≠ 0) the same separations are not equilibria:
        // the check above is not satisfied by every state.
        for q in [[0.3, 2.0, 0.0], [0.0, 2.0, 0.2]] {
            assert!(norm(&f(&q)) > 1e-3, "{model}: {q:?}");
        }
    }
}

#[test]
fn listed_inline_entries_are_checked_members_with_the_fd_spectrum() {
    for model in [ModelKind::ThreeD, ModelKind::TwoD, ModelKind::Ring] {
        let f = field_of(model);
        let list = equilibria(model).unwrap();
        let inline: Vec<_> = list
            .iter()
            .filter(|e| e.kind == EquilibriumKind::Inline)
            .collect();
        assert_eq!(inline.len(), 2, "{model}");
        for e in inline {
            let q = e.state;
            assert!(
                q[0] == 0.0 && q[2] == 0.0 && q[1].abs() > 1.0,
                "{model}: {q:?}"
            );
            // Its residual, recomputed from the field.
            assert!(e.residual < 1e-13 && norm(&f(&q)) < 1e-13, "{model}: {e:?}");
            assert!(!e.isolated && !e.overlapping, "{model}: {e:?}");
            assert!(e.zero_eigenvalues >= 1, "{model}: {e:?}");
            // Its eigenvalues against the central-difference Jacobian of the field.
            let want = invariants(&fd_jacobian(&*f, q));
            let got = invariants_of(&e.eigenvalues);
            for k in 0..3 {
                let scale = 1.0 + want[k].abs();
                assert!(
                    (got[k] - want[k]).abs() < 1e-6 * scale,
                    "{model} at {q:?}: invariants {got:?} vs finite differences {want:?}"
                );
            }
            assert!(want[2].abs() < 1e-8, "{model}: det J = {} ≠ 0", want[2]);
        }
    }
}

#[test]
fn the_membership_check_rejects_states_off_the_family() {
    let pair = PlanarPair::<Kernel3d>::new();
    let note = "test";
    let on = member(&pair, EquilibriumKind::Inline, [0.0, 2.0, 0.0], note).unwrap();
    assert!(on.is_some());
    for q in [[0.3, 2.0, 0.0], [0.0, 2.0, 0.2], [1e-6, 2.0, 0.0]] {
        let off = member(&pair, EquilibriumKind::Inline, q, note).unwrap();
        assert!(off.is_none(), "{q:?} admitted: {off:?}");
    }
}
