//! The dynamic-time-scaling DP on one six-axis operation (Puma 560, `examples/one-robot.cell`,
//! operation `puma.carry`), model and coefficient tables built outside the timing.
//!
//! - `dp_forward/…`: one forward run (the paper's single run). Targets: ≤ 10 ms at
//!   N_tau = 30, N_nu = 50, N_t = 186 (the paper's grid), ≤ 1 s at 120 / 96 / 744.
//! - `dp_all_runs/…`: the whole-range run plus the three refinement runs near T0
//!   (`DpGrid::refine` = 3, the default), as `cellc energy` computes an energy function.
//! - `dp_model/…`: path samples (inverse dynamics) and the models of every run, from a robot
//!   model and a reference at hand (`OperationScaling::from_parts`).
//!
//! Each group runs twice: `wall/…` is criterion's wall-clock time, `cpu/…` the thread's CPU
//! time (Linux `CLOCK_THREAD_CPUTIME_ID`), which stays meaningful on a shared machine.
//!
//! Run: `cargo bench --bench dp` (only the CPU figures: `cargo bench --bench dp -- cpu/`).

mod common;

use std::hint::black_box;

use cellc::DpData;
use cellc::OperationScaling;
use cellc::model::{DpGrid, Regeneration};
use common::CpuTime;
use criterion::measurement::{Measurement, WallTime};
use criterion::{Criterion, criterion_group, criterion_main};

fn scaling(grid: DpGrid) -> OperationScaling {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
    let (cell, _) = cellc::load_file(&path).expect("example loads");
    let op = cell.find_op("puma.carry").expect("operation puma.carry");
    OperationScaling::with_method(&cell, op, grid, cellc::model::EnergyMethod::Dp)
        .expect("DP model")
}

fn grids(refine: usize) -> [(&'static str, DpGrid); 3] {
    let g = |n_tau, n_nu, n_t| DpGrid {
        n_tau,
        n_nu,
        n_t,
        refine,
        ..DpGrid::default()
    };
    [
        ("paper_30x50x186", g(30, 50, 186)),
        ("default_40x60x1600", g(40, 60, 1600)),
        ("fine_120x96x744", g(120, 96, 744)),
    ]
}

fn forward<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let mut g = c.benchmark_group(format!("{clock}/dp_forward"));
    g.sample_size(10);
    for (name, grid) in grids(0) {
        let s = scaling(grid);
        let whole = &s.dp().expect("dp").whole;
        let mut data = DpData::new(whole);
        g.bench_function(name, |b| {
            b.iter(|| black_box(cellc::dp_forward(whole, &mut data, false)))
        });
    }
    g.finish();
}

fn all_runs<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let mut g = c.benchmark_group(format!("{clock}/dp_all_runs"));
    g.sample_size(10);
    for (name, grid) in grids(DpGrid::default().refine) {
        let s = scaling(grid);
        let runs = s.dp().expect("dp");
        let mut data: Vec<DpData> = runs.models().map(DpData::new).collect();
        g.bench_function(name, |b| {
            b.iter(|| {
                for (m, d) in runs.models().zip(data.iter_mut()) {
                    black_box(cellc::dp_forward(m, d, false));
                }
            })
        });
    }
    g.finish();
}

fn model<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let mut g = c.benchmark_group(format!("{clock}/dp_model"));
    g.sample_size(10);
    let s = scaling(DpGrid::default());
    g.bench_function("default_40x60x1600", |b| {
        b.iter(|| {
            black_box(
                OperationScaling::from_parts(
                    s.robot.clone(),
                    s.reference.clone(),
                    DpGrid::default(),
                    Regeneration::Bus,
                )
                .expect("DP model"),
            )
        })
    });
    g.finish();
}

fn wall(c: &mut Criterion<WallTime>) {
    forward(c, "wall");
    all_runs(c, "wall");
    model(c, "wall");
}

fn cpu(c: &mut Criterion<CpuTime>) {
    forward(c, "cpu");
    all_runs(c, "cpu");
    model(c, "cpu");
}

criterion_group!(wall_group, wall);
criterion_group! {
    name = cpu_group;
    config = Criterion::default().with_measurement(CpuTime);
    targets = cpu
}
criterion_main!(wall_group, cpu_group);
