//! The numbers the barrier objective is evaluated in, and where its terms are summed.
//!
//! Every term depends on the β of at most two neighbouring grid points. [`D2`] carries a value
//! with its gradient and Hessian in those two (forward mode, second order) for the Newton steps;
//! plain `f64` carries the value alone for the line search. Both implement [`Num`], so the
//! objective has one code path. [`Band`] sums terms into a gradient and a tridiagonal Hessian
//! (each term's block projected onto the positive semidefinite cone), [`Value`] into a number.

/// A value with its gradient and Hessian in two variables (forward-mode, second order): the
/// β of a segment's two ends.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct D2 {
    v: f64,
    g: [f64; 2],
    /// ∂², ∂ first ∂ second, ∂² second.
    h: [f64; 3],
}

impl D2 {
    fn lin(v: f64, g0: f64, g1: f64) -> D2 {
        D2 {
            v,
            g: [g0, g1],
            h: [0.0; 3],
        }
    }
    /// `self + k·o`.
    fn axpy(self, k: f64, o: D2) -> D2 {
        D2 {
            v: self.v + k * o.v,
            g: [self.g[0] + k * o.g[0], self.g[1] + k * o.g[1]],
            h: [
                self.h[0] + k * o.h[0],
                self.h[1] + k * o.h[1],
                self.h[2] + k * o.h[2],
            ],
        }
    }
    fn scale(self, k: f64) -> D2 {
        D2::default().axpy(k, self)
    }
    fn plus(self, c: f64) -> D2 {
        D2 {
            v: self.v + c,
            ..self
        }
    }
    fn mul(self, o: D2) -> D2 {
        let (a, b) = (self, o);
        D2 {
            v: a.v * b.v,
            g: [a.g[0] * b.v + b.g[0] * a.v, a.g[1] * b.v + b.g[1] * a.v],
            h: [
                a.h[0] * b.v + b.h[0] * a.v + 2.0 * a.g[0] * b.g[0],
                a.h[1] * b.v + b.h[1] * a.v + a.g[0] * b.g[1] + a.g[1] * b.g[0],
                a.h[2] * b.v + b.h[2] * a.v + 2.0 * a.g[1] * b.g[1],
            ],
        }
    }
    /// `f(self)` from `f`, `f'` and `f''` at `self.v`.
    fn chain(self, f: f64, f1: f64, f2: f64) -> D2 {
        let g = self.g;
        D2 {
            v: f,
            g: [f1 * g[0], f1 * g[1]],
            h: [
                f1 * self.h[0] + f2 * g[0] * g[0],
                f1 * self.h[1] + f2 * g[0] * g[1],
                f1 * self.h[2] + f2 * g[1] * g[1],
            ],
        }
    }
    fn sqrt(self) -> D2 {
        let s = self.v.sqrt();
        self.chain(s, 0.5 / s, -0.25 / (s * self.v))
    }
    fn recip(self) -> D2 {
        let r = 1.0 / self.v;
        self.chain(r, -r * r, 2.0 * r * r * r)
    }
}

/// The minimiser of `w s − μ log(s − g) − μ log s` (the barrier epigraph of `w·max(g, 0)`):
/// `w s² − (w g + 2μ) s + μ g = 0`, written without cancellation on either side of 0. Returns
/// `s` and `s − g`.
pub(super) fn clip_s(g: f64, w: f64, mu: f64) -> (f64, f64) {
    let wg = w * g;
    let r = (wg * wg + 4.0 * mu * mu).sqrt();
    if g >= 0.0 {
        let small = 4.0 * mu * mu / (r + wg);
        (
            (wg + 2.0 * mu + r) / (2.0 * w),
            (2.0 * mu + small) / (2.0 * w),
        )
    } else {
        let s = (2.0 * mu + 4.0 * mu * mu / (r - wg)) / (2.0 * w);
        (s, s - g)
    }
}

/// The 2×2 block `[h0 h1; h1 h2]` projected onto the positive semidefinite cone.
pub(super) fn psd(h: [f64; 3]) -> [f64; 3] {
    if h[0] >= 0.0 && h[2] >= 0.0 && h[0] * h[2] >= h[1] * h[1] {
        return h;
    }
    let m = 0.5 * (h[0] + h[2]);
    let r = (0.25 * (h[0] - h[2]).powi(2) + h[1] * h[1]).sqrt();
    let top = m + r;
    if top <= 0.0 {
        return [0.0; 3];
    }
    // Eigenvector of the larger eigenvalue.
    let (x, y) = if h[1].abs() > 1e-300 {
        (h[1], top - h[0])
    } else if h[0] >= h[2] {
        (1.0, 0.0)
    } else {
        (0.0, 1.0)
    };
    let n = x * x + y * y;
    [top * x * x / n, top * x * y / n, top * y * y / n]
}

