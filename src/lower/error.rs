//! What lowering reports, as data: [`Error`] and [`Warning`] carry the names, spans, counts and
//! candidates of what went wrong; [`Error::to_diagnostic`] and [`Warning::to_diagnostic`] are
//! the one place that turns them into prose for the user.

use std::fmt;
use std::path::PathBuf;

use crate::diagnostic::Diagnostic;
use crate::diagnostic::closest;
use crate::span::Span;
use crate::units::{Dim, Quantity, UnitError};

use super::values::{fmt_num, name_of};

/// Why a cell does not lower; several are reported per run.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The text does not parse (or is not UTF-8): the parser's own diagnostic.
    Syntax(Box<Diagnostic>),
    /// A file includes itself, directly or through others.
    IncludeCycle {
        /// The file as written in the `include`.
        file: String,
        /// The include chain that leads back to it, as written.
        chain: Vec<String>,
        /// The `include` that closes the cycle.
        span: Span,
    },
    /// Includes nested deeper than `max`.
    IncludeDepth {
        /// The `include` too deep.
        span: Span,
        /// The deepest chain allowed.
        max: usize,
    },
    /// A cell file (the one named on the command line, or an included one) cannot be read.
    CannotRead {
        /// The file as written.
        file: String,
        /// The path it resolved to.
        resolved: PathBuf,
        /// The system's reason.
        reason: String,
        /// The `include` that names it (none for the file named on the command line).
        included_at: Option<Span>,
    },
    /// A file the cell names (URDF, trajectory CSV) cannot be opened.
    CannotReadFile {
        /// What the file is for.
        what: FileKind,
        /// The file as written.
        file: String,
        /// The path it resolved to.
        resolved: PathBuf,
        /// The system's reason.
        reason: String,
        /// Where it is named.
        span: Span,
    },
    /// A name that is not declared (or not a known word), with the names that are.
    UnknownName {
        /// What kind of name.
        kind: NameKind,
        /// The name as written.
        name: String,
        /// Where.
        span: Span,
        /// The names it could have been (for the closest one, or the list).
        candidates: Vec<String>,
    },
    /// Something declared or given twice.
    Duplicate {
        /// What.
        what: Duplicated,
        /// The second one.
        span: Span,
        /// The first one.
        first: Span,
    },
    /// A list with the wrong number of values.
    CountMismatch {
        /// Which list, and the count it should have.
        what: Counted,
        /// The count found.
        found: usize,
        /// The list.
        span: Span,
    },
    /// A value of the wrong form (a vector for a number, a word for a vector, ...).
    Expected {
        /// What was expected.
        expected: Expected,
        /// The value found.
        span: Span,
    },
    /// A property whose value has the wrong shape for its key.
    PropertyShape {
        /// The key.
        key: String,
        /// The shape it takes.
        shape: Shape,
        /// The property.
        span: Span,
    },
    /// A number that does not fit an `f64`.
    NumberOutOfRange {
        /// The number as written.
        text: String,
        /// Where.
        span: Span,
    },
    /// A string with a control character (which would reach the terminal, or make an SVG
    /// ill-formed XML).
    ControlInString {
        /// The character.
        found: char,
        /// The string.
        span: Span,
    },
    /// A value beyond a bound that keeps the work it implies within this machine.
    Bound {
        /// What (`the controller period`).
        what: &'static str,
        /// The bound as text (`at least 0.1 ms`).
        bound: &'static str,
        /// Why the bound is there.
        why: &'static str,
        /// The value, in SI units.
        value: f64,
        /// Where.
        span: Span,
    },
    /// A quantity outside [`super::values::SI_RANGE`] once converted to SI units.
    OutsideSi {
        /// The number and unit as written.
        text: String,
        /// The value in SI units.
        value: f64,
        /// Where.
        span: Span,
    },
    /// A unit expression that does not parse.
    Unit {
        /// Why.
        error: UnitError,
        /// The offending symbol, or the whole unit.
        span: Span,
    },
    /// A unit of the wrong dimension.
    WrongUnit {
        /// The quantity the value measures.
        expected: Quantity,
        /// The unit as written.
        unit: String,
        /// Its dimension.
        found: Dim,
        /// Where.
        span: Span,
        /// The value a vector's unit was applied to, when the unit is the vector's.
        applies_to: Option<Span>,
    },
    /// A number without the unit its quantity needs.
    MissingUnit {
        /// The quantity.
        expected: Quantity,
        /// The number as written.
        number: String,
        /// Where.
        span: Span,
    },
    /// A value or vector with a unit of its own inside a vector with a unit.
    UnitTwice {
        /// A value or a nested vector.
        inner: UnitOwner,
        /// Its own unit.
        span: Span,
        /// The enclosing unit.
        outer: Span,
    },
    /// The coefficient of `d^k` of a polynomial energy function without a unit.
    MissingCoefficientUnit {
        /// The power of `d`.
        k: i32,
        /// The coefficient as written.
        number: String,
        /// Where.
        span: Span,
    },
    /// The coefficient of `d^k` with a unit that is not energy × time^-k.
    WrongCoefficientUnit {
        /// The power of `d`.
        k: i32,
        /// The unit as written.
        unit: String,
        /// Its dimension.
        found: Dim,
        /// Where.
        span: Span,
    },
    /// A value outside the range its quantity allows (`must be positive`, ...).
    OutOfRange {
        /// The quantity, as the message names it (`a gear ratio`).
        what: &'static str,
        /// The rule it breaks.
        rule: Rule,
        /// Whether it was checked as a per-joint value.
        per_joint: bool,
        /// The joint whose value breaks it (per-joint values written as a vector).
        joint: Option<usize>,
        /// The value.
        value: f64,
        /// Where.
        span: Span,
    },
    /// A position range whose lower limit is not below its upper limit.
    EmptyRange {
        /// The range.
        span: Span,
    },
    /// A joint value outside the robot's position limits.
    OutsideLimits {
        /// The home pose or a waypoint.
        what: Posed,
        /// The joint (0-based).
        joint: usize,
        /// Its value, rad or m.
        value: f64,
        /// The limits.
        limits: (f64, f64),
        /// Whether the joint is revolute (values shown in degrees).
        angular: bool,
        /// The pose.
        span: Span,
        /// Where the limits were declared, when they were.
        declared_at: Option<Span>,
        /// The built-in model whose limits they are, when none were declared.
        builtin: Option<String>,
    },
    /// `dp { stretch }` below 1.
    StretchBelowOne {
        /// The value.
        span: Span,
    },
    /// A DH robot without `link` rows.
    DhWithoutLinks {
        /// The robot.
        span: Span,
    },
    /// `link` rows in a robot that is not a DH table.
    LinkOutsideDh {
        /// The robot.
        robot: String,
        /// The row.
        span: Span,
    },
    /// A DH link without its mass.
    LinkWithoutMass {
        /// The link.
        span: Span,
    },
    /// A task without operations.
    EmptyTask {
        /// `robot.task`.
        task: String,
        /// Its name.
        span: Span,
    },
    /// `home` in a path of a robot that has no home pose.
    NoHomePose {
        /// The robot.
        robot: String,
        /// The `home`.
        span: Span,
        /// The robot's declaration.
        robot_span: Span,
    },
    /// Energy table durations not strictly increasing.
    TableNotIncreasing {
        /// The duration.
        span: Span,
    },
    /// An energy table without points.
    EmptyTable {
        /// The table.
        span: Span,
    },
    /// A power of `d` outside -9..=9.
    ExponentRange {
        /// The exponent.
        span: Span,
    },
    /// A polynomial energy function's duration range with its shortest above its longest.
    EmptyDurationRange {
        /// The range.
        span: Span,
    },
    /// An operation's shortest duration above its longest.
    ContradictoryDurations {
        /// The shortest.
        min: Span,
        /// The longest.
        max: Span,
    },
    /// A cycle of precedences.
    PrecedenceCycle {
        /// The operations on it, in order, the first repeated at the end.
        ops: Vec<String>,
        /// The precedence that closes it (or the operation, without one).
        span: Span,
        /// The cycle's other precedences.
        others: Vec<Span>,
    },
    /// An error of a cyclic cell (`src/lower/cyclic.rs`).
    Cyclic(super::cyclic::Issue),
}

