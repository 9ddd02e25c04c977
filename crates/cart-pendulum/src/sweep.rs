//! Sweeps: one set-up run over a grid of one or two fields' values, each run reduced to a
//! few numbers ([`Measures`]) as its samples go by, without storing rows.
//!
//! A [`Grid`] is a base [`Config`] and one or two [`Axis`]es, each a numeric field of
//! [`crate::FIELDS`] with `count` values from `start` to `stop`, both ends included. Cells
//! are numbered `k = 0 … cells − 1` with the last axis varying fastest, so any subset of
//! cells can be computed on its own (by a worker, a thread, or a coarse pass first) and the
//! results put back in place by `k`.

use crate::config::Config;
use crate::error::ConfigError;
use crate::fields::{Field, FieldKind, FIELDS};
use crate::state::Sample;
use crate::ReversalCounter;
use core::fmt;
use core::str::FromStr;

mod response;
pub use response::{linear_response, natural_frequencies_hz};

/// The most values one axis may have.
pub const MAX_AXIS_COUNT: usize = 4096;

/// The most axes a grid may have.
pub const MAX_AXES: usize = 2;

/// Local extrema of ẋ before this time (s) do not count toward `closest_approach`: the start
/// from rest is itself an extremum at ẋ = 0 and would hide every later one.
pub const CLOSEST_APPROACH_AFTER_S: f64 = 1.0;

/// The amplitudes are taken over the run's last quarter (from this fraction of its length
/// on), where damping has settled the transient.
pub const STEADY_STATE_FROM: f64 = 0.75;

/// A cell whose `closest_approach` is below this (m/s) is borderline: ẋ came so near zero
/// that whether it reversed depends on the integrator and Δt, not on the physics.
pub const BORDERLINE_MPS: f64 = 1e-6;

/// One number a sweep reports per cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// Sign changes of ẋ, zeros skipped: [`ReversalCounter`]'s count.
    Reversals,
    /// The smallest |ẋ| (m/s) at a local extremum of ẋ after [`CLOSEST_APPROACH_AFTER_S`];
    /// NaN when ẋ has no extremum there.
    ClosestApproach,
    /// The largest |θ| (rad) of the run.
    MaxAbsTheta,
    /// `x` (m) at the last sample.
    XEnd,
    /// Half the peak-to-peak of `x` (m) over the last quarter of the run.
    XAmplitude,
    /// Half the peak-to-peak of `θ` (rad) over the last quarter of the run.
    ThetaAmplitude,
    /// 1 when the integrator diverged (the measures then cover the samples before it), else 0.
    Diverged,
}

impl Measure {
    /// Every measure, in the order of [`Measures::to_array`] and the CLI's default columns.
    pub const ALL: [Measure; 7] = [
        Measure::Reversals,
        Measure::ClosestApproach,
        Measure::MaxAbsTheta,
        Measure::XEnd,
        Measure::XAmplitude,
        Measure::ThetaAmplitude,
        Measure::Diverged,
    ];

    /// The name the CLI, the CSV header and the JS API use: `reversals`, `x_end`, ….
    pub const fn name(self) -> &'static str {
        match self {
            Measure::Reversals => "reversals",
            Measure::ClosestApproach => "closest_approach",
            Measure::MaxAbsTheta => "max_abs_theta",
            Measure::XEnd => "x_end",
            Measure::XAmplitude => "x_amplitude",
            Measure::ThetaAmplitude => "theta_amplitude",
            Measure::Diverged => "diverged",
        }
    }

    /// The SI unit (empty for counts and flags).
    pub const fn unit(self) -> &'static str {
        match self {
            Measure::Reversals | Measure::Diverged => "",
            Measure::ClosestApproach => "m/s",
            Measure::MaxAbsTheta | Measure::ThetaAmplitude => "rad",
            Measure::XEnd | Measure::XAmplitude => "m",
        }
    }

    /// Where this measure sits in [`Measure::ALL`] and [`Measures::to_array`].
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl FromStr for Measure {
    type Err = SweepError;
    fn from_str(s: &str) -> Result<Self, SweepError> {
        Measure::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or(SweepError::UnknownMeasure)
    }
}

/// What one run reduces to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measures {
    /// See [`Measure::Reversals`].
    pub reversals: usize,
    /// See [`Measure::ClosestApproach`] (m/s; NaN when there is no extremum).
    pub closest_approach_mps: f64,
    /// See [`Measure::MaxAbsTheta`] (rad).
    pub max_abs_theta_rad: f64,
    /// See [`Measure::XEnd`] (m).
    pub x_end_m: f64,
    /// See [`Measure::XAmplitude`] (m; NaN when the run diverged before its last quarter).
    pub x_amplitude_m: f64,
    /// See [`Measure::ThetaAmplitude`] (rad; NaN as for `x_amplitude_m`).
    pub theta_amplitude_rad: f64,
    /// See [`Measure::Diverged`].
    pub diverged: bool,
}

