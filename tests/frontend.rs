//! Front-end tests: one snapshot per fixture in `tests/fixtures/{valid,invalid}` (the lowered
//! summary, or the source with its rendered diagnostics), the expectation written in each
//! fixture's first line, formatter idempotence on every example and fixture, lowering facts
//! checked against hand-computed SI values, and arbitrary input that must never panic.

use std::path::{Path, PathBuf};

use cellc::LowerError as Error;
use cellc::model::{
    CycleBound, EnergyFunction, Node, OperationKind, Path as MPath, PerJoint, PwlTolerance,
    RobotSource, Scaling,
};
use cellc::{Duplicated, NameKind};
use cellc::{load_file, load_str};

fn settings() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path("../snapshots/frontend");
    s.set_prepend_module_to_snapshot(false);
    s
}

/// The path relative to the crate root, as a user would type it (keeps snapshots portable).
fn relative(path: &Path) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    path.strip_prefix(root).unwrap_or(path).to_path_buf()
}

/// The expectation in a fixture's first line: `// expect: valid`, `// expect: error[KIND]` or
/// `// expect: warning[KIND]`, KIND the kind of the first error or warning
/// (`lower::Error::kind`).
fn expectation(path: &Path) -> Option<String> {
    let bytes = std::fs::read(path).ok()?;
    let text = String::from_utf8_lossy(&bytes);
    let first = text.lines().next()?;
    first.strip_prefix("// expect: ").map(|s| s.to_string())
}

/// Control characters escaped, so that snapshots of binary input stay text.
fn printable(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_control() && c != '\n' && c != '\t' {
                format!("\\u{{{:04X}}}", c as u32)
            } else {
                c.to_string()
            }
        })
        .collect()
}

#[test]
fn valid_fixtures() {
    settings().bind(|| {
        insta::glob!("fixtures/valid/*.cell", |path| {
            let rel = relative(path);
            assert_eq!(
                expectation(path).as_deref(),
                Some("valid"),
                "{}",
                rel.display()
            );
            match load_file(&rel) {
                Ok((cell, warnings)) => {
                    assert!(
                        warnings.is_empty(),
                        "{}: unexpected warnings",
                        rel.display()
                    );
                    insta::assert_snapshot!(cellc::report::summary::cell_summary(&cell));
                }
                Err(f) => panic!("{} should be valid:\n{}", rel.display(), f.render()),
            }
        });
    });
}

#[test]
fn invalid_fixtures() {
    settings().bind(|| {
        insta::glob!("fixtures/invalid/*.cell", |path| {
            let rel = relative(path);
            let expect = expectation(path).unwrap_or_default();
            let wanted = kind_of(&expect, "error")
                .unwrap_or_else(|| panic!("{}: no `// expect: error[KIND]` header", rel.display()));
            let f = match load_file(&rel) {
                Ok(_) => panic!("{} should be invalid", rel.display()),
                Err(e) => e,
            };
            let first = f.errors.first().expect("an error");
            assert_eq!(
                first.kind(),
                wanted,
                "{}: first error is `{first}`",
                rel.display()
            );
            let diags = f.diagnostics();
            for d in &diags {
                if let Some((span, _)) = &d.primary {
                    assert!(
                        f.sources.get(span.file).is_some(),
                        "span into an unknown file"
                    );
                }
            }
            let source =
                String::from_utf8_lossy(&std::fs::read(path).unwrap_or_default()).into_owned();
            let rendered = cellc::render_diagnostics(&f.sources, &diags);
            insta::assert_snapshot!(printable(&format!(
                "----- SOURCE\n{source}\n----- ERROR\n{rendered}"
            )));
        });
    });
}

