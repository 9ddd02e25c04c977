//! Native throughput of each integrator on the report's experiment 2 (20 s at Δt = 1 ms,
//! 20 000 steps, rows written into a caller's buffer as the wasm binding does).
//! `cargo xtask bench` reads criterion's estimates from `target/criterion`.

use cart_pendulum::{experiment, Config, Integrator};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;

fn experiment_2_run_of_20_s(c: &mut Criterion) {
    let mut group = c.benchmark_group("experiment2_run20s");
    for integrator in Integrator::ALL {
        let config = Config {
            integrator,
            ..experiment(2).unwrap().config
        };
        let mut rows = vec![0.0; (config.steps() + 1) * 5];
        group.throughput(Throughput::Elements(config.steps() as u64));
        group.bench_function(integrator.name(), |b| {
            b.iter(|| {
                let (written, _) = black_box(&config).write_rows(&mut rows).unwrap();
                black_box(written)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, experiment_2_run_of_20_s);
criterion_main!(benches);
