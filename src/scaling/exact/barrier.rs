//! The exact problem of [`ExactModel`] solved by a primal log-barrier Newton method on its
//! chain structure: the energy functions of `energy_method exact`.
//!
//! Every term of the problem — a quadrature node's energy, a segment's time, a limit row at a
//! segment's end, the bounds of one β — depends on the β of at most two neighbouring grid
//! points, so the Newton system is tridiagonal and a Newton step costs O(segments).
//! Clarabel ([`ExactModel::solve`]) solves the same problem as a general sparse cone program
//! with lazily added limit rows, 0.4–1.7 s per duration; here a whole energy function (its
//! 27–58 exact points on the test paths) costs 0.01–0.18 s (`docs/performance.md`). No Rust
//! crate offers a banded barrier method, hence this module; Clarabel stays its independent
//! check (`tests/exact.rs`).
//!
//! - Barrier problem (design.md, "the convex view"; Boyd & Vandenberghe ch. 11): minimise
//!   `E_μ(β) + λ T(β) − μ Σ log(slack)` over β at the grid points; the slacks are those of
//!   `0 ≤ β ≤ β_max` and of the acceleration and torque rows at both ends of every segment
//!   (eq. 4–5 with the segment's u; a row enters the objective once an iterate uses 30 % of
//!   it or a line-search trial 90 %, and is only checked before: its barrier is flat there). `full` sums the node
//!   energies; `bus` and `none` clip them at zero per node (per joint and node), each
//!   `max(g, 0)` replaced by its barrier epigraph `min_s {w s − μ log(s − g) − μ log s}`, whose
//!   minimiser has a closed form ([`scalar::clip_s`]).
//! - Energy function (Everett's theorem): for λ ≥ 0 the minimiser of `E + λ T` is the
//!   least-energy profile of its own duration T(λ), and −λ is dE/dT there. Sweeping λ down from
//!   large values to 0 (each step in ln λ adapted to the last interval's chord–tangent gap)
//!   gives exact points of E*(t_f) from T0 to T* (where slowing down stops saving energy),
//!   refined until the chord between neighbours is within
//!   [`CurveOptions::tolerance`] of their tangents (the convex curve lies in between). The
//!   optimum at one duration is the point whose λ gives that duration (regula falsi in log λ).
//!   Beyond T*, prices λ < 0 give the slower motions that can beat finishing and holding still
//!   ([`Barrier::creep`]; local optima: the objective is no longer convex there).
//! - Each point starts from its neighbour's centre moved along the tangent dβ/d ln λ (one more
//!   solve with the last factorisation). Clipped energies have kinks smoothed over μ: their
//!   points are centred at μ = 1e-6 (relative to the energy) first, then at 1e-7; `full` goes
//!   straight to 1e-9. Newton steps use [`scalar::D2`] (value, gradient and
//!   Hessian in a segment's two β), the line search plain values, through one code path. A
//!   node's integrand is one polynomial in (u, √β) ([`scalar::NodePoly`], summed over the
//!   joints where the energy clips the sum), and the logarithms are summed as products
//!   ([`scalar::LogSum`]): together 40 % off a Newton step on the case study.
//! - Viscous friction makes a node's energy non-convex in β: each term's 2×2 Hessian is
//!   projected onto the positive semidefinite cone, so the Newton direction still descends, and
//!   the method converges to a local optimum (as the Clarabel solver's majorise–minimise does).
//! - Reported energies are [`ExactModel::energy_of`] at the profile (the clipping exact, not
//!   smoothed); every profile is strictly feasible, so no value is below the optimum.

mod scalar;

use super::{ExactError, ExactModel, Timing};
use crate::model::Regeneration;
use scalar::{Band, NodePoly, Num, Sink, Value};

/// What the barrier problem minimises besides the energy.
#[derive(Debug, Clone, Copy)]
struct Weights {
    /// Barrier parameter, J.
    mu: f64,
    /// Price of time λ, W (the objective has `λ T`).
    lambda: f64,
}

/// One segment as its terms see it: index, β at its ends and their square roots, u (a
/// function of both), μ.
#[derive(Debug, Clone, Copy)]
struct Segment<N> {
    i: usize,
    b: (f64, f64),
    sqrt: (N, N),
    u: N,
    mu: f64,
}

/// One exact point of an energy function.
#[derive(Debug, Clone, PartialEq)]
pub struct CurvePoint {
    /// Duration of the motion, s.
    pub duration: f64,
    /// Its energy ([`ExactModel::energy_of`]), J.
    pub energy: f64,
    /// dE/dt_f there, J/s (−λ).
    pub slope: f64,
    /// β at the model's grid points.
    pub beta: Vec<f64>,
    /// The same point's centre at the larger barrier parameter of clipped energies (where the
    /// next point starts).
    smooth: Vec<f64>,
    /// d smooth / d λ there (empty where unknown): the next point's predictor.
    tangent: Vec<f64>,
}

impl CurvePoint {
    /// The profile as a timing.
    pub fn timing(&self, model: &ExactModel) -> Timing {
        Timing::from_beta(&model.tau, &self.beta)
    }
}