/// Worth knowing about a cell that lowers.
#[derive(Debug, Clone, PartialEq)]
pub enum Warning {
    /// A motion through waypoints does not start where the robot is.
    MotionStartsElsewhere {
        /// `robot.op`.
        op: String,
        /// Where the robot is: at home (a task's first motion) or where the previous motion
        /// ended.
        after_motion: bool,
        /// Its first waypoint.
        span: Span,
    },
    /// A task's last motion does not end at the home pose.
    TaskEndsElsewhere {
        /// `robot.task`.
        task: String,
        /// The last waypoint.
        span: Span,
    },
    /// A cell without robots.
    NoRobots {
        /// The cell block (or the file's start).
        span: Span,
    },
}

/// A file named by the cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A robot's URDF description.
    Urdf,
    /// An operation's sampled trajectory.
    Trajectory,
}

/// What kind of name is unknown.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NameKind {
    /// A robot.
    Robot,
    /// A zone.
    Zone,
    /// An operation or task of `robot`.
    OpOrTask {
        /// The robot.
        robot: String,
    },
    /// A power-saving mode of `robot`.
    Mode {
        /// The robot.
        robot: String,
    },
    /// A built-in robot model.
    Model,
    /// A DH convention.
    DhConvention,
    /// A joint type of a DH link.
    JointType,
    /// A key of a block.
    Key(Section),
    /// The word of a setting (`scaling dynamic`).
    Word {
        /// The setting.
        setting: String,
    },
}

/// The block a key belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    /// The cell block.
    Cell,
    /// `dp { … }`.
    Dp,
    /// `solver { … }`.
    Solver,
    /// A robot's body.
    Robot,
    /// `motors { … }`.
    Motors,
    /// `friction { … }`.
    Friction,
    /// `limits { … }`.
    Limits,
    /// `link { … }`.
    Link,
}

