//! `cellc solve FILE [--cycle 95s|110%min] [--scaling dynamic|linear|none] [--out DIR] [--json]`:
//! the minimum cycle time, then the least-energy schedule at the bound, checked.
//!
//! Prints a table per operation, totals per robot and for the cell, and the savings against no
//! scaling; `--json` prints `results.json` instead. `--out DIR` writes `results.json`, the LP
//! file `model.lp`, `gantt.svg` and one trajectory CSV per motion operation.

use std::path::PathBuf;

use super::out;
use super::outdir::OutDir;
use super::{CliError, CmdResult};
use cellc::model::{Cell, CycleBound, Scaling};
use cellc::report::{gantt, json, table};
use cellc::{HighsOption, SolveError};
use cellc::{PipelineError, SolveRequest};
use cellc::{Schedule, ScheduleOptions};

/// Scaling strategy on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScalingArg {
    /// Energy-optimal dynamic time scaling.
    Dynamic,
    /// Uniform stretching of the time-optimal motion.
    Linear,
    /// Every duration at its time-optimal T0.
    None,
}

impl From<ScalingArg> for Scaling {
    fn from(s: ScalingArg) -> Scaling {
        match s {
            ScalingArg::Dynamic => Scaling::Dynamic,
            ScalingArg::Linear => Scaling::Linear,
            ScalingArg::None => Scaling::None,
        }
    }
}

/// Solver limits on the command line (override the cell's `solver` settings; the same
/// ranges, checked by clap: exit 2).
#[derive(Debug, Clone, clap::Args)]
pub struct SolverArgs {
    /// Solver time limit in seconds (> 0), for the whole run: the minimum-cycle, energy and
    /// baseline solves share it. A run stopped by it with a schedule exits 0 with status
    /// `time_limit` and its gap; a wall-clock limit makes the result depend on the machine.
    #[arg(long, value_name = "SECONDS", value_parser = parse_time_limit, allow_negative_numbers = true)]
    pub time_limit: Option<f64>,
    /// Relative MIP gap at which to stop (0.0001 = 0.01 %), ≥ 0.
    #[arg(long, value_parser = parse_gap, allow_negative_numbers = true)]
    pub gap: Option<f64>,
    /// Worker threads for independent solves side by side (a sweep's bounds, the baseline),
    /// 1..1024, or `auto` (one per core); the result is the same at any count (each HiGHS
    /// solve runs on one thread).
    #[arg(long, value_name = "N|auto", value_parser = parse_threads)]
    pub threads: Option<Threads>,
    /// Solver random seed, 0..4294967295.
    #[arg(long)]
    pub seed: Option<u32>,
    /// Branch-and-bound nodes per MILP solve, 1..2147483647: a work limit that, unlike
    /// --time-limit, gives the same result on any machine. A run stopped by it with a schedule
    /// exits 0 with status `node_limit` and its gap.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=i32::MAX as u64))]
    pub node_limit: Option<u64>,
}

/// `--threads`: a count, or one per core.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Threads {
    /// One per core (`auto`).
    Auto,
    /// This many, 1..=[`cellc::MAX_THREADS`].
    Count(usize),
}

impl Threads {
    /// The solver's thread setting: `None` is one per core; `unset` when `--threads` is not
    /// given.
    pub fn resolve(given: Option<Threads>, unset: Option<usize>) -> Option<usize> {
        match given {
            None => unset,
            Some(Threads::Auto) => None,
            Some(Threads::Count(n)) => Some(n),
        }
    }
}

/// `--threads`: `auto` or 1..1024 (as the file's `solver { threads }`).
pub fn parse_threads(text: &str) -> Result<Threads, String> {
    let t = text.trim();
    if t == "auto" {
        return Ok(Threads::Auto);
    }
    match t.parse::<usize>() {
        Ok(n) if (1..=cellc::MAX_THREADS).contains(&n) => Ok(Threads::Count(n)),
        _ => Err(format!(
            "expected `auto` or a whole number from 1 to {}, got `{text}`",
            cellc::MAX_THREADS
        )),
    }
}

