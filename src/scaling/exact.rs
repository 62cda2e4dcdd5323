//! The exact optimum of one motion's time scaling at one duration, as a second-order cone
//! program solved by Clarabel — the independent check of the DP, and the source of exact
//! values and slopes (`design.md`, "the convex view"; Verscheure et al., IEEE TAC 2009).
//!
//! In: an [`OperationScaling`] (robot, reference q0(τ), regeneration model) and a duration
//! limit t_f. Out: [`ExactSolution`] — the least energy of any trajectory along the path with
//! duration at most t_f, a certified lower bound, the duration row's multiplier dE/dt_f, and the
//! optimal profile ν(τ) as an exportable [`Timing`].
//!
//! Formulation (path coordinate τ ∈ [0, T0], ν = dτ/dt, β = ν², u = d²τ/dt² = dβ/dτ / 2):
//! - A τ grid that contains every breakpoint of the reference ([`crate::trajectory::Reference::breakpoints`]),
//!   the DP's step boundaries kT0/N_τ (so every DP profile is a point of this problem), and
//!   `segments` uniform points less those within half a spacing of one of the others (so no
//!   segment is longer than 2·T0/`segments`). β is a variable at each grid point and linear in τ in
//!   between (u constant per segment, as in the DP), so the segment time is exactly
//!   `h_i = 2Δτ_i/(√β_i + √β_i+1)` (eq. 13): `θ_i (r_i + r_i+1) ≥ 2Δτ_i`, `r_i² ≤ β_i`, two
//!   rotated cones, and `Σ θ_i ≤ t_f`.
//! - Energy `∫ P/ν dτ`, by Gauss–Legendre in τ on each segment (the coefficients are smooth
//!   inside one). With `T_j = L_j(β, u) + c_j ν` (L affine: rigid body, rotor inertia, gravity,
//!   Coulomb; c = viscous, eq. 5) and `P_j = k_j T_j² + e_j T_j q0'_j ν` (eq. 7):
//!   `P_j/ν = k_j L_j²/ν + (2k_j c_j + e_j q0'_j) L_j + (k_j c_j² + e_j c_j q0'_j) ν`:
//!   convex (`L²/ρ` with `ρ² ≤ β`), affine, and concave with a non-negative weight.
//!   `full` sums them, `bus` takes `max(Σ_j, 0)` and `none` `Σ_j max(·, 0)` per node, by
//!   epigraphs. Without viscous friction the problem is convex and its optimum exact.
//! - Viscous friction: the concave `ν = √β` terms are replaced by their tangent at the last
//!   iterate (an upper model; majorise–minimise, each solve lowers the true energy) until the
//!   energy settles. The lower model uses one ν per node in both the copper and the viscous
//!   term, with `β/√β_max ≤ ν ≤ √β` (secant below, cone above; convex, and every true profile
//!   is in it); its dual objective is the certified lower bound.
//! - Limits at both ends of every segment with that segment's u, as in TOPP-RA and the DP:
//!   `β ≤ 1` (ν ≤ 1), velocity (`β ≤ (v/q0')²`), acceleration and torque (affine; a viscous ν
//!   in a torque row takes the tangent or the secant, whichever keeps the model on its side).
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

pub mod barrier;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
    SupportedConeT::{NonnegativeConeT, SecondOrderConeT},
};

use super::projected::{JointBounds, JointDrive, JointRow, widened};
use super::{OperationScaling, RowScratch, joint_drives, project_rows};
use crate::model::Regeneration;

/// Grid and iteration settings of the exact solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactOptions {
    /// Uniform points added to the breakpoints and DP step boundaries (those within half a
    /// spacing of one of them are left out).
    pub segments: usize,
    /// Gauss–Legendre nodes per segment (1..=4).
    pub nodes: usize,
    /// Most majorise–minimise solves with viscous friction.
    pub max_iterations: usize,
    /// Relative change of the energy at which the iteration stops.
    pub tolerance: f64,
}

impl Default for ExactOptions {
    fn default() -> Self {
        ExactOptions {
            segments: 200,
            nodes: 2,
            max_iterations: 8,
            tolerance: 1e-6,
        }
    }
}

