//! `cellc trajectory FILE --op NAME [-o out.csv] [--rate 4ms] [--points N]`: an operation's
//! time-optimal trajectory at the controller rate.
//!
//! In: a .cell file and an operation name. Out: on stdout T0, each joint's peak velocity,
//! acceleration and torque against its limit and the energy under each regeneration model; with
//! `-o`, the CSV `t, q.., qd.., qdd.., tau.., p_total` (see `docs/trajectory.md`).
//!
//! Energy-optimal variants (`--duration T`, `--scaling dynamic|linear`, `--plot`) belong to the
//! scaling stage: they replace the time-optimal samples below by a traced trajectory and reuse
//! [`trajectory::export`] for everything after sampling (see the marked place in [`run`]).

use std::path::PathBuf;

use super::args::{parse_period, parse_rate};
use super::out;
use super::{CliError, CmdResult};
use cellc::{Motion, MotionRequest, MotionScaling, PipelineError};

/// Arguments of `cellc trajectory`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// The operation: `robot.op`, or just `op` when only one robot has it.
    #[arg(long)]
    pub op: String,
    /// Write the sampled trajectory to this CSV file.
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Sampling period, e.g. `4ms`, `0.004s`, `250us` (default: the cell's controller period).
    #[arg(long)]
    pub rate: Option<String>,
    /// Grid points of the time-optimal parametrization (default: the cell's `topp_points`).
    #[arg(long)]
    pub points: Option<usize>,
    /// Stretch the motion to this duration (e.g. `2.5s`) with `--scaling` (scaling stage).
    #[arg(long)]
    pub duration: Option<String>,
    /// How to stretch to `--duration`.
    #[arg(long, value_enum, default_value = "dynamic", requires = "duration")]
    pub scaling: super::energy::ScalingArg,
    /// Write the power profile as SVG (paper Fig. 3).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// DP grid overrides for `--duration`.
    #[command(flatten)]
    pub grid: super::energy::GridArgs,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    if let Some(p) = &args.output {
        super::outdir::check_file(p)?;
    }
    if let Some(p) = &args.plot {
        super::outdir::check_file(p)?;
    }
    let mut cell = super::load_cell(&args.file)?;
    if let Some(n) = args.points {
        if !(2..=1_000_000).contains(&n) {
            return Err(CliError::Usage(format!(
                "--points must be 2..1000000 (as the file's `topp_points`), not {n}"
            )));
        }
        cell.settings.topp_points = n;
    }
    let period = match &args.rate {
        Some(r) => parse_rate(r).map_err(CliError::Usage)?,
        None => cell.settings.controller_period,
    };
    let op = super::find_op(&cell, &args.op)?;
    let operation = cell.op(op);
    let req = MotionRequest {
        duration: (args.duration.as_deref())
            .map(parse_period)
            .transpose()
            .map_err(CliError::Usage)?,
        scaling: match args.scaling {
            super::energy::ScalingArg::Dynamic => MotionScaling::Dynamic,
            super::energy::ScalingArg::Linear => MotionScaling::Linear,
            super::energy::ScalingArg::Exact => MotionScaling::Exact,
        },
        method: Some(args.grid.method(cell.settings.energy_method)),
        period: Some(period),
        grid: Some(args.grid.apply(cell.settings.dp)?),
    };
    let m = cellc::motion(&cell, op, &req).map_err(|e| match e {
        PipelineError::TooManySamples { .. } | PipelineError::Exact { .. } => {
            CliError::message(e.to_string())
        }
        e => CliError::diagnostics(&cell.sources, &e.diagnostics(&cell)),
    })?;
    if let Some(predicted) = m.predicted {
        out::println(&energy_line(&m, predicted))?;
    }
    let table = &m.table;
    if let Some(path) = &args.output {
        cellc::report::write_atomic(path, cellc::trajectory_csv(table).as_bytes())
            .map_err(|e| CliError::message(format!("cannot write `{}`: {e}", path.display())))?;
    }
    if args.duration.is_none() {
        out::println(&format!(
            "{}: T0 = {:.4} s (time-optimal), {} samples every {:.3} ms",
            operation.qualified_name(),
            m.duration,
            table.motion.t.len(),
            period * 1e3
        ))?;
    } else {
        out::println(&format!(
            "{}: {}, {} samples every {:.3} ms",
            operation.qualified_name(),
            m.label,
            table.motion.t.len(),
            period * 1e3
        ))?;
    }
    out::print(&cellc::trajectory_summary(&m.robot, table))?;
    if let Some(path) = &args.plot {
        super::energy::write_power_plot(path, &operation.qualified_name(), table)?;
    }
    Ok(())
}

/// The line comparing the method's energy with the one recomputed from the samples.
fn energy_line(m: &Motion, predicted: f64) -> String {
    let rel = m.rel_diff;
    let (kind, _) = m.label.split_once(',').unwrap_or((m.label.as_str(), ""));
    match m.exact {
        None => format!(
            "{kind} to {:.4} s ({:.4} x T0): energy {:.3} J predicted, {:.3} J recomputed from the samples ({:+.2} %)",
            m.duration,
            m.duration / m.t0,
            predicted,
            m.energy,
            100.0 * rel
        ),
        Some((motion, bound, slope)) => format!(
            "{kind} to {:.4} s ({:.4} x T0; motion {motion:.4} s): energy {:.3} J predicted, {:.3} J recomputed from the samples ({:+.2} %), lower bound {bound:.3} J, dE/dt_f {slope:.3} J/s",
            m.duration,
            m.duration / m.t0,
            predicted,
            m.energy,
            100.0 * rel
        ),
    }
}
