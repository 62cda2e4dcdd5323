//! Cyclic cells: `robot NAME: cyclic { … }`, `lag`, `compatible` and `collision` items to a
//! [`CyclicCell`] (the problem of the public benchmark, `model::cyclic`).
//!
//! In: the items of a cell (includes spliced in) of which at least one is cyclic
//! ([`is_cyclic_item`]). Out: the cell in SI units, names resolved to indices — or [`Issue`]s at
//! their spans, every independent one reported. The rules are those the dataset import
//! enforces on `dataset.xsd` files (`src/import/`), so that a cell written by `cellc import`
//! lowers to the same model: one static activity marked `last` per robot, points unique in the
//! cell, a power for every (location, mode), movements between locations of the two stays they
//! join, one movement per pair of points, energy functions finite and convex on their
//! durations, collisions between two robots.
//!
//! Ids (`aid`, `lid`, `mid`, `pid`) default to the position: activities are numbered in the
//! order they are written across the cell, locations, movements and modes within their
//! activity or robot; points in the order their locations are written. `id N` overrides the
//! default of an activity, location, movement or mode.

use std::collections::HashMap;

use super::error::{Duplicated, Error};
use super::task::poly_terms;
use super::values::Sink;
use crate::diagnostic::{Diagnostic, closest};
use crate::model::cyclic::{
    ActRef, Collision, CyclicCell, CyclicRobot, DynamicActivity, EnergyFault, Location, ModeRef,
    Movement, PowerMode, StaticActivity, TimeLag, energy_fault,
};
use crate::span::Span;
use crate::syntax::ast;
use crate::units::Quantity;

/// An error of a cyclic cell, as data.
#[derive(Debug, Clone, PartialEq)]
pub enum Issue {
    /// A name that refers to nothing, with the names it could have been.
    Unknown {
        /// What kind of name (`robot`, ``stay of robot `a` ``, …).
        what: String,
        /// The name as written.
        name: String,
        /// Where.
        span: Span,
        /// The names that exist.
        candidates: Vec<String>,
    },
    /// Something given twice that must be unique.
    Twice {
        /// What (``point `p0` ``, `activity id 3`, …).
        what: String,
        /// The second one.
        span: Span,
        /// The first one.
        first: Span,
    },
    /// An item of an ordinary cell in a cyclic one, or the other way round.
    Mixed {
        /// What the item is (`a task`).
        what: &'static str,
        /// Where.
        span: Span,
        /// The item that makes the cell cyclic.
        cyclic: Span,
    },
    /// A cyclic cell read by a command that schedules ordinary cells.
    NotHere {
        /// The item that makes the cell cyclic.
        span: Span,
    },
    /// No `cycle T`, or a relative one.
    Period {
        /// Where (the cell block, the relative bound or the first robot).
        span: Span,
        /// A relative bound was written.
        relative: bool,
    },
    /// A cell setting other than `cycle`.
    Setting {
        /// The key.
        key: String,
        /// Where.
        span: Span,
    },
    /// A robot without power-saving modes, stays or moves.
    Incomplete {
        /// The robot.
        robot: String,
        /// What is missing.
        missing: &'static str,
        /// The robot's name.
        span: Span,
    },
    /// No stay marked `last` in a robot.
    NoLast {
        /// The robot.
        robot: String,
        /// The robot's name.
        span: Span,
    },
    /// A location without power in one of the robot's modes.
    NoPower {
        /// The mode.
        mode: String,
        /// The location.
        span: Span,
    },
    /// A movement's end that is no location of the stay it leaves or enters.
    NotAPlace {
        /// The point.
        point: String,
        /// The stay.
        stay: String,
        /// Whether it is the end the movement leaves.
        leaves: bool,
        /// Where.
        span: Span,
    },
    /// A move without movements.
    NoPaths {
        /// The move.
        span: Span,
    },
    /// A location of a single-location stay that no movement enters (or leaves).
    Stranded {
        /// The point.
        point: String,
        /// True: nothing enters it; false: nothing leaves it.
        entering: bool,
        /// The location.
        span: Span,
    },
    /// An energy function not finite at an end of its durations.
    NotFinite {
        /// The function.
        span: Span,
    },
    /// An energy function not convex on its durations.
    NotConvex {
        /// A duration where the second derivative is negative, s.
        at: f64,
        /// The function.
        span: Span,
    },
    /// An energy function above the most a movement may take, or below zero.
    EnergyRange {
        /// Where it is out of range, s.
        at: f64,
        /// Its value there, J.
        value: f64,
        /// True: negative; false: too large.
        negative: bool,
        /// The function.
        span: Span,
    },
    /// A whole number out of its range (`id`, `height`).
    Integer {
        /// As written.
        text: String,
        /// The range (`0..=4294967295`).
        range: &'static str,
        /// Where.
        span: Span,
    },
    /// A movement named for a stay (`stay: true`) or a location for a move.
    AltKind {
        /// The activity is a stay.
        stay: bool,
        /// Where.
        span: Span,
    },
    /// A movement in a compatible pair.
    PairOfLocations {
        /// Where.
        span: Span,
    },
    /// A collision between two alternatives of one robot.
    SameRobot {
        /// The collision.
        span: Span,
    },
}

