//! The whole pipeline as library calls: what one `cellc` command computes, for the command line
//! and the Python package alike, so that both give the same numbers bit for bit.
//!
//! - [`solve_cell`]: the energy functions, the minimum cycle, the energy-optimal schedule and
//!   the flat-out baseline at the same bound, within one time budget (`cellc solve`);
//! - [`motion`]: an operation's trajectory, time-optimal or stretched to a duration
//!   (`cellc trajectory`);
//! - [`energy_function`]: an operation's energy functions with the method and the
//!   regeneration model chosen (`cellc energy --op`);
//! - [`sweep`]: energy against the cycle bound for the three scalings (`cellc sweep`);
//! - [`compile_cell`]: the scheduling MILP (`cellc compile`);
//! - [`solve_instance`]: one instance of a benchmark dataset as a row of the benchmark
//!   document (`cellc solve DATASET.xml`).
//!
//! Errors are data ([`PipelineError`]), turned into diagnostics against the cell; progress goes
//! through callbacks, and an [`crate::milp::Interrupt`] in the options stops a solve with its
//! best schedule.

use std::time::Instant;

use crate::diagnostic::Diagnostic;
use crate::dynamics::RobotModel;
use crate::import::Dataset;
use crate::model::{
    Cell, CycleBound, DpGrid, EnergyMethod, OpId, OperationKind, Regeneration, Scaling,
};
use crate::report::benchmark::{self, Row};
use crate::report::json::{self, Results, SweepStatus};
use crate::report::sweep::{Point, SCALINGS};
use crate::scaling::exact::{ExactError, ExactOptions};
use crate::scaling::trace::{self, Strategy, Traced};
use crate::scaling::{self, EnergyCurves, OperationScaling, ScalingError};
use crate::schedule::cyclic::{self, CyclicError, CyclicOptions};
use crate::schedule::{
    self, Compiled, Goal, Inputs, MinCycle, MotionCurves, Schedule, ScheduleError, ScheduleOptions,
};
use crate::trajectory::export::{self, Table};

mod certify;
mod orders;
mod profiles;
mod study;

pub use crate::report::certify::{At, Certified, CertifyRow, ExactPoint, MAX_AT_T0};
pub use crate::report::orders::orders_text;
pub use crate::report::profiles::Profile;
pub use crate::report::study::{Axis, BENCH, FACTORS, StudyRow};
pub use certify::certify;
pub use orders::{Orders, orders, shortest_durations};
pub use profiles::profiles;
pub use study::study;

impl DpGrid {
    /// Checks the grid as the DP needs it (sizes, stretch, refinement): the message says what
    /// is wrong.
    pub fn check(&self) -> Result<(), String> {
        crate::scaling::dp::DpModel::check_grid(self).map_err(|e| e.to_string())
    }
}

/// Why a pipeline call failed.
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    /// An operation's energy functions or trajectory could not be computed.
    #[error("{error}")]
    Energy {
        /// The operation.
        op: OpId,
        /// Why.
        error: ScalingError,
    },
    /// The scheduler failed (or found no schedule within its limits); its diagnostic says why.
    #[error("the cell cannot be scheduled")]
    Schedule(ScheduleError),
    /// The exact optimum at one duration failed.
    #[error("{name}: {error}")]
    Exact {
        /// The operation's qualified name.
        name: String,
        /// Why.
        error: ExactError,
    },
    /// The cycle bound, relative to the minimum, is too long.
    #[error(
        "cycle bound is {seconds:.3e} s, too long: it must be {}",
        crate::model::MAX_CYCLE_TEXT
    )]
    CycleTooLong {
        /// The bound, s.
        seconds: f64,
    },
    /// More samples than are written.
    #[error(
        "{name}: {duration:.6e} s sampled every {period} s is {samples:.3e} samples; at most \
         {max:e} are written (use a longer controller_period or rate)",
        max = crate::lower::MAX_SAMPLES
    )]
    TooManySamples {
        /// The operation's qualified name.
        name: String,
        /// The duration, s.
        duration: f64,
        /// The sampling period, s.
        period: f64,
        /// `duration / period`.
        samples: f64,
    },
    /// The worker threads could not be started.
    #[error("cannot start worker threads: {0}")]
    Threads(String),
    /// A request the library refuses: a duration, factor or bound out of range (the message
    /// says which and why).
    #[error("{0}")]
    Usage(String),
    /// An error already placed in the cell's sources.
    #[error("{}", .0.message)]
    Located(Box<Diagnostic>),
    /// A scheduling error of a cyclic cell (dataset instance).
    #[error("{0}")]
    Cyclic(CyclicError),
}

