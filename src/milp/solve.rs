//! The HiGHS back end: a [`Problem`] and its [`SolveOptions`] in, a [`MilpSolution`] out.
//!
//! Options map to HiGHS options `time_limit`, `mip_rel_gap`, `random_seed` and
//! `output_flag`/`log_to_console` ([`SolveOptions::log`]); `threads` is always 1 (see
//! [`SolveOptions::threads`]), `presolve` is off, and
//! `mip_heuristic_run_rins` below 200 free integer columns; [`SolveOptions::highs`] sets further
//! options by name, after these. An option HiGHS rejects is a [`SolveError`] that names it. The
//! best bound is HiGHS's info value `mip_dual_bound` (read with `double_info_value`, which the
//! `highs` crate exposes), the gap its `mip_gap`. HiGHS with a fixed seed on one thread is
//! deterministic, so the same problem gives the same solution.

use std::ffi::CString;
use std::fmt::Display;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use highs::{HighsModelStatus, HighsOptionValue, Model, RowProblem, Sense as HSense};

use super::{Problem, Sense, VarKind};

/// MILPs with fewer free (not fixed) integer columns than this solve without HiGHS's RINS
/// heuristic.
const RINS_MIN_INTEGER: usize = 200;

/// The most columns and rows of a MILP whose start is completed by LPs
/// ([`Problem::completed_start`]) after a time limit stopped it without a solution.
const COMPLETE_AFTER_TIME_LIMIT: usize = 20_000;

/// Options for one solve. The library never reads the environment: the command line builds
/// these (see `docs/scheduling.md`).
#[derive(Debug, Clone, PartialEq)]
pub struct SolveOptions {
    /// Wall-clock limit, s.
    pub time_limit: Option<f64>,
    /// Relative MIP gap at which to stop.
    pub gap: f64,
    /// Worker threads for independent solves run side by side (the bounds of a sweep, the
    /// baseline beside the energy solve; `None`: one per core). One HiGHS solve always runs on
    /// one thread: HiGHS's MIP uses more only for symmetry detection and clique-table queries,
    /// and with them its search, and so the schedule it returns within the gap, depends on the
    /// count (`docs/scheduling.md`, Reproducibility); on one thread it does not.
    pub threads: Option<usize>,
    /// Random seed.
    pub seed: u32,
    /// Branch-and-bound nodes per solve (HiGHS's `mip_max_nodes`; `None`: no limit): a work
    /// limit that, unlike `time_limit`, does not depend on the machine's speed or load.
    pub max_nodes: Option<u64>,
    /// Show HiGHS's own log on stdout, and pass the scheduler's one line per sub-solve to
    /// [`SolveOptions::on_log`].
    pub log: bool,
    /// Where the scheduler's log lines go when `log` is set (`None`: nowhere). The library
    /// never prints; the command line passes a writer to stderr.
    pub on_log: Option<LogSink>,
    /// Further HiGHS options, set after cellc's own (so they may override them).
    pub highs: Vec<HighsOption>,
    /// Stops the solve when requested (the command line requests it on Ctrl-C); `None`: no
    /// interruption.
    pub interrupt: Option<Interrupt>,
}

/// A request to stop HiGHS, shared between the solver and whoever may ask (a signal
/// handler). HiGHS polls it through its interrupt callbacks (simplex, IPM and MIP); stopped,
/// a solve keeps its incumbent with status `Stopped(Limit::Interrupt)`. Once requested, every
/// later solve with it stops at once. Equal when it is the same flag.
#[derive(Debug, Clone, Default)]
pub struct Interrupt(Arc<AtomicBool>);

impl PartialEq for Interrupt {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Interrupt {
    /// The flag itself (for `signal_hook::flag::register`, say).
    pub fn flag(&self) -> &Arc<AtomicBool> {
        &self.0
    }

