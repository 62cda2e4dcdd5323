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

use super::out;
use super::{CliError, CmdResult};
use cellc::dynamics::RobotModel;
use cellc::trajectory::{self, export};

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

/// Parses a period such as `4ms`, `0.004 s`, `250us` or a bare number of seconds.
pub fn parse_period(text: &str) -> Result<f64, String> {
    let t = text.trim();
    // The unit is the trailing run of letters (`1e-3s`: the `e` belongs to the number).
    let split = t
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_alphabetic())
        .last()
        .map_or(t.len(), |(i, _)| i);
    let (num, unit) = t.split_at(split);
    let value: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a period (try `4ms`)"))?;
    let factor = match unit.trim() {
        "" | "s" => 1.0,
        "ms" => 1e-3,
        "us" | "µs" => 1e-6,
        other => {
            return Err(format!(
                "unknown time unit `{other}` in `{text}` (use s, ms or us)"
            ));
        }
    };
    let p = value * factor;
    if p.is_finite() && p > 0.0 {
        Ok(p)
    } else {
        Err(format!("the period must be positive, got `{text}`"))
    }
}

/// [`parse_period`] for a sampling period (`--rate`): at least
/// [`cellc::lower::MIN_CONTROLLER_PERIOD`], as the file's `controller_period`.
pub fn parse_rate(text: &str) -> Result<f64, String> {
    let p = parse_period(text)?;
    if p < cellc::lower::MIN_CONTROLLER_PERIOD {
        return Err(format!(
            "the sampling period must be at least 0.1 ms (10 000 samples per second), got `{text}`"
        ));
    }
    Ok(p)
}

/// Checks that a trajectory of `duration` sampled every `period` has at most
/// [`cellc::lower::MAX_SAMPLES`] samples.
pub fn check_samples(name: &str, duration: f64, period: f64) -> Result<(), CliError> {
    let n = duration / period;
    if n.is_finite() && n <= cellc::lower::MAX_SAMPLES {
        return Ok(());
    }
    Err(CliError::message(format!(
        "{name}: {duration:.6e} s sampled every {period} s is {n:.3e} samples; at most {:e} \
         are written (use a longer controller_period or --rate)",
        cellc::lower::MAX_SAMPLES
    )))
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
    let robot_decl = cell.robot(operation.robot);
    let robot = RobotModel::from_robot(robot_decl).map_err(|e| {
        CliError::diagnostics(
            &cell.sources,
            &[cellc::diagnostic::Diagnostic::error(
                e.to_string(),
                robot_decl.span,
            )],
        )
    })?;
    let reference = trajectory::reference(&cell, op, &robot)
        .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(&cell, op)]))?;

    // The time-optimal trajectory at the controller rate. (Scaling stage: `--duration` and
    // `--scaling` replace `motion` and `duration` here with a traced energy-optimal trajectory;
    // everything below is shared.)
    if args.duration.is_none() {
        check_samples(&operation.qualified_name(), reference.t0, period)?;
    }
    let (motion, duration, label) = match &args.duration {
        None => (
            export::sample(&reference, period),
            reference.t0,
            "time-optimal, T0".to_string(),
        ),
        Some(d) => super::energy::scaled_motion(
            &cell,
            op,
            &robot,
            &reference,
            d,
            args.scaling,
            &args.grid,
            period,
        )?,
    };

    let table = export::evaluate(&robot, motion, cell.settings.regeneration);
    if let Some(path) = &args.output {
        cellc::report::write_atomic(path, export::to_csv(&table).as_bytes())
            .map_err(|e| CliError::message(format!("cannot write `{}`: {e}", path.display())))?;
    }
    if args.duration.is_none() {
        out::println(&format!(
            "{}: T0 = {duration:.4} s (time-optimal), {} samples every {:.3} ms",
            operation.qualified_name(),
            table.motion.t.len(),
            period * 1e3
        ))?;
    } else {
        out::println(&format!(
            "{}: {label}, {} samples every {:.3} ms",
            operation.qualified_name(),
            table.motion.t.len(),
            period * 1e3
        ))?;
    }
    out::print(&export::summary(&robot, &table))?;
    if let Some(path) = &args.plot {
        super::energy::write_power_plot(path, &operation.qualified_name(), &table)?;
    }
    Ok(())
}
