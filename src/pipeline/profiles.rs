//! An operation's power profile at several durations, as multiples of its time-optimal T0
//! (`cellc profiles`, paper Fig. 3): per factor, the traced trajectory, the energy the method
//! predicts and the energy recomputed from the samples (RNEA and eq. 7).

use super::{MotionScaling, PipelineError};
use crate::model::{Cell, DpGrid, OpId};
use crate::report::profiles::Profile;
use crate::scaling::OperationScaling;
use crate::scaling::trace::{self, Strategy};

/// `op`'s profiles at `factors` × T0 on `grid` with `scaling` (dynamic or linear; the exact
/// optimum is `motion` with [`MotionScaling::Exact`]). A factor below 1 or beyond the grid's
/// stretch is [`PipelineError::Usage`].
pub fn profiles(
    cell: &Cell,
    op: OpId,
    grid: DpGrid,
    factors: &[f64],
    scaling: MotionScaling,
) -> Result<(f64, Vec<Profile>), PipelineError> {
    let strategy = match scaling {
        MotionScaling::Dynamic => Strategy::Dynamic,
        MotionScaling::Linear => Strategy::Linear,
        MotionScaling::Exact => {
            return Err(PipelineError::Usage(
                "profiles are traced with the dynamic or linear scaling; the exact optimum is a \
                 trajectory at one duration"
                    .into(),
            ));
        }
    };
    if let Some(f) = factors.iter().find(|f| !(f.is_finite() && **f >= 1.0)) {
        return Err(PipelineError::Usage(format!(
            "{f} is not a multiple of T0 of at least 1"
        )));
    }
    let max = grid.stretch;
    if let Some(f) = factors.iter().find(|f| **f > max + 1e-9) {
        return Err(PipelineError::Usage(format!(
            "{f} is beyond the DP's range (stretch {max})"
        )));
    }
    let err = |error| PipelineError::Energy { op, error };
    let s = OperationScaling::new(cell, op, grid).map_err(err)?;
    let period = cell.settings.controller_period;
    let mut out = Vec::with_capacity(factors.len());
    for &factor in factors {
        let traced = trace::trace(&s, factor * s.t0(), strategy, period).map_err(err)?;
        out.push(Profile { factor, traced });
    }
    Ok((s.t0(), out))
}