/// Why the exact problem could not be solved.
#[derive(Debug, Clone, PartialEq)]
pub enum ExactError {
    /// No trajectory within the limits reaches the end in t_f.
    Infeasible {
        /// The duration limit, s.
        duration: f64,
    },
    /// The conic solver stopped without a solution.
    Solver {
        /// Clarabel's status.
        status: String,
    },
    /// Option values out of range.
    BadOptions(&'static str),
}

impl std::fmt::Display for ExactError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExactError::Infeasible { duration } => write!(
                f,
                "no trajectory within the limits follows the path in {duration:.4} s"
            ),
            ExactError::Solver { status } => {
                write!(f, "the conic solver stopped without a solution ({status})")
            }
            ExactError::BadOptions(what) => write!(f, "invalid exact-solver options: {what}"),
        }
    }
}

impl std::error::Error for ExactError {}

/// What the exact model needs to know about a path besides its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactPath {
    /// T0, s.
    pub t0: f64,
    /// τ values where the rows are not smooth ([`crate::trajectory::Reference::breakpoints`]).
    pub breakpoints: Vec<f64>,
    /// The DP's number of τ steps (their boundaries join the grid).
    pub n_tau: usize,
    /// Motor constants per joint.
    pub drives: Vec<JointDrive>,
    /// Limits per joint.
    pub bounds: Vec<JointBounds>,
    /// Holding power at the start and end poses, W.
    pub hold: (f64, f64),
    /// Regeneration model.
    pub regen: Regeneration,
}

/// A Gauss–Legendre node of a segment.
#[derive(Debug, Clone, Copy)]
struct QuadNode {
    /// Segment index.
    seg: usize,
    /// Position in the segment, fraction of Δτ.
    x: f64,
    /// Weight times Δτ, s.
    w: f64,
}

/// The read-only exact model of one operation: grid, coefficient rows, limits.
#[derive(Debug, Clone)]
pub struct ExactModel {
    /// Regeneration model.
    pub regen: Regeneration,
    /// T0, s.
    pub t0: f64,
    /// The τ grid, s, increasing from 0 to T0.
    pub tau: Vec<f64>,
    dof: usize,
    nodes: Vec<QuadNode>,
    /// Rows at every node (`nodes.len() · dof`).
    node_rows: Vec<JointRow>,
    /// Rows at both ends of every segment, one-sided (`2 · segments · dof`).
    end_rows: Vec<JointRow>,
    /// Upper bound of β at every grid point (ν ≤ 1 and velocity limits).
    ub: Vec<f64>,
    drives: Vec<JointDrive>,
    bounds: Vec<JointBounds>,
    viscous: bool,
    /// Holding power at the start and end poses, W.
    hold: (f64, f64),
}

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

/// A profile ν(τ) with u constant per segment of a τ grid: `ν` at the grid points, the time
/// of each point, and u per segment.
#[derive(Debug, Clone, PartialEq)]
pub struct Timing {
    /// τ grid, s.
    pub tau: Vec<f64>,
    /// ν at each grid point.
    pub nu: Vec<f64>,
    /// Time at each grid point, s.
    pub t: Vec<f64>,
    /// u = d²τ/dt² per segment, 1/s.
    pub u: Vec<f64>,
}

impl Timing {
    /// The profile of β values at the grid points (eq. 13 for the times).
    pub fn from_beta(tau: &[f64], beta: &[f64]) -> Timing {
        let nu: Vec<f64> = beta.iter().map(|b| b.max(0.0).sqrt()).collect();
        let mut t = Vec::with_capacity(tau.len());
        let mut u = Vec::with_capacity(tau.len().saturating_sub(1));
        t.push(0.0);
        for i in 0..tau.len().saturating_sub(1) {
            let d = tau[i + 1] - tau[i];
            let s = nu[i] + nu[i + 1];
            let h = if s > 0.0 { 2.0 * d / s } else { f64::INFINITY };
            t.push(t[i] + h);
            u.push((beta[i + 1].max(0.0) - beta[i].max(0.0)) / (2.0 * d));
        }
        Timing {
            tau: tau.to_vec(),
            nu,
            t,
            u,
        }
    }

    /// Duration, s.
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// (τ, ν, u) at time `t` (clamped to the profile).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let n = self.u.len();
        if n == 0 {
            return (0.0, 0.0, 0.0);
        }
        let k = self
            .t
            .partition_point(|&x| x <= t)
            .saturating_sub(1)
            .min(n - 1);
        let s = (t - self.t[k]).clamp(0.0, self.t[k + 1] - self.t[k]);
        let (v0, u) = (self.nu[k], self.u[k]);
        let tau = (self.tau[k] + v0 * s + 0.5 * u * s * s).clamp(self.tau[k], self.tau[k + 1]);
        (tau, (v0 + u * s).max(0.0), u)
    }
}

