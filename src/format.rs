//! Canonical formatting of `.cell` files (`cellc fmt`).
//!
//! In: the text of one file. Out: the same tokens in canonical layout — one statement per line,
//! blocks indented by four spaces, `;` separators dropped, single spaces between words, none
//! inside units (`N*m/A`) and qualified names, a blank line around top-level blocks, at most
//! one blank line kept from the source, every comment kept (own-line comments on their own
//! line, trailing comments after two spaces). The parse tree tells which token starts a
//! statement and which text is one token (numbers, units, strings, `robot.name`); the text is
//! then re-tokenised, so nothing the parser drops (comments) is lost. Formatting is idempotent.

use std::collections::{BTreeMap, BTreeSet};

use pest::Parser as _;
use pest::iterators::Pair;

use crate::diagnostic::Diagnostic;
use crate::span::FileId;
use crate::syntax::parse::{CellParser, Rule};

const INDENT: &str = "    ";

/// Formats a file; returns the diagnostic of its first syntax error when it does not parse.
///
/// ```
/// let text = "cell \"c\" {   cycle <= 10 s }\n";
/// let once = cellc::format_cell(text, cellc::FileId(0)).expect("parses");
/// assert_eq!(cellc::format_cell(&once, cellc::FileId(0)).expect("parses"), once);
/// ```
pub fn format(text: &str, file: FileId) -> Result<String, Box<Diagnostic>> {
    // Validate (and report) exactly as `check` does.
    crate::syntax::parse(text, file)?;
    let pairs = CellParser::parse(Rule::file, text).map_err(|_| {
        Diagnostic::error(
            "the file could not be parsed",
            crate::span::Span::new(file, 0, 0),
        )
    })?;
    let mut info = Info::default();
    for p in pairs {
        collect(p, 0, &mut info);
    }
    Ok(emit(text, &info))
}

#[derive(Default)]
struct Info {
    /// Start offsets of statements, with their depth in the block structure.
    starts: BTreeMap<usize, usize>,
    /// Top-level items that have a block.
    block_items: BTreeSet<usize>,
    /// Text ranges printed as one token: start -> end.
    glue: BTreeMap<usize, usize>,
    /// Starts of units that follow a number (printed after one space; `%` attaches).
    units: BTreeSet<usize>,
}

fn collect(p: Pair<Rule>, depth: usize, info: &mut Info) {
    let span = p.as_span();
    let rule = p.as_rule();
    let statement = matches!(
        rule,
        Rule::include
            | Rule::cell_block
            | Rule::robot
            | Rule::zone
            | Rule::task
            | Rule::precedence
            | Rule::property
            | Rule::cycle_setting
            | Rule::link
            | Rule::payload
            | Rule::standstill
            | Rule::mode
            | Rule::move_op
            | Rule::hold_op
            | Rule::given_op
            | Rule::cyclic_robot
            | Rule::cyclic_modes
            | Rule::cyclic_mode
            | Rule::stay
            | Rule::travel
            | Rule::travel_path
            | Rule::lag
            | Rule::compatible
            | Rule::alt_pair
            | Rule::collision
    );
    if statement {
        info.starts.insert(span.start(), depth);
        let has_block = match rule {
            Rule::cell_block | Rule::task | Rule::cyclic_robot | Rule::compatible => true,
            Rule::robot => p
                .clone()
                .into_inner()
                .any(|c| c.as_rule() == Rule::robot_body),
            _ => false,
        };
        if depth == 0 && has_block {
            info.block_items.insert(span.start());
        }
    }
    match rule {
        Rule::number | Rule::integer | Rule::string | Rule::node | Rule::d_power => {
            info.glue.insert(span.start(), span.end());
            return;
        }
        Rule::unit => {
            info.glue.insert(span.start(), span.end());
            info.units.insert(span.start());
            return;
        }
        _ => {}
    }
    let inner_depth = if statement { depth + 1 } else { depth };
    for c in p.into_inner() {
        // `idle …` is a statement of a robot's body, and a clause after an operation.
        if rule == Rule::robot_body && c.as_rule() == Rule::idle_clause {
            info.starts.insert(c.as_span().start(), inner_depth);
        }
        collect(c, inner_depth, info);
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Word,
    Comment,
    Punct,
}

struct Token<'a> {
    text: &'a str,
    start: usize,
    kind: Kind,
    /// Newlines between the previous token and this one.
    newlines: usize,
}

fn tokenize<'a>(text: &'a str, info: &Info) -> Vec<Token<'a>> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut newlines = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'\n' {
            newlines += 1;
            i += 1;
            continue;
        }
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        if text[i..].starts_with('\u{FEFF}') {
            i += '\u{FEFF}'.len_utf8();
            continue;
        }
        let start = i;
        let (end, kind) = if let Some(&end) = info.glue.get(&i) {
            (end, Kind::Word)
        } else if text[i..].starts_with("//") {
            let end = text[i..].find('\n').map_or(text.len(), |n| i + n);
            (end, Kind::Comment)
        } else if c.is_ascii_alphanumeric() || c == b'_' {
            let mut j = i;
            while j < bytes.len() && (bytes[j].is_ascii_alphanumeric() || bytes[j] == b'_') {
                j += 1;
            }
            (j, Kind::Word)
        } else if ["<=", ">=", "..", "->"]
            .iter()
            .any(|p| text[i..].starts_with(p))
        {
            (i + 2, Kind::Punct)
        } else {
            let len = text[i..].chars().next().map_or(1, |ch| ch.len_utf8());
            (i + len, Kind::Punct)
        };
        let end = end.max(start + 1).min(text.len());
        let tok = text.get(start..end).unwrap_or("");
        let tok = if kind == Kind::Comment {
            tok.trim_end()
        } else {
            tok
        };
        out.push(Token {
            text: tok,
            start,
            kind,
            newlines,
        });
        newlines = 0;
        i = end;
    }
    out
}

