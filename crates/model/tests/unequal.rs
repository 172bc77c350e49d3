//! Unequal swimmers (`docs/model.md`, "Unequal swimmers: N swimmers and the
//! non-planar pair"): each expected value comes from outside the code under test.
//!
//! * the N-swimmer field of a heterogeneous pair, reduced to swimmer 1's turning
//!   frame by hand, against the non-planar pair field (two implementations);
//! * the strength relation: a source of strength s = U ℓ^(p−1) induces the speed U
//!   one length away, and the far field on the axis is the exact two-charge formula;
//! * the in-line pair of unequal swimmers against the 1-D balance derived by hand,
//!   and its equilibrium separation found by bisection on that formula;
//! * time reversal with every orientation reversed (a reversor), exchange (not a
//!   symmetry when the species stay put), the non-planar pair's S¹, Z and M.

use cohesion_model::nalgebra::Vector3;
use cohesion_model::school::SplitMix64;
use cohesion_model::{
    FreeSwimmers, Kernel, Kernel2d, Kernel3d, NonPlanarPair, PairParameters, Species, Swimmer,
    VectorField, flow_velocity_of,
};

mod common;
use common::*;

/// (a) The lab field of swimmer 1 (U = ℓ = 1, at the origin along e_y) and swimmer 2
/// (u, λ, centre d, orientation n) in swimmer 1's frame turning with
/// Ω₁ = n₁ × ṅ₁: ḋ = (ẋ₂ − ẋ₁) − Ω₁ × d and ṅ_body = ṅ₂ − Ω₁ × n̂ (the frame is the lab
/// frame at this instant). This is the non-planar field's definition, computed here
/// from the N-swimmer sum.
#[test]
fn n_swimmer_pair_in_swimmer_1_frame_is_the_nonplanar_field() {
    let mut rng = SplitMix64::new(41);
    let mut worst = 0.0f64;
    for (u, l) in [(1.7, 0.6), (0.4, 2.5), (1.0, 1.3), (2.2, 1.0)] {
        let p = PairParameters::new(u, l).unwrap();
        let lab = FreeSwimmers::<Kernel3d, 3>::with_species(&[Species::UNIT, p.into()]);
        let np = NonPlanarPair::with_parameters(p);
        let mut tested = 0;
        while tested < 20 {
            let x = random_pair_state(&mut rng);
            if !apart(&x, l) {
                continue;
            }
            tested += 1;
            let nh = Vector3::new(x[3], x[4], x[5]).normalize();
            let mut state = [0.0; 12];
            state[4] = 1.0;
            state[6..9].copy_from_slice(&x[..3]);
            state[9..].copy_from_slice(nh.as_slice());
            let mut v = [0.0; 12];
            lab.eval(0.0, &state, &mut v);
            let omega = Vector3::y().cross(&Vector3::new(v[3], v[4], v[5]));
            let d = Vector3::new(x[0], x[1], x[2]);
            let dd = Vector3::new(v[6] - v[0], v[7] - v[1], v[8] - v[2]) - omega.cross(&d);
            let dn = Vector3::new(v[9], v[10], v[11]) - omega.cross(&nh);
            let f = np.field(&[d.x, d.y, d.z, nh.x, nh.y, nh.z]);
            let k = np.kinematics(&x);
            let scale = 1.0 + f.iter().fold(0.0f64, |m, a| m.max(a.abs()));
            for i in 0..3 {
                worst = worst.max((dd[i] - f[i]).abs() / scale);
                worst = worst.max((dn[i] - f[3 + i]).abs() / scale);
                worst = worst.max((k.v1[i] - v[i]).abs() / scale);
                worst = worst.max((k.omega1[i] - omega[i]).abs() / scale);
            }
        }
    }
    eprintln!("largest relative difference: {worst:.2e}");
    assert!(worst < 1e-13, "{worst}");
}

/// (b) An isolated swimmer moves at U n and does not turn; its source of strength
/// s = U ℓ^(p−1) induces the speed s ℓ/ℓ^p = U at its own sink, one length ℓ away.
#[test]
fn an_isolated_swimmer_moves_at_its_speed() {
    fn check<K: Kernel>() {
        for (u, l) in [(1.0, 1.0), (2.5, 0.4), (0.3, 3.0), (0.05, 70.0)] {
            let sp = Species::new(0, u, l).unwrap();
            let n = Vector3::new(0.3, -0.4, 1.2).normalize();
            let x = [0.7, -1.0, 2.0, n.x, n.y, n.z];
            let mut v = [0.0; 6];
            FreeSwimmers::<K, 3>::with_species(&[sp]).eval(0.0, &x, &mut v);
            for i in 0..3 {
                assert!((v[i] - u * n[i]).abs() < 1e-15 * u, "{} {u} {l}", K::NAME);
                assert_eq!(v[3 + i], 0.0);
            }
            // The source at c + ℓ/2 n, the sink at c − ℓ/2 n.
            let at_sink = K::velocity(&(-n * l)) * sp.strength::<K>();
            assert!(
                (at_sink.norm() - u).abs() < 1e-14 * u,
                "{} {u} {l}",
                K::NAME
            );
            assert!((at_sink + n * u).norm() < 1e-14 * u);
        }
    }
    check::<Kernel3d>();
    check::<Kernel2d>();
}

