//! The model crate's error type.

/// Errors raised when a swimmer configuration or model choice is invalid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A number that must be finite is not.
    #[error("{name} must be finite, got {value}")]
    NonFinite {
        /// Which quantity.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// An orientation vector has zero (or numerically zero) length.
    /// The message numbers the swimmer from 1 (`docs/data.md`).
    #[error("orientation of swimmer {} has zero length: {vector:?}", .index + 1)]
    ZeroOrientation {
        /// Position of the swimmer in its list (0-based; messages print it + 1).
        index: usize,
        /// The vector given.
        vector: Vec<f64>,
    },
    /// Two swimmers start in contact. The message numbers the swimmers from 1.
    #[error(
        "swimmers {} and {} overlap at the start: {what} distance {distance:.6} is below the contact distance {limit}",
        .i + 1,
        .j + 1
    )]
    Overlap {
        /// Position of the first swimmer in its list (0-based; messages print it + 1).
        i: usize,
        /// Position of the second swimmer (0-based; messages print it + 1).
        j: usize,
        /// `"charge"` (source/sink to source/sink) or `"body"` (segment to segment).
        what: &'static str,
        /// Their distance.
        distance: f64,
        /// The contact distance it violates.
        limit: f64,
    },
    /// A configuration needs at least this many swimmers.
    #[error("need at least {need} swimmers, got {got}")]
    TooFewSwimmers {
        /// Required number.
        need: usize,
        /// Given number.
        got: usize,
    },
    /// A vector has the wrong number of components.
    #[error("{name} has {got} components, expected {expected}")]
    WrongLength {
        /// Which quantity.
        name: String,
        /// Components given.
        got: usize,
        /// Components expected.
        expected: String,
    },
    /// A configuration is not planar where a planar one is required.
    #[error("the {model} model is planar, but {name} has a non-zero z component {value}")]
    NotPlanar {
        /// The model name.
        model: &'static str,
        /// Which quantity.
        name: String,
        /// The z component.
        value: f64,
    },
    /// An unknown model name.
    #[error("unknown model {0:?} (expected \"3d\", \"2d\" or \"ring\")")]
    UnknownModel(String),
    /// A parameter outside its range.
    #[error("{name} must be {range}, got {value}")]
    OutOfRange {
        /// Which parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The range, in words.
        range: &'static str,
    },
    /// A per-swimmer parameter (speed, length) outside its range; the message
    /// numbers the swimmer from 1.
    #[error("{what} of swimmer {} must be {range}, got {value}", .index + 1)]
    SwimmerOutOfRange {
        /// Position of the swimmer in its list (0-based; messages print it + 1).
        index: usize,
        /// `"speed"` or `"length"`.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The range, in words.
        range: &'static str,
    },
    /// A contact or divergence distance that is not positive and finite.
    #[error("{name} must be positive and finite, got {value}")]
    BadParameter {
        /// Which parameter.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

/// Checks that `value` is finite, naming it in the error.
pub fn finite(name: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::NonFinite {
            name: name.to_string(),
            value,
        })
    }
}
