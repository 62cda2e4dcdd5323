//! Time-optimal reference trajectories q0(τ), one per motion operation.
//!
//! In: a motion [`Operation`](crate::model::Operation) of a [`Cell`] and its robot's
//! [`RobotModel`]. Out: a [`Reference`] — the time-optimal trajectory, `τ` being its own time
//! from 0 to `T0` — sampled (`τ`, `q0`, `dq0/dτ`, `d²q0/dτ²`) and evaluable anywhere.
//!
//! Two sources (see `docs/trajectory.md`):
//! * **Waypoints** ([`Path::Waypoints`]): a C² not-a-knot cubic spline through them in joint
//!   space, knots at the normalised cumulative chord length ([`spline`]), parametrized in time
//!   under the joints' velocity, acceleration and torque limits by reachability analysis
//!   ([`toppra`], rows from [`constraints`]), at rest at both ends, on
//!   `Settings::topp_points` grid points.
//! * **Samples** ([`Path::Samples`]): a CSV file `t, q1..qn` taken as time-optimal
//!   ([`sampled`]); derivatives from the not-a-knot spline through the samples in time.
//!
//! [`export`] samples a trajectory at the controller rate and writes the CSV of
//! `cellc trajectory` (and of the energy-optimal variants, which reuse it).
//!
//! Errors are span-free [`TrajectoryError`]s that name the operation, the joint and the path
//! position; [`TrajectoryError::diagnostic`] attaches the operation's (or waypoint's) span.

pub mod constraints;
pub mod export;
pub mod sampled;
pub mod spline;
pub mod toppra;

mod tests;

use std::fmt;

use crate::diagnostic::Diagnostic;
use crate::dynamics::{self, RobotModel};
use crate::model::{Cell, OpId, OperationKind, Path};

use constraints::{JointBounds, PathSamples, Viscous};
use spline::{CubicSpline, SplineError};
use toppra::{Problem, Profile, ToppError, Workspace};

/// The time-optimal reference of one operation: `tau` is its time, `0..=t0`.
#[derive(Debug, Clone)]
pub struct Reference {
    /// Time-optimal duration T0, s.
    pub t0: f64,
    /// Sample times, strictly increasing from 0 to `t0`, s.
    pub tau: Vec<f64>,
    /// `q0(tau_k)`, one joint vector per sample.
    pub q: Vec<Vec<f64>>,
    /// `dq0/dtau` per sample.
    pub dq: Vec<Vec<f64>>,
    /// `d²q0/dtau²` per sample.
    pub ddq: Vec<Vec<f64>>,
    /// How to evaluate between samples.
    interp: Interp,
}

#[derive(Debug, Clone)]
enum Interp {
    /// A geometric path `q(s)` and a time parametrization `s(tau)` (TOPP-RA).
    Path {
        spline: CubicSpline,
        profile: Profile,
    },
    /// A spline in time directly (imported samples), knots at `tau`.
    Time { spline: CubicSpline },
}

