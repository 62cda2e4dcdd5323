//! Parsing: `.cell` text to the syntax tree.
//!
//! In: the bytes of one file. Out: an [`ast::File`] whose nodes carry byte [`Span`]s, or a
//! [`Diagnostic`] for the first syntax error. Before pest runs, a linear scan rejects text that
//! is not UTF-8 and brackets nested deeper than [`MAX_NESTING`], so that no input can exhaust the
//! stack.

pub mod ast;
pub(crate) mod parse;

use crate::diagnostic::Diagnostic;
use crate::span::{FileId, Span};

/// Deepest allowed nesting of `[`/`{` (real cells need at most 4).
pub const MAX_NESTING: usize = 32;

/// Decodes file bytes: the text (lossily decoded) and, if it was not UTF-8, the byte offset of
/// the first invalid sequence.
pub fn decode(bytes: &[u8]) -> (String, Option<usize>) {
    match std::str::from_utf8(bytes) {
        Ok(s) => (s.to_string(), None),
        Err(e) => {
            let valid = e.valid_up_to();
            (String::from_utf8_lossy(bytes).into_owned(), Some(valid))
        }
    }
}

/// The diagnostic for a file that is not UTF-8; `offset` is in the *decoded* text, which equals
/// the byte offset for everything before the first invalid sequence.
pub fn not_utf8(file: FileId, offset: usize) -> Diagnostic {
    Diagnostic::error(
        "this file is not valid UTF-8 text",
        Span::new(file, offset, offset + '\u{FFFD}'.len_utf8()),
    )
    .with_label("invalid byte sequence")
    .with_hint("save the file as UTF-8; .cell files are plain text")
}

/// The text with ASCII control characters other than tab, line feed and carriage return
/// replaced by `?`: the same byte offsets, but safe to show on a terminal (no escape
/// sequences from a binary file). Diagnostics render this copy; the parser reads the original.
pub fn printable(text: &str) -> String {
    text.chars()
        .map(|c| {
            if (c.is_ascii_control() && !matches!(c, '\t' | '\n' | '\r')) || c == '\u{7f}' {
                '?'
            } else {
                c
            }
        })
        .collect()
}

/// Checks bracket nesting depth (outside strings and comments).
pub fn check_nesting(text: &str, file: FileId) -> Result<(), Box<Diagnostic>> {
    let mut depth = 0usize;
    let mut in_string = false;
    let mut in_comment = false;
    let mut escape = false;
    let mut prev = '\0';
    for (i, c) in text.char_indices() {
        if in_comment {
            if c == '\n' {
                in_comment = false;
            }
        } else if in_string {
            if escape {
                escape = false;
            } else if c == '\\' {
                escape = true;
            } else if c == '"' || c == '\n' {
                in_string = false;
            }
        } else {
            match c {
                '"' => in_string = true,
                '/' if prev == '/' => in_comment = true,
                '[' | '{' | '(' => {
                    depth += 1;
                    if depth > MAX_NESTING {
                        return Err(Box::new(
                            Diagnostic::error(
                                format!("brackets nested more than {MAX_NESTING} deep"),
                                Span::new(file, i, i + 1),
                            )
                            .with_label("too deep")
                            .with_hint("a cell needs at most a few levels of `[`/`{`"),
                        ));
                    }
                }
                ']' | '}' | ')' => depth = depth.saturating_sub(1),
                _ => {}
            }
        }
        prev = if in_comment { '\0' } else { c };
    }
    Ok(())
}

/// Parses the text of one file (after [`decode`]).
pub fn parse(text: &str, file: FileId) -> Result<ast::File, Box<Diagnostic>> {
    check_nesting(text, file)?;
    parse::parse_file(text, file)
}

#[cfg(test)]
mod tests {
    use super::ast::*;
    use super::*;

    fn parse_ok(text: &str) -> File {
        match parse(text, FileId(0)) {
            Ok(f) => f,
            Err(d) => panic!("{}: {}", d.message, text),
        }
    }

