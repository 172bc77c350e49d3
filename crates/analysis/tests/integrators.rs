//! Integrator verification against exact solutions (`cohesion_analysis::problems`).
//!
//! * Convergence orders: the global error of a fixed-step method of order p falls by
//!   2ᵖ when the step is halved (HNW I, §II.3): RK4 → 16, DOP853 → 256.
//! * Tolerance proportionality of adaptive DOP853, dense output accuracy.
//! * Event location: the logistic solution crosses 1/2 at t* = ln((1 − x₀)/x₀);
//!   the harmonic oscillator's x = cos t vanishes at π/2.
//! * Variational equations: the harmonic oscillator's fundamental matrix is known in
//!   closed form; the Hopf normal form's monodromy matrix has the multipliers 1 and
//!   exp(−4πμ/ω).
//! * Backward integration returns to the start.

use cohesion_analysis::problems::{BlowUp, HarmonicOscillator, HopfNormalForm, Logistic};
use cohesion_analysis::{
    Dop853, Dop853Options, IntegrateOptions, Rk4, Sampling, Stepper, Termination, Variational,
    integrate,
};
use cohesion_model::{Direction, EventFunction};

fn final_error<S: Stepper>(stepper: &mut S, t_end: f64) -> f64 {
    let f = HarmonicOscillator { omega: 1.3 };
    let x0 = [1.0, 0.4];
    let tr = integrate(
        &f,
        stepper,
        0.0,
        &x0,
        t_end,
        &[],
        IntegrateOptions::default(),
    )
    .unwrap();
    let ex = f.exact(&x0, t_end);
    let x = tr.final_state();
    ((x[0] - ex[0]).powi(2) + (x[1] - ex[1]).powi(2)).sqrt()
}

#[test]
fn rk4_is_fourth_order() {
    let e1 = final_error(&mut Rk4::new(0.1).unwrap(), 10.0);
    let e2 = final_error(&mut Rk4::new(0.05).unwrap(), 10.0);
    let ratio = e1 / e2;
    assert!(
        (ratio - 16.0).abs() < 0.5,
        "error ratio {ratio}, expected 2^4 = 16"
    );
}

/// t_end = N·dt takes exactly N steps of RK4 and ends at t_end: with the step
/// limit N the run succeeds (an accumulated t drifted by rounding and needed
/// N + 1), with N − 1 it stops short; backwards the same.
#[test]
fn rk4_reaches_t_end_in_t_end_over_dt_steps() {
    let f = HarmonicOscillator { omega: 1.3 };
    let run = |t_end: f64, max_steps| {
        let opts = IntegrateOptions {
            max_steps,
            sampling: Sampling::Ends,
        };
        integrate(
            &f,
            &mut Rk4::new(0.01).unwrap(),
            0.0,
            &[1.0, 0.4],
            t_end,
            &[],
            opts,
        )
    };
    for t_end in [1000.0, -1000.0] {
        let tr = run(t_end, 100_000).unwrap();
        assert_eq!(tr.stats.accepted, 100_000);
        assert_eq!(tr.t_final(), t_end);
        assert!(run(t_end, 99_999).is_err());
    }
}

#[test]
fn dop853_is_eighth_order() {
    let run = |h: f64| {
        final_error(
            &mut Dop853::new(Dop853Options {
                fixed_step: Some(h),
                ..Default::default()
            })
            .unwrap(),
            10.0,
        )
    };
    let (e1, e2) = (run(0.4), run(0.2));
    let order = (e1 / e2).log2();
    assert!(
        (order - 8.0).abs() < 0.3,
        "observed order {order}, expected 8"
    );
}

#[test]
fn dop853_meets_its_tolerance_and_error_scales_with_it() {
    let e_loose = final_error(&mut Dop853::with_tolerances(1e-7, 1e-9).unwrap(), 20.0);
    let e_tight = final_error(&mut Dop853::with_tolerances(1e-11, 1e-13).unwrap(), 20.0);
    assert!(e_loose < 1e-5, "{e_loose}");
    assert!(e_tight < 1e-9, "{e_tight}");
    assert!(e_tight < e_loose / 100.0);
}

#[test]
fn dop853_dense_output_is_accurate_between_steps() {
    let f = HarmonicOscillator { omega: 1.0 };
    let x0 = [1.0, 0.0];
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let opts = IntegrateOptions {
        sampling: Sampling::Every(0.0137),
        ..Default::default()
    };
    let tr = integrate(&f, &mut s, 0.0, &x0, 10.0, &[], opts).unwrap();
    // Far more samples than steps: most come from the interpolant.
    assert!(tr.len() > 5 * tr.stats.accepted);
    let worst = (0..tr.len())
        .map(|k| {
            let ex = f.exact(&x0, tr.t[k]);
            (tr.state(k)[0] - ex[0])
                .abs()
                .max((tr.state(k)[1] - ex[1]).abs())
        })
        .fold(0.0, f64::max);
    assert!(worst < 1e-10, "dense output error {worst}");
}

