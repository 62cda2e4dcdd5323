//! The command line: one submodule per `cellc` command, each with its clap `Args` and `run`.
//!
//! Exit codes ([`exit`]): 0 success (also a solve stopped by its time or node limit with a
//! schedule, and a closed stdout), 1 invalid input or a failure (diagnostics on stderr), 2 bad
//! command line, 130 and 143 interrupted by SIGINT and SIGTERM (the best schedule found is
//! written first). Every write to the terminal goes through [`out`].

#![deny(clippy::print_stdout, clippy::print_stderr)]

use std::path::Path;
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

use cellc::Diagnostic;
use cellc::SourceMap;
use cellc::model::{Cell, OpId, OperationKind};

pub mod args;
pub mod certify;
pub mod check;
pub mod compile;
pub mod dynamics;
pub mod energy;
pub mod fmt;
pub mod import;
pub mod import_cell;
pub mod orders;
pub mod out;
pub mod outdir;
pub mod profiles;
pub mod progress;
pub mod signal;
pub mod solve;
pub mod study;
pub mod sweep;
pub mod trajectory;

/// cellc: energy-optimal schedules and trajectories for robot cells.
#[derive(Debug, Parser)]
#[command(
    name = "cellc",
    version,
    about,
    long_about = None,
    propagate_version = true,
    after_help = exit::HELP
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate .cell files and print a summary.
    Check(check::Args),
    /// Print a .cell file in canonical layout.
    Fmt(fmt::Args),
    /// Joint torques and motor power of a sampled motion.
    Dynamics(dynamics::Args),
    /// An operation's time-optimal (or energy-optimal) trajectory at controller rate.
    Trajectory(trajectory::Args),
    /// Energy functions E(t_f) of operations: dynamic, linear and no scaling.
    Energy(energy::Args),
    /// Convergence study of the DP grid (paper Fig. 6).
    Study(study::Args),
    /// Power profiles of an operation at several durations (paper Fig. 3).
    Profiles(profiles::Args),
    /// Count a cell's orderings by enumeration, as the paper did (section IV).
    Orders(orders::Args),
    /// Compile a cell to its scheduling MILP (LP format).
    Compile(compile::Args),
    /// Energy-optimal schedule and trajectories of a cell.
    Solve(solve::Args),
    /// Total energy against cycle time for the three scalings (paper Fig. 5).
    Sweep(sweep::Args),
    /// Write the instances of a benchmark dataset (.xml) as cyclic .cell files.
    Import(import_cell::Args),
}

/// Why a command failed: data until `main` prints it (its `Display` is the text for stderr).
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Invalid input: diagnostics about the sources; exit code 1.
    #[error("{}", cellc::render_diagnostics(sources, diagnostics))]
    Diagnostics {
        /// The sources the diagnostics point into.
        sources: SourceMap,
        /// The diagnostics.
        diagnostics: Vec<Diagnostic>,
    },
    /// A failure with no place in the sources (a file that cannot be written, say); exit
    /// code 1.
    #[error("error: {0}\n")]
    Message(String),
    /// A bad command line that clap could not catch; exit code 2.
    #[error("error: {0}\n")]
    Usage(String),
    /// Stdout was closed by its reader (`cellc … | head`): the command ends quietly; exit 0.
    #[error("")]
    ClosedPipe,
    /// Stopped by a signal (SIGINT or SIGTERM) before a result could be written; exit
    /// 128 + the signal's number.
    #[error("interrupted by {}{}\n", signal::name(*.0), if *.1 { "" } else { " before any schedule was found" })]
    Interrupted(i32, bool),
    /// Several failures (one per file of `cellc check`), in order.
    #[error("{}", .0.iter().map(ToString::to_string).collect::<String>())]
    All(Vec<CliError>),
}

impl CliError {
    /// An input error from diagnostics about `sources`.
    pub fn diagnostics(sources: &SourceMap, diags: &[Diagnostic]) -> Self {
        CliError::Diagnostics {
            sources: sources.clone(),
            diagnostics: diags.to_vec(),
        }
    }

    /// An input error with a bare message (a file that cannot be written, say).
    pub fn message(msg: impl Into<String>) -> Self {
        CliError::Message(msg.into())
    }

    /// The exit code ([`exit`]).
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => exit::USAGE,
            CliError::ClosedPipe => exit::SUCCESS,
            CliError::Interrupted(sig, _) => exit::interrupted(*sig),
            CliError::All(all) => all.iter().map(CliError::exit_code).max().unwrap_or(1),
            _ => 1,
        }
    }
}

impl From<cellc::LoadError> for CliError {
    fn from(f: cellc::LoadError) -> Self {
        CliError::Diagnostics {
            diagnostics: f.diagnostics(),
            sources: f.sources,
        }
    }
}

