//! The syntax tree of one `.cell` file: what the parser produces and lowering consumes.
//!
//! In: nothing (plain data built by [`super::parse`]). Out: items exactly as written — names are
//! not resolved and numbers keep the unit text they were written with; every node carries the
//! [`Span`] of its source text.

use crate::span::Span;

/// One parsed file.
#[derive(Debug, Clone, PartialEq)]
pub struct File {
    /// Top-level items in source order.
    pub items: Vec<Item>,
}

/// A top-level item.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// `include "lib.cell"`.
    Include(Include),
    /// `cell "name" { … }`.
    Cell(CellBlock),
    /// `robot name: source { … }`.
    Robot(Robot),
    /// `zone a, b`.
    Zone(ZoneDecl),
    /// `task robot.name [after …] { … }`.
    Task(Task),
    /// `precedence a.x after b.y [+ lag]`.
    Precedence(PrecedenceDecl),
    /// `robot name: cyclic { … }`: a robot of a cyclic cell.
    CyclicRobot(CyclicRobot),
    /// `lag a.x -> b.y length [height h]`.
    Lag(LagDecl),
    /// `compatible { a.x at p, b.y at q … }`.
    Compatible(CompatibleDecl),
    /// `collision a.x at p, b.y at q -> r`.
    Collision(CollisionDecl),
}

/// `include "path"`.
#[derive(Debug, Clone, PartialEq)]
pub struct Include {
    /// The path as written, relative to the including file.
    pub path: Str,
    /// The whole item.
    pub span: Span,
}

/// A name as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Ident {
    /// The name.
    pub name: String,
    /// Where it was written.
    pub span: Span,
}

/// A string literal, unescaped.
#[derive(Debug, Clone, PartialEq)]
pub struct Str {
    /// The value without quotes, escapes resolved.
    pub value: String,
    /// Span including the quotes.
    pub span: Span,
}

/// A unit expression as written, e.g. `N*m/A`.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// The text.
    pub text: String,
    /// Where it was written.
    pub span: Span,
}

/// A number with an optional unit: `2.5 kg`, `110 %`, `3`.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// The number as written (parsed by lowering).
    pub number: String,
    /// Span of the number alone.
    pub number_span: Span,
    /// The unit, if any.
    pub unit: Option<Unit>,
    /// Span of number and unit.
    pub span: Span,
}

/// An element of a vector or a vector-valued property.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number with optional unit.
    Quantity(Quantity),
    /// A nested vector.
    Vector(Vector),
    /// The keyword `home` (the robot's home pose, in waypoint lists).
    Home(Span),
}

impl Value {
    /// The span of the value.
    pub fn span(&self) -> Span {
        match self {
            Value::Quantity(q) => q.span,
            Value::Vector(v) => v.span,
            Value::Home(s) => *s,
        }
    }
}

/// `[a, b, …] unit?`.
#[derive(Debug, Clone, PartialEq)]
pub struct Vector {
    /// Elements.
    pub items: Vec<Value>,
    /// A trailing unit that applies to every element without one.
    pub unit: Option<Unit>,
    /// Span including the trailing unit.
    pub span: Span,
}

/// The value of a generic property.
#[derive(Debug, Clone, PartialEq)]
pub enum PropValue {
    /// A number or vector.
    Value(Value),
    /// A string.
    Str(Str),
    /// A bare word (`dynamic`, `auto`, …).
    Word(Ident),
    /// A nested block of properties.
    Block(Vec<Property>),
}

/// `key value` or `key { … }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Property {
    /// The key.
    pub key: Ident,
    /// The value.
    pub value: PropValue,
    /// The whole entry.
    pub span: Span,
}

/// `cell "name" { settings }`.
#[derive(Debug, Clone, PartialEq)]
pub struct CellBlock {
    /// Optional name.
    pub name: Option<Str>,
    /// Settings in order.
    pub settings: Vec<Setting>,
    /// The whole block.
    pub span: Span,
}

