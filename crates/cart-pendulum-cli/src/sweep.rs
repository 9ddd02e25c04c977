//! `cart-pendulum sweep`: the set-up run over a grid of one or two fields, one CSV row of
//! measures per cell, cells computed on every core.

use crate::setup::SetupArgs;
use crate::USAGE_ERROR;
use cart_pendulum::{Axis, Grid, Measure, Measures};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::{self, BufWriter, IsTerminal, Write};
use std::process::ExitCode;

/// Cells computed between two writes: keeps memory bounded on a 4096 × 4096 grid while
/// giving every core plenty of cells per batch.
const CELLS_PER_BATCH: usize = 1024;

/// The set-up, the axes and the columns.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    setup: SetupArgs,
    /// A swept field: COUNT values from START to STOP (SI units, radians; both ends
    /// included). Give it once or twice; the last one varies fastest.
    // Not `required`: a missing --over is refused by the grid, with one line naming it.
    #[arg(long, value_name = "FIELD=START:STOP:COUNT", value_parser = parse_axis)]
    over: Vec<Axis>,
    /// The measures to write, comma-separated [default: all, in this order]: reversals,
    /// closest_approach (m/s), max_abs_theta (rad), x_end (m), x_amplitude (m),
    /// theta_amplitude (rad), diverged (0/1).
    #[arg(long, value_name = "NAME,…", value_delimiter = ',', value_parser = parse_measure)]
    measure: Vec<Measure>,
    /// Worker threads [default: one per core].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
}

/// `FIELD=START:STOP:COUNT` → an axis, or the one-line reason it is not one.
fn parse_axis(text: &str) -> Result<Axis, String> {
    let shape = "expected FIELD=START:STOP:COUNT, e.g. phase=0:6.283185307179586:64";
    let (name, range) = text.split_once('=').ok_or(shape)?;
    let parts: Vec<&str> = range.split(':').collect();
    let [start, stop, count] = parts[..] else {
        return Err(shape.into());
    };
    let number = |part: &str, what: &str| {
        part.trim()
            .parse::<f64>()
            .map_err(|_| format!("{what} {part:?} is not a number"))
    };
    let (start, stop) = (number(start, "START")?, number(stop, "STOP")?);
    // The core checks that it is a whole number in range, with the JS API's message.
    let count = number(count, "COUNT")?;
    Axis::new(name, start, stop, count).map_err(|e| match e {
        cart_pendulum::SweepError::UnknownField => format!("{name}: {e}"),
        _ => e.to_string(),
    })
}

fn parse_measure(text: &str) -> Result<Measure, String> {
    text.trim()
        .parse()
        .map_err(|e: cart_pendulum::SweepError| e.to_string())
}

/// The grid, or the flag at fault and the message: a bad field that is not swept is its own
/// flag's fault, anything about the axes or the grid's corners is `--over`'s.
fn grid(args: &SweepArgs) -> Result<Grid, (&'static str, String)> {
    let base = args
        .setup
        .config()
        .map_err(|e| (e.field(), e.to_string()))?;
    if let Err(e) = base.validate() {
        // A swept field's own value is replaced in every cell; the grid's corners are checked.
        if !args.over.iter().any(|a| a.field().name == e.field()) {
            return Err((e.field(), e.to_string()));
        }
    }
    Grid::new(base, &args.over).map_err(|e| ("over", e.to_string()))
}

/// Runs the sweep and writes its CSV; exit status 2 for a bad set-up or grid.
pub fn run(args: &SweepArgs) -> ExitCode {
    let grid = match grid(args) {
        Ok(grid) => grid,
        Err((flag, message)) => {
            eprintln!("error: --{}: {message}", flag.replace('_', "-"));
            return ExitCode::from(USAGE_ERROR);
        }
    };
    let measures = if args.measure.is_empty() {
        Measure::ALL.to_vec()
    } else {
        args.measure.clone()
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.map_or(0, usize::from))
        .build();
    let result = match pool {
        Ok(pool) => pool.install(|| write_csv(&grid, &measures)),
        Err(e) => Err(io::Error::other(e)),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // A closed pipe (`| head`) is the reader's choice, not our failure.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// A progress bar on stderr when a person is watching it, else one that draws nothing.
fn progress(cells: usize) -> ProgressBar {
    if !io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(cells as u64);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} cells, {elapsed} (eta {eta})")
    {
        bar.set_style(style);
    }
    bar
}

/// Writes the header and one row per cell, in cell order, batch by batch.
fn write_csv(grid: &Grid, measures: &[Measure]) -> io::Result<()> {
    let mut out = BufWriter::new(io::stdout().lock());
    let mut header: Vec<&str> = grid.axes().iter().map(|a| a.field().name).collect();
    header.extend(measures.iter().map(|m| m.name()));
    writeln!(out, "{}", header.join(","))?;
    let cells = grid.cell_count();
    let bar = progress(cells);
    let mut number = ryu_js::Buffer::new();
    for first in (0..cells).step_by(CELLS_PER_BATCH) {
        let batch: Vec<Result<Measures, _>> = (first..cells.min(first + CELLS_PER_BATCH))
            .into_par_iter()
            .map(|k| {
                let measures = grid.run_cell(k);
                bar.inc(1);
                measures
            })
            .collect();
        for (k, cell) in (first..).zip(batch) {
            // Grid::new checked the corners, and every field's check is monotone in it.
            let cell = cell.map_err(|e| io::Error::other(format!("cell {k}: {e}")))?;
            let values = grid.cell_values(k);
            let row = values[..grid.axes().len()]
                .iter()
                .copied()
                .chain(measures.iter().map(|&m| cell.get(m)));
            for (i, v) in row.enumerate() {
                out.write_all(if i > 0 { b"," } else { b"" })?;
                out.write_all(number.format(v).as_bytes())?;
            }
            out.write_all(b"\n")?;
        }
    }
    bar.finish_and_clear();
    out.flush()
}