    fn slice(text: &str, s: Span) -> &str {
        &text[s.range()]
    }

    fn ops(f: &File) -> &[Operation] {
        match f.items.first() {
            Some(Item::Task(t)) => &t.ops,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn operation_spans_stop_at_their_last_token() {
        let text = "task a.t {\n    hold h 1 s at 80 W in z1, z2  // why\n    move m through [home, [1, 2] deg] // c\n}\n";
        let f = parse_ok(text);
        let o = ops(&f);
        assert_eq!(slice(text, o[0].span), "hold h 1 s at 80 W in z1, z2");
        assert_eq!(slice(text, o[1].span), "move m through [home, [1, 2] deg]");
        assert_eq!(
            o[0].zones
                .iter()
                .map(|z| z.name.as_str())
                .collect::<Vec<_>>(),
            ["z1", "z2"]
        );
        let OpKind::Hold {
            duration, power, ..
        } = &o[0].kind
        else {
            panic!()
        };
        assert_eq!(
            (
                duration.number.as_str(),
                duration.unit.as_ref().map(|u| u.text.as_str())
            ),
            ("1", Some("s"))
        );
        assert_eq!(slice(text, power.span), "80 W");
    }

    #[test]
    fn vectors_carry_one_trailing_unit_and_nest() {
        let text = "robot r: puma560 { home [0, -90.5, 1e-3] deg; limits { position [[-1, 1], [-2, 2]] rad } }";
        let f = parse_ok(text);
        let Some(Item::Robot(r)) = f.items.first() else {
            panic!()
        };
        let RobotItem::Property(home) = &r.items[0] else {
            panic!()
        };
        let PropValue::Value(Value::Vector(v)) = &home.value else {
            panic!()
        };
        assert_eq!(v.unit.as_ref().map(|u| u.text.as_str()), Some("deg"));
        assert_eq!(v.items.len(), 3);
        assert_eq!(slice(text, v.span), "[0, -90.5, 1e-3] deg");
        let RobotItem::Property(limits) = &r.items[1] else {
            panic!()
        };
        let PropValue::Block(b) = &limits.value else {
            panic!()
        };
        let PropValue::Value(Value::Vector(pos)) = &b[0].value else {
            panic!()
        };
        assert!(
            matches!(&pos.items[1], Value::Vector(inner) if inner.unit.is_none() && inner.items.len() == 2)
        );
    }

    #[test]
    fn minutes_and_percent_of_minimum_are_different_syntax() {
        let f = parse_ok("cell { cycle <= 110% min; controller_period 2 min }");
        let Some(Item::Cell(c)) = f.items.first() else {
            panic!()
        };
        assert!(
            matches!(&c.settings[0], Setting::Cycle(CycleExpr::Relative { percent, .. }, _) if percent == "110")
        );
        let f = parse_ok("cell { cycle <= 2 min }");
        let Some(Item::Cell(c)) = f.items.first() else {
            panic!()
        };
        assert!(
            matches!(&c.settings[0], Setting::Cycle(CycleExpr::Absolute(q), _) if q.unit.as_ref().is_some_and(|u| u.text == "min"))
        );
        let f = parse_ok("cell { cycle <= 105 % of minimum }");
        let Some(Item::Cell(c)) = f.items.first() else {
            panic!()
        };
        assert!(matches!(
            &c.settings[0],
            Setting::Cycle(CycleExpr::Relative { .. }, _)
        ));
    }

    #[test]
    fn keywords_after_a_bare_number_are_not_units() {
        let f = parse_ok(
            "task a.t { hold h 2 at 3 W; op e energy 4 J for 1 s .. 2 s duration <= 2 s }",
        );
        let o = ops(&f);
        let OpKind::Hold { duration, .. } = &o[0].kind else {
            panic!()
        };
        assert!(duration.unit.is_none());
        assert_eq!(o[1].durations.len(), 1);
    }

    #[test]
    fn polynomial_terms_keep_sign_and_power() {
        let f = parse_ok(
            "task a.t { op e energy -1 J + 2 J/s * d - 3 J*s * d^-1 + 4 J/s^2 * d^2 for 1 s .. 2 s }",
        );
        let OpKind::Given(EnergySpec::Poly {
            terms, min, max, ..
        }) = &ops(&f)[0].kind
        else {
            panic!()
        };
        let got: Vec<(bool, &str, Option<&str>)> = terms
            .iter()
            .map(|t| {
                (
                    t.negative,
                    t.coeff.number.as_str(),
                    t.power.as_ref().map(|p| p.0.as_str()),
                )
            })
            .collect();
        assert_eq!(
            got,
            [
                (false, "-1", None),
                (false, "2", Some("")),
                (true, "3", Some("-1")),
                (false, "4", Some("2"))
            ]
        );
        assert_eq!((min.number.as_str(), max.number.as_str()), ("1", "2"));
    }

    #[test]
    fn precedences_and_task_headers() {
        let f = parse_ok(
            "task b.u after a.t + 0.5 s, a.x { hold y 1 s at 1 W }\nprecedence b.y after a.x",
        );
        let Some(Item::Task(t)) = f.items.first() else {
            panic!()
        };
        assert_eq!(t.name.qualified(), "b.u");
        assert_eq!(t.after.len(), 2);
        assert!(t.after[0].lag.is_some() && t.after[1].lag.is_none());
        let Some(Item::Precedence(p)) = f.items.get(1) else {
            panic!()
        };
        assert_eq!(
            (p.after.qualified(), p.deps[0].node.qualified()),
            ("b.y".to_string(), "a.x".to_string())
        );
    }

    #[test]
    fn strings_unescape_and_sources_parse() {
        let f = parse_ok(
            "include \"a \\\"b\\\".cell\"\nrobot w: urdf \"r.urdf\" from \"base\" to \"tip\"\nrobot d: dh modified { link prismatic { mass 1 kg } }",
        );
        let Some(Item::Include(i)) = f.items.first() else {
            panic!()
        };
        assert_eq!(i.path.value, "a \"b\".cell");
        assert!(
            matches!(&f.items[1], Item::Robot(Robot { source: RobotSource::Urdf { tip, .. }, .. }) if tip.value == "tip")
        );
        assert!(
            matches!(&f.items[2], Item::Robot(Robot { items, .. }) if matches!(&items[0], RobotItem::Link(l) if l.kind.as_ref().is_some_and(|k| k.name == "prismatic")))
        );
    }

    #[test]
    fn syntax_errors_point_at_the_offending_token() {
        let text = "robot a: puma560\ntask a.t {\n    hold h 1 s at 1 W\n    mvoe m through [home, [0]] deg\n}\n";
        let d = parse(text, FileId(0)).unwrap_err();
        let (span, _) = d.primary.clone().unwrap();
        assert_eq!(slice(text, span), "mvoe");
        assert_eq!(d.hint.as_deref(), Some("did you mean `move`?"));
        let d = parse("zone z\n\u{0}", FileId(0)).unwrap_err();
        assert!(d.message.contains("U+0000"), "{}", d.message);
    }

    #[test]
    fn nesting_guard_and_utf8() {
        let deep = format!("zone z {}", "[".repeat(MAX_NESTING + 1));
        let d = check_nesting(&deep, FileId(0)).unwrap_err();
        assert!(d.message.contains("nested more than"));
        // Brackets inside strings and comments do not count.
        let ok = format!("// {}\ninclude \"{}\"", "[".repeat(100), "{".repeat(100));
        assert!(check_nesting(&ok, FileId(0)).is_ok());
        let (text, bad) = decode(b"zone a\n\xff");
        assert_eq!(bad, Some(7));
        assert!(text.ends_with('\u{FFFD}'));
    }
}
