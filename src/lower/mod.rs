//! Lowering: syntax trees to the resolved model.
//!
//! In: a path to a `.cell` file. Out: a [`model::Cell`] — includes spliced in place, names
//! resolved to indices, every literal converted to SI after its dimension was checked — with its
//! warnings; or every error found (several independent errors per run) and the sources they
//! point into. Files named by the cell (URDF, CSV) are only checked for readability here.
//!
//! Submodules: [`error`] (what lowering reports, as data, and the one place that turns it into
//! diagnostics), `values` (literals and units), `robot` (robots), `task` (tasks and
//! operations), `order` (precedences and cycle detection), [`cyclic`] (cyclic cells, to
//! [`model::cyclic::CyclicCell`]; read through [`load_any`]).

pub mod cyclic;
pub mod error;
mod order;
mod robot;
mod task;
pub(crate) mod values;

pub use error::{Error, Warning};

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};

use crate::diagnostic::Diagnostic;
use crate::model::{
    self, Cell, CycleBound, EnergyMethod, PwlTolerance, Regeneration, Scaling, Settings,
};
use crate::span::{FileId, SourceMap, Span};
use crate::syntax::{self, ast};
use crate::units::Quantity;
use error::{Duplicated, Expected, FileKind, NameKind, Section, Shape};
use values::Sink;

/// Deepest chain of includes.
const MAX_INCLUDE_DEPTH: usize = 32;

/// The shortest `controller_period` (and `trajectory --rate`), s: at most 10 000 samples per
/// second of motion.
pub const MIN_CONTROLLER_PERIOD: f64 = 1e-4;

/// The most samples of one exported trajectory (duration / period): ~300 MB of samples.
pub const MAX_SAMPLES: f64 = 1e6;

/// The most solver threads a cell (`solver { threads }`) or `--threads` may ask for.
pub const MAX_THREADS: usize = 1024;

/// A cell that did not lower: every error found (and the warnings so far), with the sources
/// they point into.
#[derive(Debug)]
pub struct Failed {
    /// Every source read.
    pub sources: SourceMap,
    /// The errors, ordered by where they point (spanless ones first), as a reader meets them.
    pub errors: Vec<Error>,
    /// The warnings, in the same order.
    pub warnings: Vec<Warning>,
}

impl Failed {
    /// Errors and warnings as diagnostics, ordered by where they point (spanless ones first),
    /// as a reader meets them.
    pub fn diagnostics(&self) -> Vec<Diagnostic> {
        let errors = self.errors.iter().map(Error::to_diagnostic);
        sorted(
            errors
                .chain(self.warnings.iter().map(Warning::to_diagnostic))
                .collect(),
        )
    }

    /// The errors rendered against the sources.
    pub fn render(&self) -> String {
        crate::diagnostic::render(&self.sources, &self.diagnostics())
    }
}

/// The result of loading a cell: the cell and its warnings, or why it did not lower.
pub type Loaded = Result<(Cell, Vec<Warning>), Failed>;

/// Reads, parses and lowers the cell file at `path` (and its includes).
///
/// Returns the cell and its warnings, or every source read so far with the errors. A cyclic
/// cell is an error here ([`cyclic::Issue::NotHere`]); [`load_any`] reads both kinds.
///
/// ```
/// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
/// let (cell, warnings) = cellc::load_file(&path).expect("the example lowers");
/// assert_eq!(cell.name, "machine tending");
/// assert_eq!(cell.robots.len(), 1);
/// assert!(warnings.is_empty());
/// ```
pub fn load_file(path: &Path) -> Loaded {
    let (loader, stem) = read_file(path);
    ordinary(loader, stem)
}

