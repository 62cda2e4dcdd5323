//! C² cubic splines with not-a-knot end conditions, vector valued.
//!
//! In: strictly increasing knots and one point (a joint vector) per knot. Out: a
//! [`CubicSpline`] that evaluates the curve and its first two derivatives anywhere in the knot
//! range. [`chord_knots`] gives the convention of waypoint paths: knots at the cumulative
//! Euclidean chord length (joint units, rad or m) normalised to `[0, 1]`; this is the same
//! convention as `scipy.interpolate.CubicSpline(bc_type="not-a-knot")` on chord-length knots,
//! so other tools given the same waypoints get the same path.
//!
//! End conditions: not-a-knot (the third derivative is continuous at the second and the
//! second-to-last knot). With two points the spline is the straight line; with three, both
//! not-a-knot conditions coincide and the spline is the single interpolating parabola; with four
//! it is the single interpolating cubic. Construction solves a tridiagonal system for the knot
//! second derivatives ("moments") in O(n) per joint.

use std::fmt;

/// Why a spline could not be built.
#[derive(Debug, Clone, PartialEq)]
pub enum SplineError {
    /// Fewer than two points.
    TooFewPoints {
        /// Points given.
        count: usize,
    },
    /// Knots and points differ in number, or the points differ in dimension.
    Shape {
        /// Index of the offending point.
        index: usize,
        /// Expected dimension (or number of knots).
        expected: usize,
        /// Found dimension (or number of points).
        found: usize,
    },
    /// Knot `index + 1` is not greater than knot `index` (or a value is not finite).
    NotIncreasing {
        /// Index of the first knot of the bad span.
        index: usize,
    },
    /// A point has a NaN or infinite coordinate.
    NotFinite {
        /// Index of the point.
        index: usize,
    },
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SplineError::TooFewPoints { count } => {
                write!(f, "a spline needs at least 2 points, got {count}")
            }
            SplineError::Shape {
                index,
                expected,
                found,
            } => write!(
                f,
                "point {index} has {found} coordinates where {expected} were expected"
            ),
            SplineError::NotIncreasing { index } => {
                write!(f, "knot {} is not greater than knot {index}", index + 1)
            }
            SplineError::NotFinite { index } => {
                write!(
                    f,
                    "point {index} has a coordinate that is not a finite number"
                )
            }
        }
    }
}

/// A vector-valued C² cubic spline with not-a-knot end conditions.
///
/// Segment `k` covers `[knots[k], knots[k+1]]`; on it coordinate `j` is
/// `c0 + c1 d + c2 d² + c3 d³` with `d = x - knots[k]`.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    knots: Vec<f64>,
    dim: usize,
    /// `coeffs[k * dim + j] = [c0, c1, c2, c3]`.
    coeffs: Vec<[f64; 4]>,
}

/// Knots at the cumulative Euclidean chord length of `points`, normalised to `[0, 1]`.
///
/// Errors: fewer than two points, points of different dimension, non-finite values, and two
/// consecutive equal points ([`SplineError::NotIncreasing`] with the index of the first of the
/// two, i.e. the span index).
pub fn chord_knots(points: &[Vec<f64>]) -> Result<Vec<f64>, SplineError> {
    if points.len() < 2 {
        return Err(SplineError::TooFewPoints {
            count: points.len(),
        });
    }
    let dim = points[0].len();
    let mut knots = Vec::with_capacity(points.len());
    knots.push(0.0);
    let mut total = 0.0;
    for (k, w) in points.windows(2).enumerate() {
        if w[1].len() != dim {
            return Err(SplineError::Shape {
                index: k + 1,
                expected: dim,
                found: w[1].len(),
            });
        }
        if w[0].iter().chain(&w[1]).any(|v| !v.is_finite()) {
            let bad = if w[0].iter().all(|v| v.is_finite()) {
                k + 1
            } else {
                k
            };
            return Err(SplineError::NotFinite { index: bad });
        }
        let len = w[0]
            .iter()
            .zip(&w[1])
            .map(|(a, b)| (b - a) * (b - a))
            .sum::<f64>()
            .sqrt();
        if len <= 0.0 {
            return Err(SplineError::NotIncreasing { index: k });
        }
        total += len;
        knots.push(total);
    }
    for k in knots.iter_mut() {
        *k /= total;
    }
    // Guard against rounding: the last knot is exactly 1.
    if let Some(last) = knots.last_mut() {
        *last = 1.0;
    }
    Ok(knots)
}

