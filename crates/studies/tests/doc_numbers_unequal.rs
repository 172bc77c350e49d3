//! The numbers `docs/unequal.md` states, computed through the library and asserted
//! to the digits shown there. Sections covered:
//! * "Which equilibria persist": the table of persistent points (coordinates, counts
//!   per branch, type at 1 ± 0.01), the in-line balance D = 1.683771565 and √2, the
//!   zero-Hopf eigenvalues ±i√5 of the 2D in-line equilibrium at u = 1, and its
//!   unstable eigenvalues for u > 1 (one) and u < 1 (two);
//! * "What happens to the cohesive set": the 21 × 21 diagram fractions at u = 0.9, 1,
//!   1.1 (`cohesion report --quick`);
//! * "Limit cycles, far from identical": the Hopf points λ_H with their equilibria and
//!   ω, and the table of refined cycles (point, period, multipliers, type, smallest
//!   gap), and the period of the `cohesion orbit` console example.
//!
//! Unless a comment names an independent source (a closed form, a symmetry), each
//! expected value is the value docs/unequal.md states: a regression value, computed
//! by this code.

mod common;

use cohesion_model::{
    Jacobian, Kernel, Kernel2d, Kernel3d, ModelKind, PairModel, PairParameters, PlanarPair,
};
use cohesion_studies::orbit::{CycleReport, CycleStability, RefineOptions, refine_cycle};
use cohesion_studies::pair::persistence::persistence;
use cohesion_studies::pair::{PairParameter, PersistenceOptions};

/// `x` rounded to the decimals of `shown` is `shown` (the digits docs/unequal.md prints).
fn shown(what: &str, x: f64, shown: &str) {
    common::shown_in("docs/unequal.md", what, x, shown);
}