/// Parses and lowers one in-memory source named `name`; its includes and the files it names
/// are read from disk relative to `name`'s directory. Used by tests and tools.
///
/// ```
/// // An unknown robot type is an error with its position and a rendered diagnostic.
/// let e = cellc::load_str("bad.cell", "cell \"c\" {}\nrobot r: puma561 {}\n").unwrap_err();
/// let first = e.diagnostics().into_iter().next().expect("a diagnostic");
/// let place = e.sources.location(first.primary.expect("a span").0).expect("in the file");
/// assert_eq!((place.file.as_str(), place.line), ("bad.cell", 2));
/// assert!(e.render().contains("bad.cell:2:"));
/// ```
pub fn load_str(name: &str, text: &str) -> Loaded {
    let (loader, stem) = read_str(name, text);
    ordinary(loader, stem)
}

/// A lowered cell of either kind.
#[derive(Debug)]
pub enum AnyCell {
    /// A cell of robots with physical models, tasks and operations, and its warnings.
    Ordinary(Cell, Vec<Warning>),
    /// A cyclic cell (`robot NAME: cyclic { … }`) and its sources.
    Cyclic(model::cyclic::CyclicCell, SourceMap),
}

/// Reads, parses and lowers the cell file at `path`, ordinary or cyclic.
///
/// ```
/// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
/// match cellc::load_any(&dir.join("cyclic/bench-hand-over.cell")).expect("lowers") {
///     cellc::AnyCell::Cyclic(cell, _) => assert!(!cell.robots.is_empty()),
///     cellc::AnyCell::Ordinary(..) => panic!("a cyclic cell"),
/// }
/// ```
pub fn load_any(path: &Path) -> Result<AnyCell, Failed> {
    let (loader, stem) = read_file(path);
    either(loader, stem)
}

/// [`load_any`] of an in-memory source named `name`.
pub fn load_any_str(name: &str, text: &str) -> Result<AnyCell, Failed> {
    let (loader, stem) = read_str(name, text);
    either(loader, stem)
}

/// Whether the cell file at `path` (with its includes) is a cyclic cell. A file that cannot be
/// read or parsed is not (its loader reports why).
pub fn is_cyclic(path: &Path) -> bool {
    let (loader, _) = read_file(path);
    !loader.sink.has_errors() && cyclic::cyclic_span(&loader.items).is_some()
}

fn stem_of(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "cell".to_string())
}

fn read_file(path: &Path) -> (Loader, String) {
    let mut loader = Loader::default();
    let written = path.to_string_lossy().into_owned();
    loader.load(&written, path.to_path_buf(), None, 0);
    (loader, stem_of(path))
}

fn read_str(name: &str, text: &str) -> (Loader, String) {
    let mut loader = Loader::default();
    loader.load_text(name, PathBuf::from(name), text.to_string(), 0);
    (loader, stem_of(Path::new(name)))
}

fn ordinary(loader: Loader, stem: String) -> Loaded {
    let Loader {
        sources,
        mut sink,
        items,
        ..
    } = loader;
    if sink.has_errors() {
        return Err(failed(sources, sink));
    }
    let cell = lower_items(&items, sources, stem, &mut sink);
    finish(cell, sink)
}

fn either(loader: Loader, stem: String) -> Result<AnyCell, Failed> {
    if loader.sink.has_errors() || cyclic::cyclic_span(&loader.items).is_none() {
        return ordinary(loader, stem).map(|(c, w)| AnyCell::Ordinary(c, w));
    }
    let Loader {
        sources,
        mut sink,
        items,
        ..
    } = loader;
    match cyclic::lower(&items, stem, &mut sink) {
        Some(cell) if !sink.has_errors() => Ok(AnyCell::Cyclic(cell, sources)),
        _ => Err(failed(sources, sink)),
    }
}

/// Orders diagnostics by where they point (spanless ones first), as a reader meets them.
fn sorted(mut diags: Vec<Diagnostic>) -> Vec<Diagnostic> {
    diags.sort_by_key(|d| d.primary.as_ref().map(|(s, _)| (s.file, s.start, s.end)));
    diags
}

/// `items` ordered by where their diagnostics point (spanless ones first; stable).
fn by_position<T>(mut items: Vec<T>, diagnostic: impl Fn(&T) -> Diagnostic) -> Vec<T> {
    items.sort_by_cached_key(|x| {
        let d = diagnostic(x);
        d.primary.as_ref().map(|(s, _)| (s.file, s.start, s.end))
    });
    items
}

