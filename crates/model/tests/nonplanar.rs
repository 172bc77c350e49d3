//! The non-planar body-frame field against independent computations: the full
//! 12-dimensional lab-frame field (through the S¹-invariants, whose time derivatives
//! must agree), the planar field on the planar subspace, central differences for the
//! Jacobian, and the symmetries (S¹ rotations about swimmer 1's axis, the reflection
//! z → −z, the mirror x → −x, the reversor R = E∘T) — all properties of the physics,
//! not of this code.

use cohesion_model::nalgebra::Vector3;
use cohesion_model::nonplanar::{
    body_state, generator, lift, mirror, orbit_invariants, reflect_z, reversor, rotate_about_axis,
};
use cohesion_model::{FreeSwimmers, Jacobian, Kernel3d, NonPlanarPair, PlanarPair, VectorField};
use proptest::prelude::*;

/// A random unit vector from two angles.
fn unit(a: f64, b: f64) -> Vector3<f64> {
    Vector3::new(b.cos() * a.cos(), b.cos() * a.sin(), b.sin())
}

/// Body state with every charge of swimmer 2 at least 0.3 from swimmer 1's.
fn state(d: [f64; 3], a: f64, b: f64) -> Option<[f64; 6]> {
    let n = unit(a, b);
    let dv = Vector3::new(d[0], d[1], d[2]);
    for s1 in [0.5, -0.5] {
        for s2 in [0.5, -0.5] {
            let r = dv + n * s2 - Vector3::new(0.0, s1, 0.0);
            if r.norm() < 0.3 {
                return None;
            }
        }
    }
    Some([d[0], d[1], d[2], n.x, n.y, n.z])
}

/// A linear symmetry of the lift.
type Symmetry = Box<dyn Fn(&[f64]) -> [f64; 6]>;

