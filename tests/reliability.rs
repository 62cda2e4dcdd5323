//! Reliability (issue 14): no input or environment crashes cellc, nothing asked for is lost,
//! every number printed is finite. Each test is one class of failure, run through the built
//! binary where the environment (pipes, disks, signals) is the point, in process otherwise.

mod common {
    pub mod cli;
    pub mod gen_cell;
    pub mod replay;
}

use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::time::Duration;

use cellc::SolveStatus;
use cellc::report::json::Results;
use common::cli::{cellc, kill, no_panic, root, stderr, tmp};

/// Runs `args` with stdout a pipe whose reader is closed before cellc writes.
fn closed_stdout(args: &[&str]) -> Output {
    let mut child = cellc()
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn cellc");
    drop(child.stdout.take());
    child.wait_with_output().expect("wait")
}

#[test]
fn a_closed_stdout_ends_every_printing_command_quietly() {
    let one = "examples/one-robot.cell";
    let given = "tests/cells/press-given.cell";
    let runs: [&[&str]; 11] = [
        &["--help"],
        &["help", "solve"],
        &["energy", one, "--csv", "--n-t", "200"],
        &["energy", one, "--n-t", "200"],
        &["energy", one, "--json", "--n-t", "200"],
        &["check", one, given],
        &["fmt", given],
        &["compile", given],
        &["solve", given],
        &["solve", given, "--json"],
        &["trajectory", one, "--op", "puma.reach"],
    ];
    for args in runs {
        let o = closed_stdout(args);
        no_panic(&o);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).is_empty(), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn a_full_disk_on_stdout_is_an_error_with_exit_1() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        eprintln!("note: no /dev/full on this system; skipped");
        return;
    };
    // `--help` and `--version` too: clap's own exit ignored the error and exited 0.
    let runs: [&[&str]; 7] = [
        &["fmt", "tests/cells/press-given.cell"],
        &["check", "tests/cells/press-given.cell"],
        &["solve", "tests/cells/press-given.cell", "--json"],
        &["--help"],
        &["solve", "--help"],
        &["help", "sweep"],
        &["--version"],
    ];
    for args in runs {
        let o = cellc()
            .args(args)
            .stdout(full.try_clone().unwrap())
            .output()
            .unwrap();
        no_panic(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("cannot write to stdout"),
            "{}",
            stderr(&o)
        );
    }
}

#[test]
fn solver_flags_outside_the_files_ranges_are_usage_errors() {
    let given = "tests/cells/press-given.cell";
    for flag in [
        ["--threads", "100000"],
        ["--threads", "0"],
        ["--time-limit", "-1"],
        ["--time-limit=-1", "--gap=-0.5"],
        ["--time-limit", "0"],
        ["--time-limit", "nan"],
        ["--time-limit", "inf"],
        ["--gap", "-1"],
        ["--gap", "NaN"],
    ] {
        for cmd in ["solve", "sweep", "compile"] {
            let o = cellc().args([cmd, given]).args(flag).output().unwrap();
            no_panic(&o);
            assert_eq!(o.status.code(), Some(2), "{cmd} {flag:?}: {}", stderr(&o));
            let name = flag[0].split('=').next().unwrap();
            assert!(stderr(&o).contains(name), "{}", stderr(&o));
        }
    }
    // The largest the file allows is allowed on the command line too.
    let o = cellc()
        .args(["solve", given, "--threads", "1024", "--gap", "0.001"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn a_sweep_with_too_many_bounds_says_the_bound() {
    for step in ["1e-12%", "0.0001%"] {
        let o = cellc()
            .args(["sweep", "tests/cells/press-given.cell", "--step", step])
            .output()
            .unwrap();
        no_panic(&o);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("at most 1000"), "{}", stderr(&o));
    }
}

#[test]
fn an_unusable_out_is_found_before_any_work() {
    // too-short.cell fails in the solve (its bound is below the minimum): with a bad `--out`
    // the error must be about `--out`, found first.
    let file = tmp("a-file");
    std::fs::write(&file, "not a directory").unwrap();
    let foreign = tmp("foreign");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("notes.txt"), "mine").unwrap();
    for out in [&file, &foreign] {
        let o = cellc()
            .args(["solve", "tests/cells/too-short.cell", "--out"])
            .arg(out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(stderr(&o).contains("cannot use `--out"), "{}", stderr(&o));
    }
    assert_eq!(std::fs::read(foreign.join("notes.txt")).unwrap(), b"mine");
    // Output files too: a missing directory or a directory, found before the DP or the solve
    // (too-short.cell would fail in the solve; one-robot's energy takes seconds).
    let missing = tmp("no-such-dir").join("x.out");
    let runs: [(&str, &[&str], &PathBuf); 4] = [
        ("tests/cells/too-short.cell", &["compile", "-o"], &missing),
        ("examples/one-robot.cell", &["energy", "--plot"], &foreign),
        (
            "examples/one-robot.cell",
            &["trajectory", "--op", "puma.reach", "-o"],
            &missing,
        ),
        (
            "examples/one-robot.cell",
            &["study", "--op", "puma.reach", "--plot"],
            &missing,
        ),
    ];
    for (cell, args, out) in runs {
        let o = cellc().args(args).arg(out).arg(cell).output().unwrap();
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("cannot write"),
            "{args:?}: {}",
            stderr(&o)
        );
    }
    let _ = std::fs::remove_file(&file);
    let _ = std::fs::remove_dir_all(&foreign);
}

#[test]
fn an_out_directory_holds_one_runs_files_and_its_manifest() {
    let d = tmp("two-runs");
    let run = |file: &str| {
        let o = cellc()
            .args(["solve", file, "--out"])
            .arg(&d)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
    };
    run("examples/one-robot.cell");
    assert!(d.join("trajectory-puma.reach.csv").exists());
    run("tests/cells/press-given.cell");
    let mut names: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    // The second run has no motions: no trajectory of the first run is left.
    assert_eq!(
        names,
        [
            "cellc-manifest.json",
            "gantt.svg",
            "model.lp",
            "results.json"
        ]
    );
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("cellc-manifest.json")).unwrap()).unwrap();
    assert_eq!(m["input"], "tests/cells/press-given.cell");
    assert_eq!(m["status"], "complete");
    let _ = std::fs::remove_dir_all(&d);
}

