//! Benchmarks of the vector fields: the reduced planar pair field (with and without
//! its Jacobian), the N-swimmer field at N = 2, 100, 1000, and the vortex-ring pair
//! field (closed form against the discretised double sum).
//!
//! Run with `cargo bench -p cohesion-model --bench fields`; criterion reports the time
//! per evaluation and, through `Throughput::Elements`, evaluations (or swimmers) per
//! second.

use std::hint::black_box;

use cohesion_model::nalgebra::Vector3;
use cohesion_model::{
    FreeSwimmers, Kernel, Kernel2d, Kernel3d, PlanarPair, Swimmer, VectorField, pack,
};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

fn reduced<K: Kernel>(c: &mut Criterion) {
    let f = PlanarPair::<K>::new();
    let q = [0.7, 1.3, 0.2];
    let mut g = c.benchmark_group(format!("reduced_pair_{}", K::NAME));
    g.throughput(Throughput::Elements(1));
    g.bench_function("field", |b| b.iter(|| f.field(black_box(&q))));
    g.bench_function("field_and_jacobian", |b| {
        b.iter(|| f.field_and_jacobian(black_box(&q)))
    });
    g.finish();
}

/// N swimmers on a jittered cubic lattice of spacing 2, aligned along +y.
fn lattice(n: usize) -> Vec<f64> {
    let side = (n as f64).cbrt().ceil() as usize;
    let s: Vec<Swimmer<3>> = (0..n)
        .map(|i| {
            let (a, b, c) = (i % side, (i / side) % side, i / (side * side));
            let jitter = 0.1 * ((i * 7919) % 13) as f64 / 13.0;
            Swimmer::new(
                i,
                Vector3::new(2.0 * a as f64 + jitter, 2.0 * b as f64, 2.0 * c as f64),
                Vector3::new(jitter, 1.0, 0.0),
            )
            .unwrap()
        })
        .collect();
    pack(&s)
}

fn group(c: &mut Criterion) {
    let mut g = c.benchmark_group("n_swimmer_field_3d");
    for n in [2usize, 100, 1000] {
        let x = lattice(n);
        let f = FreeSwimmers::<Kernel3d, 3>::new(n);
        let mut out = vec![0.0; x.len()];
        g.throughput(Throughput::Elements(1));
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| f.eval(0.0, black_box(&x), &mut out))
        });
    }
    g.finish();
}

/// The ring pair field: the closed-form model (fitting points by distance) against the
/// discretised double sum it replaced (M = 64), in one process, with the error of each
/// against the continuous limit (the closed form fitted over 2048 points) printed
/// first.
fn rings(c: &mut Criterion) {
    use cohesion_model::ring::CoreModel;
    use cohesion_model::ring::discrete::DiscreteRingPair;
    let pair = cohesion_model::RingPair {
        model: cohesion_model::RingModel::standard(),
    };
    let discrete = DiscreteRingPair::new(64, 0.1, CoreModel::Uniform).expect("valid model");
    let limit = cohesion_model::RingPair {
        model: cohesion_model::RingModel {
            points: 2048,
            ..pair.model
        },
    };
    let q = [1.6, 0.4, 0.3];
    let f = limit.field(&q);
    let err = |g: [f64; 3]| (0..3).map(|k| (g[k] - f[k]).powi(2)).sum::<f64>().sqrt();
    eprintln!(
        "ring pair field at {q:?}: error against the continuous limit: closed form {:.2e}, discrete double sum {:.2e}",
        err(pair.field(&q)),
        err(discrete.field(&q))
    );
    let mut g = c.benchmark_group("ring_pair_m64");
    g.throughput(Throughput::Elements(1));
    g.bench_function("closed_form_field", |b| {
        b.iter(|| pair.field(black_box(&q)))
    });
    g.bench_function("closed_form_field_and_jacobian", |b| {
        b.iter(|| pair.field_and_jacobian(black_box(&q)))
    });
    g.bench_function("discrete_field", |b| {
        b.iter(|| discrete.field(black_box(&q)))
    });
    g.finish();
}

criterion_group!(
    benches,
    reduced::<Kernel3d>,
    reduced::<Kernel2d>,
    group,
    rings
);
criterion_main!(benches);
