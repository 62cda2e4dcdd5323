//! `cellc dynamics FILE --robot NAME --input motion.csv [--output out.csv]`: joint torques and
//! motor power of a sampled motion, and its energy under each regeneration model.
//!
//! In: a cell file (for the robot model), a CSV of rows `t, q1..qn, qd1..qdn, qdd1..qddn` in SI
//! units (one header line, blank lines and `#` comments allowed; read by `numcsv`). Out: rows
//! `t, tau1..taun, p1..pn, p_total` (p_total under the cell's regeneration setting) to
//! `--output` or stdout, and the energy by trapezoidal quadrature under `full`, `bus` and `none`
//! (to stdout, or stderr when the rows go to stdout).

use std::fmt::Write as _;
use std::path::PathBuf;

use super::out;
use super::{CliError, CmdResult};
use cellc::Diagnostic;
use cellc::RobotModel;
use cellc::evaluate_csv;
use cellc::model::Regeneration;

/// Arguments of `cellc dynamics`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file that declares the robot.
    pub file: PathBuf,
    /// The robot whose model to use (may be omitted when the cell has one robot).
    #[arg(long)]
    pub robot: Option<String>,
    /// Motion samples: CSV rows `t, q1..qn, qd1..qdn, qdd1..qddn` (s, rad, rad/s, rad/s²;
    /// m for prismatic joints); one header line allowed.
    #[arg(long)]
    pub input: PathBuf,
    /// Where to write rows `t, tau1..taun, p1..pn, p_total` (default: stdout, and the energy
    /// summary then goes to stderr).
    #[arg(long)]
    pub output: Option<PathBuf>,
}

fn regen_name(r: Regeneration) -> &'static str {
    match r {
        Regeneration::Full => "full",
        Regeneration::Bus => "bus",
        Regeneration::None => "none",
    }
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    if let Some(p) = &args.output {
        super::outdir::check_file(p)?;
    }
    let cell = super::load_cell(&args.file)?;
    let names: Vec<&str> = cell.robots.iter().map(|r| r.name.as_str()).collect();
    let robot = match &args.robot {
        Some(name) => cell
            .robots
            .iter()
            .find(|r| &r.name == name)
            .ok_or_else(|| {
                CliError::message(format!(
                    "the cell has no robot `{name}` (robots: {})",
                    names.join(", ")
                ))
            })?,
        None => match cell.robots.as_slice() {
            [only] => only,
            _ => {
                return Err(CliError::message(format!(
                    "the cell has {} robots; choose one with --robot (robots: {})",
                    names.len(),
                    names.join(", ")
                )));
            }
        },
    };
    let model = RobotModel::from_robot(robot).map_err(|e| {
        CliError::diagnostics(
            &cell.sources,
            &[Diagnostic::error(e.to_string(), robot.span).with_label("this robot")],
        )
    })?;
    let text = cellc::read_input_to_string(&args.input)
        .map_err(|e| CliError::message(format!("cannot read `{}`: {e}", args.input.display())))?;
    let regen = cell.settings.regeneration;
    let eval = evaluate_csv(&model, &text, regen)
        .map_err(|e| CliError::message(format!("{}: {e}", args.input.display())))?;
    let mut summary = format!(
        "robot {}: {} samples, t = {} s to {} s\nenergy (trapezoidal rule):\n",
        robot.name, eval.samples, eval.span.0, eval.span.1
    );
    for r in [Regeneration::Full, Regeneration::Bus, Regeneration::None] {
        let mark = if r == regen { "  (cell setting)" } else { "" };
        let _ = writeln!(
            summary,
            "  {:<5} {:>14.3} J{mark}",
            regen_name(r),
            eval.energy.get(r)
        );
    }
    match &args.output {
        Some(path) => {
            cellc::report::write_atomic(path, eval.csv.as_bytes()).map_err(|e| {
                CliError::message(format!("cannot write `{}`: {e}", path.display()))
            })?;
            out::print(&summary)?;
        }
        None => {
            out::print(&eval.csv)?;
            out::eprint(&summary);
        }
    }
    Ok(())
}
