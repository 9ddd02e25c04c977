//! `cart-pendulum lqr`: the LQR gain for the set-up and the closed loop's eigenvalues, as JSON.

use crate::setup::SetupArgs;
use crate::USAGE_ERROR;
use cart_pendulum::LqrDesign;
use clap::Args;
use std::process::ExitCode;

/// The set-up whose weights (`--q-x` … `--r`), `--design-m2` and plant to design for.
#[derive(Args, Debug)]
pub struct LqrArgs {
    #[command(flatten)]
    setup: SetupArgs,
}

/// Prints `{"k": [...], "closedLoopEigenvalues": [[re, im], ...], "unstableRate": null}`;
/// exit status 2 for a bad set-up or one with no gain.
pub fn run(args: &LqrArgs) -> ExitCode {
    match args.setup.config().and_then(|config| config.lqr()) {
        Ok(design) => {
            println!("{}", to_json(&design));
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: --{}: {e}", e.field().replace('_', "-"));
            ExitCode::from(USAGE_ERROR)
        }
    }
}

/// The design in the shape the JS API's `lqr()` returns (`k` as a plain array).
fn to_json(design: &LqrDesign) -> serde_json::Value {
    let eigenvalues: Vec<[f64; 2]> = design
        .closed_loop_eigenvalues
        .iter()
        .map(|z| [z.re, z.im])
        .collect();
    serde_json::json!({
        "k": design.k,
        "closedLoopEigenvalues": eigenvalues,
        "unstableRate": design.unstable_rate(),
    })
}