/// On the axis of a swimmer (strength s, length ℓ), at distance R ahead of its
/// centre, the flow is s [1/(R − ℓ/2)^(p−1) − 1/(R + ℓ/2)^(p−1)] along the axis.
#[test]
fn flow_on_the_axis_is_the_two_charge_formula() {
    let n = Vector3::new(1.0, 2.0, -2.0) / 3.0;
    let c = Vector3::new(0.5, 0.1, -0.3);
    let sw = [Swimmer {
        centre: c,
        orientation: n,
    }];
    for (u, l) in [(1.5, 0.5), (0.7, 2.0)] {
        let sp = [Species::new(0, u, l).unwrap()];
        for r in [1.5, 3.0, 10.0] {
            let w3 = flow_velocity_of::<Kernel3d, 3>(&sw, &sp, &(c + n * r));
            let w2 = flow_velocity_of::<Kernel2d, 3>(&sw, &sp, &(c + n * r));
            let e3 = u * l * l * (1.0 / (r - l / 2.0).powi(2) - 1.0 / (r + l / 2.0).powi(2));
            let e2 = u * l * (1.0 / (r - l / 2.0) - 1.0 / (r + l / 2.0));
            assert!(
                (w3 - n * e3).norm() < 1e-14 * e3.abs().max(1.0),
                "{u} {l} {r}"
            );
            assert!(
                (w2 - n * e2).norm() < 1e-14 * e2.abs().max(1.0),
                "{u} {l} {r}"
            );
        }
    }
}

