//! Time scalings as τ(t), and the one sampler that turns a scaling into a trajectory.
//!
//! In: a profile ν(τ) with u = τ̈ constant between knots ([`Timing`]: from the DP's traceback,
//! the exact method's β, or linear scaling), a reference q0(τ), a robot. Out: samples at the
//! controller rate ([`ticks`]) of q = q0(τ), q̇ = q0' ν, q̈ = q0' u + q0'' ν² (eq. 3–4), with
//! torques and power recomputed by RNEA and eq. (7) ([`crate::trajectory::export::evaluate`]),
//! nothing taken from the methods' own tables — the independent check of every energy cellc
//! reports.

use crate::dynamics::RobotModel;
use crate::model::Regeneration;
use crate::trajectory::Reference;
use crate::trajectory::export::{self, Sampled, Table};

/// A profile ν(τ) with u constant per segment of a τ grid: `ν` at the grid points, the time
/// of each point, and u per segment.
#[derive(Debug, Clone, PartialEq)]
pub struct Timing {
    /// τ grid, s.
    pub tau: Vec<f64>,
    /// ν at each grid point.
    pub nu: Vec<f64>,
    /// Time at each grid point, s.
    pub t: Vec<f64>,
    /// u = d²τ/dt² per segment, 1/s.
    pub u: Vec<f64>,
}

impl Timing {
    /// The profile of β values at the grid points (eq. 13 for the times).
    pub fn from_beta(tau: &[f64], beta: &[f64]) -> Timing {
        let nu: Vec<f64> = beta.iter().map(|b| b.max(0.0).sqrt()).collect();
        let mut t = Vec::with_capacity(tau.len());
        let mut u = Vec::with_capacity(tau.len().saturating_sub(1));
        t.push(0.0);
        for i in 0..tau.len().saturating_sub(1) {
            let d = tau[i + 1] - tau[i];
            let s = nu[i] + nu[i + 1];
            let h = if s > 0.0 { 2.0 * d / s } else { f64::INFINITY };
            t.push(t[i] + h);
            u.push((beta[i + 1].max(0.0) - beta[i].max(0.0)) / (2.0 * d));
        }
        Timing {
            tau: tau.to_vec(),
            nu,
            t,
            u,
        }
    }

    /// Duration, s.
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// (τ, ν, u) at time `t` (clamped to the profile).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let n = self.u.len();
        if n == 0 {
            return (0.0, 0.0, 0.0);
        }
        let k = self
            .t
            .partition_point(|&x| x <= t)
            .saturating_sub(1)
            .min(n - 1);
        let s = (t - self.t[k]).clamp(0.0, self.t[k + 1] - self.t[k]);
        let (v0, u) = (self.nu[k], self.u[k]);
        let tau = (self.tau[k] + v0 * s + 0.5 * u * s * s).clamp(self.tau[k], self.tau[k + 1]);
        (tau, (v0 + u * s).max(0.0), u)
    }
}

/// Times `0, p, 2p, …` below `duration`, then `duration` itself.
pub fn ticks(duration: f64, period: f64) -> Vec<f64> {
    let period = if period.is_finite() && period > 0.0 {
        period
    } else {
        duration
    };
    let n = (duration / period - 1e-9).ceil().max(1.0) as usize;
    let mut t: Vec<f64> = (0..n).map(|k| k as f64 * period).collect();
    t.push(duration);
    t
}

/// A trajectory resampled from a scaling: its samples with torques and power, and τ at each.
#[derive(Debug, Clone)]
pub struct Resampled {
    /// Samples, torques and power (RNEA and eq. 7).
    pub table: Table,
    /// τ at every sample, s.
    pub tau: Vec<f64>,
}

/// Samples `reference` on `robot` at `times`, `state(t)` giving (τ, ν, u) at each (τ clamped to
/// the path), by eq. (3)–(4), and evaluates torques and power under `regen`.
pub fn resample(
    robot: &RobotModel,
    reference: &Reference,
    regen: Regeneration,
    times: &[f64],
    state: impl Fn(f64) -> (f64, f64, f64),
) -> Resampled {
    let dof = robot.dof();
    let mut motion = Sampled::default();
    let mut taus = Vec::with_capacity(times.len());
    let (mut q, mut dq0, mut ddq0) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    for &t in times {
        let (tau, nu, u) = state(t);
        let tau = tau.clamp(0.0, reference.t0);
        reference.eval(tau, &mut q, &mut dq0, &mut ddq0);
        // eq. (3)–(4)
        let qd: Vec<f64> = dq0.iter().map(|d| d * nu).collect();
        let qdd: Vec<f64> = dq0
            .iter()
            .zip(&ddq0)
            .map(|(d, dd)| d * u + dd * nu * nu)
            .collect();
        motion.t.push(t);
        motion.q.push(q.clone());
        motion.qd.push(qd);
        motion.qdd.push(qdd);
        taus.push(tau);
    }
    Resampled {
        table: export::evaluate(robot, motion, regen),
        tau: taus,
    }
}

/// `(energy − predicted) / |predicted|`, 0 for a zero prediction.
pub fn rel_diff(energy: f64, predicted: f64) -> f64 {
    if predicted.abs() > 0.0 {
        (energy - predicted) / predicted.abs()
    } else {
        0.0
    }
}
