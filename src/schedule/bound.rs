//! Pair bounds: valid inequalities from two-robot sub-cells, which tighten the energy MILP's
//! relaxation of a large cell.
//!
//! In: the cell, its inputs, the compiled energy MILP at a bound. Out: rows
//! `pair[A|B]: objective terms of robots A and B >= LB_AB`, added to the MILP.
//!
//! Why: the big-M zone rows relax to nothing, so the root bound is about the sum of each robot's
//! optimum alone; what two robots lose to each other in a shared zone is invisible to it. The
//! objective is a sum of per-robot terms (their operations' energies, their idle and
//! power-saving-mode terms, their home power over the fixed cycle). Dropping every other robot
//! (their operations, zone bookings and precedences) relaxes the cell, so the proven lower bound
//! `LB_AB` of the sub-cell of A and B (solved to optimality or to a node limit) bounds A's and
//! B's terms in every schedule of the whole cell. The sub-cell's duration upper bounds are the
//! whole cell's, so both use the same piecewise-linear energy functions and the bound is exact
//! for the MILP, not only for the true functions.

use std::collections::HashMap;

use crate::milp::{Origin, Sense, SolveOptions};
use crate::model::{Cell, Node, OpId, RobotId, TaskId};
use crate::span::Span;

use super::compile::{Compiled, DisjunctionKind, Goal, compile};
use super::input::Inputs;

/// The sub-cell of the robots `keep` (in the cell's order): their operations, tasks, and the
/// precedences between them; zones and settings unchanged. Inputs restricted alike, each
/// operation's longest duration capped at `dur_max[op]`.
pub fn sub_cell(
    cell: &Cell,
    inputs: &Inputs,
    keep: &[RobotId],
    dur_max: &[f64],
) -> Option<(Cell, Inputs)> {
    let mut robot_map = vec![None; cell.robots.len()];
    let mut robots = Vec::new();
    let mut home = Vec::new();
    for (r, robot) in cell.robots.iter().enumerate() {
        if keep.contains(&RobotId(r)) {
            robot_map[r] = Some(RobotId(robots.len()));
            robots.push(robot.clone());
            home.push(*inputs.home_power.get(r)?);
        }
    }
    let mut task_map = vec![None; cell.tasks.len()];
    let mut n_tasks = 0;
    for (t, task) in cell.tasks.iter().enumerate() {
        if robot_map.get(task.robot.0)?.is_some() {
            task_map[t] = Some(TaskId(n_tasks));
            n_tasks += 1;
        }
    }
    let mut op_map = vec![None; cell.operations.len()];
    let mut operations = Vec::new();
    let mut ops_in = Vec::new();
    for (i, op) in cell.operations.iter().enumerate() {
        let (Some(r), Some(t)) = (*robot_map.get(op.robot.0)?, *task_map.get(op.task.0)?) else {
            continue;
        };
        op_map[i] = Some(OpId(operations.len()));
        let mut o = op.clone();
        o.robot = r;
        o.task = t;
        operations.push(o);
        let mut inp = inputs.ops.get(i)?.clone();
        if let Some(&m) = dur_max.get(i) {
            inp.max = inp.max.min(m).max(inp.min);
        }
        ops_in.push(inp);
    }
    let mut tasks = Vec::new();
    for (t, task) in cell.tasks.iter().enumerate() {
        if task_map[t].is_none() {
            continue;
        }
        let mut k = task.clone();
        k.robot = robot_map[task.robot.0]?;
        k.ops = task
            .ops
            .iter()
            .map(|o| op_map.get(o.0).copied().flatten())
            .collect::<Option<Vec<_>>>()?;
        tasks.push(k);
    }
    let node = |n: Node| match n {
        Node::Op(o) => op_map.get(o.0).copied().flatten().map(Node::Op),
        Node::Task(t) => task_map.get(t.0).copied().flatten().map(Node::Task),
    };
    let precedences = cell
        .precedences
        .iter()
        .filter_map(|p| {
            let mut q = p.clone();
            q.before = node(p.before)?;
            q.after = node(p.after)?;
            Some(q)
        })
        .collect();
    let sub = Cell {
        name: cell.name.clone(),
        settings: cell.settings.clone(),
        robots,
        zones: cell.zones.clone(),
        operations,
        tasks,
        precedences,
        sources: cell.sources.clone(),
    };
    let inputs = Inputs {
        ops: ops_in,
        home_power: home,
        scaling: inputs.scaling,
    };
    Some((sub, inputs))
}

/// Adds a `pair[A|B]` row to `c` for every two robots that share a zone (see the module docs);
/// returns how many. Each sub-cell is solved with `opts` and at most `nodes` nodes.
pub fn add_pair_bounds(
    cell: &Cell,
    inputs: &Inputs,
    c: &mut Compiled,
    bound: f64,
    opts: &SolveOptions,
    nodes: u64,
) -> usize {
    let nr = cell.robots.len();
    let mut share = vec![false; nr * nr];
    for d in &c.disjunctions {
        if let DisjunctionKind::Zone(_) = d.kind {
            let robot = |o: OpId| cell.operations.get(o.0).map(|x| x.robot.0);
            if let (Some(a), Some(b)) = (robot(d.first), robot(d.second))
                && a != b
                && a < nr
                && b < nr
            {
                share[a.min(b) * nr + a.max(b)] = true;
            }
        }
    }
    let dur_max: Vec<f64> = c.dur.iter().map(|k| c.problem.columns[k.0].upper).collect();
    let by_name: HashMap<String, usize> = c
        .problem
        .columns
        .iter()
        .enumerate()
        .map(|(k, col)| (col.name.clone(), k))
        .collect();
    let mut added = 0;
    for a in 0..nr {
        for b in a + 1..nr {
            if !share[a * nr + b] {
                continue;
            }
            let Some((sub, sub_in)) = sub_cell(cell, inputs, &[RobotId(a), RobotId(b)], &dur_max)
            else {
                continue;
            };
            let Ok(sc) = compile(&sub, &sub_in, Goal::Energy { bound }) else {
                continue;
            };
            let sol = sc.problem.solve_limited(opts, &[], Some(nodes));
            let lb = if sol.status == crate::milp::SolveStatus::Optimal {
                sol.bound.min(sol.objective)
            } else {
                sol.bound
            };
            if !lb.is_finite() {
                continue;
            }
            // Σ terms >= LB - offset - (the cycle's coefficient × the fixed cycle).
            let mut rhs = lb - sc.problem.offset;
            let mut terms = Vec::new();
            let mut ok = true;
            for &(col, coef) in &sc.problem.objective {
                if col == sc.cycle {
                    rhs -= coef * bound;
                    continue;
                }
                match by_name.get(&sc.problem.columns[col.0].name) {
                    Some(&k) => terms.push((crate::milp::ColId(k), coef)),
                    None => ok = false,
                }
            }
            if !ok || terms.is_empty() {
                continue;
            }
            let label = format!("{}|{}", cell.robots[a].name, cell.robots[b].name);
            c.problem.add_row(
                format!("pair[{label}]"),
                terms,
                Sense::Ge,
                rhs,
                Origin::new("robot", label, Span::default()),
            );
            added += 1;
        }
    }
    added
}
