//! Reversibility of the swimmer dynamics (paper eqs. 9–10): flipping every
//! orientation, n → −n, swaps each source with its sink and reverses the velocity
//! field (`cohesion_model::symmetry`). So a trajectory integrated for a time T,
//! flipped, integrated for T again and flipped back returns to its start: an
//! independent check of the integrator on the real dynamics, here for a braid-like
//! pair (paper Fig. 8c initial condition), a non-planar pair (Fig. 15b) and a
//! group of five, with both integrators.

use cohesion::analysis::{Dop853, IntegrateOptions, Rk4, Stepper, integrate};
use cohesion::model::nalgebra::Vector3;
use cohesion::model::symmetry::time_reverse;
use cohesion::model::{
    FreeSwimmers, Kernel, Kernel2d, Kernel3d, PlanarPair, Swimmer, VectorField, nonplanar_pair,
    pack, planar_pair, symmetry,
};

fn round_trip<F: VectorField, S: Stepper, const D: usize>(
    f: &F,
    s: &mut S,
    x0: &[f64],
    t: f64,
) -> f64 {
    let fwd = integrate(f, s, 0.0, x0, t, &[], IntegrateOptions::default()).unwrap();
    let flipped = time_reverse::<D>(fwd.final_state());
    let back = integrate(f, s, 0.0, &flipped, t, &[], IntegrateOptions::default()).unwrap();
    let end = time_reverse::<D>(back.final_state());
    end.iter()
        .zip(x0)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

fn pair_round_trip<K: Kernel>() {
    let x0 = pack(&planar_pair::<2>([1.0, 1.0, 0.0]).unwrap());
    let f = FreeSwimmers::<K, 2>::new(2);
    let e = round_trip::<_, _, 2>(
        &f,
        &mut Dop853::with_tolerances(1e-12, 1e-14).unwrap(),
        &x0,
        20.0,
    );
    assert!(e < 1e-8, "{} DOP853 round-trip error {e}", K::NAME);
    let e = round_trip::<_, _, 2>(&f, &mut Rk4::new(2e-3).unwrap(), &x0, 20.0);
    assert!(e < 1e-8, "{} RK4 round-trip error {e}", K::NAME);
}

#[test]
fn planar_pair_returns_under_time_reversal_3d() {
    pair_round_trip::<Kernel3d>();
}

#[test]
fn planar_pair_returns_under_time_reversal_2d() {
    pair_round_trip::<Kernel2d>();
}

#[test]
fn nonplanar_pair_and_group_return_under_time_reversal() {
    let x0 = pack(&nonplanar_pair(1.5, 1.0, 0.0, -15.0, -15.0).unwrap());
    let f = FreeSwimmers::<Kernel3d, 3>::new(2);
    let e = round_trip::<_, _, 3>(
        &f,
        &mut Dop853::with_tolerances(1e-12, 1e-14).unwrap(),
        &x0,
        20.0,
    );
    assert!(e < 1e-8, "non-planar round-trip error {e}");

    let group: Vec<Swimmer<3>> = (0..5)
        .map(|i| {
            let a = i as f64 * 1.3;
            Swimmer::new(
                i,
                Vector3::new(2.5 * a.cos(), 2.5 * a.sin(), 0.4 * i as f64),
                Vector3::new(0.1 * i as f64, 1.0, 0.2),
            )
            .unwrap()
        })
        .collect();
    let x0 = pack(&group);
    let f = FreeSwimmers::<Kernel3d, 3>::new(5);
    let e = round_trip::<_, _, 3>(
        &f,
        &mut Dop853::with_tolerances(1e-12, 1e-14).unwrap(),
        &x0,
        5.0,
    );
    assert!(e < 1e-8, "group round-trip error {e}");
}

#[test]
fn reduced_field_is_reversible_along_trajectories() {
    // φ_t(T q) = T φ_{−t}(q) for the reduced time reversal T(q) = (−Δx, −Δy, Δθ).
    let f = PlanarPair::<Kernel3d>::new();
    let q = [0.8, 1.4, 0.2];
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let back = integrate(&f, &mut s, 0.0, &q, -3.0, &[], IntegrateOptions::default()).unwrap();
    let tq = symmetry::time_reversal(q);
    let fwd = integrate(&f, &mut s, 0.0, &tq, 3.0, &[], IntegrateOptions::default()).unwrap();
    let expect = symmetry::time_reversal([
        back.final_state()[0],
        back.final_state()[1],
        back.final_state()[2],
    ]);
    for k in 0..3 {
        assert!((fwd.final_state()[k] - expect[k]).abs() < 1e-9);
    }
}
