//! The public datasets on the command line: `cellc solve FILE.xml [--instance N | --all]
//! [--json]` solves the instances of a dataset (`dataset.xsd`) and prints one row per instance.
//! A cyclic `.cell` file (`robot NAME: cyclic { … }`, docs/language.md) is solved the same way,
//! as a dataset of one instance; `cellc check` prints its summary ([`cyclic_summary`]).
//!
//! The table shows the true energy per cycle (the checker's, from the exact energy functions),
//! the MILP's objective (PWL energies), its best bound, the status, the gap and the solve time;
//! `--json` prints the same rows without the time (so the output is reproducible), with the
//! number of branch-and-bound nodes instead, and each instance's schedule activity by activity
//! (start, duration, location, power mode or movement, energy). A schedule the checker rejects fails the command.

use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use super::solve::Args;
use super::{CliError, CmdResult};
use crate::import::{Dataset, parse_dataset};
use crate::milp::SolveOptions;
use crate::model::PwlTolerance;
use crate::report::json::{self, Num};
use crate::schedule::cyclic::{self, CyclicError, CyclicOptions, CyclicResult};

/// Default time limit per instance, s, when none is given.
pub const DEFAULT_TIME_LIMIT: f64 = 60.0;

/// Schema name of `cellc solve FILE.xml --json`.
pub const SCHEMA: &str = "cellc-benchmark/1";

/// True when `path` names an XML dataset.
pub fn is_xml(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("xml"))
}

/// True when `path` names an XML dataset or a cyclic `.cell` file.
pub fn is_dataset(path: &Path) -> bool {
    is_xml(path) || crate::lower::is_cyclic(path)
}

/// Reads and parses a dataset file, or lowers a cyclic `.cell` file as a dataset of one
/// instance.
pub fn load_dataset(path: &Path) -> Result<Dataset, CliError> {
    if !is_xml(path) {
        return match crate::lower::load_any(path)? {
            crate::lower::AnyCell::Cyclic(cell, sources) => Ok(Dataset {
                name: None,
                desc: None,
                instances: vec![cell],
                operations: vec![Vec::new()],
                sources,
            }),
            crate::lower::AnyCell::Ordinary(..) => Err(CliError::message(format!(
                "{} is not a cyclic cell",
                path.display()
            ))),
        };
    }
    let text = crate::input::read_to_string(path)
        .map_err(|e| CliError::message(format!("cannot read {}: {e}", path.display())))?;
    parse_dataset(&path.display().to_string(), text)
        .map_err(|e| CliError::diagnostics(&e.sources, &e.diagnostics))
}

/// The summary `cellc check` prints for a cyclic `.cell` file.
pub fn cyclic_summary(path: &Path) -> Result<String, CliError> {
    let data = load_dataset(path)?;
    let mut s = String::new();
    for c in &data.instances {
        let count = |f: fn(&crate::model::cyclic::CyclicRobot) -> usize| -> usize {
            c.robots.iter().map(f).sum()
        };
        let pairs: usize = c.compatibility.iter().map(Vec::len).sum();
        let _ = writeln!(
            s,
            "{}: cyclic cell \"{}\" is valid: {}, {} ({}, {}), period {} s, {}, {} ({}), {}",
            path.display(),
            crate::report::printable(&c.name),
            plural(c.robots.len(), "robot"),
            plural(count(|r| r.statics.len() + r.dynamics.len()), "activity"),
            plural(count(|r| r.statics.len()), "stay"),
            plural(count(|r| r.dynamics.len()), "move"),
            c.cycle,
            plural(c.lags.len(), "time lag"),
            plural(c.compatibility.len(), "compatible group"),
            plural(pairs, "pair"),
            plural(c.collisions.len(), "collision"),
        );
        for r in &c.robots {
            let modes: Vec<&str> = r.modes.iter().map(|m| m.name.as_str()).collect();
            let _ = writeln!(
                s,
                "  robot {}  modes {}; {} ({}), {} ({}); last {}",
                r.name,
                modes.join(", "),
                plural(r.statics.len(), "stay"),
                plural(
                    r.statics.iter().map(|a| a.locations.len()).sum(),
                    "location"
                ),
                plural(r.dynamics.len(), "move"),
                plural(
                    r.dynamics.iter().map(|a| a.movements.len()).sum(),
                    "movement"
                ),
                // Unnamed (a dataset's activity): its id.
                r.statics.get(r.last).map_or_else(String::new, |a| a
                    .name
                    .clone()
                    .unwrap_or_else(|| format!("aid {}", a.id))),
            );
        }
    }
    Ok(s)
}

