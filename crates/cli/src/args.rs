//! Argument groups shared by several commands, and their conversion into the
//! studies' options.

use cohesion_studies::ClassifyOptions;

/// The classifier's thresholds as flags (`docs/classifier.md`); converted into
/// [`ClassifyOptions`], whose `Default` gives the flags' defaults.
#[derive(Clone, Copy, Debug, PartialEq, clap::Args)]
pub struct ClassifyFlags {
    /// A start with |F| at most this is a relative equilibrium (`following`).
    #[arg(long, default_value_t = ClassifyOptions::default().equilibrium_tol)]
    pub equilibrium_tol: f64,
    /// Divergence: separation beyond max(this, factor · initial separation), growing.
    #[arg(long, default_value_t = ClassifyOptions::default().divergence_radius)]
    pub divergence_radius: f64,
    /// Divergence: the factor on the initial separation.
    #[arg(long, default_value_t = ClassifyOptions::default().divergence_factor)]
    pub divergence_factor: f64,
    /// Braid (translating) if the heading change per period is within this of 2πℤ.
    #[arg(long, default_value_t = ClassifyOptions::default().rotation_tol)]
    pub rotation_tol: f64,
    /// Give up (`undetermined`) after this time.
    #[arg(long, default_value_t = ClassifyOptions::default().t_max)]
    pub t_max: f64,
    /// Relative tolerance of the integration.
    #[arg(long = "classify-rtol", default_value_t = ClassifyOptions::default().rtol)]
    pub rtol: f64,
    /// Collision: charge-to-charge contact distance.
    #[arg(long, default_value_t = ClassifyOptions::default().charge_contact)]
    pub charge_contact: f64,
    /// Collision: body-to-body contact distance.
    #[arg(long, default_value_t = ClassifyOptions::default().body_contact)]
    pub body_contact: f64,
    /// Samples per period for the lab-frame evidence.
    #[arg(long, default_value_t = ClassifyOptions::default().samples_per_period)]
    pub samples_per_period: usize,
}

impl From<ClassifyFlags> for ClassifyOptions {
    fn from(f: ClassifyFlags) -> Self {
        ClassifyOptions {
            equilibrium_tol: f.equilibrium_tol,
            divergence_radius: f.divergence_radius,
            divergence_factor: f.divergence_factor,
            rotation_tol: f.rotation_tol,
            t_max: f.t_max,
            rtol: f.rtol,
            charge_contact: f.charge_contact,
            body_contact: f.body_contact,
            samples_per_period: f.samples_per_period,
            // Swimmer 2's ratios come from `PairFlags` (`crate::sweep::classify_options`).
            pair: cohesion_model::PairParameters::IDENTICAL,
        }
    }
}

impl Default for ClassifyFlags {
    fn default() -> Self {
        let o = ClassifyOptions::default();
        ClassifyFlags {
            equilibrium_tol: o.equilibrium_tol,
            divergence_radius: o.divergence_radius,
            divergence_factor: o.divergence_factor,
            rotation_tol: o.rotation_tol,
            t_max: o.t_max,
            rtol: o.rtol,
            charge_contact: o.charge_contact,
            body_contact: o.body_contact,
            samples_per_period: o.samples_per_period,
        }
    }
}

impl ClassifyFlags {
    /// The options, validated.
    pub fn options(&self) -> anyhow::Result<ClassifyOptions> {
        let o = ClassifyOptions::from(*self);
        o.validate()
            .map_err(|e| crate::flags::to_cli_with(e, &crate::flags::CLASSIFIER))?;
        Ok(o)
    }
}

/// The non-planar options shared by `simulate`, `classify` and `orbit` (paper §III.D
/// convention: swimmer 1 along +x, `--dx`/`--dy`/`--dz` swimmer 2's centre,
/// n₂ = R_z(Δα) R_y(Δβ) n₁, degrees).
#[derive(Clone, Debug, Default, clap::Args)]
pub struct NonPlanarArgs {
    /// Non-planar: swimmer 2's centre, z (the paper takes 0).
    #[arg(long, allow_hyphen_values = true)]
    pub dz: Option<f64>,
    /// Non-planar: rotation of n₂ about z, degrees (n₂ = R_z(Δα) R_y(Δβ) e_x).
    #[arg(long, allow_hyphen_values = true)]
    pub dalpha: Option<f64>,
    /// Non-planar: rotation of n₂ about y, degrees.
    #[arg(long, allow_hyphen_values = true)]
    pub dbeta: Option<f64>,
}

impl NonPlanarArgs {
    /// Whether any non-planar option was given.
    pub fn given(&self) -> bool {
        self.dz.is_some() || self.dalpha.is_some() || self.dbeta.is_some()
    }

    /// The paper parameters (Δx, Δy, Δz, Δα°, Δβ°) with these options (0 where absent).
    pub fn paper(&self, dx: f64, dy: f64) -> [f64; 5] {
        [
            dx,
            dy,
            self.dz.unwrap_or(0.0),
            self.dalpha.unwrap_or(0.0),
            self.dbeta.unwrap_or(0.0),
        ]
    }
}
