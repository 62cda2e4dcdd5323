//! The exact problem of [`ExactModel`] at one duration, as a second-order cone program solved
//! by Clarabel: the independent check of the barrier method and the DP, with a certified lower
//! bound and the duration row's multiplier dE/dt_f.
//!
//! In: an [`ExactModel`] and a duration limit t_f. Out: [`ExactSolution`] — the least energy
//! of any trajectory along the path with duration at most t_f, a certified lower bound, dE/dt_f
//! and the optimal profile ν(τ) as an exportable [`Timing`].
//!
//! Formulation (see [`super::model`] for the grid and the quadrature):
//! - Segment times `h_i = 2Δτ_i/(√β_i + √β_i+1)` (eq. 13) as two rotated cones,
//!   `θ_i (r_i + r_i+1) ≥ 2Δτ_i`, `r_i² ≤ β_i`, and `Σ θ_i ≤ t_f`.
//! - With `T_j = L_j(β, u) + c_j ν` (L affine: rigid body, rotor inertia, gravity, Coulomb;
//!   c = viscous, eq. 5) and `P_j = k_j T_j² + e_j T_j q0'_j ν` (eq. 7):
//!   `P_j/ν = k_j L_j²/ν + (2k_j c_j + e_j q0'_j) L_j + (k_j c_j² + e_j c_j q0'_j) ν`:
//!   convex (`L²/ρ` with `ρ² ≤ β`), affine, and concave with a non-negative weight.
//!   `full` sums them, `bus` takes `max(Σ_j, 0)` and `none` `Σ_j max(·, 0)` per node, by
//!   epigraphs. Without viscous friction the problem is convex and its optimum exact.
//! - Viscous friction: the concave `ν = √β` terms are replaced by their tangent at the last
//!   iterate (an upper model; majorise–minimise, each solve lowers the true energy) until the
//!   energy settles. The lower model uses one ν per node in both the copper and the viscous
//!   term, with `β/√β_max ≤ ν ≤ √β` (secant below, cone above; convex, and every true profile
//!   is in it); its dual objective is the certified lower bound.
//! - Acceleration and torque rows at both ends of every segment with its u, added lazily (a
//!   viscous ν in a torque row takes the tangent or the secant, whichever keeps the model on
//!   its side).
//!
//! Where slowing down costs more than holding still, `≤ t_f` is slack: the motion ends at
//! `T* < t_f` and the multiplier is 0. The reported energy at t_f is then the motion's energy
//! plus the holding power at its end pose for `t_f − T*` (a trajectory of duration t_f that
//! cellc exports: it waits there, as the scheduler's idle time after an operation does), and the lower bound is the motion's: no
//! trajectory of duration t_f costs less than the best of duration at most t_f.
//!
//! Clarabel is the conic solver the project's design names (pure Rust, interior point); the
//! problem is assembled by hand into its `Ax + s = b, s ∈ K` form because no modelling crate
//! for Rust writes rotated cones into Clarabel.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
    SupportedConeT::{NonnegativeConeT, SecondOrderConeT},
};

use super::super::projected::JointRow;
use super::super::timing::Timing;
use super::{ExactError, ExactModel, ExactOptions};
use crate::model::Regeneration;

/// The optimum at one duration limit.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactSolution {
    /// The duration limit t_f, s.
    pub limit: f64,
    /// Duration of the motion T* ≤ t_f, s.
    pub motion_duration: f64,
    /// Energy of the motion (model quadrature at the exact √β), J.
    pub motion_energy: f64,
    /// Energy of the trajectory of duration t_f: the motion, then holding for `t_f − T*` at
    /// the end pose (equal to `motion_energy` when the duration row binds), J.
    pub energy: f64,
    /// Certified lower bound of the least energy at duration t_f (discretised problem), J.
    pub lower_bound: f64,
    /// dE/dt_f at t_f, J/s (≤ 0; the duration row's multiplier).
    pub slope: f64,
    /// The optimal profile.
    pub timing: Timing,
    /// Conic solves made.
    pub solves: usize,
}

