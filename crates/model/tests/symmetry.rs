//! Property tests of the symmetries listed in `cohesion_model::symmetry`, for random
//! configurations and random numbers of swimmers, both kernels, in 2 and 3 dimensions.
//! The expected relations are those of the group actions themselves (equivariance,
//! reversibility), not values produced by the code.

use cohesion_model::symmetry::{
    exchange, mirror, permute, reversor, time_reversal, time_reverse, transform, translate,
};
use cohesion_model::{
    Contact, FreeSwimmers, Kernel, Kernel2d, Kernel3d, PlanarPair, VectorField, planar_pair,
};
use nalgebra::{Matrix2, Matrix3, Rotation2, Rotation3, SMatrix, SVector};
use proptest::prelude::*;

fn field<K: Kernel, const D: usize>(x: &[f64]) -> Vec<f64> {
    let f = FreeSwimmers::<K, D>::new(x.len() / (2 * D));
    let mut out = vec![0.0; x.len()];
    f.eval(0.0, x, &mut out);
    out
}

fn close(a: &[f64], b: &[f64], what: &str) -> Result<(), TestCaseError> {
    let scale = a.iter().chain(b).fold(1.0f64, |m, v| m.max(v.abs()));
    for (k, (u, v)) in a.iter().zip(b).enumerate() {
        prop_assert!(
            (u - v).abs() <= 1e-11 * scale,
            "{what}: component {k}: {u} vs {v}"
        );
    }
    Ok(())
}

/// Checks every full-field symmetry for one configuration.
fn full_symmetries<K: Kernel, const D: usize>(
    x: &[f64],
    q: &SMatrix<f64, D, D>,
    a: &SVector<f64, D>,
    perm: &[usize],
) -> Result<(), TestCaseError> {
    let f = field::<K, D>(x);
    // Translation invariance.
    close(&field::<K, D>(&translate(x, a)), &f, "translation")?;
    // Orthogonal equivariance f(Qx) = Q f(x) (rotations and reflections).
    close(
        &field::<K, D>(&transform(x, q)),
        &transform(&f, q),
        "orthogonal map",
    )?;
    // Exchange of identical swimmers.
    close(
        &field::<K, D>(&permute::<D>(x, perm)),
        &permute::<D>(&f, perm),
        "permutation",
    )?;
    // Time reversal is a reversor: f(Tx) = −T f(x).
    let lhs = field::<K, D>(&time_reverse::<D>(x));
    let rhs: Vec<f64> = time_reverse::<D>(&f).iter().map(|v| -v).collect();
    close(&lhs, &rhs, "time reversal")
}

fn config<const D: usize>(raw: &[f64]) -> Option<Vec<f64>> {
    let mut x = raw.to_vec();
    for c in x.chunks_exact_mut(2 * D) {
        let len = c[D..].iter().map(|v| v * v).sum::<f64>().sqrt();
        if len < 1e-3 {
            return None;
        }
        c[D..].iter_mut().for_each(|v| *v /= len);
    }
    let contact = Contact::new(0.2, 0.1).unwrap();
    contact.check::<D>(&x).ok().map(|_| x)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn n_swimmer_symmetries_3d(
        n in 2usize..7,
        raw in prop::collection::vec(-4.0f64..4.0, 36),
        angles in prop::array::uniform3(-3.2f64..3.2),
        shift in prop::array::uniform3(-10.0f64..10.0),
        reflect in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let x = config::<3>(&raw[..6 * n]);
        prop_assume!(x.is_some());
        let x = x.unwrap();
        let mut q: Matrix3<f64> = Rotation3::from_euler_angles(angles[0], angles[1], angles[2]).into_inner();
        if reflect {
            q = Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, 1.0, -1.0)) * q;
        }
        let mut perm: Vec<usize> = (0..n).collect();
        perm.rotate_left((seed % n as u64) as usize);
        perm.swap(0, n - 1);
        let a = SVector::<f64, 3>::from(shift);
        full_symmetries::<Kernel3d, 3>(&x, &q, &a, &perm)?;
    }

    #[test]
    fn n_swimmer_symmetries_planar(
        n in 2usize..7,
        raw in prop::collection::vec(-4.0f64..4.0, 24),
        angle in -3.2f64..3.2,
        shift in prop::array::uniform2(-10.0f64..10.0),
        reflect in any::<bool>(),
    ) {
        let x = config::<2>(&raw[..4 * n]);
        prop_assume!(x.is_some());
        let x = x.unwrap();
        let mut q: Matrix2<f64> = Rotation2::new(angle).into_inner();
        if reflect {
            q = Matrix2::new(-1.0, 0.0, 0.0, 1.0) * q;
        }
        let perm: Vec<usize> = (0..n).rev().collect();
        let a = SVector::<f64, 2>::from(shift);
        full_symmetries::<Kernel2d, 2>(&x, &q, &a, &perm)?;
        full_symmetries::<Kernel3d, 2>(&x, &q, &a, &perm)?;
    }

    #[test]
    fn reduced_field_symmetries(dx in -5.0f64..5.0, dy in -5.0f64..5.0, dth in -3.1f64..3.1) {
        let q = [dx, dy, dth];
        let ok = planar_pair::<2>(q)
            .map(|p| Contact::new(0.2, 0.1).unwrap().check::<2>(&cohesion_model::pack(&p)).is_ok())
            .unwrap_or(false);
        prop_assume!(ok);
        reduced::<Kernel3d>(q)?;
        reduced::<Kernel2d>(q)?;
    }
}

fn reduced<K: Kernel>(q: [f64; 3]) -> Result<(), TestCaseError> {
    let f = PlanarPair::<K>::new();
    let fq = f.field(&q);
    // Mirror: F(Mq) = M F(q) (M linear).
    close(&f.field(&mirror(q)), &mirror(fq), "mirror")?;
    // Time reversal: F(Tq) = −T F(q).
    let t = time_reversal(fq);
    close(
        &f.field(&time_reversal(q)),
        &[-t[0], -t[1], -t[2]],
        "reduced time reversal",
    )?;
    // Exchange: F(E q) = DE(q) F(q), with E(q) = (−R(−θ)d, −θ) and
    // DE = [[−R(−θ), J R(−θ) d], [0, −1]] (J the quarter turn), by hand.
    let (s, c) = (-q[2]).sin_cos();
    let rd = [c * q[0] - s * q[1], s * q[0] + c * q[1]];
    let jrd = [-rd[1], rd[0]];
    let de = |v: [f64; 3]| {
        [
            -(c * v[0] - s * v[1]) + jrd[0] * v[2],
            -(s * v[0] + c * v[1]) + jrd[1] * v[2],
            -v[2],
        ]
    };
    close(&f.field(&exchange(q)), &de(fq), "exchange")?;
    // Reversor R = E∘T: F(Rq) = −DR(q) F(q) = −DE(Tq) T F(q).
    let tq = time_reversal(q);
    let (s2, c2) = (-tq[2]).sin_cos();
    let rd2 = [c2 * tq[0] - s2 * tq[1], s2 * tq[0] + c2 * tq[1]];
    let v = time_reversal(fq);
    let dr = [
        -(-(c2 * v[0] - s2 * v[1]) - rd2[1] * v[2]),
        -(-(s2 * v[0] + c2 * v[1]) + rd2[0] * v[2]),
        v[2],
    ];
    close(&f.field(&reversor(q)), &dr, "reversor")
}
