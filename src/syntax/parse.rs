//! The pest parser and the conversion of its pairs into [`ast`] nodes.
//!
//! In: the text of one file and its [`FileId`]. Out: an [`ast::File`], or one [`Diagnostic`]
//! for the first syntax error, whose message names what was expected in words a user knows
//! ([`rule_name`]) and, for a misspelled keyword, the closest one.

use pest::Parser as _;
use pest::error::{ErrorVariant, InputLocation};
use pest::iterators::Pair;

use super::ast::*;
use crate::diagnostic::{Diagnostic, closest};
use crate::span::{FileId, Span};

mod generated {
    #![allow(missing_docs)]
    /// The generated pest parser of `grammar/cell.pest`.
    #[derive(pest_derive::Parser)]
    #[grammar = "../grammar/cell.pest"]
    pub struct CellParser;
}
pub use generated::{CellParser, Rule};

mod cyclic;

/// What a grammar rule is called in error messages (an exhaustive match, so that a new rule
/// cannot be forgotten).
pub fn rule_name(rule: Rule) -> &'static str {
    match rule {
        Rule::EOI => "end of file",
        Rule::WHITESPACE => "whitespace",
        Rule::COMMENT => "a comment",
        Rule::inline_ws => "a space",
        Rule::ident_char => "a letter or digit",
        Rule::file => "`include`, `cell`, `robot`, `zone`, `task` or `precedence`",
        Rule::item => "`include`, `cell`, `robot`, `zone`, `task` or `precedence`",
        Rule::include => "an include",
        Rule::cell_block => "a `cell { … }` block",
        Rule::setting => "a setting",
        Rule::cycle_setting => "a cycle bound",
        Rule::relative_bound => "a relative cycle bound such as `110% min`",
        Rule::property => "a setting or parameter name",
        Rule::prop_block => "`{`",
        Rule::prop_value => "a value",
        Rule::robot => "a robot",
        Rule::robot_source => "a robot model",
        Rule::urdf_source => "`urdf \"file\" from \"base\" to \"tip\"`",
        Rule::dh_source => "`dh standard` or `dh modified`",
        Rule::builtin_source => "a built-in model name, `urdf` or `dh`",
        Rule::robot_body => "`{`",
        Rule::robot_item => "a robot parameter",
        Rule::link => "`link`",
        Rule::payload => "`payload`",
        Rule::standstill => "`standstill`",
        Rule::mode => "a power-saving mode such as `brakes after 2 s at 40 W`",
        Rule::zone => "a zone",
        Rule::task => "a task",
        Rule::after_list => "`after`",
        Rule::dep => "an operation or task",
        Rule::node => "a qualified name such as `robot.name`",
        Rule::operation => "an operation (`move`, `hold` or `op`)",
        Rule::move_op => "`move`",
        Rule::waypoints => "`through`",
        Rule::samples => "`from`",
        Rule::sample_time => "`time`",
        Rule::sample_joints => "`joints`",
        Rule::hold_op => "`hold`",
        Rule::given_op => "`op`",
        Rule::energy_table => "`table`",
        Rule::table_point => "a point `duration: energy`",
        Rule::energy_poly => "an energy polynomial such as `120 J + 3 J/s * d`",
        Rule::poly_sign => "`+` or `-`",
        Rule::poly_term => "a term such as `3 J/s * d`",
        Rule::d_power => "`d`",
        Rule::op_clause => "`in`, `duration` or `idle`",
        Rule::idle_clause => "`idle`",
        Rule::zones_clause => "`in`",
        Rule::duration_clause => "`duration`",
        Rule::duration_range => "a range such as `1 s .. 4 s`",
        Rule::duration_cmp => "`>=` or `<=`",
        Rule::cmp => "`>=` or `<=`",
        Rule::precedence => "a precedence",
        Rule::value => "a value",
        Rule::vec_value => "a vector such as `[0, 90, 0] deg`",
        Rule::vector => "a vector",
        Rule::quantity => "a number",
        Rule::number => "a number",
        Rule::integer => "an integer",
        Rule::unit => "a unit",
        Rule::unit_factor => "a unit",
        Rule::reserved => "a keyword",
        Rule::ident => "a name",
        Rule::string => "a string in double quotes",
        Rule::string_inner => "a string",
        Rule::kw_include => "`include`",
        Rule::kw_cell => "`cell`",
        Rule::kw_cycle => "`cycle`",
        Rule::kw_of => "`of`",
        Rule::kw_min => "`min`",
        Rule::kw_minimum => "`minimum`",
        Rule::kw_robot => "`robot`",
        Rule::kw_urdf => "`urdf`",
        Rule::kw_from => "`from`",
        Rule::kw_to => "`to`",
        Rule::kw_dh => "`dh`",
        Rule::kw_link => "`link`",
        Rule::kw_payload => "`payload`",
        Rule::kw_at => "`at`",
        Rule::kw_inertia => "`inertia`",
        Rule::kw_standstill => "`standstill`",
        Rule::kw_after => "`after`",
        Rule::kw_zone => "`zone`",
        Rule::kw_task => "`task`",
        Rule::kw_move => "`move`",
        Rule::kw_through => "`through`",
        Rule::kw_time => "`time`",
        Rule::kw_joints => "`joints`",
        Rule::kw_hold => "`hold`",
        Rule::kw_op => "`op`",
        Rule::kw_energy => "`energy`",
        Rule::kw_table => "`table`",
        Rule::kw_for => "`for`",
        Rule::kw_d => "`d`",
        Rule::kw_in => "`in`",
        Rule::kw_duration => "`duration`",
        Rule::kw_idle => "`idle`",
        Rule::kw_precedence => "`precedence`",
        Rule::kw_home => "`home`",
        Rule::cyclic_robot => "a cyclic robot",
        Rule::cyclic_item => "`standstill`, `stay` or `move`",
        Rule::cyclic_modes => "`standstill`",
        Rule::cyclic_mode => "a power-saving mode such as `brakes after 2 s at 40 W`",
        Rule::stay => "`stay`",
        Rule::stay_time => "a duration such as `2 s` or `0 s .. 30 s`",
        Rule::place => "a location (a point name)",
        Rule::place_power => "`(`",
        Rule::mode_power => "a mode and its power such as `brakes 80 W`",
        Rule::last => "`last`",
        Rule::travel => "`move`",
        Rule::travel_path => "a movement such as `p0 -> p1 energy 10 J for 1 s .. 2 s`",
        Rule::id_clause => "`id`",
        Rule::lag => "a time lag",
        Rule::compatible => "`compatible`",
        Rule::alt_pair => "a pair `a.x at p, b.y at q`",
        Rule::collision => "a collision",
        Rule::alt_ref => {
            "a location `robot.activity at point` or a movement `robot.activity at p -> q`"
        }
        Rule::kw_cyclic => "`cyclic`",
        Rule::kw_stay => "`stay`",
        Rule::kw_last => "`last`",
        Rule::kw_id => "`id`",
        Rule::kw_lag => "`lag`",
        Rule::kw_height => "`height`",
        Rule::kw_compatible => "`compatible`",
        Rule::kw_collision => "`collision`",
    }
}