impl ExactModel {
    /// The optimum at duration limit `limit`.
    ///
    /// The acceleration and torque rows enter lazily: a solve with the rows found so far, then
    /// every row the solution breaks is added and the problem solved again, until none is
    /// broken (a model with fewer rows is a relaxation, so every bound stays valid). With
    /// viscous friction the same loop moves the tangent points (majorise–minimise) until the
    /// energy settles.
    pub fn solve(&self, limit: f64, opts: &ExactOptions) -> Result<ExactSolution, ExactError> {
        if !(limit.is_finite() && limit > 0.0) {
            return Err(ExactError::Infeasible { duration: limit });
        }
        let n = self.tau.len();
        // Start the tangents at linear scaling.
        let start = (self.t0 / limit).powi(2).min(1.0);
        let mut bar: Vec<f64> = self.ub.iter().map(|&u| start.min(u)).collect();
        let mut active = self.broken_limits(&bar, &[], 0.9);
        let mut best: Option<(f64, Vec<f64>, f64, f64)> = None;
        let mut solves = 0;
        let mut mm = 0;
        while solves < 4 * opts.max_iterations.max(1) {
            let out = match self.solve_model(limit, Side::Upper(&bar), &active) {
                Ok(out) => out,
                // A later solve that stalls keeps the best feasible profile found.
                Err(ExactError::Solver { .. }) if best.is_some() => break,
                Err(e) => return Err(e),
            };
            solves += 1;
            let beta = out.x[..n].to_vec();
            let broken = self.broken_limits(&beta, &active, 1.0);
            if !broken.is_empty() {
                // With the broken rows, those about to bind: fewer rounds.
                active.extend(self.broken_limits(&beta, &active, 0.98));
                bar = beta;
                continue;
            }
            bar = beta;
            let e = self.energy_of(&bar);
            let last = best.as_ref().map(|b| b.0);
            if best.as_ref().is_none_or(|b| e < b.0) {
                best = Some((e, bar.clone(), out.slope, out.bound));
            }
            mm += 1;
            let settled = last.is_some_and(|l| (l - e).abs() <= opts.tolerance * l.abs().max(1e-9));
            if !self.viscous || settled || mm >= opts.max_iterations {
                break;
            }
        }
        let Some((mut motion_energy, mut beta, slope, bound)) = best else {
            return Err(ExactError::Solver {
                status: "the limit rows did not settle".into(),
            });
        };
        // Without viscous friction the last model is the problem itself (less rows that do not
        // bind): its dual value is the bound. With it, the secant model is solved once more.
        let lower = if self.viscous {
            solves += 1;
            self.solve_model(limit, Side::Lower(&beta), &active)?.bound
        } else {
            bound
        };
        let mut timing = Timing::from_beta(&self.tau, &beta);
        // The solver meets the duration row within its tolerance: a motion that much longer
        // than t_f is sped up to end at t_f exactly (β scales with the inverse square of the
        // time), and its energy is that of the profile exported.
        if timing.duration() > limit && limit > 0.0 {
            let k = (timing.duration() / limit).powi(2);
            beta.iter_mut().for_each(|b| *b *= k);
            motion_energy = self.energy_of(&beta);
            timing = Timing::from_beta(&self.tau, &beta);
        }
        let motion_duration = timing.duration().min(limit);
        // The exported trajectory waits at the end pose for whatever the motion leaves of t_f
        // (nothing but the solver's tolerance when the duration row binds).
        let wait = (limit - motion_duration).max(0.0);
        Ok(ExactSolution {
            limit,
            motion_duration,
            motion_energy,
            energy: motion_energy + self.hold.1 * wait,
            lower_bound: lower.min(motion_energy),
            slope: slope.min(0.0),
            timing,
            solves,
        })
    }

