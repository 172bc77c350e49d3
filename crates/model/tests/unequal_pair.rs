//! The reduced planar field of unequal swimmers (`cohesion_model::unequal`).
//!
//! Expected values from outside the code under test:
//! - at u = λ = 1 the general expressions equal the identical-swimmer field of
//!   `planar.rs`, a separate implementation (to round-off);
//! - the Jacobian and the derivatives in u and λ (dual numbers) against central
//!   differences of the field;
//! - the in-line pair against a hand derivation (below), and its equilibrium against
//!   bisection on the hand formula;
//! - the mirror symmetry (Δx, Δy, Δθ) → (−Δx, Δy, −Δθ), which survives for unequal
//!   swimmers (each is symmetric about its own axis).

use cohesion_model::unequal::field_and_kinematics;
use cohesion_model::{Kernel, Kernel2d, Kernel3d, PairParameters, PlanarPair};

const POINTS: [[f64; 3]; 5] = [
    [1.3, 0.7, 0.4],
    [-2.1, 1.1, -1.2],
    [0.4, -1.9, 2.9],
    [3.0, 3.0, 0.0],
    [-0.9, 2.2, -0.3],
];

fn pair<K: Kernel>(u: f64, l: f64) -> PlanarPair<K> {
    PlanarPair::with_parameters(PairParameters::new(u, l).unwrap())
}

fn identical_is_the_general_formula_at_one<K: Kernel>() {
    let same = PlanarPair::<K>::new();
    for q in POINTS {
        let (f, k) = field_and_kinematics::<K, f64>(q, 1.0, 1.0);
        let (g, kin) = same.field_and_kinematics(&q);
        let scale = 1.0 + g.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for i in 0..3 {
            assert!((f[i] - g[i]).abs() < 1e-14 * scale, "{q:?}: {f:?} vs {g:?}");
        }
        let pairs = [
            (k.w1, kin.omega1),
            (k.w2, kin.omega2),
            (k.v1[0], kin.v1.x),
            (k.v2[1], kin.v2.y),
        ];
        for (a, b) in pairs {
            assert!((a - b).abs() < 1e-14 * (1.0 + b.abs()), "{q:?}: {a} vs {b}");
        }
    }
}

#[test]
fn at_unit_ratios_the_general_field_is_the_identical_one() {
    identical_is_the_general_formula_at_one::<Kernel3d>();
    identical_is_the_general_formula_at_one::<Kernel2d>();
}