/// Whether a rule is a bare keyword (which carries no content in the tree).
fn is_keyword(rule: Rule) -> bool {
    matches!(
        rule,
        Rule::kw_include
            | Rule::kw_cell
            | Rule::kw_cycle
            | Rule::kw_of
            | Rule::kw_min
            | Rule::kw_minimum
            | Rule::kw_robot
            | Rule::kw_urdf
            | Rule::kw_from
            | Rule::kw_to
            | Rule::kw_dh
            | Rule::kw_link
            | Rule::kw_payload
            | Rule::kw_at
            | Rule::kw_inertia
            | Rule::kw_standstill
            | Rule::kw_after
            | Rule::kw_zone
            | Rule::kw_task
            | Rule::kw_move
            | Rule::kw_through
            | Rule::kw_time
            | Rule::kw_joints
            | Rule::kw_hold
            | Rule::kw_op
            | Rule::kw_energy
            | Rule::kw_table
            | Rule::kw_for
            | Rule::kw_d
            | Rule::kw_in
            | Rule::kw_duration
            | Rule::kw_idle
            | Rule::kw_precedence
            | Rule::kw_home
            | Rule::kw_cyclic
            | Rule::kw_stay
            | Rule::kw_last
            | Rule::kw_id
            | Rule::kw_lag
            | Rule::kw_height
            | Rule::kw_compatible
            | Rule::kw_collision
    )
}