    /// The limit rows not in `active` that the profile `beta` uses beyond `share` of their
    /// limit (`share` 1: the rows it breaks).
    fn broken_limits(&self, beta: &[f64], active: &[Limit], share: f64) -> Vec<Limit> {
        let dof = self.dof;
        let mut out = Vec::new();
        for i in 0..self.tau.len() - 1 {
            let d = self.tau[i + 1] - self.tau[i];
            let u = (beta[i + 1].max(0.0) - beta[i].max(0.0)) / (2.0 * d);
            for end in 0..2 {
                let bt = beta[i + end].max(0.0);
                let rows = &self.end_rows[(2 * i + end) * dof..(2 * i + end + 1) * dof];
                for (j, (rw, bd)) in rows.iter().zip(&self.bounds).enumerate() {
                    let acc = rw.dq * u + rw.ddq * bt; // eq. (4)
                    let tq = rw.a * u + rw.b * bt + rw.c * bt.sqrt() + rw.d; // eq. (5)
                    for (kind, v, lim) in [(0u8, acc, bd.acceleration), (1, tq, bd.torque)] {
                        let cap = if share >= 1.0 {
                            lim * (1.0 + 1e-7) + 1e-9
                        } else {
                            lim * share
                        };
                        if lim.is_finite() && v.abs() > cap {
                            let l = Limit {
                                seg: i,
                                end: end as u8,
                                joint: j,
                                torque: kind == 1,
                            };
                            if !active.contains(&l) {
                                out.push(l);
                            }
                        }
                    }
                }
            }
        }
        out
    }
}

/// One limit (both signs) at one end of one segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Limit {
    seg: usize,
    end: u8,
    joint: usize,
    /// Torque (else acceleration).
    torque: bool,
}

/// Which convex model of the concave √β terms to build; both carry tangent points per grid
/// point.
#[derive(Clone, Copy)]
enum Side<'a> {
    /// A restriction: its solutions are feasible and its value bounds their energy from above.
    Upper(&'a [f64]),
    /// A relaxation: its dual value is a lower bound.
    Lower(&'a [f64]),
}

impl Side<'_> {
    fn bar(&self) -> &[f64] {
        match self {
            Side::Upper(b) | Side::Lower(b) => b,
        }
    }
    /// For a term `k·ν` on the large side of a `≥ 0` row: whether it takes a value above √β
    /// (a tangent) rather than below (the secant).
    fn over(&self, k: f64) -> bool {
        match self {
            Side::Upper(_) => k < 0.0,
            Side::Lower(_) => k > 0.0,
        }
    }
}

/// ν as an affine function of β: the tangent at `bar` (≥ √β everywhere) when `over`, else the
/// secant through (0, 0) and (ub, √ub) (≤ √β on [0, ub]).
fn nu_aff(beta: &Aff, bar: f64, ub: f64, over: bool) -> Aff {
    if over {
        let s = bar.max(1e-6).sqrt();
        Aff::default().plus(beta, 0.5 / s).constant(0.5 * s)
    } else {
        Aff::default().plus(beta, 1.0 / ub.max(1e-12).sqrt())
    }
}

/// An affine expression over the variables.
#[derive(Debug, Clone, Default)]
struct Aff {
    c: f64,
    t: Vec<(usize, f64)>,
}

impl Aff {
    fn var(i: usize, k: f64) -> Aff {
        Aff {
            c: 0.0,
            t: vec![(i, k)],
        }
    }
    fn constant_only(c: f64) -> Aff {
        Aff { c, t: Vec::new() }
    }
    fn add(mut self, i: usize, k: f64) -> Aff {
        self.t.push((i, k));
        self
    }
    fn plus(mut self, o: &Aff, k: f64) -> Aff {
        self.c += k * o.c;
        self.t.extend(o.t.iter().map(|&(i, v)| (i, k * v)));
        self
    }
    fn constant(mut self, c: f64) -> Aff {
        self.c += c;
        self
    }
}

/// The cone program under assembly: minimise `q·x + q0` subject to `expr ≥ 0` rows, then
/// second-order cones.
#[derive(Default)]
struct Program {
    n: usize,
    q: Vec<f64>,
    q0: f64,
    nonneg: Vec<Aff>,
    socs: Vec<Vec<Aff>>,
}

