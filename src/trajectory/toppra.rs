//! Time-optimal path parametrization by reachability analysis (TOPP-RA).
//!
//! In: a [`Problem`] — a grid `s_0 < … < s_N` on the path parameter and, at every grid point
//! `i`, bounds `x_lo[i] <= x <= x_hi[i]` on `x = ṡ²` and rows `lo <= a u + b x + c <= hi` that
//! are linear in `(u, x)`, `u = s̈` (the discretised constraints of Pham and Pham, *A New
//! Approach to Time-Optimal Path Parameterization Based on Reachability Analysis*, IEEE T-RO
//! 34(3), 2018, eq. 5–8). Out: a [`Profile`] — `x` at each grid point, the piecewise-constant
//! `u` on each segment and the time at each grid point — that starts and ends at rest
//! (`x_0 = x_N = 0`), or a [`ToppError`] naming the grid point where no admissible velocity
//! exists.
//!
//! Algorithm (Pham and Pham, Alg. 1): the state moves by `x_{i+1} = x_i + 2 Δ_i u_i`
//! (`Δ_i = s_{i+1} - s_i`, constant `u` per segment). A backward pass computes the controllable
//! sets `K_i = [K_lo_i, K_hi_i]`, the `x_i` from which the end state `x_N = 0` is reachable:
//! `K_N = {0}` and `K_i` is the projection on `x` of
//! `{(u, x) : rows_i hold, x_lo_i <= x <= x_hi_i, K_lo_{i+1} <= x + 2 Δ_i u <= K_hi_{i+1}}`.
//! A greedy forward pass from `x_0 = 0` then takes at every point the largest `u` that keeps
//! `x_{i+1}` in `K_{i+1}`; this is time-optimal for the discretised problem (Pham and Pham,
//! Thm. 4).
//!
//! Each `K_i` needs a two-variable LP (min and max of `x`). We solve it exactly and by hand, with
//! no LP library: each row is rewritten as lines `u >= p + r x` or `u <= p + r x` (or a bound
//! on `x` alone when `a = 0`), and `u` is eliminated (Fourier–Motzkin): every pair of a lower
//! and an upper line gives one bound on `x`. With `m` rows that is `O(m²)` flops per grid point,
//! which for the few rows of a robot (two per joint per limit) beats a general LP solver's
//! overhead by far. The forward pass is a one-dimensional interval intersection. Neither loop
//! allocates: the line buffers live in a [`Workspace`] built once.
//!
//! Tolerances: sets that are empty by less than `1e-9` (relative) are treated as a single point,
//! so that rounding never turns a feasible problem into an infeasible one.

use std::fmt;

/// One linear constraint `lo <= a u + b x + c <= hi` on `u = s̈` and `x = ṡ²` at a grid point.
/// Either bound may be infinite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// Coefficient of `u`.
    pub a: f64,
    /// Coefficient of `x`.
    pub b: f64,
    /// Constant term.
    pub c: f64,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl Row {
    /// A row that constrains nothing.
    pub const FREE: Row = Row {
        a: 0.0,
        b: 0.0,
        c: 0.0,
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };
}

/// The discretised parametrization problem: grid, bounds on `x` and rows per grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Grid on the path parameter, strictly increasing, at least two points.
    pub grid: Vec<f64>,
    /// Lower bound on `x` per grid point (usually 0).
    pub x_lo: Vec<f64>,
    /// Upper bound on `x` per grid point (velocity limits; may be infinite).
    pub x_hi: Vec<f64>,
    /// Rows per grid point (every point has the same number; unused ones are [`Row::FREE`]).
    pub rows_per_point: usize,
    /// `rows[i * rows_per_point + k]`: row `k` of grid point `i`.
    pub rows: Vec<Row>,
}

impl Problem {
    /// A problem on `grid` with `x` in `[0, inf)` and `rows_per_point` free rows per point.
    pub fn new(grid: Vec<f64>, rows_per_point: usize) -> Problem {
        let n = grid.len();
        Problem {
            grid,
            x_lo: vec![0.0; n],
            x_hi: vec![f64::INFINITY; n],
            rows_per_point,
            rows: vec![Row::FREE; n * rows_per_point],
        }
    }