fn emit(text: &str, info: &Info) -> String {
    let tokens = tokenize(text, info);
    let mut out = String::new();
    let mut depth = 0usize; // block depth
    let mut brackets = 0usize; // `[`/`(` depth
    let mut at_line_start = true;
    let mut force_newline = false;
    let mut prev: Option<&Token> = None;
    let mut last_top_was_block = false;
    let mut seen_top = false;
    // The previous token was a comment on its own line (it belongs to what follows).
    let mut leading_comment = false;
    let newline = |out: &mut String, blank: bool, indent: usize| {
        while out.ends_with(' ') {
            out.pop();
        }
        if !out.is_empty() {
            out.push('\n');
            if blank && !out.ends_with("\n\n") {
                out.push('\n');
            }
        }
        for _ in 0..indent {
            out.push_str(INDENT);
        }
    };
    let mut idx = 0;
    while idx < tokens.len() {
        let t = &tokens[idx];
        idx += 1;
        let after_open = prev.is_some_and(|p| p.text == "{");
        match (t.kind, t.text) {
            (Kind::Punct, ";") => continue,
            (Kind::Comment, _) => {
                let own_line = prev.is_none() || t.newlines > 0;
                if own_line {
                    let blank = t.newlines >= 2 && !after_open && prev.is_some();
                    newline(&mut out, blank, depth + brackets.min(1));
                } else {
                    while out.ends_with(' ') {
                        out.pop();
                    }
                    out.push_str("  ");
                }
                out.push_str(t.text);
                at_line_start = false;
                force_newline = true;
                leading_comment = own_line;
                prev = Some(t);
                continue;
            }
            (Kind::Punct, "}") => {
                depth = depth.saturating_sub(1);
                if after_open {
                    out.push('}');
                } else {
                    newline(&mut out, false, depth);
                    out.push('}');
                }
                at_line_start = false;
                force_newline = true;
                leading_comment = false;
                prev = Some(t);
                continue;
            }
            _ => {}
        }
        let starts = info.starts.get(&t.start).copied();
        if let Some(d) = starts {
            let top = d == 0;
            let mut blank = t.newlines >= 2 && !after_open && prev.is_some();
            if top {
                let is_block = info.block_items.contains(&t.start);
                if seen_top && (is_block || last_top_was_block) && !leading_comment {
                    blank = true;
                }
                last_top_was_block = is_block;
                seen_top = true;
            }
            newline(&mut out, blank, depth);
        } else if force_newline && !at_line_start {
            newline(&mut out, false, depth + 1);
        } else if let Some(p) = prev {
            let glue_left = matches!(t.text, "]" | ")" | "," | ":")
                || matches!(p.text, "[" | "(")
                || (t.text == "%" && p.kind == Kind::Word)
                || (info.units.contains(&t.start) && t.text == "%");
            if t.text == "{"
                || (!glue_left && !out.ends_with(' ') && !out.ends_with('\n') && !out.is_empty())
            {
                out.push(' ');
            }
        }
        force_newline = false;
        leading_comment = false;
        out.push_str(t.text);
        at_line_start = false;
        match t.text {
            "{" if t.kind == Kind::Punct => {
                depth += 1;
            }
            "[" | "(" if t.kind == Kind::Punct => brackets += 1,
            "]" | ")" if t.kind == Kind::Punct => brackets = brackets.saturating_sub(1),
            _ => {}
        }
        prev = Some(t);
    }
    while out.ends_with(' ') || out.ends_with('\n') {
        out.pop();
    }
    if !out.is_empty() {
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmt(s: &str) -> String {
        format(s, FileId(0)).unwrap()
    }

    #[test]
    fn layout_and_idempotence() {
        let src = "zone a,b\nrobot r: puma560 { motors { resistance 0.35 ohm; gear [1,2,3,4,5,6] } home [0,0,0,0,0,0]   deg }\n";
        let out = fmt(src);
        assert_eq!(
            out,
            "zone a, b\n\nrobot r: puma560 {\n    motors {\n        resistance 0.35 ohm\n        gear [1, 2, 3, 4, 5, 6]\n    }\n    home [0, 0, 0, 0, 0, 0] deg\n}\n"
        );
        assert_eq!(fmt(&out), out);
    }

    #[test]
    fn comments_kept() {
        let src = "// library\nzone a // the press\n\n\n// robots\nrobot r: puma560 {\n  // home\n  home [0,0,0,0,0,0] deg\n}\n";
        let out = fmt(src);
        assert_eq!(
            out,
            "// library\nzone a  // the press\n\n// robots\nrobot r: puma560 {\n    // home\n    home [0, 0, 0, 0, 0, 0] deg\n}\n"
        );
        assert_eq!(fmt(&out), out);
    }

    #[test]
    fn units_and_percent() {
        let src = "cell \"x\" { cycle <= 110 % min\n pwl_tolerance 0.5 % }\n";
        let out = fmt(src);
        assert_eq!(
            out,
            "cell \"x\" {\n    cycle <= 110% min\n    pwl_tolerance 0.5%\n}\n"
        );
        assert_eq!(fmt(&out), out);
    }
}