impl Section {
    fn noun(self) -> &'static str {
        match self {
            Section::Cell => "cell setting",
            Section::Dp => "DP setting",
            Section::Solver => "solver setting",
            Section::Robot => "robot parameter",
            Section::Motors => "motor parameter",
            Section::Friction => "friction parameter",
            Section::Limits => "limit",
            Section::Link => "link parameter",
        }
    }
}

/// What is given twice.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Duplicated {
    /// A second `cell` block.
    CellBlock,
    /// A zone.
    Zone(String),
    /// A robot.
    Robot(String),
    /// A key of a block.
    Setting(String),
    /// An item of robot `robot`'s body.
    RobotItem {
        /// The key.
        key: String,
        /// The robot.
        robot: String,
    },
    /// A power-saving mode.
    Mode(String),
    /// A task or operation name of `robot` (`name` qualified).
    Name {
        /// `robot.name`.
        name: String,
        /// The robot.
        robot: String,
    },
    /// The shortest (`true`) or longest duration bound of an operation.
    DurationBound {
        /// Shortest or longest.
        shortest: bool,
    },
    /// Two terms with the same power of `d`.
    PolyTerm(i32),
    /// A second `idle` clause of an operation.
    Idle,
}

/// A list and the count it should have.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Counted {
    /// A per-joint list of robot `robot`, which has `joints` joints.
    JointList {
        /// The key (`velocity`, `home`).
        key: String,
        /// The robot.
        robot: String,
        /// Its joint count.
        joints: usize,
    },
    /// A waypoint, with the joint count and what it comes from.
    Waypoint {
        /// The joint count.
        expected: usize,
        /// Where the count comes from.
        basis: JointCountBasis,
    },
    /// A fixed-length vector.
    Vector {
        /// Which.
        of: VectorOf,
        /// Its length.
        expected: usize,
    },
    /// An inertia: 3 or 6 values.
    Inertia,
    /// A range: 2 values.
    Range,
    /// A path: at least 2 waypoints.
    Waypoints,
}

/// Where a waypoint's expected joint count comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JointCountBasis {
    /// The robot's model.
    Robot(String),
    /// The robot's home pose (a URDF robot).
    Home(String),
    /// The path's first waypoint.
    FirstWaypoint,
}

/// A vector of a fixed form.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VectorOf {
    /// `gravity [x, y, z] m/s^2`.
    Gravity,
    /// `com [x, y, z] m`.
    CentreOfMass,
    /// `inertia [xx, yy, zz, xy, xz, yz] kg*m^2`.
    Inertia,
}

/// The form a value should have.
#[derive(Debug, Clone, PartialEq)]
pub enum Expected {
    /// A number of quantity `.0` inside a vector.
    Quantity(Quantity),
    /// A number of quantity `.0`, not `home`.
    QuantityNotHome(Quantity),
    /// One of these words.
    OneOf(Vec<String>),
    /// A whole number without a unit.
    WholeNumberNoUnit,
    /// A whole number in `lo..=hi`; the number as written.
    WholeNumber {
        /// Least allowed.
        lo: usize,
        /// Most allowed.
        hi: usize,
        /// As written.
        found: String,
    },
    /// A position limit `[min, max]`.
    Range,
    /// One range `[min, max]` per joint.
    RangePerJoint,
    /// A waypoint: a vector of joint values or `home`.
    Waypoint,
    /// The home pose: a vector of joint values.
    HomeVector,
    /// A vector of a fixed form.
    Vector(VectorOf),
}

/// The shape of a property's value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// A single number with its unit.
    Single,
    /// A block `{ … }`.
    Block,
    /// A value or a vector.
    Value,
}

/// What owns a unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitOwner {
    /// A value inside a vector.
    Value,
    /// A vector inside a vector.
    Vector,
}

/// A range rule of a value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// `> 0`.
    Positive,
    /// `>= 0`.
    NonNegative,
}

/// Something with joint values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Posed {
    /// A robot's home pose.
    HomePose,
    /// A waypoint of a path.
    Waypoint,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_diagnostic().message)
    }
}

impl std::error::Error for Error {}