fn failed(sources: SourceMap, sink: Sink) -> Failed {
    Failed {
        sources,
        errors: by_position(sink.errors, Error::to_diagnostic),
        warnings: by_position(sink.warnings, Warning::to_diagnostic),
    }
}

fn finish(cell: Option<Cell>, sink: Sink) -> Loaded {
    match cell {
        Some(cell) if !sink.has_errors() => {
            Ok((cell, by_position(sink.warnings, Warning::to_diagnostic)))
        }
        Some(cell) => Err(failed(cell.sources, sink)),
        None => Err(failed(SourceMap::default(), sink)),
    }
}

#[derive(Default)]
struct Loader {
    sources: SourceMap,
    sink: Sink,
    items: Vec<ast::Item>,
    /// Canonical paths of the files on the current include chain, with their names as written.
    stack: Vec<(PathBuf, String)>,
    /// Canonical paths of every file loaded.
    seen: BTreeSet<PathBuf>,
}

impl Loader {
    fn load(&mut self, written: &str, resolved: PathBuf, from: Option<Span>, depth: usize) {
        let canon = std::fs::canonicalize(&resolved).unwrap_or_else(|_| resolved.clone());
        if self.stack.iter().any(|(p, _)| *p == canon) {
            let chain: Vec<String> = self
                .stack
                .iter()
                .skip_while(|(p, _)| *p != canon)
                .map(|(_, w)| w.clone())
                .collect();
            self.sink.error(Error::IncludeCycle {
                file: written.to_string(),
                chain,
                span: from.unwrap_or_default(),
            });
            return;
        }
        if !self.seen.insert(canon.clone()) {
            return; // already included through another path: its items are in once
        }
        let bytes = match crate::input::read(&resolved) {
            Ok(b) => b,
            Err(e) => {
                self.sink.error(Error::CannotRead {
                    file: written.to_string(),
                    resolved,
                    reason: e.to_string(),
                    included_at: from,
                });
                return;
            }
        };
        let (text, bad) = syntax::decode(&bytes);
        if let Some(offset) = bad {
            let id = self
                .sources
                .add(written, resolved, syntax::printable(&text));
            self.sink
                .error(Error::Syntax(Box::new(syntax::not_utf8(id, offset))));
            return;
        }
        self.stack.push((canon, written.to_string()));
        self.load_text(written, resolved, text, depth);
        self.stack.pop();
    }

    fn load_text(&mut self, written: &str, resolved: PathBuf, text: String, depth: usize) {
        // The parser reads the text as it is; the source map keeps a copy safe to print.
        let id = self
            .sources
            .add(written, resolved, syntax::printable(&text));
        let parsed = syntax::parse(&text, id);
        let file = match parsed {
            Ok(f) => f,
            Err(d) => {
                self.sink.error(Error::Syntax(d));
                return;
            }
        };
        for item in file.items {
            match item {
                ast::Item::Include(inc) => {
                    if depth >= MAX_INCLUDE_DEPTH {
                        self.sink.error(Error::IncludeDepth {
                            span: inc.span,
                            max: MAX_INCLUDE_DEPTH,
                        });
                        continue;
                    }
                    let dir = self.sources.dir_of(id).to_path_buf();
                    let resolved = dir.join(&inc.path.value);
                    self.load(&inc.path.value, resolved, Some(inc.path.span), depth + 1);
                }
                other => self.items.push(other),
            }
        }
    }
}

