//! `cellc orders FILE [--at 100%,101%,105%,110%]`: the paper's count of orderings (section IV:
//! 1280 valid integer combinations, 44 feasible near the minimum cycle) for a cell, by
//! enumeration ([`cellc::schedule::enumerate`]), with every duration at its shortest (T0 for
//! motions, from the time-optimal parametrization; no DP is run).
//!
//! Prints the disjunctions, how many the precedences decide, the combinations of the free ones
//! that form no cycle, the least makespan among them (the minimum cycle time, found without the
//! MILP) and how many combinations fit each bound.

use std::path::PathBuf;

use super::{CliError, CmdResult};
use cellc::model::{Cell, OpId, OperationKind};
use cellc::schedule::enumerate;

/// Arguments of `cellc orders`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// Bounds, percent of the enumerated minimum cycle time.
    #[arg(long, value_delimiter = ',', default_value = "100%,101%,105%,110%")]
    pub at: Vec<String>,
}

/// The shortest duration of every operation: T0 (and its own bound) for motions, the fixed
/// duration of process steps, the domain's start (and the bound) for given energy functions.
pub fn shortest_durations(cell: &Cell) -> Result<Vec<f64>, CliError> {
    let mut robots = Vec::with_capacity(cell.robots.len());
    for r in &cell.robots {
        let model = cellc::dynamics::RobotModel::from_robot(r).map_err(|e| {
            CliError::diagnostics(
                &cell.sources,
                &[cellc::diagnostic::Diagnostic::error(e.to_string(), r.span)],
            )
        })?;
        robots.push(model);
    }
    let mut d = Vec::with_capacity(cell.operations.len());
    for (i, op) in cell.operations.iter().enumerate() {
        let lo = op.duration.min.unwrap_or(0.0);
        d.push(match &op.kind {
            OperationKind::Hold { duration, .. } => *duration,
            OperationKind::Given(f) => f.domain().0.max(lo),
            OperationKind::Move(_) => {
                let id = OpId(i);
                let t0 = cellc::trajectory::reference(cell, id, &robots[op.robot.0])
                    .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, id)]))?
                    .t0;
                t0.max(lo)
            }
        });
    }
    Ok(d)
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let ratios = (args.at.iter())
        .map(|t| super::sweep::percent(t))
        .collect::<Result<Vec<_>, _>>()?;
    let cell = super::load_cell(&args.file)?;
    let dmin = shortest_durations(&cell)?;
    let o = enumerate::enumerate(&cell, &dmin)
        .map_err(|e| CliError::message(format!("{}: {e}", cell.name)))?;
    let min = o.makespans[0];
    use std::fmt::Write as _;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "cell \"{}\": {} operations at their shortest durations",
        cell.name,
        cell.operations.len()
    );
    let _ = writeln!(
        t,
        "disjunctions: {} zone pairs, {} task pairs; {} decided by the precedences, {} free",
        o.zone_pairs, o.task_pairs, o.decided, o.free
    );
    let _ = writeln!(
        t,
        "combinations of the free ones: {}; valid (no cycle with the precedences): {}",
        o.combinations(),
        o.makespans.len()
    );
    let _ = writeln!(t, "minimum cycle time by enumeration: {min:.3} s");
    for r in ratios {
        let _ = writeln!(
            t,
            "  feasible at {:>6.1}% ({:.3} s): {}",
            100.0 * r,
            r * min,
            o.feasible_at(r * min)
        );
    }
    super::out::print(&t)?;
    Ok(())
}