fn plural(n: usize, one: &str) -> String {
    let many = match one {
        "activity" => "activities".to_string(),
        _ => format!("{one}s"),
    };
    crate::report::plural(n, one, &many)
}

/// The instances `--instance N` / `--all` select (all by default).
pub fn selected(data: &Dataset, instance: Option<usize>) -> Result<Vec<usize>, CliError> {
    match instance {
        None => Ok((0..data.instances.len()).collect()),
        Some(n) if n < data.instances.len() => Ok(vec![n]),
        Some(n) => Err(CliError::Usage(format!(
            "--instance {n}: the dataset has {} instance(s), numbered from 0",
            data.instances.len()
        ))),
    }
}

/// One row of the benchmark table.
#[derive(Debug, Clone, Serialize)]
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
    pub status: String,
    /// Energy per cycle from the exact energy functions, J (`null` without a schedule).
    pub energy_j: Num,
    /// The MILP objective (PWL energies), J.
    pub objective_j: Num,
    /// Best proven bound of the MILP, J.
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
    #[serde(skip)]
    seconds: f64,
}

/// One point of the anytime trace in `--json`.
#[derive(Debug, Clone, Serialize)]
pub struct TraceRow {
    /// Time since the run started, s; only with `--timings` (it depends on the machine).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seconds: Option<Num>,
    /// Branch-and-bound nodes so far (does not).
    pub nodes: u64,
    /// The incumbent's MILP objective, J (`null`: none yet).
    pub objective_j: Num,
    /// The best proven bound on the MILP objective, J.
    pub bound_j: Num,
}

/// One activity of a schedule in `--json`.
#[derive(Debug, Clone, Serialize)]
pub struct Activity {
    /// The robot: its index in the row's `robot_names`.
    pub robot: usize,
    /// The dataset's activity id.
    pub aid: u32,
    /// The activity's name (a cyclic `.cell` file's `stay`/`move` name; the dataset's
    /// `<name>`, if any).
    pub name: Option<String>,
    /// `static` or `dynamic`.
    pub kind: &'static str,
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
    pub energy_j: Num,
}

