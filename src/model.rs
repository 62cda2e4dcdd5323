//! The resolved cell model: what lowering produces and every later stage consumes.
//!
//! In: nothing (plain data). Out: [`Cell`] — robots, zones, operations, tasks, precedences and
//! settings, all names resolved to indices and every quantity in SI units (s, m, rad, kg, W, J,
//! ohm, N·m, N·m/A, V·s/rad, kg·m²). Each item keeps the [`Span`] of the construct that declared
//! it, so that numerical stages (which return span-free errors) can be reported at the source.
//!
//! Items are stored in vectors and referred to by typed indices ([`RobotId`], [`OpId`], …) in
//! declaration order, which keeps every later stage deterministic.

use std::path::PathBuf;

use crate::span::{SourceMap, Span};

pub mod cyclic;

/// Index into [`Cell::robots`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RobotId(pub usize);
/// Index into [`Cell::zones`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ZoneId(pub usize);
/// Index into [`Cell::operations`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct OpId(pub usize);
/// Index into [`Cell::tasks`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TaskId(pub usize);

/// A whole robot cell, resolved and in SI units.
#[derive(Debug, Clone)]
pub struct Cell {
    /// The cell's name (from `cell "name" { … }`, else the file stem).
    pub name: String,
    /// Cell-wide settings.
    pub settings: Settings,
    /// Robots in declaration order.
    pub robots: Vec<Robot>,
    /// Zones in declaration order.
    pub zones: Vec<Zone>,
    /// Every operation of every robot, in declaration order.
    pub operations: Vec<Operation>,
    /// Tasks in declaration order.
    pub tasks: Vec<Task>,
    /// Precedence constraints in declaration order.
    pub precedences: Vec<Precedence>,
    /// The source files the cell was read from (main file first, then includes).
    pub sources: SourceMap,
}

impl Cell {
    /// The robot with the given id.
    pub fn robot(&self, id: RobotId) -> &Robot {
        &self.robots[id.0]
    }
    /// The operation with the given id.
    pub fn op(&self, id: OpId) -> &Operation {
        &self.operations[id.0]
    }
    /// The operations of one robot, in declaration order.
    pub fn ops_of(&self, robot: RobotId) -> impl Iterator<Item = (OpId, &Operation)> {
        self.operations
            .iter()
            .enumerate()
            .filter(move |(_, o)| o.robot == robot)
            .map(|(i, o)| (OpId(i), o))
    }
    /// Finds an operation by its qualified name `robot.op`.
    pub fn find_op(&self, qualified: &str) -> Option<OpId> {
        self.operations
            .iter()
            .position(|o| o.qualified_name() == qualified)
            .map(OpId)
    }

    /// Finds an operation by `robot.op` or by a bare name that only one operation has (how
    /// `--op` and the Python package name one); the error says why none was chosen.
    pub fn lookup_op(&self, name: &str) -> Result<OpId, String> {
        if let Some(id) = self.find_op(name) {
            return Ok(id);
        }
        let matches: Vec<usize> = (self.operations.iter().enumerate())
            .filter(|(_, o)| o.name == name)
            .map(|(i, _)| i)
            .collect();
        match matches.as_slice() {
            [one] => Ok(OpId(*one)),
            [] => {
                let mut motions: Vec<String> = (self.operations.iter())
                    .filter(|o| matches!(o.kind, OperationKind::Move(_)))
                    .map(|o| o.qualified_name())
                    .collect();
                motions.sort();
                Err(format!(
                    "no operation `{name}` in {} (motions: {})",
                    self.name,
                    motions.join(", ")
                ))
            }
            many => {
                let names: Vec<String> = (many.iter())
                    .map(|&i| self.operations[i].qualified_name())
                    .collect();
                Err(format!("`{name}` is ambiguous: {}", names.join(", ")))
            }
        }
    }
}

