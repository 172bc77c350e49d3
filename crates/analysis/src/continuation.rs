//! Pseudo-arclength continuation of a curve of solutions of an underdetermined
//! system G(x) = 0, G: ℝⁿ → ℝⁿ⁻¹ (Keller's method).
//!
//! References: H. B. Keller, "Numerical solution of bifurcation and nonlinear
//! eigenvalue problems", in *Applications of Bifurcation Theory*, Academic Press
//! 1977, pp. 359–384; E. L. Allgower & K. Georg, *Introduction to Numerical
//! Continuation Methods*, SIAM 2003, ch. 2 (predictor–corrector), §5.2 (orientation),
//! ch. 8 (branch points and the bifurcation equation); E. J. Doedel, AUTO manual, on
//! test functions for folds and branch points.
//!
//! # The method
//! * Tangent: the unit null vector of J = DG at the start (SVD), oriented along a
//!   user direction; afterwards τ solves the bordered system [J; tᵀ] τ = eₙ with the
//!   previous tangent t and is normalised, so that t·τ > 0: the orientation is kept,
//!   also through branch points.
//! * Predictor x + h t; corrector: Newton on [G(y); tᵀ(y − x) − h] = 0.
//! * Step control: a step whose corrector fails, wanders farther than h/2 from the
//!   predictor, or turns the tangent by more than `max_turn`, is retried with h/2;
//!   after an easy step (≤ 3 corrector iterations) h grows by 1.5, up to `max_step`.
//! * Test functions, evaluated at every accepted point and located by Brent's method
//!   on the arclength of the step (each evaluation a corrector solve):
//!   branch points by the sign of det[J; tᵀ] (Allgower–Georg, Thm 8.1.14: it changes
//!   at a simple bifurcation point), folds with respect to coordinate k by the sign of
//!   the tangent component τₖ, and the exit through a bound of the box. Near a
//!   branch point the corrector's bordered matrix is nearly singular and Newton's
//!   method converges only linearly (Decker & Kelley 1980), so the test functions
//!   inside a step use a corrector with more iterations that accepts a residual
//!   below √tol, and det[J; tᵀ] is located on the secant between the two accepted
//!   points that bracket its sign change (Allgower–Georg §8.1: the secant passes
//!   within O(h²) of the branch point; the caller refines it on a regular defining
//!   system). A sign change of τₖ below 10⁻⁹ at both ends is rounding on a curve
//!   lying in xₖ = const (a family at a fixed parameter), not a fold.
//! * Stops on leaving the bounding box (exactly on the bound), on the maximum
//!   arclength or number of points, or when the step falls below `min_step`.
//!
//! [`branch_directions`] solves the algebraic bifurcation equation at a simple
//! branch point for the two tangents, for branch switching (Allgower–Georg, §8.3).

use cohesion_model::Map;
use nalgebra::{DMatrix, DVector, Matrix2, SymmetricEigen};

use crate::brent::brent_root;
pub use crate::curve::{
    ContinuationOptions, ContinuationStop, Curve, CurvePoint, SpecialKind, SpecialPoint,
};
use crate::error::AnalysisError;
use crate::linalg::{bordered, jacobian_matrix, null_vector, solve};
use crate::newton::{NewtonOptions, newton_report};
use crate::solver::{Solver, run};

/// Below this, a tangent component changing sign is rounding, not a fold.
const FOLD_NOISE: f64 = 1e-9;

/// The corrector's system: G(y) = 0 and tᵀ(y − x) = σ.
struct Arclength<'a, M: ?Sized> {
    map: &'a M,
    x: &'a DVector<f64>,
    t: &'a DVector<f64>,
    sigma: f64,
}

impl<M: Map + ?Sized> Map for Arclength<'_, M> {
    fn inputs(&self) -> usize {
        self.map.inputs()
    }
    fn outputs(&self) -> usize {
        self.map.inputs()
    }
    fn eval(&self, y: &[f64], g: &mut [f64]) {
        let m = self.map.outputs();
        self.map.eval(y, &mut g[..m]);
        g[m] = (0..y.len())
            .map(|i| self.t[i] * (y[i] - self.x[i]))
            .sum::<f64>()
            - self.sigma;
    }
    fn jacobian(&self, y: &[f64], jac: &mut [f64]) {
        let (m, n) = (self.map.outputs(), self.map.inputs());
        let mut j = vec![0.0; m * n];
        self.map.jacobian(y, &mut j);
        for c in 0..n {
            jac[c * n..c * n + m].copy_from_slice(&j[c * m..(c + 1) * m]);
            jac[c * n + m] = self.t[c];
        }
    }
}

