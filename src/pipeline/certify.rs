//! The energy function against the exact optimum of the convex formulation (`cellc energy
//! --exact`): at the breakpoints the scheduler's piecewise-linear approximation uses and at
//! chosen durations, the method's value, the exact optimum (an SOCP per duration, Clarabel),
//! its certified lower bound, dE/dt_f and the motion's own duration.

use super::PipelineError;
use crate::model::{Cell, DpGrid, OpId};
use crate::report::certify::{At, Certified, CertifyRow, ExactPoint, MAX_AT_T0};
use crate::scaling::exact::ExactOptions;
use crate::scaling::{self, EnergyCurves, OperationScaling};
use crate::schedule::pwl;

/// The durations compared: the PWL breakpoints of the curve (with the cell's tolerance), then
/// `at`, sorted; an error names a duration that is not positive or beyond [`MAX_AT_T0`] × T0.
fn durations(cell: &Cell, curves: &EnergyCurves, at: &[At]) -> Result<Vec<f64>, String> {
    let samples: Vec<(f64, f64)> = (curves.durations.iter().zip(&curves.dynamic))
        .filter(|(d, e)| d.is_finite() && e.is_finite())
        .map(|(&d, &e)| (d, e))
        .collect();
    let approx = pwl::approximate(&samples, cell.settings.pwl_tolerance);
    let mut out: Vec<f64> = approx.points.iter().map(|p| p.0).collect();
    for a in at {
        let v = match *a {
            At::Seconds(s) => s,
            At::OfT0(f) => f * curves.t0,
        };
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("{v} s is not a positive duration"));
        }
        if v > MAX_AT_T0 * curves.t0 {
            return Err(format!(
                "{v:.4e} s: at most {MAX_AT_T0:e} × T0 ({:.4e} s) is compared",
                MAX_AT_T0 * curves.t0
            ));
        }
        out.push(v);
    }
    out.sort_by(f64::total_cmp);
    out.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs());
    Ok(out)
}

/// Compares `op`'s energy function on `grid` with the exact optimum at its breakpoints and at
/// `at`. A bad duration is [`PipelineError::Usage`].
pub fn certify(cell: &Cell, op: OpId, grid: DpGrid, at: &[At]) -> Result<Certified, PipelineError> {
    let err = |error| PipelineError::Energy { op, error };
    let s = OperationScaling::new(cell, op, grid).map_err(err)?;
    let curves = s.curves().map_err(err)?;
    let ts = durations(cell, &curves, at).map_err(PipelineError::Usage)?;
    let opts = ExactOptions::default();
    let name = cell.op(op).qualified_name();
    let model = s.exact_model(&opts).map_err(|error| PipelineError::Exact {
        name: name.clone(),
        error,
    })?;
    let rows = (ts.iter())
        .map(|&t| CertifyRow {
            t_f: t,
            value: scaling::interp_at(&curves.durations, &curves.dynamic, t),
            exact: (model.solve(t, &opts))
                .map(|x| ExactPoint {
                    energy: x.energy,
                    lower_bound: x.lower_bound,
                    slope: x.slope,
                    motion_duration: x.motion_duration,
                })
                .map_err(|e| e.to_string()),
        })
        .collect();
    Ok(Certified {
        t0: curves.t0,
        segments: model.segments(),
        rows,
    })
}