/// Settings of the energy-function sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveOptions {
    /// Longest duration, as a multiple of T0.
    pub stretch: f64,
    /// Largest distance, relative to the energy, between the chord of two neighbouring points
    /// and their tangents (the curve lies in between).
    pub tolerance: f64,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            stretch: 5.0,
            tolerance: 1e-3,
        }
    }
}

/// The barrier method's state and buffers for one model (no allocation per Newton step).
pub struct Barrier<'m> {
    m: &'m ExactModel,
    /// Each quadrature node's integrand expanded ([`NodePoly`]): summed over joints for `full`
    /// and `bus`, one per joint and node (node-major) for `none`.
    poly: Vec<NodePoly>,
    /// Energy scale for tolerances, J.
    scale: f64,
    cur: Band,
    /// Duration and its gradient and Hessian at `cur`.
    t_cur: Band,
    /// The finite limit rows, and where each end row's begin (`2·segment + end`).
    rows: Vec<LimitRow>,
    row_start: Vec<usize>,
    /// Limit rows in the objective (index `2·(end row · dof + joint) + kind`).
    active: Vec<bool>,
    step: Vec<f64>,
    ldl: (Vec<f64>, Vec<f64>),
    /// A centring stops once its duration passes this (beyond T*, where a price λ < 0 can
    /// drive the duration without bound; [`creep`](Self::creep)).
    cap: f64,
    /// Whether a clipped point's final centring goes to [`CENTRE_TOL`] (an exported optimum,
    /// [`at_most`](Self::at_most)) rather than [`FINAL_TOL_CLIPPED`] (a point of the curve).
    tight: bool,
    /// Newton steps taken.
    pub newton_steps: usize,
    /// Halvings in the line search.
    pub backtracks: usize,
    /// Centrings that ended short of their tolerance: no descent left at rounding precision
    /// (α < 1e-10) or [`MAX_NEWTON`] steps spent. Such a profile is still strictly feasible
    /// and its energy its own, but it may be far from the optimum.
    pub stalls: usize,
}

/// Final barrier parameter, relative to the energy scale: `full` (smooth, cheap) and the
/// clipped modes, whose centrings cost more (measured on the test paths against Clarabel's
/// optimum: 1e-9 within 0.0015 %, 1e-8 within 0.003 %, 1e-7 within 0.01 % at half the Newton
/// steps of 1e-9).
const MU_FINAL: f64 = 1e-9;
const MU_FINAL_CLIPPED: f64 = 1e-7;
/// Newton decrement, in units of μ, at which a point's centrings stop (at the final μ, and a
/// clipped point's first centring at [`MU_CLIPPED`], which only seeds the next point): the
/// barrier objective divided by μ is self-concordant, so the iterate is then that close to the
/// centre in its own metric (Boyd & Vandenberghe §9.6, §11.5).
const CENTRE_TOL: f64 = 10.0;
/// The same for the final centring of a clipped point, which only sets the point's value (the
/// next point starts from the smooth centre): the value is then within 1e3·μ = 1e-4 of the
/// energy scale of its centre, below the 0.1 % the curve's chords are allowed, and a third of
/// the Newton steps go (measured on the case study: values within ±0.05 % of those at 10 μ,
/// where the chords' own placement moves them as much).
const FINAL_TOL_CLIPPED: f64 = 1e3;
/// Where the points of clipped modes are centred first, and the factor between centrings.
const MU_CLIPPED: f64 = 1e-6;
const MU_STEP: f64 = 0.1;
/// First centring of a sweep (from β = c·β_max).
const MU_START: f64 = 1e-5;
/// The slopes of the points beyond T*, as fractions of the end pose's holding power
/// ([`Barrier::creep`]).
const CREEP_SLOPES: [f64; 8] = [0.01, 0.05, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9];
/// The least β a point beyond T* may have (its motions measured within 0.02 % of RNEA down to
/// β = 0.05 on the test paths and the four-robot cell's r4.out).
const CREEP_BETA_FLOOR: f64 = 1e-2;
/// λ between the sweep's first two points. Where λ is high the motion runs along its limits,
/// and between neighbouring points the ends of each arc at a limit move by many grid points;
/// Newton moves them by about two per step, so the work is that of the whole distance however
/// it is split. A point the refinement inserts covers part of that distance again, from one
/// side: so the sweep adapts its step in ln λ to place its points as densely as the tolerance
/// asks and no denser ([`SWEEP_GAP`]).
const LAMBDA_STEP: f64 = 0.7;
/// The sweep's aim for each interval's tangent gap, as a share of the tolerance: the step in
/// ln λ is scaled by √(aim / last gap) (the gap grows with the square of a short step), by at
/// most [`SWEEP_GROWTH`] either way and within [`SWEEP_STEPS`]. On the case study against a fixed
/// λ ratio of 0.7, whose intervals the refinement split two in three: 13.8k Newton steps
/// instead of 17.9k (aims of 0.5 and 0.9: 13.8k and 15.3k).
const SWEEP_GAP: f64 = 0.7;
const SWEEP_GROWTH: f64 = 2.0;
const SWEEP_STEPS: (f64, f64) = (0.05, 3.0);
/// The share of its limit at which an idle limit row that a line-search trial reaches enters
/// the objective ([`Barrier::newton`]).
const HOT_ROW: f64 = 0.9;
/// Newton steps per centring at most.
const MAX_NEWTON: usize = 200;