/// The exit codes of `cellc`, as the README and every command's `--help` list them.
pub mod exit {
    /// Success; also a solve stopped by its time or node limit with a schedule (its status
    /// and gap are in the table and JSON), and a closed stdout.
    pub const SUCCESS: u8 = 0;
    /// Invalid input (diagnostics with `file:line:col`) or a failure (a file that cannot be
    /// written, no schedule within the limits).
    pub const FAILURE: u8 = 1;
    /// A bad command line: an unknown flag, or a value out of its range.
    pub const USAGE: u8 = 2;

    /// 128 + the signal's number: 130 for SIGINT (Ctrl-C), 143 for SIGTERM.
    pub fn interrupted(signal: i32) -> u8 {
        u8::try_from(128 + signal).unwrap_or(255)
    }

    /// The text every command's `--help` ends with.
    pub const HELP: &str = "Exit codes: 0 success (also a solve stopped by --time-limit or --node-limit with a \
        schedule: see its status and gap), 1 invalid input or failure, 2 bad command line, \
        130/143 interrupted by SIGINT/SIGTERM (the best schedule found so far is written \
        first).";
}

/// The result of a command's `run`.
pub type CmdResult = Result<(), CliError>;

/// Parses and lowers a cell file, rendering any diagnostics into a [`CliError`].
/// Warnings are printed to stderr and do not fail.
pub fn load_cell(path: &Path) -> Result<Cell, CliError> {
    let (cell, warnings) = cellc::load_file(path)?;
    let mut diags: Vec<Diagnostic> = warnings.iter().map(|w| w.to_diagnostic()).collect();
    diags.extend(rounding_warnings(&cell));
    if !diags.is_empty() {
        out::eprint(&cellc::render_diagnostics(&cell.sources, &diags));
    }
    Ok(cell)
}

/// A warning per sampled motion whose accelerations its rounding dominates
/// ([`cellc::rounding`]). A file that cannot be read is left to the
/// error of the stage that reads it.
fn rounding_warnings(cell: &Cell) -> Vec<Diagnostic> {
    use cellc::model::Path as Motion;
    let mut out = Vec::new();
    for op in &cell.operations {
        let OperationKind::Move(Motion::Samples { written, path, .. }) = &op.kind else {
            continue;
        };
        let Some(dof) = cell.robots.get(op.robot.0).and_then(|r| r.dof) else {
            continue;
        };
        let Ok(text) = cellc::read_input_to_string(path) else {
            continue;
        };
        if let Some(r) = cellc::rounding(&text, dof) {
            out.push(
                Diagnostic::warning(
                    format!(
                        "the samples of `{}` are rounded to {} (joint {}): one rounding step is \
                         {:.0} % of the largest change of speed between samples",
                        op.qualified_name(),
                        r.step,
                        r.joint + 1,
                        100.0 * r.share
                    ),
                    op.span,
                )
                .with_label("these samples")
                .with_note(format!("{written}: accelerations, torques and energies from the spline through them are dominated by the rounding"))
                .with_hint("export the motion with more decimals"),
            );
        }
    }
    out
}

/// Finds an operation by `robot.op` or by a unique bare name ([`Cell::lookup_op`]).
pub fn find_op(cell: &Cell, name: &str) -> Result<OpId, CliError> {
    cell.lookup_op(name).map_err(CliError::message)
}

/// The clap command, every subcommand's `--help` ending with the exit codes.
pub fn command() -> clap::Command {
    Cli::command().mut_subcommands(|c| c.after_help(exit::HELP))
}

/// Entry point of the binary.
pub fn main() -> ExitCode {
    let cli = match command()
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m))
    {
        Ok(cli) => cli,
        Err(e) => return out::clap_exit(&e),
    };
    signal::install();
    let result = match &cli.command {
        Command::Check(a) => check::run(a),
        Command::Fmt(a) => fmt::run(a),
        Command::Dynamics(a) => dynamics::run(a),
        Command::Trajectory(a) => trajectory::run(a),
        Command::Energy(a) => energy::run(a),
        Command::Study(a) => study::run(a),
        Command::Profiles(a) => profiles::run(a),
        Command::Orders(a) => orders::run(a),
        Command::Compile(a) => compile::run(a),
        Command::Solve(a) if import::is_dataset(&a.file) => import::solve_dataset(a),
        Command::Solve(a) => solve::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Import(a) => import_cell::run(a),
    };
    // A signal held while a document was written ends the command now.
    let result = result.and_then(|()| match signal::received() {
        Some(sig) => Err(CliError::Interrupted(sig, true)),
        None => Ok(()),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            out::eprint(&e.to_string());
            ExitCode::from(e.exit_code())
        }
    }
}
