//! The renderings of the DP grid study (`cellc study`, paper Fig. 6): a table, CSV and a chart.

use std::fmt::Write as _;

use super::plot::{Dash, LineChart, Series};
use crate::model::DpGrid;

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
pub struct StudyRow {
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

/// The study's factors of the base grid, and the benchmark's.
pub const FACTORS: [f64; 4] = [0.25, 0.5, 1.0, 2.0];

/// Benchmark factor.
pub const BENCH: f64 = 4.0;

/// The CSV of the study's rows.
pub fn study_csv(rows: &[StudyRow]) -> String {
    let mut s = String::from(
        "axis,n_tau,n_nu,n_t,bench_n_tau,bench_n_nu,bench_n_t,nrmse,max_rel,seconds\n",
    );
    for r in rows {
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
    s
}

/// The table of the study of `name` around the grid `base`.
pub fn study_table(name: &str, base: DpGrid, rows: &[StudyRow]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{name}: error of E*(t_f) on [T0, {}·T0] against a run at {BENCH}x the base on each axis",
        base.stretch
    );
    let _ = writeln!(
        s,
        "  {:<18} {:>6} {:>6} {:>6}   {:>18} {:>8} {:>9} {:>8}",
        "varied", "N_tau", "N_nu", "N_t", "benchmark", "NRMSE", "max rel", "time"
    );
    for r in rows {
        let _ = writeln!(
            s,
            "  {:<18} {:>6} {:>6} {:>6}   {:>18} {:>7.3}% {:>8.3}% {:>7.3}s",
            r.axis.name(),
            r.grid.n_tau,
            r.grid.n_nu,
            r.grid.n_t,
            format!("{}/{}/{}", r.bench.n_tau, r.bench.n_nu, r.bench.n_t),
            100.0 * r.nrmse,
            100.0 * r.max_rel,
            r.seconds
        );
    }
    s
}

/// The chart of the normalised RMS error against the grid factor, one line per axis.
pub fn study_chart(name: &str, rows: &[StudyRow]) -> LineChart {
    let axes = [Axis::Nu, Axis::Tau, Axis::T];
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
    LineChart {
        title: format!("DP grid convergence, {name}"),
        x_label: "grid size / base grid".into(),
        y_label: "normalised RMS error [%]".into(),
        series,
        log_y: true,
    }
}