/// Cell-wide settings; every field has a documented default (see `docs/language.md`).
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Upper bound on the cycle time; `None` means "the minimum cycle time" (100 % min).
    pub cycle: Option<CycleBound>,
    /// Time-scaling strategy for motion operations.
    pub scaling: Scaling,
    /// How regenerated (negative) motor power is counted.
    pub regeneration: Regeneration,
    /// Grid of the dynamic-time-scaling DP (`energy_method dp`); its N_τ steps and stretch
    /// also set the exact method's grid and range.
    pub dp: DpGrid,
    /// How the dynamic energy functions are computed (default: the exact method).
    pub energy_method: EnergyMethod,
    /// Grid points of the time-optimal parametrization (TOPP-RA).
    pub topp_points: usize,
    /// Tolerance of the piecewise-linear energy approximation in the MILP.
    pub pwl_tolerance: PwlTolerance,
    /// Limits handed to the MILP solver.
    pub solver: SolverLimits,
    /// Controller sampling period for exported trajectories, s.
    pub controller_period: f64,
    /// Span of the `cell { … }` block (or an empty span when there is none).
    pub span: Span,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            cycle: None,
            scaling: Scaling::Dynamic,
            regeneration: Regeneration::Bus,
            dp: DpGrid::default(),
            energy_method: EnergyMethod::Exact,
            topp_points: 200,
            pwl_tolerance: PwlTolerance::Relative(0.005),
            solver: SolverLimits::default(),
            controller_period: 0.004,
            span: Span::default(),
        }
    }
}

/// The longest cycle bound cellc takes, s (11.6 days): the MILP's big-M rows scale with it,
/// and beyond it HiGHS's integrality tolerance leaks whole seconds. Written in the file, given
/// as `--cycle`, or reached as a percentage of the minimum, a longer bound is refused.
pub const MAX_CYCLE: f64 = 1e6;

/// [`MAX_CYCLE`] as the messages write it.
pub const MAX_CYCLE_TEXT: &str = "at most 1e6 s (11.6 days)";

/// Why [`MAX_CYCLE`] is there, for the messages' hint.
pub const MAX_CYCLE_WHY: &str =
    "the scheduling MILP's rows scale with the cycle; a production cycle is seconds to hours";

/// An upper bound on the cycle time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CycleBound {
    /// At most this many seconds.
    Absolute {
        /// Bound, s (> 0).
        seconds: f64,
        /// Where it was written.
        span: Span,
    },
    /// At most `ratio` times the cell's minimum cycle time (`110% min` gives 1.1).
    RelativeToMinimum {
        /// Ratio (≥ 1 is feasible; < 1 is reported as infeasible by the scheduler).
        ratio: f64,
        /// Where it was written.
        span: Span,
    },
}

impl CycleBound {
    /// Parses a cycle bound: `95s`, `95 s`, `1500ms`, `2min`, `110%min`, `110% min`, `110%`.
    ///
    /// ```
    /// use cellc::CycleBound;
    /// assert!(matches!(CycleBound::parse("1500ms"), Ok(CycleBound::Absolute { seconds, .. }) if seconds == 1.5));
    /// assert!(matches!(CycleBound::parse("110% min"), Ok(CycleBound::RelativeToMinimum { ratio, .. }) if ratio == 1.1));
    /// assert!(CycleBound::parse("soon").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<CycleBound, String> {
        let t: String = text.chars().filter(|c| !c.is_whitespace()).collect();
        let bad = || {
            format!(
                "invalid cycle bound `{text}`: write seconds (`95s`, `1500ms`, `2min`) or a \
                 percentage of the minimum (`110%min`)"
            )
        };
        let span = Span::default();
        if let Some(pos) = t.find('%') {
            let (num, rest) = t.split_at(pos);
            let rest = &rest[1..];
            let rest = rest.strip_prefix("of").unwrap_or(rest);
            if !(rest.is_empty() || rest == "min" || rest == "minimum") {
                return Err(bad());
            }
            let v: f64 = num.parse().map_err(|_| bad())?;
            if v.is_nan() || v <= 0.0 || !v.is_finite() {
                return Err(bad());
            }
            return Ok(CycleBound::RelativeToMinimum {
                ratio: v / 100.0,
                span,
            });
        }
        let (num, scale) = if let Some(n) = t.strip_suffix("ms") {
            (n, 1e-3)
        } else if let Some(n) = t.strip_suffix("min") {
            (n, 60.0)
        } else if let Some(n) = t.strip_suffix('s') {
            (n, 1.0)
        } else {
            (t.as_str(), 1.0)
        };
        let v: f64 = num.parse().map_err(|_| bad())?;
        if v.is_nan() || v <= 0.0 || !v.is_finite() {
            return Err(bad());
        }
        if v * scale > MAX_CYCLE {
            return Err(format!(
                "cycle bound `{text}` is too long: it must be {MAX_CYCLE_TEXT} ({MAX_CYCLE_WHY})"
            ));
        }
        Ok(CycleBound::Absolute {
            seconds: v * scale,
            span,
        })
    }
}