struct Level(f64);
impl EventFunction for Level {
    fn name(&self) -> &str {
        "level"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        x[0] - self.0
    }
    fn direction(&self) -> Direction {
        Direction::Increasing
    }
}

#[test]
fn events_are_located_to_1e_10() {
    let t_star = Logistic::half_time(0.01);
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let t = s.event_time(t_star);
    assert!(
        (t - t_star).abs() < 1e-10,
        "{} located {t}, exact {t_star}",
        s.label()
    );
}

/// Runs the logistic level-crossing problem with any stepper.
trait StepperDyn {
    fn event_time(&mut self, t_star: f64) -> f64;
    fn label(&self) -> &'static str;
}
impl<S: Stepper> StepperDyn for S {
    fn event_time(&mut self, t_star: f64) -> f64 {
        let tr = integrate(
            &Logistic,
            self,
            0.0,
            &[0.01],
            2.0 * t_star,
            &[&Level(0.5)],
            IntegrateOptions::default(),
        )
        .unwrap();
        assert_eq!(tr.termination, Termination::Event(0));
        assert_eq!(tr.events.len(), 1);
        assert!((tr.final_state()[0] - 0.5).abs() < 1e-12);
        tr.events[0].t
    }
    fn label(&self) -> &'static str {
        self.name()
    }
}

struct Position;
impl EventFunction for Position {
    fn name(&self) -> &str {
        "x=0"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        x[0]
    }
    fn terminal(&self) -> bool {
        false
    }
}

#[test]
fn non_terminal_events_are_all_recorded() {
    // x = cos t vanishes at π/2 + kπ.
    let f = HarmonicOscillator { omega: 1.0 };
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let tr = integrate(
        &f,
        &mut s,
        0.0,
        &[1.0, 0.0],
        10.0,
        &[&Position],
        IntegrateOptions::default(),
    )
    .unwrap();
    assert_eq!(tr.termination, Termination::EndTime);
    assert_eq!(tr.events.len(), 3);
    for (k, e) in tr.events.iter().enumerate() {
        let exact = std::f64::consts::FRAC_PI_2 + k as f64 * std::f64::consts::PI;
        assert!((e.t - exact).abs() < 1e-10, "{} vs {exact}", e.t);
    }
    assert_eq!(tr.t_final(), 10.0);
}

/// x = 0, terminal at its second crossing.
struct SecondZero;
impl EventFunction for SecondZero {
    fn name(&self) -> &str {
        "second x=0"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        x[0]
    }
    fn terminal_occurrence(&self) -> usize {
        2
    }
}

#[test]
fn a_terminal_event_can_stop_at_its_second_crossing() {
    // x = cos t: zeros at π/2 (recorded) and 3π/2 (the stop), with x' = −sin t = 1 there.
    let f = HarmonicOscillator { omega: 1.0 };
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let tr = integrate(
        &f,
        &mut s,
        0.0,
        &[1.0, 0.0],
        10.0,
        &[&Position, &SecondZero],
        IntegrateOptions::default(),
    )
    .unwrap();
    assert_eq!(tr.termination, Termination::Event(1));
    let pi = std::f64::consts::PI;
    let stops: Vec<(usize, bool)> = tr.events.iter().map(|e| (e.index, e.terminal)).collect();
    assert_eq!(stops, [(0, false), (1, false), (0, false), (1, true)]);
    for (e, exact) in tr
        .events
        .iter()
        .zip([0.5 * pi, 0.5 * pi, 1.5 * pi, 1.5 * pi])
    {
        assert!((e.t - exact).abs() < 1e-10, "{} vs {exact}", e.t);
    }
    assert!((tr.t_final() - 1.5 * pi).abs() < 1e-10);
    assert!((tr.final_state()[1] - 1.0).abs() < 1e-10);
}

#[test]
fn rk4_hermite_output_locates_events_to_its_order() {
    // Cubic Hermite output is third order: with dt = 1e-3 the crossing is good to ~1e-10.
    let t_star = Logistic::half_time(0.01);
    let t = Rk4::new(1e-3).unwrap().event_time(t_star);
    assert!((t - t_star).abs() < 1e-9, "{t} vs {t_star}");
}

