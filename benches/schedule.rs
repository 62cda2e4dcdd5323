//! Scheduling benchmarks: from energy functions to a proven-optimal (or 1 %-gap) schedule.
//!
//! - `case_study`: `examples/pumas-with-process-steps.cell` (4 robots, 40 operations, 3 zones). The DP's
//!   energy curves are computed once, outside the timing; timed: PWL + compile + minimum cycle
//!   time + least energy at 110 % of it, gap 1e-4 (proven optimal), checker. Target <= 1 s.
//! - `paper_like`: a generated cell of the same shape with given convex energy functions
//!   (`cellc::generate::paper_like(1)`), the same pipeline.
//! - `ten_robots_line`: 10 robots x 3 tasks x 5 operations = 150 operations, 8 zones, generated
//!   with the robots in a line, each zone shared by 2 or 3 neighbours (`cellc::generate::line`,
//!   seed 2; the public benchmark generator's topology), to a 1 % gap at 110 % of the minimum,
//!   time limit 60 s per solve. Target <= 60 s.
//! - `ten_robots_dense`: the same sizes with every zone open to every robot
//!   (`cellc::generate::cell`, seed 2; each zone shared by ~7 robots): a stress test that
//!   ends at its 60 s time limit above the 1 % gap (figures in docs/performance.md, measured
//!   once per configuration rather than with criterion's 10 samples of ~65 s each).
//!
//! `cpu/…` repeats the 40-operation cells measuring the thread's CPU time (HiGHS runs on the
//! calling thread with one solver thread), meaningful on the shared machine.
//!
//! Run: `cargo bench --bench schedule` (figures in docs/performance.md, "Scheduling").

use cellc::SolveOptions;
use cellc::model::{Cell, Scaling};
use cellc::{Inputs, MotionCurves, ScheduleOptions, generate};
use criterion::{Criterion, criterion_group, criterion_main};

mod common;
use common::CpuTime;

fn run(cell: &Cell, curves: &[Option<MotionCurves>], gap: f64, limit: f64) -> f64 {
    let inp = Inputs::from_cell(cell, curves, Scaling::Dynamic).expect("inputs");
    let opts: ScheduleOptions = SolveOptions {
        time_limit: Some(limit),
        gap,
        threads: Some(1),
        seed: 0,
        ..Default::default()
    }
    .into();
    let mc = cellc::min_cycle(cell, &inp, &opts).expect("min cycle");
    let s = cellc::solve_at(cell, &inp, 1.1 * mc.seconds, &mc, &opts).expect("solve");
    assert!(s.check.ok());
    s.objective
}

fn case_study_curves() -> (Cell, Vec<Option<MotionCurves>>) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/pumas-with-process-steps.cell");
    let (cell, _) = cellc::load_file(&path).expect("case study loads");
    let curves = cellc::cell_energy(&cell, &|| {}).expect("energy curves");
    (cell, curves)
}

fn four_robots<M: criterion::measurement::Measurement>(c: &mut Criterion<M>, group: &str) {
    let (cell, curves) = case_study_curves();
    let paper = generate::paper_like(1);
    let mut g = c.benchmark_group(group);
    g.sample_size(10);
    g.bench_function("case_study_40_ops_3_zones_optimal", |b| {
        b.iter(|| run(&cell, &curves, 1e-4, 120.0))
    });
    g.bench_function("paper_like_40_ops_3_zones_optimal", |b| {
        b.iter(|| run(&paper, &[], 1e-4, 120.0))
    });
    g.finish();
}

const TEN: generate::Shape = generate::Shape {
    robots: 10,
    tasks: 3,
    ops: 5,
    zones: 8,
};

fn ten_robots(c: &mut Criterion) {
    let line = generate::line(TEN, 2);
    let dense = generate::cell(TEN, 2);
    let mut g = c.benchmark_group("schedule");
    g.sample_size(10);
    g.bench_function("ten_robots_line_150_ops_8_zones_gap_1pct", |b| {
        b.iter(|| run(&line, &[], 1e-2, 60.0))
    });
    g.bench_function("ten_robots_dense_150_ops_8_zones_gap_1pct", |b| {
        b.iter(|| run(&dense, &[], 1e-2, 60.0))
    });
    g.finish();
}

fn four_robots_wall(c: &mut Criterion) {
    four_robots(c, "schedule");
}

fn four_robots_cpu(c: &mut Criterion<CpuTime>) {
    four_robots(c, "cpu/schedule");
}

criterion_group!(wall, four_robots_wall, ten_robots);
criterion_group! {
    name = cpu;
    config = Criterion::default().with_measurement(CpuTime);
    targets = four_robots_cpu
}
criterion_main!(wall, cpu);
