//! Scheduling tests on small cells built in code with given energy functions: optima known in
//! closed form or by brute force over every ordering (written here, independent of the
//! compiler), the checker, infeasibility answers, LP determinism and snapshots, sweep
//! monotonicity.

use cellc::model::*;
use cellc::{Inputs, ScheduleError, ScheduleOptions};
use cellc::{Limit, SolveOptions, SolveStatus};
use cellc::{SourceMap, Span};

/// A tiny builder for cells in code.
struct B {
    cell: Cell,
}

impl B {
    fn new(name: &str) -> B {
        B {
            cell: Cell {
                name: name.into(),
                settings: Settings::default(),
                robots: Vec::new(),
                zones: Vec::new(),
                operations: Vec::new(),
                tasks: Vec::new(),
                precedences: Vec::new(),
                sources: SourceMap::default(),
            },
        }
    }
    fn robot(&mut self, name: &str) -> RobotId {
        self.cell.robots.push(Robot::new(
            name,
            RobotSource::Builtin {
                name: "puma560".into(),
            },
            Some(6),
            Span::default(),
        ));
        RobotId(self.cell.robots.len() - 1)
    }
    fn zone(&mut self, name: &str) -> ZoneId {
        self.cell.zones.push(Zone {
            name: name.into(),
            span: Span::default(),
        });
        ZoneId(self.cell.zones.len() - 1)
    }
    /// A task with operations `(name, kind, zones)`.
    fn task(
        &mut self,
        r: RobotId,
        name: &str,
        ops: Vec<(&str, OperationKind, Vec<ZoneId>)>,
    ) -> TaskId {
        let t = TaskId(self.cell.tasks.len());
        let rname = self.cell.robots[r.0].name.clone();
        let mut ids = Vec::new();
        for (n, kind, zones) in ops {
            self.cell.operations.push(Operation {
                name: n.into(),
                robot: r,
                robot_name: rname.clone(),
                task: t,
                kind,
                zones,
                duration: DurationBounds::default(),
                idle: None,
                span: Span::default(),
            });
            ids.push(OpId(self.cell.operations.len() - 1));
        }
        self.cell.tasks.push(Task {
            name: name.into(),
            robot: r,
            robot_name: rname,
            ops: ids,
            span: Span::default(),
        });
        t
    }
    fn after(&mut self, after: Node, before: Node, lag: f64) {
        self.cell.precedences.push(Precedence {
            before,
            after,
            lag,
            span: Span::default(),
        });
    }
}

/// `c / d + k d^2` on `[lo, hi]`: convex for c, k >= 0.
fn poly(c: f64, k: f64, lo: f64, hi: f64) -> OperationKind {
    OperationKind::Given(EnergyFunction::Polynomial {
        terms: vec![(-1, c), (2, k)],
        min: lo,
        max: hi,
    })
}

fn hold(d: f64, p: f64) -> OperationKind {
    OperationKind::Hold {
        duration: d,
        longest: d,
        power: p,
    }
}

fn opts() -> SolveOptions {
    SolveOptions {
        time_limit: Some(60.0),
        gap: 1e-9,
        threads: Some(1),
        seed: 0,
        ..Default::default()
    }
}

/// The scheduler's options around `o` (default pair bounds and LNS).
fn sched(o: &SolveOptions) -> ScheduleOptions {
    o.clone().into()
}

fn inputs(cell: &Cell) -> Inputs {
    Inputs::from_cell(cell, &[], Scaling::Dynamic).expect("inputs")
}

fn abs(seconds: f64) -> Option<CycleBound> {
    Some(CycleBound::Absolute {
        seconds,
        span: Span::default(),
    })
}

#[test]
fn two_robots_one_zone_matches_closed_form() {
    // E_A = a/d, E_B = b/d, both in one zone: d_A + d_B <= C; Lagrange gives
    // E* = (sqrt(a) + sqrt(b))^2 / C.
    let mut b = B::new("closed form");
    let (r1, r2) = (b.robot("R1"), b.robot("R2"));
    let z = b.zone("press");
    b.task(r1, "t", vec![("a", poly(8.0, 0.0, 2.0, 10.0), vec![z])]);
    b.task(r2, "t", vec![("b", poly(9.0, 0.0, 3.0, 15.0), vec![z])]);
    b.cell.settings.pwl_tolerance = PwlTolerance::Relative(1e-4);
    let cell = b.cell;
    let inp = inputs(&cell);
    let s = cellc::solve(&cell, &inp, abs(10.0), &sched(&opts())).expect("solve");
    assert_eq!(s.status, SolveStatus::Optimal);
    assert!(
        (s.min_cycle.seconds - 5.0).abs() < 1e-6,
        "min cycle {}",
        s.min_cycle.seconds
    );
    let exact = (8f64.sqrt() + 3.0).powi(2) / 10.0;
    let e = s.check.energy.total;
    assert!(s.check.ok(), "{:?}", s.check.violations);
    // True energy at the MILP's durations: within the PWL tolerance of the optimum, never below.
    assert!(
        e >= exact - 1e-9 && e <= exact * (1.0 + 1e-4) + 1e-9,
        "{e} vs {exact}"
    );
    // The MILP objective (chords above the function) is within tolerance of the true energy.
    assert!(s.objective >= e - 1e-6 && s.objective <= e * (1.0 + 1e-4) + 1e-6);
}