/// (c) The in-line pair. Swimmer 1 (U₁ = ℓ₁ = 1) at the origin, swimmer 2 (U, ℓ,
/// strength s = U ℓ^(p−1)) at (0, Δ) ahead on its axis, both heading +y. Every charge
/// is on the axis, so every induced velocity is axial, and by the mirror x → −x no
/// body turns. On the axis the kernel is k(r) = sgn(r)/|r|^(p−1). The charges are
/// f₁ = ½, b₁ = −½, f₂ = Δ + ℓ/2, b₂ = Δ − ℓ/2 (b₂ > f₁: the bodies apart). Swimmer 2
/// induces at y < b₂: w₂(y) = s[k(y − f₂) − k(y − b₂)] = s[1/(b₂ − y)^(p−1) −
/// 1/(f₂ − y)^(p−1)]; swimmer 1 induces at y > f₁: w₁(y) = 1/(y − f₁)^(p−1) −
/// 1/(y − b₁)^(p−1). Each centre moves at its speed plus the mean at its charges:
///
/// ```text
///   dΔ/dt = v₂ − v₁ = U − 1 + ½[w₁(f₂) + w₁(b₂)] − ½[w₂(f₁) + w₂(b₁)] .
/// ```
///
/// For U = ℓ = 1 the two means are equal (the identical in-line family of relative
/// equilibria); for unequal swimmers the balance vanishes at one separation Δ*,
/// found here by bisection on this formula. For ℓ = 1 the two induced means are one
/// function A(Δ) (s = U), dΔ/dt = (U − 1)(1 − A(Δ)), and Δ* is where A = 1 whatever
/// U: the root of 2Δ = (Δ² − 1)² (3D, 1.683771564566) or Δ = √2 (2D), the separation
/// of the identical facing equilibrium (`docs/model.md`, relative equilibria).
#[test]
fn inline_pair_follows_the_hand_balance() {
    fn rate(delta: f64, u: f64, l: f64, p: i32) -> f64 {
        let s = u * l.powi(p - 1);
        let (f1, b1, f2, b2) = (0.5, -0.5, delta + l / 2.0, delta - l / 2.0);
        let w2 = |y: f64| s * (1.0 / (b2 - y).powi(p - 1) - 1.0 / (f2 - y).powi(p - 1));
        let w1 = |y: f64| 1.0 / (y - f1).powi(p - 1) - 1.0 / (y - b1).powi(p - 1);
        u - 1.0 + 0.5 * (w1(f2) + w1(b2)) - 0.5 * (w2(f1) + w2(b1))
    }
    fn field_rate<K: Kernel>(delta: f64, u: f64, l: f64) -> (f64, [f64; 8]) {
        let f =
            FreeSwimmers::<K, 2>::with_species(&[Species::UNIT, Species::new(1, u, l).unwrap()]);
        let x = [0.0, 0.0, 0.0, 1.0, 0.0, delta, 0.0, 1.0];
        let mut v = [0.0; 8];
        f.eval(0.0, &x, &mut v);
        (v[5] - v[1], v)
    }
    fn bisect(mut a: f64, mut b: f64, g: impl Fn(f64) -> f64) -> f64 {
        assert!(g(a) * g(b) < 0.0, "no sign change on [{a}, {b}]");
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if g(a) * g(m) <= 0.0 { b = m } else { a = m }
        }
        0.5 * (a + b)
    }
    for (u, l) in [(1.2, 1.0), (0.7, 0.7)] {
        for p in [3, 2] {
            let fr = |d| {
                if p == 3 {
                    field_rate::<Kernel3d>(d, u, l)
                } else {
                    field_rate::<Kernel2d>(d, u, l)
                }
            };
            for delta in [1.0 + l, 1.5 + l, 3.0, 6.0, 15.0] {
                let (r, v) = fr(delta);
                let e = rate(delta, u, l, p);
                assert!(
                    (r - e).abs() < 1e-13 * (1.0 + e.abs()),
                    "p {p} u {u} l {l} Δ {delta}: {r} vs {e}"
                );
                // Axial motion only, and no turning.
                for k in [0, 2, 3, 4, 6, 7] {
                    assert!(v[k].abs() < 1e-15, "component {k}: {}", v[k]);
                }
            }
            let star = bisect(0.51 + l / 2.0, 20.0, |d| rate(d, u, l, p));
            let (at, _) = fr(star);
            let (lo, _) = fr(star - 0.01);
            let (hi, _) = fr(star + 0.01);
            eprintln!("p = {p}, U = {u}, ℓ = {l}: Δ* = {star:.12}, field there {at:.1e}");
            assert!(at.abs() < 1e-12, "{at}");
            assert!(lo * hi < 0.0);
            if l == 1.0 {
                let known = if p == 3 { 1.683771564566 } else { 2f64.sqrt() };
                assert!((star - known).abs() < 1e-11, "{star} vs {known}");
            }
            // The non-planar pair (3D) gives the same axial rate.
            if p == 3 {
                let np = NonPlanarPair::with_parameters(PairParameters::new(u, l).unwrap());
                let f = np.field(&[0.0, star, 0.0, 0.0, 1.0, 0.0]);
                assert!(f[1].abs() < 1e-12, "{}", f[1]);
            }
        }
    }
}

/// Time reversal with every orientation reversed, T: n → −n (sources and sinks swap
/// places, every induced velocity changes sign, self-propulsion too), is a reversor:
/// f(Ts) = −T f(s), i.e. ẋ(Ts) = −ẋ(s), ṅ(Ts) = ṅ(s). Exchanging two unequal
/// swimmers' states (the species list left in place) is not a symmetry; exchanging
/// states and species together is (a relabelling).
#[test]
fn orientation_reversal_is_a_reversor_and_exchange_is_not_a_symmetry() {
    let mut rng = SplitMix64::new(5);
    let n = 6;
    let species: Vec<Species> = (0..n)
        .map(|i| Species::new(i, 0.5 + 1.5 * rng.uniform(), 0.5 + rng.uniform()).unwrap())
        .collect();
    let x = random_group_state(&mut rng, n, 4.0);
    let f = FreeSwimmers::<Kernel3d, 3>::with_species(&species);
    let fx = eval(&f, &x);
    let mut tx = x.clone();
    tx.chunks_mut(6)
        .for_each(|s| s[3..].iter_mut().for_each(|v| *v = -*v));
    let ftx = eval(&f, &tx);
    let scale = fx.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    for (a, b) in fx.chunks(6).zip(ftx.chunks(6)) {
        for k in 0..3 {
            assert!((a[k] + b[k]).abs() < 1e-13 * scale);
            assert!((a[3 + k] - b[3 + k]).abs() < 1e-13 * scale);
        }
    }
    // Exchange of swimmers 0 and 1.
    let mut ex = x.clone();
    for k in 0..6 {
        ex.swap(k, 6 + k);
    }
    let mut sp = species.clone();
    sp.swap(0, 1);
    let relabelled = eval(&FreeSwimmers::<Kernel3d, 3>::with_species(&sp), &ex);
    let kept = eval(&f, &ex);
    let mut fxe = fx.clone();
    for k in 0..6 {
        fxe.swap(k, 6 + k);
    }
    let diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
    };
    assert!(diff(&relabelled, &fxe) < 1e-13 * scale);
    assert!(diff(&kept, &fxe) > 1e-3, "{}", diff(&kept, &fxe));
}