/// A cell whose energy solve takes far longer than its minimum-cycle solve (0.3 s here, the
/// proof of the energy optimum tens of seconds).
fn slow_cell(name: &str) -> PathBuf {
    let p = tmp(&format!("slow-{name}.cell"));
    std::fs::write(&p, common::gen_cell::given_cell(5, 3, 3, 3, "110% min")).unwrap();
    p
}

#[test]
fn sigint_and_sigterm_during_a_solve_keep_the_incumbent_with_its_gap() {
    let cell = slow_cell("signal");
    for (signal, code) in [("-INT", 130), ("-TERM", 143)] {
        let d = tmp(&format!("interrupted{signal}"));
        // The signal must come during the energy solve (after 0.3 s unloaded); on a loaded
        // machine it may come before the first schedule (exit with the code and no schedule,
        // also right): then again, later.
        let mut o = None;
        for delay in [3, 8, 15] {
            let child = cellc()
                .arg("solve")
                .arg(&cell)
                .args(["--json", "--out"])
                .arg(&d)
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            std::thread::sleep(Duration::from_secs(delay));
            kill(child.id(), signal);
            let out = child.wait_with_output().unwrap();
            no_panic(&out);
            let early = stderr(&out).contains("before any schedule was found");
            if early {
                assert_eq!(out.status.code(), Some(code), "{}", stderr(&out));
                assert!(!d.exists(), "no schedule, no directory");
            }
            o = Some(out);
            if !early {
                break;
            }
        }
        let o = o.unwrap();
        no_panic(&o);
        assert_eq!(o.status.code(), Some(code), "{}", stderr(&o));
        assert!(stderr(&o).contains("interrupted by SIG"), "{}", stderr(&o));
        let r: Results = serde_json::from_slice(&o.stdout).expect("results on stdout");
        assert_eq!(
            r.solver.status,
            SolveStatus::Stopped(cellc::Limit::Interrupt)
        );
        let gap = r.solver.gap.0;
        assert!(gap.is_finite() && gap > 0.0, "gap {gap}");
        // The incumbent is a checked schedule, and the same one is in the directory.
        assert!(r.check.ok, "{:?}", r.check);
        let written: Results =
            serde_json::from_slice(&std::fs::read(d.join("results.json")).unwrap()).unwrap();
        assert_eq!(written.energy.total_j.0, r.energy.total_j.0);
        let m: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join("cellc-manifest.json")).unwrap()).unwrap();
        assert_eq!(m["status"], "interrupted");
        let _ = std::fs::remove_dir_all(&d);
    }
    let _ = std::fs::remove_file(&cell);
}

#[test]
fn the_time_limit_bounds_the_whole_run() {
    // Three solves (minimum cycle 0.3 s, energy, baseline 0.3 s); with 2 s for each, the run
    // took 2.7 s.
    let cell = slow_cell("limit");
    let t = std::time::Instant::now();
    let o = cellc()
        .arg("solve")
        .arg(&cell)
        .args(["--json", "--time-limit", "2"])
        .output()
        .unwrap();
    let wall = t.elapsed().as_secs_f64();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: Results = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r.solver.status, SolveStatus::Stopped(cellc::Limit::Time));
    assert!(wall < 2.45, "a 2 s limit took {wall:.2} s");
    let _ = std::fs::remove_file(&cell);
}

/// The rendered diagnostics of a cell that must not lower, checked to carry a position.
fn rejected(name: &str, text: &str) -> String {
    match cellc::load_str(name, text) {
        Ok(_) => panic!("{name} lowered:\n{text}"),
        Err(f) => {
            let diags = f.diagnostics();
            assert!(
                diags.iter().any(|d| d.primary.is_some()),
                "{name}: no positioned diagnostic"
            );
            cellc::render_diagnostics(&f.sources, &diags)
        }
    }
}

