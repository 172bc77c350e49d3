//! Section 6 of `cohesion report`: unequal swimmers (`cohesion_studies::report_unequal`).

use std::fmt::Write as _;

use anyhow::Result;
use cohesion_studies::report::StabilityReport;

/// Writes the section (nothing for the ring model).
pub fn section(md: &mut String, r: &StabilityReport) -> Result<()> {
    let Some(u) = &r.unequal else {
        return Ok(());
    };
    writeln!(md, "\n## 6. Unequal swimmers: what the boundary becomes\n")?;
    writeln!(
        md,
        "Points of the identical pair's curves of equilibria (the in-line line and the Δθ = 0 locus) \
         that persist when a ratio moves away from 1: the zeros of ψ · ∂F/∂p along each curve \
         (Lyapunov–Schmidt; `docs/unequal.md`), each checked by Newton on the perturbed field at \
         1 ± ε. Every other point of the curves stops being an equilibrium.\n"
    )?;
    writeln!(
        md,
        "| ratio | curve | point (Δx, Δy) | at 1 − ε | at 1 + ε |\n|---|---|---|---|---|"
    )?;
    for p in &u.persistence {
        for pt in &p.points {
            let at = |k: usize| {
                pt.perturbed.get(k).map_or("not found".to_string(), |e| {
                    format!(
                        "{} ({:+.6}, {:+.6}, {:+.6})",
                        e.stability, e.state[0], e.state[1], e.state[2]
                    )
                })
            };
            writeln!(
                md,
                "| {} (ε = {}) | {} | ({:+.9}, {:+.9}) | {} | {} |",
                p.parameter.name(),
                p.options.epsilon,
                pt.curve,
                pt.state[0],
                pt.state[1],
                at(0),
                at(1)
            )?;
        }
    }
    let Some(d0) = u.diagrams.first() else {
        return Ok(());
    };
    writeln!(
        md,
        "\nThe Δθ = 0 diagram on {n} × {n} points of [−{r}, {r}]² at three speed ratios (λ = 1):\n",
        n = d0.grid,
        r = d0.range
    )?;
    let names: Vec<String> = u
        .diagrams
        .iter()
        .flat_map(|d| {
            crate::sweep_files::by_name(&d.counts)
                .into_keys()
                .map(|k| k.to_string())
        })
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    let head: Vec<String> = u
        .diagrams
        .iter()
        .map(|d| format!("u = {}", d.pair.speed_ratio))
        .collect();
    writeln!(
        md,
        "| class | {} |\n|---|{}",
        head.join(" | "),
        "---|".repeat(head.len())
    )?;
    for name in &names {
        let cells: Vec<String> = u
            .diagrams
            .iter()
            .map(|d| {
                let total = d.counts.total.max(1) as f64;
                let n = crate::sweep_files::by_name(&d.counts)
                    .get(name.as_str())
                    .copied()
                    .unwrap_or(0);
                format!("{:.4}", n as f64 / total)
            })
            .collect();
        writeln!(md, "| {name} | {} |", cells.join(" | "))?;
    }
    cycles(md, &u.cycles)
}

/// The table of the isolated cycles far from identical.
fn cycles(md: &mut String, cycles: &[cohesion_studies::orbit::CycleReport]) -> Result<()> {
    if cycles.is_empty() {
        return Ok(());
    }
    writeln!(
        md,
        "
Far from identical, isolated limit cycles exist, born in Hopf bifurcations of foci          continued in λ (`docs/unequal.md`); refined by full-period shooting:
"
    )?;
    writeln!(
        md,
        "| u, λ | point (Δx, Δy, Δθ) | period | non-trivial multipliers | type | smallest gap |
|---|---|---|---|---|---|"
    )?;
    for c in cycles {
        let m: Vec<String> = (0..c.multipliers.len())
            .filter(|&k| k != c.trivial)
            .map(|k| format!("{:.6}{:+.6}i", c.multipliers[k][0], c.multipliers[k][1]))
            .collect();
        writeln!(
            md,
            "| {}, {} | ({:+.6}, {:+.6}, {:+.6}) | {:.9} | {} | {} | {:.3} |",
            c.pair.speed_ratio,
            c.pair.length_ratio,
            c.state[0],
            c.state[1],
            c.state[2],
            c.period,
            m.join(", "),
            c.stability,
            c.min_gap
        )?;
    }
    Ok(())
}
