//! `cart-pendulum convergence`: the convergence lab as CSV on stdout, slopes on stderr.

use crate::setup::SetupArgs;
use crate::USAGE_ERROR;
use cart_pendulum::convergence::{ConvergenceLab, Outcome};
use clap::Args;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// The set-up; its `--dt` and `--integrator` are replaced by the lab's.
#[derive(Args, Debug)]
pub struct ConvergenceArgs {
    #[command(flatten)]
    setup: SetupArgs,
}

/// Writes the CSV and the slopes; exit status 2 for a bad set-up.
pub fn run(args: &ConvergenceArgs) -> ExitCode {
    let lab = args
        .setup
        .config()
        .and_then(|config| ConvergenceLab::new(&config));
    let lab = match lab {
        Ok(lab) => lab,
        Err(e) => {
            eprintln!("error: --{}: {e}", e.field().replace('_', "-"));
            return ExitCode::from(USAGE_ERROR);
        }
    };
    match write(&lab) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: writing CSV: {e}");
            ExitCode::FAILURE
        }
    }
}

/// One row per (integrator, Δt); a run without errors says why in the error columns
/// (`diverged`, `no_reference`, `too_short`) instead of printing a number.
fn write(lab: &ConvergenceLab) -> io::Result<()> {
    let mut out = BufWriter::new(io::stdout().lock());
    writeln!(out, "integrator,dt,error_x,error_theta,energy_error")?;
    let mut points = Vec::new();
    for point in lab.points() {
        let name = point.integrator.name();
        let dt = point.dt_s;
        match point.outcome {
            // `{}` on f64 prints the shortest text that parses back to the same bits.
            Outcome::Finished {
                error_x_m,
                error_theta_rad,
                energy_error_j,
                ..
            } => writeln!(
                out,
                "{name},{dt},{error_x_m},{error_theta_rad},{energy_error_j}"
            )?,
            Outcome::Diverged { .. } => writeln!(out, "{name},{dt},diverged,diverged,diverged")?,
            Outcome::NoReference => {
                writeln!(out, "{name},{dt},no_reference,no_reference,no_reference")?
            }
            Outcome::TooShort => writeln!(out, "{name},{dt},too_short,too_short,too_short")?,
        }
        points.push(point);
    }
    out.flush()?;
    for slope in lab.slopes(&points) {
        let text = |s: Option<f64>| {
            s.map_or("none (fewer than 3 points in range)".into(), |s| {
                format!("{s:.2}")
            })
        };
        eprintln!(
            "slope {}: {} (state), {} (energy)",
            slope.integrator.name(),
            text(slope.state),
            text(slope.energy)
        );
    }
    for point in &points {
        if let Outcome::Diverged { at_s } = point.outcome {
            eprintln!(
                "note: {} at dt = {} s diverged at t = {at_s} s",
                point.integrator.name(),
                point.dt_s
            );
        }
    }
    Ok(())
}
