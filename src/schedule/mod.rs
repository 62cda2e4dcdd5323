//! The scheduling compiler and solver (paper section III, solved by branch and bound).
//!
//! In: a [`Cell`](crate::model::Cell) and its operations' energy functions ([`Inputs`]: the DP's
//! curves for motions, given functions, fixed `hold` steps). Out: a [`Schedule`] — start and
//! duration of every operation, the cycle time, energies from the MILP and recomputed from the
//! true functions by an independent [`check`] — or a [`ScheduleError`] that says why the cell
//! cannot be scheduled (a bound below the minimum cycle time, with the minimum and the
//! precedence chain, robot or zone that binds).
//!
//! Stages: [`graph`] (precedences, time windows) → [`pwl`] (energy functions to a tolerance) →
//! [`compile`] (the MILP, in our [`crate::milp`] IR) → [`solve`] (HiGHS: minimum cycle time, then
//! least energy at the bound) → [`check`].

pub mod bound;
pub mod check;
pub mod compile;
pub mod cyclic;
pub mod enumerate;
pub mod generate;
pub mod graph;
pub(crate) mod heuristic;
pub mod input;
pub mod lns;
pub mod pwl;
pub mod solve;

#[cfg(test)]
mod tests;

pub use check::{CheckReport, EnergyBreakdown};
pub use compile::{Compiled, Goal, compile};
pub use input::{Inputs, MotionCurves, OpEnergy};
pub use solve::{MinCycle, OpResult, Schedule, ScheduleOptions, min_cycle, solve_at};

use crate::diagnostic::Diagnostic;
use crate::milp::{Limit, SolveError};
use crate::model::{Cell, OpId, RobotId, ZoneId};
use crate::span::Span;
use compile::DisjunctionKind;

/// What binds when a cycle bound cannot be met.
#[derive(Debug, Clone, PartialEq)]
pub enum Binding {
    /// A chain of operations and precedences (with lags) longer than the bound.
    Chain {
        /// The operations in order.
        ops: Vec<OpId>,
        /// The precedences on the chain (indices into `Cell::precedences`).
        precedences: Vec<usize>,
        /// The chain's length at shortest durations, s.
        length: f64,
    },
    /// One robot's operations alone take longer than the bound.
    Robot {
        /// The robot.
        robot: RobotId,
        /// Sum of its shortest durations, s.
        load: f64,
    },
    /// One zone alone (with the precedences) needs a longer cycle.
    Zone {
        /// The zone.
        zone: ZoneId,
        /// Least cycle time with only this zone's exclusions, s.
        minimum: f64,
    },
    /// No single zone binds; these zones together do.
    Zones(Vec<ZoneId>),
}

/// Why a cell cannot be scheduled (data, not prose: see [`ScheduleError::to_diagnostic`]).
#[derive(Debug, Clone, PartialEq)]
pub enum ScheduleError {
    /// Internal: inputs not sized like the cell.
    SizeMismatch,
    /// A robot's dynamic model, needed for its holding power at home, cannot be built.
    RobotModel {
        /// The robot.
        robot: RobotId,
        /// Why.
        message: String,
    },
    /// A motion operation without energy curves.
    MissingCurves {
        /// The operation.
        op: OpId,
    },
    /// An operation's duration bounds and energy function leave no duration.
    EmptyDuration {
        /// The operation.
        op: OpId,
        /// Shortest allowed, s.
        min: f64,
        /// Longest allowed, s.
        max: f64,
    },
    /// The precedences form a cycle.
    PrecedenceCycle {
        /// The operations on it.
        ops: Vec<OpId>,
    },
    /// A chain of precedences is longer than the cycle bound.
    ChainTooLong {
        /// The operations in order.
        chain: Vec<OpId>,
        /// The precedences on the chain.
        precedences: Vec<usize>,
        /// Its length at shortest durations, s.
        length: f64,
        /// The bound, s.
        bound: f64,
    },
    /// Two operations (of one zone, or two tasks of a robot) fit in neither order.
    PairUnorderable {
        /// Zone or tasks.
        kind: DisjunctionKind,
        /// One side.
        a: OpId,
        /// The other side.
        b: OpId,
        /// The bound, s.
        bound: f64,
    },
    /// The bound is below the cell's minimum cycle time.
    BelowMinimum {
        /// The bound, s.
        bound: f64,
        /// The minimum cycle time, s.
        minimum: f64,
        /// What binds.
        binding: Option<Binding>,
    },
    /// The bound is longer than [`crate::model::MAX_CYCLE`] (a percentage of the minimum that
    /// reaches beyond it).
    BoundTooLong {
        /// The bound, s.
        bound: f64,
    },
    /// The precedences force two tasks of one robot to interleave, or HiGHS found no schedule
    /// even at the serial horizon.
    Unschedulable {
        /// The solver's status.
        status: &'static str,
    },
    /// The solver stopped at a limit before finding any schedule.
    NoSolution {
        /// What stopped it.
        limit: Limit,
        /// The time limit, s, if there was one.
        time_limit: Option<f64>,
    },
    /// HiGHS was not run: an option was rejected.
    Solver(SolveError),
}