/// One cell setting.
#[derive(Debug, Clone, PartialEq)]
pub enum Setting {
    /// `cycle <= …`.
    Cycle(CycleExpr, Span),
    /// Any other `key value`.
    Property(Property),
}

/// The right-hand side of `cycle <=`.
#[derive(Debug, Clone, PartialEq)]
pub enum CycleExpr {
    /// `110% min`: the number before `%`.
    Relative {
        /// The percentage as written.
        percent: String,
        /// Span of the whole bound.
        span: Span,
    },
    /// An absolute time.
    Absolute(Quantity),
}

/// `robot name: source { items }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// The robot's name.
    pub name: Ident,
    /// Where its model comes from.
    pub source: RobotSource,
    /// Body items in order.
    pub items: Vec<RobotItem>,
    /// The whole declaration.
    pub span: Span,
}

/// The model source of a robot.
#[derive(Debug, Clone, PartialEq)]
pub enum RobotSource {
    /// A built-in model name.
    Builtin(Ident),
    /// `urdf "file" from "base" to "tip"`.
    Urdf {
        /// The file.
        file: Str,
        /// Base link.
        base: Str,
        /// Tip link.
        tip: Str,
    },
    /// `dh standard|modified`.
    Dh {
        /// The convention word.
        convention: Ident,
    },
}

/// An item in a robot's body.
#[derive(Debug, Clone, PartialEq)]
pub enum RobotItem {
    /// `link [revolute|prismatic] { … }` of a DH robot.
    Link(Link),
    /// `payload m at [..] [inertia [..]]`.
    Payload(Payload),
    /// `standstill { mode after t at p; … }`.
    Standstill(Vec<Mode>, Span),
    /// `idle P (MODE P, …)`: the power at the home pose.
    Idle(IdleClause),
    /// `motors { … }`, `limits { … }`, `home [..]`, …
    Property(Property),
}

/// A DH table row.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// `revolute` or `prismatic` (default revolute).
    pub kind: Option<Ident>,
    /// `a`, `alpha`, `d`, `theta`, `mass`, `com`, `inertia`.
    pub props: Vec<Property>,
    /// The whole row.
    pub span: Span,
}

/// `payload 2.5 kg at [..] m [inertia [..] kg*m^2]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Payload {
    /// Mass.
    pub mass: Quantity,
    /// Centre of mass.
    pub com: Vector,
    /// Inertia about the centre of mass.
    pub inertia: Option<Vector>,
    /// The whole item.
    pub span: Span,
}

/// A power-saving mode: `brakes after 2 s at 40 W`.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Mode name.
    pub name: Ident,
    /// Minimum idle time.
    pub after: Quantity,
    /// Power in the mode.
    pub power: Quantity,
    /// The whole entry.
    pub span: Span,
}

/// `zone a, b`.
#[derive(Debug, Clone, PartialEq)]
pub struct ZoneDecl {
    /// The zones declared.
    pub names: Vec<Ident>,
    /// The whole item.
    pub span: Span,
}

/// `robot.name`, an operation or a task.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// The robot.
    pub robot: Ident,
    /// The operation or task.
    pub name: Ident,
    /// The whole reference.
    pub span: Span,
}

impl Node {
    /// `robot.name`.
    pub fn qualified(&self) -> String {
        format!("{}.{}", self.robot.name, self.name.name)
    }
}

/// `node [+ lag]` after `after`.
#[derive(Debug, Clone, PartialEq)]
pub struct Dep {
    /// What must finish first.
    pub node: Node,
    /// Minimum lag.
    pub lag: Option<Quantity>,
    /// The whole dependency.
    pub span: Span,
}

/// `task robot.name [after deps] { operations }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// `robot.name`.
    pub name: Node,
    /// Precedences written in the header.
    pub after: Vec<Dep>,
    /// Operations in order.
    pub ops: Vec<Operation>,
    /// The whole task.
    pub span: Span,
}

