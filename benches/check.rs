//! The front end (`cellc check` without printing): parse and lower generated cells of
//! 10 000 and 100 000 one-operation tasks in 100 robots, each task after the previous one of
//! its robot (a precedence chain per robot, so the cycle check walks the whole graph), every
//! third operation in one of 10 zones (`tests/common/gen_cell.rs::chained_cell`).
//!
//! Target: linear in the number of tasks — 100 000 tasks in ≤ 10× the time of 10 000, and
//! ≤ 2 s (issue 14; before, the cycle check searched the graph once per operation, which is
//! quadratic). Each group runs twice: `wall/…` is criterion's wall-clock time, `cpu/…` the
//! thread's CPU time.
//!
//! Run: `cargo bench --bench check` (only the CPU figures: `cargo bench --bench check -- cpu/`).

mod common;

#[path = "../tests/common/gen_cell.rs"]
mod gen_cell;

use std::hint::black_box;

use common::CpuTime;
use criterion::measurement::{Measurement, WallTime};
use criterion::{Criterion, criterion_group, criterion_main};

fn check<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let mut g = c.benchmark_group(format!("{clock}/check"));
    g.sample_size(10);
    for tasks in [100, 1000] {
        let text = gen_cell::chained_cell(100, tasks);
        g.bench_function(format!("{}_tasks", 100 * tasks), |b| {
            b.iter(|| {
                let (cell, _) = cellc::load_str("chained.cell", &text).expect("lowers");
                black_box(cell.operations.len())
            })
        });
    }
    g.finish();
}

fn wall(c: &mut Criterion<WallTime>) {
    check(c, "wall");
}

fn cpu(c: &mut Criterion<CpuTime>) {
    check(c, "cpu");
}

criterion_group!(wall_group, wall);
criterion_group! {
    name = cpu_group;
    config = Criterion::default().with_measurement(CpuTime);
    targets = cpu
}
criterion_main!(wall_group, cpu_group);