impl Program {
    fn vars(&mut self, k: usize) -> usize {
        let first = self.n;
        self.n += k;
        self.q.resize(self.n, 0.0);
        first
    }
    /// Adds `w · expr` to the objective.
    fn minimise(&mut self, expr: &Aff, w: f64) {
        self.q0 += w * expr.c;
        for &(i, k) in &expr.t {
            self.q[i] += w * k;
        }
    }
    /// `Σ w_k² ≤ y·z` (y, z ≥ 0) as `‖(2w_1, …, 2w_n, y − z)‖ ≤ y + z`.
    fn rotated(&mut self, ws: &[Aff], y: &Aff, z: &Aff) {
        let mut cone = vec![y.clone().plus(z, 1.0)];
        cone.extend(ws.iter().map(|w| Aff::default().plus(w, 2.0)));
        cone.push(y.clone().plus(z, -1.0));
        self.socs.push(cone);
    }
}

/// What one conic solve gives back.
struct Solved {
    x: Vec<f64>,
    /// dE/dt_f from the duration row.
    slope: f64,
    /// The least of the primal and dual objective values.
    bound: f64,
}

impl ExactModel {
    /// Assembles and solves one convex model at duration limit `limit`.
    fn solve_model(&self, limit: f64, side: Side, active: &[Limit]) -> Result<Solved, ExactError> {
        let n = self.tau.len();
        let mut p = Program::default();
        let b = p.vars(n);
        let r = p.vars(n);
        let th = p.vars(n - 1);
        let one = Aff::constant_only(1.0);
        for i in 0..n {
            p.nonneg.push(Aff::var(b + i, 1.0));
            p.nonneg.push(Aff::var(b + i, -1.0).constant(self.ub[i]));
            p.nonneg.push(Aff::var(r + i, 1.0));
            // r_i² ≤ β_i; in the lower model also r_i ≥ β_i/√β_max, so that r_i can stand for
            // ν in the torque rows (a relaxation: r_i = √β_i is always allowed).
            p.rotated(&[Aff::var(r + i, 1.0)], &Aff::var(b + i, 1.0), &one);
            if matches!(side, Side::Lower(_)) {
                let secant = nu_aff(&Aff::var(b + i, 1.0), 0.0, self.ub[i], false);
                p.nonneg.push(Aff::var(r + i, 1.0).plus(&secant, -1.0));
            }
        }
        let mut total = Aff::constant_only(limit);
        for i in 0..n - 1 {
            let d = self.tau[i + 1] - self.tau[i];
            // θ_i (r_i + r_i+1) ≥ 2Δτ_i (eq. 13)
            let rr = Aff::var(r + i, 1.0).add(r + i + 1, 1.0);
            let w = Aff::constant_only((2.0 * d).sqrt());
            p.rotated(&[w], &Aff::var(th + i, 1.0), &rr);
            total = total.add(th + i, -1.0);
        }
        let duration_row = p.nonneg.len();
        p.nonneg.push(total);
        self.limit_rows(&mut p, (b, r), side, active);
        for q in 0..self.nodes.len() {
            self.energy_block(&mut p, b, q, side);
        }
        self.run(p, duration_row)
    }

    /// The torque of eq. (5) without its viscous term at a point of segment `i` (fraction `x`,
    /// β interpolated, u of the segment), affine in the β variables starting at column `b`.
    fn torque_lin(&self, b: usize, i: usize, x: f64, rw: &JointRow) -> Aff {
        let d = self.tau[i + 1] - self.tau[i];
        Aff::var(b + i, -rw.a / (2.0 * d) + rw.b * (1.0 - x))
            .add(b + i + 1, rw.a / (2.0 * d) + rw.b * x)
            .constant(rw.d)
    }