impl Error {
    /// The kind of error, in kebab case (`unknown-name`): what fixtures and tools match on.
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Syntax(_) => "syntax",
            Error::IncludeCycle { .. } => "include-cycle",
            Error::IncludeDepth { .. } => "include-depth",
            Error::CannotRead { .. } => "cannot-read",
            Error::CannotReadFile { .. } => "cannot-read-file",
            Error::UnknownName { .. } => "unknown-name",
            Error::Duplicate { .. } => "duplicate",
            Error::CountMismatch { .. } => "count-mismatch",
            Error::Expected { .. } => "expected",
            Error::PropertyShape { .. } => "property-shape",
            Error::NumberOutOfRange { .. } => "number-out-of-range",
            Error::OutsideSi { .. } => "outside-si-range",
            Error::Bound { .. } => "bound",
            Error::ControlInString { .. } => "control-in-string",
            Error::Unit { .. } => "unit",
            Error::WrongUnit { .. } => "wrong-unit",
            Error::MissingUnit { .. } => "missing-unit",
            Error::UnitTwice { .. } => "unit-twice",
            Error::MissingCoefficientUnit { .. } => "missing-coefficient-unit",
            Error::WrongCoefficientUnit { .. } => "wrong-coefficient-unit",
            Error::OutOfRange { .. } => "out-of-range",
            Error::EmptyRange { .. } => "empty-range",
            Error::OutsideLimits { .. } => "outside-limits",
            Error::StretchBelowOne { .. } => "stretch-below-one",
            Error::DhWithoutLinks { .. } => "dh-without-links",
            Error::LinkOutsideDh { .. } => "link-outside-dh",
            Error::LinkWithoutMass { .. } => "link-without-mass",
            Error::EmptyTask { .. } => "empty-task",
            Error::NoHomePose { .. } => "no-home-pose",
            Error::TableNotIncreasing { .. } => "table-not-increasing",
            Error::EmptyTable { .. } => "empty-table",
            Error::ExponentRange { .. } => "exponent-range",
            Error::EmptyDurationRange { .. } => "empty-duration-range",
            Error::ContradictoryDurations { .. } => "contradictory-durations",
            Error::PrecedenceCycle { .. } => "precedence-cycle",
            Error::Cyclic(issue) => issue.kind(),
        }
    }

    /// The error as a diagnostic: message, labels, notes and hint.
    pub fn to_diagnostic(&self) -> Diagnostic {
        match self {
            Error::Syntax(d) => (**d).clone(),
            Error::IncludeCycle { .. }
            | Error::IncludeDepth { .. }
            | Error::CannotRead { .. }
            | Error::CannotReadFile { .. } => self.file_diagnostic(),
            Error::UnknownName {
                kind,
                name,
                span,
                candidates,
            } => unknown_name(kind, name, *span, candidates),
            Error::Duplicate { what, span, first } => duplicate(what, *span, *first),
            Error::CountMismatch { what, found, span } => count_mismatch(what, *found, *span),
            Error::Expected { expected, span } => expected_form(expected, *span),
            Error::PropertyShape { key, shape, span } => property_shape(key, *shape, *span),
            Error::NumberOutOfRange { .. }
            | Error::OutsideSi { .. }
            | Error::Unit { .. }
            | Error::WrongUnit { .. }
            | Error::MissingUnit { .. }
            | Error::UnitTwice { .. }
            | Error::MissingCoefficientUnit { .. }
            | Error::WrongCoefficientUnit { .. } => self.unit_diagnostic(),
            Error::OutOfRange {
                what,
                rule,
                per_joint,
                joint,
                value,
                span,
            } => out_of_range(what, *rule, *per_joint, *joint, *value, *span),
            Error::OutsideLimits { .. } => self.limits_diagnostic(),
            Error::ControlInString { found, span } => Diagnostic::error(
                format!("this string holds the control character {found:?}"),
                *span,
            )
            .with_label("in this string")
            .with_hint(
                "names and paths are printed and drawn; write them without control characters",
            ),
            Error::Bound {
                what,
                bound,
                why,
                value,
                span,
            } => Diagnostic::error(format!("{what} must be {bound}, not {value} (SI)"), *span)
                .with_label("this value")
                .with_hint((*why).to_string()),
            Error::EmptyRange { span } => {
                Diagnostic::error("the lower limit must be below the upper limit", *span)
                    .with_label("empty range")
            }
            Error::StretchBelowOne { .. }
            | Error::DhWithoutLinks { .. }
            | Error::LinkOutsideDh { .. }
            | Error::LinkWithoutMass { .. }
            | Error::EmptyTask { .. }
            | Error::NoHomePose { .. }
            | Error::TableNotIncreasing { .. }
            | Error::EmptyTable { .. }
            | Error::ExponentRange { .. }
            | Error::EmptyDurationRange { .. }
            | Error::ContradictoryDurations { .. }
            | Error::PrecedenceCycle { .. } => self.model_diagnostic(),
            Error::Cyclic(issue) => issue.to_diagnostic(),
        }
    }

    fn file_diagnostic(&self) -> Diagnostic {
        match self {
            Error::IncludeCycle { file, chain, span } => {
                Diagnostic::error(format!("include cycle: `{file}` includes itself"), *span)
                    .with_note(format!("the chain is {} -> {file}", chain.join(" -> ")))
            }
            Error::IncludeDepth { span, max } => {
                Diagnostic::error(format!("includes nested more than {max} deep"), *span)
            }
            Error::CannotRead {
                file,
                resolved,
                reason,
                included_at,
            } => {
                let note = format!("resolved to `{}`: {reason}", resolved.display());
                match included_at {
                    Some(span) => {
                        Diagnostic::error(format!("cannot read included file `{file}`"), *span)
                            .with_label("included here")
                            .with_note(note)
                    }
                    None => Diagnostic::error_without_span(format!("cannot read `{file}`"))
                        .with_note(note),
                }
            }
            Error::CannotReadFile {
                what,
                file,
                resolved,
                reason,
                span,
            } => {
                let what = match what {
                    FileKind::Urdf => "URDF file",
                    FileKind::Trajectory => "trajectory file",
                };
                Diagnostic::error(format!("cannot read {what} `{file}`"), *span)
                    .with_label("referenced here")
                    .with_note(format!("resolved to `{}`: {reason}", resolved.display()))
            }
            _ => unreachable_diagnostic(self),
        }
    }

    fn unit_diagnostic(&self) -> Diagnostic {
        match self {
            Error::NumberOutOfRange { text, span } => {
                Diagnostic::error(format!("the number `{text}` is out of range"), *span)
            }
            Error::OutsideSi { text, value, span } => Diagnostic::error(
                format!("`{text}` is {value:e} in SI units, out of range"),
                *span,
            )
            .with_label("this quantity")
            .with_hint(format!(
                "cellc computes in SI units (s, m, kg, J, W); a non-zero quantity must be \
                 between {:e} and {:e} in them",
                super::values::SI_RANGE.0,
                super::values::SI_RANGE.1
            )),
            Error::Unit { error, span } => {
                let hint = match error {
                    UnitError::Unknown {
                        suggestion: Some(s),
                        ..
                    } => format!("did you mean `{s}`?"),
                    UnitError::Unknown { .. } => "known units: s, ms, min, h, deg, rad, rev, m, \
                        cm, mm, kg, g, A, mA, N, J, kJ, Wh, W, kW, V, ohm, mohm, %; combine them \
                        with `*`, `/` and `^`"
                        .to_string(),
                    UnitError::PercentInProduct => "write a percentage alone, as in `50 %`; a \
                        cycle bound relative to the minimum is written `110% min`"
                        .to_string(),
                    UnitError::BadExponent { .. } => {
                        "write an exponent such as `^2` or `^-1`".to_string()
                    }
                    UnitError::FactorOutOfRange { .. } => {
                        "write the quantity in a unit closer to SI".to_string()
                    }
                };
                Diagnostic::error(error.to_string(), *span)
                    .with_label("in this unit")
                    .with_hint(hint)
            }
            Error::WrongUnit {
                expected,
                unit,
                found,
                span,
                applies_to,
            } => {
                let d = Diagnostic::error(
                    format!(
                        "wrong unit: expected {}, found `{unit}`",
                        expected.describe()
                    ),
                    *span,
                )
                .with_label(format!("this is {}", name_of(*found)));
                match applies_to {
                    Some(v) => d.with_secondary(*v, "applies to this value"),
                    None => d,
                }
            }
            Error::MissingUnit {
                expected,
                number,
                span,
            } => Diagnostic::error(
                format!("missing unit: expected {}", expected.describe()),
                *span,
            )
            .with_label("no unit")
            .with_hint(format!(
                "write the unit after the number, e.g. `{number} {}`",
                expected.example_unit()
            )),
            Error::UnitTwice { inner, span, outer } => match inner {
                UnitOwner::Value => {
                    Diagnostic::error("this value has a unit of its own and a vector unit", *span)
                        .with_secondary(*outer, "the vector's unit")
                        .with_hint("write the unit either after every value or once after `]`")
                }
                UnitOwner::Vector => {
                    Diagnostic::error("this vector has a unit of its own and an outer unit", *span)
                        .with_secondary(*outer, "the outer unit")
                        .with_hint("write the unit once, after the outermost `]`")
                }
            },
            Error::MissingCoefficientUnit { k, number, span } => {
                let example = coefficient_unit(*k);
                Diagnostic::error(
                    format!("missing unit: the coefficient of d^{k} is in {example}"),
                    *span,
                )
                .with_label("no unit")
                .with_hint(format!(
                    "E(d) is in J and d in s, so write e.g. `{number} {example}`"
                ))
            }
            Error::WrongCoefficientUnit {
                k,
                unit,
                found,
                span,
            } => Diagnostic::error(
                format!(
                    "wrong unit: the coefficient of d^{k} must be in {}, found `{unit}`",
                    coefficient_unit(*k)
                ),
                *span,
            )
            .with_label(format!("this is {}", name_of(*found)))
            .with_hint("each term c * d^k must be an energy, with d in s"),
            _ => unreachable_diagnostic(self),
        }
    }

    fn limits_diagnostic(&self) -> Diagnostic {
        let Error::OutsideLimits {
            what,
            joint,
            value,
            limits: (lo, hi),
            angular,
            span,
            declared_at,
            builtin,
        } = self
        else {
            return unreachable_diagnostic(self);
        };
        let show = |v: f64| {
            if *angular {
                format!("{} deg", fmt_num(v.to_degrees()))
            } else {
                format!("{} m", fmt_num(v))
            }
        };
        let what = match what {
            Posed::HomePose => "the home pose",
            Posed::Waypoint => "this waypoint",
        };
        let d = Diagnostic::error(
            format!(
                "{what} puts joint {} at {}, outside its limits [{}, {}]",
                joint + 1,
                show(*value),
                show(*lo),
                show(*hi)
            ),
            *span,
        )
        .with_label(format!("joint {} out of range", joint + 1));
        match (declared_at, builtin) {
            (Some(ls), _) => d.with_secondary(*ls, "limits declared here"),
            (None, Some(name)) => d.with_note(format!(
                "these are the limits of the built-in `{name}` model"
            )),
            (None, None) => d,
        }
    }

    fn model_diagnostic(&self) -> Diagnostic {
        match self {
            Error::StretchBelowOne { span } => Diagnostic::error(
                "the stretch must be greater than 1 (durations run from the time-optimal T0 to \
                 stretch × T0)",
                *span,
            ),
            Error::DhWithoutLinks { span } => Diagnostic::error(
                "a DH robot needs at least one `link { … }`",
                *span,
            )
            .with_hint("add `link { a 0.4 m; alpha 0 deg; d 0 m; theta 0 deg; mass 5 kg; com [0.2, 0, 0] m; inertia [0.01, 0.1, 0.1, 0, 0, 0] kg*m^2 }`"),
            Error::LinkOutsideDh { robot, span } => {
                Diagnostic::error("`link` rows belong to a DH robot", *span).with_hint(format!(
                    "declare the robot as `robot {robot}: dh standard {{ … }}`"
                ))
            }
            Error::LinkWithoutMass { span } => {
                Diagnostic::error("a DH link needs its `mass`", *span)
                    .with_hint("add e.g. `mass 5 kg` (write `mass 0 kg` for a massless link)")
            }
            Error::EmptyTask { task, span } => {
                Diagnostic::error(format!("task `{task}` has no operations"), *span)
                    .with_hint("add `move`, `hold` or `op` lines inside `{ … }`")
            }
            Error::NoHomePose {
                robot,
                span,
                robot_span,
            } => Diagnostic::error(format!("robot `{robot}` has no home pose"), *span)
                .with_label("`home` used here")
                .with_secondary(*robot_span, "robot declared here")
                .with_hint("declare it in the robot, e.g. `home [0, 0, 0, 0, 0, 0] deg`"),
            Error::TableNotIncreasing { span } => {
                Diagnostic::error("table durations must increase strictly", *span)
                    .with_label("not longer than the previous duration")
            }
            Error::EmptyTable { span } => {
                Diagnostic::error("an energy table needs at least one point", *span)
            }
            Error::ExponentRange { span } => Diagnostic::error(
                "the exponent of `d` must be an integer from -9 to 9",
                *span,
            ),
            Error::EmptyDurationRange { span } => {
                Diagnostic::error("the duration range is empty", *span)
                    .with_label("the shortest duration exceeds the longest")
            }
            Error::ContradictoryDurations { min, max } => {
                Diagnostic::error("the duration bounds are contradictory", *min)
                    .with_label("the shortest duration")
                    .with_secondary(*max, "exceeds the longest")
            }
            Error::PrecedenceCycle { ops, span, others } => precedence_cycle(ops, *span, others),
            _ => unreachable_diagnostic(self),
        }
    }
}

