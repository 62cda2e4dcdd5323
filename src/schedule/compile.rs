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

use crate::milp::{ColId, Constraint, Expr, Origin, Problem, VarKind};
use crate::model::{Cell, CycleBound, OpId, PowerMode, Robot, RobotId, Task, TaskId, ZoneId};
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

/// The problem under construction, with names made unique (`#2`, `#3`, ... on a repeat).
struct Named {
    p: Problem,
    names: HashSet<String>,
}

impl Named {
    fn unique(&mut self, base: String) -> String {
        if self.names.insert(base.clone()) {
            return base;
        }
        let mut k = 2;
        loop {
            let n = format!("{base}#{k}");
            if self.names.insert(n.clone()) {
                return n;
            }
            k += 1;
        }
    }

    fn column(&mut self, name: String, kind: VarKind, lo: f64, hi: f64, origin: Origin) -> ColId {
        let name = self.unique(name);
        self.p.add_column(name, kind, lo, hi, origin)
    }

    fn binary(&mut self, name: String, origin: Origin) -> ColId {
        self.column(name, VarKind::Binary, 0.0, 1.0, origin)
    }

    fn row(&mut self, name: String, c: Constraint, origin: Origin) {
        let name = self.unique(name);
        self.p.add_constraint(name, c, origin);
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
///
/// The blocks of the formulation, in the order their columns and rows are written: start,
/// duration and cycle columns; precedences (eq. 17); zone and task-order disjunctions (eq. 19);
/// load cuts; the cycle; then, for least energy, PWL energy, holding power idle at home and
/// between a task's operations, and power-saving modes.
pub fn compile_with_horizon(
    cell: &Cell,
    inputs: &Inputs,
    goal: Goal,
    horizon: Option<f64>,
) -> Result<Compiled, ScheduleError> {
    let mut b = Builder::new(Frame::new(cell, inputs, goal, horizon)?);
    b.precedences();
    let pairs = b.f.zone_pairs().into_iter().chain(b.f.task_pairs());
    for pair in pairs {
        b.disjunction(pair)?;
    }
    b.load_cuts();
    b.cycle_rows();
    match goal {
        Goal::MinCycle => b.out.p.add_objective(b.cycle, 1.0),
        Goal::Energy { .. } => {
            b.pwl_energy();
            b.idle_at_home();
            b.idle_in_tasks();
            b.power_modes();
        }
    }
    Ok(b.finish())
}

/// What the formulation is built from: the cell, its inputs, the precedence graph and the time
/// windows under the horizon.
struct Frame<'a> {
    cell: &'a Cell,
    inputs: &'a Inputs,
    goal: Goal,
    graph: Graph,
    w: Windows,
    dmin: Vec<f64>,
    /// The cycle bound (least energy) or the horizon of the minimum cycle time, s.
    horizon: f64,
    /// Each operation's qualified name.
    qn: Vec<String>,
}

impl<'a> Frame<'a> {
    /// The frame, or why no schedule exists: a size mismatch, a precedence cycle, or a chain of
    /// precedences longer than the horizon.
    fn new(
        cell: &'a Cell,
        inputs: &'a Inputs,
        goal: Goal,
        horizon: Option<f64>,
    ) -> Result<Self, ScheduleError> {
        if inputs.ops.len() != cell.operations.len() || inputs.home_power.len() != cell.robots.len()
        {
            return Err(ScheduleError::SizeMismatch);
        }
        let graph = Graph::new(cell).map_err(|ops| ScheduleError::PrecedenceCycle { ops })?;
        let dmin: Vec<f64> = inputs.ops.iter().map(|o| o.min).collect();
        let horizon = match goal {
            Goal::MinCycle => {
                let serial = serial_horizon(cell, &dmin);
                horizon.map_or(serial, |h| h.min(serial))
            }
            Goal::Energy { bound } => bound,
        };
        let w = graph.windows(&dmin, horizon);
        let f = Frame {
            cell,
            inputs,
            goal,
            graph,
            w,
            dmin,
            horizon,
            qn: cell.operations.iter().map(|o| o.qualified_name()).collect(),
        };
        f.check_chains()?;
        Ok(f)
    }