    /// The acceleration and torque rows of `active`: at one end of a segment, with its u
    /// (eq. 4–5), both signs.
    fn limit_rows(&self, p: &mut Program, (b, r): (usize, usize), side: Side, active: &[Limit]) {
        let dof = self.dof;
        for l in active {
            let (i, end) = (l.seg, l.end as usize);
            let d = self.tau[i + 1] - self.tau[i];
            let at = i + end;
            let rw = &self.end_rows[(2 * i + end) * dof + l.joint];
            let bd = &self.bounds[l.joint];
            if l.torque {
                let lin = self.torque_lin(b, i, end as f64, rw);
                let lim = Aff::constant_only(bd.torque);
                let beta = Aff::var(b + at, 1.0);
                for sign in [-1.0, 1.0] {
                    let k = sign * rw.c;
                    // Lower model: r_at, which lies between the secant and √β (see solve_model).
                    let nu = match side {
                        Side::Upper(_) => nu_aff(&beta, side.bar()[at], self.ub[at], side.over(k)),
                        Side::Lower(_) => Aff::var(r + at, 1.0),
                    };
                    p.nonneg.push(lim.clone().plus(&lin, sign).plus(&nu, k));
                }
            } else {
                // q̈ = q0' u + q0'' β (eq. 4)
                let acc = Aff::var(b + i, -rw.dq / (2.0 * d))
                    .add(b + i + 1, rw.dq / (2.0 * d))
                    .add(b + at, rw.ddq);
                let lim = Aff::constant_only(bd.acceleration);
                p.nonneg.push(lim.clone().plus(&acc, -1.0));
                p.nonneg.push(lim.plus(&acc, 1.0));
            }
        }
    }

    /// The energy of quadrature node `q` (module doc): `ρ² ≤ β`, the copper cone(s) and the
    /// regeneration epigraph, added to the objective with the node's weight.
    fn energy_block(&self, p: &mut Program, b: usize, q: usize, side: Side) {
        let dof = self.dof;
        let node = self.nodes[q];
        let i = node.seg;
        let rows = &self.node_rows[q * dof..(q + 1) * dof];
        let beta = Aff::var(b + i, 1.0 - node.x).add(b + i + 1, node.x);
        let bar = (1.0 - node.x) * side.bar()[i] + node.x * side.bar()[i + 1];
        let ub = (1.0 - node.x) * self.ub[i] + node.x * self.ub[i + 1];
        let rho = Aff::var(p.vars(1), 1.0);
        p.rotated(std::slice::from_ref(&rho), &beta, &Aff::constant_only(1.0));
        // The viscous ν terms (non-negative weights). Upper model: the tangent at the last
        // iterate. Lower model: ρ itself, with ρ between the secant and √β — one ν for the
        // copper and the viscous term, so the bound is far tighter than a secant alone.
        let nu = match side {
            Side::Upper(_) => nu_aff(&beta, bar, ub, true),
            Side::Lower(_) => {
                let secant = nu_aff(&beta, bar, ub, false);
                p.nonneg.push(rho.clone().plus(&secant, -1.0));
                rho.clone()
            }
        };
        let mut scaled = Vec::with_capacity(dof);
        let mut rest = Vec::with_capacity(dof);
        for (rw, dr) in rows.iter().zip(&self.drives) {
            let lin = self.torque_lin(b, i, node.x, rw);
            scaled.push(Aff::default().plus(&lin, dr.copper.sqrt()));
            // (2k c + e q0') L + (k c² + e c q0') ν
            rest.push(
                Aff::default()
                    .plus(&lin, 2.0 * dr.copper * rw.c + dr.emf * rw.dq)
                    .plus(&nu, dr.copper * rw.c * rw.c + dr.emf * rw.c * rw.dq),
            );
        }
        match self.regen {
            Regeneration::Full | Regeneration::Bus => {
                let e = Aff::var(p.vars(1), 1.0);
                // Σ k L² / ρ ≤ e
                p.rotated(&scaled, &e, &rho);
                let power = rest.iter().fold(e, |acc, t| acc.plus(t, 1.0));
                if self.regen == Regeneration::Full {
                    p.minimise(&power, node.w);
                } else {
                    let z = Aff::var(p.vars(1), 1.0);
                    p.nonneg.push(z.clone().plus(&power, -1.0));
                    p.nonneg.push(z.clone());
                    p.minimise(&z, node.w);
                }
            }
            Regeneration::None => {
                for (w, t) in scaled.iter().zip(&rest) {
                    let e = Aff::var(p.vars(1), 1.0);
                    p.rotated(std::slice::from_ref(w), &e, &rho);
                    let z = Aff::var(p.vars(1), 1.0);
                    p.nonneg.push(z.clone().plus(&e, -1.0).plus(t, -1.0));
                    p.nonneg.push(z.clone());
                    p.minimise(&z, node.w);
                }
            }
        }
    }