impl Reference {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        match &self.interp {
            Interp::Path { spline, .. } | Interp::Time { spline } => spline.dim(),
        }
    }

    /// A reference from time samples `q[k]` at `tau[k]` (strictly increasing, at least two),
    /// with derivatives from the not-a-knot cubic spline through them; `tau` is shifted to
    /// start at 0. This is how imported trajectories are built, and is handy for synthetic ones.
    pub fn from_samples(tau: &[f64], q: &[Vec<f64>]) -> Result<Reference, SplineError> {
        let first = tau.first().copied().unwrap_or(0.0);
        let shifted: Vec<f64> = tau.iter().map(|t| t - first).collect();
        let spline = CubicSpline::new(&shifted, q)?;
        let dof = spline.dim();
        let mut dq = vec![vec![0.0; dof]; q.len()];
        let mut ddq = vec![vec![0.0; dof]; q.len()];
        let mut tmp = vec![0.0; dof];
        for (k, &t) in shifted.iter().enumerate() {
            spline.eval(t, &mut tmp, &mut dq[k], &mut ddq[k]);
        }
        Ok(Reference {
            t0: shifted.last().copied().unwrap_or(0.0),
            tau: shifted,
            q: q.to_vec(),
            dq,
            ddq,
            interp: Interp::Time { spline },
        })
    }

    /// A reference from a geometric path and its time parametrization; samples at the grid.
    fn from_profile(spline: CubicSpline, profile: Profile) -> Reference {
        let n = profile.s.len();
        let dof = spline.dim();
        let mut q = vec![vec![0.0; dof]; n];
        let mut dq = vec![vec![0.0; dof]; n];
        let mut ddq = vec![vec![0.0; dof]; n];
        let mut d1 = vec![0.0; dof];
        let mut d2 = vec![0.0; dof];
        for i in 0..n {
            spline.eval(profile.s[i], &mut q[i], &mut d1, &mut d2);
            let sd = profile.x[i].max(0.0).sqrt();
            // s̈ is piecewise constant; at a grid point take the segment that starts there
            // (the last point takes the last segment's).
            let u = profile
                .u
                .get(i.min(n.saturating_sub(2)))
                .copied()
                .unwrap_or(0.0);
            for j in 0..dof {
                dq[i][j] = d1[j] * sd; // eq. 3
                ddq[i][j] = d1[j] * u + d2[j] * sd * sd; // eq. 4
            }
        }
        Reference {
            t0: profile.duration(),
            tau: profile.t.clone(),
            q,
            dq,
            ddq,
            interp: Interp::Path { spline, profile },
        }
    }

    /// The τ values in `(0, t0)` where `q0` is not smooth, increasing, without duplicates (to
    /// 1e-12·T0): every path coefficient is smooth between two of them, so a quadrature that
    /// splits at them integrates the reference exactly (see `docs/scaling.md`). For a waypoint
    /// path: the TOPP-RA grid times (`s̈` jumps), the times the spline's knots are passed (the
    /// third derivative jumps) and the times a joint reverses (Coulomb friction flips sign). For
    /// imported samples: the sample times and the reversals of the time spline.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut out: Vec<f64> = match &self.interp {
            Interp::Time { spline } => {
                let mut v = spline.knots().to_vec();
                v.extend(spline.turning_points());
                v
            }
            Interp::Path { spline, profile } => {
                let mut v = profile.t.clone();
                let mut s_marks = spline.knots().to_vec();
                s_marks.extend(spline.turning_points());
                v.extend(s_marks.iter().filter_map(|&s| profile.time_at(s)));
                v
            }
        };
        let tol = 1e-12 * self.t0.max(f64::MIN_POSITIVE);
        out.retain(|&t| t.is_finite() && t > tol && t < self.t0 - tol);
        out.sort_by(f64::total_cmp);
        out.dedup_by(|a, b| (*a - *b).abs() <= tol);
        out
    }

    /// `q0`, `dq0/dtau` and `d²q0/dtau²` at `tau` (clamped to `[0, t0]`). Exact for waypoint
    /// paths (spline of `s` composed with the piecewise-constant `s̈` of TOPP-RA); the time
    /// spline for imported samples. Each slice must hold [`Reference::dof`] values (shorter
    /// ones are filled as far as they go).
    pub fn eval(&self, tau: f64, q: &mut [f64], dq: &mut [f64], ddq: &mut [f64]) {
        match &self.interp {
            Interp::Time { spline } => spline.eval(tau.clamp(0.0, self.t0), q, dq, ddq),
            Interp::Path { spline, profile } => {
                let (s, sd, sdd) = profile.eval(tau);
                spline.eval(s, q, dq, ddq);
                for (d1, d2) in dq.iter_mut().zip(ddq.iter_mut()) {
                    let (a, b) = (*d1, *d2);
                    *d1 = a * sd; // eq. 3
                    *d2 = a * sdd + b * sd * sd; // eq. 4
                }
            }
        }
    }
}

