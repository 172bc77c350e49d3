//! Continuation of the persistent locus equilibria through the identical ratio 1
//! (`cohesion_studies::continuation`).
//!
//! Expected values from outside the code under test:
//! - the persistence table of docs/unequal.md (Lyapunov–Schmidt reduction,
//!   crates/studies/tests/persistence.rs): the branch of a persistent equilibrium in
//!   the ratio μ meets the family of identical equilibria at μ = 1 exactly, at the
//!   predicted point of the locus (Δθ = 0) — a branch point of the (q, μ) curve;
//! - along such a branch μ is monotone (the persistence theory makes q(μ) a smooth
//!   graph near μ = 1), so no fold may be reported; monotonicity is checked on the
//!   returned points themselves;
//! - at μ = 1 ± 0.01 the branch's points are compared with Newton's method on the
//!   perturbed field `PlanarPair::with_parameters` (its Jacobian by central
//!   differences here, not the continuation's dual numbers).

use cohesion_analysis::bifurcation::BifurcationKind;
use cohesion_analysis::{NewtonOptions, newton};
use cohesion_model::{Kernel, Kernel2d, Kernel3d, Map, ModelKind, PairParameters, PlanarPair};
use cohesion_studies::continuation::{ContinueOptions, PairBranch, continue_pair};
use cohesion_studies::pair::PairParameter;

use PairParameter::{LengthRatio, SpeedRatio};

/// The persistent locus points of docs/unequal.md (one sign of each).
const CASES: [(ModelKind, PairParameter, [f64; 2]); 4] = [
    (ModelKind::ThreeD, SpeedRatio, [0.455674281, 0.599080195]),
    (ModelKind::ThreeD, SpeedRatio, [0.756243823, 0.669460868]),
    (ModelKind::ThreeD, LengthRatio, [1.705799429, 1.014600871]),
    (ModelKind::TwoD, LengthRatio, [1.438963411, 1.011700828]),
];

fn branch(
    model: ModelKind,
    parameter: PairParameter,
    q: [f64; 2],
    from: f64,
    to: f64,
) -> PairBranch {
    let o = ContinueOptions {
        parameter,
        start: [q[0], q[1], 0.0],
        from,
        to,
        ..ContinueOptions::default()
    };
    continue_pair(model, &o).unwrap()
}

#[test]
fn each_persistent_branch_crosses_one_at_its_locus_point_without_folds() {
    for (model, parameter, q) in CASES {
        for (from, to) in [(1.05, 0.95), (0.95, 1.05)] {
            let b = branch(model, parameter, q, from, to);
            let what = format!("{model} {parameter:?} {q:?} from {from}");
            let pts = &b.branch.points;
            let mu: Vec<f64> = pts.iter().map(|p| p.parameter).collect();
            assert!(
                (mu[0] - from).abs() < 1e-12 && (mu[mu.len() - 1] - to).abs() < 1e-12,
                "{what}: {} … {} ({})",
                mu[0],
                mu[mu.len() - 1],
                b.stop
            );
            let sign = (to - from).signum();
            assert!(
                mu.windows(2).all(|w| (w[1] - w[0]) * sign > 0.0),
                "{what}: not monotone {mu:?}"
            );
            let folds = b.branch.of_kind(BifurcationKind::Fold);
            assert!(folds.is_empty(), "{what}: folds {folds:?}");
            let bp = b.branch.of_kind(BifurcationKind::BranchPoint);
            assert_eq!(
                bp.len(),
                1,
                "{what}: {:?}",
                b.branch.special().collect::<Vec<_>>()
            );
            assert!(
                (bp[0].parameter - 1.0).abs() < 1e-8,
                "{what}: {}",
                bp[0].parameter
            );
            let x = &bp[0].x;
            let d = (x[0] - q[0]).hypot(x[1] - q[1]).hypot(x[2]);
            assert!(
                d < 1e-6,
                "{what}: branch point at {x:?}, {d:e} from the table"
            );
        }
    }
}

/// The perturbed pair field with its Jacobian by central differences.
struct Perturbed<K: Kernel>(PlanarPair<K>);

impl<K: Kernel> Map for Perturbed<K> {
    fn inputs(&self) -> usize {
        3
    }
    fn outputs(&self) -> usize {
        3
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&self.0.field(&[x[0], x[1], x[2]]));
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        let h = 1e-7;
        for c in 0..3 {
            let (mut a, mut b) = ([x[0], x[1], x[2]], [x[0], x[1], x[2]]);
            a[c] += h;
            b[c] -= h;
            let (fa, fb) = (self.0.field(&a), self.0.field(&b));
            for r in 0..3 {
                jac[r + 3 * c] = (fa[r] - fb[r]) / (2.0 * h);
            }
        }
    }
}

fn newton_at<K: Kernel>(parameter: PairParameter, mu: f64, q: [f64; 2]) -> Vec<f64> {
    let p = match parameter {
        SpeedRatio => PairParameters::new(mu, 1.0),
        LengthRatio => PairParameters::new(1.0, mu),
    }
    .unwrap();
    let map = Perturbed(PlanarPair::<K>::with_parameters(p));
    newton(&map, &[q[0], q[1], 0.0], NewtonOptions::default())
        .unwrap()
        .x
}

#[test]
fn at_one_plus_minus_a_percent_the_branch_is_newtons_equilibrium() {
    for (model, parameter, q) in CASES {
        let b = branch(model, parameter, q, 1.01, 0.99);
        let pts = &b.branch.points;
        for p in [&pts[0], &pts[pts.len() - 1]] {
            let x = match model {
                ModelKind::TwoD => newton_at::<Kernel2d>(parameter, p.parameter, q),
                _ => newton_at::<Kernel3d>(parameter, p.parameter, q),
            };
            let d = (x[0] - p.x[0]).hypot(x[1] - p.x[1]).hypot(x[2] - p.x[2]);
            assert!(
                d < 1e-9,
                "{model} {parameter:?} at {}: branch {:?}, Newton {x:?}",
                p.parameter,
                p.x
            );
            assert!((p.parameter - 1.0).abs() > 0.0099, "{}", p.parameter);
        }
    }
}
