//! Import of the public robotic-cell datasets (Bukata et al., IEEE TII 2017; format
//! `dataset.xsd`) into [`CyclicCell`]s.
//!
//! In: the XML text of a `<dataset>`. Out: a [`Dataset`] — its instances as resolved cyclic
//! cells (activity, location and movement ids resolved to indices, points to locations,
//! `pid`s to power modes, the missing `from_aid`/`to_aid` of a dynamic activity derived from its
//! movements' points) — or [`ImportError`]: diagnostics at the offending element's line.
//!
//! The XML is parsed with `roxmltree`; the walk over the tree is ours because the schema's
//! rules (which children, how many, which attributes) must all be enforced: every element and
//! attribute the schema allows is honoured, and anything else — an unknown element or
//! attribute, a missing required one, a second `<name>`, text where none belongs, a number that
//! is not a finite decimal, an id that refers to nothing — is an error naming the element, never
//! dropped. Comments are allowed anywhere; a comment that is the first thing inside a
//! `<power-mode>` (the Škoda files' `<!-- brakes -->`) names the mode.

use std::collections::HashMap;

use roxmltree::Node;

use crate::diagnostic::Diagnostic;
use crate::model::cyclic::{ActRef, Collision, CyclicCell, CyclicRobot, ModeRef, TimeLag};
use crate::span::{FileId, SourceMap, Span};

mod robot;
pub mod write;

/// A parsed dataset: its instances and the source they were read from.
#[derive(Debug, Clone)]
pub struct Dataset {
    /// The dataset's `<name>`, if any.
    pub name: Option<String>,
    /// The dataset's `<desc>`, if any.
    pub desc: Option<String>,
    /// Its instances, in file order.
    pub instances: Vec<CyclicCell>,
    /// Per instance, its inter-robot operations (names and descriptions, which the model does
    /// not keep, and which of its lags and compatible groups each holds).
    pub operations: Vec<Vec<Operation>>,
    /// The XML file, for diagnostics.
    pub sources: SourceMap,
}

/// One `<operation>` of an instance: what `cellc import` writes as a comment above its lags
/// and compatible pairs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Operation {
    /// Its `<name>`.
    pub name: Option<String>,
    /// Its `<desc>`.
    pub desc: Option<String>,
    /// Its time lags: `CyclicCell::lags[lags]`.
    pub lags: std::ops::Range<usize>,
    /// Its compatible pairs, if it has a `<spatial-compatibility>`:
    /// `CyclicCell::compatibility[k]`.
    pub compatibility: Option<usize>,
}

/// Why a dataset could not be imported: diagnostics and the source they point into.
#[derive(Debug, Clone)]
pub struct ImportError {
    /// The XML file.
    pub sources: SourceMap,
    /// The errors (at least one).
    pub diagnostics: Vec<Diagnostic>,
}

/// An error of the walk: the diagnostic, boxed (errors are rare; results stay small).
pub(crate) type Res<T> = Result<T, Box<Diagnostic>>;

/// The compatible pairs of one inter-robot operation.
type Compatibility = Vec<(ModeRef, ModeRef)>;

/// An instance and its operations.
type Instance = (CyclicCell, Vec<Operation>);

/// The lags, compatible groups and operations of an instance.
type Operations = (Vec<TimeLag>, Vec<Compatibility>, Vec<Operation>);

/// `with_hint` / `with_note` on a boxed diagnostic.
pub(crate) trait BoxedDiagnostic {
    /// See [`Diagnostic::with_hint`].
    fn with_hint(self, hint: impl Into<String>) -> Self;
    /// See [`Diagnostic::with_note`].
    fn with_note(self, note: impl Into<String>) -> Self;
}

impl BoxedDiagnostic for Box<Diagnostic> {
    fn with_hint(self, hint: impl Into<String>) -> Self {
        Box::new((*self).with_hint(hint))
    }
    fn with_note(self, note: impl Into<String>) -> Self {
        Box::new((*self).with_note(note))
    }
}

