//! Our own MILP IR, its deterministic LP/MPS writers, and the HiGHS back end.
//!
//! In: columns (continuous, integer or binary, with bounds) and rows (`<=`, `>=` or `=`), each
//! named readably (`start[R1.pick]`, `excl[press:R1.insert|R2.load]`) and remembering the cell
//! construct and [`Span`] that produced it ([`Origin`]); a linear objective to minimise.
//! Out: LP text ([`Problem::to_lp`]) and fixed-format MPS ([`Problem::to_mps`]) — same problem,
//! same bytes: everything is written in declaration order with one fixed float format — and a
//! [`MilpSolution`] from HiGHS ([`Problem::solve`]) with status, objective, best bound and gap.
//!
//! Rows are written as expressions over column ids ([`Expr`]: `(start[b] - start[a] -
//! dur[a]).geq(lag)`, see [`Problem::add_constraint`]).
//!
//! Names are kept as built; the LP writer maps the characters that the LP grammar reserves
//! (`[`, `]`, `:` and a few more) to safe ones (see [`lp_name`]), so the file is readable by
//! HiGHS, CPLEX and Gurobi alike.

use std::fmt::Write as _;

use crate::span::Span;

mod expr;
mod restrict;
mod solve;

pub use expr::{Constraint, Expr};
pub use restrict::Keep;
pub use solve::{
    HighsOption, Interrupt, Limit, LogSink, MilpSolution, SolveError, SolveOptions, SolveStatus,
};

/// Index of a column in [`Problem::columns`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ColId(pub usize);

/// Index of a row in [`Problem::rows`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RowId(pub usize);

/// The type of a column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarKind {
    /// A real number within its bounds.
    Continuous,
    /// A whole number within its bounds.
    Integer,
    /// 0 or 1.
    Binary,
}

/// The construct of the cell file that produced a column or a row.
#[derive(Debug, Clone, PartialEq)]
pub struct Origin {
    /// What kind of construct: `operation`, `precedence`, `zone`, `task`, `robot`, `cell`, …
    pub construct: &'static str,
    /// Which one, readably (`R1.pick`, `press`, `R2.weld after R1.load`).
    pub label: String,
    /// Where it was written (an empty span for constructs that have none).
    pub span: Span,
}

impl Origin {
    /// An origin from its parts.
    pub fn new(construct: &'static str, label: impl Into<String>, span: Span) -> Self {
        Origin {
            construct,
            label: label.into(),
            span,
        }
    }
}

/// One variable of the problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Unique readable name.
    pub name: String,
    /// Continuous, integer or binary.
    pub kind: VarKind,
    /// Lower bound (may be `-inf`).
    pub lower: f64,
    /// Upper bound (may be `+inf`).
    pub upper: f64,
    /// What produced it.
    pub origin: Origin,
}

/// Sense of a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sense {
    /// `terms <= rhs`
    Le,
    /// `terms >= rhs`
    Ge,
    /// `terms = rhs`
    Eq,
}

/// One linear constraint `sum coef * col  (<=|>=|=)  rhs`.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Unique readable name.
    pub name: String,
    /// Coefficients, one per column, sorted by column, no zeros.
    pub terms: Vec<(ColId, f64)>,
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub rhs: f64,
    /// What produced it.
    pub origin: Origin,
}

/// A mixed-integer linear program: minimise `objective · x + offset` subject to the rows.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Problem {
    /// The problem's name (written as a comment / the MPS NAME).
    pub name: String,
    /// Columns in declaration order.
    pub columns: Vec<Column>,
    /// Rows in declaration order.
    pub rows: Vec<Row>,
    /// Objective coefficients, sorted by column, no zeros.
    pub objective: Vec<(ColId, f64)>,
    /// Constant term of the objective.
    pub offset: f64,
}

/// Merges duplicate columns, drops zero coefficients and sorts by column.
fn normalise(terms: impl IntoIterator<Item = (ColId, f64)>) -> Vec<(ColId, f64)> {
    let mut v: Vec<(ColId, f64)> = terms.into_iter().collect();
    v.sort_by_key(|t| t.0);
    let mut out: Vec<(ColId, f64)> = Vec::with_capacity(v.len());
    for (c, a) in v {
        match out.last_mut() {
            Some(last) if last.0 == c => last.1 += a,
            _ => out.push((c, a)),
        }
    }
    out.retain(|t| t.1 != 0.0);
    out
}

/// The longest name (in bytes) a column, a row or an origin keeps whole. Names are made from
/// the input's names, once per column: a robot named with 190 000 characters would otherwise
/// cost 190 kB per column, gigabytes for one cell.
pub const NAME_MAX: usize = 160;

