//! `cart-pendulum`: the command line. Each subcommand is a module (`simulate.rs`, …) that
//! takes the shared set-up flags of `setup.rs` (a preset, then one flag per field-table row).

mod setup;
mod simulate;
mod sweep;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Cart-pendulum dynamics simulator (SI units; angles in radians).
#[derive(Parser, Debug)]
#[command(name = "cart-pendulum", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run one simulation and write CSV `t,x,theta,xdot,thetadot` to stdout.
    Simulate(simulate::SimulateArgs),
    /// Run the set-up over a grid of one or two fields (--over) and write CSV: the swept
    /// fields, then one column per measure, one row per cell.
    Sweep(sweep::SweepArgs),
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
            // clap's first line names the flag and the problem; the usage block after it
            // would bury that, and we promise one line.
            let rendered = e.render().to_string();
            let first = rendered
                .lines()
                .next()
                .unwrap_or("error: invalid arguments");
            eprintln!("{first}");
            return ExitCode::from(USAGE_ERROR);
        }
    };
    match cli.command {
        Command::Simulate(args) => simulate::run(&args),
        Command::Sweep(args) => sweep::run(&args),
    }
}