impl PipelineError {
    /// The error as diagnostics placed in `cell`'s sources (those without a place have no span).
    pub fn diagnostics(&self, cell: &Cell) -> Vec<Diagnostic> {
        match self {
            PipelineError::Energy { op, error } => vec![error.diagnostic(cell, *op)],
            PipelineError::Schedule(e) => vec![e.to_diagnostic(cell)],
            PipelineError::Located(d) => vec![(**d).clone()],
            e => vec![Diagnostic::error_without_span(e.to_string())],
        }
    }
}

/// What [`solve_cell`] solves: the scaling and the cycle bound (the cell's own when `None`) and
/// the solver's options.
#[derive(Debug, Clone, Default)]
pub struct SolveRequest {
    /// The time scaling of the motions (default: the cell's `scaling`).
    pub scaling: Option<Scaling>,
    /// The cycle bound (default: the cell's `cycle`, else the minimum cycle).
    pub cycle: Option<CycleBound>,
    /// The solver's options; `solver.time_limit` is the budget of the whole call.
    pub options: ScheduleOptions,
}

/// Everything [`solve_cell`] computes.
#[derive(Debug, Clone)]
pub struct Solved {
    /// The scaling used.
    pub scaling: Scaling,
    /// The energy-optimal schedule.
    pub schedule: Schedule,
    /// Without scaling at the same bound (when the scaling is not `none`, it solved, and no
    /// interrupt came).
    pub baseline: Option<Schedule>,
}

impl Solved {
    /// The `results.json` document of this solve of `cell`.
    pub fn results(&self, cell: &Cell) -> Results {
        json::results(cell, &self.schedule, self.scaling, self.baseline.as_ref())
    }
}

/// The time the solver may still use over a call, from its start: `time_limit` is a budget
/// for the whole call, not one per solve.
#[derive(Debug, Clone, Copy)]
struct Budget {
    limit: Option<f64>,
    start: Instant,
}

impl Budget {
    fn start(opts: &ScheduleOptions) -> Budget {
        Budget {
            limit: opts.solver.time_limit,
            start: Instant::now(),
        }
    }

    /// `e` naming the whole call's limit (not what was left of it for one solve).
    fn whole(&self, e: ScheduleError) -> PipelineError {
        PipelineError::Schedule(match e {
            ScheduleError::NoSolution { limit, .. } => ScheduleError::NoSolution {
                limit,
                time_limit: self.limit,
            },
            e => e,
        })
    }

    /// `opts` with the time that is left as its time limit.
    fn left(&self, opts: &ScheduleOptions) -> ScheduleOptions {
        let mut o = opts.clone();
        o.solver.time_limit = self
            .limit
            .map(|l| (l - self.start.elapsed().as_secs_f64()).max(0.0));
        o
    }
}

