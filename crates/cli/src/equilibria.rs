//! Relative equilibria of the reduced planar pair field F(Δx, Δy, Δθ).
//!
//! * The isolated ones by Newton's method from a grid of starting points
//!   (Δx, Δy ∈ [−3, 3] step 0.5, Δθ ∈ (−π, π] step π/6; starts in contact are
//!   skipped), deduplicated; each with the eigenvalues of the Jacobian.
//! * The continua, which Newton's method cannot isolate (their Jacobian is singular):
//!   the co-linear in-line family (Δx = 0, Δθ = 0, |Δy| > 1) and the boundary locus
//!   at Δθ = 0 (see [`crate::boundary`]), reported by representatives, with the
//!   branch points of the locus (which lie where the bodies overlap).

use anyhow::Result;
use cohesion_analysis::{Equilibria, NewtonOptions, newton_report, stability};
use cohesion_model::pair::wrap_angle;
use cohesion_model::{
    Contact, Jacobian, Kernel, Kernel2d, Kernel3d, ModelKind, PairModel, PlanarPair,
};

/// Arguments of `cohesion equilibria`.
#[derive(Clone, Debug, clap::Args)]
pub struct EquilibriaArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Print the list as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// One relative equilibrium.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Equilibrium {
    /// `"facing"` (isolated, co-linear and facing), `"facing_away"` (its time-reversal
    /// image: co-linear, backs towards each other), `"inline"` (member of the co-linear
    /// family), `"boundary"` (member of the Δθ = 0 locus), `"boundary_branch_point"`,
    /// or `"other"`.
    pub kind: String,
    /// (Δx, Δy, Δθ).
    pub state: [f64; 3],
    /// Eigenvalues of the Jacobian as (re, im), by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    /// Stability class of the non-zero eigenvalues.
    pub stability: String,
    /// Number of zero eigenvalues.
    pub zero_eigenvalues: usize,
    /// Whether it is isolated (non-singular Jacobian) or a member of a continuum.
    pub isolated: bool,
    /// Whether the bodies overlap there (unphysical, but part of the mathematics).
    pub overlapping: bool,
    /// |F| at the state.
    pub residual: f64,
    /// Where it comes from.
    pub note: String,
}

fn describe<P: PairModel + Jacobian>(
    pair: &P,
    kind: &str,
    q: [f64; 3],
    isolated: bool,
    note: &str,
) -> Result<Equilibrium> {
    let v = pair.field(&q);
    let mut flat = vec![0.0; 9];
    pair.jacobian(0.0, &q, &mut flat);
    let st = stability(&flat, 3, 1e-9)?;
    let overlapping = pair.gap(&Contact::new(1e-9, 1e-9)?, &q) <= 0.0;
    Ok(Equilibrium {
        kind: kind.to_string(),
        state: q,
        eigenvalues: st.eigenvalues,
        stability: st.class,
        zero_eigenvalues: st.zero,
        isolated,
        overlapping,
        residual: v.iter().map(|c| c * c).sum::<f64>().sqrt(),
        note: note.to_string(),
    })
}

/// Isolated equilibria found by Newton's method from the start grid.
pub fn isolated<P: PairModel + Jacobian>(pair: P) -> Result<Vec<[f64; 3]>> {
    let problem = Equilibria(pair);
    let contact = Contact::default();
    let mut found: Vec<[f64; 3]> = Vec::new();
    let opts = NewtonOptions {
        max_iter: 60,
        ..NewtonOptions::default()
    };
    for i in 0..=12 {
        for j in 0..=12 {
            for k in 0..12 {
                let q0 = [
                    -3.0 + 0.5 * i as f64,
                    -3.0 + 0.5 * j as f64,
                    -std::f64::consts::PI + (k as f64 + 1.0) * std::f64::consts::PI / 6.0,
                ];
                if pair.gap(&contact, &q0) <= 0.0 {
                    continue;
                }
                let Ok(r) = newton_report(&problem, &q0, opts) else {
                    continue;
                };
                if r.stop != cohesion_analysis::NewtonStop::Converged
                    && r.stop != cohesion_analysis::NewtonStop::StepConverged
                {
                    continue;
                }
                let q = [r.x[0], r.x[1], wrap_angle(r.x[2])];
                if !q.iter().all(|v| v.is_finite()) || q[0].abs() > 50.0 || q[1].abs() > 50.0 {
                    continue;
                }
                // Isolated: non-singular Jacobian (members of the continua are not).
                let mut flat = [0.0; 9];
                pair.jacobian(0.0, &q, &mut flat);
                let jac: [[f64; 3]; 3] =
                    std::array::from_fn(|r| std::array::from_fn(|c| flat[r + 3 * c]));
                let det = nalgebra_det(&jac);
                if det.abs() < 1e-8 {
                    continue;
                }
                let d = |a: &[f64; 3]| {
                    (a[0] - q[0]).abs() + (a[1] - q[1]).abs() + wrap_angle(a[2] - q[2]).abs()
                };
                if !found.iter().any(|a| d(a) < 1e-7) {
                    found.push(q);
                }
            }
        }
    }
    found.sort_by(|a, b| a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0])));
    Ok(found)
}

