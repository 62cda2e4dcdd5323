//! `cellc check FILE...`: parse and lower each file, print a short summary of each valid cell.
//!
//! In: paths. Out: on stdout one summary per valid cell (robots with joint counts, operations
//! per robot, zones, precedences, the cycle bound); diagnostics on stderr; exit 1 if any file
//! is invalid.

use std::fmt::Write as _;
use std::io::Write as _;

use super::{CliError, CmdResult};
use crate::model::{Cell, CycleBound, Node, OperationKind, RobotSource};

/// Arguments of `cellc check`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell files to check.
    #[arg(required = true)]
    pub files: Vec<std::path::PathBuf>,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let mut failed = Vec::new();
    for path in &args.files {
        match super::load_cell(path) {
            // A closed stdout (`cellc check … | head`) is not an error of the cell.
            Ok(cell) => {
                let _ = std::io::stdout()
                    .lock()
                    .write_all(summary(&cell).as_bytes());
            }
            Err(e @ (CliError::Diagnostics { .. } | CliError::Message(_))) => failed.push(e),
            Err(e) => return Err(e),
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::All(failed))
    }
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// The summary `cellc check` prints for a valid cell (deterministic text).
pub fn summary(cell: &Cell) -> String {
    let mut s = String::new();
    let main = cell
        .sources
        .files
        .first()
        .map(|f| f.name.clone())
        .unwrap_or_default();
    let _ = writeln!(
        s,
        "{main}: cell \"{}\" is valid: {}, {}, {}, {}, {}",
        cell.name,
        plural(cell.robots.len(), "robot", "robots"),
        plural(cell.tasks.len(), "task", "tasks"),
        plural(cell.operations.len(), "operation", "operations"),
        plural(cell.zones.len(), "zone", "zones"),
        plural(cell.precedences.len(), "precedence", "precedences"),
    );
    let width = cell.robots.iter().map(|r| r.name.len()).max().unwrap_or(0);
    for (i, r) in cell.robots.iter().enumerate() {
        let source = match &r.source {
            RobotSource::Builtin { name } => format!("built-in {name}"),
            RobotSource::Urdf { written, .. } => format!("URDF {written}"),
            RobotSource::Dh { links, .. } => {
                format!("DH table, {}", plural(links.len(), "link", "links"))
            }
        };
        let joints = match r.dof {
            Some(n) => plural(n, "joint", "joints"),
            None => "joints from the URDF".to_string(),
        };
        let ops: Vec<_> = cell.ops_of(crate::model::RobotId(i)).collect();
        let (mut moves, mut holds, mut given) = (0, 0, 0);
        for (_, o) in &ops {
            match o.kind {
                OperationKind::Move(_) => moves += 1,
                OperationKind::Hold { .. } => holds += 1,
                OperationKind::Given(_) => given += 1,
            }
        }
        let tasks = cell.tasks.iter().filter(|t| t.robot.0 == i).count();
        let _ = writeln!(
            s,
            "  robot {:width$}  {source}, {joints}; {} in {} ({moves} move, {holds} hold, {given} given)",
            r.name,
            plural(ops.len(), "operation", "operations"),
            plural(tasks, "task", "tasks"),
        );
    }
    if !cell.zones.is_empty() {
        let mut uses = vec![0usize; cell.zones.len()];
        for o in &cell.operations {
            for z in &o.zones {
                if let Some(u) = uses.get_mut(z.0) {
                    *u += 1;
                }
            }
        }
        let names: Vec<String> = cell
            .zones
            .iter()
            .zip(&uses)
            .map(|(z, &n)| format!("{} ({})", z.name, plural(n, "operation", "operations")))
            .collect();
        let _ = writeln!(s, "  zones: {}", names.join(", "));
    }
    let node = |n: Node| match n {
        Node::Op(o) => cell.op(o).qualified_name(),
        Node::Task(t) => cell
            .tasks
            .get(t.0)
            .map(|t| t.qualified_name())
            .unwrap_or_default(),
    };
    for p in &cell.precedences {
        let lag = if p.lag > 0.0 {
            format!(" + {} s", crate::lower::values::fmt_num(p.lag))
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "  precedence: {} after {}{lag}",
            node(p.after),
            node(p.before)
        );
    }
    let bound = match cell.settings.cycle {
        None => "the minimum cycle time".to_string(),
        Some(CycleBound::Absolute { seconds, .. }) => {
            format!("{} s", crate::lower::values::fmt_num(seconds))
        }
        Some(CycleBound::RelativeToMinimum { ratio, .. }) => {
            format!(
                "{}% of the minimum",
                crate::lower::values::fmt_num(ratio * 100.0)
            )
        }
    };
    let _ = writeln!(s, "  cycle time: at most {bound}");
    s
}
