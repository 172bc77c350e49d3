//! The numbers `docs/model.md` states, computed through the library and asserted to
//! the digits shown there. Sections covered:
//! * "Relative equilibria": the facing equilibrium's eigenvalues (3D, and 2D against
//!   the closed forms 9√2, √2, −4√2), the in-line family's centres at Δy = 2, the
//!   branch point y* and the locus slopes at |Δy| = 50;
//! * "The reduced planar pair … Unequal swimmers": the in-line balance D = 1.68377;
//!   "In-line pair": Δ* at U = ℓ = 0.7 (3D and 2D);
//! * "What the 4D reduced space gives": Fig. 15a's planar braid period, Fig. 15b's and
//!   Fig. 15c's periods, screws, pitches and the three scales, the (Δx, Δy) slice's
//!   class fractions, the tilt precession s of Fig. 8c, the tilt along its family
//!   (members, μ⊥, the range of s and its sign change) and the in-line tilt spectrum;
//! * "Short, fat swimmers": the ring equilibria (antiparallel pair, in-line saddle
//!   family), the 41 × 41 diagram fractions (rings and 3D swimmers), the ring locus's
//!   axis crossing, its slope at |Δy| = 50, its centres' ω,
//!   the oscillatory ring orbit's period, the closed-form speed against Kelvin's and
//!   the number of fitting points;
//! * "Schools and milling": the `cohesion milling --n 3:100 --stability` table (radii,
//!   Ω R, tilt, neutral symmetric modes, growth rates, the neutral rings N = 18, 37,
//!   87, the fastest Bloch index), and no 2D ring for N = 3…6;
//! * "Events": the head-on collision time; "What the model gives for the paper's
//!   figure captions": the caption runs (t = 60, as `cohesion demo` draws them).
//!
//! Unless a comment names an independent source (the paper, a closed form, a
//! symmetry), each expected value is the value docs/model.md states: a regression
//! value, computed by this code.

mod common;

use cohesion_model::{Jacobian, Kernel2d, Kernel3d, ModelKind, PlanarPair};
use cohesion_studies::classify::ClassifyOptions;
use cohesion_studies::classify::nonplanar::{classify_nonplanar, paper_state};
use cohesion_studies::classify::planar::classify;
use cohesion_studies::orbit::{
    RefineOptions, refine, refine_nonplanar, refine_pair, transverse_equilibrium, transverse_orbit,
};
use cohesion_studies::pair::BoundaryOptions;
use cohesion_studies::pair::boundary::boundary;
use cohesion_studies::pair::equilibria::{find, find_pair};
use cohesion_studies::ring_pair;
use cohesion_studies::school::milling::solve;
use cohesion_studies::simulate::{Initial, Outcome, RunOptions, simulate};
use cohesion_studies::sweep::ClassCounts;

/// `x` rounded to the decimals of `shown` is `shown` (the digits docs/model.md prints).
fn shown(what: &str, x: f64, shown: &str) {
    common::shown_in("docs/model.md", what, x, shown);
}

/// Eigenvalues of a 3 × 3 Jacobian (column-major) with a zero eigenvalue and zero
/// trace, as reversibility and a curve of equilibria give on the Δθ = 0 plane:
/// 0 and μ² = −c₂ (c₂ the sum of the principal 2 × 2 minors). Returns μ² .
fn mu_squared(j: &[f64; 9]) -> f64 {
    let a = |r: usize, c: usize| j[r + 3 * c];
    let c2 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)
        + a(1, 1) * a(2, 2)
        - a(1, 2) * a(2, 1);
    -c2
}

fn jac<P: Jacobian>(p: &P, q: [f64; 3]) -> [f64; 9] {
    let mut j = [0.0; 9];
    p.jacobian(0.0, &q, &mut j);
    j
}