/// Lowering state: names declared so far and the model being built.
pub(crate) struct Lower<'a> {
    pub(crate) sources: &'a SourceMap,
    pub(crate) sink: &'a mut Sink,
    pub(crate) robots: Vec<model::Robot>,
    pub(crate) zones: Vec<model::Zone>,
    pub(crate) operations: Vec<model::Operation>,
    pub(crate) tasks: Vec<model::Task>,
    pub(crate) precedences: Vec<model::Precedence>,
    /// Robot index by name (lookups only; output order comes from the vectors).
    pub(crate) robot_index: HashMap<String, usize>,
    /// Zone index by name.
    pub(crate) zone_index: HashMap<String, usize>,
    /// Tasks and operations by (robot, name), with their declaration spans.
    pub(crate) names: HashMap<(usize, String), (model::Node, Span)>,
    /// Position limits that apply to each robot (see `robot::effective_limits`).
    pub(crate) limits: Vec<Option<Vec<(f64, f64)>>>,
}

impl Lower<'_> {
    /// The directory paths written in `file` resolve against.
    pub(crate) fn dir_of(&self, file: FileId) -> PathBuf {
        self.sources.dir_of(file).to_path_buf()
    }

    /// Checks that a file named in the cell can be opened.
    pub(crate) fn check_readable(&mut self, s: &ast::Str, what: FileKind) -> PathBuf {
        let path = self.dir_of(s.span.file).join(&s.value);
        if !self.sink.printable(s) {
            return path;
        }
        if let Err(e) = std::fs::File::open(&path).and_then(|f| {
            if f.metadata()?.is_dir() {
                Err(std::io::Error::other("it is a directory"))
            } else {
                Ok(())
            }
        }) {
            self.sink.error(Error::CannotReadFile {
                what,
                file: s.value.clone(),
                resolved: path.clone(),
                reason: e.to_string(),
                span: s.span,
            });
        }
        path
    }

    /// Finds a robot by name, reporting an error with the closest name otherwise.
    pub(crate) fn robot_id(&mut self, name: &ast::Ident) -> Option<model::RobotId> {
        if let Some(&i) = self.robot_index.get(&name.name) {
            return Some(model::RobotId(i));
        }
        self.sink.error(Error::UnknownName {
            kind: NameKind::Robot,
            name: name.name.clone(),
            span: name.span,
            candidates: self.robots.iter().map(|r| r.name.clone()).collect(),
        });
        None
    }

    /// Finds a zone by name, reporting an error with the closest name otherwise.
    pub(crate) fn zone_id(&mut self, name: &ast::Ident) -> Option<model::ZoneId> {
        if let Some(&i) = self.zone_index.get(&name.name) {
            return Some(model::ZoneId(i));
        }
        self.sink.error(Error::UnknownName {
            kind: NameKind::Zone,
            name: name.name.clone(),
            span: name.span,
            candidates: self.zones.iter().map(|z| z.name.clone()).collect(),
        });
        None
    }
}

fn lower_items(
    items: &[ast::Item],
    sources: SourceMap,
    stem: String,
    sink: &mut Sink,
) -> Option<Cell> {
    let mut lw = Lower {
        sources: &sources,
        sink,
        robots: Vec::new(),
        zones: Vec::new(),
        operations: Vec::new(),
        tasks: Vec::new(),
        precedences: Vec::new(),
        robot_index: HashMap::new(),
        zone_index: HashMap::new(),
        names: HashMap::new(),
        limits: Vec::new(),
    };
    let mut settings = Settings::default();
    let mut name = stem;
    let mut cell_span: Option<Span> = None;
    if let Some(span) = cyclic::cyclic_span(items) {
        lw.sink
            .error(Error::Cyclic(cyclic::Issue::NotHere { span }));
    }

    // Pass 1: cell block, zones, robots (so that tasks may refer to later declarations).
    for item in items {
        match item {
            ast::Item::Cell(c) => {
                if let Some(first) = cell_span {
                    lw.sink.error(Error::Duplicate {
                        what: Duplicated::CellBlock,
                        span: c.span,
                        first,
                    });
                    continue;
                }
                cell_span = Some(c.span);
                if let Some(n) = &c.name
                    && lw.sink.printable(n)
                {
                    name = n.value.clone();
                }
                lower_settings(&mut lw, c, &mut settings);
            }
            ast::Item::Zone(z) => z.names.iter().for_each(|n| declare_zone(&mut lw, n)),
            ast::Item::Robot(r) => declare_robot(&mut lw, r),
            _ => {}
        }
    }
    // Pass 2: tasks and their operations.
    let mut tasks_ast = Vec::new();
    for item in items {
        if let ast::Item::Task(t) = item
            && let Some(id) = task::lower_task(&mut lw, t)
        {
            tasks_ast.push((id, t));
        }
    }
    // Pass 3: precedences, then cycles.
    for (id, t) in &tasks_ast {
        for dep in &t.after {
            order::lower_dep(&mut lw, model::Node::Task(*id), dep);
        }
    }
    for item in items {
        if let ast::Item::Precedence(p) = item {
            order::lower_precedence(&mut lw, p);
        }
    }
    order::check_cycles(&mut lw);

    if lw.robots.is_empty() && !lw.sink.has_errors() {
        let span = cell_span.unwrap_or_default();
        lw.sink.warn(Warning::NoRobots { span });
    }
    settings.span = cell_span.unwrap_or_default();
    let Lower {
        robots,
        zones,
        operations,
        tasks,
        precedences,
        ..
    } = lw;
    Some(Cell {
        name,
        settings,
        robots,
        zones,
        operations,
        tasks,
        precedences,
        sources,
    })
}