/// The pseudo-arclength continuation as a [`Solver`]: one iteration, one accepted
/// point.
pub struct PseudoArclength {
    opts: ContinuationOptions,
    h: f64,
}

/// State of [`PseudoArclength`].
pub struct CurveState {
    curve: Curve,
    x: DVector<f64>,
    t: DVector<f64>,
}

struct Corrected {
    y: DVector<f64>,
    tangent: DVector<f64>,
    det: f64,
    iterations: usize,
}

impl PseudoArclength {
    fn newton_options(&self) -> NewtonOptions {
        NewtonOptions {
            residual_tol: self.opts.tol,
            max_iter: self.opts.corrector_iterations,
            ..NewtonOptions::default()
        }
    }

    /// Predictor–corrector from (x, t) over arclength σ; `None` if it fails.
    fn correct<M: Map + ?Sized>(
        &self,
        map: &M,
        x: &DVector<f64>,
        t: &DVector<f64>,
        sigma: f64,
    ) -> Option<Corrected> {
        self.correct_with(map, x, t, sigma, false)
    }

    /// The corrector for evaluating test functions inside an accepted step. At a
    /// branch point the bordered matrix [J; tᵀ] is singular, so Newton's method
    /// converges there only linearly (rate ½; Decker & Kelley, SIAM J. Numer. Anal.
    /// 17 (1980) 465–471): the iteration limit is raised and the last iterate is
    /// accepted once its residual is below √tol, so that Brent's method sees a
    /// continuous test function up to the branch point (the point itself is then
    /// refined on a regular defining system by the caller).
    fn correct_loose<M: Map + ?Sized>(
        &self,
        map: &M,
        x: &DVector<f64>,
        t: &DVector<f64>,
        sigma: f64,
    ) -> Option<Corrected> {
        self.correct_with(map, x, t, sigma, true)
    }

    fn correct_with<M: Map + ?Sized>(
        &self,
        map: &M,
        x: &DVector<f64>,
        t: &DVector<f64>,
        sigma: f64,
        loose: bool,
    ) -> Option<Corrected> {
        let sys = Arclength { map, x, t, sigma };
        let guess = x + t * sigma;
        let mut nopts = self.newton_options();
        if loose {
            nopts.max_iter = nopts.max_iter.max(60);
        }
        let rep = newton_report(&sys, guess.as_slice(), nopts).ok()?;
        let accepted = rep.stop.converged() || (loose && rep.residual() < self.opts.tol.sqrt());
        if !accepted {
            return None;
        }
        let y = DVector::from_vec(rep.x);
        if (&y - &guess).norm() > 0.5 * sigma.abs() + 10.0 * self.opts.tol {
            return None;
        }
        let j = jacobian_matrix(map, y.as_slice());
        let det = bordered(&j, t).determinant();
        let mut e = DVector::zeros(y.len());
        e[y.len() - 1] = 1.0;
        // At a branch point the bordered matrix is singular and the tangent undefined:
        // keep the previous one there.
        let tangent = solve(&bordered(&j, t), &e).map_or_else(|| t.clone(), |v| v.normalize());
        Some(Corrected {
            y,
            tangent,
            det,
            iterations: rep.iterations,
        })
    }

    /// The located special point at arclength σ of the step (x, t) → y of length h:
    /// the (loose) corrector's point, or for a branch point, where the corrector
    /// may fail on the singular bordered matrix, the point of the secant from x to y
    /// (Allgower–Georg §8.1: the sign change of det[J; tᵀ] between two points of the
    /// curve brackets the branch point; the secant passes within O(h²) of it, and
    /// the caller refines it on a regular defining system).
    fn special_point<M: Map + ?Sized>(
        &self,
        map: &M,
        x: &DVector<f64>,
        t: &DVector<f64>,
        y: &DVector<f64>,
        (sigma, h): (f64, f64),
        kind: SpecialKind,
    ) -> Option<DVector<f64>> {
        match self.correct_loose(map, x, t, sigma) {
            Some(cc) => Some(cc.y),
            None if kind == SpecialKind::BranchPoint => Some(secant(x, y, sigma / h)),
            None => None,
        }
    }

