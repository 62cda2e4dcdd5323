//! Robot models and inverse dynamics.
//!
//! In: a resolved [`model::Robot`] (built-in name, URDF file or inline DH table, plus drive,
//! friction, limit and payload overrides). Out: a read-only [`RobotModel`] — a serial chain of
//! rigid bodies with one motor per joint — and the algorithms on it, all in the Model/Data style:
//! [`rnea`] (joint torques for q, q', q''), [`gravity`], [`bias`], [`mass_matrix`] and
//! [`project`] (the path-projected coefficients of paper eq. 5 that TOPP-RA and the DP use). A
//! [`Data`] built once per model holds every scratch buffer, so no call allocates.
//!
//! Conventions (see `docs/dynamics.md`): SI units; joint values in rad (revolute) or m
//! (prismatic); every torque is joint side and includes the rotor inertia `K_R² J_m q''`, viscous
//! friction `F_v q'` and Coulomb friction `F_c sign(q')` with `sign(0) = 0`.

mod builtin;
mod chain;
mod rnea;
mod urdf;

use std::fmt;

use nalgebra::{Isometry3, Vector3};

use crate::model::{self, JointKind, PerJoint};

pub use rnea::{Data, PathCoefficients, bias, gravity, mass_matrix, project, rnea};

pub(crate) use chain::Link;

pub use crate::catalogue::{BUILTIN_NAMES, builtin_dof};

/// A robot's rigid-body and drive model, read-only once built.
#[derive(Debug, Clone)]
pub struct RobotModel {
    /// The robot's name (from the cell).
    pub name: String,
    /// The joints, base to tip, with their drives, friction and limits.
    pub joints: Vec<Joint>,
    /// Gravity in the base frame, m/s².
    pub gravity: Vector3<f64>,
    /// The moving bodies, one per joint (fixed joints merged), payload included.
    pub(crate) links: Vec<Link>,
    /// Joint-side rotor inertia `K_R² J_m` per joint, kg·m² (or kg).
    pub(crate) armature: Vec<f64>,
    /// The tool frame in the last body's frame (where a payload sits).
    pub(crate) tool: Isometry3<f64>,
}

/// One actuated joint and its drive.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// Joint name (URDF joint name, or `q1`, `q2`, … for DH and built-in robots).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Motor and gear.
    pub drive: Drive,
    /// Viscous friction, joint side, N·m·s/rad (or N·s/m).
    pub viscous: f64,
    /// Coulomb friction, joint side, N·m (or N): the torque is `coulomb * sign(q')`.
    pub coulomb: f64,
    /// Limits.
    pub limits: JointLimits,
}

/// A joint's motor and transmission (paper eq. 6–7), SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// Stator resistance R, ohm.
    pub resistance: f64,
    /// Torque constant K_T, N·m/A (> 0).
    pub torque_constant: f64,
    /// Back-emf constant K_V, V·s/rad.
    pub back_emf: f64,
    /// Gear ratio K_R as a magnitude (motor turns per joint turn, > 0). The sign of a gear only
    /// flips the motor's direction, which no formula here sees.
    pub gear: f64,
    /// Rotor inertia J_m, motor side, kg·m².
    pub rotor_inertia: f64,
}

/// A joint's limits; `f64::INFINITY` (or `(-inf, inf)`) means unlimited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    /// Position range `(min, max)`, rad or m.
    pub position: (f64, f64),
    /// Speed limit, rad/s or m/s.
    pub velocity: f64,
    /// Acceleration limit, rad/s² or m/s².
    pub acceleration: f64,
    /// Torque (force) limit, joint side, N·m or N.
    pub torque: f64,
}

impl JointLimits {
    /// No limits at all.
    pub const UNLIMITED: JointLimits = JointLimits {
        position: (f64::NEG_INFINITY, f64::INFINITY),
        velocity: f64::INFINITY,
        acceleration: f64::INFINITY,
        torque: f64::INFINITY,
    };
}