    /// Every operation fits its window: no chain of precedences is longer than the horizon.
    fn check_chains(&self) -> Result<(), ScheduleError> {
        let (g, w, dmin) = (&self.graph, &self.w, &self.dmin);
        for i in 0..dmin.len() {
            if w.es[i] + dmin[i] > w.lf[i] + 1e-9 * (1.0 + self.horizon) {
                let (chain, edges) = g.chain_through(w, OpId(i));
                let length = chain.iter().map(|o| dmin[o.0]).sum::<f64>()
                    + edges.iter().map(|&e| g.edges[e].lag).sum::<f64>();
                return Err(ScheduleError::ChainTooLong {
                    chain,
                    precedences: edges
                        .iter()
                        .filter_map(|&e| g.edges[e].precedence)
                        .collect(),
                    length,
                    bound: self.horizon,
                });
            }
        }
        Ok(())
    }

    fn op_origin(&self, i: usize) -> Origin {
        let span = self
            .cell
            .operations
            .get(i)
            .map_or(Span::default(), |o| o.span);
        Origin::new("operation", self.qn[i].clone(), span)
    }

    fn cycle_origin(&self) -> Origin {
        let span = match self.cell.settings.cycle {
            Some(CycleBound::Absolute { span, .. })
            | Some(CycleBound::RelativeToMinimum { span, .. }) => span,
            None => self.cell.settings.span,
        };
        Origin::new("cell", "cycle bound", span)
    }

    /// True when `a` can end before `b` starts within their windows.
    fn can_precede(&self, a: usize, b: usize) -> bool {
        let (w, dmin) = (&self.w, &self.dmin);
        w.es[a] + dmin[a] <= w.lf[b] - dmin[b] + EPS
    }

    /// The robots of `r`'s non-empty tasks, in cell order.
    fn tasks_of(&self, r: usize) -> Vec<&'a Task> {
        let cell = self.cell;
        cell.tasks
            .iter()
            .filter(|t| t.robot == RobotId(r) && !t.ops.is_empty())
            .collect()
    }

    /// Zone pairs: two bookings of one zone by different robots. A booking is a run of
    /// consecutive operations of one task in the zone, during which the robot stays in it.
    fn zone_pairs(&self) -> Vec<OrderPair> {
        let (cell, qn) = (self.cell, &self.qn);
        let blocks = zone_blocks(cell);
        let block_name = |b: &ZoneBlock| {
            if b.first == b.last {
                qn[b.first.0].clone()
            } else {
                format!("{}..{}", qn[b.first.0], cell.operations[b.last.0].name)
            }
        };
        let mut pairs = Vec::new();
        for (x, bx) in blocks.iter().enumerate() {
            for by in blocks.iter().skip(x + 1) {
                if bx.zone != by.zone || bx.robot == by.robot {
                    continue;
                }
                let zone = &cell.zones[bx.zone.0];
                pairs.push(OrderPair {
                    kind: DisjunctionKind::Zone(bx.zone),
                    a: Booking::of(bx.first, bx.last),
                    b: Booking::of(by.first, by.last),
                    label: format!("{}:{}|{}", zone.name, block_name(bx), block_name(by)),
                    origin: Origin::new("zone", zone.name.clone(), zone.span),
                });
            }
        }
        pairs
    }

    /// Task pairs: two tasks of one robot never overlap.
    fn task_pairs(&self) -> Vec<OrderPair> {
        let cell = self.cell;
        let mut pairs = Vec::new();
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
                pairs.push(OrderPair {
                    kind: DisjunctionKind::Tasks(TaskId(a), TaskId(b)),
                    a: Booking::of(fa, la),
                    b: Booking::of(fb, lb),
                    label: format!("{}|{}", ta.qualified_name(), tb.qualified_name()),
                    origin: Origin::new("task", ta.qualified_name(), ta.span),
                });
            }
        }
        pairs
    }
}

/// A run of operations that is booked as one: its first and last operation.
#[derive(Debug, Clone, Copy)]
struct Booking {
    first: usize,
    last: usize,
}

impl Booking {
    fn of(first: OpId, last: OpId) -> Self {
        Booking {
            first: first.0,
            last: last.0,
        }
    }
}

