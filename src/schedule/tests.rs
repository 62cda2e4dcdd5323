//! White-box tests of the large-neighbourhood search (`lns`) and the pair bounds (`bound`):
//! they call those passes directly, so they live in the crate.

use crate::model::*;
use crate::schedule::{self, Inputs, ScheduleOptions};
use crate::{SolveOptions, SolveStatus};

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

#[test]
fn lns_never_worsens_its_start_and_stays_feasible() {
    use crate::generate;
    let cell = generate::line(
        generate::Shape {
            robots: 4,
            tasks: 2,
            ops: 4,
            zones: 3,
        },
        1,
    );
    let inp = inputs(&cell);
    let o = SolveOptions {
        gap: 1e-6,
        ..opts()
    };
    let mc = crate::min_cycle(&cell, &inp, &sched(&o)).expect("min cycle");
    let bound = 1.1 * mc.seconds;
    let c = crate::compile(&cell, &inp, crate::Goal::Energy { bound }).expect("compile");
    assert!(!c.disjunctions.is_empty());
    let dmin: Vec<f64> = inp.ops.iter().map(|x| x.min).collect();
    let warm = crate::schedule::solve::start_vector(&c, &mc.starts, &dmin, mc.seconds);
    let l = schedule::lns::improve(&cell, &c, &warm, &o, &Default::default(), None)
        .expect("options")
        .expect("lns");
    assert!(
        l.objective <= l.initial + 1e-9,
        "{} > {}",
        l.objective,
        l.initial
    );
    assert!(l.solves >= 2);
    // Feasible for the MILP and for the independent checker.
    let (viol, row) = c.problem.max_violation(&l.values);
    assert!(viol < 1e-6, "{row}: {viol}");
    let start: Vec<f64> = c.start.iter().map(|k| l.values[k.0]).collect();
    let dur: Vec<f64> = c.dur.iter().map(|k| l.values[k.0]).collect();
    let rep = crate::check(&cell, &inp, bound, &start, &dur, l.values[c.cycle.0], 1e-6);
    assert!(rep.ok(), "{:?}", rep.violations);
    // Never below the proven optimum of the whole MILP.
    let opt = c.problem.solve(&o).expect("options");
    assert_eq!(opt.status, SolveStatus::Optimal);
    assert!(
        l.objective >= opt.objective * (1.0 - 1e-5),
        "{} < {}",
        l.objective,
        opt.objective
    );
    // The pipeline's result from the LNS start is no worse than the LNS's.
    let s = crate::solve_at(&cell, &inp, bound, &mc, &sched(&o)).expect("solve");
    assert!(s.check.ok(), "{:?}", s.check.violations);
    assert!(s.objective <= l.initial + 1e-6);
}

#[test]
fn energy_solve_of_a_large_cell_starts_from_the_lns_and_passes_the_checker() {
    use crate::generate;
    let cell = generate::line(
        generate::Shape {
            robots: 8,
            tasks: 3,
            ops: 5,
            zones: 6,
        },
        1,
    );
    let inp = inputs(&cell);
    let o = SolveOptions {
        gap: 5e-2,
        ..opts()
    };
    let mc = crate::min_cycle(&cell, &inp, &sched(&o)).expect("min cycle");
    let bound = 1.1 * mc.seconds;
    let c = crate::compile(&cell, &inp, crate::Goal::Energy { bound }).expect("compile");
    let n = c.disjunctions.len();
    assert!(
        n >= crate::schedule::solve::LNS_MIN_DISJUNCTIONS,
        "{n} order binaries"
    );
    let dmin: Vec<f64> = inp.ops.iter().map(|x| x.min).collect();
    let warm = crate::schedule::solve::start_vector(&c, &mc.starts, &dmin, mc.seconds);
    let none = schedule::lns::LnsLimits {
        passes: 0,
        ..Default::default()
    };
    let first = schedule::lns::improve(&cell, &c, &warm, &o, &none, None)
        .expect("options")
        .expect("start completes");
    assert_eq!(first.solves, 1);
    let s = crate::solve_at(&cell, &inp, bound, &mc, &sched(&o)).expect("solve");
    assert!(s.check.ok(), "{:?}", s.check.violations);
    assert!(
        s.objective <= first.objective + 1e-6,
        "{} > {}",
        s.objective,
        first.objective
    );
    assert!(s.best_bound <= s.objective + 1e-6);
    // Deterministic: the same cell gives the same schedule.
    let again = crate::solve_at(&cell, &inp, bound, &mc, &sched(&o)).expect("solve");
    assert_eq!(s.objective.to_bits(), again.objective.to_bits());
}