#[test]
fn equilibrium_eigenvalues() {
    for (model, want) in [
        (ModelKind::ThreeD, ["7.7248", "1.5722", "-6.1525"]),
        (ModelKind::TwoD, ["12.7279", "1.4142", "-5.6569"]),
    ] {
        let list = if model == ModelKind::ThreeD {
            find::<Kernel3d>(model).unwrap()
        } else {
            find::<Kernel2d>(model).unwrap()
        };
        let f = list.iter().find(|e| e.kind == "facing").unwrap();
        let mut re: Vec<f64> = f.eigenvalues.iter().map(|z| z[0]).collect();
        re.sort_by(|a, b| b.total_cmp(a));
        for (k, w) in want.iter().enumerate() {
            shown(&format!("{model} facing eigenvalue {k}"), re[k], w);
        }
        if model == ModelKind::TwoD {
            // Closed forms the doc states: 9√2, √2, −4√2.
            let s = 2f64.sqrt();
            for (g, w) in re.iter().zip([9.0 * s, s, -4.0 * s]) {
                assert!((g - w).abs() < 1e-9, "{g} vs {w}");
            }
        }
        // The in-line family at Δy = 2: 0, ±iω.
        let inline = list
            .iter()
            .find(|e| e.kind == "inline" && e.state[1] > 0.0)
            .unwrap();
        let w = inline.eigenvalues.iter().map(|z| z[1]).fold(0.0, f64::max);
        assert!(inline.eigenvalues.iter().all(|z| z[0].abs() < 1e-9));
        shown(
            &format!("{model} in-line ω"),
            w,
            if model == ModelKind::ThreeD {
                "0.8994"
            } else {
                "1.0585"
            },
        );
    }
    // The in-line tilt spectrum equals the lateral one (rotation by π/2 about the
    // axis; `nonplanar_orbits.rs` checks it to 1e-9): ±0.899i at Δy = 2.
    let t = transverse_equilibrium([0.0, 2.0, 0.0]);
    let w = t.eigenvalues.iter().map(|z| z[1]).fold(0.0, f64::max);
    shown("in-line tilt ω", w, "0.899");
}

#[test]
fn locus_branch_point_and_slopes() {
    for (model, y_star, slope) in [
        (ModelKind::ThreeD, Some("0.555610837429"), "0.500030"),
        (ModelKind::TwoD, None, "0.577389"),
    ] {
        let b = boundary(
            model,
            &BoundaryOptions {
                max_separation: 50.0,
            },
        )
        .unwrap();
        assert_eq!(b.branches.len(), 4, "{model}: four branches");
        if let Some(y) = y_star {
            assert_eq!(b.branch_points.len(), 2, "{model}: two branch points");
            for bp in &b.branch_points {
                shown("branch point y*", bp[1].abs(), y);
            }
        }
        for br in &b.branches {
            shown(&format!("{model} slope at |Δy| = 50"), br.end_slope, slope);
        }
    }
}

#[test]
fn in_line_balances_of_unequal_swimmers() {
    // ℓ = 1, any U: the root of (D² − 1)² = 2D (3D); the model's field vanishes there.
    let d3 = common::bisect(|d| (d * d - 1.0).powi(2) - 2.0 * d, 1.1, 3.0);
    shown("3D in-line D", d3, "1.68377");
    shown("3D in-line D (full)", d3, "1.683771564566");
    for (p, want) in [(3, "1.922924876532"), (2, "1.648972093303")] {
        let d = common::bisect(|d| common::inline_rate(p, 0.7, 0.7, d), 1.0, 5.0);
        shown(&format!("p = {p}: Δ* at U = ℓ = 0.7"), d, want);
        // The field of the unequal pair vanishes there too.
        let pp = cohesion_model::PairParameters::new(0.7, 0.7).unwrap();
        let f = if p == 3 {
            PlanarPair::<Kernel3d>::with_parameters(pp).field(&[0.0, d, 0.0])
        } else {
            PlanarPair::<Kernel2d>::with_parameters(pp).field(&[0.0, d, 0.0])
        };
        assert!(f.iter().all(|v| v.abs() < 1e-10), "{f:?}");
    }
}

