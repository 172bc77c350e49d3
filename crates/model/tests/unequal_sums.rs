//! The summation methods with unequal swimmers, and identical swimmers to the bit.
//!
//! * (d) regression values: hashes of the bits of the identical fields, recorded with
//!   the code before unequal swimmers were added (commit 1c1d2f6), and the general
//!   code path (a species table of ones) against the identical one bit for bit;
//! * (e) Barnes–Hut and the FMM with per-charge strengths ±sᵢ at ±ℓᵢ/2 against the
//!   direct sum (an independent computation: the O(N²) pair sum).

use cohesion_model::fmm::{self, FmmParams, FmmSwimmers};
use cohesion_model::nalgebra::Vector3;
use cohesion_model::school::{SplitMix64, sphere};
use cohesion_model::tree::TreeSwimmers;
use cohesion_model::{
    FreeSwimmers, Jacobian, Kernel2d, Kernel3d, NonPlanarPair, ReconstructedNonPlanar, Species,
    VectorField, pack,
};

/// FNV-1a over the bits of the values.
fn fnv(v: &[f64]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for x in v {
        for b in x.to_bits().to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

fn group(n: usize, seed: u64) -> Vec<f64> {
    pack(&sphere(n, 0.05, 1.05, 0.5, seed).unwrap())
}

fn eval(f: &impl VectorField, x: &[f64]) -> Vec<f64> {
    let mut v = vec![0.0; x.len()];
    f.eval(0.0, x, &mut v);
    v
}

fn planar_state() -> Vec<f64> {
    let mut r = SplitMix64::new(5);
    (0..4)
        .flat_map(|i| {
            let a = r.uniform() * 6.0;
            [
                3.0 * i as f64 + r.uniform(),
                2.0 * r.uniform(),
                -a.sin(),
                a.cos(),
            ]
        })
        .collect()
}

/// Regression values: the hashes of the identical fields' bits before the change.
#[test]
fn identical_swimmers_keep_their_bits() {
    let x5 = group(5, 11);
    let x300 = group(300, 12);
    let x2 = planar_state();
    let x400 = group(400, 13);
    let d5 = eval(&FreeSwimmers::<Kernel3d, 3>::new(5), &x5);
    let d300 = eval(&FreeSwimmers::<Kernel3d, 3>::new(300), &x300);
    let d2 = eval(&FreeSwimmers::<Kernel2d, 2>::new(4), &x2);
    let t400 = eval(&TreeSwimmers::new(400, 0.5), &x400);
    assert_eq!(fnv(&d5), 0x9a43_aa49_35c0_ac91);
    assert_eq!(fnv(&d300), 0x8b0b_b16d_f96d_f806);
    assert_eq!(fnv(&d2), 0xae93_3f7a_8130_1aad);
    assert_eq!(fnv(&t400), 0xd4d8_731e_da47_9eb0);
    let s = [0.3, 1.2, -0.4, 0.2, 0.9, 0.3];
    let np = NonPlanarPair::IDENTICAL;
    let (f, jac) = np.field_and_jacobian(&s);
    let mut j2 = [0.0; 36];
    np.jacobian(0.0, &s, &mut j2);
    let k = np.kinematics(&s);
    assert_eq!(fnv(&f), 0xe629_287f_0d60_589b);
    assert_eq!(fnv(&np.field(&s)), 0xe629_287f_0d60_589b);
    assert_eq!(fnv(&jac), 0x29aa_9e3c_8ef3_8b45);
    assert_eq!(fnv(&j2), 0x29aa_9e3c_8ef3_8b45);
    assert_eq!(fnv(k.v1.as_slice()), 0x9242_296f_31bd_939d);
    assert_eq!(fnv(k.omega1.as_slice()), 0x7595_af0f_2e7b_f54e);
    let mut e = [0.0; 18];
    e[..6].copy_from_slice(&s);
    (e[6], e[10], e[14], e[15]) = (1.0, 1.0, 1.0, 0.5);
    assert_eq!(
        fnv(&eval(&ReconstructedNonPlanar::IDENTICAL, &e)),
        0xec8e_2acd_627d_8a9f
    );
    assert_eq!(NonPlanarPair::default(), NonPlanarPair::IDENTICAL);
}

/// The general code path (a table of U = ℓ = 1) gives the identical path's bits, for
/// the direct sums (serial and parallel), the tree and the FMM; the FMM's identical
/// path is the untouched `fmm::velocities` on the ±1 charges.
#[test]
fn unit_species_give_the_identical_bits() {
    let ones = |n| vec![Species::UNIT; n];
    for n in [5, 300] {
        let x = group(n, 3);
        let a = eval(&FreeSwimmers::<Kernel3d, 3>::new(n), &x);
        let b = eval(&FreeSwimmers::<Kernel3d, 3>::with_species(&ones(n)), &x);
        assert_eq!(fnv(&a), fnv(&b), "n = {n}");
    }
    let x2 = planar_state();
    assert_eq!(
        eval(&FreeSwimmers::<Kernel2d, 2>::new(4), &x2),
        eval(&FreeSwimmers::<Kernel2d, 2>::with_species(&ones(4)), &x2)
    );
    let x = group(1500, 4);
    let a = eval(&TreeSwimmers::new(1500, 0.5), &x);
    let b = eval(&TreeSwimmers::with_species(&ones(1500), 0.5), &x);
    assert_eq!(fnv(&a), fnv(&b));
    let prm = FmmParams::for_accuracy(1e-6);
    let a = FmmSwimmers::new(1500, prm).induced(&x);
    let b = FmmSwimmers::with_species(&ones(1500), prm).induced(&x);
    assert_eq!(a, b);
    let (pos, q) = fmm::charges(&x);
    assert!(
        q.iter()
            .enumerate()
            .all(|(k, &v)| v == if k % 2 == 0 { 1.0 } else { -1.0 })
    );
    assert_eq!(
        fmm::charges_of(&x, &cohesion_model::species::Identical),
        (pos.clone(), q.clone())
    );
    let u = fmm::velocities(&pos, &q, &prm);
    for k in 0..pos.len() {
        let s = Vector3::from(pos[k]) - Vector3::from(pos[k ^ 1]);
        let own = Vector3::from(u[k]) - s * (q[k ^ 1] / s.norm().powi(3));
        assert_eq!(own, a[k]);
    }
    assert_eq!(
        eval(&FmmSwimmers::new(1500, prm), &x),
        eval(&FmmSwimmers::with_species(&ones(1500), prm), &x)
    );
}

/// Random speeds in [0.5, 2] and lengths in [0.4, 1.6].
fn random_species(n: usize, seed: u64) -> Vec<Species> {
    let mut r = SplitMix64::new(seed);
    (0..n)
        .map(|i| Species::new(i, 0.5 + 1.5 * r.uniform(), 0.4 + 1.2 * r.uniform()).unwrap())
        .collect()
}

/// Induced velocities at the sources and sinks from the direct sum: the bead
/// velocities less the self-propulsion Uᵢ n̂ᵢ.
fn direct_induced(x: &[f64], sp: &[Species]) -> Vec<Vector3<f64>> {
    let mut o = vec![0.0; x.len()];
    FreeSwimmers::<Kernel3d, 3>::with_species(sp).bead_velocities_parallel(x, &mut o);
    (0..2 * sp.len())
        .map(|k| {
            let i = k / 2;
            let nh = Vector3::new(x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]).normalize();
            Vector3::new(o[3 * k], o[3 * k + 1], o[3 * k + 2]) - nh * sp[i].speed
        })
        .collect()
}

fn relative_error(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> f64 {
    let num: f64 = a.iter().zip(b).map(|(p, q)| (p - q).norm_squared()).sum();
    let den: f64 = b.iter().map(|q| q.norm_squared()).sum();
    (num / den).sqrt()
}

#[test]
fn fmm_with_unequal_strengths_meets_the_requested_accuracy() {
    let n = 6000;
    let x = group(n, 21);
    let sp = random_species(n, 2);
    let d = direct_induced(&x, &sp);
    for eps in [1e-3, 1e-6, 1e-9] {
        let e = relative_error(
            &FmmSwimmers::with_species(&sp, FmmParams::for_accuracy(eps)).induced(&x),
            &d,
        );
        eprintln!("FMM, unequal swimmers (N = {n}): requested {eps:e}, error {e:.2e}");
        assert!(e < eps, "requested {eps}, got {e}");
    }
    // The whole field (self-propulsion and turning with 1/ℓ) against the direct one.
    let f = eval(
        &FmmSwimmers::with_species(&sp, FmmParams::for_accuracy(1e-9)),
        &x,
    );
    let g = eval(&FreeSwimmers::<Kernel3d, 3>::with_species(&sp), &x);
    let scale = g.iter().map(|v| v * v).sum::<f64>().sqrt();
    let err = f
        .iter()
        .zip(&g)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt()
        / scale;
    assert!(err < 1e-9, "{err}");
}

#[test]
fn tree_with_unequal_strengths_converges_to_the_direct_sum() {
    let n = 2000;
    let x = group(n, 11);
    let sp = random_species(n, 7);
    let direct = eval(&FreeSwimmers::<Kernel3d, 3>::with_species(&sp), &x);
    // The induced part: less the self-propulsion Uᵢ n̂ᵢ.
    let induced = |f: &[f64]| -> Vec<f64> {
        f.chunks(6)
            .zip(x.chunks(6))
            .zip(&sp)
            .flat_map(|((a, s), sp)| {
                let l = (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]).sqrt() / sp.speed;
                [
                    a[0] - s[3] / l,
                    a[1] - s[4] / l,
                    a[2] - s[5] / l,
                    a[3],
                    a[4],
                    a[5],
                ]
            })
            .collect()
    };
    let d = induced(&direct);
    let scale = d.iter().map(|v| v * v).sum::<f64>().sqrt();
    let errs: Vec<f64> = [0.8, 0.4, 0.2]
        .iter()
        .map(|&theta| {
            let t = induced(&eval(&TreeSwimmers::with_species(&sp, theta), &x));
            t.iter()
                .zip(&d)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt()
                / scale
        })
        .collect();
    eprintln!("tree, unequal swimmers: relative errors at θ = 0.8, 0.4, 0.2: {errs:?}");
    assert!(errs[2] < 1e-3, "{errs:?}");
    assert!(
        errs[1] < errs[0] / 4.0 && errs[2] < errs[1] / 4.0,
        "{errs:?}"
    );
}
