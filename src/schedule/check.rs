//! The independent checker: a reported schedule in, every violated constraint and the energy
//! recomputed from the true energy functions out.
//!
//! It uses nothing from the MILP: only the cell, the [`Inputs`] (true energy functions, holding
//! powers) and the start and duration of each operation. Idle intervals are found by sorting each
//! robot's operations by start; an interval right after an operation of the same task is held at
//! that operation's end pose, any other (including the wrap-around from the cycle end to the
//! first start) at home; a power-saving mode is applied where the interval is long enough and it
//! is cheaper.

use crate::model::{Cell, OpId, RobotId};

use super::graph::{node_end, node_start, zone_blocks};
use super::input::Inputs;

/// Energy of a schedule, recomputed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EnergyBreakdown {
    /// Energy of the operations (motions, given functions, `hold` steps), J.
    pub operations: f64,
    /// Holding energy while idle (after power-saving modes), J.
    pub idle: f64,
    /// Total, J.
    pub total: f64,
    /// Per robot: (operations, idle), J.
    pub per_robot: Vec<(f64, f64)>,
    /// True energy of each operation, J.
    pub per_op: Vec<f64>,
    /// Idle time of each robot, s.
    pub idle_time: Vec<f64>,
}

/// The checker's findings.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CheckReport {
    /// Every violated constraint, readably, with the amount.
    pub violations: Vec<String>,
    /// The recomputed energy.
    pub energy: EnergyBreakdown,
}

impl CheckReport {
    /// True when nothing is violated.
    pub fn ok(&self) -> bool {
        self.violations.is_empty()
    }
}

/// Checks `start`/`dur` (one per operation) against the cell under `bound`, and recomputes the
/// energy with cycle time `cycle`. `tol` is the time tolerance, s.
pub fn check(
    cell: &Cell,
    inputs: &Inputs,
    bound: f64,
    start: &[f64],
    dur: &[f64],
    cycle: f64,
    tol: f64,
) -> CheckReport {
    let n = cell.operations.len();
    if start.len() != n || dur.len() != n || inputs.ops.len() != n {
        return CheckReport {
            violations: vec!["schedule not sized like the cell".to_string()],
            energy: EnergyBreakdown::default(),
        };
    }
    let t = Timing {
        cell,
        start,
        dur,
        tol,
        v: Vec::new(),
    };
    let v = t.durations(inputs, cycle, bound).order().overlaps().v;
    CheckReport {
        violations: v,
        energy: energy(cell, inputs, start, dur, cycle),
    }
}

/// A schedule under check, and the violations found so far (sizes checked).
struct Timing<'a> {
    cell: &'a Cell,
    start: &'a [f64],
    dur: &'a [f64],
    tol: f64,
    v: Vec<String>,
}

