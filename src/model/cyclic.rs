//! A cyclic cell with alternatives: the problem of the public robotic-cell benchmark (Bukata,
//! Šůcha, Hanzálek, Burget, IEEE TII 13(1), 2017), resolved and in SI units.
//!
//! In: nothing (plain data, built by `import` from the datasets' XML). Out: [`CyclicCell`] —
//! robots whose work is a closed cycle of *static* activities (the robot stands at one of several
//! alternative locations, in one of its power-saving modes) joined by *dynamic* activities (one
//! of several alternative movements between the chosen locations, each with a given energy
//! function `E(d) = Σ c_k d^k`), repeated with the period [`CyclicCell::cycle`]; time lags with a
//! length and a height (cycle offset) between any two activities; spatial compatibility of
//! hand-over locations; collisions between locations or movements of two robots, modulo the
//! period.
//!
//! Every item keeps the [`Span`] it was read from, so a later stage can point at it.

use crate::span::Span;

/// Where an activity is: robot index and, within the robot, the index of the static or dynamic
/// activity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ActRef {
    /// `CyclicCell::robots[r].statics[i]`.
    Static(usize, usize),
    /// `CyclicCell::robots[r].dynamics[i]`.
    Dynamic(usize, usize),
}

impl ActRef {
    /// The robot index.
    pub fn robot(self) -> usize {
        match self {
            ActRef::Static(r, _) | ActRef::Dynamic(r, _) => r,
        }
    }
}

/// One alternative of an activity: a location of a static activity or a movement of a dynamic
/// one (the datasets' "activity mode").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ModeRef {
    /// Location `loc` of static activity `statics[act]` of robot `robot`.
    Location {
        /// Robot index.
        robot: usize,
        /// Static activity index.
        act: usize,
        /// Location index within the activity.
        loc: usize,
    },
    /// Movement `mov` of dynamic activity `dynamics[act]` of robot `robot`.
    Movement {
        /// Robot index.
        robot: usize,
        /// Dynamic activity index.
        act: usize,
        /// Movement index within the activity.
        mov: usize,
    },
}

impl ModeRef {
    /// The activity this alternative belongs to.
    pub fn activity(self) -> ActRef {
        match self {
            ModeRef::Location { robot, act, .. } => ActRef::Static(robot, act),
            ModeRef::Movement { robot, act, .. } => ActRef::Dynamic(robot, act),
        }
    }
}

/// A cyclic cell: every robot repeats its cycle with period `cycle`.
#[derive(Debug, Clone)]
pub struct CyclicCell {
    /// The instance's name (or a name made from the file and the instance's index).
    pub name: String,
    /// Its description, if any.
    pub desc: Option<String>,
    /// The period (production cycle time), s.
    pub cycle: f64,
    /// Robots in file order.
    pub robots: Vec<CyclicRobot>,
    /// Time lags `s_to − s_from ≥ length − height · cycle`.
    pub lags: Vec<TimeLag>,
    /// Spatial compatibility, per inter-robot operation: pairs of locations a hand-over may use.
    pub compatibility: Vec<Vec<(ModeRef, ModeRef)>>,
    /// Pairs of alternatives (locations or movements of two robots) that may not overlap in time,
    /// modulo the period.
    pub collisions: Vec<Collision>,
    /// Span of the instance element.
    pub span: Span,
}

/// A robot of a cyclic cell.
#[derive(Debug, Clone)]
pub struct CyclicRobot {
    /// Its name.
    pub name: String,
    /// Its description, if any.
    pub desc: Option<String>,
    /// Power-saving modes, in file order.
    pub modes: Vec<PowerMode>,
    /// Static activities (the robot stands still).
    pub statics: Vec<StaticActivity>,
    /// Dynamic activities (the robot moves between two static activities).
    pub dynamics: Vec<DynamicActivity>,
    /// Index of the static activity that closes the cycle (its successor starts the next one).
    pub last: usize,
    /// Span of the robot element.
    pub span: Span,
}

/// A power-saving mode of a robot.
#[derive(Debug, Clone)]
pub struct PowerMode {
    /// The dataset's id (`pid`).
    pub id: u32,
    /// Its name (the element's name, or the comment before its first child, or `pid N`).
    pub name: String,
    /// A static activity in this mode lasts at least this long (switching there and back), s.
    pub min_idle: f64,
    /// Input power in this mode where the location gives none, W (`None`: not given).
    pub power: Option<f64>,
    /// Span of the element.
    pub span: Span,
}