impl Issue {
    /// The kind, for fixtures and tests.
    pub fn kind(&self) -> &'static str {
        match self {
            Issue::Unknown { .. } => "cyclic-unknown-name",
            Issue::Twice { .. } => "cyclic-duplicate",
            Issue::Mixed { .. } => "cyclic-mixed",
            Issue::NotHere { .. } => "cyclic-not-here",
            Issue::Period { .. } => "cyclic-period",
            Issue::Setting { .. } => "cyclic-setting",
            Issue::Incomplete { .. } => "cyclic-incomplete",
            Issue::NoLast { .. } => "cyclic-no-last",
            Issue::NoPower { .. } => "cyclic-no-power",
            Issue::NotAPlace { .. } => "cyclic-not-a-location",
            Issue::NoPaths { .. } => "cyclic-no-movements",
            Issue::Stranded { .. } => "cyclic-stranded",
            Issue::NotFinite { .. } => "cyclic-not-finite",
            Issue::NotConvex { .. } => "cyclic-not-convex",
            Issue::EnergyRange { .. } => "cyclic-energy-range",
            Issue::Integer { .. } => "cyclic-integer",
            Issue::AltKind { .. } => "cyclic-alternative-kind",
            Issue::PairOfLocations { .. } => "cyclic-pair-of-locations",
            Issue::SameRobot { .. } => "cyclic-same-robot",
        }
    }

    /// The issue as a diagnostic.
    pub fn to_diagnostic(&self) -> Diagnostic {
        self.cell_diagnostic()
            .or_else(|| self.robot_diagnostic())
            .or_else(|| self.value_diagnostic())
            .unwrap_or_else(|| Diagnostic::error(self.kind(), Span::default()))
    }

    /// Names and the cell's structure: unknown, twice, mixed, misplaced, period, settings.
    fn cell_diagnostic(&self) -> Option<Diagnostic> {
        Some(match self {
            Issue::Unknown {
                what,
                name,
                span,
                candidates,
            } => {
                let d = Diagnostic::error(format!("no {what} named `{name}`"), *span)
                    .with_label("unknown name");
                match closest(name, candidates.iter().map(String::as_str)) {
                    Some(c) => d.with_hint(format!("did you mean `{c}`?")),
                    None if candidates.is_empty() => d,
                    None if candidates.len() <= 8 => {
                        d.with_hint(format!("known: {}", candidates.join(", ")))
                    }
                    None => d,
                }
            }
            Issue::Twice { what, span, first } => {
                Diagnostic::error(format!("{what} is given twice"), *span)
                    .with_label("second here")
                    .with_secondary(*first, "first here")
            }
            Issue::Mixed { what, span, cyclic } => {
                Diagnostic::error(format!("{what} cannot be part of a cyclic cell"), *span)
                    .with_label("not in a cyclic cell")
                    .with_secondary(*cyclic, "this makes the cell cyclic")
                    .with_note(
                        "a cyclic cell holds `robot NAME: cyclic { … }`, `lag`, `compatible` and \
                 `collision` items and a `cell` block with its `cycle`",
                    )
            }
            Issue::NotHere { span } => Diagnostic::error(
                "this is a cyclic cell: only `cellc check`, `cellc solve` and `cellc fmt` read it",
                *span,
            )
            .with_label("this makes the cell cyclic")
            .with_hint("run `cellc solve FILE.cell` for its energy-optimal cyclic schedule"),
            Issue::Period { span, relative } => {
                let d = if *relative {
                    Diagnostic::error("the period of a cyclic cell is a time", *span)
                        .with_label("relative bound")
                        .with_note("the robots of a cyclic cell repeat with a given period")
                } else {
                    Diagnostic::error("a cyclic cell needs its period", *span)
                        .with_label("no `cycle` for this cell")
                };
                d.with_hint("write `cell { cycle 10 s }`")
            }
            Issue::Setting { key, span } => Diagnostic::error(
                format!("`{key}` is not a setting of a cyclic cell"),
                *span,
            )
            .with_label("only `cycle`")
            .with_hint(
                "the solver's options of a cyclic cell are flags of `cellc solve` (--time-limit, \
                 --gap, --pwl, --segments)",
            ),
            _ => return None,
        })
    }

    /// A cyclic robot's activities: incomplete, no last stay, no power, locations, movements.
    fn robot_diagnostic(&self) -> Option<Diagnostic> {
        Some(match self {
            Issue::Incomplete {
                robot,
                missing,
                span,
            } => Diagnostic::error(format!("robot `{robot}` has no {missing}"), *span)
                .with_label("incomplete robot")
                .with_hint(match *missing {
                    "power-saving mode" => "add `standstill { motors after 0 s at 500 W }`",
                    _ => "a cyclic robot needs at least one `stay` and one `move`",
                }),
            Issue::NoLast { robot, span } => Diagnostic::error(
                format!("robot `{robot}` has no stay marked `last`"),
                *span,
            )
            .with_label("no last activity")
            .with_hint("mark the stay that closes the robot's cycle: `stay wait 0 s .. 30 s at p0 last`"),
            Issue::NoPower { mode, span } => Diagnostic::error(
                format!("no input power for power mode `{mode}` at this location"),
                *span,
            )
            .with_label("no power")
            .with_hint(format!(
                "give the mode a power (`{mode} after … at 100 W`) or the location one: `({mode} 100 W)`"
            )),
            Issue::NotAPlace {
                point,
                stay,
                leaves,
                span,
            } => Diagnostic::error(
                format!(
                    "`{point}` is no location of `{stay}`, the stay this movement {}",
                    if *leaves { "leaves" } else { "enters" }
                ),
                *span,
            )
            .with_label("not a location there"),
            Issue::NoPaths { span } => Diagnostic::error("this move has no movement", *span)
                .with_label("empty")
                .with_hint("write one: `{ p0 -> p1 energy 10 J for 1 s .. 2 s }`"),
            Issue::Stranded {
                point,
                entering,
                span,
            } => Diagnostic::error(
                format!(
                    "no movement {} `{point}`",
                    if *entering { "enters" } else { "leaves" }
                ),
                *span,
            )
            .with_label("the robot can never get here or away")
            .with_hint("the only location of a stay needs a movement in and one out"),
            _ => return None,
        })
    }

    /// Energy functions, numbers and alternatives.
    fn value_diagnostic(&self) -> Option<Diagnostic> {
        Some(match self {
            Issue::NotFinite { span } => {
                Diagnostic::error("this energy function is not finite on its durations", *span)
                    .with_label("infinite or NaN at an end")
            }
            Issue::NotConvex { at, span } => Diagnostic::error(
                format!("this energy function is not convex on its durations (at {at:.4} s)"),
                *span,
            )
            .with_label("not convex")
            .with_note(
                "cellc's MILP takes a movement's energy as the epigraph of a convex \
                 piecewise-linear function",
            ),
            Issue::EnergyRange {
                at,
                value,
                negative: true,
                span,
            } => Diagnostic::error(
                format!("this energy function is negative at {at:.4} s ({value:.6} J)"),
                *span,
            )
            .with_label("below 0 J")
            .with_note("a movement's energy is what it takes, in J, and never below 0"),
            Issue::EnergyRange {
                at, value, span, ..
            } => Diagnostic::error(
                format!(
                    "this energy function is {value:e} J at {at} s, above the most a movement \
                     may take ({:e} J)",
                    crate::model::cyclic::MAX_ENERGY
                ),
                *span,
            )
            .with_label("too large"),
            Issue::Integer { text, range, span } => {
                Diagnostic::error(format!("`{text}` is out of range: {range}"), *span)
                    .with_label("this number")
            }
            Issue::AltKind { stay: true, span } => {
                Diagnostic::error("a stay has locations, not movements", *span)
                    .with_label("a movement of a stay")
                    .with_hint("name one of its locations: `robot.stay at point`")
            }
            Issue::AltKind { stay: false, span } => {
                Diagnostic::error("a move has movements, not locations", *span)
                    .with_label("a location of a move")
                    .with_hint("name one of its movements: `robot.move at p0 -> p1`")
            }
            Issue::PairOfLocations { span } => {
                Diagnostic::error("a compatible pair joins two locations", *span)
                    .with_label("a movement")
                    .with_hint("name a location: `robot.stay at point`")
            }
            Issue::SameRobot { span } => {
                Diagnostic::error("a collision must name two different robots", *span)
                    .with_label("one robot")
                    .with_note(
                        "one robot's activities never overlap: they follow each other in its cycle",
                    )
            }
            _ => return None,
        })
    }
}

