//! `cellc study FILE --op NAME [--csv] [--plot study.svg]`: convergence of the DP grid (paper
//! Fig. 6).
//!
//! In: a .cell file, one motion operation, the base grid (the cell's, or overrides). Out: for
//! each grid axis — N_ν; N_τ with N_t scaled along (as in the paper); N_t — the error of
//! E*(·) at ¼, ½, 1 and 2 times the base value against a benchmark run at 4 times the base on
//! that axis: normalised RMS error (RMS of the difference over the mean benchmark energy) and
//! largest relative error, both on 101 durations from T0 to stretch·T0. A table on stdout, CSV
//! with `--csv`, an SVG chart with `--plot`.

use super::energy::GridArgs;
use super::find_op;
use super::out;
use super::{CliError, CmdResult};
use cellc::FACTORS;
use cellc::report::study;
use std::path::PathBuf;

/// Arguments of `cellc study`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// The operation (`robot.op`, or `op` when unique).
    #[arg(long)]
    pub op: String,
    /// Print the results as CSV.
    #[arg(long)]
    pub csv: bool,
    /// Write an SVG chart of the errors.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Base grid overrides.
    #[command(flatten)]
    pub grid: GridArgs,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    if let Some(p) = &args.plot {
        super::outdir::check_file(p)?;
    }
    let cell = super::load_cell(&args.file)?;
    let base = args.grid.apply(cell.settings.dp)?;
    let op = find_op(&cell, &args.op)?;
    let name = cell.op(op).qualified_name();
    let runs = (3 * (FACTORS.len() + 1)) as u64;
    let bar = super::progress::progress_bar(true, runs, "study");
    let tick = || {
        if let Some(b) = &bar {
            b.inc(1);
        }
    };
    let rows = cellc::study(&cell, op, base, &tick)
        .map_err(|e| CliError::diagnostics(&cell.sources, &e.diagnostics(&cell)))?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if args.csv {
        out::print(&study::study_csv(&rows))?;
    } else {
        out::print(&study::study_table(&name, base, &rows))?;
    }
    if let Some(path) = &args.plot {
        let chart = study::study_chart(&name, &rows);
        cellc::report::write_atomic(path, chart.to_svg().as_bytes())
            .map_err(|e| CliError::message(format!("cannot write `{}`: {e}", path.display())))?;
    }
    Ok(())
}
