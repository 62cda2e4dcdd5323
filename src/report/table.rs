//! The terminal report of a solved schedule (`cellc solve` without `--json`): the cell and its
//! cycle times, the MILP and how its solve ended, one row per operation in robot and start
//! order, energy per robot and for the cell, the saving against no scaling, the checker's
//! verdict.

use std::fmt::Write as _;

use crate::model::{Cell, Scaling};
use crate::schedule::Schedule;

fn s3(x: f64) -> String {
    // A solver's -1e-12 prints as 0.000, not -0.000.
    let x = if x.abs() < 5e-4 {
        0.0
    } else {
        super::solver_time(x)
    };
    format!("{x:.3}")
}

/// The terminal report of a schedule solved with `scaling`; `baseline` the schedule without
/// scaling at the same bound.
pub fn schedule_table(
    cell: &Cell,
    s: &Schedule,
    scaling: Scaling,
    baseline: Option<&Schedule>,
) -> String {
    let mut o = String::new();
    header(&mut o, cell, s, scaling);
    operations(&mut o, cell, s);
    robots(&mut o, cell, s);
    footer(&mut o, cell, s, baseline);
    o
}

/// The cell, its cycle times, the MILP and the PWL error.
fn header(o: &mut String, cell: &Cell, s: &Schedule, scaling: Scaling) {
    let p = &s.compiled.problem;
    let _ = writeln!(
        o,
        "cell \"{}\": {}, {}, {}; scaling {}",
        super::printable(&cell.name),
        super::plural(cell.robots.len(), "robot", "robots"),
        super::plural(cell.operations.len(), "operation", "operations"),
        super::plural(cell.zones.len(), "zone", "zones"),
        scaling.name()
    );
    let _ = writeln!(
        o,
        "{}; bound {} s ({:.1} % of {}); cycle time {} s",
        super::minimum_text(&s.min_cycle),
        s3(s.bound),
        100.0 * s.bound / s.min_cycle.seconds.max(1e-12),
        if s.min_cycle.status == crate::milp::SolveStatus::Optimal {
            "minimum"
        } else {
            "the shortest cycle found"
        },
        s3(s.cycle)
    );
    let _ = writeln!(
        o,
        "MILP: {} ({} integer), {}, {} ({} decided by precedence); \
         {}: objective {:.3} J, best bound {}, gap {}, {:.2} s",
        super::plural(p.columns.len(), "column", "columns"),
        p.num_integer(),
        super::plural(p.rows.len(), "row", "rows"),
        super::plural(s.compiled.disjunctions.len(), "disjunction", "disjunctions"),
        super::plural(s.compiled.decided_pairs, "pair", "pairs"),
        s.status.as_str(),
        s.objective,
        if s.best_bound.is_finite() {
            format!("{:.3} J", s.best_bound)
        } else {
            "none proven".to_string()
        },
        if s.gap.is_finite() {
            format!("{:.4} %", 100.0 * s.gap)
        } else {
            "unknown".to_string()
        },
        s.seconds
    );
    let (werr, wrel) = s.worst_pwl_error();
    let _ = writeln!(
        o,
        "PWL energy functions: worst error {werr:.4} J ({:.3} %)",
        100.0 * wrel
    );
    let _ = writeln!(o);
}

/// One row per operation, by robot, then start.
fn operations(o: &mut String, cell: &Cell, s: &Schedule) {
    let names: Vec<String> = cell
        .operations
        .iter()
        .map(|op| op.qualified_name())
        .collect();
    let w = super::name_column(names.iter().map(String::as_str), 9);
    let _ = writeln!(
        o,
        "{:<w$}  {:>9}  {:>9}  {:>9}  {:>9}  {:>11}",
        "operation", "start s", "end s", "dur s", "T0 s", "energy J"
    );
    let robot = |i: usize| cell.operations.get(i).map(|op| op.robot);
    let mut order: Vec<usize> = (0..s.ops.len()).collect();
    order.sort_by(|&a, &b| {
        (robot(a).cmp(&robot(b)))
            .then(s.ops[a].start.total_cmp(&s.ops[b].start))
            .then(a.cmp(&b))
    });
    for i in order {
        let (r, name) = (
            &s.ops[i],
            cell.operations.get(i).map(|op| op.qualified_name()),
        );
        let _ = writeln!(
            o,
            "{:<w$}  {:>9}  {:>9}  {:>9}  {:>9}  {:>11.3}",
            name.unwrap_or_default(),
            s3(r.start),
            s3(r.start + r.duration),
            s3(r.duration),
            s3(r.t0),
            r.energy
        );
    }
    let _ = writeln!(o);
}

/// Energy per robot and for the cell.
fn robots(o: &mut String, cell: &Cell, s: &Schedule) {
    let e = &s.check.energy;
    let _ = writeln!(
        o,
        "{:<10}  {:>13}  {:>11}  {:>11}  {:>11}",
        "robot", "operations J", "idle J", "idle s", "total J"
    );
    for (r, robot) in cell.robots.iter().enumerate() {
        let (a, b) = e.per_robot.get(r).copied().unwrap_or((0.0, 0.0));
        let _ = writeln!(
            o,
            "{:<10}  {:>13.3}  {:>11.3}  {:>11.3}  {:>11.3}",
            robot.name,
            a,
            b,
            e.idle_time.get(r).copied().unwrap_or(0.0),
            a + b
        );
    }
    let _ = writeln!(
        o,
        "{:<10}  {:>13.3}  {:>11.3}  {:>11}  {:>11.3}",
        "cell", e.operations, e.idle, "", e.total
    );
}

/// True energy against the MILP's, the saving against no scaling, the checker's verdict.
fn footer(o: &mut String, cell: &Cell, s: &Schedule, baseline: Option<&Schedule>) {
    let e = &s.check.energy;
    let _ = writeln!(
        o,
        "\nenergy recomputed from the true functions {:.3} J; MILP objective {:.3} J (difference {:+.4} J)",
        e.total,
        s.objective,
        s.objective - e.total
    );
    if let Some(b) = baseline {
        let bt = b.check.energy.total;
        let _ = writeln!(
            o,
            "without scaling at the same bound: {:.3} J; savings {:.3} J ({:.2} %)",
            bt,
            bt - e.total,
            if bt != 0.0 {
                100.0 * (bt - e.total) / bt
            } else {
                0.0
            }
        );
    }
    if s.check.ok() {
        let _ = writeln!(
            o,
            "check: every precedence, zone and cycle constraint holds ({}, {})",
            super::plural(cell.precedences.len(), "precedence", "precedences"),
            super::plural(
                s.compiled.disjunctions.len() + s.compiled.decided_pairs,
                "zone/task pair",
                "zone/task pairs"
            )
        );
    } else {
        let _ = writeln!(o, "check FAILED:");
        for v in &s.check.violations {
            let _ = writeln!(o, "  {v}");
        }
    }
}
