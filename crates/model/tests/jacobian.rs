//! Property test: the analytic Jacobian of the reduced planar field against central
//! finite differences (truncation error O(h²) ≈ 1e-10 relative at h = 1e-5), for both
//! kernels, at random configurations away from contact.

use cohesion_model::{Jacobian, Kernel, Kernel2d, Kernel3d, PlanarPair, VectorField};
use proptest::prelude::*;

fn check<K: Kernel>(q: [f64; 3]) -> Result<(), TestCaseError> {
    let f = PlanarPair::<K>::new();
    let mut jac = [0.0; 9];
    f.jacobian(0.0, &q, &mut jac);
    let h = 1e-5;
    let mut scale: f64 = 1.0;
    jac.iter().for_each(|v| scale = scale.max(v.abs()));
    for j in 0..3 {
        let (mut qp, mut qm) = (q, q);
        qp[j] += h;
        qm[j] -= h;
        let (mut fp, mut fm) = ([0.0; 3], [0.0; 3]);
        f.eval(0.0, &qp, &mut fp);
        f.eval(0.0, &qm, &mut fm);
        for i in 0..3 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let an = jac[i + 3 * j];
            prop_assert!(
                (fd - an).abs() <= 1e-6 * scale,
                "{}: dF{i}/dq{j} analytic {an} vs finite difference {fd} at {q:?}",
                K::NAME
            );
        }
    }
    Ok(())
}

/// Keeps every charge of swimmer 2 at least 0.3 from every charge of swimmer 1.
fn well_separated(q: [f64; 3]) -> bool {
    let (s, c) = q[2].sin_cos();
    let n2 = (-s, c);
    let mut ok = true;
    for a in [0.5, -0.5] {
        for b in [0.5, -0.5] {
            let dx = q[0] + b * n2.0;
            let dy = q[1] + b * n2.1 - a;
            ok &= (dx * dx + dy * dy).sqrt() > 0.3;
        }
    }
    ok
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]
    #[test]
    fn jacobian_matches_finite_differences(
        dx in -6.0f64..6.0, dy in -6.0f64..6.0, dth in -3.2f64..3.2
    ) {
        let q = [dx, dy, dth];
        prop_assume!(well_separated(q));
        check::<Kernel3d>(q)?;
        check::<Kernel2d>(q)?;
    }
}