impl Timing<'_> {
    fn qn(&self, i: usize) -> String {
        self.cell.operations[i].qualified_name()
    }

    fn end(&self, i: usize) -> f64 {
        self.start[i] + self.dur[i]
    }

    /// Durations within their bounds, every operation inside the cycle, the cycle within the
    /// bound.
    fn durations(mut self, inputs: &Inputs, cycle: f64, bound: f64) -> Self {
        let (start, dur, tol) = (self.start, self.dur, self.tol);
        for (i, inp) in inputs.ops.iter().enumerate() {
            if dur[i] < inp.min - tol || dur[i] > inp.max + tol {
                let q = self.qn(i);
                self.v.push(format!(
                    "duration of {q} is {:.6} s, outside [{:.6}, {:.6}] s",
                    dur[i], inp.min, inp.max
                ));
            }
            if start[i] < -tol {
                let q = self.qn(i);
                (self.v).push(format!("{q} starts before the cycle ({:.6} s)", start[i]));
            }
            if self.end(i) > cycle + tol {
                let (q, e) = (self.qn(i), self.end(i));
                (self.v).push(format!(
                    "{q} ends at {e:.6} s, after the cycle end {cycle:.6} s"
                ));
            }
        }
        if cycle > bound + tol {
            self.v.push(format!(
                "cycle time {cycle:.6} s exceeds the bound {bound:.6} s"
            ));
        }
        self
    }

    /// Task order and every precedence with its lag.
    fn order(mut self) -> Self {
        let (cell, start, tol) = (self.cell, self.start, self.tol);
        for task in &cell.tasks {
            for w in task.ops.windows(2) {
                let (a, b) = (w[0].0, w[1].0);
                if start[b] < self.end(a) - tol {
                    let msg = format!(
                        "task {}: {} starts {:.6} s before {} ends",
                        task.qualified_name(),
                        self.qn(b),
                        self.end(a) - start[b],
                        self.qn(a)
                    );
                    self.v.push(msg);
                }
            }
        }
        for (k, p) in cell.precedences.iter().enumerate() {
            if let (Some(a), Some(b)) = (node_end(cell, p.before), node_start(cell, p.after)) {
                let gap = start[b.0] - self.end(a.0);
                if gap < p.lag - tol {
                    let msg = format!(
                        "precedence #{}: {} starts {:.6} s after {} ends, lag {:.6} s required",
                        k + 1,
                        self.qn(b.0),
                        gap,
                        self.qn(a.0),
                        p.lag
                    );
                    self.v.push(msg);
                }
            }
        }
        self
    }

    /// Operations of one robot, zone bookings of different robots and a robot's tasks never
    /// overlap. A robot occupies a zone from the start of a run of consecutive operations in
    /// it to the run's end (it waits inside).
    fn overlaps(mut self) -> Self {
        let (cell, start, tol) = (self.cell, self.start, self.tol);
        let n = cell.operations.len();
        let overlap =
            |(s1, e1): (f64, f64), (s2, e2): (f64, f64)| (e1.min(e2) - s1.max(s2)).max(0.0);
        for i in 0..n {
            for j in (i + 1)..n {
                let (oi, oj) = (&cell.operations[i], &cell.operations[j]);
                let ov = overlap((start[i], self.end(i)), (start[j], self.end(j)));
                if ov > tol && oi.robot == oj.robot {
                    let (a, b) = (self.qn(i), self.qn(j));
                    let r = &oi.robot_name;
                    self.v
                        .push(format!("robot {r}: {a} and {b} overlap by {ov:.6} s"));
                }
            }
        }
        let blocks = zone_blocks(cell);
        for (x, bx) in blocks.iter().enumerate() {
            for by in blocks.iter().skip(x + 1) {
                if bx.zone != by.zone || bx.robot == by.robot {
                    continue;
                }
                let ov = overlap(
                    (start[bx.first.0], self.end(bx.last.0)),
                    (start[by.first.0], self.end(by.last.0)),
                );
                if ov > tol {
                    let zn = cell.zones.get(bx.zone.0).map_or("?", |z| z.name.as_str());
                    let msg = format!(
                        "zone {zn}: {}..{} and {}..{} overlap by {ov:.6} s",
                        self.qn(bx.first.0),
                        self.qn(bx.last.0),
                        self.qn(by.first.0),
                        self.qn(by.last.0)
                    );
                    self.v.push(msg);
                }
            }
        }
        let span = |t: &crate::model::Task| {
            let s = t
                .ops
                .iter()
                .map(|o| start[o.0])
                .fold(f64::INFINITY, f64::min);
            let e = (t.ops.iter().map(|o| self.end(o.0))).fold(f64::NEG_INFINITY, f64::max);
            (s, e)
        };
        let mut interleaved = Vec::new();
        for (a, ta) in cell.tasks.iter().enumerate() {
            for tb in cell.tasks.iter().skip(a + 1) {
                let ov = overlap(span(ta), span(tb));
                if ta.robot == tb.robot && ov > tol {
                    interleaved.push(format!(
                        "tasks {} and {} interleave by {ov:.6} s",
                        ta.qualified_name(),
                        tb.qualified_name()
                    ));
                }
            }
        }
        self.v.extend(interleaved);
        self
    }
}

