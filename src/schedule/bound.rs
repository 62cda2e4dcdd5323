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
//!
//! Zone bounds, `zone_bound[Z]`, are the same for the robots of one zone used by four robots or
//! more, with only that zone's bookings kept (dropping the other zones' exclusions relaxes the
//! cell further): what many robots lose to each other in one zone, which pairs miss.

use std::collections::HashMap;

use crate::milp::{Origin, Sense, SolveError, SolveOptions};
use crate::model::{Cell, Node, OpId, RobotId, TaskId, ZoneId};
use crate::span::Span;

use super::compile::{Compiled, Goal, compile};
use super::input::Inputs;

/// The sub-cell of the robots `keep` (in the cell's order): their operations, tasks, and the
/// precedences between them; zones and settings unchanged. Inputs restricted alike, each
/// operation's longest duration capped at `dur_max[op]`. Only the bookings of zone `zone` are kept when given (the other zones' exclusions
/// dropped: a further relaxation).
pub fn sub_cell_in(
    cell: &Cell,
    inputs: &Inputs,
    keep: &[RobotId],
    zone: Option<ZoneId>,
    dur_max: &[f64],
) -> Option<(Cell, Inputs)> {
    let mut robot_map = vec![None; cell.robots.len()];
    let mut robots = Vec::new();
    let (mut home, mut home_modes) = (Vec::new(), Vec::new());
    for (r, robot) in cell.robots.iter().enumerate() {
        if keep.contains(&RobotId(r)) {
            robot_map[r] = Some(RobotId(robots.len()));
            robots.push(robot.clone());
            home.push(*inputs.home_power.get(r)?);
            home_modes.push(inputs.home_mode_power.get(r)?.clone());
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
        if let Some(z) = zone {
            o.zones.retain(|&x| x == z);
        }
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
        home_mode_power: home_modes,
        scaling: inputs.scaling,
    };
    Some((sub, inputs))
}

/// Adds a `pair[A|B]` row to `c` for every two robots that share a zone (see the module docs),
/// and a `zone_bound[Z]` row for every zone of [`ZONE_MIN_ROBOTS`] robots or more (the sub-cell
/// of its robots with only its own bookings); returns how many. Each sub-cell is solved with
/// `opts` and at most `nodes` nodes.
pub fn add_pair_bounds(
    cell: &Cell,
    inputs: &Inputs,
    c: &mut Compiled,
    bound: f64,
    opts: &SolveOptions,
    nodes: u64,
) -> Result<usize, SolveError> {
    let nr = cell.robots.len();
    let pairs = c.sharing_pairs(cell);
    let dur_max: Vec<f64> = c.dur.iter().map(|k| c.problem.columns[k.0].upper).collect();
    let by_name: HashMap<String, usize> = c
        .problem
        .columns
        .iter()
        .enumerate()
        .map(|(k, col)| (col.name.clone(), k))
        .collect();
    let mut added = 0;
    for (a, b) in pairs {
        let label = format!("{}|{}", cell.robots[a].name, cell.robots[b].name);
        let group = [RobotId(a), RobotId(b)];
        let g = Group {
            robots: &group,
            zone: None,
            name: format!("pair[{label}]"),
            label,
        };
        if group_row(cell, inputs, c, bound, opts, nodes, &g, &dur_max, &by_name)? {
            added += 1;
        }
    }
    // Zones of four robots or more: with only that zone's bookings, its robots' sub-cell sees
    // what they lose to each other there, which pairs miss (dense 10-robot cell: 60-s gap
    // 5.7 % -> 5.0 %). Zones of two or three neighbours (the line cell) are left to the pairs.
    for (z, zone) in cell.zones.iter().enumerate() {
        let robots: Vec<RobotId> = (0..nr)
            .filter(|&r| {
                cell.operations
                    .iter()
                    .any(|o| o.robot.0 == r && o.zones.contains(&ZoneId(z)))
            })
            .map(RobotId)
            .collect();
        if robots.len() < ZONE_MIN_ROBOTS {
            continue;
        }
        let g = Group {
            robots: &robots,
            zone: Some(ZoneId(z)),
            name: format!("zone_bound[{}]", zone.name),
            label: zone.name.clone(),
        };
        if group_row(cell, inputs, c, bound, opts, nodes, &g, &dur_max, &by_name)? {
            added += 1;
        }
    }
    Ok(added)
}

/// Zones used by at least this many robots get a zone bound (see [`add_pair_bounds`]).
pub const ZONE_MIN_ROBOTS: usize = 4;

/// A group of robots whose sub-cell bounds their objective terms.
struct Group<'a> {
    robots: &'a [RobotId],
    zone: Option<ZoneId>,
    name: String,
    label: String,
}

/// Solves the sub-cell of `g` and adds its row to `c`; false when it gives none.
#[allow(clippy::too_many_arguments)]
fn group_row(
    cell: &Cell,
    inputs: &Inputs,
    c: &mut Compiled,
    bound: f64,
    opts: &SolveOptions,
    nodes: u64,
    g: &Group,
    dur_max: &[f64],
    by_name: &HashMap<String, usize>,
) -> Result<bool, SolveError> {
    let Some((sub, sub_in)) = sub_cell_in(cell, inputs, g.robots, g.zone, dur_max) else {
        return Ok(false);
    };
    let Ok(sc) = compile(&sub, &sub_in, Goal::Energy { bound }) else {
        return Ok(false);
    };
    let sol = sc.problem.solve_limited(opts, &[], Some(nodes))?;
    let lb = if sol.status == crate::milp::SolveStatus::Optimal {
        sol.bound.min(sol.objective)
    } else {
        sol.bound
    };
    if !lb.is_finite() {
        return Ok(false);
    }
    // Σ terms >= LB - offset - (the cycle's coefficient × the fixed cycle).
    let mut rhs = lb - sc.problem.offset;
    let mut terms = Vec::new();
    for &(col, coef) in &sc.problem.objective {
        if col == sc.cycle {
            rhs -= coef * bound;
            continue;
        }
        match by_name.get(&sc.problem.columns[col.0].name) {
            Some(&k) => terms.push((crate::milp::ColId(k), coef)),
            None => return Ok(false),
        }
    }
    if terms.is_empty() {
        return Ok(false);
    }
    c.problem.add_row(
        g.name.clone(),
        terms,
        Sense::Ge,
        rhs,
        Origin::new("robot", g.label.clone(), Span::default()),
    );
    Ok(true)
}
