//! The report of `cellc orders`: the paper's count of orderings (section IV).

use std::fmt::Write as _;

use crate::model::Cell;
use crate::schedule::enumerate::Orderings as Orders;

/// The report of `cellc orders`: the disjunctions, how many the precedences decide, the valid
/// combinations, the least makespan and how many fit each of `ratios` × that minimum.
pub fn orders_text(cell: &Cell, o: &Orders, ratios: &[f64]) -> String {
    let min = o.makespans[0];
    let mut t = String::new();
    let _ = writeln!(
        t,
        "cell \"{}\": {} operations at their shortest durations",
        cell.name,
        cell.operations.len()
    );
    let _ = writeln!(
        t,
        "disjunctions: {} zone pairs, {} task pairs; {} decided by the precedences, {} free",
        o.zone_pairs, o.task_pairs, o.decided, o.free
    );
    let _ = writeln!(
        t,
        "combinations of the free ones: {}; valid (no cycle with the precedences): {}",
        o.combinations(),
        o.makespans.len()
    );
    let _ = writeln!(t, "minimum cycle time by enumeration: {min:.3} s");
    for &r in ratios {
        let _ = writeln!(
            t,
            "  feasible at {:>6.1}% ({:.3} s): {}",
            100.0 * r,
            r * min,
            o.feasible_at(r * min)
        );
    }
    t
}
