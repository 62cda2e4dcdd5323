//! `cellc study FILE --op NAME [--csv] [--plot study.svg]`: convergence of the DP grid (paper
//! Fig. 6).
//!
//! In: a .cell file, one motion operation, the base grid (the cell's, or overrides). Out: for
//! each grid axis — N_ν; N_τ with N_t scaled along (as in the paper); N_t — the error of
//! E*(·) at ¼, ½, 1 and 2 times the base value against a benchmark run at 4 times the base on
//! that axis: normalised RMS error (RMS of the difference over the mean benchmark energy) and
//! largest relative error, both on 101 durations from T0 to stretch·T0. A table on stdout, CSV
//! with `--csv`, an SVG chart with `--plot`.

use super::energy::GridArgs;
use super::find_op;
use super::out;
use super::{CliError, CmdResult};
use cellc::model::DpGrid;
use cellc::report::plot::{Dash, LineChart, Series};
use cellc::scaling::{EnergyCurves, OperationScaling};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `cellc study`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// The operation (`robot.op`, or `op` when unique).
    #[arg(long)]
    pub op: String,
    /// Print the results as CSV.
    #[arg(long)]
    pub csv: bool,
    /// Write an SVG chart of the errors.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Base grid overrides.
    #[command(flatten)]
    pub grid: GridArgs,
}

/// Which grid axis a study row varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// N_ν alone.
    Nu,
    /// N_τ, with N_t scaled by the same factor.
    Tau,
    /// N_t alone.
    T,
}

impl Axis {
    /// Label for tables.
    pub fn name(self) -> &'static str {
        match self {
            Axis::Nu => "N_nu",
            Axis::Tau => "N_tau (N_t along)",
            Axis::T => "N_t",
        }
    }

    /// `base` with this axis multiplied by `f`.
    pub fn scale(self, base: DpGrid, f: f64) -> DpGrid {
        let s = |n: usize, min: usize| ((n as f64 * f).round() as usize).max(min);
        match self {
            Axis::Nu => DpGrid {
                n_nu: s(base.n_nu, 3),
                ..base
            },
            Axis::Tau => DpGrid {
                n_tau: s(base.n_tau, 2),
                n_t: s(base.n_t, 3),
                ..base
            },
            Axis::T => DpGrid {
                n_t: s(base.n_t, 3),
                ..base
            },
        }
    }
}

/// One row of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Axis varied.
    pub axis: Axis,
    /// The grid of this run.
    pub grid: DpGrid,
    /// The benchmark grid.
    pub bench: DpGrid,
    /// Normalised RMS error.
    pub nrmse: f64,
    /// Largest relative error.
    pub max_rel: f64,
    /// Wall time of the run, s.
    pub seconds: f64,
}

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
            super::energy::at(c, &c.dynamic, t),
            super::energy::at(bench, &bench.dynamic, t),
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

fn run_grid(
    cell: &cellc::model::Cell,
    op: cellc::model::OpId,
    grid: DpGrid,
) -> Result<(EnergyCurves, f64), CliError> {
    let start = std::time::Instant::now();
    let s = OperationScaling::with_method(cell, op, grid, cellc::model::EnergyMethod::Dp)
        .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, op)]))?;
    let c = s
        .curves()
        .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, op)]))?;
    Ok((c, start.elapsed().as_secs_f64()))
}

/// The study's factors of the base grid, and the benchmark's.
pub const FACTORS: [f64; 4] = [0.25, 0.5, 1.0, 2.0];
/// Benchmark factor.
pub const BENCH: f64 = 4.0;

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    if let Some(p) = &args.plot {
        super::outdir::check_file(p)?;
    }
    let cell = super::load_cell(&args.file)?;
    let base = args.grid.apply(cell.settings.dp)?;
    let op = find_op(&cell, &args.op)?;
    let name = cell.op(op).qualified_name();
    let axes = [Axis::Nu, Axis::Tau, Axis::T];
    let bar =
        super::progress::progress_bar(true, (axes.len() * (FACTORS.len() + 1)) as u64, "study");
    let mut rows = Vec::new();
    for axis in axes {
        let bench_grid = axis.scale(base, BENCH);
        let (bench, _) = run_grid(&cell, op, bench_grid)?;
        if let Some(b) = &bar {
            b.inc(1);
        }
        for f in FACTORS {
            let grid = axis.scale(base, f);
            let (c, seconds) = run_grid(&cell, op, grid)?;
            let (nrmse, max_rel) = errors(&c, &bench);
            rows.push(Row {
                axis,
                grid,
                bench: bench_grid,
                nrmse,
                max_rel,
                seconds,
            });
            if let Some(b) = &bar {
                b.inc(1);
            }
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if args.csv {
        let mut s = String::from(
            "axis,n_tau,n_nu,n_t,bench_n_tau,bench_n_nu,bench_n_t,nrmse,max_rel,seconds\n",
        );
        for r in &rows {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{:.6},{:.6},{:.4}",
                match r.axis {
                    Axis::Nu => "nu",
                    Axis::Tau => "tau",
                    Axis::T => "t",
                },
                r.grid.n_tau,
                r.grid.n_nu,
                r.grid.n_t,
                r.bench.n_tau,
                r.bench.n_nu,
                r.bench.n_t,
                r.nrmse,
                r.max_rel,
                r.seconds
            );
        }
        out::print(&s)?;
    } else {
        out::println(&format!(
            "{name}: error of E*(t_f) on [T0, {}·T0] against a run at {BENCH}x the base on each axis",
            base.stretch
        ))?;
        out::println(&format!(
            "  {:<18} {:>6} {:>6} {:>6}   {:>18} {:>8} {:>9} {:>8}",
            "varied", "N_tau", "N_nu", "N_t", "benchmark", "NRMSE", "max rel", "time"
        ))?;
        for r in &rows {
            out::println(&format!(
                "  {:<18} {:>6} {:>6} {:>6}   {:>18} {:>7.3}% {:>8.3}% {:>7.3}s",
                r.axis.name(),
                r.grid.n_tau,
                r.grid.n_nu,
                r.grid.n_t,
                format!("{}/{}/{}", r.bench.n_tau, r.bench.n_nu, r.bench.n_t),
                100.0 * r.nrmse,
                100.0 * r.max_rel,
                r.seconds
            ))?;
        }
    }
    if let Some(path) = &args.plot {
        let series = axes
            .iter()
            .zip([Dash::Dotted, Dash::Solid, Dash::Dashed])
            .map(|(&axis, dash)| Series {
                name: format!("varied {}", axis.name()),
                points: rows
                    .iter()
                    .filter(|r| r.axis == axis)
                    .zip(FACTORS)
                    .map(|(r, f)| (f, 100.0 * r.nrmse))
                    .collect(),
                dash,
            })
            .collect();
        let chart = LineChart {
            title: format!("DP grid convergence, {name}"),
            x_label: "grid size / base grid".into(),
            y_label: "normalised RMS error [%]".into(),
            series,
            log_y: true,
        };
        cellc::report::write_atomic(path, chart.to_svg().as_bytes())
            .map_err(|e| CliError::message(format!("cannot write `{}`: {e}", path.display())))?;
    }
    Ok(())
}