fn press_with(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(root("tests/cells/press-given.cell")).unwrap();
    assert!(text.contains(from), "{from}");
    text.replacen(from, to, 1)
}

#[test]
fn every_quantity_is_finite_and_in_range_after_unit_conversion() {
    for (value, says) in [
        ("1e308 h", "inf in SI units"),
        ("1e-300 ms", "in SI units, out of range"),
        ("1e11 h", "3.6e14 in SI units"),
    ] {
        let text = press_with("for 1 s .. 4 s", &format!("for 1 s .. {value}"));
        let r = rejected("si.cell", &text);
        assert!(r.contains(says), "{value}: {r}");
        assert!(r.contains("si.cell:25:"), "{r}");
    }
    // A unit whose factor overflows.
    let r = rejected(
        "unit.cell",
        &press_with(
            "for 1 s .. 4 s",
            "for 1 s .. 4 h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9*h^9",
        ),
    );
    assert!(r.contains("outside 1e-100..1e100"), "{r}");
    // A coefficient that overflows in SI (kJ * 1e308).
    let r = rejected(
        "coef.cell",
        &press_with("200 J*s * d^-1", "1e308 kJ*s * d^-1"),
    );
    assert!(r.contains("inf in SI units"), "{r}");
}

#[test]
fn negative_given_energies_are_rejected() {
    let r = rejected("table.cell", &press_with("3 s: 35 J", "3 s: -35 J"));
    assert!(r.contains("table.cell:26:"), "{r}");
    // c/d - k d²: negative for long durations (200/4 - 20*16 < 0), fine at 1 s.
    let r = rejected(
        "poly.cell",
        &press_with(
            "+ 2 J/s^2 * d^2 for 1 s .. 4 s",
            "- 20 J/s^2 * d^2 for 1 s .. 4 s",
        ),
    );
    assert!(r.contains("finite and >= 0 J"), "{r}");
    assert!(r.contains("poly.cell:25:"), "{r}");
}

#[test]
fn a_tiny_controller_period_is_bounded_with_the_bound_in_the_message() {
    let r = rejected(
        "period.cell",
        &press_with(
            "pwl_tolerance 0.1%",
            "pwl_tolerance 0.1%\n    controller_period 1e-9 s",
        ),
    );
    assert!(r.contains("at least 0.1 ms"), "{r}");
    let o = cellc()
        .args([
            "trajectory",
            "examples/one-robot.cell",
            "--op",
            "puma.reach",
            "--rate",
            "1ns",
        ])
        .output()
        .unwrap();
    // `1ns` is no unit of --rate; `0.00000001s` is one, below the bound.
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = cellc()
        .args([
            "trajectory",
            "examples/one-robot.cell",
            "--op",
            "puma.reach",
            "--rate",
            "1e-8s",
        ])
        .output()
        .unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("at least 0.1 ms"), "{}", stderr(&o));
}