#[test]
fn backward_integration_returns_to_start() {
    let f = HopfNormalForm {
        mu: 0.5,
        omega: 2.0,
    };
    let x0 = [0.3, -0.2];
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let fwd = integrate(&f, &mut s, 0.0, &x0, 3.0, &[], IntegrateOptions::default()).unwrap();
    let ex = f.exact(&x0, 3.0);
    assert!((fwd.final_state()[0] - ex[0]).abs() < 1e-10);
    let back = integrate(
        &f,
        &mut s,
        3.0,
        fwd.final_state(),
        0.0,
        &[],
        IntegrateOptions::default(),
    )
    .unwrap();
    assert_eq!(back.t_final(), 0.0);
    for k in 0..2 {
        assert!((back.final_state()[k] - x0[k]).abs() < 1e-10);
    }
}

#[test]
fn variational_equations_give_the_exact_fundamental_matrix() {
    let f = HarmonicOscillator { omega: 0.7 };
    let v = Variational::new(f);
    let y0 = v.initial_state(&[1.0, 0.0]);
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let tr = integrate(&v, &mut s, 0.0, &y0, 5.0, &[], IntegrateOptions::default()).unwrap();
    let (_, phi) = v.split(tr.final_state());
    let exact = f.exact_fundamental(5.0);
    for (a, b) in phi.iter().zip(exact.iter()) {
        assert!((a - b).abs() < 1e-10, "{a} vs {b}");
    }
}

#[test]
fn hopf_monodromy_has_the_known_multipliers() {
    let f = HopfNormalForm {
        mu: 0.25,
        omega: 1.5,
    };
    let v = Variational::new(f);
    let y0 = v.initial_state(&[f.mu.sqrt(), 0.0]);
    let mut s = Dop853::with_tolerances(1e-12, 1e-14).unwrap();
    let tr = integrate(
        &v,
        &mut s,
        0.0,
        &y0,
        f.period(),
        &[],
        IntegrateOptions::default(),
    )
    .unwrap();
    let (x, m) = v.split(tr.final_state());
    assert!((x[0] - f.mu.sqrt()).abs() < 1e-10 && x[1].abs() < 1e-10);
    // 2×2: multipliers from trace and determinant.
    let (tr_m, det) = (
        m[(0, 0)] + m[(1, 1)],
        m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)],
    );
    let disc = (tr_m * tr_m / 4.0 - det).sqrt();
    let (l1, l2) = (tr_m / 2.0 + disc, tr_m / 2.0 - disc);
    assert!((l1 - 1.0).abs() < 1e-9, "trivial multiplier {l1}");
    assert!(
        (l2 - f.multiplier()).abs() < 1e-9,
        "{l2} vs {}",
        f.multiplier()
    );
}

#[test]
fn finite_time_blowup_is_an_error_not_a_crawl() {
    // x' = x², x(0) = 1 blows up at t = 1; up to t = 0.9 the exact solution holds.
    let mut s = Dop853::default_for_tests();
    let before = integrate(
        &BlowUp,
        &mut s,
        0.0,
        &[1.0],
        0.9,
        &[],
        IntegrateOptions::default(),
    )
    .unwrap();
    let x = before.final_state()[0];
    assert!((x / BlowUp::exact(1.0, 0.9) - 1.0).abs() < 1e-9, "{x}");
    let r = integrate(
        &BlowUp,
        &mut s,
        0.0,
        &[1.0],
        2.0,
        &[],
        IntegrateOptions::default(),
    );
    assert!(r.is_err(), "{r:?}");
}

trait DefaultForTests {
    fn default_for_tests() -> Self;
}
impl DefaultForTests for Dop853 {
    fn default_for_tests() -> Self {
        Dop853::new(Dop853Options::default()).unwrap()
    }
}

#[test]
fn bad_options_are_errors() {
    assert!(Rk4::new(-0.1).is_err());
    assert!(Rk4::new(f64::NAN).is_err());
    assert!(Dop853::with_tolerances(0.0, 1e-12).is_err());
    let mut s = Dop853::default_for_tests();
    let f = HarmonicOscillator { omega: 1.0 };
    assert!(
        integrate(
            &f,
            &mut s,
            0.0,
            &[f64::NAN, 0.0],
            1.0,
            &[],
            IntegrateOptions::default()
        )
        .is_err()
    );
    assert!(
        integrate(
            &f,
            &mut s,
            0.0,
            &[1.0, 0.0],
            f64::INFINITY,
            &[],
            IntegrateOptions::default()
        )
        .is_err()
    );
    assert!(
        integrate(
            &f,
            &mut s,
            0.0,
            &[1.0],
            1.0,
            &[],
            IntegrateOptions::default()
        )
        .is_err()
    );
}
