//! Reference trajectories against independent facts: closed-form rest-to-rest times, the
//! velocity-only bound, every limit along the sampled output, grid convergence, and errors.
#![cfg(test)]

use crate::RobotModel;
use crate::model::{
    Cell, DhConvention, DhLink, DurationBounds, JointKind, Limits, OpId, Operation, OperationKind,
    Path, PerJoint, Robot, RobotId, RobotSource, Settings, Task, TaskId,
};
use crate::trajectory::constraints::{JointBounds, PathSamples};
use crate::trajectory::{self, export};
use crate::{ErrorKind, Reference, Solver};
use crate::{SourceMap, Span};

fn robot(source: RobotSource, limits: Limits) -> Robot {
    Robot {
        limits,
        ..Robot::new("r", source, None, Span::default())
    }
}

fn puma(v: f64, a: f64, torque_scale: Option<f64>) -> Robot {
    let torque = torque_scale.map(|k| {
        PerJoint::Each(
            [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
                .iter()
                .map(|t| t * k)
                .collect(),
        )
    });
    robot(
        RobotSource::Builtin {
            name: "puma560".into(),
        },
        Limits {
            velocity: Some(PerJoint::All(v)),
            acceleration: Some(PerJoint::All(a)),
            torque,
            ..Default::default()
        },
    )
}

/// One revolute joint about a vertical axis: no gravity torque, pure inertia.
fn turntable(v: f64, a: f64) -> Robot {
    let link = DhLink {
        kind: JointKind::Revolute,
        a: 0.5,
        alpha: 0.0,
        d: 0.0,
        theta: 0.0,
        mass: 2.0,
        com: [-0.25, 0.0, 0.0],
        inertia: [0.01, 0.01, 0.01, 0.0, 0.0, 0.0],
        span: Span::default(),
    };
    robot(
        RobotSource::Dh {
            convention: DhConvention::Standard,
            links: vec![link],
        },
        Limits {
            velocity: Some(PerJoint::All(v)),
            acceleration: Some(PerJoint::All(a)),
            ..Default::default()
        },
    )
}

fn cell(robot: Robot, path: Path, topp_points: usize) -> Cell {
    let operation = Operation {
        name: "move".into(),
        robot: RobotId(0),
        robot_name: robot.name.clone(),
        task: TaskId(0),
        kind: OperationKind::Move(path),
        zones: Vec::new(),
        duration: DurationBounds::default(),
        idle: None,
        span: Span::default(),
    };
    let task = Task {
        name: "t".into(),
        robot: RobotId(0),
        robot_name: robot.name.clone(),
        ops: vec![OpId(0)],
        span: Span::default(),
    };
    Cell {
        name: "test".into(),
        settings: Settings {
            topp_points,
            ..Settings::default()
        },
        robots: vec![robot],
        zones: Vec::new(),
        operations: vec![operation],
        tasks: vec![task],
        precedences: Vec::new(),
        sources: SourceMap::default(),
    }
}

fn waypoints(points: Vec<Vec<f64>>) -> Path {
    let spans = vec![Span::default(); points.len()];
    Path::Waypoints { points, spans }
}

fn solve(robot: Robot, points: Vec<Vec<f64>>, topp: usize) -> (Reference, RobotModel) {
    let model = RobotModel::from_robot(&robot).unwrap();
    let c = cell(robot, waypoints(points), topp);
    let r = crate::reference(&c, OpId(0), &model).unwrap();
    (r, model)
}

/// T0 of a single joint moving `length` under velocity `v` and acceleration `a` limits, by the
/// path-level API (no robot).
fn single_joint_time(length: f64, v: f64, a: f64, points: usize) -> f64 {
    let spline =
        trajectory::waypoint_spline(&[vec![0.0], vec![length]], 1).expect("a straight line");
    let path = PathSamples::uniform(&spline, points);
    let bounds = [JointBounds {
        velocity: v,
        acceleration: a,
        torque: f64::INFINITY,
    }];
    crate::parametrize(&path, &bounds, &mut Solver::default())
        .unwrap()
        .duration()
}

#[test]
fn single_joint_matches_the_trapezoid_and_triangle() {
    // Trapezoid (L >= v²/a): T = L/v + v/a. Triangle: T = 2 sqrt(L/a). Closed forms.
    let cases: [(f64, f64, f64); 4] = [
        (2.0, 1.0, 2.0),
        (1.0, 10.0, 4.0),
        (3.0, 2.0, 1.5),
        (0.2, 1.0, 5.0),
    ];
    for (l, v, a) in cases {
        let exact = if l >= v * v / a {
            l / v + v / a
        } else {
            2.0 * (l / a).sqrt()
        };
        for points in [101, 401] {
            let t = single_joint_time(l, v, a, points);
            // Exact when the switching points fall on grid points; else observed below
            // 1/(N-1)² relative (8e-5 at N = 101, 6e-7 at N = 401).
            let tol = 1.5 / ((points - 1) as f64).powi(2);
            assert!(
                (t - exact).abs() <= tol * exact,
                "L={l} v={v} a={a} N={points}: T={t}, exact {exact}"
            );
            assert!(t >= exact * (1.0 - 1e-9), "faster than the closed form");
        }
    }
}

#[test]
fn velocity_only_is_length_over_speed() {
    // Collinear waypoints: the not-a-knot spline on chord-length knots is the straight line, so
    // q' is constant and only the velocity limit binds (no acceleration or torque limit). The
    // exact time is sum of segment lengths / speed of the slowest joint. With x_0 = x_N = 0
    // imposed, the first and last segments are crossed at mean speed half the cruise speed:
    // T = T_exact (N + 2) / N for N segments, exactly.
    let pts = vec![
        vec![0.0, 0.0, 0.0],
        vec![0.3, -0.6, 0.15],
        vec![1.0, -2.0, 0.5],
        vec![1.2, -2.4, 0.6],
    ];
    let v = [1.0, 1.5, 0.2];
    let spline = trajectory::waypoint_spline(&pts, 3).unwrap();
    let exact = (0..3)
        .map(|j| (pts[3][j] - pts[0][j]).abs() / v[j])
        .fold(0.0, f64::max);
    // The sum of segment lengths over the binding joint's (joint 3's) speed.
    let seg_sum: f64 = pts
        .windows(2)
        .map(|w| (w[1][2] - w[0][2]).abs())
        .sum::<f64>()
        / v[2];
    assert!((exact - seg_sum).abs() < 1e-12);
    let bounds: Vec<JointBounds> = v
        .iter()
        .map(|&v| JointBounds {
            velocity: v,
            acceleration: f64::INFINITY,
            torque: f64::INFINITY,
        })
        .collect();
    for points in [11, 101, 1001] {
        let path = PathSamples::uniform(&spline, points);
        let t = crate::parametrize(&path, &bounds, &mut Solver::default())
            .unwrap()
            .duration();
        let n = (points - 1) as f64;
        let expected = exact * (n + 2.0) / n;
        assert!(
            (t - expected).abs() < 1e-9 * expected,
            "N={n}: T={t}, expected {expected}"
        );
    }
}

/// Largest ratio |value| / limit of velocity, acceleration and torque over `reference` sampled
/// every `dt` and at its own samples.
fn worst_ratios(r: &Reference, m: &RobotModel, dt: f64) -> [f64; 3] {
    let dof = m.dof();
    let mut data = crate::Data::new(m);
    let (mut q, mut qd, mut qdd, mut tau) = (
        vec![0.0; dof],
        vec![0.0; dof],
        vec![0.0; dof],
        vec![0.0; dof],
    );
    let mut worst = [0.0f64; 3];
    let steps = (r.t0 / dt).ceil() as usize;
    let times = (0..=steps)
        .map(|k| (k as f64 * dt).min(r.t0))
        .chain(r.tau.iter().copied());
    for t in times {
        r.eval(t, &mut q, &mut qd, &mut qdd);
        crate::rnea(m, &mut data, &q, &qd, &qdd, &mut tau);
        for (j, joint) in m.joints.iter().enumerate() {
            let l = joint.limits;
            worst[0] = worst[0].max(qd[j].abs() / l.velocity);
            worst[1] = worst[1].max(qdd[j].abs() / l.acceleration);
            worst[2] = worst[2].max(tau[j].abs() / l.torque);
        }
    }
    worst
}

const PUMA_PATH: [[f64; 6]; 4] = [
    [0.0, 0.2, -0.3, 0.0, 0.3, 0.0],
    [0.8, 0.9, -0.9, 0.5, -0.2, 1.0],
    [1.5, 0.4, -0.2, 1.2, 0.5, 0.4],
    [2.0, 1.1, -1.0, 0.3, 0.1, -0.5],
];

fn puma_path() -> Vec<Vec<f64>> {
    PUMA_PATH.iter().map(|p| p.to_vec()).collect()
}

#[test]
fn every_limit_holds_and_ends_are_at_rest() {
    // Velocity, acceleration and torque limits (torque scaled to 0.5 of the defaults so that it
    // binds), viscous and Coulomb friction of the built-in Puma 560.
    for (v, a, k) in [
        (3.0, 8.0, Some(0.5)),
        (1.0, 30.0, Some(0.35)),
        (5.0, 4.0, None),
    ] {
        let (r, m) = solve(puma(v, a, k), puma_path(), 400);
        assert!(r.t0 > 0.0);
        let worst = worst_ratios(&r, &m, 1e-3);
        // Tolerance 1e-3 relative at 400 grid points: the limits hold at the grid points up to
        // rounding, and to second order in the grid step in between (observed worst excess at
        // 100 / 400 / 1600 points: velocity 2.3e-3 / 1.6e-4 / 1.0e-5, acceleration
        // 3.7e-4 / 2.1e-5 / 1.2e-6, torque none).
        for (w, what) in worst.iter().zip(["velocity", "acceleration", "torque"]) {
            assert!(
                *w <= 1.001,
                "{what} at {w} of its limit (v={v}, a={a}, k={k:?})"
            );
        }
        // Some limit is active: time-optimal means at least one constraint is tight.
        assert!(
            worst.iter().any(|&w| w > 0.98),
            "no limit is tight: {worst:?}"
        );
        // At rest at both ends: exactly zero velocity.
        let last = r.tau.len() - 1;
        assert!(r.dq[0].iter().chain(&r.dq[last]).all(|&v| v == 0.0));
        let (mut q, mut dq, mut ddq) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        r.eval(r.t0, &mut q, &mut dq, &mut ddq);
        assert!(dq.iter().all(|&v| v == 0.0));
        for (x, y) in q.iter().zip(&PUMA_PATH[3]) {
            assert!((x - y).abs() < 1e-12);
        }
    }
}

#[test]
fn torque_limits_make_it_slower_and_respect_the_viscous_bound() {
    let (free, _) = solve(puma(3.0, 8.0, None), puma_path(), 300);
    let (tight, m) = solve(puma(3.0, 8.0, Some(0.4)), puma_path(), 300);
    assert!(tight.t0 > free.t0 * 1.01, "{} vs {}", tight.t0, free.t0);
    let worst = worst_ratios(&tight, &m, 5e-4);
    assert!(worst[2] <= 1.005 && worst[2] > 0.97, "{worst:?}");
}

#[test]
fn t0_converges_with_the_grid() {
    // Observed (Puma 560, velocity + acceleration + torque limits): T0 = 1.98706, 1.97254,
    // 1.96342, 1.95831, 1.95555 s on 51..801 points; differences shrink by 2^0.67, 2^0.84,
    // 2^0.89 per doubling, i.e. first-order convergence from above (every grid's answer is
    // feasible, so it is an upper bound). Asserted: mean rate >= 0.7 and the finest two grids
    // agree to 0.5 %. The grids start at 200: a path gets at least 40 points per spline
    // segment (`trajectory::topp_grid`), so coarser ones would not be coarser.
    let t: Vec<f64> = [200, 400, 800, 1600, 3200]
        .iter()
        .map(|&n| solve(puma(3.0, 8.0, Some(0.5)), puma_path(), n + 1).0.t0)
        .collect();
    let d: Vec<f64> = t.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    let rates: Vec<f64> = d.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    let mean_rate = rates.iter().sum::<f64>() / rates.len() as f64;
    assert!(
        mean_rate >= 0.7,
        "rate {mean_rate}: T0 by grid {t:?}; differences {d:?}; rates {rates:?}"
    );
    assert!(d[3] <= 5e-3 * t[4], "{t:?}");
}

#[test]
fn trapezoid_through_a_robot_model() {
    // The single vertical-axis joint (no gravity): the same closed form through reference().
    let (l, v, a) = (2.0, 1.5, 3.0);
    let (r, m) = solve(turntable(v, a), vec![vec![0.0], vec![l]], 401);
    let exact = l / v + v / a;
    assert!((r.t0 - exact).abs() < 5e-3 * exact, "{} vs {exact}", r.t0);
    let worst = worst_ratios(&r, &m, 1e-3);
    assert!(
        worst[0] <= 1.0 + 1e-9 && worst[1] <= 1.0 + 1e-9,
        "{worst:?}"
    );
}

#[test]
fn holding_torque_beyond_the_limit_names_joint_and_position() {
    // Joint 2 of the Puma carries the arm against gravity; a tenth of its torque limit cannot.
    let model_robot = puma(3.0, 8.0, Some(0.1));
    let m = RobotModel::from_robot(&model_robot).unwrap();
    let c = cell(model_robot, waypoints(puma_path()), 100);
    let e = crate::reference(&c, OpId(0), &m).unwrap_err();
    assert_eq!(e.op, "r.move");
    match &e.kind {
        ErrorKind::TorqueAtStandstill {
            joint,
            s,
            torque,
            limit,
            ..
        } => {
            assert_eq!(joint, "q2");
            assert!((0.0..=1.0).contains(s));
            assert!(torque.abs() > *limit);
        }
        other => panic!("unexpected {other:?}"),
    }
    let text = e.to_string();
    assert!(
        text.contains("r.move") && text.contains("q2") && text.contains("s ="),
        "{text}"
    );
}

#[test]
fn equal_waypoints_are_an_error_at_their_span() {
    let r = turntable(1.0, 1.0);
    let m = RobotModel::from_robot(&r).unwrap();
    let spans: Vec<Span> = (0..4)
        .map(|k| Span::new(Default::default(), 10 * k, 10 * k + 5))
        .collect();
    let path = Path::Waypoints {
        points: vec![vec![0.0], vec![1.0], vec![1.0], vec![2.0]],
        spans: spans.clone(),
    };
    let c = cell(r, path, 50);
    let e = crate::reference(&c, OpId(0), &m).unwrap_err();
    assert_eq!(e.kind, ErrorKind::EqualWaypoints { index: 1 });
    let d = e.diagnostic(&c, OpId(0));
    assert_eq!(d.primary.map(|p| p.0), Some(spans[2]));
}

#[test]
fn two_and_three_waypoints_work() {
    let (r2, _) = solve(turntable(1.0, 2.0), vec![vec![0.0], vec![1.0]], 101);
    assert!(r2.t0 > 0.0);
    let (r3, m) = solve(
        turntable(1.0, 2.0),
        vec![vec![0.0], vec![1.0], vec![0.5]],
        201,
    );
    assert!(r3.t0 > 0.0);
    let w = worst_ratios(&r3, &m, 1e-3);
    assert!(w[0] <= 1.005 && w[1] <= 1.005, "{w:?}");
}

#[test]
fn sampled_csv_through_reference() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/tmp");
    std::fs::create_dir_all(&dir).expect("target/tmp");
    let file = dir.join("trajectory_samples.csv");
    // q = 0.5 sin(t) at t = 0, 0.1, …, 2 (in ms and mrad to exercise the scales).
    let mut text = String::from("t_ms, q_mrad\n");
    for k in 0..=20 {
        let t = 0.1 * k as f64;
        text.push_str(&format!("{}, {}\n", t * 1e3, 500.0 * t.sin()));
    }
    std::fs::write(&file, text).unwrap();
    let r = turntable(10.0, 10.0);
    let m = RobotModel::from_robot(&r).unwrap();
    let path = Path::Samples {
        written: "trajectory_samples.csv".into(),
        path: file,
        time_scale: 1e-3,
        joint_scale: 1e-3,
    };
    let c = cell(r, path, 50);
    let reference = crate::reference(&c, OpId(0), &m).unwrap();
    assert!((reference.t0 - 2.0).abs() < 1e-12);
    let (mut q, mut dq, mut ddq) = ([0.0], [0.0], [0.0]);
    for t in [0.05, 0.77, 1.5] {
        reference.eval(t, &mut q, &mut dq, &mut ddq);
        // Interpolation error of a cubic spline with h = 0.1: O(h^4) in q, O(h^2) in q''.
        assert!((q[0] - 0.5 * f64::sin(t)).abs() < 1e-5, "q at {t}");
        assert!((dq[0] - 0.5 * f64::cos(t)).abs() < 1e-3, "dq at {t}");
        assert!((ddq[0] + 0.5 * f64::sin(t)).abs() < 2e-2, "ddq at {t}");
    }
}

