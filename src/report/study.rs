//! The renderings of the DP grid study (`cellc study`, paper Fig. 6): a table, CSV and a chart.

use std::fmt::Write as _;

use super::plot::{Dash, LineChart, Series};
use crate::model::DpGrid;
use crate::pipeline::{Axis, BENCH, FACTORS, StudyRow};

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
