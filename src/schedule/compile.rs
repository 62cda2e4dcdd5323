//! The scheduling compiler: a cell and its operations' energy functions in, one MILP out.
//!
//! In: [`Cell`], [`Inputs`] and a [`Goal`] (least cycle time with every duration at its
//! shortest, or least energy under a cycle bound). Out: [`Compiled`] — the [`Problem`] and the
//! columns that carry each operation's start, duration and energy.
//!
//! Formulation (paper section III):
//! - `start[op]` in its time window, `dur[op]` in `[min, max]` (eq. 18: at least T0);
//! - a task's operations in order, and every precedence with its lag (eq. 17);
//! - zone exclusion between operations of different robots (eq. 19), one binary per pair with
//!   `σ_lm,ij = 1 - σ_ij,lm` substituted, big-M per pair from the time windows, and no binary
//!   where the precedences (or the windows) already decide the order;
//! - a robot's tasks never overlap, in an order the solver chooses (the same disjunction);
//! - `cycle >= end` of every task's last operation; for the energy goal `cycle = bound` (the cell runs
//!   at that period, idle until the next cycle paid at holding power);
//! - objective: energy of every operation (PWL, see [`super::pwl`]) plus holding power times idle
//!   time — at an operation's end pose between operations of a task, at home otherwise — minus the
//!   saving of a power-saving mode on every idle interval at least its minimum idle time.

use std::collections::HashSet;

use crate::milp::{ColId, Origin, Problem, Sense, VarKind};
use crate::model::{Cell, CycleBound, OpId, RobotId, TaskId, ZoneId};
use crate::span::Span;

use super::ScheduleError;
use super::graph::{Graph, Windows, ZoneBlock, zone_blocks};
use super::input::{Inputs, OpEnergy};
use super::pwl::{self, Pwl};

/// What to minimise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Goal {
    /// The cycle time, every duration at its shortest (T0).
    MinCycle,
    /// Energy per cycle with the cycle time at most `bound` seconds.
    Energy {
        /// Cycle bound, s.
        bound: f64,
    },
}

/// What a disjunction binary decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DisjunctionKind {
    /// Two operations of different robots in a zone.
    Zone(ZoneId),
    /// Two tasks of one robot.
    Tasks(TaskId, TaskId),
}

/// One binary order decision: 1 means `first` ends before `second` starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disjunction {
    /// Zone or task order.
    pub kind: DisjunctionKind,
    /// The operation that ends first when the binary is 1.
    pub first: OpId,
    /// The operation that starts later when the binary is 1.
    pub second: OpId,
    /// The binary.
    pub col: ColId,
}

/// A compiled cell.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The MILP.
    pub problem: Problem,
    /// The goal it was compiled for.
    pub goal: Goal,
    /// `start[op]` per operation.
    pub start: Vec<ColId>,
    /// `dur[op]` per operation.
    pub dur: Vec<ColId>,
    /// `energy[op]` per operation with a variable duration.
    pub energy: Vec<Option<ColId>>,
    /// The cycle time.
    pub cycle: ColId,
    /// The PWL of each variable-duration operation.
    pub pwl: Vec<Option<Pwl>>,
    /// Time windows used for the big-Ms.
    pub windows: Windows,
    /// Binary order decisions.
    pub disjunctions: Vec<Disjunction>,
    /// Zone or task pairs whose order the precedences or windows already decide.
    pub decided_pairs: usize,
}

impl Compiled {
    /// Pairs of robots `(a, b)`, `a < b`, in increasing order, that some zone's order binary
    /// joins (the neighbours of the pair bounds and of the LNS).
    pub fn sharing_pairs(&self, cell: &Cell) -> Vec<(usize, usize)> {
        let nr = cell.robots.len();
        let mut share = vec![false; nr * nr];
        let robot = |o: OpId| cell.operations.get(o.0).map(|x| x.robot.0);
        for d in &self.disjunctions {
            if let (DisjunctionKind::Zone(_), Some(a), Some(b)) =
                (d.kind, robot(d.first), robot(d.second))
                && a != b
                && a < nr
                && b < nr
            {
                share[a.min(b) * nr + a.max(b)] = true;
            }
        }
        (0..nr)
            .flat_map(|a| (a + 1..nr).map(move |b| (a, b)))
            .filter(|&(a, b)| share[a * nr + b])
            .collect()
    }
}

