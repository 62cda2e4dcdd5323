//! `cellc check FILE...`: parse and lower each file, print a short summary of each valid cell.
//!
//! In: paths. Out: on stdout one summary per valid cell (robots with joint counts, operations
//! per robot, zones, precedences, the cycle bound; for a cyclic cell its robots, activities,
//! lags and collisions; a dataset `.xml`, each instance as a cyclic cell); diagnostics on
//! stderr; exit 1 if any file is invalid.

use super::out;
use super::{CliError, CmdResult};
use cellc::report::summary::cell_summary;

/// Arguments of `cellc check`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell files (or benchmark datasets, .xml) to check.
    #[arg(required = true)]
    pub files: Vec<std::path::PathBuf>,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let mut failed = Vec::new();
    for path in &args.files {
        // A dataset (`.xml`) is checked as the dataset it is, not read as a `.cell`.
        let summary = if super::import::is_dataset(path) {
            super::import::cyclic_summary(path)
        } else {
            super::load_cell(path).map(|cell| cell_summary(&cell))
        };
        match summary {
            Ok(text) => out::print(&text)?,
            Err(e @ (CliError::Diagnostics { .. } | CliError::Message(_))) => failed.push(e),
            Err(e) => return Err(e),
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::All(failed))
    }
}
