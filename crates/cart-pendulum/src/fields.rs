//! The field table: every configuration field, once.
//!
//! Each row says what a field is (name, symbol, meaning, SI unit), how a person sees it
//! (the unit the page shows and its conversion, a slider range), its default and its allowed
//! range, and how to read and write it on a [`Config`]. Everything that lists fields is
//! generated from [`FIELDS`]: [`Config::default`], [`Config::validate`], the [`limits`]
//! constants, the JS binding's config reader and writer and its `fields()`, the CLI's flags
//! and their help, and the page's controls, permalink keys and "differs in" text. A new field
//! is its physics plus one row here.

use crate::config::Config;
use crate::control::{Controller, KickTarget};
use crate::error::{ConfigError, FieldRange};
use crate::integrate::Integrator;

const DEG_PER_RAD: f64 = 180.0 / core::f64::consts::PI;
const TAU: f64 = core::f64::consts::TAU;

/// Which part of the set-up a field belongs to; the page groups its controls by it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FieldGroup {
    /// Masses, length, gravity, damping, the wall spring.
    System,
    /// The force on the cart.
    Forcing,
    /// The state at `t = 0`.
    Initial,
    /// Integrator, time step, run length.
    Simulation,
    /// The feedback controller and the kick.
    Control,
}

impl FieldGroup {
    /// The name the JS API uses: `system`, `forcing`, `initial`, `simulation` or `control`.
    pub const fn name(self) -> &'static str {
        match self {
            FieldGroup::System => "system",
            FieldGroup::Forcing => "forcing",
            FieldGroup::Initial => "initial",
            FieldGroup::Simulation => "simulation",
            FieldGroup::Control => "control",
        }
    }
}

/// How the page shows a number: `shown = SI value × scale`, in `unit`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    /// The unit the page shows (`°` for angles held in radians).
    pub unit: &'static str,
    /// Shown value per SI value (180/π for degrees, else 1).
    pub scale: f64,
}

/// A slider's range and step, in the page's display unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slider {
    /// Left end.
    pub min: f64,
    /// Right end.
    pub max: f64,
    /// Step (in decades when `log`).
    pub step: f64,
    /// The slider moves evenly in log₁₀ of the value (weights spanning decades); `min > 0`.
    pub log: bool,
}

/// A numeric field: its allowed range (which also names it), default and accessors.
#[derive(Clone, Copy, Debug)]
pub struct NumberField {
    /// Allowed values; also carries the field's name, meaning and SI unit.
    pub range: FieldRange,
    /// The report's value (SI).
    pub default: f64,
    /// How the page shows it.
    pub display: DisplayUnit,
    /// The page's slider, or `None` for a typed-only field (Δt, duration).
    pub slider: Option<Slider>,
    /// Reads the field from a config.
    pub get: fn(&Config) -> f64,
    /// Writes the field into a config (unchecked: [`Config::validate`] checks).
    pub set: fn(&mut Config, f64),
}

/// One allowed value of a named field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Choice {
    /// As the config, CLI and URL spell it (`cos`, `rk4`).
    pub name: &'static str,
    /// As the page shows it.
    pub label: &'static str,
}

/// A field spelled by name (`waveform`, `integrator`).
#[derive(Clone, Copy, Debug)]
pub struct ChoiceField {
    /// Every allowed value, in menu order.
    pub choices: &'static [Choice],
    /// The report's value.
    pub default: &'static str,
    /// Reads the field's name from a config.
    pub get: fn(&Config) -> &'static str,
    /// Writes the named value, or refuses a name that is not one of `choices`.
    pub set: fn(&mut Config, &str) -> Result<(), ConfigError>,
}

/// What kind of value a field holds.
#[derive(Clone, Copy, Debug)]
pub enum FieldKind {
    /// A number in a range.
    Number(NumberField),
    /// One of a few names.
    Choice(ChoiceField),
}

/// One row of the field table.
#[derive(Clone, Copy, Debug)]
pub struct Field {
    /// The name in the JS config, the URL and (with `_` → `-`) the CLI flag: `m1`, `b_cart`.
    pub name: &'static str,
    /// The symbol the page and the report write: `m₁`, `θ₀`.
    pub symbol: &'static str,
    /// The page's label in words: `Cart mass`.
    pub label: &'static str,
    /// What the field is, lower case, as error messages say it: `cart mass`.
    pub meaning: &'static str,
    /// The SI unit (empty for named fields).
    pub unit: &'static str,
    /// Where the page puts it.
    pub group: FieldGroup,
    /// Number or choice, with the kind's details.
    pub kind: FieldKind,
}

