//! The vortex-ring swimmer against independent results:
//! * Kelvin's formula U = Γ/(4πa)(ln(8a/δ) − Δ) for a thin ring (Saffman, *Vortex
//!   Dynamics*, §11.2): the discretised ring's speed converges as M grows;
//! * the calibrated isolated ring moves at U = 1 along its normal: by a direct
//!   Simpson quadrature of the cut-off Biot–Savart integral (not the closed form
//!   Γ was calibrated on) to 1e-10, and by Kelvin's formula to the thin-core error;
//! * a least-squares rigid fit is exact for velocity fields that are rigid;
//! * the far field of a ring is that of a dipole of moment m = Γπa² n,
//!   u = (3(m·r̂)r̂ − m)/(4πr³) (Batchelor §2.10, §7.2);
//! * symmetries: translations and rotations about the axis normal to the plane of
//!   motion are exact; n → −n reverses the field.

use cohesion_model::nalgebra::Vector3;
use cohesion_model::ring::discrete::discrete_self_speed;
use cohesion_model::ring::{CoreModel, RingModel, kelvin_speed};
use cohesion_model::{Rings, VectorField};

#[test]
fn ring_speed_is_kelvins_within_the_thin_core_error() {
    // The continuous cut-off ring (closed form) at Γ = 1 against Kelvin's formula: they
    // differ by the thin-core error O((μ/a)² ln(a/μ)) of the asymptote, which falls
    // with the core size.
    let mut errs = Vec::new();
    for core in [0.2, 0.1, 0.05, 0.025] {
        let mut r = RingModel::new(64, core, CoreModel::Uniform).unwrap();
        r.circulation = 1.0;
        let k = kelvin_speed(1.0, 0.5, core, CoreModel::Uniform);
        errs.push(((r.self_speed() - k) / k).abs());
    }
    eprintln!("relative difference from Kelvin's speed by δ = 0.2 … 0.025: {errs:?}");
    assert!(errs[1] < 5e-3, "δ = 0.1: {}", errs[1]);
    for w in errs.windows(2) {
        assert!(w[1] < 0.5 * w[0], "{errs:?}");
    }
}

#[test]
fn discrete_ring_speed_converges_to_the_closed_form() {
    // The M-point sum is the trapezoidal rule of the ring integral: its self-speed
    // converges to the continuous one faster than any power once the spacing 2πa/M is
    // below the cut-off μ ≈ 0.047.
    let mut r = RingModel::standard();
    r.circulation = 1.0;
    let exact = r.self_speed();
    let errs: Vec<(usize, f64)> = [16usize, 32, 64, 128, 256, 512]
        .iter()
        .map(|&m| {
            let mut d = RingModel::new(m, 0.1, CoreModel::Uniform).unwrap();
            d.circulation = 1.0;
            (m, (discrete_self_speed(&d) - exact).abs() / exact)
        })
        .collect();
    eprintln!("discrete self-speed error by M: {errs:?}");
    for w in errs.windows(2) {
        assert!(w[1].1 < 0.5 * w[0].1 || w[1].1 < 1e-13, "{errs:?}");
    }
    assert!(errs[5].1 < 1e-12, "M = 512: {errs:?}");
}

/// The speed along n that a continuous cut-off ring (radius a, cut-off μ,
/// circulation Γ) induces on itself, by composite Simpson quadrature of the
/// Rosenhead–Moore Biot–Savart integral at the point φ = 0 of the ring (Saffman
/// §11.1), independent of the model's closed form (elliptic integrals) and of its
/// M-point sum (the trapezoidal rule). With y − x = a(cos φ − 1, sin φ, 0) and
/// dy = a(−sin φ, cos φ, 0) dφ, u·n = Γa²/(4π) ∫₀^{2π} (1 − cos φ) dφ /
/// (2a²(1 − cos φ) + μ²)^{3/2}; with ψ = φ/2 and the symmetry about φ = π,
/// u·n = Γa²/π ∫₀^{π/2} 2 sin²ψ dψ / (4a² sin²ψ + μ²)^{3/2}.
fn quadrature_self_speed(gamma: f64, a: f64, mu: f64) -> f64 {
    let g = |psi: f64| {
        let s2 = psi.sin().powi(2);
        2.0 * s2 / (4.0 * a * a * s2 + mu * mu).powf(1.5)
    };
    let n = 200_000; // even; h = 7.9e-6 against the peak width μ/(2a) ≈ 0.047
    let h = std::f64::consts::FRAC_PI_2 / n as f64;
    let mut sum = g(0.0) + g(std::f64::consts::FRAC_PI_2);
    for k in 1..n {
        sum += if k % 2 == 1 { 4.0 } else { 2.0 } * g(k as f64 * h);
    }
    gamma * a * a / std::f64::consts::PI * sum * h / 3.0
}