/// The energy functions of every motion of `cell` (in parallel; `progress` is called once per
/// motion done), as the scheduler's inputs; a cell without motions needs none.
pub fn motion_curves(
    cell: &Cell,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Option<MotionCurves>>, PipelineError> {
    let moves = |o: &crate::model::Operation| matches!(o.kind, OperationKind::Move(_));
    if !cell.operations.iter().any(moves) {
        return Ok(vec![None; cell.operations.len()]);
    }
    scaling::cell_energy_with(cell, cell.settings.dp, progress)
        .map_err(|(op, error)| PipelineError::Energy { op, error })
}

/// Solves `cell`: its energy functions, the minimum cycle, the energy-optimal schedule at the
/// bound and, unless the scaling is `none`, the baseline without scaling at the same bound
/// (side by side on the options' threads). An interrupt keeps the best schedule and skips the
/// baseline.
///
/// ```
/// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
/// let (cell, _) = cellc::load_file(&path).expect("lowers");
/// let req = cellc::SolveRequest {
///     options: cellc::ScheduleOptions::from_cell(&cell),
///     ..Default::default()
/// };
/// let solved = cellc::solve_cell(&cell, &req, &|| {}).expect("a schedule");
/// assert!(solved.schedule.check.ok());
/// let r = solved.results(&cell);
/// assert!(r.energy.total_j.0 <= r.baseline.expect("a baseline").total_j.0 + 1e-6);
/// ```
pub fn solve_cell(
    cell: &Cell,
    req: &SolveRequest,
    progress: &(dyn Fn() + Sync),
) -> Result<Solved, PipelineError> {
    let scaling = req.scaling.unwrap_or(cell.settings.scaling);
    let opts = &req.options;
    let curves = motion_curves(cell, progress)?;
    let inputs = |s: Scaling| Inputs::from_cell(cell, &curves, s).map_err(PipelineError::Schedule);
    let inp = inputs(scaling)?;
    let budget = Budget::start(opts);
    let mc = schedule::min_cycle(cell, &inp, &budget.left(opts)).map_err(|e| budget.whole(e))?;
    let bound = req.cycle.or(cell.settings.cycle);
    let seconds = schedule::compile::bound_seconds(bound, mc.seconds);
    if req.cycle.is_some() && seconds > crate::model::MAX_CYCLE {
        return Err(PipelineError::CycleTooLong { seconds });
    }
    let interrupted = || (opts.solver.interrupt.as_ref()).is_some_and(|i| i.is_requested());
    let energy = || schedule::solve_at(cell, &inp, seconds, &mc, &budget.left(opts));
    let (sched, baseline) = if scaling == Scaling::None {
        (energy(), None)
    } else {
        let inp0 = inputs(Scaling::None)?;
        let base = || schedule::solve_at(cell, &inp0, seconds, &mc, &budget.left(opts)).ok();
        if opts.solver.threads == Some(1) {
            let sched = energy();
            let skip = sched.is_err() || interrupted();
            (sched, if skip { None } else { base() })
        } else {
            pool(opts)?.join(energy, base)
        }
    };
    let schedule = sched.map_err(|e| budget.whole(e))?;
    // Interrupted, the baseline is left out (it stopped too, at whatever it had).
    let baseline = baseline.filter(|_| !interrupted());
    Ok(Solved {
        scaling,
        schedule,
        baseline,
    })
}

/// A pool of the worker threads of `opts` (`None`: one per core) for solves side by side; each
/// HiGHS solve in it runs on one thread, so the results do not depend on the count.
fn pool(opts: &ScheduleOptions) -> Result<rayon::ThreadPool, PipelineError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(opts.solver.threads.unwrap_or(0))
        .build()
        .map_err(|e| PipelineError::Threads(e.to_string()))
}

