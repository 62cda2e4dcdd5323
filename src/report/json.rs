//! The JSON documents: `results.json` of `cellc solve` ([`Results`], schema `cellc-results/1`)
//! and `sweep.json` of `cellc sweep` ([`Sweep`], schema `cellc-sweep/1`); both described in
//! `docs/results-schema.md`.
//!
//! The schema is these types: serde writes them, and tests read them back with the same types.
//! Output is deterministic: fields are declared in sorted order (so keys come out sorted), every
//! float goes through [`Num`] (12 significant digits, `-0` as `0`, `null` when not finite), and
//! no wall-clock time is included.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::milp::SolveStatus;
use crate::model::{Cell, EnergyMethod, OperationKind, Scaling};
use crate::schedule::Schedule;

/// Schema identifier of `results.json`, written as `"schema"`.
pub const SCHEMA: &str = "cellc-results/1";

/// Schema identifier of `sweep.json`.
pub const SWEEP_SCHEMA: &str = "cellc-sweep/1";

/// A float as the documents write it, the one rounding policy: 12 significant digits (so that
/// solver noise in the last bits does not show), `-0` as `0`, `null` when not finite (read back
/// as NaN).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Num(pub f64);

impl Num {
    /// The value as written.
    pub fn rounded(self) -> Option<f64> {
        let x = self.0;
        if !x.is_finite() {
            return None;
        }
        let r = if x == 0.0 {
            0.0
        } else {
            let mag = 10f64.powi(11 - x.abs().log10().floor() as i32);
            (x * mag).round() / mag
        };
        Some(if r == 0.0 { 0.0 } else { r })
    }
}

impl From<f64> for Num {
    fn from(x: f64) -> Num {
        Num(x)
    }
}

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.rounded() {
            Some(x) => s.serialize_f64(x),
            None => s.serialize_none(),
        }
    }
}

impl<'de> Deserialize<'de> for Num {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Num, D::Error> {
        Ok(Num(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN)))
    }
}

/// `results.json`: the schedule of `cellc solve`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Results {
    /// No scaling at the same bound; `None` for scaling `none` or when it did not solve.
    pub baseline: Option<Baseline>,
    /// The cell's name.
    pub cell: String,
    /// The independent checker's findings.
    pub check: Check,
    /// Cycle times.
    pub cycle: Cycle,
    /// Energy recomputed by the checker from the true functions.
    pub energy: Energy,
    /// How the energy functions were computed (the cell's `energy_method`).
    pub energy_method: EnergyMethod,
    /// Every operation, in declaration order.
    pub operations: Vec<Operation>,
    /// The worst PWL error over all operations.
    pub pwl: PwlError,
    /// Energy per robot.
    pub robots: Vec<RobotEnergy>,
    /// The scaling of the schedule.
    pub scaling: Scaling,
    /// [`SCHEMA`].
    pub schema: String,
    /// The MILP and how its solve ended.
    pub solver: Solver,
}

/// The schedule without scaling at the same bound, and what scaling saves against it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Baseline {
    /// `total_J - energy.total_J`.
    #[serde(rename = "savings_J")]
    pub savings_j: Num,
    /// `savings_J / total_J` (0 when that is 0).
    pub savings_rel: Num,
    /// Always `none`.
    pub scaling: Scaling,
    /// Its true energy per cycle, J.
    #[serde(rename = "total_J")]
    pub total_j: Num,
}

/// The checker's verdict.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Check {
    /// True when nothing is violated.
    pub ok: bool,
    /// Every violated constraint, readably, with the amount.
    pub violations: Vec<String>,
}

/// Cycle times, s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cycle {
    /// The bound the schedule was optimised under.
    pub bound_s: Num,
    /// The minimum cycle time (every duration at T0): the shortest cycle found, which is the
    /// minimum only when `minimum_status` is `optimal`.
    pub minimum_s: Num,
    /// The proven lower bound on the minimum cycle time (`minimum_s` when optimal).
    pub minimum_bound_s: Num,
    /// How the minimum-cycle solve ended (`optimal`, or the limit that stopped it).
    pub minimum_status: SolveStatus,
    /// The schedule's cycle time (at most `bound_s`).
    pub time_s: Num,
}