/// `(c, k, lo, hi)` of `c / d + k d^2`.
type Poly = (f64, f64, f64, f64);

/// Brute force: for every assignment of the order decisions, the fixed-order problem is convex;
/// solve it as an LP with 400 tangents per function (a lower bound) and evaluate the true energy
/// at its solution (an upper bound). Independent of the compiler: rows written here from the
/// cell's definition.
fn brute_force(
    cell: &Cell,
    polys: &[Poly],
    inp: &Inputs,
    bound: f64,
    pairs: &[(Vec<OpId>, Vec<OpId>)],
) -> (f64, f64) {
    use highs::{HighsModelStatus, RowProblem, Sense};
    let n = cell.operations.len();
    let (mut best_lb, mut best_ub) = (f64::INFINITY, f64::INFINITY);
    for mask in 0..(1u32 << pairs.len()) {
        let mut pb = RowProblem::default();
        let mut cost = vec![0.0; 3 * n + 1];
        let cyc = 3 * n;
        // Idle: home power over (C - task spans), end-pose power over gaps inside tasks.
        for (r, _) in cell.robots.iter().enumerate() {
            let hp = inp.home_power[r];
            cost[cyc] += hp;
            for t in cell.tasks.iter().filter(|t| t.robot.0 == r) {
                let (f, l) = (t.ops[0].0, t.ops[t.ops.len() - 1].0);
                cost[l] -= hp;
                cost[n + l] -= hp;
                cost[f] += hp;
                for w in t.ops.windows(2) {
                    let (a, b) = (w[0].0, w[1].0);
                    let p = inp.ops[a].hold_power_end;
                    cost[b] += p;
                    cost[a] -= p;
                    cost[n + a] -= p;
                }
            }
        }
        for i in 0..n {
            cost[2 * n + i] = 1.0;
        }
        let mut cols = Vec::new();
        for &c in cost.iter().take(n) {
            cols.push(pb.add_column(c, 0.0..=bound));
        }
        for i in 0..n {
            cols.push(pb.add_column(cost[n + i], polys[i].2..=polys[i].3));
        }
        for i in 0..n {
            cols.push(pb.add_column(cost[2 * n + i], -1e9..=1e9));
        }
        cols.push(pb.add_column(cost[cyc], 0.0..=bound));
        let (s, d, e, c) = (
            |i: usize| cols[i],
            |i: usize| cols[n + i],
            |i: usize| cols[2 * n + i],
            cols[cyc],
        );
        // start_b >= start_a + d_a (+ lag)
        let before = |pb: &mut RowProblem, a: usize, b: usize, lag: f64| {
            pb.add_row(lag.., [(s(b), 1.0), (s(a), -1.0), (d(a), -1.0)]);
        };
        for t in &cell.tasks {
            for w in t.ops.windows(2) {
                before(&mut pb, w[0].0, w[1].0, 0.0);
            }
            let l = t.ops[t.ops.len() - 1].0;
            pb.add_row(0.0.., [(c, 1.0), (s(l), -1.0), (d(l), -1.0)]);
        }
        for p in &cell.precedences {
            let a = match p.before {
                Node::Op(o) => o,
                Node::Task(t) => *cell.tasks[t.0].ops.last().unwrap(),
            }
            .0;
            let b = match p.after {
                Node::Op(o) => o,
                Node::Task(t) => cell.tasks[t.0].ops[0],
            }
            .0;
            before(&mut pb, a, b, p.lag);
        }
        for (k, (x, y)) in pairs.iter().enumerate() {
            // x = [first, last] of one side, y of the other.
            if mask & (1 << k) != 0 {
                before(&mut pb, x[1].0, y[0].0, 0.0);
            } else {
                before(&mut pb, y[1].0, x[0].0, 0.0);
            }
        }
        for (i, &(cc, kk, lo, hi)) in polys.iter().enumerate() {
            for q in 0..400 {
                let x0 = lo + (hi - lo) * q as f64 / 399.0;
                let f = cc / x0 + kk * x0 * x0;
                let g = -cc / (x0 * x0) + 2.0 * kk * x0;
                // e - g d >= f - g x0
                pb.add_row((f - g * x0).., [(e(i), 1.0), (d(i), -g)]);
            }
        }
        let solved = pb.optimise(Sense::Minimise).solve();
        if solved.status() != HighsModelStatus::Optimal {
            continue;
        }
        let x = solved.get_solution().columns().to_vec();
        let lb = solved.objective_value();
        let durs: Vec<f64> = (0..n).map(|i| x[n + i]).collect();
        let starts: Vec<f64> = (0..n).map(|i| x[i]).collect();
        let ub = cellc::schedule_energy(cell, inp, &starts, &durs, x[cyc]).total;
        best_lb = best_lb.min(lb);
        best_ub = best_ub.min(ub);
    }
    (best_lb, best_ub)
}