#[test]
fn endless_files_are_read_up_to_a_bound() {
    if !std::path::Path::new("/dev/zero").exists() {
        eprintln!("note: no /dev/zero; skipped");
        return;
    }
    // As the cell, as an include, as a samples CSV.
    let o = cellc().args(["check", "/dev/zero"]).output().unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("larger than 64 MiB"), "{}", stderr(&o));
    let r = rejected(
        "inc.cell",
        "cell \"x\" {}\nrobot a: puma560\ninclude \"/dev/zero\"\n",
    );
    assert!(
        r.contains("larger than 64 MiB") && r.contains("inc.cell:3:9"),
        "{r}"
    );
    let dir = tmp("zero-csv");
    std::fs::create_dir_all(&dir).unwrap();
    let cell = dir.join("z.cell");
    std::fs::write(
        &cell,
        "cell \"z\" {}\nrobot a: puma560\ntask a.t {\n    move m from \"/dev/zero\" time ms joints deg\n}\n",
    )
    .unwrap();
    let o = cellc().arg("energy").arg(&cell).output().unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("larger than 64 MiB"), "{}", stderr(&o));
    // As a dataset (`solve FILE.xml` read it whole, without end).
    let xml = dir.join("zero.xml");
    std::os::unix::fs::symlink("/dev/zero", &xml).unwrap();
    for cmd in ["solve", "import"] {
        let o = cellc().arg(cmd).arg(&xml).output().unwrap();
        no_panic(&o);
        assert_eq!(o.status.code(), Some(1), "{cmd}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("larger than 64 MiB"),
            "{cmd}: {}",
            stderr(&o)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sampled_motions_beyond_the_joint_limits_are_rejected() {
    // The example's carry motion, its time axis compressed twice: speeds ×2, accelerations ×4.
    let text = std::fs::read_to_string(root("examples/traj/puma-carry.csv")).unwrap();
    let fast: String = text
        .lines()
        .map(|l| match l.split_once(',') {
            Some((t, rest)) if t.parse::<f64>().is_ok() => {
                format!("{},{rest}\n", t.parse::<f64>().unwrap() / 2.0)
            }
            _ => format!("{l}\n"),
        })
        .collect();
    let dir = tmp("fast-csv");
    std::fs::create_dir_all(dir.join("traj")).unwrap();
    std::fs::write(dir.join("traj/puma-carry.csv"), fast).unwrap();
    let cell = std::fs::read_to_string(root("examples/sampled-move.cell")).unwrap();
    std::fs::write(dir.join("s.cell"), cell).unwrap();
    let o = cellc()
        .args(["energy", "--op", "puma.carry", "--n-t", "100"])
        .arg(dir.join("s.cell"))
        .output()
        .unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("beyond the limit"), "{}", stderr(&o));
    // The example itself is within them.
    let o = cellc()
        .args([
            "energy",
            "examples/sampled-move.cell",
            "--op",
            "puma.carry",
            "--n-t",
            "100",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_nan_power_stays_nan_and_is_not_zero_watts() {
    use cellc::model::Regeneration;
    for r in [Regeneration::Bus, Regeneration::None] {
        assert!(cellc::total_power(&[1.0, f64::NAN], r).is_nan(), "{r:?}");
        assert_eq!(cellc::total_power(&[-1.0, -2.0], r), 0.0);
    }
}

#[test]
fn a_negative_urdf_mass_is_rejected_not_taken_as_zero() {
    let urdf = std::fs::read_to_string(root("tests/fixtures/dynamics/pendulum.urdf")).unwrap();
    assert!(urdf.contains("<mass value=\"2\"/>"));
    let dir = tmp("urdf-mass");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("p.urdf"),
        urdf.replace("<mass value=\"2\"/>", "<mass value=\"-2\"/>"),
    )
    .unwrap();
    std::fs::write(
        dir.join("p.cell"),
        "cell \"p\" {}\nrobot p: urdf \"p.urdf\" from \"base_link\" to \"tcp\"\n",
    )
    .unwrap();
    std::fs::write(dir.join("m.csv"), "0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n").unwrap();
    let o = cellc()
        .arg("dynamics")
        .arg(dir.join("p.cell"))
        .arg("--input")
        .arg(dir.join("m.csv"))
        .output()
        .unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("link mass"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

const ONE_OF_EACH: &str = "cell \"one\" {}\nrobot a: puma560\nzone z\n\
    task a.t { op o energy 100 J*s * d^-1 for 1 s .. 2 s in z }\n";

#[test]
fn control_characters_never_reach_the_terminal_or_the_svg() {
    let r = rejected(
        "ctl.cell",
        "cell \"red\u{1b}[31m\u{7}\" {}\nrobot a: puma560\n",
    );
    assert!(
        r.contains("control character '\\u{1b}'") && r.contains("ctl.cell:1:6"),
        "{r}"
    );
    let r = rejected(
        "ctl.cell",
        "cell \"x\" {}\nrobot a: puma560\ntask a.t {\n    move m from \"a\u{8}.csv\" time ms joints deg\n}\n",
    );
    assert!(r.contains("control character"), "{r}");
    // What reaches a drawing is escaped whatever its source.
    let (mut cell, _) = cellc::load_str("one.cell", ONE_OF_EACH).unwrap();
    cell.name = "a\u{1b}[31m<b>&\u{0}".into();
    let svg = cellc::report::gantt::gantt_svg(&cell, &[0.0], &[1.0], 1.0, 1.0, &cell.name.clone());
    assert!(!svg.chars().any(|c| c.is_control() && c != '\n'), "{svg}");
    assert!(svg.contains("&lt;b&gt;&amp;"), "{svg}");
}

#[test]
fn solver_noise_below_zero_is_reported_as_zero() {
    use cellc::report::solver_time;
    assert_eq!(solver_time(-1e-9).to_bits(), 0.0f64.to_bits());
    assert_eq!(solver_time(-0.0).to_bits(), 0.0f64.to_bits());
    assert_eq!(solver_time(-0.5), -0.5);
    assert_eq!(solver_time(2.5), 2.5);
}

#[test]
fn counts_of_one_are_singular() {
    let dir = tmp("one");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("one.cell"), ONE_OF_EACH).unwrap();
    let o = cellc()
        .arg("solve")
        .arg(dir.join("one.cell"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("1 robot, 1 operation, 1 zone;"), "{text}");
    assert!(
        text.contains("(0 precedences, 0 zone/task pairs)"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The `.cell` files the replay mutates: the examples, the test cells and the fixtures.
fn corpus_files() -> Vec<PathBuf> {
    let mut files = Vec::new();
    for dir in [
        "examples",
        "tests/cells",
        "tests/fixtures/valid",
        "tests/fixtures/warning",
        "tests/fixtures/invalid",
    ] {
        let Ok(entries) = std::fs::read_dir(root(dir)) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "cell") {
                files.push(p);
            }
        }
    }
    files.sort();
    files
}

/// The deterministic replay of the fuzz targets over a generated corpus: mutants of every
/// example, test cell and fixture (numbers set to 0, negative, 1e308, 1e-300 and NaN; tokens
/// deleted and duplicated; truncations). Every case lowers or is rejected with a positioned
/// diagnostic, never panics, and takes a bounded time; a sample of those that lower runs a
/// bounded energy and solve, whose JSON must be finite.
#[test]
fn replay_of_mutated_cells_ends_in_a_result_or_a_positioned_diagnostic() {
    use common::replay::{Front, front, mutants, pipeline};
    let files = corpus_files();
    assert!(files.len() >= 20, "corpus of {} files", files.len());
    let (mut cases, mut lowered, mut piped) = (0, 0, 0);
    let mut failures = Vec::new();
    for path in &files {
        // A fixture that is not UTF-8 on purpose is replayed as far as it decodes.
        let text = String::from_utf8_lossy(&std::fs::read(path).unwrap()).into_owned();
        let name = path.to_string_lossy().into_owned();
        for (k, (what, mutant)) in mutants(&text, 60).into_iter().enumerate() {
            cases += 1;
            let t = std::time::Instant::now();
            let run = std::panic::catch_unwind(|| {
                let r = front(&name, &mutant)?;
                let lowered = matches!(r, Front::Cell(_));
                if let Front::Cell(cell) = &r
                    && k % 9 == 0
                {
                    pipeline(cell)?;
                    return Ok((lowered, true));
                }
                Ok::<_, String>((lowered, false))
            });
            let secs = t.elapsed().as_secs_f64();
            match run {
                Ok(Ok((l, p))) => {
                    lowered += usize::from(l);
                    piped += usize::from(p);
                }
                Ok(Err(e)) => failures.push(format!("{name}: {what}: {e}")),
                Err(_) => failures.push(format!("{name}: {what}: panicked")),
            }
            if secs > 10.0 {
                failures.push(format!("{name}: {what}: took {secs:.1} s"));
            }
        }
    }
    eprintln!("replay: {cases} cases, {lowered} lowered, {piped} through energy and solve");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(
        cases > 1000 && lowered > 100 && piped > 20,
        "{cases} / {lowered} / {piped}"
    );
}

#[test]
fn the_files_grid_ranges_are_the_dps() {
    use cellc::DpModel;
    let base = cellc::model::DpGrid::default();
    let cases: Vec<(&str, String, cellc::model::DpGrid)> = {
        let mut v = Vec::new();
        for n in [0usize, 1, 2, 10_000, 10_001, 100_000, 100_001] {
            v.push((
                "n_tau",
                n.to_string(),
                cellc::model::DpGrid {
                    n_tau: n,
                    n_nu: 2,
                    n_t: 2,
                    ..base
                },
            ));
            v.push((
                "n_nu",
                n.to_string(),
                cellc::model::DpGrid {
                    n_nu: n,
                    n_tau: 2,
                    n_t: 2,
                    ..base
                },
            ));
        }
        for n in [1usize, 2, 1_000_000, 1_000_001] {
            v.push((
                "n_t",
                n.to_string(),
                cellc::model::DpGrid {
                    n_t: n,
                    n_tau: 2,
                    n_nu: 2,
                    ..base
                },
            ));
        }
        for x in [0.5, 1.0, 1.0001, 1000.0, 1000.5] {
            v.push((
                "stretch",
                x.to_string(),
                cellc::model::DpGrid { stretch: x, ..base },
            ));
        }
        for n in [8usize, 9] {
            v.push((
                "refine",
                n.to_string(),
                cellc::model::DpGrid { refine: n, ..base },
            ));
        }
        // The work bound: 1000 · 1000² · 1000 = 1e12 is allowed, 1001 · 1000² · 1000 not.
        for n in [1000usize, 1001] {
            let g = cellc::model::DpGrid {
                n_tau: n,
                n_nu: 1000,
                n_t: 1000,
                ..base
            };
            v.push(("work", format!("{n}"), g));
        }
        v
    };
    for (key, value, grid) in cases {
        let block = if key == "work" {
            format!("n_tau {value}\n        n_nu 1000\n        n_t 1000")
        } else {
            let mut b = format!("{key} {value}");
            for (k, d) in [
                ("n_tau", grid.n_tau),
                ("n_nu", grid.n_nu),
                ("n_t", grid.n_t),
            ] {
                if k != key {
                    b.push_str(&format!("\n        {k} {d}"));
                }
            }
            b
        };
        let text =
            format!("cell \"g\" {{\n    dp {{\n        {block}\n    }}\n}}\nrobot a: puma560\n");
        let file = cellc::load_str("g.cell", &text);
        let dp = DpModel::check_grid(&grid);
        assert_eq!(
            file.is_ok(),
            dp.is_ok(),
            "{key} {value}: the file says {}, the DP {:?}",
            match &file {
                Ok(_) => "fine".to_string(),
                Err(f) => cellc::render_diagnostics(&f.sources, &f.diagnostics()),
            },
            dp
        );
        if let Err(f) = file {
            assert!(
                f.diagnostics().iter().all(|d| d.primary.is_some()),
                "{key} {value}"
            );
        }
    }
}

/// Same input and options: the same LP and results.json byte for byte, run after run and at
/// any thread count. The generated cell has equally good schedules (gap 0, different orders,
/// the same energy) between which HiGHS's multi-threaded search chose by the thread count
/// before each HiGHS solve ran on one thread; a sweep's bounds solved side by side give the
/// sweep of one thread.
#[test]
fn lp_and_json_are_byte_identical_across_runs_and_threads() {
    let generated = tmp("repro.cell");
    std::fs::write(
        &generated,
        common::gen_cell::given_cell(3, 3, 3, 3, "110% min"),
    )
    .unwrap();
    // The DP cell (2.8 s a solve in the debug build) with fewer runs.
    let cells: [(PathBuf, &[&str], usize); 3] = [
        (root("tests/cells/press-given.cell"), &["1", "2", "4"], 1),
        (root("examples/two-robots.cell"), &["1", "4"], 0),
        (generated.clone(), &["1", "2", "4"], 1),
    ];
    for (cell, thread_counts, reps) in &cells {
        let run = |args: &[&str], threads: &str| {
            let o = cellc()
                .args(args)
                .arg(cell)
                .args(["--threads", threads])
                .output()
                .unwrap();
            assert!(o.status.success(), "{}", stderr(&o));
            o.stdout
        };
        let lp = run(&["compile"], "1");
        assert!(lp.len() > 1000);
        let json = run(&["solve", "--json"], "1");
        let r: Results = serde_json::from_slice(&json).unwrap();
        assert_eq!(r.solver.status, SolveStatus::Optimal, "{}", cell.display());
        for &threads in *thread_counts {
            for _ in 0..=*reps {
                assert!(
                    run(&["solve", "--json"], threads) == json,
                    "{}: results.json differs at {threads} threads",
                    cell.display()
                );
            }
            assert!(
                run(&["compile"], threads) == lp,
                "{}: the LP differs with {threads} threads",
                cell.display()
            );
        }
    }
    let sweep = |threads: &str| {
        let o = cellc()
            .args(["sweep", "--json", "--step", "10%", "--to", "130%"])
            .arg(&generated)
            .args(["--threads", threads])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        o.stdout
    };
    let one = sweep("1");
    assert!(one.len() > 500);
    assert!(sweep("2") == one, "the sweep differs at 2 threads");
    let _ = std::fs::remove_file(&generated);
}

#[test]
fn a_robot_without_motions_draws_its_holding_power_when_idle() {
    let text = "cell \"idle\" {\n    cycle <= 10 s\n}\nrobot a: puma560 {\n    home [0, 45, -135, 0, 30, 0] deg\n}\n\
        task a.t { op o energy 100 J for 1 s .. 1 s }\n";
    let dir = tmp("idle");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("idle.cell"), text).unwrap();
    let o = cellc()
        .args(["solve", "--json"])
        .arg(dir.join("idle.cell"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let r: Results = serde_json::from_slice(&o.stdout).unwrap();
    // The gravity torques at home through the motor model (eq. 7 at rest), computed here.
    let (cell, _) = cellc::load_str("idle.cell", text).unwrap();
    let robot = &cell.robots[0];
    let m = cellc::RobotModel::from_robot(robot).unwrap();
    let mut d = cellc::Data::new(&m);
    let p = cellc::holding_power(&m, &mut d, robot.home.as_ref().unwrap());
    assert!(p > 1.0, "holding power {p} W");
    // 9 s idle of the 10 s cycle.
    let idle = r.energy.idle_j.0;
    assert!(
        (idle - 9.0 * p).abs() < 1e-6 * idle.max(1.0),
        "idle {idle} J, expected {} J",
        9.0 * p
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn rounding_dominated_samples_are_warned_about() {
    // The example's carry motion (4 decimals of a degree) rewritten with 2.
    let text = std::fs::read_to_string(root("examples/traj/puma-carry.csv")).unwrap();
    let rounded: String = text
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            if f[0].parse::<f64>().is_err() {
                return format!("{l}\n");
            }
            let q: Vec<String> = f[1..]
                .iter()
                .map(|v| format!("{:.2}", v.parse::<f64>().unwrap()))
                .collect();
            format!("{},{}\n", f[0], q.join(","))
        })
        .collect();
    let dir = tmp("rounded");
    std::fs::create_dir_all(dir.join("traj")).unwrap();
    std::fs::write(dir.join("traj/puma-carry.csv"), rounded).unwrap();
    let cell = std::fs::read_to_string(root("examples/sampled-move.cell")).unwrap();
    std::fs::write(dir.join("s.cell"), cell).unwrap();
    let o = cellc()
        .arg("check")
        .arg(dir.join("s.cell"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("are rounded to 0.01"), "{}", stderr(&o));
    assert!(stderr(&o).contains("s.cell:20:5"), "{}", stderr(&o));
    // The example as it is: no warning.
    let o = cellc()
        .args(["check", "examples/sampled-move.cell"])
        .output()
        .unwrap();
    assert!(
        o.status.success() && stderr(&o).is_empty(),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn at_most_a_hundred_diagnostics_are_shown_then_a_count() {
    let mut text = String::from("cell \"many\" {}\nrobot a: puma560\n");
    for k in 0..300 {
        text.push_str(&format!("task nobody{k}.t {{ hold h 1 s at 1 W }}\n"));
    }
    let r = rejected("many.cell", &text);
    let shown = r.lines().filter(|l| l.starts_with("error")).count();
    assert_eq!(shown, cellc::MAX_DIAGNOSTICS_SHOWN, "{r}");
    assert!(
        r.contains("note: 200 more not shown (200 errors, 0 warnings)"),
        "{r}"
    );
}

// A new round of hostile testing (2026-12-15): what it found, each fixed.

/// Arguments of the command line reach stderr in error messages: a file name, a cycle bound or
/// an operation with an escape sequence must not drive the terminal.
#[test]
fn control_characters_of_the_command_line_never_reach_the_terminal() {
    let esc = "\u{1b}[2J\u{7}\u{9b}";
    let runs: [Vec<String>; 4] = [
        vec!["check".into(), format!("no{esc}such.cell")],
        vec![
            "solve".into(),
            "tests/cells/press-given.cell".into(),
            "--cycle".into(),
            format!("1{esc}"),
        ],
        vec![
            "energy".into(),
            "tests/cells/press-given.cell".into(),
            "--op".into(),
            format!("x{esc}"),
        ],
        vec!["fmt".into(), format!("{esc}.cell")],
    ];
    for args in runs {
        let o = cellc().args(&args).output().unwrap();
        no_panic(&o);
        assert!(matches!(o.status.code(), Some(1 | 2)), "{args:?}");
        let e = stderr(&o);
        assert!(e.contains("error"), "{e}");
        assert!(
            !e.chars().any(|c| c.is_control() && c != '\n' && c != '\t'),
            "{args:?}: {e:?}"
        );
    }
}

/// `--segments 2147483648` on a dataset made the MILP allocate 343 GB and abort (exit 134);
/// `energy --exact --at 1e308` printed an infinite energy. Both are bounded, exit 2, with
/// the bound in the message.
#[test]
fn dataset_segments_and_exact_durations_are_bounded() {
    for n in ["2147483648", "4294967296", "1001", "0"] {
        let o = cellc()
            .args([
                "solve",
                "tests/fixtures/datasets/order.xml",
                "--segments",
                n,
            ])
            .output()
            .unwrap();
        no_panic(&o);
        assert_eq!(o.status.code(), Some(2), "{n}: {}", stderr(&o));
        assert!(stderr(&o).contains("1..1000"), "{}", stderr(&o));
    }
    let grid = ["--n-t", "40", "--n-tau", "12", "--n-nu", "12"];
    for at in ["1e308", "1e20", "10001x"] {
        let at = at.trim_end_matches('x');
        let o = cellc()
            .args(["energy", "examples/one-robot.cell", "--op", "puma.reach"])
            .args(grid)
            .args(["--exact", "--at", at])
            .output()
            .unwrap();
        no_panic(&o);
        assert_eq!(o.status.code(), Some(2), "{at}: {}", stderr(&o));
        assert!(stderr(&o).contains("at most 1e4 × T0"), "{}", stderr(&o));
    }
}

/// Every command `cellc --help` lists, asked with `--help` and with `help CMD`, ends with the
/// exit codes (a command added later is covered too).
#[test]
fn every_listed_command_documents_the_exit_codes() {
    let top = cellc().arg("--help").output().unwrap();
    let text = String::from_utf8_lossy(&top.stdout).into_owned();
    let commands: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .filter(|&c| c != "help")
        .collect();
    assert!(commands.len() >= 11, "{commands:?}");
    let codes = [
        "0 success",
        "1 invalid input",
        "2 bad command line",
        "130/143",
    ];
    for cmd in commands {
        for args in [vec![cmd, "--help"], vec!["help", cmd]] {
            let o = cellc().args(&args).output().unwrap();
            assert_eq!(o.status.code(), Some(0), "{args:?}");
            let help = String::from_utf8_lossy(&o.stdout);
            for code in codes {
                assert!(help.contains(code), "{args:?} lacks `{code}`");
            }
        }
    }
    for code in codes {
        assert!(text.contains(code), "cellc --help lacks `{code}`");
    }
}

/// `--node-limit N` is a work limit: a run stopped by it is the same on every run and at every
/// thread count (unlike a time limit), exits 0 with status `node_limit`, and its schedule and
/// bound bracket the optimum found without the limit.
#[test]
fn a_node_limit_stops_the_same_way_every_time() {
    let cell = tmp("nodes.cell");
    std::fs::write(&cell, common::gen_cell::given_cell(5, 2, 3, 4, "110% min")).unwrap();
    let run = |extra: &[&str]| {
        let o = cellc()
            .args(["solve", "--json", "--cycle", "7.3s"])
            .arg(&cell)
            .args(extra)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{extra:?}: {}", stderr(&o));
        o.stdout
    };
    let limited = run(&["--node-limit", "1"]);
    assert!(run(&["--node-limit", "1", "--threads", "2"]) == limited);
    assert!(run(&["--node-limit", "1"]) == limited);
    let r: Results = serde_json::from_slice(&limited).unwrap();
    let best: Results = serde_json::from_slice(&run(&[])).unwrap();
    assert_eq!(best.solver.status, SolveStatus::Optimal);
    assert_eq!(r.solver.status, SolveStatus::Stopped(cellc::Limit::Nodes));
    let (obj, bound, opt) = (
        r.solver.objective_j.0,
        r.solver.best_bound_j.0,
        best.solver.objective_j.0,
    );
    assert!(
        bound <= opt + 1e-6 && opt <= obj + 1e-6 && obj > bound,
        "{bound} <= {opt} <= {obj}"
    );
    let _ = std::fs::remove_file(&cell);
}

/// An output file (`-o`, `--output`, `--plot`) that is not a regular file was renamed over: a
/// FIFO or a device (as root, `/dev/full` itself) became a regular file and the command exited
/// 0; a symbolic link became a file. Now a FIFO gets the bytes and a link its target's.
#[test]
fn output_files_that_are_not_regular_files_are_written_in_place() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tmp("special");
    std::fs::create_dir_all(&dir).unwrap();
    let given = "tests/cells/press-given.cell";
    let lp = cellc().args(["compile", given]).output().unwrap().stdout;
    assert!(lp.len() > 1000);
    let fifo = dir.join("model.fifo");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || std::fs::read(fifo).unwrap())
        };
        let o = cellc()
            .args(["compile", given, "-o"])
            .arg(&fifo)
            .output()
            .unwrap();
        let still_fifo = std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo();
        assert!(still_fifo, "the FIFO was replaced: {}", stderr(&o));
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert!(reader.join().unwrap() == lp, "the FIFO did not get the LP");
    } else {
        eprintln!("note: no mkfifo; the FIFO case skipped");
    }
    let target = dir.join("real.lp");
    std::fs::write(&target, b"old").unwrap();
    let link = dir.join("link.lp");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = cellc()
        .args(["compile", given, "-o"])
        .arg(&link)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(std::fs::read(&target).unwrap() == lp);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Ctrl-C during the DP (`energy`) ends at once with 130 and no partial output; during a
/// sweep whose bounds run side by side (`--threads 2`), the bounds solved before it are
/// written whole and the run exits 130.
#[test]
fn a_signal_during_energy_or_a_parallel_sweep_loses_nothing_half_written() {
    let child = cellc()
        .args(["energy", "examples/four-robot-cell.cell", "--csv"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(800));
    kill(child.id(), "-INT");
    let o = child.wait_with_output().unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert!(
        o.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    let cell = slow_cell("sweep-signal");
    let child = cellc()
        .args(["sweep", "--json", "--threads", "2", "--step", "10%"])
        .arg(&cell)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(4));
    kill(child.id(), "-INT");
    let o = child.wait_with_output().unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    if !stderr(&o).contains("before any schedule was found") {
        let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("the sweep's JSON");
        let points = doc["points"].as_array().unwrap();
        // Whole points only. Every bound from 100 % of the minimum is feasible for every
        // scaling (the minimum is the same for all), so `infeasible` can only be a scaling
        // the signal stopped before it was solved: the point cut in half that was written.
        for p in points {
            for s in ["dynamic", "linear", "none"] {
                assert!(p["energy_J"][s].as_f64().is_some(), "{p}");
                assert_ne!(p["status"][s], "infeasible", "{p}");
            }
        }
        assert!(points.len() < 6, "the sweep was not interrupted");
    }
    let _ = std::fs::remove_file(&cell);
}

/// A grid within the work bound can still need more memory than the machine has: N_τ = 1,
/// N_ν = 1000, N_t = 10⁶ asked the allocator for 16 GB at once and aborted (exit 134 under a
/// 6 GB limit). Its value layers are now bounded too, from the flags (exit 2) and the file
/// (exit 1, at the `dp` block), and the documented reference grids stay within the bound.
#[test]
fn a_grid_that_would_not_fit_in_memory_is_refused_before_it_runs() {
    let o = cellc()
        .args(["energy", "examples/one-robot.cell", "--op", "puma.carry"])
        .args([
            "--n-tau", "1", "--n-nu", "1000", "--n-t", "1000000", "--refine", "0",
        ])
        .output()
        .unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("at most 4 GiB"), "{}", stderr(&o));
    let r = rejected(
        "memory.cell",
        "cell \"m\" {\n    dp { n_tau 1; n_nu 1000; n_t 1000000 }\n}\nrobot a: puma560\n",
    );
    assert!(
        r.contains("memory.cell:2:5") && r.contains("at most 4 GiB"),
        "{r}"
    );
    use cellc::model::DpGrid;
    for (n_tau, n_nu, n_t) in [(160, 120, 25585), (240, 180, 12801), (40, 60, 1600)] {
        let g = DpGrid {
            n_tau,
            n_nu,
            n_t,
            ..DpGrid::default()
        };
        assert!(
            cellc::DpModel::check_grid(&g).is_ok(),
            "{n_tau}/{n_nu}/{n_t}"
        );
    }
}
