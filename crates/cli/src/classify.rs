//! `cohesion classify`: one configuration, planar or non-planar.

use cohesion_model::ModelKind;
use cohesion_studies::MotionClass;
use cohesion_studies::classify::{classify_model, classify_nonplanar, paper_state};
use serde_json::json;

use crate::args::{ClassifyFlags, NonPlanarArgs};

/// Arguments of `cohesion classify`.
#[derive(Clone, Debug, clap::Args)]
pub struct ClassifyArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Swimmer 2's centre x in swimmer 1's body frame.
    #[arg(long, allow_hyphen_values = true)]
    pub dx: f64,
    /// Swimmer 2's centre y in swimmer 1's body frame.
    #[arg(long, allow_hyphen_values = true)]
    pub dy: f64,
    /// Relative heading, radians (pi/4 and 45deg accepted).
    #[arg(long, allow_hyphen_values = true, value_parser = crate::angle::parse_angle, default_value = "0",
          conflicts_with_all = ["dz", "dalpha", "dbeta"])]
    pub dtheta: f64,
    /// Non-planar pair (paper §III.D convention, `docs/model.md`).
    #[command(flatten)]
    pub nonplanar: NonPlanarArgs,
    /// Classifier thresholds.
    #[command(flatten)]
    pub options: ClassifyFlags,
    /// Swimmer 2's speed and length ratios (planar source–sink pairs).
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
    /// Print the classification as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `cohesion classify`.
pub fn run(a: &ClassifyArgs) -> anyhow::Result<()> {
    if a.nonplanar.given() {
        crate::pairflags::identical_only(&a.pair, "non-planar pairs")?;
        return run_nonplanar(a, &a.options.options()?);
    }
    let o = crate::sweep::classify_options(&a.options, &a.pair, a.model)?;
    crate::angle::warn_radians("--dtheta", a.dtheta);
    let c = classify_model(a.model, [a.dx, a.dy, a.dtheta], &o)?;
    refuse_overlap(c.class, &o)?;
    if a.json {
        let mut v = serde_json::to_value(&c)?;
        v["model"] = json!(a.model);
        v["state"] = json!([a.dx, a.dy, a.dtheta]);
        if !o.pair.is_identical() {
            v["pair"] = json!(o.pair);
        }
        crate::json::print_json(&v)
    } else {
        println!("{} ({})", c.class, c.reason);
        Ok(())
    }
}

/// A start in contact has no motion (and no finite field where charges coincide):
/// for one configuration that is an error, not a class (sweeps keep the class
/// `overlap`).
fn refuse_overlap(class: MotionClass, o: &cohesion_studies::ClassifyOptions) -> anyhow::Result<()> {
    if class == MotionClass::Overlap {
        anyhow::bail!(
            "the swimmers overlap at the start (charges closer than --charge-contact {} or bodies closer than --body-contact {}): there is no motion to classify",
            o.charge_contact,
            o.body_contact
        );
    }
    Ok(())
}

/// `cohesion classify` for a non-planar configuration (paper convention).
fn run_nonplanar(a: &ClassifyArgs, o: &cohesion_studies::ClassifyOptions) -> anyhow::Result<()> {
    if a.model != ModelKind::ThreeD {
        anyhow::bail!(
            "non-planar configurations (--dz, --dalpha, --dbeta) need --model 3d, got --model {}",
            a.model
        );
    }
    if a.dtheta != 0.0 {
        anyhow::bail!("--dtheta is planar; a non-planar pair takes --dalpha and --dbeta (degrees)");
    }
    let p = a.nonplanar.paper(a.dx, a.dy);
    let x0 = paper_state(p)?;
    let c = classify_nonplanar(x0, o)?;
    refuse_overlap(c.class, o)?;
    if a.json {
        let mut v = serde_json::to_value(&c)?;
        v["model"] = json!(a.model);
        v["paper_parameters"] = crate::json::paper_parameters(p);
        v["body_state"] = json!(x0);
        crate::json::print_json(&v)
    } else {
        println!("{} ({})", c.class, c.reason);
        Ok(())
    }
}
