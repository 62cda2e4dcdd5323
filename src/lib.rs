//! cellc: a compiler for robot cells that makes them use less energy.
//!
//! A `.cell` file describes robots, their operations, shared zones, precedences and a cycle-time
//! bound. The stages, each a private module with one job (`docs/architecture.md`): `syntax`
//! parses the text (pest grammar `grammar/cell.pest`), `lower` resolves names and units into
//! the SI [`model`], `dynamics` builds rigid-body robot models and `energy` holds the motor
//! power model, `trajectory` computes each operation's time-optimal reference q0(τ), `scaling`
//! its energy functions E*(t_f) (by default exact points of the convex formulation, or the
//! paper's dynamic programme), `schedule` compiles the cell into the `milp` IR and solves it
//! with HiGHS, and [`report`] renders tables, JSON and SVG plots. `pipeline` strings them
//! together the way each `cellc` command does.
//!
#![doc = include_str!("../docs/api.md")]
#![deny(missing_docs)]

mod catalogue;
mod diagnostic;
mod dynamics;
mod energy;
mod format;
mod import;
mod input;
mod lower;
mod milp;
pub mod model;
pub(crate) mod numcsv;
mod pipeline;
pub mod report;
mod scaling;
mod schedule;
mod span;
mod syntax;
mod trajectory;
mod units;

// The facade: what a program needs, at the crate root (docs/api.md shows a whole program).

// Loading a cell, with diagnostics.
pub use diagnostic::{
    Diagnostic, MAX_SHOWN as MAX_DIAGNOSTICS_SHOWN, Severity, render as render_diagnostics,
};
pub use format::format as format_cell;
pub use input::{read as read_input, read_to_string as read_input_to_string};
pub use lower::Error as LowerError;
pub use lower::error::{Duplicated, NameKind};
pub use lower::{
    AnyCell, Failed as LoadError, MAX_THREADS, MIN_CONTROLLER_PERIOD, Warning, is_cyclic, load_any,
    load_any_str, load_file, load_str,
};
pub use span::{FileId, Location, SourceMap, Span};
/// Parses a cell's text into its syntax tree (the first syntax error as a diagnostic).
pub use syntax::parse as parse_syntax;
pub use syntax::{decode, not_utf8, printable};
pub use units::{Quantity, parse_period};

// The model.
pub use model::cyclic::CyclicCell;
pub use model::{
    Cell, CycleBound, DpGrid, EnergyMethod, OpId, Operation, OperationKind, Regeneration, Robot,
    RobotId, Scaling,
};

// Rigid-body dynamics and the motor power model.
pub use dynamics::{
    BUILTIN_NAMES, Data, DynamicsError, PathCoefficients, RobotModel, bias, builtin_dof, gravity,
    mass_matrix, project, rnea,
};
pub use energy::{
    CsvError, EnergyByRegen, EnergyIntegrator, Evaluation, MotionError, MotionPower, evaluate_csv,
    holding_power, joint_power, motion_energy, total_power,
};

// Time-optimal trajectories (TOPP), energy functions and energy-optimal trajectories.
pub use dynamics::JointBounds;
pub use pipeline::{
    At, Axis, BENCH, Certified, CertifyRow, ExactPoint, FACTORS, MAX_AT_T0, Profile, StudyRow,
    certify, profiles, study,
};
pub use pipeline::{
    Motion, MotionRequest, MotionScaling, check_samples, energy_function, motion, scheduled_motions,
};
pub use scaling::dp::{DpData, DpModel, NuProfile, forward as dp_forward};
pub use scaling::exact::{ExactError, ExactModel, ExactOptions, ExactSolution};
pub use scaling::trace::{Strategy, Traced, solution as trace_solution, trace};
pub use scaling::{DpRuns, Method};
pub use scaling::{
    EnergyCurves, OperationScaling, ScalingError, cell_energy, cell_energy_with, interp_at,
};
pub use trajectory::constraints::PathSamples;
pub use trajectory::export::{
    Sampled, Table, summary as trajectory_summary, to_csv as trajectory_csv,
};
pub use trajectory::export::{evaluate, peaks, sample};
pub use trajectory::sampled::{Rounding, rounding};
pub use trajectory::spline::{CubicSpline, SplineError};
pub use trajectory::toppra::{Profile as ToppProfile, ToppError};
pub use trajectory::{
    ErrorKind, Reference, Solver, TrajectoryError, parametrize, path_samples, reference,
    waypoint_spline,
};

// Scheduling: compile, solve, check.
pub use milp::{
    HighsOption, Interrupt, Limit, LogSink, Problem, SolveError, SolveOptions, SolveStatus,
    bounded_name,
};
pub use pipeline::{
    CompileRequest, PipelineError, SolveRequest, Solved, SweepRequest, compile_cell, solve_cell,
    sweep,
};
pub use pipeline::{Orders, orders, orders_text, shortest_durations};
pub use schedule::check::{check, energy as schedule_energy};
pub use schedule::compile::compile;
pub use schedule::cyclic::anytime::gap;
pub use schedule::solve::solve;
pub use schedule::{
    Binding, CheckReport, Compiled, EnergyBreakdown, Goal, Inputs, MinCycle, MotionCurves,
    OpResult, Schedule, ScheduleError, ScheduleOptions, min_cycle, solve_at,
};

// Typed results.
pub use report::benchmark::{Doc as BenchmarkDoc, Row as BenchmarkRow};
pub use report::energy::EnergyDoc;
pub use report::json::{Num, Results, Sweep, to_text as to_json};

// The benchmark datasets, and synthetic cells for benchmarks.
pub use import::write::{Origin, WriteError, as_written, differences, to_cell};
pub use import::{Dataset, ImportError, parse_dataset};
pub use pipeline::solve_instance;
pub use schedule::cyclic::check::check as check_cyclic;
pub use schedule::cyclic::compile::compile as compile_cyclic;
pub use schedule::cyclic::{
    AnytimeLimits, CyclicCheck, CyclicCompiled, CyclicError, CyclicOptions, CyclicResult,
    CyclicSchedule, Pwl, TracePoint, solve as solve_cyclic,
};
pub use schedule::generate;
