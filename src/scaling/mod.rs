//! Dynamic time scaling: energy functions E*(t_f) and energy-optimal trajectories.
//!
//! In: a motion operation's time-optimal reference q0(τ) (from [`crate::trajectory`]) and its
//! robot's dynamics and motors (from [`crate::dynamics`]). Out: [`EnergyCurves`] — the least
//! energy for every execution time from T0 to `stretch · T0`, with the linear-scaling and
//! no-scaling baselines — and, at any duration, the energy-optimal trajectory resampled at the
//! controller rate ([`trace`]).
//!
//! Two methods compute the dynamic function ([`Method`], the cell's `energy_method`):
//! - `exact` (the default): exact points of the convex formulation swept by a banded barrier
//!   method ([`exact::barrier`] on [`exact::model`]), within 0.07 % of the discretised
//!   optimum where the duration binds;
//! - `dp`: the paper's dynamic programme over (t, ν) ([`dp`], section II), one run for the
//!   whole curve; coarser (up to 1.5 % above the optimum under `bus` and `none`), and the
//!   choice for the paper's own method, its convergence study (`cellc study`), or a
//!   comparison against it.
//!
//! Pipeline per operation ([`OperationScaling::new`]): robot model → reference → path-projected
//! samples ([`projected`], inverse dynamics once per sample) → linear baseline
//! ([`dp::Linear`]) and the method's model → energy function; [`trace`] samples a scaling
//! through [`timing`], and [`exact::clarabel`] checks any value with a conic solver.

pub mod dp;
pub mod exact;
pub mod projected;
pub mod quad;
pub mod timing;
pub mod trace;

#[cfg(test)]
mod tests;

use std::borrow::Cow;

use rayon::prelude::*;

use crate::dynamics::{self, DynamicsError, RobotModel};
use crate::energy;
use crate::model::{Cell, DpGrid, EnergyMethod, OpId, OperationKind, Regeneration};
use crate::trajectory::{self, Reference, TrajectoryError};
use dp::{DpData, DpError, DpModel, Linear};
use exact::barrier::{Barrier, CurveOptions, CurvePoint};
use exact::{ExactModel, ExactOptions};
use projected::SampleError;
pub use projected::path_samples;

/// Energy functions of one motion operation on a common t_f grid.
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyCurves {
    /// Time-optimal duration T0, s.
    pub t0: f64,
    /// Durations t_f, s, increasing from T0 to stretch·T0.
    pub durations: Vec<f64>,
    /// Dynamic time scaling E*(t_f), J (`INFINITY` where infeasible).
    pub dynamic: Vec<f64>,
    /// Linear scaling: the energy of q0(t·T0/t_f), J.
    pub linear: Vec<f64>,
    /// No scaling: E(T0) plus holding power at the end pose for t_f − T0, J.
    pub none: Vec<f64>,
    /// Holding power at the end pose, W.
    pub hold_power_end: f64,
    /// Holding power at the start pose, W.
    pub hold_power_start: f64,
}

