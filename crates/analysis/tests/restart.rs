//! A DOP853 stepper started again (on the buffers of its last integration) is a
//! fresh integrator: the reference is a new stepper for each integration, and the
//! trajectories must agree (values, samples, work counters), also after an
//! integration of another field in between.

use cohesion_analysis::problems::{HarmonicOscillator, HopfNormalForm};
use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, Trajectory, integrate};
use cohesion_model::VectorField;

fn run<F: VectorField>(f: &F, s: &mut Dop853, x0: &[f64], t_end: f64) -> Trajectory {
    let opts = IntegrateOptions {
        max_steps: 100_000,
        sampling: Sampling::Every(0.037),
    };
    integrate(f, s, 0.0, x0, t_end, &[], opts).unwrap()
}

#[test]
fn a_restarted_stepper_is_a_fresh_one() {
    let osc = HarmonicOscillator { omega: 1.3 };
    let hopf = HopfNormalForm {
        mu: 0.3,
        omega: 2.0,
    };
    let mut reused = Dop853::with_tolerances(1e-10, 1e-12).unwrap();
    for (k, t_end) in [7.0, 3.0, 11.0, -4.0].into_iter().enumerate() {
        let x0 = [1.0 + 0.1 * k as f64, 0.2];
        let fresh = run(
            &osc,
            &mut Dop853::with_tolerances(1e-10, 1e-12).unwrap(),
            &x0,
            t_end,
        );
        let again = run(&osc, &mut reused, &x0, t_end);
        assert_eq!(again, fresh, "integration {k}");
        // Another field in between (same dimension, other stages).
        run(&hopf, &mut reused, &[0.1, 0.0], 5.0);
    }
}