#[test]
fn nonplanar_orbits_of_fig15() {
    let o = RefineOptions::with_rtol(1e-12);
    let b = refine_nonplanar([1.5, 1.0, 0.0, -15.0, -15.0].into(), &o).unwrap();
    shown("15b period", b.period, "5.0269711202");
    // The Newton residual is at the round-off level of the integration: a bound,
    // not its digits (those are noise and vary with the platform).
    assert!(b.residual < 1e-11, "{:e}", b.residual);
    shown("15b screw", b.screw.angle_deg, "135.284");
    for (a, w) in b.screw.axis.iter().zip(["0.499", "-0.865", "-0.063"]) {
        shown("15b axis", *a, w);
    }
    shown("15b pitch", b.screw.pitch, "-4.452");
    let turns = 360.0 / b.screw.angle_deg;
    shown("15b periods per helix turn", turns, "2.66");
    shown(
        "15b speed along axis",
        b.screw.pitch.abs() / b.period,
        "0.886",
    );
    shown("15b helix time", turns * b.period, "13.4");
    shown("15b helix length", turns * b.screw.pitch.abs(), "11.8");
    let c = refine_nonplanar([1.0, 0.5, 0.0, -18.0, -18.0].into(), &o).unwrap();
    assert_eq!(c.returns, 2);
    shown("15c period", c.period, "2.5081349324");
    shown("15c screw", c.screw.angle_deg, "171.31");
    shown("15c pitch", c.screw.pitch, "0.542");
    // Fig. 15a is planar: a braid of period 8.31.
    let a = classify_nonplanar(
        paper_state([2.0, 0.0, 0.0, -30.0, -15.0]).unwrap(),
        &ClassifyOptions::default(),
    )
    .unwrap();
    assert!(a.planar, "{a:?}");
    shown("15a period", a.period.unwrap(), "8.31");
}

#[test]
fn tilt_precession_of_fig8c() {
    let r = refine::<Kernel3d>(
        ModelKind::ThreeD,
        [1.0, 1.0, 0.0],
        &RefineOptions::with_rtol(1e-12),
    )
    .unwrap();
    let t = transverse_orbit(r.state, r.period, 1e-12).unwrap();
    shown("8c precession s", t.precession.unwrap(), "4.94");
}

#[test]
fn ring_equilibria_locus_and_orbit() {
    let ring = ring_pair();
    let list = find_pair(ModelKind::Ring, ring).unwrap();
    // The antiparallel pair (±0.163344, ±0.078740, π), a saddle.
    let anti: Vec<_> = list
        .iter()
        .filter(|e| {
            e.isolated && !e.overlapping && (e.state[2].abs() - std::f64::consts::PI).abs() < 1e-9
        })
        .collect();
    assert!(!anti.is_empty(), "{list:?}");
    for e in &anti {
        shown("ring antiparallel Δx", e.state[0].abs(), "0.163344");
        shown("ring antiparallel Δy", e.state[1].abs(), "0.078740");
    }
    // The in-line family at Δy = 2: ±0.2430 and 0.
    let m2 = mu_squared(&jac(&ring, [0.0, 2.0, 0.0]));
    assert!(m2 > 0.0);
    shown("ring in-line saddle λ", m2.sqrt(), "0.2430");
    // The locus: axis crossing, slope at |Δy| = 50, centres.
    let b = boundary(
        ModelKind::Ring,
        &BoundaryOptions {
            max_separation: 50.0,
        },
    )
    .unwrap();
    assert_eq!(
        b.axis_crossings.len(),
        2,
        "the ring locus crosses Δy = 0 twice"
    );
    assert_eq!(b.branches.len(), 4, "four ring branches");
    for c in &b.axis_crossings {
        shown("ring axis crossing", c[0].abs(), "0.974940");
        let m2 = mu_squared(&jac(&ring, [c[0], 0.0, 0.0]));
        shown("ring ω at the axis", (-m2).sqrt(), "6.80");
    }
    for br in &b.branches {
        shown("ring slope at |Δy| = 50", br.end_slope, "0.499977");
    }
    // ω at Δy = 2.40 on the locus: G(Δx, 2.4) = F_θ = 0 by bisection near branch I.
    let br = &b.branches[0];
    let w = br
        .points
        .windows(2)
        .find(|w| (w[0].dy.abs() - 2.4) * (w[1].dy.abs() - 2.4) <= 0.0)
        .unwrap();
    let (x0, x1) = (w[0].dx, w[1].dx);
    let dy = 2.4f64.copysign(w[0].dy);
    let g = |x: f64| ring.field(&[x, dy, 0.0])[2];
    let (lo, hi) = (
        x0 - 0.2 * (x1 - x0).abs() - 1e-3,
        x1 + 0.2 * (x1 - x0).abs() + 1e-3,
    );
    let (lo, hi) = if x0 < x1 {
        (lo, hi)
    } else {
        (x1 - 0.2 * (x0 - x1) - 1e-3, x0 + 0.2 * (x0 - x1) + 1e-3)
    };
    let x = common::bisect(g, lo, hi);
    let m2 = mu_squared(&jac(&ring, [x, dy, 0.0]));
    shown("ring ω at Δy = 2.40", (-m2).sqrt(), "0.0154");
    // The oscillatory orbit through (2, 0.3, 0).
    let r = refine_pair(
        ModelKind::Ring,
        ring,
        [2.0, 0.3, 0.0],
        &RefineOptions::default(),
    )
    .unwrap();
    // Seven decimals: the refinement's accuracy is about 10⁻⁹.
    shown("ring orbit period", r.period, "13.1826458");
    for z in &r.multipliers {
        assert!((z[0] - 1.0).hypot(z[1]) < 4e-6, "{:?}", r.multipliers);
    }
}

