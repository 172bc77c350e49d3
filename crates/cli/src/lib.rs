//! The application layer of `cohesion`: the commands of the `cohesion` binary as
//! library functions (so that tests and other programs can call them), the studies
//! that compose the model's maps with the analysis crate's algorithms (equilibria,
//! the cohesion boundary), and all input/output (swimmer files, CSV, JSON, SVG).
#![warn(missing_docs)]

pub mod angle;

/// The vortex-ring pair used by `--model ring` (M = 64 points, core 0.1, uniform).
pub fn ring_pair() -> cohesion_model::RingPair {
    cohesion_model::RingPair {
        model: cohesion_model::RingModel::standard(),
    }
}
pub mod bench;
pub mod boundary;
pub mod chart;
pub mod classify;
pub mod demo;
pub mod equilibria;
pub mod figure;
pub mod geometry;
pub mod heteroclinic;
pub mod milling;
pub mod nonplanar;
pub mod npsweep;
pub mod orbit;
pub mod output;
pub mod phase;
pub mod plot;
pub mod report;
pub mod sampling;
pub mod school;
pub mod screw;
pub mod simulate;
pub mod speed;
pub mod streamlines;
pub mod sweep;
pub mod swimmer_file;
pub mod transverse;
