//! Swimmer files: a list of N swimmers in TOML or JSON (chosen by the extension,
//! `.toml` or `.json`).
//!
//! ```toml
//! model = "3d"                  # optional; --model on the command line wins
//! [[swimmer]]
//! centre = [0.0, 0.0, 0.0]      # 2 or 3 components, the same for every swimmer
//! orientation = [0.0, 1.0, 0.0] # normalised on reading; zero length is an error
//! [[swimmer]]
//! centre = [1.0, 1.0, 0.0]
//! orientation = [0.0, 1.0, 0.0]
//! ```
//!
//! The JSON form is `{"model": "3d", "swimmers": [{"centre": [...], "orientation": [...]}, ...]}`.

use std::path::Path;

use anyhow::{Context, Result, bail};
use cohesion_model::ModelKind;

/// One swimmer as written in the file (the studies' type).
pub use cohesion_studies::simulate::SwimmerSpec;

/// The file's contents.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwimmerFile {
    /// Model named in the file, if any.
    #[serde(default)]
    pub model: Option<ModelKind>,
    /// The swimmers.
    #[serde(alias = "swimmer")]
    pub swimmers: Vec<SwimmerSpec>,
}

/// Reads and checks the shape of a swimmer file (values are checked when the
/// swimmers are built).
pub fn read(path: &Path) -> Result<SwimmerFile> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read swimmer file {}", path.display()))?;
    let file: SwimmerFile = match path.extension().and_then(|e| e.to_str()) {
        Some("toml") => toml::from_str(&text).map_err(|e| {
            anyhow::anyhow!(
                "malformed swimmer file {}: {}",
                path.display(),
                e.to_string().trim().replace('\n', " ")
            )
        })?,
        Some("json") => serde_json::from_str(&text)
            .with_context(|| format!("malformed swimmer file {}", path.display()))?,
        _ => bail!("swimmer file {} must end in .toml or .json", path.display()),
    };
    if file.swimmers.len() < 2 {
        bail!(
            "swimmer file {} lists {} swimmer(s); at least 2 are needed",
            path.display(),
            file.swimmers.len()
        );
    }
    let d = file.swimmers[0].centre.len();
    for (i, s) in file.swimmers.iter().enumerate() {
        if !(2..=3).contains(&s.centre.len()) || s.centre.len() != d || s.orientation.len() != d {
            bail!(
                "swimmer {} in {}: centre has {} and orientation {} components; every vector must have the same number, 2 or 3 (the first swimmer's centre has {d})",
                i + 1,
                path.display(),
                s.centre.len(),
                s.orientation.len()
            );
        }
    }
    Ok(file)
}
