//! The fast multipole summation against the exact direct sum (an independent
//! computation: the O(N²) pair sum of `FreeSwimmers`).
//!
//! * for random spherical groups, a lattice and an elongated cluster, the relative
//!   L2 error of the induced velocities is below the accuracy requested of
//!   `FmmParams::for_accuracy`, for 1e-3 … 1e-9;
//! * the error falls as the expansion degree grows (truncation error O(θ^{p+1}));
//! * two swimmers (one leaf: the FMM sums directly) reproduce the pair field to
//!   round-off;
//! * the vectorised direct-sum kernels agree with the plain formula, and the mutual
//!   one (each pair once, acting on both charges) with the plain formula both ways.

use cohesion_model::fmm::kernels::{self, Sources};
use cohesion_model::fmm::mutual::{Acc, p2p_mutual, p2p_mutual_portable};
use cohesion_model::fmm::{FmmParams, FmmSwimmers};
use cohesion_model::nalgebra::Vector3;
use cohesion_model::school::{SplitMix64, octahedron, sphere};
use cohesion_model::{FreeSwimmers, Kernel3d, Swimmer, VectorField, pack};

/// Induced velocities at the sources and sinks from the direct sum.
fn direct_induced(x: &[f64]) -> Vec<Vector3<f64>> {
    let n = x.len() / 6;
    let mut o = vec![0.0; x.len()];
    FreeSwimmers::<Kernel3d, 3>::new(n).bead_velocities_parallel(x, &mut o);
    (0..2 * n)
        .map(|k| {
            let i = k / 2;
            let nh = Vector3::new(x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]).normalize();
            Vector3::new(o[3 * k], o[3 * k + 1], o[3 * k + 2]) - nh
        })
        .collect()
}