/// Gradient and tridiagonal Hessian of a sum of two-point terms.
#[derive(Debug, Clone, Default)]
pub(super) struct Band {
    pub(super) f: f64,
    pub(super) g: Vec<f64>,
    pub(super) diag: Vec<f64>,
    pub(super) off: Vec<f64>,
}

/// A scalar of the objective: `f64` (value) or [`D2`] (value, gradient, Hessian).
pub(super) trait Num: Copy {
    /// A linear function of the two points' β with value `v`.
    fn lin(v: f64, g0: f64, g1: f64) -> Self;
    fn zero() -> Self;
    fn val(&self) -> f64;
    /// `self + k·o`.
    fn axpy(self, k: f64, o: Self) -> Self;
    fn scale(self, k: f64) -> Self;
    fn plus(self, c: f64) -> Self;
    fn mul(self, o: Self) -> Self;
    /// `f(self)` from `f`, `f'` and `f''` at the value.
    fn chain(self, f: f64, f1: f64, f2: f64) -> Self;
    fn sqrt(self) -> Self;
    fn recip(self) -> Self;
    /// A one-point term of the first point moved to the second.
    fn second(self) -> Self;
}

impl Num for f64 {
    fn lin(v: f64, _: f64, _: f64) -> f64 {
        v
    }
    fn zero() -> f64 {
        0.0
    }
    fn val(&self) -> f64 {
        *self
    }
    fn axpy(self, k: f64, o: f64) -> f64 {
        self + k * o
    }
    fn scale(self, k: f64) -> f64 {
        k * self
    }
    fn plus(self, c: f64) -> f64 {
        self + c
    }
    fn mul(self, o: f64) -> f64 {
        self * o
    }
    fn chain(self, f: f64, _: f64, _: f64) -> f64 {
        f
    }
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    fn recip(self) -> f64 {
        1.0 / self
    }
    fn second(self) -> f64 {
        self
    }
}

impl Num for D2 {
    fn lin(v: f64, g0: f64, g1: f64) -> D2 {
        D2::lin(v, g0, g1)
    }
    fn zero() -> D2 {
        D2::default()
    }
    fn val(&self) -> f64 {
        self.v
    }
    fn axpy(self, k: f64, o: D2) -> D2 {
        D2::axpy(self, k, o)
    }
    fn scale(self, k: f64) -> D2 {
        D2::scale(self, k)
    }
    fn plus(self, c: f64) -> D2 {
        D2::plus(self, c)
    }
    fn mul(self, o: D2) -> D2 {
        D2::mul(self, o)
    }
    fn chain(self, f: f64, f1: f64, f2: f64) -> D2 {
        D2::chain(self, f, f1, f2)
    }
    fn sqrt(self) -> D2 {
        D2::sqrt(self)
    }
    fn recip(self) -> D2 {
        D2::recip(self)
    }
    fn second(self) -> D2 {
        D2 {
            v: self.v,
            g: [0.0, self.g[0]],
            h: [0.0, 0.0, self.h[0]],
        }
    }
}

/// Where the terms of the objective are summed.
pub(super) trait Sink<N: Num> {
    fn reset(&mut self, n: usize);
    /// Adds term `t` over points `(i, i + 1)`.
    fn add(&mut self, i: usize, t: N);
    /// Adds `min_s {w s − μ log(s − g) − μ log s}`, the barrier epigraph of `w·max(g, 0)` with
    /// s at its minimiser ([`clip_s`]).
    fn epigraph(&mut self, i: usize, g: N, w: f64, mu: f64);
    /// Adds `λ·other` (its Hessian only for λ ≥ 0).
    fn add_scaled(&mut self, lambda: f64, other: &Self);
}

/// The value of the objective alone.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Value(pub(super) f64);

impl Sink<f64> for Value {
    fn reset(&mut self, _: usize) {
        self.0 = 0.0;
    }
    fn add(&mut self, _: usize, t: f64) {
        self.0 += t;
    }
    fn epigraph(&mut self, _: usize, g: f64, w: f64, mu: f64) {
        let (s, r) = clip_s(g, w, mu);
        self.0 += w * s - mu * r.ln() - mu * s.ln();
    }
    fn add_scaled(&mut self, lambda: f64, other: &Value) {
        self.0 += lambda * other.0;
    }
}

impl Sink<D2> for Band {
    fn reset(&mut self, n: usize) {
        self.f = 0.0;
        for v in [&mut self.g, &mut self.diag] {
            v.clear();
            v.resize(n, 0.0);
        }
        self.off.clear();
        self.off.resize(n.saturating_sub(1), 0.0);
    }

