//! The output of `cohesion equilibria`: the summary on stderr and the CSV files.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use cohesion_studies::pair::equilibria::{Equilibrium, Family, FamilyEnd, Search};

use crate::num::N;

/// The list of the symmetric sets, one line each.
pub fn print_list(list: &[Equilibrium]) {
    for e in list {
        let overlap = if e.overlapping {
            " (bodies overlap)"
        } else {
            ""
        };
        eprintln!(
            "{:<22} {}  {}  {}{}",
            e.kind,
            state(&e.state),
            eigs(&e.eigenvalues),
            e.stability,
            overlap
        );
    }
}

fn state(q: &[f64; 3]) -> String {
    format!("({:+.12}, {:+.12}, {:+.12})", q[0], q[1], q[2])
}

fn eigs(e: &[[f64; 2]]) -> String {
    let v: Vec<String> = e
        .iter()
        .map(|z| format!("{:+.6}{:+.6}i", z[0], z[1]))
        .collect();
    format!("[{}]", v.join(", "))
}

fn end(e: &FamilyEnd) -> String {
    match e {
        FamilyEnd::Box { coordinate } => format!("box edge {}", ["|Δx|", "|Δy|"][*coordinate]),
        other => format!("{other:?}").to_lowercase(),
    }
}

fn family_line(f: &Family) -> String {
    let (a, b) = (&f.points[0], f.points.last().expect("points"));
    let mut kinds: Vec<String> = f.points.iter().map(|p| p.spectrum.label()).collect();
    kinds.dedup();
    let mut s = format!(
        "family {} {}: {} points, length {:.6}, {} starts absorbed\n  from {} ({}) to {} ({})\n  types along it: {}\n",
        f.index,
        f.shape,
        f.points.len(),
        f.length,
        f.absorbed,
        state(&a.state),
        end(&f.ends[0]),
        state(&b.state),
        end(&f.ends[1]),
        kinds.join(" → ")
    );
    for c in &f.changes {
        let _ = writeln!(
            s,
            "  {:?} at {} (s = {:.9}): {} → {}",
            c.kind,
            state(&c.state),
            c.arclength,
            c.from,
            c.to
        );
    }
    s
}

/// The human-readable summary (stderr).
pub fn summary(s: &Search) -> String {
    let (o, c) = (&s.options, &s.coverage);
    let mut out = format!(
        "box |Δx| ≤ {}, |Δy| ≤ {}, Δθ ∈ (−π, π]; seeds {} × {} × {} = {}: {} Newton starts \
         ({} in contact skipped), {} converged ({} to isolated roots, {} onto families; \
         discarded {} in contact, {} outside the box); deflation {}\n",
        o.dx_max,
        o.dy_max,
        c.seeds[0],
        c.seeds[1],
        c.seeds[2],
        c.grid_points,
        c.starts,
        c.skipped_in_contact,
        c.converged,
        c.to_roots,
        c.to_families,
        c.discarded_in_contact,
        c.discarded_outside,
        s.deflation
    );
    for (k, r) in s.roots.iter().enumerate() {
        let _ = writeln!(
            out,
            "root {k} {}  {}  {}  residual {:.1e}",
            state(&r.state),
            eigs(&r.spectrum.eigenvalues),
            r.spectrum.label(),
            r.residual
        );
    }
    for f in &s.families {
        out.push_str(&family_line(f));
    }
    for x in &s.crossings {
        let with = match (x.other_family, x.root) {
            (Some(f), _) => format!("family {f}"),
            (None, Some(r)) => format!("root {r}"),
            (None, None) => "itself".to_string(),
        };
        let _ = writeln!(
            out,
            "crossing: family {} with {with} at {}",
            x.family,
            state(&x.state)
        );
    }
    for (k, r) in s.refinements.iter().enumerate() {
        let g = r.coverage.seeds;
        let _ = writeln!(
            out,
            "refinement {}: seeds {} × {} × {} ({} starts, {} converged): {} new roots, {} new families",
            k + 1,
            g[0],
            g[1],
            g[2],
            r.coverage.starts,
            r.coverage.converged,
            r.new_roots,
            r.new_families
        );
    }
    let _ = writeln!(out, "coverage: {}", s.verdict);
    out
}

/// `id,dx,dy,dtheta,eig1_re,…,eig3_im,type,neutral,residual,starts`.
pub fn write_roots(path: &Path, s: &Search) -> Result<()> {
    let mut t = String::from(
        "id,dx,dy,dtheta,eig1_re,eig1_im,eig2_re,eig2_im,eig3_re,eig3_im,type,neutral,residual,starts\n",
    );
    for (k, r) in s.roots.iter().enumerate() {
        write!(
            t,
            "{k},{},{},{}",
            N(r.state[0]),
            N(r.state[1]),
            N(r.state[2])
        )?;
        for e in &r.spectrum.eigenvalues {
            write!(t, ",{},{}", N(e[0]), N(e[1]))?;
        }
        writeln!(
            t,
            ",{},{},{},{}",
            r.spectrum.kind,
            r.spectrum.neutral,
            N(r.residual),
            r.starts
        )?;
    }
    crate::files::write_text(path, &t)
}

/// `family,dx,dy,dtheta,arclength,eig1_re,…,eig3_im,type,neutral,residual`.
pub fn write_families(path: &Path, s: &Search) -> Result<()> {
    let mut t = String::from(
        "family,dx,dy,dtheta,arclength,eig1_re,eig1_im,eig2_re,eig2_im,eig3_re,eig3_im,type,neutral,residual\n",
    );
    for f in &s.families {
        for p in &f.points {
            write!(
                t,
                "{},{},{},{},{}",
                f.index,
                N(p.state[0]),
                N(p.state[1]),
                N(p.state[2]),
                N(p.arclength)
            )?;
            for e in &p.spectrum.eigenvalues {
                write!(t, ",{},{}", N(e[0]), N(e[1]))?;
            }
            writeln!(
                t,
                ",{},{},{}",
                p.spectrum.kind,
                p.spectrum.neutral,
                N(p.residual)
            )?;
        }
    }
    crate::files::write_text(path, &t)
}