impl<'m> Barrier<'m> {
    /// A solver for `m`.
    pub fn new(m: &'m ExactModel) -> Barrier<'m> {
        let e = m.energy_of(&m.ub);
        let (rows, row_start) = limit_rows(m);
        Barrier {
            m,
            rows,
            row_start,
            poly: node_polys(m),
            scale: if e.is_finite() {
                e.abs().max(1e-3)
            } else {
                1.0
            },
            cur: Band::default(),
            t_cur: Band::default(),
            active: Vec::new(),
            step: Vec::new(),
            ldl: (Vec::new(), Vec::new()),
            cap: f64::INFINITY,
            tight: false,
            newton_steps: 0,
            backtracks: 0,
            stalls: 0,
        }
    }

    /// The final barrier parameter of this model's regeneration mode.
    fn mu_final(&self) -> f64 {
        match self.m.regen {
            Regeneration::Full => MU_FINAL,
            _ => MU_FINAL_CLIPPED,
        }
    }

    /// The barrier objective at `beta` into `out` (its duration into `dur`); false where
    /// `beta` is not strictly feasible. Limit rows outside `self.active` are only checked.
    fn eval<N: Num, S: Sink<N>>(&self, beta: &[f64], w: Weights, out: &mut S, dur: &mut S) -> bool {
        let m = self.m;
        let n = m.tau.len();
        out.reset(n);
        dur.reset(n);
        for (p, (&b, &ub)) in beta.iter().zip(&m.ub).enumerate() {
            if !(b > 0.0 && b < ub) {
                return false;
            }
            // −μ log(β (β_max − β)), one log
            let p2 = b * (ub - b);
            let (ia, ib) = (1.0 / b, 1.0 / (ub - b));
            let d1 = w.mu * (ib - ia);
            let d2 = w.mu * (ia * ia + ib * ib);
            out.log(p2);
            let t = N::lin(b, 1.0, 0.0).chain(0.0, d1, d2);
            // A one-point term: on (p, p + 1), or (p − 1, p) at the last point.
            if p + 1 < n {
                out.add(p, t);
            } else {
                out.add(p - 1, t.second());
            }
        }
        for i in 0..n - 1 {
            let (b0, b1) = (beta[i], beta[i + 1]);
            let d = m.tau[i + 1] - m.tau[i];
            let sqrt = (N::lin(b0, 1.0, 0.0).sqrt(), N::lin(b1, 0.0, 1.0).sqrt());
            let r = sqrt.0.axpy(1.0, sqrt.1);
            dur.add(i, r.recip().scale(2.0 * d)); // eq. (13)
            let u = N::lin((b1 - b0) / (2.0 * d), -0.5 / d, 0.5 / d);
            let seg = Segment {
                i,
                b: (b0, b1),
                sqrt,
                u,
                mu: w.mu,
            };
            if !self.segment_energy(seg, out) || !self.segment_limits(seg, out) {
                return false;
            }
        }
        // Every log term above has this μ.
        out.close_logs(w.mu);
        out.add_scaled(w.lambda, dur);
        true
    }

    /// The energy terms of segment `i`'s quadrature nodes.
    fn segment_energy<N: Num, S: Sink<N>>(&self, seg: Segment<N>, out: &mut S) -> bool {
        let (i, (b0, b1), u, mu) = (seg.i, seg.b, seg.u, seg.mu);
        let m = self.m;
        let k = m.nodes.len() / (m.tau.len() - 1);
        let mut full = N::zero();
        for q in i * k..(i + 1) * k {
            let node = m.nodes[q];
            let x = node.x;
            let bq = N::lin((1.0 - x) * b0 + x * b1, 1.0 - x, x);
            if bq.val() <= 0.0 {
                return false;
            }
            // eq. (5), then P/ν of eq. (7): k T²/ν + e q0' T, as node polynomials
            match m.regen {
                Regeneration::Full => full = full.axpy(node.w, N::poly(u, bq, &self.poly[q])),
                Regeneration::Bus => out.epigraph(i, N::poly(u, bq, &self.poly[q]), node.w, mu),
                Regeneration::None => {
                    for p in &self.poly[q * m.dof..(q + 1) * m.dof] {
                        out.epigraph(i, N::poly(u, bq, p), node.w, mu);
                    }
                }
            }
        }
        if m.regen == Regeneration::Full {
            out.add(i, full);
        }
        true
    }

    /// The barriers of the acceleration and torque rows at both ends of segment `i` that are
    /// in `self.active` (all when it is empty); the others are only checked.
    fn segment_limits<N: Num, S: Sink<N>>(&self, seg: Segment<N>, out: &mut S) -> bool {
        let (i, (b0, b1), u, mu) = (seg.i, seg.b, seg.u, seg.mu);
        let mut total = N::zero();
        let all = self.active.is_empty();
        for end in 0..2 {
            let (bt, st) = if end == 0 {
                (N::lin(b0, 1.0, 0.0), seg.sqrt.0)
            } else {
                (N::lin(b1, 0.0, 1.0), seg.sqrt.1)
            };
            let e = 2 * i + end;
            let (uv, bv, sv) = (u.val(), bt.val(), st.val());
            for row in &self.rows[self.row_start[e]..self.row_start[e + 1]] {
                let [ka, kb, kc, kd] = row.k;
                if !all && !self.active[row.id] {
                    let v = (ka * uv + kb * bv + kc * sv + kd).abs();
                    if v >= HOT_ROW * row.lim {
                        out.hot(row.id);
                        if v >= row.lim {
                            return false;
                        }
                    }
                    continue;
                }
                // eq. (4) or (5)
                let v = u.scale(ka).axpy(kb, bt).axpy(kc, st).plus(kd);
                // −μ log(L − v) − μ log(L + v) = −μ log(L² − v²)
                let (vv, lim) = (v.val(), row.lim);
                let gap = lim * lim - vv * vv;
                if !(gap > 0.0 && vv.abs() < lim) {
                    return false;
                }
                let inv = 1.0 / gap;
                let d1 = 2.0 * mu * vv * inv;
                let d2 = 2.0 * mu * (lim * lim + vv * vv) * inv * inv;
                out.log(gap);
                total = total.axpy(1.0, v.chain(0.0, d1, d2));
            }
        }
        out.add(i, total);
        true
    }

    /// Marks the limit rows that `beta` uses beyond `share` of their limit active; true if
    /// any row was added.
    fn activate(&mut self, beta: &[f64], share: f64) -> bool {
        let m = self.m;
        let all = 4 * (m.tau.len() - 1) * m.dof;
        let fresh = self.active.len() != all;
        if fresh {
            self.active.clear();
            self.active.resize(all, false);
        }
        let mut added = false;
        for i in 0..m.tau.len() - 1 {
            let d = m.tau[i + 1] - m.tau[i];
            let u = (beta[i + 1] - beta[i]) / (2.0 * d);
            for end in 0..2 {
                let e = 2 * i + end;
                let (bv, sv) = (beta[i + end], beta[i + end].max(0.0).sqrt());
                for row in &self.rows[self.row_start[e]..self.row_start[e + 1]] {
                    let [ka, kb, kc, kd] = row.k;
                    if !self.active[row.id]
                        && (ka * u + kb * bv + kc * sv + kd).abs() > share * row.lim
                    {
                        self.active[row.id] = true;
                        added = true;
                    }
                }
            }
        }
        added
    }

    /// The Newton step of `cur` into `self.step` and its decrement, or `None` if the band is
    /// not positive definite even after regularisation.
    fn newton_step(&mut self) -> Option<f64> {
        let big = self.cur.diag.iter().fold(0.0f64, |a, &d| a.max(d.abs()));
        let mut reg = 1e-14 * big.max(1e-300);
        for _ in 0..8 {
            if !self.factor(reg) {
                reg *= 100.0;
                continue;
            }
            self.step.clear();
            self.step.extend(self.cur.g.iter().map(|g| -g));
            solve_ldl(&self.ldl, &mut self.step);
            let dec: f64 = -self
                .cur
                .g
                .iter()
                .zip(&self.step)
                .map(|(a, b)| a * b)
                .sum::<f64>();
            return (dec.is_finite() && self.step.iter().all(|s| s.is_finite())).then_some(dec);
        }
        None
    }

    /// LDLᵀ of the band of `cur` plus `reg` on the diagonal.
    fn factor(&mut self, reg: f64) -> bool {
        let (d, l) = &mut self.ldl;
        let n = self.cur.diag.len();
        d.clear();
        l.clear();
        let mut prev = self.cur.diag[0] + reg;
        if prev <= 0.0 {
            return false;
        }
        d.push(prev);
        for i in 0..n - 1 {
            let li = self.cur.off[i] / prev;
            let di = self.cur.diag[i + 1] + reg - li * self.cur.off[i];
            if di <= 0.0 || !di.is_finite() {
                return false;
            }
            l.push(li);
            d.push(di);
            prev = di;
        }
        true
    }

    /// Newton's method with backtracking from `beta` (strictly feasible) at weights `w`, to a
    /// decrement of `tol` J. Limit rows enter the objective once the iterate uses 30 % of
    /// them (the others' barriers are flat there, and are only checked); the centre is found
    /// again when one passes 60 %.
    fn center(&mut self, beta: &mut [f64], w: Weights, tol: f64) -> Result<(), ExactError> {
        self.activate(beta, 0.3);
        for _ in 0..4 {
            self.newton(beta, w, tol)?;
            if !self.activate(beta, 0.6) {
                break;
            }
        }
        Ok(())
    }

    /// The Newton iterations of [`center`](Self::center) with the rows active now. Each line
    /// search starts at twice the last step's length (at most 1): damped steps come in runs,
    /// and this halves the evaluations they cost.
    fn newton(&mut self, beta: &mut [f64], w: Weights, tol: f64) -> Result<(), ExactError> {
        let (mut trial_beta, mut val, mut dur) =
            (beta.to_vec(), Value::default(), Value::default());
        let mut last_alpha: f64 = 0.5;
        'steps: for _ in 0..MAX_NEWTON {
            let mut cur = std::mem::take(&mut self.cur);
            let mut t_cur = std::mem::take(&mut self.t_cur);
            let ok = self.eval(beta, w, &mut cur, &mut t_cur);
            self.cur = cur;
            self.t_cur = t_cur;
            if !ok {
                return Err(ExactError::Solver {
                    status: "barrier iterate not strictly feasible".into(),
                });
            }
            let Some(dec) = self.newton_step() else {
                return Err(ExactError::Solver {
                    status: "barrier Newton system not positive definite".into(),
                });
            };
            if dec <= tol {
                return Ok(());
            }
            self.newton_steps += 1;
            let mut alpha = (2.0 * last_alpha).min(1.0);
            loop {
                for ((t, b), s) in trial_beta.iter_mut().zip(beta.iter()).zip(&self.step) {
                    *t = b + alpha * s;
                }
                let ok = self.eval(&trial_beta, w, &mut val, &mut dur);
                if let Some(id) = val.hot {
                    // An idle row the step takes near its limit, where no barrier holds the
                    // iterate back (the next step could not move without crossing it): into
                    // the objective, and the step again from β.
                    self.active[id] = true;
                    continue 'steps;
                }
                if ok && val.f <= self.cur.f - 1e-4 * alpha * dec {
                    last_alpha = alpha;
                    beta.copy_from_slice(&trial_beta);
                    if dur.f > self.cap {
                        return Ok(());
                    }
                    break;
                }
                alpha *= 0.5;
                self.backtracks += 1;
                if alpha < 1e-10 {
                    // No progress at this precision: as centred as it gets.
                    self.stalls += 1;
                    return Ok(());
                }
            }
        }
        self.stalls += 1;
        Ok(())
    }

