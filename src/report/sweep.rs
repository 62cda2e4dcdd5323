//! The reports of `cellc sweep`: total energy per cycle against the cycle bound for the three
//! scalings, as a terminal table, `sweep.csv`, `sweep.json` ([`json::Sweep`]) and the plot
//! `sweep.svg` (paper Fig. 5).

use std::fmt::Write as _;

use super::json::{self, Num, PerScaling, SweepStatus};
use super::plot::{Dash, LineChart, Series};
use crate::model::Scaling;

/// One point of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Bound as a fraction of the minimum.
    pub ratio: f64,
    /// Bound, s.
    pub bound: f64,
    /// True energy per scaling (none, linear, dynamic), J; `None` when it did not solve.
    pub energy: [Option<f64>; 3],
    /// Solver status per scaling.
    pub status: [SweepStatus; 3],
}

/// The three scalings in the sweep's column order.
pub const SCALINGS: [Scaling; 3] = [Scaling::None, Scaling::Linear, Scaling::Dynamic];

/// The terminal table: energy per scaling at each bound, and the savings against no scaling.
pub fn table(cell: &str, minimum: f64, points: &[Point]) -> String {
    let mut table = String::new();
    let _ = writeln!(table, "cell \"{cell}\": minimum cycle time {minimum:.3} s");
    let _ = writeln!(
        table,
        "{:>7}  {:>10}  {:>12}  {:>12}  {:>12}  {:>9}  {:>9}",
        "bound", "cycle s", "none J", "linear J", "dynamic J", "lin sav", "dyn sav"
    );
    for p in points {
        let sav = |e: Option<f64>| match (p.energy[0], e) {
            (Some(n), Some(e)) if n != 0.0 => format!("{:.2} %", 100.0 * (n - e) / n),
            _ => "-".into(),
        };
        let _ = writeln!(
            table,
            "{:>6.1}%  {:>10.3}  {:>12}  {:>12}  {:>12}  {:>9}  {:>9}",
            100.0 * p.ratio,
            p.bound,
            cell_text(p.energy[0]),
            cell_text(p.energy[1]),
            cell_text(p.energy[2]),
            sav(p.energy[1]),
            sav(p.energy[2])
        );
    }
    table
}

/// `sweep.csv`: `ratio,bound_s,none_J,linear_J,dynamic_J`, an empty cell where a scaling did not
/// solve.
pub fn csv(points: &[Point]) -> String {
    let mut csv = String::from("ratio,bound_s,none_J,linear_J,dynamic_J\n");
    for p in points {
        let f = |e: Option<f64>| e.map_or(String::new(), |v| format!("{v}"));
        let _ = writeln!(
            csv,
            "{},{},{},{},{}",
            p.ratio,
            p.bound,
            f(p.energy[0]),
            f(p.energy[1]),
            f(p.energy[2])
        );
    }
    csv
}

fn cell_text(x: Option<f64>) -> String {
    x.map_or("-".into(), |v| format!("{v:.3}"))
}

/// The plot: energy against cycle time, one line per scaling (dashed: none, dotted: linear,
/// solid: dynamic, as in the paper's Fig. 5), drawn by the shared [`LineChart`].
pub fn plot_svg(title: &str, points: &[Point]) -> String {
    let dashes = [Dash::Dashed, Dash::Dotted, Dash::Solid];
    let series = SCALINGS
        .iter()
        .enumerate()
        .map(|(j, &s)| Series {
            name: format!("{} scaling", s.name()),
            points: points
                .iter()
                .map(|p| (p.bound, p.energy[j].unwrap_or(f64::NAN)))
                .collect(),
            dash: dashes[j],
        })
        .collect();
    LineChart {
        title: title.to_string(),
        x_label: "cycle time [s]".into(),
        y_label: "energy per cycle [J]".into(),
        series,
        log_y: false,
    }
    .to_svg()
}

/// The sweep as `sweep.json`.
pub fn document(cell: &str, minimum: f64, points: &[Point]) -> json::Sweep {
    json::Sweep {
        cell: cell.to_string(),
        minimum_s: Num(minimum),
        points: (points.iter())
            .map(|p| json::SweepPoint {
                bound_s: Num(p.bound),
                energy_j: per_scaling(p.energy.map(|e| e.map(Num))),
                ratio: Num(p.ratio),
                status: per_scaling(p.status),
            })
            .collect(),
        schema: json::SWEEP_SCHEMA.to_string(),
    }
}

/// Values in [`SCALINGS`] order, per scaling.
fn per_scaling<T: Copy>(v: [T; 3]) -> PerScaling<T> {
    PerScaling {
        none: v[0],
        linear: v[1],
        dynamic: v[2],
    }
}