/// Declares a zone, unless its name is taken.
fn declare_zone(lw: &mut Lower, n: &ast::Ident) {
    if let Some(prev) = lw.zone_index.get(&n.name).and_then(|&i| lw.zones.get(i)) {
        let first = prev.span;
        lw.sink.error(Error::Duplicate {
            what: Duplicated::Zone(n.name.clone()),
            span: n.span,
            first,
        });
        return;
    }
    lw.zone_index.insert(n.name.clone(), lw.zones.len());
    lw.zones.push(model::Zone {
        name: n.name.clone(),
        span: n.span,
    });
}

/// Lowers and declares a robot, unless its name is taken.
fn declare_robot(lw: &mut Lower, r: &ast::Robot) {
    if let Some(prev) = lw
        .robot_index
        .get(&r.name.name)
        .and_then(|&i| lw.robots.get(i))
    {
        let first = prev.span;
        lw.sink.error(Error::Duplicate {
            what: Duplicated::Robot(r.name.name.clone()),
            span: r.name.span,
            first,
        });
        return;
    }
    // Kept even when invalid, so that references to it do not cascade into errors.
    let robot = robot::lower_robot(lw, r);
    lw.robot_index.insert(robot.name.clone(), lw.robots.len());
    lw.limits.push(robot::effective_limits(&robot));
    lw.robots.push(robot);
}

const SETTINGS: &[&str] = &[
    "cycle",
    "scaling",
    "regeneration",
    "dp",
    "energy_method",
    "topp_points",
    "pwl_tolerance",
    "solver",
    "controller_period",
];

fn lower_settings(lw: &mut Lower, c: &ast::CellBlock, s: &mut Settings) {
    let mut seen: Vec<(String, Span)> = Vec::new();
    let mut once = |lw: &mut Lower, key: &str, span: Span| -> bool {
        if let Some((_, first)) = seen.iter().find(|(k, _)| k == key) {
            lw.sink.error(Error::Duplicate {
                what: Duplicated::Setting(key.to_string()),
                span,
                first: *first,
            });
            return false;
        }
        seen.push((key.to_string(), span));
        true
    };
    for setting in &c.settings {
        match setting {
            ast::Setting::Cycle(expr, span) => {
                if !once(lw, "cycle", *span) {
                    continue;
                }
                s.cycle = match expr {
                    ast::CycleExpr::Relative { percent, span } => {
                        let v = lw.sink.number(percent, *span);
                        lw.sink.positive(v, *span, "the cycle bound").map(|p| {
                            CycleBound::RelativeToMinimum {
                                ratio: p / 100.0,
                                span: *span,
                            }
                        })
                    }
                    ast::CycleExpr::Absolute(q) => {
                        let v = lw.sink.scalar(q, Quantity::Time);
                        let v = lw.sink.positive(v, q.span, "the cycle bound");
                        match v {
                            Some(seconds) if seconds > crate::model::MAX_CYCLE => {
                                lw.sink.error(Error::Bound {
                                    what: "the cycle bound",
                                    bound: crate::model::MAX_CYCLE_TEXT,
                                    why: crate::model::MAX_CYCLE_WHY,
                                    value: seconds,
                                    span: q.span,
                                });
                                None
                            }
                            v => v.map(|seconds| CycleBound::Absolute {
                                seconds,
                                span: q.span,
                            }),
                        }
                    }
                };
            }
            ast::Setting::Property(p) => {
                if !once(lw, &p.key.name, p.key.span) {
                    continue;
                }
                lower_setting(lw, p, s);
            }
        }
    }
}

