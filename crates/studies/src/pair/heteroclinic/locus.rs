//! The equilibria a connection starts from and arrives at: points of the Δθ = 0
//! locus by Newton's method on G(Δx, Δy) = F_θ(Δx, Δy, 0), their saddle test, and
//! the target's projection rows for the boundary conditions.

use cohesion_analysis::{AnalysisError, real_eigenpairs};
use cohesion_model::nalgebra::DMatrix;
use cohesion_model::{AlignedEquilibria, Jacobian, Map, ModelKind, PairModel};

use super::types::SourceCurve;
use crate::error::{Result, StudyError};
use crate::pair::boundary::{BoundaryOptions, compute};

/// The equilibrium of the locus at (x, Δy) with x > 0, by Newton in x.
fn locus_point<P: PairModel + Jacobian>(pair: P, dy: f64, x_guess: f64) -> Result<[f64; 2]> {
    let g = AlignedEquilibria::new(pair);
    let mut x = x_guess;
    for _ in 0..60 {
        let (mut v, mut j) = ([0.0], [0.0; 2]);
        g.eval(&[x, dy], &mut v);
        g.jacobian(&[x, dy], &mut j);
        let step = v[0] / j[0];
        x -= step.clamp(-0.5 * x.abs().max(0.1), 0.5 * x.abs().max(0.1));
        if step.abs() <= 1e-11 * (1.0 + x.abs()) {
            return Ok([x, dy]);
        }
    }
    Err(StudyError::failed(
        "source equilibrium",
        format!("no equilibrium of the locus found near Δy = {dy}"),
    ))
}

/// The equilibrium of the locus at Δx = s near Δy ≈ y_guess, by Newton in Δy.
fn locus_at_x<P: PairModel + Jacobian>(pair: P, s: f64, y_guess: f64) -> Option<[f64; 2]> {
    let g = AlignedEquilibria::new(pair);
    let mut y = y_guess;
    for _ in 0..60 {
        let (mut v, mut j) = ([0.0], [0.0; 2]);
        g.eval(&[s, y], &mut v);
        g.jacobian(&[s, y], &mut j);
        let step = v[0] / j[1];
        if !step.is_finite() {
            return None;
        }
        y -= step.clamp(-0.25, 0.25);
        // Quadratic convergence: after a step of 1e-11 the error is far below rounding
        // (a stricter test can stall on the rounding noise of G at large separation).
        if step.abs() <= 1e-11 * (1.0 + y.abs()) {
            return Some([s, y]);
        }
    }
    None
}

/// ∂F/∂q at `q` as a 3 × 3 matrix.
pub(super) fn jacobian<P: Jacobian>(pair: &P, q: &[f64]) -> DMatrix<f64> {
    let mut flat = [0.0; 9];
    pair.jacobian(0.0, &q[..3], &mut flat);
    DMatrix::from_column_slice(3, 3, &flat)
}

/// A target equilibrium and its projection rows, as the analysis crate wants them.
pub(super) type TargetResult = std::result::Result<(Vec<f64>, DMatrix<f64>), AnalysisError>;

/// The target on `curve` at parameter `s[0]` (Δx on the boundary, Δy on the line)
/// and the left eigenvectors of its unstable and zero eigenvalues (rows 0 and 1).
pub(super) fn target_fn<P: PairModel + Jacobian>(
    pair: P,
    curve: SourceCurve,
    y_guess: std::cell::Cell<f64>,
) -> impl Fn(&[f64]) -> TargetResult {
    move |s: &[f64]| {
        let p = match curve {
            SourceCurve::Boundary => {
                locus_at_x(pair, s[0], y_guess.get()).ok_or(AnalysisError::BadOption {
                    name: "target on the locus",
                    value: s[0],
                    reason: "no equilibrium of the locus found at this Δx",
                })?
            }
            SourceCurve::InLine => [0.0, s[0]],
        };
        y_guess.set(p[1]);
        let pb = vec![p[0], p[1], 0.0];
        let pairs = real_eigenpairs(&jacobian(&pair, &pb).transpose())?;
        let l = DMatrix::from_rows(&[pairs[0].1.transpose(), pairs[1].1.transpose()]);
        Ok((pb, l))
    }
}

/// Only the centre (zero-eigenvalue) row of the target's projection: which target.
pub(super) fn centre_target<P: PairModel + Jacobian>(
    pair: P,
    curve: SourceCurve,
    y_guess: std::cell::Cell<f64>,
) -> impl Fn(&[f64]) -> TargetResult {
    let full = target_fn(pair, curve, y_guess);
    move |s: &[f64]| {
        let (pb, l) = full(s)?;
        Ok((pb, l.rows(1, 1).into_owned()))
    }
}

/// The equilibrium at Δy on `curve` and, if it is not a real saddle (λ, 0, −λ), why.
pub(super) fn source_on<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy: f64,
) -> Result<([f64; 3], Option<String>)> {
    let pa = match curve {
        SourceCurve::InLine => [0.0, dy, 0.0],
        SourceCurve::Boundary => {
            let opts = BoundaryOptions {
                max_separation: (dy + 1.0).max(2.0),
            };
            let b = compute(model, pair, &opts)?;
            let br = b.branch_one()?;
            if dy <= br.start[1] {
                return Err(StudyError::invalid(
                    "dy",
                    dy,
                    format!(
                        "above the branch point Δy* = {:.6} (the locus has no equilibrium below it in the first quadrant)",
                        br.start[1]
                    ),
                ));
            }
            let guess = br
                .points
                .iter()
                .min_by(|a, b| (a.dy - dy).abs().total_cmp(&(b.dy - dy).abs()))
                .map_or(2.0 * dy, |p| p.dx);
            let p = locus_point(pair, dy, guess)?;
            [p[0], p[1], 0.0]
        }
    };
    let mut flat = [0.0; 9];
    pair.jacobian(0.0, &pa, &mut flat);
    let st = cohesion_analysis::stability(&flat, 3, 1e-9)?;
    let saddle = st.class == "saddle" && st.imaginary == 0;
    let why = (!saddle).then(|| {
        let ev: Vec<String> = st
            .eigenvalues
            .iter()
            .map(|e| format!("{:.4}{:+.4}i", e[0], e[1]))
            .collect();
        format!(
            "the equilibrium ({:.6}, {:.6}, 0) on the {curve} curve is a {} (eigenvalues {}): it has no one-dimensional unstable manifold",
            pa[0],
            pa[1],
            st.class,
            ev.join(", ")
        )
    });
    Ok((pa, why))
}

/// The Δy where `curve` starts in the first quadrant: the start of branch I, or 0.
pub(super) fn curve_start<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy_max: f64,
) -> Result<f64> {
    Ok(match curve {
        SourceCurve::InLine => 0.0,
        SourceCurve::Boundary => {
            let opts = BoundaryOptions {
                max_separation: dy_max + 1.0,
            };
            compute(model, pair, &opts)?.branch_one()?.start[1]
        }
    })
}