/// Why a robot model could not be built. Span-free; the caller attaches the robot's span.
#[derive(Debug, Clone, PartialEq)]
pub enum DynamicsError {
    /// A built-in name that the library does not have.
    UnknownBuiltin {
        /// The name asked for.
        name: String,
    },
    /// A per-joint list with the wrong number of entries.
    CountMismatch {
        /// Which quantity (`"resistance"`, `"position limit"`, …).
        what: &'static str,
        /// The robot's number of joints.
        expected: usize,
        /// Entries given.
        found: usize,
    },
    /// The declared number of joints differs from the source's.
    DofMismatch {
        /// Declared.
        declared: usize,
        /// Found in the source.
        found: usize,
    },
    /// A value out of its admissible range (negative mass, zero torque constant, NaN, …).
    InvalidValue {
        /// Which quantity.
        what: &'static str,
        /// Joint (or link) index, 0-based, when the value belongs to one.
        joint: Option<usize>,
        /// The offending value.
        value: f64,
        /// What it must be (`"> 0"`, `"finite"`, …).
        expected: &'static str,
    },
    /// A model with no moving joint.
    NoJoints,
    /// The URDF file could not be read.
    UrdfRead {
        /// The file.
        path: String,
        /// The I/O error.
        message: String,
    },
    /// The URDF file is not valid URDF.
    UrdfParse {
        /// The file.
        path: String,
        /// The parser's message.
        message: String,
    },
    /// A link named as base or tip that the URDF does not have.
    MissingLink {
        /// The link name.
        link: String,
        /// Links the file does have, sorted.
        available: Vec<String>,
    },
    /// No chain of joints leads from the base link to the tip link.
    BrokenChain {
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
        /// The link at which walking from the tip towards the base stopped.
        stopped_at: String,
    },
    /// A joint type on the chain that cellc does not support.
    UnsupportedJoint {
        /// Joint name.
        joint: String,
        /// Its URDF type.
        kind: String,
    },
    /// A moving link without `<inertial>` data.
    MissingInertial {
        /// Link name.
        link: String,
    },
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DynamicsError::UnknownBuiltin { name } => write!(
                f,
                "unknown built-in robot `{name}` (available: {})",
                BUILTIN_NAMES.join(", ")
            ),
            DynamicsError::CountMismatch {
                what,
                expected,
                found,
            } => write!(
                f,
                "{what} is given for {found} joints, but the robot has {expected}"
            ),
            DynamicsError::DofMismatch { declared, found } => write!(
                f,
                "the robot is declared with {declared} joints, but its model has {found}"
            ),
            DynamicsError::InvalidValue {
                what,
                joint,
                value,
                expected,
            } => match joint {
                Some(j) => write!(
                    f,
                    "{what} of joint {} is {value}, but it must be {expected}",
                    j + 1
                ),
                None => write!(f, "{what} is {value}, but it must be {expected}"),
            },
            DynamicsError::NoJoints => write!(f, "the robot has no moving joint"),
            DynamicsError::UrdfRead { path, message } => {
                write!(f, "cannot read URDF file `{path}`: {message}")
            }
            DynamicsError::UrdfParse { path, message } => {
                write!(f, "`{path}` is not valid URDF: {message}")
            }
            DynamicsError::MissingLink { link, available } => write!(
                f,
                "the URDF has no link `{link}` (links: {})",
                available.join(", ")
            ),
            DynamicsError::BrokenChain {
                base,
                tip,
                stopped_at,
            } => write!(
                f,
                "no chain of joints leads from link `{base}` to link `{tip}` \
                 (walking from the tip, link `{stopped_at}` has no parent joint)"
            ),
            DynamicsError::UnsupportedJoint { joint, kind } => write!(
                f,
                "joint `{joint}` is of type `{kind}`; cellc supports revolute, continuous, \
                 prismatic and fixed joints"
            ),
            DynamicsError::MissingInertial { link } => {
                write!(f, "link `{link}` moves but has no <inertial> data")
            }
        }
    }
}

impl std::error::Error for DynamicsError {}