/// Reports an unknown key of `section`, with the known ones.
pub(crate) fn unknown_key(lw: &mut Lower, key: &ast::Ident, section: Section, known: &[&str]) {
    lw.sink.error(Error::UnknownName {
        kind: NameKind::Key(section),
        name: key.name.clone(),
        span: key.span,
        candidates: strings(known),
    });
}

fn strings(words: &[&str]) -> Vec<String> {
    words.iter().map(|w| w.to_string()).collect()
}

/// The word of a property (`scaling dynamic`), reporting anything else.
pub(crate) fn word<'p>(lw: &mut Lower, p: &'p ast::Property, choices: &[&str]) -> Option<&'p str> {
    match &p.value {
        ast::PropValue::Word(w) if choices.contains(&w.name.as_str()) => Some(&w.name),
        ast::PropValue::Word(w) => {
            lw.sink.error(Error::UnknownName {
                kind: NameKind::Word {
                    setting: p.key.name.clone(),
                },
                name: w.name.clone(),
                span: w.span,
                candidates: strings(choices),
            });
            None
        }
        _ => {
            lw.sink.error(Error::Expected {
                expected: Expected::OneOf(strings(choices)),
                span: p.span,
            });
            None
        }
    }
}

/// The literal of a scalar property, reporting vectors, words and blocks.
pub(crate) fn lit<'p>(lw: &mut Lower, p: &'p ast::Property) -> Option<&'p ast::Quantity> {
    match &p.value {
        ast::PropValue::Value(ast::Value::Quantity(q)) => Some(q),
        _ => {
            lw.sink.error(shape(p, Shape::Single));
            None
        }
    }
}

/// The block of a block property.
pub(crate) fn block<'p>(lw: &mut Lower, p: &'p ast::Property) -> Option<&'p [ast::Property]> {
    match &p.value {
        ast::PropValue::Block(b) => Some(b),
        _ => {
            lw.sink.error(shape(p, Shape::Block));
            None
        }
    }
}

/// A vector or scalar value of a property.
pub(crate) fn value<'p>(lw: &mut Lower, p: &'p ast::Property) -> Option<&'p ast::Value> {
    match &p.value {
        ast::PropValue::Value(v) => Some(v),
        _ => {
            lw.sink.error(shape(p, Shape::Value));
            None
        }
    }
}

fn shape(p: &ast::Property, shape: Shape) -> Error {
    Error::PropertyShape {
        key: p.key.name.clone(),
        shape,
        span: p.span,
    }
}

/// Reports a second occurrence of the same key in one block.
pub(crate) fn no_duplicates(lw: &mut Lower, props: &[ast::Property]) {
    for (i, p) in props.iter().enumerate() {
        if let Some(first) = props[..i].iter().find(|q| q.key.name == p.key.name) {
            lw.sink.error(Error::Duplicate {
                what: Duplicated::Setting(p.key.name.clone()),
                span: p.key.span,
                first: first.key.span,
            });
        }
    }
}