#[test]
fn export_samples_at_the_rate_and_ends_at_rest() {
    let (r, m) = solve(puma(3.0, 8.0, Some(0.5)), puma_path(), 200);
    let motion = export::sample(&r, 0.004);
    let n = motion.t.len();
    assert!(motion.t[n - 1] >= r.t0 && motion.t[n - 1] < r.t0 + 0.004);
    for w in motion.t.windows(2) {
        assert!((w[1] - w[0] - 0.004).abs() < 1e-12);
    }
    let table = export::evaluate(&m, motion, crate::model::Regeneration::Bus);
    let csv = export::to_csv(&table);
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("t,q1,"));
    assert!(header.ends_with(",tau6,p_total"));
    assert_eq!(header.split(',').count(), 1 + 4 * 6 + 1);
    assert_eq!(lines.count(), n);
    // Energy identity: full regeneration <= shared bus <= none.
    let e = table.energy;
    assert!(e.full <= e.bus + 1e-9 && e.bus <= e.none + 1e-9, "{e:?}");
    // Same input, same bytes.
    let again = export::evaluate(
        &m,
        export::sample(&r, 0.004),
        crate::model::Regeneration::Bus,
    );
    assert_eq!(csv, export::to_csv(&again));
}

// ---- no allocation in the per-gridpoint loops -------------------------------------------