/// `--time-limit`: seconds, finite and > 0 (as the file's `solver { time_limit }`).
pub fn parse_time_limit(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("`{text}` is not a number of seconds > 0")),
    }
}

/// `--gap`: a relative gap, finite and ≥ 0 (as the file's `solver { gap }`).
pub fn parse_gap(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!(
            "`{text}` is not a relative gap ≥ 0 (0.0001 = 0.01 %)"
        )),
    }
}

impl SolverArgs {
    /// The scheduler's options: the cell's `solver` settings, overridden by the command line,
    /// with the tuning variables of the environment ([`tuning`]); every HiGHS option checked.
    pub fn options(&self, cell: &Cell) -> Result<ScheduleOptions, CliError> {
        let mut opts = ScheduleOptions::from_cell(cell);
        let o = &mut opts.solver;
        o.time_limit = self.time_limit.or(o.time_limit);
        o.gap = self.gap.unwrap_or(o.gap);
        o.threads = Threads::resolve(self.threads, o.threads);
        o.seed = self.seed.unwrap_or(o.seed);
        o.max_nodes = self.node_limit;
        o.interrupt = Some(super::signal::interrupt());
        tuning(&mut opts, |k| std::env::var_os(k))?;
        opts.solver.check().map_err(|e| {
            let SolveError::Option { name, .. } = &e;
            if opts.solver.highs.iter().any(|o| &o.name == name) {
                CliError::Usage(format!("{e} (in CELLC_HIGHS_OPTS)"))
            } else {
                CliError::Usage(e.to_string())
            }
        })?;
        Ok(opts)
    }
}

/// Applies the tuning variables of the environment (`var` reads one) to `opts`; the library
/// reads none itself. `CELLC_HIGHS_LOG` (set: HiGHS's log and one line per sub-solve),
/// `CELLC_HIGHS_OPTS="name=value;..."` (further HiGHS options), `CELLC_NO_PAIRS` (set: no pair
/// bounds), `CELLC_LNS="passes[,nodes[,total_nodes]]"` (the LNS limits; `0`: off). A malformed
/// value is a usage error.
pub fn tuning(
    opts: &mut ScheduleOptions,
    var: impl Fn(&str) -> Option<std::ffi::OsString>,
) -> Result<(), CliError> {
    let text = |k: &str| -> Result<Option<String>, CliError> {
        var(k)
            .map(|v| {
                v.into_string()
                    .map_err(|_| CliError::Usage(format!("{k} is not valid UTF-8")))
            })
            .transpose()
    };
    opts.solver.log = var("CELLC_HIGHS_LOG").is_some();
    opts.solver.on_log = Some(cellc::LogSink(std::sync::Arc::new(|line: &str| {
        super::out::eprintln(line);
    })));
    opts.pair_bounds = var("CELLC_NO_PAIRS").is_none();
    if let Some(list) = text("CELLC_HIGHS_OPTS")? {
        for item in list.split(';').map(str::trim).filter(|i| !i.is_empty()) {
            let Some((name, value)) = item.split_once('=').filter(|(n, _)| !n.trim().is_empty())
            else {
                return Err(CliError::Usage(format!(
                    "CELLC_HIGHS_OPTS: `{item}` is not `name=value`"
                )));
            };
            opts.solver.highs.push(HighsOption {
                name: name.trim().to_string(),
                value: value.trim().to_string(),
            });
        }
    }
    if let Some(lns) = text("CELLC_LNS")? {
        let bad = || {
            CliError::Usage(format!(
                "CELLC_LNS: `{lns}` is not `passes[,nodes[,total_nodes]]` (whole numbers)"
            ))
        };
        let parts: Vec<u64> = lns
            .split(',')
            .map(|x| x.trim().parse::<u64>().map_err(|_| bad()))
            .collect::<Result<_, _>>()?;
        let [passes, rest @ ..] = parts.as_slice() else {
            return Err(bad());
        };
        opts.lns.passes = usize::try_from(*passes).map_err(|_| bad())?;
        match rest {
            [] => {}
            [nodes] => opts.lns.nodes = *nodes,
            [nodes, total] => (opts.lns.nodes, opts.lns.total_nodes) = (*nodes, *total),
            _ => return Err(bad()),
        }
    }
    Ok(())
}

