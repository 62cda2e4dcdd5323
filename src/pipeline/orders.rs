//! The paper's count of orderings (section IV: 1280 valid integer combinations, 44 feasible
//! near the minimum cycle) by enumeration, with every duration at its shortest (T0 for motions,
//! from the time-optimal parametrization; no energy function is computed): `cellc orders`.

use super::PipelineError;
use crate::diagnostic::Diagnostic;
use crate::dynamics::RobotModel;
use crate::model::{Cell, OpId, OperationKind};
use crate::schedule::enumerate;

pub use crate::schedule::enumerate::Orderings as Orders;

/// The shortest duration of every operation: T0 (and its own bound) for motions, the fixed
/// duration of process steps, the domain's start (and the bound) for given energy functions.
pub fn shortest_durations(cell: &Cell) -> Result<Vec<f64>, PipelineError> {
    let mut robots = Vec::with_capacity(cell.robots.len());
    for r in &cell.robots {
        let model = RobotModel::from_robot(r).map_err(|e| {
            PipelineError::Located(Box::new(Diagnostic::error(e.to_string(), r.span)))
        })?;
        robots.push(model);
    }
    let mut d = Vec::with_capacity(cell.operations.len());
    for (i, op) in cell.operations.iter().enumerate() {
        let lo = op.duration.min.unwrap_or(0.0);
        d.push(match &op.kind {
            OperationKind::Hold { duration, .. } => *duration,
            OperationKind::Given(f) => f.domain().0.max(lo),
            OperationKind::Move(_) => {
                let id = OpId(i);
                let t0 = crate::trajectory::reference(cell, id, &robots[op.robot.0])
                    .map_err(|e| PipelineError::Located(Box::new(e.diagnostic(cell, id))))?
                    .t0;
                t0.max(lo)
            }
        });
    }
    Ok(d)
}

/// The orderings of `cell`'s zones and tasks at their shortest durations.
pub fn orders(cell: &Cell) -> Result<Orders, PipelineError> {
    let dmin = shortest_durations(cell)?;
    enumerate::enumerate(cell, &dmin)
        .map_err(|e| PipelineError::Usage(format!("{}: {e}", cell.name)))
}