/// What went wrong, without the operation (see [`TrajectoryError`]).
#[derive(Debug, Clone, PartialEq)]
pub enum ErrorKind {
    /// The operation is a hold or a given energy function, not a motion.
    NotAMotion,
    /// Fewer than two waypoints.
    TooFewWaypoints {
        /// Waypoints given.
        count: usize,
    },
    /// A waypoint with the wrong number of joint values.
    WaypointDof {
        /// Waypoint index, 0-based.
        waypoint: usize,
        /// The robot's number of joints.
        expected: usize,
        /// Values given.
        found: usize,
    },
    /// A waypoint with a NaN or infinite value.
    WaypointNotFinite {
        /// Waypoint index, 0-based.
        waypoint: usize,
    },
    /// Waypoints `index` and `index + 1` are equal (a zero-length span).
    EqualWaypoints {
        /// The span index: the first of the two waypoints.
        index: usize,
    },
    /// The spline leaves a joint's position range.
    PositionLimit {
        /// Joint name.
        joint: String,
        /// Path position `s` in `[0, 1]`.
        s: f64,
        /// Span of waypoints `segment`..`segment + 1` that contains `s`.
        segment: usize,
        /// The joint value there.
        value: f64,
        /// The range.
        range: (f64, f64),
    },
    /// Holding the pose at path position `s` already needs more torque than the joint's limit.
    TorqueAtStandstill {
        /// Joint name.
        joint: String,
        /// Path position `s` in `[0, 1]`.
        s: f64,
        /// Waypoint span that contains `s`.
        segment: usize,
        /// Gravity torque there, N·m (or N).
        torque: f64,
        /// The limit.
        limit: f64,
    },
    /// No admissible velocity at path position `s` under the limits.
    Infeasible {
        /// The joint whose limits alone make it infeasible, if a single one does.
        joint: Option<String>,
        /// Path position `s` in `[0, 1]`.
        s: f64,
        /// Waypoint span that contains `s`.
        segment: usize,
    },
    /// No joint has a velocity, acceleration or torque limit: the time-optimal motion is
    /// instantaneous.
    NoLimits,
    /// The samples file cannot be read.
    SamplesRead {
        /// The file as written in the cell.
        file: String,
        /// The I/O error.
        message: String,
    },
    /// The samples file is malformed.
    Samples {
        /// The file as written in the cell.
        file: String,
        /// 1-based line number, when the problem is on one line.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
}

/// Why no reference trajectory could be computed for an operation. Span-free: use
/// [`TrajectoryError::diagnostic`] (or the operation's span) to report it.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryError {
    /// The operation, `robot.op`.
    pub op: String,
    /// What went wrong.
    pub kind: ErrorKind,
}

impl fmt::Display for TrajectoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let op = &self.op;
        match &self.kind {
            ErrorKind::NotAMotion => write!(f, "operation `{op}` is not a motion"),
            ErrorKind::TooFewWaypoints { count } => write!(
                f,
                "the path of `{op}` needs at least 2 waypoints, it has {count}"
            ),
            ErrorKind::WaypointDof {
                waypoint,
                expected,
                found,
            } => write!(
                f,
                "waypoint {} of `{op}` has {found} joint values, but the robot has {expected} joints",
                waypoint + 1
            ),
            ErrorKind::WaypointNotFinite { waypoint } => write!(
                f,
                "waypoint {} of `{op}` has a value that is not a finite number",
                waypoint + 1
            ),
            ErrorKind::EqualWaypoints { index } => write!(
                f,
                "waypoints {} and {} of `{op}` are equal",
                index + 1,
                index + 2
            ),
            ErrorKind::PositionLimit {
                joint,
                s,
                segment,
                value,
                range,
            } => write!(
                f,
                "the path of `{op}` takes joint `{joint}` to {value:.4}, outside its range \
                 [{:.4}, {:.4}], at s = {s:.3} (between waypoints {} and {})",
                range.0,
                range.1,
                segment + 1,
                segment + 2
            ),
            ErrorKind::TorqueAtStandstill {
                joint,
                s,
                segment,
                torque,
                limit,
            } => write!(
                f,
                "`{op}`: joint `{joint}` needs {:.3} N·m just to hold the pose at s = {s:.3} \
                 (between waypoints {} and {}), more than its torque limit {limit:.3}",
                torque.abs(),
                segment + 1,
                segment + 2
            ),
            ErrorKind::Infeasible { joint, s, segment } => {
                write!(
                    f,
                    "`{op}` cannot be executed within the limits: no admissible velocity at \
                     s = {s:.3} (between waypoints {} and {})",
                    segment + 1,
                    segment + 2
                )?;
                match joint {
                    Some(j) => write!(f, "; the limits of joint `{j}` alone rule it out"),
                    None => write!(
                        f,
                        "; no single joint's limits rule it out, their combination does"
                    ),
                }
            }
            ErrorKind::NoLimits => write!(
                f,
                "`{op}`: the robot has no velocity, acceleration or torque limit, so no finite \
                 time-optimal motion exists"
            ),
            ErrorKind::SamplesRead { file, message } => {
                write!(f, "cannot read the samples `{file}` of `{op}`: {message}")
            }
            ErrorKind::Samples {
                file,
                line,
                message,
            } => match line {
                Some(l) => write!(f, "{file}:{l}: {message} (samples of `{op}`)"),
                None => write!(f, "{file}: {message} (samples of `{op}`)"),
            },
        }
    }
}