#[test]
fn three_robots_two_zones_match_brute_force_over_all_orderings() {
    let mut b = B::new("brute force");
    let (r1, r2, r3) = (b.robot("R1"), b.robot("R2"), b.robot("R3"));
    let (z1, z2) = (b.zone("z1"), b.zone("z2"));
    let polys: Vec<Poly> = vec![
        (20.0, 0.3, 1.0, 6.0), // R1.a1
        (6.0, 0.1, 0.5, 4.0),  // R1.a2
        (30.0, 0.2, 1.5, 8.0), // R1.b1
        (15.0, 0.5, 1.0, 5.0), // R2.c1
        (12.0, 0.2, 1.0, 6.0), // R2.c2
        (25.0, 0.1, 2.0, 9.0), // R3.d1
    ];
    let k = |i: usize| poly(polys[i].0, polys[i].1, polys[i].2, polys[i].3);
    let ta = b.task(r1, "a", vec![("a1", k(0), vec![z1]), ("a2", k(1), vec![])]);
    let tb = b.task(r1, "b", vec![("b1", k(2), vec![z2])]);
    b.task(
        r2,
        "c",
        vec![("c1", k(3), vec![z1]), ("c2", k(4), vec![z2])],
    );
    b.task(r3, "d", vec![("d1", k(5), vec![z2])]);
    b.after(Node::Op(OpId(5)), Node::Op(OpId(0)), 0.5);
    b.cell.settings.pwl_tolerance = PwlTolerance::Relative(1e-3);
    let cell = b.cell;
    let mut inp = inputs(&cell);
    inp.home_power = vec![4.0, 2.5, 1.0];
    inp.ops[0].hold_power_end = 3.0; // R1 waits after a1 at its end pose
    inp.ops[3].hold_power_end = 1.5;
    let o = |i: usize| OpId(i);
    let (ta, tb) = (&cell.tasks[ta.0], &cell.tasks[tb.0]);
    let pairs = vec![
        (vec![o(0), o(0)], vec![o(3), o(3)]), // z1: a1 | c1
        (vec![o(2), o(2)], vec![o(4), o(4)]), // z2: b1 | c2
        (vec![o(2), o(2)], vec![o(5), o(5)]), // z2: b1 | d1
        (vec![o(4), o(4)], vec![o(5), o(5)]), // z2: c2 | d1
        (
            vec![ta.ops[0], *ta.ops.last().unwrap()],
            vec![tb.ops[0], *tb.ops.last().unwrap()],
        ), // R1: a | b
    ];
    let mc = cellc::min_cycle(&cell, &inp, &sched(&opts())).expect("min cycle");
    for ratio in [1.0, 1.15, 1.4] {
        let bound = ratio * mc.seconds;
        let s = cellc::solve_at(&cell, &inp, bound, &mc, &sched(&opts())).expect("solve");
        assert_eq!(s.status, SolveStatus::Optimal);
        assert!(s.check.ok(), "{:?}", s.check.violations);
        let (lb, ub) = brute_force(&cell, &polys, &inp, bound, &pairs);
        let e = s.check.energy.total;
        assert!(lb.is_finite() && ub.is_finite());
        // Tangent LPs bound the true optimum from below, their true energies from above.
        assert!(ub - lb < 1e-3 * ub, "brute force not converged: {lb} {ub}");
        assert!(
            e >= lb - 1e-6,
            "ratio {ratio}: MILP schedule {e} below the optimum {lb}"
        );
        assert!(
            e <= ub * (1.0 + 1e-3) + 1e-6,
            "ratio {ratio}: MILP {e} vs brute force {ub}"
        );
        assert!(s.objective >= e - 1e-6 && s.objective <= ub * (1.0 + 1e-3) + 1e-6);
    }
    // The minimum cycle time is the brute force's least makespan at T0: also by enumeration.
    let n = cell.operations.len();
    let t0: Vec<f64> = (0..n).map(|i| polys[i].2).collect();
    let mut best = f64::INFINITY;
    for mask in 0..(1u32 << pairs.len()) {
        // Longest path with the chosen orders (Bellman–Ford style relaxation, n rounds).
        let mut es = vec![0.0f64; n];
        let mut edges: Vec<(usize, usize, f64)> = Vec::new();
        for t in &cell.tasks {
            for w in t.ops.windows(2) {
                edges.push((w[0].0, w[1].0, 0.0));
            }
        }
        edges.push((0, 5, 0.5));
        for (k, (x, y)) in pairs.iter().enumerate() {
            if mask & (1 << k) != 0 {
                edges.push((x[1].0, y[0].0, 0.0));
            } else {
                edges.push((y[1].0, x[0].0, 0.0));
            }
        }
        let mut cyclic = false;
        for round in 0..=n {
            let mut changed = false;
            for &(a, b2, lag) in &edges {
                if es[a] + t0[a] + lag > es[b2] + 1e-12 {
                    es[b2] = es[a] + t0[a] + lag;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
            if round == n {
                cyclic = true;
            }
        }
        if !cyclic {
            best = best.min((0..n).map(|i| es[i] + t0[i]).fold(0.0, f64::max));
        }
    }
    assert!((mc.seconds - best).abs() < 1e-6, "{} vs {best}", mc.seconds);
}

#[test]
fn nonconvex_table_uses_incremental_binaries_and_finds_the_best_breakpoint() {
    // E(d) linear between (1,10) (2,3) (3,6) (4,5.5): slopes -7, 3, -0.5, not convex. R2 holds
    // for 4 s, so the cycle is 4 s and R1 idles 4 - d at 1 W: totals 13, 5, 7, 5.5 at the
    // breakpoints (linear in between), so the optimum is 5 at d = 2.
    let mut b = B::new("nonconvex");
    let (r1, r2) = (b.robot("R1"), b.robot("R2"));
    let table = EnergyFunction::Table(vec![(1.0, 10.0), (2.0, 3.0), (3.0, 6.0), (4.0, 5.5)]);
    b.task(r1, "t", vec![("a", OperationKind::Given(table), vec![])]);
    b.task(r2, "t", vec![("h", hold(4.0, 0.0), vec![])]);
    let cell = b.cell;
    let mut inp = inputs(&cell);
    inp.home_power = vec![1.0, 0.0];
    let s = cellc::solve(&cell, &inp, None, &sched(&opts())).expect("solve");
    assert!((s.min_cycle.seconds - 4.0).abs() < 1e-9);
    // One binary, at the one concave breakpoint (slope 3 then -0.5); the convex one (-7 then 3)
    // needs only the continuous order of the segments.
    assert_eq!(s.compiled.problem.num_integer(), 1, "incremental binaries");
    assert!(
        (s.check.energy.total - 5.0).abs() < 1e-6,
        "{}",
        s.check.energy.total
    );
    assert!((s.ops[0].duration - 2.0).abs() < 1e-6);
    assert!((s.objective - 5.0).abs() < 1e-6);
}

#[test]
fn power_saving_mode_applies_only_to_long_enough_idle() {
    // R1: two 1 s holds in one task, the second after R2's 6 s hold; R2 then holds 3 s more in
    // another task. Home 50 W, after R1.a 40 W; brakes at 5 W after 2 s.
    let mut b = B::new("modes");
    let (r1, r2) = (b.robot("R1"), b.robot("R2"));
    b.task(
        r1,
        "t",
        vec![("a", hold(1.0, 0.0), vec![]), ("b", hold(1.0, 0.0), vec![])],
    );
    b.task(r2, "u", vec![("x", hold(6.0, 0.0), vec![])]);
    b.task(r2, "v", vec![("y", hold(3.0, 0.0), vec![])]);
    b.after(Node::Op(OpId(1)), Node::Op(OpId(2)), 0.0);
    b.cell.robots[0].modes.push(PowerMode {
        name: "brakes".into(),
        min_idle: 2.0,
        power: 5.0,
        span: Span::default(),
    });
    let cell = b.cell;
    let mut inp = inputs(&cell);
    inp.home_power = vec![50.0, 0.0];
    inp.ops[0].hold_power_end = 40.0;
    let s = cellc::solve(&cell, &inp, abs(9.0), &sched(&opts())).expect("solve");
    assert!(s.check.ok(), "{:?}", s.check.violations);
    // Minimum cycle: x (6) then b (1) or y (3) after x: max(6 + 1, 6 + 3) = 9.
    assert!((s.min_cycle.seconds - 9.0).abs() < 1e-9);
    // By hand: R1 busy 2 s; the best is a at [0,1] or later... the gap a→b and the home wrap sum
    // to 7 s; both can be >= 2 s (brakes, 5 W): e.g. a at 2..3 (home gap 2 s before), gap 3..6 (3 s),
    // b 6..7, wrap 7..9 + 0..2 = 4 s. Total 7 s * 5 W = 35 J.
    assert!(
        (s.check.energy.total - 35.0).abs() < 1e-6,
        "{}",
        s.check.energy.total
    );
    assert!((s.objective - 35.0).abs() < 1e-6, "{}", s.objective);
}

#[test]
fn bound_below_minimum_says_so_and_names_the_binding_zone() {
    let mut b = B::new("infeasible");
    let (r1, r2) = (b.robot("R1"), b.robot("R2"));
    let z = b.zone("press");
    b.task(r1, "t", vec![("a", poly(8.0, 0.0, 2.0, 10.0), vec![z])]);
    b.task(r2, "t", vec![("b", poly(9.0, 0.0, 3.0, 15.0), vec![z])]);
    let cell = b.cell;
    let inp = inputs(&cell);
    let err = cellc::solve(&cell, &inp, abs(4.0), &sched(&opts())).unwrap_err();
    match &err {
        ScheduleError::BelowMinimum {
            bound,
            minimum,
            binding,
        } => {
            assert_eq!(*bound, 4.0);
            assert!((minimum - 5.0).abs() < 1e-9);
            assert_eq!(
                *binding,
                Some(cellc::Binding::Zone {
                    zone: ZoneId(0),
                    minimum: 5.0
                })
            );
        }
        e => panic!("unexpected {e:?}"),
    }
    let d = err.to_diagnostic(&cell);
    assert!(
        d.message
            .contains("below the cell's minimum cycle time 5.000 s"),
        "{}",
        d.message
    );
    assert!(d.notes.iter().any(|n| n.contains("zone `press`")));
}

#[test]
fn bound_below_a_precedence_chain_names_the_chain() {
    let mut b = B::new("chain");
    let (r1, r2) = (b.robot("R1"), b.robot("R2"));
    b.task(r1, "t", vec![("a", hold(2.0, 10.0), vec![])]);
    b.task(r2, "t", vec![("b", hold(3.0, 10.0), vec![])]);
    b.after(Node::Op(OpId(1)), Node::Op(OpId(0)), 1.0);
    let cell = b.cell;
    let inp = inputs(&cell);
    let err = cellc::solve(&cell, &inp, abs(5.5), &sched(&opts())).unwrap_err();
    let ScheduleError::BelowMinimum {
        minimum, binding, ..
    } = &err
    else {
        panic!("{err:?}")
    };
    assert!((minimum - 6.0).abs() < 1e-9);
    let Some(cellc::Binding::Chain { ops, length, .. }) = binding else {
        panic!("{binding:?}")
    };
    assert_eq!(ops, &vec![OpId(0), OpId(1)]);
    assert!((length - 6.0).abs() < 1e-9);
    let d = err.to_diagnostic(&cell);
    assert!(
        d.notes.iter().any(|n| n.contains("R1.a -> R2.b")),
        "{:?}",
        d.notes
    );
}

#[test]
fn relative_bound_below_100_percent_is_infeasible_with_the_minimum() {
    let mut b = B::new("relative");
    let r1 = b.robot("R1");
    b.task(r1, "t", vec![("a", poly(8.0, 0.0, 2.0, 10.0), vec![])]);
    let cell = b.cell;
    let inp = inputs(&cell);
    let bound = Some(CycleBound::RelativeToMinimum {
        ratio: 0.9,
        span: Span::default(),
    });
    let err = cellc::solve(&cell, &inp, bound, &sched(&opts())).unwrap_err();
    assert!(
        matches!(err, ScheduleError::BelowMinimum { minimum, .. } if (minimum - 2.0).abs() < 1e-9)
    );
}

/// A deterministic cell generator (LCG), with given convex energy functions.
fn generated(
    robots: usize,
    ops_per_task: usize,
    tasks_per_robot: usize,
    zones: usize,
    seed: u64,
) -> Cell {
    let mut state = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut rnd = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) as f64) / (1u64 << 31) as f64
    };
    let mut b = B::new("generated");
    let zs: Vec<ZoneId> = (0..zones).map(|z| b.zone(&format!("z{z}"))).collect();
    for r in 0..robots {
        let rid = b.robot(&format!("R{}", r + 1));
        for t in 0..tasks_per_robot {
            let ops = (0..ops_per_task)
                .map(|o| {
                    let t0 = 1.0 + 3.0 * rnd();
                    let c = 10.0 + 50.0 * rnd();
                    let in_zone = rnd() < 0.5;
                    let z = zs[(rnd() * zones as f64) as usize % zones];
                    (
                        format!("o{t}_{o}"),
                        poly(c * t0, 0.05 * rnd(), t0, 3.0 * t0),
                        if in_zone { vec![z] } else { vec![] },
                    )
                })
                .collect::<Vec<_>>();
            let ops: Vec<(&str, OperationKind, Vec<ZoneId>)> = ops
                .iter()
                .map(|(n, k, z)| (n.as_str(), k.clone(), z.clone()))
                .collect();
            b.task(rid, &format!("t{t}"), ops);
        }
    }
    b.cell
}