/// Why an operation's energy functions could not be computed. Span-free: the CLI places it
/// at the operation or its robot.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScalingError {
    /// The operation is not a motion.
    #[error("the operation is not a motion")]
    NotAMotion,
    /// The robot model could not be built.
    #[error(transparent)]
    Dynamics(DynamicsError),
    /// The reference trajectory could not be built.
    #[error(transparent)]
    Trajectory(TrajectoryError),
    /// Path samples failed.
    #[error(transparent)]
    Samples(#[from] SampleError),
    /// The DP failed.
    #[error(transparent)]
    Dp(#[from] DpError),
    /// The exact method failed.
    #[error(transparent)]
    Exact(#[from] exact::ExactError),
}

/// Everything the methods, the baselines and the traceback need for one operation.
#[derive(Debug, Clone)]
pub struct OperationScaling {
    /// The robot's dynamics and motors.
    pub robot: RobotModel,
    /// The time-optimal reference q0(τ).
    pub reference: Reference,
    /// Grid sizes and stretch (the DP's grid; the exact method uses N_τ and the stretch).
    grid: DpGrid,
    /// Regeneration model.
    regen: Regeneration,
    /// Linear scaling, the baseline of both methods.
    linear: Linear,
    /// How the dynamic energy function is computed, with what that needs.
    method: Method,
}

/// How the dynamic energy function of an operation is computed, with the model each method
/// needs.
#[derive(Debug, Clone)]
pub enum Method {
    /// The paper's DP: the whole range and the refinement runs near T0 (boxed: the runs hold
    /// their tables behind vectors, but the models' headers alone are large).
    Dp(Box<DpRuns>),
    /// The exact method: points of the convex formulation by the barrier method, on this model
    /// (default options).
    Exact(ExactModel),
}

/// The DP runs of one operation.
#[derive(Debug, Clone)]
pub struct DpRuns {
    /// The DP model of the whole range, T0 to stretch·T0 (the grid's run 0).
    pub whole: DpModel,
    /// The refinement runs near T0 (runs 1..=refine of [`DpGrid::level`]): ever shorter ranges
    /// with ever finer lateness steps, on the same path samples.
    pub fine: Vec<DpModel>,
}

impl DpRuns {
    /// Every run of `grid` on `samples`: the whole range first, then the refinement runs (one
    /// ν grid, so one cost table reused on each lateness grid).
    fn new(
        samples: &projected::PathSamples,
        grid: DpGrid,
        regen: Regeneration,
    ) -> Result<DpRuns, DpError> {
        let whole = DpModel::new(samples, grid, regen, dp::DEFAULT_FRAC_ROWS)?;
        let mut fine: Vec<DpModel> = Vec::with_capacity(grid.refine);
        for g in (1..=grid.refine).filter_map(|j| grid.level(j)) {
            let m = match fine.first().and_then(|f| f.with_lateness(g)) {
                Some(m) => m,
                None => DpModel::new(samples, g, regen, dp::DEFAULT_FRAC_ROWS)?,
            };
            fine.push(m);
        }
        Ok(DpRuns { whole, fine })
    }

    /// Every run: the whole range first, then the refinement runs.
    pub fn models(&self) -> impl Iterator<Item = &DpModel> {
        std::iter::once(&self.whole).chain(&self.fine)
    }

    /// The dynamic energy function of every run ([`dp::energy_function`]) merged: each run's
    /// t_f points above the next finer run's range, the finest run's all, and at each point the
    /// least value of the runs that cover it (interpolated linearly in t_f). Increasing
    /// durations.
    pub fn dynamic_curve(&self) -> (Vec<f64>, Vec<f64>) {
        merge_runs(&self.runs())
    }

    /// Every run's energy function `(durations, values)`, whole range first.
    fn runs(&self) -> Vec<(Vec<f64>, Vec<f64>)> {
        self.models()
            .map(|m| {
                let mut data = DpData::new(m);
                (m.durations(), dp::energy_function(m, &mut data, false))
            })
            .collect()
    }

    /// The run whose energy function is least at `duration` (the coarsest on ties), as used by
    /// [`dynamic_curve`](Self::dynamic_curve) — the whole-range run outside every refinement —
    /// with its layers kept for the traceback ([`dp::best_profile`]).
    pub fn run_at(&self, duration: f64) -> (&DpModel, DpData) {
        self.run_kept(&self.runs(), duration)
    }

    /// [`run_at`](Self::run_at) from the runs' energy functions at hand: only the chosen run
    /// is run again, with its layers kept.
    fn run_kept(&self, runs: &[(Vec<f64>, Vec<f64>)], duration: f64) -> (&DpModel, DpData) {
        let mut best: Option<(&DpModel, f64)> = None;
        for (m, (d, v)) in self.models().zip(runs) {
            if d.last().is_none_or(|&top| duration > top * (1.0 + 1e-12)) {
                continue;
            }
            let e = interp_at(d, v, duration);
            if best.is_none_or(|b| e < b.1) {
                best = Some((m, e));
            }
        }
        let m = best.map_or(&self.whole, |b| b.0);
        let mut data = DpData::new(m);
        dp::forward(m, &mut data, true);
        (m, data)
    }

    /// What a trace at `duration` needs, with every run computed once: the duration of the
    /// motion the energy function stands for (it may finish early and hold still at power
    /// `hold`, W; [`finish_then_hold`]) and the run its value comes from (layers kept).
    pub fn trace_run(&self, duration: f64, hold: f64) -> (f64, &DpModel, DpData) {
        let runs = self.runs();
        let (ts, vs) = merge_runs(&runs);
        let motion = motion_at(&ts, &vs, hold, duration);
        let (m, data) = self.run_kept(&runs, motion);
        (motion, m, data)
    }

    /// The duration of the motion that the energy function at `duration` stands for: `duration`
    /// itself, or a shorter one followed by holding still at power `hold` when that is cheaper
    /// ([`finish_then_hold`]).
    pub fn motion_duration(&self, duration: f64, hold: f64) -> f64 {
        let (ts, vs) = self.dynamic_curve();
        motion_at(&ts, &vs, hold, duration)
    }
}

impl OperationScaling {
    /// Builds the robot model, the reference and the model of the cell's `energy_method` for
    /// motion `op` with `grid`.
    pub fn new(cell: &Cell, op: OpId, grid: DpGrid) -> Result<OperationScaling, ScalingError> {
        Self::with_method(cell, op, grid, cell.settings.energy_method)
    }

    /// The same with `method` instead of the cell's `energy_method`.
    pub fn with_method(
        cell: &Cell,
        op: OpId,
        grid: DpGrid,
        method: EnergyMethod,
    ) -> Result<OperationScaling, ScalingError> {
        let operation = cell.operations.get(op.0).ok_or(ScalingError::NotAMotion)?;
        if !matches!(operation.kind, OperationKind::Move(_)) {
            return Err(ScalingError::NotAMotion);
        }
        DpModel::check_grid(&grid)?;
        let decl = cell
            .robots
            .get(operation.robot.0)
            .ok_or(ScalingError::NotAMotion)?;
        let robot = RobotModel::from_robot(decl).map_err(ScalingError::Dynamics)?;
        let reference =
            trajectory::reference(cell, op, &robot).map_err(ScalingError::Trajectory)?;
        Self::from_parts_with(robot, reference, grid, cell.settings.regeneration, method)
    }

    /// The same from a robot model and a reference already at hand, with the DP.
    pub fn from_parts(
        robot: RobotModel,
        reference: Reference,
        grid: DpGrid,
        regen: Regeneration,
    ) -> Result<OperationScaling, ScalingError> {
        Self::from_parts_with(robot, reference, grid, regen, EnergyMethod::Dp)
    }

    /// [`from_parts`](Self::from_parts) with `method`: the DP builds its runs, the exact
    /// method its model; both the linear baseline on the DP's path samples.
    pub fn from_parts_with(
        robot: RobotModel,
        reference: Reference,
        grid: DpGrid,
        regen: Regeneration,
        method: EnergyMethod,
    ) -> Result<OperationScaling, ScalingError> {
        let samples = path_samples(&robot, &reference, grid.n_tau, dp::DEFAULT_SUB)?;
        DpModel::check_grid(&grid)?;
        let (linear, method) = match method {
            EnergyMethod::Dp => {
                let runs = DpRuns::new(&samples, grid, regen)?;
                (runs.whole.linear().clone(), Method::Dp(Box::new(runs)))
            }
            EnergyMethod::Exact => {
                let hold = holding_powers(&robot, &reference);
                let m = ExactModel::new(
                    &robot,
                    &reference,
                    (grid.n_tau, regen),
                    hold,
                    &ExactOptions::default(),
                )?;
                (Linear::new(&samples, regen)?, Method::Exact(m))
            }
        };
        Ok(OperationScaling {
            robot,
            reference,
            grid,
            regen,
            linear,
            method,
        })
    }

    /// Which method computes the dynamic energy function.
    pub fn method(&self) -> EnergyMethod {
        match self.method {
            Method::Dp(_) => EnergyMethod::Dp,
            Method::Exact(_) => EnergyMethod::Exact,
        }
    }

    /// The DP runs, when the DP is the method.
    pub fn dp(&self) -> Option<&DpRuns> {
        match &self.method {
            Method::Dp(r) => Some(r),
            Method::Exact(_) => None,
        }
    }

    /// Switches to the exact method (the linear baseline stays).
    pub fn use_exact(&mut self) -> Result<(), ScalingError> {
        if let Method::Dp(_) = self.method {
            let m = self.exact_model(&ExactOptions::default())?;
            self.method = Method::Exact(m);
        }
        Ok(())
    }

    /// The exact model of this operation with `opts` (the Clarabel check builds its own).
    pub fn exact_model(&self, opts: &ExactOptions) -> Result<ExactModel, exact::ExactError> {
        ExactModel::new(
            &self.robot,
            &self.reference,
            (self.grid.n_tau, self.regen),
            self.holding_powers(),
            opts,
        )
    }

    /// T0, s.
    pub fn t0(&self) -> f64 {
        self.reference.t0
    }

    /// The grid (sizes and stretch).
    pub fn grid(&self) -> DpGrid {
        self.grid
    }

    /// The longest duration, s: stretch·T0.
    pub fn max_duration(&self) -> f64 {
        self.grid.stretch * self.t0()
    }

    /// Regeneration model.
    pub fn regen(&self) -> Regeneration {
        self.regen
    }

    /// Linear scaling (the baseline).
    pub fn linear(&self) -> &Linear {
        &self.linear
    }

    /// What the exact method's function pays for the time a motion leaves: holding still at
    /// the start pose first or at the end pose after, whichever is cheaper, W
    /// ([`trace::trace`] waits at the start where that is the start pose).
    pub fn idle_power(&self) -> f64 {
        let (start, end) = self.holding_powers();
        start.min(end)
    }

    /// Holding power at the reference's start and end poses, W.
    pub fn holding_powers(&self) -> (f64, f64) {
        holding_powers(&self.robot, &self.reference)
    }

    /// The energy functions by the method: for the DP every run
    /// ([`DpRuns::dynamic_curve`]), each duration allowed to finish early and hold still at
    /// the end pose ([`finish_then_hold`]); for the exact method its points
    /// ([`exact_points`](Self::exact_points)), then the last motion and holding still up to
    /// stretch·T0, and at every duration the least of the motion there and a shorter one with
    /// the rest held still ([`idle_power`](Self::idle_power)). The baselines on the same
    /// durations.
    pub fn curves(&self) -> Result<EnergyCurves, ScalingError> {
        let runs = match &self.method {
            Method::Dp(runs) => runs,
            Method::Exact(m) => return self.exact_curves(m),
        };
        let (durations, dynamic) = runs.dynamic_curve();
        let (dynamic, _) = finish_then_hold(&durations, &dynamic, self.holding_powers().1);
        Ok(self.curves_from(durations, dynamic))
    }

    /// [`curves`](Self::curves) of the exact method on `m`.
    fn exact_curves(&self, m: &ExactModel) -> Result<EnergyCurves, ScalingError> {
        let pts = self.points_on(m)?;
        let mut durations: Vec<f64> = pts.iter().map(|p| p.duration).collect();
        let mut dynamic: Vec<f64> = pts.iter().map(|p| p.energy).collect();
        let top = self.max_duration();
        let hold = self.idle_power();
        if let (Some(&t), Some(&e)) = (durations.last(), dynamic.last())
            && t < top * (1.0 - 1e-12)
        {
            durations.push(top);
            dynamic.push(e + hold * (top - t));
        }
        // The points' chord, also on a grid for the baselines: linear scaling's energy is
        // exact at every duration, and its own curve needs more points than the exact one.
        let grid = with_baseline_grid(&durations, self.t0(), top);
        let chord: Vec<f64> = grid
            .iter()
            .map(|&t| interp_at(&durations, &dynamic, t))
            .collect();
        let (dynamic, _) = finish_then_hold(&grid, &chord, hold);
        Ok(self.curves_from(grid, dynamic))
    }

    /// The exact method's model: the method's own, or one built with default options when the
    /// DP is the method.
    fn exact_or_built(&self) -> Result<Cow<'_, ExactModel>, ScalingError> {
        match &self.method {
            Method::Exact(m) => Ok(Cow::Borrowed(m)),
            Method::Dp(_) => Ok(Cow::Owned(self.exact_model(&ExactOptions::default())?)),
        }
    }

    /// The exact method's points (`scaling::exact::barrier`) from T0 to the duration where
    /// slowing down stops saving energy or to stretch·T0 (the last point then exactly there),
    /// with the model they were computed on.
    pub fn exact_points(&self) -> Result<(Cow<'_, ExactModel>, Vec<CurvePoint>), ScalingError> {
        let m = self.exact_or_built()?;
        let pts = self.points_on(&m)?;
        Ok((m, pts))
    }

    /// The points of [`exact_points`](Self::exact_points) on `m`.
    fn points_on(&self, m: &ExactModel) -> Result<Vec<CurvePoint>, ScalingError> {
        let top = self.max_duration();
        let opts = CurveOptions {
            stretch: self.grid.stretch,
            ..CurveOptions::default()
        };
        let mut b = Barrier::new(m);
        let mut pts = b.curve(&opts)?;
        if pts.last().is_some_and(|p| p.duration > top) {
            let end = b.at_most(top, &pts)?;
            pts.retain(|p| p.duration < end.duration);
            pts.push(end);
        }
        Ok(pts)
    }

    /// The exact method's motion for duration `duration`: the optimum with duration at most
    /// `duration` (shorter only where that and holding still for the rest is cheaper,
    /// [`idle_power`](Self::idle_power); the trajectory then holds still, at the start first or
    /// at the end after).
    pub fn exact_motion(
        &self,
        duration: f64,
    ) -> Result<(Cow<'_, ExactModel>, CurvePoint), ScalingError> {
        let (m, pts) = self.exact_points()?;
        let ts: Vec<f64> = pts.iter().map(|p| p.duration).collect();
        let es: Vec<f64> = pts.iter().map(|p| p.energy).collect();
        let motion = motion_at(&ts, &es, self.idle_power(), duration);
        let p = Barrier::new(&m).at_most(motion, &pts)?;
        Ok((m, p))
    }

    /// The baselines around a dynamic energy function at `durations`.
    pub fn curves_from(&self, durations: Vec<f64>, dynamic: Vec<f64>) -> EnergyCurves {
        let t0 = self.t0();
        let (hold_start, hold_end) = self.holding_powers();
        let nus: Vec<f64> = durations.iter().map(|&tf| (t0 / tf).min(1.0)).collect();
        let linear = self.linear.energies(&nus);
        let e0 = self.linear.energy(1.0);
        let none = durations
            .iter()
            .map(|&tf| e0 + hold_end * (tf - t0))
            .collect();
        EnergyCurves {
            t0,
            durations,
            dynamic,
            linear,
            none,
            hold_power_end: hold_end,
            hold_power_start: hold_start,
        }
    }
}

/// Holding power of `robot` at the start and end poses of `reference`, W.
pub fn holding_powers(robot: &RobotModel, reference: &Reference) -> (f64, f64) {
    let dof = robot.dof();
    let mut data = dynamics::Data::new(robot);
    let (mut q, mut dq, mut ddq) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    reference.eval(0.0, &mut q, &mut dq, &mut ddq);
    let start = energy::holding_power(robot, &mut data, &q);
    reference.eval(reference.t0, &mut q, &mut dq, &mut ddq);
    let end = energy::holding_power(robot, &mut data, &q);
    (start, end)
}

/// The energy function of a motion that may finish early and then hold still at its end pose
/// with power `hold` (W) — what the scheduler charges for the idle time after an operation:
/// `E'(t_f) = min(E(t_f), min over t_j < t_f of E(t_j) + hold · (t_f − t_j))`, and per point the
/// duration of the motion it stands for. Where slowing down costs more than holding still (long
/// durations, `docs/scaling.md`) the motion ends early; elsewhere `E' = E`. Increasing
/// `durations`; `INFINITY` stays where nothing earlier is feasible.
pub fn finish_then_hold(durations: &[f64], values: &[f64], hold: f64) -> (Vec<f64>, Vec<f64>) {
    let mut out = Vec::with_capacity(values.len());
    let mut motion = Vec::with_capacity(values.len());
    let mut best: Option<(f64, f64)> = None; // (E(t_j) − hold·t_j, t_j)
    for (&t, &v) in durations.iter().zip(values) {
        let early = best.map(|(c, tj)| (c + hold * t, tj));
        match early {
            Some((e, tj)) if e < v => {
                out.push(e);
                motion.push(tj);
            }
            _ => {
                out.push(v);
                motion.push(t);
            }
        }
        if v.is_finite() && best.is_none_or(|(c, _)| v - hold * t < c) {
            best = Some((v - hold * t, t));
        }
    }
    (out, motion)
}

/// The motion duration of [`finish_then_hold`] at any `duration` (not only a point of
/// `durations`): the same scan over the points up to it, with `duration` itself last.
fn motion_at(durations: &[f64], values: &[f64], hold: f64, duration: f64) -> f64 {
    let i = durations.partition_point(|&t| t <= duration * (1.0 + 1e-12));
    let mut ts = durations[..i].to_vec();
    let mut vs = values[..i].to_vec();
    ts.push(duration);
    vs.push(interp_at(durations, values, duration));
    let (_, motion) = finish_then_hold(&ts, &vs, hold);
    motion.last().copied().unwrap_or(duration)
}

/// Points uniform in ν = T0/t_f between T0 and `top`, for the linear baseline.
const BASELINE_POINTS: usize = 128;

/// `durations` (increasing) merged with [`BASELINE_POINTS`] durations uniform in ν = T0/t_f from
/// `t0` to `top`; a grid point within 1e-9 (relative) of a duration is left out.
fn with_baseline_grid(durations: &[f64], t0: f64, top: f64) -> Vec<f64> {
    let n = BASELINE_POINTS as f64;
    let (nu0, nu1) = (1.0, t0 / top);
    let mut all: Vec<f64> = durations.to_vec();
    all.extend((1..BASELINE_POINTS).map(|k| t0 / (nu0 + (nu1 - nu0) * k as f64 / n)));
    all.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::with_capacity(all.len());
    for t in all {
        if out.last().is_none_or(|&l| t > l * (1.0 + 1e-9)) {
            out.push(t);
        }
    }
    out
}

/// `values` at `t` on increasing `durations`, linear in between; `INFINITY` outside or next to
/// an infeasible point.
pub fn interp_at(durations: &[f64], values: &[f64], t: f64) -> f64 {
    let (Some(&first), Some(&last)) = (durations.first(), durations.last()) else {
        return f64::INFINITY;
    };
    let tol = 1e-12 * (1.0 + last.abs());
    if t < first - tol || t > last + tol {
        return f64::INFINITY;
    }
    let i = durations.partition_point(|&x| x <= t).saturating_sub(1);
    let (Some(&ti), Some(&vi)) = (durations.get(i), values.get(i)) else {
        return f64::INFINITY;
    };
    match (durations.get(i + 1), values.get(i + 1)) {
        (Some(&tj), Some(&vj)) if t > ti => {
            let w = (t - ti) / (tj - ti);
            (1.0 - w) * vi + w * vj
        }
        _ => vi,
    }
}

/// Merges runs `(durations, values)`, each covering a shorter range from the same T0 than the
/// one before (see [`OperationScaling::dynamic_curve`]).
fn merge_runs(runs: &[(Vec<f64>, Vec<f64>)]) -> (Vec<f64>, Vec<f64>) {
    let mut ts = Vec::new();
    for (j, (d, _)) in runs.iter().enumerate().rev() {
        let below = runs
            .get(j + 1)
            .and_then(|(f, _)| f.last().copied())
            .unwrap_or(f64::NEG_INFINITY);
        let from = ts.last().copied().unwrap_or(below).max(below);
        let from = if from.is_finite() {
            from + 1e-12 * from.abs()
        } else {
            from
        };
        ts.extend(d.iter().copied().filter(|&t| t > from));
    }
    let vs = ts
        .iter()
        .map(|&t| {
            runs.iter()
                .map(|(d, v)| interp_at(d, v, t))
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    (ts, vs)
}

/// Energy functions of every motion operation of `cell` (`None` for holds and given energy
/// functions), computed in parallel with rayon; `progress` is called once per finished motion
/// (from rayon's threads). The first failing operation in declaration order is returned with its
/// error.
pub fn cell_energy(
    cell: &Cell,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Option<EnergyCurves>>, (OpId, ScalingError)> {
    cell_energy_with(cell, cell.settings.dp, progress)
}

/// [`cell_energy`] with an explicit DP grid.
pub fn cell_energy_with(
    cell: &Cell,
    grid: DpGrid,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Option<EnergyCurves>>, (OpId, ScalingError)> {
    let results: Vec<Result<Option<EnergyCurves>, ScalingError>> = (0..cell.operations.len())
        .into_par_iter()
        .map(|i| {
            let op = &cell.operations[i];
            if !matches!(op.kind, OperationKind::Move(_)) {
                return Ok(None);
            }
            let s = OperationScaling::new(cell, OpId(i), grid)?;
            let c = s.curves()?;
            progress();
            Ok(Some(c))
        })
        .collect();
    results
        .into_iter()
        .enumerate()
        .map(|(i, r)| r.map_err(|e| (OpId(i), e)))
        .collect()
}

impl ScalingError {
    /// The error as a diagnostic at the operation `op` of `cell` (at its robot for errors of the
    /// robot model): these errors carry no span, so they are placed here against the cell.
    pub fn diagnostic(&self, cell: &Cell, op: OpId) -> crate::diagnostic::Diagnostic {
        let operation = cell.operations.get(op.0);
        let name = operation.map_or_else(|| format!("#{}", op.0), |o| o.qualified_name());
        match self {
            ScalingError::Trajectory(e) => e.diagnostic(cell, op),
            ScalingError::Dynamics(e) => {
                let span = operation
                    .and_then(|o| cell.robots.get(o.robot.0))
                    .map(|r| r.span)
                    .unwrap_or_default();
                crate::diagnostic::Diagnostic::error(e.to_string(), span)
            }
            other => crate::diagnostic::Diagnostic::error(
                format!("energy function of `{name}`: {other}"),
                operation.map(|o| o.span).unwrap_or_default(),
            ),
        }
    }
}