/// Time-scaling strategy (paper section II).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scaling {
    /// Energy-optimal dynamic time scaling: the energy function of [`Settings::energy_method`]
    /// (by default the exact method's, `scaling::exact::barrier`; the paper's DP with `dp`).
    Dynamic,
    /// Uniform stretching of the time-optimal trajectory.
    Linear,
    /// Durations fixed at the time-optimal T0.
    None,
}

impl Scaling {
    /// Lower-case name, as the language, reports and JSON write it.
    pub fn name(self) -> &'static str {
        match self {
            Scaling::Dynamic => "dynamic",
            Scaling::Linear => "linear",
            Scaling::None => "none",
        }
    }
}

/// How negative (regenerated) motor power is counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Regeneration {
    /// `sum_i P_i`: every joint's recovered energy is credited.
    Full,
    /// `max(sum_i P_i, 0)`: joints share a DC bus; a surplus is burnt in a brake resistor.
    Bus,
    /// `sum_i max(P_i, 0)`: nothing is recovered.
    None,
}

/// How the dynamic energy functions E*(t_f) are computed (`docs/scaling.md`). The default is
/// [`Exact`](EnergyMethod::Exact): within 0.07 % of the discretised optimum where the duration
/// binds, against up to 1.5 % for the DP under `bus` and `none`. The DP is the paper's method:
/// the choice to reproduce the paper, to study its grid (`cellc study`), or to compare with it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EnergyMethod {
    /// The paper's dynamic programme over time scalings (`scaling::dp`), one run for the whole
    /// curve on the grid of [`Settings::dp`].
    Dp,
    /// Exact points of the convex formulation by the banded barrier method
    /// (`scaling::exact::barrier`): the default.
    Exact,
}

/// Grid sizes of the dynamic-time-scaling DP (paper: N_tau, N_nu, N_t), and the range
/// (`stretch`) of every energy function, whichever method computes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DpGrid {
    /// Steps along tau.
    pub n_tau: usize,
    /// Grid points along nu in (0, 1].
    pub n_nu: usize,
    /// Grid points along t in [0, stretch·T0].
    pub n_t: usize,
    /// Longest execution time, as a multiple of T0 (default 5).
    pub stretch: f64,
    /// Finer runs near T0 (default 3): run `j` covers t_f up to `(1 + (stretch − 1)/8^j)·T0`
    /// with `N_t` points, i.e. a lateness step `dt/8^j`; 0 is the single run of the paper.
    pub refine: usize,
    /// Grading `p` of the ν grid, `ν_j = 1 − (1 − j/(N_ν − 1))^p`: 1 is uniform (the whole-range
    /// run), larger is denser towards ν = 1 (the refinement runs: [`NU_GRADING`]).
    pub nu_grading: f64,
}

/// Grading of the ν grid of the refinement runs near T0 ([`DpGrid::level`]):
/// `ν_j = 1 − (1 − j/(N_ν − 1))^NU_GRADING`.
///
/// Denser towards ν = 1, where the durations just above T0 are decided (a path there runs at
/// ν ≈ 1 and slows down briefly). The whole-range run stays uniform: towards ν = 0 the graded
/// grid is coarser, which long durations feel (the pure inertia's closed form at 4.5·T0: 2.5 %
/// instead of 2 % on 30 × 120). On `puma.carry` (docs/scaling.md, "Accuracy just above T0")
/// the graded refinement runs are closer to converged runs than uniform ones at every t_f
/// they cover.
pub const NU_GRADING: f64 = 1.6;

