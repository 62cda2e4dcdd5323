//! `cellc solve FILE [--cycle 95s|110%min] [--scaling dynamic|linear|none] [--out DIR] [--json]`:
//! the minimum cycle time, then the least-energy schedule at the bound, checked.
//!
//! Prints a table per operation, totals per robot and for the cell, and the savings against no
//! scaling; `--json` prints `results.json` instead. `--out DIR` writes `results.json`, the LP
//! file `model.lp`, `gantt.svg` and one trajectory CSV per motion operation.

use std::path::PathBuf;

use super::diagnose::Diagnose;
use super::out;
use super::outdir::OutDir;
use super::{CliError, CmdResult};
use cellc::milp::{HighsOption, SolveError, SolveOptions};
use cellc::model::{Cell, CycleBound, OperationKind, Scaling};
use cellc::report::{gantt, json, table};
use cellc::schedule::{self, Inputs, MotionCurves, Schedule, ScheduleError, ScheduleOptions};
use cellc::span::Span;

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
    /// This many, 1..=[`cellc::lower::MAX_THREADS`].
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
        Ok(n) if (1..=cellc::lower::MAX_THREADS).contains(&n) => Ok(Threads::Count(n)),
        _ => Err(format!(
            "expected `auto` or a whole number from 1 to {}, got `{text}`",
            cellc::lower::MAX_THREADS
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

/// The time the solver may still use over a run, from the first solve: `time_limit` is a
/// whole-run budget, not one per solve.
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    limit: Option<f64>,
    start: std::time::Instant,
}

impl Budget {
    /// Starts the clock for the limit of `opts`.
    pub fn start(opts: &ScheduleOptions) -> Budget {
        Budget {
            limit: opts.solver.time_limit,
            start: std::time::Instant::now(),
        }
    }

    /// `e` naming the whole run's limit (not what was left of it for one solve).
    pub fn whole(&self, e: ScheduleError) -> ScheduleError {
        match e {
            ScheduleError::NoSolution { limit, .. } => ScheduleError::NoSolution {
                limit,
                time_limit: self.limit,
            },
            e => e,
        }
    }

    /// `opts` with the time that is left as its time limit.
    pub fn left(&self, opts: &ScheduleOptions) -> ScheduleOptions {
        let mut o = opts.clone();
        o.solver.time_limit = self
            .limit
            .map(|l| (l - self.start.elapsed().as_secs_f64()).max(0.0));
        o
    }
}

impl SolverArgs {
    /// The scheduler's options: the cell's `solver` settings, overridden by the command line,
    /// with the tuning variables of the environment ([`tuning`]); every HiGHS option checked.
    pub fn options(&self, cell: &Cell) -> Result<ScheduleOptions, CliError> {
        let s = cell.settings.solver;
        let mut opts = ScheduleOptions::from(SolveOptions {
            time_limit: self.time_limit.or(s.time_limit),
            gap: self.gap.unwrap_or(s.gap),
            threads: Threads::resolve(self.threads, s.threads),
            seed: self.seed.unwrap_or(s.seed),
            max_nodes: self.node_limit,
            interrupt: Some(super::signal::interrupt()),
            ..SolveOptions::default()
        });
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
    opts.solver.on_log = Some(cellc::milp::LogSink(std::sync::Arc::new(|line: &str| {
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

/// Parses a cycle bound: `95s`, `95 s`, `1500ms`, `2min`, `110%min`, `110% min`, `110%`.
pub fn parse_cycle(text: &str) -> Result<CycleBound, CliError> {
    let t: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    let bad = || {
        CliError::Usage(format!(
            "invalid cycle bound `{text}`: write seconds (`95s`, `1500ms`, `2min`) or a \
             percentage of the minimum (`110%min`)"
        ))
    };
    let span = Span::default();
    if let Some(pos) = t.find('%') {
        let (num, rest) = t.split_at(pos);
        let rest = &rest[1..];
        let rest = rest.strip_prefix("of").unwrap_or(rest);
        if !(rest.is_empty() || rest == "min" || rest == "minimum") {
            return Err(bad());
        }
        let v: f64 = num.parse().map_err(|_| bad())?;
        if v.is_nan() || v <= 0.0 || !v.is_finite() {
            return Err(bad());
        }
        return Ok(CycleBound::RelativeToMinimum {
            ratio: v / 100.0,
            span,
        });
    }
    let (num, scale) = if let Some(n) = t.strip_suffix("ms") {
        (n, 1e-3)
    } else if let Some(n) = t.strip_suffix("min") {
        (n, 60.0)
    } else if let Some(n) = t.strip_suffix('s') {
        (n, 1.0)
    } else {
        (t.as_str(), 1.0)
    };
    let v: f64 = num.parse().map_err(|_| bad())?;
    if v.is_nan() || v <= 0.0 || !v.is_finite() {
        return Err(bad());
    }
    if v * scale > cellc::model::MAX_CYCLE {
        return Err(CliError::Usage(format!(
            "cycle bound `{text}` is too long: it must be {} ({})",
            cellc::model::MAX_CYCLE_TEXT,
            cellc::model::MAX_CYCLE_WHY
        )));
    }
    Ok(CycleBound::Absolute {
        seconds: v * scale,
        span,
    })
}

/// The energy curves of the cell's motion operations from the DP (`scaling::cell_energy`, in
/// parallel, progress on stderr), the scheduler's [`MotionCurves`]; cells whose operations
/// all have given energy functions or are `hold` steps need no DP.
pub fn motion_curves(cell: &Cell) -> Result<Vec<Option<MotionCurves>>, CliError> {
    if !cell
        .operations
        .iter()
        .any(|o| matches!(o.kind, OperationKind::Move(_)))
    {
        return Ok(vec![None; cell.operations.len()]);
    }
    super::progress::cell_energy(cell, cell.settings.dp, true)
}

/// Writes one trajectory CSV per motion operation, traced at its scheduled duration with the
/// schedule's scaling (`linear` at T0 for `none`, the time-optimal motion).
pub fn write_trajectories(
    dir: &mut OutDir,
    cell: &Cell,
    s: &Schedule,
    scaling: Scaling,
) -> Result<usize, CliError> {
    use cellc::scaling::{OperationScaling, trace};
    let mut written = 0;
    for r in &s.ops {
        let Some(op) = cell.operations.get(r.op.0) else {
            continue;
        };
        if !matches!(op.kind, OperationKind::Move(_)) {
            continue;
        }
        let sc = OperationScaling::new(cell, r.op, cell.settings.dp)
            .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, r.op)]))?;
        let (t0, max) = (sc.t0(), sc.max_duration());
        let (strategy, d) = match scaling {
            Scaling::Dynamic => (trace::Strategy::Dynamic, r.duration.clamp(t0, max)),
            Scaling::Linear => (trace::Strategy::Linear, r.duration.clamp(t0, max)),
            Scaling::None => (trace::Strategy::Linear, t0),
        };
        super::trajectory::check_samples(&op.qualified_name(), d, cell.settings.controller_period)?;
        let traced = trace::trace(&sc, d, strategy, cell.settings.controller_period)
            .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, r.op)]))?;
        dir.write(
            &cellc::milp::bounded_name(format!("trajectory-{}.csv", op.qualified_name())),
            cellc::trajectory::export::to_csv(&traced.table).as_bytes(),
        )?;
        written += 1;
    }
    Ok(written)
}