impl Measures {
    /// The measure `m` as a number (counts and flags as whole numbers).
    pub fn get(&self, m: Measure) -> f64 {
        self.to_array()[m.index()]
    }

    /// Every measure, in [`Measure::ALL`] order.
    pub fn to_array(&self) -> [f64; 7] {
        [
            self.reversals as f64,
            self.closest_approach_mps,
            self.max_abs_theta_rad,
            self.x_end_m,
            self.x_amplitude_m,
            self.theta_amplitude_rad,
            if self.diverged { 1.0 } else { 0.0 },
        ]
    }

    /// Whether ẋ came within [`BORDERLINE_MPS`] of zero at an extremum.
    pub fn is_borderline(&self) -> bool {
        self.closest_approach_mps < BORDERLINE_MPS
    }
}

/// The smallest and largest of the values pushed so far.
#[derive(Clone, Copy, Debug)]
struct Span {
    min: f64,
    max: f64,
}

impl Span {
    const EMPTY: Span = Span {
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
    };

    fn push(&mut self, v: f64) {
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }

    /// Half the peak-to-peak, NaN for no values.
    fn half_range(&self) -> f64 {
        if self.min > self.max {
            f64::NAN
        } else {
            0.5 * (self.max - self.min)
        }
    }
}

/// Reduces a run to its [`Measures`], one sample at a time, in time order.
#[derive(Clone, Copy, Debug)]
pub struct MeasuresReducer {
    steady_from_s: f64,
    reversals: ReversalCounter,
    /// `(t, ẋ)` of the two samples before the current one, oldest first.
    previous: [Option<(f64, f64)>; 2],
    closest_approach_mps: f64,
    max_abs_theta_rad: f64,
    x_end_m: f64,
    x_span: Span,
    theta_span: Span,
}

impl MeasuresReducer {
    /// A reducer for a run of `duration_s` seconds (which fixes where its last quarter starts).
    pub fn new(duration_s: f64) -> Self {
        MeasuresReducer {
            steady_from_s: STEADY_STATE_FROM * duration_s,
            reversals: ReversalCounter::default(),
            previous: [None, None],
            closest_approach_mps: f64::INFINITY,
            max_abs_theta_rad: 0.0,
            x_end_m: f64::NAN,
            x_span: Span::EMPTY,
            theta_span: Span::EMPTY,
        }
    }

    /// Takes the next sample into account.
    pub fn push(&mut self, sample: &Sample) {
        let s = &sample.state;
        let xdot = s.qdot.x;
        self.reversals.push(xdot);
        if let [Some((_, v0)), Some((t1, v1))] = self.previous {
            if t1 > CLOSEST_APPROACH_AFTER_S {
                if let Some(extremum) = parabola_extremum(v0, v1, xdot) {
                    self.closest_approach_mps = self.closest_approach_mps.min(extremum.abs());
                }
            }
        }
        self.previous = [self.previous[1], Some((sample.t, xdot))];
        self.max_abs_theta_rad = self.max_abs_theta_rad.max(s.q.y.abs());
        self.x_end_m = s.q.x;
        if sample.t >= self.steady_from_s {
            self.x_span.push(s.q.x);
            self.theta_span.push(s.q.y);
        }
    }

    /// The measures of the samples pushed; `diverged` says whether the run stopped early.
    pub fn finish(&self, diverged: bool) -> Measures {
        Measures {
            reversals: self.reversals.count,
            closest_approach_mps: if self.closest_approach_mps.is_finite() {
                self.closest_approach_mps
            } else {
                f64::NAN
            },
            max_abs_theta_rad: self.max_abs_theta_rad,
            x_end_m: self.x_end_m,
            x_amplitude_m: self.x_span.half_range(),
            theta_amplitude_rad: self.theta_span.half_range(),
            diverged,
        }
    }
}

/// When `v1` is a strict local extremum of three equally spaced samples `v0, v1, v2` (the
/// differences change sign, i.e. ẍ does), the value at the vertex of the parabola through
/// them: sampling alone would overstate how near ẋ came to zero by up to ẍ̇·Δt²/8.
fn parabola_extremum(v0: f64, v1: f64, v2: f64) -> Option<f64> {
    let (d1, d2) = (v1 - v0, v2 - v1);
    // Written so that NaN differences (a non-finite sample) give no extremum.
    let turns = d1 * d2 < 0.0;
    turns.then(|| v1 - (v2 - v0) * (v2 - v0) / (8.0 * (d2 - d1)))
}