    /// Number of grid points.
    pub fn points(&self) -> usize {
        self.grid.len()
    }

    /// The rows of grid point `i`.
    pub fn rows_at(&self, i: usize) -> &[Row] {
        &self.rows[i * self.rows_per_point..(i + 1) * self.rows_per_point]
    }

    /// The rows of grid point `i`, mutable.
    #[cfg(test)]
    pub fn rows_at_mut(&mut self, i: usize) -> &mut [Row] {
        &mut self.rows[i * self.rows_per_point..(i + 1) * self.rows_per_point]
    }
}

/// Why a problem has no solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ToppError {
    /// The problem's vectors disagree in size, the grid has fewer than two points or is not
    /// strictly increasing.
    Malformed,
    /// No admissible `x` at grid point `index` from which the end can still be reached at rest.
    Infeasible {
        /// The grid point.
        index: usize,
    },
    /// The start at rest (`x = 0`) is not controllable: the nearest controllable `x` at the
    /// first grid point is `k_lo > 0`.
    StartNotAtRest {
        /// Smallest controllable `x` at the first grid point.
        k_lo: f64,
    },
    /// Nothing bounds the path acceleration at grid point `index` (no limits at all).
    Unbounded {
        /// The grid point.
        index: usize,
    },
    /// The path cannot leave grid point `index`: `x` stays 0 on both ends of its segment.
    Stuck {
        /// The grid point.
        index: usize,
    },
}

impl fmt::Display for ToppError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ToppError::Malformed => write!(f, "malformed parametrization problem"),
            ToppError::Infeasible { index } => {
                write!(f, "no admissible path velocity at grid point {index}")
            }
            ToppError::StartNotAtRest { k_lo } => write!(
                f,
                "the path cannot start at rest (smallest admissible s-dot² is {k_lo:e})"
            ),
            ToppError::Unbounded { index } => {
                write!(
                    f,
                    "nothing limits the path acceleration at grid point {index}"
                )
            }
            ToppError::Stuck { index } => {
                write!(f, "the path cannot move past grid point {index}")
            }
        }
    }
}

/// Scratch buffers of [`solve`], built once and reused; the results of the last solve.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    /// Lower end of the controllable set per grid point.
    pub k_lo: Vec<f64>,
    /// Upper end of the controllable set per grid point.
    pub k_hi: Vec<f64>,
    /// The parametrization's `x = ṡ²` per grid point.
    pub x: Vec<f64>,
    /// Path acceleration `u = s̈` per segment.
    pub u: Vec<f64>,
    /// Time at each grid point, s.
    pub t: Vec<f64>,
    lower: Vec<(f64, f64)>,
    upper: Vec<(f64, f64)>,
}

impl Workspace {
    /// A workspace sized for problems of `points` grid points and `rows_per_point` rows.
    pub fn new(points: usize, rows_per_point: usize) -> Workspace {
        let mut w = Workspace::default();
        w.reserve(points, rows_per_point);
        w
    }

    /// Grows the buffers (outside any loop) so that a solve does not allocate.
    fn reserve(&mut self, points: usize, rows_per_point: usize) {
        for v in [&mut self.k_lo, &mut self.k_hi, &mut self.x, &mut self.t] {
            v.resize(points, 0.0);
        }
        self.u.resize(points.saturating_sub(1), 0.0);
        let lines = 2 * rows_per_point + 2;
        self.lower.reserve(lines.saturating_sub(self.lower.len()));
        self.upper.reserve(lines.saturating_sub(self.upper.len()));
    }

    /// The solution of the last successful solve as a [`Profile`] on `grid`.
    pub fn profile(&self, grid: &[f64]) -> Profile {
        Profile {
            s: grid.to_vec(),
            x: self.x.clone(),
            u: self.u.clone(),
            t: self.t.clone(),
        }
    }
}

/// A time parametrization `s(t)`: `x = ṡ²` at the grid points, constant `u = s̈` per segment.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Grid on the path parameter.
    pub s: Vec<f64>,
    /// `ṡ²` at each grid point.
    pub x: Vec<f64>,
    /// `s̈` on each segment.
    pub u: Vec<f64>,
    /// Time at each grid point, from 0.
    pub t: Vec<f64>,
}

