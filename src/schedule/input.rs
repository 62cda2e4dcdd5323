//! What the scheduler needs to know about each operation: its energy as a function of duration,
//! its duration range and the holding power while the robot waits after it.
//!
//! In: a [`Cell`], the scaling strategy and, for motion operations, their energy curves from the
//! DP ([`MotionCurves`], that is `scaling::EnergyCurves`). Out: [`Inputs`], one
//! [`OpInput`] per operation and a home holding power per robot.
//!
//! Holding power while idle (CONTRACTS.md): after an operation inside a task the robot waits at
//! that operation's end pose (`hold_power_end` of a motion; a `hold` step keeps the pose it was
//! entered with; an operation with a given energy function has no pose, so 0 W); between tasks
//! and at the cycle end it waits at home (`hold_power_start` of a task's first motion, which starts
//! at home, else `hold_power_end` of a task's last motion, which ends there, else the holding
//! power at its home pose from its model, else 0 W). An operation's `idle P (MODE P, …)` clause
//! gives the power at its end pose, and its modes' powers there, as data instead; the same
//! clause in a robot's body gives them at home.

use crate::model::{Cell, EnergyFunction, IdlePower, OpId, OperationKind, RobotId, Scaling};

use super::ScheduleError;

/// Energy curves of one motion operation on a grid of durations, from the DP:
/// `f64::INFINITY` where a duration is infeasible.
pub type MotionCurves = crate::scaling::EnergyCurves;

/// The energy of one operation against its duration, as the scheduler sees it.
#[derive(Debug, Clone, PartialEq)]
pub enum OpEnergy {
    /// A fixed duration with a fixed energy (a `hold` step, or any operation under scaling
    /// `none`, which runs at T0).
    Fixed {
        /// Duration, s.
        duration: f64,
        /// Energy, J.
        energy: f64,
    },
    /// A function given in the file (table or polynomial).
    Given(EnergyFunction),
    /// Samples `(d_i, E_i)` from the DP, linear in between.
    Grid(Vec<(f64, f64)>),
}

impl OpEnergy {
    /// The true energy at duration `d` (clamped to the domain), J.
    pub fn eval(&self, d: f64) -> f64 {
        match self {
            OpEnergy::Fixed { energy, .. } => *energy,
            OpEnergy::Given(f) => f.eval(d),
            OpEnergy::Grid(pts) => crate::model::table_eval(pts, d),
        }
    }
}

/// One operation's scheduling data.
#[derive(Debug, Clone, PartialEq)]
pub struct OpInput {
    /// Energy against duration.
    pub energy: OpEnergy,
    /// Shortest allowed duration (T0 and the operation's own bound), s.
    pub min: f64,
    /// Longest allowed duration, s.
    pub max: f64,
    /// Holding power while waiting after this operation inside its task, W.
    pub hold_power_end: f64,
    /// Power of each of the robot's power-saving modes while waiting there, W, indexed like
    /// `Robot::modes`: the mode's own power unless the operation's `idle` clause gives one.
    pub mode_power: Vec<f64>,
}

/// Everything the scheduler needs besides the cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Inputs {
    /// One entry per operation, indexed like [`Cell::operations`].
    pub ops: Vec<OpInput>,
    /// Holding power at each robot's home pose, W, indexed like [`Cell::robots`].
    pub home_power: Vec<f64>,
    /// Power of each robot's power-saving modes at home, W, indexed like [`Cell::robots`], then
    /// like `Robot::modes`.
    pub home_mode_power: Vec<Vec<f64>>,
    /// The scaling the inputs were built for.
    pub scaling: Scaling,
}