/// A variant routed to the wrong group: cannot happen, but says what it is if it does.
fn unreachable_diagnostic(e: &Error) -> Diagnostic {
    Diagnostic::error_without_span(format!("internal error: unrendered `{}`", e.kind()))
}

fn unknown_name(kind: &NameKind, name: &str, span: Span, candidates: &[String]) -> Diagnostic {
    let near = closest(name, candidates.iter().map(String::as_str));
    let list = candidates.join(", ");
    let did_you_mean = near.map(|c| format!("did you mean `{c}`?"));
    let (d, hint) = match kind {
        NameKind::Robot => {
            let fallback = if candidates.is_empty() {
                Some("declare it with `robot NAME: puma560 { … }`".to_string())
            } else if candidates.len() <= 8 {
                Some(format!("the robots are: {list}"))
            } else {
                None
            };
            let d = Diagnostic::error(format!("no robot named `{name}`"), span)
                .with_label("unknown robot");
            (d, did_you_mean.or(fallback))
        }
        NameKind::Zone => {
            let d = Diagnostic::error(format!("no zone named `{name}`"), span)
                .with_label("unknown zone");
            (
                d,
                did_you_mean.or(Some(format!("declare it with `zone {name}`"))),
            )
        }
        NameKind::OpOrTask { robot } => {
            let d = Diagnostic::error(
                format!("robot `{robot}` has no operation or task named `{name}`"),
                span,
            )
            .with_label("unknown name");
            (d, near.map(|c| format!("did you mean `{robot}.{c}`?")))
        }
        NameKind::Mode { robot } => {
            let d = Diagnostic::error(
                format!("robot `{robot}` has no power-saving mode named `{name}`"),
                span,
            )
            .with_label("unknown mode");
            let fallback = if list.is_empty() {
                format!("declare it in the robot's `standstill {{ {name} after T at P }}`")
            } else {
                format!("its modes: {list}")
            };
            (d, did_you_mean.or(Some(fallback)))
        }
        NameKind::Model => {
            let d = Diagnostic::error(format!("no built-in robot model named `{name}`"), span)
                .with_label("unknown model");
            let fallback = format!(
                "built-in models: {list}; or use `urdf \"file\" from \"base\" to \"tip\"` or `dh standard {{ … }}`"
            );
            (d, did_you_mean.or(Some(fallback)))
        }
        NameKind::DhConvention => {
            let d = Diagnostic::error(format!("unknown DH convention `{name}`"), span);
            let fallback = "write `dh standard` or `dh modified`".to_string();
            (d, did_you_mean.or(Some(fallback)))
        }
        NameKind::JointType => {
            let d = Diagnostic::error(format!("unknown joint type `{name}`"), span);
            let hint = "write `link revolute { … }` or `link prismatic { … }`".to_string();
            (d, Some(hint))
        }
        NameKind::Key(section) => {
            let what = section.noun();
            let d = Diagnostic::error(format!("unknown {what} `{name}`"), span)
                .with_label(format!("not a {what}"));
            (d, did_you_mean.or(Some(format!("known: {list}"))))
        }
        NameKind::Word { setting } => {
            let d = Diagnostic::error(format!("`{name}` is not a valid {setting}"), span);
            (d, did_you_mean.or(Some(format!("choose one of: {list}"))))
        }
    };
    match hint {
        Some(h) => d.with_hint(h),
        None => d,
    }
}

