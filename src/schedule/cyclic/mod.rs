//! Cyclic schedules with alternatives: a [`CyclicCell`] → one MILP → HiGHS → a checked
//! [`CyclicSchedule`].
//!
//! The formulation (`compile.rs`, equations in `docs/scheduling.md`, "Cyclic cells") follows the
//! model of Bukata et al. (IEEE TII 2017): per activity a start `s` and a duration `d`; each
//! robot's activities chained into one closed cycle of period `C` (the successor of the
//! activity marked last starts `C` earlier), time lags `s_to − s_from ≥ l − h C`, spatial
//! compatibility of hand-over locations, and collisions resolved for every multiple of `C` at
//! which the two intervals could meet. Choices are formulated as disjunctive programs in their
//! convex hull (one duration column per alternative), not with big-Ms: a static activity's
//! (location, power mode) pairs, and a dynamic activity's movements with their PWL energy
//! functions in perspective form. The checker (`check.rs`) uses only the cell and the reported
//! schedule, and the true energy functions.

use std::time::Instant;

use crate::milp::{MilpSolution, SolveError, SolveOptions, SolveStatus};
use crate::model::PwlTolerance;
use crate::model::cyclic::CyclicCell;
use crate::span::Span;

pub mod anytime;
pub mod check;
pub mod compile;
pub mod tours;

#[cfg(test)]
mod tests;

pub use anytime::{AnytimeLimits, TracePoint};
pub use check::{CyclicCheck, check};
pub use compile::{CyclicCompiled, Pwl, compile};

/// What a static activity does in a schedule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticChoice {
    /// Start, s (of the cycle the schedule describes; may exceed `C`).
    pub start: f64,
    /// Duration, s.
    pub duration: f64,
    /// Index of the chosen location.
    pub location: usize,
    /// Index of the chosen power mode (into the robot's modes).
    pub mode: usize,
}

/// What a dynamic activity does in a schedule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicChoice {
    /// Start, s.
    pub start: f64,
    /// Duration, s (0 when not performed).
    pub duration: f64,
    /// Index of the chosen movement; `None` when the robot's cycle does not use this activity.
    pub movement: Option<usize>,
}

/// A schedule of a cyclic cell: one choice per activity, per robot in the cell's order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CyclicSchedule {
    /// `statics[r][i]` for `robots[r].statics[i]`.
    pub statics: Vec<Vec<StaticChoice>>,
    /// `dynamics[r][i]` for `robots[r].dynamics[i]`.
    pub dynamics: Vec<Vec<DynamicChoice>>,
}

/// Options of a cyclic solve.
#[derive(Debug, Clone, PartialEq)]
pub struct CyclicOptions {
    /// Tolerance of the movements' PWL energy functions.
    pub tolerance: PwlTolerance,
    /// Instead of a tolerance, this many equal segments per movement (the published tool's
    /// `--number-of-segments`), for comparison with its figures.
    pub segments: Option<usize>,
    /// HiGHS options; the time limit is the whole solve's, compiling and checking included.
    pub solver: SolveOptions,
    /// Work limits of the anytime solver for large cells.
    pub anytime: AnytimeLimits,
    /// When the run started: the time limit counts from here (`None`: from the call).
    pub started: Option<Instant>,
}

impl Default for CyclicOptions {
    fn default() -> Self {
        CyclicOptions {
            tolerance: PwlTolerance::Relative(0.001),
            segments: None,
            solver: SolveOptions::default(),
            anytime: AnytimeLimits::default(),
            started: None,
        }
    }
}