    /// Asks every solve using this to stop.
    pub fn request(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    /// True once [`Interrupt::request`] was called.
    pub fn is_requested(&self) -> bool {
        self.0.load(Ordering::SeqCst)
    }
}

/// What HiGHS's interrupt callback watches during one solve: the interrupt's flag, if any, and
/// the deadline of the time limit (HiGHS's own `time_limit` is checked too seldom in a large
/// MIP's root: a 30-s limit was seen to end after 47 s).
struct Watch {
    flag: Option<Arc<AtomicBool>>,
    deadline: Option<std::time::Instant>,
}

impl Watch {
    fn stop(&self) -> bool {
        self.flag.as_ref().is_some_and(|f| f.load(Ordering::SeqCst))
            || self
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d)
    }
}

/// HiGHS's callback: interrupt when the [`Watch`] behind `user` says stop.
unsafe extern "C" fn on_interrupt_poll(
    _kind: std::os::raw::c_int,
    _message: *const std::os::raw::c_char,
    _out: *const highs_sys::HighsCallbackDataOut,
    data_in: *mut highs_sys::HighsCallbackDataIn,
    user: *mut std::os::raw::c_void,
) {
    if user.is_null() || data_in.is_null() {
        return;
    }
    // SAFETY: `user` is a `Watch` boxed by `watch` and kept alive by the caller for the whole
    // solve; `data_in` is HiGHS's own, non-null.
    unsafe {
        if (*user.cast::<Watch>()).stop() {
            (*data_in).user_interrupt = 1;
        }
    }
}

/// Makes HiGHS poll `watch` during `model`'s solve; the caller keeps the box alive until the
/// solve returns.
fn watch(model: &mut Model, watch: &Watch) {
    let user = std::ptr::from_ref(watch)
        .cast_mut()
        .cast::<std::os::raw::c_void>();
    // SAFETY: the pointer is HiGHS's own; `watch` outlives the solve (see above), and the
    // callback only reads it.
    unsafe {
        let highs = model.as_mut_ptr();
        highs_sys::Highs_setCallback(highs, Some(on_interrupt_poll), user);
        for kind in [
            highs_sys::kHighsCallbackSimplexInterrupt,
            highs_sys::kHighsCallbackIpmInterrupt,
            highs_sys::kHighsCallbackMipInterrupt,
        ] {
            highs_sys::Highs_startCallback(highs, kind);
        }
    }
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            time_limit: None,
            gap: 1e-4,
            threads: Some(1),
            seed: 0,
            max_nodes: None,
            log: false,
            highs: Vec::new(),
            interrupt: None,
            on_log: None,
        }
    }
}

/// A receiver of log lines, shared by the solves of one run. Equal when it is the same one.
#[derive(Clone)]
pub struct LogSink(pub Arc<dyn Fn(&str) + Send + Sync>);

impl std::fmt::Debug for LogSink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("LogSink")
    }
}

impl PartialEq for LogSink {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl SolveOptions {
    /// Passes `line` (made only when logging) to [`SolveOptions::on_log`] if `log` is set.
    pub fn say(&self, line: impl FnOnce() -> String) {
        if let (true, Some(sink)) = (self.log, &self.on_log) {
            (sink.0)(&line());
        }
    }
}

/// One HiGHS option by name, its value as text: HiGHS parses it by the option's type (bool,
/// integer, float or string), as it reads an options file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HighsOption {
    /// HiGHS's name of the option (`mip_heuristic_effort`).
    pub name: String,
    /// Its value (`0.3`, `true`, `off`).
    pub value: String,
}

/// Why HiGHS was not run.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SolveError {
    /// HiGHS rejected an option: an unknown name, or a value of the wrong type or range.
    #[error("HiGHS rejected option `{name}` = `{value}`")]
    Option {
        /// The option's name.
        name: String,
        /// The value it was given.
        value: String,
    },
}

/// What stopped HiGHS before it proved a solution optimal, as far as its model status tells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limit {
    /// The wall-clock limit (`time_limit`).
    Time,
    /// HiGHS's solution limit: the node limit (`mip_max_nodes`), or the leaf or
    /// improving-solution limits that share its status.
    Nodes,
    /// The simplex or interior-point iteration limit.
    Iterations,
    /// HiGHS ran out of memory.
    Memory,
    /// Interrupted through HiGHS's callback.
    Interrupt,
    /// An objective bound or target given as a HiGHS option was reached.
    Objective,
}

impl Limit {
    /// Every limit.
    pub const ALL: [Limit; 6] = [
        Limit::Time,
        Limit::Nodes,
        Limit::Iterations,
        Limit::Memory,
        Limit::Interrupt,
        Limit::Objective,
    ];