mod counting {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;

    thread_local! {
        pub static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    }

    pub struct Counting;

    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            let _ = ALLOCATIONS.try_with(|a| a.set(a.get() + 1));
            unsafe { System.alloc(layout) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            unsafe { System.dealloc(ptr, layout) }
        }
    }
}

#[global_allocator]
static GLOBAL: counting::Counting = counting::Counting;

#[test]
fn solve_and_fill_do_not_allocate() {
    use crate::trajectory::constraints::{self, Viscous};
    use crate::trajectory::toppra::{self, Problem, Workspace};
    let model = RobotModel::from_robot(&puma(3.0, 8.0, Some(0.5))).unwrap();
    let spline = trajectory::waypoint_spline(&puma_path(), 6).unwrap();
    let mut data = crate::Data::new(&model);
    let path = trajectory::path_samples(&spline, &model, &mut data, 100);
    let bounds = model.joint_bounds();
    let mut problem = Problem::new(path.grid.clone(), constraints::rows_per_point(6));
    let mut work = Workspace::new(problem.points(), problem.rows_per_point);
    let x0 = vec![1.0; 100];
    let before = counting::ALLOCATIONS.with(|a| a.get());
    constraints::fill_problem(&path, &bounds, Viscous::Tangent(&x0), None, &mut problem);
    toppra::solve(&problem, &mut work).unwrap();
    let after = counting::ALLOCATIONS.with(|a| a.get());
    assert_eq!(after - before, 0, "allocations in fill_problem + solve");
    assert!(work.t[99] > 0.0);
}