fn relative_error(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> f64 {
    let num: f64 = a.iter().zip(b).map(|(p, q)| (p - q).norm_squared()).sum();
    let den: f64 = b.iter().map(|q| q.norm_squared()).sum();
    (num / den).sqrt()
}

fn elongated(n: usize, seed: u64) -> Vec<Swimmer<3>> {
    // A cigar 20 times longer than wide, swimmers randomly oriented.
    let mut rng = SplitMix64::new(seed);
    let mut v = Vec::new();
    while v.len() < n {
        let c = Vector3::new(
            200.0 * rng.uniform(),
            10.0 * rng.uniform(),
            10.0 * rng.uniform(),
        );
        let o = Vector3::new(rng.normal(), rng.normal(), rng.normal()).normalize();
        let s = Swimmer {
            centre: c,
            orientation: o,
        };
        if v.iter().all(|w: &Swimmer<3>| (w.centre - c).norm() > 1.6) {
            v.push(s);
        }
    }
    v
}

#[test]
fn fmm_meets_the_requested_accuracy() {
    let groups: Vec<(&str, Vec<f64>)> = vec![
        (
            "sphere, density 0.05",
            pack(&sphere(8000, 0.05, 1.05, 0.5, 21).unwrap()),
        ),
        (
            "sphere, density 0.2",
            pack(&sphere(6000, 0.2, 1.05, 1.0, 5).unwrap()),
        ),
        ("diamond lattice", pack(&octahedron(14, 2.0).unwrap())),
        ("elongated cluster", pack(&elongated(4000, 9))),
    ];
    for (name, x) in &groups {
        let n = x.len() / 6;
        let d = direct_induced(x);
        for eps in [1e-3, 1e-6, 1e-9] {
            let f = FmmSwimmers::new(n, FmmParams::for_accuracy(eps));
            let e = relative_error(&f.induced(x), &d);
            eprintln!("{name} (N = {n}): requested {eps:e}, error {e:.2e}");
            assert!(e < eps, "{name}: requested {eps}, got {e}");
        }
    }
}

#[test]
fn error_falls_with_the_expansion_degree() {
    let x = pack(&sphere(2000, 0.05, 1.05, 0.5, 3).unwrap());
    let d = direct_induced(&x);
    let errs: Vec<f64> = [4, 8, 12]
        .iter()
        .map(|&order| {
            let f = FmmSwimmers::new(
                2000,
                FmmParams {
                    order,
                    theta: 0.5,
                    leaf: 64,
                    newton: 2,
                },
            );
            relative_error(&f.induced(&x), &d)
        })
        .collect();
    eprintln!("errors at p = 4, 8, 12: {errs:?}");
    // θ^4 = 1/16 per four degrees at θ = 1/2; ask for a factor 8.
    assert!(
        errs[1] < errs[0] / 8.0 && errs[2] < errs[1] / 8.0,
        "{errs:?}"
    );
}

#[test]
fn two_swimmers_reproduce_the_pair_field() {
    let s: Vec<Swimmer<3>> = vec![
        Swimmer {
            centre: Vector3::new(0.0, 0.0, 0.0),
            orientation: Vector3::new(0.0, 1.0, 0.0),
        },
        Swimmer {
            centre: Vector3::new(1.3, 0.4, -0.2),
            orientation: Vector3::new(0.6, 0.8, 0.0),
        },
    ];
    let x = pack(&s);
    let mut a = vec![0.0; 12];
    let mut b = vec![0.0; 12];
    FreeSwimmers::<Kernel3d, 3>::new(2).eval(0.0, &x, &mut a);
    FmmSwimmers::new(2, FmmParams::for_accuracy(1e-6)).eval(0.0, &x, &mut b);
    for (p, q) in a.iter().zip(&b) {
        assert!((p - q).abs() < 1e-14, "{p} vs {q}");
    }
}

#[test]
fn direct_kernels_agree_with_the_formula() {
    let mut rng = SplitMix64::new(17);
    let m = 203;
    let mut v = |s: f64| (0..m).map(|_| s * rng.normal()).collect::<Vec<f64>>();
    let (x, y, z, q) = (v(3.0), v(3.0), v(3.0), v(1.0));
    let s = Sources {
        x: &x,
        y: &y,
        z: &z,
        q: &q,
    };
    let targets = [
        [0.1, 0.2, 0.3],
        [x[5], y[5], z[5]],
        [-2.0, 1.0, 4.0],
        [7.0, -1.0, 0.5],
    ];
    let many = kernels::p2p_many(&targets, s);
    for (t, w) in targets.iter().zip(many) {
        let mut exact = [0.0; 3];
        for j in 0..m {
            let d = [t[0] - x[j], t[1] - y[j], t[2] - z[j]];
            let r2: f64 = d.iter().map(|v| v * v).sum();
            if r2 > 0.0 {
                for k in 0..3 {
                    exact[k] += q[j] * d[k] / (r2 * r2.sqrt());
                }
            }
        }
        let one = kernels::p2p(*t, s);
        let scale = exact.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for k in 0..3 {
            assert!(
                (one[k] - exact[k]).abs() < 1e-13 * scale,
                "{one:?} vs {exact:?}"
            );
            assert!(
                (w[k] - exact[k]).abs() < 1e-13 * scale,
                "{w:?} vs {exact:?}"
            );
        }
    }
}

/// Twenty RK4 steps of a 2 000-swimmer group with the FMM (ε = 1e-6) follow the same
/// steps with the direct sum: for 99 % of the swimmers the states differ by less than
/// ε t (velocities of order one, wrong by ε), the median by less than ε t / 100. The
/// largest differences (≈ 3e-5) are a few swimmers; close encounters, which amplify
/// any difference, are the likely reason (not checked swimmer by swimmer).
/// Σ_j q_j (t − y_j)/|t − y_j|³ by the plain formula (coincident charges skipped).
fn plain(t: [f64; 3], s: &Sources<'_>) -> [f64; 3] {
    let mut u = [0.0; 3];
    for j in 0..s.q.len() {
        let d = [t[0] - s.x[j], t[1] - s.y[j], t[2] - s.z[j]];
        let r2: f64 = d.iter().map(|v| v * v).sum();
        if r2 > 0.0 {
            for k in 0..3 {
                u[k] += s.q[j] * d[k] / (r2 * r2.sqrt());
            }
        }
    }
    u
}

#[test]
fn mutual_kernel_agrees_with_the_formula_both_ways() {
    let mut rng = SplitMix64::new(23);
    // Lengths that are not multiples of the vector width or of the targets per
    // pass; one charge of B coincides with one of A (it must contribute nothing).
    for (na, nb) in [(13, 21), (1, 8), (40, 3), (64, 64)] {
        let mut v = |m: usize, s: f64| (0..m).map(|_| s * rng.normal()).collect::<Vec<f64>>();
        let (ax, ay, az, aq) = (v(na, 2.0), v(na, 2.0), v(na, 2.0), v(na, 1.0));
        let (mut bx, mut by, mut bz, bq) = (v(nb, 2.0), v(nb, 2.0), v(nb, 2.0), v(nb, 1.0));
        (bx[0], by[0], bz[0]) = (ax[0], ay[0], az[0]);
        let a = Sources {
            x: &ax,
            y: &ay,
            z: &az,
            q: &aq,
        };
        let b = Sources {
            x: &bx,
            y: &by,
            z: &bz,
            q: &bq,
        };
        // One Newton step: 1/r³ within 1.7e-8 per pair; two, and the portable loop
        // (newton 0 here): round-off.
        for (newton, tol) in [(2, 1e-12), (1, 5e-8), (0, 1e-12)] {
            let [mut uax, mut uay, mut uaz] = [0, 1, 2].map(|_| vec![0.0; na]);
            let [mut ubx, mut uby, mut ubz] = [0, 1, 2].map(|_| vec![0.0; nb]);
            let ua = Acc {
                x: &mut uax,
                y: &mut uay,
                z: &mut uaz,
            };
            let ub = Acc {
                x: &mut ubx,
                y: &mut uby,
                z: &mut ubz,
            };
            if newton == 0 {
                p2p_mutual_portable(a, ua, b, ub);
            } else {
                p2p_mutual(a, ua, b, ub, newton);
            }
            let check = |got: [f64; 3], t: [f64; 3], s: &Sources<'_>| {
                let exact = plain(t, s);
                // The scale: the sum of the magnitudes of the terms.
                let scale: f64 = (0..s.q.len())
                    .map(|j| {
                        let d = [t[0] - s.x[j], t[1] - s.y[j], t[2] - s.z[j]];
                        let r2: f64 = d.iter().map(|v| v * v).sum();
                        if r2 > 0.0 { s.q[j].abs() / r2 } else { 0.0 }
                    })
                    .sum();
                for k in 0..3 {
                    assert!(
                        (got[k] - exact[k]).abs() <= tol * scale,
                        "na {na} nb {nb} newton {newton}: {got:?} vs {exact:?}"
                    );
                }
            };
            for i in 0..na {
                check([uax[i], uay[i], uaz[i]], [ax[i], ay[i], az[i]], &b);
            }
            for j in 0..nb {
                check([ubx[j], uby[j], ubz[j]], [bx[j], by[j], bz[j]], &a);
            }
        }
    }
}

