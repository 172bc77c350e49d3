//! Heteroclinic connections between the relative equilibria of the Δθ = 0 locus
//! (paper §III.B, Fig. 11b: they make up the top and bottom surfaces of the cohesive
//! volume).
//!
//! Every equilibrium p of the locus is a saddle with eigenvalues (λ, 0, −λ): the zero
//! eigenvalue is tangent to the locus, and the reversor R (whose fixed set contains p)
//! pairs λ with −λ. From the source p_a the two branches of the one-dimensional
//! unstable manifold start at p_a ± ε v_u (ε = 1e-6: the linear approximation's error
//! is O(ε²)) and are followed until they approach an equilibrium (|F| ≤ 1e-5 λ away
//! from p_a: rounding puts the computed branch a little off the target's stable
//! manifold, so it passes the target at a distance of about 1e-6 and would leave
//! again), collide or diverge. A branch that approaches the locus is refined by
//! shooting onto the stable manifold of the target with projection boundary
//! conditions (`cohesion_analysis::heteroclinic`, Beyn 1990). Reversibility makes the
//! unstable manifold of the locus coincide with its stable manifold (the connections
//! fill surfaces), so the unstable projection ℓ_u·(x(T) − p_b) vanishes for every
//! long flight: it is reported as the connection's defect, and the flight time is
//! fixed at the approach; the unknown is the target's position Δx_b along the locus,
//! from the centre projection ℓ_0·(x(T) − p_b) = 0 (ℓ: the target's left
//! eigenvectors of λ_b and 0). The error estimate compares the refined target for ε
//! and ε/2.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use cohesion_analysis::{
    ConnectionProblem, Dop853, IntegrateOptions, NewtonOptions, Sampling, integrate, newton,
    real_eigenpairs,
};
use cohesion_model::nalgebra::{DMatrix, DVector};
use cohesion_model::{
    AlignedEquilibria, Contact, Direction, EventFunction, Jacobian, Map, ModelKind, PairModel,
};
use plotters::style::RGBColor;

use cohesion_plot::chart::{Axes, Panel, Series, panels};

/// Arguments of `cohesion heteroclinic`.
#[derive(Clone, Debug, clap::Args)]
pub struct HeteroclinicArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Δy of the source equilibrium (on branch I of the boundary, first quadrant above
    /// the branch point; or on the in-line line).
    #[arg(long, default_value_t = 2.0)]
    pub dy: f64,
    /// The curve of equilibria the source lies on [default: the one with a saddle at
    /// --dy: the boundary for swimmers, the in-line line for rings].
    #[arg(long, value_enum)]
    pub curve: Option<SourceCurve>,
    /// Also continue the connection as the source moves along the locus, in this many steps.
    #[arg(long)]
    pub family: Option<usize>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
    /// Plot the connection(s) over the locus.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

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
    bail!("no equilibrium of the locus found near Δy = {dy}")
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

fn jacobian<P: Jacobian>(pair: &P, q: &[f64]) -> DMatrix<f64> {
    let mut flat = [0.0; 9];
    pair.jacobian(0.0, &q[..3], &mut flat);
    DMatrix::from_column_slice(3, 3, &flat)
}

struct Approach<'a, P> {
    from: &'a [f64],
    tol: f64,
    min_distance: f64,
    field: P,
}
impl<P: PairModel> EventFunction for Approach<'_, P> {
    fn name(&self) -> &str {
        "approach"
    }
    fn value(&self, _t: f64, x: &[f64]) -> f64 {
        let f = self.field.field(&[x[0], x[1], x[2]]);
        let fnorm = f.iter().map(|v| v * v).sum::<f64>().sqrt();
        let d = ((x[0] - self.from[0]).powi(2)
            + (x[1] - self.from[1]).powi(2)
            + (x[2] - self.from[2]).powi(2))
        .sqrt();
        (fnorm - self.tol).max(self.min_distance - d)
    }
    fn direction(&self) -> Direction {
        Direction::Decreasing
    }
}