/// Two bookings that must not overlap, in an order the solver chooses (eq. 19): of one zone by
/// different robots, or two tasks of one robot. "a before b": `a.last` ends before `b.first`
/// starts.
struct OrderPair {
    kind: DisjunctionKind,
    a: Booking,
    b: Booking,
    /// `zone:a|b` or `task|task`, for the names of its binary and rows.
    label: String,
    origin: Origin,
}

/// The MILP built block by block, one method per block of the formulation.
struct Builder<'a> {
    f: Frame<'a>,
    out: Named,
    start: Vec<ColId>,
    dur: Vec<ColId>,
    cycle: ColId,
    energy: Vec<Option<ColId>>,
    pwl: Vec<Option<Pwl>>,
    disjunctions: Vec<Disjunction>,
    decided: usize,
}

impl<'a> Builder<'a> {
    /// The problem with its timing columns: `start[op]` in its window, `dur[op]` in
    /// `[min, max]` (eq. 18: at least T0; exactly T0 for the minimum cycle time), and `cycle`.
    fn new(f: Frame<'a>) -> Self {
        let name = match f.goal {
            Goal::MinCycle => "minimum cycle time".to_string(),
            Goal::Energy { bound } => format!("least energy, cycle <= {} s", fmt_s(bound)),
        };
        let mut out = Named {
            p: Problem::new(format!("{} ({name})", f.cell.name)),
            names: HashSet::new(),
        };
        let n = f.dmin.len();
        let (w, dmin) = (&f.w, &f.dmin);
        let start = (0..n)
            .map(|i| {
                let lo = w.es[i];
                let hi = (w.lf[i] - dmin[i]).max(lo);
                let name = format!("start[{}]", f.qn[i]);
                out.column(name, VarKind::Continuous, lo, hi + EPS, f.op_origin(i))
            })
            .collect();
        let dur = (0..n)
            .map(|i| {
                let dmax = match f.goal {
                    Goal::MinCycle => dmin[i],
                    Goal::Energy { .. } => f.inputs.ops[i].max,
                };
                let hi = dmax.min(w.lf[i] - w.es[i]).max(dmin[i]);
                let name = format!("dur[{}]", f.qn[i]);
                out.column(name, VarKind::Continuous, dmin[i], hi, f.op_origin(i))
            })
            .collect();
        // Under a cycle bound the cell runs at that period (the takt of the line): a robot that
        // is done early waits, at its holding power, until the next cycle starts. So the cycle
        // is fixed at the bound, and every strategy is compared over the same period.
        let cycle_lo = match f.goal {
            Goal::MinCycle => 0.0,
            Goal::Energy { .. } => f.horizon,
        };
        let cycle = out.column(
            "cycle".into(),
            VarKind::Continuous,
            cycle_lo,
            f.horizon,
            f.cycle_origin(),
        );
        Builder {
            f,
            out,
            start,
            dur,
            cycle,
            energy: vec![None; n],
            pwl: vec![None; n],
            disjunctions: Vec::new(),
            decided: 0,
        }
    }

    fn finish(self) -> Compiled {
        Compiled {
            problem: self.out.p,
            goal: self.f.goal,
            start: self.start,
            dur: self.dur,
            energy: self.energy,
            cycle: self.cycle,
            pwl: self.pwl,
            windows: self.f.w,
            disjunctions: self.disjunctions,
            decided_pairs: self.decided,
        }
    }

    /// `end[op] = start[op] + dur[op]`.
    fn end(&self, i: usize) -> Expr {
        self.start[i] + self.dur[i]
    }

    /// Task sequences and precedences (eq. 17): an operation starts at least the lag after its
    /// predecessor ends, `start[j] - start[i] - dur[i] >= lag`.
    fn precedences(&mut self) {
        let (cell, qn) = (self.f.cell, &self.f.qn);
        for e in &self.f.graph.edges {
            let (i, j) = (e.from.0, e.to.0);
            let (name, origin) = match e.precedence {
                None => {
                    let task = &cell.tasks[cell.operations[j].task.0];
                    let (a, b) = (&cell.operations[i].name, &cell.operations[j].name);
                    (
                        format!("seq[{}:{a},{b}]", task.qualified_name()),
                        Origin::new("task", task.qualified_name(), task.span),
                    )
                }
                Some(k) => {
                    let label = format!("{} after {}", qn[j], qn[i]);
                    (
                        format!("prec[{},{}]", qn[i], qn[j]),
                        Origin::new("precedence", label, cell.precedences[k].span),
                    )
                }
            };
            let row = (self.start[j] - self.start[i] - self.dur[i]).geq(e.lag);
            self.out.row(name, row, origin);
        }
    }

