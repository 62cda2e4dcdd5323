//! cellc: a compiler for robot cells that makes them use less energy.
//!
//! A `.cell` file describes robots, their operations, shared zones, precedences and a cycle-time
//! bound. The stages, each a module with one job (see `docs/architecture.md`):
//!
//! 1. [`syntax`] parses the text (pest grammar `grammar/cell.pest`) into a span-carrying tree;
//! 2. [`lower`] resolves names and units into the SI [`model`], with [`diagnostic`]s on error;
//! 3. [`dynamics`] builds rigid-body robot models (DH, URDF, built-in: [`catalogue`]) and
//!    inverse dynamics;
//!    [`energy`] holds the motor power model;
//! 4. [`trajectory`] computes each operation's time-optimal reference q0(tau);
//! 5. [`scaling`] computes energy functions E*(t_f) and energy-optimal trajectories: by default
//!    exact points of the convex formulation (a banded barrier method, `scaling::exact`), or
//!    the paper's dynamic programme (`energy_method dp`);
//! 6. [`milp`] is our MILP IR and LP writer; [`schedule`] compiles a cell into it, solves it
//!    with HiGHS and checks the result;
//! 7. [`report`] renders tables, JSON and SVG plots; `cli` is the command line.
//!
//! The library's API is these stages: [`syntax::parse`], [`lower::load_file`] (the resolved
//! [`model::Cell`], or `lower::Error`s as data), the energy functions of [`scaling`],
//! [`schedule::compile`] to the [`milp`] IR, [`schedule::solve`] with its
//! [`schedule::ScheduleOptions`], [`schedule::check`], and the [`report`] writers (JSON
//! documents as serde types). Helpers of one stage are `pub(crate)`. `cli` belongs to the
//! binary: it is public only so that `src/main.rs` and the end-to-end tests reach it, and
//! hidden from the documentation.
#![deny(missing_docs)]

pub mod catalogue;
pub mod diagnostic;
pub mod dynamics;
pub mod energy;
pub mod format;
pub mod import;
pub mod input;
pub mod lower;
pub mod milp;
pub mod model;
pub(crate) mod numcsv;
pub mod pipeline;
pub mod report;
pub mod scaling;
pub mod schedule;
pub mod span;
pub mod syntax;
pub mod trajectory;
pub mod units;

// The facade: what a program needs, at the crate root (docs/api.md shows a whole program).

// Loading a cell, with diagnostics.
pub use diagnostic::{Diagnostic, Severity, render as render_diagnostics};
pub use format::format as format_cell;
pub use lower::{
    AnyCell, Failed as LoadError, Warning, load_any, load_any_str, load_file, load_str,
};
pub use span::{FileId, Location, SourceMap, Span};

// The model.
pub use model::cyclic::CyclicCell;
pub use model::{
    Cell, CycleBound, DpGrid, EnergyMethod, OpId, Operation, OperationKind, Regeneration, Robot,
    RobotId, Scaling,
};

// Energy functions and trajectories.
pub use dynamics::{DynamicsError, RobotModel};
pub use pipeline::{
    Motion, MotionRequest, MotionScaling, check_samples, energy_function, motion, scheduled_motions,
};
pub use scaling::{EnergyCurves, OperationScaling, ScalingError, interp_at};
pub use trajectory::export::{Sampled, Table};

// Scheduling: compile, solve, check.
pub use milp::{Interrupt, Limit, Problem, SolveOptions, SolveStatus};
pub use pipeline::{
    CompileRequest, PipelineError, SolveRequest, Solved, SweepRequest, compile_cell, solve_cell,
    sweep,
};
pub use schedule::{CheckReport, Compiled, Schedule, ScheduleError, ScheduleOptions, check};

// Typed results.
pub use report::benchmark::{Doc as BenchmarkDoc, Row as BenchmarkRow};
pub use report::energy::EnergyDoc;
pub use report::json::{Num, Results, Sweep, to_text as to_json};

// The benchmark datasets.
pub use import::{Dataset, ImportError, parse_dataset};
pub use pipeline::solve_instance;
pub use schedule::cyclic::{CyclicOptions, CyclicResult};
