//! Piecewise-linear approximation of energy functions to a tolerance.
//!
//! In: an energy function on `[min, max]` (as [`OpEnergy`]) and a [`PwlTolerance`]. Out: a
//! [`Pwl`]: breakpoints, whether it is convex, and the worst error against the true function in
//! joules and relative to the function's value.
//!
//! Breakpoints are chosen adaptively by the sandwich algorithm's max-error rule: start with the
//! two ends; on every piece, find the point where the chord is farthest from the function (for a
//! convex function, where the tangent is parallel to the chord, i.e. where the inner chord and
//! outer tangent approximations are farthest apart) and split there while that distance exceeds
//! the tolerance. The error is measured at the samples of the function: exact for tables and DP
//! grids (linear between samples), and on a dense grid (4 097 points) for polynomials.
//!
//! A convex result enters the MILP as the epigraph of its chords (`E >= a_k + b_k d`; the chords
//! lie above the function, so the MILP objective never undercounts); a non-convex one with the
//! incremental binary formulation (see `compile`).

use crate::model::{EnergyFunction, PwlTolerance};

use super::input::OpEnergy;

/// Samples of a polynomial energy function.
const POLY_SAMPLES: usize = 4097;

/// A piecewise-linear approximation.
#[derive(Debug, Clone, PartialEq)]
pub struct Pwl {
    /// Breakpoints `(d, E)`, d strictly increasing (a single point for a fixed duration).
    pub points: Vec<(f64, f64)>,
    /// True when the PWL's slopes never decrease (epigraph formulation). Samples that are not quite
    /// convex but whose approximation is (noise within the tolerance) count as convex.
    pub convex: bool,
    /// Worst `|PWL - E|` over the domain, J.
    pub max_error: f64,
    /// Worst `|PWL - E| / |E|`.
    pub max_rel_error: f64,
}

impl Pwl {
    /// Value of the PWL at `d` (clamped to the domain).
    pub fn eval(&self, d: f64) -> f64 {
        crate::model::table_eval(&self.points, d)
    }

    /// The chords as lines `(intercept a, slope b)`: `E = a + b d`.
    pub fn lines(&self) -> Vec<(f64, f64)> {
        self.points
            .windows(2)
            .map(|w| {
                let ((x0, y0), (x1, y1)) = (w[0], w[1]);
                let b = (y1 - y0) / (x1 - x0);
                (y0 - b * x0, b)
            })
            .collect()
    }
}

/// Samples of `energy` on `[min, max]`.
pub fn samples(energy: &OpEnergy, min: f64, max: f64) -> Vec<(f64, f64)> {
    if max.is_nan() || max <= min {
        return vec![(min, energy.eval(min))];
    }
    let mut xs: Vec<f64> = match energy {
        OpEnergy::Fixed { .. } => vec![min],
        OpEnergy::Given(EnergyFunction::Table(pts)) | OpEnergy::Grid(pts) => pts
            .iter()
            .map(|p| p.0)
            .filter(|&d| d > min && d < max)
            .chain([min, max])
            .collect(),
        OpEnergy::Given(EnergyFunction::Polynomial { .. }) => (0..POLY_SAMPLES)
            .map(|i| min + (max - min) * i as f64 / (POLY_SAMPLES - 1) as f64)
            .collect(),
    };
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (1.0 + b.abs()));
    xs.into_iter().map(|d| (d, energy.eval(d))).collect()
}

fn allowed(tol: PwlTolerance, y: f64) -> f64 {
    match tol {
        PwlTolerance::Relative(r) => (r * y.abs()).max(1e-9),
        PwlTolerance::Absolute(a) => a.max(1e-12),
    }
}

/// True when the slopes of the samples never decrease (up to rounding).
pub fn is_convex(s: &[(f64, f64)]) -> bool {
    let slopes: Vec<f64> = s
        .windows(2)
        .map(|w| (w[1].1 - w[0].1) / (w[1].0 - w[0].0))
        .collect();
    slopes
        .windows(2)
        .all(|w| w[1] - w[0] >= -1e-9 * (1.0 + w[0].abs().max(w[1].abs())))
}

/// The lower convex hull of sorted samples (Andrew's monotone chain).
pub fn lower_hull(s: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut h: Vec<(f64, f64)> = Vec::with_capacity(s.len());
    for &p in s {
        while h.len() >= 2 {
            let (a, b) = (h[h.len() - 2], h[h.len() - 1]);
            // Drop b when it lies on or above the segment a–p.
            if (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0) <= 0.0 {
                h.pop();
            } else {
                break;
            }
        }
        h.push(p);
    }
    h
}

fn half(tol: PwlTolerance) -> PwlTolerance {
    match tol {
        PwlTolerance::Relative(r) => PwlTolerance::Relative(r / 2.0),
        PwlTolerance::Absolute(a) => PwlTolerance::Absolute(a / 2.0),
    }
}