impl Field {
    /// The numeric details, or `None` for a named field.
    pub const fn number(&self) -> Option<&NumberField> {
        match &self.kind {
            FieldKind::Number(n) => Some(n),
            FieldKind::Choice(_) => None,
        }
    }

    /// The named field's details, or `None` for a number.
    pub const fn choice(&self) -> Option<&ChoiceField> {
        match &self.kind {
            FieldKind::Choice(c) => Some(c),
            FieldKind::Number(_) => None,
        }
    }
}

/// The field `name`, or `None`.
pub fn field(name: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.name == name)
}

/// A numeric row; `meaning` and `unit` are also the range's, so errors say the same.
#[allow(clippy::too_many_arguments)]
const fn number(
    name: &'static str,
    symbol: &'static str,
    label: &'static str,
    meaning: &'static str,
    unit: &'static str,
    group: FieldGroup,
    (min, min_exclusive, max): (f64, bool, f64),
    default: f64,
    display: DisplayUnit,
    slider: Option<Slider>,
    get: fn(&Config) -> f64,
    set: fn(&mut Config, f64),
) -> Field {
    Field {
        name,
        symbol,
        label,
        meaning,
        unit,
        group,
        kind: FieldKind::Number(NumberField {
            range: FieldRange {
                field: name,
                meaning,
                unit,
                min,
                min_exclusive,
                max,
            },
            default,
            display,
            slider,
            get,
            set,
        }),
    }
}

const fn si(unit: &'static str) -> DisplayUnit {
    DisplayUnit { unit, scale: 1.0 }
}

const fn degrees(unit: &'static str) -> DisplayUnit {
    DisplayUnit {
        unit,
        scale: DEG_PER_RAD,
    }
}

const fn slider(min: f64, max: f64, step: f64) -> Option<Slider> {
    Some(Slider {
        min,
        max,
        step,
        log: false,
    })
}

/// A slider even in log₁₀ of the value, from `min` to `max` in steps of 0.01 decade.
const fn log_slider(min: f64, max: f64) -> Option<Slider> {
    Some(Slider {
        min,
        max,
        step: 0.01,
        log: true,
    })
}

const WAVEFORMS: &[Choice] = &[
    Choice {
        name: "sin",
        label: "sin",
    },
    Choice {
        name: "cos",
        label: "cos (sin shifted by 90°)",
    },
];

const INTEGRATORS: &[Choice] = &[
    Choice {
        name: Integrator::SeedEuler.name(),
        label: Integrator::SeedEuler.label(),
    },
    Choice {
        name: Integrator::SemiImplicitEuler.name(),
        label: Integrator::SemiImplicitEuler.label(),
    },
    Choice {
        name: Integrator::Rk4.name(),
        label: Integrator::Rk4.label(),
    },
    Choice {
        name: Integrator::Dopri5.name(),
        label: Integrator::Dopri5.label(),
    },
];

const CONTROLLERS: &[Choice] = &[
    Choice {
        name: Controller::None.name(),
        label: Controller::None.label(),
    },
    Choice {
        name: Controller::Lqr.name(),
        label: Controller::Lqr.label(),
    },
    Choice {
        name: Controller::SwingUp.name(),
        label: Controller::SwingUp.label(),
    },
];

const KICK_TARGETS: &[Choice] = &[
    Choice {
        name: KickTarget::Bob.name(),
        label: "the bob",
    },
    Choice {
        name: KickTarget::Cart.name(),
        label: "the cart",
    },
];

use FieldGroup::{Control, Forcing, Initial, Simulation, System};