#[test]
fn warning_fixtures() {
    settings().bind(|| {
        insta::glob!("fixtures/warning/*.cell", |path| {
            let rel = relative(path);
            let expect = expectation(path).unwrap_or_default();
            let wanted = kind_of(&expect, "warning").expect("a `// expect: warning[KIND]` header");
            let (cell, warnings) = match load_file(&rel) {
                Ok(x) => x,
                Err(f) => panic!("{} should be valid:\n{}", rel.display(), f.render()),
            };
            assert!(!warnings.is_empty());
            assert_eq!(
                warnings[0].kind(),
                wanted,
                "{}: {}",
                rel.display(),
                warnings[0]
            );
            let source = std::fs::read_to_string(path).unwrap_or_default();
            let diags: Vec<_> = warnings.iter().map(|w| w.to_diagnostic()).collect();
            let rendered = cellc::render_diagnostics(&cell.sources, &diags);
            insta::assert_snapshot!(format!(
                "----- SOURCE\n{source}\n----- WARNING\n{rendered}\n----- SUMMARY\n{}",
                cellc::report::summary::cell_summary(&cell)
            ));
        });
    });
}

/// `KIND` of `error[KIND]` (or `warning[KIND]`).
fn kind_of<'a>(expect: &'a str, severity: &str) -> Option<&'a str> {
    expect
        .strip_prefix(severity)?
        .strip_prefix('[')?
        .strip_suffix(']')
}

#[test]
fn several_independent_errors_in_one_run() {
    let f = load_file(Path::new("tests/fixtures/invalid/several-errors.cell")).unwrap_err();
    let kinds: Vec<&str> = f.errors.iter().map(Error::kind).collect();
    // In source order: wrong unit, unknown zone, wrong waypoint length, missing unit, unknown
    // robot `b`.
    assert_eq!(
        kinds,
        [
            "wrong-unit",
            "unknown-name",
            "count-mismatch",
            "missing-unit",
            "unknown-name"
        ],
        "{:#?}",
        f.errors
    );
    assert!(f.errors.iter().any(|e| matches!(e,
        Error::UnknownName { kind: NameKind::Robot, name, .. } if name == "b")));
}

#[test]
fn formatting_is_idempotent_on_examples_and_fixtures() {
    let mut files: Vec<PathBuf> = Vec::new();
    for dir in [
        "examples",
        "examples/lib",
        "tests/fixtures/valid",
        "tests/fixtures/invalid",
        "tests/fixtures/lib",
    ] {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "cell") {
                files.push(p);
            }
        }
    }
    files.sort();
    let mut formatted = 0;
    for p in &files {
        let bytes = std::fs::read(p).unwrap();
        let Ok(text) = String::from_utf8(bytes) else {
            continue;
        };
        let Ok(once) = cellc::format_cell(&text, Default::default()) else {
            continue;
        };
        let twice = cellc::format_cell(&once, Default::default()).unwrap_or_else(|d| {
            panic!(
                "{}: formatted text does not parse: {}",
                p.display(),
                d.message
            )
        });
        assert_eq!(once, twice, "{}: fmt is not idempotent", p.display());
        // Formatting keeps every comment.
        let comments = |s: &str| {
            s.lines()
                .filter_map(|l| l.find("//").map(|i| l[i..].trim_end().to_string()))
                .collect::<Vec<_>>()
        };
        assert_eq!(
            comments(&text),
            comments(&once),
            "{}: comments changed",
            p.display()
        );
        // And the meaning: the same lowered summary (when the file lowers on its own).
        if let (Ok((a, _)), Ok((b, _))) = (
            load_str(&p.to_string_lossy(), &text),
            load_str(&p.to_string_lossy(), &once),
        ) {
            assert_eq!(
                cellc::report::summary::cell_summary(&a),
                cellc::report::summary::cell_summary(&b)
            );
        }
        formatted += 1;
    }
    assert!(formatted >= 50, "only {formatted} files formatted");
    for p in files.iter().filter(|p| p.starts_with("examples")) {
        let text = std::fs::read_to_string(p).unwrap();
        assert_eq!(
            cellc::format_cell(&text, Default::default()).unwrap(),
            text,
            "{} is not in canonical layout",
            p.display()
        );
    }
}