/// One branch of the unstable manifold and, if it connects, the refined connection.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Connection {
    /// Source equilibrium (Δx, Δy, Δθ).
    pub from: [f64; 3],
    /// `+1` or `−1`: the side of the unstable eigenvector.
    pub side: f64,
    /// `"connection"`, `"collision"`, `"divergence"` or `"undetermined"`.
    pub outcome: String,
    /// Target equilibrium (refined).
    pub to: Option<[f64; 3]>,
    /// Unstable eigenvalue at the source.
    pub unstable_eigenvalue: f64,
    /// Stable eigenvalue at the target.
    pub stable_eigenvalue_at_target: Option<f64>,
    /// Residual of the refined connection: the larger of the centre projection (solved
    /// by Newton) and the unstable projection ℓ_u·(x(T) − p_b) (zero for a connection).
    pub residual: Option<f64>,
    /// |F| at both ends (source, target).
    pub end_field_norms: Option<[f64; 2]>,
    /// Flight time from the start to the truncation point.
    pub time: Option<f64>,
    /// Arclength of the path in the reduced space.
    pub length: Option<f64>,
    /// Distance of the truncation point from the target.
    pub end_distance: Option<f64>,
    /// |cos| of the angle between the arrival direction and the target's stable eigenvector.
    pub arrival_alignment: Option<f64>,
    /// Difference of the refined targets for ε and ε/2 (error estimate).
    pub error_estimate: Option<f64>,
    /// The path, (Δx, Δy, Δθ) samples.
    pub path: Vec<[f64; 3]>,
}

impl Connection {
    /// The outcome, with the target, flight time, residual and error estimate of a
    /// connection.
    pub fn describe(&self) -> String {
        let target = self.to.map_or(String::new(), |t| {
            format!(
                " to ({:.9}, {:.9}, {:.1e}), T = {:.6}, residual {:.1e}, error estimate {:.1e}",
                t[0],
                t[1],
                t[2],
                self.time.unwrap_or(f64::NAN),
                self.residual.unwrap_or(f64::NAN),
                self.error_estimate.unwrap_or(f64::NAN)
            )
        });
        format!("{}{target}", self.outcome)
    }
}

/// A target equilibrium and its projection rows, as the analysis crate wants them.
type TargetResult = Result<(Vec<f64>, DMatrix<f64>), cohesion_analysis::AnalysisError>;
/// One step of the connection family: the source's Δy and each side's outcome and target.
pub type FamilyRow = (f64, Vec<(String, Option<[f64; 3]>)>);

fn target_fn<P: PairModel + Jacobian>(
    pair: P,
    curve: SourceCurve,
    y_guess: std::cell::Cell<f64>,
) -> impl Fn(&[f64]) -> TargetResult {
    move |s: &[f64]| {
        let p = match curve {
            SourceCurve::Boundary => locus_at_x(pair, s[0], y_guess.get()).ok_or(
                cohesion_analysis::AnalysisError::BadOption {
                    name: "target on the locus",
                    value: s[0],
                    reason: "no equilibrium of the locus found at this Δx",
                },
            )?,
            SourceCurve::InLine => [0.0, s[0]],
        };
        y_guess.set(p[1]);
        let pb = vec![p[0], p[1], 0.0];
        let pairs = real_eigenpairs(&jacobian(&pair, &pb).transpose())?;
        // Left eigenvectors of the unstable and the zero eigenvalue: rows 0 and 1.
        let l = DMatrix::from_rows(&[pairs[0].1.transpose(), pairs[1].1.transpose()]);
        Ok((pb, l))
    }
}