// ---- infeasible limits and random paths ----------------------------------------------------

/// A one-link arm in a vertical plane: gravity torque 2 kg · 9.81 · 0.25 m · cos q.
fn arm(torque: f64, coulomb: f64) -> Robot {
    let mut r = turntable(1.0, 50.0);
    r.gravity = [0.0, -9.81, 0.0];
    r.limits.torque = Some(PerJoint::All(torque));
    r.friction.coulomb = Some(PerJoint::All(coulomb));
    r
}

#[test]
fn infeasible_limits_name_joint_and_position() {
    // Holding needs at most 4.905 N·m < 5 N·m everywhere, but lifting through the horizontal
    // needs 4.905 cos q + 0.5 (Coulomb) > 5 N·m for |q| < 0.41 rad, and 1 rad/s of speed
    // cannot carry the arm across (it decelerates at about 3 rad/s² there): infeasible in
    // |q| < 0.41 rad, i.e. s in [0.37, 0.63] on the path -pi/2 .. pi/2.
    let robot = arm(5.0, 0.5);
    let m = RobotModel::from_robot(&robot).unwrap();
    let half = std::f64::consts::FRAC_PI_2;
    let c = cell(robot, waypoints(vec![vec![-half], vec![half]]), 200);
    let e = crate::reference(&c, OpId(0), &m).unwrap_err();
    match &e.kind {
        ErrorKind::Infeasible { joint, s, .. } => {
            assert_eq!(joint.as_deref(), Some("q1"));
            assert!((0.37..=0.63).contains(s), "s = {s}");
        }
        other => panic!("unexpected {other:?}"),
    }
    // With a stronger motor the same path is feasible and respects the torque limit.
    let robot = arm(6.0, 0.5);
    let m = RobotModel::from_robot(&robot).unwrap();
    let c = cell(robot, waypoints(vec![vec![-half], vec![half]]), 400);
    let r = crate::reference(&c, OpId(0), &m).unwrap();
    let w = worst_ratios(&r, &m, 1e-3);
    assert!(w.iter().all(|&x| x <= 1.001), "{w:?}");
}

