//! The anytime solver for large cyclic cells: a first checked schedule fast, better ones until
//! the limit, and a proven lower bound all along.
//!
//! In: a cell and its compiled MILP ([`super::compile`]). Out: the best solution found (every
//! column of the MILP), the best proven bound on the MILP's objective, and the trace of both
//! over time ([`TracePoint`]).
//!
//! Method (docs/scheduling.md, "Large cyclic cells"):
//!
//! 1. *Robot bounds.* The objective is a sum of per-robot terms (every column but a collision's
//!    period shift belongs to one robot) and the period is fixed, so dropping every row that
//!    couples two robots (time lags between them, compatibility, collisions) leaves one MILP per
//!    robot, a relaxation of the cell. Each is solved (side by side) to its node limit; the sum
//!    of their proven bounds is a proven bound of the cell, and each bound becomes a row
//!    `robot_lb[r]` of the cell's MILP (its robot's objective terms ≥ the bound), which every
//!    later relaxation inherits.
//! 2. *Elastic rows.* Every time lag and compatibility row between robots gets a priced slack,
//!    so that no construction stage can fail on them; a solution whose slacks are 0 is a
//!    schedule.
//! 3. *Planned construction.* Every robot's order and locations searched, apart from the MILP,
//!    until every time lag can be met ([`super::tours`]: difference constraints, collisions left
//!    out); that plan's choices completed to a first schedule, then the MILP with the orders
//!    fixed solved from it. On small cells (fewer than [`AnytimeLimits::greedy_max_integer`]
//!    free integer columns) the robot-by-robot construction follows too.
//! 4. *Robot-by-robot construction* (without a planned schedule, or on small cells). In file
//!    order: the robots placed so far keep their choices
//!    (locations, power modes, movements: their selectors fixed, their timing free), the robot
//!    being placed is free, those not yet placed are left out with every row they read. Each
//!    stage minimises the slacks (the energies left out: they cost most of the rows), started
//!    from the new robot's own optimum.
//! 5. *Repair.* Large-neighbourhood search on the slacks — each robot alone, then each two
//!    robots that share a row: every other robot's choices fixed, that sub-MILP solved from the
//!    current solution to a node limit. Neighbourhoods are taken in batches of
//!    [`AnytimeLimits::batch`], all from the same solution and side by side on the worker
//!    threads; the best of a batch (the first in order among equals) is kept when it improves.
//!    At slacks 0, the timing of the choices is solved again with the energies: the first
//!    schedule. The same search on the energy (slacks held at 0) follows when
//!    [`AnytimeLimits::search_share`] gives it time (by default it does not: on the 5-robot
//!    class the final solve below did better in the same time).
//! 6. *Final solve.* The whole MILP (slacks at 0, with the robot-bound rows) from the first
//!    schedule, for the rest of the time: it improves the schedule, and its bound the cell's.
//!
//! Every sub-MILP stops at a node limit or a gap, not a time limit, so the result does not
//! depend on the machine's speed or the thread count; only a binding time limit (a guard on
//! every solve, which also watches the deadline through HiGHS's interrupt callback) trades
//! that away.

use std::time::Instant;

use rayon::prelude::*;

use crate::milp::{
    ColId, Keep, Limit, MilpSolution, Origin, Problem, Sense, SolveOptions, SolveStatus, VarKind,
};
use crate::model::cyclic::CyclicCell;
use crate::span::Span;

use super::compile::CyclicCompiled;
use super::tours;

/// Work limits of the anytime solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnytimeLimits {
    /// Use it for MILPs with at least this many free integer columns (smaller ones are solved
    /// whole).
    pub min_integer: usize,
    /// Branch-and-bound nodes per robot bound's MILP.
    pub robot_nodes: u64,
    /// Branch-and-bound nodes per construction stage.
    pub stage_nodes: u64,
    /// Branch-and-bound nodes per neighbourhood sub-MILP of the search for energy.
    pub lns_nodes: u64,
    /// Branch-and-bound nodes per neighbourhood sub-MILP of the repair.
    pub repair_nodes: u64,
    /// Neighbourhood sub-MILPs in all (the search's work limit).
    pub lns_solves: usize,
    /// Neighbourhoods solved side by side from one incumbent. Fixed, not the thread count, so
    /// that the result is the same at any thread count.
    pub batch: usize,
    /// Branch-and-bound nodes of the final solve of the whole MILP (0: none).
    pub final_nodes: u64,
    /// Share of the time left after the construction that the search may use before the final
    /// solve.
    pub search_share: f64,
    /// Checks of the search for robot orders ([`super::tours`]; 0: construct robot by robot
    /// instead).
    pub tour_checks: usize,
    /// Branch-and-bound nodes of the MILP with every robot's order fixed.
    pub plan_nodes: u64,
    /// After a planned schedule, also construct robot by robot when the MILP has fewer free
    /// integer columns than this (on the 5-robot class that start ended better).
    pub greedy_max_integer: usize,
}