impl Inputs {
    /// Builds the inputs. `curves[i]` must be `Some` for every motion operation `i` (the DP's
    /// output); it is ignored for `hold` and given-energy operations. Errors name the operation.
    pub fn from_cell(
        cell: &Cell,
        curves: &[Option<MotionCurves>],
        scaling: Scaling,
    ) -> Result<Inputs, ScheduleError> {
        let mut ops = (cell.operations.iter().enumerate())
            .map(|(i, op)| op_input(cell, curves, scaling, OpId(i), op))
            .collect::<Result<Vec<_>, _>>()?;
        let mut home_power = home_powers(cell, curves)?;
        let mut home_mode_power = Vec::with_capacity(cell.robots.len());
        for (robot, hp) in cell.robots.iter().zip(&mut home_power) {
            let (given, modes) = pose_powers(robot, robot.idle.as_ref());
            *hp = given.unwrap_or(*hp);
            home_mode_power.push(modes);
        }
        keep_hold_poses(cell, &mut ops, &home_power);
        // Scaling `none`: every variable duration is fixed at its shortest (T0).
        if scaling == Scaling::None {
            for inp in &mut ops {
                if !matches!(inp.energy, OpEnergy::Fixed { .. }) {
                    let e = inp.energy.eval(inp.min);
                    inp.energy = OpEnergy::Fixed {
                        duration: inp.min,
                        energy: e,
                    };
                    inp.max = inp.min;
                }
            }
        }
        Ok(Inputs {
            ops,
            home_power,
            home_mode_power,
            scaling,
        })
    }
}

/// One operation's energy, duration range and power at its end pose (NaN for a `hold`: the
/// pose it is entered with, filled by [`keep_hold_poses`]).
fn op_input(
    cell: &Cell,
    curves: &[Option<MotionCurves>],
    scaling: Scaling,
    id: OpId,
    op: &crate::model::Operation,
) -> Result<OpInput, ScheduleError> {
    let (lo_b, hi_b) = (
        op.duration.min.unwrap_or(0.0),
        op.duration.max.unwrap_or(f64::INFINITY),
    );
    let checked = |min: f64, max: f64| {
        let ok = min.is_finite() && max.is_finite() && min <= max;
        if ok {
            Ok((min, max))
        } else {
            Err(ScheduleError::EmptyDuration { op: id, min, max })
        }
    };
    let (energy, (min, max), hold_end) = match &op.kind {
        OperationKind::Hold {
            duration,
            longest,
            power,
        } if longest > duration => (
            OpEnergy::Given(EnergyFunction::Polynomial {
                terms: vec![(1, *power)],
                min: *duration,
                max: *longest,
            }),
            checked(duration.max(lo_b), longest.min(hi_b))?,
            f64::NAN,
        ),
        OperationKind::Hold {
            duration, power, ..
        } => (
            OpEnergy::Fixed {
                duration: *duration,
                energy: duration * power,
            },
            (*duration, *duration),
            f64::NAN,
        ),
        OperationKind::Given(f) => {
            let (lo, hi) = f.domain();
            let range = checked(lo.max(lo_b), hi.min(hi_b))?;
            (OpEnergy::Given(f.clone()), range, 0.0)
        }
        OperationKind::Move(_) => {
            let Some(Some(c)) = curves.get(id.0) else {
                return Err(ScheduleError::MissingCurves { op: id });
            };
            let pts = motion_points(c, scaling, lo_b, hi_b);
            let (Some(first), Some(last)) = (pts.first(), pts.last()) else {
                return Err(ScheduleError::EmptyDuration {
                    op: id,
                    min: lo_b.max(c.t0),
                    max: hi_b,
                });
            };
            let range = (first.0, last.0);
            (OpEnergy::Grid(pts), range, c.hold_power_end)
        }
    };
    let robot = cell.robots.get(op.robot.0);
    let (given, mode_power) = match robot {
        Some(r) => pose_powers(r, op.idle.as_ref()),
        None => (None, Vec::new()),
    };
    Ok(OpInput {
        energy,
        min,
        max,
        hold_power_end: given.unwrap_or(hold_end),
        mode_power,
    })
}

/// The finite points of a motion's curve under `scaling` within the duration bounds.
fn motion_points(c: &MotionCurves, scaling: Scaling, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let values = match scaling {
        Scaling::Dynamic => &c.dynamic,
        Scaling::Linear => &c.linear,
        Scaling::None => &c.none,
    };
    (c.durations.iter().zip(values))
        .filter(|(d, e)| d.is_finite() && e.is_finite())
        .map(|(&d, &e)| (d, e))
        .filter(|&(d, _)| d >= lo - 1e-12 && d <= hi + 1e-12)
        .collect()
}