    /// Centres at λ, μ lowered from `mu0` to the final value.
    fn solve_at(&mut self, beta: &mut [f64], lambda: f64, mu0: f64) -> Result<(), ExactError> {
        let mut mu = mu0;
        loop {
            let w = Weights {
                mu: mu * self.scale,
                lambda,
            };
            let last = mu <= self.mu_final() * 1.0001;
            let tol = if !last {
                1e-2
            } else if self.tight || self.m.regen == Regeneration::Full {
                CENTRE_TOL
            } else {
                FINAL_TOL_CLIPPED
            } * mu
                * self.scale;
            self.center(beta, w, tol)?;
            if last {
                return Ok(());
            }
            mu = (mu * (MU_STEP)).max(self.mu_final());
        }
    }

    /// The point at λ from a neighbour's smooth profile `from`. Clipped energies have kinks
    /// smoothed over μ: each point is centred at a larger μ first (from the neighbour's centre
    /// there, which is kept as `smooth`: raising μ from a final centre, close to the limits,
    /// took 40–90 damped steps), then μ is lowered to the final value.
    fn point_at(&mut self, from: &[f64], lambda: f64) -> Result<CurvePoint, ExactError> {
        let mut beta = from.to_vec();
        let (smooth, tangent) = match self.m.regen {
            Regeneration::Full => {
                self.solve_at(&mut beta, lambda, self.mu_final())?;
                (beta.clone(), self.tangent())
            }
            _ => {
                let w = Weights {
                    mu: MU_CLIPPED * self.scale,
                    lambda,
                };
                self.center(&mut beta, w, CENTRE_TOL * MU_CLIPPED * self.scale)?;
                let out = (beta.clone(), self.tangent());
                self.solve_at(
                    &mut beta,
                    lambda,
                    (MU_CLIPPED * MU_STEP).max(self.mu_final()),
                )?;
                out
            }
        };
        Ok(CurvePoint {
            duration: Timing::from_beta(&self.m.tau, &beta).duration(),
            energy: self.m.energy_of(&beta),
            slope: -lambda,
            smooth,
            tangent,
            beta,
        })
    }