/// Whether an item belongs to a cyclic cell only.
pub fn is_cyclic_item(item: &ast::Item) -> bool {
    matches!(
        item,
        ast::Item::CyclicRobot(_)
            | ast::Item::Lag(_)
            | ast::Item::Compatible(_)
            | ast::Item::Collision(_)
    )
}

/// The span of an item (for pointing at it).
fn item_span(item: &ast::Item) -> Span {
    match item {
        ast::Item::Include(i) => i.span,
        ast::Item::Cell(c) => c.span,
        ast::Item::Robot(r) => r.span,
        ast::Item::Zone(z) => z.span,
        ast::Item::Task(t) => t.span,
        ast::Item::Precedence(p) => p.span,
        ast::Item::CyclicRobot(r) => r.name.span,
        ast::Item::Lag(l) => l.span,
        ast::Item::Compatible(c) => c.span,
        ast::Item::Collision(c) => c.span,
    }
}

/// The first cyclic item's span, if the cell is cyclic.
pub fn cyclic_span(items: &[ast::Item]) -> Option<Span> {
    items.iter().find(|i| is_cyclic_item(i)).map(item_span)
}

/// A move's movements by (from point, to point).
type Paths = HashMap<(String, String), usize>;

/// A movement's durations and energy terms: `(min, max, [(k, c_k)])`.
type Poly = (f64, f64, Vec<(i32, f64)>);

/// One robot's names, for references.
#[derive(Default)]
struct Names {
    /// Activity name → where it is.
    acts: HashMap<String, ActRef>,
    /// Stay name → (point name → location index).
    places: HashMap<usize, HashMap<String, usize>>,
    /// Move index → ((from point, to point) → movement index).
    paths: HashMap<usize, Paths>,
}

