//! `cellc sweep FILE [--from 100%] [--to 150%] [--step 5%] [--out DIR] [--json]`: total energy
//! per cycle against the cycle bound for the three scalings (paper Fig. 5).
//!
//! The minimum cycle time is computed once (every duration at T0, the same for all scalings);
//! then, for each bound `ratio × minimum`, the least-energy schedule under each scaling, checked.
//! Prints a table; `--out DIR` writes `sweep.csv`, `sweep.json` and `sweep.svg` (the plot).

use std::fmt::Write as _;
use std::path::PathBuf;

use super::solve::{SolverArgs, inputs, motion_curves, sched_err};
use super::{CliError, CmdResult};
use crate::model::Scaling;
use crate::report::json::{self, Num, PerScaling, SweepStatus};
use crate::report::plot::{Dash, LineChart, Series};
use crate::report::write_atomic;
use crate::schedule;

/// Arguments of `cellc sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// First bound, percent of the minimum cycle time.
    #[arg(long, default_value = "100%")]
    pub from: String,
    /// Last bound, percent of the minimum cycle time.
    #[arg(long, default_value = "150%")]
    pub to: String,
    /// Step, percent of the minimum cycle time.
    #[arg(long, default_value = "5%")]
    pub step: String,
    /// Directory for sweep.csv, sweep.json and sweep.svg.
    #[arg(long, short = 'o', value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the sweep as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Solver limits.
    #[command(flatten)]
    pub solver: SolverArgs,
}

fn percent(t: &str) -> Result<f64, CliError> {
    let s = t.trim().trim_end_matches('%').trim();
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v / 100.0),
        _ => Err(CliError::Usage(format!(
            "invalid percentage `{t}` (write e.g. `105%`)"
        ))),
    }
}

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

/// Runs the sweep and returns the minimum cycle time and the points.
pub fn sweep(args: &Args) -> Result<(crate::model::Cell, f64, Vec<Point>), CliError> {
    let (from, to, step) = (
        percent(&args.from)?,
        percent(&args.to)?,
        percent(&args.step)?,
    );
    if to < from {
        return Err(CliError::Usage("--to must not be below --from".into()));
    }
    let cell = super::load_cell(&args.file)?;
    let opts = args.solver.options(&cell)?;
    let curves = motion_curves(&cell)?;
    let inps = SCALINGS
        .iter()
        .map(|&s| inputs(&cell, &curves, s))
        .collect::<Result<Vec<_>, _>>()?;
    let mc = schedule::min_cycle(&cell, &inps[0], &opts).map_err(|e| sched_err(&cell, &e))?;
    let n = ((to - from) / step + 1e-9).floor() as usize + 1;
    let bar = indicatif::ProgressBar::new((n * 3) as u64);
    let mut points = Vec::with_capacity(n);
    for k in 0..n {
        let ratio = from + step * k as f64;
        let bound = ratio * mc.seconds;
        let mut energy = [None; 3];
        let mut status = [SweepStatus::Infeasible; 3];
        for (j, inp) in inps.iter().enumerate() {
            match schedule::solve_at(&cell, inp, bound, &mc, &opts) {
                Ok(s) => {
                    energy[j] = Some(s.check.energy.total);
                    status[j] = if s.check.ok() {
                        SweepStatus::Solved(s.status)
                    } else {
                        SweepStatus::CheckFailed
                    };
                }
                Err(schedule::ScheduleError::BelowMinimum { .. }) => {
                    status[j] = SweepStatus::Infeasible
                }
                Err(e) => return Err(sched_err(&cell, &e)),
            }
            bar.inc(1);
        }
        points.push(Point {
            ratio,
            bound,
            energy,
            status,
        });
    }
    bar.finish_and_clear();
    Ok((cell, mc.seconds, points))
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

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let (cell, min, points) = sweep(args)?;
    let mut table = String::new();
    let _ = writeln!(
        table,
        "cell \"{}\": minimum cycle time {min:.3} s",
        cell.name
    );
    let _ = writeln!(
        table,
        "{:>7}  {:>10}  {:>12}  {:>12}  {:>12}  {:>9}  {:>9}",
        "bound", "cycle s", "none J", "linear J", "dynamic J", "lin sav", "dyn sav"
    );
    for p in &points {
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
    let json_text = json::to_text(&document(&cell.name, min, &points));
    if args.json {
        print!("{json_text}");
    } else {
        print!("{table}");
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::message(format!("cannot create {}: {e}", dir.display())))?;
        let mut csv = String::from("ratio,bound_s,none_J,linear_J,dynamic_J\n");
        for p in &points {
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
        let title = format!("{}: energy per cycle against cycle time", cell.name);
        for (name, bytes) in [
            ("sweep.csv", csv.into_bytes()),
            ("sweep.json", json_text.into_bytes()),
            ("sweep.svg", plot_svg(&title, &points).into_bytes()),
        ] {
            let path = dir.join(name);
            write_atomic(&path, &bytes)
                .map_err(|e| CliError::message(format!("cannot write {}: {e}", path.display())))?;
        }
        if !args.json {
            println!("wrote {}", dir.display());
        }
    }
    Ok(())
}
