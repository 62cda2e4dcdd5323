//! Reliability, third round (issue 28): the newer features under hostile input. One test per
//! class of failure the round found (docs/testing.md lists them), each failing on the binary
//! the round tested: extreme names, memory that grew with the product of two input sizes,
//! output directories and signals, numbers that were not what they said, the cyclic front
//! ends' rules, and failures without a cause or a position. Then the replay of the two new
//! fuzz targets (cyclic cells and datasets) over mutants of their seeds.

mod common {
    pub mod cli;
    pub mod gen_cell;
    pub mod replay;
}

use std::path::{Path, PathBuf};
use std::process::{Output, Stdio};
use std::time::Duration;

use common::cli::{cellc, kill, no_panic, root, tmp};

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn run(args: &[&str]) -> Output {
    let o = cellc().args(args).output().expect("run cellc");
    no_panic(&o);
    o
}

/// `examples/one-robot.cell` with its robot renamed to `name`.
fn one_robot_named(name: &str) -> String {
    let t = std::fs::read_to_string(root("examples/one-robot.cell")).unwrap();
    t.replace("robot puma:", &format!("robot {name}:"))
        .replace("puma.", &format!("{name}."))
}

/// Class 1: a legal name of 65 536 characters. Rust's formatter refuses widths above
/// u16::MAX, so the padded name columns of the summary and the schedule table panicked; the
/// trajectory files named after the operation were longer than a file name may be.
#[test]
fn a_name_of_65536_characters_is_printed_and_written_without_a_panic() {
    let name = "p".repeat(65_536);
    let cell = tmp("long.cell");
    std::fs::write(&cell, one_robot_named(&name)).unwrap();
    let c = cell.to_str().unwrap();
    let o = run(&["check", c]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = tmp("long-out");
    let o = run(&["solve", c, "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    // The table's other columns stay where they are: the header row is not padded to the name.
    let table = text(&o.stdout);
    let header = table.lines().find(|l| l.starts_with("operation")).unwrap();
    assert!(header.len() < 120, "header of {} characters", header.len());
    // One trajectory per motion (9 in this cell), each under the 255-byte limit of a name.
    let files: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("trajectory-"))
        .collect();
    assert_eq!(files.len(), 9, "{files:?}");
    assert!(files.iter().all(|f| f.len() <= 255));
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_file(&cell);
}

/// Class 2: the MILP named every column and row after its activity, robot name included, and
/// kept an origin label per column: a 190 000-character robot name made a 200 kB dataset take
/// 2.8 GB. Names are now bounded, so the names of the long-named instance take no more than
/// those of the same instance with a short name plus a fixed amount per column and row.
#[test]
fn memory_for_names_does_not_grow_with_names_times_activities() {
    use cellc::Pwl;
    let xml = std::fs::read_to_string(root("fuzz/corpus-seeds/dataset/extra-small-0.xml")).unwrap();
    let first = xml.find("<robot>").unwrap();
    let at = first + xml[first..].find("<name>").unwrap() + "<name>".len();
    let end = at + xml[at..].find("</name>").unwrap();
    let long_xml = format!("{}{}{}", &xml[..at], "R".repeat(190_000), &xml[end..]);
    let bytes = |text: &str| {
        let data = cellc::parse_dataset("x.xml", text.to_string()).expect("parses");
        let tol = Pwl::Tolerance(cellc::model::PwlTolerance::Relative(0.001));
        let c = cellc::compile_cyclic(&data.instances[0], tol).expect("compiles");
        let p = &c.problem;
        let cols: usize = p
            .columns
            .iter()
            .map(|c| c.name.len() + c.origin.label.len())
            .sum();
        let rows: usize = p
            .rows
            .iter()
            .map(|r| r.name.len() + r.origin.label.len())
            .sum();
        (cols + rows, p.columns.len() + p.rows.len())
    };
    let (short, n) = bytes(&xml);
    let (long, m) = bytes(&long_xml);
    assert_eq!(n, m);
    // At most two bounded names (name and origin) of 146 bytes per column and row.
    assert!(
        long <= short + 2 * 146 * n,
        "{long} bytes of names against {short} (+{} allowed)",
        2 * 146 * n
    );
    // The old way: at least one full copy of the name per column.
    assert!(
        long < 190_000 * n / 10,
        "{long} bytes for {n} columns and rows"
    );
    // The `--json` document writes each name once, not once per activity (it was 6.7 MB).
    let doc = |xml: &str, name: &str| {
        let f = tmp(name);
        std::fs::write(&f, xml).unwrap();
        let o = run(&["solve", f.to_str().unwrap(), "--json", "--node-limit", "50"]);
        let _ = std::fs::remove_file(&f);
        o.stdout.len()
    };
    let short_doc = doc(&xml, "short.xml");
    let long_doc = doc(&long_xml, "long.xml");
    assert!(
        long_doc <= short_doc + 190_000 + 1000,
        "{long_doc} bytes against {short_doc}"
    );
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Class 3a: a rerun into an `--out` directory replaced it whole, deleting the files cellc
/// never wrote (the input itself when it sat there), and an `--out` that is a symbolic link
/// to a directory was replaced by a plain directory.
#[test]
fn a_rerun_into_an_out_directory_keeps_the_users_files_and_its_link() {
    let real = tmp("rerun");
    let link = tmp("rerun-link");
    std::fs::create_dir_all(&real).unwrap();
    let input = real.join("plant.cell");
    std::fs::copy(root("examples/one-robot.cell"), &input).unwrap();
    let (i, r) = (input.to_str().unwrap(), real.to_str().unwrap());
    // The input alone in the directory: refused, it holds no manifest.
    let o = run(&["solve", i, "--out", r]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    std::fs::remove_file(&input).unwrap();
    let o = run(&["solve", "examples/one-robot.cell", "--out", r]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    // The user puts the input and a note into the results, then reruns through a link.
    std::fs::copy(root("examples/one-robot.cell"), &input).unwrap();
    std::fs::create_dir(real.join("notes")).unwrap();
    std::fs::write(real.join("notes/shift.txt"), b"checked by A.").unwrap();
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let o = run(&[
        "solve",
        i,
        "--cycle",
        "13s",
        "--out",
        link.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let meta = std::fs::symlink_metadata(&link).unwrap();
    assert!(meta.file_type().is_symlink(), "the link was replaced");
    assert_eq!(
        std::fs::read(&input).unwrap(),
        std::fs::read(root("examples/one-robot.cell")).unwrap()
    );
    assert_eq!(
        std::fs::read(real.join("notes/shift.txt")).unwrap(),
        b"checked by A."
    );
    let r: cellc::report::json::Results =
        serde_json::from_slice(&std::fs::read(real.join("results.json")).unwrap()).unwrap();
    assert_eq!(r.cycle.bound_s.0, 13.0, "the second run's results");
    let names = files_in(&real);
    assert!(names.contains(&"plant.cell".to_string()), "{names:?}");
    let _ = std::fs::remove_file(&link);
    let _ = std::fs::remove_dir_all(&real);
}

/// Class 3b: SIGINT during a dataset solve with `--all` lost every instance, those already
/// solved too, and one during the printing cut the document. Now the solved instances and the
/// interrupted one's incumbent are printed whole, and cellc exits 130.
#[test]
fn sigint_during_a_dataset_solve_keeps_the_instances_already_solved() {
    // Five 3-robot instances of 1-5 s each in the debug build: the seed's instance, five
    // times over.
    let seed = std::fs::read_to_string(root("fuzz/corpus-seeds/dataset/extra-small-0.xml"))
        .expect("the seed");
    let (i, j) = (
        seed.find("<instance>").unwrap(),
        seed.find("</instance>").unwrap(),
    );
    let one = &seed[i..j + "</instance>".len()];
    let data = tmp("five.xml");
    let five = format!(
        "{}{}{}",
        &seed[..i],
        one.repeat(5),
        &seed[j + "</instance>".len()..]
    );
    std::fs::write(&data, five).unwrap();
    // The signal must come after the first instance (later again on a loaded machine).
    for delay in [4, 9, 16] {
        let child = cellc()
            .arg("solve")
            .arg(&data)
            .args(["--all", "--json", "--time-limit", "5"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_secs(delay));
        kill(child.id(), "-INT");
        let o = child.wait_with_output().unwrap();
        no_panic(&o);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("a whole document");
        let rows = v["instances"].as_array().unwrap();
        let solved = |r: &serde_json::Value| r["energy_J"].as_f64().is_some_and(f64::is_finite);
        if o.status.code() == Some(0) {
            // A fast machine solved all five before the signal.
            assert_eq!(rows.len(), 5);
            return;
        }
        assert_eq!(o.status.code(), Some(130), "{}", text(&o.stderr));
        let Some((last, before)) = rows.split_last() else {
            continue;
        };
        // Every instance before the one interrupted is whole; that one (unless the signal came
        // while printing) says so.
        assert!(before.iter().all(solved), "{rows:?}");
        let stopped =
            last["status"] == "interrupted" || last["status"] == "interrupted_no_solution";
        assert!(stopped || rows.len() == 5, "{last:?}");
        if !before.is_empty() {
            return;
        }
    }
    panic!("the signal never came after the first instance");
}

/// Class 3c: a signal during the minimum-cycle phase of an ordinary solve dropped that
/// phase's incumbent, and the energy solve then stopped before HiGHS took its start. Here the
/// interrupt comes before either solve: the list schedule of the minimum-cycle phase (durations
/// at T0) is the start, and the result is that schedule with its continuous part optimised, a
/// schedule the checker accepts, with the LP relaxation's bound.
#[test]
fn an_interrupt_before_the_solves_keeps_the_minimum_cycle_schedule() {
    use cellc::{Inputs, ScheduleOptions};
    use cellc::{Interrupt, Limit, SolveOptions, SolveStatus};
    let text = common::gen_cell::given_cell(5, 3, 3, 3, "110% min");
    let (cell, _) = cellc::load_str("gen.cell", &text).expect("lowers");
    let inputs = Inputs::from_cell(&cell, &[], cellc::model::Scaling::Dynamic).unwrap();
    let interrupt = Interrupt::default();
    interrupt.request();
    let opts: ScheduleOptions = SolveOptions {
        threads: Some(1),
        interrupt: Some(interrupt),
        ..SolveOptions::default()
    }
    .into();
    let s = cellc::solve(&cell, &inputs, None, &opts).expect("a schedule");
    assert_eq!(s.status, SolveStatus::Stopped(Limit::Interrupt));
    assert_eq!(s.min_cycle.status, SolveStatus::Stopped(Limit::Interrupt));
    assert!(s.check.ok(), "{:?}", s.check.violations);
    // The bounds are proven ones: the minimum cycle's lies below the true minimum, and the
    // energy bound below the energy of any schedule at the same bound, and the interrupted
    // schedule's energy above any proven bound there (an independent solve, node-limited).
    let full: ScheduleOptions = SolveOptions {
        threads: Some(1),
        ..SolveOptions::default()
    }
    .into();
    let best = cellc::min_cycle(&cell, &inputs, &full).unwrap();
    assert_eq!(best.status, SolveStatus::Optimal);
    assert!(best.seconds <= s.min_cycle.seconds + 1e-9);
    assert!(s.min_cycle.bound <= best.seconds + 1e-6);
    let limited: ScheduleOptions = SolveOptions {
        threads: Some(1),
        max_nodes: Some(200),
        ..SolveOptions::default()
    }
    .into();
    let at = cellc::solve_at(&cell, &inputs, s.bound, &best, &limited).unwrap();
    assert!(at.check.ok());
    assert!(s.best_bound.is_finite() && s.best_bound <= at.objective + 1e-6);
    assert!(s.objective >= at.best_bound - 1e-6);
}

/// Class 4a: under `--node-limit` the minimum cycle time was printed as such and stored
/// without a status, though it was only the shortest cycle found. Now `results.json` has its
/// status and proven bound, and the table says "at most" unless it is optimal; an independent
/// solve without limits lands between the two.
#[test]
fn a_minimum_cycle_under_a_node_limit_says_what_is_proven() {
    let cell = tmp("nodes.cell");
    // A cell whose minimum-cycle MILP is not solved at the root (one node).
    std::fs::write(&cell, common::gen_cell::given_cell(6, 3, 3, 2, "110% min")).unwrap();
    let out = tmp("nodes-out");
    let (c, d) = (cell.to_str().unwrap(), out.to_str().unwrap());
    let o = run(&["solve", c, "--node-limit", "1", "--out", d]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let r: cellc::report::json::Results =
        serde_json::from_slice(&std::fs::read(out.join("results.json")).unwrap()).unwrap();
    let (found, proven) = (r.cycle.minimum_s.0, r.cycle.minimum_bound_s.0);
    assert!(proven <= found + 1e-9, "{proven} > {found}");
    assert_eq!(
        r.cycle.minimum_status,
        cellc::SolveStatus::Stopped(cellc::Limit::Nodes)
    );
    let table = text(&o.stdout);
    assert!(table.contains("minimum cycle time at most"), "{table}");
    assert!(table.contains("of the shortest cycle found"), "{table}");
    assert!(!table.contains("inf"), "{table}");
    // The true minimum, from the minimum-cycle MILP solved without limits.
    let (model, _) =
        cellc::load_str("n.cell", &std::fs::read_to_string(&cell).unwrap()).expect("lowers");
    let inputs = cellc::Inputs::from_cell(&model, &[], cellc::model::Scaling::None).unwrap();
    let opts: cellc::ScheduleOptions = cellc::SolveOptions {
        threads: Some(1),
        ..Default::default()
    }
    .into();
    let mc = cellc::min_cycle(&model, &inputs, &opts).unwrap();
    assert_eq!(mc.status, cellc::SolveStatus::Optimal);
    assert!(proven <= mc.seconds + 1e-6 && mc.seconds <= found + 1e-6);
    let _ = std::fs::remove_file(&cell);
    let _ = std::fs::remove_dir_all(&out);
}

/// Class 4c: the exact method's exported trajectory ran past the duration asked for (its
/// motion took the solver's tolerance longer), with samples after t_f and the joints moving at
/// t_f. Now the last sample is at t_f exactly, at rest at the end of the path.
#[test]
fn the_exact_trajectory_ends_at_the_duration_asked_for_and_at_rest() {
    let csv = tmp("exact.csv");
    for (op, t) in [("puma.pick", "0.453014"), ("puma.carry", "0.992031")] {
        let o = run(&[
            "trajectory",
            "examples/one-robot.cell",
            "--op",
            op,
            "--duration",
            t,
            "--scaling",
            "exact",
            "-o",
            csv.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let body = std::fs::read_to_string(&csv).unwrap();
        let mut lines = body.lines();
        let head: Vec<&str> = lines.next().unwrap().split(',').collect();
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        let tf: f64 = t.parse().unwrap();
        let last = rows.last().unwrap();
        assert!(
            (last[0] - tf).abs() < 1e-9,
            "{op}: last sample at {} s",
            last[0]
        );
        assert!(rows.iter().all(|r| r[0] <= tf + 1e-9));
        for (k, h) in head.iter().enumerate() {
            if h.starts_with("qd") && !h.starts_with("qdd") {
                assert_eq!(last[k], 0.0, "{op}: {h} at t_f");
            }
        }
    }
    let _ = std::fs::remove_file(&csv);
}

/// Class 5a: the cyclic front ends took a negative movement energy (a schedule with a
/// −950 J movement), a 1e15 J one, and a degree-100 term. Both now refuse each through the
/// one rule of `model::cyclic::energy_fault`, with a position.
#[test]
fn both_cyclic_front_ends_refuse_the_same_energy_functions() {
    let xml = std::fs::read_to_string(root("tests/fixtures/datasets/order.xml")).unwrap();
    let term = r#"<monomial degree="0" coeff="4" />"#;
    assert!(xml.contains(term));
    for (bad, says) in [
        (r#"<monomial degree="0" coeff="-950" />"#, "negative"),
        (
            r#"<monomial degree="0" coeff="1000000000000000" />"#,
            "above the most",
        ),
        (r#"<monomial degree="100" coeff="4" />"#, "degree 100"),
    ] {
        let f = tmp("energy.xml");
        std::fs::write(&f, xml.replace(term, bad)).unwrap();
        let o = run(&["solve", f.to_str().unwrap()]);
        let e = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{bad}: {e}");
        assert!(e.contains(says) && e.contains("energy.xml:"), "{bad}: {e}");
        let _ = std::fs::remove_file(&f);
    }
    // The same movement in a cyclic `.cell`.
    let cell = run(&["import", "tests/fixtures/datasets/order.xml"]);
    let cell = text(&cell.stdout);
    let line = cell
        .lines()
        .find(|l| l.contains("4 J"))
        .expect("the movement with a constant term");
    // (1e15 J is beyond the units' range of a `.cell` already.)
    for (bad, says) in [(" - 950 J", "negative"), (" + 1e15 J", "1e15")] {
        let mutant = cell.replacen(line, &line.replace(" + 4 J", bad), 1);
        assert_ne!(mutant, cell, "{line}");
        let f = tmp("energy.cell");
        std::fs::write(&f, mutant).unwrap();
        let o = run(&["check", f.to_str().unwrap()]);
        let e = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{bad}: {e}");
        assert!(e.contains(says) && e.contains("energy.cell:"), "{bad}: {e}");
        let _ = std::fs::remove_file(&f);
    }
}

/// Class 5b: `import` renamed a valid identifier: robot `R_x` became `R_x_2` because an
/// earlier robot `R x` was made into `R_x` first, so one name meant two robots.
#[test]
fn import_keeps_every_name_that_is_already_an_identifier() {
    let xml = std::fs::read_to_string(root("tests/fixtures/datasets/collision.xml")).unwrap();
    let xml = xml
        .replacen("<name>a</name>", "<name>R x</name>", 1)
        .replacen("<name>b</name>", "<name>R_x</name>", 1);
    let f = tmp("names.xml");
    std::fs::write(&f, xml).unwrap();
    let o = run(&["import", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let cell = text(&o.stdout);
    let robots: Vec<&str> = cell
        .lines()
        .filter_map(|l| l.strip_prefix("robot "))
        .filter_map(|l| l.split(':').next())
        .collect();
    assert_eq!(robots, ["R_x_2", "R_x"], "{cell}");
    let _ = std::fs::remove_file(&f);
}

/// Class 6: `--cycle 1e20s` gave "no schedule (error)" where the file refused the same value;
/// `--threads auto`, documented, was refused. Now the command line, the file and a
/// percentage of the minimum share one range, and `auto` is taken.
#[test]
fn the_command_line_and_the_file_share_their_ranges() {
    let o = run(&["solve", "examples/two-robots.cell", "--cycle", "1e20s"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("at most 1e6 s"));
    let o = run(&["solve", "examples/two-robots.cell", "--cycle", "1e9%min"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let t = std::fs::read_to_string(root("examples/two-robots.cell")).unwrap();
    let f = tmp("long-cycle.cell");
    std::fs::write(&f, t.replacen("cycle <= 110% min", "cycle <= 2000000 s", 1)).unwrap();
    let o = run(&["check", f.to_str().unwrap()]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("long-cycle.cell:5:") && e.contains("at most 1e6 s"),
        "{e}"
    );
    let _ = std::fs::remove_file(&f);
    let xml = std::fs::read_to_string(root("tests/fixtures/datasets/order.xml")).unwrap();
    let cycle = xml.find("<production-cycle-time>").expect("a cycle time");
    let end = cycle + xml[cycle..].find("</").unwrap();
    let long = format!(
        "{}<production-cycle-time>100000000000000000000{}",
        &xml[..cycle],
        &xml[end..]
    );
    let f = tmp("long-cycle.xml");
    std::fs::write(&f, long).unwrap();
    let o = run(&["solve", f.to_str().unwrap()]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("long-cycle.xml:") && e.contains("production cycle time"),
        "{e}"
    );
    let _ = std::fs::remove_file(&f);
    // A power beyond the units' range is refused with its position; a longest duration of
    // 1e20 s (no activity outlasts the 8-s period) solves as the instance itself does.
    let f = tmp("power.xml");
    std::fs::write(
        &f,
        xml.replacen(
            r#"input_power="200""#,
            r#"input_power="1000000000000000""#,
            1,
        ),
    )
    .unwrap();
    let o = run(&["solve", f.to_str().unwrap()]);
    let e = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("power.xml:") && e.contains("above the most"),
        "{e}"
    );
    let energy = |x: &str| {
        std::fs::write(&f, x).unwrap();
        let o = run(&["solve", f.to_str().unwrap(), "--json"]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["instances"][0]["energy_J"].as_f64().expect("an energy")
    };
    let long = xml.replacen(
        "<max-duration>30</max-duration>",
        "<max-duration>100000000000000000000</max-duration>",
        1,
    );
    assert_ne!(long, xml);
    assert!((energy(&long) - energy(&xml)).abs() < 1e-6);
    let _ = std::fs::remove_file(&f);
    // `check` reads a dataset as the dataset it is (it was read as a `.cell`: an error at 1:1).
    let o = run(&["check", "tests/fixtures/datasets/order.xml"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("is valid"));
    let o = run(&["solve", "examples/two-robots.cell", "--threads", "auto"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
}

/// The seeds of a fuzz target, sorted.
fn seeds(target: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root(&format!("fuzz/corpus-seeds/{target}")))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    v.sort();
    v
}

/// The deterministic replay of the `cyclic` fuzz target: mutants of its seeds lower or are
/// refused with a positioned diagnostic; every third that lowers gets a bounded solve whose
/// schedule must be finite, not negative and checked.
#[test]
fn replay_of_mutated_cyclic_cells_ends_in_a_result_or_a_positioned_diagnostic() {
    use common::replay::{cyclic_front, cyclic_pipeline, mutants};
    let (mut cases, mut lowered, mut solved) = (0, 0, 0);
    let mut failures = Vec::new();
    for path in seeds("cyclic") {
        let t = std::fs::read_to_string(&path).unwrap();
        let name = path.to_string_lossy().into_owned();
        for (k, (what, mutant)) in mutants(&t, 60).into_iter().enumerate() {
            cases += 1;
            let r = std::panic::catch_unwind(|| {
                let cell = cyclic_front(&name, &mutant)?;
                if let Some(c) = &cell
                    && k % 3 == 0
                {
                    cyclic_pipeline(c)?;
                    return Ok((true, true));
                }
                Ok::<_, String>((cell.is_some(), false))
            });
            match r {
                Ok(Ok((l, s))) => {
                    lowered += usize::from(l);
                    solved += usize::from(s);
                }
                Ok(Err(e)) => failures.push(format!("{name}: {what}: {e}")),
                Err(_) => failures.push(format!("{name}: {what}: panicked")),
            }
        }
    }
    eprintln!("cyclic replay: {cases} cases, {lowered} lowered, {solved} solved");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        cases > 200 && lowered > 15 && solved > 3,
        "{cases}/{lowered}/{solved}"
    );
}

/// The deterministic replay of the `dataset` fuzz target: mutants of its seeds (numbers in
/// attributes too, deleted tags) parse or are refused with a position; what parses writes
/// cyclic cells that read back as the instances.
#[test]
fn replay_of_mutated_datasets_ends_in_a_result_or_a_positioned_diagnostic() {
    use common::replay::{cyclic_pipeline, dataset_front, xml_mutants};
    let (mut cases, mut parsed) = (0, 0);
    let mut failures = Vec::new();
    for path in seeds("dataset") {
        let t = std::fs::read_to_string(&path).unwrap();
        let name = path.to_string_lossy().into_owned();
        let small = t.len() < 10_000;
        for (k, (what, mutant)) in xml_mutants(&t, 120).into_iter().enumerate() {
            cases += 1;
            let r = std::panic::catch_unwind(|| {
                let cells = dataset_front(&name, &mutant, 3)?;
                if small
                    && k % 4 == 0
                    && let Some(c) = cells.first()
                {
                    cyclic_pipeline(c)?;
                }
                Ok::<_, String>(!cells.is_empty())
            });
            match r {
                Ok(Ok(p)) => parsed += usize::from(p),
                Ok(Err(e)) => failures.push(format!("{name}: {what}: {e}")),
                Err(_) => failures.push(format!("{name}: {what}: panicked")),
            }
        }
    }
    eprintln!("dataset replay: {cases} cases, {parsed} parsed");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(cases > 150 && parsed > 15, "{cases}/{parsed}");
}