    /// One zone or task-order disjunction (eq. 19), with σ = 1 for "a before b":
    /// `start[b.first] - end[a.last] >= -M_ab (1 - σ)` and
    /// `start[a.first] - end[b.last] >= -M_ba σ`, each big-M the most the other order can
    /// violate its row within the windows (`M_ab = lf[a.last] - es[b.first]`). Where the
    /// precedences or the windows decide the order there is no binary (one row or none); where
    /// neither order fits, the pair is unorderable.
    fn disjunction(&mut self, pair: OrderPair) -> Result<(), ScheduleError> {
        let OrderPair {
            kind,
            a,
            b,
            label,
            origin,
        } = pair;
        let g = &self.f.graph;
        if g.ordered(OpId(a.last), OpId(b.first)) || g.ordered(OpId(b.last), OpId(a.first)) {
            self.decided += 1;
            return Ok(());
        }
        let ab = self.f.can_precede(a.last, b.first);
        let ba = self.f.can_precede(b.last, a.first);
        let tag = match kind {
            DisjunctionKind::Zone(_) => "excl",
            DisjunctionKind::Tasks(..) => "order",
        };
        let sigma = match (ab, ba) {
            (false, false) => {
                return Err(ScheduleError::PairUnorderable {
                    kind,
                    a: OpId(a.last),
                    b: OpId(b.last),
                    bound: self.f.horizon,
                });
            }
            (true, true) => Some(self.out.binary(format!("{tag}[{label}]"), origin.clone())),
            _ => {
                self.decided += 1;
                None
            }
        };
        let w = &self.f.w;
        if ab {
            let lhs = self.start[b.first] - self.end(a.last);
            let row = match sigma {
                Some(s) => {
                    let m = round_up((w.lf[a.last] - w.es[b.first]).max(0.0) + EPS);
                    lhs.geq(-m * (1.0 - s))
                }
                None => lhs.geq(0.0),
            };
            let name = format!("{tag}[{}]", then(&label, true));
            self.out.row(name, row, origin.clone());
        }
        if ba {
            let lhs = self.start[a.first] - self.end(b.last);
            let row = match sigma {
                Some(s) => {
                    let m = round_up((w.lf[b.last] - w.es[a.first]).max(0.0) + EPS);
                    lhs.geq(-m * s)
                }
                None => lhs.geq(0.0),
            };
            let name = format!("{tag}[{}]", then(&label, false));
            self.out.row(name, row, origin);
        }
        if let Some(col) = sigma {
            self.disjunctions.push(Disjunction {
                kind,
                first: OpId(a.last),
                second: OpId(b.first),
                col,
            });
        }
        Ok(())
    }

    /// Load cuts, valid inequalities that tighten the LP relaxation: the operations of one zone
    /// never overlap, nor do those of one robot, so their durations fit between the group's
    /// earliest start and its latest tail: `Σ dur[i] - cycle <= -(min_i es_i + min_i tail_i)`.
    fn load_cuts(&mut self) {
        let (cell, w) = (self.f.cell, &self.f.w);
        let n = cell.operations.len();
        let mut groups: Vec<(String, Vec<usize>, Origin)> = Vec::new();
        for (z, zone) in cell.zones.iter().enumerate() {
            let ops = (0..n)
                .filter(|&i| cell.operations[i].zones.contains(&ZoneId(z)))
                .collect();
            let origin = Origin::new("zone", zone.name.clone(), zone.span);
            groups.push((format!("load[{}]", zone.name), ops, origin));
        }
        for (r, robot) in cell.robots.iter().enumerate() {
            let ops = (0..n)
                .filter(|&i| cell.operations[i].robot == RobotId(r))
                .collect();
            let origin = Origin::new("robot", robot.name.clone(), robot.span);
            groups.push((format!("load[{}]", robot.name), ops, origin));
        }
        let tail = |i: usize| w.horizon - w.lf[i];
        for (name, ops, origin) in groups {
            if ops.len() < 2 {
                continue;
            }
            let head = ops.iter().map(|&i| w.es[i]).fold(f64::INFINITY, f64::min);
            let foot = ops.iter().map(|&i| tail(i)).fold(f64::INFINITY, f64::min);
            let busy: Expr = ops.iter().map(|&i| self.dur[i]).sum();
            self.out
                .row(name, (busy - self.cycle).leq(-(head + foot)), origin);
        }
    }

