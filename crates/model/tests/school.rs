//! Schools: the parallel direct sum against the pair-symmetric serial one (the same
//! physics summed in another order), translation and rotation equivariance of the
//! N-swimmer field for random groups, and the arrangements' geometry.

use cohesion_model::nalgebra::{Rotation3, Vector3};
use cohesion_model::school::{SplitMix64, diamond, octahedron, ring, sphere, triangle};
use cohesion_model::{FreeSwimmers, Kernel3d, VectorField, pack};

fn random_group(n: usize, seed: u64) -> Vec<f64> {
    let s = sphere(n, 0.05, 1.05, 0.5, seed).unwrap();
    pack(&s)
}

#[test]
fn parallel_sum_equals_the_serial_one() {
    let x = random_group(300, 7);
    let f = FreeSwimmers::<Kernel3d, 3>::new(300);
    let (mut a, mut b) = (vec![0.0; x.len()], vec![0.0; x.len()]);
    f.bead_velocities(&x, &mut a);
    f.bead_velocities_parallel(&x, &mut b);
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let err = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    assert!(err < 1e-13 * scale, "{err}");
}

#[test]
fn field_is_translation_and_rotation_equivariant() {
    let mut rng = SplitMix64::new(3);
    for (n, seed) in [(5, 1), (40, 2), (300, 3)] {
        let x = random_group(n, seed);
        let f = FreeSwimmers::<Kernel3d, 3>::new(n);
        let mut fx = vec![0.0; x.len()];
        f.eval(0.0, &x, &mut fx);
        let axis = Vector3::new(rng.normal(), rng.normal(), rng.normal()).normalize();
        let q = Rotation3::from_axis_angle(
            &cohesion_model::nalgebra::Unit::new_unchecked(axis),
            2.0 * rng.uniform(),
        );
        let shift = Vector3::new(rng.normal(), rng.normal(), rng.normal()) * 10.0;
        let mut y = x.clone();
        for c in y.chunks_mut(3).enumerate() {
            let (k, v) = c;
            let p = q * Vector3::new(v[0], v[1], v[2])
                + if k % 2 == 0 { shift } else { Vector3::zeros() };
            v.copy_from_slice(p.as_slice());
        }
        let mut fy = vec![0.0; y.len()];
        f.eval(0.0, &y, &mut fy);
        let scale = fx.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for (a, b) in fx.chunks(3).zip(fy.chunks(3)) {
            let qa = q * Vector3::new(a[0], a[1], a[2]);
            assert!(
                (qa - Vector3::new(b[0], b[1], b[2])).norm() < 1e-12 * scale,
                "n = {n}"
            );
        }
    }
}

#[test]
fn arrangements_have_the_stated_sizes() {
    assert_eq!(triangle::<3>(4, 1.5).unwrap().len(), 10);
    assert_eq!(diamond::<2>(3, 1.5).unwrap().len(), 9);
    assert_eq!(ring::<2>(7, 2.0).unwrap().len(), 7);
    // |i| + |j| + |k| ≤ L has (2L + 1)(2L² + 2L + 3)/3 points.
    assert_eq!(octahedron(3, 2.0).unwrap().len(), 7 * 27 / 3);
    let s = sphere(500, 0.05, 1.05, 0.0, 9).unwrap();
    assert_eq!(s.len(), 500);
    let same = sphere(500, 0.05, 1.05, 0.0, 9).unwrap();
    assert_eq!(pack(&s), pack(&same), "seeded");
    for (i, a) in s.iter().enumerate() {
        for b in &s[i + 1..] {
            assert!((a.centre - b.centre).norm() >= 1.05);
        }
    }
    assert!(sphere(10, 0.0, 1.0, 0.0, 1).is_err());
    assert!(triangle::<3>(0, 1.0).is_err());
}

