//! `cart-pendulum linearize`: the linearisation about an equilibrium, as JSON on stdout.

use crate::setup::SetupArgs;
use crate::USAGE_ERROR;
use cart_pendulum::{CartPendulum, Equilibrium, Linearization};
use clap::Args;
use serde::Serialize;
use std::process::ExitCode;

/// The set-up (only its system fields matter) and the equilibrium.
#[derive(Args, Debug)]
pub struct LinearizeArgs {
    #[command(flatten)]
    setup: SetupArgs,
    /// The equilibrium: `down` (θ = 0, hanging) or `up` (θ = π, upright).
    #[arg(long, value_name = "down|up", default_value = "down", value_parser = parse_equilibrium)]
    about: Equilibrium,
}

fn parse_equilibrium(text: &str) -> Result<Equilibrium, String> {
    text.parse()
        .map_err(|e: cart_pendulum::UnknownEquilibrium| e.to_string())
}

/// The JS API's `linearize` result, key for key.
#[derive(Serialize)]
struct Output {
    equilibrium: &'static str,
    /// Row-major, state `(x, θ − θ_eq, ẋ, θ̇)`.
    a: [f64; 16],
    b: [f64; 4],
    /// `[re, im]`, sorted by real part then imaginary part.
    eigenvalues: [[f64; 2]; 4],
    /// Im λ of each oscillatory mode (rad/s), slowest first.
    frequencies: Vec<f64>,
    /// 2π / frequency (s).
    periods: Vec<f64>,
    /// ζ = −Re λ / |λ| of each mode.
    damping_ratios: Vec<f64>,
    /// The largest positive real part (1/s), or null.
    unstable: Option<f64>,
}

/// Prints the JSON; exit status 2 for a bad set-up.
pub fn run(args: &LinearizeArgs) -> ExitCode {
    let model = args
        .setup
        .config()
        .and_then(|config| CartPendulum::new(config.params));
    let model = match model {
        Ok(model) => model,
        Err(e) => {
            eprintln!("error: --{}: {e}", e.field().replace('_', "-"));
            return ExitCode::from(USAGE_ERROR);
        }
    };
    let lin = Linearization::of(&model, args.about);
    let modes: Vec<_> = lin.modes().collect();
    let output = Output {
        equilibrium: args.about.name(),
        a: lin.a_row_major(),
        b: lin.b,
        eigenvalues: lin.eigenvalues.map(|z| [z.re, z.im]),
        frequencies: modes.iter().map(|m| m.omega_rad_s).collect(),
        periods: modes.iter().map(|m| m.period_s).collect(),
        damping_ratios: modes.iter().map(|m| m.damping_ratio).collect(),
        unstable: lin.unstable_eigenvalue(),
    };
    // serde_json writes f64 with the shortest round-trip text, so the numbers parse back exactly.
    match serde_json::to_string(&output) {
        Ok(json) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: writing JSON: {e}");
            ExitCode::FAILURE
        }
    }
}