/// Runs `config` and reduces it to its measures.
pub fn measure_run(config: &Config) -> Result<Measures, ConfigError> {
    let mut trajectory = config.trajectory()?;
    let mut reducer = MeasuresReducer::new(config.duration);
    for sample in &mut trajectory {
        reducer.push(&sample);
    }
    Ok(reducer.finish(trajectory.diverged_at().is_some()))
}

/// One swept field: `count` values from `start` to `stop` (SI units), both ends included.
#[derive(Clone, Copy, Debug)]
pub struct Axis {
    field: &'static Field,
    set: fn(&mut Config, f64),
    start: f64,
    stop: f64,
    count: usize,
}

impl Axis {
    /// The axis over the numeric field `name`; refuses an unknown or named field, a count
    /// that is not a whole number in `1..=MAX_AXIS_COUNT`, or an end outside the field's
    /// allowed range. (`count` is a float so that the CLI's and the JS API's counts, text
    /// and JS numbers, meet one check with one message.)
    pub fn new(name: &str, start: f64, stop: f64, count: f64) -> Result<Axis, SweepError> {
        let field = crate::fields::field(name).ok_or(SweepError::UnknownField)?;
        let FieldKind::Number(n) = &field.kind else {
            return Err(SweepError::NotNumeric { field: field.name });
        };
        if !(libm::trunc(count) == count && (1.0..=MAX_AXIS_COUNT as f64).contains(&count)) {
            return Err(SweepError::Count {
                field: field.name,
                count,
            });
        }
        n.range.check(start).map_err(SweepError::OutOfRange)?;
        n.range.check(stop).map_err(SweepError::OutOfRange)?;
        Ok(Axis {
            field,
            set: n.set,
            start,
            stop,
            count: count as usize,
        })
    }

    /// The swept field's row of the field table.
    pub fn field(&self) -> &'static Field {
        self.field
    }

    /// How many values the axis has.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The first value (SI).
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The last value (SI).
    pub fn stop(&self) -> f64 {
        self.stop
    }

    /// The `i`-th value: `start` at 0, `stop` at `count − 1`, evenly spaced between.
    pub fn value(&self, i: usize) -> f64 {
        if self.count == 1 {
            return self.start;
        }
        let s = i as f64 / (self.count - 1) as f64;
        // This form gives both ends exactly; the clamp keeps rounding (about 2 % of values
        // land an ulp outside the ends) from stepping past them, so that the corners Grid::new
        // checks bound every cell.
        // (Not `f64::clamp`: its panic message would link float formatting into the wasm.)
        let (low, high) = (self.start.min(self.stop), self.start.max(self.stop));
        (self.start * (1.0 - s) + self.stop * s).max(low).min(high)
    }
}

/// A base config and one or two axes; cell `k` has the last axis varying fastest.
#[derive(Clone, Copy, Debug)]
pub struct Grid {
    base: Config,
    axes: [Axis; MAX_AXES],
    dims: usize,
}

impl Grid {
    /// The grid of `axes` (one or two, different fields) over `base`; refuses a grid any of
    /// whose corners is not a valid config (every field's check is monotone in each value, so
    /// the corners stand for every cell).
    pub fn new(base: Config, axes: &[Axis]) -> Result<Grid, SweepError> {
        let (first, second) = match axes {
            [a] => (*a, *a),
            [a, b] if a.field.name == b.field.name => {
                return Err(SweepError::SameFieldTwice {
                    field: a.field.name,
                })
            }
            [a, b] => (*a, *b),
            _ => return Err(SweepError::AxisCount { axes: axes.len() }),
        };
        let grid = Grid {
            base,
            axes: [first, second],
            dims: axes.len(),
        };
        let last = grid.cell_count() - 1;
        let fastest = grid.axes[grid.dims - 1].count;
        // (first, first), (first, last), (last, first), (last, last) of the two axes' values.
        let corner_cells = [0, fastest - 1, last + 1 - fastest, last];
        // One config rewritten in place: each corner sets every swept field.
        let mut corner = base;
        for k in corner_cells {
            grid.write_cell(k, &mut corner);
            corner.validate().map_err(SweepError::Config)?;
        }
        Ok(grid)
    }

    /// The axes, first (slowest) to last (fastest).
    pub fn axes(&self) -> &[Axis] {
        &self.axes[..self.dims]
    }

    /// The config every cell starts from.
    pub fn base(&self) -> &Config {
        &self.base
    }

    /// How many cells the grid has: the product of the axes' counts.
    pub fn cell_count(&self) -> usize {
        self.axes().iter().map(Axis::count).product()
    }