mod random_paths {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
        /// Any 3–5 waypoints inside a box of the Puma's workspace: either a clear error, or a
        /// trajectory at rest at both ends that respects every limit to 1 % at 300 points
        /// (the limits hold at the grid points; in between the excess is second order in the
        /// grid step with a constant that grows with the path's curvature: up to 0.33 % on
        /// these random paths, against 2e-5 on the smooth path above).
        #[test]
        fn limits_hold_on_random_paths(
            pts in proptest::collection::vec(
                proptest::collection::vec(-0.8f64..0.8, 6), 3..6)
        ) {
            let pts: Vec<Vec<f64>> = pts
                .into_iter()
                .map(|p| p.iter().zip(&PUMA_PATH[0]).map(|(d, c)| c + d).collect())
                .collect();
            let robot = puma(3.0, 8.0, Some(0.5));
            let m = RobotModel::from_robot(&robot).unwrap();
            let c = cell(robot, waypoints(pts), 300);
            match crate::reference(&c, OpId(0), &m) {
                Ok(r) => {
                    let w = worst_ratios(&r, &m, 2e-3);
                    prop_assert!(w.iter().all(|&x| x <= 1.01), "{:?}", w);
                    let last = r.dq.len() - 1;
                    prop_assert!(r.dq[0].iter().chain(&r.dq[last]).all(|&v| v == 0.0));
                }
                Err(e) => prop_assert!(!e.to_string().is_empty()),
            }
        }
    }
}

