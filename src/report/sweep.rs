//! The reports of `cellc sweep`: total energy per cycle against the cycle bound for the three
//! scalings, as a terminal table, `sweep.csv`, `sweep.json` ([`json::Sweep`]) and the plot
//! `sweep.svg` (paper Fig. 5).

use std::fmt::Write as _;

use super::json::{self, Num, PerScaling, SweepStatus};
use super::plot::{Dash, LineChart, Series};
use crate::model::Scaling;
use crate::schedule::MinCycle;

/// One point of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Bound as a fraction of the minimum.
    pub ratio: f64,
    /// Bound, s.
    pub bound: f64,
    /// True energy per scaling (none, linear, dynamic), J; `None` when it did not solve.
    pub energy: [Option<f64>; 3],
    /// Energy of the stationary process steps (`hold`) in each scaling's schedule, J: fixed
    /// durations and powers, so no scaling can change it; `None` when it did not solve.
    pub process: [Option<f64>; 3],
    /// Solver status per scaling.
    pub status: [SweepStatus; 3],
}

impl Point {
    /// Saving of scaling `j` against no scaling (column 0), percent of the no-scaling total.
    pub fn saving(&self, j: usize) -> Option<f64> {
        match (self.energy[0], self.energy[j]) {
            (Some(n), Some(e)) if n != 0.0 => Some(100.0 * (n - e) / n),
            _ => None,
        }
    }

    /// Saving of scaling `j` against no scaling on the energy scaling can change: the totals
    /// without the process steps' energy, percent.
    pub fn saving_without_process(&self, j: usize) -> Option<f64> {
        let net = |k: usize| Some(self.energy[k]? - self.process[k]?);
        match (net(0), net(j)) {
            (Some(n), Some(e)) if n != 0.0 => Some(100.0 * (n - e) / n),
            _ => None,
        }
    }

    /// Whether any schedule of this point has process energy.
    fn has_process(&self) -> bool {
        self.process.iter().any(|p| p.is_some_and(|p| p != 0.0))
    }
}

/// The three scalings in the sweep's column order.
pub const SCALINGS: [Scaling; 3] = [Scaling::None, Scaling::Linear, Scaling::Dynamic];

/// The terminal table: energy per scaling at each bound, and the savings against no scaling.
/// When the cell has process steps, also their energy and the savings without it (the part of
/// the energy that scaling can change).
pub fn table(cell: &str, minimum: &MinCycle, points: &[Point]) -> String {
    let process = points.iter().any(Point::has_process);
    let mut table = String::new();
    let _ = writeln!(table, "cell \"{cell}\": {}", super::minimum_text(minimum));
    let _ = write!(
        table,
        "{:>7}  {:>10}  {:>12}  {:>12}  {:>12}  {:>9}  {:>9}",
        "bound", "cycle s", "none J", "linear J", "dynamic J", "lin sav", "dyn sav"
    );
    if process {
        let _ = write!(
            table,
            "  {:>10}  {:>9}  {:>9}",
            "process J", "lin sav*", "dyn sav*"
        );
    }
    table.push('\n');
    let pct = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:.2} %"));
    for p in points {
        let _ = write!(
            table,
            "{:>6.1}%  {:>10.3}  {:>12}  {:>12}  {:>12}  {:>9}  {:>9}",
            100.0 * p.ratio,
            p.bound,
            cell_text(p.energy[0]),
            cell_text(p.energy[1]),
            cell_text(p.energy[2]),
            pct(p.saving(1)),
            pct(p.saving(2))
        );
        if process {
            let _ = write!(
                table,
                "  {:>10}  {:>9}  {:>9}",
                cell_text(p.process[0]),
                pct(p.saving_without_process(1)),
                pct(p.saving_without_process(2))
            );
        }
        table.push('\n');
    }
    if process {
        let _ = writeln!(
            table,
            "* savings without the process steps' energy, which no scaling changes"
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
pub fn document(cell: &str, minimum: &MinCycle, points: &[Point]) -> json::Sweep {
    json::Sweep {
        cell: cell.to_string(),
        minimum_s: Num(minimum.seconds),
        minimum_bound_s: Num(minimum.bound),
        minimum_status: minimum.status,
        points: (points.iter())
            .map(|p| json::SweepPoint {
                bound_s: Num(p.bound),
                energy_j: per_scaling(p.energy.map(|e| e.map(Num))),
                process_energy_j: per_scaling(p.process.map(|e| e.map(Num))),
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