/// `name` itself when it is at most [`NAME_MAX`] bytes; otherwise its first and last 64 bytes
/// or less (whole characters) around `~` and the 16 hex digits of its FNV-1a hash, at most 146
/// bytes, so that names that differ anywhere still differ (but for a 2^-64 chance), and the
/// same name always gives the same result. Also what file names made from names go through.
pub fn bounded_name(name: String) -> String {
    if name.len() <= NAME_MAX {
        return name;
    }
    let hash = name.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    let mut head = 64;
    while !name.is_char_boundary(head) {
        head -= 1;
    }
    let mut tail = name.len() - 64;
    while !name.is_char_boundary(tail) {
        tail += 1;
    }
    format!("{}~{hash:016x}~{}", &name[..head], &name[tail..])
}

fn bounded_origin(mut o: Origin) -> Origin {
    if o.label.len() > NAME_MAX {
        o.label = bounded_name(std::mem::take(&mut o.label));
    }
    o
}

impl Problem {
    /// An empty problem.
    pub fn new(name: impl Into<String>) -> Self {
        Problem {
            name: name.into(),
            ..Problem::default()
        }
    }

    /// Adds a column and returns its id. Binary columns get bounds `[0, 1]` whatever is passed.
    pub fn add_column(
        &mut self,
        name: impl Into<String>,
        kind: VarKind,
        lower: f64,
        upper: f64,
        origin: Origin,
    ) -> ColId {
        let (lower, upper) = match kind {
            VarKind::Binary => (0.0, 1.0),
            _ => (lower, upper),
        };
        self.columns.push(Column {
            name: bounded_name(name.into()),
            kind,
            lower,
            upper,
            origin: bounded_origin(origin),
        });
        ColId(self.columns.len() - 1)
    }

    /// Adds a row and returns its id.
    pub fn add_row(
        &mut self,
        name: impl Into<String>,
        terms: impl IntoIterator<Item = (ColId, f64)>,
        sense: Sense,
        rhs: f64,
        origin: Origin,
    ) -> RowId {
        self.rows.push(Row {
            name: bounded_name(name.into()),
            terms: normalise(terms),
            sense,
            rhs,
            origin: bounded_origin(origin),
        });
        RowId(self.rows.len() - 1)
    }

    /// Adds `coef` to the objective coefficient of `col`.
    pub fn add_objective(&mut self, col: ColId, coef: f64) {
        // Columns are mostly costed in the order they are made: append without a re-sort.
        if self.objective.last().is_none_or(|&(c, _)| c < col) {
            if coef != 0.0 {
                self.objective.push((col, coef));
            }
            return;
        }
        let terms = std::mem::take(&mut self.objective);
        self.objective = normalise(terms.into_iter().chain([(col, coef)]));
    }

    /// Adds a constant to the objective.
    pub fn add_offset(&mut self, c: f64) {
        self.offset += c;
    }

    /// Number of binary or integer columns.
    pub fn num_integer(&self) -> usize {
        self.columns
            .iter()
            .filter(|c| c.kind != VarKind::Continuous)
            .count()
    }

    /// The objective value at `x` (one value per column).
    pub fn objective_at(&self, x: &[f64]) -> f64 {
        self.offset
            + self
                .objective
                .iter()
                .map(|&(c, a)| a * x.get(c.0).copied().unwrap_or(0.0))
                .sum::<f64>()
    }

    /// The largest violation of any row or bound at `x`, with the row's or column's name.
    pub fn max_violation(&self, x: &[f64]) -> (f64, String) {
        let mut worst = (0.0, String::new());
        for (i, col) in self.columns.iter().enumerate() {
            let v = x.get(i).copied().unwrap_or(0.0);
            let viol = (col.lower - v).max(v - col.upper).max(0.0);
            if viol > worst.0 {
                worst = (viol, col.name.clone());
            }
        }
        for row in &self.rows {
            let lhs: f64 = row
                .terms
                .iter()
                .map(|&(c, a)| a * x.get(c.0).copied().unwrap_or(0.0))
                .sum();
            let viol = match row.sense {
                Sense::Le => (lhs - row.rhs).max(0.0),
                Sense::Ge => (row.rhs - lhs).max(0.0),
                Sense::Eq => (lhs - row.rhs).abs(),
            };
            if viol > worst.0 {
                worst = (viol, row.name.clone());
            }
        }
        worst
    }

