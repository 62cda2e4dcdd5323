//! Solving: the minimum cycle time first (every duration at T0), then the least-energy schedule
//! at the cycle bound, then the checker.
//!
//! In: a cell, its [`Inputs`], a cycle bound (or the cell's setting) and solver limits. Out: a
//! [`Schedule`] with the solver's status, objective, best bound and gap, each operation's start,
//! duration and energies (PWL and true), and the [`CheckReport`]; or a [`ScheduleError`] that
//! explains why no schedule exists. A time limit is not an error: the best schedule found is
//! returned with its gap.

use crate::milp::{ColId, MilpSolution, SolveError, SolveOptions, SolveStatus};
use crate::model::{Cell, CycleBound, OpId, RobotId, ZoneId};

use super::check::{CheckReport, check};
use super::compile::{Compiled, Goal, compile, compile_with_horizon};
use super::graph::Graph;
use super::input::Inputs;
use super::lns::LnsLimits;
use super::{Binding, ScheduleError};

/// How the scheduler solves: the MILP solver's options, and the work around the energy solve
/// of a large MILP (at least [`LNS_MIN_DISJUNCTIONS`] order binaries). The library reads no
/// environment; the command line builds these (see `docs/scheduling.md`).
#[derive(Debug, Clone, PartialEq)]
pub struct ScheduleOptions {
    /// HiGHS's options for every MILP solved (the sub-solves derive theirs from them).
    pub solver: SolveOptions,
    /// Add the pair and zone bounds of [`super::bound`] before the energy solve.
    pub pair_bounds: bool,
    /// Limits of the large-neighbourhood search ([`super::lns`]) that finds the energy solve's
    /// first incumbent; `passes: 0` turns it off. Its wall-clock budget is at most 60 % of the
    /// time limit.
    pub lns: LnsLimits,
}

impl Default for ScheduleOptions {
    fn default() -> Self {
        ScheduleOptions::from(SolveOptions::default())
    }
}

impl From<SolveOptions> for ScheduleOptions {
    /// The solver's options with the default pair bounds and search.
    fn from(solver: SolveOptions) -> Self {
        ScheduleOptions {
            solver,
            pair_bounds: true,
            lns: LnsLimits::default(),
        }
    }
}

impl ScheduleOptions {
    /// The options a cell's `solver { … }` settings give (time limit, gap, threads, seed),
    /// with the default pair bounds and search: what `cellc solve` uses without flags.
    pub fn from_cell(cell: &Cell) -> Self {
        let s = cell.settings.solver;
        ScheduleOptions::from(SolveOptions {
            time_limit: s.time_limit,
            gap: s.gap,
            threads: s.threads,
            seed: s.seed,
            ..SolveOptions::default()
        })
    }
}

/// The result of the minimum-cycle-time solve.
#[derive(Debug, Clone, PartialEq)]
pub struct MinCycle {
    /// The least cycle time found, s.
    pub seconds: f64,
    /// The best proven lower bound, s (equal to `seconds` when optimal).
    pub bound: f64,
    /// The solver's status.
    pub status: SolveStatus,
    /// Start of each operation in the schedule found (durations at their shortest).
    pub starts: Vec<f64>,
}

/// One operation in the schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct OpResult {
    /// The operation.
    pub op: OpId,
    /// Start, s.
    pub start: f64,
    /// Duration, s.
    pub duration: f64,
    /// Shortest allowed duration (T0), s.
    pub t0: f64,
    /// Energy as the MILP counts it (PWL), J.
    pub energy_milp: f64,
    /// Energy from the true function, J.
    pub energy: f64,
    /// Worst PWL error of its energy function, J.
    pub pwl_error: f64,
    /// Worst relative PWL error.
    pub pwl_rel_error: f64,
}

/// A solved schedule.
#[derive(Debug, Clone)]
pub struct Schedule {
    /// How the energy solve ended.
    pub status: SolveStatus,
    /// The cycle bound used, s.
    pub bound: f64,
    /// The minimum cycle time, s.
    pub min_cycle: MinCycle,
    /// The schedule's cycle time (the `cycle` column), s.
    pub cycle: f64,
    /// MILP objective, J.
    pub objective: f64,
    /// Best proven lower bound on the objective, J.
    pub best_bound: f64,
    /// Relative gap.
    pub gap: f64,
    /// Per operation, in cell order.
    pub ops: Vec<OpResult>,
    /// The checker's report (true energy, violations).
    pub check: CheckReport,
    /// The compiled problem (for the LP file and statistics).
    pub compiled: Compiled,
    /// Solver wall time of the energy solve, s.
    pub seconds: f64,
}

