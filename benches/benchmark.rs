//! The public benchmark's Škoda instances (`../shared/datasets`), from the XML text to a proven
//! optimum, checked: parse + import, PWL + compile, HiGHS, checker. Targets (issue 12):
//! MotorsOnly ≤ 0.3 s, PowerSavingModes ≤ 0.5 s. Without the datasets the bench prints a note
//! and measures nothing.
//!
//! Run: `cargo bench --bench benchmark` (figures in docs/benchmarks.md and docs/performance.md).

use std::path::Path;

use cellc::{CyclicOptions, parse_dataset};
use criterion::{Criterion, criterion_group, criterion_main};

mod common;
use common::CpuTime;

fn solve(name: &str, text: &str) -> f64 {
    let data = parse_dataset(name, text.to_string()).expect("imports");
    let r = cellc::solve_cyclic(&data.instances[0], &CyclicOptions::default()).expect("solves");
    let check = r.check.expect("a schedule");
    assert!(check.ok(), "{:?}", check.violations);
    check.energy
}

fn skoda<M: criterion::measurement::Measurement>(c: &mut Criterion<M>, group: &str) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/datasets");
    let mut g = c.benchmark_group(group);
    for which in ["MotorsOnly", "PowerSavingModes"] {
        let name = format!("SkodaRoboticCell-{which}.xml");
        let Ok(text) = std::fs::read_to_string(dir.join(&name)) else {
            println!(
                "note: {} is absent; nothing measured",
                dir.join(&name).display()
            );
            continue;
        };
        g.bench_function(format!("skoda_{which}"), |b| b.iter(|| solve(&name, &text)));
    }
    g.finish();
}

fn wall(c: &mut Criterion) {
    skoda(c, "benchmark");
}

fn cpu(c: &mut Criterion<CpuTime>) {
    skoda(c, "cpu/benchmark");
}

criterion_group!(by_wall, wall);
criterion_group! {
    name = by_cpu;
    config = Criterion::default().with_measurement(CpuTime);
    targets = cpu
}
criterion_main!(by_wall, by_cpu);