impl DpGrid {
    /// The grid of refinement run `j` (0: this grid), or `None` past [`DpGrid::refine`].
    pub fn level(&self, j: usize) -> Option<DpGrid> {
        if j == 0 {
            return Some(*self);
        }
        if j > self.refine {
            return None;
        }
        let ratio = 8f64.powi(i32::try_from(j).ok()?);
        Some(DpGrid {
            stretch: 1.0 + (self.stretch - 1.0) / ratio,
            refine: 0,
            nu_grading: NU_GRADING,
            ..*self
        })
    }
}

impl Default for DpGrid {
    fn default() -> Self {
        // Measured (docs/performance.md, "Dynamic time scaling"; docs/scaling.md, "Accuracy just
        // above T0"): within 0.5 % of a high-resolution run over the whole range.
        DpGrid {
            n_tau: 40,
            n_nu: 60,
            n_t: 1600,
            stretch: 5.0,
            refine: 3,
            nu_grading: 1.0,
        }
    }
}

/// Tolerance of piecewise-linear energy functions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PwlTolerance {
    /// Relative to the function's value (0.005 = 0.5 %).
    Relative(f64),
    /// Absolute, J.
    Absolute(f64),
}

/// Limits handed to the MILP solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverLimits {
    /// Wall-clock limit, s.
    pub time_limit: Option<f64>,
    /// Relative MIP gap at which to stop (0.0001 = 0.01 %).
    pub gap: f64,
    /// Solver threads (`None`: HiGHS decides).
    pub threads: Option<usize>,
    /// Random seed.
    pub seed: u32,
}

impl Default for SolverLimits {
    fn default() -> Self {
        SolverLimits {
            time_limit: None,
            gap: 1e-4,
            threads: Some(1),
            seed: 0,
        }
    }
}

/// A value given once for every joint or once per joint.
#[derive(Debug, Clone, PartialEq)]
pub enum PerJoint<T> {
    /// The same value for every joint.
    All(T),
    /// One value per joint, in joint order.
    Each(Vec<T>),
}

impl<T: Clone> PerJoint<T> {
    /// The value for joint `i`, if there is one.
    pub fn get(&self, i: usize) -> Option<T> {
        match self {
            PerJoint::All(v) => Some(v.clone()),
            PerJoint::Each(vs) => vs.get(i).cloned(),
        }
    }
    /// Number of values when given per joint.
    pub fn count(&self) -> Option<usize> {
        match self {
            PerJoint::All(_) => None,
            PerJoint::Each(vs) => Some(vs.len()),
        }
    }
}

/// A robot of the cell.
#[derive(Debug, Clone)]
pub struct Robot {
    /// The robot's name.
    pub name: String,
    /// Where its kinematics and inertia come from.
    pub source: RobotSource,
    /// Number of joints when known at lowering (built-in and DH robots; `None` for URDF,
    /// which only the dynamics stage reads).
    pub dof: Option<usize>,
    /// Motor and gear values that override the source's defaults.
    pub drives: Drives,
    /// Friction that overrides the source's defaults.
    pub friction: Friction,
    /// Joint limits that override the source's defaults.
    pub limits: Limits,
    /// Payload at the tool frame.
    pub payload: Option<Payload>,
    /// Home pose (rad or m per joint); tasks start and end here.
    pub home: Option<Vec<f64>>,
    /// Gravity in the base frame, m/s² (default `[0, 0, -9.81]`).
    pub gravity: [f64; 3],
    /// Power-saving modes for standstill.
    pub modes: Vec<PowerMode>,
    /// Power at the home pose, when given as data (`idle P (MODE P, …)` in its body); otherwise
    /// the holding power of its dynamics there.
    pub idle: Option<IdlePower>,
    /// Span of the robot's declaration.
    pub span: Span,
}