fn nalgebra_det(j: &[[f64; 3]; 3]) -> f64 {
    j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1])
        - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
        + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0])
}

/// Every relative equilibrium found for kernel `K`.
pub fn find<K: Kernel>(model: ModelKind) -> Result<Vec<Equilibrium>> {
    find_pair(model, PlanarPair::<K>::new())
}

/// Every relative equilibrium found for a pair model, with representatives of the
/// Δθ = 0 locus (from [`crate::boundary`]).
pub fn find_pair<P: PairModel + Jacobian>(model: ModelKind, pair: P) -> Result<Vec<Equilibrium>> {
    let mut out = Vec::new();
    for q in isolated(pair)? {
        let colinear_opposed =
            q[0].abs() < 1e-9 && (q[2].abs() - std::f64::consts::PI).abs() < 1e-9;
        let kind = match (colinear_opposed, q[1] > 0.0) {
            (true, true) => "facing",
            (true, false) => "facing_away",
            _ => "other",
        };
        out.push(describe(
            &pair,
            kind,
            q,
            true,
            "Newton from the start grid",
        )?);
    }
    for dy in [2.0, -2.0] {
        out.push(describe(
            &pair,
            "inline",
            [0.0, dy, 0.0],
            false,
            "member of the co-linear family Δx = 0, Δθ = 0, |Δy| > 1",
        )?);
    }
    let b = crate::boundary::compute(model, pair, 5.0)?;
    for bp in &b.branch_points {
        out.push(describe(
            &pair,
            "boundary_branch_point",
            [bp[0], bp[1], 0.0],
            false,
            "where the Δθ = 0 locus crosses the co-linear line",
        )?);
    }
    for c in &b.axis_crossings {
        out.push(describe(
            &pair,
            "boundary_axis_crossing",
            [c[0], c[1], 0.0],
            false,
            "where the Δθ = 0 locus crosses the side-by-side axis Δy = 0",
        )?);
    }
    for br in &b.branches {
        if let Some(p) = br.points.iter().find(|p| p.dy.abs() >= 2.0) {
            out.push(describe(
                &pair,
                "boundary",
                [p.dx, p.dy, 0.0],
                false,
                &format!("member of the Δθ = 0 locus, branch {}", br.name),
            )?);
        }
    }
    Ok(out)
}

/// `cohesion equilibria`.
pub fn run(a: &EquilibriaArgs) -> Result<()> {
    let list = match a.model {
        ModelKind::ThreeD => find::<Kernel3d>(a.model)?,
        ModelKind::TwoD => find::<Kernel2d>(a.model)?,
        ModelKind::Ring => find_pair(a.model, cohesion_studies::ring_pair())?,
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&list)?);
    } else {
        for e in &list {
            let eig: Vec<String> = e
                .eigenvalues
                .iter()
                .map(|z| format!("{:+.6}{:+.6}i", z[0], z[1]))
                .collect();
            eprintln!(
                "{:<22} ({:+.12}, {:+.12}, {:+.12})  [{}]  {}{}",
                e.kind,
                e.state[0],
                e.state[1],
                e.state[2],
                eig.join(", "),
                e.stability,
                if e.overlapping {
                    " (bodies overlap)"
                } else {
                    ""
                }
            );
        }
    }
    Ok(())
}