    fn tests(&self, y: &DVector<f64>, tangent: &DVector<f64>, det: f64) -> Vec<(SpecialKind, f64)> {
        let mut v = Vec::new();
        if self.opts.branch_points {
            v.push((SpecialKind::BranchPoint, det));
        }
        for &k in &self.opts.fold_coordinates {
            v.push((SpecialKind::Fold { coordinate: k }, tangent[k]));
        }
        for (k, &lo) in self.opts.lower.iter().enumerate() {
            v.push((SpecialKind::Boundary { coordinate: k }, y[k] - lo));
        }
        for (k, &hi) in self.opts.upper.iter().enumerate() {
            v.push((SpecialKind::Boundary { coordinate: k }, hi - y[k]));
        }
        v
    }
}

impl<M: Map + ?Sized> Solver<M> for PseudoArclength {
    type State = CurveState;
    type Stop = ContinuationStop;

    // Long: predictor, corrector loop and step control of one pseudo-arclength step
    // (Keller), kept together so the step-size decisions read in order.
    fn next_iter(
        &mut self,
        map: &M,
        st: &mut CurveState,
    ) -> Result<Option<ContinuationStop>, AnalysisError> {
        let s0 = st.curve.points.last().map_or(0.0, |p| p.s);
        if s0 >= self.opts.max_arclength {
            return Ok(Some(ContinuationStop::MaxArclength));
        }
        let c = loop {
            let h = self
                .h
                .min(self.opts.max_arclength - s0)
                .max(self.opts.min_step);
            match self.correct(map, &st.x, &st.t, h) {
                Some(c) if c.tangent.dot(&st.t) >= self.opts.max_turn.cos() => {
                    break (c, h);
                }
                _ => {
                    self.h *= 0.5;
                    if self.h < self.opts.min_step {
                        return Ok(Some(ContinuationStop::StepTooSmall { s: s0 }));
                    }
                }
            }
        };
        let (c, h) = c;
        // Test functions: before and after the step.
        let prev = st.curve.points.last().expect("the start point is recorded");
        let before = self.tests(&st.x, &DVector::from_column_slice(&prev.tangent), prev.det);
        let after = self.tests(&c.y, &c.tangent, c.det);
        let mut found: Vec<(f64, SpecialKind)> = Vec::new();
        for (k, ((kind, a), (_, b))) in before.iter().zip(after.iter()).enumerate() {
            // A box test counts only on the way out: a start on the boundary (its
            // corrected μ a rounding error outside) does not end the curve.
            let entering = matches!(kind, SpecialKind::Boundary { .. }) && *a <= 0.0;
            // A fold is a transversal zero of τₖ; a sign change of τₖ at rounding
            // level is a curve lying in a hyperplane xₖ = const (a family of
            // solutions at a fixed parameter), not a fold.
            let noise =
                matches!(kind, SpecialKind::Fold { .. }) && a.abs().max(b.abs()) < FOLD_NOISE;
            if (*a > 0.0) != (*b > 0.0) && *a != 0.0 && !entering && !noise {
                let psi = |sigma: f64| -> f64 {
                    if *kind == SpecialKind::BranchPoint {
                        let z = secant(&st.x, &c.y, sigma / h);
                        return bordered(&jacobian_matrix(map, z.as_slice()), &st.t).determinant();
                    }
                    match self.correct_loose(map, &st.x, &st.t, sigma) {
                        Some(cc) => self.tests(&cc.y, &cc.tangent, cc.det)[k].1,
                        None => 0.0,
                    }
                };
                let sigma = brent_root(psi, 0.0, h, *a, *b, 1e-13 * h.max(1.0));
                found.push((sigma, *kind));
            }
        }
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        // The first exit through the box ends the curve there.
        if let Some(&(sigma, kind)) = found
            .iter()
            .find(|(_, k)| matches!(k, SpecialKind::Boundary { .. }))
        {
            for &(s2, k2) in found
                .iter()
                .filter(|(s2, k)| *s2 < sigma && !matches!(k, SpecialKind::Boundary { .. }))
            {
                if let Some(y) = self.special_point(map, &st.x, &st.t, &c.y, (s2, h), k2) {
                    st.curve.special.push(SpecialPoint {
                        kind: k2,
                        x: y.as_slice().to_vec(),
                        s: s0 + s2,
                    });
                }
            }
            let Some(cc) = self.correct(map, &st.x, &st.t, sigma) else {
                return Ok(Some(ContinuationStop::StepTooSmall { s: s0 }));
            };
            st.curve.points.push(CurvePoint {
                x: cc.y.as_slice().to_vec(),
                s: s0 + sigma,
                tangent: cc.tangent.as_slice().to_vec(),
                det: cc.det,
            });
            st.curve.special.push(SpecialPoint {
                kind,
                x: cc.y.as_slice().to_vec(),
                s: s0 + sigma,
            });
            return Ok(Some(ContinuationStop::LeftBox));
        }
        for &(sigma, kind) in &found {
            if let Some(y) = self.special_point(map, &st.x, &st.t, &c.y, (sigma, h), kind) {
                st.curve.special.push(SpecialPoint {
                    kind,
                    x: y.as_slice().to_vec(),
                    s: s0 + sigma,
                });
            }
        }
        st.curve.points.push(CurvePoint {
            x: c.y.as_slice().to_vec(),
            s: s0 + h,
            tangent: c.tangent.as_slice().to_vec(),
            det: c.det,
        });
        st.x = c.y;
        st.t = c.tangent;
        if c.iterations <= 3 {
            self.h = (self.h * 1.5).min(self.opts.max_step);
        } else if c.iterations >= 6 {
            self.h *= 0.7;
        }
        if s0 + h >= self.opts.max_arclength {
            return Ok(Some(ContinuationStop::MaxArclength));
        }
        Ok(None)
    }
}