fn derivatives_match_differences<K: Kernel>() {
    let (u, l) = (1.2, 0.8);
    let h = 1e-6;
    for q in POINTS {
        let (f0, jac, dp) = pair::<K>(u, l).field_and_parameter_derivatives(&q);
        assert_eq!(f0, PlanarPair::<K>::field(&pair::<K>(u, l), &q));
        for j in 0..3 {
            let (mut a, mut b) = (q, q);
            a[j] += h;
            b[j] -= h;
            let (fa, fb) = (pair::<K>(u, l).field(&a), pair::<K>(u, l).field(&b));
            for i in 0..3 {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                assert!(
                    (jac[i][j] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                    "{q:?} ∂{i}/∂q{j}"
                );
            }
        }
        for (k, (du, dl)) in [(h, 0.0), (0.0, h)].into_iter().enumerate() {
            let fa = pair::<K>(u + du, l + dl).field(&q);
            let fb = pair::<K>(u - du, l - dl).field(&q);
            for i in 0..3 {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                assert!(
                    (dp[k][i] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                    "{q:?} param {k}"
                );
            }
        }
        let (_, jac2) = pair::<K>(u, l).field_and_jacobian(&q);
        assert_eq!(jac, jac2);
    }
}

#[test]
fn jacobian_and_parameter_derivatives_match_central_differences() {
    derivatives_match_differences::<Kernel3d>();
    derivatives_match_differences::<Kernel2d>();
}

/// The in-line pair, swimmer 2 a distance D straight ahead with the same heading:
/// every charge is on swimmer 1's axis, so the kernel is k(x) = sign(x)/|x|^(p−1) on
/// the line and no swimmer turns. Swimmer 1's charges are at ±½, swimmer 2's at
/// D ± λ/2, and with s = u λ^(p−1):
///
/// ```text
///   v₁ = 1 + (s/2)[k(½ − f₂) − k(½ − b₂) + k(−½ − f₂) − k(−½ − b₂)]
///   v₂ = u + ½[k(−½ − f₂) − k(½ − f₂) + k(−½ − b₂) − k(½ − b₂)]
///   dD/dt = v₂ − v₁,      f₂ = D + λ/2, b₂ = D − λ/2
/// ```
///
/// (for identical swimmers the interaction terms cancel: the in-line family).
fn inline_rate(d: f64, u: f64, l: f64, p: f64) -> f64 {
    let s = u * l.powf(p - 1.0);
    let k = |x: f64| x.signum() / x.abs().powf(p - 1.0);
    let (f2, b2) = (d + l / 2.0, d - l / 2.0);
    let v1 = 1.0 + s / 2.0 * (k(0.5 - f2) - k(0.5 - b2) + k(-0.5 - f2) - k(-0.5 - b2));
    let v2 = u + 0.5 * (k(-0.5 - f2) - k(0.5 - f2) + k(-0.5 - b2) - k(0.5 - b2));
    v2 - v1
}

fn inline_balance<K: Kernel>(u: f64, l: f64) {
    let p = K::EXPONENT;
    let field = pair::<K>(u, l);
    for d in [1.6, 2.0, 3.5, 7.0] {
        let f = field.field(&[0.0, d, 0.0]);
        let hand = inline_rate(d, u, l, p);
        assert!((f[1] - hand).abs() < 1e-13, "D = {d}: {} vs {hand}", f[1]);
        assert!(f[0].abs() < 1e-15 && f[2].abs() < 1e-15, "{f:?}");
    }
    // The equilibrium separation, by bisection on the hand formula over
    // [(1 + λ)/2 + 0.05, 5] (from just beyond charge coincidence).
    let (mut a, mut b) = ((1.0 + l) / 2.0 + 0.05, 5.0);
    assert!(inline_rate(a, u, l, p) * inline_rate(b, u, l, p) < 0.0);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if inline_rate(a, u, l, p) * inline_rate(m, u, l, p) <= 0.0 {
            b = m;
        } else {
            a = m;
        }
    }
    let f = field.field(&[0.0, a, 0.0]);
    assert!(f.iter().all(|v| v.abs() < 1e-12), "D* = {a}: {f:?}");
}

#[test]
fn the_inline_pair_follows_the_hand_derived_speed_balance() {
    // A faster leader (u = 1.1) or a longer, faster one (1.2, 1.5): one separation
    // where the interaction makes up the speed difference (3D D* ≈ 1.68, 3.36).
    for (u, l) in [(1.1, 1.0), (1.2, 1.5), (0.8, 0.6)] {
        inline_balance::<Kernel3d>(u, l);
        inline_balance::<Kernel2d>(u, l);
    }
}

#[test]
fn the_mirror_survives_unequal_swimmers() {
    let field = pair::<Kernel3d>(1.3, 0.7);
    for q in POINTS {
        let f = field.field(&q);
        let g = field.field(&[-q[0], q[1], -q[2]]);
        for (a, b) in [(g[0], -f[0]), (g[1], f[1]), (g[2], -f[2])] {
            assert!((a - b).abs() < 1e-13 * (1.0 + b.abs()), "{q:?}: {a} vs {b}");
        }
    }
}

#[test]
fn an_isolated_swimmer_of_speed_u_moves_at_u() {
    // Far apart the interactions vanish: F → u n₂ − n₁ (+ O(|d|^(1−p))).
    let (u, l) = (1.7, 2.5);
    let f = pair::<Kernel3d>(u, l).field(&[1e4, 0.0, 0.0]);
    assert!((f[1] - (u - 1.0)).abs() < 1e-6, "{f:?}");
    let f = pair::<Kernel2d>(u, l).field(&[1e6, 0.0, 0.0]);
    assert!((f[1] - (u - 1.0)).abs() < 1e-5, "{f:?}");
}
