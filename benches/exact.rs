//! Energy functions of a whole cell and the exact solver, from the cell files.
//!
//! - `energy/case_study`: every motion's energy functions of `examples/pumas-with-process-steps.cell`
//!   (`cellc::cell_energy`, rayon over the machine's cores), what `cellc energy` computes;
//!   `energy/four_robot_cell` the same for the paper's case study, `examples/four-robot-cell.cell`
//!   (40 motions); `energy/case_study_exact` the case study with `energy_method exact`. Wall
//!   clock: the target (≤ 1 s) is for the command on 2 cores.
//! - `exact/…`: one exact solve (`ExactModel::solve`) of `puma.carry` of `examples/one-robot.cell`
//!   at 1.1 and 2 T0 for each regeneration model, model built outside the timing (CPU time of
//!   the thread: the solver is single-threaded), and `exact/model`, building the model.
//!
//! Run: `cargo bench --bench exact`.

mod common;

use std::hint::black_box;

use cellc::ExactOptions;
use cellc::OperationScaling;
use cellc::model::{EnergyMethod, Regeneration};
use criterion::{Criterion, criterion_group, criterion_main};

fn cell(name: &str) -> cellc::model::Cell {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(name);
    cellc::load_file(&path).expect("example loads").0
}

fn case_study(c: &mut Criterion) {
    let mut g = c.benchmark_group("energy");
    g.sample_size(10);
    for (name, file, method) in [
        (
            "case_study",
            "examples/pumas-with-process-steps.cell",
            EnergyMethod::Dp,
        ),
        (
            "four_robot_cell",
            "examples/four-robot-cell.cell",
            EnergyMethod::Dp,
        ),
        (
            "case_study_exact",
            "examples/pumas-with-process-steps.cell",
            EnergyMethod::Exact,
        ),
    ] {
        let mut cell = cell(file);
        cell.settings.energy_method = method;
        g.bench_function(name, |b| {
            b.iter(|| black_box(cellc::cell_energy(&cell, &|| {}).expect("energy")))
        });
    }
    g.finish();
}

fn exact(c: &mut Criterion<common::CpuTime>) {
    let mut cell = cell("examples/one-robot.cell");
    let op = cell.find_op("puma.carry").expect("puma.carry");
    let opts = ExactOptions::default();
    let mut g = c.benchmark_group("exact");
    g.sample_size(10);
    for regen in [Regeneration::Full, Regeneration::Bus, Regeneration::None] {
        cell.settings.regeneration = regen;
        let s = OperationScaling::new(&cell, op, cell.settings.dp).expect("op");
        let m = s.exact_model(&opts).expect("model");
        for f in [1.1, 2.0] {
            let name = format!("{regen:?}_{f}T0").to_lowercase();
            g.bench_function(name, |b| {
                b.iter(|| black_box(m.solve(f * s.t0(), &opts).expect("solve")))
            });
        }
        if regen == Regeneration::Bus {
            g.bench_function("model", |b| {
                b.iter(|| black_box(s.exact_model(&opts).expect("model")))
            });
        }
    }
    g.finish();
}

criterion_group!(wall, case_study);
criterion_group! {
    name = cpu;
    config = Criterion::default().with_measurement(common::CpuTime);
    targets = exact
}
criterion_main!(wall, cpu);
