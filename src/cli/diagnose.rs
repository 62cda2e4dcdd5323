//! Diagnostics of the span-free errors of the later stages.
//!
//! In: an error of [`cellc::scaling`] and the operation it concerns. Out: a
//! [`Diagnostic`] at the operation's span, or at its robot's for errors of the robot model.
//! Lowering's errors become diagnostics in `lower/error.rs`; these need the cell's spans and so
//! are placed here, where the CLI renders them.

use cellc::diagnostic::Diagnostic;
use cellc::model::{Cell, OpId};
use cellc::scaling::ScalingError;

/// An error that can be placed at an operation of a cell.
pub trait Diagnose {
    /// The error as a diagnostic at the operation `op` of `cell`.
    fn diagnostic(&self, cell: &Cell, op: OpId) -> Diagnostic;
}

impl Diagnose for ScalingError {
    fn diagnostic(&self, cell: &Cell, op: OpId) -> Diagnostic {
        let operation = cell.operations.get(op.0);
        let name = operation.map_or_else(|| format!("#{}", op.0), |o| o.qualified_name());
        match self {
            ScalingError::Trajectory(e) => e.diagnostic(cell, op),
            ScalingError::Dynamics(e) => {
                let span = operation
                    .and_then(|o| cell.robots.get(o.robot.0))
                    .map(|r| r.span)
                    .unwrap_or_default();
                Diagnostic::error(e.to_string(), span)
            }
            other => Diagnostic::error(
                format!("energy function of `{name}`: {other}"),
                operation.map(|o| o.span).unwrap_or_default(),
            ),
        }
    }
}
