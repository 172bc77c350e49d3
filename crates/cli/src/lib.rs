//! The command line of `cohesion`: clap arguments converted into the options of
//! `cohesion-studies`, the files (CSV, JSON, checkpoints, resume, merge), progress
//! bars, printing and exit codes. The studies live in `cohesion-studies`, the
//! figures in `cohesion-plot`.
#![warn(missing_docs)]

pub mod angle;
pub mod args;
pub mod bench;
pub mod benchgrid;
pub mod boundary;
pub mod boundary_edge;
pub mod classify;
pub mod config;
pub mod continuation;
pub mod counted;
pub mod demo;
pub mod ensemble;
pub mod equilibria;
pub mod fieldcost;
pub mod figure;
pub mod files;
pub mod flags;
pub mod heteroclinic;
pub mod interrupt;
pub mod json;
pub mod limits;
pub mod milling;
pub mod npsweep;
pub mod num;
pub mod orbit;
pub mod output;
pub mod pairflags;
pub mod phase;
pub mod plot;
pub mod points_file;
pub mod progress;
pub mod report;
pub mod report_unequal;
pub mod sampling;
pub mod school;
pub mod schoolbench;
pub mod simulate;
pub mod slurm;
pub mod speed;
pub mod streamlines;
pub mod sweep;
pub mod sweep_files;
pub mod swimmer_file;
pub mod text_file;
pub mod transverse;