impl Default for AnytimeLimits {
    fn default() -> Self {
        AnytimeLimits {
            min_integer: 600,
            robot_nodes: 2000,
            stage_nodes: 10,
            lns_nodes: 100,
            repair_nodes: 30,
            lns_solves: 100_000,
            batch: 4,
            final_nodes: 100_000,
            search_share: 0.0,
            tour_checks: 200_000,
            plan_nodes: 1_000,
            greedy_max_integer: 2_000,
        }
    }
}

/// One point of the anytime trace.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TracePoint {
    /// Time since the run started, s.
    pub seconds: f64,
    /// Branch-and-bound nodes of every solve so far (a clock that does not depend on the
    /// machine).
    pub nodes: u64,
    /// The incumbent's MILP objective, J (NaN: none yet).
    pub objective: f64,
    /// The best proven bound on the MILP objective, J.
    pub bound: f64,
}

/// What the solver found.
#[derive(Debug, Clone)]
pub struct Anytime {
    /// How it ended.
    pub status: SolveStatus,
    /// The incumbent (every column; empty without one).
    pub values: Vec<f64>,
    /// Its objective (NaN without one).
    pub objective: f64,
    /// The best proven bound.
    pub bound: f64,
    /// Branch-and-bound nodes of all solves.
    pub nodes: u64,
    /// The trace: a point whenever the incumbent or the bound improved.
    pub trace: Vec<TracePoint>,
    /// Time to the first schedule, s since the run started.
    pub first_schedule: Option<f64>,
    /// Sub-MILPs solved (robot bounds, construction stages, neighbourhoods, final).
    pub solves: usize,
}

/// A callback that sees every trace point as it is made.
pub type Progress<'a> = &'a (dyn Fn(&TracePoint) + Sync);

/// The solver's state: the problem, who owns which column, limits, the clock.
struct Search<'a> {
    cell: &'a CyclicCell,
    c: &'a CyclicCompiled,
    /// The MILP with the robot-bound rows.
    problem: Problem,
    owner: Vec<Option<usize>>,
    robots: usize,
    /// Robots that share a row, per robot.
    neighbours: Vec<Vec<usize>>,
    opts: &'a SolveOptions,
    limits: AnytimeLimits,
    /// The cell's period, s.
    period: f64,
    started: Instant,
    deadline: Option<f64>,
    progress: Option<Progress<'a>>,
    /// The slack columns of the elastic rows (inter-robot time lags and compatibility).
    slacks: Vec<ColId>,
    /// `problem` with the slacks' sum as its objective: the repair's.
    feasibility: Problem,
    /// The movements' PWL energy columns `W` (left out of a repair's sub-MILPs).
    energies: Vec<ColId>,
    /// Whether the slacks are held at 0 (every solution is a schedule).
    strict: bool,
    /// Whether a solve was left out for want of time (the wind-down share of the limit).
    skipped: std::sync::atomic::AtomicBool,
    /// The current solution (every column of `problem`) and its objective with the penalties.
    cur: Vec<f64>,
    cur_obj: f64,
    out: Anytime,
}

/// Runs the anytime solver on `c`, the MILP of `cell`; the time limit of `opts` counts from
/// `started`.
pub fn solve(
    cell: &CyclicCell,
    c: &CyclicCompiled,
    opts: &SolveOptions,
    limits: AnytimeLimits,
    started: Instant,
    progress: Option<Progress<'_>>,
) -> Anytime {
    let owner = c.owners();
    let robots = cell.robots.len();
    let mut s = Search {
        cell,
        c,
        problem: c.problem.clone(),
        neighbours: neighbours(&c.problem, &owner, robots),
        owner,
        robots,
        opts,
        limits,
        period: cell.cycle,
        started,
        deadline: opts.time_limit,
        progress,
        slacks: Vec::new(),
        feasibility: Problem::default(),
        energies: c
            .dynamics
            .iter()
            .flatten()
            .flat_map(|a| a.alts.iter().filter_map(|m| m.energy))
            .collect(),
        strict: false,
        skipped: std::sync::atomic::AtomicBool::new(false),
        cur: Vec::new(),
        cur_obj: f64::INFINITY,
        out: Anytime {
            status: SolveStatus::StoppedNoSolution(Limit::Nodes),
            values: Vec::new(),
            objective: f64::NAN,
            bound: f64::NEG_INFINITY,
            nodes: 0,
            trace: Vec::new(),
            first_schedule: None,
            solves: 0,
        },
    };
    s.run();
    s.out
}

