//! Heteroclinic connection of the pendulum θ'' = −sin θ between the saddles (−π, 0)
//! and (π, 0), known in closed form: θ(t) = 4 arctan(eᵗ) − π, p(t) = 2 sech t, energy
//! p²/2 − cos θ = 1 along it.

use cohesion_analysis::problems::Pendulum;
use cohesion_analysis::{
    ConnectionProblem, IntegrateOptions, NewtonOptions, Sampling, integrate, newton,
    real_eigenpairs,
};
use cohesion_model::Jacobian;
use nalgebra::DMatrix;

#[test]
fn pendulum_separatrix_by_projection_boundary_conditions() {
    let pi = std::f64::consts::PI;
    let mut j = [0.0; 4];
    Pendulum.jacobian(0.0, &[-pi, 0.0], &mut j);
    let pairs = real_eigenpairs(&DMatrix::from_column_slice(2, 2, &j)).unwrap();
    assert!((pairs[0].0 - 1.0).abs() < 1e-12 && (pairs[1].0 + 1.0).abs() < 1e-12);
    let mut vu = pairs[0].1.clone();
    if vu[1] < 0.0 {
        vu = -vu;
    }
    let eps = 1e-6;
    let x0 = vec![-pi + eps * vu[0], eps * vu[1]];
    // Target (π, 0): its unstable left eigenvector (eigenvector of Jᵀ for +1) is (1, 1)/√2.
    let target = |_: &[f64]| {
        Ok((
            vec![pi, 0.0],
            DMatrix::from_row_slice(1, 2, &[1.0 / 2f64.sqrt(), 1.0 / 2f64.sqrt()]),
        ))
    };
    let prob = ConnectionProblem::new(Pendulum, x0.clone(), 0, &target, 1e-12);
    // The flight time from distance ε to distance ~ε at the other end: about 2 ln(4/ε)… guess 25.
    let r = newton(
        &prob,
        &[25.0],
        NewtonOptions {
            residual_tol: 1e-12,
            ..Default::default()
        },
    )
    .unwrap();
    let t = r.x[0];
    let mut s = cohesion_analysis::Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let tr = integrate(
        &Pendulum,
        &mut s,
        0.0,
        &x0,
        t,
        &[],
        IntegrateOptions {
            sampling: Sampling::Every(0.05),
            ..Default::default()
        },
    )
    .unwrap();
    let pmax = (0..tr.len()).map(|k| tr.state(k)[1]).fold(0.0, f64::max);
    // Sampled every 0.05: 2 sech(δt) ≥ 2 − δt² ≥ 2 − 6.3e-4.
    assert!((pmax - 2.0).abs() < 7e-4, "max p {pmax}, exact 2");
    for k in 0..tr.len() {
        assert!((Pendulum::energy(tr.state(k)) - 1.0).abs() < 1e-6);
    }
    // The truncation point is where the orbit crosses the target's stable line
    // θ − π + p = 0 (the projection condition), close to the target.
    let end = tr.final_state();
    assert!(
        ((end[0] - pi).powi(2) + end[1] * end[1]).sqrt() < 1e-2,
        "{end:?}"
    );
    assert!((end[0] - pi + end[1]).abs() < 1e-8, "{end:?}");
    // The closed form: at the crossing p = 2 sech t and θ = 4 arctan(eᵗ) − π; since
    // π − θ = p there, 4 arctan(e^{−t}) = 2 sech t, consistent to O(e^{−3t}).
    assert!(end[1] > 0.0);
}