/// The cycle bound in seconds for `bound` given the minimum cycle time.
pub fn bound_seconds(bound: Option<CycleBound>, min_cycle: f64) -> f64 {
    match bound {
        None => min_cycle,
        Some(CycleBound::Absolute { seconds, .. }) => seconds,
        Some(CycleBound::RelativeToMinimum { ratio, .. }) => ratio * min_cycle,
    }
}

struct Names(HashSet<String>);

impl Names {
    fn unique(&mut self, base: String) -> String {
        if self.0.insert(base.clone()) {
            return base;
        }
        let mut k = 2;
        loop {
            let n = format!("{base}#{k}");
            if self.0.insert(n.clone()) {
                return n;
            }
            k += 1;
        }
    }
}

/// Slack so that windows computed from rounded data never cut a feasible point.
const EPS: f64 = 1e-9;

/// Compiles `cell` for `goal`.
pub fn compile(cell: &Cell, inputs: &Inputs, goal: Goal) -> Result<Compiled, ScheduleError> {
    compile_with_horizon(cell, inputs, goal, None)
}

/// Compiles `cell` for `goal`; for [`Goal::MinCycle`], `horizon` (a known schedule's makespan)
/// replaces the serial horizon `Σ durations + Σ lags`, which tightens every big-M.
pub fn compile_with_horizon(
    cell: &Cell,
    inputs: &Inputs,
    goal: Goal,
    horizon: Option<f64>,
) -> Result<Compiled, ScheduleError> {
    let n = cell.operations.len();
    if inputs.ops.len() != n || inputs.home_power.len() != cell.robots.len() {
        return Err(ScheduleError::SizeMismatch);
    }
    let graph = Graph::new(cell).map_err(|ops| ScheduleError::PrecedenceCycle { ops })?;
    let dmin: Vec<f64> = inputs.ops.iter().map(|o| o.min).collect();
    let dmax: Vec<f64> = match goal {
        Goal::MinCycle => dmin.clone(),
        Goal::Energy { .. } => inputs.ops.iter().map(|o| o.max).collect(),
    };
    let horizon = match goal {
        Goal::MinCycle => {
            let serial = serial_horizon(cell, &dmin);
            horizon.map_or(serial, |h| h.min(serial))
        }
        Goal::Energy { bound } => bound,
    };
    let w = graph.windows(&dmin, horizon);
    for i in 0..n {
        if w.es[i] + dmin[i] > w.lf[i] + 1e-9 * (1.0 + horizon) {
            let (chain, edges) = graph.chain_through(&w, OpId(i));
            let length = chain.iter().map(|o| dmin[o.0]).sum::<f64>()
                + edges.iter().map(|&e| graph.edges[e].lag).sum::<f64>();
            return Err(ScheduleError::ChainTooLong {
                chain,
                precedences: edges
                    .iter()
                    .filter_map(|&e| graph.edges[e].precedence)
                    .collect(),
                length,
                bound: horizon,
            });
        }
    }

    let mut p = Problem::new(format!(
        "{} ({})",
        cell.name,
        match goal {
            Goal::MinCycle => "minimum cycle time".to_string(),
            Goal::Energy { bound } => format!("least energy, cycle <= {} s", fmt_s(bound)),
        }
    ));
    let mut names = Names(HashSet::new());
    let qn: Vec<String> = cell.operations.iter().map(|o| o.qualified_name()).collect();
    let op_origin = |i: usize| {
        Origin::new(
            "operation",
            qn[i].clone(),
            cell.operations.get(i).map_or(Span::default(), |o| o.span),
        )
    };
    let cycle_span = match cell.settings.cycle {
        Some(CycleBound::Absolute { span, .. })
        | Some(CycleBound::RelativeToMinimum { span, .. }) => span,
        None => cell.settings.span,
    };
    let cell_origin = Origin::new("cell", "cycle bound", cycle_span);

    // Columns: start, dur per operation; then the cycle.
    let mut start = Vec::with_capacity(n);
    let mut dur = Vec::with_capacity(n);
    for i in 0..n {
        let lo = w.es[i];
        let hi = (w.lf[i] - dmin[i]).max(lo);
        let nm = names.unique(format!("start[{}]", qn[i]));
        start.push(p.add_column(nm, VarKind::Continuous, lo, hi + EPS, op_origin(i)));
    }
    for i in 0..n {
        let nm = names.unique(format!("dur[{}]", qn[i]));
        let hi = dmax[i].min(w.lf[i] - w.es[i]).max(dmin[i]);
        dur.push(p.add_column(nm, VarKind::Continuous, dmin[i], hi, op_origin(i)));
    }
    // Under a cycle bound the cell runs at that period (the takt of the line): a robot that is
    // done early waits, at its holding power, until the next cycle starts. So the cycle is fixed
    // at the bound, and every strategy is compared over the same period.
    let cycle_lo = match goal {
        Goal::MinCycle => 0.0,
        Goal::Energy { .. } => horizon,
    };
    let cycle = p.add_column(
        names.unique("cycle".into()),
        VarKind::Continuous,
        cycle_lo,
        horizon,
        cell_origin.clone(),
    );

    // Task sequences and precedences (eq. 17): start_to - start_from - dur_from >= lag.
    for e in &graph.edges {
        let (i, j) = (e.from.0, e.to.0);
        let (name, origin) = match e.precedence {
            None => {
                let t = cell.operations[j].task;
                let task = &cell.tasks[t.0];
                (
                    format!(
                        "seq[{}:{},{}]",
                        task.qualified_name(),
                        cell.operations[i].name,
                        cell.operations[j].name
                    ),
                    Origin::new("task", task.qualified_name(), task.span),
                )
            }
            Some(k) => {
                let pr = &cell.precedences[k];
                let label = format!("{} after {}", qn[j], qn[i]);
                (
                    format!("prec[{},{}]", qn[i], qn[j]),
                    Origin::new("precedence", label, pr.span),
                )
            }
        };
        let nm = names.unique(name);
        p.add_row(
            nm,
            [(start[j], 1.0), (start[i], -1.0), (dur[i], -1.0)],
            Sense::Ge,
            e.lag,
            origin,
        );
    }

    // Disjunctions: zones between robots, and a robot's tasks.
    let mut disjunctions = Vec::new();
    let mut decided = 0usize;
    let can_precede = |a: usize, b: usize| w.es[a] + dmin[a] <= w.lf[b] - dmin[b] + EPS;
    // (a_first, a_last, b_first, b_last, kind, label, origin): "a before b" means
    // end(a_last) <= start(b_first). Zones are booked per block: a run of consecutive
    // operations of one task in the zone, during which the robot stays in it.
    let mut pairs: Vec<(usize, usize, usize, usize, DisjunctionKind, String, Origin)> = Vec::new();
    let blocks = zone_blocks(cell);
    let block_name = |b: &ZoneBlock| {
        if b.first == b.last {
            qn[b.first.0].clone()
        } else {
            format!("{}..{}", qn[b.first.0], cell.operations[b.last.0].name)
        }
    };
    for (x, bx) in blocks.iter().enumerate() {
        for by in blocks.iter().skip(x + 1) {
            if bx.zone != by.zone || bx.robot == by.robot {
                continue;
            }
            let zone = &cell.zones[bx.zone.0];
            pairs.push((
                bx.first.0,
                bx.last.0,
                by.first.0,
                by.last.0,
                DisjunctionKind::Zone(bx.zone),
                format!("{}:{}|{}", zone.name, block_name(bx), block_name(by)),
                Origin::new("zone", zone.name.clone(), zone.span),
            ));
        }
    }
    for (a, ta) in cell.tasks.iter().enumerate() {
        for (b, tb) in cell.tasks.iter().enumerate().skip(a + 1) {
            if ta.robot != tb.robot {
                continue;
            }
            let (Some(&fa), Some(&la), Some(&fb), Some(&lb)) =
                (ta.ops.first(), ta.ops.last(), tb.ops.first(), tb.ops.last())
            else {
                continue;
            };
            pairs.push((
                fa.0,
                la.0,
                fb.0,
                lb.0,
                DisjunctionKind::Tasks(TaskId(a), TaskId(b)),
                format!("{}|{}", ta.qualified_name(), tb.qualified_name()),
                Origin::new("task", ta.qualified_name(), ta.span),
            ));
        }
    }
    for (a_start, a_end, b_start, b_end, kind, label, origin) in pairs {
        let (tag, row_tag) = match kind {
            DisjunctionKind::Zone(_) => ("excl", "excl"),
            DisjunctionKind::Tasks(..) => ("order", "order"),
        };
        let ab_forced = graph.ordered(OpId(a_end), OpId(b_start));
        let ba_forced = graph.ordered(OpId(b_end), OpId(a_start));
        if ab_forced || ba_forced {
            decided += 1;
            continue;
        }
        let ab_possible = can_precede(a_end, b_start);
        let ba_possible = can_precede(b_end, a_start);
        let row_ab = |p: &mut Problem, names: &mut Names, m: Option<(ColId, f64)>| {
            // start_b - start_a_end - dur_a_end (- M sigma) >= (-M)
            let nm = names.unique(format!("{row_tag}[{}]", then(&label, true)));
            let mut terms = vec![
                (start[b_start], 1.0),
                (start[a_end], -1.0),
                (dur[a_end], -1.0),
            ];
            let mut rhs = 0.0;
            if let Some((c, big)) = m {
                terms.push((c, -big));
                rhs = -big;
            }
            p.add_row(nm, terms, Sense::Ge, rhs, origin.clone());
        };
        let row_ba = |p: &mut Problem, names: &mut Names, m: Option<(ColId, f64)>| {
            let nm = names.unique(format!("{row_tag}[{}]", then(&label, false)));
            let mut terms = vec![
                (start[a_start], 1.0),
                (start[b_end], -1.0),
                (dur[b_end], -1.0),
            ];
            if let Some((c, big)) = m {
                terms.push((c, big));
            }
            p.add_row(nm, terms, Sense::Ge, 0.0, origin.clone());
        };
        match (ab_possible, ba_possible) {
            (false, false) => {
                return Err(ScheduleError::PairUnorderable {
                    kind,
                    a: OpId(a_end),
                    b: OpId(b_end),
                    bound: horizon,
                });
            }
            (true, false) => {
                decided += 1;
                row_ab(&mut p, &mut names, None);
            }
            (false, true) => {
                decided += 1;
                row_ba(&mut p, &mut names, None);
            }
            (true, true) => {
                let col = p.add_column(
                    names.unique(format!("{tag}[{label}]")),
                    VarKind::Binary,
                    0.0,
                    1.0,
                    origin.clone(),
                );
                // Big-M per pair (eq. 19): the most the other order can violate the row.
                let m_ab = round_up((w.lf[a_end] - w.es[b_start]).max(0.0) + EPS);
                let m_ba = round_up((w.lf[b_end] - w.es[a_start]).max(0.0) + EPS);
                row_ab(&mut p, &mut names, Some((col, m_ab)));
                row_ba(&mut p, &mut names, Some((col, m_ba)));
                disjunctions.push(Disjunction {
                    kind,
                    first: OpId(a_end),
                    second: OpId(b_start),
                    col,
                });
            }
        }
    }

    // Load cuts (valid inequalities that tighten the LP relaxation): the operations of one
    // zone never overlap, nor do those of one robot, so their durations fit between the
    // earliest start and the latest tail of the group:
    // Σ dur_i <= cycle - min_i es_i - min_i tail_i.
    let tail = |i: usize| w.horizon - w.lf[i];
    let mut groups: Vec<(String, Vec<usize>, Origin)> = Vec::new();
    for (z, zone) in cell.zones.iter().enumerate() {
        let ops: Vec<usize> = (0..n)
            .filter(|&i| cell.operations[i].zones.contains(&ZoneId(z)))
            .collect();
        groups.push((
            format!("load[{}]", zone.name),
            ops,
            Origin::new("zone", zone.name.clone(), zone.span),
        ));
    }
    for (r, robot) in cell.robots.iter().enumerate() {
        let ops: Vec<usize> = (0..n)
            .filter(|&i| cell.operations[i].robot == RobotId(r))
            .collect();
        groups.push((
            format!("load[{}]", robot.name),
            ops,
            Origin::new("robot", robot.name.clone(), robot.span),
        ));
    }
    for (name, ops, origin) in groups {
        if ops.len() < 2 {
            continue;
        }
        let head = ops.iter().map(|&i| w.es[i]).fold(f64::INFINITY, f64::min);
        let foot = ops.iter().map(|&i| tail(i)).fold(f64::INFINITY, f64::min);
        let mut terms: Vec<(ColId, f64)> = ops.iter().map(|&i| (dur[i], 1.0)).collect();
        terms.push((cycle, -1.0));
        let nm = names.unique(name);
        p.add_row(nm, terms, Sense::Le, -(head + foot), origin);
    }

    // Cycle: cycle >= end of each task's last operation.
    for task in &cell.tasks {
        if let Some(&l) = task.ops.last() {
            let nm = names.unique(format!("cycle[{}]", task.qualified_name()));
            p.add_row(
                nm,
                [(cycle, 1.0), (start[l.0], -1.0), (dur[l.0], -1.0)],
                Sense::Ge,
                0.0,
                Origin::new("task", task.qualified_name(), task.span),
            );
        }
    }

    let mut energy = vec![None; n];
    let mut pwls = vec![None; n];
    match goal {
        Goal::MinCycle => p.add_objective(cycle, 1.0),
        Goal::Energy { .. } => {
            for i in 0..n {
                let inp = &inputs.ops[i];
                if let OpEnergy::Fixed { energy: e, .. } = inp.energy {
                    p.add_offset(e);
                    continue;
                }
                let hi = p.columns[dur[i].0].upper;
                let s = pwl::samples(&inp.energy, dmin[i], hi);
                let f = pwl::approximate(&s, cell.settings.pwl_tolerance);
                if f.points.len() <= 1 {
                    p.add_offset(f.points.first().map_or(0.0, |q| q.1));
                    pwls[i] = Some(f);
                    continue;
                }
                let lo_e = f.points.iter().map(|q| q.1).fold(f64::INFINITY, f64::min);
                let hi_e = f
                    .points
                    .iter()
                    .map(|q| q.1)
                    .fold(f64::NEG_INFINITY, f64::max);
                let e = p.add_column(
                    names.unique(format!("energy[{}]", qn[i])),
                    VarKind::Continuous,
                    lo_e,
                    hi_e,
                    op_origin(i),
                );
                p.add_objective(e, 1.0);
                if f.convex {
                    for (k, (a, b)) in f.lines().into_iter().enumerate() {
                        // energy - b dur >= a
                        let nm = names.unique(format!("pwl[{}#{}]", qn[i], k + 1));
                        p.add_row(nm, [(e, 1.0), (dur[i], -b)], Sense::Ge, a, op_origin(i));
                    }
                } else {
                    incremental(&mut p, &mut names, &qn[i], &f, dur[i], e, op_origin(i));
                }
                energy[i] = Some(e);
                pwls[i] = Some(f);
            }
            idle_objective(
                cell, inputs, &mut p, &mut names, &start, &dur, cycle, &w, &dmin,
            );
        }
    }

    Ok(Compiled {
        problem: p,
        goal,
        start,
        dur,
        energy,
        cycle,
        pwl: pwls,
        windows: w,
        disjunctions,
        decided_pairs: decided,
    })
}

