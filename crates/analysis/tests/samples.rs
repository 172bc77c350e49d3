//! `integrate_samples`: the first samples of an integration, its steps unchanged.
//! The reference is the full integration (`integrate` with `Sampling::Every` to the
//! same end time): the samples must agree bit for bit, forwards and backwards.

use cohesion_analysis::problems::{HarmonicOscillator, HopfNormalForm};
use cohesion_analysis::{
    Dop853, IntegrateOptions, Sampling, Termination, integrate, integrate_samples,
};
use cohesion_model::VectorField;

fn check<F: VectorField>(f: &F, x0: &[f64], t_end: f64, dt: f64, count: usize) {
    let full = integrate(
        f,
        &mut Dop853::with_tolerances(1e-10, 1e-12).unwrap(),
        0.0,
        x0,
        t_end,
        &[],
        IntegrateOptions {
            max_steps: 100_000,
            sampling: Sampling::Every(dt),
        },
    )
    .unwrap();
    let part = integrate_samples(
        f,
        &mut Dop853::with_tolerances(1e-10, 1e-12).unwrap(),
        (0.0, x0),
        t_end,
        (dt, count),
        100_000,
    )
    .unwrap();
    let n = part.len();
    assert_eq!(n, (count + 1).min(full.len()), "count {count}");
    assert_eq!(part.t[..], full.t[..n]);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&part.x), bits(&full.x[..n * part.dim]));
    assert_eq!(part.termination, Termination::EndTime);
    assert!(part.stats.evaluations <= full.stats.evaluations);
    if count + 1 < full.len() {
        assert!(part.stats.evaluations < full.stats.evaluations);
    }
}

#[test]
fn the_first_samples_are_those_of_the_whole_integration() {
    let osc = HarmonicOscillator { omega: 1.3 };
    for count in [0, 1, 7, 100, 256, 10_000] {
        check(&osc, &[1.0, 0.2], 20.0, 0.05, count);
        check(&osc, &[1.0, 0.2], -20.0, 0.05, count);
    }
    let hopf = HopfNormalForm {
        mu: 0.3,
        omega: 2.0,
    };
    check(&hopf, &[0.1, 0.0], 30.0, 30.0 / 512.0, 256);
}