/// Lowering state.
struct Cyc<'s> {
    sink: &'s mut Sink,
    robots: Vec<CyclicRobot>,
    robot_index: HashMap<String, usize>,
    names: Vec<Names>,
    /// Activity ids → the span of the activity that took it.
    aids: HashMap<u32, Span>,
    /// Point names → the span of their location.
    points: HashMap<String, Span>,
    /// Activities declared so far (the default of the next `aid`).
    next_aid: u32,
}

impl Cyc<'_> {
    fn issue(&mut self, i: Issue) {
        self.sink.error(Error::Cyclic(i));
    }

    /// `id N`, or `default`.
    fn id(&mut self, written: &Option<ast::Integer>, default: usize) -> u32 {
        match written {
            None => u32::try_from(default).unwrap_or(u32::MAX),
            Some(i) => match i.text.parse::<u32>() {
                Ok(v) => v,
                Err(_) => {
                    self.issue(Issue::Integer {
                        text: i.text.clone(),
                        range: "an id is a whole number from 0 to 4294967295",
                        span: i.span,
                    });
                    0
                }
            },
        }
    }

    fn time(&mut self, q: &ast::Quantity, what: &'static str) -> Option<f64> {
        let v = self.sink.scalar(q, Quantity::Time);
        self.sink.non_negative(v, q.span, what)
    }
}

/// Lowers the items of a cyclic cell; `stem` names it when no `cell "…"` does.
pub fn lower(items: &[ast::Item], stem: String, sink: &mut Sink) -> Option<CyclicCell> {
    let cyclic = cyclic_span(items).unwrap_or_default();
    let mut c = Cyc {
        sink,
        robots: Vec::new(),
        robot_index: HashMap::new(),
        names: Vec::new(),
        aids: HashMap::new(),
        points: HashMap::new(),
        next_aid: 0,
    };
    let (name, cycle, span) = cell_block(&mut c, items, stem, cyclic);
    for item in items {
        let what = match item {
            ast::Item::Robot(_) => "a robot with a physical model",
            ast::Item::Zone(_) => "a zone",
            ast::Item::Task(_) => "a task",
            ast::Item::Precedence(_) => "a precedence",
            ast::Item::CyclicRobot(r) => {
                robot(&mut c, r);
                continue;
            }
            _ => continue,
        };
        c.issue(Issue::Mixed {
            what,
            span: item_span(item),
            cyclic,
        });
    }
    let mut lags: Vec<TimeLag> = Vec::new();
    let mut lag_spans: HashMap<(ActRef, ActRef), Span> = HashMap::new();
    let mut compatibility = Vec::new();
    let mut collisions = Vec::new();
    for item in items {
        match item {
            ast::Item::Lag(l) => {
                if let Some(lag) = time_lag(&mut c, l) {
                    if let Some(first) = lag_spans.insert((lag.from, lag.to), l.span) {
                        c.issue(Issue::Twice {
                            what: format!(
                                "a time lag from `{}` to `{}`",
                                l.from.qualified(),
                                l.to.qualified()
                            ),
                            span: l.span,
                            first,
                        });
                    }
                    lags.push(lag);
                }
            }
            ast::Item::Compatible(k) => {
                let mut pairs = Vec::new();
                for (a, b, _) in &k.pairs {
                    let (a, b) = (location_ref(&mut c, a), location_ref(&mut c, b));
                    if let (Some(a), Some(b)) = (a, b) {
                        pairs.push((a, b));
                    }
                }
                compatibility.push(pairs);
            }
            ast::Item::Collision(k) => {
                let (a, b) = (alt_ref(&mut c, &k.a), alt_ref(&mut c, &k.b));
                if let (Some(a), Some(b)) = (a, b) {
                    if a.activity().robot() == b.activity().robot() {
                        c.issue(Issue::SameRobot { span: k.span });
                    }
                    collisions.push(Collision { a, b, span: k.span });
                }
            }
            _ => {}
        }
    }
    let cycle = cycle?;
    if c.sink.has_errors() {
        return None;
    }
    Some(CyclicCell {
        name,
        desc: None,
        cycle,
        robots: c.robots,
        lags,
        compatibility,
        collisions,
        span,
    })
}