    /// d β / d λ at the centre just found (its factorisation is the last one): the
    /// stationarity `∇E_μ + λ ∇T = 0` differentiated, `H dβ = −∇T dλ`.
    fn tangent(&mut self) -> Vec<f64> {
        let mut z = self.t_cur.g.clone();
        if z.len() != self.ldl.0.len() {
            return Vec::new();
        }
        solve_ldl(&self.ldl, &mut z);
        z.iter_mut().for_each(|v| *v = -*v);
        z
    }

    /// Where the point at λ starts from neighbour `p`: its smooth centre moved along its
    /// tangent (Euler predictor, in ln λ between positive prices, else in λ), shortened until
    /// strictly feasible.
    fn start_from(&self, p: &CurvePoint, lambda: f64) -> Vec<f64> {
        let lp = -p.slope;
        if p.tangent.len() != p.smooth.len() || !lp.is_finite() {
            return p.smooth.clone();
        }
        let w = Weights { mu: 1.0, lambda };
        let (mut a, mut b) = (Value::default(), Value::default());
        // dβ = (dβ/dλ) λ d ln λ
        let mut k = if lp > 0.0 && lambda > 0.0 {
            lp * (lambda / lp).ln()
        } else {
            lambda - lp
        };
        for _ in 0..4 {
            let x: Vec<f64> = p
                .smooth
                .iter()
                .zip(&p.tangent)
                .map(|(s, t)| s + k * t)
                .collect();
            if self.eval(&x, w, &mut a, &mut b) {
                return x;
            }
            k *= 0.5;
        }
        p.smooth.clone()
    }