#[test]
fn sweep_energy_never_increases_with_the_bound_when_holding_power_is_zero() {
    let cell = generated(3, 2, 2, 2, 7);
    let inp = inputs(&cell);
    assert!(inp.home_power.iter().all(|&p| p == 0.0));
    let mc = cellc::min_cycle(&cell, &inp, &sched(&opts())).expect("min cycle");
    let mut last = f64::INFINITY;
    for k in 0..8 {
        let bound = mc.seconds * (1.0 + 0.05 * k as f64);
        let s = cellc::solve_at(&cell, &inp, bound, &mc, &sched(&opts())).expect("solve");
        assert!(s.check.ok(), "{:?}", s.check.violations);
        // The MILP objective is exact for its PWL, so monotone up to the solver's gap.
        assert!(
            s.objective <= last * (1.0 + 1e-6) + 1e-9,
            "bound {bound}: {} > {last}",
            s.objective
        );
        last = s.objective;
    }
}

#[test]
fn lp_text_is_deterministic_and_snapshotted() {
    let cell = generated(2, 2, 2, 1, 3);
    let inp = inputs(&cell);
    let c1 = cellc::compile(&cell, &inp, cellc::Goal::Energy { bound: 20.0 }).expect("compile");
    let c2 = cellc::compile(&cell, &inp, cellc::Goal::Energy { bound: 20.0 }).expect("compile");
    let lp = c1.problem.to_lp();
    assert_eq!(lp, c2.problem.to_lp());
    assert_eq!(c1.problem.to_mps(), c2.problem.to_mps());
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots/lp");
    settings.bind(|| insta::assert_snapshot!("generated_2x2x2", lp));
}