/// Gauss–Legendre nodes and weights on [0, 1].
fn gauss(n: usize) -> (&'static [f64], &'static [f64]) {
    const X1: [f64; 1] = [0.5];
    const W1: [f64; 1] = [1.0];
    const X2: [f64; 2] = [0.211_324_865_405_187_1, 0.788_675_134_594_812_9];
    const W2: [f64; 2] = [0.5, 0.5];
    const X3: [f64; 3] = [0.112_701_665_379_258_3, 0.5, 0.887_298_334_620_741_7];
    const W3: [f64; 3] = [5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0];
    const X4: [f64; 4] = [
        0.069_431_844_202_973_71,
        0.330_009_478_207_571_9,
        0.669_990_521_792_428_1,
        0.930_568_155_797_026_3,
    ];
    const W4: [f64; 4] = [
        0.173_927_422_568_726_93,
        0.326_072_577_431_273_07,
        0.326_072_577_431_273_07,
        0.173_927_422_568_726_93,
    ];
    match n {
        1 => (&X1, &W1),
        2 => (&X2, &W2),
        3 => (&X3, &W3),
        _ => (&X4, &W4),
    }
}

/// The τ grid: 0, T0, the breakpoints, the DP step boundaries and the `segments` uniform
/// points. Points closer than 2e-4·T0 are merged (a sliver that thin changes no integral
/// measurably and would make the problem ill-conditioned: u of a segment is Δβ/(2Δτ)); a DP
/// boundary within a fiftieth of a DP step of a kept point is dropped, and so is a uniform
/// point within half the uniform spacing of one: it would only cut a segment that is already
/// short, and 360 → 250 segments takes a quarter off the case study's time
/// (`docs/scaling.md`). Every τ is within half a spacing of a uniform point, and that point
/// within half a spacing of a grid point, so no segment is longer than two spacings.
fn grid(t0: f64, breakpoints: &[f64], n_tau: usize, segments: usize) -> Vec<f64> {
    let merge = |v: &mut Vec<f64>, tol: f64| {
        v.sort_by(f64::total_cmp);
        let mut out: Vec<f64> = Vec::with_capacity(v.len());
        for &x in v.iter() {
            if out.last().is_none_or(|&l| x - l > tol) {
                out.push(x);
            }
        }
        // The path's end stays exact.
        if let Some(l) = out.last_mut() {
            *l = l.max(t0);
        }
        *v = out;
    };
    let near = |v: &[f64], x: f64, tol: f64| {
        let i = v.partition_point(|&y| y < x);
        (i < v.len() && (v[i] - x).abs() <= tol) || (i > 0 && (x - v[i - 1]).abs() <= tol)
    };
    let mut keep: Vec<f64> = vec![0.0];
    keep.extend(
        breakpoints
            .iter()
            .copied()
            .filter(|&x| x > 2e-4 * t0 && x < t0 * (1.0 - 2e-4)),
    );
    keep.push(t0);
    merge(&mut keep, 2e-4 * t0);
    let step = t0 / n_tau.max(1) as f64;
    let dp: Vec<f64> = (1..n_tau)
        .map(|k| k as f64 * step)
        .filter(|&x| !near(&keep, x, 0.02 * step))
        .collect();
    keep.extend(dp);
    keep.sort_by(f64::total_cmp);
    let spacing = t0 / segments.max(1) as f64;
    let uniform: Vec<f64> = (1..segments)
        .map(|k| k as f64 * spacing)
        .filter(|&x| !near(&keep, x, 0.5 * spacing))
        .collect();
    keep.extend(uniform);
    merge(&mut keep, 1e-9 * t0);
    keep
}

impl ExactModel {
    /// Builds the model of `s`'s operation with `opts`.
    pub fn new(s: &OperationScaling, opts: &ExactOptions) -> Result<ExactModel, ExactError> {
        let mut w = RowScratch::new(&s.robot);
        let path = ExactPath {
            t0: s.reference.t0,
            breakpoints: s.reference.breakpoints(),
            n_tau: s.dp.grid.n_tau,
            drives: joint_drives(&s.robot),
            bounds: s.robot.joint_bounds(),
            hold: s.holding_powers(),
            regen: s.dp.regen,
        };
        Self::from_fn(path, opts, |tau, rows| {
            project_rows(&s.robot, &s.reference, tau, &mut w, rows)
        })
    }

