//! `cohesion orbit-family`: the family through a start, as CSV, SVG and JSON.

use std::path::Path;

use anyhow::Result;
use cohesion_model::ModelKind;
use cohesion_studies::orbit::{
    Family, FamilyOptions, FamilySummary, Member, OrbitReport, TransverseOrbit, TransverseSummary,
    sample_members, transverse_family, transverse_summary,
};

use super::args::{FamilyArgs, FamilyCommand, parse_state};
use crate::num::N;

/// The JSON document of `cohesion orbit-family --json`.
#[derive(serde::Serialize)]
struct FamilyJson<'a> {
    model: ModelKind,
    summary: FamilySummary,
    #[serde(skip_serializing_if = "Option::is_none")]
    transverse_summary: Option<TransverseSummary>,
    base: &'a OrbitReport,
    members: &'a [Member],
    /// The tilt stability of `members[k]` (with `--transverse`).
    #[serde(skip_serializing_if = "Option::is_none")]
    transverse: Option<&'a [TransverseOrbit]>,
}

/// `cohesion orbit-family`.
pub fn run_family_command(c: &FamilyCommand) -> Result<()> {
    crate::pairflags::identical_only(&c.pair, super::args::UNEQUAL)?;
    family_command(&c.family, c.json)
}

fn family_command(a: &FamilyArgs, json: bool) -> Result<()> {
    crate::files::one_stdout(&[a.out.as_deref()], json)?;
    let from = parse_state(&a.from, "--from")?;
    if a.transverse {
        crate::transverse::require_3d(a.model)?;
    }
    let o = FamilyOptions {
        multipliers: true,
        ..a.options()?
    };
    let f = cohesion_studies::orbit::family_model(a.model, from, &o)?;
    let members = &f.members;
    let transverse = if a.transverse {
        transverse_family(members, a.rtol)?
    } else {
        Vec::new()
    };
    let t = a.transverse.then_some(&transverse[..]);
    write_files(a.model, &f, t, a.out.as_deref(), a.plot.as_deref())?;
    let tsum = a.transverse.then(|| transverse_summary(&transverse));
    if let Some(sm) = &tsum {
        eprintln!("{}", crate::transverse::describe_summary(sm, members.len()));
    }
    eprintln!("{}", describe_family(&f));
    if json {
        crate::json::print_json(&FamilyJson {
            model: a.model,
            summary: f.summary(),
            transverse_summary: tsum,
            base: &f.base,
            members,
            transverse: a.transverse.then_some(&transverse[..]),
        })?;
    }
    Ok(())
}

/// Writes a family's CSV and SVG where asked, with the tilt columns and the tilt map
/// (`<plot>` with `-transverse` before the extension) when `transverse` is given.
pub fn write_files(
    model: ModelKind,
    f: &Family,
    transverse: Option<&[TransverseOrbit]>,
    out: Option<&Path>,
    plot: Option<&Path>,
) -> Result<()> {
    if let Some(path) = out {
        crate::files::write_text(path, &family_csv(&f.members, transverse))?;
    }
    if let Some(path) = plot {
        let orbits =
            cohesion_studies::with_pair!(model, pair => sample_members(pair, &f.members, 8))?;
        crate::files::write_svg(path, cohesion_plot::orbit::family(model, f, &orbits))?;
        if let Some(t) = transverse {
            crate::files::write_svg(
                &crate::transverse::map_path(path),
                cohesion_plot::orbit::transverse_map(&f.members, t),
            )?;
        }
    }
    Ok(())
}

/// The family as CSV: `member,u,dx,dy,dtheta,period,kind`, the multipliers
/// `m1_re,m1_im,m2_re,m2_im,m3_re,m3_im` (by decreasing modulus), `stability` and
/// `special` (empty where not computed or not special; members from 0), and the
/// tilt columns of [`crate::transverse::CSV_COLUMNS`] with `--transverse`.
fn family_csv(members: &[Member], transverse: Option<&[TransverseOrbit]>) -> String {
    let mut s = String::from(
        "member,u,dx,dy,dtheta,period,kind,m1_re,m1_im,m2_re,m2_im,m3_re,m3_im,stability,special",
    );
    if transverse.is_some() {
        s.push(',');
        s.push_str(crate::transverse::CSV_COLUMNS);
    }
    s.push('\n');
    for (k, m) in members.iter().enumerate() {
        s.push_str(&format!(
            "{k},{},{},{},{},{},{}",
            N(m.u),
            N(m.state[0]),
            N(m.state[1]),
            N(m.state[2]),
            N(m.period),
            m.kind
        ));
        for i in 0..3 {
            match m.multipliers.as_ref().and_then(|v| v.get(i)) {
                Some(z) => s.push_str(&format!(",{},{}", N(z[0]), N(z[1]))),
                None => s.push_str(",,"),
            }
        }
        let text = |v: Option<String>| v.unwrap_or_default();
        s.push_str(&format!(
            ",{},{}",
            text(m.stability.map(|v| v.to_string())),
            text(m.special.map(|v| v.to_string()))
        ));
        if let Some(t) = transverse.and_then(|t| t.get(k)) {
            s.push(',');
            s.push_str(&crate::transverse::csv_row(t));
        }
        s.push('\n');
    }
    s
}

/// One line on the family: members, symmetry, start, periods.
fn describe_family(f: &Family) -> String {
    let (b, m) = (&f.base, &f.members);
    let special: Vec<String> = m
        .iter()
        .filter_map(|m| {
            m.special
                .map(|k| format!("{k} at u = {:.9} (period {:.9})", m.u, m.period))
        })
        .collect();
    let special = if special.is_empty() {
        "none".to_string()
    } else {
        special.join("; ")
    };
    format!(
        "{} members of the {:?}-symmetric family through ({:.6}, {:.6}, {:.6}): periods {:.4}..{:.4}; special points: {special}",
        m.len(),
        b.symmetry,
        b.state[0],
        b.state[1],
        b.state[2],
        m.iter().map(|m| m.period).fold(f64::INFINITY, f64::min),
        m.iter().map(|m| m.period).fold(0.0, f64::max)
    )
}