impl CubicSpline {
    /// The not-a-knot spline through `points[i]` at `knots[i]`.
    ///
    /// `knots`: strictly increasing, finite, at least two. `points`: one vector per knot, all of
    /// the same dimension, finite.
    pub fn new(knots: &[f64], points: &[Vec<f64>]) -> Result<CubicSpline, SplineError> {
        let n = knots.len();
        if n < 2 || points.len() < 2 {
            return Err(SplineError::TooFewPoints {
                count: n.min(points.len()),
            });
        }
        if points.len() != n {
            return Err(SplineError::Shape {
                index: n.min(points.len()),
                expected: n,
                found: points.len(),
            });
        }
        let dim = points[0].len();
        for (i, p) in points.iter().enumerate() {
            if p.len() != dim {
                return Err(SplineError::Shape {
                    index: i,
                    expected: dim,
                    found: p.len(),
                });
            }
            if p.iter().any(|v| !v.is_finite()) {
                return Err(SplineError::NotFinite { index: i });
            }
        }
        for (i, w) in knots.windows(2).enumerate() {
            if !(w[0].is_finite() && w[1].is_finite() && w[1] > w[0]) {
                return Err(SplineError::NotIncreasing { index: i });
            }
        }
        let h: Vec<f64> = knots.windows(2).map(|w| w[1] - w[0]).collect();
        let mut coeffs = vec![[0.0; 4]; (n - 1) * dim];
        let mut y = vec![0.0; n];
        let mut m = vec![0.0; n];
        let mut work = Tridiagonal::new(n);
        for j in 0..dim {
            for (i, p) in points.iter().enumerate() {
                y[i] = p[j];
            }
            moments(&h, &y, &mut m, &mut work);
            for k in 0..n - 1 {
                let hk = h[k];
                let delta = (y[k + 1] - y[k]) / hk;
                coeffs[k * dim + j] = [
                    y[k],
                    delta - hk * (2.0 * m[k] + m[k + 1]) / 6.0,
                    m[k] / 2.0,
                    (m[k + 1] - m[k]) / (6.0 * hk),
                ];
            }
        }
        Ok(CubicSpline {
            knots: knots.to_vec(),
            dim,
            coeffs,
        })
    }

    /// Dimension of the points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The knots.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// Where some coordinate's first derivative changes sign inside a segment: the roots of
    /// `c1 + 2 c2 d + 3 c3 d²` strictly inside each segment, increasing. With the knots these
    /// are the points where a joint reverses (its Coulomb friction flips sign).
    pub fn turning_points(&self) -> Vec<f64> {
        let mut out = Vec::new();
        for (k, w) in self.knots.windows(2).enumerate() {
            let len = w[1] - w[0];
            for c in &self.coeffs[k * self.dim..(k + 1) * self.dim] {
                let (a, b, cc) = (3.0 * c[3], 2.0 * c[2], c[1]);
                let mut push = |d: f64| {
                    if d.is_finite() && d > 1e-12 * len && d < len * (1.0 - 1e-12) {
                        out.push(w[0] + d);
                    }
                };
                if a.abs() <= 1e-14 * (b.abs() + cc.abs()) {
                    if b != 0.0 {
                        push(-cc / b);
                    }
                    continue;
                }
                let disc = b * b - 4.0 * a * cc;
                if disc > 0.0 {
                    // Stable quadratic roots.
                    let qq = -0.5 * (b + b.signum() * disc.sqrt());
                    push(qq / a);
                    if qq != 0.0 {
                        push(cc / qq);
                    }
                }
            }
        }
        out.sort_by(f64::total_cmp);
        out
    }

    /// The segment that contains `x` (clamped to the knot range).
    pub fn segment(&self, x: f64) -> usize {
        let last = self.knots.len() - 2;
        // First knot strictly greater than x, minus one.
        let k = self.knots.partition_point(|&t| t <= x);
        k.saturating_sub(1).min(last)
    }