    /// A strictly feasible start: β = c·β_max for the largest c tried that satisfies every row.
    fn start(&self) -> Option<Vec<f64>> {
        let w = Weights {
            mu: 1.0,
            lambda: 0.0,
        };
        let (mut a, mut b) = (Value::default(), Value::default());
        [0.98, 0.9, 0.75, 0.5, 0.3, 0.15, 0.05, 0.01]
            .into_iter()
            .map(|c| self.m.ub.iter().map(|u| c * u).collect::<Vec<f64>>())
            .find(|beta| self.eval(beta, w, &mut a, &mut b))
    }

    /// The optimum with duration at most `limit`, from the points of [`curve`](Self::curve):
    /// the point at the λ whose duration is `limit` (to 1e-7 of it, on the short side; regula
    /// falsi in log λ between the points around it), or the curve's last point when `limit`
    /// lies beyond it.
    pub fn at_most(&mut self, limit: f64, curve: &[CurvePoint]) -> Result<CurvePoint, ExactError> {
        // Centred as closely as `full` is: the motion it returns is exported, and must be no
        // dearer than the chord of the curve's points (which lies above their optima).
        self.tight = true;
        let p = self.at_most_centred(limit, curve);
        self.tight = false;
        p
    }

    /// [`at_most`](Self::at_most) with the tight centring set.
    fn at_most_centred(
        &mut self,
        limit: f64,
        curve: &[CurvePoint],
    ) -> Result<CurvePoint, ExactError> {
        let t0 = self.m.t0;
        if !(limit.is_finite() && limit >= t0 * (1.0 - 1e-12)) {
            return Err(ExactError::Infeasible { duration: limit });
        }
        let i = curve.partition_point(|p| p.duration <= limit);
        let Some(lo) = i.checked_sub(1).and_then(|j| curve.get(j)) else {
            // Below the first point (T0 itself, up to rounding): that point, or nothing.
            return match curve.first() {
                Some(p) if limit >= p.duration * (1.0 - 1e-9) => Ok(p.clone()),
                _ => Err(ExactError::Infeasible { duration: limit }),
            };
        };
        // Beyond the last point, slowing down saves nothing more: that motion.
        let Some(hi) = curve.get(i) else {
            return Ok(lo.clone());
        };
        if (limit - lo.duration) <= 1e-7 * limit || !(hi.slope.is_finite() && lo.slope.is_finite())
        {
            return Ok(lo.clone());
        }
        // Bracket: `short` has duration ≤ limit (larger λ), `long` beyond it.
        let (mut short, mut long) = (lo.clone(), hi.clone());
        let mut side = 0i8;
        for _ in 0..60 {
            // Beyond T* the duration has a pole in λ (at minus the least holding power along
            // the path): there the reciprocal duration is the smoother function to interpolate.
            let creeping = short.slope >= 0.0;
            let f = |p: &CurvePoint| {
                if creeping {
                    1.0 / limit - 1.0 / p.duration
                } else {
                    p.duration - limit
                }
            };
            let (fs, fl) = (f(&short), f(&long));
            // Illinois: halve the stale end's weight when one end repeats.
            let (ws, wl) = match side {
                1 => (0.5, 1.0),
                -1 => (1.0, 0.5),
                _ => (1.0, 1.0),
            };
            let falsi = |ks: f64, kl: f64| (ks * fl * wl - kl * fs * ws) / (fl * wl - fs * ws);
            let (ls, ll) = (-short.slope, -long.slope);
            // In log λ where both prices are positive; in λ beyond T* (λ ≤ 0); halving
            // towards T* from a positive price.
            let lambda = if ls <= 0.0 {
                falsi(ls, ll)
            } else if ll > 0.0 {
                falsi(ls.ln(), ll.ln()).exp()
            } else {
                0.5 * ls
            };
            let near = if limit - short.duration < long.duration - limit {
                &short
            } else {
                &long
            };
            let from = self.start_from(near, lambda);
            let p = self.point_at(&from, lambda)?;
            if p.duration <= limit {
                short = p;
                side = if side == -1 { 1 } else { -1 };
            } else {
                long = p;
                side = if side == 1 { -1 } else { 1 };
            }
            if limit - short.duration <= 1e-7 * limit {
                break;
            }
        }
        Ok(short)
    }

