//! Figures of the orbit studies: a family of relative periodic orbits (period along
//! the family, the orbits in the reduced space) and the tilt-stability map of a
//! family.

use cohesion_model::ModelKind;
use cohesion_studies::orbit::{
    Family, FamilySpecial, FixedSet, Member, SampledOrbit, TransverseOrbit,
};
use plotters::style::RGBColor;

use crate::chart::{Axes, Panel, Series, panels};
use crate::error::Result;

/// The family figure: the period T against the family coordinate u, and the
/// `orbits` (sampled members, [`cohesion_studies::orbit::sample_members`]) projected
/// on (Δx, Δy) and (Δx, Δθ), shaded along the family.
pub fn family(model: ModelKind, family: &Family, orbits: &[SampledOrbit]) -> Result<String> {
    let (base, members) = (&family.base, &family.members);
    let mut period = vec![Series {
        name: "period T".into(),
        points: members.iter().map(|m| (m.u, m.period)).collect(),
        colour: RGBColor(0, 114, 178),
        dashed: false,
        markers: false,
    }];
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
                dashed: false,
                markers: true,
            });
        }
    }
    let mut xy = Vec::new();
    let mut xt = Vec::new();
    for o in orbits {
        let k = o.index;
        let shade = (40 + (k * 180) / members.len().max(1)) as u8;
        let colour = RGBColor(200 - shade / 2, 40, shade);
        let name = if k == 0 {
            "orbits of the family".to_string()
        } else {
            String::new()
        };
        let line = |name: String, f: &dyn Fn(&[f64; 3]) -> (f64, f64)| Series {
            name,
            points: o.points.iter().map(f).collect(),
            colour,
            dashed: false,
            markers: false,
        };
        xy.push(line(name.clone(), &|q| (q[0], q[1])));
        xt.push(line(name, &|q| (q[0], q[2])));
    }
    let label = match base.symmetry {
        FixedSet::R => "family coordinate u = Δx₀ − Δx₀(start), at fixed Δy₀ and Δθ₀",
        FixedSet::MR => "family coordinate u along Fix(M∘R)",
    };
    panels(
        &format!(
            "{model} model: family of relative periodic orbits through ({:.3}, {:.3}, {:.3})",
            base.state[0], base.state[1], base.state[2]
        ),
        &[
            Panel {
                title: "period along the family".into(),
                labels: (label.into(), "T / (ℓ/U)".into()),
                series: period,
                axes: Axes::Linear(false),
            },
            Panel {
                title: "orbits, projection on (Δx, Δy)".into(),
                labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
                series: xy,
                axes: Axes::Linear(true),
            },
            Panel {
                title: "orbits, projection on (Δx, Δθ)".into(),
                labels: ("Δx / ℓ".into(), "Δθ / rad".into()),
                series: xt,
                axes: Axes::Linear(false),
            },
        ],
        (1650, 560),
    )
}

/// The transverse-stability map of a family: |μ⊥| − 1 and the precession s against
/// the family coordinate u (`t[k]` is the tilt stability of `members[k]`).
pub fn transverse_map(members: &[Member], t: &[TransverseOrbit]) -> Result<String> {
    let series = |name: &str, f: &dyn Fn(&TransverseOrbit) -> f64, c: RGBColor| Series {
        name: name.into(),
        points: members.iter().zip(t).map(|(m, t)| (m.u, f(t))).collect(),
        colour: c,
        dashed: false,
        markers: true,
    };
    panels(
        "stability of the planar family to out-of-plane tilts (S¹-lift of the 3D model)",
        &[
            Panel {
                title: "transverse multiplier: |μ⊥| − 1 (0: neutral)".into(),
                labels: ("family coordinate u".into(), "|μ⊥| − 1".into()),
                series: vec![series(
                    "|μ⊥| − 1",
                    &|t| t.multiplier.abs() - 1.0,
                    RGBColor(213, 94, 0),
                )],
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
                axes: Axes::Linear(false),
            },
        ],
        (1300, 560),
    )
}
