//! The set-up every subcommand runs: a preset, then one flag per row of the field table.

use cart_pendulum::{experiment, Config, ConfigError, Field, FieldKind, FIELDS};
use clap::Args;

/// `--preset N` and the field flags (`--m1`, `--b-cart`, `--integrator`, …).
#[derive(Args, Debug)]
pub struct SetupArgs {
    /// Start from the report's experiment N (1–4): its masses, forcing, θ₀, Δt and duration
    /// (under RK4 unless --integrator says otherwise); other flags override its values.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(1..=4))]
    pub preset: Option<u8>,
    #[command(flatten)]
    pub fields: FieldFlags,
}

/// One flag per row of the field table (`--m1`, `--b-cart`, `--integrator`, …): the values
/// given on the command line, to apply over the preset or the defaults.
#[derive(Debug, Clone, Default)]
pub struct FieldFlags {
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
                        // The page's grammar: 0x10, 1,5, inf and NaN are no numbers here either.
                        crate::number::parse_number(text)
                            .ok_or_else(|| format!("{text:?} is not a number: allowed is {range}"))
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

impl SetupArgs {
    /// The preset (or the library's defaults) with every given flag applied on top.
    pub fn config(&self) -> Result<Config, ConfigError> {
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

/// The command that reproduces `config`: `simulate` with every field of the table spelt out
/// (numbers at full round-trip precision).
pub fn command_line(config: &Config) -> String {
    let mut line = String::from("cart-pendulum simulate");
    for field in FIELDS {
        let value = match &field.kind {
            FieldKind::Number(n) => (n.get)(config).to_string(),
            FieldKind::Choice(c) => (c.get)(config).to_owned(),
        };
        line.push_str(&format!(" --{} {value}", flag_name(field)));
    }
    line
}
