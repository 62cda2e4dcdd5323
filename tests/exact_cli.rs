//! `cellc energy --exact`, `cellc trajectory --scaling exact` and the energy method chosen in
//! the cell or on the command line, end to end through the binary.

use cellc::{Cell, ExactOptions, OpId, OperationScaling};

fn load(path: &str) -> Cell {
    cellc::load_file(std::path::Path::new(path))
        .map_err(|_| "cell does not load")
        .expect("cell")
        .0
}

fn op(cell: &Cell, name: &str) -> OpId {
    let found = cell
        .operations
        .iter()
        .position(|o| o.qualified_name() == name);
    OpId(found.expect("operation"))
}

fn cellc(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_cellc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cellc runs")
}

#[test]
fn cli_energy_exact_and_trajectory_exact() {
    let out = cellc(&[
        "energy",
        "examples/one-robot.cell",
        "--op",
        "puma.carry",
        "--exact",
        "--at",
        "150%",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    // The --at row: t_f/T0, t_f, DP, exact, bound, DP-ex, gap, dE/dt, T*.
    let row: Vec<&str> = text
        .lines()
        .find(|l| l.trim_start().starts_with("1.500 "))
        .expect("a row at 150 %")
        .split_whitespace()
        .collect();
    let num = |i: usize| row[i].trim_end_matches('%').parse::<f64>().expect("number");
    let (dp, exact, bound) = (num(2), num(3), num(4));
    assert!(bound <= exact && exact <= dp * 1.005, "{row:?}");
    assert!(num(7) < 0.0, "dE/dt_f at 1.5 T0 is negative: {row:?}");
    // The scheduler's breakpoints come first: more rows than the one asked for.
    assert!(text.lines().count() > 4, "{text}");

    let out = cellc(&[
        "trajectory",
        "examples/one-robot.cell",
        "--op",
        "puma.carry",
        "--duration",
        "1.4s",
        "--scaling",
        "exact",
        "--rate",
        "0.25ms",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let pct: f64 = text
        .split("recomputed from the samples (")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse().ok())
        .expect("recomputed difference");
    assert!(pct.abs() < 0.1, "{text}");

    let out = cellc(&[
        "energy",
        "examples/one-robot.cell",
        "--exact",
        "--at",
        "soon",
    ]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = cellc(&["energy", "examples/one-robot.cell", "--at", "1s"]);
    assert_eq!(out.status.code(), Some(2), "--at needs --exact");
}

/// `energy_method` in the cell and `--method` on the command line: the JSON says which method
/// made the functions, the default (`exact`) at 1.1·T0 is Clarabel's optimum there, below the
/// DP's, and a misspelled method is a positioned error with the choices.
#[test]
fn energy_method_from_the_cell_and_the_command_line() {
    let text = std::fs::read_to_string("tests/cells/exact-paths.cell").expect("cell");
    // The URDF is found relative to the file: keep the file next to the original.
    let with = |word: &str| {
        text.replace(
            "    regeneration bus\n",
            &format!("    regeneration bus\n    energy_method {word}\n"),
        )
    };
    let good = std::path::Path::new("tests/cells/zz-method-dp.cell");
    let bad = std::path::Path::new("tests/cells/zz-method-typo.cell");
    std::fs::write(good, with("dp")).expect("write");
    std::fs::write(bad, with("exakt")).expect("write");
    let json = |args: &[&str]| {
        let out = cellc(args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&out.stdout).expect("json")
    };
    let from_cell = json(&[
        "energy",
        good.to_str().expect("path"),
        "--op",
        "ur.back",
        "--json",
    ]);
    let from_flag = json(&[
        "energy",
        "tests/cells/exact-paths.cell",
        "--op",
        "ur.back",
        "--method",
        "dp",
        "--json",
    ]);
    let default = json(&[
        "energy",
        "tests/cells/exact-paths.cell",
        "--op",
        "ur.back",
        "--json",
    ]);
    let bad_out = cellc(&["check", bad.to_str().expect("path")]);
    let _ = std::fs::remove_file(good);
    let _ = std::fs::remove_file(bad);
    assert_eq!(from_cell["method"], "dp");
    assert_eq!(from_flag["method"], "dp");
    assert_eq!(default["method"], "exact");
    assert_eq!(from_cell["operations"], from_flag["operations"]);
    let curve = |doc: &serde_json::Value| {
        let o = &doc["operations"][0];
        let v = |k: &str| -> Vec<f64> {
            o[k].as_array()
                .expect(k)
                .iter()
                .map(|x| x.as_f64().unwrap_or(f64::INFINITY))
                .collect()
        };
        (
            o["t0_s"].as_f64().expect("t0"),
            v("durations_s"),
            v("dynamic_J"),
        )
    };
    let (t0, ts, es) = curve(&default);
    let tf = 1.1 * t0;
    let e = cellc::interp_at(&ts, &es, tf);
    let cell = load("tests/cells/exact-paths.cell");
    let s = OperationScaling::new(&cell, op(&cell, "ur.back"), cell.settings.dp).expect("op");
    let opts = ExactOptions::default();
    let x = s
        .exact_model(&opts)
        .expect("model")
        .solve(tf, &opts)
        .expect("exact");
    assert!(
        e >= x.energy * (1.0 - 2e-4) && e <= x.energy * (1.0 + 1e-3),
        "exact method {e} J against Clarabel's {} J",
        x.energy
    );
    // The DP there is higher (bus, ur.back: +0.65 % at 1.1·T0).
    let (_, ts, es) = curve(&from_flag);
    assert!(cellc::interp_at(&ts, &es, tf) > e);
    assert_eq!(bad_out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&bad_out.stderr);
    assert!(
        err.contains("zz-method-typo.cell:7:") && err.contains("exact"),
        "{err}"
    );
}