    /// The axis indices of cell `k`, first axis first (unused entries 0).
    pub fn cell_indices(&self, k: usize) -> [usize; MAX_AXES] {
        match self.dims {
            1 => [k, 0],
            _ => [k / self.axes[1].count, k % self.axes[1].count],
        }
    }

    /// The swept fields' values at cell `k`, first axis first (unused entries 0).
    pub fn cell_values(&self, k: usize) -> [f64; MAX_AXES] {
        let mut values = [0.0; MAX_AXES];
        for ((v, axis), i) in values.iter_mut().zip(self.axes()).zip(self.cell_indices(k)) {
            *v = axis.value(i);
        }
        values
    }

    /// The base config with cell `k`'s values written in.
    pub fn cell_config(&self, k: usize) -> Config {
        let mut config = self.base;
        self.write_cell(k, &mut config);
        config
    }

    /// Writes cell `k`'s values of the swept fields into `config`.
    fn write_cell(&self, k: usize, config: &mut Config) {
        for (axis, v) in self.axes().iter().zip(self.cell_values(k)) {
            (axis.set)(config, v);
        }
    }

    /// Runs cell `k` and reduces it to its measures (no rows are kept).
    pub fn run_cell(&self, k: usize) -> Result<Measures, ConfigError> {
        measure_run(&self.cell_config(k))
    }
}

/// Why a sweep was refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SweepError {
    /// The axis names no field of the table (the caller knows the name it passed).
    UnknownField,
    /// The axis names a field chosen by name (`waveform`, `integrator`), which has no range.
    NotNumeric {
        /// The field.
        field: &'static str,
    },
    /// An axis count outside `1..=MAX_AXIS_COUNT`.
    Count {
        /// The swept field.
        field: &'static str,
        /// The refused count.
        count: f64,
    },
    /// An axis end outside its field's range.
    OutOfRange(ConfigError),
    /// Not one or two axes.
    AxisCount {
        /// How many were given.
        axes: usize,
    },
    /// Both axes sweep the same field.
    SameFieldTwice {
        /// The field.
        field: &'static str,
    },
    /// A corner of the grid is not a valid config (too many samples for duration / Δt, say).
    Config(ConfigError),
    /// A measure name other than [`Measure::ALL`]'s.
    UnknownMeasure,
}

impl SweepError {
    /// The field at fault, when there is one.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            SweepError::NotNumeric { field }
            | SweepError::Count { field, .. }
            | SweepError::SameFieldTwice { field } => Some(field),
            SweepError::OutOfRange(e) | SweepError::Config(e) => Some(e.field()),
            _ => None,
        }
    }

    /// Writes the message, each number through `number` (see [`ConfigError::write_to`]).
    pub fn write_to<W: fmt::Write>(
        &self,
        out: &mut W,
        number: impl Fn(&mut W, f64) -> fmt::Result,
    ) -> fmt::Result {
        match self {
            SweepError::UnknownField | SweepError::NotNumeric { .. } => {
                if let SweepError::NotNumeric { field } = self {
                    out.write_str(field)?;
                    out.write_str(" is chosen by name and cannot be swept; ")?;
                } else {
                    out.write_str("unknown field; ")?;
                }
                out.write_str("sweepable fields are ")?;
                let numeric = FIELDS.iter().filter(|f| f.number().is_some());
                for (i, f) in numeric.enumerate() {
                    out.write_str(if i > 0 { ", " } else { "" })?;
                    out.write_str(f.name)?;
                }
                Ok(())
            }
            SweepError::Count { field, count } => {
                out.write_str(field)?;
                out.write_str(": count = ")?;
                number(out, *count)?;
                out.write_str(" is out of range: allowed is a whole number 1 ≤ count ≤ ")?;
                number(out, MAX_AXIS_COUNT as f64)
            }
            SweepError::OutOfRange(e) => e.write_to(out, number),
            SweepError::AxisCount { axes } => {
                number(out, *axes as f64)?;
                out.write_str(" axes given: a sweep has 1 or 2 (one per swept field)")
            }
            SweepError::SameFieldTwice { field } => {
                out.write_str(field)?;
                out.write_str(" is swept twice: the axes must sweep different fields")
            }
            SweepError::Config(e) => {
                out.write_str("a corner of the grid is not a valid set-up: ")?;
                e.write_to(out, number)
            }
            SweepError::UnknownMeasure => {
                out.write_str("unknown measure; expected one of ")?;
                for (i, m) in Measure::ALL.iter().enumerate() {
                    out.write_str(if i > 0 { ", " } else { "" })?;
                    out.write_str(m.name())?;
                }
                Ok(())
            }
        }
    }
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_to(f, |f, v| write!(f, "{v}"))
    }
}

impl core::error::Error for SweepError {}