/// The 20-waypoint zigzag of `tests/cells/zigzag-20.cell` (joint values, rad).
fn zigzag(n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            let x = i as f64 / (n - 1) as f64;
            let z = if i % 2 == 1 { 1.0 } else { -1.0 };
            [
                -40.0 + 80.0 * x,
                70.0 + 8.0 * z,
                -160.0 - 10.0 * z,
                5.0 * z,
                30.0 + 6.0 * z,
                10.0 * z,
            ]
            .iter()
            .map(|d: &f64| d.to_radians())
            .collect()
        })
        .collect()
}

/// TOPP-RA's T0 is too long by about its grid spacing, and a path of many waypoints has few
/// grid points per spline segment: the grid gets at least 40 per segment. On the 20-waypoint
/// zigzag the default (200, now 760 points) is within 0.6 % of T0 on 8 000 points (1.9 % with
/// 200 before), and never below it (TOPP-RA's limits hold on whole grid intervals, so a finer
/// grid only finds a faster motion); paths of up to 6 waypoints keep the cell's 200.
#[test]
fn many_waypoints_get_a_grid_fine_enough_for_t0() {
    assert_eq!(trajectory::topp_grid(6, 200), 200);
    assert_eq!(trajectory::topp_grid(20, 200), 760);
    assert_eq!(trajectory::topp_grid(100_000, 200), 1_000_000);
    let (v, a) = (150f64.to_radians(), 400f64.to_radians());
    let (default, _) = solve(puma(v, a, None), zigzag(20), 200);
    let (fine, _) = solve(puma(v, a, None), zigzag(20), 8000);
    let excess = default.t0 / fine.t0 - 1.0;
    assert!(
        (0.0..0.006).contains(&excess),
        "T0 {} s against {} s on 8 000 points ({:+.2} %)",
        default.t0,
        fine.t0,
        100.0 * excess
    );
}
