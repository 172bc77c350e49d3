//! The source equilibrium and both branches of its unstable manifold.

use cohesion_model::{Jacobian, ModelKind, PairModel};

use super::branch::branch;
use super::locus::source_on;
use super::types::{Connection, SourceCurve};
use crate::error::{Result, StudyError, positive};

/// The source on `curve` (or, for `None`, on whichever curve has a saddle at Δy, the
/// boundary first).
fn source<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    dy: f64,
    curve: Option<SourceCurve>,
) -> Result<(SourceCurve, [f64; 3])> {
    if let Some(c) = curve {
        let (pa, why) = source_on(model, pair, c, dy)?;
        return match why {
            Some(why) => Err(StudyError::failed("source equilibrium", why)),
            None => Ok((c, pa)),
        };
    }
    let (pb, why_b) = source_on(model, pair, SourceCurve::Boundary, dy)?;
    if why_b.is_none() {
        return Ok((SourceCurve::Boundary, pb));
    }
    let (pl, why_l) = source_on(model, pair, SourceCurve::InLine, dy)?;
    if let Some(why_l) = why_l {
        return Err(StudyError::failed(
            "source equilibrium",
            format!(
                "no saddle at Δy = {dy} on either curve of the locus: {}; {why_l}",
                why_b.unwrap_or_default()
            ),
        ));
    }
    Ok((SourceCurve::InLine, pl))
}

/// Both branches of the unstable manifold of the equilibrium at Δy on `curve` (or, for
/// `None`, on whichever curve has a saddle there, the boundary first), refined where
/// they connect, with the ε/2 error estimate.
pub fn connections<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    dy: f64,
    curve: Option<SourceCurve>,
) -> Result<(SourceCurve, Vec<Connection>)> {
    positive("dy", dy)?;
    let (curve, pa) = source(model, pair, dy, curve)?;
    let mut out = Vec::new();
    for side in [1.0, -1.0] {
        let (mut c, tgt) = branch(pair, curve, pa, side, 1e-6)?;
        if let Some(t1) = tgt
            && let Ok((_, Some(t2))) = branch(pair, curve, pa, side, 5e-7)
        {
            c.error_estimate = Some(((t1[0] - t2[0]).powi(2) + (t1[1] - t2[1]).powi(2)).sqrt());
        }
        out.push(c);
    }
    Ok((curve, out))
}