    /// The cycle: `cycle >= end[last op]` of every task.
    fn cycle_rows(&mut self) {
        for task in &self.f.cell.tasks {
            if let Some(&l) = task.ops.last() {
                let name = format!("cycle[{}]", task.qualified_name());
                let origin = Origin::new("task", task.qualified_name(), task.span);
                self.out.row(name, self.cycle.geq(self.end(l.0)), origin);
            }
        }
    }

    /// PWL energy (see [`super::pwl`]): each variable-duration operation's energy function
    /// approximated to the cell's tolerance; its `energy[op]` in the objective, above every line
    /// `a + b dur` of a convex function (`energy[op] - b dur[op] >= a`), or tied to `dur[op]` by
    /// the incremental formulation of a non-convex one. Fixed energies and constant functions
    /// are the objective's constant.
    fn pwl_energy(&mut self) {
        for i in 0..self.f.inputs.ops.len() {
            let inp = &self.f.inputs.ops[i];
            if let OpEnergy::Fixed { energy: e, .. } = inp.energy {
                self.out.p.add_offset(e);
                continue;
            }
            let hi = self.out.p.columns[self.dur[i].0].upper;
            let s = pwl::samples(&inp.energy, self.f.dmin[i], hi);
            let f = pwl::approximate(&s, self.f.cell.settings.pwl_tolerance);
            if f.points.len() <= 1 {
                self.out.p.add_offset(f.points.first().map_or(0.0, |q| q.1));
                self.pwl[i] = Some(f);
                continue;
            }
            let lo_e = f.points.iter().map(|q| q.1).fold(f64::INFINITY, f64::min);
            let hi_e = (f.points.iter().map(|q| q.1)).fold(f64::NEG_INFINITY, f64::max);
            let name = format!("energy[{}]", self.f.qn[i]);
            let e = (self.out).column(name, VarKind::Continuous, lo_e, hi_e, self.f.op_origin(i));
            self.out.p.add_objective(e, 1.0);
            if f.convex {
                for (k, (a, b)) in f.lines().into_iter().enumerate() {
                    let name = format!("pwl[{}#{}]", self.f.qn[i], k + 1);
                    let row = (e - b * self.dur[i]).geq(a);
                    self.out.row(name, row, self.f.op_origin(i));
                }
            } else {
                self.incremental(i, &f, e);
            }
            self.energy[i] = Some(e);
            self.pwl[i] = Some(f);
        }
    }