    /// Value, first and second derivative at `x`; `x` outside the knot range is clamped.
    ///
    /// Each output has length [`CubicSpline::dim`]; shorter slices are filled as far as they go.
    pub fn eval(&self, x: f64, q: &mut [f64], dq: &mut [f64], ddq: &mut [f64]) {
        let x = x.clamp(self.knots[0], self.knots[self.knots.len() - 1]);
        let k = self.segment(x);
        let d = x - self.knots[k];
        let row = &self.coeffs[k * self.dim..(k + 1) * self.dim];
        for (j, c) in row.iter().enumerate() {
            if let Some(v) = q.get_mut(j) {
                *v = c[0] + d * (c[1] + d * (c[2] + d * c[3]));
            }
            if let Some(v) = dq.get_mut(j) {
                *v = c[1] + d * (2.0 * c[2] + 3.0 * d * c[3]);
            }
            if let Some(v) = ddq.get_mut(j) {
                *v = 2.0 * c[2] + 6.0 * d * c[3];
            }
        }
    }
}

/// Scratch of the tridiagonal solve.
struct Tridiagonal {
    lower: Vec<f64>,
    diag: Vec<f64>,
    upper: Vec<f64>,
    rhs: Vec<f64>,
}

impl Tridiagonal {
    fn new(n: usize) -> Self {
        Tridiagonal {
            lower: vec![0.0; n],
            diag: vec![0.0; n],
            upper: vec![0.0; n],
            rhs: vec![0.0; n],
        }
    }

    /// Thomas algorithm on the first `n` rows; the solution overwrites `rhs`.
    fn solve(&mut self, n: usize) {
        for i in 1..n {
            let w = self.lower[i] / self.diag[i - 1];
            self.diag[i] -= w * self.upper[i - 1];
            self.rhs[i] -= w * self.rhs[i - 1];
        }
        self.rhs[n - 1] /= self.diag[n - 1];
        for i in (0..n - 1).rev() {
            self.rhs[i] = (self.rhs[i] - self.upper[i] * self.rhs[i + 1]) / self.diag[i];
        }
    }
}

