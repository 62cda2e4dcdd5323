//! RNEA for six joints (Puma 560 with friction and armature, UR10 from its URDF), the gravity
//! vector, the mass matrix and the path projection. Target: <= 1 µs per 6-joint RNEA call.
//! Run: `cargo bench --bench rnea`.
//!
//! Two groups: `wall/…` is criterion's wall-clock time; `cpu/…` measures the thread's CPU time
//! (Linux `CLOCK_THREAD_CPUTIME_ID`), which stays meaningful on a shared, oversubscribed machine
//! where wall-clock figures include time spent waiting for a core.

mod common;

use std::hint::black_box;

use cellc::model::{self, RobotSource};
use cellc::{Data, PathCoefficients, RobotModel, gravity, mass_matrix, project, rnea};
use common::CpuTime;
use criterion::measurement::{Measurement, WallTime};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::DMatrix;

fn robot(source: RobotSource) -> model::Robot {
    model::Robot::new("bench", source, None, Default::default())
}

fn models() -> Vec<(&'static str, RobotModel)> {
    let puma = RobotModel::from_robot(&robot(RobotSource::Builtin {
        name: "puma560".into(),
    }))
    .expect("puma560");
    let urdf = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/ur10_robot.urdf");
    let ur10 = RobotModel::from_robot(&robot(RobotSource::Urdf {
        written: "robots/ur10_robot.urdf".into(),
        path: urdf,
        base: "base_link".into(),
        tip: "ee_link".into(),
        text: None,
    }))
    .expect("ur10 urdf");
    vec![("puma560", puma), ("ur10_urdf", ur10)]
}

fn bench_wall(c: &mut Criterion<WallTime>) {
    bench(c, "wall");
}

fn bench_cpu(c: &mut Criterion<CpuTime>) {
    bench(c, "cpu");
}

fn bench<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let q = [0.1, 0.7, 2.9, -0.3, 0.6, 0.2];
    let qd = [0.5, -0.4, 0.8, 1.1, -0.9, 0.3];
    let qdd = [1.5, -2.0, 0.7, 3.0, -1.2, 2.2];
    for (name, m) in models() {
        let mut d = Data::new(&m);
        let mut tau = [0.0; 6];
        c.bench_function(&format!("{clock}/rnea/{name}"), |b| {
            b.iter(|| {
                rnea(
                    &m,
                    &mut d,
                    black_box(&q),
                    black_box(&qd),
                    black_box(&qdd),
                    &mut tau,
                );
                black_box(tau[0])
            })
        });
        c.bench_function(&format!("{clock}/gravity/{name}"), |b| {
            b.iter(|| {
                gravity(&m, &mut d, black_box(&q), &mut tau);
                black_box(tau[0])
            })
        });
        let mut mm = DMatrix::zeros(6, 6);
        c.bench_function(&format!("{clock}/mass_matrix/{name}"), |b| {
            b.iter(|| {
                mass_matrix(&m, &mut d, black_box(&q), &mut mm);
                black_box(mm[(0, 0)])
            })
        });
        let mut pc = PathCoefficients::new(6);
        c.bench_function(&format!("{clock}/project/{name}"), |b| {
            b.iter(|| {
                project(
                    &m,
                    &mut d,
                    black_box(&q),
                    black_box(&qd),
                    black_box(&qdd),
                    &mut pc,
                );
                black_box(pc.a[0])
            })
        });
    }
}

criterion_group!(wall, bench_wall);
criterion_group! {
    name = cpu;
    config = Criterion::default().with_measurement(CpuTime);
    targets = bench_cpu
}
criterion_main!(wall, cpu);
