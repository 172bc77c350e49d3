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
//! speed = 1.2                   # optional: U in units of the reference swimmer (1)
//! length = 0.8                  # optional: ℓ likewise (1); each in [0.01, 100]
//! ```
//!
//! The JSON form is `{"model": "3d", "swimmers": [{"centre": [...], "orientation": [...]}, ...]}`.
//!
//! Both forms may start with a UTF-8 byte-order mark and use `\r\n` line endings
//! ([`crate::text_file`]). Every component must be a finite number (TOML's `nan` and
//! `inf` are refused), and every error is one line naming the file, the line and
//! column, and the value at fault.

use std::fmt;
use std::path::Path;

use anyhow::{Result, bail};
use cohesion_model::{ModelKind, PairParameters};
use serde::de::{self, Deserializer, SeqAccess, Visitor};

use crate::text_file::{json_error, read_text, toml_error};

/// One swimmer as written in the file (the studies' type).
pub use cohesion_studies::simulate::SwimmerSpec;

/// What the file's text may take in memory while it is parsed, per byte.
const PARSE_FACTOR: u128 = 8;
/// The longest swimmer file, in bytes (some ten million swimmers).
const MAX_BYTES: u64 = 1 << 30;

/// The file's contents.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwimmerFile {
    /// Model named in the file, if any.
    #[serde(default)]
    pub model: Option<ModelKind>,
    /// The swimmers.
    #[serde(alias = "swimmer", deserialize_with = "swimmers")]
    pub swimmers: Vec<SwimmerSpec>,
}

/// Reads a swimmer file and checks its values: 2 or 3 finite components per
/// vector, the same number in every vector, non-zero orientations, at least two
/// swimmers.
pub fn read(path: &Path) -> Result<SwimmerFile> {
    let kind = "swimmer file";
    let ext = path.extension().and_then(|e| e.to_str());
    if !matches!(ext, Some("toml" | "json")) {
        bail!("swimmer file {} must end in .toml or .json", path.display());
    }
    let text = read_text(kind, path, PARSE_FACTOR, MAX_BYTES)?;
    let file: SwimmerFile = if ext == Some("toml") {
        toml::from_str(&text).map_err(|e| toml_error(kind, path, &text, &e))?
    } else {
        serde_json::from_str(&text).map_err(|e| json_error(kind, path, &text, &e))?
    };
    if file.swimmers.len() < 2 {
        bail!(
            "swimmer file {} lists {} swimmer(s); at least 2 are needed",
            path.display(),
            file.swimmers.len()
        );
    }
    Ok(file)
}

/// Deserializes the list of swimmers, each checked, all of one dimension.
fn swimmers<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<SwimmerSpec>, D::Error> {
    d.deserialize_seq(SwimmersVisitor)
}

thread_local! {
    /// The number (from 1) of the swimmer being read, for the messages of the
    /// checks made where a vector stands (whose errors then carry its position).
    static CURRENT: std::cell::Cell<usize> = const { std::cell::Cell::new(1) };
    /// The number of components of the first vector read: every vector's.
    static DIM: std::cell::Cell<Option<usize>> = const { std::cell::Cell::new(None) };
}

/// Visits the list of swimmers.
struct SwimmersVisitor;

impl<'de> Visitor<'de> for SwimmersVisitor {
    type Value = Vec<SwimmerSpec>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a list of swimmers")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut out: Vec<SwimmerSpec> = Vec::new();
        CURRENT.set(1);
        DIM.set(None);
        while let Some(s) = seq.next_element::<Checked>()? {
            let s = s.0;
            if let Some(first) = out.first()
                && first.centre.len() != s.centre.len()
            {
                return Err(de::Error::custom(format!(
                    "swimmer {} has {} components, the first swimmer {}; all must have the same number",
                    out.len() + 1,
                    s.centre.len(),
                    first.centre.len()
                )));
            }
            out.push(s);
            CURRENT.set(out.len() + 1);
        }
        Ok(out)
    }
}

