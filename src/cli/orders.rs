//! `cellc orders FILE [--at 100%,101%,105%,110%]`: the paper's count of orderings (section IV:
//! 1280 valid integer combinations, 44 feasible near the minimum cycle) for a cell, by
//! enumeration ([`cellc::enumerate`]), with every duration at its shortest (T0 for
//! motions, from the time-optimal parametrization; no DP is run).
//!
//! Prints the disjunctions, how many the precedences decide, the combinations of the free ones
//! that form no cycle, the least makespan among them (the minimum cycle time, found without the
//! MILP) and how many combinations fit each bound.

use std::path::PathBuf;

use super::{CliError, CmdResult};
use cellc::PipelineError;

/// Arguments of `cellc orders`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// Bounds, percent of the enumerated minimum cycle time.
    #[arg(long, value_delimiter = ',', default_value = "100%,101%,105%,110%")]
    pub at: Vec<String>,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let ratios = (args.at.iter())
        .map(|t| super::sweep::percent(t))
        .collect::<Result<Vec<_>, _>>()?;
    let cell = super::load_cell(&args.file)?;
    let o = cellc::orders(&cell).map_err(|e| match e {
        PipelineError::Usage(m) => CliError::message(m),
        e => CliError::diagnostics(&cell.sources, &e.diagnostics(&cell)),
    })?;
    super::out::print(&cellc::orders_text(&cell, &o, &ratios))?;
    Ok(())
}
