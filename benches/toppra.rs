//! TOPP-RA on a six-joint path (built-in Puma 560, four waypoints) with velocity, acceleration
//! and torque limits (viscous and Coulomb friction included, so two passes) on 100 grid points.
//! Target: <= 1 ms (toppra, the reference implementation, reports about 5 ms per 100 points).
//! Run: `cargo bench --bench toppra`.
//!
//! Two clocks, as in `benches/rnea.rs`: `wall/…` is criterion's wall-clock time; `cpu/…` the
//! thread's CPU time (Linux `CLOCK_THREAD_CPUTIME_ID`), meaningful on a shared, oversubscribed
//! machine where wall-clock figures include time spent waiting for a core.
//!
//! * `…/toppra/parametrize_100`: the parametrization alone (rows, controllable sets, forward pass,
//!   both passes) on a path already sampled with its projected dynamics;
//! * `…/toppra/reference_100`: everything from the waypoints: spline, 100 projections of the
//!   dynamics, checks, parametrization.

mod common;

use std::hint::black_box;

use cellc::Solver;
use cellc::model::{self, PerJoint, RobotSource};
use cellc::{Data, RobotModel};
use common::CpuTime;
use criterion::measurement::{Measurement, WallTime};
use criterion::{Criterion, criterion_group, criterion_main};

fn puma() -> RobotModel {
    let robot = model::Robot {
        limits: model::Limits {
            velocity: Some(PerJoint::All(3.0)),
            acceleration: Some(PerJoint::All(8.0)),
            torque: Some(PerJoint::Each(vec![48.8, 93.2, 44.7, 12.1, 10.05, 10.65])),
            ..Default::default()
        },
        ..model::Robot::new(
            "bench",
            RobotSource::Builtin {
                name: "puma560".into(),
            },
            None,
            Default::default(),
        )
    };
    RobotModel::from_robot(&robot).expect("the built-in Puma 560")
}

fn waypoints() -> Vec<Vec<f64>> {
    vec![
        vec![0.0, 0.2, -0.3, 0.0, 0.3, 0.0],
        vec![0.8, 0.9, -0.9, 0.5, -0.2, 1.0],
        vec![1.5, 0.4, -0.2, 1.2, 0.5, 0.4],
        vec![2.0, 1.1, -1.0, 0.3, 0.1, -0.5],
    ]
}

fn bench_wall(c: &mut Criterion<WallTime>) {
    bench(c, "wall");
}

fn bench_cpu(c: &mut Criterion<CpuTime>) {
    bench(c, "cpu");
}

fn bench<M: Measurement + 'static>(c: &mut Criterion<M>, clock: &str) {
    let robot = puma();
    let mut data = Data::new(&robot);
    let spline = cellc::waypoint_spline(&waypoints(), 6).expect("valid waypoints");
    let path = cellc::path_samples(&spline, &robot, &mut data, 100);
    let bounds = robot.joint_bounds();
    let mut solver = Solver::default();
    let t0 = cellc::parametrize(&path, &bounds, &mut solver)
        .expect("feasible")
        .duration();
    assert!(t0 > 0.0);
    c.bench_function(&format!("{clock}/toppra/parametrize_100"), |b| {
        b.iter(|| {
            cellc::parametrize(black_box(&path), &bounds, &mut solver)
                .map(|p| p.duration())
                .unwrap_or(f64::NAN)
        })
    });
    c.bench_function(&format!("{clock}/toppra/reference_100"), |b| {
        b.iter(|| {
            let path = cellc::path_samples(black_box(&spline), &robot, &mut data, 100);
            cellc::parametrize(&path, &bounds, &mut solver)
                .map(|p| p.duration())
                .unwrap_or(f64::NAN)
        })
    });
}

criterion_group!(wall, bench_wall);
criterion_group! {
    name = cpu;
    config = Criterion::default().with_measurement(CpuTime);
    targets = bench_cpu
}
criterion_main!(wall, cpu);