/// One swimmer, checked: vectors of 2 or 3 finite components, of one length, with
/// a non-zero orientation.
struct Checked(SwimmerSpec);

/// A swimmer as written, each vector checked where it stands (so that a TOML
/// error points at the vector).
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    /// Centre.
    centre: Vector,
    /// Orientation, which must have a direction.
    orientation: Orientation,
    /// Speed U, in [0.01, 100].
    #[serde(default)]
    speed: Option<Ratio<Speed>>,
    /// Length ℓ, in [0.01, 100].
    #[serde(default)]
    length: Option<Ratio<Length>>,
}

/// What a [`Ratio`] is.
trait Named {
    const NAME: &'static str;
}
/// The speed of a swimmer.
struct Speed;
impl Named for Speed {
    const NAME: &'static str = "speed";
}
/// The length of a swimmer.
struct Length;
impl Named for Length {
    const NAME: &'static str = "length";
}

/// A speed or length in the range of `cohesion_model::Species::new`, checked where it
/// stands (any number, also `nan` or `inf`, reaches the check, whose message names
/// the swimmer and the value).
struct Ratio<N>(f64, std::marker::PhantomData<N>);

impl<'de, N: Named> serde::Deserialize<'de> for Ratio<N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let x = f64::deserialize(d)?;
        let (lo, hi) = (PairParameters::MIN_RATIO, PairParameters::MAX_RATIO);
        if !(lo..=hi).contains(&x) {
            return Err(de::Error::custom(format!(
                "{} of swimmer {} must be between {lo} and {hi}, got {x}",
                N::NAME,
                CURRENT.get()
            )));
        }
        Ok(Ratio(x, std::marker::PhantomData))
    }
}

/// A vector of 2 or 3 finite components.
struct Vector(Vec<f64>);

impl<'de> serde::Deserialize<'de> for Vector {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<Finite>::deserialize(d)?;
        let n = v.len();
        let bad = |m: String| Err(de::Error::custom(m));
        if !(2..=3).contains(&n) {
            return bad(format!("a vector has {n} components, need 2 or 3"));
        }
        match DIM.get() {
            None => DIM.set(Some(n)),
            Some(d) if d != n => {
                return bad(format!(
                    "a vector of swimmer {} has {n} components, the first vector {d}; all must have the same number",
                    CURRENT.get()
                ));
            }
            Some(_) => {}
        }
        Ok(Vector(v.into_iter().map(|x| x.0).collect()))
    }
}

/// A finite number.
struct Finite(f64);

impl<'de> serde::Deserialize<'de> for Finite {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let x = f64::deserialize(d)?;
        if !x.is_finite() {
            return Err(de::Error::custom(format!("{x} is not a finite number")));
        }
        Ok(Finite(x))
    }
}

/// A vector that can be normalised.
struct Orientation(Vec<f64>);

impl<'de> serde::Deserialize<'de> for Orientation {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vector::deserialize(d)?.0;
        let square: f64 = v.iter().map(|x| x * x).sum();
        let i = CURRENT.get();
        if square == 0.0 {
            return Err(de::Error::custom(format!(
                "orientation of swimmer {i} has zero length"
            )));
        }
        if !square.is_finite() {
            return Err(de::Error::custom(format!(
                "orientation of swimmer {i} cannot be normalised (its length overflows)"
            )));
        }
        Ok(Orientation(v))
    }
}

impl<'de> serde::Deserialize<'de> for Checked {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let Raw {
            centre: Vector(centre),
            orientation: Orientation(orientation),
            speed,
            length,
        } = Raw::deserialize(d)?;
        if centre.len() != orientation.len() {
            return Err(de::Error::custom(format!(
                "centre has {} components and orientation {}; they must have the same number",
                centre.len(),
                orientation.len()
            )));
        }
        Ok(Checked(SwimmerSpec {
            centre,
            orientation,
            speed: speed.map(|r| r.0),
            length: length.map(|r| r.0),
        }))
    }
}
