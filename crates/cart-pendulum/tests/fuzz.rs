//! A time-bounded fuzz run over the core: random configurations from the whole documented
//! ranges (log-uniform where ratios matter) must give finite samples or a reported
//! divergence, never a panic or a non-finite number.
//!
//! `CART_PENDULUM_FUZZ_SECONDS` sets the budget (default 10 s); for a long run:
//! `CART_PENDULUM_FUZZ_SECONDS=600 cargo test --release -p cart-pendulum --test fuzz -- --nocapture`.

use cart_pendulum::{limits, Config, FieldRange, Forcing, Integrator, Parameters, State, Waveform};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config as RunnerConfig, TestRng, TestRunner};
use std::time::{Duration, Instant};

/// Log-uniform over a positive range: covers 1 g carts under 1 t bobs as often as the
/// middle of the range.
fn log_within(range: FieldRange, floor: f64) -> impl Strategy<Value = f64> {
    let (lo, hi) = (range.min.max(floor).ln(), range.max.ln());
    (lo..=hi).prop_map(f64::exp)
}

fn within(range: FieldRange) -> impl Strategy<Value = f64> {
    range.min..=range.max
}

fn config() -> impl Strategy<Value = Config> {
    let params = (
        log_within(limits::M1, 1e-3),
        log_within(limits::M2, 1e-3),
        log_within(limits::L, 1e-3),
        within(limits::G),
        within(limits::B_CART),
        within(limits::B_PIVOT),
        within(limits::K_SPRING),
    )
        .prop_map(|(m1, m2, l, g, b_cart, b_pivot, k_spring)| Parameters {
            m1,
            m2,
            l,
            g,
            b_cart,
            b_pivot,
            k_spring,
        });
    let forcing = (
        within(limits::AMPLITUDE),
        within(limits::FREQUENCY),
        within(limits::PHASE),
        proptest::bool::ANY,
    )
        .prop_map(|(amplitude, frequency, phase, cos)| Forcing {
            amplitude,
            frequency,
            phase,
            waveform: if cos { Waveform::Cos } else { Waveform::Sin },
        });
    let initial = (
        within(limits::X0),
        within(limits::THETA0),
        within(limits::XDOT0),
        within(limits::THETADOT0),
    )
        .prop_map(|(x, th, xd, thd)| State::new(x, th, xd, thd));
    let integrator = proptest::sample::select(Integrator::ALL.to_vec());
    (
        params,
        forcing,
        initial,
        integrator,
        log_within(limits::DT, 1e-5),
        1usize..300,
    )
        .prop_map(|(params, forcing, initial, integrator, dt, steps)| Config {
            params,
            forcing,
            initial,
            integrator,
            dt,
            duration: dt * steps as f64,
            ..Config::default()
        })
}

/// Cases every run covers, however slow the machine: the same ones each time (fixed seed).
const MIN_CASES: u64 = 2000;

#[test]
fn random_valid_configs_never_panic_and_never_yield_non_finite_samples() {
    let seconds: f64 = std::env::var("CART_PENDULUM_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10.0);
    let budget = Duration::from_secs_f64(seconds);
    let mut runner = TestRunner::new_with_rng(
        RunnerConfig::default(),
        TestRng::from_seed(proptest::test_runner::RngAlgorithm::ChaCha, &[7; 32]),
    );
    let strategy = config();
    let start = Instant::now();
    let (mut cases, mut diverged, mut samples) = (0u64, 0u64, 0u64);
    // The fixed seed makes the first MIN_CASES cases the same on every machine; the time
    // budget adds as many more as the machine manages.
    while cases < MIN_CASES || start.elapsed() < budget {
        let config = strategy.new_tree(&mut runner).unwrap().current();
        let mut trajectory = config
            .trajectory()
            .unwrap_or_else(|e| panic!("{config:?}: {e}"));
        for sample in &mut trajectory {
            assert!(
                sample.state.to_array().iter().all(|v| v.is_finite()),
                "{config:?}"
            );
            samples += 1;
        }
        diverged += u64::from(trajectory.diverged_at().is_some());
        cases += 1;
    }
    println!(
        "fuzz: {cases} cases (the first {MIN_CASES} from a fixed seed; {diverged} reported divergence), {samples} samples in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    assert!(cases > 0);
}