/// One operation.
#[derive(Debug, Clone, PartialEq)]
pub struct Operation {
    /// Its name.
    pub name: Ident,
    /// What it does.
    pub kind: OpKind,
    /// `in a, b`.
    pub zones: Vec<Ident>,
    /// `duration …` clauses.
    pub durations: Vec<DurationClause>,
    /// `idle …` clauses (at most one is valid).
    pub idle: Vec<IdleClause>,
    /// The whole operation.
    pub span: Span,
}

/// `idle P (MODE P, …)`: the power drawn waiting after an operation, at its end pose, and in
/// named power-saving modes there.
#[derive(Debug, Clone, PartialEq)]
pub struct IdleClause {
    /// Motors on.
    pub power: Quantity,
    /// Per power-saving mode.
    pub modes: Vec<(Ident, Quantity)>,
    /// The whole clause.
    pub span: Span,
}

/// The kind of an operation.
#[derive(Debug, Clone, PartialEq)]
pub enum OpKind {
    /// `move name through [..]` or `move name from "file.csv"`.
    Move(PathSpec),
    /// `hold name 1.2 s at 80 W`, or `hold name 1 s .. 5 s at 80 W`.
    Hold {
        /// Duration (the shortest of a range).
        duration: Quantity,
        /// The longest of a range.
        longest: Option<Quantity>,
        /// Power.
        power: Quantity,
    },
    /// `op name energy …`.
    Given(EnergySpec),
}

/// A motion's path as written.
#[derive(Debug, Clone, PartialEq)]
pub enum PathSpec {
    /// `through [wp, …] unit`.
    Through(Vector),
    /// `from "file.csv" [time unit] [joints unit]`.
    From {
        /// The file.
        file: Str,
        /// Unit of the time column.
        time: Option<Unit>,
        /// Unit of the joint columns.
        joints: Option<Unit>,
    },
}

/// A given energy function as written.
#[derive(Debug, Clone, PartialEq)]
pub enum EnergySpec {
    /// `table [d: E, …]`.
    Table(Vec<(Quantity, Quantity)>, Span),
    /// `c0 + c1 * d + … for min .. max`.
    Poly {
        /// Terms in order.
        terms: Vec<PolyTerm>,
        /// Shortest duration.
        min: Quantity,
        /// Longest duration.
        max: Quantity,
        /// The whole function.
        span: Span,
    },
}

/// `± c * d^k`.
#[derive(Debug, Clone, PartialEq)]
pub struct PolyTerm {
    /// A `-` was written before the term.
    pub negative: bool,
    /// The coefficient c_k.
    pub coeff: Quantity,
    /// The exponent k as written (`None`: no `* d`, k = 0; `Some("")`: `* d`, k = 1).
    pub power: Option<(String, Span)>,
    /// The whole term.
    pub span: Span,
}

/// A duration bound.
#[derive(Debug, Clone, PartialEq)]
pub enum DurationClause {
    /// `duration a .. b`.
    Range(Quantity, Quantity, Span),
    /// `duration >= a`.
    AtLeast(Quantity, Span),
    /// `duration <= b`.
    AtMost(Quantity, Span),
}

/// `precedence a.x after b.y [+ lag], …`.
#[derive(Debug, Clone, PartialEq)]
pub struct PrecedenceDecl {
    /// What starts later.
    pub after: Node,
    /// What must finish first.
    pub deps: Vec<Dep>,
    /// The whole item.
    pub span: Span,
}

/// A whole number as written: `id 3`, `height -1`.
#[derive(Debug, Clone, PartialEq)]
pub struct Integer {
    /// The digits (with an optional sign).
    pub text: String,
    /// Where.
    pub span: Span,
}

/// `robot name: cyclic { standstill { … } stay … move … }`.
#[derive(Debug, Clone, PartialEq)]
pub struct CyclicRobot {
    /// The robot's name.
    pub name: Ident,
    /// Body items in order.
    pub items: Vec<CyclicItem>,
    /// The whole declaration.
    pub span: Span,
}