/// The point x + θ (y − x) of the secant.
fn secant(x: &DVector<f64>, y: &DVector<f64>, theta: f64) -> DVector<f64> {
    x + (y - x) * theta
}

fn check_options(n: usize, opts: &ContinuationOptions) -> Result<(), AnalysisError> {
    for (name, v) in [
        ("step", opts.step),
        ("minimum step", opts.min_step),
        ("maximum step", opts.max_step),
        ("tolerance", opts.tol),
        ("maximum turn", opts.max_turn),
    ] {
        crate::error::positive(name, v)?;
    }
    for (name, b) in [("lower bounds", &opts.lower), ("upper bounds", &opts.upper)] {
        if !b.is_empty() && b.len() != n {
            return Err(AnalysisError::BadOption {
                name,
                value: b.len() as f64,
                reason: "need one bound per coordinate",
            });
        }
    }
    if let Some(&k) = opts.fold_coordinates.iter().find(|&&k| k >= n) {
        return Err(AnalysisError::BadOption {
            name: "fold coordinate",
            value: k as f64,
            reason: "out of range",
        });
    }
    Ok(())
}

/// Continues the solution curve of `map` (n unknowns, n − 1 equations) through `x0`
/// (a point on or near the curve) in the direction whose dot product with
/// `direction` is positive.
pub fn continue_curve<M: Map + ?Sized>(
    map: &M,
    x0: &[f64],
    direction: &[f64],
    opts: &ContinuationOptions,
) -> Result<Curve, AnalysisError> {
    let n = map.inputs();
    if map.outputs() + 1 != n {
        return Err(AnalysisError::DimensionMismatch {
            got: map.outputs(),
            expected: n - 1,
        });
    }
    if x0.len() != n || direction.len() != n {
        return Err(AnalysisError::DimensionMismatch {
            got: x0.len().min(direction.len()),
            expected: n,
        });
    }
    crate::error::check_finite(0.0, x0)?;
    check_options(n, opts)?;
    let d = DVector::from_column_slice(direction);
    let mut x = DVector::from_column_slice(x0);
    let mut t = null_vector(&jacobian_matrix(map, x0))?;
    if t.dot(&d) < 0.0 {
        t = -t;
    }
    // Bring the start onto the curve within the plane through x0 normal to t.
    let solver = PseudoArclength {
        opts: opts.clone(),
        h: opts.step,
    };
    let nopts = solver.newton_options();
    let start = newton_report(
        &Arclength {
            map,
            x: &x.clone(),
            t: &t,
            sigma: 0.0,
        },
        x0,
        NewtonOptions {
            max_iter: 50,
            ..nopts
        },
    )?;
    if !start.stop.converged() {
        return Err(AnalysisError::NewtonFailed {
            reason: format!("start point not on the curve: {:?}", start.stop),
            iterations: start.iterations,
            residual: start.residual(),
            x: start.x,
        });
    }
    x = DVector::from_vec(start.x);
    let j = jacobian_matrix(map, x.as_slice());
    let mut e = DVector::zeros(n);
    e[n - 1] = 1.0;
    if let Some(tt) = solve(&bordered(&j, &t), &e) {
        t = tt.normalize();
    }
    let det = bordered(&j, &t).determinant();
    let state = CurveState {
        curve: Curve {
            points: vec![CurvePoint {
                x: x.as_slice().to_vec(),
                s: 0.0,
                tangent: t.as_slice().to_vec(),
                det,
            }],
            special: Vec::new(),
            stop: ContinuationStop::MaxPoints,
        },
        x,
        t,
    };
    let mut solver = solver;
    let out = run(&mut solver, map, state, opts.max_points.saturating_sub(1))?;
    let mut curve = out.state.curve;
    curve.stop = out.stop.unwrap_or(ContinuationStop::MaxPoints);
    Ok(curve)
}

