//! The report's four experiments (its Figures 5–8), as ready configurations.

use crate::config::Config;
use crate::dynamics::Parameters;
use crate::forcing::{Forcing, Waveform};
use crate::integrate::Integrator;
use crate::state::State;

/// The experiment numbers [`experiment`] knows.
pub const EXPERIMENT_NUMBERS: [u8; 4] = [1, 2, 3, 4];

/// One of the report's experiments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    /// 1 to 4, as numbered in docs/physics.md.
    pub number: u8,
    /// The report's figure that shows it (5 to 8).
    pub figure: u8,
    /// A label naming the figure and the forcing, as the page's preset menu shows it.
    pub label: &'static str,
    /// What the report says it shows.
    pub lesson: &'static str,
    /// The set-up: 20 s at Δt = 1 ms under the report's own integrator.
    pub config: Config,
}

/// Experiment `number` (1–4) with the report's values, or `None`.
pub fn experiment(number: u8) -> Option<Experiment> {
    const SIXTY_DEG_RAD: f64 = core::f64::consts::FRAC_PI_3;
    let sine = Forcing::default();
    let (figure, label, lesson, forcing, theta0, m2) = match number {
        1 => (
            5,
            "Experiment 1 · Figure 5 · f = 0, θ₀ = −60°",
            "with no force, both cart and pendulum oscillate",
            Forcing::ZERO,
            -SIXTY_DEG_RAD,
            0.3,
        ),
        2 => (
            6,
            "Experiment 2 · Figure 6 · f = 2 sin πt",
            "the cart keeps moving right for the whole 20 s",
            sine,
            0.0,
            0.3,
        ),
        3 => (
            7,
            "Experiment 3 · Figure 7 · f = 2 cos πt",
            "a 90° phase shift: the cart now reverses direction",
            Forcing {
                waveform: Waveform::Cos,
                ..sine
            },
            0.0,
            0.3,
        ),
        4 => (
            8,
            "Experiment 4 · Figure 8 · f = 2 sin πt, m₂ = 1 kg, θ₀ = −60°",
            "a heavier bob and a large start angle: reversals again",
            sine,
            -SIXTY_DEG_RAD,
            1.0,
        ),
        _ => return None,
    };
    Some(Experiment {
        number,
        figure,
        label,
        lesson,
        config: Config {
            params: Parameters {
                m2,
                ..Parameters::default()
            },
            forcing,
            initial: State::new(0.0, theta0, 0.0, 0.0),
            integrator: Integrator::SeedEuler,
            dt: 1e-3,
            duration: 20.0,
            ..Config::default()
        },
    })
}
