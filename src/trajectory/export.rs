//! Trajectories at the controller rate: sampling, torques and power, CSV, limit summary.
//!
//! In: a trajectory as samples `t, q, q', q''` ([`Sampled`], e.g. from [`sample`] of a
//! [`Reference`], or an energy-optimal trace of the scaling stage) and the robot model. Out: a
//! [`Table`] with joint torques (RNEA), joint powers (eq. 7) and total power under the cell's
//! regeneration model, the energy under every regeneration model (eq. 8, trapezoidal rule),
//! the CSV text `t, q1..qn, qd1..qdn, qdd1..qdn, tau1..taun, p_total` and a plain-text summary
//! of peaks against limits. Same input, same bytes: fixed float formatting.

use std::fmt::Write as _;

use crate::dynamics::{self, RobotModel};
use crate::energy::{self, EnergyByRegen, MotionPower};
use crate::model::Regeneration;

use super::Reference;

/// A trajectory sampled in time.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Sampled {
    /// Times, s, strictly increasing from 0.
    pub t: Vec<f64>,
    /// Joint positions per sample.
    pub q: Vec<Vec<f64>>,
    /// Joint velocities per sample.
    pub qd: Vec<Vec<f64>>,
    /// Joint accelerations per sample.
    pub qdd: Vec<Vec<f64>>,
}

/// Samples `reference` every `period` seconds from 0. The last sample is the first grid time at
/// or after `T0`; past `T0` the reference holds its end pose at rest, so every sample interval
/// is exactly `period` and the file ends at rest.
pub fn sample(reference: &Reference, period: f64) -> Sampled {
    let dof = reference.dof();
    let period = if period > 0.0 && period.is_finite() {
        period
    } else {
        reference.t0.max(1e-3)
    };
    let steps = (reference.t0 / period - 1e-9).ceil().max(0.0) as usize;
    let mut out = Sampled::default();
    for k in 0..=steps {
        let t = k as f64 * period;
        let (mut q, mut qd, mut qdd) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
        reference.eval(t.min(reference.t0), &mut q, &mut qd, &mut qdd);
        if t >= reference.t0 {
            qd.fill(0.0);
            qdd.fill(0.0);
        }
        out.t.push(t);
        out.q.push(q);
        out.qd.push(qd);
        out.qdd.push(qdd);
    }
    out
}

/// A sampled trajectory with its torques and power.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The motion.
    pub motion: Sampled,
    /// Joint torques per sample (RNEA, friction and rotor inertia included), N·m or N.
    pub tau: Vec<Vec<f64>>,
    /// Total motor power per sample under [`Table::regeneration`], W.
    pub p_total: Vec<f64>,
    /// The regeneration model of `p_total`.
    pub regeneration: Regeneration,
    /// Energy under each regeneration model (trapezoidal rule over the samples), J.
    pub energy: EnergyByRegen,
}

/// Torques, power and energy of `motion` on `robot`; `regeneration` selects the `p_total`
/// column.
pub fn evaluate(robot: &RobotModel, motion: Sampled, regeneration: Regeneration) -> Table {
    let mut data = dynamics::Data::new(robot);
    let mut tau_all = Vec::with_capacity(motion.t.len());
    let mut p_total = Vec::with_capacity(motion.t.len());
    let mut power = MotionPower::new(robot.dof());
    for k in 0..motion.t.len() {
        let totals = power.push(
            robot,
            &mut data,
            motion.t[k],
            &motion.q[k],
            &motion.qd[k],
            &motion.qdd[k],
        );
        p_total.push(energy::pick(totals, regeneration));
        tau_all.push(power.torques().to_vec());
    }
    let energy = power.energy();
    Table {
        motion,
        tau: tau_all,
        p_total,
        regeneration,
        energy,
    }
}

/// The CSV text: header `t,q1..qn,qd1..qdn,qdd1..qdn,tau1..taun,p_total`, then one line per
/// sample; `t` with 6 decimals (µs), everything else with 9.
pub fn to_csv(table: &Table) -> String {
    let dof = table.motion.q.first().map_or(0, |q| q.len());
    let mut s = String::from("t");
    for name in ["q", "qd", "qdd", "tau"] {
        for j in 1..=dof {
            let _ = write!(s, ",{name}{j}");
        }
    }
    s.push_str(",p_total\n");
    let m = &table.motion;
    for k in 0..m.t.len() {
        let _ = write!(s, "{:.6}", m.t[k]);
        for row in [&m.q[k], &m.qd[k], &m.qdd[k], &table.tau[k]] {
            for v in row {
                let _ = write!(s, ",{}", fixed(*v));
            }
        }
        let _ = writeln!(s, ",{}", fixed(table.p_total[k]));
    }
    s
}

/// Nine decimals, and never `-0.000000000`.
fn fixed(v: f64) -> String {
    let s = format!("{v:.9}");
    if s.starts_with('-') && s[1..].bytes().all(|b| b == b'0' || b == b'.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// Peak absolute velocity, acceleration and torque of each joint over the samples.
pub fn peaks(table: &Table) -> Vec<[f64; 3]> {
    let dof = table.motion.q.first().map_or(0, |q| q.len());
    let mut out = vec![[0.0f64; 3]; dof];
    for k in 0..table.motion.t.len() {
        for (j, peak) in out.iter_mut().enumerate() {
            peak[0] = peak[0].max(table.motion.qd[k][j].abs());
            peak[1] = peak[1].max(table.motion.qdd[k][j].abs());
            peak[2] = peak[2].max(table.tau[k][j].abs());
        }
    }
    out
}

/// A plain-text summary: each joint's peak velocity, acceleration and torque against its limit
/// (with the percentage used; `*` marks a peak above its limit, as an imported trajectory may
/// have), and the energy under each regeneration model.
pub fn summary(robot: &RobotModel, table: &Table) -> String {
    let mut s = String::new();
    let mut over = false;
    let _ = writeln!(
        s,
        "{:<12} {:>23} {:>23} {:>23}",
        "joint", "velocity (/limit)", "acceleration (/limit)", "torque (/limit)"
    );
    let mut cell = |peak: f64, limit: f64| {
        if limit.is_finite() && limit > 0.0 {
            let pct = 100.0 * peak / limit;
            let mark = if pct > 100.05 {
                over = true;
                "*"
            } else {
                " "
            };
            format!("{peak:.3}/{limit:.3} {pct:>3.0}%{mark}")
        } else {
            format!("{peak:.3}/-")
        }
    };
    for (j, p) in peaks(table).iter().enumerate() {
        let joint = &robot.joints[j];
        let (v, a, t) = (
            cell(p[0], joint.limits.velocity),
            cell(p[1], joint.limits.acceleration),
            cell(p[2], joint.limits.torque),
        );
        let line = format!("{:<12} {v:>23} {a:>23} {t:>23}", joint.name);
        let _ = writeln!(s, "{}", line.trim_end());
    }
    if over {
        let _ = writeln!(s, "* above the limit");
    }
    let e = &table.energy;
    let _ = writeln!(
        s,
        "energy    full regeneration {:.3} J, shared bus {:.3} J, no regeneration {:.3} J",
        e.full, e.bus, e.none
    );
    s
}