    /// Lower-case name used in reports and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Limit::Time => "time_limit",
            Limit::Nodes => "node_limit",
            Limit::Iterations => "iteration_limit",
            Limit::Memory => "memory_limit",
            Limit::Interrupt => "interrupted",
            Limit::Objective => "objective_limit",
        }
    }
}

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveStatus {
    /// Proven optimal (within the relative gap).
    Optimal,
    /// Stopped by a limit with a feasible solution.
    Stopped(Limit),
    /// Stopped by a limit without any feasible solution.
    StoppedNoSolution(Limit),
    /// No solution exists.
    Infeasible,
    /// The objective is unbounded below (or the problem infeasible).
    Unbounded,
    /// HiGHS failed or returned an unexpected status.
    Error,
}

impl SolveStatus {
    /// Lower-case name used in reports and JSON: `optimal`, the limit's name (`time_limit`,
    /// `node_limit`, ...), the limit's name with `_no_solution`, `infeasible`, `unbounded`,
    /// `error`.
    pub fn as_str(self) -> &'static str {
        match self {
            SolveStatus::Optimal => "optimal",
            SolveStatus::Stopped(l) => l.as_str(),
            SolveStatus::StoppedNoSolution(l) => match l {
                Limit::Time => "time_limit_no_solution",
                Limit::Nodes => "node_limit_no_solution",
                Limit::Iterations => "iteration_limit_no_solution",
                Limit::Memory => "memory_limit_no_solution",
                Limit::Interrupt => "interrupted_no_solution",
                Limit::Objective => "objective_limit_no_solution",
            },
            SolveStatus::Infeasible => "infeasible",
            SolveStatus::Unbounded => "unbounded",
            SolveStatus::Error => "error",
        }
    }

    /// The status named `name` (see [`SolveStatus::as_str`]).
    pub fn from_name(name: &str) -> Option<SolveStatus> {
        let fixed = [
            SolveStatus::Optimal,
            SolveStatus::Infeasible,
            SolveStatus::Unbounded,
            SolveStatus::Error,
        ];
        let limits = Limit::ALL
            .into_iter()
            .flat_map(|l| [SolveStatus::Stopped(l), SolveStatus::StoppedNoSolution(l)]);
        fixed.into_iter().chain(limits).find(|s| s.as_str() == name)
    }

    /// True when [`MilpSolution::values`] holds a feasible point.
    pub fn has_solution(self) -> bool {
        matches!(self, SolveStatus::Optimal | SolveStatus::Stopped(_))
    }

    /// The status from HiGHS's model status and whether it holds a primal solution.
    fn from_highs(status: HighsModelStatus, has_primal: bool) -> Self {
        let limit = match status {
            HighsModelStatus::Optimal => return SolveStatus::Optimal,
            HighsModelStatus::Infeasible => return SolveStatus::Infeasible,
            HighsModelStatus::Unbounded | HighsModelStatus::UnboundedOrInfeasible => {
                return SolveStatus::Unbounded;
            }
            HighsModelStatus::ReachedTimeLimit => Limit::Time,
            HighsModelStatus::ReachedSolutionLimit => Limit::Nodes,
            HighsModelStatus::ReachedIterationLimit => Limit::Iterations,
            HighsModelStatus::ReachedMemoryLimit => Limit::Memory,
            HighsModelStatus::ReachedInterrupt => Limit::Interrupt,
            HighsModelStatus::ObjectiveBound | HighsModelStatus::ObjectiveTarget => {
                Limit::Objective
            }
            _ => return SolveStatus::Error,
        };
        if has_primal {
            SolveStatus::Stopped(limit)
        } else {
            SolveStatus::StoppedNoSolution(limit)
        }
    }
}

/// Written as its name ([`SolveStatus::as_str`]).
impl serde::Serialize for SolveStatus {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

/// Read from its name ([`SolveStatus::from_name`]).
impl<'de> serde::Deserialize<'de> for SolveStatus {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        SolveStatus::from_name(&name)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown solver status `{name}`")))
    }
}

impl SolveOptions {
    /// Checks every option against HiGHS (on an empty model), so that a rejected one is found
    /// before any work is done.
    pub fn check(&self) -> Result<(), SolveError> {
        let Ok(mut model) = RowProblem::default().try_optimise(HSense::Minimise) else {
            return Ok(());
        };
        self.apply(&mut model, 0, None)
    }

