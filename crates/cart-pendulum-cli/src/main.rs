//! `cart-pendulum simulate …`: runs one simulation and writes CSV rows
//! `t,x,theta,xdot,thetadot` to stdout.

use cart_pendulum::{experiment, Config, ConfigError, Field, FieldKind, FIELDS};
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
    /// Write one row every K steps (t = 0 and the last step are always written).
    #[arg(long, value_name = "K", default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    every: u64,
    #[command(flatten)]
    fields: FieldFlags,
}

/// One flag per row of the field table (`--m1`, `--b-cart`, `--integrator`, …): the values
/// given on the command line, to apply over the preset or the defaults.
#[derive(Debug, Clone, Default)]
struct FieldFlags {
    given: Vec<(&'static Field, FlagValue)>,
}

/// A flag's parsed value.
#[derive(Debug, Clone)]
enum FlagValue {
    Number(f64),
    Name(String),
}

/// The flag that sets `field`: its name with `_` spelt `-`.
fn flag_name(field: &Field) -> String {
    field.name.replace('_', "-")
}

/// `--help` text of a field's flag: label, symbol, unit, allowed values and default.
fn flag_help(field: &Field) -> String {
    match &field.kind {
        FieldKind::Number(n) => {
            let unit = if field.unit.is_empty() {
                String::new()
            } else {
                format!(" ({})", field.unit)
            };
            format!(
                "{} {}{unit}; allowed {} [default: {}]",
                field.label, field.symbol, n.range, n.default
            )
        }
        FieldKind::Choice(c) => {
            let names: Vec<String> = c
                .choices
                .iter()
                .map(|choice| match choice.label {
                    label if label == choice.name => label.to_owned(),
                    label => format!("{} ({label})", choice.name),
                })
                .collect();
            format!(
                "{}: {} [default: {}]",
                field.label,
                names.join(", "),
                c.default
            )
        }
    }
}

impl clap::Args for FieldFlags {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        FIELDS.iter().fold(cmd, |cmd, field| {
            let arg = clap::Arg::new(field.name)
                .long(flag_name(field))
                .help(flag_help(field));
            let arg = match &field.kind {
                FieldKind::Number(n) => {
                    let range = n.range;
                    arg.value_name(if field.unit.is_empty() {
                        "X"
                    } else {
                        field.unit
                    })
                    .allow_negative_numbers(true)
                    .value_parser(move |text: &str| {
                        text.trim()
                            .parse::<f64>()
                            .map_err(|_| format!("{text:?} is not a number: allowed is {range}"))
                    })
                }
                FieldKind::Choice(c) => {
                    let set = c.set;
                    // The core's own check, so a bad name gets the same one-line message
                    // as in the JS API.
                    arg.value_name("NAME").value_parser(move |text: &str| {
                        set(&mut Config::default(), text)
                            .map(|()| text.to_owned())
                            .map_err(|e| e.to_string())
                    })
                }
            };
            cmd.arg(arg)
        })
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl clap::FromArgMatches for FieldFlags {
    fn from_arg_matches(matches: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let mut flags = FieldFlags::default();
        flags.update_from_arg_matches(matches)?;
        Ok(flags)
    }

    fn update_from_arg_matches(&mut self, matches: &clap::ArgMatches) -> Result<(), clap::Error> {
        for field in FIELDS {
            let value = match &field.kind {
                FieldKind::Number(_) => matches
                    .get_one::<f64>(field.name)
                    .map(|&v| FlagValue::Number(v)),
                FieldKind::Choice(_) => matches
                    .get_one::<String>(field.name)
                    .map(|name| FlagValue::Name(name.clone())),
            };
            if let Some(value) = value {
                self.given.push((field, value));
            }
        }
        Ok(())
    }
}

impl SimulateArgs {
    /// The preset (or the library's defaults) with every given flag applied on top.
    fn config(&self) -> Result<Config, ConfigError> {
        let mut c = match self.preset {
            Some(n) => experiment(n).map(|e| e.config).unwrap_or_default(),
            None => Config::default(),
        };
        // The presets carry the report's Euler; the CLI runs RK4 unless told otherwise.
        c.integrator = Config::default().integrator;
        for (field, value) in &self.fields.given {
            match (&field.kind, value) {
                (FieldKind::Number(n), FlagValue::Number(v)) => (n.set)(&mut c, *v),
                (FieldKind::Choice(choice), FlagValue::Name(name)) => (choice.set)(&mut c, name)?,
                // Each flag was parsed by its own field's parser, so the kinds always match.
                _ => {}
            }
        }
        Ok(c)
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
    let run = args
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