    /// Builds the model of any path: `row(tau, rows)` fills the rows of eq. (5) at `tau`, as
    /// for [`super::projected::PathSamples::from_fn`]; synthetic joints in tests use it.
    pub fn from_fn(
        path: ExactPath,
        opts: &ExactOptions,
        mut row: impl FnMut(f64, &mut [JointRow]),
    ) -> Result<ExactModel, ExactError> {
        if !(1..=4).contains(&opts.nodes) {
            return Err(ExactError::BadOptions("nodes per segment must be 1..=4"));
        }
        if !(1..=20_000).contains(&opts.segments) {
            return Err(ExactError::BadOptions("segments must be 1..=20000"));
        }
        let dof = path.drives.len();
        if !(path.t0.is_finite() && path.t0 > 0.0) || dof == 0 || path.bounds.len() != dof {
            return Err(ExactError::BadOptions(
                "the path needs T0 > 0 and one drive and limit set per joint",
            ));
        }
        let t0 = path.t0;
        let tau = grid(t0, &path.breakpoints, path.n_tau.max(1), opts.segments);
        let mut rows = vec![JointRow::default(); dof];
        let (gx, gw) = gauss(opts.nodes);
        let n_seg = tau.len() - 1;
        let mut nodes = Vec::with_capacity(n_seg * gx.len());
        let mut node_rows = Vec::with_capacity(n_seg * gx.len() * dof);
        let mut end_rows = Vec::with_capacity(2 * n_seg * dof);
        for i in 0..n_seg {
            let (a, b) = (tau[i], tau[i + 1]);
            let d = b - a;
            for (&x, &wq) in gx.iter().zip(gw) {
                nodes.push(QuadNode {
                    seg: i,
                    x,
                    w: wq * d,
                });
                row(a + x * d, &mut rows);
                node_rows.extend_from_slice(&rows);
            }
            // One-sided rows at the segment's ends: inside the segment by 1e-9 of it (the path's
            // own ends exactly).
            let first = if i == 0 { a } else { a + 1e-9 * d };
            let last = if i + 1 == n_seg { b } else { b - 1e-9 * d };
            for at in [first, last] {
                row(at, &mut rows);
                end_rows.extend_from_slice(&rows);
            }
        }
        let finite = |r: &JointRow| {
            [r.a, r.b, r.c, r.d, r.dq, r.ddq]
                .iter()
                .all(|v| v.is_finite())
        };
        if !node_rows.iter().chain(&end_rows).all(finite) {
            return Err(ExactError::BadOptions(
                "the path-projected dynamics are not finite",
            ));
        }
        // Limits widened to what the reference uses (as the DP does: it must stay feasible).
        let bounds = widened(path.bounds, &end_rows);
        let mut ub = vec![1.0f64; tau.len()];
        for i in 0..n_seg {
            for (side, p) in [(0, i), (1, i + 1)] {
                let r = &end_rows[(2 * i + side) * dof..(2 * i + side + 1) * dof];
                for (row, bd) in r.iter().zip(&bounds) {
                    if row.dq != 0.0 && bd.velocity.is_finite() {
                        ub[p] = ub[p].min((bd.velocity / row.dq).powi(2));
                    }
                }
            }
        }
        let viscous = node_rows.iter().chain(&end_rows).any(|r| r.c != 0.0);
        Ok(ExactModel {
            regen: path.regen,
            t0,
            tau,
            dof,
            nodes,
            node_rows,
            end_rows,
            ub,
            drives: path.drives,
            bounds,
            viscous,
            hold: path.hold,
        })
    }

    /// Number of segments.
    pub fn segments(&self) -> usize {
        self.tau.len() - 1
    }

