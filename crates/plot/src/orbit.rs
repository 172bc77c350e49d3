//! Figures of the orbit studies: a family of relative periodic orbits (period along
//! the family, the orbits in the reduced space) and the tilt-stability map of a
//! family.

use cohesion_model::ModelKind;
use cohesion_studies::orbit::{
    Family, FamilySpecial, FixedSet, Member, OrbitStability, SampledOrbit, TransverseOrbit,
};
use plotters::style::RGBColor;

use crate::chart::{Axes, Panel, Series, Stroke, panels};
use crate::error::Result;
use crate::legend::Entry;
use crate::stability::by_stability;
use crate::ticks;

/// The family figure: the period T against the family coordinate u, and the
/// `orbits` (sampled members, [`cohesion_studies::orbit::sample_members`]) projected
/// on (Δx, Δy) and (Δx, Δθ), shaded along the family.
pub fn family(model: ModelKind, family: &Family, orbits: &[SampledOrbit]) -> Result<String> {
    let (base, members) = (&family.base, &family.members);
    let pts: Vec<(f64, f64)> = members.iter().map(|m| (m.u, m.period)).collect();
    let neutral: Vec<bool> = members
        .iter()
        .map(|m| m.stability != Some(OrbitStability::Unstable))
        .collect();
    let names = match members.iter().any(|m| m.stability.is_some()) {
        true => ("period T, neutral members", "period T, unstable members"),
        false => ("period T", "period T"),
    };
    let mut period = by_stability(&pts, &neutral, RGBColor(0, 114, 178), names);
    // The located special points (fold, period extremum), marked and named.
    for kind in [FamilySpecial::Fold, FamilySpecial::PeriodExtremum] {
        let points: Vec<(f64, f64)> = members
            .iter()
            .filter(|m| m.special == Some(kind))
            .map(|m| (m.u, m.period))
            .collect();
        if !points.is_empty() {
            period.push(Series {
                name: kind.to_string().replace('_', " "),
                points,
                colour: RGBColor(213, 94, 0),
                stroke: Stroke::Markers,
            });
        }
    }
    let (u0, u1) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |r, p| {
        (r.0.min(p.0), r.1.max(p.0))
    });
    let along = |u: f64| match u1 > u0 {
        true => (u - u0) / (u1 - u0),
        false => 0.0,
    };
    let (mut xy, mut xt) = (Vec::new(), Vec::new());
    for o in orbits {
        let u = members.get(o.index).map_or(u0, |m| m.u);
        let colour = ramp_colour(along(u));
        let line = |f: &dyn Fn(&[f64; 3]) -> (f64, f64)| Series {
            name: String::new(),
            points: o.points.iter().map(f).collect(),
            colour,
            stroke: Stroke::Solid,
        };
        xy.push(line(&|q| (q[0], q[1])));
        xt.push(line(&|q| (q[0], q[2])));
    }
    let ramp = (!orbits.is_empty()).then(|| Entry::Ramp {
        from: ramp_colour(0.0),
        to: ramp_colour(1.0),
        label: "orbit's family coordinate u".into(),
        ends: (ticks::number(u0, 3), ticks::number(u1, 3)),
    });
    let label = match base.symmetry {
        FixedSet::R => "family coordinate u = Δx₀ − Δx₀(start), at fixed Δy₀ and Δθ₀",
        FixedSet::MR => "family coordinate u along Fix(M∘R)",
    };
    panels(
        &format!(
            "{}: family of relative periodic orbits through ({:.3}, {:.3}, {:.3})",
            crate::model_name(model),
            base.state[0],
            base.state[1],
            base.state[2]
        ),
        &[
            Panel {
                title: "period along the family".into(),
                labels: (label.into(), "T / (ℓ/U)".into()),
                series: period,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
            Panel {
                title: "orbits, projection on (Δx, Δy)".into(),
                labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
                series: xy,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(true),
            },
            Panel {
                title: "orbits, projection on (Δx, Δθ)".into(),
                labels: ("Δx / ℓ".into(), "Δθ / rad".into()),
                series: xt,
                glyphs: Vec::new(),
                ramp,
                axes: Axes::Linear(false),
            },
        ],
        (1650, 560),
    )
}

/// |μ⊥| − 1 of each member, and the band ± tolerance within which the verdict reads
/// it as neutral (so rounding noise about 0 is seen inside the band, not as a trend).
fn tilt_series(members: &[Member], t: &[TransverseOrbit]) -> Vec<Series> {
    let (u, n) = (|k: usize| members[k].u, t.len().min(members.len()));
    let grey = RGBColor(120, 120, 120);
    let band = |name: &str, sign: f64| Series {
        name: name.into(),
        points: (0..n).map(|k| (u(k), sign * t[k].tolerance)).collect(),
        colour: grey,
        stroke: Stroke::Dashed,
    };
    vec![
        Series {
            name: "|μ⊥| − 1".into(),
            points: (0..n)
                .map(|k| (u(k), t[k].multiplier.abs() - 1.0))
                .collect(),
            colour: RGBColor(213, 94, 0),
            stroke: Stroke::Markers,
        },
        band("± tolerance (neutral inside)", 1.0),
        band("", -1.0),
    ]
}

/// The colour of the orbits at `t` ∈ [0, 1] along the family: a linear ramp from
/// light to dark blue (drawn as the colourbar's gradient).
fn ramp_colour(t: f64) -> RGBColor {
    let (a, b) = ([120.0, 175.0, 225.0], [0.0, 35.0, 100.0]);
    let mix = |k: usize| (a[k] + (b[k] - a[k]) * t.clamp(0.0, 1.0)).round() as u8;
    RGBColor(mix(0), mix(1), mix(2))
}

/// The transverse-stability map of a family: |μ⊥| − 1 and the precession s against
/// the family coordinate u (`t[k]` is the tilt stability of `members[k]`).
pub fn transverse_map(members: &[Member], t: &[TransverseOrbit]) -> Result<String> {
    let series = |name: &str, f: &dyn Fn(&TransverseOrbit) -> f64, c: RGBColor| Series {
        name: name.into(),
        points: members.iter().zip(t).map(|(m, t)| (m.u, f(t))).collect(),
        colour: c,
        stroke: Stroke::Markers,
    };
    panels(
        "stability of the planar family to out-of-plane tilts (S¹-lift of the 3D model)",
        &[
            Panel {
                title: "transverse multiplier |μ⊥| − 1 and the band read as neutral".into(),
                labels: ("family coordinate u".into(), "|μ⊥| − 1".into()),
                series: tilt_series(members, t),
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
            Panel {
                title: "precession about swimmer 1's axis per period per unit tilt".into(),
                labels: ("family coordinate u".into(), "s / rad".into()),
                series: vec![series(
                    "s",
                    &|t| t.precession.unwrap_or(f64::NAN),
                    RGBColor(0, 114, 178),
                )],
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
        ],
        (1300, 560),
    )
}