fn duplicate(what: &Duplicated, span: Span, first: Span) -> Diagnostic {
    let (message, first_label) = match what {
        Duplicated::CellBlock => {
            return Diagnostic::error("a second `cell` block", span)
                .with_secondary(first, "the first one")
                .with_hint("merge the settings into one block");
        }
        Duplicated::Zone(n) => (
            format!("zone `{n}` is declared twice"),
            "first declared here",
        ),
        Duplicated::Robot(n) => (
            format!("robot `{n}` is declared twice"),
            "first declared here",
        ),
        Duplicated::Setting(k) => (format!("`{k}` is set twice"), "first set here"),
        Duplicated::RobotItem { key, robot } => (
            format!("`{key}` is given twice for robot `{robot}`"),
            "first given here",
        ),
        Duplicated::Mode(n) => (
            format!("power-saving mode `{n}` is declared twice"),
            "first declared here",
        ),
        Duplicated::Name { name, robot } => {
            return Diagnostic::error(
                format!("`{name}` is already a name of robot `{robot}`"),
                span,
            )
            .with_secondary(first, "first declared here")
            .with_hint("task and operation names must be unique per robot");
        }
        Duplicated::Idle => (
            "the idle power is given twice".to_string(),
            "first given here",
        ),
        Duplicated::DurationBound { shortest } => {
            let which = if *shortest { "shortest" } else { "longest" };
            (
                format!("the {which} duration is given twice"),
                "first given here",
            )
        }
        Duplicated::PolyTerm(k) => {
            return Diagnostic::error(format!("two terms with d^{k}"), span)
                .with_secondary(first, "the first one")
                .with_hint("add the coefficients into one term");
        }
    };
    Diagnostic::error(message, span).with_secondary(first, first_label)
}