/// Every configuration field, in the order the page lays them out and the URL lists them.
#[rustfmt::skip]
pub const FIELDS: &[Field] = &[
    number("m1", "m₁", "Cart mass", "cart mass", "kg", System,
        (0.0, true, 1000.0), 1.0, si("kg"), slider(0.1, 5.0, 0.05),
        |c| c.params.m1, |c, v| c.params.m1 = v),
    number("m2", "m₂", "Pendulum mass", "pendulum mass", "kg", System,
        (0.0, true, 1000.0), 0.3, si("kg"), slider(0.05, 5.0, 0.05),
        |c| c.params.m2, |c, v| c.params.m2 = v),
    number("l", "l", "Rod length", "rod length", "m", System,
        (0.0, true, 100.0), 0.5, si("m"), slider(0.1, 2.0, 0.01),
        |c| c.params.l, |c, v| c.params.l = v),
    number("g", "g", "Gravity", "gravity", "m/s²", System,
        (0.0, false, 100.0), 9.81, si("m/s²"), slider(0.0, 20.0, 0.01),
        |c| c.params.g, |c, v| c.params.g = v),
    number("b_cart", "b_cart", "Cart damping", "cart damping", "N·s/m", System,
        (0.0, false, 1000.0), 0.0, si("N·s/m"), slider(0.0, 2.0, 0.01),
        |c| c.params.b_cart, |c, v| c.params.b_cart = v),
    number("b_pivot", "b_pivot", "Pivot damping", "pivot damping", "N·m·s/rad", System,
        (0.0, false, 1000.0), 0.0, si("N·m·s/rad"), slider(0.0, 0.2, 0.001),
        |c| c.params.b_pivot, |c, v| c.params.b_pivot = v),
    number("k_spring", "k", "Wall spring", "wall spring stiffness", "N/m", System,
        (0.0, false, 10_000.0), 0.0, si("N/m"), slider(0.0, 200.0, 1.0),
        |c| c.params.k_spring, |c, v| c.params.k_spring = v),
    number("amplitude", "A", "Force amplitude", "force amplitude", "N", Forcing,
        (0.0, false, 1000.0), 2.0, si("N"), slider(0.0, 10.0, 0.1),
        |c| c.forcing.amplitude, |c, v| c.forcing.amplitude = v),
    number("frequency", "ν", "Force frequency", "force frequency", "Hz", Forcing,
        (0.0, false, 100.0), 0.5, si("Hz"), slider(0.0, 3.0, 0.01),
        |c| c.forcing.frequency, |c, v| c.forcing.frequency = v),
    number("phase", "φ", "Force phase", "force phase", "rad", Forcing,
        (-TAU, false, TAU), 0.0, degrees("°"), slider(-180.0, 180.0, 1.0),
        |c| c.forcing.phase, |c, v| c.forcing.phase = v),
    Field {
        name: "waveform",
        symbol: "waveform",
        label: "Waveform",
        meaning: "force waveform",
        unit: "",
        group: Forcing,
        kind: FieldKind::Choice(ChoiceField {
            choices: WAVEFORMS,
            default: "sin",
            get: |c| c.forcing.waveform.name(),
            set: |c, name| {
                c.forcing.waveform = name.parse()?;
                Ok(())
            },
        }),
    },
    number("x0", "x₀", "Initial position", "initial position", "m", Initial,
        (-100.0, false, 100.0), 0.0, si("m"), slider(-2.0, 2.0, 0.01),
        |c| c.initial.q.x, |c, v| c.initial.q.x = v),
    number("theta0", "θ₀", "Initial angle", "initial angle", "rad", Initial,
        (-TAU, false, TAU), 0.0, degrees("°"), slider(-180.0, 180.0, 1.0),
        |c| c.initial.q.y, |c, v| c.initial.q.y = v),
    number("xdot0", "ẋ₀", "Initial velocity", "initial velocity", "m/s", Initial,
        (-100.0, false, 100.0), 0.0, si("m/s"), slider(-5.0, 5.0, 0.05),
        |c| c.initial.qdot.x, |c, v| c.initial.qdot.x = v),
    number("thetadot0", "θ̇₀", "Initial angular velocity", "initial angular velocity", "rad/s",
        Initial, (-100.0, false, 100.0), 0.0, degrees("°/s"), slider(-360.0, 360.0, 5.0),
        |c| c.initial.qdot.y, |c, v| c.initial.qdot.y = v),
    number("dt", "Δt", "Time step", "time step", "s", Simulation,
        (1e-5, false, 0.1), 1e-3, si("s"), None,
        |c| c.dt, |c, v| c.dt = v),
    number("duration", "T", "Duration", "run length", "s", Simulation,
        (0.0, true, 600.0), 20.0, si("s"), None,
        |c| c.duration, |c, v| c.duration = v),
    Field {
        name: "integrator",
        symbol: "integrator",
        label: "Integrator",
        meaning: "time-stepping method",
        unit: "",
        group: Simulation,
        kind: FieldKind::Choice(ChoiceField {
            choices: INTEGRATORS,
            default: "rk4",
            get: |c| c.integrator.name(),
            set: |c, name| {
                c.integrator = name.parse()?;
                Ok(())
            },
        }),
    },
    Field {
        name: "controller",
        symbol: "controller",
        label: "Controller",
        meaning: "feedback controller",
        unit: "",
        group: Control,
        kind: FieldKind::Choice(ChoiceField {
            choices: CONTROLLERS,
            default: "none",
            get: |c| c.control.controller.name(),
            set: |c, name| {
                c.control.controller = name.parse()?;
                Ok(())
            },
        }),
    },
    number("q_x", "q_x", "Weight on x", "LQR weight on cart position", "1/m²", Control,
        (0.0, false, 1e6), 10.0, si("1/m²"), log_slider(0.01, 1000.0),
        |c| c.control.weights.q_x_per_m2, |c, v| c.control.weights.q_x_per_m2 = v),
    number("q_theta", "q_θ", "Weight on θ", "LQR weight on angle from upright", "1/rad²",
        Control, (0.0, false, 1e6), 100.0, si("1/rad²"), log_slider(0.01, 1000.0),
        |c| c.control.weights.q_theta_per_rad2, |c, v| c.control.weights.q_theta_per_rad2 = v),
    number("q_xdot", "q_ẋ", "Weight on ẋ", "LQR weight on cart velocity", "s²/m²", Control,
        (0.0, false, 1e6), 1.0, si("s²/m²"), log_slider(0.01, 1000.0),
        |c| c.control.weights.q_xdot_s2_per_m2, |c, v| c.control.weights.q_xdot_s2_per_m2 = v),
    number("q_thetadot", "q_θ̇", "Weight on θ̇", "LQR weight on angular velocity", "s²/rad²",
        Control, (0.0, false, 1e6), 1.0, si("s²/rad²"), log_slider(0.01, 1000.0),
        |c| c.control.weights.q_thetadot_s2_per_rad2,
        |c, v| c.control.weights.q_thetadot_s2_per_rad2 = v),
    number("r", "r", "Weight on u", "LQR weight on control force", "1/N²", Control,
        (0.0, true, 1e6), 1.0, si("1/N²"), log_slider(0.001, 100.0),
        |c| c.control.weights.r_per_n2, |c, v| c.control.weights.r_per_n2 = v),
    number("force_limit", "u_max", "Force limit", "control force limit", "N", Control,
        (0.0, true, 1000.0), 20.0, si("N"), slider(1.0, 100.0, 0.5),
        |c| c.control.force_limit_n, |c, v| c.control.force_limit_n = v),
    number("control_dt", "Δt_c", "Control period", "controller hold period (0: continuous)", "s",
        Control, (0.0, false, 0.1), 0.0, si("s"), None,
        |c| c.control.control_dt_s, |c, v| c.control.control_dt_s = v),
    number("design_m2", "m₂,d", "Design pendulum mass",
        "pendulum mass the controller is designed for (0: the plant's m2)", "kg", Control,
        (0.0, false, 1000.0), 0.0, si("kg"), slider(0.0, 5.0, 0.05),
        |c| c.control.design_m2_kg, |c, v| c.control.design_m2_kg = v),
    number("kick_time", "t_kick", "Kick time", "kick time", "s", Control,
        (0.0, false, 600.0), 0.0, si("s"), None,
        |c| c.kick.time_s, |c, v| c.kick.time_s = v),
    number("kick_impulse", "J", "Kick impulse", "kick impulse (0: no kick)", "N·s", Control,
        (-100.0, false, 100.0), 0.0, si("N·s"), slider(-2.0, 2.0, 0.05),
        |c| c.kick.impulse_n_s, |c, v| c.kick.impulse_n_s = v),
    Field {
        name: "kick_at",
        symbol: "kick at",
        label: "Kick at",
        meaning: "where the kick acts",
        unit: "",
        group: Control,
        kind: FieldKind::Choice(ChoiceField {
            choices: KICK_TARGETS,
            default: "bob",
            get: |c| c.kick.target.name(),
            set: |c, name| {
                c.kick.target = name.parse()?;
                Ok(())
            },
        }),
    },
];