/// Parses a dataset. `name` is how diagnostics name the file (its path as given).
///
/// ```
/// let e = cellc::parse_dataset("x.xml", "<dataset>".to_string()).unwrap_err();
/// assert!(!e.diagnostics.is_empty());
/// ```
pub fn parse_dataset(name: &str, text: String) -> Result<Dataset, ImportError> {
    let mut sources = SourceMap::default();
    let file = sources.add(name, name, text);
    let text = sources.get(file).map(|f| f.text.as_str()).unwrap_or("");
    let result = roxmltree::Document::parse(text)
        .map_err(|e| Box::new(xml_error(file, text, &e)))
        .and_then(|doc| {
            let w = Walker {
                file,
                stem: stem(name),
            };
            w.dataset(doc.root_element())
        });
    match result {
        Ok((name, desc, instances)) => {
            let (instances, operations) = instances.into_iter().unzip();
            Ok(Dataset {
                name,
                desc,
                instances,
                operations,
                sources,
            })
        }
        Err(d) => Err(ImportError {
            sources,
            diagnostics: vec![*d],
        }),
    }
}

fn stem(path: &str) -> String {
    std::path::Path::new(path)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("dataset")
        .to_string()
}

/// A syntax error of the XML itself, at its position.
fn xml_error(file: FileId, text: &str, e: &roxmltree::Error) -> Diagnostic {
    let pos = e.pos();
    let offset: usize = text
        .split_inclusive('\n')
        .take(pos.row.saturating_sub(1) as usize)
        .map(str::len)
        .sum::<usize>()
        + pos.col.saturating_sub(1) as usize;
    let offset = offset.min(text.len());
    Diagnostic::error(
        format!("malformed XML: {e}"),
        Span::new(file, offset, offset),
    )
    .with_hint("the file must be a `<dataset>` in the format of dataset.xsd")
}

/// The walk over the tree: knows the file, for spans.
pub(crate) struct Walker {
    pub(crate) file: FileId,
    stem: String,
}

impl Walker {
    /// The span of an element's start tag name.
    pub(crate) fn span(&self, n: Node) -> Span {
        let start = n.range().start;
        let len = n.tag_name().name().len() + 1;
        Span::new(self.file, start, start + len)
    }

    /// An error at element `n`.
    pub(crate) fn err(&self, n: Node, msg: impl Into<String>) -> Box<Diagnostic> {
        Box::new(
            Diagnostic::error(msg, self.span(n))
                .with_label(format!("in <{}>", n.tag_name().name())),
        )
    }

    /// The element children of `n`, checking that each is one of `allowed`, that no text but
    /// white space stands between them, and that the attributes are among `attrs`.
    pub(crate) fn children<'a, 'i>(
        &self,
        n: Node<'a, 'i>,
        allowed: &[&str],
        attrs: &[&str],
    ) -> Res<Vec<Node<'a, 'i>>> {
        for a in n.attributes() {
            let known = attrs.contains(&a.name()) && a.namespace().is_none();
            if !known && !is_schema_attr(n, a) {
                let r = a.range_qname();
                return Err(Box::new(
                    Diagnostic::error(
                        format!(
                            "attribute `{}` of <{}> is not part of dataset.xsd",
                            a.name(),
                            n.tag_name().name()
                        ),
                        Span::new(self.file, r.start, r.end),
                    )
                    .with_hint(hint_list("attributes", attrs)),
                ));
            }
        }
        let mut out = Vec::new();
        for c in n.children() {
            if c.is_element() {
                if !allowed.contains(&c.tag_name().name()) {
                    return Err(self
                        .err(
                            c,
                            format!(
                                "element <{}> is not allowed in <{}>",
                                c.tag_name().name(),
                                n.tag_name().name()
                            ),
                        )
                        .with_hint(hint_list("children", allowed)));
                }
                out.push(c);
            } else if c.is_text() && c.text().is_some_and(|t| !t.trim().is_empty()) {
                return Err(self.err(
                    n,
                    format!("text is not allowed directly in <{}>", n.tag_name().name()),
                ));
            }
        }
        Ok(out)
    }