/// Energy per cycle, recomputed from the true functions, J.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Energy {
    /// `milp_objective_J - total_J` (the PWL overestimate).
    #[serde(rename = "difference_J")]
    pub difference_j: Num,
    /// Holding power over idle time, less power-saving modes.
    #[serde(rename = "idle_J")]
    pub idle_j: Num,
    /// The MILP's objective.
    #[serde(rename = "milp_objective_J")]
    pub milp_objective_j: Num,
    /// Every operation's energy.
    #[serde(rename = "operations_J")]
    pub operations_j: Num,
    /// Operations plus idle.
    #[serde(rename = "total_J")]
    pub total_j: Num,
}

/// What an operation is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum OpKind {
    /// A motion along a path.
    Move,
    /// A stationary step of fixed duration and power.
    Hold,
    /// An operation with a given energy function.
    Given,
}

/// One operation of the schedule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Operation {
    /// Its duration, s.
    pub duration_s: Num,
    /// `start_s + duration_s`.
    pub end_s: Num,
    /// From the true energy function at `duration_s`, J.
    #[serde(rename = "energy_J")]
    pub energy_j: Num,
    /// As the MILP counts it (PWL), J.
    #[serde(rename = "energy_milp_J")]
    pub energy_milp_j: Num,
    /// Move, hold or given.
    pub kind: OpKind,
    /// `robot.operation`.
    pub name: String,
    /// Worst error of this operation's PWL, J.
    #[serde(rename = "pwl_error_J")]
    pub pwl_error_j: Num,
    /// Worst relative error of this operation's PWL.
    pub pwl_error_rel: Num,
    /// Its robot.
    pub robot: String,
    /// Its start, s.
    pub start_s: Num,
    /// The shortest allowed duration (time-optimal T0), s.
    pub t0_s: Num,
    /// `robot.task`.
    pub task: Option<String>,
    /// The zones it occupies.
    pub zones: Vec<String>,
}

/// The worst PWL error over every operation's domain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PwlError {
    /// Worst `|PWL - E|`, J.
    #[serde(rename = "worst_error_J")]
    pub worst_error_j: Num,
    /// Worst `|PWL - E| / |E|`.
    pub worst_error_rel: Num,
}

/// One robot's energy per cycle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotEnergy {
    /// Holding power over its idle time, less modes, J.
    #[serde(rename = "idle_J")]
    pub idle_j: Num,
    /// Its idle time, s.
    pub idle_s: Num,
    /// The robot.
    pub name: String,
    /// Its operations, J.
    #[serde(rename = "operations_J")]
    pub operations_j: Num,
    /// Operations plus idle, J.
    #[serde(rename = "total_J")]
    pub total_j: Num,
}

/// The MILP and how its solve ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Solver {
    /// Best proven lower bound (HiGHS `mip_dual_bound`), J.
    #[serde(rename = "best_bound_J")]
    pub best_bound_j: Num,
    /// Columns of the MILP.
    pub columns: usize,
    /// Pairs whose order the precedences or windows decide.
    pub decided_pairs: usize,
    /// Order binaries (zone pairs, task pairs).
    pub disjunctions: usize,
    /// Relative gap (HiGHS `mip_gap`).
    pub gap: Num,
    /// Integer and binary columns.
    pub integer_columns: usize,
    /// The MILP objective (PWL energies and idle), J.
    #[serde(rename = "objective_J")]
    pub objective_j: Num,
    /// Rows of the MILP.
    pub rows: usize,
    /// How the solve ended: `optimal`, or the limit that stopped it (`time_limit`, ...).
    pub status: SolveStatus,
}

