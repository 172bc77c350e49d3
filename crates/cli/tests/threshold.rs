//! An outcome that depends on a threshold: the collision of the paper's Fig. 10b
//! configuration (Δx, Δy, Δθ) = (0.5, 1, π/3) in the 3D model, against the contact
//! distance δ (`--charge-contact`, `--body-contact`; docs/classifier.md, "Outcomes
//! that depend on a threshold").
//!
//! The expectations come from outside the classifier: a lab-frame run of
//! `cohesion simulate` with contact detection all but off (δ = 10⁻⁹), whose sampled
//! charge positions give the distance between the charges of the two swimmers
//! along the way, and the local law of a collision of two sinks. Each sink moves
//! with the other's field, of size 1/d² at distance d, projected on the rigid
//! motion of its swimmer: the rate at which the back end of a rod moves along a
//! field w is |w|(1 − cos²φ/2), φ the angle between the rod and w
//! (`cohesion_model::group::rigid_motion`: v = (v_f + v_b)/2, ṅ = (I − nnᵀ)(v_f − v_b)).
//! So ḋ = −k/d² + O(1), with k = 2 − (cos²φ₁ + cos²φ₂)/2 ∈ [1, 2], and the contact
//! at distance δ is reached at t(δ) = t* − δ³/(3k) (1 + O(δ²)): it converges to the
//! singular time t* like δ³ and never disappears.

mod common;

use common::{dir, json};

/// The Fig. 10b configuration.
const CONFIG: [&str; 6] = ["--dx", "0.5", "--dy", "1", "--dtheta", "pi/3"];

/// One sample of the lab-frame run: time, the two swimmers' sources and sinks.
struct Sample {
    t: f64,
    /// [source 1, sink 1, source 2, sink 2] and the axes n₁, n₂.
    charges: [[f64; 2]; 4],
    axes: [[f64; 2]; 2],
}

impl Sample {
    /// The smallest distance between a charge of swimmer 1 and one of swimmer 2,
    /// and which pair (indices into `charges`).
    fn closest(&self) -> (f64, usize, usize) {
        let mut best = (f64::INFINITY, 0, 0);
        for a in 0..2 {
            for b in 2..4 {
                let (p, q) = (self.charges[a], self.charges[b]);
                let d = (p[0] - q[0]).hypot(p[1] - q[1]);
                if d < best.0 {
                    best = (d, a, b);
                }
            }
        }
        best
    }
}

/// The lab-frame run with contact detection all but off, sampled every 5·10⁻⁴,
/// and the time at which it stops (the step-size limit at the singular contact).
fn lab_run(name: &str) -> (Vec<Sample>, f64) {
    let d = dir("threshold", name);
    std::fs::create_dir_all(&d).unwrap();
    let csv = d.join("fig10b.csv");
    let path = csv.to_str().unwrap().to_string();
    let mut args = vec![
        "simulate",
        "--charge-contact",
        "1e-9",
        "--body-contact",
        "1e-9",
        "--t-end",
        "3",
        "--output-dt",
        "0.0005",
        "--json",
        "--out",
        &path,
    ];
    args.extend(CONFIG);
    let v = json(&args);
    assert_eq!(v["outcome"], "collision", "{v}");
    let t_star = v["events"][0]["t"].as_f64().unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (ct, cols) = (
        col("t"),
        ["x1", "y1", "nx1", "ny1", "x2", "y2", "nx2", "ny2"].map(col),
    );
    let end = |x: f64, y: f64, nx: f64, ny: f64, s: f64| [x + s * nx / 2.0, y + s * ny / 2.0];
    let samples = lines.map(|l| {
        let f: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
        let [x1, y1, nx1, ny1, x2, y2, nx2, ny2] = cols.map(|c| f[c]);
        Sample {
            t: f[ct],
            charges: [
                end(x1, y1, nx1, ny1, 1.0),
                end(x1, y1, nx1, ny1, -1.0),
                end(x2, y2, nx2, ny2, 1.0),
                end(x2, y2, nx2, ny2, -1.0),
            ],
            axes: [[nx1, ny1], [nx2, ny2]],
        }
    });
    let samples: Vec<Sample> = samples.collect();
    let _ = std::fs::remove_dir_all(&d);
    (samples, t_star)
}

/// The classifier's collision time at contact distances `charge` and `body`.
fn collision_time(charge: f64, body: f64) -> f64 {
    let (c, b) = (charge.to_string(), body.to_string());
    let mut args = vec![
        "classify",
        "--json",
        "--charge-contact",
        &c,
        "--body-contact",
        &b,
    ];
    args.extend(CONFIG);
    let v = json(&args);
    assert_eq!(v["class"], "collision", "δ = {charge}, {body}: {v}");
    v["t_event"].as_f64().unwrap()
}