/// Incremental (delta) formulation of a non-convex PWL: `d = x0 + Σ Δx_k δ_k`,
/// `E = y0 + Σ Δy_k δ_k`, `δ_k ∈ [0, 1]`, and binaries `z_k` with `δ_{k+1} <= z_k <= δ_k`, so that
/// a piece is used only when all earlier pieces are full.
fn incremental(
    p: &mut Problem,
    names: &mut Names,
    qn: &str,
    f: &Pwl,
    dur: ColId,
    e: ColId,
    origin: Origin,
) {
    let k = f.points.len() - 1;
    let (x0, y0) = f.points[0];
    let mut deltas = Vec::with_capacity(k);
    for s in 0..k {
        deltas.push(p.add_column(
            names.unique(format!("seg[{qn}#{}]", s + 1)),
            VarKind::Continuous,
            0.0,
            1.0,
            origin.clone(),
        ));
    }
    // A binary only where the slope decreases (a concave breakpoint); within a convex run the
    // continuous order `seg_{k+1} <= seg_k` suffices, because any filling of a convex run costs
    // at least the in-order filling (E >= PWL(d)), and the in-order filling is feasible.
    let slopes: Vec<f64> = f
        .points
        .windows(2)
        .map(|w| (w[1].1 - w[0].1) / (w[1].0 - w[0].0))
        .collect();
    let mut zs = Vec::with_capacity(k.saturating_sub(1));
    for s in 0..k.saturating_sub(1) {
        let concave = slopes[s + 1] < slopes[s] - 1e-9 * (1.0 + slopes[s].abs());
        zs.push(if concave {
            Some(p.add_column(
                names.unique(format!("inc[{qn}#{}]", s + 1)),
                VarKind::Binary,
                0.0,
                1.0,
                origin.clone(),
            ))
        } else {
            None
        });
    }
    let mut td = vec![(dur, 1.0)];
    let mut te = vec![(e, 1.0)];
    for (w, &delta) in f.points.windows(2).zip(&deltas) {
        let ((xa, ya), (xb, yb)) = (w[0], w[1]);
        td.push((delta, -(xb - xa)));
        te.push((delta, -(yb - ya)));
    }
    p.add_row(
        names.unique(format!("pwl_d[{qn}]")),
        td,
        Sense::Eq,
        x0,
        origin.clone(),
    );
    p.add_row(
        names.unique(format!("pwl_e[{qn}]")),
        te,
        Sense::Eq,
        y0,
        origin.clone(),
    );
    for (s, z) in zs.iter().enumerate() {
        let Some(z) = *z else {
            p.add_row(
                names.unique(format!("inc_ord[{qn}#{}]", s + 1)),
                [(deltas[s], 1.0), (deltas[s + 1], -1.0)],
                Sense::Ge,
                0.0,
                origin.clone(),
            );
            continue;
        };
        p.add_row(
            names.unique(format!("inc_lo[{qn}#{}]", s + 1)),
            [(z, 1.0), (deltas[s + 1], -1.0)],
            Sense::Ge,
            0.0,
            origin.clone(),
        );
        p.add_row(
            names.unique(format!("inc_hi[{qn}#{}]", s + 1)),
            [(z, 1.0), (deltas[s], -1.0)],
            Sense::Le,
            0.0,
            origin.clone(),
        );
    }
}