fn lower_setting(lw: &mut Lower, p: &ast::Property, s: &mut Settings) {
    match p.key.name.as_str() {
        "scaling" => {
            if let Some(w) = word(lw, p, &["dynamic", "linear", "none"]) {
                s.scaling = match w {
                    "dynamic" => Scaling::Dynamic,
                    "linear" => Scaling::Linear,
                    _ => Scaling::None,
                };
            }
        }
        "regeneration" => {
            if let Some(w) = word(lw, p, &["full", "bus", "none"]) {
                s.regeneration = match w {
                    "full" => Regeneration::Full,
                    "bus" => Regeneration::Bus,
                    _ => Regeneration::None,
                };
            }
        }
        "dp" => lower_dp(lw, p, s),
        "energy_method" => {
            if let Some(w) = word(lw, p, &["dp", "exact"]) {
                s.energy_method = match w {
                    "exact" => EnergyMethod::Exact,
                    _ => EnergyMethod::Dp,
                };
            }
        }
        "topp_points" => {
            if let Some(l) = lit(lw, p)
                && let Some(n) = lw.sink.count(l, 2, 1_000_000)
            {
                s.topp_points = n;
            }
        }
        "pwl_tolerance" => {
            let Some(l) = lit(lw, p) else { return };
            let is_percent = l.unit.as_ref().is_some_and(|u| u.text == "%");
            if is_percent || l.unit.is_none() {
                let v = lw.sink.scalar(l, Quantity::Dimensionless);
                if let Some(v) = lw.sink.positive(v, l.span, "the tolerance") {
                    s.pwl_tolerance = PwlTolerance::Relative(v);
                }
            } else {
                let v = lw.sink.scalar(l, Quantity::Energy);
                if let Some(v) = lw.sink.positive(v, l.span, "the tolerance") {
                    s.pwl_tolerance = PwlTolerance::Absolute(v);
                }
            }
        }
        "controller_period" => {
            let Some(l) = lit(lw, p) else { return };
            let v = lw.sink.scalar(l, Quantity::Time);
            if let Some(v) = lw.sink.positive(v, l.span, "the controller period") {
                if v < MIN_CONTROLLER_PERIOD {
                    lw.sink.error(Error::Bound {
                        what: "the controller period",
                        bound: "at least 0.1 ms",
                        why: "exported trajectories hold one sample per period; at most 10 000 \
                              samples per second keep them within memory",
                        value: v,
                        span: l.span,
                    });
                } else {
                    s.controller_period = v;
                }
            }
        }
        "solver" => lower_solver(lw, p, s),
        _ => unknown_key(lw, &p.key, Section::Cell, SETTINGS),
    }
}

/// `dp { n_tau …; n_nu …; n_t …; stretch …; refine … }`: the DP grid.
fn lower_dp(lw: &mut Lower, p: &ast::Property, s: &mut Settings) {
    let Some(props) = block(lw, p) else { return };
    no_duplicates(lw, props);
    for q in props {
        let Some(l) = lit(lw, q) else { continue };
        match q.key.name.as_str() {
            "n_tau" => {
                if let Some(n) = lw.sink.count(l, 1, 100_000) {
                    s.dp.n_tau = n;
                }
            }
            "n_nu" => {
                if let Some(n) = lw.sink.count(l, 2, 10_000) {
                    s.dp.n_nu = n;
                }
            }
            "n_t" => {
                if let Some(n) = lw.sink.count(l, 2, 1_000_000) {
                    s.dp.n_t = n;
                }
            }
            "refine" => {
                if let Some(n) = lw.sink.count(l, 0, 8) {
                    s.dp.refine = n;
                }
            }
            "stretch" => {
                let v = lw.sink.scalar(l, Quantity::Dimensionless);
                if let Some(v) = v {
                    if v <= 1.0 {
                        lw.sink.error(Error::StretchBelowOne { span: l.span });
                    } else if v > MAX_STRETCH {
                        lw.sink.error(Error::Bound {
                            what: "the stretch",
                            bound: "at most 1000",
                            why: "durations run from T0 to stretch × T0",
                            value: v,
                            span: l.span,
                        });
                    } else {
                        s.dp.stretch = v;
                    }
                }
            }
            _ => unknown_key(
                lw,
                &q.key,
                Section::Dp,
                &["n_tau", "n_nu", "n_t", "stretch", "refine"],
            ),
        }
    }
    let g = s.dp;
    let work = g.n_nu as f64 * g.n_nu as f64 * g.n_tau as f64 * g.n_t as f64;
    if work > MAX_DP_WORK {
        lw.sink.error(Error::Bound {
            what: "the DP grid's work N_tau · N_nu² · N_t",
            bound: "at most 1e12",
            why: "one DP run takes about a nanosecond per unit of work: make n_nu, n_tau or n_t \
                  smaller",
            value: work,
            span: p.span,
        });
    }
    // As `scaling::dp::grid_memory`: source and target rows of a step and the traceback's
    // layers, N_t values of 4 bytes each.
    let (nt, nn, ntau) = (g.n_t as f64, g.n_nu as f64, g.n_tau as f64);
    let bytes = 4.0 * nt * ((nn - 1.0) * 4.0 + 1.0 + nn * (ntau + 1.0));
    if bytes > MAX_DP_MEMORY {
        lw.sink.error(Error::Bound {
            what: "the DP grid's memory (4 bytes × n_t × (5 n_nu − 3 + n_nu n_tau))",
            bound: "at most 4 GiB",
            why: "a run keeps every layer for its traceback: make n_nu, n_tau or n_t smaller",
            value: bytes,
            span: p.span,
        });
    }
}