/// Rules that enclose others; naming them in "expected …" says nothing useful.
fn is_container(rule: Rule) -> bool {
    matches!(
        rule,
        Rule::file
            | Rule::item
            | Rule::include
            | Rule::cell_block
            | Rule::robot
            | Rule::robot_body
            | Rule::zone
            | Rule::task
            | Rule::precedence
            | Rule::vector
            | Rule::prop_block
            | Rule::link
            | Rule::payload
            | Rule::standstill
            | Rule::mode
            | Rule::move_op
            | Rule::hold_op
            | Rule::given_op
            | Rule::energy_table
            | Rule::energy_poly
            | Rule::after_list
            | Rule::waypoints
            | Rule::samples
            | Rule::zones_clause
            | Rule::duration_clause
            | Rule::cycle_setting
            | Rule::table_point
            | Rule::poly_term
            | Rule::cyclic_robot
            | Rule::cyclic_modes
            | Rule::cyclic_mode
            | Rule::stay
            | Rule::place
            | Rule::travel
            | Rule::travel_path
            | Rule::lag
            | Rule::compatible
            | Rule::alt_pair
            | Rule::collision
            | Rule::alt_ref
    )
}

/// Words a line may start with, for a hint when a statement's first word is misspelled.
const LINE_WORDS: &[&str] = &[
    "include",
    "cell",
    "robot",
    "zone",
    "task",
    "precedence",
    "cycle",
    "scaling",
    "regeneration",
    "dp",
    "energy_method",
    "topp_points",
    "pwl_tolerance",
    "solver",
    "controller_period",
    "motors",
    "friction",
    "limits",
    "payload",
    "home",
    "gravity",
    "standstill",
    "link",
    "move",
    "hold",
    "op",
    "resistance",
    "torque_constant",
    "back_emf",
    "gear",
    "rotor_inertia",
    "viscous",
    "coulomb",
    "position",
    "velocity",
    "acceleration",
    "torque",
    "stay",
    "lag",
    "compatible",
    "collision",
];

/// Keywords that may start what a rule stands for (for closest-keyword hints).
fn keywords_of(rule: Rule) -> &'static [&'static str] {
    match rule {
        Rule::file | Rule::item => &["include", "cell", "robot", "zone", "task", "precedence"],
        Rule::operation => &["move", "hold", "op"],
        Rule::op_clause => &["in", "duration", "idle"],
        Rule::robot_source | Rule::builtin_source => &["urdf", "dh", "cyclic"],
        Rule::cyclic_item => &["standstill", "stay", "move"],
        _ => &[],
    }
}

/// The keyword a rule stands for, if it is one (for closest-keyword hints).
fn keyword_of(rule: Rule) -> Option<&'static str> {
    let name = rule_name(rule);
    let inner = name.strip_prefix('`')?.strip_suffix('`')?;
    inner
        .chars()
        .all(|c| c.is_ascii_alphabetic() || c == '_')
        .then_some(inner)
}

/// Parses one file.
pub fn parse_file(text: &str, file: FileId) -> Result<File, Box<Diagnostic>> {
    pest::set_error_detail(true);
    let mut pairs =
        CellParser::parse(Rule::file, text).map_err(|e| Box::new(syntax_error(text, file, &e)))?;
    let root = pairs
        .next()
        .ok_or_else(|| Diagnostic::error("the file could not be parsed", Span::new(file, 0, 0)))?;
    let b = Builder { file };
    let mut items = Vec::new();
    for p in root.into_inner() {
        match p.as_rule() {
            Rule::EOI => {}
            _ => items.push(b.item(p)?),
        }
    }
    Ok(File { items })
}