    /// The problem in CPLEX LP format, deterministic (declaration order, [`fmt_num`] floats).
    pub fn to_lp(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "\\ cellc scheduling MILP: {}",
            self.name.replace('\n', " ")
        );
        let _ = writeln!(
            s,
            "\\ {} columns ({} integer), {} rows",
            self.columns.len(),
            self.num_integer(),
            self.rows.len()
        );
        s.push_str("Minimize\n obj:");
        write_terms(&mut s, &self.objective, &self.columns);
        if self.offset != 0.0 {
            let _ = write!(s, " {} {}", sign(self.offset), fmt_num(self.offset.abs()));
        }
        if self.objective.is_empty() && self.offset == 0.0 {
            s.push_str(" 0");
        }
        s.push_str("\nSubject To\n");
        for row in &self.rows {
            let _ = write!(s, " {}:", lp_name(&row.name));
            write_terms(&mut s, &row.terms, &self.columns);
            if row.terms.is_empty() {
                s.push_str(" 0");
            }
            let op = match row.sense {
                Sense::Le => "<=",
                Sense::Ge => ">=",
                Sense::Eq => "=",
            };
            let _ = writeln!(s, " {op} {}", fmt_num(row.rhs));
        }
        s.push_str("Bounds\n");
        for col in &self.columns {
            if col.kind == VarKind::Binary {
                continue;
            }
            let n = lp_name(&col.name);
            let (lo, hi) = (col.lower, col.upper);
            if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
                let _ = writeln!(s, " {n} free");
            } else if lo == hi {
                let _ = writeln!(s, " {n} = {}", fmt_num(lo));
            } else if lo == f64::NEG_INFINITY {
                let _ = writeln!(s, " -inf <= {n} <= {}", fmt_num(hi));
            } else if hi == f64::INFINITY {
                let _ = writeln!(s, " {n} >= {}", fmt_num(lo));
            } else {
                let _ = writeln!(s, " {} <= {n} <= {}", fmt_num(lo), fmt_num(hi));
            }
        }
        let general: Vec<&Column> = self
            .columns
            .iter()
            .filter(|c| c.kind == VarKind::Integer)
            .collect();
        if !general.is_empty() {
            s.push_str("General\n");
            for c in general {
                let _ = writeln!(s, " {}", lp_name(&c.name));
            }
        }
        let binary: Vec<&Column> = self
            .columns
            .iter()
            .filter(|c| c.kind == VarKind::Binary)
            .collect();
        if !binary.is_empty() {
            s.push_str("Binary\n");
            for c in binary {
                let _ = writeln!(s, " {}", lp_name(&c.name));
            }
        }
        s.push_str("End\n");
        s
    }

    /// The problem in free MPS format (names as in [`Problem::to_lp`]), deterministic.
    pub fn to_mps(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "NAME {}", lp_name(&self.name));
        s.push_str("ROWS\n N obj\n");
        for row in &self.rows {
            let t = match row.sense {
                Sense::Le => "L",
                Sense::Ge => "G",
                Sense::Eq => "E",
            };
            let _ = writeln!(s, " {t} {}", lp_name(&row.name));
        }
        // Column-wise coefficients: collect per column in row order.
        let mut per_col: Vec<Vec<(usize, f64)>> = vec![Vec::new(); self.columns.len()];
        for &(c, a) in &self.objective {
            if let Some(v) = per_col.get_mut(c.0) {
                v.push((usize::MAX, a));
            }
        }
        for (r, row) in self.rows.iter().enumerate() {
            for &(c, a) in &row.terms {
                if let Some(v) = per_col.get_mut(c.0) {
                    v.push((r, a));
                }
            }
        }
        s.push_str("COLUMNS\n");
        let mut in_int = false;
        for (i, col) in self.columns.iter().enumerate() {
            let int = col.kind != VarKind::Continuous;
            if int != in_int {
                let m = if int { "INTORG" } else { "INTEND" };
                let _ = writeln!(s, " MARKER 'MARKER' '{m}'");
                in_int = int;
            }
            let n = lp_name(&col.name);
            let entries = per_col.get(i).map(Vec::as_slice).unwrap_or(&[]);
            if entries.is_empty() {
                let _ = writeln!(s, " {n} obj 0");
            }
            // Objective first (usize::MAX sorts last, so write it explicitly first).
            for &(_, a) in entries.iter().filter(|e| e.0 == usize::MAX) {
                let _ = writeln!(s, " {n} obj {}", fmt_num(a));
            }
            for &(r, a) in entries.iter().filter(|e| e.0 != usize::MAX) {
                if let Some(row) = self.rows.get(r) {
                    let _ = writeln!(s, " {n} {} {}", lp_name(&row.name), fmt_num(a));
                }
            }
        }
        if in_int {
            s.push_str(" MARKER 'MARKER' 'INTEND'\n");
        }
        s.push_str("RHS\n");
        if self.offset != 0.0 {
            // MPS convention: the RHS of the objective row is minus the constant.
            let _ = writeln!(s, " RHS obj {}", fmt_num(-self.offset));
        }
        for row in &self.rows {
            if row.rhs != 0.0 {
                let _ = writeln!(s, " RHS {} {}", lp_name(&row.name), fmt_num(row.rhs));
            }
        }
        s.push_str("BOUNDS\n");
        for col in &self.columns {
            let n = lp_name(&col.name);
            match col.kind {
                VarKind::Binary => {
                    let _ = writeln!(s, " BV BND {n}");
                }
                _ => {
                    let (lo, hi) = (col.lower, col.upper);
                    if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
                        let _ = writeln!(s, " FR BND {n}");
                        continue;
                    }
                    if lo == hi {
                        let _ = writeln!(s, " FX BND {n} {}", fmt_num(lo));
                        continue;
                    }
                    if lo == f64::NEG_INFINITY {
                        let _ = writeln!(s, " MI BND {n}");
                    } else if lo != 0.0 {
                        let _ = writeln!(s, " LO BND {n} {}", fmt_num(lo));
                    }
                    if hi != f64::INFINITY {
                        let _ = writeln!(s, " UP BND {n} {}", fmt_num(hi));
                    } else if col.kind == VarKind::Integer {
                        let _ = writeln!(s, " PL BND {n}");
                    }
                }
            }
        }
        s.push_str("ENDATA\n");
        s
    }
}

