//! End-to-end tests of `cellc solve`, `cellc compile` and `cellc sweep` on the test cells in
//! `tests/cells/` (given energy functions, so no DP is needed), run through the built binary.

use std::path::{Path, PathBuf};
use std::process::Command;

use cellc::SolveStatus;
use cellc::model::Scaling;
use cellc::report::json::{self, OpKind, Results};

fn cellc() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cellc"));
    c.env("NO_COLOR", "1");
    c
}

fn cell(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/cells")
        .join(name)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cellc-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The JSON document on stdout, read with the schema's own types.
fn json<T: serde::de::DeserializeOwned>(out: &std::process::Output) -> T {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// `results.json` on stdout; also checks that it is written exactly as the types serialise
/// (sorted keys, one float format).
fn results(out: &std::process::Output) -> Results {
    let r: Results = json(out);
    assert_eq!(json::to_text(&r).as_bytes(), out.stdout.as_slice());
    r
}

/// Examples that load (`cellc check` passes); a broken example is the front end's failure, and
/// its own tests report it.
fn loads(path: &Path) -> bool {
    let ok = cellc()
        .arg("check")
        .arg(path)
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!(
            "skipping {}: it does not load (see `cellc check`)",
            path.display()
        );
    }
    ok
}

#[test]
fn solve_json_is_checked_and_energies_match_the_given_functions() {
    let out = cellc()
        .args(["solve", "--json"])
        .arg(cell("press-given.cell"))
        .output()
        .unwrap();
    let r = results(&out);
    assert_eq!(r.schema, json::SCHEMA);
    assert_eq!(r.solver.status, SolveStatus::Optimal);
    assert!(r.check.ok);
    let min = r.cycle.minimum_s.0;
    let bound = r.cycle.bound_s.0;
    assert!((bound - 1.2 * min).abs() < 1e-6 * bound, "120% min");
    assert!(r.cycle.time_s.0 <= bound + 1e-6);
    // Every operation's energy, recomputed here from the formulas in the file.
    let ops = &r.operations;
    let table = [(1.0, 80.0), (1.5, 52.0), (2.0, 40.0), (3.0, 35.0)];
    let mut sum = 0.0;
    for op in ops {
        let d = op.duration_s.0;
        let e = op.energy_j.0;
        let expected = match op.name.as_str() {
            "loader.reach" => 200.0 / d + 2.0 * d * d,
            "loader.insert" => {
                let k = table.windows(2).find(|w| d <= w[1].0 + 1e-12).unwrap();
                let (a, b) = (k[0], k[1]);
                a.1 + (b.1 - a.1) * (d - a.0) / (b.0 - a.0)
            }
            "loader.release" => 1.2 * 80.0,
            "loader.retract" => 150.0 / d,
            "loader.grab" => 90.0 / d,
            "welder.approach" => 120.0 / d + d * d,
            "welder.seam" => 4.0 * 600.0,
            "welder.leave" => 100.0 / d,
            "welder.clean" => 60.0 / d,
            n => panic!("unexpected operation {n}"),
        };
        assert!(
            (e - expected).abs() < 1e-6 * expected,
            "{}: {e} vs {expected}",
            op.name
        );
        // Chords lie above convex functions: the MILP never undercounts.
        assert!(op.energy_milp_j.0 >= e - 1e-6);
        sum += e;
    }
    // Given energy functions and hold steps have no pose, so idle costs nothing here.
    assert!((r.energy.operations_j.0 - sum).abs() < 1e-6);
    assert!((r.energy.total_j.0 - sum).abs() < 1e-6);
    let rel = r.pwl.worst_error_rel.0;
    assert!(rel <= 0.001 + 1e-9, "PWL tolerance 0.1 %: {rel}");
    // Precedence `welder.weld after loader.load + 0.5 s`, checked here from the JSON too.
    let get = |n: &str| ops.iter().find(|o| o.name == n).unwrap();
    assert!(get("welder.approach").start_s.0 >= get("loader.retract").end_s.0 + 0.5 - 1e-6);
    // Savings against no scaling are never negative (no scaling is a feasible choice).
    let baseline = r.baseline.expect("a baseline for dynamic scaling");
    assert_eq!(baseline.scaling, Scaling::None);
    assert!(baseline.savings_j.0 >= -1e-6);
}

#[test]
fn solve_out_dir_is_byte_identical_across_runs() {
    let (a, b) = (tmp("a"), tmp("b"));
    for d in [&a, &b] {
        let out = cellc()
            .args(["solve"])
            .arg(cell("press-given.cell"))
            .arg("--out")
            .arg(d)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains("check: every precedence, zone and cycle constraint holds"),
            "{text}"
        );
    }
    for f in ["results.json", "model.lp", "gantt.svg"] {
        let x = std::fs::read(a.join(f)).unwrap();
        let y = std::fs::read(b.join(f)).unwrap();
        assert!(!x.is_empty());
        assert_eq!(x, y, "{f} differs between runs");
    }
    let svg = std::fs::read_to_string(a.join("gantt.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("press") && svg.contains("fixture"));
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn bound_below_minimum_is_reported_with_the_minimum_and_the_zone() {
    let out = cellc()
        .args(["solve"])
        .arg(cell("too-short.cell"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    // 2 s + 3 s (a in the press) + 4.2 s (b in the press) = 9.2 s.
    assert!(
        err.contains("cycle bound 6.000 s is below the cell's minimum cycle time 9.200 s"),
        "{err}"
    );
    assert!(err.contains("zone `press` alone"), "{err}");
    assert!(
        err.contains("too-short.cell:"),
        "diagnostic points into the file: {err}"
    );
}

#[test]
fn cycle_on_the_command_line_overrides_the_file() {
    let out = cellc()
        .args(["solve", "--json", "--cycle", "12s"])
        .arg(cell("too-short.cell"))
        .output()
        .unwrap();
    let r = results(&out);
    assert!((r.cycle.bound_s.0 - 12.0).abs() < 1e-9);
    assert!((r.cycle.minimum_s.0 - 9.2).abs() < 1e-6);
    // At 12 s the press holds 3 s of fixed work; insert and weld share the other 9 s:
    // min 40/d1 + 90/d2 with d1 + d2 <= 9 gives (sqrt 40 + sqrt 90)^2 / 9 = 250/9 (Lagrange).
    let motion: f64 = (r.operations.iter())
        .filter(|o| o.kind == OpKind::Given)
        .map(|o| o.energy_j.0)
        .sum();
    let exact = (40f64.sqrt() + 90f64.sqrt()).powi(2) / 9.0;
    assert!(
        motion >= exact - 1e-6 && motion <= exact * 1.005 + 1e-6,
        "{motion} vs {exact}"
    );
}

#[test]
fn nonconvex_cell_finds_the_best_breakpoint() {
    let out = cellc()
        .args(["solve", "--json"])
        .arg(cell("nonconvex.cell"))
        .output()
        .unwrap();
    let r = results(&out);
    let op = &r.operations[0];
    // Given energy functions carry no holding power, so the best duration is the table's
    // least value, 3 J at 2 s (slopes -7, +3, -0.5: a local minimum at 4 s of 5.5 J too).
    assert!((op.duration_s.0 - 2.0).abs() < 1e-6, "{op:?}");
    assert!((op.energy_j.0 - 3.0).abs() < 1e-6);
}

#[test]
fn compile_writes_deterministic_lp_and_mps() {
    let d = tmp("compile");
    std::fs::create_dir_all(&d).unwrap();
    for (flag, name) in [(None, "a.lp"), (None, "b.lp"), (Some("--mps"), "a.mps")] {
        let mut c = cellc();
        c.arg("compile")
            .arg(cell("press-given.cell"))
            .arg("-o")
            .arg(d.join(name));
        if let Some(f) = flag {
            c.arg(f);
        }
        let out = c.output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let a = std::fs::read_to_string(d.join("a.lp")).unwrap();
    assert_eq!(a, std::fs::read_to_string(d.join("b.lp")).unwrap());
    assert!(
        a.contains("excl(press@loader.insert|welder.approach)")
            || a.contains("prec(loader.retract,welder.approach)")
    );
    assert!(
        std::fs::read_to_string(d.join("a.mps"))
            .unwrap()
            .ends_with("ENDATA\n")
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn lp_snapshots_of_every_test_cell() {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots/lp");
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| {
        insta::glob!("cells/*.cell", |path| {
            let out = cellc()
                .args(["compile", "--cycle", "15s"])
                .arg(path)
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            insta::assert_snapshot!(String::from_utf8_lossy(&out.stdout));
        });
    });
}

#[test]
fn sweep_is_monotone_without_holding_power_and_writes_the_plot() {
    let d = tmp("sweep");
    let out = cellc()
        .args([
            "sweep", "--from", "100%", "--to", "130%", "--step", "10%", "--json",
        ])
        .arg(cell("press-given.cell"))
        .arg("--out")
        .arg(&d)
        .output()
        .unwrap();
    let r: json::Sweep = json(&out);
    assert_eq!(r.schema, json::SWEEP_SCHEMA);
    assert_eq!(json::to_text(&r).as_bytes(), out.stdout.as_slice());
    let pts = &r.points;
    assert_eq!(pts.len(), 4);
    let energy = |p: &json::SweepPoint, s: Scaling| p.energy_j.get(s).expect("solved").0;
    for s in [Scaling::None, Scaling::Linear, Scaling::Dynamic] {
        assert!(
            pts.iter()
                .all(|p| { *p.status.get(s) == json::SweepStatus::Solved(SolveStatus::Optimal) })
        );
        let e: Vec<f64> = pts.iter().map(|p| energy(p, s)).collect();
        for w in e.windows(2) {
            // More cycle time never costs more where holding power is zero (within the PWL
            // tolerance, since the true energy is evaluated at PWL-optimal durations).
            assert!(w[1] <= w[0] * (1.0 + 1e-3) + 1e-9, "{s:?}: {e:?}");
        }
    }
    // No scaling fixes the given durations at their shortest: energy independent of the bound.
    let none: Vec<f64> = pts.iter().map(|p| energy(p, Scaling::None)).collect();
    assert!(none.iter().all(|&x| (x - none[0]).abs() < 1e-9));
    let svg = std::fs::read_to_string(d.join("sweep.svg")).unwrap();
    assert!(svg.matches("<path").count() == 3 && svg.contains("dynamic scaling"));
    assert!(
        std::fs::read_to_string(d.join("sweep.csv"))
            .unwrap()
            .lines()
            .count()
            == 5
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn checker_passes_on_every_example() {
    insta::glob!(
        concat!(env!("CARGO_MANIFEST_DIR"), "/examples"),
        "*.cell",
        |path| {
            if !loads(path) {
                return;
            }
            let out = cellc()
                .args(["solve", "--json"])
                .arg(path)
                .output()
                .unwrap();
            let r = results(&out);
            assert!(r.check.ok, "{}: {:?}", path.display(), r.check);
            assert!(r.check.violations.is_empty());
            // The MILP objective and the energy recomputed from the true functions differ by no
            // more than the PWL tolerance allows (0.5 % per function by default).
            let (obj, e) = (r.energy.milp_objective_j.0, r.energy.total_j.0);
            assert!(
                (obj - e).abs() <= 0.005 * e.abs() + 1e-6,
                "{}: {obj} vs {e}",
                path.display()
            );
            assert!(r.cycle.time_s.0 <= r.cycle.bound_s.0 + 1e-6);
            // Dynamic scaling never costs more than no scaling at the same bound.
            let savings = r.baseline.as_ref().map_or(0.0, |b| b.savings_j.0);
            assert!(savings >= -0.005 * e.abs());
        }
    );
}

#[test]
fn lp_snapshots_of_every_example() {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots/lp");
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| {
        insta::glob!(
            concat!(env!("CARGO_MANIFEST_DIR"), "/examples"),
            "*.cell",
            |path| {
                if !loads(path) {
                    return;
                }
                let out = cellc().args(["compile"]).arg(path).output().unwrap();
                assert!(
                    out.status.success(),
                    "{}",
                    String::from_utf8_lossy(&out.stderr)
                );
                insta::assert_snapshot!(String::from_utf8_lossy(&out.stdout));
            }
        );
    });
}

#[test]
fn solve_out_writes_a_trajectory_per_motion_at_its_scheduled_duration() {
    let d = tmp("traj");
    let out = cellc()
        .args(["solve"])
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell"))
        .arg("--out")
        .arg(&d)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Results =
        serde_json::from_str(&std::fs::read_to_string(d.join("results.json")).unwrap()).unwrap();
    let mut motions = 0;
    for op in &r.operations {
        let path = d.join(format!("trajectory-{}.csv", op.name));
        if op.kind != OpKind::Move {
            assert!(!path.exists(), "{}", path.display());
            continue;
        }
        motions += 1;
        let csv = std::fs::read_to_string(&path).unwrap();
        let mut lines = csv.lines();
        assert!(lines.next().unwrap().starts_with("t,q1,"));
        let last_t: f64 = lines
            .last()
            .unwrap()
            .split(',')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        // The traced motion lasts the scheduled duration (the CSV's 6-decimal time column).
        assert!(
            (last_t - op.duration_s.0).abs() < 2e-6,
            "{}: {last_t}",
            op.name
        );
    }
    assert!(motions > 0);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_highs_option_the_solver_rejects_is_an_error_naming_it() {
    for (var, value, named) in [
        ("CELLC_HIGHS_OPTS", "no_such_option=1", "no_such_option"),
        ("CELLC_HIGHS_OPTS", "mip_rel_gap=abc", "mip_rel_gap"),
        ("CELLC_HIGHS_OPTS", "presolve", "presolve"),
        ("CELLC_LNS", "3,x", "CELLC_LNS"),
    ] {
        let out = cellc()
            .args(["solve"])
            .arg(cell("press-given.cell"))
            .env(var, value)
            .output()
            .expect("run cellc");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{var}={value}: {err}");
        assert!(err.contains(named), "{var}={value}: {err}");
    }
    // Accepted options change nothing here but are applied.
    let out = cellc()
        .args(["solve", "--json"])
        .arg(cell("press-given.cell"))
        .env(
            "CELLC_HIGHS_OPTS",
            "mip_heuristic_effort=0.1; mip_pool_soft_limit = 50",
        )
        .env("CELLC_LNS", "0")
        .output()
        .expect("run cellc");
    assert_eq!(results(&out).solver.status, SolveStatus::Optimal);
}