fn count_mismatch(what: &Counted, found: usize, span: Span) -> Diagnostic {
    match what {
        Counted::JointList { key, robot, joints } => Diagnostic::error(
            format!("`{key}` has {found} values but robot `{robot}` has {joints} joints"),
            span,
        )
        .with_hint(format!(
            "give one value for every joint, or {joints} values"
        )),
        Counted::Waypoint { expected, basis } => {
            let basis = match basis {
                JointCountBasis::Robot(r) => format!("robot `{r}` has {expected} joints"),
                JointCountBasis::Home(r) => format!("the home pose of `{r}` has {expected}"),
                JointCountBasis::FirstWaypoint => format!("the first waypoint has {expected}"),
            };
            Diagnostic::error(
                format!("this waypoint has {found} values but {basis}"),
                span,
            )
            .with_label(format!("{found} values"))
        }
        Counted::Vector { of, expected } => {
            let what = match of {
                VectorOf::Gravity => "gravity",
                VectorOf::CentreOfMass => "a centre of mass",
                VectorOf::Inertia => "an inertia",
            };
            Diagnostic::error(
                format!("{what} needs {expected} values, found {found}"),
                span,
            )
            .with_label(format!("{found} values"))
        }
        Counted::Inertia => Diagnostic::error(
            format!(
                "an inertia has 3 values `[xx, yy, zz]` or 6 `[xx, yy, zz, xy, xz, yz]`, found {found}"
            ),
            span,
        ),
        Counted::Range => Diagnostic::error(
            format!("a range has two values `[min, max]`, found {found}"),
            span,
        ),
        Counted::Waypoints => Diagnostic::error(
            format!("a motion needs at least two waypoints, found {found}"),
            span,
        )
        .with_hint(
            "start the path where the previous operation ends, e.g. `through [home, [..]] deg`",
        ),
    }
}