/// Holding power over idle time, and power-saving modes on idle intervals.
#[allow(clippy::too_many_arguments)]
fn idle_objective(
    cell: &Cell,
    inputs: &Inputs,
    p: &mut Problem,
    names: &mut Names,
    start: &[ColId],
    dur: &[ColId],
    cycle: ColId,
    w: &Windows,
    dmin: &[f64],
) {
    for (r, robot) in cell.robots.iter().enumerate() {
        let home = inputs.home_power.get(r).copied().unwrap_or(0.0);
        let rid = RobotId(r);
        let tasks: Vec<(usize, &crate::model::Task)> = cell
            .tasks
            .iter()
            .enumerate()
            .filter(|(_, t)| t.robot == rid && !t.ops.is_empty())
            .collect();
        // Idle at home: cycle - Σ_tasks (end of last - start of first).
        p.add_objective(cycle, home);
        for (_, t) in &tasks {
            if let (Some(f), Some(l)) = (t.ops.first(), t.ops.last()) {
                p.add_objective(start[l.0], -home);
                p.add_objective(dur[l.0], -home);
                p.add_objective(start[f.0], home);
            }
        }
        // Idle inside a task, at the end pose of the operation before.
        for (_, t) in &tasks {
            for win in t.ops.windows(2) {
                let (a, b) = (win[0].0, win[1].0);
                let ph = inputs.ops[a].hold_power_end;
                p.add_objective(start[b], ph);
                p.add_objective(start[a], -ph);
                p.add_objective(dur[a], -ph);
            }
        }
        let modes: Vec<&crate::model::PowerMode> = robot.modes.iter().collect();
        if modes.is_empty() {
            continue;
        }
        let rname = &robot.name;
        // Intra-task gaps.
        for (_, t) in &tasks {
            for win in t.ops.windows(2) {
                let (a, b) = (win[0].0, win[1].0);
                let ph = inputs.ops[a].hold_power_end;
                let gmax = (w.lf[b] - dmin[b] - w.es[a] - dmin[a]).max(0.0);
                let gap_terms = vec![(start[b], 1.0), (start[a], -1.0), (dur[a], -1.0)];
                let label = format!(
                    "{},{}",
                    cell.operations[a].qualified_name(),
                    cell.operations[b].name
                );
                mode_interval(
                    p,
                    names,
                    &modes,
                    ph,
                    gmax,
                    &label,
                    rname,
                    robot.span,
                    vec![(gap_terms, 0.0)],
                );
            }
        }
        // Home intervals: the gap after each task to the next one (cyclically).
        let k = tasks.len();
        if k == 0 {
            // The robot idles the whole cycle at home.
            mode_interval(
                p,
                names,
                &modes,
                home,
                w.horizon,
                &format!("{rname}.home"),
                rname,
                robot.span,
                vec![(vec![(cycle, 1.0)], 0.0)],
            );
            continue;
        }
        let first = |t: &crate::model::Task| t.ops.first().map_or(0, |o| o.0);
        let last = |t: &crate::model::Task| t.ops.last().map_or(0, |o| o.0);
        if k == 1 {
            let t = tasks[0].1;
            let (f, l) = (first(t), last(t));
            let terms = vec![
                (cycle, 1.0),
                (start[l], -1.0),
                (dur[l], -1.0),
                (start[f], 1.0),
            ];
            mode_interval(
                p,
                names,
                &modes,
                home,
                w.horizon,
                &format!("{},home", t.qualified_name()),
                rname,
                robot.span,
                vec![(terms, 0.0)],
            );
            continue;
        }
        // Cyclic successor binaries x[a>b] and "last task" binaries (see docs/scheduling.md).
        let big = w.horizon + EPS;
        let origin = Origin::new("robot", rname.clone(), robot.span);
        let mut x = vec![vec![None; k]; k];
        for a in 0..k {
            for b in 0..k {
                if a != b {
                    let nm = names.unique(format!(
                        "next[{},{}]",
                        tasks[a].1.qualified_name(),
                        tasks[b].1.qualified_name()
                    ));
                    x[a][b] = Some(p.add_column(nm, VarKind::Binary, 0.0, 1.0, origin.clone()));
                }
            }
        }
        let lastv: Vec<ColId> = (0..k)
            .map(|a| {
                p.add_column(
                    names.unique(format!("last[{}]", tasks[a].1.qualified_name())),
                    VarKind::Binary,
                    0.0,
                    1.0,
                    origin.clone(),
                )
            })
            .collect();
        for a in 0..k {
            let out: Vec<(ColId, f64)> = (0..k).filter_map(|b| x[a][b].map(|c| (c, 1.0))).collect();
            p.add_row(
                names.unique(format!("next_out[{}]", tasks[a].1.qualified_name())),
                out,
                Sense::Eq,
                1.0,
                origin.clone(),
            );
            let inn: Vec<(ColId, f64)> = (0..k).filter_map(|b| x[b][a].map(|c| (c, 1.0))).collect();
            p.add_row(
                names.unique(format!("next_in[{}]", tasks[a].1.qualified_name())),
                inn,
                Sense::Eq,
                1.0,
                origin.clone(),
            );
        }
        p.add_row(
            names.unique(format!("last[{rname}]")),
            lastv.iter().map(|&c| (c, 1.0)),
            Sense::Eq,
            1.0,
            origin.clone(),
        );
        for a in 0..k {
            for b in 0..k {
                let Some(xab) = x[a][b] else { continue };
                let (la, fb) = (last(tasks[a].1), first(tasks[b].1));
                // Unless a is last, its successor starts after it ends:
                // start_fb - start_la - dur_la + M(1 - x) + M last_a >= 0.
                p.add_row(
                    names.unique(format!(
                        "next_t[{},{}]",
                        tasks[a].1.qualified_name(),
                        tasks[b].1.qualified_name()
                    )),
                    [
                        (start[fb], 1.0),
                        (start[la], -1.0),
                        (dur[la], -1.0),
                        (xab, -big),
                        (lastv[a], big),
                    ],
                    Sense::Ge,
                    -big,
                    origin.clone(),
                );
            }
        }
        for a in 0..k {
            let la = last(tasks[a].1);
            let mut bounds = Vec::new();
            for b in 0..k {
                let Some(xab) = x[a][b] else { continue };
                let fb = first(tasks[b].1);
                // gap <= start_fb - end_la + M(1 - x_ab) + M last_a
                bounds.push((
                    vec![
                        (start[fb], 1.0),
                        (start[la], -1.0),
                        (dur[la], -1.0),
                        (xab, -big),
                        (lastv[a], big),
                    ],
                    big,
                ));
                // gap <= cycle - end_la + start_fb + M(1 - x_ab)   (wrap-around)
                bounds.push((
                    vec![
                        (cycle, 1.0),
                        (start[la], -1.0),
                        (dur[la], -1.0),
                        (start[fb], 1.0),
                        (xab, -big),
                    ],
                    big,
                ));
            }
            mode_interval(
                p,
                names,
                &modes,
                home,
                w.horizon,
                &format!("{},next", tasks[a].1.qualified_name()),
                rname,
                robot.span,
                bounds,
            );
        }
    }
}

