//! `cart-pendulum simulate …`: runs one simulation and writes CSV rows
//! `t,x,theta,xdot,thetadot` to stdout.

use cart_pendulum::{experiment, Config, ConfigError, Integrator, Waveform};
use clap::{Args, Parser, Subcommand};
use std::io::{self, BufWriter, Write};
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
    Simulate(SimulateArgs),
}

#[derive(Args, Debug)]
struct SimulateArgs {
    /// Start from the report's experiment N (1–4); other flags override its values.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(1..=4))]
    preset: Option<u8>,
    /// Integrator: seed-euler (the report's), semi-implicit-euler, rk4, dopri5.
    #[arg(long, value_name = "NAME", default_value = "rk4", value_parser = parse_integrator)]
    integrator: Integrator,
    /// Time step Δt (s) [default: 0.001].
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    dt: Option<f64>,
    /// Run length (s) [default: 20].
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    duration: Option<f64>,
    /// Write one row every K steps (t = 0 and the last step are always written).
    #[arg(long, value_name = "K", default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    every: u64,
    /// Cart mass m1 (kg) [default: 1].
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    m1: Option<f64>,
    /// Pendulum (bob) mass m2 (kg) [default: 0.3].
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    m2: Option<f64>,
    /// Rod length l (m) [default: 0.5].
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    l: Option<f64>,
    /// Gravity g (m/s²) [default: 9.81].
    #[arg(long, value_name = "M/S2", allow_negative_numbers = true)]
    g: Option<f64>,
    /// Viscous cart damping b_cart (N·s/m) [default: 0].
    #[arg(long, value_name = "N·S/M", allow_negative_numbers = true)]
    b_cart: Option<f64>,
    /// Viscous hinge damping b_pivot (N·m·s/rad) [default: 0].
    #[arg(long, value_name = "N·M·S/RAD", allow_negative_numbers = true)]
    b_pivot: Option<f64>,
    /// Force amplitude A (N) in f(t) = A sin(2π ν t + φ) [default: 2].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    amplitude: Option<f64>,
    /// Force frequency ν (Hz) [default: 0.5].
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    frequency: Option<f64>,
    /// Force phase φ (rad) [default: 0].
    #[arg(long, value_name = "RAD", allow_negative_numbers = true)]
    phase: Option<f64>,
    /// Force waveform: sin or cos (cos = sin shifted by +90°) [default: sin].
    #[arg(long, value_name = "sin|cos", value_parser = parse_waveform)]
    waveform: Option<Waveform>,
    /// Initial cart position x0 (m) [default: 0].
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    x0: Option<f64>,
    /// Initial angle θ0 (rad) from the downward vertical [default: 0].
    #[arg(long, value_name = "RAD", allow_negative_numbers = true)]
    theta0: Option<f64>,
    /// Initial cart velocity ẋ0 (m/s) [default: 0].
    #[arg(long, value_name = "M/S", allow_negative_numbers = true)]
    xdot0: Option<f64>,
    /// Initial angular velocity θ̇0 (rad/s) [default: 0].
    #[arg(long, value_name = "RAD/S", allow_negative_numbers = true)]
    thetadot0: Option<f64>,
}

fn parse_integrator(s: &str) -> Result<Integrator, String> {
    s.parse().map_err(|e: ConfigError| e.to_string())
}

fn parse_waveform(s: &str) -> Result<Waveform, String> {
    s.parse().map_err(|e: ConfigError| e.to_string())
}

impl SimulateArgs {
    /// The preset (or the library's defaults) with every given flag applied on top.
    fn config(&self) -> Config {
        let mut c = match self.preset {
            Some(n) => experiment(n).map(|e| e.config).unwrap_or_default(),
            None => Config::default(),
        };
        c.integrator = self.integrator;
        let set = |slot: &mut f64, value: Option<f64>| {
            if let Some(v) = value {
                *slot = v;
            }
        };
        set(&mut c.dt, self.dt);
        set(&mut c.duration, self.duration);
        set(&mut c.params.m1, self.m1);
        set(&mut c.params.m2, self.m2);
        set(&mut c.params.l, self.l);
        set(&mut c.params.g, self.g);
        set(&mut c.params.b_cart, self.b_cart);
        set(&mut c.params.b_pivot, self.b_pivot);
        set(&mut c.forcing.amplitude, self.amplitude);
        set(&mut c.forcing.frequency, self.frequency);
        set(&mut c.forcing.phase, self.phase);
        set(&mut c.initial.q.x, self.x0);
        set(&mut c.initial.q.y, self.theta0);
        set(&mut c.initial.qdot.x, self.xdot0);
        set(&mut c.initial.qdot.y, self.thetadot0);
        if let Some(w) = self.waveform {
            c.forcing.waveform = w;
        }
        c
    }
}

/// Exit status for bad usage, as clap uses.
const USAGE_ERROR: u8 = 2;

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
    let Command::Simulate(args) = cli.command;
    let config = args.config();
    let trajectory = match config.trajectory() {
        Ok(t) => t,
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