#[test]
fn examples_are_valid_and_sized_as_documented() {
    let (one, _) = load_file(Path::new("examples/one-robot.cell")).unwrap();
    assert_eq!(one.robots.len(), 1);
    let (two, _) = load_file(Path::new("examples/two-robots.cell")).unwrap();
    assert_eq!((two.robots.len(), two.zones.len()), (2, 1));
    let (four, _) = load_file(Path::new("examples/pumas-with-process-steps.cell")).unwrap();
    assert_eq!(
        (four.robots.len(), four.zones.len(), four.operations.len()),
        (4, 3, 40)
    );
    for r in 0..4 {
        let tasks: Vec<_> = four.tasks.iter().filter(|t| t.robot.0 == r).collect();
        assert_eq!(tasks.len(), 3);
        assert!(tasks.iter().all(|t| (1..=5).contains(&t.ops.len())));
    }
    let in_zones = four
        .operations
        .iter()
        .filter(|o| !o.zones.is_empty())
        .count();
    assert!(
        in_zones * 2 > four.operations.len(),
        "most operations are in shared zones"
    );
}

fn lower(text: &str) -> cellc::model::Cell {
    match load_str("test.cell", text) {
        Ok((c, _)) => c,
        Err(f) => panic!("{}", f.render()),
    }
}