/// Only the centre (zero-eigenvalue) row of the target's projection: which target.
fn centre_target<P: PairModel + Jacobian>(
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

fn branch<P: PairModel + Jacobian>(
    pair: P,
    curve: SourceCurve,
    pa: [f64; 3],
    side: f64,
    eps: f64,
) -> Result<(Connection, Option<[f64; 3]>)> {
    let field = pair;
    let pairs = real_eigenpairs(&jacobian(&pair, &pa))?;
    let (lambda, vu) = (pairs[0].0, pairs[0].1.clone() * side);
    let x0: Vec<f64> = (0..3).map(|i| pa[i] + eps * vu[i]).collect();
    let scale = pa[0].hypot(pa[1]);
    // Numerically a connection passes the target at the distance the errors allow
    // (~1e-6 here) and leaves again: the approach counts once |F| ≤ 1e-5 λ.
    let ev_app = Approach {
        from: &pa,
        tol: 1e-5 * lambda,
        min_distance: 0.02 * scale + 0.01,
        field,
    };
    let ev_col = cohesion_studies::classify::planar::CollisionEv(Contact::default(), field);
    let ev_far = cohesion_studies::classify::planar::DivergenceEv(3.0 * scale + 10.0, 2);
    let mut s = Dop853::with_tolerances(1e-12, 1e-14)?;
    let tmax = 200.0 / lambda.max(1e-3);
    let tr = integrate(
        &field,
        &mut s,
        0.0,
        &x0,
        tmax,
        &[&ev_app, &ev_col, &ev_far],
        IntegrateOptions {
            max_steps: 10_000_000,
            sampling: Sampling::Steps,
        },
    )?;
    let mut c = Connection {
        from: pa,
        side,
        outcome: match tr.termination {
            cohesion_analysis::Termination::Event(0) => "connection",
            cohesion_analysis::Termination::Event(1) => "collision",
            cohesion_analysis::Termination::Event(_) => "divergence",
            cohesion_analysis::Termination::EndTime => "undetermined",
        }
        .into(),
        to: None,
        unstable_eigenvalue: lambda,
        stable_eigenvalue_at_target: None,
        residual: None,
        end_field_norms: None,
        time: None,
        length: None,
        end_distance: None,
        arrival_alignment: None,
        error_estimate: None,
        path: (0..tr.len())
            .map(|k| [tr.state(k)[0], tr.state(k)[1], tr.state(k)[2]])
            .collect(),
    };
    if c.outcome != "connection" {
        return Ok((c, None));
    }
    let end = tr.final_state();
    let guess_target = [end[0], end[1]];
    // The target's parameter along its curve: Δx on the boundary, Δy on the line.
    let param = match curve {
        SourceCurve::Boundary => guess_target[0],
        SourceCurve::InLine => guess_target[1],
    };
    // Reversibility makes W^u(locus) = W^s(locus) here, so the unstable projection
    // holds for every long enough flight: fix the flight time at the approach and
    // solve the centre projection for the target.
    let t = tr.t_final();
    let cell = std::cell::Cell::new(guess_target[1]);
    let target = centre_target(pair, curve, cell);
    let prob = ConnectionProblem::new(field, x0.clone(), 1, &target, 1e-12).with_fixed_time(t);
    let r = newton(
        &prob,
        &[param],
        NewtonOptions {
            residual_tol: 1e-13,
            max_iter: 30,
            ..Default::default()
        },
    )
    .context("refining the connection")?;
    let full = target_fn(pair, curve, std::cell::Cell::new(guess_target[1]));
    let (pb, lfull) = full(&[r.x[0]])?;
    let mut s2 = Dop853::with_tolerances(1e-12, 1e-14)?;
    let path = integrate(
        &field,
        &mut s2,
        0.0,
        &x0,
        t,
        &[],
        IntegrateOptions {
            max_steps: 10_000_000,
            sampling: Sampling::Every(t / 2000.0),
        },
    )?;
    let pts: Vec<[f64; 3]> = (0..path.len())
        .map(|k| [path.state(k)[0], path.state(k)[1], path.state(k)[2]])
        .collect();
    let length = pts
        .windows(2)
        .map(|w| {
            ((w[1][0] - w[0][0]).powi(2)
                + (w[1][1] - w[0][1]).powi(2)
                + (w[1][2] - w[0][2]).powi(2))
            .sqrt()
        })
        .sum();
    let xe = path.final_state();
    let d = DVector::from_column_slice(xe) - DVector::from_column_slice(&pb);
    // The unstable projection: zero for a connection (up to O(|d|²) and rounding).
    let defect = (lfull.row(0) * &d)[0].abs();
    let tpairs = real_eigenpairs(&jacobian(&pair, &pb))?;
    let vs = &tpairs[2].1;
    let norm = |q: &[f64]| {
        field
            .field(&[q[0], q[1], q[2]])
            .iter()
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt()
    };
    c.to = Some([pb[0], pb[1], pb[2]]);
    c.stable_eigenvalue_at_target = Some(tpairs[2].0);
    c.residual = Some(r.residual().max(defect));
    c.end_field_norms = Some([norm(&pa), norm(&pb)]);
    c.time = Some(t);
    c.length = Some(length);
    c.end_distance = Some(d.norm());
    c.arrival_alignment = Some((d.dot(vs) / d.norm()).abs());
    c.path = pts;
    Ok((c, Some([pb[0], pb[1], pb[2]])))
}

/// The curve of Δθ = 0 relative equilibria a connection starts from. Both are curves
/// of the locus G = 0 (see `cohesion boundary`); which one consists of saddles depends
/// on the model: the boundary for the source–sink swimmers (their in-line equilibria
/// are centres), the co-linear line for the rings (whose boundary equilibria are
/// centres).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum SourceCurve {
    /// The cohesion boundary, branch I (first quadrant).
    Boundary,
    /// The co-linear in-line equilibria (0, Δy, 0).
    InLine,
}