/// Second derivatives `m` at the knots of the not-a-knot spline through `y` (spacings `h`).
fn moments(h: &[f64], y: &[f64], m: &mut [f64], t: &mut Tridiagonal) {
    let n = y.len();
    let delta = |k: usize| (y[k + 1] - y[k]) / h[k];
    match n {
        2 => {
            m[0] = 0.0;
            m[1] = 0.0;
        }
        3 => {
            // Both not-a-knot conditions coincide: the interpolating parabola, y'' = 2 f[x0,x1,x2].
            let c = 2.0 * (delta(1) - delta(0)) / (h[0] + h[1]);
            m.fill(c);
        }
        _ => {
            // Interior rows i = 1..n-2: h[i-1] m[i-1] + 2 (h[i-1] + h[i]) m[i] + h[i] m[i+1]
            //   = 6 (delta_i - delta_{i-1}).
            // Not-a-knot at knot 1: h1 m0 - (h0 + h1) m1 + h0 m2 = 0, so
            //   m0 = ((h0 + h1) m1 - h0 m2) / h1, substituted into row 1 (and likewise at the end),
            // leaves a diagonally dominant tridiagonal system in m[1..n-1].
            let u = n - 2; // unknowns m[1] ..= m[n-2]
            for r in 0..u {
                let i = r + 1;
                t.lower[r] = h[i - 1];
                t.diag[r] = 2.0 * (h[i - 1] + h[i]);
                t.upper[r] = h[i];
                t.rhs[r] = 6.0 * (delta(i) - delta(i - 1));
            }
            let (h0, h1) = (h[0], h[1]);
            t.diag[0] += h0 * (h0 + h1) / h1;
            t.upper[0] -= h0 * h0 / h1;
            let (ha, hb) = (h[n - 3], h[n - 2]);
            // m[n-1] = ((ha + hb) m[n-2] - hb m[n-3]) / ha
            t.diag[u - 1] += hb * (ha + hb) / ha;
            t.lower[u - 1] -= hb * hb / ha;
            if u == 1 {
                // n == 3 is handled above; unreachable for n >= 4.
                m.fill(0.0);
                return;
            }
            t.solve(u);
            m[1..n - 1].copy_from_slice(&t.rhs[..u]);
            m[0] = ((h0 + h1) * m[1] - h0 * m[2]) / h1;
            m[n - 1] = ((ha + hb) * m[n - 2] - hb * m[n - 3]) / ha;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval1(s: &CubicSpline, x: f64) -> (f64, f64, f64) {
        let (mut q, mut dq, mut ddq) = ([0.0], [0.0], [0.0]);
        s.eval(x, &mut q, &mut dq, &mut ddq);
        (q[0], dq[0], ddq[0])
    }

    #[test]
    fn reproduces_a_cubic_exactly() {
        // Not-a-knot splines reproduce cubic polynomials (the conditions hold for any cubic).
        let f = |x: f64| 1.0 - 2.0 * x + 0.5 * x * x + 3.0 * x * x * x;
        let knots = [0.0, 0.1, 0.35, 0.5, 0.8, 1.0];
        let pts: Vec<Vec<f64>> = knots.iter().map(|&x| vec![f(x)]).collect();
        let s = CubicSpline::new(&knots, &pts).unwrap();
        for i in 0..=50 {
            let x = i as f64 / 50.0;
            let (q, dq, ddq) = eval1(&s, x);
            assert!((q - f(x)).abs() < 1e-12, "q at {x}");
            assert!((dq - (-2.0 + x + 9.0 * x * x)).abs() < 1e-10, "dq at {x}");
            assert!((ddq - (1.0 + 18.0 * x)).abs() < 1e-9, "ddq at {x}");
        }
    }

    #[test]
    fn three_points_give_the_parabola() {
        let knots = [0.0, 0.3, 1.0];
        let f = |x: f64| 2.0 + x - 4.0 * x * x;
        let pts: Vec<Vec<f64>> = knots.iter().map(|&x| vec![f(x)]).collect();
        let s = CubicSpline::new(&knots, &pts).unwrap();
        for i in 0..=20 {
            let x = i as f64 / 20.0;
            let (q, dq, ddq) = eval1(&s, x);
            assert!((q - f(x)).abs() < 1e-12);
            assert!((dq - (1.0 - 8.0 * x)).abs() < 1e-12);
            assert!((ddq + 8.0).abs() < 1e-12);
        }
    }

    #[test]
    fn two_points_give_the_line() {
        let s = CubicSpline::new(&[0.0, 1.0], &[vec![1.0, -1.0], vec![3.0, 0.0]]).unwrap();
        let (mut q, mut dq, mut ddq) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        s.eval(0.25, &mut q, &mut dq, &mut ddq);
        assert_eq!(q, [1.5, -0.75]);
        assert_eq!(dq, [2.0, 1.0]);
        assert_eq!(ddq, [0.0, 0.0]);
    }

    #[test]
    fn interpolates_and_is_c2_at_knots() {
        let knots = [0.0, 0.2, 0.3, 0.6, 0.7, 1.0];
        let ys = [0.0, 1.0, -0.5, 0.3, 2.0, 1.0];
        let pts: Vec<Vec<f64>> = ys.iter().map(|&y| vec![y]).collect();
        let s = CubicSpline::new(&knots, &pts).unwrap();
        for (k, &x) in knots.iter().enumerate() {
            assert!((eval1(&s, x).0 - ys[k]).abs() < 1e-12);
        }
        // Left limit of segment k-1 at knot k against segment k's values there.
        for k in 1..5 {
            let c = s.coeffs[k - 1];
            let h = knots[k] - knots[k - 1];
            let left = (
                c[0] + h * (c[1] + h * (c[2] + h * c[3])),
                c[1] + h * (2.0 * c[2] + 3.0 * h * c[3]),
                2.0 * c[2] + 6.0 * h * c[3],
            );
            let r = s.coeffs[k];
            assert!((left.0 - r[0]).abs() < 1e-12, "q jumps at knot {k}");
            assert!((left.1 - r[1]).abs() < 1e-10, "q' jumps at knot {k}");
            assert!((left.2 - 2.0 * r[2]).abs() < 1e-9, "q'' jumps at knot {k}");
        }
        // Not-a-knot: the third derivative agrees across knots 1 and n-2.
        let c = &s.coeffs;
        assert!((c[0][3] - c[1][3]).abs() < 1e-9);
        assert!((c[3][3] - c[4][3]).abs() < 1e-9);
    }

    #[test]
    fn chord_length_knots() {
        let pts = vec![vec![0.0, 0.0], vec![3.0, 4.0], vec![3.0, 9.0]];
        assert_eq!(chord_knots(&pts).unwrap(), vec![0.0, 0.5, 1.0]);
        let dup = vec![vec![0.0], vec![1.0], vec![1.0], vec![2.0]];
        assert_eq!(
            chord_knots(&dup),
            Err(SplineError::NotIncreasing { index: 1 })
        );
        assert_eq!(
            chord_knots(&[vec![1.0]]),
            Err(SplineError::TooFewPoints { count: 1 })
        );
    }
}
