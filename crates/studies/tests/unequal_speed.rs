//! The in-line speeds of unequal swimmers (`cohesion_studies::pair::speed::speed_pair`)
//! against the one-dimensional balance derived by hand.
//!
//! On the common axis a swimmer of centre c, length ℓ and speed U is a source at
//! c + ℓ/2 and a sink at c − ℓ/2 of strength s = U ℓ^(p−1) (U = σ/(4πℓ²) in 3D,
//! σ/(2πℓ) in 2D; kernel r/|r|^p), so it induces the axial velocity
//! w(x) = s sgn(x − a)/|x − a|^(p−1) − s sgn(x − b)/|x − b|^(p−1) at x, and swimmer i
//! moves at Uᵢ plus the mean of w_j over its own source and sink.

use cohesion_model::{ModelKind, PairParameters};
use cohesion_studies::pair::speed::{SpeedOptions, speed, speed_pair};

/// The axial velocity at x of a swimmer (centre c, length l, speed u), kernel power p.
fn w(p: i32, c: f64, l: f64, u: f64, x: f64) -> f64 {
    let s = u * l.powi(p - 1);
    let one = |a: f64| (x - a).signum() / (x - a).abs().powi(p - 1);
    s * (one(c + 0.5 * l) - one(c - 0.5 * l))
}

/// Swimmer 1's and 2's speeds, swimmer 2 ahead at d.
fn by_hand(p: i32, u: f64, l: f64, d: f64) -> (f64, f64) {
    let v1 = 1.0 + 0.5 * (w(p, d, l, u, 0.5) + w(p, d, l, u, -0.5));
    let v2 = u + 0.5 * (w(p, 0.0, 1.0, 1.0, d + 0.5 * l) + w(p, 0.0, 1.0, 1.0, d - 0.5 * l));
    (v1, v2)
}

#[test]
fn the_speeds_follow_the_one_dimensional_balance() {
    let o = SpeedOptions {
        min_separation: 1.6,
        max_separation: 30.0,
        points: 12,
    };
    for (model, p) in [(ModelKind::ThreeD, 3), (ModelKind::TwoD, 2)] {
        for (u, l) in [(1.2, 1.0), (1.0, 0.8), (0.7, 1.5), (2.0, 0.5)] {
            let q = PairParameters::new(u, l).unwrap();
            let c = speed_pair(model, q, &o).unwrap();
            assert_eq!(c.pair, Some(q));
            for s in &c.samples {
                let (v1, v2) = by_hand(p, u, l, s.dy);
                let v2_model = s.speed_2.unwrap();
                assert!(
                    (s.speed - v1).abs() < 1e-12 * v1,
                    "{model} {u} {l} {}: {} vs {v1}",
                    s.dy,
                    s.speed
                );
                assert!(
                    (v2_model - v2).abs() < 1e-12 * v2,
                    "{model} {u} {l} {}: {v2_model} vs {v2}",
                    s.dy
                );
            }
            // The far asymptote of swimmer 1's excess speed holds to O(1/d^(p+2)).
            let last = c.samples.last().unwrap();
            let rel = ((last.speed - 1.0) / last.far - 1.0).abs();
            assert!(rel < 5.0 / last.dy.powi(2), "{model}: {rel}");
        }
    }
}

#[test]
fn equal_lengths_keep_formation_only_where_a_equals_two() {
    // (u − 1)(1 − A(d)/2) changes sign at A = 2: 2D d = √2, 3D (d² − 1)² = 2d.
    let o = SpeedOptions {
        min_separation: 1.2,
        max_separation: 3.0,
        points: 400,
    };
    for (model, d_star) in [
        (ModelKind::TwoD, 2f64.sqrt()),
        (ModelKind::ThreeD, 1.683771565),
    ] {
        let c = speed_pair(model, PairParameters::new(1.1, 1.0).unwrap(), &o).unwrap();
        let rates: Vec<(f64, f64)> = c
            .samples
            .iter()
            .map(|s| (s.dy, s.speed_2.unwrap() - s.speed))
            .collect();
        let k = rates
            .windows(2)
            .position(|w| w[0].1 < 0.0 && w[1].1 > 0.0)
            .unwrap();
        assert!(
            rates[k].0 <= d_star && d_star <= rates[k + 1].0,
            "{model}: {:?}",
            &rates[k..k + 2]
        );
        assert_eq!(
            rates
                .windows(2)
                .filter(|w| (w[0].1 < 0.0) != (w[1].1 < 0.0))
                .count(),
            1
        );
    }
}

#[test]
fn identical_ratios_are_the_identical_curve_and_contact_is_refused() {
    let o = SpeedOptions::default();
    let a = speed(ModelKind::ThreeD, &o).unwrap();
    let b = speed_pair(ModelKind::ThreeD, PairParameters::IDENTICAL, &o).unwrap();
    assert_eq!(a, b);
    assert!(a.pair.is_none() && a.samples.iter().all(|s| s.speed_2.is_none()));
    let long = PairParameters::new(1.0, 3.0).unwrap();
    let e = speed_pair(ModelKind::ThreeD, long, &o)
        .unwrap_err()
        .to_string();
    assert!(e.contains("min_separation") && e.contains("1.001"), "{e}");
}