    /// Incremental (delta) formulation of operation `i`'s non-convex PWL `f` with epigraph
    /// column `e`: `dur = x0 + Σ Δx_k δ_k`, `energy = y0 + Σ Δy_k δ_k`, `δ_k ∈ [0, 1]`, and binaries
    /// `z_k` with `δ_{k+1} <= z_k <= δ_k`, so that a piece is used only when all earlier pieces
    /// are full.
    fn incremental(&mut self, i: usize, f: &Pwl, e: ColId) {
        let (qn, origin, dur) = (&self.f.qn[i], self.f.op_origin(i), self.dur[i]);
        let out = &mut self.out;
        let k = f.points.len() - 1;
        let (x0, y0) = f.points[0];
        let deltas: Vec<ColId> = (0..k)
            .map(|s| {
                let name = format!("seg[{qn}#{}]", s + 1);
                out.column(name, VarKind::Continuous, 0.0, 1.0, origin.clone())
            })
            .collect();
        // A binary only where the slope decreases (a concave breakpoint); within a convex run
        // the continuous order `seg_{k+1} <= seg_k` suffices, because any filling of a convex run
        // costs at least the in-order filling (E >= PWL(d)), and the in-order filling is
        // feasible.
        let slopes: Vec<f64> = (f.points.windows(2))
            .map(|w| (w[1].1 - w[0].1) / (w[1].0 - w[0].0))
            .collect();
        let zs: Vec<Option<ColId>> = (0..k.saturating_sub(1))
            .map(|s| {
                let concave = slopes[s + 1] < slopes[s] - 1e-9 * (1.0 + slopes[s].abs());
                concave.then(|| out.binary(format!("inc[{qn}#{}]", s + 1), origin.clone()))
            })
            .collect();
        let pieces = || f.points.windows(2).zip(&deltas);
        let dx: Expr = pieces().map(|(w, &d)| (w[1].0 - w[0].0) * d).sum();
        let dy: Expr = pieces().map(|(w, &d)| (w[1].1 - w[0].1) * d).sum();
        out.row(
            format!("pwl_d[{qn}]"),
            (dur - dx).equals(x0),
            origin.clone(),
        );
        out.row(format!("pwl_e[{qn}]"), (e - dy).equals(y0), origin.clone());
        for (s, z) in zs.iter().enumerate() {
            let (this, next) = (deltas[s], deltas[s + 1]);
            let Some(z) = *z else {
                let name = format!("inc_ord[{qn}#{}]", s + 1);
                out.row(name, this.geq(next), origin.clone());
                continue;
            };
            out.row(
                format!("inc_lo[{qn}#{}]", s + 1),
                z.geq(next),
                origin.clone(),
            );
            out.row(
                format!("inc_hi[{qn}#{}]", s + 1),
                z.leq(this),
                origin.clone(),
            );
        }
    }

    /// Holding power idle at home: robot `r` is at home, at its home holding power, for
    /// `cycle - Σ_tasks (end[last op] - start[first op])`.
    fn idle_at_home(&mut self) {
        for r in 0..self.f.cell.robots.len() {
            let home = self.f.inputs.home_power.get(r).copied().unwrap_or(0.0);
            let busy: Expr = (self.f.tasks_of(r).into_iter())
                .filter_map(|t| Some((t.ops.first()?.0, t.ops.last()?.0)))
                .map(|(first, last)| self.end(last) - self.start[first])
                .sum();
            self.out.p.add_objective_expr(home * (self.cycle - busy));
        }
    }

    /// Holding power between two operations of a task, at the end pose of the first:
    /// `P_hold(a) (start[b] - end[a])`.
    fn idle_in_tasks(&mut self) {
        for r in 0..self.f.cell.robots.len() {
            for t in self.f.tasks_of(r) {
                for &o in &t.ops {
                    self.flexible_hold_modes(o.0);
                }
                for win in t.ops.windows(2) {
                    let (a, b) = (win[0].0, win[1].0);
                    let hold = self.f.inputs.ops[a].hold_power_end;
                    let idle = self.start[b] - self.end(a);
                    self.out.p.add_objective_expr(hold * idle);
                }
            }
        }
    }

    /// Power-saving modes on every idle interval of a robot that has modes: between two
    /// operations of a task, and at home between its tasks (see [`Builder::home_modes`]).
    fn power_modes(&mut self) {
        for r in 0..self.f.cell.robots.len() {
            let robot = &self.f.cell.robots[r];
            if robot.modes.is_empty() {
                continue;
            }
            for t in self.f.tasks_of(r) {
                for win in t.ops.windows(2) {
                    let (a, b) = (win[0].0, win[1].0);
                    let (w, dmin) = (&self.f.w, &self.f.dmin);
                    let ops = &self.f.cell.operations;
                    let interval = Interval {
                        label: format!("{},{}", ops[a].qualified_name(), ops[b].name),
                        hold: self.f.inputs.ops[a].hold_power_end,
                        mode_power: self.f.inputs.ops[a].mode_power.clone(),
                        longest: (w.lf[b] - dmin[b] - w.es[a] - dmin[a]).max(0.0),
                        bounds: vec![self.start[b] - self.end(a)],
                    };
                    mode_interval(&mut self.out, robot, interval);
                }
            }
            self.home_modes(r);
        }
    }