/// The cell block: the name, the period and the span of the cell.
fn cell_block(
    c: &mut Cyc,
    items: &[ast::Item],
    stem: String,
    cyclic: Span,
) -> (String, Option<f64>, Span) {
    let mut name = stem;
    let mut cycle = None;
    let mut first: Option<Span> = None;
    for item in items {
        let ast::Item::Cell(b) = item else { continue };
        if let Some(first) = first {
            c.sink.error(Error::Duplicate {
                what: Duplicated::CellBlock,
                span: b.span,
                first,
            });
            continue;
        }
        first = Some(b.span);
        if let Some(n) = &b.name
            && c.sink.printable(n)
        {
            name = n.value.clone();
        }
        let mut seen: Option<Span> = None;
        for s in &b.settings {
            match s {
                ast::Setting::Cycle(expr, span) => {
                    if let Some(first) = seen {
                        c.sink.error(Error::Duplicate {
                            what: Duplicated::Setting("cycle".to_string()),
                            span: *span,
                            first,
                        });
                        continue;
                    }
                    seen = Some(*span);
                    cycle = Some(match expr {
                        ast::CycleExpr::Relative { span, .. } => {
                            c.issue(Issue::Period {
                                span: *span,
                                relative: true,
                            });
                            None
                        }
                        ast::CycleExpr::Absolute(q) => {
                            let v = c.sink.scalar(q, Quantity::Time);
                            match c.sink.positive(v, q.span, "the period") {
                                Some(p) if p > crate::model::MAX_CYCLE => {
                                    c.sink.error(super::Error::Bound {
                                        what: "the period",
                                        bound: crate::model::MAX_CYCLE_TEXT,
                                        why: crate::model::MAX_CYCLE_WHY,
                                        value: p,
                                        span: q.span,
                                    });
                                    None
                                }
                                v => v,
                            }
                        }
                    });
                }
                ast::Setting::Property(p) => c.issue(Issue::Setting {
                    key: p.key.name.clone(),
                    span: p.key.span,
                }),
            }
        }
    }
    let span = first.unwrap_or(cyclic);
    let cycle = match cycle {
        Some(v) => v,
        None => {
            c.issue(Issue::Period {
                span,
                relative: false,
            });
            None
        }
    };
    (name, cycle, span)
}

/// Declares and lowers a cyclic robot.
fn robot(c: &mut Cyc, r: &ast::CyclicRobot) {
    if let Some(&i) = c.robot_index.get(&r.name.name) {
        let first = c.robots[i].span;
        c.sink.error(Error::Duplicate {
            what: Duplicated::Robot(r.name.name.clone()),
            span: r.name.span,
            first,
        });
        return;
    }
    let index = c.robots.len();
    let name = r.name.name.clone();
    let errors = c.sink.errors.len();
    let modes = modes(c, r);
    let (mut names, n_static, n_dynamic) = activity_names(c, r, index);
    // Ids in the order the activities are written.
    let aids: Vec<u32> = r
        .items
        .iter()
        .filter_map(|item| match item {
            ast::CyclicItem::Stay(s) => Some(activity_id(c, &s.id, s.name.span)),
            ast::CyclicItem::Move(m) => Some(activity_id(c, &m.id, m.name.span)),
            ast::CyclicItem::Modes(..) => None,
        })
        .collect();
    let mut aid = aids.into_iter();
    let mut statics = Vec::new();
    let mut last: Vec<(usize, Span)> = Vec::new();
    let mut stays: Vec<&ast::Stay> = Vec::new();
    let mut moves: Vec<(&ast::Travel, u32)> = Vec::new();
    for item in &r.items {
        match item {
            ast::CyclicItem::Stay(s) => {
                let (act, places) = stay(c, s, aid.next().unwrap_or(0), &modes);
                if let Some(l) = s.last {
                    last.push((statics.len(), l));
                }
                names.places.insert(statics.len(), places);
                statics.push(act);
                stays.push(s);
            }
            ast::CyclicItem::Move(m) => moves.push((m, aid.next().unwrap_or(0))),
            ast::CyclicItem::Modes(..) => {}
        }
    }
    let mut dynamics = Vec::new();
    for (m, aid) in moves {
        if let Some((act, paths)) = travel(c, m, aid, &names, &stays) {
            names.paths.insert(dynamics.len(), paths);
            dynamics.push(act);
        }
    }
    let last = last_stay(c, r, &last);
    for (missing, none) in [
        ("power-saving mode", modes.is_empty()),
        ("stay", n_static == 0),
        ("move", n_dynamic == 0),
    ] {
        if none {
            c.issue(Issue::Incomplete {
                robot: name.clone(),
                missing,
                span: r.name.span,
            });
        }
    }
    if c.sink.errors.len() == errors {
        // Only on a robot that lowered whole: a movement dropped for an error elsewhere would
        // strand its locations.
        flow(c, &statics, &dynamics, &stays);
    }
    c.robot_index.insert(name.clone(), index);
    c.names.push(names);
    c.robots.push(CyclicRobot {
        name,
        desc: None,
        modes,
        statics,
        dynamics,
        last,
        span: r.span,
    });
}

/// A robot's activity names (unique) and where they are; the counts of its stays and moves.
/// Collected first, so that a move may name a stay written after it.
fn activity_names(c: &mut Cyc, r: &ast::CyclicRobot, index: usize) -> (Names, usize, usize) {
    let name = &r.name.name;
    let mut names = Names::default();
    let mut declared: HashMap<String, Span> = HashMap::new();
    let (mut n_static, mut n_dynamic) = (0, 0);
    for item in &r.items {
        let (n, act) = match item {
            ast::CyclicItem::Stay(s) => {
                n_static += 1;
                (&s.name, ActRef::Static(index, n_static - 1))
            }
            ast::CyclicItem::Move(m) => {
                n_dynamic += 1;
                (&m.name, ActRef::Dynamic(index, n_dynamic - 1))
            }
            ast::CyclicItem::Modes(..) => continue,
        };
        if let Some(&first) = declared.get(&n.name) {
            c.sink.error(Error::Duplicate {
                what: Duplicated::Name {
                    name: format!("{name}.{}", n.name),
                    robot: name.clone(),
                },
                span: n.span,
                first,
            });
            continue;
        }
        declared.insert(n.name.clone(), n.span);
        names.acts.insert(n.name.clone(), act);
    }
    (names, n_static, n_dynamic)
}