#[test]
fn milling_rings() {
    use cohesion_studies::school::milling::{MillingOptions, milling};
    // The table `cohesion milling --model 3d --n 3:100 --stability` prints.
    let t = milling(
        &MillingOptions {
            model: ModelKind::ThreeD,
            n_min: 3,
            n_max: 100,
            stability: true,
        },
        &cohesion_studies::Silent,
    )
    .unwrap();
    assert!(
        t.failed.is_empty(),
        "a relative equilibrium for every N: {:?}",
        t.failed
    );
    assert_eq!(t.rows.len(), 98);
    let row = |n: usize| t.rows.iter().find(|m| m.n == n).unwrap();
    for (n, r, omega_r) in [
        (3, "0.605", Some("3.05")),
        (6, "1.425", None),
        (10, "2.448", None),
        (93, "23.14", Some("4.24")),
    ] {
        let m = row(n);
        shown(&format!("N = {n}: R"), m.radius, r);
        if let Some(w) = omega_r {
            shown(&format!("N = {n}: Ω R"), m.omega.abs() * m.radius, w);
        }
    }
    for m in &t.rows {
        assert!(
            m.tilt.abs() < 1e-12,
            "tilt 0 by the ring's reflection symmetry: {m:?}"
        );
        // The ring-symmetric modes are neutral (finite-difference level).
        assert!(m.growth_symmetric.unwrap().abs() <= 3e-5, "{m:?}");
        // The fastest Bloch index m ≈ 0.4 N (from N = 6 on; 1 of 3 at N = 3): within
        // 0.3 N to N/2.
        if m.n >= 6 {
            let f = m.fastest_mode.unwrap() as f64 / m.n as f64;
            assert!((0.3..=0.5).contains(&f), "{m:?}");
        }
    }
    // R grows like 0.249 N, arc spacing 2πR/N ≈ 1.563 (at N = 93).
    let m = row(93);
    shown("R/N at 93", m.radius / 93.0, "0.249");
    shown(
        "arc spacing at 93",
        2.0 * std::f64::consts::PI * m.radius / 93.0,
        "1.563",
    );
    let growth = |n: usize| row(n).growth_asymmetric.unwrap();
    shown("N = 3: max Re λ", growth(3), "4.03");
    // Linearly neutral rings: every eigenvalue within 1e-8 of the imaginary axis
    // (the eigensolver's error on the O(1) spectrum; the digits below are noise).
    let neutral: Vec<usize> = t
        .rows
        .iter()
        .filter(|m| growth(m.n) < 1e-8)
        .map(|m| m.n)
        .collect();
    assert_eq!(neutral, [18, 37, 87]);
    let worst = neutral.iter().map(|&n| growth(n).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-8, "{worst:e}");
    let unstable = t.rows.iter().filter(|m| growth(m.n) > 1e-8).count();
    assert_eq!(unstable, 95, "unstable ring sizes");
    // Small growth at N = 56, 68, 99: 0.018–0.039; the others of N = 60–95 in
    // 0.066–0.249.
    let small = [56, 68, 99].map(growth);
    shown(
        "small growth, least",
        small.iter().cloned().fold(f64::MAX, f64::min),
        "0.018",
    );
    shown(
        "small growth, largest",
        small.iter().cloned().fold(0.0, f64::max),
        "0.039",
    );
    let mid: Vec<f64> = (60..=95)
        .filter(|n| ![68, 87].contains(n))
        .map(growth)
        .collect();
    shown(
        "N = 60–95, least",
        mid.iter().cloned().fold(f64::MAX, f64::min),
        "0.066",
    );
    shown(
        "N = 60–95, largest",
        mid.iter().cloned().fold(0.0, f64::max),
        "0.249",
    );
    for n in 3..=6 {
        assert!(solve::<Kernel2d>(n).is_err(), "2D milling ring for N = {n}");
    }
}

