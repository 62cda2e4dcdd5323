//! `cellc solve FILE.xml` through the built binary: the table, `--json`, the selection of
//! instances, and every kind of input it cannot honour as an error at the element's line.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn cellc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cellc"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("cellc runs")
}

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/datasets")
        .join(name)
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn json_rows_are_reproducible_and_agree_with_the_table() {
    let f = fixture("modes-locations.xml");
    let f = f.to_str().expect("utf-8 path");
    let a = cellc(&["solve", f, "--json"]);
    let b = cellc(&["solve", f, "--json"]);
    assert!(a.status.success(), "{}", text(&a).1);
    assert_eq!(a.stdout, b.stdout, "same input, same JSON");
    let doc: serde_json::Value = serde_json::from_slice(&a.stdout).expect("JSON");
    assert_eq!(doc["schema"], "cellc-benchmark/1");
    let row = &doc["instances"][0];
    assert_eq!(row["status"], "optimal");
    assert_eq!(row["violations"].as_array().map(Vec::len), Some(0));
    let energy = row["energy_J"].as_f64().expect("energy");
    // The schedule's activities add up to the energy and the period.
    let acts = row["schedule"].as_array().expect("schedule");
    assert_eq!(acts.len(), 4);
    let sum: f64 = acts
        .iter()
        .map(|a| a["energy_J"].as_f64().expect("energy"))
        .sum();
    assert!((sum - energy).abs() < 1e-6 * energy, "{sum} vs {energy}");
    let period: f64 = acts
        .iter()
        .map(|a| a["duration_s"].as_f64().expect("duration"))
        .sum();
    assert!((period - 10.0).abs() < 1e-6, "{period}");
    let (robot, mode) = (&acts[0]["robot"], &acts[0]["mode"]);
    let modes = &row["modes"][robot.as_u64().expect("robot index") as usize];
    assert_eq!(modes[mode.as_u64().expect("mode index") as usize], "brakes");
    assert_eq!(acts[0]["lid"], 1);
    let table = cellc(&["solve", f]);
    let (out, _) = text(&table);
    assert!(out.contains(&format!("{energy:.2}")), "{out}");
    assert!(out.contains("optimal") && out.contains(" ok"), "{out}");
}

#[test]
fn the_trace_is_in_the_json_and_its_times_only_with_timings() {
    let f = fixture("modes-locations.xml");
    let f = f.to_str().expect("utf-8 path");
    let plain = cellc(&["solve", f, "--json"]);
    assert!(plain.status.success(), "{}", text(&plain).1);
    let doc: serde_json::Value = serde_json::from_slice(&plain.stdout).expect("JSON");
    let row = &doc["instances"][0];
    // A small MILP is solved whole: one trace point, objective and bound those of the row.
    assert_eq!(row["anytime"], false);
    let trace = row["trace"].as_array().expect("trace");
    assert_eq!(trace.len(), 1);
    assert_eq!(trace[0]["objective_J"], row["objective_J"]);
    assert_eq!(trace[0]["bound_J"], row["bound_J"]);
    assert!(trace[0].get("seconds").is_none() && row.get("first_schedule_s").is_none());
    let timed = cellc(&["solve", f, "--json", "--timings"]);
    let doc: serde_json::Value = serde_json::from_slice(&timed.stdout).expect("JSON");
    let row = &doc["instances"][0];
    let first = row["first_schedule_s"].as_f64().expect("a time");
    let at = row["trace"][0]["seconds"].as_f64().expect("a time");
    assert!(
        first >= 0.0 && (first - at).abs() < 1e-12,
        "{first} vs {at}"
    );
}