impl std::error::Error for TrajectoryError {}

impl TrajectoryError {
    /// The error as a diagnostic at the best place in `cell`: the offending waypoint for
    /// waypoint errors, else the operation.
    pub fn diagnostic(&self, cell: &Cell, op: OpId) -> Diagnostic {
        let operation = cell.operations.get(op.0);
        let op_span = operation.map(|o| o.span).unwrap_or_default();
        let waypoint_span = |k: usize| match operation.map(|o| &o.kind) {
            Some(OperationKind::Move(Path::Waypoints { spans, .. })) => spans.get(k).copied(),
            _ => None,
        };
        let span = match &self.kind {
            ErrorKind::WaypointDof { waypoint, .. } | ErrorKind::WaypointNotFinite { waypoint } => {
                waypoint_span(*waypoint)
            }
            ErrorKind::EqualWaypoints { index } => waypoint_span(index + 1),
            _ => None,
        }
        .unwrap_or(op_span);
        let mut d = Diagnostic::error(self.to_string(), span);
        d.hint = match &self.kind {
            ErrorKind::TorqueAtStandstill { joint, .. } => Some(format!(
                "raise the torque limit of `{joint}`, lighten the payload, or move the path \
                 away from this pose"
            )),
            ErrorKind::PositionLimit { .. } => Some(
                "the spline through the waypoints overshoots between them; add a waypoint \
                 near the overshoot"
                    .into(),
            ),
            ErrorKind::Infeasible { .. } => {
                Some("relax the limits or change the waypoints near this position".into())
            }
            _ => None,
        };
        if let ErrorKind::EqualWaypoints { index } = &self.kind
            && let Some(first) = waypoint_span(*index)
        {
            d.secondary.push((first, "the same as this one".into()));
        }
        d
    }
}

/// The time-optimal reference of operation `op`, on `robot` (the model of its robot).
pub fn reference(cell: &Cell, op: OpId, robot: &RobotModel) -> Result<Reference, TrajectoryError> {
    let Some(operation) = cell.operations.get(op.0) else {
        return Err(TrajectoryError {
            op: format!("#{}", op.0),
            kind: ErrorKind::NotAMotion,
        });
    };
    let err = |kind| TrajectoryError {
        op: operation.qualified_name(),
        kind,
    };
    match &operation.kind {
        OperationKind::Move(Path::Waypoints { points, .. }) => {
            waypoint_reference(points, robot, cell.settings.topp_points).map_err(err)
        }
        OperationKind::Move(Path::Samples {
            written,
            path,
            time_scale,
            joint_scale,
        }) => sampled::load(written, path, *time_scale, *joint_scale, robot).map_err(err),
        _ => Err(err(ErrorKind::NotAMotion)),
    }
}

