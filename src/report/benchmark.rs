//! The benchmark document of `cellc solve DATASET.xml --json` (schema `cellc-benchmark/1`,
//! described in `docs/results-schema.md`): one [`Row`] per instance with its schedule activity
//! by activity and the anytime trace, and the table the command prints. Like the other
//! documents, the schema is these types: serde writes them and tests read them back.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use super::json::Num;
use crate::import::Dataset;
use crate::milp::SolveStatus;
use crate::model::cyclic::CyclicCell;
use crate::schedule::cyclic::CyclicResult;

/// Schema name of `cellc solve FILE.xml --json`.
pub const SCHEMA: &str = "cellc-benchmark/1";

/// Whether an activity is a stay at a location or a movement between two.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActivityKind {
    /// A static activity: the robot stays at one of its locations in one power mode.
    Static,
    /// A dynamic activity: the robot moves between two locations along one movement.
    Dynamic,
}

/// The document of `cellc solve DATASET.xml --json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Doc {
    /// [`SCHEMA`].
    pub schema: String,
    /// The dataset file as given.
    pub file: String,
    /// One row per instance solved.
    pub instances: Vec<Row>,
}

/// One row of the benchmark table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Index of the instance in the file.
    pub instance: usize,
    /// Its name.
    pub name: String,
    /// Robots.
    pub robots: usize,
    /// Activities (static and dynamic).
    pub activities: usize,
    /// The period, s.
    pub cycle_s: Num,
    /// How the solve ended.
    pub status: SolveStatus,
    /// Energy per cycle from the exact energy functions, J (`null` without a schedule).
    #[serde(rename = "energy_J")]
    pub energy_j: Num,
    /// The MILP objective (PWL energies), J.
    #[serde(rename = "objective_J")]
    pub objective_j: Num,
    /// Best proven bound of the MILP, J.
    #[serde(rename = "bound_J")]
    pub bound_j: Num,
    /// Relative gap.
    pub gap: Num,
    /// Worst relative error of a movement's PWL.
    pub pwl_error: Num,
    /// Branch-and-bound nodes.
    pub nodes: u64,
    /// Columns, integer columns, rows.
    pub size: [usize; 3],
    /// The checker's findings (empty: valid).
    pub violations: Vec<String>,
    /// Whether the anytime solver for large cells ran (docs/scheduling.md, "Large cyclic
    /// cells"); else the MILP was solved whole.
    pub anytime: bool,
    /// When the first schedule was found, s since the run started (`null`: none); only with
    /// `--timings` (it depends on the machine).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_schedule_s: Option<Num>,
    /// The incumbent and the bound over the run, a point at each improvement.
    pub trace: Vec<TraceRow>,
    /// The robots' names, in the dataset's order: [`Activity::robot`] indexes them (a name is
    /// written once, not once per activity).
    pub robot_names: Vec<String>,
    /// Per robot, its power modes' names: [`Activity::mode`] indexes them.
    pub modes: Vec<Vec<String>>,
    /// The schedule, activity by activity (robot by robot, static activities first); empty
    /// without one.
    pub schedule: Vec<Activity>,
    /// Wall-clock time of the solve, s (not written: it depends on the machine).
    #[serde(skip)]
    pub seconds: f64,
}

/// One point of the anytime trace in `--json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceRow {
    /// Time since the run started, s; only with `--timings` (it depends on the machine).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seconds: Option<Num>,
    /// Branch-and-bound nodes so far (does not).
    pub nodes: u64,
    /// The incumbent's MILP objective, J (`null`: none yet).
    #[serde(rename = "objective_J")]
    pub objective_j: Num,
    /// The best proven bound on the MILP objective, J.
    #[serde(rename = "bound_J")]
    pub bound_j: Num,
}

/// One activity of a schedule in `--json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Activity {
    /// The robot: its index in the row's `robot_names`.
    pub robot: usize,
    /// The dataset's activity id.
    pub aid: u32,
    /// The activity's name (a cyclic `.cell` file's `stay`/`move` name; the dataset's
    /// `<name>`, if any).
    pub name: Option<String>,
    /// `static` or `dynamic`.
    pub kind: ActivityKind,
    /// Start, s (robot 0's cycle is [0, C]).
    pub start_s: Num,
    /// Duration, s.
    pub duration_s: Num,
    /// Static: the chosen location's `lid`.
    pub lid: Option<u32>,
    /// Static: the chosen power mode, its index in the row's `modes[robot]`.
    pub mode: Option<usize>,
    /// Dynamic: the chosen movement's `mid` (`null`: not performed).
    pub mid: Option<u32>,
    /// Energy from the exact functions, J.
    #[serde(rename = "energy_J")]
    pub energy_j: Num,
}