impl From<SolveError> for ScheduleError {
    fn from(e: SolveError) -> Self {
        ScheduleError::Solver(e)
    }
}

fn s3(x: f64) -> String {
    format!("{x:.3} s")
}

impl ScheduleError {
    /// The error as a diagnostic pointing at the construct responsible.
    pub fn to_diagnostic(&self, cell: &Cell) -> Diagnostic {
        let op_span = |o: &OpId| cell.operations.get(o.0).map_or(Span::default(), |o| o.span);
        let qn = |o: &OpId| {
            cell.operations
                .get(o.0)
                .map_or("?".to_string(), |o| o.qualified_name())
        };
        let cycle_span = match cell.settings.cycle {
            Some(crate::model::CycleBound::Absolute { span, .. })
            | Some(crate::model::CycleBound::RelativeToMinimum { span, .. }) => span,
            None => cell.settings.span,
        };
        match self {
            ScheduleError::RobotModel { robot, message } => {
                let r = cell.robots.get(robot.0);
                Diagnostic::error(
                    format!(
                        "robot `{}`: its holding power at home cannot be computed: {message}",
                        r.map_or("?", |r| r.name.as_str())
                    ),
                    r.map_or(Span::default(), |r| r.span),
                )
                .with_label("this robot")
            }
            ScheduleError::SizeMismatch => Diagnostic::error_without_span(
                "internal error: scheduling inputs do not match the cell",
            ),
            ScheduleError::MissingCurves { op } => Diagnostic::error(
                format!("no energy function for motion `{}`", qn(op)),
                op_span(op),
            )
            .with_note("motion operations need the DP's energy curves (cellc energy)"),
            ScheduleError::EmptyDuration { op, min, max } => Diagnostic::error(
                format!(
                    "operation `{}` has no feasible duration: at least {} but at most {}",
                    qn(op),
                    s3(*min),
                    s3(*max)
                ),
                op_span(op),
            )
            .with_hint("widen the duration bounds or the energy function's domain"),
            ScheduleError::PrecedenceCycle { ops } => {
                let names: Vec<String> = ops.iter().map(qn).collect();
                let mut d = Diagnostic::error(
                    format!("the precedences form a cycle: {}", names.join(" -> ")),
                    ops.first().map_or(Span::default(), op_span),
                );
                for o in ops.iter().skip(1) {
                    d = d.with_secondary(op_span(o), "on the cycle");
                }
                d
            }
            ScheduleError::ChainTooLong {
                chain,
                precedences,
                length,
                bound,
            } => {
                let names: Vec<String> = chain.iter().map(qn).collect();
                let mut d = Diagnostic::error(
                    format!(
                        "cycle bound {} is shorter than the precedence chain {} ({})",
                        s3(*bound),
                        names.join(" -> "),
                        s3(*length)
                    ),
                    cycle_span,
                );
                for &k in precedences {
                    if let Some(p) = cell.precedences.get(k) {
                        d = d.with_secondary(p.span, "precedence on the chain");
                    }
                }
                d.with_hint(format!("the cycle time must be at least {}", s3(*length)))
            }
            ScheduleError::PairUnorderable { kind, a, b, bound } => {
                let what = match kind {
                    DisjunctionKind::Zone(z) => format!(
                        "zone `{}`",
                        cell.zones.get(z.0).map_or("?", |z| z.name.as_str())
                    ),
                    DisjunctionKind::Tasks(..) => "one robot".to_string(),
                };
                Diagnostic::error(
                    format!(
                        "`{}` and `{}` share {what} but fit in neither order within {}",
                        qn(a),
                        qn(b),
                        s3(*bound)
                    ),
                    op_span(a),
                )
                .with_secondary(op_span(b), "the other operation")
            }
            ScheduleError::BelowMinimum {
                bound,
                minimum,
                binding,
            } => {
                let d = Diagnostic::error(
                    format!(
                        "cycle bound {} is below the cell's minimum cycle time {}",
                        s3(*bound),
                        s3(*minimum)
                    ),
                    cycle_span,
                )
                .with_hint(format!("use `cycle <= {:.3} s` or more", minimum));
                binding_notes(d, cell, binding.as_ref())
            }
            ScheduleError::BoundTooLong { bound } => Diagnostic::error(
                format!(
                    "cycle bound {bound:.3e} s is too long: it must be {}",
                    crate::model::MAX_CYCLE_TEXT
                ),
                cycle_span,
            )
            .with_hint(crate::model::MAX_CYCLE_WHY),
            ScheduleError::Unschedulable { status } => Diagnostic::error(
                format!("the cell cannot be scheduled (solver: {status})"),
                cell.settings.span,
            )
            .with_note("precedences may force two tasks of one robot to interleave"),
            ScheduleError::NoSolution { limit, time_limit } => {
                let within = match (limit, time_limit) {
                    (Limit::Time, Some(t)) => format!("within its time limit of {}", s3(*t)),
                    (Limit::Time, None) => "within its time limit".to_string(),
                    (Limit::Nodes, _) => "within its node limit".to_string(),
                    (Limit::Iterations, _) => "within its iteration limit".to_string(),
                    (Limit::Memory, _) => "before it ran out of memory".to_string(),
                    (Limit::Interrupt, _) => "before it was interrupted".to_string(),
                    (Limit::Objective, _) => "within its objective limit".to_string(),
                };
                let d = Diagnostic::error(
                    format!("the solver found no schedule {within}"),
                    cell.settings.span,
                );
                match limit {
                    Limit::Time => d.with_hint("raise the time limit (`--time-limit`)"),
                    _ => d,
                }
            }
            ScheduleError::Solver(e) => Diagnostic::error_without_span(e.to_string())
                .with_note("set by the cell's `solver` settings or CELLC_HIGHS_OPTS"),
        }
    }
}