#[test]
fn persistent_points() {
    use PairParameter::{LengthRatio, SpeedRatio};
    let cases: [(ModelKind, PairParameter, &[[&str; 2]], usize); 4] = [
        (
            ModelKind::ThreeD,
            SpeedRatio,
            &[
                ["0", "1.683771565"],
                ["0.455674281", "0.599080195"],
                ["0.756243823", "0.669460868"],
            ],
            2 + 8,
        ),
        (
            ModelKind::ThreeD,
            LengthRatio,
            &[["1.705799429", "1.014600871"]],
            4,
        ),
        (ModelKind::TwoD, SpeedRatio, &[["0", "1.414213562"]], 2),
        (
            ModelKind::TwoD,
            LengthRatio,
            &[["1.438963411", "1.011700828"]],
            4,
        ),
    ];
    for (model, parameter, want, count) in cases {
        let r = persistence(model, parameter, &PersistenceOptions::default()).unwrap();
        let what = format!("{model} {parameter:?}");
        assert_eq!(r.points.len(), count, "{what}: {:?}", r.points);
        // A table entry "0" is an in-line point: Δx = 0 to round-off (by symmetry).
        let matches = |w: &[&str; 2], x: f64, y: f64| {
            let d = w[1].split('.').nth(1).map_or(0, str::len);
            let fx = match w[0] == "0" {
                true => x < 1e-9,
                false => format!("{x:.d$}") == w[0],
            };
            fx && format!("{y:.d$}") == w[1]
        };
        let mut hits = vec![false; want.len()];
        for p in &r.points {
            assert!(p.state[2].abs() < 1e-12, "{what}: Δθ = 0");
            let (x, y) = (p.state[0].abs(), p.state[1].abs());
            let k = want.iter().position(|w| matches(w, x, y));
            assert!(
                k.is_some(),
                "{what}: ({x}, {y}) is not in the table {want:?}"
            );
            hits[k.unwrap_or(0)] = true;
            for e in &p.perturbed {
                assert_eq!(e.stability, "saddle", "{what}: {e:?}");
            }
        }
        assert!(
            hits.iter().all(|h| *h),
            "{what}: a row of the table is not found"
        );
    }
    // √2 in 2D is the closed form of A(D) = 2 (the doc's hand balance).
    let d = common::bisect(|d| 1.0 / (d - 1.0) - 1.0 / (d + 1.0) - 2.0, 1.01, 3.0);
    assert!((d - 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn zero_hopf_eigenvalues_of_the_2d_in_line_balance() {
    // ±i√5 at (0, √2, 0), u = λ = 1: the trace and determinant vanish (a curve of
    // equilibria and the reversor), so the pair is ±i√c₂.
    let mut j = [0.0; 9];
    PlanarPair::<Kernel2d>::new().jacobian(0.0, &[0.0, 2f64.sqrt(), 0.0], &mut j);
    let a = |r: usize, c: usize| j[r + 3 * c];
    let c2 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)
        + a(1, 1) * a(2, 2)
        - a(1, 2) * a(2, 1);
    let tr = a(0, 0) + a(1, 1) + a(2, 2);
    assert!(tr.abs() < 1e-12);
    assert!((c2 - 5.0).abs() < 1e-10, "ω² = {c2}");
}

/// Newton on the field of `pair` from `q` (analytic Jacobian).
fn newton<P: PairModel + Jacobian>(pair: &P, mut q: [f64; 3]) -> [f64; 3] {
    for _ in 0..50 {
        let f = pair.field(&q);
        if f.iter().map(|v| v.abs()).fold(0.0, f64::max) < 1e-14 {
            break;
        }
        let mut j = [0.0; 9];
        pair.jacobian(0.0, &q, &mut j);
        let m = cohesion_model::nalgebra::Matrix3::from_column_slice(&j);
        let d = m
            .lu()
            .solve(&cohesion_model::nalgebra::Vector3::from(f))
            .unwrap();
        for k in 0..3 {
            q[k] -= d[k];
        }
    }
    q
}

/// At (u, λ): the equilibrium near `q`, and the Hopf test function tr·c₂ − det
/// (zero where a pair ±iω crosses the axis) with c₂ = ω² there.
fn hopf_test<K: Kernel>(u: f64, l: f64, q: [f64; 3]) -> ([f64; 3], f64, f64) {
    let pair = PlanarPair::<K>::with_parameters(PairParameters::new(u, l).unwrap());
    let q = newton(&pair, q);
    let mut j = [0.0; 9];
    pair.jacobian(0.0, &q, &mut j);
    let m = cohesion_model::nalgebra::Matrix3::from_column_slice(&j);
    let a = |r: usize, c: usize| j[r + 3 * c];
    let c2 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)
        + a(1, 1) * a(2, 2)
        - a(1, 2) * a(2, 1);
    (q, m.trace() * c2 - m.determinant(), c2)
}

#[test]
fn hopf_points() {
    for (three_d, u, lh, q, omega) in [
        (
            false,
            0.5,
            "1.483188015",
            ["0.88394", "0.89650", "-1.35052"],
            Some("4.83"),
        ),
        (
            true,
            0.3,
            "1.510140424",
            ["1.21205", "0.55910", "-2.03616"],
            None,
        ),
    ] {
        let q0 = [0, 1, 2].map(|k| q[k].parse::<f64>().unwrap());
        let h = |l: f64| {
            if three_d {
                hopf_test::<Kernel3d>(u, l, q0)
            } else {
                hopf_test::<Kernel2d>(u, l, q0)
            }
        };
        let l0: f64 = lh.parse().unwrap();
        let l = common::bisect(|l| h(l).1, l0 - 1e-3, l0 + 1e-3);
        shown("λ_H", l, lh);
        let (qe, _, c2) = h(l);
        for k in 0..3 {
            shown("Hopf equilibrium", qe[k], q[k]);
        }
        assert!(c2 > 0.0);
        if let Some(w) = omega {
            shown("ω at the Hopf point", c2.sqrt(), w);
        }
    }
}

fn cycle<K: Kernel>(u: f64, l: f64, guess: [f64; 3], period: f64) -> CycleReport {
    let model = if K::NAME == "3d" {
        ModelKind::ThreeD
    } else {
        ModelKind::TwoD
    };
    let p = PairParameters::new(u, l).unwrap();
    refine_cycle(
        model,
        PlanarPair::<K>::with_parameters(p),
        p,
        guess,
        Some(period),
        &RefineOptions::default(),
    )
    .unwrap()
}

/// The non-trivial multipliers, as the doc prints them (a real pair or a complex one).
fn nontrivial(c: &CycleReport) -> Vec<[f64; 2]> {
    let mut m: Vec<[f64; 2]> = (0..3)
        .filter(|&k| k != c.trivial)
        .map(|k| c.multipliers[k])
        .collect();
    m.sort_by(|a, b| b[0].total_cmp(&a[0]).then(b[1].total_cmp(&a[1])));
    m
}

/// A row of the cycles table: model 3d?, u, λ, point, period, multipliers [re, im]
/// as shown, type, gap.
type CycleRow = (
    bool,
    f64,
    f64,
    [&'static str; 3],
    &'static str,
    [[&'static str; 2]; 2],
    CycleStability,
    &'static str,
);

#[test]
fn the_cycles_table() {
    let rows: [CycleRow; 4] = [
        (
            false,
            0.5,
            1.49,
            ["0.946493", "0.812893", "-1.433099"],
            "1.3071672246",
            [["1.26125", "0"], ["0.14586", "0"]],
            CycleStability::Saddle,
            "0.159",
        ),
        (
            false,
            0.5,
            1.50787,
            ["0.965048", "0.790655", "-1.421784"],
            "1.4879061993",
            [["-1.66401", "1.87807"], ["-1.66401", "-1.87807"]],
            CycleStability::Repelling,
            "0.034",
        ),
        (
            false,
            0.5,
            1.50787,
            ["-0.965048", "-0.790655", "-1.421784"],
            "1.4879061993",
            [["-0.26429", "0.29829"], ["-0.26429", "-0.29829"]],
            CycleStability::Attracting,
            "0.034",
        ),
        (
            true,
            0.3,
            1.52,
            ["1.203823", "0.321551", "-2.273480"],
            "3.5818971866",
            [["1.98612", "0"], ["0.00163", "0"]],
            CycleStability::Saddle,
            "0.429",
        ),
    ];
    for (three_d, u, l, q, period, mult, stability, gap) in rows {
        let guess = [0, 1, 2].map(|k| q[k].parse::<f64>().unwrap());
        let t: f64 = period.parse().unwrap();
        let c = if three_d {
            cycle::<Kernel3d>(u, l, guess, t)
        } else {
            cycle::<Kernel2d>(u, l, guess, t)
        };
        let what = format!("u = {u}, λ = {l}, {q:?}");
        assert_eq!(c.stability, stability, "{what}");
        for k in 0..3 {
            shown(&format!("{what}: point"), c.state[k], q[k]);
        }
        shown(&format!("{what}: period"), c.period, period);
        for (m, w) in nontrivial(&c).iter().zip(mult) {
            shown(&format!("{what}: multiplier re"), m[0], w[0]);
            if w[1] != "0" {
                shown(&format!("{what}: multiplier im"), m[1], w[1]);
            }
        }
        shown(&format!("{what}: smallest gap"), c.min_gap, gap);
    }
    // The console example: `cohesion orbit --model 2d --speed-ratio 0.5
    // --length-ratio 1.50787 --dx=-0.965048207 --dy=-0.790654598 --dtheta=-1.421784411`.
    // No --period: the period guess is the classifier's cycle.
    let p = PairParameters::new(0.5, 1.50787).unwrap();
    let c = refine_cycle(
        ModelKind::TwoD,
        PlanarPair::<Kernel2d>::with_parameters(p),
        p,
        [-0.965048207, -0.790654598, -1.421784411],
        None,
        &RefineOptions::default(),
    )
    .unwrap();
    assert_eq!(c.stability, CycleStability::Attracting);
    // Ten decimals: the refined period moves by a few 10⁻¹¹ with the start.
    shown("console example period", c.period, "1.4879061993");
}

#[test]
fn quick_report_diagrams() {
    // Section 6 of `cohesion report --quick --model 3d|2d`: the Δθ = 0 diagrams on
    // 21 × 21 points of [−3, 3]² at u = 0.9, 1, 1.1.
    use cohesion_studies::MotionClass as C;
    use cohesion_studies::report_unequal::unequal_section;
    let want: [(ModelKind, [[&str; 3]; 5]); 2] = [
        (
            ModelKind::ThreeD,
            [
                ["0", "0.626", "0"],
                ["0.810", "0.227", "0.805"],
                ["0.159", "0.100", "0.163"],
                ["0.016", "0.032", "0.016"],
                ["0.016", "0.016", "0.016"],
            ],
        ),
        (
            ModelKind::TwoD,
            [
                ["0", "0.590", "0"],
                ["0.871", "0.295", "0.871"],
                ["0.098", "0.068", "0.098"],
                ["0.016", "0.032", "0.016"],
                ["0.016", "0.016", "0.016"],
            ],
        ),
    ];
    for (model, rows) in want {
        let s = unequal_section(model, true).unwrap();
        assert_eq!(s.diagrams.len(), 3);
        for (k, d) in s.diagrams.iter().enumerate() {
            let c = &d.counts;
            assert_eq!((d.grid, c.total, c.failed), (21, 441, 0));
            let f = |n: usize| n as f64 / c.total as f64;
            let got = [
                f(c.count(C::Braid) + c.count(C::ComplexBraid)),
                f(c.count(C::Divergence)),
                f(c.count(C::Collision)),
                f(c.count(C::Following)),
                f(c.count(C::Overlap)),
            ];
            for (g, row) in got.iter().zip(&rows) {
                if row[k] == "0" {
                    assert_eq!(*g, 0.0, "{model} {:?}", d.pair);
                } else {
                    shown(&format!("{model} {:?}", d.pair), *g, row[k]);
                }
            }
        }
    }
}

#[test]
fn in_line_balance_across_the_speed_ratio() {
    // The 2D in-line equilibrium stays at D = √2 for every u (A(√2) = 2, a closed
    // form), with one unstable eigenvalue (real) for u > 1 and two (a complex pair;
    // the real one is stable) for u < 1.
    let d = 2f64.sqrt();
    for (u, unstable, complex) in [
        (1.1, 1, false),
        (1.01, 1, false),
        (0.99, 2, true),
        (0.9, 2, true),
    ] {
        let pair = PlanarPair::<Kernel2d>::with_parameters(PairParameters::new(u, 1.0).unwrap());
        let f = pair.field(&[0.0, d, 0.0]);
        assert!(f.iter().all(|v| v.abs() < 1e-12), "u = {u}: {f:?}");
        let mut j = [0.0; 9];
        pair.jacobian(0.0, &[0.0, d, 0.0], &mut j);
        let ev = cohesion_model::nalgebra::Matrix3::from_column_slice(&j).complex_eigenvalues();
        let n = ev.iter().filter(|z| z.re > 1e-9).count();
        assert_eq!(n, unstable, "u = {u}: {ev:?}");
        let unstable_complex = ev.iter().any(|z| z.re > 1e-9 && z.im.abs() > 1e-9);
        assert_eq!(unstable_complex, complex, "u = {u}: {ev:?}");
    }
}