fn syntax_error(text: &str, file: FileId, e: &pest::error::Error<Rule>) -> Diagnostic {
    let reported = match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    // pest reports a rule that failed after progress at the rule's start; the attempts record
    // the furthest position reached, which is where the user's mistake is.
    let attempts = e.parse_attempts();
    let furthest = attempts.as_ref().map_or(0, |a| a.max_position);
    let pos = reported.max(furthest).min(text.len());
    let rest = text.get(pos..).unwrap_or("");
    // What was found: a word, one character, or the end of the file.
    let word: String = rest
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    let (found, len) = if rest.is_empty() {
        ("end of file".to_string(), 0)
    } else if !word.is_empty() {
        (format!("`{word}`"), word.len())
    } else {
        let c = rest.chars().next().unwrap_or(' ');
        let shown = if c.is_control() || c == '\u{FFFD}' {
            format!("character U+{:04X}", c as u32)
        } else {
            format!("`{c}`")
        };
        (shown, c.len_utf8())
    };
    let span = Span::new(file, pos, pos + len);
    let mut expected: Vec<String> = Vec::new();
    let mut keywords: Vec<&'static str> = Vec::new();
    let mut add_rule = |r: Rule, expected: &mut Vec<String>| {
        if matches!(r, Rule::WHITESPACE | Rule::COMMENT | Rule::inline_ws) {
            return;
        }
        let name = rule_name(r).to_string();
        if let Some(k) = keyword_of(r) {
            keywords.push(k);
        }
        keywords.extend_from_slice(keywords_of(r));
        if !expected.contains(&name) {
            expected.push(name);
        }
    };
    if reported >= furthest
        && let ErrorVariant::ParsingError { positives, .. } = &e.variant
    {
        for r in positives {
            add_rule(*r, &mut expected);
        }
    }
    if let Some(attempts) = &attempts {
        // `ParseAttempt` is not exported: recover the rule of each call stack from its Debug
        // text (`Rule(name)`), matched against the generated rule list.
        for cs in &attempts.call_stacks {
            let dbg = format!("{:?}", cs.deepest);
            if let Some(name) = dbg.strip_prefix("Rule(").and_then(|s| s.strip_suffix(')'))
                && let Some(r) = Rule::all_rules().iter().find(|r| format!("{r:?}") == name)
                && !is_container(*r)
            {
                add_rule(*r, &mut expected);
            }
        }
        for t in attempts.expected_tokens() {
            // `ParsingToken` is not exported; its Display is the literal for a string token.
            let token = t.to_string();
            if !token.is_empty()
                && token.chars().all(|c| c.is_ascii_punctuation())
                && !matches!(token.as_str(), "\"" | "//" | "_")
            {
                let name = format!("`{token}`");
                if !expected.contains(&name) {
                    expected.push(name);
                }
            }
        }
    }
    if expected.iter().any(|x| x == "a number") {
        expected.retain(|x| x != "`-`");
    }
    expected.sort();
    expected.dedup();
    let list = join_or(&expected);
    let message = if list.is_empty() {
        format!("unexpected {found}")
    } else {
        format!("expected {list}, found {found}")
    };
    let mut d = Diagnostic::error(message, span).with_label("unexpected here");
    let line_start = text
        .get(..pos)
        .and_then(|b| b.rfind('\n'))
        .map_or(0, |i| i + 1);
    let first: String = text
        .get(line_start..)
        .unwrap_or("")
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    let line_hint = (!LINE_WORDS.contains(&first.as_str()))
        .then(|| closest(&first, LINE_WORDS.iter().copied()))
        .flatten()
        .map(|k| format!("did you mean `{k}` at the start of this line (`{first}`)?"))
        .or_else(|| {
            (first == "stay").then(|| {
                "a `stay` belongs to a cyclic robot: `robot NAME: cyclic { … }`".to_string()
            })
        });
    let before = text.get(..pos).unwrap_or("");
    let gap = &before[before.trim_end().len()..];
    if !word.is_empty()
        && crate::units::parse_unit(&word).is_ok()
        && before
            .trim_end()
            .ends_with(|c: char| c.is_ascii_digit() || c == ']')
        && gap.contains('\n')
    {
        return d.with_hint("a unit must be on the same line as its number");
    }
    if !word.is_empty()
        && let Some(k) = closest(&word, keywords.iter().copied())
    {
        d = d.with_hint(format!("did you mean `{k}`?"));
    } else if let Some(h) = line_hint {
        d = d.with_hint(h);
    }
    d
}

fn join_or(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [a] => a.clone(),
        [init @ .., last] => format!("{} or {}", init.join(", "), last),
    }
}

/// The end of a pair without the whitespace and comments pest skips after a trailing optional
/// or repeated element (`a ~ b*` consumes the skip before an absent `b`).
fn trimmed_end(p: &Pair<Rule>) -> usize {
    let s = p.as_span();
    let text = s.as_str();
    if !text.ends_with(|c: char| c.is_whitespace()) {
        return s.end();
    }
    match p.clone().into_inner().last() {
        Some(last) => trimmed_end(&last).max(s.start()),
        None => s.start() + text.trim_end().len(),
    }
}