impl Schedule {
    /// Worst PWL error over all operations: (J, relative).
    pub fn worst_pwl_error(&self) -> (f64, f64) {
        self.ops.iter().fold((0.0, 0.0), |acc, o| {
            (acc.0.max(o.pwl_error), acc.1.max(o.pwl_rel_error))
        })
    }
}

fn solution_or_error(
    sol: Result<MilpSolution, SolveError>,
    opts: &SolveOptions,
) -> Result<MilpSolution, ScheduleError> {
    let sol = sol?;
    match sol.status {
        SolveStatus::Optimal | SolveStatus::Stopped(_) => Ok(sol),
        SolveStatus::StoppedNoSolution(limit) => Err(ScheduleError::NoSolution {
            limit,
            time_limit: opts.time_limit,
        }),
        s => Err(ScheduleError::Unschedulable { status: s.as_str() }),
    }
}

/// The cell's minimum cycle time, every duration at its shortest.
pub fn min_cycle(
    cell: &Cell,
    inputs: &Inputs,
    opts: &ScheduleOptions,
) -> Result<MinCycle, ScheduleError> {
    let (c, start) = min_cycle_model(cell, inputs)?;
    let opts = &opts.solver;
    let sol = solution_or_error(c.problem.solve_from(opts, &start), opts)?;
    let seconds = sol.values.get(c.cycle.0).copied().unwrap_or(sol.objective);
    Ok(MinCycle {
        seconds,
        bound: if sol.status == SolveStatus::Optimal {
            seconds
        } else {
            sol.bound
        },
        status: sol.status,
        starts: c.start.iter().map(|col| sol.values[col.0]).collect(),
    })
}

/// The minimum-cycle-time model as solved: a greedy schedule bounds the minimum, so its makespan
/// is the horizon (tight big-Ms) and the schedule the first incumbent (returned as a partial
/// start).
pub fn min_cycle_model(
    cell: &Cell,
    inputs: &Inputs,
) -> Result<(Compiled, Vec<(ColId, f64)>), ScheduleError> {
    let dmin: Vec<f64> = inputs.ops.iter().map(|o| o.min).collect();
    let graph = Graph::new(cell).map_err(|ops| ScheduleError::PrecedenceCycle { ops })?;
    let heur = super::heuristic::list_schedule(cell, &graph, &dmin);
    let horizon = heur.as_ref().map(|h| h.1 * (1.0 + 1e-9) + 1e-9);
    let c = compile_with_horizon(cell, inputs, Goal::MinCycle, horizon)?;
    let start = heur
        .map(|(s, m)| start_vector(&c, &s, &dmin, m))
        .unwrap_or_default();
    Ok((c, start))
}

/// A partial MILP start from a schedule: starts, durations, cycle and every order binary.
pub fn start_vector(c: &Compiled, start: &[f64], dur: &[f64], cycle: f64) -> Vec<(ColId, f64)> {
    let mut v = Vec::new();
    for (i, (&s, &d)) in start.iter().zip(dur).enumerate() {
        if let (Some(&cs), Some(&cd)) = (c.start.get(i), c.dur.get(i)) {
            v.push((cs, s));
            v.push((cd, d));
        }
    }
    v.push((c.cycle, cycle));
    for d in &c.disjunctions {
        let (a, b) = (d.first.0, d.second.0);
        if let (Some(&ea), Some(&da), Some(&sb)) = (start.get(a), dur.get(a), start.get(b)) {
            let first = sb >= ea + da - 1e-9 * (1.0 + cycle);
            v.push((d.col, if first { 1.0 } else { 0.0 }));
        }
    }
    v
}

/// Minimum cycle time, then the least-energy schedule under `bound` (the cell's setting when
/// `None`), then the checker.
pub fn solve(
    cell: &Cell,
    inputs: &Inputs,
    bound: Option<CycleBound>,
    opts: &ScheduleOptions,
) -> Result<Schedule, ScheduleError> {
    let mc = min_cycle(cell, inputs, opts)?;
    let bound = bound.or(cell.settings.cycle);
    let seconds = super::compile::bound_seconds(bound, mc.seconds);
    solve_at(cell, inputs, seconds, &mc, opts)
}

