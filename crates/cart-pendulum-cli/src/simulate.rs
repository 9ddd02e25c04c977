//! `cart-pendulum simulate`: one run, CSV rows `t,x,theta,xdot,thetadot` on stdout.

use crate::setup::SetupArgs;
use crate::USAGE_ERROR;
use clap::Args;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// The set-up, and how many rows to write.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    setup: SetupArgs,
    /// Write one row every K steps (t = 0 and the last step are always written).
    #[arg(long, value_name = "K", default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    every: u64,
}

/// Runs the simulation and writes its CSV; exit status 2 for a bad set-up, 1 for divergence.
pub fn run(args: &SimulateArgs) -> ExitCode {
    let run = args
        .setup
        .config()
        .and_then(|config| Ok((config, config.trajectory()?)));
    let (config, trajectory) = match run {
        Ok(run) => run,
        Err(e) => {
            eprintln!("error: --{}: {e}", e.field().replace('_', "-"));
            return ExitCode::from(USAGE_ERROR);
        }
    };
    match write_csv(trajectory, config.steps(), args.every) {
        Ok(None) => ExitCode::SUCCESS,
        Ok(Some(t)) => {
            eprintln!(
                "error: the integrator diverged at t = {t} s; lower --dt or choose --integrator rk4 (rows up to the last good sample were written)"
            );
            ExitCode::FAILURE
        }
        // A closed pipe (`| head`) is the reader's choice, not our failure.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: writing CSV: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Writes the header and every `every`-th row plus the last; returns the divergence time.
fn write_csv(
    mut trajectory: cart_pendulum::Trajectory,
    steps: usize,
    every: u64,
) -> io::Result<Option<f64>> {
    let mut out = BufWriter::new(io::stdout().lock());
    writeln!(out, "t,x,theta,xdot,thetadot")?;
    let every = every as usize;
    let mut last_written = None;
    let mut last_seen = None;
    for (i, sample) in (&mut trajectory).enumerate() {
        if i % every == 0 || i == steps {
            write_row(&mut out, sample.to_row())?;
            last_written = Some(i);
        }
        last_seen = Some((i, sample));
    }
    // On divergence the last good sample is written too, so the run's end is visible.
    if let Some((i, sample)) = last_seen {
        if last_written != Some(i) {
            write_row(&mut out, sample.to_row())?;
        }
    }
    out.flush()?;
    Ok(trajectory.diverged_at())
}

fn write_row(out: &mut impl Write, row: [f64; 5]) -> io::Result<()> {
    // `{}` on f64 prints the shortest text that parses back to the same bits.
    let [t, x, theta, xdot, thetadot] = row;
    writeln!(out, "{t},{x},{theta},{xdot},{thetadot}")
}