/// The result of a cyclic solve.
#[derive(Debug, Clone)]
pub struct CyclicResult {
    /// How the solve ended.
    pub status: SolveStatus,
    /// The schedule (`None` without a solution).
    pub schedule: Option<CyclicSchedule>,
    /// MILP objective (PWL energies), J; NaN without a solution.
    pub objective: f64,
    /// Best proven bound on the MILP objective, J.
    pub bound: f64,
    /// Relative gap.
    pub gap: f64,
    /// Wall-clock time of the solve, s.
    pub seconds: f64,
    /// Branch-and-bound nodes.
    pub nodes: u64,
    /// The checker's findings and true energy (`None` without a solution).
    pub check: Option<CyclicCheck>,
    /// Worst relative error of a movement's PWL against its energy function.
    pub pwl_error: f64,
    /// Columns, integer columns and rows of the MILP.
    pub size: (usize, usize, usize),
    /// The incumbent and the bound over time (one point for a MILP solved whole).
    pub trace: Vec<TracePoint>,
    /// When the first schedule was found, s since the run started.
    pub first_schedule: Option<f64>,
    /// Whether the anytime solver ran (the MILP had at least
    /// [`AnytimeLimits::min_integer`] free integer columns).
    pub anytime: bool,
}

/// Why a cyclic cell cannot be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CyclicError {
    /// A static activity has no (location, mode) pair whose power is known and whose minimal
    /// idle time fits its longest duration.
    #[error("static activity {label} cannot be done: no location has a usable power mode")]
    NoMode {
        /// `robot.aN`.
        label: String,
        /// Its span.
        span: Span,
    },
    /// The PWL of a movement's energy function is not convex.
    #[error("the energy function of {label} is not convex on its durations")]
    NotConvex {
        /// `robot.aN#mM`.
        label: String,
        /// Its span.
        span: Span,
    },
    /// HiGHS refused an option or failed.
    #[error("{0}")]
    Solver(#[from] SolveError),
}

/// Compiles, solves and checks `cell`.
pub fn solve(cell: &CyclicCell, opts: &CyclicOptions) -> Result<CyclicResult, CyclicError> {
    solve_with(cell, opts, None)
}

/// [`solve`], telling `progress` of every new incumbent and bound.
pub fn solve_with(
    cell: &CyclicCell,
    opts: &CyclicOptions,
    progress: Option<anytime::Progress<'_>>,
) -> Result<CyclicResult, CyclicError> {
    let started = opts.started.unwrap_or_else(Instant::now);
    let c = compile(cell, Pwl::from(opts))?;
    let free_integer = c
        .problem
        .columns
        .iter()
        .filter(|x| x.kind != crate::milp::VarKind::Continuous && x.lower < x.upper)
        .count();
    let large = free_integer >= opts.anytime.min_integer;
    let sol = if large {
        let a = anytime::solve(cell, &c, &opts.solver, opts.anytime, started, progress);
        let sol = MilpSolution {
            status: a.status,
            objective: a.objective,
            bound: a.bound,
            gap: anytime::gap(a.objective, a.bound),
            values: a.values,
            seconds: started.elapsed().as_secs_f64(),
            nodes: a.nodes,
        };
        (sol, a.trace, a.first_schedule)
    } else {
        let mut o = opts.solver.clone();
        o.time_limit = o
            .time_limit
            .map(|t| (t - started.elapsed().as_secs_f64()).max(0.01));
        let sol = c.problem.solve(&o)?;
        let point = TracePoint {
            seconds: started.elapsed().as_secs_f64(),
            nodes: sol.nodes,
            objective: sol.objective,
            bound: sol.bound,
        };
        let first = sol.status.has_solution().then_some(point.seconds);
        if let Some(f) = progress {
            f(&point);
        }
        (sol, vec![point], first)
    };
    let (sol, trace, first_schedule) = sol;
    let schedule = sol
        .status
        .has_solution()
        .then(|| c.schedule(&sol.values))
        .filter(|_| !sol.values.is_empty());
    let check = schedule.as_ref().map(|s| check(cell, s));
    Ok(CyclicResult {
        status: sol.status,
        objective: sol.objective,
        bound: sol.bound,
        gap: sol.gap,
        seconds: sol.seconds,
        nodes: sol.nodes,
        check,
        schedule,
        pwl_error: c.pwl_error,
        size: (
            c.problem.columns.len(),
            c.problem.num_integer(),
            c.problem.rows.len(),
        ),
        trace,
        first_schedule,
        anytime: large,
    })
}
