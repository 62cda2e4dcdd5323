//! `cellc trajectory` end to end through the binary: waypoint and sampled paths, and the
//! errors a user sees.

// ---- the command line ----------------------------------------------------------------------

fn cellc(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cellc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("NO_COLOR", "1")
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn cli_waypoints_end_to_end() {
    let out = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_carry.csv");
    let _ = std::fs::remove_file(&out);
    let (code, stdout, stderr) = cellc(&[
        "trajectory",
        "examples/one-robot.cell",
        "--op",
        "puma.carry",
        "-o",
        out.to_str().unwrap(),
        "--rate",
        "4ms",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("puma.carry: T0 = "), "{stdout}");
    assert!(
        stdout.contains("energy") && !stdout.contains('*'),
        "{stdout}"
    );
    let t0: f64 = stdout
        .split("T0 = ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap();
    let csv = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows[0].split(',').count(), 26);
    // Samples every 4 ms up to the first at or after T0 (printed with 4 decimals).
    let expected = ((t0 - 5e-5) / 0.004).ceil() as usize + 1;
    assert!(
        (rows.len() - 1).abs_diff(expected) <= 1,
        "{} rows for T0 = {t0}",
        rows.len() - 1
    );
    // At rest at both ends: the qd columns are zero.
    for row in [rows[1], rows[rows.len() - 1]] {
        let v: Vec<f64> = row.split(',').map(|x| x.parse().unwrap()).collect();
        assert!(v[7..13].iter().all(|&x| x == 0.0), "{row}");
    }
}

#[test]
fn cli_samples_end_to_end() {
    let (code, stdout, stderr) = cellc(&[
        "trajectory",
        "examples/sampled-move.cell",
        "--op",
        "carry",
        "--rate",
        "0.01s",
    ]);
    assert_eq!(code, 0, "{stderr}");
    // T0 = last time minus first of the CSV: 980 ms.
    assert!(stdout.contains("T0 = 0.9800 s"), "{stdout}");
}

#[test]
fn cli_errors() {
    let (code, _, stderr) = cellc(&["trajectory", "examples/one-robot.cell", "--op", "nope"]);
    assert_eq!(code, 1);
    assert!(stderr.contains("no operation `nope`"), "{stderr}");
    let (code, _, stderr) = cellc(&["trajectory", "examples/one-robot.cell", "--op", "grip"]);
    assert_eq!(code, 1);
    assert!(stderr.contains("not a motion"), "{stderr}");
    let (code, _, _) = cellc(&[
        "trajectory",
        "examples/one-robot.cell",
        "--op",
        "carry",
        "--rate",
        "4 parsecs",
    ]);
    assert_eq!(code, 2);
    // Too little torque to hold the arm: the error names operation and joint, at its span.
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let file = dir.join("weak.cell");
    std::fs::write(
        &file,
        "robot puma: puma560 {\n    limits { torque 5 N*m }\n}\n\
         task puma.t {\n    move lift through [[0, 0, -90, 0, 0, 0], [30, 20, -60, 0, 0, 0]] deg\n}\n",
    )
    .unwrap();
    let (code, _, stderr) = cellc(&["trajectory", file.to_str().unwrap(), "--op", "lift"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("puma.lift")
            && stderr.contains("joint `q")
            && stderr.contains("weak.cell:5"),
        "{stderr}"
    );
}