/// The equilibrium at Δy on `curve` and whether it is a real saddle (λ, 0, −λ).
fn source_on<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy: f64,
) -> Result<([f64; 3], Option<String>)> {
    let pa = match curve {
        SourceCurve::InLine => [0.0, dy, 0.0],
        SourceCurve::Boundary => {
            let b = crate::boundary::compute(model, pair, (dy + 1.0).max(2.0))?;
            let br = branch_one(&b)?;
            if dy <= br.start[1] {
                bail!(
                    "--dy {dy} is below the branch point Δy* = {:.6}: the locus has no equilibrium there in the first quadrant",
                    br.start[1]
                );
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
            "the equilibrium ({:.6}, {:.6}, 0) on the {curve:?} curve is a {} (eigenvalues {}): it has no one-dimensional unstable manifold",
            pa[0],
            pa[1],
            st.class,
            ev.join(", ")
        )
    });
    Ok((pa, why))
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
    if !(dy.is_finite() && dy > 0.0) {
        bail!("--dy must be positive and finite, got {dy}");
    }
    let (curve, pa) = match curve {
        Some(c) => {
            let (pa, why) = source_on(model, pair, c, dy)?;
            if let Some(why) = why {
                bail!("{why}");
            }
            (c, pa)
        }
        None => {
            let (pb, why_b) = source_on(model, pair, SourceCurve::Boundary, dy)?;
            if why_b.is_none() {
                (SourceCurve::Boundary, pb)
            } else {
                let (pl, why_l) = source_on(model, pair, SourceCurve::InLine, dy)?;
                if let Some(why_l) = why_l {
                    bail!(
                        "no saddle at Δy = {dy} on either curve of the locus: {}; {why_l}",
                        why_b.unwrap_or_default()
                    );
                }
                (SourceCurve::InLine, pl)
            }
        }
    };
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

/// Branch I of the locus: the first-quadrant branch the connections start from.
fn branch_one(b: &crate::boundary::Boundary) -> Result<&crate::boundary::Branch> {
    b.branches
        .iter()
        .find(|br| br.name == "I")
        .with_context(|| {
            format!(
                "the {} model's locus has no branch in the first quadrant",
                b.model
            )
        })
}

/// The family of connections as the source moves along branch I: (source Δy, outcome
/// of each side, target) per step, from just above the branch's start to `dy_max`.
pub fn family<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy_max: f64,
    steps: usize,
) -> Result<Vec<FamilyRow>> {
    let y0 = curve_start(model, pair, curve, dy_max)?;
    let mut rows = Vec::new();
    for k in 1..=steps {
        let dy = y0 + (dy_max - y0) * k as f64 / steps as f64;
        let (_, cs) = connections(model, pair, dy, Some(curve))?;
        rows.push((dy, cs.into_iter().map(|c| (c.outcome, c.to)).collect()));
    }
    Ok(rows)
}

