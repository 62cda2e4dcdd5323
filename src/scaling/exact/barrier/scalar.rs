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
    #[cfg(test)]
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
        let inv = 1.0 / s;
        self.chain(s, 0.5 * inv, -0.25 * inv * inv * inv)
    }
    fn recip(self) -> D2 {
        let r = 1.0 / self.v;
        self.chain(r, -r * r, 2.0 * r * r * r)
    }
}

/// A quadrature node's energy integrand `k T²/ν + e q0' T` (eq. 5 and 7: T = a u + b β + c ν + d,
/// ν = √β), or a sum of them over joints, expanded in (u, ν) once per node:
/// `u²·p0/ν + u (p1 ν + p2 + p3/ν) + p4 ν³ + p5 ν² + p6 ν + p7 + p8/ν`. A Newton step then
/// costs one polynomial per node instead of one per joint and node.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct NodePoly(pub(super) [f64; 9]);

impl NodePoly {
    /// One joint's integrand from its row (a, b, c, d, q0') and drive (k, e).
    pub(super) fn joint(a: f64, b: f64, c: f64, d: f64, k: f64, e: f64) -> NodePoly {
        NodePoly([
            k * a * a,
            2.0 * k * a * b,
            2.0 * k * a * c + e * a,
            2.0 * k * a * d,
            k * b * b,
            2.0 * k * b * c + e * b,
            k * c * c + 2.0 * k * b * d + e * c,
            2.0 * k * c * d + e * d,
            k * d * d,
        ])
    }

    /// `self + o`.
    pub(super) fn add(self, o: NodePoly) -> NodePoly {
        let mut p = self.0;
        p.iter_mut().zip(o.0).for_each(|(x, y)| *x += y);
        NodePoly(p)
    }

    /// The value at (u, ν) with 1/ν = `inv`.
    fn value(&self, u: f64, nu: f64, inv: f64) -> f64 {
        let p = &self.0;
        u * (u * p[0] * inv + p[1] * nu + p[2] + p[3] * inv)
            + ((p[4] * nu + p[5]) * nu + p[6]) * nu
            + p[7]
            + p[8] * inv
    }

    /// Value, ∂u, ∂β, ∂²u, ∂u∂β, ∂²β at (u, β).
    fn derivatives(&self, u: f64, beta: f64) -> [f64; 6] {
        let p = &self.0;
        let nu = beta.sqrt();
        let inv = 1.0 / nu;
        let (i2, i3) = (inv * inv, inv * inv * inv);
        // f = u² A(ν) + u B(ν) + C(ν)
        let a = p[0] * inv;
        let b = p[1] * nu + p[2] + p[3] * inv;
        let (a1, a2) = (-p[0] * i2, 2.0 * p[0] * i3);
        let (b1, b2) = (p[1] - p[3] * i2, 2.0 * p[3] * i3);
        let c1 = (3.0 * p[4] * nu + 2.0 * p[5]) * nu + p[6] - p[8] * i2;
        let c2 = 6.0 * p[4] * nu + 2.0 * p[5] + 2.0 * p[8] * i3;
        let f_nu = u * (u * a1 + b1) + c1;
        let f_nunu = u * (u * a2 + b2) + c2;
        // ν = √β: ν' = 1/(2ν), ν'' = −1/(4ν³)
        let (n1, n2) = (0.5 * inv, -0.25 * i3);
        [
            self.value(u, nu, inv),
            2.0 * u * a + b,
            f_nu * n1,
            2.0 * a,
            (2.0 * u * a1 + b1) * n1,
            f_nunu * n1 * n1 + f_nu * n2,
        ]
    }
}

