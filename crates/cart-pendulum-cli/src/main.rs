//! `cart-pendulum`: the command line. Each subcommand is a module (`simulate.rs`, …) that
//! takes the shared set-up flags of `setup.rs` (a preset, then one flag per field-table row).

mod convergence;
mod linearize;
mod lqr;
mod setup;
mod simulate;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Cart-pendulum dynamics simulator (SI units; angles in radians).
#[derive(Parser, Debug)]
#[command(name = "cart-pendulum", version, about, arg_required_else_help = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run one simulation and write CSV `t,x,theta,xdot,thetadot` to stdout.
    Simulate(simulate::SimulateArgs),
    /// Print the LQR gain K for the upright and the closed-loop eigenvalues as JSON.
    Lqr(lqr::LqrArgs),
    /// Linearise about θ = 0 or θ = π and print A, B, the eigenvalues and the modes as JSON.
    Linearize(linearize::LinearizeArgs),
    /// Each integrator's end-of-run error against Dormand–Prince over Δt = 0.1 … 1e-4 s, as
    /// CSV `integrator,dt,error_x,error_theta,energy_error`; fitted slopes on stderr.
    Convergence(convergence::ConvergenceArgs),
}

/// Exit status for bad usage, as clap uses.
pub(crate) const USAGE_ERROR: u8 = 2;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version: clap's normal output on stdout.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprint!("{}", usage_error_text(&e));
            return ExitCode::from(USAGE_ERROR);
        }
    };
    match cli.command {
        Command::Simulate(args) => simulate::run(&args),
        Command::Lqr(args) => lqr::run(&args),
        Command::Linearize(args) => linearize::run(&args),
        Command::Convergence(args) => convergence::run(&args),
    }
}

/// What a usage error prints: a bad value gets the one line that names the flag and its
/// range; anything else (no subcommand, an unknown flag) keeps clap's tips and usage, so a
/// newcomer sees what to type.
fn usage_error_text(error: &clap::Error) -> String {
    use clap::error::ErrorKind;
    let rendered = error.render().to_string();
    let mut lines = rendered
        .lines()
        .filter(|line| !line.trim().is_empty() && !line.starts_with("For more information"));
    match error.kind() {
        ErrorKind::ValueValidation | ErrorKind::InvalidValue => {
            format!("{}\n", lines.next().unwrap_or("error: invalid value"))
        }
        // No subcommand given: clap's help, which lists the subcommands.
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand | ErrorKind::MissingSubcommand => {
            format!("error: no subcommand given\n\n{rendered}")
        }
        _ => lines.map(|line| format!("{line}\n")).collect(),
    }
}
