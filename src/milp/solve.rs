//! The HiGHS back end: a [`Problem`] in, a [`MilpSolution`] out.
//!
//! Options map to HiGHS options `time_limit`, `mip_rel_gap`, `threads` and `random_seed`
//! (`presolve` is off, and `mip_heuristic_run_rins` below 200 free integer columns; `CELLC_HIGHS_OPTS="name=value;…"` sets further options for tuning); the
//! best bound is HiGHS's info value `mip_dual_bound` (read with `double_info_value`, which the
//! `highs` crate exposes), the gap its `mip_gap`. HiGHS with a fixed seed and thread count is
//! deterministic, so the same problem gives the same solution.

use highs::{HighsModelStatus, RowProblem, Sense as HSense};

use super::{Problem, Sense, VarKind};

/// MILPs with fewer free (not fixed) integer columns than this solve without HiGHS's RINS
/// heuristic.
const RINS_MIN_INTEGER: usize = 200;

/// Limits for one solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveOptions {
    /// Wall-clock limit, s.
    pub time_limit: Option<f64>,
    /// Relative MIP gap at which to stop.
    pub gap: f64,
    /// Threads (`None`: HiGHS decides).
    pub threads: Option<usize>,
    /// Random seed.
    pub seed: u32,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            time_limit: None,
            gap: 1e-4,
            threads: Some(1),
            seed: 0,
        }
    }
}

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveStatus {
    /// Proven optimal (within the relative gap).
    Optimal,
    /// Stopped by the time limit with a feasible solution.
    TimeLimit,
    /// Stopped by the time limit without any feasible solution.
    TimeLimitNoSolution,
    /// No solution exists.
    Infeasible,
    /// The objective is unbounded below (or the problem infeasible).
    Unbounded,
    /// HiGHS failed or returned an unexpected status.
    Error,
}

impl SolveStatus {
    /// Lower-case name used in reports and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            SolveStatus::Optimal => "optimal",
            SolveStatus::TimeLimit => "time_limit",
            SolveStatus::TimeLimitNoSolution => "time_limit_no_solution",
            SolveStatus::Infeasible => "infeasible",
            SolveStatus::Unbounded => "unbounded",
            SolveStatus::Error => "error",
        }
    }

    /// True when [`MilpSolution::values`] holds a feasible point.
    pub fn has_solution(self) -> bool {
        matches!(self, SolveStatus::Optimal | SolveStatus::TimeLimit)
    }
}

/// The result of a solve.
#[derive(Debug, Clone, PartialEq)]
pub struct MilpSolution {
    /// How it ended.
    pub status: SolveStatus,
    /// Objective of the best solution found (including the offset); NaN without one.
    pub objective: f64,
    /// Best proven lower bound on the objective (including the offset).
    pub bound: f64,
    /// Relative gap `|objective - bound| / max(|objective|, tiny)` as HiGHS reports it.
    pub gap: f64,
    /// Column values (empty without a solution).
    pub values: Vec<f64>,
    /// Wall-clock time of the solve, s.
    pub seconds: f64,
    /// Branch-and-bound nodes HiGHS processed (0 for an LP or without a solution).
    pub nodes: u64,
}

impl Problem {
    /// Solves the problem with HiGHS.
    pub fn solve(&self, opts: &SolveOptions) -> MilpSolution {
        self.solve_from(opts, &[])
    }

    /// Solves the problem with HiGHS, starting from a (partial) solution: HiGHS fixes the given
    /// integer columns, completes the rest and, if feasible, takes it as its first incumbent.
    pub fn solve_from(&self, opts: &SolveOptions, start: &[(super::ColId, f64)]) -> MilpSolution {
        self.solve_limited(opts, start, None)
    }