/// The results document of `s`, solved with `scaling`; `baseline` the schedule without
/// scaling at the same bound.
pub fn results(
    cell: &Cell,
    s: &Schedule,
    scaling: Scaling,
    baseline: Option<&Schedule>,
) -> Results {
    let p = &s.compiled.problem;
    let e = &s.check.energy;
    let (werr, wrel) = s.worst_pwl_error();
    Results {
        baseline: baseline.map(|b| {
            let bt = b.check.energy.total;
            Baseline {
                savings_j: Num(bt - e.total),
                savings_rel: Num(if bt != 0.0 { (bt - e.total) / bt } else { 0.0 }),
                scaling: Scaling::None,
                total_j: Num(bt),
            }
        }),
        cell: cell.name.clone(),
        check: Check {
            ok: s.check.ok(),
            violations: s.check.violations.clone(),
        },
        cycle: Cycle {
            bound_s: Num(s.bound),
            minimum_s: Num(s.min_cycle.seconds),
            minimum_bound_s: Num(s.min_cycle.bound),
            minimum_status: s.min_cycle.status,
            time_s: Num(s.cycle),
        },
        energy: Energy {
            difference_j: Num(s.objective - e.total),
            idle_j: Num(e.idle),
            milp_objective_j: Num(s.objective),
            operations_j: Num(e.operations),
            total_j: Num(e.total),
        },
        energy_method: cell.settings.energy_method,
        operations: operations(cell, s),
        pwl: PwlError {
            worst_error_j: Num(werr),
            worst_error_rel: Num(wrel),
        },
        robots: robots(cell, s),
        scaling,
        schema: SCHEMA.to_string(),
        solver: Solver {
            best_bound_j: Num(s.best_bound),
            columns: p.columns.len(),
            decided_pairs: s.compiled.decided_pairs,
            disjunctions: s.compiled.disjunctions.len(),
            gap: Num(s.gap),
            integer_columns: p.num_integer(),
            objective_j: Num(s.objective),
            rows: p.rows.len(),
            status: s.status,
        },
    }
}

fn operations(cell: &Cell, s: &Schedule) -> Vec<Operation> {
    (s.ops.iter())
        .filter_map(|o| {
            let op = cell.operations.get(o.op.0)?;
            let kind = match op.kind {
                OperationKind::Move(_) => OpKind::Move,
                OperationKind::Hold { .. } => OpKind::Hold,
                OperationKind::Given(_) => OpKind::Given,
            };
            Some(Operation {
                duration_s: Num(o.duration),
                end_s: Num(super::solver_time(o.start + o.duration)),
                energy_j: Num(o.energy),
                energy_milp_j: Num(o.energy_milp),
                kind,
                name: op.qualified_name(),
                pwl_error_j: Num(o.pwl_error),
                pwl_error_rel: Num(o.pwl_rel_error),
                robot: op.robot_name.clone(),
                start_s: Num(super::solver_time(o.start)),
                t0_s: Num(o.t0),
                task: cell.tasks.get(op.task.0).map(|t| t.qualified_name()),
                zones: (op.zones.iter())
                    .filter_map(|z| cell.zones.get(z.0).map(|z| z.name.clone()))
                    .collect(),
            })
        })
        .collect()
}

fn robots(cell: &Cell, s: &Schedule) -> Vec<RobotEnergy> {
    let e = &s.check.energy;
    (cell.robots.iter().enumerate())
        .map(|(r, robot)| {
            let (ops, idle) = e.per_robot.get(r).copied().unwrap_or((0.0, 0.0));
            RobotEnergy {
                idle_j: Num(idle),
                idle_s: Num(e.idle_time.get(r).copied().unwrap_or(0.0)),
                name: robot.name.clone(),
                operations_j: Num(ops),
                total_j: Num(ops + idle),
            }
        })
        .collect()
}

/// `sweep.json`: total energy per cycle against the cycle bound, per scaling.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// The cell's name.
    pub cell: String,
    /// The minimum cycle time, s: the shortest cycle found, the minimum only when
    /// `minimum_status` is `optimal` (the bounds are ratios of it).
    pub minimum_s: Num,
    /// The proven lower bound on the minimum cycle time, s.
    pub minimum_bound_s: Num,
    /// How the minimum-cycle solve ended.
    pub minimum_status: SolveStatus,
    /// One per bound, in increasing order.
    pub points: Vec<SweepPoint>,
    /// [`SWEEP_SCHEMA`].
    pub schema: String,
}

