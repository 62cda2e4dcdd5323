//! `cellc compile FILE [-o model.lp] [--mps] [--min-cycle] [--cycle BOUND] [--scaling S]`: the
//! scheduling MILP of a cell as deterministic LP (or MPS) text.
//!
//! The least-energy model at the cycle bound by default (a bound relative to the minimum first
//! solves the minimum-cycle-time model to know it); `--min-cycle` writes that model instead.

use std::path::PathBuf;

use super::out;
use super::solve::{ScalingArg, SolverArgs, parse_cycle, solve_err};
use super::{CliError, CmdResult};
use cellc::model::Scaling;

/// Arguments of `cellc compile`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// Output file (default: stdout).
    #[arg(long, short = 'o', value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Write free MPS instead of LP.
    #[arg(long)]
    pub mps: bool,
    /// Write the minimum-cycle-time model (every duration at T0).
    #[arg(long)]
    pub min_cycle: bool,
    /// Cycle bound (`95s`, `110%min`); default: the cell's setting.
    #[arg(long, value_name = "BOUND")]
    pub cycle: Option<String>,
    /// Time-scaling strategy (default: the cell's setting).
    #[arg(long, value_enum)]
    pub scaling: Option<ScalingArg>,
    /// Solver limits (for the minimum-cycle solve a relative bound needs).
    #[command(flatten)]
    pub solver: SolverArgs,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    if let Some(p) = &args.output {
        super::outdir::check_file(p)?;
    }
    let cell = super::load_cell(&args.file)?;
    let req = cellc::CompileRequest {
        min_cycle: args.min_cycle,
        scaling: args.scaling.map(Scaling::from),
        cycle: args.cycle.as_deref().map(parse_cycle).transpose()?,
        options: args.solver.options(&cell)?,
    };
    let c = super::progress::with_motion_bar(&cell, true, |tick| {
        cellc::compile_cell(&cell, &req, tick)
    })
    .map_err(|e| solve_err(&cell, &e))?;
    let text = if args.mps {
        c.problem.to_mps()
    } else {
        c.problem.to_lp()
    };
    match &args.output {
        Some(path) => {
            cellc::report::write_atomic(path, text.as_bytes())
                .map_err(|e| CliError::message(format!("cannot write {}: {e}", path.display())))?;
            out::eprintln(&format!(
                "wrote {} ({} columns, {} integer, {} rows)",
                path.display(),
                c.problem.columns.len(),
                c.problem.num_integer(),
                c.problem.rows.len()
            ));
        }
        None => out::print(&text)?,
    }
    Ok(())
}