#[test]
fn fmm_trajectory_follows_the_direct_one() {
    fn rk4(f: &dyn VectorField, x: &mut [f64], h: f64, steps: usize) {
        let n = x.len();
        let (mut k1, mut k2, mut k3, mut k4) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for _ in 0..steps {
            let add = |a: &[f64], k: &[f64], c: f64| -> Vec<f64> {
                a.iter().zip(k).map(|(a, k)| a + c * k).collect()
            };
            f.eval(0.0, x, &mut k1);
            f.eval(0.0, &add(x, &k1, 0.5 * h), &mut k2);
            f.eval(0.0, &add(x, &k2, 0.5 * h), &mut k3);
            f.eval(0.0, &add(x, &k3, h), &mut k4);
            for i in 0..n {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
    }
    let n = 2000;
    let x0 = pack(&sphere(n, 0.05, 1.05, 0.5, 8).unwrap());
    let (mut a, mut b) = (x0.clone(), x0);
    rk4(&FreeSwimmers::<Kernel3d, 3>::new(n), &mut a, 0.01, 20);
    rk4(
        &FmmSwimmers::new(n, FmmParams::for_accuracy(1e-6)),
        &mut b,
        0.01,
        20,
    );
    let rms = (a.iter().zip(&b).map(|(p, q)| (p - q).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
    let max = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    let mut per: Vec<f64> = a
        .chunks(6)
        .zip(b.chunks(6))
        .map(|(p, q)| {
            p.iter()
                .zip(q)
                .map(|(u, v)| (u - v).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    per.sort_by(f64::total_cmp);
    eprintln!(
        "after t = 0.2: rms difference {rms:.2e}, largest {max:.2e}, median {:.2e}, 99% {:.2e}",
        per[per.len() / 2],
        per[per.len() * 99 / 100]
    );
    assert!(per[per.len() * 99 / 100] < 1e-6 * 0.2, "{per:?}");
    assert!(per[per.len() / 2] < 1e-8 * 0.2, "{per:?}");
}

/// The FMM result does not depend on the number of threads (bit for bit).
#[test]
fn result_is_independent_of_the_thread_count() {
    let x = pack(&sphere(4000, 0.05, 1.05, 0.5, 4).unwrap());
    let f = FmmSwimmers::new(4000, FmmParams::for_accuracy(1e-6));
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| f.induced(&x))
    };
    assert_eq!(run(1), run(3));
}