impl Profile {
    /// Total time.
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// The time at which the path parameter reaches `s` (strictly inside the grid), exact for
    /// the piecewise-constant `s̈`: within segment `i`, `s − s_i = ṡ_i τ + u_i τ²/2` solved in
    /// the cancellation-free form `τ = 2(s − s_i)/(ṡ_i + √(ṡ_i² + 2u_i(s − s_i)))`.
    pub fn time_at(&self, s: f64) -> Option<f64> {
        let n = self.s.len();
        if n < 2 || !(s > self.s[0] && s < self.s[n - 1]) {
            return None;
        }
        let i = self
            .s
            .partition_point(|&x| x <= s)
            .saturating_sub(1)
            .min(n - 2);
        let ds = s - self.s[i];
        let sd0 = self.x[i].max(0.0).sqrt();
        let disc = (self.x[i].max(0.0) + 2.0 * self.u[i] * ds).max(0.0);
        let den = sd0 + disc.sqrt();
        if den <= 0.0 {
            return None;
        }
        let t = self.t[i] + 2.0 * ds / den;
        t.is_finite().then(|| t.min(self.t[i + 1]))
    }

    /// `(s, ṡ, s̈)` at time `t` (clamped to `[0, duration]`); exact for the piecewise-constant
    /// `s̈`: within segment `i`, `s = s_i + ṡ_i τ + u_i τ² / 2` with `τ = t - t_i`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let n = self.t.len();
        if n < 2 {
            return (self.s.first().copied().unwrap_or(0.0), 0.0, 0.0);
        }
        if t >= self.t[n - 1] {
            return (self.s[n - 1], self.x[n - 1].max(0.0).sqrt(), self.u[n - 2]);
        }
        let t = t.max(0.0);
        let i = self
            .t
            .partition_point(|&ti| ti <= t)
            .saturating_sub(1)
            .min(n - 2);
        let tau = t - self.t[i];
        let sd0 = self.x[i].max(0.0).sqrt();
        let u = self.u[i];
        let s = (self.s[i] + sd0 * tau + 0.5 * u * tau * tau).clamp(self.s[i], self.s[i + 1]);
        let sd = (sd0 + u * tau).max(0.0);
        (s, sd, u)
    }
}

const REL_TOL: f64 = 1e-9;

/// Pushes the lines of `row` into `lower`/`upper`, or tightens `[xl, xh]` for a row without `u`.
/// Returns `false` when the row alone is infeasible.
#[inline]
fn add_row(
    row: &Row,
    lower: &mut Vec<(f64, f64)>,
    upper: &mut Vec<(f64, f64)>,
    xl: &mut f64,
    xh: &mut f64,
) -> bool {
    let Row { a, b, c, lo, hi } = *row;
    if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
        return true;
    }
    let scale = b.abs().max(c.abs()).max(1.0);
    if a.abs() <= 1e-12 * scale {
        // lo - c <= b x <= hi - c
        let (l, h) = (lo - c, hi - c);
        if b.abs() <= 1e-15 * scale {
            let tol = REL_TOL * scale;
            return l <= tol && h >= -tol;
        }
        let (bl, bh) = if b > 0.0 {
            (l / b, h / b)
        } else {
            (h / b, l / b)
        };
        if bl > *xl {
            *xl = bl;
        }
        if bh < *xh {
            *xh = bh;
        }
        return true;
    }
    let r = -b / a;
    let (from_lo, from_hi) = ((lo - c) / a, (hi - c) / a);
    if a > 0.0 {
        if lo > f64::NEG_INFINITY {
            lower.push((from_lo, r));
        }
        if hi < f64::INFINITY {
            upper.push((from_hi, r));
        }
    } else {
        if lo > f64::NEG_INFINITY {
            upper.push((from_lo, r));
        }
        if hi < f64::INFINITY {
            lower.push((from_hi, r));
        }
    }
    true
}