/// The minimiser of `w s − μ log(s − g) − μ log s` (the barrier epigraph of `w·max(g, 0)`):
/// `w s² − (w g + 2μ) s + μ g = 0`, written without cancellation on either side of 0. Returns
/// `s` and `s − g`.
pub(super) fn clip_s(g: f64, w: f64, mu: f64) -> (f64, f64) {
    let wg = w * g;
    let r = (wg * wg + 4.0 * mu * mu).sqrt();
    let half = 0.5 / w;
    if g >= 0.0 {
        let small = 4.0 * mu * mu / (r + wg);
        ((wg + 2.0 * mu + r) * half, (2.0 * mu + small) * half)
    } else {
        let s = (2.0 * mu + 4.0 * mu * mu / (r - wg)) * half;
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

/// A sum of logarithms kept as a product, one `ln` per range of the product instead of one per
/// term: the barrier's logs are most of its cost. A factor that would take the product out of
/// 1e±150 closes it first, so nothing under- or overflows.
#[derive(Debug, Clone, Copy)]
pub(super) struct LogSum {
    prod: f64,
    sum: f64,
}

impl Default for LogSum {
    fn default() -> Self {
        LogSum {
            prod: 1.0,
            sum: 0.0,
        }
    }
}

impl LogSum {
    /// Adds `ln x` (x > 0).
    #[inline]
    pub(super) fn push(&mut self, x: f64) {
        let p = self.prod * x;
        if p > 1e-150 && p < 1e150 {
            self.prod = p;
        } else {
            self.sum += self.prod.ln() + x.ln();
            self.prod = 1.0;
        }
    }

    /// The sum, and the accumulator emptied.
    fn take(&mut self) -> f64 {
        let v = self.sum + self.prod.ln();
        *self = LogSum::default();
        v
    }
}

/// Gradient and tridiagonal Hessian of a sum of two-point terms.
#[derive(Debug, Clone, Default)]
pub(super) struct Band {
    pub(super) f: f64,
    logs: LogSum,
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
    /// `f(self)` from `f`, `f'` and `f''` at the value.
    fn chain(self, f: f64, f1: f64, f2: f64) -> Self;
    fn sqrt(self) -> Self;
    fn recip(self) -> Self;
    /// A one-point term of the first point moved to the second.
    fn second(self) -> Self;
    /// `p` at (u, β), both linear in the two points' β (β > 0).
    fn poly(u: Self, beta: Self, p: &NodePoly) -> Self;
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
    fn poly(u: f64, beta: f64, p: &NodePoly) -> f64 {
        let nu = beta.sqrt();
        p.value(u, nu, 1.0 / nu)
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
    fn poly(u: D2, beta: D2, p: &NodePoly) -> D2 {
        let [f, fu, fb, fuu, fub, fbb] = p.derivatives(u.v, beta.v);
        let (gu, gb) = (u.g, beta.g);
        let h = |x: usize, y: usize| {
            fuu * gu[x] * gu[y] + fub * (gu[x] * gb[y] + gb[x] * gu[y]) + fbb * gb[x] * gb[y]
        };
        D2 {
            v: f,
            g: [fu * gu[0] + fb * gb[0], fu * gu[1] + fb * gb[1]],
            h: [h(0, 0), h(0, 1), h(1, 1)],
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
    /// Adds `−μ ln x` to the value (its derivatives come with the term that has it); summed
    /// when [`close_logs`](Self::close_logs) is called with that μ.
    fn log(&mut self, x: f64);
    /// Adds `−μ` times the logs of [`log`](Self::log) and of the epigraphs since the reset.
    fn close_logs(&mut self, mu: f64);
    /// Notes idle limit row `id` near its limit (kept where values alone are summed: a line
    /// search's trial).
    fn hot(&mut self, id: usize);
}

/// The value of the objective alone.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Value {
    pub(super) f: f64,
    logs: LogSum,
    /// The first idle limit row found near its limit ([`Sink::hot`]).
    pub(super) hot: Option<usize>,
}

impl Sink<f64> for Value {
    fn reset(&mut self, _: usize) {
        *self = Value::default();
    }
    fn add(&mut self, _: usize, t: f64) {
        self.f += t;
    }
    fn epigraph(&mut self, _: usize, g: f64, w: f64, mu: f64) {
        let (s, r) = clip_s(g, w, mu);
        self.f += w * s;
        self.logs.push(r * s);
    }
    fn add_scaled(&mut self, lambda: f64, other: &Value) {
        self.f += lambda * other.f;
    }
    fn log(&mut self, x: f64) {
        self.logs.push(x);
    }
    fn close_logs(&mut self, mu: f64) {
        self.f -= mu * self.logs.take();
    }
    fn hot(&mut self, id: usize) {
        self.hot.get_or_insert(id);
    }
}

impl Sink<D2> for Band {
    fn reset(&mut self, n: usize) {
        self.f = 0.0;
        self.logs = LogSum::default();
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
        self.f += w * s;
        self.logs.push(r * s);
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

    fn log(&mut self, x: f64) {
        self.logs.push(x);
    }

    fn close_logs(&mut self, mu: f64) {
        self.f -= mu * self.logs.take();
    }

    fn hot(&mut self, _: usize) {}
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

    /// A node polynomial equals the integrand `k T²/ν + e q0' T` evaluated directly, with the
    /// same derivatives, viscous term included.
    #[test]
    fn node_polynomials_match_the_direct_integrand() {
        let (a, b, c, d, k, e) = (0.8, -1.3, 0.4, 2.1, 0.05, 0.9);
        let p =
            NodePoly::joint(a, b, c, d, k, e).add(NodePoly::joint(-0.2, 0.5, 0.0, -1.0, 0.2, -0.4));
        let direct = |b0: f64, b1: f64| {
            let x = D2::lin(b0, 1.0, 0.0);
            let y = D2::lin(b1, 0.0, 1.0);
            let u = x.scale(-0.5 / 0.03).axpy(0.5 / 0.03, y);
            let bq = x.scale(0.3).axpy(0.7, y);
            let nu = bq.sqrt();
            let f = |a: f64, b: f64, c: f64, d: f64, k: f64, e: f64| {
                let t = u.scale(a).axpy(b, bq).axpy(c, nu).plus(d);
                t.mul(t).mul(nu.recip()).scale(k).axpy(e, t)
            };
            (
                f(a, b, c, d, k, e).axpy(1.0, f(-0.2, 0.5, 0.0, -1.0, 0.2, -0.4)),
                u,
                bq,
            )
        };
        for (b0, b1) in [(0.6, 0.4), (0.05, 0.9), (1.0, 1.0)] {
            let (want, u, bq) = direct(b0, b1);
            let got = D2::poly(u, bq, &p);
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * (1.0 + y.abs());
            assert!(close(got.v, want.v) && close(f64::poly(u.v, bq.v, &p), want.v));
            assert!(
                got.g.iter().zip(want.g).all(|(&x, y)| close(x, y)),
                "{got:?} {want:?}"
            );
            assert!(
                got.h.iter().zip(want.h).all(|(&x, y)| close(x, y)),
                "{got:?} {want:?}"
            );
        }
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
