//! Large-neighbourhood search: a better first incumbent for the energy solve of a large cell.
//!
//! In: a compiled energy MILP, the cell, and a feasible start that sets every order binary
//! (the minimum-cycle schedule). Out: [`Lns`] — the best solution found (every column), never
//! worse than the start.
//!
//! Method: fix every order binary (zone exclusion and task order) at the incumbent's value except
//! those of one neighbourhood, solve that sub-MILP from the incumbent with a node limit, keep it
//! if it is better; neighbourhoods are each pair of robots that share a zone (every order binary
//! of either robot), then each zone (its exclusion binaries and the task orders of the robots in
//! it) unless a pair's neighbourhood contains it. Passes repeat while one improves, up to
//! [`LnsLimits::passes`]; a neighbourhood is skipped while the binaries it fixes are those it was
//! last solved to optimality with. Node limits instead of
//! time limits keep the result independent of the machine's load; the time budget only guards
//! against a pathological instance (when it stops the search, the result depends on timing).
//! The search also stops once the incumbent is within the solve's gap of a given lower bound (the
//! LP relaxation's, with the pair bounds of [`super::bound`]): the final solve then only has to
//! confirm it. Binaries other than order binaries (PWL, power-saving modes) stay free in every
//! sub-MILP.

use std::time::Instant;

use crate::milp::{ColId, Problem, SolveError, SolveOptions, SolveStatus};
use crate::model::{Cell, RobotId};

use super::compile::{Compiled, DisjunctionKind};

/// Limits of the search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LnsLimits {
    /// Passes over all neighbourhoods (a pass without improvement ends the search).
    pub passes: usize,
    /// Branch-and-bound nodes per sub-MILP.
    pub nodes: u64,
    /// Branch-and-bound nodes of all sub-MILPs together (the work budget; deterministic).
    pub total_nodes: u64,
    /// Wall-clock budget, s (a guard; see the module docs).
    pub seconds: f64,
}

impl Default for LnsLimits {
    fn default() -> Self {
        LnsLimits {
            passes: 3,
            nodes: 200,
            total_nodes: 3000,
            seconds: f64::INFINITY,
        }
    }
}

/// The search's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Lns {
    /// Every column's value in the best solution.
    pub values: Vec<f64>,
    /// Its objective.
    pub objective: f64,
    /// The objective of the start, completed with all order binaries fixed.
    pub initial: f64,
    /// Sub-MILPs solved.
    pub solves: usize,
    /// Sub-MILPs that improved the incumbent.
    pub improvements: usize,
    /// Branch-and-bound nodes of all sub-MILPs.
    pub nodes: u64,
    /// Wall-clock time, s.
    pub seconds: f64,
}

/// The neighbourhoods: for each, the indices into `c.disjunctions` left free.
pub fn neighbourhoods(cell: &Cell, c: &Compiled) -> Vec<Vec<usize>> {
    let robot_of = |d: usize| {
        let o = c.disjunctions[d].first;
        cell.operations.get(o.0).map(|op| op.robot)
    };
    let robots_of = |d: usize| {
        let ds = &c.disjunctions[d];
        [ds.first, ds.second].map(|o| cell.operations.get(o.0).map(|op| op.robot))
    };
    let nd = c.disjunctions.len();
    let mut out: Vec<Vec<usize>> = Vec::new();
    for (a, b) in c.sharing_pairs(cell) {
        let free: Vec<usize> = (0..nd)
            .filter(|&d| {
                robots_of(d)
                    .into_iter()
                    .flatten()
                    .any(|r| r.0 == a || r.0 == b)
            })
            .collect();
        out.push(free);
    }

    for z in 0..cell.zones.len() {
        let mut robots: Vec<RobotId> = Vec::new();
        let mut free: Vec<usize> = Vec::new();
        for d in 0..nd {
            if c.disjunctions[d].kind == DisjunctionKind::Zone(crate::model::ZoneId(z)) {
                free.push(d);
                for r in robots_of(d).into_iter().flatten() {
                    if !robots.contains(&r) {
                        robots.push(r);
                    }
                }
            }
        }
        if free.is_empty() {
            continue;
        }
        for d in 0..nd {
            if matches!(c.disjunctions[d].kind, DisjunctionKind::Tasks(..))
                && robot_of(d).is_some_and(|r| robots.contains(&r))
            {
                free.push(d);
            }
        }
        free.sort_unstable();
        out.push(free);
    }
    // A neighbourhood inside another one (a zone of two robots inside that pair's) is
    // redundant.
    let subset = |a: &[usize], b: &[usize]| a.iter().all(|x| b.binary_search(x).is_ok());
    let keep: Vec<bool> = (0..out.len())
        .map(|i| {
            !(0..out.len()).any(|j| {
                j != i && subset(&out[i], &out[j]) && (out[i].len() < out[j].len() || j < i)
            })
        })
        .collect();
    out.into_iter()
        .zip(keep)
        .filter_map(|(h, k)| k.then_some(h))
        .collect()
}