/// The trajectory of every scheduled motion of `s` at its duration, traced with the schedule's
/// scaling (`linear` at T0 for `none`: the time-optimal motion), in the schedule's order.
pub fn scheduled_motions(
    cell: &Cell,
    s: &Schedule,
    scaling: Scaling,
) -> Result<Vec<(OpId, Table)>, PipelineError> {
    let mut out = Vec::new();
    for r in &s.ops {
        let Some(op) = cell.operations.get(r.op.0) else {
            continue;
        };
        if !matches!(op.kind, OperationKind::Move(_)) {
            continue;
        }
        let err = |error| PipelineError::Energy { op: r.op, error };
        let sc = OperationScaling::new(cell, r.op, cell.settings.dp).map_err(err)?;
        let (t0, max) = (sc.t0(), sc.max_duration());
        let (strategy, d) = match scaling {
            Scaling::Dynamic => (Strategy::Dynamic, r.duration.clamp(t0, max)),
            Scaling::Linear => (Strategy::Linear, r.duration.clamp(t0, max)),
            Scaling::None => (Strategy::Linear, t0),
        };
        let period = cell.settings.controller_period;
        check_samples(&op.qualified_name(), d, period)?;
        let traced = trace::trace(&sc, d, strategy, period).map_err(err)?;
        out.push((r.op, traced.table));
    }
    Ok(out)
}

/// An operation's energy functions with the method and the regeneration model chosen (the
/// cell's where `None`), on the cell's grid.
///
/// ```
/// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
/// let (cell, _) = cellc::load_file(&path).expect("lowers");
/// let c = cellc::energy_function(&cell, cellc::OpId(0), None, None).expect("a motion");
/// // At T0 every scaling is the time-optimal motion; beyond it dynamic ≤ linear ≤ none.
/// assert!((c.dynamic[0] - c.none[0]).abs() <= 1e-3 * c.none[0]);
/// let t = 2.0 * c.t0;
/// let at = |v: &[f64]| cellc::interp_at(&c.durations, v, t);
/// assert!(at(&c.dynamic) <= at(&c.linear) && at(&c.linear) <= at(&c.none));
/// ```
pub fn energy_function(
    cell: &Cell,
    op: OpId,
    method: Option<EnergyMethod>,
    regeneration: Option<Regeneration>,
) -> Result<EnergyCurves, PipelineError> {
    let mut c = cell.clone();
    c.settings.energy_method = method.unwrap_or(cell.settings.energy_method);
    c.settings.regeneration = regeneration.unwrap_or(cell.settings.regeneration);
    let err = |error| PipelineError::Energy { op, error };
    let s = OperationScaling::new(&c, op, c.settings.dp).map_err(err)?;
    s.curves().map_err(err)
}

/// How [`motion`] times an operation's path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionScaling {
    /// Energy-optimal dynamic time scaling by the cell's method.
    Dynamic,
    /// Uniform stretching of the time-optimal trajectory.
    Linear,
    /// The exact optimum of the convex formulation at this one duration (Clarabel's SOCP).
    Exact,
}

/// What [`motion`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionRequest {
    /// The duration, s; `None`: the time-optimal trajectory (duration T0).
    pub duration: Option<f64>,
    /// How the path is timed when a duration is given.
    pub scaling: MotionScaling,
    /// The energy method (default: the cell's `energy_method`).
    pub method: Option<EnergyMethod>,
    /// The sampling period, s (default: the cell's `controller_period`).
    pub period: Option<f64>,
    /// The DP grid (default: the cell's `dp`).
    pub grid: Option<DpGrid>,
}

impl Default for MotionRequest {
    fn default() -> Self {
        MotionRequest {
            duration: None,
            scaling: MotionScaling::Dynamic,
            method: None,
            period: None,
            grid: None,
        }
    }
}

/// A sampled trajectory with its energies.
#[derive(Debug, Clone)]
pub struct Motion {
    /// Samples, torques and power (RNEA and eq. 7) under the cell's regeneration model.
    pub table: Table,
    /// The duration, s.
    pub duration: f64,
    /// T0, s.
    pub t0: f64,
    /// What was sampled, for a title: `time-optimal, T0`, `dynamic scaling, 1.2 s`, ...
    pub label: String,
    /// The energy the method predicts, J (`None` for the time-optimal trajectory).
    pub predicted: Option<f64>,
    /// The energy recomputed from the samples, J.
    pub energy: f64,
    /// `(energy − predicted) / predicted` (0 for the time-optimal trajectory).
    pub rel_diff: f64,
    /// The robot's model (its limits judge the samples).
    pub robot: RobotModel,
    /// For [`MotionScaling::Exact`]: the motion's own duration, the certified lower bound and
    /// dE/dt_f, s, J and J/s.
    pub exact: Option<(f64, f64, f64)>,
}

