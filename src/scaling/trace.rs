//! Traceback: the energy-optimal trajectory at one duration, resampled at the controller rate,
//! with its energy recomputed independently.
//!
//! In: an [`OperationScaling`], a duration t_f in `[T0, stretch·T0]`, a strategy (dynamic or
//! linear) and a sampling period. Out: [`Traced`] — τ(t), q, q', q'' at every controller tick
//! (the last sample exactly at t_f), joint torques and power from RNEA and the motor model
//! ([`crate::trajectory::export::evaluate`], not the DP's coefficient tables), the energy of
//! those samples by the trapezoidal rule, and its relative difference to the DP's own E*(t_f).

use super::dp::{self, NuProfile};
use super::{OperationScaling, ScalingError};
use crate::model::EnergyMethod;
use crate::trajectory::export::{self, Sampled, Table};

/// How the reference is stretched to the new duration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// Energy-optimal τ(t) from the DP.
    Dynamic,
    /// τ = t · T0 / t_f.
    Linear,
}

/// A traced trajectory and its independent energy check.
#[derive(Debug, Clone)]
pub struct Traced {
    /// The strategy used.
    pub strategy: Strategy,
    /// The requested duration, s.
    pub requested: f64,
    /// The duration of the traced trajectory, s (equals `requested` up to rounding; a motion
    /// that ends early holds still at its end pose for the rest).
    pub duration: f64,
    /// The DP's ν profile (dynamic strategy only).
    pub profile: Option<NuProfile>,
    /// τ at every sample, s.
    pub tau: Vec<f64>,
    /// Samples, torques and power (through RNEA and eq. 7).
    pub table: Table,
    /// Energy the DP predicts (E*(t_f) or the linear baseline), J.
    pub dp_energy: f64,
    /// Energy of the resampled trajectory under the cell's regeneration model, J.
    pub energy: f64,
    /// `(energy − dp_energy) / dp_energy`.
    pub rel_diff: f64,
}

/// Times `0, p, 2p, …` below `duration`, then `duration` itself.
pub(crate) fn ticks(duration: f64, period: f64) -> Vec<f64> {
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

/// The exact method's motion at `duration` as a profile, and the energy of the trajectory of
/// that duration (the motion, then holding still at the end pose for what it leaves).
fn exact_profile(s: &OperationScaling, duration: f64) -> Result<(NuProfile, f64), ScalingError> {
    let (t0, max) = (s.dp.t0, s.dp.t0 * s.dp.grid.stretch);
    if !(duration.is_finite() && duration >= t0 * (1.0 - 1e-9) && duration <= max * (1.0 + 1e-9)) {
        return Err(dp::DpError::OutOfRange {
            duration,
            min: t0,
            max,
        }
        .into());
    }
    let (m, p) = s.exact_motion(duration)?;
    let timing = p.timing(&m);
    let (start, end) = s.holding_powers();
    let idle = (duration - p.duration).max(0.0);
    let energy = p.energy + start.min(end) * idle;
    let profile = NuProfile {
        tau: timing.tau,
        nu: timing.nu,
        t: timing.t,
        u: timing.u,
        duration: p.duration,
        wait: if start < end { idle } else { 0.0 },
        dp_energy: p.energy,
        path_energy: p.energy,
    };
    Ok((profile, energy))
}

/// The trajectory of `s` at `duration` with `strategy`, sampled every `period` seconds.
pub fn trace(
    s: &OperationScaling,
    duration: f64,
    strategy: Strategy,
    period: f64,
) -> Result<Traced, ScalingError> {
    let m = &s.dp;
    let (profile, dp_energy) = match strategy {
        Strategy::Dynamic if s.method() == EnergyMethod::Exact => exact_profile(s, duration)?,
        Strategy::Dynamic => {
            // The motion the energy function stands for (it may end early and hold), from the
            // run the function takes its value from there.
            let (motion, run, data, hold) = s.trace_run(duration);
            let p = dp::best_profile(run, &data, motion)?;
            let e = p.dp_energy + hold * (duration - p.duration).max(0.0);
            (p, e)
        }
        Strategy::Linear => {
            let max = m.t0 * m.grid.stretch;
            if !(duration.is_finite() && duration >= m.t0 * (1.0 - 1e-9)) {
                return Err(dp::DpError::OutOfRange {
                    duration,
                    min: m.t0,
                    max,
                }
                .into());
            }
            let p = m.linear_profile(duration);
            let e = p.dp_energy;
            (p, e)
        }
    };
    let timing = profile.timing();
    let dof = s.robot.dof();
    // A motion that ends early holds still at its end pose up to the requested duration (or
    // waits at its start pose first, `profile.wait`).
    let total = match strategy {
        Strategy::Dynamic => duration.max(profile.wait + profile.duration),
        Strategy::Linear => profile.duration,
    };
    let times = ticks(total, period);
    let mut motion = Sampled::default();
    let mut taus = Vec::with_capacity(times.len());
    let (mut q, mut dq0, mut ddq0) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    for &t in &times {
        let (tau, nu, u) = if t < profile.wait {
            (0.0, 0.0, 0.0)
        } else if t - profile.wait < profile.duration {
            timing.at(t - profile.wait)
        } else {
            (s.reference.t0, 0.0, 0.0)
        };
        let tau = tau.clamp(0.0, s.reference.t0);
        s.reference.eval(tau, &mut q, &mut dq0, &mut ddq0);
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
    let table = export::evaluate(&s.robot, motion, m.regen);
    let energy = table.energy.get(m.regen);
    let rel_diff = if dp_energy.abs() > 0.0 {
        (energy - dp_energy) / dp_energy.abs()
    } else {
        0.0
    };
    Ok(Traced {
        strategy,
        requested: duration,
        duration: total,
        profile: match strategy {
            Strategy::Dynamic => Some(profile.clone()),
            Strategy::Linear => None,
        },
        tau: taus,
        table,
        dp_energy,
        energy,
        rel_diff,
    })
}