/// The index of the stay marked `last` (exactly one).
fn last_stay(c: &mut Cyc, r: &ast::CyclicRobot, last: &[(usize, Span)]) -> usize {
    let name = &r.name.name;
    match last {
        [(i, _)] => *i,
        [] => {
            c.issue(Issue::NoLast {
                robot: name.clone(),
                span: r.name.span,
            });
            0
        }
        [(_, first), (_, second), ..] => {
            c.issue(Issue::Twice {
                what: format!("`last` in robot `{name}`"),
                span: *second,
                first: *first,
            });
            0
        }
    }
}

/// The id of the next activity (`id N` or its position in the cell), unique in the cell.
fn activity_id(c: &mut Cyc, written: &Option<ast::Integer>, span: Span) -> u32 {
    let default = c.next_aid as usize;
    c.next_aid += 1;
    let aid = c.id(written, default);
    if let Some(first) = c.aids.insert(aid, span) {
        c.issue(Issue::Twice {
            what: format!("activity id {aid}"),
            span,
            first,
        });
    }
    aid
}

/// The robot's power-saving modes (one `standstill` block).
fn modes(c: &mut Cyc, r: &ast::CyclicRobot) -> Vec<PowerMode> {
    let mut out: Vec<PowerMode> = Vec::new();
    let mut block: Option<Span> = None;
    for item in &r.items {
        let ast::CyclicItem::Modes(ms, span) = item else {
            continue;
        };
        if let Some(first) = block {
            c.sink.error(Error::Duplicate {
                what: Duplicated::RobotItem {
                    key: "standstill".to_string(),
                    robot: r.name.name.clone(),
                },
                span: *span,
                first,
            });
            continue;
        }
        block = Some(*span);
        for m in ms {
            if let Some(first) = out.iter().find(|x| x.name == m.name.name) {
                c.sink.error(Error::Duplicate {
                    what: Duplicated::Mode(m.name.name.clone()),
                    span: m.name.span,
                    first: first.span,
                });
                continue;
            }
            let id = c.id(&m.id, out.len());
            if let Some(first) = out.iter().find(|x| x.id == id) {
                c.issue(Issue::Twice {
                    what: format!("power mode id {id}"),
                    span: m.span,
                    first: first.span,
                });
            }
            let min_idle = c.time(&m.after, "a minimal idle time").unwrap_or(0.0);
            let power = m.power.as_ref().and_then(|p| {
                let v = c.sink.scalar(p, Quantity::Power);
                c.sink.non_negative(v, p.span, "a power")
            });
            out.push(PowerMode {
                id,
                name: m.name.name.clone(),
                min_idle,
                power,
                span: m.span,
            });
        }
    }
    out
}

/// A static activity, and its locations by point name.
fn stay(
    c: &mut Cyc,
    s: &ast::Stay,
    aid: u32,
    modes: &[PowerMode],
) -> (StaticActivity, HashMap<String, usize>) {
    let min = c.time(&s.min, "a duration").unwrap_or(0.0);
    let max = match &s.max {
        Some(q) => c.time(q, "a duration").unwrap_or(min),
        None => min,
    };
    if min > max {
        c.sink.error(Error::EmptyDurationRange { span: s.min.span });
    }
    let mut locations: Vec<Location> = Vec::new();
    let mut by_point = HashMap::new();
    for p in &s.places {
        if let Some(&first) = c.points.get(&p.point.name) {
            c.issue(Issue::Twice {
                what: format!("point `{}` (a location of one activity only)", p.point.name),
                span: p.point.span,
                first,
            });
            continue;
        }
        let point = u32::try_from(c.points.len()).unwrap_or(u32::MAX);
        c.points.insert(p.point.name.clone(), p.point.span);
        let id = c.id(&p.id, locations.len());
        if let Some(first) = locations.iter().find(|l| l.id == id) {
            c.issue(Issue::Twice {
                what: format!("location id {id}"),
                span: p.span,
                first: first.span,
            });
        }
        let power = place_power(c, p, modes);
        by_point.insert(p.point.name.clone(), locations.len());
        locations.push(Location {
            id,
            point,
            power,
            span: p.span,
        });
    }
    let act = StaticActivity {
        id: aid,
        name: Some(s.name.name.clone()),
        desc: None,
        min,
        max,
        locations,
        span: s.span,
    };
    (act, by_point)
}

