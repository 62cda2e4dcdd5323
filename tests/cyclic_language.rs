//! Cyclic cells in the `.cell` language, and `cellc import`.
//!
//! The MILP and checker of cyclic cells are tested in `tests/benchmark.rs` (a brute force per
//! construct on the XML fixtures). What is new here is the language, so the facts asserted are
//! that it lowers to the same model:
//!
//! - every XML fixture, written as `.cell` by the importer, lowers to the model the XML import
//!   gives, field by field (compared through `Debug` with spans cleared, not with the
//!   importer's own comparison), and solves to the same optimum;
//! - a hand-written `.cell` of the collision fixture (its own names, every construct written
//!   by hand: modes, alternative locations with their powers, alternative movements, lags with
//!   negative lengths, a collision) lowers to the XML's model but for its names;
//! - the Škoda instances (`../shared/datasets`, skipped with a note when absent) through the
//!   command line: `cellc import`, then `cellc solve` on the file gives the XML's optimum to
//!   1e-6 relative;
//! - bad input: a positioned diagnostic per kind of error, exit 1;
//! - `cellc fmt` round-trips the files, and the docs' examples lower.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use cellc::Span;
use cellc::model::cyclic::CyclicCell;
use cellc::{AnyCell, load_any, load_any_str};
use cellc::{CyclicOptions, parse_dataset};
use cellc::{Origin, to_cell};

mod common {
    pub mod replay;
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn xml(name: &str) -> Vec<CyclicCell> {
    let p = root().join("tests/fixtures/datasets").join(name);
    let text = std::fs::read_to_string(&p).unwrap();
    match parse_dataset(name, text) {
        Ok(d) => d.instances,
        Err(e) => panic!("{name}: {:?}", e.diagnostics),
    }
}

fn fixtures() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root().join("tests/fixtures/datasets"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".xml"))
        .collect();
    names.sort();
    assert!(names.len() >= 3, "{names:?}");
    names
}

fn cyclic_of(name: &str, text: &str) -> CyclicCell {
    match load_any_str(name, text) {
        Ok(AnyCell::Cyclic(c, _)) => c,
        Ok(AnyCell::Ordinary(..)) => panic!("{name}: not cyclic"),
        Err(f) => panic!("{name}:\n{}\n{text}", f.render()),
    }
}

/// `c` with every span cleared, as text: two cells are equal field by field when these are.
fn fields(c: &CyclicCell) -> String {
    let mut c = c.clone();
    c.span = Span::default();
    for l in &mut c.lags {
        l.span = Span::default();
    }
    for k in &mut c.collisions {
        k.span = Span::default();
    }
    for r in &mut c.robots {
        r.span = Span::default();
        for m in &mut r.modes {
            m.span = Span::default();
        }
        for s in &mut r.statics {
            s.span = Span::default();
            for l in &mut s.locations {
                l.span = Span::default();
            }
        }
        for d in &mut r.dynamics {
            d.span = Span::default();
            for m in &mut d.movements {
                m.span = Span::default();
            }
        }
    }
    format!("{c:#?}")
}

/// `c` with the names and descriptions a `.cell` file writes its own way replaced by
/// placeholders (robots `robot0`, modes `mode0`, activities `a<aid>`), descriptions removed.
fn unnamed(c: &CyclicCell) -> CyclicCell {
    let mut c = c.clone();
    c.desc = None;
    for (i, r) in c.robots.iter_mut().enumerate() {
        r.name = format!("robot{i}");
        r.desc = None;
        for (k, m) in r.modes.iter_mut().enumerate() {
            m.name = format!("mode{k}");
        }
        for s in &mut r.statics {
            s.name = Some(format!("a{}", s.id));
            s.desc = None;
        }
        for d in &mut r.dynamics {
            d.name = Some(format!("a{}", d.id));
            d.desc = None;
        }
    }
    c
}