    /// The single child named `name` (`required`: exactly one; else at most one).
    pub(crate) fn one<'a, 'i>(
        &self,
        parent: Node<'a, 'i>,
        kids: &[Node<'a, 'i>],
        name: &str,
        required: bool,
    ) -> Res<Option<Node<'a, 'i>>> {
        let mut found = kids.iter().filter(|k| k.tag_name().name() == name);
        let first = found.next().copied();
        if let Some(second) = found.next() {
            return Err(self.err(
                *second,
                format!("a second <{name}>: at most one is allowed"),
            ));
        }
        if required && first.is_none() {
            return Err(self.err(
                parent,
                format!("<{}> needs a <{name}>", parent.tag_name().name()),
            ));
        }
        Ok(first)
    }

    /// The text of a leaf element (no child elements).
    pub(crate) fn text(&self, n: Node) -> Res<String> {
        if let Some(a) = n.attributes().next() {
            let r = a.range_qname();
            return Err(Box::new(Diagnostic::error(
                format!(
                    "attribute `{}` of <{}> is not part of dataset.xsd",
                    a.name(),
                    n.tag_name().name()
                ),
                Span::new(self.file, r.start, r.end),
            )));
        }
        if let Some(c) = n.children().find(|c| c.is_element()) {
            return Err(self.err(
                c,
                format!("<{}> takes text, not elements", n.tag_name().name()),
            ));
        }
        let t: String = n
            .children()
            .filter(|c| c.is_text())
            .filter_map(|c| c.text())
            .collect();
        Ok(t.trim().to_string())
    }

    /// The optional text child `name` of `parent`.
    pub(crate) fn opt_text(&self, parent: Node, kids: &[Node], name: &str) -> Res<Option<String>> {
        self.one(parent, kids, name, false)?
            .map(|n| self.text(n))
            .transpose()
    }

    /// A required decimal child (`nonneg`: at least 0).
    pub(crate) fn decimal(
        &self,
        parent: Node,
        kids: &[Node],
        name: &str,
        nonneg: bool,
    ) -> Res<f64> {
        let n = self
            .one(parent, kids, name, true)?
            .ok_or_else(|| self.err(parent, name))?;
        let t = self.text(n)?;
        parse_decimal(&t, nonneg).ok_or_else(|| {
            self.err(
                n,
                format!(
                    "<{name}> must be a {}decimal number, got `{t}`",
                    if nonneg { "non-negative " } else { "" }
                ),
            )
        })
    }

    /// A required whole-number child.
    pub(crate) fn integer(&self, parent: Node, kids: &[Node], name: &str) -> Res<i64> {
        let n = self
            .one(parent, kids, name, true)?
            .ok_or_else(|| self.err(parent, name))?;
        let t = self.text(n)?;
        t.parse::<i64>()
            .map_err(|_| self.err(n, format!("<{name}> must be a whole number, got `{t}`")))
    }

    /// A required non-negative whole-number attribute.
    pub(crate) fn id_attr(&self, n: Node, name: &str) -> Res<u32> {
        let v = n.attribute(name).ok_or_else(|| {
            self.err(
                n,
                format!("<{}> needs the attribute `{name}`", n.tag_name().name()),
            )
        })?;
        v.trim().parse::<u32>().map_err(|_| {
            self.err(
                n,
                format!("attribute `{name}` must be a non-negative whole number, got `{v}`"),
            )
        })
    }

