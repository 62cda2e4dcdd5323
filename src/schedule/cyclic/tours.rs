//! Robot orders for large cyclic cells: every robot's order of static activities, and their
//! locations, chosen so that the time lags between robots can all be met, before a MILP
//! chooses the rest.
//!
//! In: a cell and a [`Plan`] (each robot's order and locations, from the robots' own optima).
//! Out: a plan whose time lags can all be met (as far as the relaxation below tells), or the
//! least shortfall the search reached.
//!
//! Method (docs/scheduling.md, "Large cyclic cells"). With every robot's order and locations
//! fixed, the timing is a system of difference constraints (C4, C5): the start `a_i` and end
//! `b_i` of each static activity, `lo ≤ b_i − a_i ≤ hi` (its location's fastest mode to its
//! longest duration), the movement to the next activity `min ≤ a_j − b_i ≤ max` (less `C` after
//! the robot's last activity; the widest over the movements between the two locations), and
//! every time lag `s_to − s_from ≥ l − h C` (a dynamic activity starts where its static activity
//! ends). Collisions are left out: the MILP with the orders fixed settles them. The system is
//! feasible iff its constraint graph has no negative cycle (Bellman–Ford, stopped at the first
//! cycle of its predecessor graph). Relaxing every time lag between two robots by `λ`, the least
//! `λ` that makes it feasible (bisection), `λ*`, measures how far a plan is from meeting them.
//!
//! A plan's score is its *faults* — order steps with no movement between their locations (their
//! range then the widest over every movement of the step) and hand-overs whose locations are
//! not compatible (C6) — then `λ*`. A local search takes the first move that lowers the score:
//! relocating a segment of one robot's order (up to [`SEGMENT`] activities), or moving one
//! static activity to another location (and a hand-over's partner to a compatible one), first
//! on the robots of the negative cycle that decides `λ*`. When no move helps it makes a random
//! relocation there (a fixed seed: the same result every run).
//!
//! Written by hand: one check is a label-correcting pass over a few thousand edges, and the
//! search makes tens of thousands of them, where HiGHS did not find one feasible set of orders
//! in 120 s on the MILP (`medium_cells` #0); no crate does difference constraints with a
//! relaxation parameter. A check allocates nothing (its buffers are kept between calls), nor
//! does trying a move (it is made in a kept plan).

use crate::milp::{ColId, Keep};
use crate::model::cyclic::{ActRef, CyclicCell, ModeRef};

use super::compile::CyclicCompiled;

/// An order of a robot's static activities: `tour[i]` is the static activity after `i` (a
/// single cycle through all of them).
pub type Tour = Vec<usize>;

/// Every robot's order and the location of each of its static activities.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// `tours[r]`.
    pub tours: Vec<Tour>,
    /// `locs[r][i]`: the location index of static activity `i` of robot `r`.
    pub locs: Vec<Vec<usize>>,
}

/// Where a search ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// The plan.
    pub plan: Plan,
    /// Its faults (0: every step has a movement, every hand-over compatible locations).
    pub faults: usize,
    /// Its `λ*`, s (0 with no faults: every time lag can be met, collisions aside).
    pub lambda: f64,
}

/// The longest segment of an order that one move relocates.
const SEGMENT: usize = 6;

/// No node, edge or activity.
const NONE: usize = usize::MAX;

/// A constraint `x[to] − x[from] ≤ w (+ λ for a time lag between robots)`.
#[derive(Debug, Clone, Copy)]
struct Edge {
    from: usize,
    to: usize,
    w: f64,
    lag: bool,
}

/// A move of the search.
#[derive(Debug, Clone, Copy)]
enum Move {
    /// Robot `r`'s segment of `len` activities from `p`, moved to after `u`.
    Relocate {
        r: usize,
        p: usize,
        len: usize,
        u: usize,
    },
    /// Robot `r`'s static activity `i` to location `l`.
    Locate { r: usize, i: usize, l: usize },
}