/// The note (and secondary labels) that say what binds below the minimum cycle time.
fn binding_notes(mut d: Diagnostic, cell: &Cell, binding: Option<&Binding>) -> Diagnostic {
    let qn = |o: &OpId| {
        cell.operations
            .get(o.0)
            .map_or("?".to_string(), |o| o.qualified_name())
    };
    match binding {
        Some(Binding::Chain {
            ops,
            precedences,
            length,
        }) => {
            let names: Vec<String> = ops.iter().map(qn).collect();
            d = d.with_note(format!(
                "binding: the precedence chain {} takes {}",
                names.join(" -> "),
                s3(*length)
            ));
            for &k in precedences {
                if let Some(p) = cell.precedences.get(k) {
                    d = d.with_secondary(p.span, "precedence on the binding chain");
                }
            }
        }
        Some(Binding::Robot { robot, load }) => {
            let r = cell.robots.get(robot.0);
            d = d.with_note(format!(
                "binding: robot `{}` alone is busy for {}",
                r.map_or("?", |r| r.name.as_str()),
                s3(*load)
            ));
            if let Some(r) = r {
                d = d.with_secondary(r.span, "this robot");
            }
        }
        Some(Binding::Zone { zone, minimum }) => {
            let z = cell.zones.get(zone.0);
            d = d.with_note(format!(
                "binding: zone `{}` alone needs a cycle of {}",
                z.map_or("?", |z| z.name.as_str()),
                s3(*minimum)
            ));
            if let Some(z) = z {
                d = d.with_secondary(z.span, "the binding zone");
            }
        }
        Some(Binding::Zones(zs)) => {
            let names: Vec<&str> = zs
                .iter()
                .filter_map(|z| cell.zones.get(z.0).map(|z| z.name.as_str()))
                .collect();
            d = d.with_note(format!(
                "binding: zones {} together (no single zone does)",
                names.join(", ")
            ));
        }
        None => {}
    }
    d
}