/// The least-energy schedule at `bound` seconds, given the minimum cycle time `mc`.
pub fn solve_at(
    cell: &Cell,
    inputs: &Inputs,
    bound: f64,
    mc: &MinCycle,
    opts: &ScheduleOptions,
) -> Result<Schedule, ScheduleError> {
    if bound.is_nan() || bound > crate::model::MAX_CYCLE {
        return Err(ScheduleError::BoundTooLong { bound });
    }
    let below = || ScheduleError::BelowMinimum {
        bound,
        minimum: mc.seconds,
        binding: diagnose(cell, inputs, bound, opts),
    };
    // A relative bound of 100 % lands exactly on the minimum; allow its rounding.
    let bound = if (bound - mc.seconds).abs() <= 1e-9 * (1.0 + mc.seconds) {
        mc.seconds.max(bound)
    } else {
        bound
    };
    // Below the best schedule found, it is infeasible only if also below the proven bound.
    if bound < mc.seconds && (bound < mc.bound - 1e-9 || mc.status == SolveStatus::Optimal) {
        return Err(below());
    }
    let mut c = compile(cell, inputs, Goal::Energy { bound }).map_err(|e| match e {
        ScheduleError::ChainTooLong { .. } | ScheduleError::PairUnorderable { .. } => below(),
        e => e,
    })?;
    // The minimum-cycle schedule (durations at T0) is feasible at any bound above it.
    let dmin: Vec<f64> = inputs.ops.iter().map(|o| o.min).collect();
    let warm = if mc.starts.len() == dmin.len() && mc.seconds <= bound {
        start_vector(&c, &mc.starts, &dmin, mc.seconds)
    } else {
        Vec::new()
    };
    let t = std::time::Instant::now();
    let sol = energy_solve(cell, inputs, &mut c, bound, &warm, opts)?;
    let sol = match sol.status {
        SolveStatus::Infeasible => return Err(below()),
        _ => solution_or_error(Ok(sol), &opts.solver)?,
    };
    let start: Vec<f64> = c.start.iter().map(|col| sol.values[col.0]).collect();
    let dur: Vec<f64> = c.dur.iter().map(|col| sol.values[col.0]).collect();
    let cycle = sol.values[c.cycle.0];
    let tol = 1e-6 * (1.0 + bound);
    let report = check(cell, inputs, bound, &start, &dur, cycle, tol);
    let ops = op_results(inputs, &c, &sol.values, &start, &dur, &report);
    Ok(Schedule {
        status: sol.status,
        bound,
        min_cycle: mc.clone(),
        cycle,
        objective: sol.objective,
        best_bound: sol.bound,
        gap: sol.gap,
        ops,
        check: report,
        compiled: c,
        seconds: t.elapsed().as_secs_f64(),
    })
}

/// The energy solve of `c` at `bound` from the start `warm`: for a large MILP, pair bounds
/// first and a first incumbent from the LNS; the final solve gets what they left of the time
/// limit.
fn energy_solve(
    cell: &Cell,
    inputs: &Inputs,
    c: &mut Compiled,
    bound: f64,
    warm: &[(ColId, f64)],
    opts: &ScheduleOptions,
) -> Result<MilpSolution, ScheduleError> {
    let t = std::time::Instant::now();
    let large = c.disjunctions.len() >= LNS_MIN_DISJUNCTIONS;
    if large && opts.pair_bounds {
        // A guard per sub-cell: 5 % of the time limit (a sub-cell's bound at its limit is
        // still valid; only a binding guard makes the result depend on timing).
        let sub = SolveOptions {
            gap: 1e-4,
            time_limit: opts.solver.time_limit.map(|s| 0.05 * s),
            ..opts.solver.clone()
        };
        let k = super::bound::add_pair_bounds(cell, inputs, c, bound, &sub, PAIR_NODES)?;
        opts.solver
            .say(|| format!("pair bounds: {k} rows, {:.2} s", t.elapsed().as_secs_f64()));
    }
    let lns = if large {
        lns_start(cell, c, warm, opts)?
    } else {
        None
    };
    let rest = SolveOptions {
        time_limit: opts
            .solver
            .time_limit
            .map(|s| (s - t.elapsed().as_secs_f64()).max(0.0)),
        ..opts.solver.clone()
    };
    let sol = match &lns {
        Some(l) => {
            let full: Vec<(ColId, f64)> = l
                .values
                .iter()
                .enumerate()
                .map(|(k, &v)| (ColId(k), v))
                .collect();
            c.problem.solve_from(&rest, &full)
        }
        None => c.problem.solve_from(&rest, warm),
    };
    Ok(sol?)
}