    fn dataset(&self, root: Node) -> Res<(Option<String>, Option<String>, Vec<Instance>)> {
        if root.tag_name().name() != "dataset" {
            return Err(self
                .err(
                    root,
                    format!("the root element is <{}>", root.tag_name().name()),
                )
                .with_hint("a dataset file starts with <dataset>"));
        }
        let kids = self.children(root, &["name", "desc", "instance"], &[])?;
        let name = self.opt_text(root, &kids, "name")?;
        let desc = self.opt_text(root, &kids, "desc")?;
        let mut instances = Vec::new();
        for (k, n) in kids
            .iter()
            .filter(|n| n.tag_name().name() == "instance")
            .enumerate()
        {
            instances.push(self.instance(*n, k)?);
        }
        if instances.is_empty() {
            return Err(self.err(root, "the dataset has no <instance>"));
        }
        Ok((name, desc, instances))
    }

    fn instance(&self, n: Node, index: usize) -> Res<Instance> {
        let kids = self.children(
            n,
            &[
                "name",
                "desc",
                "robots",
                "inter-robot-operations",
                "collision-zones",
                "production-cycle-time",
            ],
            &[],
        )?;
        let name = self
            .opt_text(n, &kids, "name")?
            .unwrap_or_else(|| format!("{} #{index}", self.stem));
        let desc = self.opt_text(n, &kids, "desc")?;
        let robots_el = self
            .one(n, &kids, "robots", true)?
            .ok_or_else(|| self.err(n, "robots"))?;
        let robots = self.robots(robots_el)?;
        let index = Index::new(&robots);
        let cycle = self.decimal(n, &kids, "production-cycle-time", true)?;
        if cycle <= 0.0 {
            let at = self
                .one(n, &kids, "production-cycle-time", true)?
                .unwrap_or(n);
            return Err(self.err(at, "the production cycle time must be positive"));
        }
        if cycle > crate::model::MAX_CYCLE {
            let at = self
                .one(n, &kids, "production-cycle-time", true)?
                .unwrap_or(n);
            return Err(self
                .err(
                    at,
                    format!(
                        "the production cycle time must be {}, not {cycle} s",
                        crate::model::MAX_CYCLE_TEXT
                    ),
                )
                .with_hint(crate::model::MAX_CYCLE_WHY));
        }
        let (lags, compatibility, operations) =
            match self.one(n, &kids, "inter-robot-operations", false)? {
                Some(ops) => self.operations(ops, &index)?,
                None => (Vec::new(), Vec::new(), Vec::new()),
            };
        let collisions = match self.one(n, &kids, "collision-zones", false)? {
            Some(z) => self.collisions(z, &index)?,
            None => Vec::new(),
        };
        let cell = CyclicCell {
            name,
            desc,
            cycle,
            robots,
            lags,
            compatibility,
            collisions,
            span: self.span(n),
        };
        Ok((cell, operations))
    }

    fn robots(&self, n: Node) -> Res<Vec<CyclicRobot>> {
        let kids = self.children(n, &["robot"], &[])?;
        if kids.is_empty() {
            return Err(self.err(n, "<robots> needs at least one <robot>"));
        }
        let mut robots = Vec::new();
        let mut aids: HashMap<u32, Node> = HashMap::new();
        let mut points: HashMap<u32, Node> = HashMap::new();
        for (k, r) in kids.iter().enumerate() {
            robots.push(self.robot(*r, k, &mut aids, &mut points)?);
        }
        Ok(robots)
    }

