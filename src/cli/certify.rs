//! `cellc energy FILE --op R.OP --exact [--at T,…]`: the DP's energy function against the exact
//! optimum of the convex formulation ([`cellc::scaling::exact`]).
//!
//! In: a cell, one motion operation (or all), durations. Out: one row per duration — the DP
//! value, the exact optimum, its certified lower bound, the DP's excess over the optimum, the
//! certified gap, dE/dt_f and the motion's own duration — at the breakpoints the scheduler's
//! piecewise-linear approximation uses and at every `--at` duration.

use super::out;
use super::{CliError, CmdResult};
use cellc::model::{Cell, OpId};
use cellc::scaling::exact::{ExactOptions, ExactSolution};
use cellc::scaling::{self, OperationScaling};
use cellc::schedule::pwl;
use std::fmt::Write as _;

/// One row of the report.
#[derive(Debug, Clone)]
pub struct Row {
    /// Duration t_f, s.
    pub t_f: f64,
    /// The DP's E*(t_f), J.
    pub dp: f64,
    /// The exact solution (or why there is none).
    pub exact: Result<ExactSolution, String>,
}

/// The longest `--at` duration, a multiple of T0: the SOCP solves reliably far beyond it (1e6 s
/// on `examples/one-robot.cell`), stops without a solution at 1e12 s, and its energy (rest at
/// the end pose at the holding power) overflows to infinity at 1e308 s.
pub const MAX_AT_T0: f64 = 1e4;

/// Durations of the report: the scheduler's PWL breakpoints of the DP curve (with the cell's
/// tolerance), then `at` (seconds, or `NNN%` of T0), sorted.
pub fn durations(
    cell: &Cell,
    curves: &scaling::EnergyCurves,
    at: &[String],
) -> Result<Vec<f64>, CliError> {
    let samples: Vec<(f64, f64)> = curves
        .durations
        .iter()
        .zip(&curves.dynamic)
        .filter(|(d, e)| d.is_finite() && e.is_finite())
        .map(|(&d, &e)| (d, e))
        .collect();
    let mut out: Vec<f64> = pwl::approximate(&samples, cell.settings.pwl_tolerance)
        .points
        .iter()
        .map(|p| p.0)
        .collect();
    for text in at {
        let t = text.trim();
        let v = if let Some(pct) = t.strip_suffix('%') {
            pct.trim()
                .parse::<f64>()
                .map(|p| p / 100.0 * curves.t0)
                .map_err(|_| format!("`{text}` is not a percentage of T0"))
        } else {
            super::trajectory::parse_period(t)
        }
        .map_err(CliError::Usage)?;
        if !(v.is_finite() && v > 0.0) {
            return Err(CliError::Usage(format!(
                "--at {text}: not a positive duration"
            )));
        }
        if v > MAX_AT_T0 * curves.t0 {
            return Err(CliError::Usage(format!(
                "--at {text}: at most {MAX_AT_T0:e} × T0 ({:.4e} s) is compared",
                MAX_AT_T0 * curves.t0
            )));
        }
        out.push(v);
    }
    out.sort_by(f64::total_cmp);
    out.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs());
    Ok(out)
}

/// The report rows of one operation.
pub fn rows(
    s: &OperationScaling,
    curves: &scaling::EnergyCurves,
    ts: &[f64],
    opts: &ExactOptions,
) -> Result<Vec<Row>, String> {
    let model = s.exact_model(opts).map_err(|e| e.to_string())?;
    Ok(ts
        .iter()
        .map(|&t| Row {
            t_f: t,
            dp: scaling::interp_at(&curves.durations, &curves.dynamic, t),
            exact: model.solve(t, opts).map_err(|e| e.to_string()),
        })
        .collect())
}

/// The text table of one operation.
pub fn table(name: &str, t0: f64, segments: usize, rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{name}: T0 = {t0:.4} s, exact grid {segments} segments");
    let _ = writeln!(
        s,
        "  {:>7} {:>8} {:>10} {:>10} {:>10} {:>8} {:>8} {:>10} {:>8}",
        "t_f/T0", "t_f [s]", "E [J]", "exact [J]", "bound [J]", "E-ex", "gap", "dE/dt", "T* [s]"
    );
    for r in rows {
        match &r.exact {
            Ok(x) if !(x.energy.is_finite() && x.lower_bound.is_finite()) => {
                let _ = writeln!(
                    s,
                    "  {:>7.3} {:>8.4}  the conic solver returned a non-finite energy",
                    r.t_f / t0,
                    r.t_f
                );
            }
            Ok(x) => {
                let pct = |a: f64, b: f64| {
                    if a.is_finite() && b.abs() > 0.0 {
                        format!("{:+.2}%", 100.0 * (a - b) / b.abs())
                    } else {
                        "-".into()
                    }
                };
                let _ = writeln!(
                    s,
                    "  {:>7.3} {:>8.4} {:>10} {:>10.3} {:>10.3} {:>8} {:>8} {:>10.3} {:>8.4}",
                    r.t_f / t0,
                    r.t_f,
                    if r.dp.is_finite() {
                        format!("{:.3}", r.dp)
                    } else {
                        "-".into()
                    },
                    x.energy,
                    x.lower_bound,
                    pct(r.dp, x.energy),
                    pct(x.energy, x.lower_bound),
                    x.slope,
                    x.motion_duration
                );
            }
            Err(e) => {
                let _ = writeln!(s, "  {:>7.3} {:>8.4}  {e}", r.t_f / t0, r.t_f);
            }
        }
    }
    s
}

/// `cellc energy --exact`: the report for the chosen operations.
pub fn run(cell: &Cell, ops: &[OpId], grid: cellc::model::DpGrid, at: &[String]) -> CmdResult {
    let opts = ExactOptions::default();
    for &op in ops {
        let s = OperationScaling::new(cell, op, grid)
            .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, op)]))?;
        let curves = s
            .curves()
            .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, op)]))?;
        let ts = durations(cell, &curves, at)?;
        let name = cell.op(op).qualified_name();
        let rows =
            rows(&s, &curves, &ts, &opts).map_err(|e| CliError::message(format!("{name}: {e}")))?;
        let segments = s.exact_model(&opts).map(|m| m.segments()).unwrap_or(0);
        out::print(&table(&name, curves.t0, segments, &rows))?;
    }
    Ok(())
}