/// A static activity: the robot stands at one of `locations` for a duration in `[min, max]`.
#[derive(Debug, Clone)]
pub struct StaticActivity {
    /// The dataset's activity id (`aid`).
    pub id: u32,
    /// Name, if any.
    pub name: Option<String>,
    /// Description, if any.
    pub desc: Option<String>,
    /// Shortest duration, s.
    pub min: f64,
    /// Longest duration, s.
    pub max: f64,
    /// Alternative locations.
    pub locations: Vec<Location>,
    /// Span of the element.
    pub span: Span,
}

/// One alternative location of a static activity.
#[derive(Debug, Clone)]
pub struct Location {
    /// The dataset's location id (`lid`).
    pub id: u32,
    /// The point (a pose of the robot), unique in the cell.
    pub point: u32,
    /// Input power per mode of the robot (index as `CyclicRobot::modes`), W: the location's own
    /// value, else the mode's; `None` where neither is given (the mode cannot be used here).
    pub power: Vec<Option<f64>>,
    /// Span of the element.
    pub span: Span,
}

/// A dynamic activity: one of `movements` from static activity `from` to static activity `to`.
#[derive(Debug, Clone)]
pub struct DynamicActivity {
    /// The dataset's activity id (`aid`).
    pub id: u32,
    /// Name, if any.
    pub name: Option<String>,
    /// Description, if any.
    pub desc: Option<String>,
    /// Index of the static activity it leaves.
    pub from: usize,
    /// Index of the static activity it enters.
    pub to: usize,
    /// Alternative movements.
    pub movements: Vec<Movement>,
    /// Span of the element.
    pub span: Span,
}

/// One alternative movement between a location of `from` and a location of `to`.
#[derive(Debug, Clone)]
pub struct Movement {
    /// The dataset's movement id (`mid`).
    pub id: u32,
    /// Index of the location it leaves, within the `from` activity.
    pub from_loc: usize,
    /// Index of the location it enters, within the `to` activity.
    pub to_loc: usize,
    /// Shortest duration, s.
    pub min: f64,
    /// Longest duration, s.
    pub max: f64,
    /// Energy function `E(d) = Σ c_k d^k`: pairs `(k, c_k)`, J.
    pub energy: Vec<(i32, f64)>,
    /// Span of the element.
    pub span: Span,
}

impl Movement {
    /// `E(d)`, J.
    pub fn energy_at(&self, d: f64) -> f64 {
        self.energy.iter().map(|&(k, c)| c * d.powi(k)).sum()
    }
}

/// Samples of an energy function's second derivative checked for convexity.
pub const CONVEXITY_SAMPLES: usize = 64;

/// The degrees a movement's energy function may have: `-9..=9`, as a `given` energy of an
/// ordinary cell.
pub const DEGREES: std::ops::RangeInclusive<i32> = -9..=9;

/// The most energy a movement may take, J: the largest value the ordinary cell's units accept
/// (`SI_RANGE`). Beyond it the MILP's coefficients leave what HiGHS solves reliably.
pub const MAX_ENERGY: f64 = 1e12;

/// The most power a location, a mode or an idle robot may draw, W: as [`MAX_ENERGY`], the
/// largest value the ordinary cell's units accept.
pub const MAX_POWER: f64 = 1e12;

/// Why `E(d) = Σ c_k d^k` cannot be a movement's energy function on `[min, max]` (the MILP's
/// epigraph needs it finite and convex; an energy is never negative), checked the same way by
/// every front end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EnergyFault {
    /// A degree outside [`DEGREES`].
    Degree(i32),
    /// Not finite at `min` or `max`.
    NotFinite,
    /// Above [`MAX_ENERGY`] at this duration, s.
    TooLarge(f64),
    /// Below zero at this duration, s (its minimum on the range).
    Negative(f64),
    /// Its second derivative is negative at this duration, s (sampled at
    /// [`CONVEXITY_SAMPLES`] + 1 evenly spread durations).
    NotConvex(f64),
}