    fn operations(&self, n: Node, index: &Index) -> Res<Operations> {
        let kids = self.children(n, &["operation"], &[])?;
        if kids.is_empty() {
            return Err(self.err(n, "<inter-robot-operations> needs at least one <operation>"));
        }
        let (mut lags, mut compat, mut infos) = (Vec::new(), Vec::new(), Vec::new());
        let mut oids: HashMap<u32, ()> = HashMap::new();
        let mut edges: HashMap<(u32, u32), ()> = HashMap::new();
        for op in kids {
            let oid = self.id_attr(op, "oid")?;
            if oids.insert(oid, ()).is_some() {
                return Err(self.err(op, format!("a second operation with oid=\"{oid}\"")));
            }
            let k = self.children(
                op,
                &[
                    "name",
                    "desc",
                    "time-compatibility",
                    "spatial-compatibility",
                ],
                &["oid"],
            )?;
            let mut info = Operation {
                name: self.opt_text(op, &k, "name")?,
                desc: self.opt_text(op, &k, "desc")?,
                lags: lags.len()..lags.len(),
                compatibility: None,
            };
            if let Some(tc) = self.one(op, &k, "time-compatibility", false)? {
                for lag in self.children(tc, &["time-lag"], &[])? {
                    let l = self.time_lag(lag, index)?;
                    let key = (index.aid(l.from), index.aid(l.to));
                    if edges.insert(key, ()).is_some() {
                        return Err(self.err(
                            lag,
                            format!("a second time lag from activity {} to {}", key.0, key.1),
                        ));
                    }
                    lags.push(l);
                }
            }
            if let Some(sc) = self.one(op, &k, "spatial-compatibility", false)? {
                let mut pairs = Vec::new();
                for p in self.children(sc, &["compatible-pair"], &[])? {
                    let locs = self.children(p, &["location"], &[])?;
                    let [a, b] = locs.as_slice() else {
                        return Err(self.err(p, "a compatible pair has exactly two <location>s"));
                    };
                    pairs.push((self.location_ref(*a, index)?, self.location_ref(*b, index)?));
                }
                info.compatibility = Some(compat.len());
                compat.push(pairs);
            }
            info.lags.end = lags.len();
            infos.push(info);
        }
        Ok((lags, compat, infos))
    }

    fn time_lag(&self, n: Node, index: &Index) -> Res<TimeLag> {
        let k = self.children(
            n,
            &["from-activity", "to-activity", "length", "height"],
            &[],
        )?;
        let act = |name: &str| -> Res<ActRef> {
            let el = self
                .one(n, &k, name, true)?
                .ok_or_else(|| self.err(n, name))?;
            let aid = self.integer(n, &k, name)?;
            u32::try_from(aid)
                .ok()
                .and_then(|a| index.activity(a))
                .ok_or_else(|| self.err(el, format!("<{name}> refers to no activity: {aid}")))
        };
        let (from, to) = (act("from-activity")?, act("to-activity")?);
        let length = self.decimal(n, &k, "length", false)?;
        let h = self.integer(n, &k, "height")?;
        let height =
            i32::try_from(h).map_err(|_| self.err(n, format!("height {h} is too large")))?;
        Ok(TimeLag {
            from,
            to,
            length,
            height,
            span: self.span(n),
        })
    }

    /// `<location aid=… lid=…/>` as a reference to a location.
    fn location_ref(&self, n: Node, index: &Index) -> Res<ModeRef> {
        self.children(n, &[], &["aid", "lid"])?;
        let (aid, lid) = (self.id_attr(n, "aid")?, self.id_attr(n, "lid")?);
        index.location(aid, lid).ok_or_else(|| {
            self.err(
                n,
                format!("no location lid=\"{lid}\" of a static activity aid=\"{aid}\""),
            )
        })
    }

    fn collisions(&self, n: Node, index: &Index) -> Res<Vec<Collision>> {
        let kids = self.children(n, &["collision-pair"], &[])?;
        if kids.is_empty() {
            return Err(self.err(n, "<collision-zones> needs at least one <collision-pair>"));
        }
        let mut out = Vec::new();
        for p in kids {
            let items = self.children(p, &["location", "movement"], &[])?;
            let [a, b] = items.as_slice() else {
                return Err(self.err(
                    p,
                    "a collision pair has exactly two <location>s or <movement>s",
                ));
            };
            let mode = |m: Node| -> Res<ModeRef> {
                if m.tag_name().name() == "location" {
                    return self.location_ref(m, index);
                }
                self.children(m, &[], &["aid", "mid"])?;
                let (aid, mid) = (self.id_attr(m, "aid")?, self.id_attr(m, "mid")?);
                index.movement(aid, mid).ok_or_else(|| {
                    self.err(
                        m,
                        format!("no movement mid=\"{mid}\" of a dynamic activity aid=\"{aid}\""),
                    )
                })
            };
            let (a, b) = (mode(*a)?, mode(*b)?);
            if a.activity().robot() == b.activity().robot() {
                return Err(self
                    .err(p, "a collision pair must name two different robots")
                    .with_note(
                        "one robot's activities never overlap: they follow each other in its cycle",
                    ));
            }
            out.push(Collision {
                a,
                b,
                span: self.span(p),
            });
        }
        Ok(out)
    }
}

