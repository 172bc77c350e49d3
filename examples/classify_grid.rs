//! Classify a grid of planar configurations in memory and print the class fractions
//! (a coarse version of the paper's Fig. 9, the Δθ = 0 phase diagram of the 3D model).
//!
//! Run: `cargo run --release --example classify_grid`

use cohesion::model::ModelKind;
use cohesion::studies::sweep::{
    Axis, ClassCounts, Discard, PlanarGrid, SweepOptions, sweep_planar,
};
use cohesion::studies::{ClassifyOptions, Silent, StudyError};

fn main() -> Result<(), StudyError> {
    let grid = PlanarGrid {
        dx: Axis::new(-3.0, 3.0, 25),
        dy: Axis::new(-3.0, 3.0, 25),
        dtheta: vec![0.0],
    };
    let points = grid.points()?;
    let result = sweep_planar(
        ModelKind::ThreeD,
        &points,
        &ClassifyOptions::default(),
        &SweepOptions::default(),
        &Silent,
        &Discard,
    )?;
    let counts = ClassCounts::of(&result.items);
    println!("{} configurations of the 3D model at Δθ = 0:", counts.total);
    for (class, fraction) in counts.fractions().classes {
        println!("  {class:<14} {fraction:.4}");
    }
    println!("  cohesive       {:.4}", counts.fractions().cohesive);
    Ok(())
}