    /// Sets the options on `model`: a MILP of `free_integer` free integer columns, stopped
    /// after `max_nodes` nodes.
    fn apply(
        &self,
        model: &mut Model,
        free_integer: usize,
        max_nodes: Option<u64>,
    ) -> Result<(), SolveError> {
        model.make_quiet();
        set(model, "output_flag", self.log)?;
        set(model, "log_to_console", self.log)?;
        if let Some(tl) = self.time_limit {
            set(model, "time_limit", tl)?;
        }
        set(model, "mip_rel_gap", self.gap)?;
        if let Some(nodes) = max_nodes {
            set(
                model,
                "mip_max_nodes",
                i32::try_from(nodes).unwrap_or(i32::MAX),
            )?;
        }
        // One thread whatever `self.threads` says: the result must not depend on it.
        set(model, "threads", 1)?;
        set(model, "random_seed", i32::try_from(self.seed).unwrap_or(0))?;
        // HiGHS's presolve off: on the schedule MILPs it costs more than it saves (case study
        // 2.35 s -> 1.01 s CPU). RINS off on small MILPs, where its sub-MIP costs as much as
        // the whole search (case study 1.01 s -> 0.57 s); on large ones (the 10-robot cell,
        // 310 binaries) its incumbents are worth it. Fixed binaries (the sub-MILPs of
        // `schedule::lns`) do not count. Figures in docs/performance.md.
        set(model, "presolve", "off")?;
        if free_integer < RINS_MIN_INTEGER {
            set(model, "mip_heuristic_run_rins", false)?;
        }
        for o in &self.highs {
            let rejected = || SolveError::Option {
                name: o.name.clone(),
                value: o.value.clone(),
            };
            let value = CString::new(o.value.as_str()).map_err(|_| rejected())?;
            model
                .try_set_option(o.name.as_str(), value.as_c_str())
                .map_err(|_| rejected())?;
        }
        Ok(())
    }
}