#[test]
fn every_fixture_lowers_back_to_its_model_and_optimum() {
    let opts = CyclicOptions::default();
    for name in fixtures() {
        for (k, cell) in xml(&name).iter().enumerate() {
            let origin = Origin {
                file: name.clone(),
                index: k,
                dataset: Vec::new(),
                operations: Vec::new(),
            };
            let text = to_cell(cell, &origin).unwrap();
            let back = cyclic_of(&format!("{name}.cell"), &text);
            // The importer keeps ids, numbers, order and the points of these fixtures; only
            // names and descriptions are its own.
            assert_eq!(
                fields(&unnamed(cell)),
                fields(&unnamed(&back)),
                "{name} #{k}:\n{text}"
            );
            assert_eq!(back.name, cell.name);
            for (a, b) in cell.robots.iter().zip(&back.robots) {
                assert_eq!(
                    a.name, b.name,
                    "{name}: fixture robots are named by identifiers"
                );
            }
            let (x, y) = (
                cellc::solve_cyclic(cell, &opts).unwrap(),
                cellc::solve_cyclic(&back, &opts).unwrap(),
            );
            assert!(x.check.as_ref().is_some_and(|c| c.ok()), "{name}");
            assert!(y.check.as_ref().is_some_and(|c| c.ok()), "{name}");
            assert!(
                (x.objective - y.objective).abs() <= 1e-9 * x.objective.abs(),
                "{name}: {} vs {}",
                x.objective,
                y.objective
            );
        }
    }
}

#[test]
fn a_hand_written_cell_is_the_model_of_its_dataset() {
    let path = root().join("tests/fixtures/cyclic/collision.cell");
    let back = match load_any(&path) {
        Ok(AnyCell::Cyclic(c, _)) => c,
        Ok(_) => panic!("not cyclic"),
        Err(f) => panic!("{}", f.render()),
    };
    let cell = &xml("collision.xml")[0];
    assert_eq!(fields(&unnamed(cell)), fields(&unnamed(&back)));
    // Its own names, as written.
    assert_eq!(back.robots[0].modes[0].name, "idle");
    assert_eq!(back.robots[0].statics[1].name.as_deref(), Some("work"));
    assert_eq!(back.robots[1].dynamics[1].name.as_deref(), Some("back"));
    // The numbers the XML gives (collision.xml).
    assert_eq!(back.cycle, 10.0);
    assert_eq!(
        back.lags.iter().map(|l| l.length).collect::<Vec<_>>(),
        [9.0, -9.0]
    );
    assert_eq!(back.robots[0].statics[1].locations[1].power, [Some(300.0)]);
    assert_eq!(back.robots[0].dynamics[0].movements[1].energy, [(0, 12.0)]);
}

#[test]
fn the_example_checks_solves_and_is_canonical() {
    let path = root().join("examples/cyclic/bench-hand-over.cell");
    let text = std::fs::read_to_string(&path).unwrap();
    assert_eq!(cellc::format_cell(&text, Default::default()).unwrap(), text);
    let Ok(AnyCell::Cyclic(cell, _)) = load_any(&path) else {
        panic!("the example does not lower")
    };
    // Every construct is in it.
    let loader = &cell.robots[0];
    assert_eq!(loader.modes[2].power, None);
    assert_eq!(loader.statics[1].locations.len(), 2);
    assert_eq!(loader.dynamics[0].movements.len(), 2);
    assert_eq!(cell.lags[1].height, 1);
    assert_eq!(cell.compatibility[0].len(), 2);
    assert_eq!(cell.collisions.len(), 1);
    let r = cellc::solve_cyclic(&cell, &CyclicOptions::default()).unwrap();
    let check = r.check.unwrap();
    assert!(check.ok(), "{:?}", check.violations);
    // The figure docs/language.md quotes for it.
    assert!((check.energy - 1882.34).abs() < 0.005, "{}", check.energy);
    // `--json` names the activities as the file does.
    let o = cellc(&["solve", "--json", "examples/cyclic/bench-hand-over.cell"]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let names: Vec<&str> = doc["instances"][0]["schedule"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|a| a["name"].as_str())
        .collect();
    assert_eq!(
        names,
        [
            "wait", "put", "reach", "back", "idle", "pick", "weld", "fetch", "carry", "home"
        ]
    );
    // The compatible pairs hold: the welder picks where the loader put.
    let s = r.schedule.unwrap();
    assert_eq!(s.statics[0][1].location, s.statics[1][1].location);
}

fn cellc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cellc"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cellc-cyclic-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// `energy_J` and `objective_J` of each instance of `cellc solve --json FILE`.
fn optimum(file: &str, instance: Option<&str>) -> Vec<(f64, f64)> {
    let mut args = vec!["solve", "--json", file];
    if let Some(n) = instance {
        args.extend(["--instance", n]);
    }
    let o = cellc(&args);
    assert_eq!(o.status.code(), Some(0), "{file}: {}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    doc["instances"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["energy_J"].as_f64().unwrap(),
                r["objective_J"].as_f64().unwrap(),
            )
        })
        .collect()
}

