//! Linear expressions over columns, written with operators as good_lp's `Expression` is:
//! `start[b] - start[a] - dur[a]`, `big * (1.0 - sigma)`, `ops.iter().map(|&i| dur[i]).sum()`;
//! and rows from them: `(start[b] - start[a] - dur[a]).geq(lag)`.
//!
//! An [`Expr`] keeps its terms in the order they were written (duplicates too); the row built
//! from it ([`Problem::add_constraint`]) merges and sorts them as [`Problem::add_row`] does, so a
//! row written as an expression is the same row, to the bit, as one written as a term list in the
//! same order.

use std::iter::Sum;
use std::ops::{Add, Mul, Neg, Sub};

use super::{ColId, Origin, Problem, RowId, Sense};

/// A linear expression `Σ coef · column + constant`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Expr {
    /// Terms in the order written (not merged).
    pub terms: Vec<(ColId, f64)>,
    /// The constant.
    pub constant: f64,
}

/// A linear row `terms (<=|>=|=) rhs`, from [`Expr::leq`], [`Expr::geq`] or [`Expr::equals`].
#[derive(Debug, Clone, PartialEq)]
pub struct Constraint {
    /// Terms of the left-hand side, constants moved to the right.
    pub terms: Vec<(ColId, f64)>,
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub rhs: f64,
}

impl Expr {
    /// The constant expression `c`.
    pub fn constant(c: f64) -> Expr {
        Expr {
            terms: Vec::new(),
            constant: c,
        }
    }

    fn compare(self, sense: Sense, rhs: impl Into<Expr>) -> Constraint {
        let rhs = rhs.into();
        let mut terms = self.terms;
        terms.extend(rhs.terms.into_iter().map(|(c, a)| (c, -a)));
        Constraint {
            terms,
            sense,
            rhs: rhs.constant - self.constant,
        }
    }

    /// The row `self <= rhs`.
    pub fn leq(self, rhs: impl Into<Expr>) -> Constraint {
        self.compare(Sense::Le, rhs)
    }

    /// The row `self >= rhs`.
    pub fn geq(self, rhs: impl Into<Expr>) -> Constraint {
        self.compare(Sense::Ge, rhs)
    }

    /// The row `self = rhs`.
    pub fn equals(self, rhs: impl Into<Expr>) -> Constraint {
        self.compare(Sense::Eq, rhs)
    }
}

impl ColId {
    /// The row `self <= rhs`.
    pub fn leq(self, rhs: impl Into<Expr>) -> Constraint {
        Expr::from(self).leq(rhs)
    }

    /// The row `self >= rhs`.
    pub fn geq(self, rhs: impl Into<Expr>) -> Constraint {
        Expr::from(self).geq(rhs)
    }
}

impl From<ColId> for Expr {
    fn from(c: ColId) -> Expr {
        Expr {
            terms: vec![(c, 1.0)],
            constant: 0.0,
        }
    }
}

impl From<f64> for Expr {
    fn from(c: f64) -> Expr {
        Expr::constant(c)
    }
}

impl<R: Into<Expr>> Add<R> for Expr {
    type Output = Expr;
    fn add(mut self, rhs: R) -> Expr {
        let rhs = rhs.into();
        self.terms.extend(rhs.terms);
        self.constant += rhs.constant;
        self
    }
}

impl<R: Into<Expr>> Sub<R> for Expr {
    type Output = Expr;
    fn sub(mut self, rhs: R) -> Expr {
        let rhs = rhs.into();
        self.terms
            .extend(rhs.terms.into_iter().map(|(c, a)| (c, -a)));
        self.constant -= rhs.constant;
        self
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr::default() - self
    }
}

impl Mul<f64> for Expr {
    type Output = Expr;
    fn mul(mut self, k: f64) -> Expr {
        for t in &mut self.terms {
            t.1 *= k;
        }
        // A zero constant stays zero (not NaN for an infinite factor).
        if self.constant != 0.0 {
            self.constant *= k;
        }
        self
    }
}

impl Mul<Expr> for f64 {
    type Output = Expr;
    fn mul(self, e: Expr) -> Expr {
        e * self
    }
}

impl<R: Into<Expr>> Add<R> for ColId {
    type Output = Expr;
    fn add(self, rhs: R) -> Expr {
        Expr::from(self) + rhs
    }
}

impl<R: Into<Expr>> Sub<R> for ColId {
    type Output = Expr;
    fn sub(self, rhs: R) -> Expr {
        Expr::from(self) - rhs
    }
}

impl Neg for ColId {
    type Output = Expr;
    fn neg(self) -> Expr {
        -Expr::from(self)
    }
}

impl Mul<f64> for ColId {
    type Output = Expr;
    fn mul(self, k: f64) -> Expr {
        Expr {
            terms: vec![(self, k)],
            constant: 0.0,
        }
    }
}

impl Mul<ColId> for f64 {
    type Output = Expr;
    fn mul(self, c: ColId) -> Expr {
        c * self
    }
}

impl Add<ColId> for f64 {
    type Output = Expr;
    fn add(self, c: ColId) -> Expr {
        Expr::constant(self) + c
    }
}

impl Sub<ColId> for f64 {
    type Output = Expr;
    fn sub(self, c: ColId) -> Expr {
        Expr::constant(self) - c
    }
}

impl Add<Expr> for f64 {
    type Output = Expr;
    fn add(self, e: Expr) -> Expr {
        Expr::constant(self) + e
    }
}

impl Sub<Expr> for f64 {
    type Output = Expr;
    fn sub(self, e: Expr) -> Expr {
        Expr::constant(self) - e
    }
}

impl<T: Into<Expr>> Sum<T> for Expr {
    fn sum<I: Iterator<Item = T>>(iter: I) -> Expr {
        iter.fold(Expr::default(), |acc, x| acc + x)
    }
}

impl Problem {
    /// Adds the row `c` and returns its id.
    pub fn add_constraint(
        &mut self,
        name: impl Into<String>,
        c: Constraint,
        origin: Origin,
    ) -> RowId {
        self.add_row(name, c.terms, c.sense, c.rhs, origin)
    }

    /// Adds `e` to the objective: its terms, in order, and its constant.
    pub fn add_objective_expr(&mut self, e: impl Into<Expr>) {
        let e = e.into();
        for (c, a) in e.terms {
            self.add_objective(c, a);
        }
        if e.constant != 0.0 {
            self.add_offset(e.constant);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_precedence_reads_as_written() {
        let (a, b, d) = (ColId(0), ColId(1), ColId(2));
        let c = (b - a - d).geq(1.5);
        assert_eq!(c.terms, vec![(b, 1.0), (a, -1.0), (d, -1.0)]);
        assert_eq!((c.sense, c.rhs), (Sense::Ge, 1.5));
        // The same row written the other way round.
        let c2 = b.geq(a + d + 1.5);
        assert_eq!(c2, c);
    }

    #[test]
    fn big_m_and_sums() {
        let (x, s) = (ColId(0), ColId(1));
        let c = (x + 10.0 * (1.0 - s)).geq(0.0);
        assert_eq!(c.terms, vec![(x, 1.0), (s, -10.0)]);
        assert_eq!(c.rhs, -10.0);
        let sum: Expr = [x, s, x].into_iter().sum();
        assert_eq!(sum.terms.len(), 3);
        let n = -(2.0 * sum);
        assert_eq!(n.terms[0], (x, -2.0));
    }
}