/// The power at a pose given by an `idle` clause, if any, and the robot's modes' powers there
/// (each mode's own unless the clause gives one).
fn pose_powers(robot: &crate::model::Robot, idle: Option<&IdlePower>) -> (Option<f64>, Vec<f64>) {
    let mut modes: Vec<f64> = robot.modes.iter().map(|m| m.power).collect();
    for &(m, w) in idle.map_or(&[][..], |i| &i.modes[..]) {
        if let Some(p) = modes.get_mut(m) {
            *p = w;
        }
    }
    (idle.map(|i| i.power), modes)
}

/// Each robot's holding power at home from its motions: the start of a task's first motion,
/// else the end of a task's last one, else its model at its home pose, else 0 W.
fn home_powers(cell: &Cell, curves: &[Option<MotionCurves>]) -> Result<Vec<f64>, ScheduleError> {
    let curve = |o: Option<&OpId>| {
        o.and_then(|o| curves.get(o.0))
            .and_then(|c| c.as_ref())
            .filter(|_| is_move(cell, o))
    };
    (0..cell.robots.len())
        .map(|r| {
            let mut found = None;
            for task in cell.tasks.iter().filter(|t| t.robot.0 == r) {
                if let Some(c) = curve(task.ops.first()) {
                    found = Some(c.hold_power_start);
                    break;
                }
                if let Some(c) = curve(task.ops.last()) {
                    found.get_or_insert(c.hold_power_end);
                }
            }
            match found {
                Some(p) => Ok(p),
                None => home_holding_power(cell, RobotId(r)),
            }
        })
        .collect()
}

/// A `hold` step without an `idle` clause keeps the pose it was entered with, and its modes'
/// powers there; what is still unknown (nothing before it) is 0 W.
fn keep_hold_poses(cell: &Cell, ops: &mut [OpInput], home_power: &[f64]) {
    for task in &cell.tasks {
        let mut pose_power = home_power.get(task.robot.0).copied().unwrap_or(0.0);
        let mut pose_modes: Option<Vec<f64>> = None;
        for o in &task.ops {
            if let Some(inp) = ops.get_mut(o.0) {
                if inp.hold_power_end.is_nan() {
                    inp.hold_power_end = pose_power;
                    if let Some(m) = &pose_modes {
                        inp.mode_power.clone_from(m);
                    }
                }
                pose_power = inp.hold_power_end;
                pose_modes = Some(inp.mode_power.clone());
            }
        }
    }
    for inp in ops {
        if inp.hold_power_end.is_nan() {
            inp.hold_power_end = 0.0;
        }
    }
}

fn is_move(cell: &Cell, op: Option<&OpId>) -> bool {
    op.and_then(|o| cell.operations.get(o.0))
        .is_some_and(|o| matches!(o.kind, OperationKind::Move(_)))
}

/// The holding power of a robot at its home pose, W, for a robot none of whose tasks starts or
/// ends with a motion (docs/language.md: a standing robot draws its holding power); 0 W without
/// a home pose. A robot whose model cannot be built, or whose holding power at home is not
/// finite, is an error: the idle energy would otherwise be silently wrong.
fn home_holding_power(cell: &Cell, r: RobotId) -> Result<f64, ScheduleError> {
    let robot = &cell.robots[r.0];
    let Some(home) = &robot.home else {
        return Ok(0.0);
    };
    let fail = |message: String| ScheduleError::RobotModel { robot: r, message };
    let m = crate::dynamics::RobotModel::from_robot(robot).map_err(|e| fail(e.to_string()))?;
    if home.len() != m.dof() {
        return Err(fail(format!(
            "its home pose has {} joints, its model {}",
            home.len(),
            m.dof()
        )));
    }
    let mut data = crate::dynamics::Data::new(&m);
    let p = crate::energy::holding_power(&m, &mut data, home);
    if p.is_finite() {
        Ok(p)
    } else {
        Err(fail("its holding power at home is not finite".into()))
    }
}