/// Where the family of connections ends towards the start of branch I: the source Δy
/// at which the connecting branch turns into a collision (or divergence), located by
/// bisection between the branch's start and `dy_hi` (which must connect) to 1e-6.
/// `None` when the family reaches the start of the branch.
pub fn family_end<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy_hi: f64,
) -> Result<Option<f64>> {
    let connects = |dy: f64| -> bool {
        connections(model, pair, dy, Some(curve))
            .map(|(_, cs)| cs.iter().any(|c| c.outcome == "connection"))
            .unwrap_or(false)
    };
    let (mut lo, mut hi) = (curve_start(model, pair, curve, dy_hi)? + 1e-6, dy_hi);
    if !connects(hi) {
        bail!("the source at Δy = {dy_hi} does not connect");
    }
    if connects(lo) {
        return Ok(None);
    }
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if connects(mid) { hi = mid } else { lo = mid }
    }
    Ok(Some(hi))
}

/// The Δy where `curve` starts in the first quadrant: the start of branch I, or 0.
fn curve_start<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy_max: f64,
) -> Result<f64> {
    Ok(match curve {
        SourceCurve::InLine => 0.0,
        SourceCurve::Boundary => {
            branch_one(&crate::boundary::compute(model, pair, dy_max + 1.0)?)?.start[1]
        }
    })
}

/// `cohesion heteroclinic`.
pub fn run(a: &HeteroclinicArgs) -> Result<()> {
    cohesion_studies::with_pair!(a.model, pair => run_pair(a, pair))
}

fn run_pair<P: PairModel + Jacobian>(a: &HeteroclinicArgs, pair: P) -> Result<()> {
    let (curve, cs) = connections(a.model, pair, a.dy, a.curve)?;
    let fam = match a.family {
        Some(n) if n > 0 => Some(family(a.model, pair, curve, a.dy, n)?),
        Some(_) => bail!("--family needs at least one step"),
        None => None,
    };
    let connected = cs.iter().any(|c| c.outcome == "connection");
    let end = match a.family {
        Some(_) if connected => family_end(a.model, pair, curve, a.dy)?,
        _ => None,
    };
    if let Some(path) = &a.plot {
        let mut series = Vec::new();
        for (i, c) in cs.iter().enumerate() {
            let colour = if i == 0 {
                RGBColor(213, 94, 0)
            } else {
                RGBColor(0, 114, 178)
            };
            series.push((
                format!(
                    "unstable branch {} → {}",
                    if c.side > 0.0 { "+" } else { "−" },
                    c.outcome
                ),
                colour,
                c.path.clone(),
            ));
        }
        plot_connections(path, a.model, &series)?;
    }
    if a.json {
        let v = serde_json::json!({"model": a.model, "curve": curve, "branches": cs, "family_ends_at_source_dy": end, "family": fam.map(|f| f.into_iter().map(|(dy, o)| serde_json::json!({"source_dy": dy, "sides": o.into_iter().map(|(out, to)| serde_json::json!({"outcome": out, "to": to})).collect::<Vec<_>>()})).collect::<Vec<_>>())});
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        if let Some(f) = &fam {
            for (dy, sides) in f {
                let to = sides.iter().find_map(|(_, t)| *t);
                println!(
                    "family: source Δy = {dy:.6} → {}",
                    to.map_or("no connection".to_string(), |t| format!(
                        "target ({:.6}, {:.6})",
                        t[0], t[1]
                    ))
                );
            }
            match end {
                Some(end) => println!(
                    "the family ends (the connecting branch collides) at source Δy = {end:.6}"
                ),
                None if connected => println!("the family reaches the start of the branch"),
                None => println!("no connection at the top of the family (Δy = {})", a.dy),
            }
        }
        for c in &cs {
            println!(
                "from ({:.9}, {:.9}, 0) side {:+}: {}",
                c.from[0],
                c.from[1],
                c.side,
                c.describe()
            );
        }
    }
    Ok(())
}

