//! The plot crate's error type.

/// Errors raised while drawing.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlotError {
    /// plotters could not draw (the message is plotters' own, without its internals).
    #[error("plotting failed: {0}")]
    Draw(String),
    /// The data cannot be drawn (empty, or no finite point).
    #[error("nothing to plot: {0}")]
    NoData(String),
}

/// The plot crate's result type.
pub type Result<T, E = PlotError> = std::result::Result<T, E>;

/// Maps a plotters error to [`PlotError::Draw`] by its message.
pub(crate) fn draw<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Draw(e.to_string())
}