impl Robot {
    /// A robot with the source's defaults everywhere: no overrides, no payload, no home pose,
    /// gravity 9.81 m/s² along −z of the base, no power-saving modes.
    pub fn new(
        name: impl Into<String>,
        source: RobotSource,
        dof: Option<usize>,
        span: Span,
    ) -> Self {
        Robot {
            name: name.into(),
            source,
            dof,
            drives: Drives::default(),
            friction: Friction::default(),
            limits: Limits::default(),
            payload: None,
            home: None,
            gravity: [0.0, 0.0, -9.81],
            modes: Vec::new(),
            idle: None,
            span,
        }
    }
}

/// Where a robot's kinematic and inertial description comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum RobotSource {
    /// A model of the built-in library (`puma560`, …).
    Builtin {
        /// Library name.
        name: String,
    },
    /// A URDF file, serial chain from `base` to `tip`.
    Urdf {
        /// The path as written in the cell file.
        written: String,
        /// The path resolved against the declaring file's directory.
        path: PathBuf,
        /// Base link name.
        base: String,
        /// Tip link name.
        tip: String,
        /// The file's text as read once when the cell was loaded (`None`: read it from `path`
        /// when the model is built); every model of the robot is built from it.
        text: Option<std::sync::Arc<str>>,
    },
    /// An inline Denavit–Hartenberg table.
    Dh {
        /// Standard (Craig's "distal") or modified ("proximal") convention.
        convention: DhConvention,
        /// One entry per joint, base to tip.
        links: Vec<DhLink>,
    },
}

/// Denavit–Hartenberg convention.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DhConvention {
    /// Standard DH: `Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
    Standard,
    /// Modified DH: `Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
    Modified,
}

/// Joint type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the joint axis; values in rad.
    Revolute,
    /// Translation along the joint axis; values in m.
    Prismatic,
}

/// One row of a DH table with the link's inertial data.
#[derive(Debug, Clone, PartialEq)]
pub struct DhLink {
    /// Revolute (theta is the variable) or prismatic (d is the variable).
    pub kind: JointKind,
    /// Link length a, m.
    pub a: f64,
    /// Link twist alpha, rad.
    pub alpha: f64,
    /// Link offset d, m (offset added to the variable for prismatic joints).
    pub d: f64,
    /// Joint angle offset theta, rad (added to the variable for revolute joints).
    pub theta: f64,
    /// Link mass, kg (≥ 0; 0 only for a massless link).
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: [f64; 3],
    /// Inertia about the centre of mass in link-frame axes: `[xx, yy, zz, xy, xz, yz]`, kg·m².
    pub inertia: [f64; 6],
    /// Span of the row.
    pub span: Span,
}

/// Motor and transmission values per joint (paper eq. 6–7); `None` keeps the source's default.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Drives {
    /// Stator resistance R, ohm.
    pub resistance: Option<PerJoint<f64>>,
    /// Torque constant K_T, N·m/A.
    pub torque_constant: Option<PerJoint<f64>>,
    /// Back-emf constant K_V, V·s/rad.
    pub back_emf: Option<PerJoint<f64>>,
    /// Gear ratio K_R (motor turns per joint turn; sign allowed).
    pub gear: Option<PerJoint<f64>>,
    /// Rotor inertia J_m, kg·m² (motor side).
    pub rotor_inertia: Option<PerJoint<f64>>,
    /// Span of the `motors { … }` block.
    pub span: Option<Span>,
}

/// Friction per joint, joint side; `None` keeps the source's default.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Friction {
    /// Viscous coefficient, N·m·s/rad (or N·s/m).
    pub viscous: Option<PerJoint<f64>>,
    /// Coulomb torque, N·m (or N).
    pub coulomb: Option<PerJoint<f64>>,
    /// Span of the `friction { … }` block.
    pub span: Option<Span>,
}