/// `op`'s trajectory sampled at the controller rate: time-optimal, or stretched to the
/// requested duration (then held at the end pose if the motion ends first).
///
/// ```
/// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
/// let (cell, _) = cellc::load_file(&path).expect("lowers");
/// let fastest = cellc::motion(&cell, cellc::OpId(0), &cellc::MotionRequest::default()).expect("T0");
/// let slow = cellc::MotionRequest { duration: Some(1.5 * fastest.t0), ..Default::default() };
/// let m = cellc::motion(&cell, cellc::OpId(0), &slow).expect("traced");
/// // The exported samples recompute to the energy the method predicts (here within 0.3 %).
/// assert!(m.rel_diff.abs() < 3e-3, "{}", m.rel_diff);
/// assert!(m.energy < fastest.energy);
/// ```
pub fn motion(cell: &Cell, op: OpId, req: &MotionRequest) -> Result<Motion, PipelineError> {
    let name = cell.op(op).qualified_name();
    let period = req.period.unwrap_or(cell.settings.controller_period);
    let err = |error| PipelineError::Energy { op, error };
    let robot = RobotModel::from_robot(cell.robot(cell.op(op).robot))
        .map_err(|e| err(ScalingError::Dynamics(e)))?;
    let reference = crate::trajectory::reference(cell, op, &robot)
        .map_err(|e| err(ScalingError::Trajectory(e)))?;
    let t0 = reference.t0;
    let Some(d) = req.duration else {
        check_samples(&name, t0, period)?;
        let regen = cell.settings.regeneration;
        let table = export::evaluate(&robot, export::sample(&reference, period), regen);
        let energy = table.energy.get(regen);
        return Ok(Motion {
            table,
            duration: t0,
            t0,
            label: "time-optimal, T0".into(),
            predicted: None,
            energy,
            rel_diff: 0.0,
            robot,
            exact: None,
        });
    };
    check_samples(&name, d, period)?;
    let method = req.method.unwrap_or(cell.settings.energy_method);
    let grid = req.grid.unwrap_or(cell.settings.dp);
    let regen = cell.settings.regeneration;
    let s = OperationScaling::from_parts_with(robot.clone(), reference, grid, regen, method)
        .map_err(err)?;
    let (traced, exact) = match req.scaling {
        MotionScaling::Dynamic => (trace::trace(&s, d, Strategy::Dynamic, period), None),
        MotionScaling::Linear => (trace::trace(&s, d, Strategy::Linear, period), None),
        MotionScaling::Exact => {
            let fail = |error| PipelineError::Exact {
                name: name.clone(),
                error,
            };
            let opts = ExactOptions::default();
            let sol = (s.exact_model(&opts))
                .and_then(|m| m.solve(d, &opts))
                .map_err(fail)?;
            let ex = (sol.motion_duration, sol.lower_bound, sol.slope);
            (Ok(trace::solution(&s, &sol, period)), Some(ex))
        }
    };
    let traced: Traced = traced.map_err(err)?;
    let kind = match (req.scaling, traced.strategy) {
        (MotionScaling::Exact, _) => "exact optimum",
        (_, Strategy::Dynamic) => "dynamic scaling",
        _ => "linear scaling",
    };
    let duration = if exact.is_some() { d } else { traced.duration };
    Ok(Motion {
        label: format!("{kind}, {duration:.4} s"),
        duration,
        t0,
        predicted: Some(traced.predicted),
        energy: traced.energy,
        rel_diff: traced.rel_diff,
        table: traced.table,
        robot,
        exact,
    })
}