fn errors(text: &str) -> Vec<Error> {
    match load_str("test.cell", text) {
        Ok(_) => panic!("expected errors"),
        Err(f) => f.errors,
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

#[test]
fn literals_are_converted_to_si() {
    let c = lower(
        "cell { cycle <= 1.5 min; pwl_tolerance 0.5%; controller_period 2 ms }
         robot a: puma560 {
             motors { rotor_inertia 200 g*cm^2; back_emf 0.1 V*s/rad }
             limits { velocity 180 deg/s; acceleration [1, 2, 3, 4, 5, 6] rev/s^2 }
             payload 500 g at [0, 0, 50] mm
             standstill { brakes after 1 min at 0.02 kW }
             home [0, 90, -180, 0, 0, 0] deg
         }
         task a.t {
             move m through [home, [0, 0, 0, 0, 0, 0]] deg duration <= 1500 ms
             hold h 250 ms at 1.5 kW
         }",
    );
    assert!(
        matches!(c.settings.cycle, Some(CycleBound::Absolute { seconds, .. }) if close(seconds, 90.0))
    );
    assert_eq!(c.settings.pwl_tolerance, PwlTolerance::Relative(0.005));
    assert!(close(c.settings.controller_period, 0.002));
    let r = &c.robots[0];
    // 200 g cm^2 = 0.2 kg * 1e-4 m^2 = 2e-5 kg m^2.
    assert!(matches!(r.drives.rotor_inertia, Some(PerJoint::All(x)) if close(x, 2e-5)));
    assert!(matches!(r.limits.velocity, Some(PerJoint::All(x)) if close(x, std::f64::consts::PI)));
    match &r.limits.acceleration {
        Some(PerJoint::Each(v)) => assert!(close(v[2], 3.0 * 2.0 * std::f64::consts::PI)),
        other => panic!("{other:?}"),
    }
    let p = r.payload.as_ref().unwrap();
    assert!(close(p.mass, 0.5) && close(p.com[2], 0.05));
    assert!(close(r.modes[0].min_idle, 60.0) && close(r.modes[0].power, 20.0));
    let home = r.home.as_ref().unwrap();
    assert!(close(home[1], std::f64::consts::FRAC_PI_2) && close(home[2], -std::f64::consts::PI));
    match &c.operations[0].kind {
        OperationKind::Move(MPath::Waypoints { points, spans }) => {
            assert_eq!(points[0], *home, "`home` is substituted");
            assert_eq!(spans.len(), 2);
        }
        other => panic!("{other:?}"),
    }
    assert!(close(c.operations[0].duration.max.unwrap(), 1.5));
    assert_eq!(
        c.operations[1].kind,
        OperationKind::Hold {
            duration: 0.25,
            longest: 0.25,
            power: 1500.0
        }
    );
}

#[test]
fn polynomial_coefficients_are_in_j_per_s_to_the_k() {
    let c = lower(
        "robot a: puma560
         task a.t { op e energy 1 kJ - 30 J/s * d + 2 J*s * d^-1 + 6 J/min^2 * d^2 for 1 s .. 2 s }",
    );
    let OperationKind::Given(f) = &c.operations[0].kind else {
        panic!("{:?}", c.operations[0].kind)
    };
    let EnergyFunction::Polynomial { terms, min, max } = f else {
        panic!("{f:?}")
    };
    assert_eq!((*min, *max), (1.0, 2.0));
    let want = [(-1, 2.0), (0, 1000.0), (1, -30.0), (2, 6.0 / 3600.0)];
    assert_eq!(terms.len(), want.len());
    for ((k, c), (wk, wc)) in terms.iter().zip(want) {
        assert_eq!(*k, wk);
        assert!(close(*c, wc), "d^{k}: {c} vs {wc}");
    }
    // E(1.5 s) = 2/1.5 + 1000 - 45 + 6/3600 * 2.25.
    assert!(close(
        f.eval(1.5),
        2.0 / 1.5 + 1000.0 - 45.0 + 6.0 / 3600.0 * 2.25
    ));
    let e =
        errors("robot a: puma560\ntask a.t { op e energy 1 J/s * d + 2 J/s * d^1 for 1 s .. 2 s }");
    assert!(
        matches!(
            &e[0],
            Error::Duplicate {
                what: Duplicated::PolyTerm(1),
                ..
            }
        ),
        "{e:?}"
    );
    let e = errors("robot a: puma560\ntask a.t { op e energy 1 J * d for 1 s .. 2 s }");
    assert!(
        matches!(&e[0], Error::WrongCoefficientUnit { k: 1, unit, .. } if unit == "J"),
        "{e:?}"
    );
    assert!(e[0].to_string().contains("must be in J/s"), "{}", e[0]);
}

#[test]
fn relative_cycle_bound_and_minutes_are_distinct() {
    let rel = lower("cell { cycle <= 110% min }");
    assert!(
        matches!(rel.settings.cycle, Some(CycleBound::RelativeToMinimum { ratio, .. }) if close(ratio, 1.1))
    );
    let abs = lower("cell { cycle <= 110 min }");
    assert!(
        matches!(abs.settings.cycle, Some(CycleBound::Absolute { seconds, .. }) if close(seconds, 6600.0))
    );
    let of = lower("cell { cycle <= 100% of minimum; scaling none }");
    assert!(
        matches!(of.settings.cycle, Some(CycleBound::RelativeToMinimum { ratio, .. }) if close(ratio, 1.0))
    );
    assert_eq!(of.settings.scaling, Scaling::None);
    let e = errors("cell { cycle <= 110% }");
    assert!(
        matches!(&e[0], Error::WrongUnit { expected: cellc::Quantity::Time, unit, .. } if unit == "%"),
        "{e:?}"
    );
}

#[test]
fn precedences_resolve_operations_and_tasks() {
    let c = lower(
        "robot a: puma560
         robot b: puma560
         task a.t { hold x 1 s at 1 W; hold y 1 s at 1 W }
         task b.u after a.t + 0.5 s { hold p 1 s at 1 W }
         precedence b.p after a.x",
    );
    assert_eq!(c.precedences.len(), 2);
    assert_eq!(c.precedences[0].before, Node::Task(cellc::model::TaskId(0)));
    assert_eq!(c.precedences[0].after, Node::Task(cellc::model::TaskId(1)));
    assert!(close(c.precedences[0].lag, 0.5));
    assert_eq!(c.precedences[1].before, Node::Op(c.find_op("a.x").unwrap()));
    assert_eq!(c.precedences[1].after, Node::Op(c.find_op("b.p").unwrap()));
    assert_eq!(
        c.tasks[0].ops,
        vec![c.find_op("a.x").unwrap(), c.find_op("a.y").unwrap()]
    );
    assert_eq!(c.operations[2].task, cellc::model::TaskId(1));
}

#[test]
fn a_cycle_names_every_member_in_order() {
    let e = errors(
        "robot a: puma560
         robot b: puma560
         robot c: puma560
         task a.t { hold x 1 s at 1 W }
         task b.t { hold y 1 s at 1 W }
         task c.t { hold z 1 s at 1 W }
         precedence b.y after a.x
         precedence c.z after b.y
         precedence a.x after c.z",
    );
    assert_eq!(e.len(), 1, "{e:?}");
    match &e[0] {
        Error::PrecedenceCycle { ops, others, .. } => {
            assert_eq!(ops, &["a.x", "b.y", "c.z", "a.x"]);
            assert_eq!(others.len(), 2, "the other two precedences of the cycle");
        }
        e => panic!("{e:?}"),
    }
}

#[test]
fn sources_are_recorded_with_includes_first_loaded_order() {
    let (c, _) = load_file(Path::new("tests/fixtures/valid/include.cell")).unwrap();
    let names: Vec<&str> = c.sources.files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "tests/fixtures/valid/include.cell",
            "../lib/robots.cell",
            "../lib/twice.cell"
        ]
    );
    assert_eq!(c.robots.len(), 2, "a library included twice is read once");
    match &c.robots[0].source {
        RobotSource::Builtin { name } => assert_eq!(name, "puma560"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn file_not_found_gives_path_as_written_and_resolved() {
    let f = load_file(Path::new("tests/fixtures/invalid/include-missing.cell")).unwrap_err();
    match &f.errors[0] {
        Error::CannotRead {
            file,
            resolved,
            included_at,
            ..
        } => {
            assert_eq!(file, "nowhere/robots.cell");
            assert!(
                resolved.ends_with("tests/fixtures/invalid/nowhere/robots.cell"),
                "{}",
                resolved.display()
            );
            assert!(included_at.is_some());
        }
        e => panic!("{e:?}"),
    }
    let f = load_file(Path::new("no/such/file.cell")).unwrap_err();
    assert!(
        matches!(&f.errors[0], Error::CannotRead { file, included_at: None, .. } if file == "no/such/file.cell"),
        "{:?}",
        f.errors
    );
    assert!(f.diagnostics()[0].primary.is_none());
}

mod never_panics {
    use super::*;
    use proptest::prelude::*;

    const PIECES: &[&str] = &[
        "robot",
        "a",
        ":",
        "puma560",
        "{",
        "}",
        "[",
        "]",
        ",",
        "home",
        "deg",
        "task",
        "a.t",
        "move",
        "through",
        "hold",
        "1",
        "-2.5",
        "s",
        "at",
        "W",
        "in",
        "zone",
        "z",
        "precedence",
        "after",
        "+",
        "cell",
        "cycle",
        "<=",
        "110%",
        "min",
        "op",
        "energy",
        "table",
        ":",
        "d",
        "^",
        "*",
        "for",
        "..",
        "\"x\"",
        "//c\n",
        "\n",
        ";",
        "urdf",
        "dh",
        "link",
        "mass",
        "kg",
        "N*m/A",
        "payload",
        "standstill",
        "motors",
        "limits",
        "position",
        "include",
        "duration",
        ">=",
    ];

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, .. ProptestConfig::default() })]

        #[test]
        fn arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
            let (text, _) = cellc::decode(&bytes);
            let _ = load_str("fuzz.cell", &text);
            let _ = cellc::format_cell(&text, Default::default());
        }

        #[test]
        fn token_soup(idx in proptest::collection::vec(0..PIECES.len(), 0..80)) {
            let text: String = idx.iter().map(|&i| PIECES[i]).collect::<Vec<_>>().join(" ");
            let _ = load_str("fuzz.cell", &text);
            if let Ok(once) = cellc::format_cell(&text, Default::default()) {
                let twice = cellc::format_cell(&once, Default::default());
                prop_assert_eq!(Some(&once), twice.as_ref().ok());
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, .. ProptestConfig::default() })]

        /// Any number in any numeric slot of a well-formed cell gives a cell or diagnostics.
        #[test]
        fn extreme_numbers(xs in proptest::collection::vec(prop_oneof![
            any::<f64>().prop_map(|x| format!("{x:e}")),
            Just("0".to_string()),
            Just("-0".to_string()),
            Just("1e999".to_string()),
            Just("-1e-320".to_string()),
            (-400i32..400).prop_map(|x| x.to_string()),
        ], 12)) {
            let text = format!(
                "cell {{ cycle <= {}% min; dp {{ stretch {} }} }}
                 robot a: puma560 {{
                     payload {} kg at [0, 0, {}] m
                     motors {{ gear {}; resistance {} ohm }}
                     limits {{ position [{}, 170] deg }}
                     home [0, {}, -90, 0, 0, 0] deg
                 }}
                 task a.t {{
                     move m through [home, [{}, 90, -90, 0, 0, 0]] deg duration <= {} s
                     op e energy {} J + 1 J/s * d for 1 s .. {} s
                 }}",
                xs[0], xs[1], xs[2], xs[3], xs[4], xs[5], xs[6], xs[7], xs[8], xs[9], xs[10], xs[11]
            );
            let _ = load_str("numbers.cell", &text);
        }
    }

    #[test]
    fn deep_and_large_inputs() {
        for n in [33usize, 1000, 100_000] {
            let text = format!(
                "robot a: puma560 {{ home {}0{} deg }}",
                "[".repeat(n),
                "]".repeat(n)
            );
            assert!(load_str("deep.cell", &text).is_err());
            assert!(cellc::format_cell(&text, Default::default()).is_err());
            let braces = "{".repeat(n);
            assert!(load_str("deep.cell", &braces).is_err());
        }
        // A large valid file: 2000 zones and 2000 operations.
        let mut text = String::from("robot a: puma560\n");
        for i in 0..2000 {
            text.push_str(&format!("zone z{i}\n"));
        }
        text.push_str("\ntask a.t {\n");
        for i in 0..2000 {
            text.push_str(&format!("    hold h{i} 1 s at 1 W in z{i}\n"));
        }
        text.push_str("}\n");
        let (c, _) = load_str("big.cell", &text).unwrap();
        assert_eq!(c.operations.len(), 2000);
        assert_eq!(cellc::format_cell(&text, Default::default()).unwrap(), text);
        // A long precedence chain is checked for cycles without recursion.
        let mut chain = String::from("robot a: puma560\n");
        for i in 0..5000 {
            chain.push_str(&format!("task a.t{i} {{ hold h{i} 1 s at 1 W }}\n"));
        }
        for i in 1..5000 {
            chain.push_str(&format!("precedence a.t{i} after a.t{}\n", i - 1));
        }
        chain.push_str("precedence a.t0 after a.t4999\n");
        let e = load_str("chain.cell", &chain).unwrap_err().errors;
        assert_eq!(e.len(), 1);
        assert!(matches!(&e[0], Error::PrecedenceCycle { ops, .. } if ops.len() == 5001));
    }
}