/// The activities of `r`'s schedule, with the checker's energies.
fn activities(cell: &crate::model::cyclic::CyclicCell, r: &CyclicResult) -> Vec<Activity> {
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
                kind: "static",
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
                kind: "dynamic",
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

/// The document of `--json`.
#[derive(Debug, Clone, Serialize)]
pub struct Doc {
    /// [`SCHEMA`].
    pub schema: &'static str,
    /// The dataset file as given.
    pub file: String,
    /// One row per instance solved.
    pub instances: Vec<Row>,
}

fn row(data: &Dataset, k: usize, r: &CyclicResult, timings: bool) -> Row {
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
        status: r.status.as_str().to_string(),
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

/// An error of the scheduler placed at the dataset's element.
fn cyclic_error(data: &Dataset, e: CyclicError) -> CliError {
    use crate::diagnostic::Diagnostic;
    match e {
        CyclicError::NoMode { span, .. } | CyclicError::NotConvex { span, .. } => {
            CliError::diagnostics(&data.sources, &[Diagnostic::error(e.to_string(), span)])
        }
        CyclicError::Solver(s) => CliError::message(s.to_string()),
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
            r.status,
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

/// Options of a dataset solve from the command line.
fn options(args: &Args) -> Result<CyclicOptions, CliError> {
    let s = &args.solver;
    let solver = SolveOptions {
        time_limit: Some(s.time_limit.unwrap_or(DEFAULT_TIME_LIMIT)),
        gap: s.gap.unwrap_or(SolveOptions::default().gap),
        threads: super::solve::Threads::resolve(s.threads, Some(1)),
        seed: s.seed.unwrap_or(0),
        interrupt: Some(super::signal::interrupt()),
        ..SolveOptions::default()
    };
    solver.check().map_err(|e| CliError::Usage(e.to_string()))?;
    let tolerance = match args.pwl {
        Some(t) if t > 0.0 && t.is_finite() => PwlTolerance::Relative(t / 100.0),
        Some(t) => {
            return Err(CliError::Usage(format!(
                "--pwl {t}: give a positive percentage"
            )));
        }
        None => CyclicOptions::default().tolerance,
    };
    if args.segments == Some(0) {
        return Err(CliError::Usage(
            "--segments 0: give at least one segment".to_string(),
        ));
    }
    Ok(CyclicOptions {
        tolerance,
        segments: args.segments,
        solver,
        ..CyclicOptions::default()
    })
}

/// `--instance`, `--all`, `--pwl` and `--segments` on a `.cell` file: a usage error.
pub fn reject_dataset_flags(args: &Args) -> CmdResult {
    if args.instance.is_some() || args.all || args.pwl.is_some() || args.segments.is_some() {
        return Err(CliError::Usage(
            "--instance, --all, --pwl and --segments apply to a dataset (.xml) only".to_string(),
        ));
    }
    Ok(())
}

/// `cellc solve FILE.xml`.
pub fn solve_dataset(args: &Args) -> CmdResult {
    if args.cycle.is_some() || args.scaling.is_some() || args.out.is_some() {
        return Err(CliError::Usage(
            "--cycle, --scaling and --out do not apply to a dataset: its instances give the \
             period and the energy functions"
                .to_string(),
        ));
    }
    let started = std::time::Instant::now();
    let data = load_dataset(&args.file)?;
    let mut opts = options(args)?;
    let chosen = selected(&data, args.instance)?;
    let mut rows = Vec::new();
    let mut first = Vec::new();
    // A signal stops the solve in progress, which keeps its best schedule; the instances
    // solved so far and that one are printed, the rest are not started.
    let solving = super::signal::Solving::start();
    for (n, &k) in chosen.iter().enumerate() {
        if super::signal::received().is_some() {
            break;
        }
        // One instance: its time limit counts reading the file; several: each its own.
        opts.started = Some(if n == 0 && chosen.len() == 1 {
            started
        } else {
            std::time::Instant::now()
        });
        let line = super::progress::anytime_line(&format!("instance {k}"));
        let tell = |p: &cyclic::TracePoint| {
            if let Some(b) = &line {
                b.set_message(super::progress::anytime_message(p));
            }
        };
        let r = cyclic::solve_with(&data.instances[k], &opts, Some(&tell));
        if let Some(b) = &line {
            b.finish_and_clear();
        }
        let r = r.map_err(|e| cyclic_error(&data, e))?;
        rows.push(row(&data, k, &r, args.timings));
        first.push(r.first_schedule);
    }
    // A signal while the results are printed ends cellc after them, not halfway.
    if args.json {
        let doc = Doc {
            schema: SCHEMA,
            file: args.file.display().to_string(),
            instances: rows.clone(),
        };
        super::out::print(&json::to_text(&doc))?;
    } else {
        super::out::print(&table(&rows, &first))?;
    }
    drop(solving);
    if let Some(sig) = super::signal::received() {
        let any = rows.iter().any(|r| r.energy_j.rounded().is_some());
        return Err(CliError::Interrupted(sig, any));
    }
    let failed: Vec<String> = rows
        .iter()
        .filter_map(|r| {
            if r.energy_j.rounded().is_none() {
                Some(format!(
                    "instance {}: no schedule ({})",
                    r.instance, r.status
                ))
            } else if !r.violations.is_empty() {
                Some(format!(
                    "instance {}: the checker rejected the schedule: {}",
                    r.instance,
                    r.violations.join("; ")
                ))
            } else {
                None
            }
        })
        .collect();
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::message(failed.join("\nerror: ")))
    }
}
