//! The edge of the cohesive set of the Δθ = 0 diagram, by bisection on the classifier:
//! the boundary of unequal swimmers, whose Δθ = 0 curve F_θ = 0 is not a set of
//! relative equilibria (for identical swimmers it is, and [`super::boundary`]
//! continues it).
//!
//! For each Δy of the list and each side s = ±1, the classes of (s·k·`step`, Δy, 0),
//! k = 0, 1, …, are scanned outwards to `max_dx` until the first cohesive point
//! (`MotionClass::is_cohesive`) followed by a divergence; the pair brackets the edge,
//! which is bisected (Δx at the midpoint classified, the cohesive or diverging end
//! moved) until the bracket is at most `tol` wide. Bisection converges for any class
//! map with a single change in the bracket (e.g. Press et al., *Numerical Recipes*,
//! 3rd ed., §9.1); a midpoint of another class (collision, undetermined) stops it with
//! the bracket reached, said in the point's `note`. Both sides are computed: the
//! mirror M maps Δx → −Δx only together with Δθ → −Δθ, which is Δθ = 0 again, so the
//! sides agree, and computing both checks it rather than assuming it.

use cohesion_model::ModelKind;

use crate::classify::{ClassifyOptions, MotionClass, classify_model};
use crate::error::{Result, StudyError, positive};

/// Options of [`cohesion_edge`].
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EdgeOptions {
    /// The Δy values.
    pub dy: Vec<f64>,
    /// Scan step in Δx.
    pub step: f64,
    /// Scan to |Δx| = this.
    pub max_dx: f64,
    /// Width of the final bracket.
    pub tol: f64,
    /// The classifier (with swimmer 2's ratios, `pair`).
    pub classify: ClassifyOptions,
}

impl Default for EdgeOptions {
    fn default() -> Self {
        EdgeOptions {
            dy: vec![1.0, 2.0, 3.0],
            step: 0.1,
            max_dx: 10.0,
            tol: 1e-6,
            classify: ClassifyOptions::default(),
        }
    }
}

/// One point of the edge.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EdgePoint {
    /// Δy.
    pub dy: f64,
    /// The side, +1 (Δx > 0) or −1.
    pub side: i8,
    /// The edge: the middle of the final bracket.
    pub dx: f64,
    /// The final bracket [cohesive end, diverging end].
    pub bracket: [f64; 2],
    /// The class at the cohesive end.
    pub inner: MotionClass,
    /// Empty, or why the bisection stopped before `tol`.
    pub note: String,
}

/// The edge of the cohesive set at each Δy and side (module doc); a (Δy, side) with
/// no cohesive point followed by a divergence within `max_dx` has no point.
pub fn cohesion_edge(model: ModelKind, o: &EdgeOptions) -> Result<Vec<EdgePoint>> {
    positive("step", o.step)?;
    positive("max_dx", o.max_dx)?;
    positive("tol", o.tol)?;
    o.classify.validate()?;
    crate::classify::check_pair_model(model, o.classify.pair)?;
    let mut out = Vec::new();
    for &dy in &o.dy {
        crate::error::finite("dy", dy)?;
        for side in [1i8, -1] {
            if let Some(p) = side_edge(model, dy, side, o)? {
                out.push(p);
            }
        }
    }
    Ok(out)
}

fn side_edge(model: ModelKind, dy: f64, side: i8, o: &EdgeOptions) -> Result<Option<EdgePoint>> {
    let class = |x: f64| classify_model(model, [x, dy, 0.0], &o.classify).map(|c| c.class);
    let s = f64::from(side);
    let steps = (o.max_dx / o.step).floor() as usize;
    let mut previous = class(0.0)?;
    for k in 1..=steps {
        let x = s * k as f64 * o.step;
        let c = class(x)?;
        if previous.is_cohesive() && c == MotionClass::Divergence {
            return bisect(class, dy, side, [x - s * o.step, x], previous, o.tol).map(Some);
        }
        previous = c;
    }
    Ok(None)
}

fn bisect(
    class: impl Fn(f64) -> Result<MotionClass>,
    dy: f64,
    side: i8,
    [mut lo, mut hi]: [f64; 2],
    mut inner: MotionClass,
    tol: f64,
) -> Result<EdgePoint> {
    let mut note = String::new();
    while (hi - lo).abs() > tol {
        let mid = 0.5 * (lo + hi);
        match class(mid)? {
            MotionClass::Divergence => hi = mid,
            c if c.is_cohesive() => (lo, inner) = (mid, c),
            c => {
                note = format!(
                    "stopped at a bracket of {:.1e}: {c} at Δx = {mid}",
                    (hi - lo).abs()
                );
                break;
            }
        }
    }
    if !lo.is_finite() {
        return Err(StudyError::invalid("dy", dy, "finite"));
    }
    Ok(EdgePoint {
        dy,
        side,
        dx: 0.5 * (lo + hi),
        bracket: [lo, hi],
        inner,
        note,
    })
}
