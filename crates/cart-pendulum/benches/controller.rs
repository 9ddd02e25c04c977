//! Native timings of the controller: the LQR design (once per run), a 10 s LQR-balanced run
//! against the same run with no controller, and one live frame of "Balance it yourself"
//! (1/60 s at Δt = 1 ms, the page's per-frame work in live mode).

use cart_pendulum::{Config, Controller, Forcing, State};
use core::f64::consts::PI;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn balancing(controller: Controller) -> Config {
    let mut config = Config {
        forcing: Forcing::ZERO,
        initial: State::new(0.0, PI - 0.2, 0.0, 0.0),
        duration: 10.0,
        ..Config::default()
    };
    config.control.controller = controller;
    config
}

fn controller(c: &mut Criterion) {
    let mut group = c.benchmark_group("controller");
    let config = balancing(Controller::Lqr);
    group.bench_function("lqr_design", |b| {
        b.iter(|| black_box(&config).lqr().unwrap())
    });
    for controller in [Controller::None, Controller::Lqr, Controller::SwingUp] {
        let config = balancing(controller);
        let mut rows = vec![0.0; (config.steps() + 1) * 5];
        group.bench_function(format!("run10s_{}", controller.name()), |b| {
            b.iter(|| black_box(&config).write_rows(&mut rows).unwrap().0)
        });
    }
    let frame = Config {
        forcing: Forcing {
            amplitude: 20.0,
            frequency: 0.0,
            phase: PI / 2.0,
            ..Forcing::ZERO
        },
        initial: State::new(0.0, PI - 0.05, 0.0, 0.0),
        duration: 0.017,
        ..Config::default()
    };
    let mut rows = vec![0.0; (frame.steps() + 1) * 5];
    group.bench_function("live_frame_17_steps", |b| {
        b.iter(|| black_box(&frame).write_rows(&mut rows).unwrap().0)
    });
    group.finish();
}

criterion_group!(benches, controller);
criterion_main!(benches);