/// Barnes–Hut against the direct sum: the order of the error in the opening angle.
///
/// Theory (the expansion of `tree.rs`, truncated after the quadrupole, p = 2): the
/// first neglected term of a cell of side ℓ seen at distance r is the octupole, of
/// relative size (ℓ/r)^{p+1} ≤ θ³ (J. K. Salmon, PhD thesis, Caltech 1991, ch. 3).
/// In a statistically homogeneous school the mean neglected moment of a cell vanishes
/// (a cube's second moment is isotropic), so only the fluctuations of its contents
/// are left, and they add incoherently over the ~θ⁻³ cells accepted per level: by
/// this heuristic argument (ours, not Salmon's result) the RMS error falls like
/// θ^{p+1+1/2} = θ^3.5, a factor 2^3.5 ≈ 11.3 per halving of θ
/// (dipole cells, p = 1, would give 2^2.5 ≈ 5.7). The assertion is that bound at two
/// halvings, 0.8 → 0.4 → 0.2 (θ = 0.1 opens every cell of this school: no error).
/// It fails for dipole cells, but only by the first ratio: with the quadrupole terms
/// removed from `Tree::velocity` the ratios are 9.1 and 15.7 (measured once, not an
/// expectation), against 16.8 and 35.9 with them; the bound is a heuristic
/// separation of the two, not a sharp one.
#[test]
fn tree_sum_converges_to_the_direct_sum() {
    use cohesion_model::tree::TreeSwimmers;
    let n = 2000;
    let x = random_group(n, 11);
    let mut direct = vec![0.0; x.len()];
    FreeSwimmers::<Kernel3d, 3>::new(n).eval(0.0, &x, &mut direct);
    // Compare the induced part (subtract the self-propulsion n̂ from the velocities).
    let induced = |f: &[f64]| -> Vec<f64> {
        f.chunks(6)
            .zip(x.chunks(6))
            .flat_map(|(a, s)| {
                let l = (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]).sqrt();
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
    let mut errs = Vec::new();
    for theta in [0.8, 0.4, 0.2] {
        let mut t = vec![0.0; x.len()];
        TreeSwimmers::new(n, theta).eval(0.0, &x, &mut t);
        let e = induced(&t)
            .iter()
            .zip(&d)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt()
            / scale;
        errs.push(e);
    }
    let ratios = [errs[0] / errs[1], errs[1] / errs[2]];
    eprintln!("relative errors at θ = 0.8, 0.4, 0.2: {errs:?}; ratios per halving {ratios:?}");
    assert!(errs[2] < 1e-3, "{errs:?}");
    let per_halving = 2f64.powf(3.5);
    assert!(
        ratios.iter().all(|&r| r > per_halving),
        "ratios per halving {ratios:?}, theory > {per_halving:.1} (θ^3.5)"
    );
}

/// The cell-list contact check finds the same closest pair as the all-pairs one
/// (a group of 64+ swimmers with one pair brought into near contact).
#[test]
fn cell_list_contact_matches_all_pairs() {
    use cohesion_model::Contact;
    let mut x = random_group(200, 5);
    // Move swimmer 7 next to swimmer 3, side by side at 0.3.
    for k in 0..3 {
        x[6 * 7 + k] = x[6 * 3 + k] + if k == 0 { 0.3 } else { 0.0 };
        x[6 * 7 + 3 + k] = x[6 * 3 + 3 + k];
    }
    let c = Contact::default();
    let g = c.gap::<3>(&x);
    assert_eq!((g.i.min(g.j), g.i.max(g.j)), (3, 7));
    // Brute force over all pairs through two-swimmer states.
    let mut best = f64::INFINITY;
    for i in 0..200 {
        for j in (i + 1)..200 {
            let mut two = x[6 * i..6 * i + 6].to_vec();
            two.extend_from_slice(&x[6 * j..6 * j + 6]);
            best = best.min(c.gap::<3>(&two).value);
        }
    }
    assert!((g.value - best).abs() < 1e-15, "{} vs {best}", g.value);
}

/// The same in dense random groups in the plane and in space, where cells hold
/// several swimmers and closest pairs straddle cell and column boundaries: the
/// cell-list value and pair equal the all-pairs minimum.
#[test]
fn cell_list_contact_matches_all_pairs_in_dense_groups() {
    use cohesion_model::Contact;
    fn brute<const D: usize>(c: &Contact, x: &[f64]) -> (f64, usize, usize) {
        let n = x.len() / (2 * D);
        let mut best = (f64::INFINITY, 0, 0);
        for i in 0..n {
            for j in (i + 1)..n {
                let mut two = x[2 * D * i..2 * D * (i + 1)].to_vec();
                two.extend_from_slice(&x[2 * D * j..2 * D * (j + 1)]);
                let v = c.gap::<D>(&two).value;
                if v < best.0 {
                    best = (v, i, j);
                }
            }
        }
        best
    }
    let c = Contact::default();
    let mut rng = SplitMix64::new(41);
    for trial in 0..6 {
        let n = 150;
        let side = 4.0 + trial as f64;
        let mut x2 = Vec::new();
        let mut x3 = Vec::new();
        for _ in 0..n {
            let a = 2.0 * std::f64::consts::PI * rng.uniform();
            x2.extend([side * rng.uniform(), side * rng.uniform(), a.cos(), a.sin()]);
            let o = Vector3::new(rng.normal(), rng.normal(), rng.normal()).normalize();
            let c3 = [0, 1, 2].map(|_| side * rng.uniform());
            x3.extend(c3.iter().chain(o.iter()));
        }
        let (g2, g3) = (c.gap::<2>(&x2), c.gap::<3>(&x3));
        let (b2, b3) = (brute::<2>(&c, &x2), brute::<3>(&c, &x3));
        assert!(
            (g2.value - b2.0).abs() < 1e-14,
            "2d trial {trial}: {g2:?} vs {b2:?}"
        );
        assert!(
            (g3.value - b3.0).abs() < 1e-14,
            "3d trial {trial}: {g3:?} vs {b3:?}"
        );
        assert_eq!((g2.i, g2.j), (b2.1, b2.2), "2d trial {trial}");
        assert_eq!((g3.i, g3.j), (b3.1, b3.2), "3d trial {trial}");
    }
}