/// Checks `terms` (pairs `(k, c_k)`) on `[min, max]`: the degrees, finite at both ends,
/// convex, at most [`MAX_ENERGY`] (a convex function is largest at an end) and not negative
/// at its minimum.
pub fn energy_fault(terms: &[(i32, f64)], min: f64, max: f64) -> Option<EnergyFault> {
    if let Some(&(k, _)) = terms.iter().find(|(k, _)| !DEGREES.contains(k)) {
        return Some(EnergyFault::Degree(k));
    }
    let value = |d: f64| terms.iter().map(|&(k, c)| c * d.powi(k)).sum::<f64>();
    if !(value(min).is_finite() && value(max).is_finite()) {
        return Some(EnergyFault::NotFinite);
    }
    if let Some(f) = convexity_fault(terms, min, max) {
        return Some(f);
    }
    if let Some(&d) = [min, max].iter().find(|&&d| value(d) > MAX_ENERGY) {
        return Some(EnergyFault::TooLarge(d));
    }
    let low = convex_minimum(&value, min, max);
    let scale = value(min).abs().max(value(max).abs());
    (value(low) < -1e-9 * (1.0 + scale)).then_some(EnergyFault::Negative(low))
}

/// The minimiser of a convex `f` on `[a, b]` (golden-section search to 1e-12 of the range).
fn convex_minimum(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let tol = 1e-12 * (b - a).abs();
    for _ in 0..200 {
        if b - a <= tol {
            break;
        }
        let (x1, x2) = (b - g * (b - a), a + g * (b - a));
        if f(x1) <= f(x2) {
            b = x2;
        } else {
            a = x1;
        }
    }
    let m = 0.5 * (a + b);
    [a, m, b]
        .into_iter()
        .fold(m, |best, x| if f(x) < f(best) { x } else { best })
}

/// [`EnergyFault::NotConvex`] at the first sampled duration with a negative second derivative.
fn convexity_fault(terms: &[(i32, f64)], min: f64, max: f64) -> Option<EnergyFault> {
    let value = |d: f64| terms.iter().map(|&(k, c)| c * d.powi(k)).sum::<f64>();
    let second = |d: f64| {
        terms
            .iter()
            .map(|&(k, c)| c * f64::from(k) * f64::from(k - 1) * d.powi(k - 2))
            .sum::<f64>()
    };
    (0..=CONVEXITY_SAMPLES)
        .map(|i| min + (max - min) * i as f64 / CONVEXITY_SAMPLES as f64)
        .find(|&d| second(d) < -1e-9 * (1.0 + value(d).abs()))
        .map(EnergyFault::NotConvex)
}

/// A time lag: `s_to − s_from ≥ length − height · cycle` (starts of the two activities).
#[derive(Debug, Clone)]
pub struct TimeLag {
    /// The earlier activity.
    pub from: ActRef,
    /// The later activity.
    pub to: ActRef,
    /// Length, s (may be negative).
    pub length: f64,
    /// Height: how many cycles later `to` happens.
    pub height: i32,
    /// Span of the element.
    pub span: Span,
}

/// Two alternatives of two robots that may not overlap in time (modulo the period) when both
/// are chosen.
#[derive(Debug, Clone)]
pub struct Collision {
    /// One alternative.
    pub a: ModeRef,
    /// The other.
    pub b: ModeRef,
    /// Span of the element.
    pub span: Span,
}

impl CyclicCell {
    /// The static activity `i` of robot `r`.
    pub fn static_act(&self, r: usize, i: usize) -> &StaticActivity {
        &self.robots[r].statics[i]
    }

    /// A readable label of an activity: `robot.aN`.
    pub fn label(&self, a: ActRef) -> String {
        match a {
            ActRef::Static(r, i) => {
                format!("{}.a{}", self.robots[r].name, self.robots[r].statics[i].id)
            }
            ActRef::Dynamic(r, i) => {
                format!("{}.a{}", self.robots[r].name, self.robots[r].dynamics[i].id)
            }
        }
    }

    /// A readable label of an alternative: `robot.aN@lM` or `robot.aN#mM`.
    pub fn mode_label(&self, m: ModeRef) -> String {
        match m {
            ModeRef::Location { robot, act, loc } => format!(
                "{}@l{}",
                self.label(ActRef::Static(robot, act)),
                self.robots[robot].statics[act].locations[loc].id
            ),
            ModeRef::Movement { robot, act, mov } => format!(
                "{}#m{}",
                self.label(ActRef::Dynamic(robot, act)),
                self.robots[robot].dynamics[act].movements[mov].id
            ),
        }
    }
}
