//! Joint limits along a path, as the linear rows of a TOPP-RA [`Problem`].
//!
//! In: a path `q(s)` (a [`CubicSpline`] on `s` in `[0, 1]`), a grid, per-joint velocity,
//! acceleration and torque limits, and optionally the path-projected torque coefficients at each
//! grid point (`tau = A s̈ + B ṡ² + C ṡ + D`, paper eq. 5 with `D` = gravity + Coulomb for
//! `ṡ > 0`). Out: the [`Problem`] whose solution respects those limits.
//!
//! Rows, with `x = ṡ²`, `u = s̈`:
//! * velocity: `|q'_j| ṡ <= v_j`, i.e. `x <= v_j² / q'_j²` (eq. 3);
//! * acceleration: `-a_j <= q'_j u + q''_j x <= a_j` (eq. 4);
//! * torque: `-T_j <= A_j u + B_j x + C_j sqrt(x) + D_j <= T_j` (eq. 5).
//!
//! Discretisation: the "first-order interpolation" scheme of Pham and Pham (2018, sec. VI-B).
//! Segment `i` keeps `u_i` constant, so `x_{i+1} = x_i + 2 Δ_i u_i`, and its rows hold both at
//! `s_i` with `(u_i, x_i)` and at `s_{i+1}` with `(u_i, x_i + 2 Δ_i u_i)`, which is still linear
//! in `(u_i, x_i)`. The limits then hold at both ends of every segment, not only at its start as
//! with plain collocation; between grid points the error is second order in the grid step.
//!
//! Viscous friction: `C sqrt(x)` is not linear in `x`. We replace it by linear bounds that make
//! every row conservative (the replaced row implies the true one):
//! * from below, the chord `sqrt(x) >= x / sqrt(X)` on `[0, X]`, `X` the velocity bound
//!   `x_hi` of the grid point (which the problem also enforces), or `sqrt(x) >= 0` where no
//!   velocity limit bounds `x`;
//! * from above, the tangent `sqrt(x) <= (x + x0) / (2 sqrt(x0))`, valid for every `x >= 0`
//!   and exact at `x0`.
//!
//! Which bound a row needs depends on the side of the limit and the sign of `C`. The tangent
//! point comes from a first pass ([`Viscous::Chord`]: chord on both sides, slightly
//! optimistic), whose profile gives `x0` for the second, conservative pass
//! ([`Viscous::Tangent`]); the loss of the second pass vanishes where its profile stays near the
//! first. Coulomb friction is the constant `F_c sign(q'_j)` for `ṡ > 0` and sits in `D`; on a
//! segment where `q'_j` changes sign (or that touches a rest point, where RNEA's `sign(0) = 0`
//! applies) the rows hold for every friction value the segment can see, so the jump does not
//! cause a first-order violation inside the segment.

use super::spline::CubicSpline;
use super::toppra::{Problem, Row};
use crate::dynamics::PathCoefficients;

pub use crate::dynamics::JointBounds;

/// How the viscous term `C sqrt(x)` is bounded on the side of a limit that needs an upper
/// bound of `C sqrt(x)` (see the module documentation).
#[derive(Debug, Clone, Copy)]
pub enum Viscous<'a> {
    /// The chord on both sides: one two-sided row per torque limit, slightly optimistic.
    Chord,
    /// The tangent at `x0[i]` where a bound from above is needed; conservative.
    Tangent(&'a [f64]),
}

/// The path's geometry and limits sampled on a grid: everything [`problem`] needs.
#[derive(Debug, Clone, PartialEq)]
pub struct PathSamples {
    /// Grid on `s`.
    pub grid: Vec<f64>,
    /// `q(s_i)`, `q'(s_i)`, `q''(s_i)` per grid point.
    pub q: Vec<Vec<f64>>,
    /// First derivatives per grid point.
    pub dq: Vec<Vec<f64>>,
    /// Second derivatives per grid point.
    pub ddq: Vec<Vec<f64>>,
    /// Torque coefficients per grid point, when torque limits apply.
    /// (`dynamics::project`'s coefficients; its Coulomb term is the moving value, `sign(0) = 0`
    /// at the rest points, where the rows below hold for both.)
    pub torque: Option<Vec<PathCoefficients>>,
}