/// Sets one HiGHS option; a rejection is an error naming it.
fn set<V: HighsOptionValue + Display + Copy>(
    model: &mut Model,
    name: &str,
    value: V,
) -> Result<(), SolveError> {
    model
        .try_set_option(name, value)
        .map_err(|_| SolveError::Option {
            name: name.to_string(),
            value: value.to_string(),
        })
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
    pub fn solve(&self, opts: &SolveOptions) -> Result<MilpSolution, SolveError> {
        self.solve_from(opts, &[])
    }

    /// Solves the problem with HiGHS, starting from a (partial) solution: HiGHS fixes the given
    /// integer columns, completes the rest and, if feasible, takes it as its first incumbent.
    pub fn solve_from(
        &self,
        opts: &SolveOptions,
        start: &[(super::ColId, f64)],
    ) -> Result<MilpSolution, SolveError> {
        self.solve_limited(opts, start, None)
    }

    /// [`Problem::solve_from`] stopping after `max_nodes` branch-and-bound nodes (HiGHS's
    /// `mip_max_nodes`; `None`: no limit). A node limit, unlike a time limit, keeps the result
    /// independent of the machine's load. Stopped by it, the status is
    /// `Stopped(Limit::Nodes)` (a solution) or `StoppedNoSolution(Limit::Nodes)`.
    pub fn solve_limited(
        &self,
        opts: &SolveOptions,
        start: &[(super::ColId, f64)],
        max_nodes: Option<u64>,
    ) -> Result<MilpSolution, SolveError> {
        let t = std::time::Instant::now();
        let fail = |status| MilpSolution {
            status,
            objective: f64::NAN,
            bound: f64::NAN,
            gap: f64::INFINITY,
            values: Vec::new(),
            seconds: t.elapsed().as_secs_f64(),
            nodes: 0,
        };
        if opts.interrupt.as_ref().is_some_and(Interrupt::is_requested) {
            let stopped = SolveStatus::StoppedNoSolution(Limit::Interrupt);
            return Ok(self
                .completed_start(start, stopped)
                .unwrap_or_else(|| fail(stopped)));
        }
        let Ok(mut model) = self.to_highs().try_optimise(HSense::Minimise) else {
            return Ok(fail(SolveStatus::Error));
        };
        let free_integer = self
            .columns
            .iter()
            .filter(|c| c.kind != VarKind::Continuous && c.lower < c.upper)
            .count();
        let max_nodes = match (max_nodes, opts.max_nodes) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        opts.apply(&mut model, free_integer, max_nodes)?;
        self.set_start(&mut model, start);
        let w = Box::new(Watch {
            flag: opts.interrupt.as_ref().map(|i| Arc::clone(&i.0)),
            deadline: opts
                .time_limit
                .and_then(|tl| t.checked_add(std::time::Duration::try_from_secs_f64(tl).ok()?)),
        });
        if w.flag.is_some() || w.deadline.is_some() {
            watch(&mut model, &w);
        }
        let Ok(mut solved) = model.try_solve() else {
            return Ok(fail(SolveStatus::Error));
        };
        let has_primal = solved
            .int_info_value(c"primal_solution_status")
            .map(|v| v == 2)
            .unwrap_or(false);
        let mut status = SolveStatus::from_highs(solved.status(), has_primal);
        // Stopped by the deadline, not by the interrupt: that is the time limit.
        let by_clock = !w.flag.as_ref().is_some_and(|f| f.load(Ordering::SeqCst));
        if by_clock {
            status = match status {
                SolveStatus::Stopped(Limit::Interrupt) => SolveStatus::Stopped(Limit::Time),
                SolveStatus::StoppedNoSolution(Limit::Interrupt) => {
                    SolveStatus::StoppedNoSolution(Limit::Time)
                }
                s => s,
            };
        }
        if !status.has_solution() {
            // Its two LPs take seconds on the largest MILPs: past a time limit, only on
            // small ones (an interrupt asks for whatever there is).
            let small = self.columns.len() + self.rows.len() <= COMPLETE_AFTER_TIME_LIMIT;
            let complete = match status {
                SolveStatus::StoppedNoSolution(Limit::Interrupt) => true,
                SolveStatus::StoppedNoSolution(Limit::Time) => small,
                _ => false,
            };
            if complete {
                return Ok(self
                    .completed_start(start, status)
                    .unwrap_or_else(|| fail(status)));
            }
            return Ok(fail(status));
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
        Ok(MilpSolution {
            status,
            objective,
            bound,
            gap: if gap.is_finite() { gap.max(0.0) } else { gap },
            values,
            seconds: t.elapsed().as_secs_f64(),
            nodes: u64::try_from(nodes).unwrap_or(0),
        })
    }

    /// A solve stopped (`stopped`) before HiGHS took `start` as its incumbent: the start
    /// itself, when it gives every integer column. Its integers are fixed and the continuous
    /// columns solved as an LP; the bound is the LP relaxation's, a proven one. `None` when
    /// the start is partial in the integers or infeasible. Both LPs run to the end: they are
    /// the small part of a MILP's work, and what a stopped run has to show.
    fn completed_start(
        &self,
        start: &[(super::ColId, f64)],
        stopped: SolveStatus,
    ) -> Option<MilpSolution> {
        let mut given = vec![None; self.columns.len()];
        for &(c, v) in start {
            *given.get_mut(c.0)? = Some(v);
        }
        let lp_opts = SolveOptions {
            threads: Some(1),
            ..SolveOptions::default()
        };
        let mut fixed = self.clone();
        let mut relaxed = self.clone();
        for (j, col) in fixed.columns.iter_mut().enumerate() {
            if col.kind != VarKind::Continuous {
                let v = given[j]?.round().clamp(col.lower, col.upper);
                (col.lower, col.upper, col.kind) = (v, v, VarKind::Continuous);
                relaxed.columns[j].kind = VarKind::Continuous;
            }
        }
        let sol = fixed.solve_limited(&lp_opts, &[], None).ok()?;
        if sol.status != SolveStatus::Optimal {
            return None;
        }
        let bound = (relaxed.solve_limited(&lp_opts, &[], None).ok())
            .filter(|b| b.status == SolveStatus::Optimal)
            .map_or(f64::NEG_INFINITY, |b| b.objective.min(sol.objective));
        let gap = (sol.objective - bound) / sol.objective.abs().max(1e-9);
        Some(MilpSolution {
            status: match stopped {
                SolveStatus::StoppedNoSolution(l) => SolveStatus::Stopped(l),
                s => s,
            },
            bound,
            gap: if gap.is_finite() {
                gap.max(0.0)
            } else {
                f64::INFINITY
            },
            ..sol
        })
    }

    /// The problem as the `highs` crate's row-wise problem.
    fn to_highs(&self) -> RowProblem {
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
        pb
    }

    /// Gives HiGHS a (partial) start.
    fn set_start(&self, model: &mut Model, start: &[(super::ColId, f64)]) {
        if start.is_empty() {
            return;
        }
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
}
