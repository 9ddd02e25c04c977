//! `cart-pendulum`: the command line. Each subcommand is a module (`simulate.rs`, …) that
//! takes the shared set-up flags of `setup.rs` (a preset, then one flag per field-table row).

mod accuracy;
mod number;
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