/// A location's power per mode: its own, else the mode's.
fn place_power(c: &mut Cyc, p: &ast::Place, modes: &[PowerMode]) -> Vec<Option<f64>> {
    let mut power: Vec<Option<f64>> = modes.iter().map(|m| m.power).collect();
    let mut given: Vec<Span> = vec![Span::default(); modes.len()];
    for (mode, q) in &p.powers {
        let Some(m) = modes.iter().position(|x| x.name == mode.name) else {
            c.issue(Issue::Unknown {
                what: "power-saving mode".to_string(),
                name: mode.name.clone(),
                span: mode.span,
                candidates: modes.iter().map(|m| m.name.clone()).collect(),
            });
            continue;
        };
        if given[m] != Span::default() {
            c.issue(Issue::Twice {
                what: format!("the power of mode `{}`", mode.name),
                span: mode.span,
                first: given[m],
            });
            continue;
        }
        given[m] = mode.span;
        let v = c.sink.scalar(q, Quantity::Power);
        power[m] = c.sink.non_negative(v, q.span, "a power");
        if power[m].is_none() {
            power[m] = Some(0.0); // reported; keep the mode usable for later checks
        }
    }
    for (m, v) in power.iter().enumerate() {
        if v.is_none() {
            c.issue(Issue::NoPower {
                mode: modes[m].name.clone(),
                span: p.span,
            });
        }
    }
    power
}

/// A dynamic activity and its movements by point pair; `None` when its stays are unknown.
fn travel(
    c: &mut Cyc,
    m: &ast::Travel,
    aid: u32,
    names: &Names,
    stays: &[&ast::Stay],
) -> Option<(DynamicActivity, Paths)> {
    let stay_names: Vec<String> = stays.iter().map(|s| s.name.name.clone()).collect();
    let end = |c: &mut Cyc, n: &ast::Ident| match names.acts.get(&n.name) {
        Some(ActRef::Static(_, i)) => Some(*i),
        _ => {
            c.issue(Issue::Unknown {
                what: "stay of this robot".to_string(),
                name: n.name.clone(),
                span: n.span,
                candidates: stay_names.clone(),
            });
            None
        }
    };
    let (from, to) = (end(c, &m.from), end(c, &m.to));
    let (from, to) = (from?, to?);
    if m.paths.is_empty() {
        c.issue(Issue::NoPaths { span: m.span });
    }
    let mut movements: Vec<Movement> = Vec::new();
    let mut by_pair = HashMap::new();
    for p in &m.paths {
        let place = |c: &mut Cyc, pt: &ast::Ident, act: usize, leaves: bool| {
            let found = names.places.get(&act).and_then(|ps| ps.get(&pt.name));
            if found.is_none() {
                c.issue(Issue::NotAPlace {
                    point: pt.name.clone(),
                    stay: stays[act].name.name.clone(),
                    leaves,
                    span: pt.span,
                });
            }
            found.copied()
        };
        let (fl, tl) = (place(c, &p.from, from, true), place(c, &p.to, to, false));
        let id = c.id(&p.id, movements.len());
        if let Some(first) = movements.iter().find(|x| x.id == id) {
            c.issue(Issue::Twice {
                what: format!("movement id {id}"),
                span: p.span,
                first: first.span,
            });
        }
        let Some((min, max, energy)) = energy_function(c, &p.energy) else {
            continue;
        };
        let (Some(from_loc), Some(to_loc)) = (fl, tl) else {
            continue;
        };
        by_pair.insert((p.from.name.clone(), p.to.name.clone()), movements.len());
        movements.push(Movement {
            id,
            from_loc,
            to_loc,
            min,
            max,
            energy,
            span: p.span,
        });
    }
    let act = DynamicActivity {
        id: aid,
        name: Some(m.name.name.clone()),
        desc: None,
        from,
        to,
        movements,
        span: m.span,
    };
    Some((act, by_pair))
}

/// `Σ c_k d^k for min .. max`: its durations and terms, finite and convex on them.
fn energy_function(c: &mut Cyc, e: &ast::EnergySpec) -> Option<Poly> {
    let ast::EnergySpec::Poly {
        terms,
        min,
        max,
        span,
    } = e
    else {
        return None;
    };
    let (terms, ok) = poly_terms(c.sink, terms);
    let lo = c.time(min, "a duration");
    let hi = c.time(max, "a duration");
    let (lo, hi) = (lo?, hi?);
    if lo > hi {
        c.sink.error(Error::EmptyDurationRange {
            span: min.span.join(max.span),
        });
        return None;
    }
    if !ok {
        return None;
    }
    match energy_fault(&terms, lo, hi) {
        None => {}
        Some(EnergyFault::NotFinite) => {
            c.issue(Issue::NotFinite { span: *span });
            return None;
        }
        Some(EnergyFault::NotConvex(at)) => {
            c.issue(Issue::NotConvex { at, span: *span });
            return None;
        }
        Some(f @ (EnergyFault::Negative(at) | EnergyFault::TooLarge(at))) => {
            let value = terms.iter().map(|&(k, c)| c * at.powi(k)).sum();
            let negative = matches!(f, EnergyFault::Negative(_));
            c.issue(Issue::EnergyRange {
                at,
                value,
                negative,
                span: *span,
            });
            return None;
        }
        // poly_terms refused the degree already (the same range).
        Some(EnergyFault::Degree(_)) => return None,
    }
    Some((lo, hi, terms))
}