    /// Modes during a flexible `hold` (operation `o`): the robot stands at its pose for the
    /// step's whole duration, which bounds the time in a mode; the saving is against the step's
    /// own power, at the pose's mode powers.
    fn flexible_hold_modes(&mut self, o: usize) {
        let op = &self.f.cell.operations[o];
        let Some(power) = op.kind.flexible_hold_power() else {
            return;
        };
        let robot = &self.f.cell.robots[op.robot.0];
        let interval = Interval {
            label: op.qualified_name(),
            hold: power,
            mode_power: self.f.inputs.ops[o].mode_power.clone(),
            longest: self.f.inputs.ops[o].max,
            bounds: vec![Expr::from(self.dur[o])],
        };
        mode_interval(&mut self.out, robot, interval);
    }

    /// Robot `r`'s power at home, and its modes' powers there.
    fn home_power(&self, r: usize) -> (f64, Vec<f64>) {
        let inputs = &self.f.inputs;
        (
            inputs.home_power.get(r).copied().unwrap_or(0.0),
            inputs.home_mode_power.get(r).cloned().unwrap_or_default(),
        )
    }

    /// Modes at home, robot `r`: with no task the whole cycle, with one task the gap from its
    /// end to its start in the next cycle, with several the gap after each task to the next
    /// one in a cyclic order the solver chooses ([`Builder::successors`]).
    fn home_modes(&mut self, r: usize) {
        let robot = &self.f.cell.robots[r];
        let (home, home_modes) = self.home_power(r);
        let tasks = self.f.tasks_of(r);
        let first = |t: &Task| t.ops.first().map_or(0, |o| o.0);
        let last = |t: &Task| t.ops.last().map_or(0, |o| o.0);
        let (label, bounds) = match tasks.as_slice() {
            // The robot idles the whole cycle at home.
            [] => (format!("{}.home", robot.name), vec![Expr::from(self.cycle)]),
            [t] => {
                let gap = self.cycle - self.end(last(t)) + self.start[first(t)];
                (format!("{},home", t.qualified_name()), vec![gap])
            }
            _ => return self.successors(r, &tasks),
        };
        let interval = Interval {
            label,
            hold: home,
            mode_power: home_modes.clone(),
            longest: self.f.w.horizon,
            bounds,
        };
        mode_interval(&mut self.out, robot, interval);
    }

    /// Cyclic successors of robot `r`'s tasks (two or more; see docs/scheduling.md): binaries
    /// `next[a,b]` (b follows a) with one successor and one predecessor per task, and one
    /// `last[a]` (a ends the cycle). Unless a is last, its successor starts after it ends:
    /// `start[first b] - end[last a] + M (1 - next[a,b]) + M last[a] >= 0`; the home gap after
    /// a is at most the time to its successor's start, in this cycle or (wrapping round) the
    /// next: `gap <= start[first b] - end[last a] + M (1 - next[a,b]) + M last[a]` and
    /// `gap <= cycle - end[last a] + start[first b] + M (1 - next[a,b])`.
    fn successors(&mut self, r: usize, tasks: &[&Task]) {
        let robot = &self.f.cell.robots[r];
        let (home, home_modes) = self.home_power(r);
        let (k, big) = (tasks.len(), self.f.w.horizon + EPS);
        let origin = Origin::new("robot", robot.name.clone(), robot.span);
        let names: Vec<String> = tasks.iter().map(|t| t.qualified_name()).collect();
        let out = &mut self.out;
        let next: Vec<Vec<Option<ColId>>> = (0..k)
            .map(|a| {
                (0..k)
                    .map(|b| {
                        (a != b).then(|| {
                            out.binary(format!("next[{},{}]", names[a], names[b]), origin.clone())
                        })
                    })
                    .collect()
            })
            .collect();
        let is_last: Vec<ColId> = (0..k)
            .map(|a| out.binary(format!("last[{}]", names[a]), origin.clone()))
            .collect();
        for a in 0..k {
            let outs: Expr = (0..k).filter_map(|b| next[a][b]).sum();
            let ins: Expr = (0..k).filter_map(|b| next[b][a]).sum();
            out.row(
                format!("next_out[{}]", names[a]),
                outs.equals(1.0),
                origin.clone(),
            );
            out.row(
                format!("next_in[{}]", names[a]),
                ins.equals(1.0),
                origin.clone(),
            );
        }
        let lasts: Expr = is_last.iter().copied().sum();
        out.row(
            format!("last[{}]", robot.name),
            lasts.equals(1.0),
            origin.clone(),
        );
        let first = |a: usize| tasks[a].ops.first().map_or(0, |o| o.0);
        let end_of = |a: usize| {
            let l = tasks[a].ops.last().map_or(0, |o| o.0);
            self.start[l] + self.dur[l]
        };
        // The home gap after a, towards its successor b, unless a is last.
        let towards = |a: usize, b: usize, x: ColId| {
            self.start[first(b)] - end_of(a) + big * (1.0 - x) + big * is_last[a]
        };
        let mut intervals = Vec::with_capacity(k);
        for a in 0..k {
            let mut bounds = Vec::new();
            for b in 0..k {
                let Some(x) = next[a][b] else { continue };
                let name = format!("next_t[{},{}]", names[a], names[b]);
                self.out
                    .row(name, towards(a, b, x).geq(0.0), origin.clone());
                let wrap = self.cycle - end_of(a) + self.start[first(b)] + big * (1.0 - x);
                bounds.extend([towards(a, b, x), wrap]);
            }
            intervals.push(Interval {
                label: format!("{},next", names[a]),
                hold: home,
                mode_power: home_modes.clone(),
                longest: self.f.w.horizon,
                bounds,
            });
        }
        for interval in intervals {
            mode_interval(&mut self.out, robot, interval);
        }
    }
}