/// Modes on one idle interval of length `g`, held at power `ph` otherwise. Each entry
/// `(terms, c)` of `bounds` is an upper bound `g <= Σ terms + c`, written `Σ w_m - Σ terms <= c`.
#[allow(clippy::too_many_arguments)]
fn mode_interval(
    p: &mut Problem,
    names: &mut Names,
    modes: &[&crate::model::PowerMode],
    ph: f64,
    gmax: f64,
    label: &str,
    robot: &str,
    span: Span,
    bounds: Vec<(Vec<(ColId, f64)>, f64)>,
) {
    let useful: Vec<&&crate::model::PowerMode> = modes
        .iter()
        .filter(|m| m.power < ph && m.min_idle <= gmax + EPS)
        .collect();
    if useful.is_empty() {
        return;
    }
    let mut ws = Vec::new();
    let mut ys = Vec::new();
    for m in &useful {
        let origin = Origin::new("mode", format!("{robot}.{}", m.name), m.span);
        let wcol = p.add_column(
            names.unique(format!("mode_t[{label}:{}]", m.name)),
            VarKind::Continuous,
            0.0,
            gmax + EPS,
            origin.clone(),
        );
        let ycol = p.add_column(
            names.unique(format!("mode[{label}:{}]", m.name)),
            VarKind::Binary,
            0.0,
            1.0,
            origin.clone(),
        );
        // The saving against holding: (ph - power) per second in the mode.
        p.add_objective(wcol, -(ph - m.power));
        p.add_row(
            names.unique(format!("mode_on[{label}:{}]", m.name)),
            [(wcol, 1.0), (ycol, -(gmax + EPS))],
            Sense::Le,
            0.0,
            origin.clone(),
        );
        p.add_row(
            names.unique(format!("mode_min[{label}:{}]", m.name)),
            [(wcol, 1.0), (ycol, -m.min_idle)],
            Sense::Ge,
            0.0,
            origin,
        );
        ws.push(wcol);
        ys.push(ycol);
    }
    let origin = Origin::new("robot", robot.to_string(), span);
    if ys.len() > 1 {
        p.add_row(
            names.unique(format!("mode_one[{label}]")),
            ys.iter().map(|&c| (c, 1.0)),
            Sense::Le,
            1.0,
            origin.clone(),
        );
    }
    for (k, (terms, c)) in bounds.into_iter().enumerate() {
        let mut t: Vec<(ColId, f64)> = ws.iter().map(|&c| (c, 1.0)).collect();
        t.extend(terms.into_iter().map(|(col, a)| (col, -a)));
        p.add_row(
            names.unique(format!("mode_gap[{label}#{}]", k + 1)),
            t,
            Sense::Le,
            c,
            origin.clone(),
        );
    }
}