#[test]
fn language_reference_examples_parse_and_lower() {
    let doc = std::fs::read_to_string("docs/language.md").unwrap();
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in doc.lines() {
        match (&mut current, line.trim_end()) {
            (None, "```cell") => current = Some(String::new()),
            // Operation lines: parsed inside a task.
            (None, "```ops") => current = Some(String::from("task a.t {\n")),
            (Some(b), "```") => {
                if b.starts_with("task a.t {") {
                    b.push_str("}\n");
                }
                blocks.push(std::mem::take(b));
                current = None;
            }
            (Some(b), l) => {
                b.push_str(l);
                b.push('\n');
            }
            _ => {}
        }
    }
    assert!(blocks.len() >= 11, "only {} cell blocks", blocks.len());
    for (i, b) in blocks.iter().enumerate() {
        let name = format!("docs/example-{i}.cell");
        if let Err(d) = cellc::parse_syntax(b, Default::default()) {
            panic!("docs block {i} does not parse: {}\n{b}", d.message);
        }
        if !b.contains("include")
            && !b.starts_with("task a.t {")
            && let Err(f) = load_str(&name, b)
        {
            panic!("docs block {i} does not lower:\n{}", f.render());
        }
    }
}

#[test]
fn every_invalid_fixture_is_listed_in_the_language_reference() {
    let doc = std::fs::read_to_string("docs/language.md").unwrap();
    for e in std::fs::read_dir("tests/fixtures/invalid").unwrap() {
        let p = e.unwrap().path();
        let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
        let prefix = stem.split('-').next().unwrap_or("");
        assert!(
            doc.contains(&format!("`{stem}`")) || doc.contains(&format!("`{prefix}-*`")),
            "docs/language.md does not list the error kind of `{stem}`"
        );
    }
}