/// `problem` with every order binary fixed at `value` except the `free` ones.
fn fixed(c: &Compiled, value: &[f64], free: &[usize]) -> Problem {
    let mut p = c.problem.clone();
    for (k, d) in c.disjunctions.iter().enumerate() {
        if free.binary_search(&k).is_ok() {
            continue;
        }
        if let (Some(col), Some(&v)) = (p.columns.get_mut(d.col.0), value.get(d.col.0)) {
            let v = if v > 0.5 { 1.0 } else { 0.0 };
            col.lower = v;
            col.upper = v;
        }
    }
    p
}

/// Improves the start by large-neighbourhood search (see the module docs); `None` when the
/// start does not set every order binary or its completion is not feasible. The search stops
/// once the incumbent is within `opts.gap` (relative, as HiGHS measures its gap) of
/// `lower_bound`, a proven lower bound on the objective, when one is given.
pub fn improve(
    cell: &Cell,
    c: &Compiled,
    start: &[(ColId, f64)],
    opts: &SolveOptions,
    limits: &LnsLimits,
    lower_bound: Option<f64>,
) -> Result<Option<Lns>, SolveError> {
    let t = Instant::now();
    let ncol = c.problem.columns.len();
    let mut value = vec![f64::NAN; ncol];
    for &(col, v) in start {
        if let Some(x) = value.get_mut(col.0) {
            *x = v;
        }
    }
    if c.disjunctions
        .iter()
        .any(|d| value.get(d.col.0).is_none_or(|v| !v.is_finite()))
    {
        return Ok(None);
    }
    let left = |t: &Instant| limits.seconds - t.elapsed().as_secs_f64();
    let sub_opts = |t: &Instant| SolveOptions {
        time_limit: Some(left(t).max(0.0)),
        gap: 1e-4,
        ..opts.clone()
    };
    let first = fixed(c, &value, &[]).solve_limited(&sub_opts(&t), start, Some(limits.nodes))?;
    if !first.status.has_solution() {
        return Ok(None);
    }
    let mut best = Lns {
        initial: first.objective,
        objective: first.objective,
        values: first.values,
        solves: 1,
        improvements: 0,
        nodes: first.nodes,
        seconds: 0.0,
    };
    let hoods = neighbourhoods(cell, c);
    let bits = |v: &[f64]| -> Vec<bool> {
        c.disjunctions
            .iter()
            .map(|d| v.get(d.col.0).is_some_and(|&x| x > 0.5))
            .collect()
    };
    // Per neighbourhood, the order binaries it was last solved to optimality with: its sub-MILP
    // depends only on the fixed ones, so it is skipped while they are unchanged.
    let mut done: Vec<Option<Vec<bool>>> = vec![None; hoods.len()];
    let lower_bound = lower_bound.unwrap_or(f64::NEG_INFINITY);
    'passes: for _ in 0..limits.passes {
        let mut improved = false;
        for (h, free) in hoods.iter().enumerate() {
            let close = best.objective - lower_bound <= opts.gap * best.objective.abs().max(1e-9);
            if left(&t) <= 0.0 || best.nodes >= limits.total_nodes || close {
                break 'passes;
            }
            let now = bits(&best.values);
            if let Some(prev) = &done[h]
                && (0..now.len()).all(|k| free.binary_search(&k).is_ok() || prev[k] == now[k])
            {
                continue;
            }
            let full: Vec<(ColId, f64)> = best
                .values
                .iter()
                .enumerate()
                .map(|(k, &v)| (ColId(k), v))
                .collect();
            let sol = fixed(c, &best.values, free).solve_limited(
                &sub_opts(&t),
                &full,
                Some(limits.nodes),
            )?;
            best.solves += 1;
            best.nodes += sol.nodes;
            opts.say(|| {
                format!(
                    "lns: neighbourhood {h} ({} free): {:?} {} J, {} nodes, {:.2} s",
                    free.len(),
                    sol.status,
                    sol.objective,
                    sol.nodes,
                    sol.seconds
                )
            });
            if sol.status == SolveStatus::Optimal {
                done[h] = Some(now);
            }
            if sol.status.has_solution()
                && sol.objective < best.objective - 1e-6 * (1.0 + best.objective.abs())
            {
                best.objective = sol.objective;
                best.values = sol.values;
                best.improvements += 1;
                improved = true;
            }
        }
        if !improved {
            break;
        }
    }
    best.seconds = t.elapsed().as_secs_f64();
    Ok(Some(best))
}