#[test]
fn calibrated_ring_moves_at_unit_speed_by_direct_quadrature() {
    // The model's claim (crates/model/src/ring/mod.rs): Γ is chosen so that the
    // continuous isolated ring moves at exactly U = 1. Checked by a quadrature of the
    // Biot–Savart integral that shares nothing with the calibration but (Γ, a, μ).
    for (core, model) in [
        (0.1, CoreModel::Uniform),
        (0.05, CoreModel::Uniform),
        (0.2, CoreModel::Hollow),
    ] {
        let r = RingModel::new(16, core, model).unwrap();
        let u = quadrature_self_speed(r.circulation, r.radius, r.cutoff);
        assert!((u - 1.0).abs() < 1e-10, "δ = {core} {model:?}: U = {u}");
        // The quadrature resolves a 1e-9 change of Γ: the check is not loose.
        let off = quadrature_self_speed(r.circulation * (1.0 + 1e-9), r.radius, r.cutoff);
        assert!((off - 1.0).abs() > 5e-10, "{off}");
    }
}

#[test]
fn calibrated_circulation_agrees_with_kelvins_formula() {
    // Kelvin's thin-ring speed U = Γ/(4πa)(ln(8a/δ) − 1/4) (uniform core; Saffman
    // §11.2), written out here, at the model's calibrated Γ: 1 up to the thin-core
    // error O((δ/a)² ln(a/δ)) of the asymptote, which falls with the core size.
    let mut errs = Vec::new();
    for core in [0.1, 0.05, 0.025] {
        let r = RingModel::new(16, core, CoreModel::Uniform).unwrap();
        let a = r.radius;
        let u = r.circulation / (4.0 * std::f64::consts::PI * a) * ((8.0 * a / core).ln() - 0.25);
        errs.push((u - 1.0).abs());
    }
    eprintln!("|Kelvin's U − 1| at the calibrated Γ, δ = 0.1, 0.05, 0.025: {errs:?}");
    assert!(errs[0] < 5e-3, "{errs:?}");
    assert!(
        errs[1] < 0.5 * errs[0] && errs[2] < 0.5 * errs[1],
        "{errs:?}"
    );
}

#[test]
fn isolated_ring_field_is_axisymmetric_and_the_ring_does_not_drive_itself() {
    let r = RingModel::standard();
    // Every point of the ring gets the self-induced velocity of the point φ = 0 (the
    // quadrature above: U n with U = 1), by the rotational symmetry of the ring.
    let u0 = quadrature_self_speed(r.circulation, r.radius, r.cutoff);
    let pts = r.points(&Vector3::zeros(), &Vector3::z());
    for (y, _) in &pts {
        let u = r.velocity(&Vector3::zeros(), &Vector3::z(), y);
        assert!((u - Vector3::z() * u0).norm() < 1e-10, "{u:?}");
    }
    // The N-ring field of one ring: it moves along its normal at U = 1 (its own
    // induced velocity is the unit speed, not added again) and does not turn.
    let f = Rings { model: r, count: 1 };
    let n = Vector3::new(0.3, -0.8, 0.2).normalize();
    let x = [1.0, 2.0, 3.0, n.x, n.y, n.z];
    let mut d = [0.0; 6];
    f.eval(0.0, &x, &mut d);
    for k in 0..3 {
        assert!((d[k] - u0 * n[k]).abs() < 1e-10, "{d:?}");
        assert!(d[3 + k].abs() < 1e-12, "{d:?}");
    }
}

#[test]
fn rigid_fit_is_exact_for_rigid_fields() {
    let r = RingModel::standard();
    let c = Vector3::new(0.2, -0.1, 0.7);
    let pts: Vec<Vector3<f64>> = r
        .points(&c, &Vector3::new(0.0, 1.0, 0.0))
        .into_iter()
        .map(|p| p.0)
        .collect();
    let (v, w) = (Vector3::new(1.0, -2.0, 0.5), Vector3::new(0.3, 0.2, -0.4));
    let u: Vec<Vector3<f64>> = pts.iter().map(|p| v + w.cross(&(p - c))).collect();
    let (v2, w2) = RingModel::rigid_fit(&c, &pts, &u);
    assert!((v2 - v).norm() < 1e-13);
    // The spin about the ring's axis is determined too (the points span the plane).
    assert!((w2 - w).norm() < 1e-12, "{w2:?}");
}