    /// Exact points of the energy function from T0 to the duration where slowing down stops
    /// saving energy, or to just past `stretch·T0`.
    pub fn curve(&mut self, opts: &CurveOptions) -> Result<Vec<CurvePoint>, ExactError> {
        let m = self.m;
        let top = opts.stretch * m.t0;
        let reference = CurvePoint {
            duration: Timing::from_beta(&m.tau, &m.ub).duration(),
            energy: m.energy_of(&m.ub),
            slope: f64::NEG_INFINITY,
            beta: m.ub.clone(),
            smooth: Vec::new(),
            tangent: Vec::new(),
        };
        let mut beta = self
            .start()
            .ok_or(ExactError::Infeasible { duration: top })?;
        // Centred from a large μ down to where the points start (module doc).
        let mut lambda = 1e2 * self.scale / m.t0;
        let smooth_mu = match m.regen {
            Regeneration::Full => self.mu_final(),
            _ => MU_CLIPPED,
        };
        let mut mu = MU_START;
        loop {
            let w = Weights {
                mu: mu * self.scale,
                lambda,
            };
            self.center(&mut beta, w, 1e-2 * mu * self.scale)?;
            if mu <= smooth_mu * 1.0001 {
                break;
            }
            mu = (mu * 0.1).max(smooth_mu);
        }
        // λ high enough that the first point lies within 0.1 % of T0.
        let mut first = self.point_at(&beta, lambda)?;
        while first.duration > m.t0 * 1.001 && lambda < 1e12 * self.scale / m.t0 {
            lambda *= 8.0;
            let from = self.start_from(&first, lambda);
            first = self.point_at(&from, lambda)?;
        }
        let mut pts = vec![reference, first];
        let floor = 1e-7 * self.scale / m.t0;
        let mut step = -LAMBDA_STEP.ln();
        while let Some(last) = pts.last() {
            if last.duration >= top || last.slope == 0.0 {
                break;
            }
            // By convexity E(t) ≥ E(T) + slope·(t − T): once that allows no more than a tenth of
            // the tolerance up to `top`, the last point (λ = 0, T*) is all that is left.
            let rest = -last.slope * (top - last.duration);
            lambda = if lambda > floor && rest > 0.1 * opts.tolerance * last.energy.abs() {
                lambda * (-step).exp()
            } else {
                0.0
            };
            let from = self.start_from(last, lambda);
            let p = self.point_at(&from, lambda)?;
            let gap = tangent_gap(last, &p) / (opts.tolerance * p.energy.abs().max(1e-9));
            step = (step * (SWEEP_GAP / gap.max(1e-12)).sqrt())
                .clamp(step / SWEEP_GROWTH, step * SWEEP_GROWTH)
                .clamp(SWEEP_STEPS.0, SWEEP_STEPS.1);
            pts.push(p);
        }
        self.creep(&mut pts, top)?;
        self.refine(&mut pts, opts)?;
        Ok(pts)
    }

    /// Beyond T* (λ = 0), slower motions cost more, but can still cost less than finishing at
    /// T* and holding still at the end pose, where the path passes poses that are cheaper to
    /// hold. A price of time λ < 0 rewards duration: the minimiser of `E + λ T` is then a
    /// (local: the objective is no longer convex, and the duration's curvature is left out of
    /// the Newton system) least-energy profile of its own duration, with dE/dt_f = −λ > 0.
    /// Slopes up to the end pose's holding power matter; beyond it holding still is cheaper.
    fn creep(&mut self, pts: &mut Vec<CurvePoint>, top: f64) -> Result<(), ExactError> {
        let hold = self.m.hold.1;
        let Some(last) = pts.last() else {
            return Ok(());
        };
        if !(hold > 0.0 && last.slope == 0.0 && last.duration < top) {
            return Ok(());
        }
        self.cap = top;
        let swept = self.creep_sweep(pts, hold, top);
        self.cap = f64::INFINITY;
        swept
    }

    /// The points of [`creep`](Self::creep), with the cap at `top` set.
    fn creep_sweep(
        &mut self,
        pts: &mut Vec<CurvePoint>,
        hold: f64,
        top: f64,
    ) -> Result<(), ExactError> {
        let mut prev_frac = 0.0;
        for frac in CREEP_SLOPES {
            let Some(last) = pts.last() else {
                break;
            };
            // A centring that stalled (the objective is not convex here) gives a profile whose
            // slope is not −λ: retried once at the slope halfway from the last point's, and
            // only then the end of the sweep (the curve holds from the last point).
            let mut p = None;
            for f in [frac, 0.5 * (frac + prev_frac)] {
                let lambda = -f * hold;
                let from = self.start_from(last, lambda);
                let stalls = self.stalls;
                let q = self.point_at(&from, lambda)?;
                if self.stalls == stalls {
                    p = Some(q);
                    break;
                }
            }
            let Some(p) = p else {
                break;
            };
            prev_frac = frac;
            // Past stretch·T0 (the function then holds from the last point: regula falsi up to
            // stretch·T0 costs more than the whole sweep where the duration runs away; on the
            // four-robot cell 7 s → 70 s) or not longer.
            // A profile that all but stops somewhere dwells there, which the model's two-point
            // quadrature of 1/√β does not resolve (+0.5 % against RNEA at β = 1e-12, −0.16 % at
            // 2e-3): such motions are left to waiting at the start or holding at the end.
            let dwells = p.beta.iter().any(|&b| b < CREEP_BETA_FLOOR);
            if p.duration >= top || p.duration <= last.duration || dwells {
                break;
            }
            pts.push(p);
        }
        Ok(())
    }