fn expected_form(expected: &Expected, span: Span) -> Diagnostic {
    match expected {
        Expected::Quantity(q) => Diagnostic::error(format!("expected {} here", q.describe()), span)
            .with_label("not a number"),
        Expected::QuantityNotHome(q) => {
            Diagnostic::error(format!("expected {}", q.describe()), span)
        }
        Expected::OneOf(choices) => {
            Diagnostic::error(format!("expected one of: {}", choices.join(", ")), span)
                .with_label("not a word")
        }
        Expected::WholeNumberNoUnit => {
            Diagnostic::error("expected a whole number without a unit", span)
                .with_label("remove this unit")
        }
        Expected::WholeNumber { lo, hi, found } => Diagnostic::error(
            format!("expected a whole number from {lo} to {hi}, found `{found}`"),
            span,
        ),
        Expected::Range => Diagnostic::error("a position limit is a range `[min, max]`", span)
            .with_hint("write `position [-160, 160] deg`, or one `[min, max]` per joint"),
        Expected::RangePerJoint => {
            Diagnostic::error("expected a range `[min, max]` for each joint", span)
        }
        Expected::Waypoint => {
            Diagnostic::error("a waypoint is a vector of joint values or `home`", span)
                .with_hint("write the path as `through [home, [0, 45, 90, 0, 0, 0]] deg`")
        }
        Expected::HomeVector => Diagnostic::error("`home` is a vector of joint values", span)
            .with_hint("write e.g. `home [0, 45, 180, 0, 45, 0] deg`"),
        Expected::Vector(VectorOf::Gravity) => {
            Diagnostic::error("gravity is a vector `[x, y, z] m/s^2`", span)
        }
        Expected::Vector(VectorOf::CentreOfMass) => {
            Diagnostic::error("a centre of mass is a vector `[x, y, z] m`", span)
        }
        Expected::Vector(VectorOf::Inertia) => Diagnostic::error(
            "an inertia is a vector `[xx, yy, zz, xy, xz, yz] kg*m^2`",
            span,
        ),
    }
}

fn property_shape(key: &str, shape: Shape, span: Span) -> Diagnostic {
    match shape {
        Shape::Single => Diagnostic::error(format!("`{key}` takes a single value"), span)
            .with_label("expected a number with its unit"),
        Shape::Block => Diagnostic::error(format!("`{key}` takes a block `{{ … }}`"), span),
        Shape::Value => Diagnostic::error(format!("`{key}` takes a value or a vector"), span),
    }
}

fn out_of_range(
    what: &str,
    rule: Rule,
    per_joint: bool,
    joint: Option<usize>,
    value: f64,
    span: Span,
) -> Diagnostic {
    let message = match (rule, per_joint) {
        (Rule::Positive, false) => format!("{what} must be positive"),
        (Rule::NonNegative, false) => format!("{what} must not be negative"),
        (rule, true) => {
            let word = match rule {
                Rule::Positive => "positive",
                Rule::NonNegative => "non-negative",
            };
            match joint {
                Some(j) => format!(
                    "{what} must be {word}, but joint {} has {}",
                    j + 1,
                    fmt_num(value)
                ),
                None => format!("{what} must be {word}"),
            }
        }
    };
    let label = if value == 0.0 { "zero" } else { "negative" };
    Diagnostic::error(message, span).with_label(label)
}

fn precedence_cycle(ops: &[String], span: Span, others: &[Span]) -> Diagnostic {
    let on_it = ops[..ops.len().saturating_sub(1)].join(", ");
    let mut d = Diagnostic::error(format!("precedence cycle: {}", ops.join(" -> ")), span)
        .with_label("this precedence closes the cycle")
        .with_note(format!(
            "each operation must start after the one before it finishes, so none of {on_it} can start"
        ))
        .with_hint("remove one of these precedences, or relax it");
    for s in others {
        d = d.with_secondary(*s, "part of the cycle");
    }
    d
}

/// The unit of the coefficient of `d^k`: energy × time^-k.
fn coefficient_unit(k: i32) -> String {
    match k {
        0 => "J".to_string(),
        1 => "J/s".to_string(),
        -1 => "J*s".to_string(),
        k if k > 0 => format!("J/s^{k}"),
        k => format!("J*s^{}", -k),
    }
}

impl Warning {
    /// The kind of warning, in kebab case.
    pub fn kind(&self) -> &'static str {
        match self {
            Warning::MotionStartsElsewhere { .. } => "motion-starts-elsewhere",
            Warning::TaskEndsElsewhere { .. } => "task-ends-elsewhere",
            Warning::NoRobots { .. } => "no-robots",
        }
    }

    /// The warning as a diagnostic.
    pub fn to_diagnostic(&self) -> Diagnostic {
        match self {
            Warning::MotionStartsElsewhere {
                op,
                after_motion,
                span,
            } => {
                let from = if *after_motion {
                    "the end of the previous motion"
                } else {
                    "the home pose"
                };
                Diagnostic::warning(format!("`{op}` does not start at {from}"), *span)
                    .with_label("the robot is elsewhere when this motion starts")
                    .with_hint("start each motion where the previous one ends (`home` for a task's first motion)")
            }
            Warning::TaskEndsElsewhere { task, span } => Diagnostic::warning(
                format!("task `{task}` does not end at the home pose"),
                *span,
            )
            .with_label("the last motion ends here")
            .with_hint(
                "a task starts and ends at the robot's home pose; end the last motion at `home`",
            ),
            Warning::NoRobots { span } => Diagnostic::warning("the cell has no robots", *span)
                .with_hint("declare one with `robot NAME: puma560 { … }`"),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_diagnostic().message)
    }
}
