//! Property tests: any configuration inside the documented ranges runs to a finite end or
//! stops with a reported divergence; anything outside is refused with its field named.

use cart_pendulum::{
    limits, Config, ConfigError, FieldRange, Forcing, Integrator, Parameters, State, Waveform,
};
use proptest::prelude::*;

fn within(range: FieldRange) -> impl Strategy<Value = f64> {
    let lo = if range.min_exclusive {
        range.min + 1e-6 * (range.max - range.min)
    } else {
        range.min
    };
    lo..=range.max
}

fn integrator() -> impl Strategy<Value = Integrator> {
    prop::sample::select(Integrator::ALL.to_vec())
}

prop_compose! {
    fn valid_config()(
        m1 in within(limits::M1), m2 in within(limits::M2), l in within(limits::L),
        g in within(limits::G), b_cart in within(limits::B_CART), b_pivot in within(limits::B_PIVOT),
        amplitude in within(limits::AMPLITUDE), frequency in within(limits::FREQUENCY),
        phase in within(limits::PHASE), cos in any::<bool>(),
        x0 in within(limits::X0), theta0 in within(limits::THETA0),
        xdot0 in within(limits::XDOT0), thetadot0 in within(limits::THETADOT0),
        integrator in integrator(), dt in within(limits::DT),
    ) -> Config {
        Config {
            params: Parameters { m1, m2, l, g, b_cart, b_pivot, k_spring: 0.0 },
            forcing: Forcing { amplitude, frequency, phase, waveform: if cos { Waveform::Cos } else { Waveform::Sin } },
            initial: State::new(x0, theta0, xdot0, thetadot0),
            integrator,
            dt,
            // Bounded so each case stays cheap; at least one step.
            duration: (dt * 400.0).min(2.0),
            ..Config::default()
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn valid_configs_give_finite_samples_or_a_reported_divergence(config in valid_config()) {
        let mut trajectory = config.trajectory().unwrap();
        let mut count = 0;
        for sample in &mut trajectory {
            prop_assert!(sample.state.to_array().iter().all(|v| v.is_finite()));
            prop_assert!(sample.t.is_finite());
            count += 1;
        }
        match trajectory.diverged_at() {
            None => prop_assert_eq!(count, config.steps() + 1),
            Some(t) => {
                prop_assert!(count >= 1 && count <= config.steps());
                prop_assert_eq!(t, count as f64 * config.dt);
            }
        }
    }

    #[test]
    fn out_of_range_numbers_are_refused_naming_their_field(
        config in valid_config(),
        which in 0usize..15,
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(-1e9), Just(1e9)],
    ) {
        let mut c = config;
        let mut slots: [(&str, &mut f64); 15] = [
            ("m1", &mut c.params.m1), ("m2", &mut c.params.m2), ("l", &mut c.params.l),
            ("g", &mut c.params.g), ("b_cart", &mut c.params.b_cart), ("b_pivot", &mut c.params.b_pivot),
            ("amplitude", &mut c.forcing.amplitude), ("frequency", &mut c.forcing.frequency),
            ("phase", &mut c.forcing.phase), ("x0", &mut c.initial.q.x), ("theta0", &mut c.initial.q.y),
            ("xdot0", &mut c.initial.qdot.x), ("thetadot0", &mut c.initial.qdot.y),
            ("dt", &mut c.dt), ("duration", &mut c.duration),
        ];
        let (field, slot) = &mut slots[which];
        let field = *field;
        **slot = bad;
        let err = c.validate().unwrap_err();
        prop_assert_eq!(err.field(), field);
        prop_assert!(err.to_string().contains("allowed is"));
    }
}

#[test]
fn a_run_longer_than_the_sample_cap_is_refused_as_a_duration_error() {
    let config = Config {
        dt: 1e-5,
        duration: 600.0,
        ..Config::default()
    };
    let err = config.validate().unwrap_err();
    assert!(matches!(err, ConfigError::TooManySamples { .. }));
    assert_eq!(err.field(), "duration");
    assert!(err.to_string().contains("at most 1000000"), "{err}");
}

#[test]
fn the_reports_euler_with_a_huge_step_diverges_and_keeps_the_good_samples() {
    // Experiment 1 at Δt = 0.1 s: the scheme's energy gain compounds until the energy is
    // ten times what the start could supply.
    let config = Config {
        dt: 0.1,
        ..cart_pendulum::experiment(1).unwrap().config
    };
    assert_eq!(config.integrator, Integrator::SeedEuler);
    let mut trajectory = config.trajectory().unwrap();
    let samples: Vec<_> = (&mut trajectory).collect();
    let t = trajectory.diverged_at().expect("expected divergence");
    assert!(t > 1.0 && t < 20.0, "diverged at {t}");
    assert!((samples.last().unwrap().t + config.dt - t).abs() < 1e-12);
    assert!(samples
        .iter()
        .all(|s| s.state.is_bounded(cart_pendulum::DIVERGENCE_LIMIT)));
    // The same set-up under RK4 stays healthy.
    let rk4 = Config {
        integrator: Integrator::Rk4,
        ..config
    };
    let mut healthy = rk4.trajectory().unwrap();
    assert_eq!((&mut healthy).count(), 201);
    assert_eq!(healthy.diverged_at(), None);
}

#[test]
fn names_parse_back_and_unknown_names_are_refused() {
    for i in Integrator::ALL {
        assert_eq!(i.name().parse::<Integrator>().unwrap(), i);
    }
    assert_eq!(
        "euler".parse::<Integrator>().unwrap_err(),
        ConfigError::UnknownIntegrator
    );
    assert_eq!("cos".parse::<Waveform>().unwrap(), Waveform::Cos);
    assert!("tan"
        .parse::<Waveform>()
        .unwrap_err()
        .to_string()
        .contains("\"sin\" or \"cos\""));
}
