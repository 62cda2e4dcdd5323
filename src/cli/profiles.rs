//! `cellc profiles FILE --op NAME [--factors 1,1.75,2.75] [--scaling dynamic|linear]
//! [--plot power.svg] [--csv]`: an operation's power profile at several durations, as
//! multiples of its time-optimal T0, in one chart (paper Fig. 3).
//!
//! In: a .cell file, one motion operation, the duration factors, the DP grid (the cell's, or
//! overrides). Out: per factor, the traced trajectory's duration, the energy the DP predicts and
//! the energy recomputed from the samples (RNEA and eq. 7, `scaling::trace`); with `--plot`, an
//! SVG of total motor power against time, one line per factor; with `--csv`, the profiles as
//! `factor,t,p_total` rows instead of the table.

use super::energy::{GridArgs, ScalingArg};
use super::{CliError, CmdResult};
use cellc::report::profiles as report;
use cellc::{MotionScaling, PipelineError};
use std::path::PathBuf;

/// Arguments of `cellc profiles`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// The operation (`robot.op`, or `op` when unique).
    #[arg(long)]
    pub op: String,
    /// Durations as multiples of T0, each at least 1.
    #[arg(long, value_delimiter = ',', default_value = "1,1.75,2.75")]
    pub factors: Vec<f64>,
    /// How to stretch the motion (`exact` is not offered here).
    #[arg(long, value_enum, default_value = "dynamic")]
    pub scaling: ScalingArg,
    /// Write the chart as SVG.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the profiles as CSV (`factor,t,p_total`) instead of the table.
    #[arg(long)]
    pub csv: bool,
    /// DP grid overrides.
    #[command(flatten)]
    pub grid: GridArgs,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let scaling = match args.scaling {
        ScalingArg::Dynamic => MotionScaling::Dynamic,
        ScalingArg::Linear => MotionScaling::Linear,
        ScalingArg::Exact => {
            return Err(CliError::Usage(
                "`profiles` traces the DP or linear scaling; use `cellc trajectory --scaling exact` for the exact optimum".into(),
            ));
        }
    };
    let mut cell = super::load_cell(&args.file)?;
    let grid = args.grid.apply(cell.settings.dp)?;
    cell.settings.energy_method = args.grid.method(cell.settings.energy_method);
    let op = super::find_op(&cell, &args.op)?;
    let name = cell.op(op).qualified_name();
    let (t0, profiles) =
        cellc::profiles(&cell, op, grid, &args.factors, scaling).map_err(|e| match e {
            PipelineError::Usage(m) => CliError::Usage(format!("--factors: {m}")),
            e => CliError::diagnostics(&cell.sources, &e.diagnostics(&cell)),
        })?;
    if let Some(path) = &args.plot {
        let linear = scaling == MotionScaling::Linear;
        let svg = report::profiles_chart(&name, linear, &profiles).to_svg();
        cellc::report::write_atomic(path, svg.as_bytes())
            .map_err(|e| CliError::message(format!("cannot write `{}`: {e}", path.display())))?;
    }
    if args.csv {
        super::out::print(&report::profiles_csv(&profiles))?;
    } else {
        super::out::print(&report::profiles_table(&name, t0, &profiles))?;
    }
    Ok(())
}
