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
pub mod pipeline;
pub(crate) mod numcsv;
pub mod report;
pub mod scaling;
pub mod schedule;
pub mod span;
pub mod syntax;
pub mod trajectory;
pub mod units;