/// Inputs for `scaling`, errors rendered against the cell.
pub fn inputs(
    cell: &Cell,
    curves: &[Option<MotionCurves>],
    scaling: Scaling,
) -> Result<Inputs, CliError> {
    Inputs::from_cell(cell, curves, scaling).map_err(|e| sched_err(cell, &e))
}

/// A scheduling error as rendered diagnostics.
pub fn sched_err(cell: &Cell, e: &ScheduleError) -> CliError {
    CliError::diagnostics(&cell.sources, &[e.to_diagnostic(cell)])
}

/// Everything `solve` computes.
pub struct Solved {
    /// The cell.
    pub cell: Cell,
    /// Scaling used.
    pub scaling: Scaling,
    /// The schedule.
    pub schedule: Schedule,
    /// Without scaling at the same bound (when scaling is not `none` and it solved).
    pub baseline: Option<Schedule>,
}

/// Loads, solves and solves the baseline, the solves within one time budget. Interrupted
/// (SIGINT, SIGTERM) during a solve, it keeps the best schedule found; the baseline is then
/// skipped.
pub fn solve_file(args: &Args) -> Result<Solved, CliError> {
    let cell = super::load_cell(&args.file)?;
    let scaling = args.scaling.map_or(cell.settings.scaling, Scaling::from);
    let bound = match &args.cycle {
        Some(t) => Some(parse_cycle(t)?),
        None => cell.settings.cycle,
    };
    let opts = args.solver.options(&cell)?;
    let curves = motion_curves(&cell)?;
    let inp = inputs(&cell, &curves, scaling)?;
    let budget = Budget::start(&opts);
    let mc = schedule::min_cycle(&cell, &inp, &budget.left(&opts))
        .map_err(|e| solve_err(&cell, &budget.whole(e)))?;
    let seconds = schedule::compile::bound_seconds(bound, mc.seconds);
    if let Some(text) = args
        .cycle
        .as_deref()
        .filter(|_| seconds > cellc::model::MAX_CYCLE)
    {
        return Err(CliError::Usage(format!(
            "cycle bound `{text}` is {seconds:.3e} s, too long: it must be {}",
            cellc::model::MAX_CYCLE_TEXT
        )));
    }
    let energy = || schedule::solve_at(&cell, &inp, seconds, &mc, &budget.left(&opts));
    let (sched, baseline) = if scaling == Scaling::None {
        (energy(), None)
    } else {
        let inp0 = inputs(&cell, &curves, Scaling::None)?;
        let base = || schedule::solve_at(&cell, &inp0, seconds, &mc, &budget.left(&opts)).ok();
        if opts.solver.threads == Some(1) {
            let sched = energy();
            let skip = sched.is_err() || super::signal::received().is_some();
            (sched, if skip { None } else { base() })
        } else {
            pool(&opts)?.join(energy, base)
        }
    };
    let sched = sched.map_err(|e| solve_err(&cell, &budget.whole(e)))?;
    // Interrupted, the baseline is left out (it stopped too, at whatever it had).
    let baseline = baseline.filter(|_| super::signal::received().is_none());
    Ok(Solved {
        cell,
        scaling,
        schedule: sched,
        baseline,
    })
}

