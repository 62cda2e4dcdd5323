//! The anytime solver for large cyclic cells (`schedule::cyclic::anytime`), against the MILP
//! solved whole: on instances the whole MILP proves optimal, the anytime solver's bound lies
//! below that optimum and its schedule passes the independent checker; under work limits its
//! result is the same at one and two threads; on a generated 5-robot instance it finds a
//! checked schedule with a bound below it.
//!
//! The datasets are read from `../shared/datasets` (the project's shared data).

use std::path::Path;

use cellc::model::cyclic::CyclicCell;
use cellc::{AnytimeLimits, CyclicOptions, CyclicResult, SolveStatus, parse_dataset, solve_cyclic};

fn instance(file: &str, k: usize) -> CyclicCell {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/datasets")
        .join(file);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    match parse_dataset(file, text) {
        Ok(mut d) => d.instances.swap_remove(k),
        Err(e) => panic!("{file}: {:?}", e.diagnostics),
    }
}

/// The anytime solver forced on, with work limits only (no time limit).
fn anytime(lns_solves: usize, threads: usize) -> CyclicOptions {
    let mut o = CyclicOptions {
        anytime: AnytimeLimits {
            min_integer: 0,
            lns_solves,
            search_share: 1.0,
            ..AnytimeLimits::default()
        },
        ..CyclicOptions::default()
    };
    o.solver.threads = Some(threads);
    o
}

/// A schedule that the checker accepts, with its true energy within the PWL objective and a
/// bound at or below the objective.
fn checked(r: &CyclicResult, what: &str) -> f64 {
    let check = r
        .check
        .as_ref()
        .unwrap_or_else(|| panic!("{what}: no schedule"));
    assert!(check.ok(), "{what}: {:?}", check.violations);
    assert!(check.energy <= r.objective * (1.0 + 1e-9), "{what}");
    assert!(
        r.bound <= r.objective * (1.0 + 1e-9),
        "{what}: bound above the objective"
    );
    assert!(
        r.bound.is_finite() && r.bound > 0.0,
        "{what}: bound {}",
        r.bound
    );
    assert!(r.first_schedule.is_some(), "{what}");
    check.energy
}

#[test]
fn the_bound_lies_below_the_proven_optimum_and_the_search_comes_close_to_it() {
    for k in [2, 4] {
        let cell = instance("extra_small_cells.xml", k);
        let whole = solve_cyclic(&cell, &CyclicOptions::default()).expect("solves");
        assert_eq!(whole.status, SolveStatus::Optimal, "#{k} whole");
        assert!(!whole.anytime);
        let r = solve_cyclic(&cell, &anytime(200, 1)).expect("solves");
        assert!(r.anytime);
        checked(&r, "extra_small");
        // The bound is proven: never above the optimum of the whole MILP (within its gap).
        assert!(
            r.bound <= whole.objective * (1.0 + 1e-4),
            "#{k}: bound {} above the optimum {}",
            r.bound,
            whole.objective
        );
        // The search from the greedy construction reaches the optimum within 0.5 %.
        assert!(
            r.objective <= whole.objective * 1.005,
            "#{k}: {} vs the optimum {}",
            r.objective,
            whole.objective
        );
        // The trace never loses ground.
        for w in r.trace.windows(2) {
            assert!(w[1].bound >= w[0].bound - 1e-9 || w[0].bound.is_nan());
            // Never worse: a first schedule after none (NaN), or one no higher.
            assert!(w[0].objective.is_nan() || w[1].objective <= w[0].objective);
        }
    }
}

#[test]
fn the_same_result_at_one_and_two_threads_under_a_work_limit() {
    let cell = instance("extra_small_cells.xml", 4);
    let one = solve_cyclic(&cell, &anytime(12, 1)).expect("solves");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("pool");
    let two = pool.install(|| solve_cyclic(&cell, &anytime(12, 2)).expect("solves"));
    checked(&one, "one thread");
    assert_eq!(one.schedule, two.schedule);
    assert_eq!(one.objective.to_bits(), two.objective.to_bits());
    assert_eq!(one.bound.to_bits(), two.bound.to_bits());
    assert_eq!(one.nodes, two.nodes);
}

#[test]
fn a_generated_five_robot_cell_gets_a_checked_schedule_and_a_bound() {
    let cell = instance("generated/small_cells.xml", 0);
    assert_eq!(cell.robots.len(), 5);
    let mut opts = anytime(24, 2);
    opts.anytime.final_nodes = 0;
    let r = solve_cyclic(&cell, &opts).expect("solves");
    assert!(r.anytime, "the cell is large: {:?}", r.size);
    let energy = checked(&r, "small_cells #0");
    // The bound (the robots' own optima summed) is within 5 % of the schedule.
    assert!(r.bound >= 0.95 * energy, "{} vs {energy}", r.bound);
}

#[test]
fn an_eight_robot_cell_gets_a_checked_schedule_under_a_work_limit() {
    let cell = instance("generated/medium_cells.xml", 1);
    let mut opts = anytime(0, 2);
    opts.anytime.robot_nodes = 100;
    opts.anytime.plan_nodes = 1;
    opts.anytime.final_nodes = 0;
    opts.anytime.search_share = 0.0;
    let r = solve_cyclic(&cell, &opts).expect("solves");
    assert!(r.anytime);
    let energy = checked(&r, "medium_cells #1");
    // The published heuristic's 60-s result on this instance (docs/benchmarks.md): 92 297.5 J.
    assert!(energy < 1.2 * 92_297.5, "{energy}");
}
