//! White-box tests of the order-and-location search (`tours`) on a generated 8-robot cell:
//! they compile the cyclic MILP and call the search directly, so they live in the crate.

use std::path::Path;

use super::tours::{TourSearch, plan_of};
use super::{CyclicOptions, compile};
use crate::model::cyclic::CyclicCell;

fn instance(file: &str, k: usize) -> CyclicCell {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/datasets")
        .join(file);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    match crate::parse_dataset(file, text) {
        Ok(mut d) => d.instances.swap_remove(k),
        Err(e) => panic!("{file}: {:?}", e.diagnostics),
    }
}

/// The robots' own optima (each robot's MILP alone, every other robot's columns dropped) as one
/// solution of the cell's MILP.
fn own_optima(c: &compile::CyclicCompiled) -> Vec<f64> {
    use crate::milp::Keep;
    let owner = c.owners();
    let robots = owner.iter().flatten().max().map_or(0, |r| r + 1);
    let mut x = vec![0.0; c.problem.columns.len()];
    for r in 0..robots {
        let keep: Vec<Keep> = (owner.iter())
            .map(|&o| {
                if o == Some(r) {
                    Keep::Free
                } else {
                    Keep::Dropped
                }
            })
            .collect();
        let sub = c.problem.restrict(&keep);
        let o = crate::milp::SolveOptions {
            gap: 1e-2,
            ..Default::default()
        };
        let sol = sub
            .problem
            .solve_limited(&o, &[], Some(100))
            .expect("solves");
        let y = sub.lift(&sol.values, &keep, &[]);
        for j in (0..x.len()).filter(|&j| owner[j] == Some(r)) {
            x[j] = y[j];
        }
    }
    x
}

#[test]
fn the_order_search_meets_every_time_lag_of_an_eight_robot_cell_as_the_milp_states_it() {
    let cell = instance("generated/medium_cells.xml", 0);
    assert_eq!(cell.robots.len(), 8);
    let c = compile::compile(&cell, (&CyclicOptions::default()).into()).expect("compiles");
    let own = own_optima(&c);
    let plan = plan_of(&cell, &c, &own).expect("every robot has an order");
    let mut search = TourSearch::new(&cell);
    // The robots' own orders miss the lags between them; the search meets them all.
    assert!(search.faults(&plan) + usize::from(search.lambda(&plan) > 0.0) > 0);
    let found = search.search(plan, 100_000, false, &|| false);
    assert_eq!((found.faults, found.lambda), (0, 0.0), "{found:?}");
    // Its timing, put into the MILP as compiled (C1–C6, a formulation written apart from the
    // search's constraint graph), breaks no row but the collisions' and the energies'.
    let x = search.solution(&c, &found.plan).expect("a timing");
    let mut p = c.problem.clone();
    p.rows
        .retain(|r| !r.name.starts_with("col_") && !r.name.starts_with("pwl["));
    let (worst, row) = p.max_violation(&x);
    assert!(worst <= 1e-6, "{row}: {worst}");
    assert!(p.rows.iter().any(|r| r.name.starts_with("lag[")));
}