/// An error unless `duration` sampled every `period` is at most `MAX_SAMPLES` samples.
pub fn check_samples(name: &str, duration: f64, period: f64) -> Result<(), PipelineError> {
    let samples = duration / period;
    if samples.is_finite() && samples <= crate::lower::MAX_SAMPLES {
        return Ok(());
    }
    Err(PipelineError::TooManySamples {
        name: name.to_string(),
        duration,
        period,
        samples,
    })
}

/// Solves instance `k` of `data` with `opts` (`tell` sees each trace point) and returns its
/// row of the benchmark document; `timings` adds the machine-dependent times.
///
/// ```
/// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/datasets/order.xml");
/// let text = std::fs::read_to_string(&path).expect("the fixture");
/// let data = cellc::parse_dataset("order.xml", text).expect("a dataset");
/// let (row, _) = cellc::solve_instance(&data, 0, &cellc::CyclicOptions::default(), false, None)
///     .expect("solves");
/// assert_eq!(row.status, cellc::SolveStatus::Optimal);
/// assert!(row.violations.is_empty());
/// let json = cellc::to_json(&row);
/// let back: cellc::BenchmarkRow = serde_json::from_str(&json).expect("reads back");
/// assert_eq!(cellc::to_json(&back), json);
/// ```
pub fn solve_instance(
    data: &Dataset,
    k: usize,
    opts: &CyclicOptions,
    timings: bool,
    tell: Option<cyclic::anytime::Progress<'_>>,
) -> Result<(Row, Option<f64>), PipelineError> {
    let r = cyclic::solve_with(&data.instances[k], opts, tell).map_err(PipelineError::Cyclic)?;
    Ok((benchmark::row(data, k, &r, timings), r.first_schedule))
}

/// What [`sweep`] solves: the bounds `from + k · step` times the minimum cycle, for
/// `k < points`, each under the three scalings.
#[derive(Debug, Clone, Default)]
pub struct SweepRequest {
    /// The first bound, as a fraction of the minimum cycle.
    pub from: f64,
    /// The step between bounds, as a fraction of the minimum cycle.
    pub step: f64,
    /// The number of bounds.
    pub points: usize,
    /// The solver's options; `solver.time_limit` is the budget of the whole sweep.
    pub options: ScheduleOptions,
}

/// Energy of the process steps (`hold` operations) among a schedule's per-operation energies.
fn process_energy(cell: &Cell, per_op: &[f64]) -> f64 {
    (cell.operations.iter().zip(per_op))
        .filter(|(o, _)| matches!(o.kind, OperationKind::Hold { .. }))
        .map(|(_, e)| e)
        .sum()
}

