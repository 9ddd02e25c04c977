//! `cart-pendulum simulate`: one run, CSV rows `t,x,theta,xdot,thetadot` on stdout.

use crate::accuracy::{accuracy_warning, BalanceTracker};
use crate::setup::{self, SetupArgs};
use crate::USAGE_ERROR;
use cart_pendulum::{Config, MAX_SAMPLES};
use clap::Args;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// The set-up, and how many rows to write.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    setup: SetupArgs,
    /// Write one row every K steps (t = 0 and the last step are always written).
    #[arg(long, value_name = "K", default_value_t = 1, allow_negative_numbers = true,
          value_parser = parse_every)]
    every: u64,
    /// First write the resolved set-up as a `#` comment line: the command that reproduces
    /// this run, every field spelled out.
    #[arg(long)]
    print_config: bool,
}

/// `--every`: a whole number of steps, at least 1.
fn parse_every(text: &str) -> Result<u64, String> {
    match text.trim().parse::<u64>() {
        Ok(k) if k >= 1 => Ok(k),
        _ => Err(format!("{text:?} is not a whole number of steps ≥ 1")),
    }
}

/// Runs the simulation and writes its CSV; exit status 2 for a bad set-up, 1 for divergence.
/// A finished run whose energy balance drifts past 5 % gets a warning on stderr and exit 0.
pub fn run(args: &SimulateArgs) -> ExitCode {
    let run = args
        .setup
        .config()
        .and_then(|config| Ok((config, config.stream()?)));
    let (config, trajectory) = match run {
        Ok(run) => run,
        Err(e) => {
            eprintln!("error: --{}: {e}", e.field().replace('_', "-"));
            return ExitCode::from(USAGE_ERROR);
        }
    };
    // What is written is capped like a stored run; the steps streamed through are not.
    let written = config.steps() as u64 / args.every + 2;
    if written > MAX_SAMPLES as u64 {
        eprintln!(
            "error: --duration / --every: {} steps, one row every {}, write {written} rows: allowed is at most {MAX_SAMPLES} (shorten --duration, raise --dt or raise --every)",
            config.steps(),
            args.every
        );
        return ExitCode::from(USAGE_ERROR);
    }
    let comment = args.print_config.then(|| setup::command_line(&config));
    let mut balance = BalanceTracker::new(&config);
    match write_csv(
        trajectory,
        config.steps(),
        args.every,
        comment.as_deref(),
        &mut balance,
    ) {
        Ok(None) => {
            if let Some(warning) = accuracy_warning(&config, &balance) {
                eprintln!("warning: {warning}");
            }
            ExitCode::SUCCESS
        }
        Ok(Some(t)) => {
            eprintln!(
                "error: {} (rows up to the last good sample were written)",
                divergence_message(&config, t)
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

/// "the integrator diverged at t = 0.6 s; lower --dt (now 0.001 s) or choose …", advice
/// from the core's [`cart_pendulum::Config::divergence_advice`].
pub fn divergence_message(config: &Config, t_s: f64) -> String {
    // Grid times are i·Δt and print as 0.6000000000000001; a microsecond is plenty.
    let t = (t_s * 1e6).round() / 1e6;
    let advice = config.divergence_advice();
    let mut tries = Vec::new();
    if advice.lower_dt {
        tries.push(format!("lower --dt (now {} s)", config.dt));
    }
    if advice.adaptive {
        tries.push("choose --integrator dopri5 (adaptive step)".to_owned());
    }
    let mut text = format!("the {} integrator diverged at t = {t} s", config.integrator);
    if !tries.is_empty() {
        text.push_str("; ");
        text.push_str(&tries.join(" or "));
    }
    if let Some(ratio) = advice.stiff_mass_ratio {
        text.push_str(&format!(
            "; this set-up is stiff: m2/m1 = {ratio:.3e}, so try a lighter bob or a heavier cart"
        ));
    }
    text
}

/// Writes the header and every `every`-th row plus the last, booking every sample in
/// `balance`; returns the divergence time.
fn write_csv(
    mut trajectory: cart_pendulum::Trajectory,
    steps: usize,
    every: u64,
    comment: Option<&str>,
    balance: &mut BalanceTracker,
) -> io::Result<Option<f64>> {
    let mut out = BufWriter::new(io::stdout().lock());
    if let Some(comment) = comment {
        writeln!(out, "# {comment}")?;
    }
    writeln!(out, "t,x,theta,xdot,thetadot")?;
    let every = every as usize;
    let mut last_written = None;
    let mut last_seen = None;
    for (i, sample) in (&mut trajectory).enumerate() {
        balance.push(&sample);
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
