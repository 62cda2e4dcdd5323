//! `cellc sweep FILE [--from 100%] [--to 150%] [--step 5%] [--out DIR] [--json]`: total energy
//! per cycle against the cycle bound for the three scalings (paper Fig. 5).
//!
//! The minimum cycle time is computed once (every duration at T0, the same for all scalings);
//! then, for each bound `ratio × minimum`, the least-energy schedule under each scaling, checked.
//! Prints a table; `--out DIR` writes `sweep.csv`, `sweep.json` and `sweep.svg` (the plot),
//! all drawn by [`cellc::report::sweep`].

use std::path::PathBuf;

use super::out;
use super::outdir::OutDir;
use super::solve::{SolverArgs, solve_err};
use super::{CliError, CmdResult};
use cellc::MinCycle;
use cellc::report::json;
use cellc::report::sweep::{self, Point};

/// Arguments of `cellc sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// First bound, percent of the minimum cycle time.
    #[arg(long, default_value = "100%")]
    pub from: String,
    /// Last bound, percent of the minimum cycle time.
    #[arg(long, default_value = "150%")]
    pub to: String,
    /// Step, percent of the minimum cycle time.
    #[arg(long, default_value = "5%")]
    pub step: String,
    /// Directory for sweep.csv, sweep.json and sweep.svg.
    #[arg(long, short = 'o', value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the sweep as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Solver limits.
    #[command(flatten)]
    pub solver: SolverArgs,
}

/// A percentage such as `105%` (or `105`) as a fraction; positive and finite.
pub fn percent(t: &str) -> Result<f64, CliError> {
    let s = t.trim().trim_end_matches('%').trim();
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v / 100.0),
        _ => Err(CliError::Usage(format!(
            "invalid percentage `{t}` (write e.g. `105%`)"
        ))),
    }
}

/// The most bounds a sweep solves (three MILPs each).
pub const MAX_POINTS: usize = 1000;

/// The number of bounds from `from` to `to` by `step` (ratios), checked: at most
/// [`MAX_POINTS`].
pub fn point_count(from: f64, to: f64, step: f64) -> Result<usize, CliError> {
    if to < from {
        return Err(CliError::Usage("--to must not be below --from".into()));
    }
    let n = ((to - from) / step + 1e-9).floor() + 1.0;
    if !(n.is_finite() && n <= MAX_POINTS as f64) {
        return Err(CliError::Usage(format!(
            "--from {:.6}% --to {:.6}% --step {:.6}% gives {n:.3e} bounds; at most {MAX_POINTS} \
             are allowed (make --step larger)",
            100.0 * from,
            100.0 * to,
            100.0 * step
        )));
    }
    Ok(n as usize)
}

/// Runs the sweep ([`cellc::sweep`]) and returns the minimum cycle time and the points
/// (those solved before a signal, when one came: see [`super::signal::received`]).
pub fn sweep(args: &Args) -> Result<(cellc::model::Cell, MinCycle, Vec<Point>), CliError> {
    let (from, to, step) = (
        percent(&args.from)?,
        percent(&args.to)?,
        percent(&args.step)?,
    );
    let n = point_count(from, to, step)?;
    let cell = super::load_cell(&args.file)?;
    let req = cellc::SweepRequest {
        from,
        step,
        points: n,
        options: args.solver.options(&cell)?,
    };
    let bar = indicatif::ProgressBar::new((n * 3) as u64);
    let tick = || bar.inc(1);
    let result = super::progress::with_motion_bar(&cell, true, |motion| {
        cellc::sweep(&cell, &req, motion, &tick)
    });
    bar.finish_and_clear();
    let (mc, points) = result.map_err(|e| solve_err(&cell, &e))?;
    Ok((cell, mc, points))
}

/// Runs the command: `--out` checked first, its files written (whole) before the table.
pub fn run(args: &Args) -> CmdResult {
    let mut dir = args.out.as_deref().map(OutDir::prepare).transpose()?;
    let solving = super::signal::Solving::start();
    let (cell, min, points) = sweep(args)?;
    let json_text = json::to_text(&sweep::document(&cell.name, &min, &points));
    let signal = super::signal::received();
    if let Some(mut d) = dir.take() {
        let title = format!("{}: energy per cycle against cycle time", cell.name);
        d.write("sweep.csv", sweep::csv(&points).as_bytes())?;
        d.write("sweep.json", json_text.as_bytes())?;
        d.write("sweep.svg", sweep::plot_svg(&title, &points).as_bytes())?;
        let status = if signal.is_some() {
            "interrupted"
        } else {
            "complete"
        };
        d.commit("sweep", &args.file, status)?;
    }
    // A signal while the results are printed ends cellc after them.
    if args.json {
        out::print(&json_text)?;
    } else {
        out::print(&sweep::table(&cell.name, &min, &points))?;
        if let Some(path) = &args.out {
            out::println(&format!(
                "wrote {}",
                out::terminal_safe(&path.display().to_string())
            ))?;
        }
    }
    drop(solving);
    match signal.or_else(super::signal::received) {
        Some(sig) => Err(CliError::Interrupted(sig, true)),
        None => Ok(()),
    }
}