impl RobotModel {
    /// Builds the model of a resolved robot: its source (built-in, URDF or DH) with the cell's
    /// drive, friction and limit overrides, payload and gravity applied.
    ///
    /// ```
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
    /// let (cell, _) = cellc::load_file(&path).map_err(|e| e.render())?;
    /// let m = cellc::RobotModel::from_robot(&cell.robots[0])?;
    /// let mut data = cellc::Data::new(&m);
    /// // At rest the inverse dynamics is the gravity torque.
    /// let q = [0.0, 1.0, -2.0, 0.0, 0.5, 0.0];
    /// let (mut tau, mut g) = ([0.0; 6], [0.0; 6]);
    /// cellc::rnea(&m, &mut data, &q, &[0.0; 6], &[0.0; 6], &mut tau);
    /// cellc::gravity(&m, &mut data, &q, &mut g);
    /// assert!(tau.iter().zip(&g).all(|(a, b)| (a - b).abs() < 1e-12));
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_robot(robot: &model::Robot) -> Result<RobotModel, DynamicsError> {
        let base = match &robot.source {
            model::RobotSource::Builtin { name } => builtin::load(name)?,
            model::RobotSource::Dh { convention, links } => chain::from_dh(*convention, links)?,
            model::RobotSource::Urdf {
                written,
                base,
                tip,
                text: Some(text),
                ..
            } => urdf::from_str(written, text, base, tip)?,
            model::RobotSource::Urdf {
                written,
                path,
                base,
                tip,
                text: None,
            } => urdf::load(written, path, base, tip)?,
        };
        let n = base.links.len();
        if n == 0 {
            return Err(DynamicsError::NoJoints);
        }
        if let Some(declared) = robot.dof
            && declared != n
        {
            return Err(DynamicsError::DofMismatch { declared, found: n });
        }
        let gravity = Vector3::from(robot.gravity);
        for &g in robot.gravity.iter() {
            check_finite("gravity", None, g)?;
        }
        let mut joints = base.joints;
        apply_overrides(robot, &mut joints)?;
        let mut links = base.links;
        let tool = base.tool;
        if let Some(p) = &robot.payload {
            chain::add_payload(&mut links, &tool, p)?;
        }
        let armature = joints
            .iter()
            .map(|j| j.drive.gear * j.drive.gear * j.drive.rotor_inertia)
            .collect();
        Ok(RobotModel {
            name: robot.name.clone(),
            joints,
            gravity,
            links,
            armature,
            tool,
        })
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Total mass of the moving bodies (payload included), kg.
    pub fn moving_mass(&self) -> f64 {
        self.links.iter().map(|l| l.mass).sum()
    }

    /// Potential energy `-m g·c` of the moving bodies at pose `q`, J (zero at the base origin).
    /// Used by tests (work–energy balance) and to sanity-check models.
    pub fn potential_energy(&self, q: &[f64]) -> f64 {
        let mut pe = 0.0;
        let mut pose = Isometry3::identity();
        for (link, &qi) in self.links.iter().zip(q) {
            pose *= link.joint_transform(qi);
            pe -= link.mass
                * self
                    .gravity
                    .dot(&(pose * nalgebra::Point3::from(link.com)).coords);
        }
        pe
    }

    /// The tool frame in the base frame at pose `q` (forward kinematics).
    pub fn tool_pose(&self, q: &[f64]) -> Isometry3<f64> {
        let mut pose = Isometry3::identity();
        for (link, &qi) in self.links.iter().zip(q) {
            pose *= link.joint_transform(qi);
        }
        pose * self.tool
    }
}

/// A model as its source describes it, before the cell's overrides.
pub(crate) struct SourceModel {
    pub(crate) joints: Vec<Joint>,
    pub(crate) links: Vec<Link>,
    pub(crate) tool: Isometry3<f64>,
}

/// Drive values for robots whose source carries no motor data (DH tables, URDF files, `ur10`):
/// a generic servo with harmonic drive, documented in `docs/dynamics.md`.
pub(crate) const GENERIC_DRIVE: Drive = Drive {
    resistance: 0.35,
    torque_constant: 0.12,
    back_emf: 0.12,
    gear: 101.0,
    rotor_inertia: 0.0,
};

fn check_finite(what: &'static str, joint: Option<usize>, value: f64) -> Result<(), DynamicsError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(DynamicsError::InvalidValue {
            what,
            joint,
            value,
            expected: "finite",
        })
    }
}

fn check(
    what: &'static str,
    joint: usize,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), DynamicsError> {
    if ok && !value.is_nan() {
        Ok(())
    } else {
        Err(DynamicsError::InvalidValue {
            what,
            joint: Some(joint),
            value,
            expected,
        })
    }
}

/// Applies one per-joint override to every joint.
fn apply<T: Clone>(
    what: &'static str,
    values: &Option<PerJoint<T>>,
    joints: &mut [Joint],
    mut set: impl FnMut(&mut Joint, T),
) -> Result<(), DynamicsError> {
    let Some(values) = values else {
        return Ok(());
    };
    if let Some(found) = values.count()
        && found != joints.len()
    {
        return Err(DynamicsError::CountMismatch {
            what,
            expected: joints.len(),
            found,
        });
    }
    for (i, j) in joints.iter_mut().enumerate() {
        if let Some(v) = values.get(i) {
            set(j, v);
        }
    }
    Ok(())
}

