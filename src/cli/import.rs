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

use super::solve::Args;
use super::{CliError, CmdResult};
use cellc::PipelineError;
use cellc::SolveOptions;
use cellc::model::PwlTolerance;
use cellc::report::benchmark::{Doc, SCHEMA, table};
use cellc::report::json;
use cellc::{CyclicError, CyclicOptions};
use cellc::{Dataset, parse_dataset};

/// Default time limit per instance, s, when none is given.
pub const DEFAULT_TIME_LIMIT: f64 = 60.0;

/// True when `path` names an XML dataset.
pub fn is_xml(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("xml"))
}

/// True when `path` names an XML dataset or a cyclic `.cell` file.
pub fn is_dataset(path: &Path) -> bool {
    is_xml(path) || cellc::is_cyclic(path)
}

/// Reads and parses a dataset file, or lowers a cyclic `.cell` file as a dataset of one
/// instance.
pub fn load_dataset(path: &Path) -> Result<Dataset, CliError> {
    if !is_xml(path) {
        return match cellc::load_any(path)? {
            cellc::AnyCell::Cyclic(cell, sources) => Ok(Dataset {
                name: None,
                desc: None,
                instances: vec![cell],
                operations: vec![Vec::new()],
                sources,
            }),
            cellc::AnyCell::Ordinary(..) => Err(CliError::message(format!(
                "{} is not a cyclic cell",
                path.display()
            ))),
        };
    }
    let text = cellc::read_input_to_string(path)
        .map_err(|e| CliError::message(format!("cannot read {}: {e}", path.display())))?;
    parse_dataset(&path.display().to_string(), text)
        .map_err(|e| CliError::diagnostics(&e.sources, &e.diagnostics))
}

/// The summary `cellc check` prints for a cyclic `.cell` file.
pub fn cyclic_summary(path: &Path) -> Result<String, CliError> {
    let data = load_dataset(path)?;
    let mut s = String::new();
    for c in &data.instances {
        let count = |f: fn(&cellc::model::cyclic::CyclicRobot) -> usize| -> usize {
            c.robots.iter().map(f).sum()
        };
        let pairs: usize = c.compatibility.iter().map(Vec::len).sum();
        let _ = writeln!(
            s,
            "{}: cyclic cell \"{}\" is valid: {}, {} ({}, {}), period {} s, {}, {} ({}), {}",
            path.display(),
            cellc::report::printable(&c.name),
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
    cellc::report::plural(n, one, &many)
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

/// An error of the scheduler placed at the dataset's element.
fn cyclic_error(data: &Dataset, e: PipelineError) -> CliError {
    use cellc::Diagnostic;
    let PipelineError::Cyclic(e) = e else {
        return CliError::message(e.to_string());
    };
    match e {
        CyclicError::NoMode { span, .. } | CyclicError::NotConvex { span, .. } => {
            CliError::diagnostics(&data.sources, &[Diagnostic::error(e.to_string(), span)])
        }
        CyclicError::Solver(s) => CliError::message(s.to_string()),
    }
}

/// Options of a dataset solve from the command line.
fn options(args: &Args) -> Result<CyclicOptions, CliError> {
    let s = &args.solver;
    let solver = SolveOptions {
        time_limit: Some(s.time_limit.unwrap_or(DEFAULT_TIME_LIMIT)),
        gap: s.gap.unwrap_or(SolveOptions::default().gap),
        threads: super::solve::Threads::resolve(s.threads, Some(1)),
        seed: s.seed.unwrap_or(0),
        max_nodes: s.node_limit,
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
        let tell = |p: &cellc::TracePoint| {
            if let Some(b) = &line {
                b.set_message(super::progress::anytime_message(p));
            }
        };
        let r = cellc::solve_instance(&data, k, &opts, args.timings, Some(&tell));
        if let Some(b) = &line {
            b.finish_and_clear();
        }
        let (row, first_schedule) = r.map_err(|e| cyclic_error(&data, e))?;
        rows.push(row);
        first.push(first_schedule);
    }
    // A signal while the results are printed ends cellc after them, not halfway.
    if args.json {
        let doc = Doc {
            schema: SCHEMA.to_string(),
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
                    r.instance,
                    r.status.as_str()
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
