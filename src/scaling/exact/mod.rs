//! The exact optimum of one motion's time scaling: the convex formulation of `design.md`
//! ("the convex view"; Verscheure et al., IEEE TAC 2009) on a τ grid, and two solvers of it.
//!
//! - [`model`]: the discretised problem — grid, quadrature nodes, coefficient rows, limits —
//!   and the energy of any profile on it ([`ExactModel::energy_of`]).
//! - [`barrier`]: a banded log-barrier Newton method that sweeps whole energy functions; the
//!   default method (`energy_method exact`).
//! - [`clarabel`]: the same problem as a second-order cone program solved by Clarabel at one
//!   duration, with a certified lower bound — the independent check of both the barrier method
//!   and the DP (`cellc energy --exact`, `tests/exact.rs`).
//!
//! In: an operation's robot and reference (or rows from a closure, [`ExactModel::from_fn`]).
//! Out: [`barrier::CurvePoint`]s of E*(t_f) and [`ExactSolution`]s, each with an exportable
//! [`Timing`].

pub mod barrier;
pub mod clarabel;
pub mod model;

pub use super::timing::Timing;
pub use clarabel::ExactSolution;
pub use model::{ExactError, ExactModel, ExactOptions};
