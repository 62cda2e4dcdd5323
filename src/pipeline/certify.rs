//! The energy function against the exact optimum of the convex formulation (`cellc energy
//! --exact`): at the breakpoints the scheduler's piecewise-linear approximation uses and at
//! chosen durations, the method's value, the exact optimum (an SOCP per duration, Clarabel),
//! its certified lower bound, dE/dt_f and the motion's own duration.

use super::PipelineError;
use crate::model::{Cell, DpGrid, OpId};
use crate::scaling::exact::ExactOptions;
use crate::scaling::{self, EnergyCurves, OperationScaling};
use crate::schedule::pwl;

/// The longest duration compared, a multiple of T0: the SOCP solves reliably far beyond it
/// (1e6 s on `examples/one-robot.cell`), stops without a solution at 1e12 s, and its energy
/// (rest at the end pose at the holding power) overflows to infinity at 1e308 s.
pub const MAX_AT_T0: f64 = 1e4;

/// A duration to compare at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum At {
    /// This many seconds.
    Seconds(f64),
    /// This fraction of T0 (`1.5` for `150%`).
    OfT0(f64),
}

/// The exact optimum at one duration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactPoint {
    /// The optimum's energy, J.
    pub energy: f64,
    /// Its certified lower bound, J.
    pub lower_bound: f64,
    /// dE/dt_f, J/s.
    pub slope: f64,
    /// The motion's own duration (it rests at its end pose for the rest), s.
    pub motion_duration: f64,
}

/// One duration of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct CertifyRow {
    /// Duration t_f, s.
    pub t_f: f64,
    /// The energy function's value E(t_f) by the cell's method, J.
    pub value: f64,
    /// The exact optimum, or why the conic solver gave none.
    pub exact: Result<ExactPoint, String>,
}

/// The comparison for one operation.
#[derive(Debug, Clone, PartialEq)]
pub struct Certified {
    /// T0, s.
    pub t0: f64,
    /// Segments of the exact formulation's grid.
    pub segments: usize,
    /// One row per duration, increasing.
    pub rows: Vec<CertifyRow>,
}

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