/// Each operation's result from the solution `values` of `c` and the checker's `report`.
fn op_results(
    inputs: &Inputs,
    c: &Compiled,
    values: &[f64],
    start: &[f64],
    dur: &[f64],
    report: &CheckReport,
) -> Vec<OpResult> {
    (0..inputs.ops.len())
        .map(|i| {
            let pwl = c.pwl[i].as_ref();
            let energy_milp = match (c.energy[i], pwl) {
                (Some(e), _) => values[e.0],
                (None, Some(p)) => p.eval(dur[i]),
                (None, None) => inputs.ops[i].energy.eval(dur[i]),
            };
            OpResult {
                op: OpId(i),
                start: start[i],
                duration: dur[i],
                t0: inputs.ops[i].min,
                energy_milp,
                energy: report.energy.per_op.get(i).copied().unwrap_or(f64::NAN),
                pwl_error: pwl.map_or(0.0, |p| p.max_error),
                pwl_rel_error: pwl.map_or(0.0, |p| p.max_rel_error),
            }
        })
        .collect()
}

/// Branch-and-bound nodes per two-robot sub-cell of the pair bounds ([`super::bound`]).
pub const PAIR_NODES: u64 = 500;

/// Energy MILPs with at least this many order binaries start from a large-neighbourhood search
/// ([`super::lns`]) and get pair bounds; smaller ones (the case study: 18) solve faster without.
pub const LNS_MIN_DISJUNCTIONS: usize = 60;

/// The LNS before the energy solve of a large MILP, within the limits of `opts.lns`.
fn lns_start(
    cell: &Cell,
    c: &Compiled,
    warm: &[(ColId, f64)],
    opts: &ScheduleOptions,
) -> Result<Option<super::lns::Lns>, SolveError> {
    let mut limits = opts.lns;
    if let Some(tl) = opts.solver.time_limit {
        limits.seconds = limits.seconds.min(0.6 * tl);
    }
    if warm.is_empty() || limits.passes == 0 {
        return Ok(None);
    }
    // The LP relaxation's bound: the search stops once within the gap of it.
    let mut relaxed = c.problem.clone();
    for col in &mut relaxed.columns {
        col.kind = crate::milp::VarKind::Continuous;
    }
    let lp = relaxed.solve(&opts.solver)?;
    let lower_bound = (lp.status == SolveStatus::Optimal).then_some(lp.objective);
    let Some(l) = super::lns::improve(cell, c, warm, &opts.solver, &limits, lower_bound)? else {
        return Ok(None);
    };
    opts.solver.say(|| {
        format!(
            "lns: {} -> {} J, {} sub-MILPs, {} improving, {} nodes, {:.2} s",
            l.initial, l.objective, l.solves, l.improvements, l.nodes, l.seconds
        )
    });
    Ok(Some(l))
}

/// What keeps the cycle time above `bound`: the longest precedence chain, a robot's load, a
/// single zone, or a combination of zones.
pub fn diagnose(
    cell: &Cell,
    inputs: &Inputs,
    bound: f64,
    opts: &ScheduleOptions,
) -> Option<Binding> {
    let dmin: Vec<f64> = inputs.ops.iter().map(|o| o.min).collect();
    let graph = Graph::new(cell).ok()?;
    let w = graph.windows(&dmin, bound);
    // The longest chain: the operation with the least slack.
    let worst = (0..cell.operations.len())
        .map(|i| (w.lf[i] - w.es[i] - dmin[i], i))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    if let Some((slack, i)) = worst
        && slack < -1e-9
    {
        {
            let (ops, edges) = graph.chain_through(&w, OpId(i));
            let length = ops.iter().map(|o| dmin[o.0]).sum::<f64>()
                + edges.iter().map(|&e| graph.edges[e].lag).sum::<f64>();
            return Some(Binding::Chain {
                ops,
                precedences: edges
                    .iter()
                    .filter_map(|&e| graph.edges[e].precedence)
                    .collect(),
                length,
            });
        }
    }
    for r in 0..cell.robots.len() {
        let load: f64 = cell.ops_of(RobotId(r)).map(|(o, _)| dmin[o.0]).sum();
        if load > bound + 1e-9 {
            return Some(Binding::Robot {
                robot: RobotId(r),
                load,
            });
        }
    }
    let mut used = Vec::new();
    for z in 0..cell.zones.len() {
        let zid = ZoneId(z);
        if !cell.operations.iter().any(|o| o.zones.contains(&zid)) {
            continue;
        }
        used.push(zid);
        let mut only = cell.clone();
        for o in &mut only.operations {
            o.zones.retain(|&x| x == zid);
        }
        if let Ok(mc) = min_cycle(&only, inputs, opts)
            && mc.bound > bound + 1e-9
        {
            return Some(Binding::Zone {
                zone: zid,
                minimum: mc.seconds,
            });
        }
    }
    if used.is_empty() {
        None
    } else {
        Some(Binding::Zones(used))
    }
}