/// One movement per pair of points; the location of a single-location stay has a way in and a
/// way out (as the import's `check_flow`).
fn flow(
    c: &mut Cyc,
    statics: &[StaticActivity],
    dynamics: &[DynamicActivity],
    stays: &[&ast::Stay],
) {
    let mut pairs: HashMap<(u32, u32), Span> = HashMap::new();
    for d in dynamics {
        for m in &d.movements {
            let key = (
                statics[d.from].locations[m.from_loc].point,
                statics[d.to].locations[m.to_loc].point,
            );
            if let Some(first) = pairs.insert(key, m.span) {
                c.issue(Issue::Twice {
                    what: "a movement between these two points".to_string(),
                    span: m.span,
                    first,
                });
            }
        }
    }
    for (i, s) in statics.iter().enumerate() {
        if s.locations.len() != 1 || dynamics.is_empty() {
            continue;
        }
        let into = dynamics
            .iter()
            .any(|d| d.to == i && d.movements.iter().any(|m| m.to_loc == 0));
        let out = dynamics
            .iter()
            .any(|d| d.from == i && d.movements.iter().any(|m| m.from_loc == 0));
        if !(into && out) {
            let point = stays[i]
                .places
                .first()
                .map_or(String::new(), |p| p.point.name.clone());
            c.issue(Issue::Stranded {
                point,
                entering: !into,
                span: s.locations[0].span,
            });
        }
    }
}

/// `robot.activity` → the activity.
fn activity(c: &mut Cyc, n: &ast::Node) -> Option<ActRef> {
    let Some(&r) = c.robot_index.get(&n.robot.name) else {
        let candidates = c.robots.iter().map(|r| r.name.clone()).collect();
        c.issue(Issue::Unknown {
            what: "cyclic robot".to_string(),
            name: n.robot.name.clone(),
            span: n.robot.span,
            candidates,
        });
        return None;
    };
    match c.names[r].acts.get(&n.name.name) {
        Some(a) => Some(*a),
        None => {
            let mut candidates: Vec<String> = c.names[r].acts.keys().cloned().collect();
            candidates.sort();
            c.issue(Issue::Unknown {
                what: format!("activity of robot `{}`", n.robot.name),
                name: n.name.name.clone(),
                span: n.name.span,
                candidates,
            });
            None
        }
    }
}

fn time_lag(c: &mut Cyc, l: &ast::LagDecl) -> Option<TimeLag> {
    let (from, to) = (activity(c, &l.from), activity(c, &l.to));
    let v = c.sink.scalar(&l.length, Quantity::Time);
    let height = match &l.height {
        None => 0,
        Some(h) => match h.text.parse::<i32>() {
            Ok(v) => v,
            Err(_) => {
                c.issue(Issue::Integer {
                    text: h.text.clone(),
                    range: "a height is a whole number from -2147483648 to 2147483647",
                    span: h.span,
                });
                return None;
            }
        },
    };
    Some(TimeLag {
        from: from?,
        to: to?,
        length: v?,
        height,
        span: l.span,
    })
}

/// A location `robot.stay at point`.
fn location_ref(c: &mut Cyc, a: &ast::AltRef) -> Option<ModeRef> {
    if a.to.is_some() {
        c.issue(Issue::PairOfLocations { span: a.span });
        return None;
    }
    alt_ref(c, a)
}

/// A location `robot.stay at point` or a movement `robot.move at p -> q`.
fn alt_ref(c: &mut Cyc, a: &ast::AltRef) -> Option<ModeRef> {
    let act = activity(c, &a.node)?;
    match (act, &a.to) {
        (ActRef::Static(robot, i), None) => {
            let found = c.names[robot]
                .places
                .get(&i)
                .and_then(|p| p.get(&a.point.name))
                .copied();
            match found {
                Some(loc) => Some(ModeRef::Location { robot, act: i, loc }),
                None => {
                    let mut candidates: Vec<String> = c.names[robot]
                        .places
                        .get(&i)
                        .map(|p| p.keys().cloned().collect())
                        .unwrap_or_default();
                    candidates.sort();
                    c.issue(Issue::Unknown {
                        what: format!("location of `{}`", a.node.qualified()),
                        name: a.point.name.clone(),
                        span: a.point.span,
                        candidates,
                    });
                    None
                }
            }
        }
        (ActRef::Dynamic(robot, i), Some(to)) => {
            let key = (a.point.name.clone(), to.name.clone());
            let found = c.names[robot]
                .paths
                .get(&i)
                .and_then(|p| p.get(&key))
                .copied();
            match found {
                Some(mov) => Some(ModeRef::Movement { robot, act: i, mov }),
                None => {
                    let mut candidates: Vec<String> = c.names[robot]
                        .paths
                        .get(&i)
                        .map(|p| p.keys().map(|(f, t)| format!("{f} -> {t}")).collect())
                        .unwrap_or_default();
                    candidates.sort();
                    c.issue(Issue::Unknown {
                        what: format!("movement of `{}`", a.node.qualified()),
                        name: format!("{} -> {}", a.point.name, to.name),
                        span: a.span,
                        candidates,
                    });
                    None
                }
            }
        }
        (ActRef::Static(..), Some(_)) => {
            c.issue(Issue::AltKind {
                stay: true,
                span: a.span,
            });
            None
        }
        (ActRef::Dynamic(..), None) => {
            c.issue(Issue::AltKind {
                stay: false,
                span: a.span,
            });
            None
        }
    }
}