/// Joint limits; `None` keeps the source's default.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Limits {
    /// Position range `(min, max)`, rad or m.
    pub position: Option<PerJoint<(f64, f64)>>,
    /// Speed limit, rad/s or m/s (> 0).
    pub velocity: Option<PerJoint<f64>>,
    /// Acceleration limit, rad/s² or m/s² (> 0).
    pub acceleration: Option<PerJoint<f64>>,
    /// Torque limit, N·m or N (> 0), joint side.
    pub torque: Option<PerJoint<f64>>,
    /// Span of the `limits { … }` block.
    pub span: Option<Span>,
}

/// Payload carried at the tool frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Payload {
    /// Mass, kg (> 0).
    pub mass: f64,
    /// Centre of mass in the tool frame, m.
    pub com: [f64; 3],
    /// Inertia about the centre of mass, `[xx, yy, zz, xy, xz, yz]`, kg·m²; `None`: point mass.
    pub inertia: Option<[f64; 6]>,
    /// Where it was declared.
    pub span: Span,
}

/// A standstill power-saving mode (e.g. brakes engaged).
#[derive(Debug, Clone, PartialEq)]
pub struct PowerMode {
    /// Mode name.
    pub name: String,
    /// The mode may be used only for an idle interval at least this long, s.
    pub min_idle: f64,
    /// Input power while in the mode, W.
    pub power: f64,
    /// Where it was declared.
    pub span: Span,
}

/// A shared region; at most one robot works in it at any time.
#[derive(Debug, Clone, PartialEq)]
pub struct Zone {
    /// Zone name.
    pub name: String,
    /// Where it was declared.
    pub span: Span,
}

/// One operation of a robot.
#[derive(Debug, Clone)]
pub struct Operation {
    /// Name, unique within its robot.
    pub name: String,
    /// The robot that performs it.
    pub robot: RobotId,
    /// The robot's name (for messages and qualified names).
    pub robot_name: String,
    /// The task it belongs to.
    pub task: TaskId,
    /// What the operation does.
    pub kind: OperationKind,
    /// Zones occupied for the whole operation.
    pub zones: Vec<ZoneId>,
    /// Bounds on the duration, s.
    pub duration: DurationBounds,
    /// Power drawn waiting after it, at its end pose, when given (`idle P (MODE P, …)`);
    /// otherwise the physics model's holding power there (0 W after a given-energy operation).
    pub idle: Option<IdlePower>,
    /// Where it was declared.
    pub span: Span,
}

/// Idle power at one pose, given as data.
#[derive(Debug, Clone, PartialEq)]
pub struct IdlePower {
    /// With the motors on, W.
    pub power: f64,
    /// In power-saving modes: (index into the robot's `modes`, W); the other modes draw their
    /// own power.
    pub modes: Vec<(usize, f64)>,
    /// The `idle` clause.
    pub span: Span,
}

impl Operation {
    /// `robot.op`.
    pub fn qualified_name(&self) -> String {
        format!("{}.{}", self.robot_name, self.name)
    }
}

/// Lower and upper bounds on an operation's duration, s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DurationBounds {
    /// At least this long (the time-optimal T0 is always a lower bound too).
    pub min: Option<f64>,
    /// At most this long.
    pub max: Option<f64>,
}

/// What an operation does.
#[derive(Debug, Clone, PartialEq)]
pub enum OperationKind {
    /// A motion along a path.
    Move(Path),
    /// A stationary step at the pose it is entered with: of fixed duration, or flexible
    /// (`longest` > `duration`: the robot stands there as long as the schedule needs, within the
    /// range, and may spend it in a power-saving mode).
    Hold {
        /// Duration, s (> 0); the shortest of a flexible step.
        duration: f64,
        /// The longest duration, s (= `duration` for a fixed step).
        longest: f64,
        /// Power drawn during the step, W (the robot's holding power is not added).
        power: f64,
    },
    /// An operation with a given energy function instead of a path.
    Given(EnergyFunction),
}

impl OperationKind {
    /// The power of a flexible `hold` (its longest duration above its shortest), if it is one.
    pub fn flexible_hold_power(&self) -> Option<f64> {
        match *self {
            OperationKind::Hold {
                duration,
                longest,
                power,
            } if longest > duration => Some(power),
            _ => None,
        }
    }
}