#[test]
fn lp_file_read_back_by_highs_gives_the_same_optimum() {
    use std::ffi::CString;
    let cell = generated(2, 2, 2, 1, 5);
    let inp = inputs(&cell);
    let c = cellc::compile(&cell, &inp, cellc::Goal::Energy { bound: 25.0 }).expect("compile");
    let ours = c.problem.solve(&opts()).expect("options");
    assert_eq!(ours.status, SolveStatus::Optimal);
    let dir = std::env::temp_dir().join(format!("cellc-lp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (ext, text) in [("lp", c.problem.to_lp()), ("mps", c.problem.to_mps())] {
        let path = dir.join(format!("m.{ext}"));
        std::fs::write(&path, text).unwrap();
        let cpath = CString::new(path.to_string_lossy().as_bytes()).unwrap();
        unsafe {
            let h = highs_sys::Highs_create();
            highs_sys::Highs_setBoolOptionValue(h, c"output_flag".as_ptr(), 0);
            assert_eq!(
                highs_sys::Highs_readModel(h, cpath.as_ptr()),
                0,
                "{ext} not read"
            );
            assert_eq!(highs_sys::Highs_run(h), 0);
            let obj = highs_sys::Highs_getObjectiveValue(h);
            highs_sys::Highs_destroy(h);
            assert!(
                (obj - ours.objective).abs() < 1e-6 * (1.0 + obj.abs()),
                "{ext}: {obj} vs {}",
                ours.objective
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn time_limit_returns_the_best_schedule_not_an_error() {
    let cell = generated(6, 3, 3, 4, 11);
    let inp = inputs(&cell);
    let o = SolveOptions {
        time_limit: Some(0.05),
        ..opts()
    };
    let mc = cellc::min_cycle(
        &cell,
        &inp,
        &sched(&SolveOptions {
            time_limit: Some(5.0),
            ..opts()
        }),
    )
    .expect("min cycle");
    match cellc::solve_at(&cell, &inp, 1.2 * mc.seconds, &mc, &sched(&o)) {
        Ok(s) => {
            assert!(s.check.ok(), "{:?}", s.check.violations);
            assert!(s.best_bound <= s.objective + 1e-6);
            if s.status == SolveStatus::Stopped(Limit::Time) {
                assert!(s.gap >= 0.0);
            }
        }
        Err(ScheduleError::NoSolution { .. }) => {}
        Err(e) => panic!("{e:?}"),
    }
}

const TEN: cellc::generate::Shape = cellc::generate::Shape {
    robots: 10,
    tasks: 3,
    ops: 5,
    zones: 8,
};

#[test]
fn generated_line_cell_has_the_stated_topology() {
    use cellc::generate;
    for seed in 1..=3 {
        let cell = generate::line(TEN, seed);
        let layout = generate::line_zone_robots(10, 8, seed);
        assert_eq!(layout.len(), 8);
        // Each zone: 2 or 3 consecutive robots, and only they have operations in it.
        for (z, rs) in layout.iter().enumerate() {
            assert!(rs.len() == 2 || rs.len() == 3, "zone {z}: {rs:?}");
            assert!(rs.windows(2).all(|w| w[1] == w[0] + 1), "zone {z}: {rs:?}");
            for op in &cell.operations {
                if op.zones.contains(&ZoneId(z)) {
                    assert!(
                        rs.contains(&op.robot.0),
                        "zone {z}: {}",
                        op.qualified_name()
                    );
                }
            }
        }
        // The robot graph (an edge where two robots have operations in one zone).
        let mut edge = [[false; 10]; 10];
        for z in 0..8 {
            let users: Vec<usize> = (0..10)
                .filter(|&r| {
                    cell.operations
                        .iter()
                        .any(|o| o.robot.0 == r && o.zones.contains(&ZoneId(z)))
                })
                .collect();
            for &a in &users {
                for &b in &users {
                    if a != b {
                        edge[a][b] = true;
                        assert!(
                            a.abs_diff(b) <= 2,
                            "zone {z} joins R{} and R{}",
                            a + 1,
                            b + 1
                        );
                    }
                }
            }
        }
        let degree = edge.iter().flatten().filter(|&&e| e).count() as f64 / 10.0;
        assert!(
            (1.4..=2.6).contains(&degree),
            "seed {seed}: degree {degree}"
        );
        // About half the operations in a zone, as in `generate::cell`.
        let in_zone = cell
            .operations
            .iter()
            .filter(|o| !o.zones.is_empty())
            .count();
        assert!(
            (50..=100).contains(&in_zone),
            "seed {seed}: {in_zone} of 150"
        );
        assert_eq!(cell.operations.len(), 150);
        assert_eq!(cell.tasks.len(), 30);
    }
}

#[test]
fn line_and_dense_cells_share_energy_functions_tasks_and_precedences() {
    use cellc::generate;
    let (line, dense) = (generate::line(TEN, 2), generate::cell(TEN, 2));
    assert_eq!(line.operations.len(), dense.operations.len());
    for (a, b) in line.operations.iter().zip(&dense.operations) {
        assert_eq!(a.kind, b.kind);
        assert_eq!(a.task, b.task);
        // Same draw "in a zone?"; a line robot touches at least one zone.
        assert_eq!(a.zones.is_empty(), b.zones.is_empty());
    }
    assert_eq!(line.precedences, dense.precedences);
    // Dense: every zone is shared by most robots.
    for z in 0..8 {
        let users = (0..10)
            .filter(|&r| {
                dense
                    .operations
                    .iter()
                    .any(|o| o.robot.0 == r && o.zones.contains(&ZoneId(z)))
            })
            .count();
        assert!(users >= 4, "dense zone {z}: {users} robots");
    }
}

#[test]
fn a_rejected_highs_option_is_an_error_naming_it() {
    use cellc::{HighsOption, SolveError};
    let cell = generated(2, 2, 2, 1, 5);
    let inp = inputs(&cell);
    let c = cellc::compile(&cell, &inp, cellc::Goal::Energy { bound: 25.0 }).expect("compile");
    for (name, value) in [
        ("no_such_option", "1"),
        ("mip_rel_gap", "abc"),
        ("threads", "1.5"),
    ] {
        let o = SolveOptions {
            highs: vec![HighsOption {
                name: name.into(),
                value: value.into(),
            }],
            ..opts()
        };
        let expected = SolveError::Option {
            name: name.into(),
            value: value.into(),
        };
        assert_eq!(o.check(), Err(expected.clone()));
        assert_eq!(c.problem.solve(&o), Err(expected.clone()));
        assert_eq!(
            cellc::solve(&cell, &inp, abs(25.0), &sched(&o)).unwrap_err(),
            ScheduleError::Solver(expected)
        );
    }
    let ok = SolveOptions {
        highs: vec![HighsOption {
            name: "mip_heuristic_effort".into(),
            value: "0.2".into(),
        }],
        ..opts()
    };
    assert_eq!(ok.check(), Ok(()));
    assert_eq!(
        c.problem.solve(&ok).expect("options").status,
        SolveStatus::Optimal
    );
}

#[test]
fn a_node_limit_is_reported_as_a_node_limit_not_a_time_limit() {
    let cell = generated(6, 3, 3, 4, 11);
    let inp = inputs(&cell);
    let mc = cellc::min_cycle(&cell, &inp, &sched(&opts())).expect("min cycle");
    let goal = cellc::Goal::Energy {
        bound: 1.2 * mc.seconds,
    };
    let c = cellc::compile(&cell, &inp, goal).expect("compile");
    let sol = c
        .problem
        .solve_limited(&opts(), &[], Some(1))
        .expect("options");
    assert!(
        matches!(
            sol.status,
            SolveStatus::Stopped(Limit::Nodes) | SolveStatus::StoppedNoSolution(Limit::Nodes)
        ),
        "{:?}",
        sol.status
    );
    assert_eq!(sol.status.has_solution(), !sol.values.is_empty());
}

#[test]
fn the_checker_reports_every_kind_of_violation() {
    // R1: tasks t (a, b) and u (c); R2: task v (x). a and x share the press; x after b + 1 s.
    let mut b = B::new("violations");
    let (r1, r2) = (b.robot("R1"), b.robot("R2"));
    let z = b.zone("press");
    b.task(
        r1,
        "t",
        vec![
            ("a", poly(8.0, 0.0, 1.0, 2.0), vec![z]),
            ("b", hold(1.0, 0.0), vec![]),
        ],
    );
    b.task(r1, "u", vec![("c", hold(1.0, 0.0), vec![])]);
    b.task(r2, "v", vec![("x", hold(1.0, 0.0), vec![z])]);
    b.after(Node::Op(OpId(3)), Node::Op(OpId(1)), 1.0);
    let cell = b.cell;
    let inp = inputs(&cell);
    // a lasts 3 s (over its 2 s) from -1 s; b starts inside a; c overlaps a and b (so the tasks
    // interleave); x overlaps a in the press and starts before b ends; the cycle of 4 s exceeds
    // the bound of 3 s.
    let start = [-1.0, 1.0, 1.5, 0.5];
    let dur = [3.0, 1.0, 1.0, 1.0];
    let r = cellc::check(&cell, &inp, 3.0, &start, &dur, 4.0, 1e-9);
    let expect = [
        "duration of R1.a is 3.000000 s, outside [1.000000, 2.000000] s",
        "R1.a starts before the cycle (-1.000000 s)",
        "cycle time 4.000000 s exceeds the bound 3.000000 s",
        "task R1.t: R1.b starts 1.000000 s before R1.a ends",
        "precedence #1: R2.x starts -1.500000 s after R1.b ends, lag 1.000000 s required",
        "robot R1: R1.a and R1.b overlap by 1.000000 s",
        "robot R1: R1.a and R1.c overlap by 0.500000 s",
        "robot R1: R1.b and R1.c overlap by 0.500000 s",
        "zone press: R1.a..R1.a and R2.x..R2.x overlap by 1.000000 s",
        "tasks R1.t and R1.u interleave by 0.500000 s",
    ];
    assert_eq!(r.violations, expect, "{:#?}", r.violations);
}

/// `idle P (MODE P)` on an operation: the power at its end pose, and a mode's power there, as
/// data; in a robot's body, the same at home. R1 holds a (1 s) then b (1 s) after R2's 6 s hold
/// x, in a 9 s cycle; R1 at home 50 W, brakes 5 W after 2 s; after a 40 W. a's gap g and the
/// home gap 7 − g share R1's 7 idle seconds (R2 idles 3 s at home at 0 W). By hand:
/// - brakes 5 W everywhere: 7 s × 5 W = 35 J (both gaps ≥ 2 s, or one of 7 s);
/// - brakes 1 W after a: g = 7 (a at 0..1, b at 8..9), 7 J; a home gap of 2 s or more costs
///   5 W a second, a shorter one 50 W;
/// - and brakes 0.5 W at home: g = 0 (a at 5..6, b at 6..7), home 7 s × 0.5 W = 3.5 J.
#[test]
fn idle_power_given_per_pose_and_mode() {
    let text = |op_modes: &str, home_modes: &str| {
        format!(
            "robot R1: puma560 {{\n    standstill {{ brakes after 2 s at 5 W }}\n    idle 50 W{home_modes}\n}}\n\
             robot R2: puma560 {{ idle 0 W }}\n\
             task R1.t {{\n    hold a 1 s at 0 W idle 40 W{op_modes}\n    hold b 1 s at 0 W\n}}\n\
             task R2.u {{\n    hold x 6 s at 0 W\n}}\n\
             precedence R1.b after R2.x\n"
        )
    };
    for (op_modes, home_modes, expect) in [
        ("", "", 35.0),
        (" (brakes 1 W)", "", 7.0),
        (" (brakes 1 W)", " (brakes 0.5 W)", 3.5),
    ] {
        let t = text(op_modes, home_modes);
        let (cell, _) = match cellc::load_str("idle.cell", &t) {
            Ok(l) => l,
            Err(f) => panic!("does not lower:\n{t}\n{}", f.render()),
        };
        let inp = inputs(&cell);
        assert_eq!(
            (inp.ops[0].hold_power_end, inp.home_power.clone()),
            (40.0, vec![50.0, 0.0])
        );
        let s = cellc::solve(&cell, &inp, abs(9.0), &sched(&opts())).expect("solve");
        assert!(s.check.ok(), "{:?}", s.check.violations);
        assert!(
            (s.objective - expect).abs() < 1e-6 && (s.check.energy.total - expect).abs() < 1e-6,
            "{op_modes}/{home_modes}: objective {}, checked {}, expected {expect}",
            s.objective,
            s.check.energy.total
        );
        // The formatter keeps both clauses.
        let f = cellc::format_cell(&t, Default::default()).expect("formats");
        assert!(f.contains(&format!("idle 40 W{op_modes}")), "{f}");
    }
}

/// A flexible `hold` (1 s .. 8 s) is a stay during which the robot may use a power-saving mode.
/// R1 stays w then holds b (1 s) after R2's 6 s hold x, in a 9 s cycle: 8 s to spend in w, in
/// the wait after it (both at w's pose: 50 W, brakes 2 W after 2 s) or at home (50 W; braking
/// there costs 60 W, so never). By hand: w for 8 s braked, 16 J (any split of the 8 s between w
/// and the wait after it, both of 2 s or more, is the same); were w's time always paid at its
/// own 50 W, the best would be w for 1 s (50 J) and a 7 s braked wait (14 J): 64 J.
#[test]
fn a_flexible_hold_may_be_spent_in_a_power_saving_mode() {
    let text = "robot R1: puma560 {\n    standstill { brakes after 2 s at 60 W }\n    idle 50 W\n}\n\
                robot R2: puma560 { idle 0 W }\n\
                task R1.t {\n    hold w 1 s .. 8 s at 50 W idle 50 W (brakes 2 W)\n    hold b 1 s at 0 W\n}\n\
                task R2.u {\n    hold x 6 s at 0 W\n}\n\
                precedence R1.b after R2.x\n";
    let (cell, _) = match cellc::load_str("flexible.cell", text) {
        Ok(l) => l,
        Err(f) => panic!("does not lower:\n{text}\n{}", f.render()),
    };
    let inp = inputs(&cell);
    assert_eq!((inp.ops[0].min, inp.ops[0].max), (1.0, 8.0));
    let s = cellc::solve(&cell, &inp, abs(9.0), &sched(&opts())).expect("solve");
    assert!(s.check.ok(), "{:?}", s.check.violations);
    assert!(
        (s.objective - 16.0).abs() < 1e-6 && (s.check.energy.total - 16.0).abs() < 1e-6,
        "objective {}, checked {}",
        s.objective,
        s.check.energy.total
    );
}