/// The check and the search for one cell.
pub struct TourSearch<'a> {
    cell: &'a CyclicCell,
    /// Index of each robot's first static activity among all.
    base: Vec<usize>,
    /// `join[r][i * n + j]`: the dynamic activities from `i` to `j`.
    join: Vec<Vec<Vec<usize>>>,
    /// The time lags' edges (they do not depend on the plan).
    lags: Vec<Edge>,
    /// For each robot and static activity, the operations (compatibility groups) it is in.
    handover: Vec<Vec<Vec<usize>>>,
    edges: Vec<Edge>,
    dist: Vec<f64>,
    /// The potentials of the last feasible check: where the next one starts (any start gives
    /// the same answer; a near one, fewer passes).
    warm: Vec<f64>,
    pred: Vec<usize>,
    stamp: Vec<usize>,
    /// The built edges by their tail: `out[first[v]..first[v + 1]]` leave node `v`.
    first: Vec<usize>,
    out: Vec<usize>,
    queue: std::collections::VecDeque<usize>,
    queued: Vec<bool>,
    /// Checks made.
    pub checks: usize,
    seed: u64,
}

impl<'a> TourSearch<'a> {
    /// The check for `cell`.
    pub fn new(cell: &'a CyclicCell) -> TourSearch<'a> {
        let mut base = Vec::new();
        let mut nodes = 0;
        let mut join = Vec::new();
        let mut handover = Vec::new();
        for robot in &cell.robots {
            base.push(nodes);
            let n = robot.statics.len();
            nodes += n;
            let mut j = vec![Vec::new(); n * n];
            for (e, d) in robot.dynamics.iter().enumerate() {
                if d.from < n && d.to < n {
                    j[d.from * n + d.to].push(e);
                }
            }
            join.push(j);
            handover.push(vec![Vec::new(); n]);
        }
        for (k, pairs) in cell.compatibility.iter().enumerate() {
            for m in pairs.iter().flat_map(|&(a, b)| [a, b]) {
                if let ModeRef::Location { robot, act, .. } = m {
                    let ops = handover.get_mut(robot).and_then(|h| h.get_mut(act));
                    if let Some(ops) = ops.filter(|o| !o.contains(&k)) {
                        ops.push(k);
                    }
                }
            }
        }
        let mut s = TourSearch {
            cell,
            base,
            join,
            lags: Vec::new(),
            handover,
            edges: Vec::new(),
            dist: vec![0.0; 2 * nodes],
            warm: vec![0.0; 2 * nodes],
            pred: vec![NONE; 2 * nodes],
            stamp: vec![NONE; 2 * nodes],
            first: vec![0; 2 * nodes + 1],
            out: Vec::new(),
            queue: std::collections::VecDeque::with_capacity(2 * nodes),
            queued: vec![false; 2 * nodes],
            checks: 0,
            seed: 0x9E37_79B9_7F4A_7C15,
        };
        s.lags = cell.lags.iter().filter_map(|l| s.lag_edge(l)).collect();
        s
    }

    /// Node of the start (`end` false) or the end of robot `r`'s static activity `i`.
    fn node(&self, r: usize, i: usize, end: bool) -> usize {
        2 * (self.base[r] + i) + usize::from(end)
    }

    /// The node and constant of an activity's start: a static activity's own, a dynamic
    /// activity's the end of the static activity it leaves (less `C` after the last one).
    fn start(&self, a: ActRef) -> Option<(usize, f64)> {
        match a {
            ActRef::Static(r, i) => {
                (i < self.cell.robots.get(r)?.statics.len()).then(|| (self.node(r, i, false), 0.0))
            }
            ActRef::Dynamic(r, e) => {
                let robot = self.cell.robots.get(r)?;
                let from = robot.dynamics.get(e)?.from;
                let wrap = if from == robot.last {
                    -self.cell.cycle
                } else {
                    0.0
                };
                (from < robot.statics.len()).then(|| (self.node(r, from, true), wrap))
            }
        }
    }

    /// `s_to − s_from ≥ l − h C` as `x_f − x_t ≤ −(l − h C) + c_f − c_t`.
    fn lag_edge(&self, l: &crate::model::cyclic::TimeLag) -> Option<Edge> {
        let (f, cf) = self.start(l.from)?;
        let (t, ct) = self.start(l.to)?;
        let need = l.length - f64::from(l.height) * self.cell.cycle;
        Some(Edge {
            from: t,
            to: f,
            w: -(need + cf - ct),
            lag: l.from.robot() != l.to.robot(),
        })
    }

    /// The shortest and longest duration of robot `r`'s static activity `i` at location `l`.
    fn stat_range(&self, r: usize, i: usize, l: usize) -> (f64, f64) {
        let robot = &self.cell.robots[r];
        let s = &robot.statics[i];
        let power = s
            .locations
            .get(l)
            .map(|x| x.power.as_slice())
            .unwrap_or(&[]);
        let lo = (robot.modes.iter().zip(power))
            .filter(|(_, p)| p.is_some())
            .map(|(m, _)| s.min.max(m.min_idle))
            .fold(f64::INFINITY, f64::min);
        (lo.min(s.max), s.max)
    }

    /// The dynamic activity and movement of robot `r` from `i` at location `li` to `j` at `lj`,
    /// and the widest range of such movements; `None` if there is none.
    fn step(&self, r: usize, (i, li): (usize, usize), (j, lj): (usize, usize)) -> Option<Step> {
        let robot = &self.cell.robots[r];
        let n = robot.statics.len();
        let mut out: Option<Step> = None;
        for &e in self.join[r].get(i * n + j)? {
            for mv in &robot.dynamics[e].movements {
                if mv.from_loc != li || mv.to_loc != lj {
                    continue;
                }
                match &mut out {
                    Some(s) => s.range = (s.range.0.min(mv.min), s.range.1.max(mv.max)),
                    None => {
                        out = Some(Step {
                            dynamic: e,
                            range: (mv.min, mv.max),
                        })
                    }
                }
            }
        }
        out
    }

    /// The widest range of every movement of robot `r` from `i` to `j` (whatever the
    /// locations), if a dynamic activity joins them.
    fn any_step(&self, r: usize, i: usize, j: usize) -> Option<(f64, f64)> {
        let robot = &self.cell.robots[r];
        let n = robot.statics.len();
        let moves =
            (self.join[r].get(i * n + j)?.iter()).flat_map(|&e| &robot.dynamics[e].movements);
        moves.fold(None, |acc, m| {
            Some(acc.map_or((m.min, m.max), |(lo, hi): (f64, f64)| {
                (lo.min(m.min), hi.max(m.max))
            }))
        })
    }

    /// Whether a hand-over's compatibility group `k` holds at `locs` (C6: if one of its
    /// locations is chosen, a compatible one is chosen with it).
    fn compatible(&self, k: usize, locs: &[Vec<usize>]) -> bool {
        let at = |m: ModeRef| match m {
            ModeRef::Location { robot, act, loc } => {
                locs.get(robot).and_then(|l| l.get(act)) == Some(&loc)
            }
            ModeRef::Movement { .. } => false,
        };
        let pairs = &self.cell.compatibility[k];
        let touched = pairs.iter().any(|&(a, b)| at(a) || at(b));
        !touched || pairs.iter().any(|&(a, b)| at(a) && at(b))
    }

    /// The plan's faults: steps without a movement between their locations, incompatible
    /// hand-overs.
    pub fn faults(&self, plan: &Plan) -> usize {
        let all: Vec<usize> = (0..self.cell.robots.len()).collect();
        self.step_faults(plan, &all) + self.compat_faults(plan)
    }

    /// The steps of robots `robots` without a movement between their locations.
    fn step_faults(&self, plan: &Plan, robots: &[usize]) -> usize {
        robots
            .iter()
            .map(|&r| {
                let (tour, locs) = (&plan.tours[r], &plan.locs[r]);
                (0..tour.len())
                    .filter(|&i| {
                        self.step(r, (i, locs[i]), (tour[i], locs[tour[i]]))
                            .is_none()
                    })
                    .count()
            })
            .sum()
    }

    /// The hand-overs whose locations are not compatible.
    fn compat_faults(&self, plan: &Plan) -> usize {
        (0..self.cell.compatibility.len())
            .filter(|&k| !self.compatible(k, &plan.locs))
            .count()
    }

    /// The faults of `next`, made from `plan` (with `faults`) by `mv`.
    fn faults_after(&self, plan: &Plan, faults: usize, mv: Move, next: &Plan) -> usize {
        let touched: Vec<usize> = match mv {
            Move::Relocate { r, .. } => vec![r],
            Move::Locate { r, i, .. } => {
                let mut t = vec![r];
                let partners = self.handover[r][i]
                    .iter()
                    .flat_map(|&k| &self.cell.compatibility[k]);
                for m in partners.flat_map(|&(a, b)| [a, b]) {
                    if let ModeRef::Location { robot, .. } = m
                        && !t.contains(&robot)
                    {
                        t.push(robot);
                    }
                }
                t
            }
        };
        let compat = |p: &Plan| match mv {
            Move::Relocate { .. } => 0,
            Move::Locate { .. } => self.compat_faults(p),
        };
        faults + self.step_faults(next, &touched) + compat(next)
            - self.step_faults(plan, &touched)
            - compat(plan)
    }

    /// The edges of `plan` into `self.edges`.
    fn build(&mut self, plan: &Plan) {
        let mut edges = std::mem::take(&mut self.edges);
        edges.clear();
        for (r, robot) in self.cell.robots.iter().enumerate() {
            let (tour, locs) = (&plan.tours[r], &plan.locs[r]);
            for i in 0..robot.statics.len() {
                let (a, b) = (self.node(r, i, false), self.node(r, i, true));
                let (lo, hi) = self.stat_range(r, i, locs[i]);
                edges.push(Edge {
                    from: a,
                    to: b,
                    w: hi,
                    lag: false,
                });
                edges.push(Edge {
                    from: b,
                    to: a,
                    w: -lo,
                    lag: false,
                });
                let j = tour[i];
                let range = (self.step(r, (i, locs[i]), (j, locs[j])).map(|s| s.range))
                    .or_else(|| self.any_step(r, i, j));
                let Some((mlo, mhi)) = range else { continue };
                let wrap = if i == robot.last {
                    self.cell.cycle
                } else {
                    0.0
                };
                let next = self.node(r, j, false);
                edges.push(Edge {
                    from: b,
                    to: next,
                    w: mhi - wrap,
                    lag: false,
                });
                edges.push(Edge {
                    from: next,
                    to: b,
                    w: wrap - mlo,
                    lag: false,
                });
            }
        }
        edges.extend_from_slice(&self.lags);
        // The edges by tail (a counting sort into kept buffers).
        self.first.fill(0);
        for e in &edges {
            self.first[e.from + 1] += 1;
        }
        for v in 1..self.first.len() {
            self.first[v] += self.first[v - 1];
        }
        self.out.resize(edges.len(), 0);
        let mut next = std::mem::take(&mut self.stamp);
        let len = next.len();
        next.copy_from_slice(&self.first[..len]);
        for (k, e) in edges.iter().enumerate() {
            self.out[next[e.from]] = k;
            next[e.from] += 1;
        }
        self.stamp = next;
        self.edges = edges;
    }

    /// Whether the built edges, the lags relaxed by `lambda`, have no negative cycle; if they
    /// have one, a node on it is the error. Label-correcting from the last feasible potentials
    /// (one pass over every edge, then a queue of the nodes that changed), stopped at the first
    /// cycle of the predecessor graph, which is looked for after every `nodes` relaxations.
    fn feasible(&mut self, lambda: f64) -> Result<(), usize> {
        self.checks += 1;
        self.dist.copy_from_slice(&self.warm);
        self.pred.fill(NONE);
        self.queued.fill(false);
        self.queue.clear();
        let tol = 1e-9 * (1.0 + self.cell.cycle);
        let nodes = self.dist.len();
        for k in 0..self.edges.len() {
            self.relax(k, lambda, tol);
        }
        let cap = nodes.saturating_mul(self.edges.len()).max(1);
        let mut relaxed = 0usize;
        while let Some(u) = self.queue.pop_front() {
            self.queued[u] = false;
            for idx in self.first[u]..self.first[u + 1] {
                if self.relax(self.out[idx], lambda, tol) {
                    relaxed += 1;
                    if relaxed.is_multiple_of(nodes.max(1))
                        && let Some(v) = self.parent_cycle()
                    {
                        return Err(v);
                    }
                    if relaxed > cap {
                        return Err(u);
                    }
                }
            }
        }
        self.warm.copy_from_slice(&self.dist);
        Ok(())
    }

    /// Relaxes edge `k`; true if it lowered its head, which is then queued.
    fn relax(&mut self, k: usize, lambda: f64, tol: f64) -> bool {
        let e = self.edges[k];
        let w = if e.lag { e.w + lambda } else { e.w };
        let d = self.dist[e.from] + w;
        if d >= self.dist[e.to] - tol {
            return false;
        }
        self.dist[e.to] = d;
        self.pred[e.to] = k;
        if !self.queued[e.to] {
            self.queued[e.to] = true;
            self.queue.push_back(e.to);
        }
        true
    }

    /// A node on a cycle of the predecessor graph, if it has one: such a cycle is negative.
    fn parent_cycle(&mut self) -> Option<usize> {
        self.stamp.fill(NONE);
        for start in 0..self.pred.len() {
            let mut v = start;
            while v != NONE && self.stamp[v] == NONE {
                self.stamp[v] = start;
                v = match self.pred[v] {
                    NONE => NONE,
                    k => self.edges[k].from,
                };
            }
            if v != NONE && self.stamp[v] == start {
                return Some(v);
            }
        }
        None
    }

    /// The robots and static activities of the predecessor cycle through `v`.
    fn cycle_robots(&self, v: usize) -> (Vec<usize>, Vec<(usize, usize)>) {
        let mut out = Vec::new();
        let mut acts = Vec::new();
        let mut u = v;
        for _ in 0..self.dist.len() {
            let r = self.base.iter().rposition(|&b| b <= u / 2).unwrap_or(0);
            if !out.contains(&r) {
                out.push(r);
            }
            let act = (r, u / 2 - self.base[r]);
            if !acts.contains(&act) {
                acts.push(act);
            }
            u = match self.pred.get(u) {
                Some(&k) if k != NONE => self.edges[k].from,
                _ => break,
            };
            if u == v {
                break;
            }
        }
        out.sort_unstable();
        (out, acts)
    }

    /// `λ*` of `plan`: 0 when feasible as it is, infinite when no relaxation of the lags helps
    /// (a robot's own cycle cannot fit the period).
    pub fn lambda(&mut self, plan: &Plan) -> f64 {
        self.build(plan);
        if self.feasible(0.0).is_ok() {
            return 0.0;
        }
        let scale = self.cell.cycle.max(1.0);
        let mut hi = scale;
        while self.feasible(hi).is_err() {
            hi *= 4.0;
            if hi > 1e3 * scale {
                return f64::INFINITY;
            }
        }
        let mut lo = 0.0;
        while hi - lo > LAMBDA_TOL * scale {
            let mid = 0.5 * (lo + hi);
            if self.feasible(mid).is_ok() {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        hi
    }

    /// Searches from `plan` until it has no faults and `λ*` is 0, `checks` checks are spent,
    /// [`STALL`] checks bring no better score, or `stop` says so (asked every
    /// [`STOP_EVERY`] checks). With `fault_phase`, every move that lowers the faults is taken
    /// before any other; without it, the faults and `λ*` fall together.
    pub fn search(
        &mut self,
        mut plan: Plan,
        checks: usize,
        fault_phase: bool,
        stop: &dyn Fn() -> bool,
    ) -> Found {
        let budget = self.checks + checks;
        let mut faults = self.faults(&plan);
        let mut lambda = self.lambda(&plan);
        let mut asked = self.checks;
        let mut best = (faults, lambda, self.checks);
        while (faults > 0 || lambda > 0.0) && self.checks < budget {
            if (faults, lambda) < (best.0, best.1) {
                best = (faults, lambda, self.checks);
            } else if self.checks > best.2 + STALL {
                break;
            }
            if self.checks >= asked + STOP_EVERY {
                asked = self.checks;
                if stop() {
                    break;
                }
            }
            if faults > 0
                && fault_phase
                && let Some(p) = self.fewer_faults(&plan, faults, (budget, stop))
            {
                plan = p;
                faults = self.faults(&plan);
                lambda = self.lambda(&plan);
                continue;
            }
            // With the lags met, only fewer faults is better.
            let step = (LAMBDA_STEP * self.cell.cycle.max(1.0)).min(0.5 * lambda);
            let target = if lambda > 0.0 { lambda - step } else { -1.0 };
            self.build(&plan);
            let (hot, acts) = match self.feasible(target.max(0.0)) {
                Ok(()) => (Vec::new(), Vec::new()),
                Err(v) => self.cycle_robots(v),
            };
            let robots = self.cell.robots.len();
            let order: Vec<usize> = (hot.iter().copied())
                .chain((0..robots).filter(|r| !hot.contains(r)))
                .collect();
            let mut better = None;
            for &r in &order {
                better = self.first_better(&plan, (r, &acts), (faults, target), (budget, stop));
                if better.is_some() {
                    break;
                }
            }
            match better {
                Some(p) => plan = p,
                None => {
                    if !self.perturb(&mut plan, &hot) {
                        break;
                    }
                }
            }
            faults = self.faults(&plan);
            lambda = self.lambda(&plan);
        }
        Found {
            plan,
            faults,
            lambda,
        }
    }

    /// The plan after the first move of robot `r` that lowers the score below `(faults,
    /// target)` (fewer faults, or as many and the lags met when relaxed by `target`).
    fn first_better(
        &mut self,
        plan: &Plan,
        (r, acts): (usize, &[(usize, usize)]),
        (faults, target): (usize, f64),
        (budget, stop): (usize, &dyn Fn() -> bool),
    ) -> Option<Plan> {
        let mut moves = self.moves(plan, r);
        // Moves of the activities on the negative cycle first: they change its length.
        let hot = |i: usize| acts.contains(&(r, i));
        moves.sort_by_key(|m| match *m {
            Move::Relocate { p, u, .. } => !(hot(p) || hot(u) || hot(plan.tours[r][u])),
            Move::Locate { i, .. } => !hot(i),
        });
        let mut next = plan.clone();
        for mv in moves {
            if self.checks >= budget || (self.checks.is_multiple_of(STOP_EVERY) && stop()) {
                return None;
            }
            self.apply_into(plan, mv, &mut next);
            let f = self.faults_after(plan, faults, mv, &next);
            if f > faults {
                continue;
            }
            if f < faults {
                return Some(next);
            }
            if target >= 0.0 {
                self.build(&next);
                if self.feasible(target).is_ok() {
                    return Some(next);
                }
            }
        }
        None
    }

    /// The plan after the first move that lowers its faults, location changes first.
    fn fewer_faults(
        &mut self,
        plan: &Plan,
        faults: usize,
        (budget, stop): (usize, &dyn Fn() -> bool),
    ) -> Option<Plan> {
        let mut next = plan.clone();
        for r in 0..self.cell.robots.len() {
            let mut moves = self.moves(plan, r);
            moves.sort_by_key(|m| matches!(m, Move::Relocate { .. }));
            for mv in moves {
                if self.checks >= budget || stop() {
                    return None;
                }
                self.apply_into(plan, mv, &mut next);
                if self.faults_after(plan, faults, mv, &next) < faults {
                    return Some(next);
                }
            }
        }
        None
    }

    /// A random relocation on one of the robots `hot` (any robot if none); false if none has
    /// one.
    fn perturb(&mut self, plan: &mut Plan, hot: &[usize]) -> bool {
        let pool: Vec<usize> = if hot.is_empty() {
            (0..self.cell.robots.len()).collect()
        } else {
            hot.to_vec()
        };
        for _ in 0..pool.len() {
            let r = pool[self.next_random() % pool.len()];
            let moves: Vec<Move> = (self.moves(plan, r).into_iter())
                .filter(|m| matches!(m, Move::Relocate { .. }))
                .collect();
            if !moves.is_empty() {
                let mv = moves[self.next_random() % moves.len()];
                *plan = self.apply(plan, mv);
                return true;
            }
        }
        false
    }

    /// xorshift64: the same sequence every run.
    fn next_random(&mut self) -> usize {
        let mut x = self.seed;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.seed = x;
        (x >> 11) as usize
    }

    /// Every move of robot `r`: relocations whose steps a dynamic activity joins, then
    /// location changes.
    fn moves(&self, plan: &Plan, r: usize) -> Vec<Move> {
        let tour = &plan.tours[r];
        let n = tour.len();
        let joined = |i: usize, j: usize| self.any_step(r, i, j).is_some();
        let pred = predecessors(tour);
        let mut out = Vec::new();
        for (p, &before) in pred.iter().enumerate() {
            let mut q = p;
            for len in 1..=SEGMENT.min(n.saturating_sub(2)) {
                if len > 1 {
                    q = tour[q];
                }
                let after = tour[q];
                if in_segment(tour, p, len, before) || !joined(before, after) {
                    continue;
                }
                let mut u = after;
                while u != before {
                    let v = tour[u];
                    if joined(u, p) && joined(q, v) {
                        out.push(Move::Relocate { r, p, len, u });
                    }
                    u = v;
                }
            }
        }
        for (i, s) in self.cell.robots[r].statics.iter().enumerate() {
            for l in (0..s.locations.len()).filter(|&l| l != plan.locs[r][i]) {
                out.push(Move::Locate { r, i, l });
            }
        }
        out
    }

    /// `plan` after `mv`.
    fn apply(&self, plan: &Plan, mv: Move) -> Plan {
        let mut next = plan.clone();
        self.apply_into(plan, mv, &mut next);
        next
    }

    /// `next` made `plan` after `mv` (in place: its buffers are reused); a location change
    /// also moves each hand-over partner it makes incompatible to the first compatible
    /// location.
    fn apply_into(&self, plan: &Plan, mv: Move, next: &mut Plan) {
        next.clone_from(plan);
        match mv {
            Move::Relocate { r, p, len, u } => relocate(&mut next.tours[r], p, len, u),
            Move::Locate { r, i, l } => {
                next.locs[r][i] = l;
                for &k in &self.handover[r][i] {
                    if self.compatible(k, &next.locs) {
                        continue;
                    }
                    let mine = ModeRef::Location {
                        robot: r,
                        act: i,
                        loc: l,
                    };
                    let partner = self.cell.compatibility[k].iter().find_map(|&(a, b)| {
                        (a == mine)
                            .then_some(b)
                            .or_else(|| (b == mine).then_some(a))
                    });
                    if let Some(ModeRef::Location { robot, act, loc }) = partner {
                        next.locs[robot][act] = loc;
                    }
                }
            }
        }
    }

    /// Every column of the cell's MILP at `plan` when it has no faults and its lags can all be
    /// met: the times of a feasible timing of the relaxation (robot 0's last activity ending at
    /// `C`), each static activity in its location's fastest mode, each step's movement between
    /// the chosen locations. Collisions are not settled: their period shifts are left at 0.
    pub fn solution(&mut self, c: &CyclicCompiled, plan: &Plan) -> Option<Vec<f64>> {
        if self.faults(plan) > 0 {
            return None;
        }
        self.build(plan);
        self.feasible(0.0).ok()?;
        let last = self.cell.robots.first()?.last;
        let shift = self.cell.cycle - self.dist[self.node(0, last, true)];
        let mut x = vec![0.0; c.problem.columns.len()];
        for (r, robot) in self.cell.robots.iter().enumerate() {
            let t = |i: usize, end: bool| self.dist[self.node(r, i, end)] + shift;
            for (i, s) in robot.statics.iter().enumerate() {
                let a = &c.statics[r][i];
                let (start, end) = (t(i, false), t(i, true));
                let fastest =
                    (a.alts.iter().filter(|m| m.loc == plan.locs[r][i])).min_by(|p, q| {
                        let lo = |m: usize| s.min.max(robot.modes[m].min_idle);
                        lo(p.mode).total_cmp(&lo(q.mode))
                    })?;
                for (col, v) in [
                    (a.start, start),
                    (a.dur, end - start),
                    (fastest.select, 1.0),
                ] {
                    x[col.0] = v;
                }
                x[fastest.dur.0] = end - start;
            }
            for (e, d) in robot.dynamics.iter().enumerate() {
                let wrap = if d.from == robot.last {
                    self.cell.cycle
                } else {
                    0.0
                };
                x[c.dynamics[r][e].start.0] = t(d.from, true) - wrap;
            }
            for i in 0..robot.statics.len() {
                let j = plan.tours[r][i];
                let (li, lj) = (plan.locs[r][i], plan.locs[r][j]);
                let step = self.step(r, (i, li), (j, lj))?;
                let a = &c.dynamics[r][step.dynamic];
                let wrap = if i == robot.last {
                    self.cell.cycle
                } else {
                    0.0
                };
                let dur = t(j, false) - (t(i, true) - wrap);
                let alt = a.alts.iter().find(|m| {
                    let mv = &robot.dynamics[step.dynamic].movements[m.mov];
                    mv.from_loc == li
                        && mv.to_loc == lj
                        && mv.min <= dur + 1e-9
                        && dur <= mv.max + 1e-9
                })?;
                let mv = &robot.dynamics[step.dynamic].movements[alt.mov];
                for (col, v) in [(a.dur, dur), (alt.select, 1.0), (alt.dur, dur)] {
                    x[col.0] = v;
                }
                if let Some(w) = alt.energy {
                    x[w.0] = mv.energy_at(dur);
                }
            }
        }
        Some(x)
    }

    /// `keep` with every robot's order fixed at `plan`: each dynamic activity off it fixed at
    /// 0 (selectors, durations, energies); the rest as it was. A step that several dynamic
    /// activities make keeps the one [`TourSearch::solution`] takes.
    pub fn fix(&self, c: &CyclicCompiled, plan: &Plan, keep: &mut [Keep]) {
        for (r, robot) in self.cell.robots.iter().enumerate() {
            let mut on = vec![false; robot.dynamics.len()];
            for i in 0..robot.statics.len() {
                let j = plan.tours[r][i];
                let step = self.step(r, (i, plan.locs[r][i]), (j, plan.locs[r][j]));
                let first = || self.join[r][i * robot.statics.len() + j].first().copied();
                if let Some(e) = step.map(|s| s.dynamic).or_else(first) {
                    on[e] = true;
                }
            }
            for (_, a) in c.dynamics[r].iter().enumerate().filter(|&(e, _)| !on[e]) {
                let cols = a
                    .alts
                    .iter()
                    .flat_map(|m| [Some(m.select), Some(m.dur), m.energy]);
                for col in cols.flatten().chain([a.dur]) {
                    set(keep, col, Keep::Fixed(0.0));
                }
            }
        }
    }
}

fn set(keep: &mut [Keep], col: ColId, k: Keep) {
    if let Some(slot) = keep.get_mut(col.0) {
        *slot = k;
    }
}

/// A step of an order: the dynamic activity that makes it, and the widest range of its
/// movements between the step's two locations.
#[derive(Debug, Clone, Copy)]
struct Step {
    dynamic: usize,
    range: (f64, f64),
}

/// The plan of a solution `x` of the cell's MILP: each robot's performed dynamic activities and
/// the location of each static activity (`None` where a static activity has no performed
/// dynamic activity out of it).
pub fn plan_of(cell: &CyclicCell, c: &CyclicCompiled, x: &[f64]) -> Option<Plan> {
    let v = |col: ColId| x.get(col.0).copied().unwrap_or(0.0);
    let mut tours = Vec::new();
    for (r, robot) in cell.robots.iter().enumerate() {
        let mut tour = vec![NONE; robot.statics.len()];
        for (e, d) in robot.dynamics.iter().enumerate() {
            let performed: f64 = c.dynamics[r][e].alts.iter().map(|m| v(m.select)).sum();
            if performed > 0.5 {
                *tour.get_mut(d.from)? = d.to;
            }
        }
        if tour.contains(&NONE) {
            return None;
        }
        tours.push(tour);
    }
    let locs = (c.statics.iter())
        .map(|acts| {
            acts.iter()
                .map(|a| a.chosen(x).map_or(0, |b| b.loc))
                .collect()
        })
        .collect();
    Some(Plan { tours, locs })
}

/// The predecessor of each activity in `tour`.
fn predecessors(tour: &[usize]) -> Vec<usize> {
    let mut pred = vec![0; tour.len()];
    for (i, &j) in tour.iter().enumerate() {
        if let Some(p) = pred.get_mut(j) {
            *p = i;
        }
    }
    pred
}

/// Whether `x` is one of the `len` activities from `p`.
fn in_segment(tour: &[usize], p: usize, len: usize, x: usize) -> bool {
    let mut v = p;
    for _ in 0..len {
        if v == x {
            return true;
        }
        v = tour[v];
    }
    false
}

/// Moves the segment of `len` activities from `p` to after `u`.
fn relocate(tour: &mut [usize], p: usize, len: usize, u: usize) {
    let mut before = p;
    while tour[before] != p {
        before = tour[before];
    }
    let mut q = p;
    for _ in 1..len {
        q = tour[q];
    }
    let after = tour[q];
    tour[before] = after;
    let v = tour[u];
    tour[u] = p;
    tour[q] = v;
}

/// Checks without a better score after which a search ends.
const STALL: usize = 60_000;

/// How often (in checks) the search asks whether to stop.
const STOP_EVERY: usize = 256;

/// Bisection tolerance of `λ*`, as a share of the period.
const LAMBDA_TOL: f64 = 1e-4;

/// The least improvement of `λ*` a move must make, as a share of the period.
const LAMBDA_STEP: f64 = 1e-3;