fn same(a: &[(f64, f64)], b: &[(f64, f64)], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (x, y) in a.iter().zip(b) {
        for (u, v) in [(x.0, y.0), (x.1, y.1)] {
            assert!(
                (u - v).abs() <= 1e-6 * u.abs().max(1.0),
                "{what}: {u} vs {v}"
            );
        }
    }
}

#[test]
fn import_writes_files_that_check_and_solve_to_the_datasets_optimum() {
    let d = tmp("import");
    let o = cellc(&[
        "import",
        "tests/fixtures/datasets/modes-locations.xml",
        "-o",
        d.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let file = d.join("modes-locations-0.cell");
    assert!(d.join("cellc-manifest.json").is_file());
    let text = std::fs::read_to_string(&file).unwrap();
    // Names and descriptions of the source are comments.
    assert!(
        text.contains(
            "// modes and locations\n// one robot, two waiting locations, two power modes\n"
        ),
        "{text}"
    );
    assert!(text.contains("    // wait\n    stay a0 "), "{text}");
    let f = file.to_str().unwrap();
    let c = cellc(&["check", f]);
    assert_eq!(c.status.code(), Some(0), "{}", stderr(&c));
    assert!(
        stdout(&c).contains(
            "cyclic cell \"waiting choice\" is valid: 1 robot, 4 activities (2 stays, 2 moves)"
        ),
        "{}",
        stdout(&c)
    );
    let fm = cellc(&["fmt", "--check", f]);
    assert_eq!(fm.status.code(), Some(0), "{}", stderr(&fm));
    same(
        &optimum(f, None),
        &optimum("tests/fixtures/datasets/modes-locations.xml", Some("0")),
        "modes-locations",
    );
    // Without -o: one instance on stdout, the same text.
    let one = cellc(&["import", "tests/fixtures/datasets/modes-locations.xml"]);
    assert_eq!(one.status.code(), Some(0));
    assert_eq!(stdout(&one), text.replace(&d.display().to_string(), ""));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn import_on_the_skoda_instances() {
    let shared = root().join("../shared/datasets");
    if !shared.is_dir() {
        eprintln!("note: ../shared/datasets is absent; the Škoda round trip is skipped");
        return;
    }
    for name in [
        "SkodaRoboticCell-MotorsOnly",
        "SkodaRoboticCell-PowerSavingModes",
    ] {
        let x = shared.join(format!("{name}.xml"));
        let x = x.to_str().unwrap();
        let o = cellc(&["import", x]);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let d = tmp(name);
        std::fs::create_dir_all(&d).unwrap();
        let file = d.join(format!("{name}.cell"));
        std::fs::write(&file, o.stdout).unwrap();
        let f = file.to_str().unwrap();
        let c = cellc(&["check", f]);
        assert!(
            stdout(&c).contains("is valid: 6 robots, 46 activities (23 stays, 23 moves), period 55.84 s, 9 time lags"),
            "{}{}",
            stdout(&c),
            stderr(&c)
        );
        let fm = cellc(&["fmt", "--check", f]);
        assert_eq!(fm.status.code(), Some(0), "{name}: {}", stderr(&fm));
        // The operations' names and descriptions are comments above their lags.
        let text = std::fs::read_to_string(&file).unwrap();
        assert!(
            text.contains("\n// Cooperation1: Rob 560, 570, 580\nlag rob570.a8 -> rob560.a1 4 s\n"),
            "{text}"
        );
        same(&optimum(f, None), &optimum(x, Some("0")), name);
        let _ = std::fs::remove_dir_all(&d);
    }
    // The generated datasets: every instance written (each read back by the command itself),
    // canonical, and valid.
    for name in ["extra_small_cells", "cells_40act"] {
        let d = tmp(name);
        let x = shared.join(format!("{name}.xml"));
        let o = cellc(&["import", x.to_str().unwrap(), "-o", d.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let mut files: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().path().to_string_lossy().into_owned())
            .filter(|p| p.ends_with(".cell"))
            .collect();
        files.sort();
        assert_eq!(files.len(), if name == "cells_40act" { 10 } else { 5 });
        let mut args = vec!["check"];
        args.extend(files.iter().map(String::as_str));
        let c = cellc(&args);
        assert_eq!(c.status.code(), Some(0), "{name}: {}", stderr(&c));
        for f in &files {
            let fm = cellc(&["fmt", "--check", f]);
            assert_eq!(fm.status.code(), Some(0), "{f}: {}", stderr(&fm));
        }
        let _ = std::fs::remove_dir_all(&d);
    }
}

#[test]
fn import_command_line() {
    // Several instances and no -o: which one?
    let shared = root().join("../shared/datasets/extra_small_cells.xml");
    if shared.is_file() {
        let o = cellc(&["import", shared.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("--instance N"), "{}", stderr(&o));
    }
    let o = cellc(&["import", "examples/cyclic/bench-hand-over.cell"]);
    assert_eq!(o.status.code(), Some(2));
    let o = cellc(&[
        "import",
        "tests/fixtures/datasets/order.xml",
        "--instance",
        "3",
    ]);
    assert_eq!(o.status.code(), Some(2));
    // A cyclic cell is not for the commands of ordinary cells.
    let o = cellc(&["compile", "examples/cyclic/bench-hand-over.cell"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("this is a cyclic cell")
            && stderr(&o).contains("bench-hand-over.cell:10:7"),
        "{}",
        stderr(&o)
    );
    // A non-empty directory cellc did not write is refused before any work.
    let d = tmp("refused");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("mine.txt"), "x").unwrap();
    let o = cellc(&[
        "import",
        "tests/fixtures/datasets/order.xml",
        "-o",
        d.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1);
    let _ = std::fs::remove_dir_all(&d);
}

/// A two-robot cell with one line replaced: `(from, to)`.
fn variant(from: &str, to: &str) -> String {
    let base =
        std::fs::read_to_string(root().join("tests/fixtures/cyclic/collision.cell")).unwrap();
    assert!(base.contains(from), "{from}");
    base.replacen(from, to, 1)
}

/// The kind and `line:col` of the first error of `text`.
fn first_error(text: &str) -> (String, String, String) {
    let f = match load_any_str("bad.cell", text) {
        Err(f) => f,
        Ok(_) => panic!("lowers:\n{text}"),
    };
    let kind = f.errors[0].kind().to_string();
    let rendered = f.render();
    let at = rendered
        .split("bad.cell:")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .unwrap_or("")
        .to_string();
    (kind, at, rendered)
}

/// `line:col` (1-based) of byte `offset` of `text`.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = offset - before.rfind('\n').map_or(0, |n| n + 1) + 1;
    (line, col)
}

/// Asserts that `rendered` points into `needle` (its first occurrence in `text`).
fn points_at(text: &str, rendered: &str, at: &str, needle: &str) {
    let offset = text.find(needle).unwrap_or_else(|| panic!("{needle}"));
    let (line, col) = line_col(text, offset);
    let mut it = at.split(':').map(|x| x.parse::<usize>().unwrap_or(0));
    let (l, c) = (it.next().unwrap_or(0), it.next().unwrap_or(0));
    assert!(
        l == line && c >= col && c < col + needle.len(),
        "expected {line}:{col} (`{needle}`), got {at}:\n{rendered}"
    );
    // The source line is shown.
    let src = text.lines().nth(line - 1).unwrap_or("");
    assert!(rendered.contains(src.trim()), "{rendered}");
}

#[test]
fn bad_input_is_a_positioned_diagnostic() {
    // (replace, by, kind, message, where the error points)
    let cases: &[(&str, &str, &str, &str, &str)] = &[
        (
            "cycle 10 s",
            "cycle 110% min",
            "cyclic-period",
            "is a time",
            "110% min",
        ),
        (
            "cycle 10 s",
            "cycle 10 s\n    scaling linear",
            "cyclic-setting",
            "not a setting",
            "scaling",
        ),
        (
            "a.work -> b.work 9 s",
            "a.wrok -> b.work 9 s",
            "cyclic-unknown-name",
            "did you mean `work`",
            "wrok",
        ),
        (
            "rest 0 s .. 20 s at a_home last",
            "rest 0 s .. 20 s at a_home",
            "cyclic-no-last",
            "no stay marked `last`",
            "a: cyclic",
        ),
        (
            "(idle 300 W)",
            "(idel 300 W)",
            "cyclic-unknown-name",
            "did you mean `idle`",
            "idel",
        ),
        (
            "idle after 0 s at 50 W\n    }\n    stay rest",
            "idle after 0 s\n    }\n    stay rest",
            "cyclic-no-power",
            "no input power",
            "a_home last",
        ),
        (
            "a_home -> dear energy 12 J",
            "a_home -> cheap energy 12 J",
            "cyclic-duplicate",
            "a movement between these two points",
            "a_home -> cheap energy 12 J",
        ),
        (
            "dear -> a_home energy 12 J",
            "cheap -> b_home energy 12 J",
            "cyclic-not-a-location",
            "no location of `rest`",
            "b_home energy 12 J",
        ),
        (
            "collision a.work at cheap, b.work at b_work",
            "collision a.work at cheap, a.rest at a_home",
            "cyclic-same-robot",
            "two different robots",
            "collision a.work",
        ),
        (
            "collision a.work at cheap, b.work at b_work",
            "collision a.go at a_home, b.work at b_work",
            "cyclic-alternative-kind",
            "a move has movements",
            "a.go at a_home",
        ),
        (
            "energy 10 J for 1 s .. 1 s",
            "energy 10 J - 1 J/s^2 * d^2 for 1 s .. 2 s",
            "cyclic-not-convex",
            "not convex",
            "10 J - 1 J/s^2",
        ),
        (
            "energy 10 J for 1 s .. 1 s",
            "energy 10 J for 2 s .. 1 s",
            "empty-duration-range",
            "empty",
            "2 s .. 1 s",
        ),
        (
            "stay rest 0 s",
            "stay rest -1 s",
            "out-of-range",
            "",
            "-1 s",
        ),
        ("at 50 W", "at 50 J", "wrong-unit", "power", "50 J"),
        (
            "b_work (idle",
            "a_home (idle",
            "cyclic-duplicate",
            "point `a_home`",
            "a_home (idle",
        ),
        (
            "stay rest 0 s",
            "stay rest id 1 0 s",
            "cyclic-duplicate",
            "activity id 1",
            "work 3 s at cheap",
        ),
        (
            "-9 s",
            "-9 s height 99999999999",
            "cyclic-integer",
            "out of range",
            "99999999999",
        ),
        (
            "collision a.work at cheap, b.work at b_work",
            "collision a.work at cheap, b.work at b_work\nzone press",
            "cyclic-mixed",
            "cannot be part of a cyclic cell",
            "zone press",
        ),
        (
            "stay rest 0 s .. 20 s",
            "stay rest 0 s .. 20 s fro",
            "syntax",
            "expected `at`, found `fro`",
            "fro",
        ),
        (
            "stay work 3 s at b_work (idle 100 W)",
            "stay work 3 s at b_work (idle 100 W)\n    stay extra 1 s at b_extra",
            "cyclic-stranded",
            "no movement enters `b_extra`",
            "b_extra",
        ),
        (
            "energy 10 J for 1 s .. 1 s",
            "energy 10 J*s * d^-1 for 0 s .. 1 s",
            "cyclic-not-finite",
            "not finite",
            "10 J*s * d^-1",
        ),
        (
            "collision a.work at cheap, b.work at b_work",
            "compatible {\n    a.go at a_home -> cheap, b.work at b_work\n}",
            "cyclic-pair-of-locations",
            "joins two locations",
            "a.go at a_home -> cheap",
        ),
        (
            "    standstill {\n        idle after 0 s at 50 W\n    }\n    stay rest 0 s .. 20 s at b_home",
            "    stay rest 0 s .. 20 s at b_home",
            "cyclic-incomplete",
            "robot `b` has no power-saving mode",
            "b: cyclic",
        ),
        (
            "idle after 0 s at 50 W",
            "idle after 0 s at 50 W\n        idle after 1 s at 5 W",
            "duplicate",
            "declared twice",
            "idle after 1 s",
        ),
        (
            "dear (idle 300 W)",
            "dear (idle 300 W) last",
            "cyclic-duplicate",
            "`last` in robot `a`",
            "last\n    move go",
        ),
        (
            "cycle 10 s",
            "cycle 10 s\n}\ncell {\n    cycle 5 s",
            "duplicate",
            "",
            "cell {\n    cycle 5 s",
        ),
        (
            "cycle 10 s",
            "cycle 10 s\n    cycle 5 s",
            "duplicate",
            "`cycle` is set twice",
            "cycle 5 s",
        ),
        (
            "a.work -> b.work 9 s",
            "a.work -> b.work 9 s\nlag a.work -> b.work 1 s",
            "cyclic-duplicate",
            "a time lag from `a.work` to `b.work`",
            "lag a.work -> b.work 1 s",
        ),
        (
            "robot a: cyclic",
            "robot a: cylic",
            "syntax",
            "belongs to a cyclic robot",
            "0 s .. 20 s at a_home last",
        ),
    ];
    assert!(cases.len() >= 29);
    for (from, to, kind, message, needle) in cases {
        let text = variant(from, to);
        let (k, at, rendered) = first_error(&text);
        assert_eq!(&k, kind, "{to}:\n{rendered}");
        assert!(rendered.contains(message), "{to}:\n{rendered}");
        points_at(&text, &rendered, &at, needle);
    }
    // The commands of ordinary cells refuse a cyclic one, at the item that makes it cyclic.
    let f = cellc::load_file(&root().join("tests/fixtures/cyclic/collision.cell")).unwrap_err();
    assert_eq!(f.errors[0].kind(), "cyclic-not-here");
    // On the command line: exit 1, the diagnostics on stderr.
    let o = cellc(&["check", "tests/fixtures/cyclic/collision.cell"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let d = tmp("bad");
    std::fs::create_dir_all(&d).unwrap();
    let bad = d.join("bad.cell");
    std::fs::write(&bad, variant("(idle 300 W)", "(idel 300 W)")).unwrap();
    for cmd in ["check", "solve"] {
        let o = cellc(&[cmd, bad.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(1), "{cmd}");
        assert!(stderr(&o).contains("bad.cell:12:"), "{cmd}: {}", stderr(&o));
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn fmt_round_trips_cyclic_cells() {
    let text = variant(
        "stay rest 0 s .. 20 s at a_home last",
        "stay   rest 0 s..20 s at a_home last;",
    )
    .replace("a.work -> b.work", "a.work->b.work");
    let once = cellc::format_cell(&text, Default::default()).unwrap();
    let twice = cellc::format_cell(&once, Default::default()).unwrap();
    assert_eq!(once, twice);
    let canonical =
        std::fs::read_to_string(root().join("tests/fixtures/cyclic/collision.cell")).unwrap();
    assert_eq!(once, canonical);
    assert_eq!(
        fields(&cyclic_of("a.cell", &text)),
        fields(&cyclic_of("a.cell", &once))
    );
}

#[test]
fn the_docs_examples_lower() {
    let doc = std::fs::read_to_string(root().join("docs/language.md")).unwrap();
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in doc.lines() {
        match (&mut current, line) {
            (None, "```cyclic") => current = Some(String::new()),
            (Some(b), "```") => {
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
    assert!(!blocks.is_empty(), "no ```cyclic block in docs/language.md");
    for b in &blocks {
        let c = cyclic_of("docs.cell", b);
        let r = cellc::solve_cyclic(&c, &CyclicOptions::default()).unwrap();
        assert!(r.check.is_some_and(|c| c.ok()), "{b}");
    }
}

#[test]
fn mutants_are_rejected_with_a_position_or_solve_to_finite_numbers() {
    use cellc::SolveOptions;
    let opts = CyclicOptions {
        solver: SolveOptions {
            time_limit: Some(2.0),
            ..SolveOptions::default()
        },
        ..CyclicOptions::default()
    };
    let (mut rejected, mut solved) = (0, 0);
    for file in [
        "tests/fixtures/cyclic/collision.cell",
        "examples/cyclic/bench-hand-over.cell",
    ] {
        let text = std::fs::read_to_string(root().join(file)).unwrap();
        for (what, m) in common::replay::mutants(&text, 240) {
            let _ = cellc::format_cell(&m, Default::default());
            match load_any_str(file, &m) {
                Ok(AnyCell::Cyclic(cell, _)) => {
                    let Ok(r) = cellc::solve_cyclic(&cell, &opts) else {
                        continue;
                    };
                    if let Some(c) = &r.check {
                        assert!(c.energy.is_finite(), "{file}: {what}");
                        assert!(r.objective.is_finite(), "{file}: {what}");
                    }
                    solved += 1;
                }
                Ok(AnyCell::Ordinary(..)) => {}
                Err(f) => {
                    let d = f.diagnostics();
                    assert!(
                        d.iter().any(|d| d.primary.is_some()),
                        "{file}: {what}: no position: {:?}",
                        d.iter().map(|d| &d.message).collect::<Vec<_>>()
                    );
                    let _ = f.render();
                    rejected += 1;
                }
            }
        }
    }
    assert!(
        rejected > 50 && solved > 20,
        "{rejected} rejected, {solved} solved"
    );
}