fn sign(a: f64) -> &'static str {
    if a < 0.0 { "-" } else { "+" }
}

fn write_terms(s: &mut String, terms: &[(ColId, f64)], cols: &[Column]) {
    for (i, &(c, a)) in terms.iter().enumerate() {
        let name = cols.get(c.0).map_or("?", |c| c.name.as_str());
        let n = lp_name(name);
        if i == 0 && a >= 0.0 {
            if a == 1.0 {
                let _ = write!(s, " {n}");
            } else {
                let _ = write!(s, " {} {n}", fmt_num(a));
            }
        } else if a.abs() == 1.0 {
            let _ = write!(s, " {} {n}", sign(a));
        } else {
            let _ = write!(s, " {} {} {n}", sign(a), fmt_num(a.abs()));
        }
    }
}

/// Fixed float format of the writers: the shortest decimal that reads back to the same `f64`
/// (Rust's `Display`), `-0` written as `0`, infinities as `inf` / `-inf`.
pub fn fmt_num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x == f64::INFINITY {
        "inf".into()
    } else if x == f64::NEG_INFINITY {
        "-inf".into()
    } else if x.abs() >= 1e15 || x.abs() < 1e-6 {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A name as written to LP/MPS files: `[`→`(`, `]`→`)`, `:`→`@`, whitespace→`_`; every other
/// character that is not a letter, digit or one of `_.()|@,#-` becomes `_`; a leading digit or
/// `.` gets a `_` prefix.
pub fn lp_name(name: &str) -> String {
    let mut out = String::with_capacity(name.len() + 1);
    for (i, ch) in name.chars().enumerate() {
        let c = match ch {
            '[' => '(',
            ']' => ')',
            ':' => '@',
            c if c.is_ascii_alphanumeric() => c,
            '_' | '.' | '(' | ')' | '|' | '@' | ',' | '#' => ch,
            '-' if i > 0 => '-',
            _ => '_',
        };
        if i == 0 && (c.is_ascii_digit() || c == '.') {
            out.push('_');
        }
        out.push(c);
    }
    if out.is_empty() {
        out.push('_');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o() -> Origin {
        Origin::new("cell", "test", Span::default())
    }

    #[test]
    fn lp_text_is_sorted_and_formatted() {
        let mut p = Problem::new("t");
        let x = p.add_column("start[R1.a]", VarKind::Continuous, 0.0, 10.0, o());
        let y = p.add_column("b", VarKind::Binary, 0.0, 0.0, o());
        p.add_row(
            "excl[z:R1.a|R2.b]",
            [(y, -2.5), (x, 1.0), (x, 1.0)],
            Sense::Le,
            3.0,
            o(),
        );
        p.add_objective(x, 0.5);
        p.add_offset(-1.25);
        let lp = p.to_lp();
        assert!(lp.contains(" excl(z@R1.a|R2.b): 2 start(R1.a) - 2.5 b <= 3\n"));
        assert!(lp.contains(" obj: 0.5 start(R1.a) - 1.25\n"));
        assert!(lp.contains("Binary\n b\n"));
        assert_eq!(lp, p.clone().to_lp());
    }

    #[test]
    fn lp_names_are_safe() {
        assert_eq!(lp_name("1x y:z[a]"), "_1x_y@z(a)");
    }

    #[test]
    fn violation_finds_the_broken_row() {
        let mut p = Problem::new("t");
        let x = p.add_column("x", VarKind::Continuous, 0.0, 10.0, o());
        p.add_row("r", [(x, 1.0)], Sense::Ge, 4.0, o());
        let (v, n) = p.max_violation(&[3.0]);
        assert!((v - 1.0).abs() < 1e-12);
        assert_eq!(n, "r");
    }
}