/// Arguments of `cellc solve`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file, or a dataset of the public benchmark (`.xml`, format dataset.xsd).
    pub file: PathBuf,
    /// Cycle bound: `95s`, `1500ms`, `2min`, or relative to the minimum: `110%min` (or `110%`).
    #[arg(long, value_name = "BOUND")]
    pub cycle: Option<String>,
    /// Time-scaling strategy (default: the cell's `scaling` setting).
    #[arg(long, value_enum)]
    pub scaling: Option<ScalingArg>,
    /// Directory for results.json, model.lp, gantt.svg and trajectory CSVs.
    #[arg(long, short = 'o', value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print results.json to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Solver limits.
    #[command(flatten)]
    pub solver: SolverArgs,
    /// A dataset (`.xml`): solve only instance N (from 0).
    #[arg(long, value_name = "N", conflicts_with = "all")]
    pub instance: Option<usize>,
    /// A dataset (`.xml`): solve every instance (the default).
    #[arg(long)]
    pub all: bool,
    /// A dataset (`.xml`): PWL tolerance of the movements' energy functions, % (default 0.1).
    #[arg(long, value_name = "PERCENT")]
    pub pwl: Option<f64>,
    /// A dataset (`.xml`): instead of `--pwl`, N equal segments per movement (as the published
    /// tool's `--number-of-segments`), 1..1000.
    #[arg(long, value_name = "N", conflicts_with = "pwl", value_parser = parse_segments)]
    pub segments: Option<usize>,
    /// A dataset (`.xml`): with `--json`, also the time to the first schedule and each trace
    /// point's time (they depend on the machine: the JSON is then no longer the same bytes
    /// run after run).
    #[arg(long)]
    pub timings: bool,
}

/// The most `--segments` per movement: 1000 solve `tests/fixtures/datasets/order.xml` in
/// 0.2 s; 2³¹ made the model allocate 343 GB and abort.
pub const MAX_SEGMENTS: usize = 1000;

/// `--segments`: a whole number 1..[`MAX_SEGMENTS`].
fn parse_segments(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_SEGMENTS).contains(&n) => Ok(n),
        _ => Err(format!(
            "`{text}` is not a number of segments 1..{MAX_SEGMENTS}"
        )),
    }
}

/// Parses a cycle bound ([`CycleBound::parse`]); a bad one is a usage error.
pub fn parse_cycle(text: &str) -> Result<CycleBound, CliError> {
    CycleBound::parse(text).map_err(CliError::Usage)
}

/// Writes one trajectory CSV per motion operation ([`cellc::scheduled_motions`]).
pub fn write_trajectories(
    dir: &mut OutDir,
    cell: &Cell,
    s: &Schedule,
    scaling: Scaling,
) -> Result<usize, CliError> {
    let motions = cellc::scheduled_motions(cell, s, scaling).map_err(|e| solve_err(cell, &e))?;
    for (op, table) in &motions {
        let name = cell.op(*op).qualified_name();
        dir.write(
            &cellc::bounded_name(format!("trajectory-{name}.csv")),
            cellc::trajectory_csv(table).as_bytes(),
        )?;
    }
    Ok(motions.len())
}

/// A pipeline error as rendered diagnostics, or [`CliError::Interrupted`] when a signal
/// stopped the solve before it found a schedule.
pub fn solve_err(cell: &Cell, e: &PipelineError) -> CliError {
    match (super::signal::received(), e) {
        (Some(sig), PipelineError::Schedule(_)) => CliError::Interrupted(sig, false),
        (_, PipelineError::CycleTooLong { .. }) => CliError::Usage(e.to_string()),
        _ => CliError::diagnostics(&cell.sources, &e.diagnostics(cell)),
    }
}

/// Everything `solve` computes: the cell and the pipeline's result.
pub struct Solved {
    /// The cell.
    pub cell: Cell,
    /// The schedule, the baseline and the scaling.
    pub solved: cellc::Solved,
}