#[test]
fn fig15a_is_a_tilted_planar_pair() {
    // Closed form: the angle between the axes, cos γ = cos Δα cos Δβ.
    let g = ((-30f64).to_radians().cos() * (-15f64).to_radians().cos()).acos();
    shown("15a Δθ", g.to_degrees(), "33.2");
}

fn separation(x: &[f64], dim: usize) -> f64 {
    let c2 = &x[2 * dim..3 * dim];
    x[..dim]
        .iter()
        .zip(c2)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The caption runs as `cohesion demo` draws them (crates/cli/src/figure/trajectory.rs):
/// DOP853 rtol 1e-10 to t = 60, stopping at contact or at the default divergence radius.
fn caption_run(init: Initial) -> cohesion_studies::simulate::SimOutput {
    let run = RunOptions {
        t_end: 60.0,
        no_divergence: false,
        divergence_radius: cohesion_model::Divergence::<3>::DEFAULT_RADIUS,
        ..RunOptions::for_plots()
    };
    simulate(init, &run).unwrap()
}

#[test]
fn caption_runs() {
    let planar = |q| caption_run(Initial::planar(ModelKind::ThreeD, q).unwrap());
    let a = planar([0.5, 0.0, 0.0]);
    assert_eq!(a.outcome(), Outcome::Collision);
    shown("8a collision", a.traj.t_final(), "0.022");
    let b = planar([5.0, 0.5, 0.0]);
    assert_eq!(b.outcome(), Outcome::EndTime);
    let last = b.traj.state(b.traj.len() - 1);
    shown(
        "8b separation at t = 60",
        separation(last, b.initial.dim),
        "12.6",
    );
    assert_eq!(planar([1.0, 1.0, 0.0]).outcome(), Outcome::EndTime);
    assert_eq!(planar([0.5, 1.0, 0.0]).outcome(), Outcome::EndTime);
    assert_eq!(
        planar([-0.5, 1.5, std::f64::consts::FRAC_PI_4]).outcome(),
        Outcome::EndTime
    );
    let c = classify::<Kernel3d>([0.5, 1.0, 0.0], &ClassifyOptions::default()).unwrap();
    shown("8d return", c.crossings[1] - c.crossings[0], "2.0678");
    // ... at (∓0.5, 1): the first return of the start (0.5, 1, 0) is at (−0.5, 1, 0).
    let x = common::flow(
        &PlanarPair::<Kernel3d>::new(),
        &[0.5, 1.0, 0.0],
        c.crossings[1] - c.crossings[0],
    );
    // The reversor maps the start to (−0.5, 1, 0) exactly: to the accuracy of the
    // return time, not only to the digit the doc shows.
    assert!(
        (x[0] + 0.5).abs() < 1e-6 && (x[1] - 1.0).abs() < 1e-6,
        "{x:?}"
    );
    assert!(x[2].abs() < 1e-6, "{x:?}");
    let e = planar([0.5, 1.0, std::f64::consts::PI / 3.0]);
    assert_eq!(e.outcome(), Outcome::Collision);
    shown("10b collision", e.traj.t_final(), "2.287");
    let f =
        caption_run(Initial::nonplanar(ModelKind::ThreeD, [2.0, 0.0, 0.0], -30.0, -15.0).unwrap());
    assert_eq!(f.outcome(), Outcome::EndTime);
    let (mut lo, mut hi) = (f64::MAX, 0.0f64);
    for k in 0..f.traj.len() {
        let s = separation(f.traj.state(k), f.initial.dim);
        lo = lo.min(s);
        hi = hi.max(s);
    }
    shown("15a min separation", lo, "1.91");
    shown("15a max separation", hi, "2.07");
}

#[test]
fn head_on_collision_time() {
    let run = RunOptions::default();
    let out = simulate(
        Initial::planar(ModelKind::ThreeD, [0.0, 3.0, std::f64::consts::PI]).unwrap(),
        &run,
    )
    .unwrap();
    assert_eq!(out.outcome(), Outcome::Collision);
    shown("head-on collision", out.traj.t_final(), "11.14");
    let tight = RunOptions {
        rtol: 1e-13,
        ..RunOptions::default()
    };
    let out = simulate(
        Initial::planar(ModelKind::ThreeD, [0.0, 3.0, std::f64::consts::PI]).unwrap(),
        &tight,
    )
    .unwrap();
    assert_eq!(out.outcome(), Outcome::Divergence);
}

#[test]
fn ring_speed_and_fit_points() {
    use cohesion_model::ring::{CoreModel, RingModel, kelvin_speed};
    // The closed-form speed (calibrated to U = 1) against Kelvin's asymptote with the
    // same circulation, per core size δ.
    for (delta, pct) in [
        (0.1, "0.15"),
        (0.2, "0.59"),
        (0.05, "0.038"),
        (0.025, "0.0097"),
    ] {
        let m = RingModel::new(16, delta, CoreModel::Uniform).unwrap();
        let k = kelvin_speed(m.circulation, m.radius, m.core, m.core_model);
        let d = 100.0 * (m.self_speed() - k).abs() / m.self_speed();
        shown(&format!("δ = {delta}: speed against Kelvin, %"), d, pct);
    }
    let m = RingModel::standard();
    assert_eq!(m.fit_points(20.0), 16);
    assert_eq!(m.fit_points(1.6), 52);
    assert_eq!(m.fit_points(2.0 * m.radius), 424);
}

#[test]
fn tilt_along_the_braid_family() {
    // `cohesion orbit-family --model 3d --from 1,1,0 --points 100 --transverse` (the
    // default family options, as `cohesion demo` runs it).
    use cohesion_studies::orbit::{
        FamilyOptions, family_model, transverse_family, transverse_summary,
    };
    let o = FamilyOptions::default();
    let f = family_model(ModelKind::ThreeD, [1.0, 1.0, 0.0], &o).unwrap();
    let t = transverse_family(&f.members, o.rtol).unwrap();
    let s = transverse_summary(&t);
    assert_eq!(f.members.len(), 77);
    assert!(t.iter().all(|o| o.verdict == "neutral"), "{s:?}");
    // μ⊥ = 1 to 1e-10 (reversibility forces μ⊥ = ±1: the deviation is the
    // integration's error, bounded, not pinned to its digits).
    assert!(s.worst < 1e-10, "{s:?}");
    shown("least precession", s.precession[0], "-3.79");
    shown("largest precession", s.precession[1], "14.42");
    // The sign change of s along the family, by linear interpolation in u.
    let pts: Vec<(f64, f64)> = f
        .members
        .iter()
        .zip(&t)
        .map(|(m, o)| (m.u, o.precession.unwrap()))
        .collect();
    let w = pts.windows(2).find(|w| w[0].1 * w[1].1 <= 0.0).unwrap();
    let u0 = w[0].0 - w[0].1 * (w[1].0 - w[0].0) / (w[1].1 - w[0].1);
    shown("s changes sign at u", u0, "-0.55");
}

#[test]
fn nonplanar_slice_fractions() {
    // `cohesion phase --nonplanar --dx=-3:3:101 --dy=-3:3:101 --dalpha=-15 --dbeta=-15`.
    use cohesion_studies::sweep::{
        Axis, Discard, NonPlanarSlice, SliceParameter, SweepOptions, sweep_nonplanar,
    };
    let slice = NonPlanarSlice {
        dx: SliceParameter::Grid(Axis::new(-3.0, 3.0, 101)),
        dy: SliceParameter::Grid(Axis::new(-3.0, 3.0, 101)),
        dz: 0.0,
        dalpha_deg: SliceParameter::Value(-15.0),
        dbeta_deg: SliceParameter::Value(-15.0),
    };
    let p = slice.points().unwrap();
    let r = sweep_nonplanar(
        &p,
        &ClassifyOptions::default(),
        &SweepOptions::default(),
        &cohesion_studies::Silent,
        &Discard,
    )
    .unwrap();
    let counts = classified(&r.items);
    let frac = |c: &str| fraction(&counts, c);
    for (c, w) in [
        ("divergence", "0.489"),
        ("relative-periodic", "0.365"),
        ("collision", "0.112"),
        ("complex-relative-periodic", "0.025"),
        ("braid", "0.006"),
        ("complex-braid", "0.001"),
        ("overlap", "0.002"),
        ("bounded", "0.0002"),
    ] {
        shown(&format!("slice fraction {c}"), frac(c), w);
    }
    assert_eq!(counts.classes.len(), 8, "{counts:?}");
}

/// The class counts of a sweep ([`ClassCounts::of`]), every point classified.
fn classified<P, R: cohesion_studies::sweep::Classified>(
    items: &[cohesion_studies::sweep::SweepItem<P, R>],
) -> ClassCounts {
    let counts = ClassCounts::of(items);
    assert_eq!(counts.failed, 0, "{counts:?}");
    counts
}

/// The fraction of the points in the class named `name` (its CSV token).
fn fraction(counts: &ClassCounts, name: &str) -> f64 {
    let n: usize = counts
        .classes
        .iter()
        .filter(|(c, _)| c.as_str() == name)
        .map(|(_, n)| n)
        .sum();
    n as f64 / counts.total as f64
}

#[test]
fn ring_diagram_fractions() {
    // `cohesion phase --model ring|3d --dtheta 0 --dx=-3:3:41 --dy=-3:3:41`.
    use cohesion_studies::sweep::{Axis, Discard, PlanarGrid, SweepOptions, sweep_planar};
    let p = PlanarGrid {
        dx: Axis::new(-3.0, 3.0, 41),
        dy: Axis::new(-3.0, 3.0, 41),
        dtheta: vec![0.0],
    }
    .points()
    .unwrap();
    let fractions = |model| {
        let r = sweep_planar(
            model,
            &p,
            &ClassifyOptions::default(),
            &SweepOptions::default(),
            &cohesion_studies::Silent,
            &Discard,
        )
        .unwrap();
        let counts = classified(&r.items);
        move |c: &str| fraction(&counts, c)
    };
    let ring = fractions(ModelKind::Ring);
    for (c, w) in [
        ("divergence", "0.659"),
        ("oscillatory", "0.245"),
        ("collision", "0.064"),
        ("following", "0.024"),
        ("overlap", "0.008"),
    ] {
        shown(&format!("ring fraction {c}"), ring(c), w);
    }
    let swimmers = fractions(ModelKind::ThreeD);
    shown(
        "3d braid + complex braid",
        swimmers("braid") + swimmers("complex-braid"),
        "0.640",
    );
    shown("3d collision", swimmers("collision"), "0.104");
}