#[test]
fn far_field_is_a_dipole() {
    let r = RingModel::standard();
    let m = Vector3::z() * (r.circulation * std::f64::consts::PI * 0.25);
    for dir in [
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, 0.0, 1.0),
        Vector3::new(0.6, 0.0, 0.8),
        Vector3::new(0.2, 0.5, -0.7).normalize(),
    ] {
        let x = dir * 40.0;
        let rhat = dir;
        let dip = (rhat * (3.0 * m.dot(&rhat)) - m) / (4.0 * std::f64::consts::PI * 40f64.powi(3));
        let u = r.velocity(&Vector3::zeros(), &Vector3::z(), &x);
        assert!(
            (u - dip).norm() < 2e-3 * dip.norm(),
            "{u:?} vs dipole {dip:?}"
        );
    }
}

#[test]
fn symmetries_of_the_ring_pair() {
    let f = Rings {
        model: RingModel::new(32, 0.1, CoreModel::Uniform).unwrap(),
        count: 2,
    };
    let x = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.8, 0.9, 0.0, -0.3, 0.95, 0.0];
    let mut d = [0.0; 12];
    f.eval(0.0, &x, &mut d);
    // Translation.
    let mut xt = x;
    for i in [0, 6] {
        xt[i] += 3.0;
        xt[i + 1] -= 1.0;
        xt[i + 2] += 0.5;
    }
    let mut dt = [0.0; 12];
    f.eval(0.0, &xt, &mut dt);
    for k in 0..12 {
        assert!((dt[k] - d[k]).abs() < 1e-12);
    }
    // Rotation about z (the normal of the plane of motion).
    let (s, c) = 0.7f64.sin_cos();
    let rot = |v: &[f64]| [c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]];
    let mut xr = [0.0; 12];
    for i in 0..4 {
        xr[3 * i..3 * i + 3].copy_from_slice(&rot(&x[3 * i..3 * i + 3]));
    }
    let mut dr = [0.0; 12];
    f.eval(0.0, &xr, &mut dr);
    for i in 0..4 {
        let e = rot(&d[3 * i..3 * i + 3]);
        for k in 0..3 {
            assert!((dr[3 * i + k] - e[k]).abs() < 1e-12, "rotation");
        }
    }
    // Time reversal n → −n: dx/dt → −dx/dt, dn/dt unchanged (a reversor).
    let mut xv = x;
    for i in [3, 4, 5, 9, 10, 11] {
        xv[i] = -xv[i];
    }
    let mut dv = [0.0; 12];
    f.eval(0.0, &xv, &mut dv);
    for i in 0..2 {
        for k in 0..3 {
            assert!(
                (dv[6 * i + k] + d[6 * i + k]).abs() < 1e-12,
                "reversal of velocity"
            );
            assert!(
                (dv[6 * i + 3 + k] - d[6 * i + 3 + k]).abs() < 1e-12,
                "reversal of turning"
            );
        }
    }
    // The motion stays in the plane z = 0.
    assert!(d[2].abs() < 1e-14 && d[5].abs() < 1e-14 && d[8].abs() < 1e-14 && d[11].abs() < 1e-14);
}

/// The reduced ring-pair field against the two-ring field in a rotated, translated
/// lab frame (rotations about the normal of the plane are exact symmetries of the
/// discretisation), and its symmetries: mirror F(Mq) = M F(q), time reversal
/// F(Tq) = −T F(q), with M(q) = (−Δx, Δy, −Δθ), T(q) = (−Δx, −Δy, Δθ).
#[test]
fn reduced_ring_pair_field() {
    use cohesion_model::RingPair;
    use cohesion_model::symmetry::{mirror, time_reversal};
    let pair = RingPair {
        model: RingModel::new(32, 0.1, CoreModel::Uniform).unwrap(),
    };
    for q in [[0.9, 1.3, 0.4], [-1.2, 0.2, -0.7], [0.3, -1.5, 2.0]] {
        let f = pair.field(&q);
        // Lab frame rotated by φ about z and shifted.
        let phi = 0.83f64;
        let (s, c) = phi.sin_cos();
        let rot = |v: [f64; 3]| [c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]];
        let (st, ct) = q[2].sin_cos();
        let p1 = rot([0.0, 0.0, 0.0]);
        let n1 = rot([0.0, 1.0, 0.0]);
        let p2 = rot([q[0], q[1], 0.0]);
        let n2 = rot([-st, ct, 0.0]);
        let x = [
            p1[0] + 2.0,
            p1[1] - 1.0,
            0.0,
            n1[0],
            n1[1],
            n1[2],
            p2[0] + 2.0,
            p2[1] - 1.0,
            0.0,
            n2[0],
            n2[1],
            n2[2],
        ];
        let mut d = [0.0; 12];
        Rings {
            model: pair.model,
            count: 2,
        }
        .eval(0.0, &x, &mut d);
        let jn = |n: &[f64]| [-n[1], n[0]];
        let w1 = d[3] * jn(&n1)[0] + d[4] * jn(&n1)[1];
        let w2 = d[9] * jn(&n2)[0] + d[10] * jn(&n2)[1];
        let back = |v: [f64; 2]| [c * v[0] + s * v[1], -s * v[0] + c * v[1]];
        let dv = back([d[6] - d[0], d[7] - d[1]]);
        let kin = [dv[0] + w1 * q[1], dv[1] - w1 * q[0], w2 - w1];
        for k in 0..3 {
            assert!(
                (kin[k] - f[k]).abs() < 1e-12 * (1.0 + f[k].abs()),
                "{q:?}: {kin:?} vs {f:?}"
            );
        }
        let fm = pair.field(&mirror(q));
        let mf = mirror(f);
        let ft = pair.field(&time_reversal(q));
        let tf = time_reversal(f);
        for k in 0..3 {
            assert!(
                (fm[k] - mf[k]).abs() < 1e-12 * (1.0 + f[k].abs()),
                "mirror at {q:?}"
            );
            assert!(
                (ft[k] + tf[k]).abs() < 1e-12 * (1.0 + f[k].abs()),
                "time reversal at {q:?}"
            );
        }
    }
}