/// Total energy against the cycle bound for the three scalings (paper Fig. 5): the minimum
/// cycle once, then each bound under each scaling, checked (`tick` after each solve, `motion`
/// after each energy function). The bounds run side by side on the options' threads and are
/// collected in order: each solve is independent and deterministic, so the points do not
/// depend on the thread count. An interrupt ends the list at the first bound it stopped.
pub fn sweep(
    cell: &Cell,
    req: &SweepRequest,
    motion: &(dyn Fn() + Sync),
    tick: &(dyn Fn() + Sync),
) -> Result<(MinCycle, Vec<Point>), PipelineError> {
    let opts = &req.options;
    let curves = motion_curves(cell, motion)?;
    let inps = (SCALINGS.iter())
        .map(|&s| Inputs::from_cell(cell, &curves, s).map_err(PipelineError::Schedule))
        .collect::<Result<Vec<_>, _>>()?;
    let budget = Budget::start(opts);
    let mc =
        schedule::min_cycle(cell, &inps[0], &budget.left(opts)).map_err(|e| budget.whole(e))?;
    let interrupted = || (opts.solver.interrupt.as_ref()).is_some_and(|i| i.is_requested());
    let solve_point = |k: usize| -> Result<Option<Point>, PipelineError> {
        if interrupted() {
            return Ok(None);
        }
        let ratio = req.from + req.step * k as f64;
        let bound = ratio * mc.seconds;
        let mut energy = [None; 3];
        let mut process = [None; 3];
        let mut status = [SweepStatus::Infeasible; 3];
        for (j, inp) in inps.iter().enumerate() {
            match schedule::solve_at(cell, inp, bound, &mc, &budget.left(opts)) {
                Ok(s) => {
                    energy[j] = Some(s.check.energy.total);
                    process[j] = Some(process_energy(cell, &s.check.energy.per_op));
                    status[j] = if s.check.ok() {
                        SweepStatus::Solved(s.status)
                    } else {
                        SweepStatus::CheckFailed
                    };
                }
                Err(ScheduleError::BelowMinimum { .. }) => status[j] = SweepStatus::Infeasible,
                Err(_) if interrupted() => return Ok(None),
                Err(e) => return Err(budget.whole(e)),
            }
            tick();
        }
        Ok(Some(Point {
            ratio,
            bound,
            energy,
            process,
            status,
        }))
    };
    let solved: Vec<Result<Option<Point>, PipelineError>> = if opts.solver.threads == Some(1) {
        let mut v = Vec::with_capacity(req.points);
        for k in 0..req.points {
            let p = solve_point(k);
            let stop = !matches!(p, Ok(Some(_)));
            v.push(p);
            if stop {
                break;
            }
        }
        v
    } else {
        use rayon::prelude::*;
        pool(opts)?.install(|| (0..req.points).into_par_iter().map(solve_point).collect())
    };
    // Up to the first bound an interrupt stopped (the points before it are whole); the first
    // error in bound order.
    let mut points = Vec::with_capacity(req.points);
    for p in solved {
        match p? {
            Some(p) => points.push(p),
            None => break,
        }
    }
    Ok((mc, points))
}

/// What [`compile_cell`] writes: the minimum-cycle model, or the energy model at a bound.
#[derive(Debug, Clone, Default)]
pub struct CompileRequest {
    /// The minimum-cycle-time model (every duration at T0) instead of the energy model.
    pub min_cycle: bool,
    /// The time scaling (default: the cell's).
    pub scaling: Option<Scaling>,
    /// The cycle bound (default: the cell's); one relative to the minimum solves the minimum
    /// cycle first, with these options.
    pub cycle: Option<CycleBound>,
    /// The options of that minimum-cycle solve.
    pub options: ScheduleOptions,
}

/// The scheduling MILP of `cell` (`cellc compile`).
///
/// ```
/// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
/// let (cell, _) = cellc::load_file(&path).expect("lowers");
/// let req = cellc::CompileRequest { min_cycle: true, ..Default::default() };
/// let c = cellc::compile_cell(&cell, &req, &|| {}).expect("compiles");
/// let lp = c.problem.to_lp();
/// assert!(lp.starts_with("\\") || lp.contains("Minimize"));
/// assert_eq!(lp, cellc::compile_cell(&cell, &req, &|| {}).expect("again").problem.to_lp());
/// ```
pub fn compile_cell(
    cell: &Cell,
    req: &CompileRequest,
    progress: &(dyn Fn() + Sync),
) -> Result<Compiled, PipelineError> {
    let scaling = req.scaling.unwrap_or(cell.settings.scaling);
    let curves = motion_curves(cell, progress)?;
    let inp = Inputs::from_cell(cell, &curves, scaling).map_err(PipelineError::Schedule)?;
    let compiled = if req.min_cycle {
        schedule::solve::min_cycle_model(cell, &inp).map(|(c, _)| c)
    } else {
        let bound = req.cycle.or(cell.settings.cycle);
        let seconds = match bound {
            Some(CycleBound::Absolute { seconds, .. }) => seconds,
            _ => {
                let mc = schedule::min_cycle(cell, &inp, &req.options)
                    .map_err(PipelineError::Schedule)?;
                schedule::compile::bound_seconds(bound, mc.seconds)
            }
        };
        schedule::compile(cell, &inp, Goal::Energy { bound: seconds })
    };
    compiled.map_err(PipelineError::Schedule)
}