fn plot_connections(
    path: &std::path::Path,
    model: ModelKind,
    curves: &[(String, RGBColor, Vec<[f64; 3]>)],
) -> Result<()> {
    let mut xy = Vec::new();
    let mut xt = Vec::new();
    for (name, c, pts) in curves {
        xy.push(Series {
            name: name.clone(),
            points: pts.iter().map(|q| (q[0], q[1])).collect(),
            colour: *c,
            dashed: false,
            markers: false,
        });
        xt.push(Series {
            name: name.clone(),
            points: pts.iter().map(|q| (q[0], q[2])).collect(),
            colour: *c,
            dashed: false,
            markers: false,
        });
    }
    let b = crate::boundary::boundary(model, 6.0)?;
    for br in &b.branches {
        xy.push(Series {
            name: if br.name == "I" {
                "locus of relative equilibria".into()
            } else {
                String::new()
            },
            points: br
                .points
                .iter()
                .map(|p| (p.dx, p.dy))
                .filter(|p| p.0.abs() < 8.0)
                .collect(),
            colour: RGBColor(0, 0, 0),
            dashed: true,
            markers: false,
        });
    }
    crate::files::write_svg(
        path,
        panels(
            &format!("{model} model: unstable manifolds of a relative equilibrium of the locus"),
            &[
                Panel {
                    title: "projection on (Δx, Δy)".into(),
                    labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
                    series: xy,
                    axes: Axes::Linear(true),
                },
                Panel {
                    title: "projection on (Δx, Δθ)".into(),
                    labels: ("Δx / ℓ".into(), "Δθ / rad".into()),
                    series: xt,
                    axes: Axes::Linear(false),
                },
            ],
            (1300, 580),
        ),
    )
}

/// Arguments of `cohesion state-space`.
#[derive(Clone, Debug, clap::Args)]
pub struct StateSpaceArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Output SVG.
    #[arg(long)]
    pub plot: PathBuf,
    /// Δy of the source of the heteroclinic connection drawn.
    #[arg(long, default_value_t = 1.0)]
    pub dy: f64,
    /// Starting guess of the orbit family, "Δx,Δy,Δθ" [default: the Fig. 8c braid
    /// 1,1,0 for swimmers; the oscillation 2,0.3,0 for rings].
    #[arg(long)]
    pub from: Option<String>,
}

/// `cohesion state-space`: the paper's Fig. 11b. Relative periodic orbits of the
/// family through the Fig. 8c braid (for rings: through an oscillation), the Δθ = 0
/// locus of relative equilibria and a heteroclinic connection between two of its
/// points, in an oblique projection of (Δx, Δy, Δθ) and on the (Δx, Δθ) plane.
pub fn run_state_space(a: &StateSpaceArgs) -> Result<()> {
    cohesion_studies::with_pair!(a.model, pair => state_space(a, pair))
}

