//! Milling rings: the Newton solution is checked by integrating the full N-swimmer
//! field (DOP853) — after a quarter period the ring is the initial one turned by
//! Ω T/4, after a period it is back — and the growth rate of the fastest eigenmode is
//! checked against the growth of a small perturbation in a direct simulation.

mod common;

use cohesion_model::{FreeSwimmers, Kernel3d};
use cohesion_studies::school::milling::{ring_state, solve, stability_of};

fn run(x0: &[f64], n: usize, t: f64) -> Vec<f64> {
    common::flow(&FreeSwimmers::<Kernel3d, 2>::new(n), x0, t)
}

fn rotate(x: &[f64], a: f64) -> Vec<f64> {
    let (s, c) = a.sin_cos();
    x.chunks(2)
        .flat_map(|v| [c * v[0] - s * v[1], s * v[0] + c * v[1]])
        .collect()
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[test]
fn milling_ring_turns_rigidly() {
    for n in [3, 6, 10] {
        let m = solve::<Kernel3d>(n).unwrap();
        let x0 = ring_state(n, m.radius, m.tilt);
        for frac in [0.25, 1.0] {
            let t = frac * m.period;
            let x = run(&x0, n, t);
            let d = dist(&x, &rotate(&x0, m.omega * t));
            assert!(d < 1e-7, "N = {n}, t = {t}: {d}");
        }
    }
}

#[test]
fn fastest_growth_matches_a_perturbed_simulation() {
    let n = 6;
    let mut m = solve::<Kernel3d>(n).unwrap();
    stability_of::<Kernel3d>(&mut m).unwrap();
    let lam = m
        .growth_asymmetric
        .unwrap()
        .max(m.growth_symmetric.unwrap_or(f64::MIN));
    assert!(lam > 0.1, "milling is unstable: {m:?}");
    let x0 = ring_state(n, m.radius, m.tilt);
    let mut y0 = x0.clone();
    for (k, v) in y0.iter_mut().enumerate() {
        *v += 1e-9 * ((k * 7919 % 13) as f64 - 6.0);
    }
    let (t1, t2) = (4.0 / lam, 8.0 / lam);
    let d1 = dist(&run(&y0, n, t1), &rotate(&x0, m.omega * t1));
    let d2 = dist(&run(&y0, n, t2), &rotate(&x0, m.omega * t2));
    let est = (d2 / d1).ln() / (t2 - t1);
    assert!(
        (est - lam).abs() < 0.05 * lam,
        "growth {est} vs eigenvalue {lam}"
    );
}
