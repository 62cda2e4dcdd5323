//! `cellc energy` and `cellc trajectory --duration` end to end: the JSON document read back
//! with its own types, the plot, and the traced trajectory's energy against the curve.

use cellc::report::energy::{ENERGY_SCHEMA, EnergyDoc};

fn cellc(args: &[&str]) -> (bool, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cellc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run cellc");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn cli_energy_json_and_plot() {
    let dir = std::env::temp_dir().join(format!("cellc-scaling-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let svg = dir.join("energy.svg");
    let (ok, out, err) = cellc(&[
        "energy",
        "examples/one-robot.cell",
        "--op",
        "puma.carry",
        "--json",
        "--method",
        "dp",
        "--n-t",
        "101",
        "--plot",
        svg.to_str().expect("utf-8"),
    ]);
    assert!(ok, "{err}");
    let doc: EnergyDoc = serde_json::from_str(&out).expect("energy JSON");
    assert_eq!(doc.schema, ENERGY_SCHEMA);
    assert_eq!(doc.operations.len(), 1);
    let op = &doc.operations[0];
    assert_eq!(op.op, "puma.carry");
    // The finest refinement run's 101 points, then each coarser run's points above the next
    // finer run's range (8 times shorter): 101 + 3 · (100 − 12).
    let durations: Vec<f64> = op.durations.iter().map(|d| d.0).collect();
    assert_eq!(
        (doc.grid.refine, doc.grid.n_t, doc.grid.stretch.0),
        (3, 101, 5.0)
    );
    assert_eq!(durations.len(), 101 + 3 * (100 - 12));
    assert!(durations.windows(2).all(|w| w[0] < w[1]));
    let t0 = op.t0.0;
    assert!((durations[0] / t0 - 1.0).abs() < 1e-6);
    assert!((durations[durations.len() - 1] / (5.0 * t0) - 1.0).abs() < 1e-6);
    assert_eq!(op.dynamic.len(), durations.len());
    assert_eq!(op.linear.len(), durations.len());
    assert_eq!(op.none.len(), durations.len());
    for (d, l) in op.dynamic.iter().zip(&op.linear) {
        assert!(d.0.is_finite() && d.0 <= l.0 + 1e-6, "{} > {}", d.0, l.0);
    }
    assert!(op.hold_power_start.0 > 0.0 && op.hold_power_end.0 > 0.0);
    // The document reads back to what was written.
    let again_doc: EnergyDoc =
        serde_json::from_str(&doc.to_json().expect("json")).expect("round trip");
    assert_eq!(again_doc, doc);
    let text = std::fs::read_to_string(&svg).expect("svg written");
    assert!(text.contains("dynamic scaling") && text.ends_with("</svg>\n"));
    // Same input, same bytes.
    let (_, again, _) = cellc(&[
        "energy",
        "examples/one-robot.cell",
        "--op",
        "puma.carry",
        "--json",
        "--method",
        "dp",
        "--n-t",
        "101",
    ]);
    assert_eq!(out, again);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn cli_trajectory_duration_and_study() {
    let dir = std::env::temp_dir().join(format!("cellc-scaling-t-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let csv = dir.join("carry.csv");
    let svg = dir.join("power.svg");
    let (ok, out, err) = cellc(&[
        "trajectory",
        "examples/one-robot.cell",
        "--op",
        "puma.carry",
        "--duration",
        "2s",
        "-o",
        csv.to_str().expect("utf-8"),
        "--plot",
        svg.to_str().expect("utf-8"),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("dynamic scaling to 2.0000 s"), "{out}");
    let text = std::fs::read_to_string(&csv).expect("csv");
    let last = text.lines().last().expect("rows");
    assert!(last.starts_with("2.000000,"), "{last}");
    assert!(
        std::fs::read_to_string(&svg)
            .expect("svg")
            .contains("<path")
    );
    // Shorter than T0 is an error, not a panic.
    let (ok, _, err) = cellc(&[
        "trajectory",
        "examples/one-robot.cell",
        "--op",
        "puma.carry",
        "--duration",
        "0.1s",
    ]);
    assert!(!ok && err.contains("outside"), "{err}");
    let (ok, out, err) = cellc(&[
        "study",
        "examples/one-robot.cell",
        "--op",
        "puma.pick",
        "--n-tau",
        "8",
        "--n-nu",
        "10",
        "--n-t",
        "40",
    ]);
    assert!(ok, "{err}");
    assert_eq!(out.lines().filter(|l| l.contains('%')).count(), 12, "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}