fn field(x: &[f64]) -> [f64; 6] {
    NonPlanarPair::IDENTICAL.field(x)
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// Directional derivative of `g` at `x` along `v` by central differences.
fn along<const N: usize>(g: impl Fn(&[f64]) -> [f64; N], x: &[f64], v: &[f64]) -> [f64; N] {
    let h = 1e-6;
    let xp: Vec<f64> = x.iter().zip(v).map(|(a, b)| a + h * b).collect();
    let xm: Vec<f64> = x.iter().zip(v).map(|(a, b)| a - h * b).collect();
    let (gp, gm) = (g(&xp), g(&xm));
    std::array::from_fn(|i| (gp[i] - gm[i]) / (2.0 * h))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn jacobian_matches_central_differences(
        dx in -3.0..3.0f64, dy in -3.0..3.0f64, dz in -3.0..3.0f64,
        a in -3.2..3.2f64, b in -1.5..1.5f64,
    ) {
        let Some(x) = state([dx, dy, dz], a, b) else { return Ok(()) };
        let mut jac = [0.0; 36];
        NonPlanarPair::IDENTICAL.jacobian(0.0, &x, &mut jac);
        let scale = jac.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for j in 0..6 {
            let mut e = [0.0; 6];
            e[j] = 1.0;
            let fd = along(field, &x, &e);
            for i in 0..6 {
                prop_assert!((fd[i] - jac[i + 6 * j]).abs() <= 1e-6 * scale,
                    "dF{i}/dx{j}: {} vs {} at {x:?}", jac[i + 6 * j], fd[i]);
            }
        }
    }

    #[test]
    fn agrees_with_the_twelve_dimensional_field(
        c1 in prop::array::uniform3(-2.0..2.0f64),
        a1 in -3.2..3.2f64, b1 in -1.5..1.5f64,
        d in prop::array::uniform3(-3.0..3.0f64),
        a2 in -3.2..3.2f64, b2 in -1.5..1.5f64,
    ) {
        let (n1, n2) = (unit(a1, b1), unit(a2, b2));
        let c1 = Vector3::from(c1);
        let c2 = c1 + Vector3::from(d);
        let x = body_state(&c1, &n1, &c2, &n2);
        if state([x[0], x[1], x[2]], 0.0, 0.0).is_none()
            || state([x[0], x[1], x[2]], x[4].atan2(x[3]), x[5].asin()).is_none() {
            return Ok(());
        }
        let mut lab = [0.0; 12];
        lab[..3].copy_from_slice(c1.as_slice());
        lab[3..6].copy_from_slice(n1.as_slice());
        lab[6..9].copy_from_slice(c2.as_slice());
        lab[9..12].copy_from_slice(n2.as_slice());
        let mut v = [0.0; 12];
        FreeSwimmers::<Kernel3d, 3>::new(2).eval(0.0, &lab, &mut v);
        // d/dt of the invariants of the body state, along the lab flow ...
        let inv_of_lab = |l: &[f64]| {
            let s = body_state(
                &Vector3::new(l[0], l[1], l[2]), &Vector3::new(l[3], l[4], l[5]),
                &Vector3::new(l[6], l[7], l[8]), &Vector3::new(l[9], l[10], l[11]));
            orbit_invariants(&s)
        };
        let lab_rate = along(inv_of_lab, &lab, &v);
        // ... and along the reduced field.
        let red_rate = along(orbit_invariants, &x, &field(&x));
        for k in 0..6 {
            prop_assert!((lab_rate[k] - red_rate[k]).abs() < 1e-6 * (1.0 + red_rate[k].abs()),
                "invariant {k}: lab {} vs reduced {} at {x:?}", lab_rate[k], red_rate[k]);
        }
    }

    #[test]
    fn restricts_to_the_planar_field(dx in -3.0..3.0f64, dy in -3.0..3.0f64, th in -3.2..3.2f64) {
        let Some(_) = state([dx, dy, 0.0], std::f64::consts::FRAC_PI_2 + th, 0.0) else { return Ok(()) };
        let q = [dx, dy, th];
        let f = PlanarPair::<Kernel3d>::new().field(&q);
        let g = field(&lift(q));
        let (s, c) = th.sin_cos();
        let expect = [f[0], f[1], 0.0, -c * f[2], -s * f[2], 0.0];
        for k in 0..6 {
            prop_assert!((g[k] - expect[k]).abs() < 1e-13 * (1.0 + expect[k].abs()),
                "component {k}: {} vs {} at {q:?}", g[k], expect[k]);
        }
    }

    #[test]
    fn symmetries(
        dx in -3.0..3.0f64, dy in -3.0..3.0f64, dz in -3.0..3.0f64,
        a in -3.2..3.2f64, b in -1.5..1.5f64, phi in -3.2..3.2f64,
    ) {
        let Some(x) = state([dx, dy, dz], a, b) else { return Ok(()) };
        let f = field(&x);
        let tol = 1e-12 * (1.0 + f.iter().fold(0.0f64, |m, v| m.max(v.abs())));
        // Equivariance under the linear symmetries g: F(g x) = g F(x).
        let gs: [(&str, Symmetry); 3] = [
            ("S¹", Box::new(move |v: &[f64]| rotate_about_axis(v, phi))),
            ("Z", Box::new(|v: &[f64]| reflect_z(v))),
            ("M", Box::new(|v: &[f64]| mirror(v))),
        ];
        for (name, g) in &gs {
            let lhs = field(&g(&x));
            let rhs = g(&f);
            prop_assert!(dist(&lhs, &rhs) < tol, "{name}: {lhs:?} vs {rhs:?}");
        }
        // The generator of S¹ is tangent to the group orbit: rotate by a small angle.
        let e = 1e-6;
        let moved = rotate_about_axis(&x, e);
        let xi = generator(&x);
        for k in 0..6 {
            prop_assert!(((moved[k] - x[k]) / e - xi[k]).abs() < 1e-5);
        }
        // Reversibility up to S¹: d/dt inv(R x(t)) = −(rate of inv along F at R x).
        let inv_r = |v: &[f64]| orbit_invariants(&reversor(v));
        let lhs = along(inv_r, &x, &f);
        let rx = reversor(&x);
        let rhs = along(orbit_invariants, &rx, &field(&rx));
        for k in 0..6 {
            prop_assert!((lhs[k] + rhs[k]).abs() < 1e-6 * (1.0 + rhs[k].abs()),
                "R, invariant {k}: {} vs {}", lhs[k], -rhs[k]);
        }
    }
}

#[test]
fn planar_subspace_is_invariant_and_the_reversor_fixes_aligned_states() {
    let x = lift([1.3, 0.7, 0.4]);
    let f = field(&x);
    assert_eq!(f[2], 0.0);
    assert_eq!(f[5], 0.0);
    let y = lift([1.3, 0.7, 0.0]);
    let ry = reversor(&y);
    assert!(dist(&orbit_invariants(&ry), &orbit_invariants(&y)) < 1e-15);
}

/// The 4D chart field is the lift's field seen through the chart: its rate equals
/// the chart map's derivative along the lift (central differences), and on the planar
/// configurations ψ = π it is the planar field.
#[test]
fn reduced_chart_agrees_with_the_lift_and_the_plane() {
    use cohesion_model::nonplanar::ReducedChart;
    for c in [
        [1.2, 0.8, 0.7, 2.1],
        [2.0, -0.5, 1.9, -0.4],
        [0.9, 1.6, 0.4, 3.0],
    ] {
        let mut f4 = [0.0; 4];
        ReducedChart.eval(0.0, &c, &mut f4);
        let x = ReducedChart::embed(&c);
        let rate = along(ReducedChart::chart, &x, &field(&x));
        for k in 0..4 {
            assert!(
                (f4[k] - rate[k]).abs() < 1e-7 * (1.0 + rate[k].abs()),
                "{k}: {f4:?} vs {rate:?}"
            );
        }
        let back = ReducedChart::chart(&x);
        assert!(dist(&back, &c) < 1e-12, "{back:?} vs {c:?}");
    }
    let q = [1.3, 0.6, 0.8];
    let mut f4 = [0.0; 4];
    ReducedChart.eval(0.0, &[q[0], q[1], q[2], std::f64::consts::PI], &mut f4);
    let f = PlanarPair::<Kernel3d>::new().field(&q);
    for k in 0..3 {
        assert!((f4[k] - f[k]).abs() < 1e-12, "{f4:?} vs {f:?}");
    }
    assert!(f4[3].abs() < 1e-12);
}