#[test]
fn pair_bounds_never_cut_off_the_optimum_of_small_cells() {
    use crate::generate;
    let o = SolveOptions {
        gap: 1e-7,
        ..opts()
    };
    let mut zone_rows_seen = 0;
    for (shape, seed) in [
        (
            generate::Shape {
                robots: 4,
                tasks: 2,
                ops: 3,
                zones: 3,
            },
            1,
        ),
        (
            generate::Shape {
                robots: 3,
                tasks: 2,
                ops: 3,
                zones: 2,
            },
            2,
        ),
        // One zone for five robots: the dense cell gets a zone bound as well.
        (
            generate::Shape {
                robots: 5,
                tasks: 2,
                ops: 2,
                zones: 1,
            },
            3,
        ),
    ] {
        for cell in [generate::line(shape, seed), generate::cell(shape, seed)] {
            let inp = inputs(&cell);
            let mc = crate::min_cycle(&cell, &inp, &sched(&o)).expect("min cycle");
            let bound = 1.1 * mc.seconds;
            let goal = crate::Goal::Energy { bound };
            let mut c = crate::compile(&cell, &inp, goal).expect("compile");
            let opt = c.problem.solve(&o).expect("options");
            assert_eq!(opt.status, SolveStatus::Optimal);
            let rows = c.problem.rows.len();
            let k = schedule::bound::add_pair_bounds(&cell, &inp, &mut c, bound, &o, 10_000)
                .expect("options");
            assert!(k >= 1, "{}: no pair shares a zone", cell.name);
            assert_eq!(c.problem.rows.len(), rows + k);
            let zone_users = (0..cell.robots.len())
                .filter(|&r| {
                    cell.operations
                        .iter()
                        .any(|op| op.robot.0 == r && !op.zones.is_empty())
                })
                .count();
            let zone_rows = c.problem.rows[rows..]
                .iter()
                .filter(|r| r.name.starts_with("zone_bound["))
                .count();
            zone_rows_seen += zone_rows;
            if shape.zones == 1 {
                // Every zone operation is in the one zone: a bound iff four robots use it.
                assert_eq!(
                    zone_rows > 0,
                    zone_users >= schedule::bound::ZONE_MIN_ROBOTS,
                    "{}: {zone_rows} zone rows, {zone_users} robots in the zone",
                    cell.name
                );
            }
            // The optimum satisfies every pair row, and the optimum is unchanged.
            let (viol, row) = c.problem.max_violation(&opt.values);
            assert!(
                viol < 1e-6 * (1.0 + opt.objective),
                "{}: {row} by {viol}",
                cell.name
            );
            let again = c.problem.solve(&o).expect("options");
            assert!(
                (again.objective - opt.objective).abs() < 1e-6 * opt.objective,
                "{}: {} vs {}",
                cell.name,
                again.objective,
                opt.objective
            );
        }
    }
    assert!(zone_rows_seen > 0, "no zone bound was exercised");
}

#[test]
fn pair_bound_of_a_two_robot_cell_is_its_optimum() {
    use crate::generate;
    let cell = generate::line(
        generate::Shape {
            robots: 2,
            tasks: 2,
            ops: 3,
            zones: 1,
        },
        4,
    );
    let inp = inputs(&cell);
    let o = SolveOptions {
        gap: 1e-9,
        ..opts()
    };
    let mc = crate::min_cycle(&cell, &inp, &sched(&o)).expect("min cycle");
    let bound = 1.2 * mc.seconds;
    let mut c = crate::compile(&cell, &inp, crate::Goal::Energy { bound }).expect("compile");
    let opt = c.problem.solve(&o).expect("options");
    let k =
        schedule::bound::add_pair_bounds(&cell, &inp, &mut c, bound, &o, 10_000).expect("options");
    assert_eq!(k, 1);
    // The row holds with equality at the optimum: its right-hand side is the optimum less
    // the constant part of the objective.
    let row = c.problem.rows.last().expect("pair row");
    let lhs: f64 = row.terms.iter().map(|&(k, a)| a * opt.values[k.0]).sum();
    assert!(
        (lhs - row.rhs).abs() < 1e-6 * (1.0 + opt.objective),
        "{lhs} vs {}",
        row.rhs
    );
}