fn is_schema_attr(n: Node, a: roxmltree::Attribute) -> bool {
    n.tag_name().name() == "dataset"
        && a.namespace() == Some("http://www.w3.org/2001/XMLSchema-instance")
}

fn hint_list(what: &str, names: &[&str]) -> String {
    if names.is_empty() {
        format!("this element takes no {what}")
    } else {
        format!("allowed {what}: {}", names.join(", "))
    }
}

/// A decimal as dataset.xsd writes it (`xs:decimal`: digits with an optional sign and point, no
/// exponent), finite.
pub(crate) fn parse_decimal(t: &str, nonneg: bool) -> Option<f64> {
    let body = t.strip_prefix(['-', '+']).unwrap_or(t);
    let ok = !body.is_empty()
        && body.chars().all(|c| c.is_ascii_digit() || c == '.')
        && body.chars().filter(|&c| c == '.').count() <= 1
        && body.chars().any(|c| c.is_ascii_digit());
    let v: f64 = if ok { t.parse().ok()? } else { return None };
    (v.is_finite() && (!nonneg || v >= 0.0)).then_some(v)
}

/// Activity ids, locations and movements of an instance, for references.
struct Index {
    acts: HashMap<u32, ActRef>,
    aid_of: HashMap<ActRef, u32>,
    locs: HashMap<(u32, u32), ModeRef>,
    movs: HashMap<(u32, u32), ModeRef>,
}

impl Index {
    fn new(robots: &[CyclicRobot]) -> Index {
        let mut ix = Index {
            acts: HashMap::new(),
            aid_of: HashMap::new(),
            locs: HashMap::new(),
            movs: HashMap::new(),
        };
        for (r, robot) in robots.iter().enumerate() {
            for (i, s) in robot.statics.iter().enumerate() {
                ix.acts.insert(s.id, ActRef::Static(r, i));
                ix.aid_of.insert(ActRef::Static(r, i), s.id);
                for (l, loc) in s.locations.iter().enumerate() {
                    let m = ModeRef::Location {
                        robot: r,
                        act: i,
                        loc: l,
                    };
                    ix.locs.insert((s.id, loc.id), m);
                }
            }
            for (i, d) in robot.dynamics.iter().enumerate() {
                ix.acts.insert(d.id, ActRef::Dynamic(r, i));
                ix.aid_of.insert(ActRef::Dynamic(r, i), d.id);
                for (m, mv) in d.movements.iter().enumerate() {
                    let mr = ModeRef::Movement {
                        robot: r,
                        act: i,
                        mov: m,
                    };
                    ix.movs.insert((d.id, mv.id), mr);
                }
            }
        }
        ix
    }
    fn activity(&self, aid: u32) -> Option<ActRef> {
        self.acts.get(&aid).copied()
    }
    fn aid(&self, a: ActRef) -> u32 {
        self.aid_of.get(&a).copied().unwrap_or(u32::MAX)
    }
    fn location(&self, aid: u32, lid: u32) -> Option<ModeRef> {
        self.locs.get(&(aid, lid)).copied()
    }
    fn movement(&self, aid: u32, mid: u32) -> Option<ModeRef> {
        self.movs.get(&(aid, mid)).copied()
    }
}