fn state_space<P: PairModel + Jacobian>(a: &StateSpaceArgs, pair: P) -> Result<()> {
    let default_from = if a.model == ModelKind::Ring {
        "2,0.3,0"
    } else {
        "1,1,0"
    };
    let from_text = a.from.clone().unwrap_or_else(|| default_from.to_string());
    let from = crate::orbit::parse_state(&from_text, "--from")?;
    let fa = crate::orbit::FamilyArgs {
        model: a.model,
        from: from_text,
        points: 40,
        step: 0.03,
        max_half_period: 200.0,
        rtol: 1e-10,
        out: None,
        plot: None,
        transverse: false,
    };
    let members = crate::orbit::family_pair(a.model, pair, from, &fa)?.1;
    let (_, conns) = connections(a.model, pair, a.dy, None)?;
    let proj = |q: &[f64; 3]| (q[0] + 0.45 * q[2], q[1] + 0.3 * q[2]);
    let mut oblique = Vec::new();
    let mut xt = Vec::new();
    let pick = members.len().div_ceil(6).max(1);
    for (k, m) in members.iter().enumerate().filter(|(k, _)| k % pick == 0) {
        let pts = crate::orbit::orbit_points_pair(pair, m.state, m.period)?;
        let name = if k == 0 {
            "relative periodic orbits".to_string()
        } else {
            String::new()
        };
        oblique.push(Series {
            name: name.clone(),
            points: pts.iter().map(proj).collect(),
            colour: RGBColor(213, 60, 60),
            dashed: false,
            markers: false,
        });
        xt.push(Series {
            name,
            points: pts.iter().map(|q| (q[0], q[2])).collect(),
            colour: RGBColor(213, 60, 60),
            dashed: false,
            markers: false,
        });
    }
    let b = crate::boundary::boundary(a.model, 3.0)?;
    for br in b
        .branches
        .iter()
        .filter(|br| br.name == "I" || br.name == "II")
    {
        let pts: Vec<[f64; 3]> = br
            .points
            .iter()
            .filter(|p| p.dx.abs() < 5.0)
            .map(|p| [p.dx, p.dy, 0.0])
            .collect();
        let name = if br.name == "I" {
            "relative equilibria (Δθ = 0 locus)".to_string()
        } else {
            String::new()
        };
        oblique.push(Series {
            name: name.clone(),
            points: pts.iter().map(proj).collect(),
            colour: RGBColor(0, 0, 0),
            dashed: true,
            markers: false,
        });
        xt.push(Series {
            name,
            points: pts.iter().map(|q| (q[0], q[2])).collect(),
            colour: RGBColor(0, 0, 0),
            dashed: true,
            markers: false,
        });
    }
    if let Some(c) = conns.iter().find(|c| c.outcome == "connection") {
        oblique.push(Series {
            name: "heteroclinic connection".into(),
            points: c.path.iter().map(proj).collect(),
            colour: RGBColor(0, 114, 178),
            dashed: false,
            markers: false,
        });
        xt.push(Series {
            name: "heteroclinic connection".into(),
            points: c.path.iter().map(|q| (q[0], q[2])).collect(),
            colour: RGBColor(0, 114, 178),
            dashed: false,
            markers: false,
        });
        let ends: Vec<[f64; 3]> = vec![c.from, c.to.expect("connection")];
        oblique.push(Series {
            name: "connected equilibria".into(),
            points: ends.iter().map(proj).collect(),
            colour: RGBColor(213, 60, 60),
            dashed: false,
            markers: true,
        });
        xt.push(Series {
            name: String::new(),
            points: ends.iter().map(|q| (q[0], q[2])).collect(),
            colour: RGBColor(213, 60, 60),
            dashed: false,
            markers: true,
        });
    }
    crate::files::write_svg(
        &a.plot,
        panels(
            &format!(
                "{} model: state space of the pair (paper Fig. 11b)",
                a.model
            ),
            &[
                Panel {
                    title: "oblique projection (Δx + 0.45 Δθ, Δy + 0.3 Δθ)".into(),
                    labels: ("Δx + 0.45 Δθ".into(), "Δy + 0.3 Δθ".into()),
                    series: oblique,
                    axes: Axes::Linear(true),
                },
                Panel {
                    title: "projection on (Δx, Δθ)".into(),
                    labels: ("Δx / ℓ".into(), "Δθ / rad".into()),
                    series: xt,
                    axes: Axes::Linear(false),
                },
            ],
            (1400, 620),
        ),
    )
}