/// The exact range of `x` over `{(u, x)}` satisfying `rows`, `extra` and `x` in `[xl, xh]`, by
/// Fourier–Motzkin elimination of `u`. `None` when empty.
fn x_range(
    rows: &[Row],
    extra: &Row,
    mut xl: f64,
    mut xh: f64,
    lower: &mut Vec<(f64, f64)>,
    upper: &mut Vec<(f64, f64)>,
) -> Option<(f64, f64)> {
    lower.clear();
    upper.clear();
    for row in rows.iter().chain(std::iter::once(extra)) {
        if !add_row(row, lower, upper, &mut xl, &mut xh) {
            return None;
        }
    }
    // Every lower line below every upper line: p_l + r_l x <= p_u + r_u x, i.e.
    // (r_l - r_u) x <= p_u - p_l. Compare by multiplying (cheap) and divide only to tighten.
    for &(pl, rl) in lower.iter() {
        for &(pu, ru) in upper.iter() {
            let coef = rl - ru;
            let rhs = pu - pl;
            let eps = 1e-12 * (rl.abs() + ru.abs());
            if coef > eps {
                // x <= rhs / coef
                if rhs < xh * coef {
                    xh = rhs / coef;
                }
            } else if coef < -eps {
                // x >= rhs / coef
                if rhs < xl * coef {
                    xl = rhs / coef;
                }
            } else if rhs < -REL_TOL * (pl.abs() + pu.abs()).max(1.0) {
                return None;
            }
        }
    }
    if xl > xh {
        if xl - xh <= REL_TOL * xh.abs().max(1.0) {
            xl = xh;
        } else {
            return None;
        }
    }
    Some((xl, xh))
}

