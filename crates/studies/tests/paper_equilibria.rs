//! Relative equilibria and the cohesion boundary against Mabrouk & Floryan,
//! arXiv 2404.13152:
//! * §III.B/C: the facing equilibrium at the root of 2Δy = (Δy² − 1)² (3D, "≈ 1.684";
//!   found here by bisection) and at √2 (2D); its eigenvalue along the co-linear line
//!   is the derivative of the paper's approach rate, −2 + 4Δy/(Δy² − 1)² (3D) and
//!   −2 + 2/(Δy² − 1) (2D);
//! * eqs. (13)–(14): every continued point of the locus satisfies the paper's
//!   implicit equation (written here from the paper);
//! * the asymptotic slopes |Δy|/|Δx| = 1/2 (3D) and 1/√3 (2D), checked at |Δy| = 50;
//! * the branch points on the co-linear line solve the paper's equation in the limit
//!   Δx → 0, 2/y^p = 1/(1 − y)^p + 1/(1 + y)^p (bisection; 2D: exactly 1/√3);
//! * reversibility pairs the eigenvalues at symmetric equilibria as ±λ, and a curve of
//!   equilibria has a zero eigenvalue.

use cohesion_model::{Kernel2d, Kernel3d, ModelKind};
use cohesion_studies::pair::BoundaryOptions;
use cohesion_studies::pair::boundary::boundary;
use cohesion_studies::pair::equilibria::find;

mod common;
use common::bisect;

#[test]
fn facing_equilibria_to_full_precision() {
    let y3 = bisect(|y| 2.0 * y - (y * y - 1.0).powi(2), 1.0 + 1e-9, 2.0);
    let y2 = 2f64.sqrt();
    for (model, y, slope) in [
        (
            ModelKind::ThreeD,
            y3,
            4.0 / (y3 * y3 - 1.0).powi(2) - 16.0 * y3 * y3 / (y3 * y3 - 1.0).powi(3),
        ),
        (ModelKind::TwoD, y2, -4.0 * y2 / (y2 * y2 - 1.0).powi(2)),
    ] {
        let list = if model == ModelKind::ThreeD {
            find::<Kernel3d>(model).unwrap()
        } else {
            find::<Kernel2d>(model).unwrap()
        };
        let facing: Vec<_> = list.iter().filter(|e| e.kind == "facing").collect();
        assert_eq!(facing.len(), 1, "{model}: {facing:?}");
        let e = facing[0];
        assert!(e.isolated);
        assert!(
            (e.state[1] - y).abs() < 4.0 * f64::EPSILON * y,
            "{model}: {} vs {y}",
            e.state[1]
        );
        assert!(e.state[0].abs() < 1e-14);
        assert!(e.residual < 1e-13);
        // The eigenvalue along the co-linear line is d/dΔy of the paper's approach rate.
        assert!(
            e.eigenvalues
                .iter()
                .any(|z| (z[0] - slope).abs() < 1e-9 * slope.abs() && z[1] == 0.0),
            "{model}: eigenvalues {:?}, along-line {slope}",
            e.eigenvalues
        );
        // Its time-reversal image (facing away) has the negated eigenvalues.
        let away = list
            .iter()
            .find(|e| e.kind == "facing_away")
            .expect("facing-away equilibrium");
        assert!((away.state[1] + y).abs() < 1e-12);
        for (a, b) in away.eigenvalues.iter().zip(e.eigenvalues.iter().rev()) {
            assert!((a[0] + b[0]).abs() < 1e-9 * b[0].abs().max(1.0));
        }
        // No other isolated equilibria in the searched box.
        assert!(list.iter().all(|e| e.kind != "other"), "{model}: {list:?}");
    }
}

fn paper_residual(p: i32, dx: f64, dy: f64) -> (f64, f64) {
    let r0 = (dx * dx + dy * dy).sqrt().powi(p);
    let rm = (dx * dx + (dy - 1.0).powi(2)).sqrt().powi(p);
    let rp = (dx * dx + (dy + 1.0).powi(2)).sqrt().powi(p);
    let terms = [2.0 * dx / r0, dx / rm, dx / rp];
    (
        terms[0] - terms[1] - terms[2],
        terms.iter().map(|t| t.abs()).sum(),
    )
}

fn check_boundary(model: ModelKind, p: i32, slope: f64, y_star: f64) {
    let b = boundary(
        model,
        &BoundaryOptions {
            max_separation: 50.0,
        },
    )
    .unwrap();
    assert_eq!(b.branches.len(), 4);
    let names: Vec<&str> = b.branches.iter().map(|x| x.name.as_str()).collect();
    assert_eq!(names, ["I", "II", "III", "IV"]);
    for bp in &b.branch_points {
        assert!(
            bp[0].abs() < 1e-12,
            "branch point off the co-linear line: {bp:?}"
        );
        assert!(
            (bp[1].abs() - y_star).abs() < 1e-10,
            "{model}: branch point {} vs {y_star}",
            bp[1]
        );
    }
    for br in &b.branches {
        assert!(br.points.len() > 20);
        for q in &br.points[1..] {
            let (r, scale) = paper_residual(p, q.dx, q.dy);
            assert!(
                r.abs() < 1e-10,
                "{model} branch {}: residual {r} at ({}, {})",
                br.name,
                q.dx,
                q.dy
            );
            assert!(
                r.abs() < 1e-7 * scale,
                "{model} branch {}: relative residual {} at ({}, {})",
                br.name,
                r / scale,
                q.dx,
                q.dy
            );
            // Reversible pairing (λ, 0, −λ) along the locus.
            let e = &q.eigenvalues;
            let big = e[0][0].abs().max(1e-300);
            assert!(
                e[1][0].abs() < 1e-9 * big.max(1.0)
                    && (e[0][0] + e[2][0]).abs() < 1e-8 * big.max(1.0),
                "{e:?}"
            );
        }
        let last = br.points.last().unwrap();
        assert!(
            (last.dy.abs() - 50.0).abs() < 1e-9,
            "ends at |Δy| = 50: {}",
            last.dy
        );
        assert!(br.end_separation >= 50.0);
        assert!(
            (br.end_slope - slope).abs() < 1e-3,
            "{model} branch {}: slope {} vs {slope}",
            br.name,
            br.end_slope
        );
    }
}

#[test]
fn boundary_3d_satisfies_eq13_with_slope_one_half() {
    let y_star = bisect(
        |y| 2.0 / y.powi(3) - 1.0 / (1.0 - y).powi(3) - 1.0 / (1.0 + y).powi(3),
        0.3,
        0.9,
    );
    check_boundary(ModelKind::ThreeD, 3, 0.5, y_star);
}

#[test]
fn boundary_2d_satisfies_eq14_with_slope_one_over_root3() {
    // 2/y² = 1/(1 − y)² + 1/(1 + y)² has the root y² = 1/3 exactly.
    check_boundary(ModelKind::TwoD, 2, 1.0 / 3f64.sqrt(), 1.0 / 3f64.sqrt());
}
