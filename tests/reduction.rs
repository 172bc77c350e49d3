//! The reduced planar field F(Δx, Δy, Δθ) against the full N = 2 field mapped into
//! reduced coordinates (paper §III.A: symmetry reduction of the 12-dimensional
//! state space to three variables).
//!
//! Two independent routes from the full field to reduced rates:
//! * kinematics: dΔθ/dt = ω₂ − ω₁ with ωᵢ = ṅᵢ · J nᵢ, and
//!   d**d**/dt = R(−θ₁)(ẋ₂ − ẋ₁) − ω₁ J **d** (rotating-frame transport);
//! * a central finite difference in time of the reduction map along the full flow.
//!
//! Each at random configurations, in random lab frames (rotation and translation),
//! in the plane (D = 2) and in a random plane of space (D = 3, 3D kernel).

use cohesion::model::nalgebra::{Matrix2, Matrix3, Rotation2, Rotation3, Vector2};
use cohesion::model::symmetry::{transform, translate};
use cohesion::model::{
    Contact, FreeSwimmers, Kernel, Kernel2d, Kernel3d, PlanarPair, VectorField, pack, planar_pair,
    reduce_planar,
};
use proptest::prelude::*;

fn kinematic_rates(x: &[f64], f: &[f64]) -> [f64; 3] {
    // x, f: planar flat states [x1 y1 nx1 ny1 x2 y2 nx2 ny2].
    let n1 = Vector2::new(x[2], x[3]);
    let n2 = Vector2::new(x[6], x[7]);
    let jn = |n: Vector2<f64>| Vector2::new(-n.y, n.x);
    let w1 = Vector2::new(f[2], f[3]).dot(&jn(n1));
    let w2 = Vector2::new(f[6], f[7]).dot(&jn(n2));
    let th1 = (-n1.x).atan2(n1.y);
    let rot = Rotation2::new(-th1);
    let d = rot * Vector2::new(x[4] - x[0], x[5] - x[1]);
    let dv = rot * Vector2::new(f[4] - f[0], f[5] - f[1]);
    [dv.x + w1 * d.y, dv.y - w1 * d.x, w2 - w1]
}

fn check<K: Kernel>(q: [f64; 3], angle: f64, shift: [f64; 2]) -> Result<(), TestCaseError> {
    let base = pack(&planar_pair::<2>(q).unwrap());
    let rot: Matrix2<f64> = Rotation2::new(angle).into_inner();
    let x = translate(&transform(&base, &rot), &Vector2::from(shift));
    let field = FreeSwimmers::<K, 2>::new(2);
    let mut f = vec![0.0; 8];
    field.eval(0.0, &x, &mut f);
    let reduced = PlanarPair::<K>::new().field(&q);
    let kin = kinematic_rates(&x, &f);
    let scale = reduced.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    for k in 0..3 {
        prop_assert!(
            (kin[k] - reduced[k]).abs() < 1e-12 * scale,
            "{} kinematics: component {k}: {} vs {}",
            K::NAME,
            kin[k],
            reduced[k]
        );
    }
    // Finite difference in time of the reduction map along the full flow.
    let h = 1e-5;
    let xp: Vec<f64> = x.iter().zip(&f).map(|(a, b)| a + h * b).collect();
    let xm: Vec<f64> = x.iter().zip(&f).map(|(a, b)| a - h * b).collect();
    let (rp, rm) = (reduce_planar::<2>(&xp), reduce_planar::<2>(&xm));
    for k in 0..3 {
        let fd = (rp[k] - rm[k]) / (2.0 * h);
        prop_assert!(
            (fd - reduced[k]).abs() < 1e-6 * scale,
            "{} finite difference: component {k}: {fd} vs {}",
            K::NAME,
            reduced[k]
        );
    }
    Ok(())
}