/// The spline through `points` with the chord-length convention, errors as [`ErrorKind`].
pub fn waypoint_spline(points: &[Vec<f64>], dof: usize) -> Result<CubicSpline, ErrorKind> {
    if points.len() < 2 {
        return Err(ErrorKind::TooFewWaypoints {
            count: points.len(),
        });
    }
    for (k, p) in points.iter().enumerate() {
        if p.len() != dof {
            return Err(ErrorKind::WaypointDof {
                waypoint: k,
                expected: dof,
                found: p.len(),
            });
        }
        if p.iter().any(|v| !v.is_finite()) {
            return Err(ErrorKind::WaypointNotFinite { waypoint: k });
        }
    }
    let knots = chord(points)?;
    CubicSpline::new(&knots, points).map_err(spline_kind)
}

fn chord(points: &[Vec<f64>]) -> Result<Vec<f64>, ErrorKind> {
    spline::chord_knots(points).map_err(spline_kind)
}

fn spline_kind(e: SplineError) -> ErrorKind {
    match e {
        SplineError::TooFewPoints { count } => ErrorKind::TooFewWaypoints { count },
        SplineError::Shape {
            index,
            expected,
            found,
        } => ErrorKind::WaypointDof {
            waypoint: index,
            expected,
            found,
        },
        SplineError::NotIncreasing { index } => ErrorKind::EqualWaypoints { index },
        SplineError::NotFinite { index } => ErrorKind::WaypointNotFinite { waypoint: index },
    }
}

/// Samples the waypoint spline on `points` grid points with the path-projected torque
/// coefficients of `robot` (when any joint has a torque limit).
pub fn path_samples(
    spline: &CubicSpline,
    robot: &RobotModel,
    data: &mut dynamics::Data,
    points: usize,
) -> PathSamples {
    let mut path = PathSamples::uniform(spline, points);
    if robot.joints.iter().any(|j| j.limits.torque.is_finite()) {
        let dof = robot.dof();
        let mut coeffs = dynamics::PathCoefficients::new(dof);
        let mut out = Vec::with_capacity(path.grid.len());
        for i in 0..path.grid.len() {
            dynamics::project(
                robot,
                data,
                &path.q[i],
                &path.dq[i],
                &path.ddq[i],
                &mut coeffs,
            );
            out.push(coeffs.clone());
        }
        path.torque = Some(out);
    }
    path
}

/// Reusable buffers of [`parametrize`].
#[derive(Debug, Clone, Default)]
pub struct Solver {
    problem: Option<Problem>,
    work: Workspace,
    x0: Vec<f64>,
}

/// Time-optimal parametrization of a sampled path under `bounds`, from rest to rest:
/// a chord pass, then (with viscous friction) the conservative tangent pass (see
/// [`constraints`]). Returns the profile of the last pass.
pub fn parametrize(
    path: &PathSamples,
    bounds: &[JointBounds],
    solver: &mut Solver,
) -> Result<Profile, ToppError> {
    let n = path.grid.len();
    let m = constraints::rows_per_point(path.dof());
    let problem = match &mut solver.problem {
        Some(p) if p.points() == n && p.rows_per_point == m => {
            p.grid.copy_from_slice(&path.grid);
            p
        }
        slot => slot.insert(Problem::new(path.grid.clone(), m)),
    };
    constraints::fill_problem(path, bounds, Viscous::Chord, None, problem);
    toppra::solve(problem, &mut solver.work)?;
    if constraints::has_viscous(path, bounds) {
        constraints::tangent_points(&solver.work.x, &mut solver.x0);
        constraints::fill_problem(path, bounds, Viscous::Tangent(&solver.x0), None, problem);
        toppra::solve(problem, &mut solver.work)?;
    }
    Ok(solver.work.profile(&path.grid))
}

/// TOPP-RA grid points per spline segment at least ([`topp_grid`]).
pub const TOPP_POINTS_PER_SEGMENT: usize = 40;