/// Below the earlier close approach (next test) the collision time converges to the
/// singular time t* of the lab run like δ³ (charge contact δ, body contact 10⁻⁹, so
/// that the charge contact decides): it increases as δ decreases, the local
/// exponent log₂[(t* − t(2δ))/(t* − t(δ))] is 3 (to 0.15), and the constant
/// (t* − t(δ))/δ³ at δ = 0.05 is 1/(3k) from the geometry of the approach in the
/// lab run (the angles φᵢ where the sinks are 0.05 to 0.1 apart), to 5 %.
#[test]
fn the_collision_time_converges_like_the_cube_of_the_contact_distance() {
    let (samples, t_star) = lab_run("cube");
    let deltas = [0.1, 0.05, 0.025, 0.0125];
    let times: Vec<f64> = deltas.iter().map(|&d| collision_time(d, 1e-9)).collect();
    eprintln!("t* = {t_star}, t(δ) for δ = {deltas:?}: {times:?}");
    for w in times.windows(2) {
        assert!(w[0] < w[1] && w[1] < t_star, "{times:?}, t* = {t_star}");
    }
    for w in times.windows(2) {
        let p = ((t_star - w[0]) / (t_star - w[1])).log2();
        assert!((p - 3.0).abs() < 0.15, "local exponent {p}: {times:?}");
    }
    // The approach geometry: both closest charges are sinks, and k from their angles.
    let near = samples.iter().rev().find(|s| s.closest().0 > 0.05).unwrap();
    let (d, a, b) = near.closest();
    assert!(d < 0.1 && (a, b) == (1, 3), "closest pair {a}, {b} at {d}");
    let u = [
        (near.charges[3][0] - near.charges[1][0]) / d,
        (near.charges[3][1] - near.charges[1][1]) / d,
    ];
    let cos = |n: [f64; 2]| n[0] * u[0] + n[1] * u[1];
    let k = 2.0 - (cos(near.axes[0]).powi(2) + cos(near.axes[1]).powi(2)) / 2.0;
    let c = (t_star - times[1]) / 0.05f64.powi(3);
    eprintln!(
        "k = {k}, 1/(3k) = {}, (t* − t(0.05))/0.05³ = {c}",
        1.0 / (3.0 * k)
    );
    assert!((c * 3.0 * k - 1.0).abs() < 0.05, "{c} vs 1/(3k), k = {k}");
}

/// Above a threshold the collision moves to another encounter: the smallest charge
/// distance along the lab run before the final approach, δ₁ (its minimum, refined by
/// a parabola through the three samples around it), is the contact distance at which
/// the collision time jumps from the final approach (t ≈ 2.25) to the earlier close
/// pass (t ≈ 0.34): at δ₁(1 − 10⁻³) the classifier collides late, at δ₁(1 + 10⁻³)
/// within 0.05 before that pass. The collision itself does not disappear at any δ:
/// the lab run with δ = 10⁻⁹ ends at contact.
#[test]
fn the_collision_jumps_to_an_earlier_pass_above_its_distance() {
    let (samples, t_star) = lab_run("jump");
    let d: Vec<f64> = samples.iter().map(|s| s.closest().0).collect();
    assert!(
        d[d.len() - 1] < 1e-3,
        "the lab run ends at contact: {}",
        d[d.len() - 1]
    );
    // The final approach: the monotone descent at the end of the run.
    let mut start = d.len() - 1;
    while start > 0 && d[start - 1] > d[start] {
        start -= 1;
    }
    // The first close pass: the first local minimum of the distance. (By the M∘R
    // symmetry a second pass at t ≈ 1.80 reaches the same distance; which of their
    // samples is lower is chance, and the classifier meets the first one.)
    let i = (1..start)
        .find(|&k| d[k] < d[k - 1] && d[k] <= d[k + 1])
        .expect("a close pass before the final approach");
    let (y0, y1, y2) = (d[i - 1], d[i], d[i + 1]);
    let h = samples[i + 1].t - samples[i].t;
    let curv = y0 - 2.0 * y1 + y2;
    let delta1 = y1 - (y2 - y0).powi(2) / (8.0 * curv);
    let t1 = samples[i].t + h * (y0 - y2) / (2.0 * curv);
    eprintln!(
        "closest earlier pass: δ₁ = {delta1} at t = {t1}; final approach from t = {}, t* = {t_star}",
        samples[start].t
    );
    let below = collision_time(delta1 * (1.0 - 1e-3), 0.01);
    let above = collision_time(delta1 * (1.0 + 1e-3), 0.01);
    eprintln!("t(δ₁(1 − 10⁻³)) = {below}, t(δ₁(1 + 10⁻³)) = {above}");
    assert!(below > samples[start].t && below < t_star, "{below}");
    assert!(
        above < t1 && above > t1 - 0.05,
        "{above} vs the pass at {t1}"
    );
}