/// Solves `problem` into `work` (`work.x`, `work.u`, `work.t`): backward controllable sets, then
/// the greedy forward pass, from rest to rest.
pub fn solve(problem: &Problem, work: &mut Workspace) -> Result<(), ToppError> {
    let n = problem.points();
    let m = problem.rows_per_point;
    if n < 2
        || problem.x_lo.len() != n
        || problem.x_hi.len() != n
        || problem.rows.len() != n * m
        || problem
            .grid
            .windows(2)
            .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(ToppError::Malformed);
    }
    work.reserve(n, m);
    let Workspace {
        k_lo,
        k_hi,
        x,
        u,
        t,
        lower,
        upper,
    } = work;

    // Backward pass: K_N = {0} (end at rest) if x = 0 is admissible there.
    let last = n - 1;
    match x_range(
        problem.rows_at(last),
        &Row::FREE,
        problem.x_lo[last].max(0.0),
        problem.x_hi[last],
        lower,
        upper,
    ) {
        Some((lo, _)) if lo <= 0.0 => {
            k_lo[last] = 0.0;
            k_hi[last] = 0.0;
        }
        _ => return Err(ToppError::Infeasible { index: last }),
    }
    for i in (0..last).rev() {
        let delta = problem.grid[i + 1] - problem.grid[i];
        let reach = Row {
            a: 2.0 * delta,
            b: 1.0,
            c: 0.0,
            lo: k_lo[i + 1],
            hi: k_hi[i + 1],
        };
        let xl = problem.x_lo[i].max(0.0);
        match x_range(
            problem.rows_at(i),
            &reach,
            xl,
            problem.x_hi[i],
            lower,
            upper,
        ) {
            Some((lo, hi)) => {
                if !hi.is_finite() {
                    return Err(ToppError::Unbounded { index: i });
                }
                k_lo[i] = lo.max(0.0);
                k_hi[i] = hi.max(k_lo[i]);
            }
            None => return Err(ToppError::Infeasible { index: i }),
        }
    }
    if k_lo[0] > REL_TOL * k_hi[0].max(1.0) {
        return Err(ToppError::StartNotAtRest { k_lo: k_lo[0] });
    }

    // Forward pass: the largest u that keeps x_{i+1} controllable.
    x[0] = 0.0;
    t[0] = 0.0;
    for i in 0..last {
        let delta = problem.grid[i + 1] - problem.grid[i];
        let xi = x[i];
        let two_d = 2.0 * delta;
        let mut u_lo = (k_lo[i + 1] - xi) / two_d;
        let mut u_hi = (k_hi[i + 1] - xi) / two_d;
        for row in problem.rows_at(i) {
            let scale = row.b.abs().max(row.c.abs()).max(1.0);
            if row.a.abs() <= 1e-12 * scale {
                continue; // a bound on x alone, which x_i in K_i satisfies
            }
            let rest = row.b * xi + row.c;
            let (l, h) = ((row.lo - rest) / row.a, (row.hi - rest) / row.a);
            let (l, h) = if row.a > 0.0 { (l, h) } else { (h, l) };
            if l > u_lo {
                u_lo = l;
            }
            if h < u_hi {
                u_hi = h;
            }
        }
        // In exact arithmetic u_lo <= u_hi because x_i is in K_i; a rounding-size gap is closed
        // by taking u_hi and clamping x_{i+1} into K_{i+1} below.
        let _ = u_lo;
        let next = (xi + two_d * u_hi).clamp(k_lo[i + 1], k_hi[i + 1]).max(0.0);
        u[i] = (next - xi) / two_d;
        x[i + 1] = next;
        let speed = xi.sqrt() + next.sqrt();
        if speed <= 0.0 {
            return Err(ToppError::Stuck { index: i });
        }
        t[i + 1] = t[i] + two_d / speed;
    }
    x[last] = 0.0;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(points: usize, length: f64, vmax: f64, amax: f64) -> Problem {
        // One joint along q(s) = length * s: q' = length, q'' = 0.
        let grid: Vec<f64> = (0..points)
            .map(|i| i as f64 / (points - 1) as f64)
            .collect();
        let mut p = Problem::new(grid, 1);
        for i in 0..points {
            p.x_hi[i] = (vmax / length).powi(2);
            p.rows_at_mut(i)[0] = Row {
                a: length,
                b: 0.0,
                c: 0.0,
                lo: -amax,
                hi: amax,
            };
        }
        p
    }

    #[test]
    fn trapezoid_on_a_line() {
        // L = 2, v = 1, a = 2: T = L/v + v/a = 2.5 (closed form).
        let p = line(201, 2.0, 1.0, 2.0);
        let mut w = Workspace::new(p.points(), p.rows_per_point);
        solve(&p, &mut w).unwrap();
        let t = *w.t.last().unwrap();
        assert!((t - 2.5).abs() < 2e-3, "T = {t}");
    }

    #[test]
    fn triangle_on_a_line() {
        // L = 1, v = 10, a = 4: T = 2 sqrt(L/a) = 1 (closed form).
        let p = line(201, 1.0, 10.0, 4.0);
        let mut w = Workspace::new(p.points(), p.rows_per_point);
        solve(&p, &mut w).unwrap();
        let t = *w.t.last().unwrap();
        assert!((t - 1.0).abs() < 2e-3, "T = {t}");
    }

    #[test]
    fn infeasible_point_is_reported() {
        let mut p = line(11, 1.0, 1.0, 1.0);
        // At point 5 require x >= 0.5 while the velocity bound there is x <= 0.2.
        p.rows_at_mut(5)[0] = Row {
            a: 0.0,
            b: 1.0,
            c: 0.0,
            lo: 0.5,
            hi: f64::INFINITY,
        };
        p.x_hi[5] = 0.2;
        let mut w = Workspace::new(p.points(), p.rows_per_point);
        assert_eq!(solve(&p, &mut w), Err(ToppError::Infeasible { index: 5 }));
    }

    #[test]
    fn x_range_is_the_exact_projection() {
        // |u| <= 1, |u + x - 2| <= 1 (i.e. 1 - x <= u <= 3 - x): x in [0, 4].
        let rows = [
            Row {
                a: 1.0,
                b: 0.0,
                c: 0.0,
                lo: -1.0,
                hi: 1.0,
            },
            Row {
                a: 1.0,
                b: 1.0,
                c: -2.0,
                lo: -1.0,
                hi: 1.0,
            },
        ];
        let (mut l, mut u) = (Vec::new(), Vec::new());
        let r = x_range(&rows, &Row::FREE, 0.0, f64::INFINITY, &mut l, &mut u).unwrap();
        assert!(
            (r.0 - 0.0).abs() < 1e-15 && (r.1 - 4.0).abs() < 1e-15,
            "{r:?}"
        );
    }
}