/// For each robot, the other robots that some row reads columns of together with it.
fn neighbours(p: &Problem, owner: &[Option<usize>], robots: usize) -> Vec<Vec<usize>> {
    let mut adj = vec![vec![false; robots]; robots];
    for row in &p.rows {
        let mut seen: Vec<usize> = row
            .terms
            .iter()
            .filter_map(|&(c, _)| owner.get(c.0).copied().flatten())
            .collect();
        seen.sort_unstable();
        seen.dedup();
        for &a in &seen {
            for &b in &seen {
                if a != b {
                    adj[a][b] = true;
                }
            }
        }
    }
    adj.into_iter()
        .map(|row| (0..robots).filter(|&b| row[b]).collect())
        .collect()
}

impl Search<'_> {
    fn elapsed(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Seconds left of the time limit (infinite without one).
    fn left(&self) -> f64 {
        self.deadline
            .map_or(f64::INFINITY, |d| (d - RESERVE - self.elapsed()).max(0.0))
    }

    fn interrupted(&self) -> bool {
        self.opts
            .interrupt
            .as_ref()
            .is_some_and(|i| i.is_requested())
    }

    /// Options of one sub-solve: at most `seconds` s, to the relative gap `gap`.
    fn sub_options(&self, seconds: f64, gap: f64) -> SolveOptions {
        let mut o = self.opts.clone();
        o.time_limit = Some(seconds.max(0.01));
        o.gap = gap.max(self.opts.gap);
        o
    }

    fn gap(&self) -> f64 {
        gap(self.out.objective, self.out.bound)
    }

    /// Records a trace point (and tells the callback).
    fn mark(&mut self) {
        let p = TracePoint {
            seconds: self.elapsed(),
            nodes: self.out.nodes,
            objective: self.out.objective,
            bound: self.out.bound,
        };
        if let Some(f) = self.progress {
            f(&p);
        }
        self.out.trace.push(p);
    }

    fn count(&mut self, sol: &MilpSolution) {
        self.out.nodes += sol.nodes;
        self.out.solves += 1;
    }

    /// Takes `x` (every column) if it is better than the incumbent.
    fn offer(&mut self, x: Vec<f64>) -> bool {
        let obj = self.c.problem.objective_at(&x);
        let inc = self.out.objective;
        let better = obj.is_finite() && (inc.is_nan() || obj < inc - improvement(inc));
        if !better {
            return false;
        }
        if self.out.first_schedule.is_none() {
            self.out.first_schedule = Some(self.elapsed());
        }
        self.out.values = x;
        self.out.objective = obj;
        self.mark();
        true
    }

    fn run(&mut self) {
        let Some(bounds) = self.robot_bounds() else {
            return;
        };
        self.add_bound_rows(&bounds);
        self.make_elastic(&bounds);
        let planned = self.planned(&bounds);
        let greedy = !planned || self.free_integer() < self.limits.greedy_max_integer;
        if planned && !greedy {
            self.search(true);
        } else if let Some(x) = self.unplanned(&bounds) {
            self.cur = x;
            if !self.offer_current() {
                self.cur_obj = self.violation(&self.cur);
                self.search(false);
            }
            if self.cur_violation() <= VIOLATION_TOL {
                self.strict = true;
                self.cur_obj = self.problem.objective_at(&self.cur);
                self.search(true);
            }
        }
        if self.stopped() {
            return self.finish(None);
        }
        self.strict = true;
        let last = (self.limits.final_nodes > 0).then(|| self.final_solve());
        self.finish(last.flatten());
    }

    /// Step 3 (robot by robot), with the slacks free again.
    fn unplanned(&mut self, bounds: &[(f64, Vec<f64>)]) -> Option<Vec<f64>> {
        self.strict = false;
        self.construct(bounds)
    }

    /// The MILP's free integer columns.
    fn free_integer(&self) -> usize {
        (self.c.problem.columns.iter())
            .filter(|x| x.kind != VarKind::Continuous && x.lower < x.upper)
            .count()
    }

    /// The robots' own optima, every robot's columns from its own bound's MILP (slacks at 0).
    fn own_optima(&self, bounds: &[(f64, Vec<f64>)]) -> Vec<f64> {
        let mut x = vec![0.0; self.problem.columns.len()];
        for (j, o) in self.owner.iter().enumerate() {
            if let Some(r) = *o {
                x[j] = bounds[r].1.get(j).copied().unwrap_or(0.0);
            }
        }
        x
    }

    /// Step 3 (planned): the robots' orders and locations searched from their own optima until
    /// every time lag can be met ([`super::tours`]); the choices of that plan completed to a
    /// schedule (every selector fixed, the collisions' period shifts and the timing free), then
    /// the MILP with the orders fixed solved from it. True if a schedule came of it.
    fn planned(&mut self, bounds: &[(f64, Vec<f64>)]) -> bool {
        if self.limits.tour_checks == 0 || self.stopped() {
            return false;
        }
        let own = self.own_optima(bounds);
        let Some(plan) = tours::plan_of(self.cell, self.c, &own) else {
            return false;
        };
        let mut search = tours::TourSearch::new(self.cell);
        let deadline = self.deadline.map(|d| d - RESERVE);
        let stop = || {
            self.interrupted()
                || deadline.is_some_and(|d| self.started.elapsed().as_secs_f64() >= d)
        };
        let half = self.limits.tour_checks / 2;
        let mut found = search.search(plan.clone(), half, false, &stop);
        if found.faults > 0 || found.lambda > 0.0 {
            let other = search.search(plan, half, true, &stop);
            if (other.faults, other.lambda) < (found.faults, found.lambda) {
                found = other;
            }
        }
        self.strict = true;
        let mut keep = self.base_keep();
        search.fix(self.c, &found.plan, &mut keep);
        let mut x = own;
        if let Some(start) = search.solution(self.c, &found.plan) {
            x[..start.len()].copy_from_slice(&start);
            let mut fixed = keep.clone();
            for (j, col) in self.c.problem.columns.iter().enumerate() {
                let free_k = self.owner[j].is_none();
                if col.kind != VarKind::Continuous && !free_k && fixed[j] == Keep::Free {
                    fixed[j] = Keep::Fixed(start[j]);
                }
            }
            let work = (self.limits.stage_nodes, self.opts.gap);
            let (sol, y) = self.solve_sub(false, &fixed, &[], &x, work);
            self.count(&sol);
            if !y.is_empty() {
                x = y;
                self.take(&x);
            }
        }
        if self.free_integer() < self.limits.greedy_max_integer {
            // A small cell: the robot-by-robot construction and the final solve follow.
            return !self.out.values.is_empty();
        }
        let start: Vec<(ColId, f64)> = (0..self.c.problem.columns.len())
            .filter(|&j| self.c.problem.columns[j].kind != VarKind::Continuous)
            .map(|j| (ColId(j), x[j]))
            .collect();
        let work = (self.limits.plan_nodes, self.opts.gap);
        let (sol, y) = self.solve_sub(false, &keep, &start, &x, work);
        self.count(&sol);
        if !y.is_empty() {
            self.take(&y);
        }
        !self.out.values.is_empty()
    }

    /// Offers `x` (every column of `problem`) as a schedule and makes it the current solution
    /// when it is the best.
    fn take(&mut self, x: &[f64]) {
        let mut y = x.to_vec();
        y.truncate(self.c.problem.columns.len());
        if self.offer(y) {
            self.cur = x.to_vec();
            self.cur_obj = self.problem.objective_at(x);
        }
    }

    /// True when the run must stop: interrupted, out of time, or within the gap.
    fn stopped(&self) -> bool {
        self.interrupted() || self.left() <= 0.0 || self.gap() <= self.opts.gap
    }

    /// Every column free; the slacks held at 0 when strict.
    fn base_keep(&self) -> Vec<Keep> {
        let mut keep = vec![Keep::Free; self.problem.columns.len()];
        if self.strict {
            for s in &self.slacks {
                keep[s.0] = Keep::Fixed(0.0);
            }
        }
        keep
    }

    /// The columns of robot `r` free, every other robot's dropped.
    fn robot_alone(&self, r: usize) -> Vec<Keep> {
        self.owner
            .iter()
            .map(|&o| {
                if o == Some(r) {
                    Keep::Free
                } else {
                    Keep::Dropped
                }
            })
            .collect()
    }

    /// Step 1: each robot's MILP alone; `None` when one has no schedule (then neither has the
    /// cell: the status says why).
    fn robot_bounds(&mut self) -> Option<Vec<(f64, Vec<f64>)>> {
        let keeps: Vec<Vec<Keep>> = (0..self.robots).map(|r| self.robot_alone(r)).collect();
        let o = self.sub_options(self.left(), BOUND_GAP);
        let nodes = self.limits.robot_nodes;
        let p = &self.problem;
        let solve_one = |keep: &Vec<Keep>| {
            let sub = p.restrict(keep);
            let sol = sub.problem.solve_limited(&o, &[], Some(nodes));
            (sub, sol)
        };
        let solved: Vec<_> = if self.opts.threads == Some(1) {
            keeps.iter().map(solve_one).collect()
        } else {
            keeps.par_iter().map(solve_one).collect()
        };
        let mut out = Vec::new();
        let mut total = 0.0;
        for ((sub, sol), keep) in solved.into_iter().zip(&keeps) {
            let Ok(sol) = sol else {
                self.out.status = SolveStatus::Error;
                return None;
            };
            self.count(&sol);
            if !sol.status.has_solution() {
                self.out.status = sol.status;
                return None;
            }
            total += if sol.bound.is_finite() {
                sol.bound
            } else {
                f64::NEG_INFINITY
            };
            out.push((sol.bound, sub.lift(&sol.values, keep, &[])));
        }
        self.out.bound = total;
        self.mark();
        Some(out)
    }

    /// The rows `robot_lb[r]`: robot `r`'s objective terms ≥ its bound.
    fn add_bound_rows(&mut self, bounds: &[(f64, Vec<f64>)]) {
        for (r, (b, _)) in bounds.iter().enumerate() {
            if !b.is_finite() {
                continue;
            }
            let terms: Vec<(ColId, f64)> = self
                .problem
                .objective
                .iter()
                .filter(|&&(c, _)| self.owner.get(c.0).copied().flatten() == Some(r))
                .copied()
                .collect();
            let origin = Origin::new("robot", format!("robot {r}"), Span::default());
            // Slightly below the bound: a row exactly at it may cut off the optimum by rounding.
            let rhs = b - 1e-7 * (1.0 + b.abs());
            self.problem
                .add_row(format!("robot_lb[{r}]"), terms, Sense::Ge, rhs, origin);
        }
    }

    /// Gives every row that couples robots by time lag or compatibility a slack column `v ≥ 0`
    /// priced at [`PENALTY`] times the cell's mean power per second (time lags) or per period
    /// (compatibility), so that the construction never fails on them; the repair search then
    /// drives the slacks to 0.
    fn make_elastic(&mut self, bounds: &[(f64, Vec<f64>)]) {
        let c = self.c.problem.columns.len();
        let period = self.period.max(1e-9);
        let power = bounds.iter().map(|b| b.0.max(0.0)).sum::<f64>() / period;
        let price = PENALTY * power.max(1.0);
        for i in 0..self.problem.rows.len() {
            let row = &self.problem.rows[i];
            let (lag, compat) = (
                row.name.starts_with("lag["),
                row.name.starts_with("compat["),
            );
            if !(lag || compat) || !self.couples(i) {
                continue;
            }
            let (sign, cost) = match (row.sense, compat) {
                (Sense::Ge, false) => (1.0, price),
                (Sense::Le, true) => (-1.0, price * period),
                _ => continue,
            };
            let name = format!("slack[{}]", row.name);
            let origin = row.origin.clone();
            let v = self
                .problem
                .add_column(name, VarKind::Continuous, 0.0, f64::INFINITY, origin);
            self.problem.rows[i].terms.push((v, sign));
            self.problem.add_objective(v, cost);
            self.slacks.push(v);
            self.owner.push(None);
        }
        debug_assert!(self.problem.columns.len() == c + self.slacks.len());
        let mut f = self.problem.clone();
        f.objective = self.slacks.iter().map(|&v| (v, 1.0)).collect();
        self.feasibility = f;
    }

    /// True when row `i` reads columns of two robots or more.
    fn couples(&self, i: usize) -> bool {
        let mut seen = None;
        self.problem.rows[i].terms.iter().any(|&(c, _)| {
            match (self.owner.get(c.0).copied().flatten(), seen) {
                (Some(r), Some(q)) => r != q,
                (Some(r), None) => {
                    seen = Some(r);
                    false
                }
                _ => false,
            }
        })
    }

    /// The slacks' sum in `x` (s of time lags missed, compatibilities broken).
    fn violation(&self, x: &[f64]) -> f64 {
        self.slacks
            .iter()
            .map(|s| x.get(s.0).copied().unwrap_or(0.0))
            .sum()
    }

    fn cur_violation(&self) -> f64 {
        self.violation(&self.cur)
    }

    /// Offers the current solution as a schedule when its slacks are 0.
    fn offer_current(&mut self) -> bool {
        if self.cur_violation() > VIOLATION_TOL {
            return false;
        }
        if !self.strict {
            // A repair's solution leaves the energies out: the timing of its choices solved
            // again with them, every robot's choices fixed.
            let mut keep = self.base_keep();
            for s in &self.slacks {
                keep[s.0] = Keep::Fixed(0.0);
            }
            for r in 0..self.robots {
                self.fix_robot(&mut keep, r, &self.cur);
            }
            let work = (self.limits.stage_nodes, self.opts.gap);
            let (sol, x) = self.solve_sub(false, &keep, &[], &self.cur, work);
            self.count(&sol);
            if x.is_empty() {
                return false;
            }
            self.cur = x;
        }
        let mut x = self.cur.clone();
        x.truncate(self.c.problem.columns.len());
        self.offer(x);
        true
    }

    /// `keep` with robot `r`'s choices fixed at those of `x`: the selector of the chosen
    /// alternative at 1; the selector, duration and energy of every other one at 0.
    fn fix_robot(&self, keep: &mut [Keep], r: usize, x: &[f64]) {
        let v = |c: ColId| x.get(c.0).copied().unwrap_or(0.0);
        let mut set = |c: ColId, k: Keep| {
            if let Some(slot) = keep.get_mut(c.0) {
                *slot = k;
            }
        };
        let statics = self.c.statics[r].iter().flat_map(|a| &a.alts);
        let statics = statics.map(|alt| (alt.select, [Some(alt.dur), None]));
        let dynamics = self.c.dynamics[r].iter().flat_map(|a| &a.alts);
        let dynamics = dynamics.map(|alt| (alt.select, [Some(alt.dur), alt.energy]));
        for (select, rest) in statics.chain(dynamics) {
            if v(select) > 0.5 {
                set(select, Keep::Fixed(1.0));
            } else {
                set(select, Keep::Fixed(0.0));
                for c in rest.into_iter().flatten() {
                    set(c, Keep::Fixed(0.0));
                }
            }
        }
    }

    /// Solves the sub-problem `keep` from `start` (original columns) within `nodes` nodes and
    /// the time left; its solution lifted to every column (dropped ones from `x`), if any.
    fn solve_sub(
        &self,
        repair: bool,
        keep: &[Keep],
        start: &[(ColId, f64)],
        x: &[f64],
        (nodes, gap): (u64, f64),
    ) -> (MilpSolution, Vec<f64>) {
        let sub = if repair {
            // The energies do not matter to a repair: their columns and rows left out.
            let mut k = keep.to_vec();
            for &w in &self.energies {
                k[w.0] = Keep::Dropped;
            }
            self.feasibility.restrict(&k)
        } else {
            self.problem.restrict(keep)
        };
        // HiGHS winds down past its deadline on large models: the time left less its share.
        let seconds = self.left() - sub.problem.rows.len() as f64 / WIND_DOWN_ROWS;
        if self.deadline.is_some() && seconds <= 0.0 {
            self.skipped
                .store(true, std::sync::atomic::Ordering::Relaxed);
            return (failed(), Vec::new());
        }
        let o = self.sub_options(seconds, gap);
        let first: Vec<(ColId, f64)> = start
            .iter()
            .filter_map(|&(c, v)| sub.local.get(c.0).copied().flatten().map(|l| (l, v)))
            .collect();
        let sol = sub
            .problem
            .solve_limited(&o, &first, Some(nodes))
            .unwrap_or_else(|_| failed());
        let lifted = if sol.status.has_solution() && !sol.values.is_empty() {
            sub.lift(&sol.values, keep, x)
        } else {
            Vec::new()
        };
        (sol, lifted)
    }

    /// Step 2: robot by robot; every column's value (slacks too), or `None` when out of time.
    fn construct(&mut self, bounds: &[(f64, Vec<f64>)]) -> Option<Vec<f64>> {
        // Every column's value so far: the robots' own optima, replaced stage by stage.
        let mut x = self.own_optima(bounds);
        // Robot 0 alone is its own bound's MILP: its optimum stands.
        for r in 1..self.robots {
            if self.interrupted() || self.left() <= 0.0 {
                return None;
            }
            x = self.stage(r, &x)?;
        }
        Some(x)
    }

    /// One construction stage: robot `r` placed after robots `0..r`, those kept as they are
    /// and the robots after `r` left out (with the rows they read).
    fn stage(&mut self, r: usize, x: &[f64]) -> Option<Vec<f64>> {
        // Robot r's own optimum as the start (its selectors; HiGHS completes the rest).
        let start: Vec<(ColId, f64)> = (0..x.len())
            .filter(|&j| self.owner[j] == Some(r))
            .map(|j| (ColId(j), x[j]))
            .collect();
        let keep = self.stage_keep(r, x);
        let work = (self.limits.stage_nodes, STAGE_GAP);
        let (sol, next) = self.solve_sub(true, &keep, &start, x, work);
        self.count(&sol);
        (!next.is_empty()).then_some(next)
    }

    /// Robots before `r` fixed at `x`, `r` free, later ones left out.
    fn stage_keep(&self, r: usize, x: &[f64]) -> Vec<Keep> {
        let mut keep = self.base_keep();
        for (k, &o) in keep.iter_mut().zip(&self.owner) {
            if o.is_some_and(|q| q > r) {
                *k = Keep::Dropped;
            }
        }
        for q in 0..r {
            self.fix_robot(&mut keep, q, x);
        }
        keep
    }

    /// The neighbourhoods: each robot, then each two neighbours.
    fn neighbourhoods(&self) -> Vec<Vec<usize>> {
        let mut out: Vec<Vec<usize>> = (0..self.robots).map(|r| vec![r]).collect();
        for a in 0..self.robots {
            for &b in &self.neighbours[a] {
                if a < b {
                    out.push(vec![a, b]);
                }
            }
        }
        out
    }

    /// Step 3: the large-neighbourhood search from the current solution: strict, for energy
    /// (within the search's share of the time); else to repair, until the slacks are 0.
    fn search(&mut self, strict: bool) {
        let hoods = self.neighbourhoods();
        let share = if strict {
            self.limits.search_share.clamp(0.0, 1.0)
        } else {
            1.0
        };
        if share <= 0.0 {
            return;
        }
        let until = self.elapsed() + share * self.left();
        // The incumbent's version when each neighbourhood was last solved to optimality.
        let mut clean: Vec<Option<usize>> = vec![None; hoods.len()];
        let mut version = 0usize;
        let order: Vec<usize> = (0..hoods.len()).collect();
        loop {
            let before = version;
            for batch in order.chunks(self.limits.batch.max(1)) {
                if self.interrupted()
                    || self.elapsed() >= until
                    || self.out.solves >= self.limits.lns_solves
                    || (strict && self.gap() <= self.opts.gap)
                {
                    return;
                }
                let todo: Vec<usize> = batch
                    .iter()
                    .copied()
                    .filter(|&n| clean[n] != Some(version))
                    .collect();
                let results = self.solve_batch(&hoods, &todo);
                let mut best: Option<(usize, f64, Vec<f64>)> = None;
                for (&n, (sol, x)) in todo.iter().zip(results) {
                    self.count(&sol);
                    if sol.status == SolveStatus::Optimal {
                        clean[n] = Some(version);
                    }
                    if x.is_empty() {
                        continue;
                    }
                    let obj = if strict {
                        self.problem.objective_at(&x)
                    } else {
                        self.violation(&x)
                    };
                    if best.as_ref().is_none_or(|b| obj < b.1) {
                        best = Some((n, obj, x));
                    }
                }
                let Some((n, obj, x)) = best else { continue };
                if obj < self.cur_obj - improvement(self.cur_obj) {
                    self.cur = x;
                    self.cur_obj = obj;
                    version += 1;
                    if clean[n] == Some(version - 1) {
                        clean[n] = Some(version);
                    }
                    if self.offer_current() && !strict {
                        return;
                    }
                }
            }
            if version == before {
                return;
            }
        }
    }

    /// Solves the neighbourhoods `todo` (indices into `hoods`) from the current solution, side
    /// by side.
    fn solve_batch(&self, hoods: &[Vec<usize>], todo: &[usize]) -> Vec<(MilpSolution, Vec<f64>)> {
        let inc = &self.cur;
        let one = |&n: &usize| {
            let mut keep = self.base_keep();
            for r in (0..self.robots).filter(|r| !hoods[n].contains(r)) {
                self.fix_robot(&mut keep, r, inc);
            }
            let start: Vec<(ColId, f64)> = inc
                .iter()
                .enumerate()
                .map(|(j, &v)| (ColId(j), v))
                .collect();
            let gap = if self.strict {
                self.opts.gap
            } else {
                REPAIR_GAP
            };
            let nodes = if self.strict {
                self.limits.lns_nodes
            } else {
                self.limits.repair_nodes
            };
            self.solve_sub(!self.strict, &keep, &start, inc, (nodes, gap))
        };
        if self.opts.threads == Some(1) {
            todo.iter().map(one).collect()
        } else {
            todo.par_iter().map(one).collect()
        }
    }

    /// Step 4: the whole MILP (slacks at 0) from the incumbent for the time left.
    fn final_solve(&mut self) -> Option<MilpSolution> {
        let keep = self.base_keep();
        let sub = self.problem.restrict(&keep);
        // HiGHS winds down past its deadline on large models: the time left less its share.
        let margin = sub.problem.rows.len() as f64 / WIND_DOWN_ROWS;
        let seconds = self.left() - margin;
        if self.deadline.is_some() && seconds <= 0.0 {
            self.skipped
                .store(true, std::sync::atomic::Ordering::Relaxed);
            return None;
        }
        let start: Vec<(ColId, f64)> = self
            .out
            .values
            .iter()
            .enumerate()
            .filter_map(|(j, &v)| sub.local.get(j).copied().flatten().map(|l| (l, v)))
            .collect();
        let o = self.sub_options(seconds, self.opts.gap);
        let sol = sub
            .problem
            .solve_limited(&o, &start, Some(self.limits.final_nodes))
            .unwrap_or_else(|_| failed());
        self.count(&sol);
        if sol.bound.is_finite() && sol.bound > self.out.bound {
            self.out.bound = sol.bound;
            self.mark();
        }
        if sol.status.has_solution() && !sol.values.is_empty() {
            let mut x = sub.lift(&sol.values, &keep, &[]);
            x.truncate(self.c.problem.columns.len());
            self.offer(x);
        }
        Some(sol)
    }

    /// The status from how the last solve ended and the gap.
    fn finish(&mut self, last: Option<MilpSolution>) {
        if self.out.objective.is_finite() && self.out.bound > self.out.objective {
            // The bound's rounding: never above the incumbent.
            self.out.bound = self.out.objective;
        }
        let limit = if self.interrupted() {
            Limit::Interrupt
        } else if self.left() <= 0.0 || self.skipped.load(std::sync::atomic::Ordering::Relaxed) {
            Limit::Time
        } else {
            match last.map(|s| s.status) {
                Some(SolveStatus::Stopped(l) | SolveStatus::StoppedNoSolution(l)) => l,
                _ => Limit::Nodes,
            }
        };
        self.out.status = if self.out.values.is_empty() {
            SolveStatus::StoppedNoSolution(limit)
        } else if self.gap() <= self.opts.gap {
            SolveStatus::Optimal
        } else {
            SolveStatus::Stopped(limit)
        };
    }
}