    /// Inserts points between neighbours whose chord is farther than the tolerance from their
    /// tangents.
    fn refine(&mut self, pts: &mut Vec<CurvePoint>, opts: &CurveOptions) -> Result<(), ExactError> {
        // An interval is settled once a point inserted into it lay within half the tolerance of
        // the chord it splits: the tangent bound is loose where the slope is steep.
        let mut settled = vec![false; pts.len()];
        let mut i = 1;
        let mut inserted = 0;
        while i + 1 < pts.len() && inserted < 400 {
            let (a, b) = (&pts[i], &pts[i + 1]);
            let (la, lb) = (-a.slope, -b.slope);
            let gap = tangent_gap(a, b);
            let tol = opts.tolerance * b.energy.abs().max(1e-9);
            if !settled[i] && gap > tol {
                let lambda = if lb > 0.0 {
                    (la * lb).sqrt()
                } else {
                    0.5 * (la + lb)
                };
                let from = self.start_from(a, lambda);
                let p = self.point_at(&from, lambda)?;
                if p.duration > a.duration && p.duration < b.duration {
                    let close = chord(a, b, p.duration) - p.energy <= 0.5 * tol;
                    settled[i] = close;
                    settled.insert(i + 1, close);
                    pts.insert(i + 1, p);
                    inserted += 1;
                    continue;
                }
            }
            i += 1;
        }
        Ok(())
    }
}

/// The node polynomials of `m` (see [`Barrier::poly`]).
fn node_polys(m: &ExactModel) -> Vec<NodePoly> {
    let joint = |(r, dr): (
        &crate::scaling::projected::JointRow,
        &crate::scaling::projected::JointDrive,
    )| { NodePoly::joint(r.a, r.b, r.c, r.d, dr.copper, dr.emf * r.dq) };
    let nodes = m.node_rows.chunks(m.dof);
    match m.regen {
        Regeneration::None => nodes
            .flat_map(|rows| rows.iter().zip(&m.drives).map(joint))
            .collect(),
        _ => nodes
            .map(|rows| {
                let sum = rows.iter().zip(&m.drives).map(joint);
                sum.fold(NodePoly::default(), NodePoly::add)
            })
            .collect(),
    }
}

/// The largest distance between the chord of neighbouring points `a` and `b` and their
/// tangents (where they meet): by convexity, a bound on the chord's distance from the curve.
fn tangent_gap(a: &CurvePoint, b: &CurvePoint) -> f64 {
    let (la, lb) = (-a.slope, -b.slope);
    if la > lb && b.duration > a.duration {
        let tx = (b.energy - a.energy + lb * b.duration - la * a.duration) / (lb - la);
        let tx = tx.clamp(a.duration, b.duration);
        chord(a, b, tx) - (a.energy - la * (tx - a.duration))
    } else {
        0.0
    }
}

/// The chord of points `a` and `b` at duration `t`.
fn chord(a: &CurvePoint, b: &CurvePoint, t: f64) -> f64 {
    a.energy + (b.energy - a.energy) * (t - a.duration) / (b.duration - a.duration)
}

/// One finite limit at a segment's end, `|A u + B β + C √β + D| < L`: a joint's acceleration
/// (eq. 4: `q0' u + q0'' β`) or torque (eq. 5).
#[derive(Debug, Clone, Copy)]
struct LimitRow {
    /// A, B, C, D.
    k: [f64; 4],
    /// L.
    lim: f64,
    /// Its flag in [`Barrier::active`]: `2·(end row · dof + joint) + kind`.
    id: usize,
}

/// The finite limit rows of `m`, end row by end row, and where each end row's begin.
fn limit_rows(m: &ExactModel) -> (Vec<LimitRow>, Vec<usize>) {
    let mut rows = Vec::new();
    let mut start = vec![0];
    for (e, end) in m.end_rows.chunks(m.dof).enumerate() {
        for (j, (r, bd)) in end.iter().zip(&m.bounds).enumerate() {
            let kinds = [
                ([r.dq, r.ddq, 0.0, 0.0], bd.acceleration),
                ([r.a, r.b, r.c, r.d], bd.torque),
            ];
            for (kind, (k, lim)) in kinds.into_iter().enumerate() {
                if lim.is_finite() {
                    let id = 2 * (e * m.dof + j) + kind;
                    rows.push(LimitRow { k, lim, id });
                }
            }
        }
        start.push(rows.len());
    }
    (rows, start)
}

/// `x ← L⁻ᵀ D⁻¹ L⁻¹ x` for the factors of [`Barrier::factor`].
fn solve_ldl((d, l): &(Vec<f64>, Vec<f64>), x: &mut [f64]) {
    let n = x.len();
    for i in 0..n - 1 {
        x[i + 1] -= l[i] * x[i];
    }
    for (xi, di) in x.iter_mut().zip(d) {
        *xi /= di;
    }
    for i in (0..n - 1).rev() {
        x[i] -= l[i] * x[i + 1];
    }
}