    /// [`Problem::solve_from`] stopping after `max_nodes` branch-and-bound nodes (HiGHS's
    /// `mip_max_nodes`; `None`: no limit). A node limit, unlike a time limit, keeps the result
    /// independent of the machine's load. Stopped by it, the status is
    /// [`SolveStatus::TimeLimit`] (a solution) or [`SolveStatus::TimeLimitNoSolution`].
    pub fn solve_limited(
        &self,
        opts: &SolveOptions,
        start: &[(super::ColId, f64)],
        max_nodes: Option<u64>,
    ) -> MilpSolution {
        let t = std::time::Instant::now();
        let mut pb = RowProblem::default();
        let mut cost = vec![0.0; self.columns.len()];
        for &(c, a) in &self.objective {
            if let Some(x) = cost.get_mut(c.0) {
                *x += a;
            }
        }
        let cols: Vec<highs::Col> = self
            .columns
            .iter()
            .zip(&cost)
            .map(|(c, &k)| match c.kind {
                VarKind::Continuous => pb.add_column(k, c.lower..=c.upper),
                VarKind::Integer | VarKind::Binary => pb.add_integer_column(k, c.lower..=c.upper),
            })
            .collect();
        // The crate passes no objective offset to HiGHS; a column fixed at 1 carries it, so that
        // HiGHS's objective, bound and gap all include it.
        if self.offset != 0.0 {
            pb.add_column(self.offset, 1.0..=1.0);
        }
        for row in &self.rows {
            let terms: Vec<(highs::Col, f64)> = row
                .terms
                .iter()
                .filter_map(|&(c, a)| cols.get(c.0).map(|&col| (col, a)))
                .collect();
            match row.sense {
                Sense::Le => pb.add_row(..=row.rhs, terms),
                Sense::Ge => pb.add_row(row.rhs.., terms),
                Sense::Eq => pb.add_row(row.rhs..=row.rhs, terms),
            }
        }
        let fail = |status| MilpSolution {
            status,
            objective: f64::NAN,
            bound: f64::NAN,
            gap: f64::INFINITY,
            values: Vec::new(),
            seconds: t.elapsed().as_secs_f64(),
            nodes: 0,
        };
        let Ok(mut model) = pb.try_optimise(HSense::Minimise) else {
            return fail(SolveStatus::Error);
        };
        model.make_quiet();
        // CELLC_HIGHS_LOG=1 shows HiGHS's own log on stdout (for tuning; off by default).
        let log = std::env::var_os("CELLC_HIGHS_LOG").is_some();
        let _ = model.try_set_option("output_flag", log);
        let _ = model.try_set_option("log_to_console", log);
        if let Some(tl) = opts.time_limit {
            let _ = model.try_set_option("time_limit", tl);
        }
        let _ = model.try_set_option("mip_rel_gap", opts.gap);
        if let Some(nodes) = max_nodes {
            let _ = model.try_set_option("mip_max_nodes", i32::try_from(nodes).unwrap_or(i32::MAX));
        }
        if let Some(th) = opts.threads {
            let _ = model.try_set_option("threads", i32::try_from(th.max(1)).unwrap_or(1));
        }
        let _ = model.try_set_option("random_seed", i32::try_from(opts.seed).unwrap_or(0));
        // HiGHS's presolve off: on the schedule MILPs it costs more than it saves (case study
        // 2.35 s -> 1.01 s CPU). RINS off on small MILPs, where its sub-MIP costs as much as
        // the whole search (case study 1.01 s -> 0.57 s); on large ones (the 10-robot cell,
        // 310 binaries) its incumbents are worth it. Fixed binaries (the sub-MILPs of
        // `schedule::lns`) do not count. Figures in docs/performance.md.
        let _ = model.try_set_option("presolve", "off");
        let free_integer = self
            .columns
            .iter()
            .filter(|c| c.kind != VarKind::Continuous && c.lower < c.upper)
            .count();
        if free_integer < RINS_MIN_INTEGER {
            let _ = model.try_set_option("mip_heuristic_run_rins", false);
        }
        // CELLC_HIGHS_OPTS="name=value;..." sets further HiGHS options (for tuning; none by
        // default). Values parse as bool, integer, float, else string.
        if let Ok(extra) = std::env::var("CELLC_HIGHS_OPTS") {
            for kv in extra.split(';') {
                let Some((k, v)) = kv.split_once('=') else {
                    continue;
                };
                let (k, v) = (k.trim(), v.trim());
                let _ = match v {
                    "true" => model.try_set_option(k, true),
                    "false" => model.try_set_option(k, false),
                    _ => {
                        if let Ok(i) = v.parse::<i32>() {
                            model.try_set_option(k, i)
                        } else if let Ok(x) = v.parse::<f64>() {
                            model.try_set_option(k, x)
                        } else {
                            model.try_set_option(k, v)
                        }
                    }
                };
            }
        }
        if !start.is_empty() {
            let (idx, val): (Vec<highs_sys::HighsInt>, Vec<f64>) = start
                .iter()
                .filter(|(c, v)| c.0 < self.columns.len() && v.is_finite())
                .filter_map(|&(c, v)| highs_sys::HighsInt::try_from(c.0).ok().map(|i| (i, v)))
                .unzip();
            if let Ok(len) = highs_sys::HighsInt::try_from(idx.len()) {
                // SAFETY: the pointer is HiGHS's own; both arrays hold `len` entries.
                unsafe {
                    highs_sys::Highs_setSparseSolution(
                        model.as_mut_ptr(),
                        len,
                        idx.as_ptr(),
                        val.as_ptr(),
                    );
                }
            }
        }
        let Ok(mut solved) = model.try_solve() else {
            return fail(SolveStatus::Error);
        };
        let has_primal = solved
            .int_info_value(c"primal_solution_status")
            .map(|v| v == 2)
            .unwrap_or(false);
        let status = match solved.status() {
            HighsModelStatus::Optimal => SolveStatus::Optimal,
            HighsModelStatus::ReachedTimeLimit
            | HighsModelStatus::ReachedIterationLimit
            | HighsModelStatus::ReachedSolutionLimit
            | HighsModelStatus::ReachedInterrupt
            | HighsModelStatus::ReachedMemoryLimit => {
                if has_primal {
                    SolveStatus::TimeLimit
                } else {
                    SolveStatus::TimeLimitNoSolution
                }
            }
            HighsModelStatus::Infeasible => SolveStatus::Infeasible,
            HighsModelStatus::Unbounded | HighsModelStatus::UnboundedOrInfeasible => {
                SolveStatus::Unbounded
            }
            _ => SolveStatus::Error,
        };
        if !status.has_solution() {
            return fail(status);
        }
        let mut nodes: i64 = 0;
        // SAFETY: the pointer is HiGHS's own; `nodes` is a valid int64 out-parameter.
        unsafe {
            highs_sys::Highs_getInt64InfoValue(
                solved.as_mut_ptr(),
                c"mip_node_count".as_ptr(),
                &mut nodes,
            );
        }
        let mut values = solved.get_solution().columns().to_vec();
        values.truncate(self.columns.len());
        let objective = self.objective_at(&values);
        let integer = self.num_integer() > 0;
        let (bound, gap) = if integer {
            let b = solved
                .double_info_value(c"mip_dual_bound")
                .unwrap_or(f64::NAN);
            let g = solved.double_info_value(c"mip_gap").unwrap_or(f64::NAN);
            (b, g)
        } else {
            (objective, 0.0)
        };
        MilpSolution {
            status,
            objective,
            bound,
            gap: if gap.is_finite() { gap.max(0.0) } else { gap },
            values,
            seconds: t.elapsed().as_secs_f64(),
            nodes: u64::try_from(nodes).unwrap_or(0),
        }
    }
}
