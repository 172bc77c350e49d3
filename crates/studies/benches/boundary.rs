//! Benchmarks of the continuation of the cohesion boundary: one branch of the 3D
//! locus from near its branch point to |Δy| = 50 (the continuation alone), and the
//! whole `cohesion boundary` study (line, branch points, four branches, eigenvalues).
//!
//! `cargo bench -p cohesion-studies --bench boundary`; the points per branch are printed
//! once so that points per second follow from the reported time.

use std::hint::black_box;

use cohesion_analysis::{ContinuationOptions, continue_curve};
use cohesion_model::{AlignedEquilibria, Kernel3d, ModelKind, PlanarPair};
use cohesion_studies::pair::BoundaryOptions;
use cohesion_studies::pair::boundary::boundary;
use criterion::{Criterion, criterion_group, criterion_main};

fn one_branch() -> usize {
    let map = AlignedEquilibria::<PlanarPair<Kernel3d>>::source_sink();
    let opts = ContinuationOptions {
        step: 0.005,
        max_step: 2.0,
        max_turn: 0.15,
        lower: vec![-200.0, -50.0],
        upper: vec![200.0, 50.0],
        ..Default::default()
    };
    let c = continue_curve(&map, &[0.001, 0.5556], &[1.0, 0.0], &opts).expect("continuation");
    c.points.len()
}

fn benches(c: &mut Criterion) {
    eprintln!("one branch: {} points", one_branch());
    c.bench_function("boundary_3d_one_branch_to_50", |b| {
        b.iter(|| black_box(one_branch()))
    });
    c.bench_function("boundary_3d_study_four_branches", |b| {
        b.iter(|| {
            let options = BoundaryOptions {
                max_separation: 50.0,
            };
            boundary(black_box(ModelKind::ThreeD), &options).expect("boundary")
        })
    });
}

criterion_group!(group, benches);
criterion_main!(group);