/// `zone:a|b` → `zone:a,b` ("a, then b") or `zone:b,a`.
fn then(label: &str, forward: bool) -> String {
    let (prefix, body) = match label.split_once(':') {
        Some((z, b)) => (format!("{z}:"), b),
        None => (String::new(), label),
    };
    let (a, b) = body.split_once('|').unwrap_or((body, body));
    if forward {
        format!("{prefix}{a},{b}")
    } else {
        format!("{prefix}{b},{a}")
    }
}

/// `x` rounded up to 6 significant digits (big-Ms stay valid and read well).
fn round_up(x: f64) -> f64 {
    if x <= 0.0 || !x.is_finite() {
        return x.max(0.0);
    }
    let mag = 10f64.powi(5 - x.log10().floor() as i32);
    (x * mag).ceil() / mag
}

/// A horizon every left-shifted schedule meets: Σ durations + Σ lags (each op and each
/// precedence appears at most once on the chain that fixes the makespan).
pub fn serial_horizon(cell: &Cell, dmin: &[f64]) -> f64 {
    dmin.iter().sum::<f64>() + cell.precedences.iter().map(|p| p.lag.max(0.0)).sum::<f64>()
}

fn fmt_s(x: f64) -> String {
    crate::milp::fmt_num((x * 1e6).round() / 1e6)
}