/// The most memory of one DP run's value layers, bytes (as `scaling::dp::MAX_MEMORY`; a test
/// keeps them equal).
pub const MAX_DP_MEMORY: f64 = 4.0 * 1024.0 * 1024.0 * 1024.0;

/// The largest `stretch` (as `scaling::dp` allows).
const MAX_STRETCH: f64 = 1000.0;

/// The most work `N_tau · N_nu² · N_t` of a DP grid (as `scaling::dp::MAX_WORK`; a test keeps
/// them equal).
pub const MAX_DP_WORK: f64 = 1e12;

/// `solver { time_limit …; gap …; threads …; seed … }`: the MILP solver's limits.
fn lower_solver(lw: &mut Lower, p: &ast::Property, s: &mut Settings) {
    let Some(props) = block(lw, p) else { return };
    no_duplicates(lw, props);
    for q in props {
        match q.key.name.as_str() {
            "time_limit" => {
                let Some(l) = lit(lw, q) else { continue };
                let v = lw.sink.scalar(l, Quantity::Time);
                if let Some(v) = lw.sink.positive(v, l.span, "the time limit") {
                    s.solver.time_limit = Some(v);
                }
            }
            "gap" => {
                let Some(l) = lit(lw, q) else { continue };
                let v = lw.sink.scalar(l, Quantity::Dimensionless);
                if let Some(v) = lw.sink.non_negative(v, l.span, "the gap") {
                    s.solver.gap = v;
                }
            }
            "threads" => {
                if let ast::PropValue::Word(w) = &q.value
                    && w.name == "auto"
                {
                    s.solver.threads = None;
                    continue;
                }
                let Some(l) = lit(lw, q) else { continue };
                if let Some(n) = lw.sink.count(l, 1, MAX_THREADS) {
                    s.solver.threads = Some(n);
                }
            }
            "seed" => {
                let Some(l) = lit(lw, q) else { continue };
                if let Some(n) = lw.sink.count(l, 0, u32::MAX as usize) {
                    s.solver.seed = u32::try_from(n).unwrap_or(0);
                }
            }
            _ => unknown_key(
                lw,
                &q.key,
                Section::Solver,
                &["time_limit", "gap", "threads", "seed"],
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    /// The file's DP limits are the DP's own: a grid that lowers is one the DP accepts.
    #[test]
    fn the_files_dp_limits_are_the_dps() {
        assert_eq!(super::MAX_DP_WORK, crate::scaling::dp::MAX_WORK);
        assert_eq!(super::MAX_DP_MEMORY, crate::scaling::dp::MAX_MEMORY);
    }
}
