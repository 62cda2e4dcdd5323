//! The summary of a valid cell that `cellc check` prints: robots with their models and joint
//! counts, operations per robot, zones, precedences, the cycle bound. Deterministic text (the
//! front-end tests snapshot it).

use std::fmt::Write as _;

use crate::lower::values::fmt_num;
use crate::model::{Cell, CycleBound, Node, OperationKind, RobotSource};

use super::plural;

/// The summary `cellc check` prints for a valid cell (deterministic text).
pub fn cell_summary(cell: &Cell) -> String {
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
    robot_lines(&mut s, cell);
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
    precedence_lines(&mut s, cell);
    let bound = match cell.settings.cycle {
        None => "the minimum cycle time".to_string(),
        Some(CycleBound::Absolute { seconds, .. }) => {
            format!("{} s", fmt_num(seconds))
        }
        Some(CycleBound::RelativeToMinimum { ratio, .. }) => {
            format!("{}% of the minimum", fmt_num(ratio * 100.0))
        }
    };
    let _ = writeln!(s, "  cycle time: at most {bound}");
    s
}

/// One line per robot: its model, joints, operations and tasks.
fn robot_lines(s: &mut String, cell: &Cell) {
    let width = super::name_column(cell.robots.iter().map(|r| r.name.as_str()), 0);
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
}

/// One line per precedence, with its lag.
fn precedence_lines(s: &mut String, cell: &Cell) {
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
            format!(" + {} s", fmt_num(p.lag))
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
}