fn apply_overrides(robot: &model::Robot, joints: &mut [Joint]) -> Result<(), DynamicsError> {
    let d = &robot.drives;
    apply("resistance", &d.resistance, joints, |j, v| {
        j.drive.resistance = v
    })?;
    apply("torque constant", &d.torque_constant, joints, |j, v| {
        j.drive.torque_constant = v
    })?;
    apply("back-emf constant", &d.back_emf, joints, |j, v| {
        j.drive.back_emf = v
    })?;
    apply("gear ratio", &d.gear, joints, |j, v: f64| {
        j.drive.gear = v.abs()
    })?;
    apply("rotor inertia", &d.rotor_inertia, joints, |j, v| {
        j.drive.rotor_inertia = v
    })?;
    let f = &robot.friction;
    apply("viscous friction", &f.viscous, joints, |j, v| j.viscous = v)?;
    apply("Coulomb friction", &f.coulomb, joints, |j, v| j.coulomb = v)?;
    let l = &robot.limits;
    apply("position limit", &l.position, joints, |j, v| {
        j.limits.position = v
    })?;
    apply("velocity limit", &l.velocity, joints, |j, v| {
        j.limits.velocity = v
    })?;
    apply("acceleration limit", &l.acceleration, joints, |j, v| {
        j.limits.acceleration = v
    })?;
    apply("torque limit", &l.torque, joints, |j, v| {
        j.limits.torque = v
    })?;
    for (i, j) in joints.iter().enumerate() {
        let dr = &j.drive;
        check(
            "resistance",
            i,
            dr.resistance,
            dr.resistance >= 0.0 && dr.resistance.is_finite(),
            "finite and >= 0",
        )?;
        check(
            "torque constant",
            i,
            dr.torque_constant,
            dr.torque_constant > 0.0 && dr.torque_constant.is_finite(),
            "finite and > 0",
        )?;
        check_finite("back-emf constant", Some(i), dr.back_emf)?;
        check(
            "gear ratio",
            i,
            dr.gear,
            dr.gear > 0.0 && dr.gear.is_finite(),
            "finite and nonzero",
        )?;
        check(
            "rotor inertia",
            i,
            dr.rotor_inertia,
            dr.rotor_inertia >= 0.0 && dr.rotor_inertia.is_finite(),
            "finite and >= 0",
        )?;
        check(
            "viscous friction",
            i,
            j.viscous,
            j.viscous >= 0.0 && j.viscous.is_finite(),
            "finite and >= 0",
        )?;
        check(
            "Coulomb friction",
            i,
            j.coulomb,
            j.coulomb >= 0.0 && j.coulomb.is_finite(),
            "finite and >= 0",
        )?;
        let (lo, hi) = j.limits.position;
        check(
            "lower position limit",
            i,
            lo,
            lo <= hi,
            "at most the upper limit",
        )?;
        check(
            "velocity limit",
            i,
            j.limits.velocity,
            j.limits.velocity > 0.0,
            "> 0",
        )?;
        check(
            "acceleration limit",
            i,
            j.limits.acceleration,
            j.limits.acceleration > 0.0,
            "> 0",
        )?;
        check(
            "torque limit",
            i,
            j.limits.torque,
            j.limits.torque > 0.0,
            "> 0",
        )?;
    }
    Ok(())
}

/// Speed, acceleration and torque limits of one joint, as the trajectory and scaling stages
/// enforce them; `f64::INFINITY` = unlimited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointBounds {
    /// |q̇| limit, rad/s (or m/s).
    pub velocity: f64,
    /// |q̈| limit, rad/s² (or m/s²).
    pub acceleration: f64,
    /// |T| limit, joint side, N·m (or N).
    pub torque: f64,
}

impl JointBounds {
    /// No limits.
    pub const UNLIMITED: JointBounds = JointBounds {
        velocity: f64::INFINITY,
        acceleration: f64::INFINITY,
        torque: f64::INFINITY,
    };
}

impl RobotModel {
    /// The speed, acceleration and torque limits of every joint, in joint order.
    pub fn joint_bounds(&self) -> Vec<JointBounds> {
        self.joints
            .iter()
            .map(|j| JointBounds {
                velocity: j.limits.velocity,
                acceleration: j.limits.acceleration,
                torque: j.limits.torque,
            })
            .collect()
    }
}