/// Loads and solves the file ([`cellc::solve_cell`]), with a bar counting the energy
/// functions on a terminal. Interrupted (SIGINT, SIGTERM) during a solve, it keeps the best
/// schedule found; the baseline is then skipped.
pub fn solve_file(args: &Args) -> Result<Solved, CliError> {
    let cell = super::load_cell(&args.file)?;
    let req = SolveRequest {
        scaling: args.scaling.map(Scaling::from),
        cycle: args.cycle.as_deref().map(parse_cycle).transpose()?,
        options: args.solver.options(&cell)?,
    };
    let solved =
        super::progress::with_motion_bar(&cell, true, |tick| cellc::solve_cell(&cell, &req, tick))
            .map_err(|e| match (&e, args.cycle.as_deref()) {
                (PipelineError::CycleTooLong { seconds }, Some(text)) => CliError::Usage(format!(
                    "cycle bound `{text}` is {seconds:.3e} s, too long: it must be {}",
                    cellc::model::MAX_CYCLE_TEXT
                )),
                _ => solve_err(&cell, &e),
            })?;
    Ok(Solved { cell, solved })
}

/// The files of `--out DIR`: results.json, model.lp, gantt.svg, the trajectories.
fn write_out(dir: &mut OutDir, s: &Solved, json_text: &str) -> CmdResult {
    let (cell, sched) = (&s.cell, &s.solved.schedule);
    dir.write("results.json", json_text.as_bytes())?;
    dir.write("model.lp", sched.compiled.problem.to_lp().as_bytes())?;
    let start: Vec<f64> = sched.ops.iter().map(|o| o.start).collect();
    let dur: Vec<f64> = sched.ops.iter().map(|o| o.duration).collect();
    let title = format!(
        "{}: scaling {}, cycle {:.3} s (bound {:.3} s), {:.1} J",
        cell.name,
        s.solved.scaling.name(),
        sched.cycle,
        sched.bound,
        sched.check.energy.total
    );
    let svg = gantt::gantt_svg(cell, &start, &dur, sched.cycle, sched.bound, &title);
    dir.write("gantt.svg", svg.as_bytes())?;
    write_trajectories(dir, cell, sched, s.solved.scaling)?;
    Ok(())
}

/// Runs the command: `--out` checked first; the files written (whole) before the table is
/// printed, so that a closed stdout loses none of them.
pub fn run(args: &Args) -> CmdResult {
    reject_dataset_flags(args)?;
    let mut dir = args.out.as_deref().map(OutDir::prepare).transpose()?;
    let solving = super::signal::Solving::start();
    let s = solve_file(args)?;
    let (cell, sched) = (&s.cell, &s.solved.schedule);
    let doc = s.solved.results(cell);
    let text = json::to_text(&doc);
    let signal = super::signal::received();
    if let Some(mut d) = dir.take() {
        write_out(&mut d, &s, &text)?;
        let status = if signal.is_some() {
            "interrupted"
        } else {
            "complete"
        };
        d.commit("solve", &args.file, status)?;
    }
    // Still solving for the signals: one that comes while the results are printed ends
    // cellc after them, never halfway through a document.
    if args.json {
        out::print(&text)?;
    } else {
        out::print(&table::schedule_table(
            cell,
            sched,
            s.solved.scaling,
            s.solved.baseline.as_ref(),
        ))?;
        if let Some(path) = &args.out {
            out::println(&format!(
                "wrote {}",
                out::terminal_safe(&path.display().to_string())
            ))?;
        }
    }
    drop(solving);
    if let Some(sig) = signal.or_else(super::signal::received) {
        return Err(CliError::Interrupted(sig, true));
    }
    if !sched.check.ok() {
        return Err(CliError::message(
            "the checker found violated constraints (see above)",
        ));
    }
    Ok(())
}

/// `--instance`, `--all`, `--pwl` and `--segments` on a `.cell` file: a usage error.
pub fn reject_dataset_flags(args: &Args) -> CmdResult {
    if args.instance.is_some() || args.all || args.pwl.is_some() || args.segments.is_some() {
        return Err(CliError::Usage(
            "--instance, --all, --pwl and --segments apply to a dataset (.xml) only".to_string(),
        ));
    }
    Ok(())
}