const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The range of the numeric field `name`, found at compile time (a wrong name fails the build).
const fn range_of(name: &str) -> FieldRange {
    let mut i = 0;
    while i < FIELDS.len() {
        if same(FIELDS[i].name, name) {
            if let FieldKind::Number(n) = &FIELDS[i].kind {
                return n.range;
            }
        }
        i += 1;
    }
    panic!("no numeric field of that name in FIELDS")
}

/// The allowed range of every numeric input, read from [`FIELDS`]; kept as named constants
/// for code that checks one field.
pub mod limits {
    use super::range_of;
    use crate::error::FieldRange;

    /// Cart mass: 0 < m1 ≤ 1000 kg.
    pub const M1: FieldRange = range_of("m1");
    /// Bob mass: 0 < m2 ≤ 1000 kg.
    pub const M2: FieldRange = range_of("m2");
    /// Rod length: 0 < l ≤ 100 m.
    pub const L: FieldRange = range_of("l");
    /// Gravity: 0 ≤ g ≤ 100 m/s².
    pub const G: FieldRange = range_of("g");
    /// Cart damping: 0 ≤ b_cart ≤ 1000 N·s/m.
    pub const B_CART: FieldRange = range_of("b_cart");
    /// Hinge damping: 0 ≤ b_pivot ≤ 1000 N·m·s/rad.
    pub const B_PIVOT: FieldRange = range_of("b_pivot");
    /// Wall spring: 0 ≤ k_spring ≤ 10 000 N/m.
    pub const K_SPRING: FieldRange = range_of("k_spring");
    /// Force amplitude: 0 ≤ A ≤ 1000 N.
    pub const AMPLITUDE: FieldRange = range_of("amplitude");
    /// Force frequency: 0 ≤ ν ≤ 100 Hz.
    pub const FREQUENCY: FieldRange = range_of("frequency");
    /// Force phase: −2π ≤ φ ≤ 2π rad.
    pub const PHASE: FieldRange = range_of("phase");
    /// Initial cart position: −100 ≤ x0 ≤ 100 m.
    pub const X0: FieldRange = range_of("x0");
    /// Initial angle: −2π ≤ θ0 ≤ 2π rad.
    pub const THETA0: FieldRange = range_of("theta0");
    /// Initial cart velocity: −100 ≤ ẋ0 ≤ 100 m/s.
    pub const XDOT0: FieldRange = range_of("xdot0");
    /// Initial angular velocity: −100 ≤ θ̇0 ≤ 100 rad/s.
    pub const THETADOT0: FieldRange = range_of("thetadot0");
    /// Time step: 1e-5 ≤ Δt ≤ 0.1 s.
    pub const DT: FieldRange = range_of("dt");
    /// Run length: 0 < duration ≤ 600 s.
    pub const DURATION: FieldRange = range_of("duration");
    /// LQR weight on x: 0 ≤ q_x ≤ 1e6 1/m².
    pub const Q_X: FieldRange = range_of("q_x");
    /// LQR weight on θ − π: 0 ≤ q_theta ≤ 1e6 1/rad².
    pub const Q_THETA: FieldRange = range_of("q_theta");
    /// LQR weight on ẋ: 0 ≤ q_xdot ≤ 1e6 s²/m².
    pub const Q_XDOT: FieldRange = range_of("q_xdot");
    /// LQR weight on θ̇: 0 ≤ q_thetadot ≤ 1e6 s²/rad².
    pub const Q_THETADOT: FieldRange = range_of("q_thetadot");
    /// LQR weight on u: 0 < r ≤ 1e6 1/N².
    pub const R: FieldRange = range_of("r");
    /// Control force limit: 0 < force_limit ≤ 1000 N.
    pub const FORCE_LIMIT: FieldRange = range_of("force_limit");
    /// Controller hold period: 0 ≤ control_dt ≤ 0.1 s (0 or at least dt).
    pub const CONTROL_DT: FieldRange = range_of("control_dt");
    /// Design pendulum mass: 0 ≤ design_m2 ≤ 1000 kg (0: the plant's m2).
    pub const DESIGN_M2: FieldRange = range_of("design_m2");
    /// Kick time: 0 ≤ kick_time ≤ 600 s.
    pub const KICK_TIME: FieldRange = range_of("kick_time");
    /// Kick impulse: −100 ≤ kick_impulse ≤ 100 N·s.
    pub const KICK_IMPULSE: FieldRange = range_of("kick_impulse");
}

/// Checks every field of `group` on `config`, in table order; the first bad one is reported.
pub(crate) fn validate_group(
    config: &Config,
    group: Option<FieldGroup>,
) -> Result<(), ConfigError> {
    for f in FIELDS {
        if group.is_some_and(|g| g != f.group) {
            continue;
        }
        if let FieldKind::Number(n) = &f.kind {
            n.range.check((n.get)(config))?;
        }
    }
    Ok(())
}

/// The config whose every field holds the table's default.
pub(crate) fn default_config() -> Config {
    let mut config = Config::ZEROED;
    for f in FIELDS {
        match &f.kind {
            FieldKind::Number(n) => (n.set)(&mut config, n.default),
            // The defaults are names from the table's own choices (a unit test checks).
            FieldKind::Choice(c) => {
                let _ = (c.set)(&mut config, c.default);
            }
        }
    }
    config
}
