//! Sub-problems of a [`Problem`]: some columns fixed at values, some dropped.
//!
//! In: a problem and a [`Keep`] per column. Out: a [`SubProblem`] — the smaller problem and the
//! maps between its columns and the original's. A fixed column is substituted into every row
//! and into the objective (its cost becomes part of the offset); a dropped column takes every
//! row that reads it out with it, and its objective term. Dropping rows only relaxes, so a
//! sub-problem with dropped columns is a relaxation of the original restricted to the kept
//! columns: its optimum bounds theirs from below when the dropped columns' objective terms are
//! accounted for elsewhere (the per-robot bounds of `schedule::cyclic::anytime`). Rows left
//! without a free column are dropped when they hold and kept (as an empty row HiGHS then reports
//! infeasible) when they do not; rows that hold whatever the free columns' values within their
//! bounds (a collision row relaxed by a big-M whose selectors are fixed) are dropped too.
//!
//! Written by hand: the sub-problems of a large-neighbourhood search must be small to be fast
//! (HiGHS's presolve would remove the same columns, at a cost per solve on the whole problem).

use super::{ColId, Column, Problem, Row, Sense};

/// What becomes of a column in a sub-problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Keep {
    /// Kept, with its bounds.
    Free,
    /// Kept, with its bounds, but continuous (its integrality relaxed).
    Relaxed,
    /// Fixed at this value and substituted.
    Fixed(f64),
    /// Dropped, with every row that reads it.
    Dropped,
}

/// A sub-problem and where its columns come from.
#[derive(Debug, Clone)]
pub struct SubProblem {
    /// The sub-problem (fixed columns' costs in its offset).
    pub problem: Problem,
    /// For each sub-problem column, the original column.
    pub original: Vec<ColId>,
    /// For each original column, its sub-problem column (`None`: fixed or dropped).
    pub local: Vec<Option<ColId>>,
}

impl SubProblem {
    /// A full solution of the original from a sub-problem solution `x`: free columns from `x`,
    /// fixed ones at their values, dropped ones from `fallback` (or 0).
    pub fn lift(&self, x: &[f64], keep: &[Keep], fallback: &[f64]) -> Vec<f64> {
        keep.iter()
            .enumerate()
            .map(|(j, k)| match (k, self.local[j]) {
                (Keep::Fixed(v), _) => *v,
                (_, Some(c)) => x.get(c.0).copied().unwrap_or(0.0),
                _ => fallback.get(j).copied().unwrap_or(0.0),
            })
            .collect()
    }
}

/// Feasibility tolerance of a row left without free columns.
const TOL: f64 = 1e-9;

impl Problem {
    /// The sub-problem that `keep` (one entry per column) describes.
    pub fn restrict(&self, keep: &[Keep]) -> SubProblem {
        let state = |c: ColId| keep.get(c.0).copied().unwrap_or(Keep::Free);
        let mut sub = Problem::new(self.name.clone());
        let mut local = vec![None; self.columns.len()];
        let mut original = Vec::new();
        for (j, col) in self.columns.iter().enumerate() {
            let k = state(ColId(j));
            if matches!(k, Keep::Free | Keep::Relaxed) {
                local[j] = Some(ColId(sub.columns.len()));
                original.push(ColId(j));
                let mut col = col.clone();
                if k == Keep::Relaxed {
                    col.kind = super::VarKind::Continuous;
                }
                sub.columns.push(col);
            }
        }
        for row in &self.rows {
            if let Some(r) = restrict_row(row, &state, &local, &sub.columns) {
                sub.rows.push(r);
            }
        }
        sub.offset = self.offset;
        for &(c, a) in &self.objective {
            match (state(c), local[c.0]) {
                (Keep::Fixed(v), _) => sub.offset += a * v,
                (Keep::Free | Keep::Relaxed, Some(l)) => sub.objective.push((l, a)),
                _ => {}
            }
        }
        SubProblem {
            problem: sub,
            original,
            local,
        }
    }
}

