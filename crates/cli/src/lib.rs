//! The application layer of `cohesion`: the commands of the `cohesion` binary as
//! library functions (so that tests and other programs can call them), the studies
//! that compose the model's maps with the analysis crate's algorithms (equilibria,
//! the cohesion boundary), and all input/output (swimmer files, CSV, JSON, SVG).
#![warn(missing_docs)]

pub mod angle;

/// Evaluates `$body` with `$pair` bound to the pair model of `$model` (a
/// `cohesion_model::ModelKind`): the source–sink `PlanarPair` with the 3D or 2D
/// kernel, or the vortex-ring pair; the one place where a run-time model choice
/// becomes a type.
#[macro_export]
macro_rules! with_pair {
    ($model:expr, $pair:ident => $body:expr) => {
        match $model {
            cohesion_model::ModelKind::ThreeD => {
                let $pair = cohesion_model::PlanarPair::<cohesion_model::Kernel3d>::new();
                $body
            }
            cohesion_model::ModelKind::TwoD => {
                let $pair = cohesion_model::PlanarPair::<cohesion_model::Kernel2d>::new();
                $body
            }
            cohesion_model::ModelKind::Ring => {
                let $pair = $crate::ring_pair();
                $body
            }
        }
    };
}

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
pub mod config;
pub mod demo;
pub mod ensemble;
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
pub mod schoolbench;
pub mod screw;
pub mod simulate;
pub mod speed;
pub mod streamlines;
pub mod sweep;
pub mod swimmer_file;
pub mod transverse;