fn admissible(q: [f64; 3]) -> bool {
    let p = planar_pair::<2>(q).unwrap();
    Contact::new(0.2, 0.1)
        .unwrap()
        .check::<2>(&pack(&p))
        .is_ok()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn reduced_field_matches_full_pair_field(
        dx in -5.0f64..5.0, dy in -5.0f64..5.0, dth in -3.1f64..3.1,
        angle in -3.2f64..3.2, shift in prop::array::uniform2(-20.0f64..20.0),
    ) {
        let q = [dx, dy, dth];
        prop_assume!(admissible(q));
        check::<Kernel3d>(q, angle, shift)?;
        check::<Kernel2d>(q, angle, shift)?;
    }

    #[test]
    fn planar_motion_in_a_tilted_plane_of_the_3d_model(
        dx in -5.0f64..5.0, dy in -5.0f64..5.0, dth in -3.1f64..3.1,
        angles in prop::array::uniform3(-3.2f64..3.2),
    ) {
        let q = [dx, dy, dth];
        prop_assume!(admissible(q));
        // Embed in 3D, rotate the plane arbitrarily, evaluate the D = 3 field, rotate back.
        let x3 = pack(&planar_pair::<3>(q).unwrap());
        let r: Matrix3<f64> = Rotation3::from_euler_angles(angles[0], angles[1], angles[2]).into_inner();
        let xr = transform(&x3, &r);
        let mut f = vec![0.0; 12];
        FreeSwimmers::<Kernel3d, 3>::new(2).eval(0.0, &xr, &mut f);
        let back = transform(&f, &r.transpose());
        // Stays in the plane, and the in-plane part is the planar field.
        let mut f2 = vec![0.0; 8];
        FreeSwimmers::<Kernel3d, 2>::new(2).eval(0.0, &pack(&planar_pair::<2>(q).unwrap()), &mut f2);
        for s in 0..2 {
            prop_assert!(back[6 * s + 2].abs() < 1e-12 && back[6 * s + 5].abs() < 1e-12);
            let planar = [back[6 * s], back[6 * s + 1], back[6 * s + 3], back[6 * s + 4]];
            for k in 0..4 {
                prop_assert!((planar[k] - f2[4 * s + k]).abs() < 1e-11 * (1.0 + f2[4 * s + k].abs()));
            }
        }
    }
}

/// The reconstructed lab-frame motion (reduced field + reconstruction equation) agrees
/// with the full N = 2 field integrated in the lab frame (Fig. 10a configuration).
#[test]
fn reconstruction_matches_the_lab_frame_integration() {
    use cohesion::analysis::{Dop853, IntegrateOptions, integrate};
    use cohesion::model::ReconstructedPair;
    let q = [-0.5, 1.5, std::f64::consts::FRAC_PI_4];
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let ext = ReconstructedPair::new(PlanarPair::<Kernel3d>::new());
    let a = integrate(
        &ext,
        &mut s,
        0.0,
        &[q[0], q[1], q[2], 0.0, 0.0, 0.0],
        7.0,
        &[],
        IntegrateOptions::default(),
    )
    .unwrap();
    let lab = cohesion::model::reconstruction::lab(a.final_state());
    let full = FreeSwimmers::<Kernel3d, 2>::new(2);
    let x0 = pack(&planar_pair::<2>(q).unwrap());
    let b = integrate(
        &full,
        &mut s,
        0.0,
        &x0,
        7.0,
        &[],
        IntegrateOptions::default(),
    )
    .unwrap();
    let x = b.final_state();
    let heading = |nx: f64, ny: f64| (-nx).atan2(ny);
    let expect = [
        x[0],
        x[1],
        heading(x[2], x[3]),
        x[4],
        x[5],
        heading(x[6], x[7]),
    ];
    for k in 0..6 {
        let d = if k == 2 || k == 5 {
            cohesion::model::pair::wrap_angle(lab[k] - expect[k])
        } else {
            lab[k] - expect[k]
        };
        assert!(d.abs() < 1e-8, "component {k}: {} vs {}", lab[k], expect[k]);
    }
}
