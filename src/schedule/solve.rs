//! Solving: the minimum cycle time first (every duration at T0), then the least-energy schedule
//! at the cycle bound, then the checker.
//!
//! In: a cell, its [`Inputs`], a cycle bound (or the cell's setting) and solver limits. Out: a
//! [`Schedule`] with the solver's status, objective, best bound and gap, each operation's start,
//! duration and energies (PWL and true), and the [`CheckReport`]; or a [`ScheduleError`] that
//! explains why no schedule exists. A time limit is not an error: the best schedule found is
//! returned with its gap.

use crate::milp::{ColId, MilpSolution, SolveOptions, SolveStatus};
use crate::model::{Cell, CycleBound, OpId, RobotId, ZoneId};

use super::check::{CheckReport, check};
use super::compile::{Compiled, Goal, compile, compile_with_horizon};
use super::graph::Graph;
use super::input::Inputs;
use super::{Binding, ScheduleError};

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
    sol: MilpSolution,
    opts: &SolveOptions,
) -> Result<MilpSolution, ScheduleError> {
    match sol.status {
        SolveStatus::Optimal | SolveStatus::TimeLimit => Ok(sol),
        SolveStatus::TimeLimitNoSolution => Err(ScheduleError::NoSolutionInTime {
            seconds: opts.time_limit.unwrap_or(f64::INFINITY),
        }),
        s => Err(ScheduleError::Unschedulable { status: s.as_str() }),
    }
}

/// The cell's minimum cycle time, every duration at its shortest.
pub fn min_cycle(
    cell: &Cell,
    inputs: &Inputs,
    opts: &SolveOptions,
) -> Result<MinCycle, ScheduleError> {
    let (c, start) = min_cycle_model(cell, inputs)?;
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
    opts: &SolveOptions,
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
    opts: &SolveOptions,
) -> Result<Schedule, ScheduleError> {
    // A relative bound of 100 % lands exactly on the minimum; allow its rounding.
    let bound = if (bound - mc.seconds).abs() <= 1e-9 * (1.0 + mc.seconds) {
        mc.seconds.max(bound)
    } else {
        bound
    };
    if bound < mc.seconds {
        // Below the best schedule found; it is infeasible only if also below the proven bound.
        if bound < mc.bound - 1e-9 || mc.status == SolveStatus::Optimal {
            return Err(ScheduleError::BelowMinimum {
                bound,
                minimum: mc.seconds,
                binding: diagnose(cell, inputs, bound, opts),
            });
        }
    }
    let mut c = compile(cell, inputs, Goal::Energy { bound }).map_err(|e| match e {
        ScheduleError::ChainTooLong { .. } | ScheduleError::PairUnorderable { .. } => {
            ScheduleError::BelowMinimum {
                bound,
                minimum: mc.seconds,
                binding: diagnose(cell, inputs, bound, opts),
            }
        }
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
    if c.disjunctions.len() >= LNS_MIN_DISJUNCTIONS && std::env::var_os("CELLC_NO_PAIRS").is_none()
    {
        // A guard per sub-cell: 5 % of the time limit (a sub-cell's bound at its limit is
        // still valid; only a binding guard makes the result depend on timing).
        let sub = SolveOptions {
            gap: 1e-4,
            time_limit: opts.time_limit.map(|s| 0.05 * s),
            ..*opts
        };
        let k = super::bound::add_pair_bounds(cell, inputs, &mut c, bound, &sub, PAIR_NODES);
        if std::env::var_os("CELLC_HIGHS_LOG").is_some() {
            eprintln!("pair bounds: {k} rows, {:.2} s", t.elapsed().as_secs_f64());
        }
    }
    let lns = lns_start(cell, &c, &warm, opts);
    // The final solve gets what the pair bounds and the LNS left of the time limit.
    let rest = SolveOptions {
        time_limit: opts
            .time_limit
            .map(|s| (s - t.elapsed().as_secs_f64()).max(0.0)),
        ..*opts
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
        None => c.problem.solve_from(&rest, &warm),
    };
    let sol = match sol.status {
        SolveStatus::Infeasible => {
            return Err(ScheduleError::BelowMinimum {
                bound,
                minimum: mc.seconds,
                binding: diagnose(cell, inputs, bound, opts),
            });
        }
        _ => solution_or_error(sol, opts)?,
    };
    let n = cell.operations.len();
    let start: Vec<f64> = c.start.iter().map(|col| sol.values[col.0]).collect();
    let dur: Vec<f64> = c.dur.iter().map(|col| sol.values[col.0]).collect();
    let cycle = sol.values[c.cycle.0];
    let report = check(
        cell,
        inputs,
        bound,
        &start,
        &dur,
        cycle,
        1e-6 * (1.0 + bound),
    );
    let ops = (0..n)
        .map(|i| {
            let pwl = c.pwl[i].as_ref();
            let energy_milp = match (c.energy[i], pwl) {
                (Some(e), _) => sol.values[e.0],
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
        .collect();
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

/// Branch-and-bound nodes per two-robot sub-cell of the pair bounds ([`super::bound`]).
pub const PAIR_NODES: u64 = 500;

/// Energy MILPs with at least this many order binaries start from a large-neighbourhood search
/// ([`super::lns`]); smaller ones (the case study: 18) solve faster without.
pub const LNS_MIN_DISJUNCTIONS: usize = 60;

/// The LNS before the energy solve, for large MILPs. `CELLC_LNS="passes,nodes,total_nodes"`
/// overrides the limits for tuning (`CELLC_LNS=0`: off).
fn lns_start(
    cell: &Cell,
    c: &Compiled,
    warm: &[(ColId, f64)],
    opts: &SolveOptions,
) -> Option<super::lns::Lns> {
    let mut limits = super::lns::LnsLimits::default();
    if let Some(tl) = opts.time_limit {
        limits.seconds = limits.seconds.min(0.6 * tl);
    }
    if let Ok(v) = std::env::var("CELLC_LNS") {
        let mut it = v.split(',').map(|x| x.trim().parse::<u64>().ok());
        if let Some(Some(p)) = it.next() {
            limits.passes = usize::try_from(p).unwrap_or(0);
        }
        if let Some(Some(k)) = it.next() {
            limits.nodes = k;
        }
        if let Some(Some(k)) = it.next() {
            limits.total_nodes = k;
        }
    }
    if c.disjunctions.len() < LNS_MIN_DISJUNCTIONS || warm.is_empty() || limits.passes == 0 {
        return None;
    }
    // The LP relaxation's bound: the search stops once within the gap of it.
    let mut relaxed = c.problem.clone();
    for col in &mut relaxed.columns {
        col.kind = crate::milp::VarKind::Continuous;
    }
    let lp = relaxed.solve(opts);
    if lp.status == SolveStatus::Optimal {
        limits.lower_bound = lp.objective;
        limits.gap = opts.gap;
    }
    let l = super::lns::improve(cell, c, warm, opts, &limits)?;
    if std::env::var_os("CELLC_HIGHS_LOG").is_some() {
        eprintln!(
            "lns: {} -> {} J, {} sub-MILPs, {} improving, {} nodes, {:.2} s",
            l.initial, l.objective, l.solves, l.improvements, l.nodes, l.seconds
        );
    }
    Some(l)
}

/// What keeps the cycle time above `bound`: the longest precedence chain, a robot's load, a
/// single zone, or a combination of zones.
pub fn diagnose(cell: &Cell, inputs: &Inputs, bound: f64, opts: &SolveOptions) -> Option<Binding> {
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