/// The TOPP-RA grid of a path through `waypoints` points: `topp_points`, but at least
/// [`TOPP_POINTS_PER_SEGMENT`] per spline segment, and at most 1e6. TOPP-RA's duration is
/// too long by about the grid spacing (its limits hold on whole grid intervals): on a
/// 20-waypoint zigzag of the Puma 560, T0 was 1.9 % too long with 200 points (0.45 % with
/// 800, 0.2 % with 1 600, against 8 000), and on a 200-waypoint one 22 % (200 points) and
/// 0.2 % (8 000 against 16 000), with no warning. Paths of up to 6 waypoints keep the 200.
pub fn topp_grid(waypoints: usize, topp_points: usize) -> usize {
    let per_segment = TOPP_POINTS_PER_SEGMENT.saturating_mul(waypoints.saturating_sub(1));
    topp_points.max(per_segment).clamp(2, 1_000_000)
}

/// The waypoint path's time-optimal reference (spline, checks, TOPP-RA).
fn waypoint_reference(
    points: &[Vec<f64>],
    robot: &RobotModel,
    topp_points: usize,
) -> Result<Reference, ErrorKind> {
    let dof = robot.dof();
    let spline = waypoint_spline(points, dof)?;
    let mut data = dynamics::Data::new(robot);
    let grid = topp_grid(points.len(), topp_points);
    let path = path_samples(&spline, robot, &mut data, grid);
    let segment = |s: f64| spline.segment(s);

    // Position limits at the grid points and the waypoints.
    for (i, q) in path.q.iter().enumerate() {
        for (j, joint) in robot.joints.iter().enumerate() {
            let (lo, hi) = joint.limits.position;
            let v = q[j];
            if v < lo - 1e-9 || v > hi + 1e-9 {
                let s = path.grid[i];
                return Err(ErrorKind::PositionLimit {
                    joint: joint.name.clone(),
                    s,
                    segment: segment(s),
                    value: v,
                    range: (lo, hi),
                });
            }
        }
    }
    // Holding torque: a pose the path passes through must be holdable (a controller may have
    // to stop anywhere on the path).
    let mut tau = vec![0.0; dof];
    for (i, q) in path.q.iter().enumerate() {
        dynamics::gravity(robot, &mut data, q, &mut tau);
        for (j, joint) in robot.joints.iter().enumerate() {
            if tau[j].abs() > joint.limits.torque {
                let s = path.grid[i];
                return Err(ErrorKind::TorqueAtStandstill {
                    joint: joint.name.clone(),
                    s,
                    segment: segment(s),
                    torque: tau[j],
                    limit: joint.limits.torque,
                });
            }
        }
    }

    let bounds = robot.joint_bounds();
    let mut solver = Solver::default();
    match parametrize(&path, &bounds, &mut solver) {
        Ok(profile) => Ok(Reference::from_profile(spline, profile)),
        Err(e) => Err(diagnose(&path, &bounds, e, &spline, robot)),
    }
}

/// Turns a TOPP-RA failure into an error naming the path position and, when one joint's limits
/// alone are infeasible, that joint.
fn diagnose(
    path: &PathSamples,
    bounds: &[JointBounds],
    e: ToppError,
    spline: &CubicSpline,
    robot: &RobotModel,
) -> ErrorKind {
    let index = match e {
        ToppError::Infeasible { index } | ToppError::Stuck { index } => index,
        ToppError::StartNotAtRest { .. } | ToppError::Malformed => 0,
        ToppError::Unbounded { .. } => return ErrorKind::NoLimits,
    };
    let s = path.grid.get(index).copied().unwrap_or(0.0);
    let mut joint = None;
    let n = path.grid.len();
    let m = constraints::rows_per_point(path.dof());
    let mut problem = Problem::new(path.grid.clone(), m);
    let mut work = Workspace::new(n, m);
    for j in 0..path.dof() {
        constraints::fill_problem(path, bounds, Viscous::Chord, Some(j), &mut problem);
        if matches!(
            toppra::solve(&problem, &mut work),
            Err(ToppError::Infeasible { .. }
                | ToppError::StartNotAtRest { .. }
                | ToppError::Stuck { .. })
        ) {
            joint = Some(j);
            break;
        }
    }
    ErrorKind::Infeasible {
        joint: joint
            .and_then(|j| robot.joints.get(j))
            .map(|j| j.name.clone()),
        s,
        segment: spline.segment(s),
    }
}