/// A motion's path.
#[derive(Debug, Clone, PartialEq)]
pub enum Path {
    /// Joint waypoints (rad or m per joint), `home` already substituted.
    Waypoints {
        /// The waypoints, at least two.
        points: Vec<Vec<f64>>,
        /// Span of each waypoint.
        spans: Vec<Span>,
    },
    /// A sampled trajectory `t, q1..qn` from a CSV file, taken as time-optimal.
    Samples {
        /// The path as written.
        written: String,
        /// The resolved path.
        path: PathBuf,
        /// Factor that converts the file's time column to s.
        time_scale: f64,
        /// Factor that converts the file's joint columns to rad (or m).
        joint_scale: f64,
    },
}

/// A given energy function `E(d)`, d the duration in s, E in J.
#[derive(Debug, Clone, PartialEq)]
pub enum EnergyFunction {
    /// Points `(duration, energy)`, durations strictly increasing; linear in between.
    Table(Vec<(f64, f64)>),
    /// `sum_k c_k d^k` on `[min, max]` (k may be negative, as in the public datasets).
    Polynomial {
        /// `(k, c_k)` pairs.
        terms: Vec<(i32, f64)>,
        /// Shortest duration, s.
        min: f64,
        /// Longest duration, s.
        max: f64,
    },
}

impl EnergyFunction {
    /// Shortest and longest duration the function is defined on.
    pub fn domain(&self) -> (f64, f64) {
        match self {
            EnergyFunction::Table(pts) => (
                pts.first().map_or(0.0, |p| p.0),
                pts.last().map_or(0.0, |p| p.0),
            ),
            EnergyFunction::Polynomial { min, max, .. } => (*min, *max),
        }
    }

    /// The energy at duration `d` (clamped to the domain), J.
    pub fn eval(&self, d: f64) -> f64 {
        let (lo, hi) = self.domain();
        let d = d.clamp(lo, hi);
        match self {
            EnergyFunction::Table(pts) => table_eval(pts, d),
            EnergyFunction::Polynomial { terms, .. } => {
                terms.iter().map(|&(k, c)| c * d.powi(k)).sum()
            }
        }
    }
}

/// Value at `d` of the piecewise-linear function through `pts` (durations increasing), constant
/// beyond its ends; 0 for no points. O(log n): DP energy functions have thousands of points.
pub fn table_eval(pts: &[(f64, f64)], d: f64) -> f64 {
    let (Some(first), Some(last)) = (pts.first(), pts.last()) else {
        return 0.0;
    };
    if d <= first.0 {
        return first.1;
    }
    if d >= last.0 {
        return last.1;
    }
    // The first point at or beyond d; d > first, so k >= 1.
    let k = pts.partition_point(|p| p.0 < d).clamp(1, pts.len() - 1);
    let ((d0, e0), (d1, e1)) = (pts[k - 1], pts[k]);
    let s = if d1 > d0 { (d - d0) / (d1 - d0) } else { 0.0 };
    e0 + s * (e1 - e0)
}

/// A robot's operations executed in order, starting and ending at its home pose.
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// Name, unique within its robot.
    pub name: String,
    /// The robot.
    pub robot: RobotId,
    /// The robot's name.
    pub robot_name: String,
    /// Operations in execution order.
    pub ops: Vec<OpId>,
    /// Where it was declared.
    pub span: Span,
}

impl Task {
    /// `robot.task`.
    pub fn qualified_name(&self) -> String {
        format!("{}.{}", self.robot_name, self.name)
    }
}

/// One end of a precedence: an operation or a whole task.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A single operation (its start or finish).
    Op(OpId),
    /// A task (the start of its first or the finish of its last operation).
    Task(TaskId),
}

/// `after` starts at least `lag` seconds after `before` finishes (paper eq. 17).
#[derive(Debug, Clone, PartialEq)]
pub struct Precedence {
    /// What must finish first.
    pub before: Node,
    /// What may start only then.
    pub after: Node,
    /// Minimum lag, s (≥ 0).
    pub lag: f64,
    /// Where it was declared.
    pub span: Span,
}
