//! Traceback: the energy-optimal trajectory at one duration, resampled at the controller rate,
//! with its energy recomputed independently.
//!
//! In: an [`OperationScaling`], a duration t_f in `[T0, stretch·T0]`, a strategy (the method's
//! dynamic scaling, or linear) and a sampling period; or a Clarabel solution
//! ([`solution`]). Out: [`Traced`] — τ(t), q, q', q'' at every controller tick (the last
//! sample exactly at t_f), joint torques and power from RNEA and the motor model
//! ([`super::timing::resample`], not the methods' coefficient tables), the energy of those
//! samples by the trapezoidal rule, and its relative difference to the energy the method
//! predicts.

use super::dp::{self, NuProfile};
use super::exact::ExactSolution;
use super::timing::{self, Timing};
use super::{Method, OperationScaling, ScalingError};
use crate::trajectory::export::Table;

/// How the reference is stretched to the new duration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// Energy-optimal τ(t) from the operation's method (the DP or the exact method).
    Dynamic,
    /// τ = t · T0 / t_f.
    Linear,
    /// The exact optimum of one duration from the conic solver ([`solution`]).
    Clarabel,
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
    /// The method's ν profile (dynamic strategy only).
    pub profile: Option<NuProfile>,
    /// τ at every sample, s.
    pub tau: Vec<f64>,
    /// Samples, torques and power (through RNEA and eq. 7).
    pub table: Table,
    /// Energy the method predicts (E*(t_f), the linear baseline, or the conic optimum), J.
    pub predicted: f64,
    /// Energy of the resampled trajectory under the cell's regeneration model, J.
    pub energy: f64,
    /// `(energy − predicted) / predicted`.
    pub rel_diff: f64,
}

/// The error for a duration outside `[T0, stretch·T0]` (or below T0 only, for linear scaling).
fn out_of_range(s: &OperationScaling, duration: f64) -> ScalingError {
    dp::DpError::OutOfRange {
        duration,
        min: s.t0(),
        max: s.max_duration(),
    }
    .into()
}

/// The exact method's motion at `duration` as a profile, and the energy of the trajectory of
/// that duration (the motion, then holding still at the end pose for what it leaves).
fn exact_profile(s: &OperationScaling, duration: f64) -> Result<(NuProfile, f64), ScalingError> {
    let (t0, max) = (s.t0(), s.max_duration());
    if !(duration.is_finite() && duration >= t0 * (1.0 - 1e-9) && duration <= max * (1.0 + 1e-9)) {
        return Err(out_of_range(s, duration));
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

/// The profile of `strategy` at `duration` and the energy predicted for a trajectory of that
/// duration.
fn profile(
    s: &OperationScaling,
    duration: f64,
    strategy: Strategy,
) -> Result<(NuProfile, f64), ScalingError> {
    match (strategy, &s.method) {
        (Strategy::Dynamic, Method::Exact(_)) => exact_profile(s, duration),
        (Strategy::Dynamic, Method::Dp(runs)) => {
            // The motion the energy function stands for (it may end early and hold), from the
            // run the function takes its value from there.
            let hold = s.holding_powers().1;
            let (motion, run, data) = runs.trace_run(duration, hold);
            let p = dp::best_profile(run, &data, motion)?;
            let e = p.dp_energy + hold * (duration - p.duration).max(0.0);
            Ok((p, e))
        }
        (Strategy::Linear | Strategy::Clarabel, _) => {
            if !(duration.is_finite() && duration >= s.t0() * (1.0 - 1e-9)) {
                return Err(out_of_range(s, duration));
            }
            let p = s.linear().profile(duration);
            let e = p.dp_energy;
            Ok((p, e))
        }
    }
}

/// The trajectory of `s` at `duration` with `strategy`, sampled every `period` seconds
/// (`Strategy::Clarabel` is traced by [`solution`]; here it stands for linear scaling).
pub fn trace(
    s: &OperationScaling,
    duration: f64,
    strategy: Strategy,
    period: f64,
) -> Result<Traced, ScalingError> {
    let (profile, predicted) = profile(s, duration, strategy)?;
    let timing = profile.timing();
    // A motion that ends early holds still at its end pose up to the requested duration (or
    // waits at its start pose first, `profile.wait`).
    let total = match strategy {
        Strategy::Dynamic => duration.max(profile.wait + profile.duration),
        Strategy::Linear | Strategy::Clarabel => profile.duration,
    };
    let t0 = s.reference.t0;
    let (wait, motion) = (profile.wait, profile.duration);
    let times = timing::ticks(total, period);
    let r = timing::resample(&s.robot, &s.reference, s.regen(), &times, |t| {
        if t < wait {
            (0.0, 0.0, 0.0)
        } else if t - wait < motion {
            timing.at(t - wait)
        } else {
            (t0, 0.0, 0.0)
        }
    });
    let energy = r.table.energy.get(s.regen());
    Ok(Traced {
        strategy,
        requested: duration,
        duration: total,
        profile: match strategy {
            Strategy::Dynamic => Some(profile),
            Strategy::Linear | Strategy::Clarabel => None,
        },
        tau: r.tau,
        table: r.table,
        predicted,
        energy,
        rel_diff: timing::rel_diff(energy, predicted),
    })
}

/// The trajectory of Clarabel's solution `sol` of duration t_f, sampled every `period`
/// seconds, the last sample at t_f: the motion, then rest at the end pose when the motion is
/// shorter than t_f.
pub fn solution(s: &OperationScaling, sol: &ExactSolution, period: f64) -> Traced {
    let t0 = s.reference.t0;
    let timing: &Timing = &sol.timing;
    let times = timing::ticks(sol.limit, period);
    let r = timing::resample(&s.robot, &s.reference, s.regen(), &times, |t| {
        if t > 0.0 && t < sol.motion_duration {
            timing.at(t)
        } else if t <= 0.0 {
            (0.0, 0.0, 0.0)
        } else {
            (t0, 0.0, 0.0)
        }
    });
    let energy = r.table.energy.get(s.regen());
    Traced {
        strategy: Strategy::Clarabel,
        requested: sol.limit,
        duration: sol.limit,
        profile: None,
        tau: r.tau,
        table: r.table,
        predicted: sol.energy,
        energy,
        rel_diff: timing::rel_diff(energy, sol.energy),
    }
}