struct Builder {
    file: FileId,
}

type PResult<T> = Result<T, Box<Diagnostic>>;

impl Builder {
    fn span(&self, p: &Pair<Rule>) -> Span {
        let s = p.as_span();
        Span::new(self.file, s.start(), trimmed_end(p))
    }

    /// Children that carry content (keywords and signs are dropped).
    fn kids<'i>(&self, p: Pair<'i, Rule>) -> impl Iterator<Item = Pair<'i, Rule>> {
        p.into_inner()
            .filter(|c| !is_keyword(c.as_rule()) || c.as_rule() == Rule::kw_home)
    }

    fn unexpected(&self, p: &Pair<Rule>) -> Box<Diagnostic> {
        Box::new(Diagnostic::error(
            format!("internal parser error: unexpected {:?}", p.as_rule()),
            self.span(p),
        ))
    }

    fn missing(&self, span: Span) -> Box<Diagnostic> {
        Box::new(Diagnostic::error(
            "internal parser error: missing element",
            span,
        ))
    }

    fn next<'i>(
        &self,
        it: &mut impl Iterator<Item = Pair<'i, Rule>>,
        span: Span,
    ) -> PResult<Pair<'i, Rule>> {
        it.next().ok_or_else(|| self.missing(span))
    }

    fn item(&self, p: Pair<Rule>) -> PResult<Item> {
        let span = self.span(&p);
        match p.as_rule() {
            Rule::include => {
                let mut it = self.kids(p);
                Ok(Item::Include(Include {
                    path: self.string(self.next(&mut it, span)?),
                    span,
                }))
            }
            Rule::cell_block => self.cell_block(p).map(Item::Cell),
            Rule::robot => self.robot(p).map(Item::Robot),
            Rule::zone => Ok(Item::Zone(ZoneDecl {
                names: self.kids(p).map(|c| self.ident(c)).collect(),
                span,
            })),
            Rule::task => self.task(p).map(Item::Task),
            Rule::precedence => {
                let mut it = self.kids(p);
                let after = self.node(self.next(&mut it, span)?)?;
                let deps = it.map(|d| self.dep(d)).collect::<PResult<Vec<_>>>()?;
                Ok(Item::Precedence(PrecedenceDecl { after, deps, span }))
            }
            Rule::cyclic_robot => self.cyclic_robot(p).map(Item::CyclicRobot),
            Rule::lag => {
                let mut it = self.kids(p);
                let from = self.node(self.next(&mut it, span)?)?;
                let to = self.node(self.next(&mut it, span)?)?;
                let length = self.quantity(self.next(&mut it, span)?)?;
                let height = it.next().map(|h| self.integer(h));
                Ok(Item::Lag(LagDecl {
                    from,
                    to,
                    length,
                    height,
                    span,
                }))
            }
            Rule::compatible => {
                let mut pairs = Vec::new();
                for pair in self.kids(p) {
                    let ps = self.span(&pair);
                    let mut it = self.kids(pair);
                    let a = self.alt_ref(self.next(&mut it, ps)?)?;
                    let b = self.alt_ref(self.next(&mut it, ps)?)?;
                    pairs.push((a, b, ps));
                }
                Ok(Item::Compatible(CompatibleDecl { pairs, span }))
            }
            Rule::collision => {
                let mut it = self.kids(p);
                let a = self.alt_ref(self.next(&mut it, span)?)?;
                let b = self.alt_ref(self.next(&mut it, span)?)?;
                Ok(Item::Collision(CollisionDecl { a, b, span }))
            }
            _ => Err(self.unexpected(&p)),
        }
    }

    fn ident(&self, p: Pair<Rule>) -> Ident {
        Ident {
            name: p.as_str().to_string(),
            span: self.span(&p),
        }
    }

    fn string(&self, p: Pair<Rule>) -> Str {
        let span = self.span(&p);
        let raw = p.as_str();
        let inner = raw
            .strip_prefix('"')
            .and_then(|s| s.strip_suffix('"'))
            .unwrap_or(raw);
        let mut value = String::new();
        let mut esc = false;
        for c in inner.chars() {
            if esc {
                value.push(c);
                esc = false;
            } else if c == '\\' {
                esc = true;
            } else {
                value.push(c);
            }
        }
        Str { value, span }
    }

    fn unit(&self, p: Pair<Rule>) -> Unit {
        Unit {
            text: p.as_str().to_string(),
            span: self.span(&p),
        }
    }

    fn quantity(&self, p: Pair<Rule>) -> PResult<Quantity> {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let num = self.next(&mut it, span)?;
        let unit = it.next().map(|u| self.unit(u));
        Ok(Quantity {
            number: num.as_str().to_string(),
            number_span: self.span(&num),
            unit,
            span,
        })
    }

    fn value(&self, p: Pair<Rule>) -> PResult<Value> {
        match p.as_rule() {
            Rule::quantity => self.quantity(p).map(Value::Quantity),
            Rule::vec_value => self.vec_value(p).map(Value::Vector),
            Rule::kw_home => Ok(Value::Home(self.span(&p))),
            _ => Err(self.unexpected(&p)),
        }
    }

    fn vec_value(&self, p: Pair<Rule>) -> PResult<Vector> {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let vector = self.next(&mut it, span)?;
        let unit = it.next().map(|u| self.unit(u));
        let items = self
            .kids(vector)
            .map(|v| self.value(v))
            .collect::<PResult<Vec<_>>>()?;
        Ok(Vector { items, unit, span })
    }

    fn property(&self, p: Pair<Rule>) -> PResult<Property> {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let key = self.ident(self.next(&mut it, span)?);
        let v = self.next(&mut it, span)?;
        let value = match v.as_rule() {
            Rule::prop_block => PropValue::Block(self.props(v)?),
            Rule::string => PropValue::Str(self.string(v)),
            Rule::ident => PropValue::Word(self.ident(v)),
            _ => PropValue::Value(self.value(v)?),
        };
        Ok(Property { key, value, span })
    }

    fn props(&self, p: Pair<Rule>) -> PResult<Vec<Property>> {
        p.into_inner().map(|c| self.property(c)).collect()
    }

    fn cell_block(&self, p: Pair<Rule>) -> PResult<CellBlock> {
        let span = self.span(&p);
        let mut name = None;
        let mut settings = Vec::new();
        for c in self.kids(p) {
            match c.as_rule() {
                Rule::string => name = Some(self.string(c)),
                Rule::cycle_setting => {
                    let cs = self.span(&c);
                    let mut it = self.kids(c);
                    let b = self.next(&mut it, cs)?;
                    let expr = match b.as_rule() {
                        Rule::relative_bound => {
                            let bs = self.span(&b);
                            let mut bi = self.kids(b);
                            let n = self.next(&mut bi, bs)?;
                            CycleExpr::Relative {
                                percent: n.as_str().to_string(),
                                span: bs,
                            }
                        }
                        _ => CycleExpr::Absolute(self.quantity(b)?),
                    };
                    settings.push(Setting::Cycle(expr, cs));
                }
                Rule::property => settings.push(Setting::Property(self.property(c)?)),
                _ => return Err(self.unexpected(&c)),
            }
        }
        Ok(CellBlock {
            name,
            settings,
            span,
        })
    }

    fn robot(&self, p: Pair<Rule>) -> PResult<Robot> {
        let span = self.span(&p);
        let mut it = self.kids(p);
        let name = self.ident(self.next(&mut it, span)?);
        let src = self.next(&mut it, span)?;
        let source = match src.as_rule() {
            Rule::builtin_source => {
                let ss = self.span(&src);
                let mut si = src.into_inner();
                RobotSource::Builtin(self.ident(self.next(&mut si, ss)?))
            }
            Rule::dh_source => {
                let ss = self.span(&src);
                let mut si = self.kids(src);
                RobotSource::Dh {
                    convention: self.ident(self.next(&mut si, ss)?),
                }
            }
            Rule::urdf_source => {
                let ss = self.span(&src);
                let mut si = self.kids(src);
                let file = self.string(self.next(&mut si, ss)?);
                let base = self.string(self.next(&mut si, ss)?);
                let tip = self.string(self.next(&mut si, ss)?);
                RobotSource::Urdf { file, base, tip }
            }
            _ => return Err(self.unexpected(&src)),
        };
        let mut items = Vec::new();
        if let Some(body) = it.next() {
            for c in body.into_inner() {
                items.push(self.robot_item(c)?);
            }
        }
        Ok(Robot {
            name,
            source,
            items,
            span,
        })
    }

    fn robot_item(&self, p: Pair<Rule>) -> PResult<RobotItem> {
        let span = self.span(&p);
        match p.as_rule() {
            Rule::link => {
                let mut kind = None;
                let mut props = Vec::new();
                for c in self.kids(p) {
                    match c.as_rule() {
                        Rule::ident => kind = Some(self.ident(c)),
                        Rule::prop_block => props = self.props(c)?,
                        _ => return Err(self.unexpected(&c)),
                    }
                }
                Ok(RobotItem::Link(Link { kind, props, span }))
            }
            Rule::payload => {
                let mut it = self.kids(p);
                let mass = self.quantity(self.next(&mut it, span)?)?;
                let com = self.vec_value(self.next(&mut it, span)?)?;
                let inertia = match it.next() {
                    Some(v) => Some(self.vec_value(v)?),
                    None => None,
                };
                Ok(RobotItem::Payload(Payload {
                    mass,
                    com,
                    inertia,
                    span,
                }))
            }
            Rule::idle_clause => Ok(RobotItem::Idle(self.idle_clause(p)?)),
            Rule::standstill => {
                let mut modes = Vec::new();
                for m in self.kids(p) {
                    let ms = self.span(&m);
                    let mut it = self.kids(m);
                    let name = self.ident(self.next(&mut it, ms)?);
                    let after = self.quantity(self.next(&mut it, ms)?)?;
                    let power = self.quantity(self.next(&mut it, ms)?)?;
                    modes.push(Mode {
                        name,
                        after,
                        power,
                        span: ms,
                    });
                }
                Ok(RobotItem::Standstill(modes, span))
            }
            Rule::property => self.property(p).map(RobotItem::Property),
            _ => Err(self.unexpected(&p)),
        }
    }

    fn node(&self, p: Pair<Rule>) -> PResult<Node> {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let robot = self.ident(self.next(&mut it, span)?);
        let name = self.ident(self.next(&mut it, span)?);
        Ok(Node { robot, name, span })
    }

    fn dep(&self, p: Pair<Rule>) -> PResult<Dep> {
        let span = self.span(&p);
        let mut it = p.into_inner();
        let node = self.node(self.next(&mut it, span)?)?;
        let lag = match it.next() {
            Some(q) => Some(self.quantity(q)?),
            None => None,
        };
        Ok(Dep { node, lag, span })
    }

    fn task(&self, p: Pair<Rule>) -> PResult<Task> {
        let span = self.span(&p);
        let mut it = self.kids(p);
        let name = self.node(self.next(&mut it, span)?)?;
        let mut after = Vec::new();
        let mut ops = Vec::new();
        for c in it {
            match c.as_rule() {
                Rule::after_list => {
                    for d in self.kids(c) {
                        after.push(self.dep(d)?);
                    }
                }
                _ => ops.push(self.operation(c)?),
            }
        }
        Ok(Task {
            name,
            after,
            ops,
            span,
        })
    }

    fn operation(&self, p: Pair<Rule>) -> PResult<Operation> {
        let span = self.span(&p);
        let rule = p.as_rule();
        let mut it = self.kids(p).peekable();
        let name = self.ident(self.next(&mut it, span)?);
        let kind = match rule {
            Rule::move_op => {
                let path = self.next(&mut it, span)?;
                let ps = self.span(&path);
                match path.as_rule() {
                    Rule::waypoints => {
                        let mut pi = self.kids(path);
                        OpKind::Move(PathSpec::Through(self.vec_value(self.next(&mut pi, ps)?)?))
                    }
                    Rule::samples => {
                        let mut pi = self.kids(path);
                        let file = self.string(self.next(&mut pi, ps)?);
                        let mut time = None;
                        let mut joints = None;
                        for c in pi {
                            let cs = self.span(&c);
                            let r = c.as_rule();
                            let mut ci = self.kids(c);
                            let u = self.unit(self.next(&mut ci, cs)?);
                            if r == Rule::sample_time {
                                time = Some(u);
                            } else {
                                joints = Some(u);
                            }
                        }
                        OpKind::Move(PathSpec::From { file, time, joints })
                    }
                    _ => return Err(self.unexpected(&path)),
                }
            }
            Rule::hold_op => {
                let duration = self.quantity(self.next(&mut it, span)?)?;
                let mut power = self.quantity(self.next(&mut it, span)?)?;
                let mut longest = None;
                if let Some(q) = it.next_if(|q| q.as_rule() == Rule::quantity) {
                    longest = Some(power);
                    power = self.quantity(q)?;
                }
                OpKind::Hold {
                    duration,
                    longest,
                    power,
                }
            }
            Rule::given_op => {
                let e = self.next(&mut it, span)?;
                OpKind::Given(self.energy(e)?)
            }
            _ => return Err(self.missing(span)),
        };
        let mut zones = Vec::new();
        let mut durations = Vec::new();
        let mut idle = Vec::new();
        for c in it {
            let cs = self.span(&c);
            match c.as_rule() {
                Rule::zones_clause => zones.extend(self.kids(c).map(|z| self.ident(z))),
                Rule::duration_clause => {
                    let mut ci = self.kids(c);
                    let d = self.next(&mut ci, cs)?;
                    let mut di = d.clone().into_inner();
                    match d.as_rule() {
                        Rule::duration_range => {
                            let a = self.quantity(self.next(&mut di, cs)?)?;
                            let b = self.quantity(self.next(&mut di, cs)?)?;
                            durations.push(DurationClause::Range(a, b, cs));
                        }
                        Rule::duration_cmp => {
                            let cmp = self.next(&mut di, cs)?;
                            let q = self.quantity(self.next(&mut di, cs)?)?;
                            if cmp.as_str() == ">=" {
                                durations.push(DurationClause::AtLeast(q, cs));
                            } else {
                                durations.push(DurationClause::AtMost(q, cs));
                            }
                        }
                        _ => return Err(self.unexpected(&d)),
                    }
                }
                Rule::idle_clause => idle.push(self.idle_clause(c)?),
                _ => return Err(self.unexpected(&c)),
            }
        }
        Ok(Operation {
            name,
            kind,
            zones,
            durations,
            idle,
            span,
        })
    }

    fn idle_clause(&self, c: Pair<Rule>) -> PResult<IdleClause> {
        let span = self.span(&c);
        let mut it = self.kids(c);
        let power = self.quantity(self.next(&mut it, span)?)?;
        let mut modes = Vec::new();
        for m in it {
            let ms = self.span(&m);
            let mut mi = self.kids(m);
            let name = self.ident(self.next(&mut mi, ms)?);
            modes.push((name, self.quantity(self.next(&mut mi, ms)?)?));
        }
        Ok(IdleClause { power, modes, span })
    }

    fn energy(&self, p: Pair<Rule>) -> PResult<EnergySpec> {
        let span = self.span(&p);
        match p.as_rule() {
            Rule::energy_table => {
                let mut points = Vec::new();
                for tp in self.kids(p) {
                    let ts = self.span(&tp);
                    let mut it = tp.into_inner();
                    let d = self.quantity(self.next(&mut it, ts)?)?;
                    let e = self.quantity(self.next(&mut it, ts)?)?;
                    points.push((d, e));
                }
                Ok(EnergySpec::Table(points, span))
            }
            Rule::energy_poly => {
                let mut terms = Vec::new();
                let mut quantities = Vec::new();
                let mut negative = false;
                for c in self.kids(p) {
                    match c.as_rule() {
                        Rule::poly_sign => negative = c.as_str() == "-",
                        Rule::poly_term => {
                            let ts = self.span(&c);
                            let mut it = c.into_inner();
                            let coeff = self.quantity(self.next(&mut it, ts)?)?;
                            let power = it.next().map(|dp| {
                                let ds = self.span(&dp);
                                let k = dp
                                    .into_inner()
                                    .find(|x| x.as_rule() == Rule::integer)
                                    .map(|x| x.as_str().to_string())
                                    .unwrap_or_default();
                                (k, ds)
                            });
                            terms.push(PolyTerm {
                                negative,
                                coeff,
                                power,
                                span: ts,
                            });
                            negative = false;
                        }
                        Rule::quantity => quantities.push(self.quantity(c)?),
                        _ => return Err(self.unexpected(&c)),
                    }
                }
                let mut qi = quantities.into_iter();
                let min = qi.next().ok_or_else(|| self.missing(span))?;
                let max = qi.next().ok_or_else(|| self.missing(span))?;
                Ok(EnergySpec::Poly {
                    terms,
                    min,
                    max,
                    span,
                })
            }
            _ => Err(self.unexpected(&p)),
        }
    }
}