/// `row` in the sub-problem: `None` when a dropped column reads it, or when it holds whatever
/// its free columns' values within their bounds.
fn restrict_row(
    row: &Row,
    state: &impl Fn(ColId) -> Keep,
    local: &[Option<ColId>],
    cols: &[Column],
) -> Option<Row> {
    let mut rhs = row.rhs;
    let mut terms = Vec::with_capacity(row.terms.len());
    for &(c, a) in &row.terms {
        match state(c) {
            Keep::Dropped => return None,
            Keep::Fixed(v) => rhs -= a * v,
            Keep::Free | Keep::Relaxed => terms.push((local[c.0]?, a)),
        }
    }
    // The range of the row's left side over the free columns' bounds.
    let (mut lo, mut hi) = (0.0, 0.0);
    for &(c, a) in &terms {
        let col = &cols[c.0];
        let (l, u) = if a > 0.0 {
            (a * col.lower, a * col.upper)
        } else {
            (a * col.upper, a * col.lower)
        };
        lo += l;
        hi += u;
    }
    let slack = TOL * (1.0 + rhs.abs());
    let holds = match row.sense {
        Sense::Le => hi <= rhs + slack,
        Sense::Ge => lo >= rhs - slack,
        Sense::Eq => terms.is_empty() && (rhs).abs() <= slack,
    };
    if holds {
        return None;
    }
    Some(Row {
        name: row.name.clone(),
        terms,
        sense: row.sense,
        rhs,
        origin: row.origin.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::milp::{Origin, SolveOptions, VarKind};
    use crate::span::Span;

    fn o() -> Origin {
        Origin::new("test", "t", Span::default())
    }

    /// min x + 2y + 3z, x + y + z ≥ 2, y − z ≤ 0, binaries.
    fn small() -> Problem {
        let mut p = Problem::new("p");
        let x = p.add_column("x", VarKind::Binary, 0.0, 1.0, o());
        let y = p.add_column("y", VarKind::Binary, 0.0, 1.0, o());
        let z = p.add_column("z", VarKind::Binary, 0.0, 1.0, o());
        p.add_row("cover", [(x, 1.0), (y, 1.0), (z, 1.0)], Sense::Ge, 2.0, o());
        p.add_row("yz", [(y, 1.0), (z, -1.0)], Sense::Le, 0.0, o());
        p.add_objective(x, 1.0);
        p.add_objective(y, 2.0);
        p.add_objective(z, 3.0);
        p
    }

    #[test]
    fn a_fixed_column_gives_the_optimum_with_it_fixed() {
        // Brute force: with x = 0 the only feasible point is y = z = 1 (cost 5).
        let p = small();
        let keep = [Keep::Fixed(0.0), Keep::Free, Keep::Free];
        let sub = p.restrict(&keep);
        assert_eq!(sub.problem.columns.len(), 2);
        let s = sub.problem.solve(&SolveOptions::default()).unwrap();
        assert!((s.objective - 5.0).abs() < 1e-9);
        assert_eq!(sub.lift(&s.values, &keep, &[]), vec![0.0, 1.0, 1.0]);
    }

    #[test]
    fn relaxed_columns_give_the_lp_bound() {
        // LP optimum by hand: x = 1, y = z = 1/2 (y ≤ z, y + z ≥ 1): 1 + 1 + 1.5 = 3.5; the
        // integer optimum is x = z = 1, y = 0: 4.
        let p = small();
        let whole = p.solve(&SolveOptions::default()).unwrap();
        assert!((whole.objective - 4.0).abs() < 1e-9);
        let lp = p.restrict(&[Keep::Relaxed; 3]);
        let s = lp.problem.solve(&SolveOptions::default()).unwrap();
        assert!((s.objective - 3.5).abs() < 1e-9, "{}", s.objective);
    }

    #[test]
    fn a_dropped_column_drops_its_rows_and_a_fixed_infeasible_row_stays() {
        let p = small();
        // Dropping z removes both rows: the optimum of x + 2y alone is 0.
        let sub = p.restrict(&[Keep::Free, Keep::Free, Keep::Dropped]);
        assert!(sub.problem.rows.is_empty());
        let s = sub.problem.solve(&SolveOptions::default()).unwrap();
        assert!(s.objective.abs() < 1e-9);
        // Fixing all at 0 violates `cover`: infeasible.
        let none = p.restrict(&[Keep::Fixed(0.0); 3]);
        assert_eq!(none.problem.rows.len(), 1);
        let s = none.problem.solve(&SolveOptions::default()).unwrap();
        assert!(!s.status.has_solution());
    }
}