/// A pool of the worker threads of `opts` ([`SolveOptions::threads`]; `None`: one per core)
/// for solves side by side; each HiGHS solve in it runs on one thread, so the results do not
/// depend on the count.
pub fn pool(opts: &ScheduleOptions) -> Result<rayon::ThreadPool, CliError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(opts.solver.threads.unwrap_or(0))
        .build()
        .map_err(|e| CliError::message(format!("cannot start worker threads: {e}")))
}

/// A scheduling error, or [`CliError::Interrupted`] when a signal stopped the solve before it
/// found a schedule.
pub fn solve_err(cell: &Cell, e: &ScheduleError) -> CliError {
    match super::signal::received() {
        Some(sig) => CliError::Interrupted(sig, false),
        None => sched_err(cell, e),
    }
}

/// The files of `--out DIR`: results.json, model.lp, gantt.svg, the trajectories.
fn write_out(dir: &mut OutDir, s: &Solved, json_text: &str) -> CmdResult {
    let (cell, sched) = (&s.cell, &s.schedule);
    dir.write("results.json", json_text.as_bytes())?;
    dir.write("model.lp", sched.compiled.problem.to_lp().as_bytes())?;
    let start: Vec<f64> = sched.ops.iter().map(|o| o.start).collect();
    let dur: Vec<f64> = sched.ops.iter().map(|o| o.duration).collect();
    let title = format!(
        "{}: scaling {}, cycle {:.3} s (bound {:.3} s), {:.1} J",
        cell.name,
        s.scaling.name(),
        sched.cycle,
        sched.bound,
        sched.check.energy.total
    );
    let svg = gantt::gantt_svg(cell, &start, &dur, sched.cycle, sched.bound, &title);
    dir.write("gantt.svg", svg.as_bytes())?;
    write_trajectories(dir, cell, sched, s.scaling)?;
    Ok(())
}

/// Runs the command: `--out` checked first; the files written (whole) before the table is
/// printed, so that a closed stdout loses none of them.
pub fn run(args: &Args) -> CmdResult {
    if super::import::is_dataset(&args.file) {
        return super::import::solve_dataset(args);
    }
    super::import::reject_dataset_flags(args)?;
    let mut dir = args.out.as_deref().map(OutDir::prepare).transpose()?;
    let solving = super::signal::Solving::start();
    let s = solve_file(args)?;
    let (cell, sched) = (&s.cell, &s.schedule);
    let doc = json::results(cell, sched, s.scaling, s.baseline.as_ref());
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
            s.scaling,
            s.baseline.as_ref(),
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