/// One idle interval of a robot, for its power-saving modes.
struct Interval {
    /// `R1.t,home`, `R1.a,b`, ... for the names of its columns and rows.
    label: String,
    /// Holding power when no mode is used, W.
    hold: f64,
    /// Power in each of the robot's modes there, W (indexed like `Robot::modes`).
    mode_power: Vec<f64>,
    /// The longest the interval can be, s.
    longest: f64,
    /// Upper bounds on its length: `gap <= bound` for each.
    bounds: Vec<Expr>,
}

/// Power-saving modes on one idle interval (a mode is worth having only below the holding
/// power, and only where the interval can reach its minimum idle time): per mode `m` a binary
/// `mode[m]` and its time `mode_t[m]`, with `min_idle_m mode[m] <= mode_t[m] <= longest mode[m]`,
/// at most one mode, `Σ_m mode_t[m] <= bound` for every bound on the gap, and the saving
/// `(P_hold - P_m) mode_t[m]` off the objective.
fn mode_interval(out: &mut Named, robot: &Robot, iv: Interval) {
    let (label, longest) = (&iv.label, iv.longest + EPS);
    let power = |i: usize, m: &PowerMode| iv.mode_power.get(i).copied().unwrap_or(m.power);
    let useful: Vec<(f64, &PowerMode)> = (robot.modes.iter().enumerate())
        .map(|(i, m)| (power(i, m), m))
        .filter(|&(p, m)| p < iv.hold && m.min_idle <= longest)
        .collect();
    if useful.is_empty() {
        return;
    }
    let mut times = Vec::new();
    let mut ons = Vec::new();
    for (p, m) in useful {
        let origin = Origin::new("mode", format!("{}.{}", robot.name, m.name), m.span);
        let name = format!("mode_t[{label}:{}]", m.name);
        let t = out.column(name, VarKind::Continuous, 0.0, longest, origin.clone());
        let on = out.binary(format!("mode[{label}:{}]", m.name), origin.clone());
        // The saving against holding: (hold - power) per second in the mode.
        out.p.add_objective(t, -(iv.hold - p));
        let name = format!("mode_on[{label}:{}]", m.name);
        out.row(name, t.leq(longest * on), origin.clone());
        out.row(
            format!("mode_min[{label}:{}]", m.name),
            t.geq(m.min_idle * on),
            origin,
        );
        times.push(t);
        ons.push(on);
    }
    let origin = Origin::new("robot", robot.name.clone(), robot.span);
    if ons.len() > 1 {
        let one: Expr = ons.iter().copied().sum();
        out.row(format!("mode_one[{label}]"), one.leq(1.0), origin.clone());
    }
    for (k, bound) in iv.bounds.into_iter().enumerate() {
        let total: Expr = times.iter().copied().sum();
        out.row(
            format!("mode_gap[{label}#{}]", k + 1),
            total.leq(bound),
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
