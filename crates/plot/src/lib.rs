//! SVG figures of the studies of `cohesion`, drawn from their typed results.
//!
//! Every function returns the SVG document as a `String`: this crate writes no file
//! (the caller decides where the text goes, and writes it safely). Only the SVG
//! backend of plotters is used, without fonts (`../shared/facts.md`): text is laid out
//! with an approximate width and rendered by the viewer's sans-serif font.
//!
//! The engine never depends on its viewer: `cohesion-studies` does not know this
//! crate exists.
#![warn(missing_docs)]

pub mod bifurcation;
pub mod chart;
pub mod chartlayout;
pub mod classes;
mod error;
pub mod flow;
pub mod glyphs;
pub mod legend;
pub mod lines;
pub mod orbit;
pub mod pair;
pub mod phase;
pub mod raster;
pub mod school;
pub mod stability;
pub mod svgtext;
pub mod ticks;
pub mod trajectory;

pub use error::{PlotError, Result};

/// The model's name in a title: "3D source–sink model", "2D source–sink model",
/// "vortex-ring model".
pub fn model_name(model: cohesion_model::ModelKind) -> &'static str {
    match model {
        cohesion_model::ModelKind::ThreeD => "3D source–sink model",
        cohesion_model::ModelKind::TwoD => "2D source–sink model",
        cohesion_model::ModelKind::Ring => "vortex-ring model",
    }
}
