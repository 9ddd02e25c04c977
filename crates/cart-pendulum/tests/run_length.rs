//! How long a run may be: at least one step, and at most MAX_SAMPLES samples when stored.

use cart_pendulum::{Config, ConfigError};

#[test]
fn a_duration_shorter_than_one_step_is_refused_naming_both() {
    let config = Config {
        duration: 0.0004,
        dt: 0.001,
        ..Config::default()
    };
    let error = config.validate().unwrap_err();
    assert_eq!(error.field(), "duration");
    assert_eq!(
        error.to_string(),
        "duration = 0.0004 s is shorter than one time step dt = 0.001 s: raise duration or lower dt"
    );
    assert!(matches!(
        config.stream(),
        Err(ConfigError::DurationBelowStep { .. })
    ));
    // Half a step or more rounds to one step: a run of t = 0 and t = Δt.
    let one_step = Config {
        duration: 0.0006,
        ..config
    };
    assert_eq!(one_step.trajectory().unwrap().count(), 2);
}

#[test]
fn a_streamed_run_may_exceed_the_stored_sample_cap() {
    let long = Config {
        duration: 20.0,
        dt: 1e-5,
        ..Config::default()
    };
    assert!(matches!(
        long.validate(),
        Err(ConfigError::TooManySamples { .. })
    ));
    assert!(long.stream().is_ok());
}

#[test]
fn divergence_advice_never_suggests_what_is_already_chosen() {
    let mut config = Config::default(); // RK4 at Δt = 1 ms
    let advice = config.divergence_advice();
    assert!(advice.lower_dt && advice.adaptive && advice.stiff_mass_ratio.is_none());
    config.integrator = cart_pendulum::Integrator::Dopri5;
    config.dt = cart_pendulum::limits::DT.min;
    config.params.m1 = 1e-3;
    config.params.m2 = 1000.0;
    let advice = config.divergence_advice();
    assert!(!advice.lower_dt && !advice.adaptive);
    assert_eq!(advice.stiff_mass_ratio, Some(1e6));
}