    /// Writes `p` in Clarabel's form `Ax + s = b, s ∈ K` and solves it.
    fn run(&self, p: Program, duration_row: usize) -> Result<Solved, ExactError> {
        let (mut ii, mut jj, mut vv, mut rhs) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut cones: Vec<SupportedConeT<f64>> = vec![NonnegativeConeT(p.nonneg.len())];
        let mut push = |row: usize, e: &Aff, rhs: &mut Vec<f64>| {
            // s = c + Σ k x  ⇒  A = −k, b = c; duplicates merged.
            let mut t = e.t.clone();
            t.sort_by_key(|&(i, _)| i);
            let mut k = 0;
            while k < t.len() {
                let (col, mut v) = t[k];
                k += 1;
                while k < t.len() && t[k].0 == col {
                    v += t[k].1;
                    k += 1;
                }
                if v != 0.0 {
                    ii.push(row);
                    jj.push(col);
                    vv.push(-v);
                }
            }
            rhs.push(e.c);
        };
        let mut row = 0;
        for e in &p.nonneg {
            push(row, e, &mut rhs);
            row += 1;
        }
        for cone in &p.socs {
            cones.push(SecondOrderConeT(cone.len()));
            for e in cone {
                push(row, e, &mut rhs);
                row += 1;
            }
        }
        let a = CscMatrix::new_from_triplets(row, p.n, ii, jj, vv);
        let zero = CscMatrix::new(p.n, p.n, vec![0; p.n + 1], Vec::new(), Vec::new());
        // A second try with stronger regularisation and a looser gap when the first stalls
        // (a few near-degenerate instances just above T0, where many rows bind).
        let mut solver = None;
        for attempt in 0..2 {
            let settings = DefaultSettings {
                verbose: false,
                max_iter: if attempt == 0 { 200 } else { 400 },
                static_regularization_constant: if attempt == 0 { 1e-8 } else { 1e-6 },
                tol_gap_abs: if attempt == 0 { 1e-8 } else { 1e-6 },
                tol_gap_rel: if attempt == 0 { 1e-8 } else { 1e-6 },
                tol_feas: if attempt == 0 { 1e-8 } else { 1e-7 },
                ..DefaultSettings::default()
            };
            let mut s =
                DefaultSolver::new(&zero, &p.q, &a, &rhs, &cones, settings).map_err(|e| {
                    ExactError::Solver {
                        status: format!("{e:?}"),
                    }
                })?;
            s.solve();
            let stalled = matches!(
                s.solution.status,
                SolverStatus::NumericalError
                    | SolverStatus::InsufficientProgress
                    | SolverStatus::MaxIterations
            );
            solver = Some(s);
            if !stalled {
                break;
            }
        }
        let Some(solver) = solver else {
            return Err(ExactError::Solver {
                status: "not run".into(),
            });
        };
        let sol = &solver.solution;

        match sol.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(Solved {
                x: sol.x.clone(),
                slope: -sol.z[duration_row],
                bound: sol.obj_val.min(sol.obj_val_dual) + p.q0,
            }),
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                Err(ExactError::Infeasible {
                    duration: rhs[duration_row],
                })
            }
            other => Err(ExactError::Solver {
                status: format!("{other:?}"),
            }),
        }
    }
}