/// An item of a cyclic robot's body.
#[derive(Debug, Clone, PartialEq)]
pub enum CyclicItem {
    /// `standstill { mode after t [at p] … }`.
    Modes(Vec<CyclicMode>, Span),
    /// `stay name …`: a static activity.
    Stay(Stay),
    /// `move name from -> to { … }`: a dynamic activity.
    Move(Travel),
}

/// A power-saving mode of a cyclic robot: `brakes after 2 s [at 247 W]`.
#[derive(Debug, Clone, PartialEq)]
pub struct CyclicMode {
    /// Its name.
    pub name: Ident,
    /// `id N`, if written.
    pub id: Option<Integer>,
    /// Minimal idle time.
    pub after: Quantity,
    /// Power where a location gives none.
    pub power: Option<Quantity>,
    /// The whole entry.
    pub span: Span,
}

/// `stay name [id N] min [.. max] at place, … [last]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Stay {
    /// Its name.
    pub name: Ident,
    /// `id N`, if written.
    pub id: Option<Integer>,
    /// Shortest duration.
    pub min: Quantity,
    /// Longest duration (`None`: the shortest).
    pub max: Option<Quantity>,
    /// Alternative locations.
    pub places: Vec<Place>,
    /// `last`, if written.
    pub last: Option<Span>,
    /// The whole activity.
    pub span: Span,
}

/// A location: `p0 [id N] [(mode power, …)]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Place {
    /// The point (pose) name.
    pub point: Ident,
    /// `id N`, if written.
    pub id: Option<Integer>,
    /// Power per mode at this location.
    pub powers: Vec<(Ident, Quantity)>,
    /// The whole location.
    pub span: Span,
}

/// `move name [id N] from -> to { paths }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Travel {
    /// Its name.
    pub name: Ident,
    /// `id N`, if written.
    pub id: Option<Integer>,
    /// The stay it leaves.
    pub from: Ident,
    /// The stay it enters.
    pub to: Ident,
    /// Alternative movements.
    pub paths: Vec<TravelPath>,
    /// The whole activity.
    pub span: Span,
}

/// `p0 -> p1 [id N] energy … for a .. b`.
#[derive(Debug, Clone, PartialEq)]
pub struct TravelPath {
    /// The point it leaves.
    pub from: Ident,
    /// The point it enters.
    pub to: Ident,
    /// `id N`, if written.
    pub id: Option<Integer>,
    /// Its energy function (a polynomial with its duration range).
    pub energy: EnergySpec,
    /// The whole movement.
    pub span: Span,
}

/// `lag a.x -> b.y length [height h]`.
#[derive(Debug, Clone, PartialEq)]
pub struct LagDecl {
    /// The earlier activity.
    pub from: Node,
    /// The later activity.
    pub to: Node,
    /// Length.
    pub length: Quantity,
    /// Height, if written.
    pub height: Option<Integer>,
    /// The whole item.
    pub span: Span,
}

/// A location or movement of an activity: `a.x at p` or `a.x at p -> q`.
#[derive(Debug, Clone, PartialEq)]
pub struct AltRef {
    /// The activity.
    pub node: Node,
    /// The location's point, or the point the movement leaves.
    pub point: Ident,
    /// The point the movement enters (`None`: a location).
    pub to: Option<Ident>,
    /// The whole reference.
    pub span: Span,
}

/// `compatible { a.x at p, b.y at q … }`: the location pairs of one hand-over.
#[derive(Debug, Clone, PartialEq)]
pub struct CompatibleDecl {
    /// The pairs, each with its span.
    pub pairs: Vec<(AltRef, AltRef, Span)>,
    /// The whole item.
    pub span: Span,
}

/// `collision a, b`.
#[derive(Debug, Clone, PartialEq)]
pub struct CollisionDecl {
    /// One alternative.
    pub a: AltRef,
    /// The other.
    pub b: AltRef,
    /// The whole item.
    pub span: Span,
}