impl PathSamples {
    /// Samples `spline` on a uniform grid of `points` points on `[0, 1]` (at least 2).
    pub fn uniform(spline: &CubicSpline, points: usize) -> PathSamples {
        let points = points.max(2);
        let dof = spline.dim();
        let grid: Vec<f64> = (0..points)
            .map(|i| i as f64 / (points - 1) as f64)
            .collect();
        let mut q = vec![vec![0.0; dof]; points];
        let mut dq = vec![vec![0.0; dof]; points];
        let mut ddq = vec![vec![0.0; dof]; points];
        for (i, &s) in grid.iter().enumerate() {
            spline.eval(s, &mut q[i], &mut dq[i], &mut ddq[i]);
        }
        PathSamples {
            grid,
            q,
            dq,
            ddq,
            torque: None,
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.q.first().map_or(0, |q| q.len())
    }
}

/// Rows per grid point for `dof` joints: acceleration at both ends of the segment, torque upper
/// and lower at both ends.
pub fn rows_per_point(dof: usize) -> usize {
    6 * dof
}

/// Linear bounds `(slope, offset)` with `C sqrt(x)` between `slope_lo x + off_lo` and
/// `slope_hi x + off_hi` for `x` in `[0, big_x]`.
fn viscous_bounds(c: f64, big_x: f64, x0: Option<f64>) -> ((f64, f64), (f64, f64)) {
    if c == 0.0 {
        return ((0.0, 0.0), (0.0, 0.0));
    }
    // Chord: sqrt(x) >= x / sqrt(X) on [0, X]; sqrt(x) >= 0 if X is infinite.
    let chord = if big_x.is_finite() && big_x > 0.0 {
        (1.0 / big_x.sqrt(), 0.0)
    } else {
        (0.0, 0.0)
    };
    // Tangent: sqrt(x) <= x / (2 sqrt(x0)) + sqrt(x0) / 2 for all x >= 0.
    let above = match x0 {
        Some(x0) if x0 > 0.0 && x0.is_finite() => (0.5 / x0.sqrt(), 0.5 * x0.sqrt()),
        Some(_) if big_x.is_finite() => (0.0, big_x.sqrt()), // sqrt(x) <= sqrt(X)
        _ => chord,
    };
    let below = chord;
    if c > 0.0 {
        ((c * below.0, c * below.1), (c * above.0, c * above.1))
    } else {
        ((c * above.0, c * above.1), (c * below.0, c * below.1))
    }
}

/// Fills `out` (built with [`Problem::new`] on `path.grid` and [`rows_per_point`] rows) with the
/// rows of `path` under `bounds`. `only`: restrict to one joint (used to name the joint that
/// makes a problem infeasible). Does not allocate.
pub fn fill_problem(
    path: &PathSamples,
    bounds: &[JointBounds],
    viscous: Viscous<'_>,
    only: Option<usize>,
    out: &mut Problem,
) {
    let n = path.grid.len();
    let dof = path.dof();
    for i in 0..n {
        let mut xh = f64::INFINITY;
        for (j, b) in bounds.iter().enumerate() {
            if only.is_some_and(|o| o != j) {
                continue;
            }
            let d = path.dq[i][j].abs();
            if d > 0.0 && b.velocity.is_finite() {
                xh = xh.min((b.velocity / d).powi(2));
            }
        }
        out.x_hi[i] = xh;
        out.x_lo[i] = 0.0;
    }
    for i in 0..n {
        let has_next = i + 1 < n;
        let delta = if has_next {
            path.grid[i + 1] - path.grid[i]
        } else {
            0.0
        };
        for (j, &b) in bounds.iter().enumerate().take(dof) {
            let base = i * out.rows_per_point + 6 * j;
            let skip = only.is_some_and(|o| o != j);
            // Acceleration at s_i and at s_{i+1} (eq. 4).
            out.rows[base] = if skip || !b.acceleration.is_finite() {
                Row::FREE
            } else {
                Row {
                    a: path.dq[i][j],
                    b: path.ddq[i][j],
                    c: 0.0,
                    lo: -b.acceleration,
                    hi: b.acceleration,
                }
            };
            out.rows[base + 1] = if skip || !b.acceleration.is_finite() || !has_next {
                Row::FREE
            } else {
                let (d1, d2) = (path.dq[i + 1][j], path.ddq[i + 1][j]);
                Row {
                    a: d1 + 2.0 * delta * d2,
                    b: d2,
                    c: 0.0,
                    lo: -b.acceleration,
                    hi: b.acceleration,
                }
            };
            // Torque at s_i and s_{i+1} (eq. 5), viscous term bounded linearly.
            let torque = match &path.torque {
                Some(t) if !skip && b.torque.is_finite() => Some(t),
                _ => None,
            };
            let Some(torque) = torque else {
                for k in 2..6 {
                    out.rows[base + k] = Row::FREE;
                }
                continue;
            };
            for (end, k) in [(i, 2), (i + 1, 4)] {
                if end >= n || (end == i + 1 && !has_next) {
                    out.rows[base + k] = Row::FREE;
                    out.rows[base + k + 1] = Row::FREE;
                    continue;
                }
                let p = &torque[end];
                let x0 = match viscous {
                    Viscous::Chord => None,
                    Viscous::Tangent(x0) => Some(x0.get(end).copied().unwrap_or(0.0)),
                };
                let ((sl, ol), (sh, oh)) = viscous_bounds(p.c[j], out.x_hi[end], x0);
                // Constant terms of the upper and lower rows. Coulomb friction jumps where
                // q'_j changes sign, possibly inside the segment, and is 0 at rest (RNEA's
                // sign(0) = 0): the rows hold for every friction value the segment can see.
                let f_end = p.coulomb.get(j).copied().unwrap_or(0.0);
                let (mut f_hi, mut f_lo) = (f_end, f_end);
                for e in [i, i + 1] {
                    if e < n && (e == i || has_next) {
                        let f = torque[e].coulomb.get(j).copied().unwrap_or(0.0);
                        f_hi = f_hi.max(f);
                        f_lo = f_lo.min(f);
                    }
                }
                if i == 0 || i + 1 >= n - 1 {
                    f_hi = f_hi.max(0.0);
                    f_lo = f_lo.min(0.0);
                }
                // (g + coulomb) − coulomb, in the order the TOPP-RA rows have always used.
                let d = p.g[j] + p.coulomb[j];
                let (dh, dl) = (d - f_end + f_hi, d - f_end + f_lo);
                // Row on (u, x_end); at the far end x_end = x + 2 delta u.
                let shift = if end == i { 0.0 } else { 2.0 * delta };
                let hi_row = Row {
                    a: p.a[j] + shift * (p.b[j] + sh),
                    b: p.b[j] + sh,
                    c: dh + oh,
                    lo: f64::NEG_INFINITY,
                    hi: b.torque,
                };
                let lo_row = Row {
                    a: p.a[j] + shift * (p.b[j] + sl),
                    b: p.b[j] + sl,
                    c: dl + ol,
                    lo: -b.torque,
                    hi: f64::INFINITY,
                };
                if hi_row.a == lo_row.a && hi_row.b == lo_row.b && hi_row.c == lo_row.c {
                    out.rows[base + k] = Row {
                        lo: -b.torque,
                        ..hi_row
                    };
                    out.rows[base + k + 1] = Row::FREE;
                } else {
                    out.rows[base + k] = hi_row;
                    out.rows[base + k + 1] = lo_row;
                }
            }
        }
    }
}

/// Whether any joint has viscous friction on the path (then a second, tangent pass is needed).
pub fn has_viscous(path: &PathSamples, bounds: &[JointBounds]) -> bool {
    path.torque.as_ref().is_some_and(|t| {
        t.iter().any(|p| {
            p.c.iter()
                .zip(bounds)
                .any(|(&c, b)| c != 0.0 && b.torque.is_finite())
        })
    })
}

/// Tangent points for the conservative pass: the largest `x` of each grid point and its
/// neighbours in the first pass's profile (so that the tangent is exact near the profile and
/// defined at the rest points, where `x = 0`).
pub fn tangent_points(x: &[f64], out: &mut Vec<f64>) {
    out.clear();
    let n = x.len();
    for i in 0..n {
        let mut m = x[i];
        if i > 0 {
            m = m.max(x[i - 1]);
        }
        if i + 1 < n {
            m = m.max(x[i + 1]);
        }
        out.push(m);
    }
}