/// One bound of the sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// The bound, s.
    pub bound_s: Num,
    /// True energy per cycle of each scaling's schedule (`null` where it did not solve), J.
    #[serde(rename = "energy_J")]
    pub energy_j: PerScaling<Option<Num>>,
    /// Energy of the stationary process steps in each scaling's schedule (`null` where it did
    /// not solve), J; no scaling changes it, so `energy_J - process_energy_J` is the part that
    /// scaling acts on.
    #[serde(rename = "process_energy_J")]
    pub process_energy_j: PerScaling<Option<Num>>,
    /// The bound over the minimum cycle time.
    pub ratio: Num,
    /// How each scaling's solve ended.
    pub status: PerScaling<SweepStatus>,
}

/// One value per scaling.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PerScaling<T> {
    /// Dynamic scaling.
    pub dynamic: T,
    /// Linear scaling.
    pub linear: T,
    /// No scaling.
    pub none: T,
}

impl<T> PerScaling<T> {
    /// The value of scaling `s`.
    pub fn get(&self, s: Scaling) -> &T {
        match s {
            Scaling::Dynamic => &self.dynamic,
            Scaling::Linear => &self.linear,
            Scaling::None => &self.none,
        }
    }

    /// The value of scaling `s`, to change.
    pub fn get_mut(&mut self, s: Scaling) -> &mut T {
        match s {
            Scaling::Dynamic => &mut self.dynamic,
            Scaling::Linear => &mut self.linear,
            Scaling::None => &mut self.none,
        }
    }
}

/// How one scaling's solve at one bound of a sweep ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepStatus {
    /// Solved, but the checker found a violated constraint.
    CheckFailed,
    /// The bound is below what this scaling can reach.
    Infeasible,
    /// Solved and checked; how the solve ended (`optimal`, `time_limit`, ...).
    #[serde(untagged)]
    Solved(SolveStatus),
}

/// The document as written: pretty JSON and a final newline.
///
/// ```
/// let text = cellc::to_json(&[cellc::Num(0.1 + 0.2), cellc::Num(f64::NAN)]);
/// assert_eq!(text, "[\n  0.3,\n  null\n]\n");
/// ```
pub fn to_text<T: Serialize>(doc: &T) -> String {
    serde_json::to_string_pretty(doc).unwrap_or_default() + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_rounded_once_and_zero_has_no_sign() {
        assert_eq!(Num(0.1 + 0.2).rounded(), Some(0.3));
        assert_eq!(Num(-0.0).rounded(), Some(0.0));
        assert_eq!(Num(-1e-300 * 1e-300).rounded(), Some(0.0));
        assert_eq!(Num(f64::NAN).rounded(), None);
        assert_eq!(serde_json::to_string(&Num(f64::INFINITY)).unwrap(), "null");
        assert_eq!(
            serde_json::to_string(&Num(1.1500000000000001)).unwrap(),
            "1.15"
        );
        let back: Num = serde_json::from_str("null").unwrap();
        assert!(back.0.is_nan());
    }

    #[test]
    fn statuses_read_back() {
        for s in [
            SweepStatus::CheckFailed,
            SweepStatus::Infeasible,
            SweepStatus::Solved(SolveStatus::Optimal),
            SweepStatus::Solved(SolveStatus::Stopped(crate::milp::Limit::Nodes)),
        ] {
            let text = serde_json::to_string(&s).unwrap();
            assert_eq!(
                serde_json::from_str::<SweepStatus>(&text).unwrap(),
                s,
                "{text}"
            );
        }
        assert_eq!(
            serde_json::to_string(&SweepStatus::CheckFailed).unwrap(),
            "\"check_failed\""
        );
    }
}