/// Approximates the samples `s` (sorted, finite) to `tol`. A function that is convex up to half
/// the tolerance (DP grids carry small numerical ripples) is replaced by its lower convex hull,
/// which is then approximated to the other half: convex (an epigraph, no binaries), and still
/// within the tolerance of the samples.
pub fn approximate(s: &[(f64, f64)], tol: PwlTolerance) -> Pwl {
    if s.len() > 2 && !is_convex(s) {
        let hull = lower_hull(s);
        let close = s.iter().all(|&(x, y)| {
            let h = crate::model::table_eval(&hull, x);
            (y - h).abs() <= allowed(half(tol), y)
        });
        if close {
            let mut p = refine(&hull, half(tol));
            measure(&mut p, s);
            return p;
        }
    }
    refine(s, tol)
}

fn refine(s: &[(f64, f64)], tol: PwlTolerance) -> Pwl {
    if s.len() <= 2 {
        let mut p = Pwl {
            points: s.to_vec(),
            convex: true,
            max_error: 0.0,
            max_rel_error: 0.0,
        };
        measure(&mut p, s);
        return p;
    }
    let last = s.len() - 1;
    let mut keep = vec![false; s.len()];
    keep[0] = true;
    keep[last] = true;
    let mut stack = vec![(0usize, last)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let ((x0, y0), (x1, y1)) = (s[a], s[b]);
        let mut worst = (1.0, usize::MAX);
        for (k, &(x, y)) in s.iter().enumerate().take(b).skip(a + 1) {
            let chord = y0 + (y1 - y0) * (x - x0) / (x1 - x0);
            let ratio = (chord - y).abs() / allowed(tol, y);
            if ratio > worst.0 {
                worst = (ratio, k);
            }
        }
        if worst.1 != usize::MAX {
            keep[worst.1] = true;
            stack.push((a, worst.1));
            stack.push((worst.1, b));
        }
    }
    let points: Vec<(f64, f64)> = s
        .iter()
        .zip(&keep)
        .filter(|(_, k)| **k)
        .map(|(p, _)| *p)
        .collect();
    let mut p = Pwl {
        convex: is_convex(&points),
        points,
        max_error: 0.0,
        max_rel_error: 0.0,
    };
    measure(&mut p, s);
    p
}

fn measure(p: &mut Pwl, s: &[(f64, f64)]) {
    let (mut e, mut r) = (0.0f64, 0.0f64);
    for &(x, y) in s {
        let d = (p.eval(x) - y).abs();
        e = e.max(d);
        if y != 0.0 {
            r = r.max(d / y.abs());
        }
    }
    p.max_error = e;
    p.max_rel_error = r;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convex_polynomial_meets_tolerance_with_few_pieces() {
        // E(d) = 100/d + 5 d on [1, 10]: convex; chord error bound known per piece.
        let f = OpEnergy::Given(EnergyFunction::Polynomial {
            terms: vec![(-1, 100.0), (1, 5.0)],
            min: 1.0,
            max: 10.0,
        });
        let s = samples(&f, 1.0, 10.0);
        let p = approximate(&s, PwlTolerance::Relative(0.005));
        assert!(p.convex);
        assert!(p.max_rel_error <= 0.005 + 1e-12, "{}", p.max_rel_error);
        // Chords of a convex function lie above it.
        for &(x, y) in &s {
            assert!(p.eval(x) >= y - 1e-9);
        }
        assert!(p.points.len() < 40, "{} points", p.points.len());
    }

    #[test]
    fn table_eval_matches_a_linear_scan() {
        // The binary search against the obvious scan over every segment, on uneven points
        // (with a repeated duration) and at points on, between and beyond the breakpoints.
        let pts = vec![
            (1.0, 5.0),
            (1.5, 3.0),
            (1.5, 2.5),
            (2.25, 4.0),
            (4.0, 1.0),
            (9.0, 2.0),
        ];
        let scan = |d: f64| {
            let d = d.clamp(1.0, 9.0);
            for w in pts.windows(2) {
                let ((d0, e0), (d1, e1)): ((f64, f64), (f64, f64)) = (w[0], w[1]);
                if d <= d1 {
                    let s = if d1 > d0 { (d - d0) / (d1 - d0) } else { 0.0 };
                    return e0 + s * (e1 - e0);
                }
            }
            2.0
        };
        for k in 0..=200 {
            let d = 0.5 + 9.0 * k as f64 / 200.0;
            let (a, b) = (crate::model::table_eval(&pts, d), scan(d));
            assert!((a - b).abs() < 1e-12, "d = {d}: {a} vs {b}");
        }
        for &(d, _) in &pts {
            assert!((crate::model::table_eval(&pts, d) - scan(d)).abs() < 1e-12);
        }
        assert_eq!(crate::model::table_eval(&[], 1.0), 0.0);
    }

    #[test]
    fn nonconvex_table_is_detected_and_kept_exact() {
        let pts = vec![(1.0, 10.0), (2.0, 4.0), (3.0, 6.0), (4.0, 2.0)];
        let f = OpEnergy::Given(EnergyFunction::Table(pts.clone()));
        let s = samples(&f, 1.0, 4.0);
        let p = approximate(&s, PwlTolerance::Absolute(1e-6));
        assert!(!p.convex);
        assert_eq!(p.points, pts);
        assert_eq!(p.max_error, 0.0);
    }
}