/// The relative gap the robots' own MILPs are solved to: their bounds are proven whatever the
/// gap, and the cell's gap is seldom below it.
const BOUND_GAP: f64 = 1e-3;

/// The relative gap a construction stage is solved to: it chooses one robot's alternatives,
/// which the search improves later; proving that choice optimal is not worth its time.
const STAGE_GAP: f64 = 1e-2;

/// The relative gap of a repair's sub-MILPs: their objective is dominated by the slacks'
/// price, and only a schedule (slacks at 0) is wanted of them.
const REPAIR_GAP: f64 = 1e-2;

/// The price of an elastic row's slack: this many times the cell's mean power (the robots'
/// bounds over the period) per second of a time lag missed, per period for a compatibility.
const PENALTY: f64 = 10.0;

/// Slacks summing to at most this are 0 (a schedule).
const VIOLATION_TOL: f64 = 1e-7;

/// Seconds of the time limit kept for what follows the search: checking the schedule and
/// writing the results (on the 12-robot cells the last solve's wind-down and the check took
/// about 1 s).
const RESERVE: f64 = 0.5;

/// Rows of a sub-MILP per second of the time limit kept for HiGHS to wind down after its
/// deadline: on the 8-robot cells (58 000 rows) the final solve ended 2.5 s late, on a
/// 12-robot cell the MILP with the orders fixed (35 000 rows) 2.4 s.
const WIND_DOWN_ROWS: f64 = 20_000.0;

/// The least improvement that counts: relative 1e-9 of the incumbent.
fn improvement(obj: f64) -> f64 {
    1e-9 * (1.0 + obj.abs())
}

/// The relative gap of an objective and a bound (HiGHS's definition).
pub fn gap(objective: f64, bound: f64) -> f64 {
    if !objective.is_finite() || !bound.is_finite() {
        return f64::INFINITY;
    }
    ((objective - bound) / objective.abs().max(1e-10)).max(0.0)
}

/// A failed solve.
fn failed() -> MilpSolution {
    MilpSolution {
        status: SolveStatus::Error,
        objective: f64::NAN,
        bound: f64::NAN,
        gap: f64::INFINITY,
        values: Vec::new(),
        seconds: 0.0,
        nodes: 0,
    }
}