/// Operation `i`'s energy at duration `d`: its function, except that a flexible `hold` is spent
/// in the cheapest power-saving mode whose minimal idle time it reaches, at its pose's mode
/// powers, where that is below the step's own power.
fn op_energy(cell: &Cell, inputs: &Inputs, i: usize, d: f64) -> f64 {
    let op = &cell.operations[i];
    let e = inputs.ops[i].energy.eval(d);
    let (Some(power), Some(robot)) = (op.kind.flexible_hold_power(), cell.robots.get(op.robot.0))
    else {
        return e;
    };
    let best = (robot.modes.iter().zip(&inputs.ops[i].mode_power))
        .filter(|(m, _)| d >= m.min_idle - 1e-6)
        .map(|(_, &p)| p)
        .fold(power, f64::min);
    d * best
}

/// The true energy of a schedule (see the module docs for idle intervals and modes).
pub fn energy(
    cell: &Cell,
    inputs: &Inputs,
    start: &[f64],
    dur: &[f64],
    cycle: f64,
) -> EnergyBreakdown {
    let n = cell.operations.len().min(start.len()).min(dur.len());
    let per_op: Vec<f64> = (0..n).map(|i| op_energy(cell, inputs, i, dur[i])).collect();
    let mut per_robot = vec![(0.0, 0.0); cell.robots.len()];
    let mut idle_time = vec![0.0; cell.robots.len()];
    for (r, robot) in cell.robots.iter().enumerate() {
        let home = inputs.home_power.get(r).copied().unwrap_or(0.0);
        let own: Vec<f64> = match inputs.home_mode_power.get(r) {
            Some(p) => p.clone(),
            None => robot.modes.iter().map(|m| m.power).collect(),
        };
        let cost = |g: f64, ph: f64, powers: &[f64]| {
            let g = g.max(0.0);
            let best = (robot.modes.iter().zip(powers))
                .filter(|(m, _)| g >= m.min_idle - 1e-6)
                .map(|(_, &p)| p)
                .fold(ph, f64::min);
            g * best
        };
        let mut ops: Vec<OpId> = cell
            .ops_of(RobotId(r))
            .map(|(id, _)| id)
            .filter(|o| o.0 < n)
            .collect();
        ops.sort_by(|a, b| start[a.0].total_cmp(&start[b.0]).then(a.cmp(b)));
        let motion: f64 = ops.iter().map(|o| per_op[o.0]).sum();
        let mut idle = 0.0;
        let mut t_idle = 0.0;
        for w in ops.windows(2) {
            let (a, b) = (w[0].0, w[1].0);
            let g = start[b] - (start[a] + dur[a]);
            let same_task = cell.operations[a].task == cell.operations[b].task;
            let (ph, powers) = if same_task {
                (inputs.ops[a].hold_power_end, &inputs.ops[a].mode_power[..])
            } else {
                (home, &own[..])
            };
            idle += cost(g, ph, powers);
            t_idle += g.max(0.0);
        }
        let wrap = match (ops.first(), ops.last()) {
            (Some(f), Some(l)) => cycle - (start[l.0] + dur[l.0]) + start[f.0],
            _ => cycle,
        };
        idle += cost(wrap, home, &own);
        t_idle += wrap.max(0.0);
        per_robot[r] = (motion, idle);
        idle_time[r] = t_idle;
    }
    let operations: f64 = per_op.iter().sum();
    let idle: f64 = per_robot.iter().map(|p| p.1).sum();
    EnergyBreakdown {
        operations,
        idle,
        total: operations + idle,
        per_robot,
        per_op,
        idle_time,
    }
}
