//! The exact model: one motion's energy-optimal time scaling as a discretised problem in
//! β = ν² on a τ grid, shared by the barrier method ([`super::barrier`]) and the Clarabel check
//! ([`super::clarabel`]).
//!
//! In: a robot and its reference q0(τ) (or rows of eq. 5 from a closure), the DP's number of τ
//! steps, a regeneration model. Out: [`ExactModel`] — the grid, the quadrature nodes and their
//! rows, one-sided rows at every segment's ends, the bounds of β — and the energy of any
//! profile on it ([`ExactModel::energy_of`]).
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

use super::super::projected::{
    JointBounds, JointDrive, JointRow, RowScratch, joint_drives, project_rows, widened,
};
use super::super::quad;
use crate::dynamics::RobotModel;
use crate::model::Regeneration;
use crate::trajectory::Reference;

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
pub(super) struct QuadNode {
    /// Segment index.
    pub(super) seg: usize,
    /// Position in the segment, fraction of Δτ.
    pub(super) x: f64,
    /// Weight times Δτ, s.
    pub(super) w: f64,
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
    pub(super) dof: usize,
    pub(super) nodes: Vec<QuadNode>,
    /// Rows at every node (`nodes.len() · dof`).
    pub(super) node_rows: Vec<JointRow>,
    /// Rows at both ends of every segment, one-sided (`2 · segments · dof`).
    pub(super) end_rows: Vec<JointRow>,
    /// Upper bound of β at every grid point (ν ≤ 1 and velocity limits).
    pub(super) ub: Vec<f64>,
    pub(super) drives: Vec<JointDrive>,
    pub(super) bounds: Vec<JointBounds>,
    pub(super) viscous: bool,
    /// Holding power at the start and end poses, W.
    pub(super) hold: (f64, f64),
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
    // `n` equal steps over [0, t0], less those within `share` of a step of a point kept.
    let grid = |keep: &[f64], n: usize, share: f64| -> Vec<f64> {
        let step = t0 / n.max(1) as f64;
        (1..n)
            .map(|k| k as f64 * step)
            .filter(|&x| !near(keep, x, share * step))
            .collect()
    };
    let dp = grid(&keep, n_tau, 0.02);
    keep.extend(dp);
    keep.sort_by(f64::total_cmp);
    let uniform = grid(&keep, segments, 0.5);
    keep.extend(uniform);
    merge(&mut keep, 1e-9 * t0);
    keep
}

impl ExactModel {
    /// Builds the model of `reference` on `robot` with `opts`: the DP's `n_tau` step
    /// boundaries join the grid, `hold` is the holding power at the start and end poses, W.
    pub fn new(
        robot: &RobotModel,
        reference: &Reference,
        (n_tau, regen): (usize, Regeneration),
        hold: (f64, f64),
        opts: &ExactOptions,
    ) -> Result<ExactModel, ExactError> {
        let mut w = RowScratch::new(robot);
        let path = ExactPath {
            t0: reference.t0,
            breakpoints: reference.breakpoints(),
            n_tau,
            drives: joint_drives(robot),
            bounds: robot.joint_bounds(),
            hold,
            regen,
        };
        Self::from_fn(path, opts, |tau, rows| {
            project_rows(robot, reference, tau, &mut w, rows)
        })
    }

    /// Builds the model of any path: `row(tau, rows)` fills the rows of eq. (5) at `tau`, as
    /// for [`crate::scaling::projected::PathSamples::from_fn`]; synthetic joints in tests use it.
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
        let (gx, gw) = quad::rule(opts.nodes);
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