/// The two tangent directions of the curves crossing at a simple branch point `x`
/// of `map` (n unknowns, n − 1 equations), from the algebraic bifurcation equation
/// φᵀ G''(v, v) = 0 on the two-dimensional null space of J (Allgower–Georg, §8.3).
/// Second derivatives are central differences of the analytic Jacobian.
pub fn branch_directions<M: Map + ?Sized>(
    map: &M,
    x: &[f64],
) -> Result<[Vec<f64>; 2], AnalysisError> {
    let (m, n) = (map.outputs(), map.inputs());
    let j = jacobian_matrix(map, x);
    // Null space: the two right singular vectors of the padded square matrix with the
    // smallest singular values; left null vector: J's left singular vector of the
    // smallest singular value.
    let mut sq = DMatrix::zeros(n, n);
    sq.view_mut((0, 0), (m, n)).copy_from(&j);
    let svd = crate::linalg::svd(sq, false, true)?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]));
    let vt = svd.v_t.expect("V computed");
    let u = [vt.row(order[0]).transpose(), vt.row(order[1]).transpose()];
    let phi = if m == 0 {
        DVector::zeros(0)
    } else {
        let s2 = crate::linalg::svd(j.clone(), true, false)?;
        let k = (0..m)
            .min_by(|&a, &b| s2.singular_values[a].total_cmp(&s2.singular_values[b]))
            .expect("m > 0");
        s2.u.expect("U computed").column(k).into_owned()
    };
    let eps = 1e-5 * (1.0 + DVector::from_column_slice(x).norm());
    let second = |a: &DVector<f64>, b: &DVector<f64>| -> f64 {
        let xp: Vec<f64> = x
            .iter()
            .zip(b.iter())
            .map(|(xi, bi)| xi + eps * bi)
            .collect();
        let xm: Vec<f64> = x
            .iter()
            .zip(b.iter())
            .map(|(xi, bi)| xi - eps * bi)
            .collect();
        let d = (jacobian_matrix(map, &xp) - jacobian_matrix(map, &xm)) / (2.0 * eps);
        phi.dot(&(d * a))
    };
    let a = Matrix2::new(
        second(&u[0], &u[0]),
        second(&u[0], &u[1]),
        second(&u[1], &u[0]),
        second(&u[1], &u[1]),
    );
    let a = (a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let (mu, e) = (eig.eigenvalues, eig.eigenvectors);
    let (lo, hi) = if mu[0] < mu[1] { (0, 1) } else { (1, 0) };
    if !(mu[lo] < 0.0 && mu[hi] > 0.0) {
        return Err(AnalysisError::BadOption {
            name: "branch point",
            value: mu[lo] * mu[hi],
            reason: "the bifurcation equation has no two real roots: not a simple branch point",
        });
    }
    let dir = |sign: f64| -> Vec<f64> {
        let c = e.column(lo) * mu[hi].sqrt() + e.column(hi) * (sign * (-mu[lo]).sqrt());
        let v = &u[0] * c[0] + &u[1] * c[1];
        v.normalize().as_slice().to_vec()
    };
    Ok([dir(1.0), dir(-1.0)])
}