/// The non-planar pair of unequal swimmers keeps the S¹ rotations about swimmer 1's
/// axis, the reflection Z (z → −z) and the mirror M (x → −x).
#[test]
fn nonplanar_unequal_pair_keeps_rotations_and_mirrors() {
    use cohesion_model::nonplanar::{mirror, reflect_z, rotate_about_axis};
    let mut rng = SplitMix64::new(8);
    let np = NonPlanarPair::with_parameters(PairParameters::new(1.6, 0.7).unwrap());
    for _ in 0..50 {
        let x = random_pair_state(&mut rng);
        if !apart(&x, 0.7) {
            continue;
        }
        let f = np.field(&x);
        let scale = 1.0 + f.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let phi = 6.0 * rng.uniform();
        for (image, of_f) in [
            (rotate_about_axis(&x, phi), rotate_about_axis(&f, phi)),
            (reflect_z(&x), reflect_z(&f)),
            (mirror(&x), mirror(&f)),
        ] {
            let g = np.field(&image);
            for k in 0..6 {
                assert!((g[k] - of_f[k]).abs() < 1e-12 * scale);
            }
        }
    }
}

/// The analytic Jacobian of the unequal pair against central differences, and the
/// parameter derivatives ∂F/∂u, ∂F/∂λ against central differences in u and λ.
#[test]
fn unequal_jacobian_and_parameter_derivatives_match_differences() {
    let mut rng = SplitMix64::new(17);
    for (u, l) in [(1.7, 0.6), (0.4, 2.5), (1.0, 1.3), (2.0, 1.0)] {
        let np = NonPlanarPair::with_parameters(PairParameters::new(u, l).unwrap());
        let mut tested = 0;
        while tested < 10 {
            let x = random_pair_state(&mut rng);
            if !apart(&x, l) {
                continue;
            }
            tested += 1;
            let (f, jac) = np.field_and_jacobian(&x);
            assert_eq!(f, np.field(&x));
            let h = 1e-6;
            for j in 0..6 {
                let (mut p, mut m) = (x, x);
                p[j] += h;
                m[j] -= h;
                let (fp, fm) = (np.field(&p), np.field(&m));
                for i in 0..6 {
                    let fd = (fp[i] - fm[i]) / (2.0 * h);
                    assert!(
                        (jac[i + 6 * j] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                        "∂{i}/∂{j}: {} vs {fd}",
                        jac[i + 6 * j]
                    );
                }
            }
            let [du, dl] = np.parameter_derivatives(&x);
            let at = |uu: f64, ll: f64| {
                NonPlanarPair::with_parameters(PairParameters::new(uu, ll).unwrap()).field(&x)
            };
            let (up, um, lp, lm) = (at(u + h, l), at(u - h, l), at(u, l + h), at(u, l - h));
            for i in 0..6 {
                let fdu = (up[i] - um[i]) / (2.0 * h);
                let fdl = (lp[i] - lm[i]) / (2.0 * h);
                assert!(
                    (du[i] - fdu).abs() < 1e-6 * (1.0 + fdu.abs()),
                    "∂{i}/∂u: {} vs {fdu}",
                    du[i]
                );
                assert!(
                    (dl[i] - fdl).abs() < 1e-6 * (1.0 + fdl.abs()),
                    "∂{i}/∂λ: {} vs {fdl}",
                    dl[i]
                );
            }
        }
    }
}

/// A planar pair of unequal 2D swimmers is mirror-equivariant in the plane (a check of
/// the D = 2 path with unequal strengths).
#[test]
fn planar_unequal_pair_is_mirror_equivariant() {
    let f = FreeSwimmers::<Kernel2d, 2>::with_species(&[
        Species::new(0, 1.3, 0.8).unwrap(),
        Species::new(1, 0.6, 1.9).unwrap(),
    ]);
    let x = [0.2, -0.1, 0.6, 0.8, 1.9, 1.4, -0.28, 0.96];
    let m: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(k, v)| if k % 2 == 0 { -v } else { *v })
        .collect();
    let (fx, fm) = (eval(&f, &x), eval(&f, &m));
    for k in 0..8 {
        let e = if k % 2 == 0 { -fx[k] } else { fx[k] };
        assert!((fm[k] - e).abs() < 1e-14);
    }
}
