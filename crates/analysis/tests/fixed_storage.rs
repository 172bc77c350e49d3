//! DOP853 with its state in arrays (`Dop853::<[f64; N]>::fixed`) is the run-time
//! sized `Dop853::new` bit for bit: the reference is the `Vec` integrator on the
//! same problem, and every sample, event time, event state and work counter must
//! have the same bits, forwards and backwards, with events, dense sampling, a step
//! bound and a fixed step, and after a restart on another field.

use cohesion_analysis::problems::{
    BlowUp, HarmonicOscillator, HopfNormalForm, Logistic, TwoOscillators,
};
use cohesion_analysis::{
    AnalysisError, Dop853, Dop853Options, IntegrateOptions, Sampling, Stepper, Trajectory,
    integrate,
};
use cohesion_model::{Direction, EventFunction, VectorField};

/// x₀ = `level`, in either direction; terminal at its `stop`-th crossing.
struct Level {
    level: f64,
    stop: usize,
}

impl EventFunction for Level {
    fn name(&self) -> &str {
        "level"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        x[0] - self.level
    }
    fn direction(&self) -> Direction {
        Direction::Either
    }
    fn terminal(&self) -> bool {
        self.stop > 0
    }
    fn terminal_occurrence(&self) -> usize {
        self.stop.max(1)
    }
}

/// Every number of a trajectory, as bits (so that −0 ≠ 0 and NaN = NaN).
fn bits(tr: &Trajectory) -> Vec<u64> {
    let mut b: Vec<u64> = tr.t.iter().chain(&tr.x).map(|v| v.to_bits()).collect();
    for e in &tr.events {
        b.push(e.t.to_bits());
        b.push(e.index as u64);
        b.push(u64::from(e.terminal));
        b.extend(e.state.iter().map(|v| v.to_bits()));
    }
    b.extend([tr.stats.evaluations, tr.stats.accepted, tr.stats.rejected].map(|v| v as u64));
    b
}

fn run<F: VectorField, S: Stepper>(
    f: &F,
    s: &mut S,
    x0: &[f64],
    t_end: f64,
    sampling: Sampling,
) -> Trajectory {
    let events = [
        Level {
            level: 0.1,
            stop: 0,
        },
        Level {
            level: -0.2,
            stop: 3,
        },
    ];
    let events: [&dyn EventFunction; 2] = [&events[0], &events[1]];
    let opts = IntegrateOptions {
        max_steps: 100_000,
        sampling,
    };
    integrate(f, s, 0.0, x0, t_end, &events, opts).unwrap()
}

/// The option sets compared: tolerances, a step bound, a fixed step.
fn options() -> [Dop853Options; 4] {
    let d = Dop853Options::default();
    [
        d,
        Dop853Options {
            rtol: 1e-6,
            atol: 1e-8,
            ..d
        },
        Dop853Options { h_max: 0.05, ..d },
        Dop853Options {
            fixed_step: Some(0.01),
            ..d
        },
    ]
}

fn same_bits<const N: usize, F: VectorField>(f: &F, x0: [f64; N]) -> usize {
    let mut compared = 0;
    for opts in options() {
        for t_end in [9.0, -6.0] {
            for sampling in [Sampling::Steps, Sampling::Every(0.173), Sampling::Ends] {
                let mut dynamic = Dop853::new(opts).unwrap();
                let mut fixed = Dop853::<[f64; N]>::fixed(opts).unwrap();
                let want = run(f, &mut dynamic, &x0, t_end, sampling);
                let got = run(f, &mut fixed, &x0, t_end, sampling);
                assert_eq!(
                    bits(&got),
                    bits(&want),
                    "{opts:?}, t_end {t_end}, {sampling:?}"
                );
                compared += want.len() + want.events.len();
            }
        }
    }
    compared
}

#[test]
fn the_array_integrator_is_the_vec_integrator_bit_for_bit() {
    let mut compared = same_bits(&HarmonicOscillator { omega: 1.3 }, [1.0, 0.2]);
    compared += same_bits(
        &HopfNormalForm {
            mu: 0.3,
            omega: 2.0,
        },
        [0.05, 0.0],
    );
    compared += same_bits(&Logistic, [0.3]);
    compared += same_bits(
        &TwoOscillators {
            mu: 0.4,
            omega1: 1.0,
            omega2: 1.7,
        },
        [0.3, 0.0, 0.0, 0.5],
    );
    // Not vacuous: thousands of samples and events were compared.
    assert!(compared > 5000, "{compared}");
}

/// Through the singularity of x' = x² at t = 1 both fail alike: the same error (a step-size underflow at
/// the same t and h, after the same rejected steps with non-finite stages), and the
/// same fixed-step overflow.
#[test]
fn both_integrators_fail_alike_at_a_singularity() {
    for opts in [
        Dop853Options::default(),
        Dop853Options {
            h_init: Some(0.5),
            ..Dop853Options::default()
        },
    ] {
        let run = |s: &mut dyn FnMut() -> Result<Trajectory, AnalysisError>| format!("{:?}", s());
        let iopts = IntegrateOptions::default();
        let want = run(&mut || {
            integrate(
                &BlowUp,
                &mut Dop853::new(opts)?,
                0.0,
                &[1.0],
                2.0,
                &[],
                iopts,
            )
        });
        let got = run(&mut || {
            integrate(
                &BlowUp,
                &mut Dop853::<[f64; 1]>::fixed(opts)?,
                0.0,
                &[1.0],
                2.0,
                &[],
                iopts,
            )
        });
        assert!(want.contains("StepSizeUnderflow"), "{want}");
        assert_eq!(got, want);
    }
}

#[test]
fn a_restarted_array_integrator_is_a_fresh_one() {
    let osc = HarmonicOscillator { omega: 1.3 };
    let hopf = HopfNormalForm {
        mu: 0.3,
        omega: 2.0,
    };
    let opts = Dop853Options::default();
    let mut reused = Dop853::<[f64; 2]>::fixed(opts).unwrap();
    for (k, t_end) in [7.0, 3.0, -4.0].into_iter().enumerate() {
        let x0 = [1.0 + 0.1 * k as f64, 0.2];
        let fresh = run(
            &osc,
            &mut Dop853::new(opts).unwrap(),
            &x0,
            t_end,
            Sampling::Steps,
        );
        let again = run(&osc, &mut reused, &x0, t_end, Sampling::Steps);
        assert_eq!(bits(&again), bits(&fresh), "integration {k}");
        run(&hopf, &mut reused, &[0.1, 0.0], 5.0, Sampling::Steps);
    }
}

#[test]
fn an_array_integrator_refuses_a_field_of_another_dimension() {
    let mut s = Dop853::<[f64; 3]>::fixed(Dop853Options::default()).unwrap();
    let osc = HarmonicOscillator { omega: 1.0 };
    let err = integrate(
        &osc,
        &mut s,
        0.0,
        &[1.0, 0.0],
        1.0,
        &[],
        IntegrateOptions::default(),
    )
    .unwrap_err();
    assert!(
        matches!(
            err,
            AnalysisError::DimensionMismatch {
                got: 2,
                expected: 3
            }
        ),
        "{err:?}"
    );
    // And its options are checked as the Vec integrator's are.
    let bad = Dop853Options {
        rtol: -1.0,
        ..Dop853Options::default()
    };
    assert!(Dop853::<[f64; 3]>::fixed(bad).is_err());
}
