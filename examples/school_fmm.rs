//! A school of 1 000 swimmers in a random sphere, stepped a few times with the fast
//! multipole summation, and its group metrics over time.
//!
//! Run: `cargo run --release --example school_fmm`

use cohesion::model::ModelKind;
use cohesion::studies::school::{
    Arrangement, Recorder, SchoolOptions, Start, Summation, initial_group, run_school,
};
use cohesion::studies::{Silent, StudyError};

fn main() -> Result<(), StudyError> {
    let arrangement = Arrangement::Sphere {
        n: 1000,
        density: 0.05,
        noise: 0.0,
        seed: 1,
    };
    let x = initial_group(ModelKind::ThreeD, &arrangement)?;
    let options = SchoolOptions {
        t_end: 0.2,
        dt: 0.02,
        metrics_dt: 0.05,
        snapshot_dt: 0.2,
        summation: Summation::Fmm,
        accuracy: 1e-6,
        ..SchoolOptions::default()
    };
    let mut recorder = Recorder::default();
    let run = run_school(Start::Fresh(x), &options, &mut recorder, &Silent)?;
    println!("     t  alive  subgroups  largest  polarisation  milling");
    for m in &recorder.metrics {
        println!(
            "{:6.2}  {:5}  {:9}  {:7}  {:12.6}  {:7.6}",
            m.t, m.alive, m.subgroups, m.largest, m.polarisation, m.milling
        );
    }
    println!(
        "{} of {} swimmers left at t = {}{}",
        run.summary.alive,
        run.summary.swimmers,
        run.summary.t_final,
        run.summary
            .stopped
            .map_or(String::new(), |s| format!(" ({s})"))
    );
    Ok(())
}
