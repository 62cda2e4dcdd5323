//! The convergence study of the DP grid (`cellc study`, paper Fig. 6): for each grid axis —
//! N_ν; N_τ with N_t scaled along (as in the paper); N_t — the error of E*(·) at ¼, ½, 1 and 2
//! times the base value against a benchmark run at 4 times the base on that axis: normalised
//! RMS error (RMS of the difference over the mean benchmark energy) and largest relative
//! error, both on 101 durations from T0 to stretch·T0.

use super::PipelineError;
use crate::model::{Cell, DpGrid, EnergyMethod, OpId};
use crate::report::study::{Axis, BENCH, FACTORS, StudyRow};
use crate::scaling::{EnergyCurves, OperationScaling, interp_at};

/// Normalised RMS and largest relative error of `c` against `bench` on 101 durations from T0
/// to stretch·T0 (points where either is infeasible are skipped).
pub fn errors(c: &EnergyCurves, bench: &EnergyCurves) -> (f64, f64) {
    let t1 = bench
        .durations
        .last()
        .copied()
        .unwrap_or(bench.t0)
        .min(c.durations.last().copied().unwrap_or(c.t0));
    let (mut se, mut sb, mut n, mut max) = (0.0, 0.0, 0usize, 0.0f64);
    for i in 0..=100 {
        let t = c.t0 + (t1 - c.t0) * i as f64 / 100.0;
        let (e, b) = (
            interp_at(&c.durations, &c.dynamic, t),
            interp_at(&bench.durations, &bench.dynamic, t),
        );
        if e.is_finite() && b.is_finite() && b.abs() > 0.0 {
            se += (e - b) * (e - b);
            sb += b.abs();
            n += 1;
            max = max.max(((e - b) / b).abs());
        }
    }
    if n == 0 {
        return (f64::INFINITY, f64::INFINITY);
    }
    ((se / n as f64).sqrt() / (sb / n as f64), max)
}

fn run_grid(cell: &Cell, op: OpId, grid: DpGrid) -> Result<(EnergyCurves, f64), PipelineError> {
    let start = std::time::Instant::now();
    let err = |error| PipelineError::Energy { op, error };
    let s = OperationScaling::with_method(cell, op, grid, EnergyMethod::Dp).map_err(err)?;
    let c = s.curves().map_err(err)?;
    Ok((c, start.elapsed().as_secs_f64()))
}

/// The study of `op` around the grid `base` (paper Fig. 6): for each axis, a benchmark run at
/// [`BENCH`] times the base on that axis, then the runs at each of [`FACTORS`] against it.
/// `tick` is called after each run. The rows' `seconds` are wall-clock times.
pub fn study(
    cell: &Cell,
    op: OpId,
    base: DpGrid,
    tick: &dyn Fn(),
) -> Result<Vec<StudyRow>, PipelineError> {
    let axes = [Axis::Nu, Axis::Tau, Axis::T];
    let mut rows = Vec::new();
    for axis in axes {
        let bench_grid = axis.scale(base, BENCH);
        let (bench, _) = run_grid(cell, op, bench_grid)?;
        tick();
        for f in FACTORS {
            let grid = axis.scale(base, f);
            let (c, seconds) = run_grid(cell, op, grid)?;
            let (nrmse, max_rel) = errors(&c, &bench);
            rows.push(StudyRow {
                axis,
                grid,
                bench: bench_grid,
                nrmse,
                max_rel,
                seconds,
            });
            tick();
        }
    }
    Ok(rows)
}