/// The activities of `r`'s schedule, with the checker's energies.
fn activities(cell: &CyclicCell, r: &CyclicResult) -> Vec<Activity> {
    let (Some(s), Some(c)) = (&r.schedule, &r.check) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (k, robot) in cell.robots.iter().enumerate() {
        for (i, a) in robot.statics.iter().enumerate() {
            let ch = s.statics[k][i];
            out.push(Activity {
                robot: k,
                aid: a.id,
                name: a.name.clone(),
                kind: ActivityKind::Static,
                start_s: Num(ch.start),
                duration_s: Num(ch.duration),
                lid: a.locations.get(ch.location).map(|l| l.id),
                mode: (ch.mode < robot.modes.len()).then_some(ch.mode),
                mid: None,
                energy_j: Num(c.per_static[k][i]),
            });
        }
        for (i, a) in robot.dynamics.iter().enumerate() {
            let ch = s.dynamics[k][i];
            out.push(Activity {
                robot: k,
                aid: a.id,
                name: a.name.clone(),
                kind: ActivityKind::Dynamic,
                start_s: Num(ch.start),
                duration_s: Num(ch.duration),
                lid: None,
                mode: None,
                mid: ch.movement.and_then(|m| a.movements.get(m)).map(|m| m.id),
                energy_j: Num(c.per_dynamic[k][i]),
            });
        }
    }
    out
}

/// The row of instance `k` of `data` solved as `r`; `timings` adds the machine-dependent times.
pub fn row(data: &Dataset, k: usize, r: &CyclicResult, timings: bool) -> Row {
    let cell = &data.instances[k];
    let check = r.check.as_ref();
    Row {
        instance: k,
        name: cell.name.clone(),
        robots: cell.robots.len(),
        activities: cell
            .robots
            .iter()
            .map(|x| x.statics.len() + x.dynamics.len())
            .sum(),
        cycle_s: Num(cell.cycle),
        status: r.status,
        energy_j: Num(check.map_or(f64::NAN, |c| c.energy)),
        objective_j: Num(r.objective),
        bound_j: Num(r.bound),
        gap: Num(r.gap),
        pwl_error: Num(r.pwl_error),
        nodes: r.nodes,
        size: [r.size.0, r.size.1, r.size.2],
        violations: check.map(|c| c.violations.clone()).unwrap_or_default(),
        anytime: r.anytime,
        first_schedule_s: timings.then(|| Num(r.first_schedule.unwrap_or(f64::NAN))),
        trace: r
            .trace
            .iter()
            .map(|p| TraceRow {
                seconds: timings.then_some(Num(p.seconds)),
                nodes: p.nodes,
                objective_j: Num(p.objective),
                bound_j: Num(p.bound),
            })
            .collect(),
        robot_names: cell.robots.iter().map(|x| x.name.clone()).collect(),
        modes: (cell.robots.iter())
            .map(|x| x.modes.iter().map(|m| m.name.clone()).collect())
            .collect(),
        schedule: activities(cell, r),
        seconds: r.seconds,
    }
}

/// The table as printed.
pub fn table(rows: &[Row], first: &[Option<f64>]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:>3}  {:<24} {:>3} {:>4} {:>9}  {:>14} {:>14} {:>14}  {:<12} {:>8} {:>8} {:>8}  check",
        "#",
        "instance",
        "rob",
        "act",
        "cycle s",
        "energy J",
        "PWL obj J",
        "bound J",
        "status",
        "gap %",
        "first s",
        "time s"
    );
    for (n, r) in rows.iter().enumerate() {
        let f = |x: Num, p: usize| match x.rounded() {
            Some(v) => format!("{v:.p$}"),
            None => "-".to_string(),
        };
        let gap = match r.gap.rounded() {
            Some(g) if r.energy_j.rounded().is_some() => format!("{:.3}", 100.0 * g),
            _ => "-".to_string(),
        };
        let name: String = r.name.chars().take(24).collect();
        let _ = writeln!(
            s,
            "{:>3}  {:<24} {:>3} {:>4} {:>9}  {:>14} {:>14} {:>14}  {:<12} {:>8} {:>8} {:>8.2}  {}",
            r.instance,
            name,
            r.robots,
            r.activities,
            f(r.cycle_s, 3),
            f(r.energy_j, 2),
            f(r.objective_j, 2),
            f(r.bound_j, 2),
            r.status.as_str(),
            gap,
            f(Num(first.get(n).copied().flatten().unwrap_or(f64::NAN)), 2),
            r.seconds,
            match (r.energy_j.rounded(), r.violations.is_empty()) {
                (None, _) => "-",
                (Some(_), true) => "ok",
                (Some(_), false) => "FAILED",
            }
        );
    }
    s
}