#[test]
fn an_instance_out_of_range_is_a_usage_error() {
    let f = fixture("order.xml");
    let o = cellc(&["solve", f.to_str().expect("path"), "--instance", "3"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("1 instance(s)"), "{}", text(&o).1);
    let o = cellc(&["solve", f.to_str().expect("path"), "--cycle", "10s"]);
    assert_eq!(o.status.code(), Some(2));
    let cell = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cells/press-given.cell");
    let o = cellc(&["solve", cell.to_str().expect("path"), "--instance", "0"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o).1);
}

/// Writes `text` to a temporary file and runs `cellc solve` on it.
fn solve_text(name: &str, text: &str) -> (Option<i32>, String, PathBuf) {
    let dir = std::env::temp_dir().join(format!("cellc-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("written");
    let o = cellc(&["solve", p.to_str().expect("path")]);
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
        p,
    )
}

/// The 1-based line of the first occurrence of `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text.find(needle).expect("needle in text");
    text[..at].matches('\n').count() + 1
}

#[test]
fn what_cannot_be_honoured_is_an_error_at_its_line() {
    let good = std::fs::read_to_string(fixture("modes-locations.xml")).expect("fixture");
    let cases: Vec<(&str, String, &str, &str)> = vec![
        (
            "unknown-element.xml",
            good.replacen(
                "<min-duration>1</min-duration>",
                "<min-duration>1</min-duration><speed>2</speed>",
                1,
            ),
            "<speed>",
            "element <speed> is not allowed in <movement>",
        ),
        (
            "unknown-attribute.xml",
            good.replacen("<location lid=\"1\">", "<location lid=\"1\" zone=\"z\">", 1),
            "zone=",
            "attribute `zone` of <location> is not part of dataset.xsd",
        ),
        (
            "no-last.xml",
            good.replacen(" last_in_cycle=\"true\"", "", 1),
            "<robot>",
            "has no static activity with last_in_cycle=\"true\"",
        ),
        (
            "bad-number.xml",
            good.replacen(
                "<max-duration>20</max-duration>",
                "<max-duration>2e1</max-duration>",
                1,
            ),
            "<max-duration>2e1",
            "<max-duration> must be a non-negative decimal number, got `2e1`",
        ),
        (
            "not-convex.xml",
            good.replacen(
                "degree=\"-1\" coeff=\"300\"",
                "degree=\"-1\" coeff=\"-300\"",
                1,
            ),
            "<energy-function>",
            "the energy function is not convex",
        ),
        (
            "unknown-point.xml",
            good.replacen("<to-point>2</to-point>", "<to-point>7</to-point>", 1),
            "<to-point>7",
            "point 7 is no location of this robot's static activities",
        ),
        (
            "unknown-mode.xml",
            good.replacen("<consumption pid=\"1\"", "<consumption pid=\"5\"", 1),
            "<consumption pid=\"5\"",
            "the robot has no power mode pid=\"5\"",
        ),
        (
            "second-name.xml",
            good.replacen("<name>r0</name>", "<name>r0</name><name>r1</name>", 1),
            "<name>r1",
            "a second <name>",
        ),
        (
            "malformed.xml",
            good.replacen("</robots>", "</robot>", 1),
            "</robot>\n\t\t<production",
            "malformed XML",
        ),
    ];
    for (name, text, at, message) in cases {
        let (code, stderr, path) = solve_text(name, &text);
        assert_eq!(code, Some(1), "{name}: {stderr}");
        assert!(stderr.contains(message), "{name}: {stderr}");
        let line = line_of(&text, at);
        let place = format!("{}:{line}:", path.display());
        assert!(stderr.contains(&place), "{name}: wants {place} in {stderr}");
    }
}

/// The document reads back with its own types, and its row is the library's
/// (`cellc::solve_instance`) on the same instance, byte for byte.
#[test]
fn the_json_document_is_the_librarys_row() {
    let f = fixture("modes-locations.xml");
    let out = cellc(&["solve", f.to_str().expect("utf-8 path"), "--json"]);
    assert!(out.status.success(), "{}", text(&out).1);
    let doc: cellc::BenchmarkDoc = serde_json::from_slice(&out.stdout).expect("the schema");
    assert_eq!(doc.schema, "cellc-benchmark/1");
    let data = cellc::parse_dataset(
        "modes-locations.xml",
        std::fs::read_to_string(&f).expect("fixture"),
    )
    .expect("a dataset");
    let opts = cellc::CyclicOptions {
        solver: cellc::SolveOptions {
            time_limit: Some(60.0),
            threads: Some(1),
            ..Default::default()
        },
        ..Default::default()
    };
    let (row, _) = cellc::solve_instance(&data, 0, &opts, false, None).expect("solves");
    assert_eq!(doc.instances.len(), 1);
    assert_eq!(cellc::to_json(&doc.instances[0]), cellc::to_json(&row));
}