    #[inline]
    fn add(&mut self, i: usize, t: D2) {
        self.f += t.v;
        self.g[i] += t.g[0];
        self.g[i + 1] += t.g[1];
        let h = psd(t.h);
        self.diag[i] += h[0];
        self.off[i] += h[1];
        self.diag[i + 1] += h[2];
    }

    /// By the envelope theorem the gradient is `(μ/r) ∇g` (r = s − g) and the Hessian
    /// `μ/(r² + s²) ∇g ∇gᵀ + (μ/r) ∇²g` (∇²g projected).
    fn epigraph(&mut self, i: usize, g: D2, w: f64, mu: f64) {
        let (s, r) = clip_s(g.v, w, mu);
        self.f += w * s - mu * r.ln() - mu * s.ln();
        let k1 = mu / r;
        self.g[i] += k1 * g.g[0];
        self.g[i + 1] += k1 * g.g[1];
        let kap = mu / (r * r + s * s);
        let h = psd(g.h);
        self.diag[i] += kap * g.g[0] * g.g[0] + k1 * h[0];
        self.off[i] += kap * g.g[0] * g.g[1] + k1 * h[1];
        self.diag[i + 1] += kap * g.g[1] * g.g[1] + k1 * h[2];
    }

    fn add_scaled(&mut self, lambda: f64, other: &Band) {
        self.f += lambda * other.f;
        let k = lambda.max(0.0);
        for (o, g) in self.g.iter_mut().zip(&other.g) {
            *o += lambda * g;
        }
        for (o, h) in self.diag.iter_mut().zip(&other.diag) {
            *o += k * h;
        }
        for (o, h) in self.off.iter_mut().zip(&other.off) {
            *o += k * h;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Finite differences of a D2 expression against its derivatives.
    #[test]
    fn second_order_derivatives_match_finite_differences() {
        let f = |b0: f64, b1: f64| {
            let x = D2::lin(b0, 1.0, 0.0);
            let y = D2::lin(b1, 0.0, 1.0);
            let bq = x.scale(0.3).axpy(0.7, y);
            let nu = bq.sqrt();
            let t = x.scale(-2.0).axpy(1.5, y).axpy(0.4, nu).plus(0.2);
            let e = t.mul(t).mul(nu.recip()).scale(0.7).axpy(-0.3, t);
            e.axpy(1.0, bq.recip().scale(0.1))
        };
        let (b0, b1, h) = (0.6, 0.4, 1e-5);
        let c = f(b0, b1);
        let g0 = (f(b0 + h, b1).v - f(b0 - h, b1).v) / (2.0 * h);
        let g1 = (f(b0, b1 + h).v - f(b0, b1 - h).v) / (2.0 * h);
        let h01 = (f(b0 + h, b1 + h).v - f(b0 + h, b1 - h).v - f(b0 - h, b1 + h).v
            + f(b0 - h, b1 - h).v)
            / (4.0 * h * h);
        let h00 = (f(b0 + h, b1).v - 2.0 * c.v + f(b0 - h, b1).v) / (h * h);
        assert!(
            (c.g[0] - g0).abs() < 1e-6 * (1.0 + g0.abs()),
            "{} {}",
            c.g[0],
            g0
        );
        assert!((c.g[1] - g1).abs() < 1e-6 * (1.0 + g1.abs()));
        assert!(
            (c.h[1] - h01).abs() < 1e-3 * (1.0 + h01.abs()),
            "{} {}",
            c.h[1],
            h01
        );
        assert!(
            (c.h[0] - h00).abs() < 1e-3 * (1.0 + h00.abs()),
            "{} {}",
            c.h[0],
            h00
        );
    }

    /// The epigraph's minimiser tends to `max(g, 0)`.
    #[test]
    fn the_epigraph_minimiser_approaches_the_positive_part() {
        for g in [-3.0, -1e-3, 0.0, 1e-3, 2.0] {
            let (s, r) = clip_s(g, 2.0, 1e-9);
            assert!((s - f64::max(g, 0.0)).abs() < 1e-6, "{g}: {s}");
            assert!(r > 0.0 && s > 0.0 && (s - g - r).abs() < 1e-12);
            // Stationary: w − μ/r − μ/s = 0.
            assert!((2.0 - 1e-9 / r - 1e-9 / s).abs() < 1e-6);
        }
    }

    #[test]
    fn projection_keeps_psd_blocks_and_fixes_others() {
        assert_eq!(psd([2.0, 1.0, 1.0]), [2.0, 1.0, 1.0]);
        let p = psd([1.0, 2.0, 1.0]); // eigenvalues 3 and −1
        assert!((p[0] - 1.5).abs() < 1e-12 && (p[1] - 1.5).abs() < 1e-12);
        assert_eq!(psd([-1.0, 0.0, -2.0]), [0.0; 3]);
    }
}