/// A tiny explicit RK4 (the model crate does not depend on the analysis crate); the
/// shape is kept by construction (the points are re-laid rigidly from (c, n)) and |n|
/// is a first integral of Ω × n̂.
mod cohesion_analysis_free {
    /// A tiny explicit RK4 used only here (the model crate does not depend on the
    /// analysis crate).
    pub fn integrate_rk4(
        f: &dyn cohesion_model::VectorField,
        x: &mut [f64],
        dt: f64,
        steps: usize,
    ) {
        let n = x.len();
        let (mut k1, mut k2, mut k3, mut k4, mut y) = (
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
        );
        for _ in 0..steps {
            f.eval(0.0, x, &mut k1);
            for i in 0..n {
                y[i] = x[i] + 0.5 * dt * k1[i];
            }
            f.eval(0.0, &y, &mut k2);
            for i in 0..n {
                y[i] = x[i] + 0.5 * dt * k2[i];
            }
            f.eval(0.0, &y, &mut k3);
            for i in 0..n {
                y[i] = x[i] + dt * k3[i];
            }
            f.eval(0.0, &y, &mut k4);
            for i in 0..n {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
    }
}

#[test]
fn long_run_keeps_the_normals_unit() {
    let f = Rings {
        model: RingModel::new(32, 0.1, CoreModel::Uniform).unwrap(),
        count: 2,
    };
    let mut x = vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.3, 0.0, 0.0, 1.0, 0.0];
    cohesion_analysis_free::integrate_rk4(&f, &mut x, 0.01, 3000);
    for i in [3usize, 9] {
        let len = (x[i] * x[i] + x[i + 1] * x[i + 1] + x[i + 2] * x[i + 2]).sqrt();
        // Exact first integral; RK4 (dt = 0.01, no projection) leaves its truncation
        // error, measured 1.6e-10 after 3000 steps.
        assert!((len - 1.0).abs() < 1e-9, "|n| = {len} after t = 30");
    }
    // Planar motion stays planar.
    assert!(x[2].abs() < 1e-12 && x[8].abs() < 1e-12 && x[5].abs() < 1e-12 && x[11].abs() < 1e-12);
}

/// The ring's far field against the source–sink swimmer of equal dipole moment: the
/// swimmer's moment is 4π n (strength 4π, one body length), so the ring's field equals
/// the swimmer's flow times Γπa²/(4π) at large distance.
#[test]
fn far_field_matches_a_source_sink_swimmer_of_equal_moment() {
    use cohesion_model::{Kernel3d, Swimmer, flow_velocity};
    let r = RingModel::standard();
    let sw = [Swimmer::new(0, Vector3::zeros(), Vector3::z()).unwrap()];
    let scale = r.circulation * std::f64::consts::PI * 0.25 / (4.0 * std::f64::consts::PI);
    for dir in [
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.3, 0.4, 0.866).normalize(),
    ] {
        let x = dir * 50.0;
        let ring = r.velocity(&Vector3::zeros(), &Vector3::z(), &x);
        let ss = flow_velocity::<Kernel3d, 3>(&sw, &x) * scale;
        assert!((ring - ss).norm() < 2e-3 * ss.norm(), "{ring:?} vs {ss:?}");
    }
}