    /// Energy of the profile `beta` (one value per grid point) by the model's quadrature with
    /// the exact √β, J; `INFINITY` if some node has β ≤ 0.
    pub fn energy_of(&self, beta: &[f64]) -> f64 {
        let mut e = 0.0;
        for (q, node) in self.nodes.iter().enumerate() {
            let i = node.seg;
            let d = self.tau[i + 1] - self.tau[i];
            let (b0, b1) = (beta[i].max(0.0), beta[i + 1].max(0.0));
            let bq = (1.0 - node.x) * b0 + node.x * b1;
            if bq <= 0.0 {
                return f64::INFINITY;
            }
            let (nu, u) = (bq.sqrt(), (b1 - b0) / (2.0 * d));
            let rows = &self.node_rows[q * self.dof..(q + 1) * self.dof];
            let (mut sum, mut pos) = (0.0, 0.0);
            for (r, dr) in rows.iter().zip(&self.drives) {
                let t = r.a * u + r.b * bq + r.c * nu + r.d; // eq. (5)
                let p = dr.copper * t * t + dr.emf * t * r.dq * nu; // eq. (7)
                sum += p;
                pos += p.max(0.0);
            }
            let p = match self.regen {
                Regeneration::Full => sum,
                Regeneration::Bus => sum.max(0.0),
                Regeneration::None => pos,
            };
            e += node.w * p / nu;
        }
        e
    }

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

/// The exact optimum's trajectory of duration t_f at the controller rate, with its energy
/// recomputed independently (RNEA and the motor model on the samples, trapezoidal rule).
#[derive(Debug, Clone)]
pub struct ExactTrace {
    /// Samples, torques and power.
    pub table: crate::trajectory::export::Table,
    /// Energy the exact solver reports at t_f, J.
    pub predicted: f64,
    /// Energy recomputed from the samples under the cell's regeneration model, J.
    pub energy: f64,
    /// `(energy − predicted) / predicted`.
    pub rel_diff: f64,
}

/// Samples `sol`'s trajectory every `period` seconds, the last sample at t_f: the motion, then
/// rest at the end pose when the motion is shorter than t_f.
pub fn trace(s: &OperationScaling, sol: &ExactSolution, period: f64) -> ExactTrace {
    use crate::trajectory::export::{self, Sampled};
    let dof = s.robot.dof();
    let total = sol.limit;
    let times = super::trace::ticks(total, period);
    let mut motion = Sampled::default();
    let (mut q, mut dq0, mut ddq0) = (vec![0.0; dof], vec![0.0; dof], vec![0.0; dof]);
    for &t in &times {
        let moving = t > 0.0 && t < sol.motion_duration;
        let (tau, nu, u) = if moving {
            sol.timing.at(t)
        } else if t <= 0.0 {
            (0.0, 0.0, 0.0)
        } else {
            (s.reference.t0, 0.0, 0.0)
        };
        s.reference.eval(tau, &mut q, &mut dq0, &mut ddq0);
        // eq. (3)–(4)
        motion.t.push(t);
        motion.q.push(q.clone());
        motion.qd.push(dq0.iter().map(|d| d * nu).collect());
        motion.qdd.push(
            dq0.iter()
                .zip(&ddq0)
                .map(|(d, dd)| d * u + dd * nu * nu)
                .collect(),
        );
    }
    let table = export::evaluate(&s.robot, motion, s.dp.regen);
    let energy = table.energy.get(s.dp.regen);
    let predicted = sol.energy;
    ExactTrace {
        table,
        predicted,
        energy,
        rel_diff: if predicted.abs() > 0.0 {
            (energy - predicted) / predicted.abs()
        } else {
            0.0
        },
    }
}

#[cfg(test)]
mod tests {
    use super::grid;
    use proptest::prelude::*;

    proptest! {
        /// The grid keeps 0, T0, every breakpoint and DP boundary (up to the merging
        /// tolerances), is strictly increasing, and has no segment longer than two uniform
        /// spacings.
        #[test]
        fn grid_keeps_its_points_and_bounds_its_gaps(
            t0 in 0.1f64..10.0,
            frac in prop::collection::vec(0.0f64..1.0, 0..300),
            n_tau in 1usize..80,
            segments in 1usize..400,
        ) {
            let bp: Vec<f64> = frac.iter().map(|f| f * t0).collect();
            let g = grid(t0, &bp, n_tau, segments);
            prop_assert_eq!(g[0], 0.0);
            prop_assert_eq!(g.last().copied(), Some(t0));
            let spacing = t0 / segments as f64;
            for w in g.windows(2) {
                prop_assert!(w[1] > w[0]);
                prop_assert!(w[1] - w[0] <= 2.0 * spacing * (1.0 + 1e-12), "gap {} > 2·{spacing}", w[1] - w[0]);
            }
            let near = |x: f64, tol: f64| g.iter().any(|&y| (y - x).abs() <= tol);
            for &x in &bp {
                prop_assert!(near(x, 4e-4 * t0 + 1e-12), "breakpoint {x} lost");
            }
            for k in 1..n_tau {
                let x = k as f64 * t0 / n_tau as f64;
                prop_assert!(near(x, 0.02 * t0 / n_tau as f64 + 4e-4 * t0), "DP boundary {x} lost");
            }
        }
    }
}
