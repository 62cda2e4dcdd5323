//! Path-projected samples: the DP's only view of the robot.
//!
//! In: a time-optimal reference q0(τ) on `[0, T0]` and, per τ sample, the path-projected
//! dynamics of paper eq. (5) — produced by a closure, so that the same code serves a real robot
//! (reference + RNEA projection) and synthetic test joints — and a [`SampleLayout`]: the DP's
//! τ steps and the reference's breakpoints. Out: [`PathSamples`], per-sample, per-joint
//! coefficient rows on smooth [`Piece`]s (each DP step split at the breakpoints inside it,
//! one-sided samples at both ends of every piece), plus each joint's motor constants and
//! limits. With `ν = dτ/dt` and `u = d²τ/dt²` the joint torque and velocity are
//!
//! ```text
//! T_i = a_i u + b_i ν² + c_i ν + d_i          (eq. 5; d = gravity + Coulomb)
//! q̇_i = q0'_i ν,   q̈_i = q0'_i u + q0''_i ν²   (eq. 3–4)
//! ```
//!
//! so that no inverse dynamics runs inside the DP.

/// Motor constants of one joint in the form the power model needs (paper eq. 7):
/// `P = copper · T² + emf · T · q̇`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointDrive {
    /// `R / (K_T² K_R²)`, W/(N·m)².
    pub copper: f64,
    /// `K_V / K_T`, dimensionless (W per N·m·rad/s).
    pub emf: f64,
}

impl JointDrive {
    /// From motor resistance R (ohm), torque constant K_T (N·m/A), back-emf constant K_V
    /// (V·s/rad) and gear ratio K_R.
    pub fn from_motor(resistance: f64, torque_constant: f64, back_emf: f64, gear: f64) -> Self {
        JointDrive {
            copper: resistance / (torque_constant * torque_constant * gear * gear),
            emf: back_emf / torque_constant,
        }
    }
}

pub use crate::dynamics::JointBounds;
use crate::dynamics::{self, RobotModel};
use crate::trajectory::Reference;

/// One joint at one τ sample: torque coefficients of eq. (5) and the path derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointRow {
    /// Coefficient of u: `M q0'`.
    pub a: f64,
    /// Coefficient of ν²: `M q0'' + C(q0') q0'` (+ rotor inertia terms).
    pub b: f64,
    /// Coefficient of ν: viscous friction `F_v q0'`.
    pub c: f64,
    /// Constant: gravity plus Coulomb friction `G + F_c sign(q0')`.
    pub d: f64,
    /// `dq0/dτ`.
    pub dq: f64,
    /// `d²q0/dτ²`.
    pub ddq: f64,
}

/// Why path samples could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SampleError {
    /// T0 not finite and positive.
    #[error("time-optimal duration {0} s is not positive")]
    BadDuration(f64),
    /// `drives` and `bounds` lengths differ from the number of joints, or no joint.
    #[error("inconsistent joint data: {drives} drives and {bounds} limit sets")]
    BadJoints {
        /// Number of drives.
        drives: usize,
        /// Number of bounds.
        bounds: usize,
    },
    /// A coefficient came out NaN or infinite.
    #[error("path-projected dynamics of joint {} are not finite at tau = {tau:.4} s", joint + 1)]
    NotFinite {
        /// Sample position τ, s.
        tau: f64,
        /// Joint index, 0-based.
        joint: usize,
    },
}

/// Where the DP's stage costs split the path and how densely the coefficients are sampled.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SampleLayout {
    /// DP steps N_τ, uniform in τ (Δ = T0/N_τ); every step boundary ends a piece.
    pub steps: usize,
    /// Sub-samples per step: no sample interval of a piece is longer than Δ/sub.
    pub sub: usize,
    /// τ values where the coefficients are not smooth ([`crate::trajectory::Reference::breakpoints`]);
    /// values outside `(0, T0)` and repeats (to 1e-12·T0) are ignored.
    pub breakpoints: Vec<f64>,
}

impl SampleLayout {
    /// `steps` steps of `sub` sub-samples, no breakpoint (a reference smooth everywhere).
    pub fn uniform(steps: usize, sub: usize) -> SampleLayout {
        SampleLayout {
            steps,
            sub,
            breakpoints: Vec::new(),
        }
    }
}

/// One smooth piece of the reference: inside one DP step, between two consecutive step
/// boundaries or breakpoints, sampled at `cells + 1` points uniform in τ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// The DP step it lies in.
    pub step: usize,
    /// Start, s.
    pub lo: f64,
    /// End, s.
    pub hi: f64,
    /// Index of its first sample; its samples are `first..=first + cells`.
    pub first: usize,
    /// Sample intervals (≥ 1).
    pub cells: usize,
}

/// Path-projected coefficients sampled piecewise: every DP step is split at the breakpoints
/// inside it into smooth [`Piece`]s, each sampled uniformly with its own end samples. At a
/// breakpoint the two pieces' end samples are its one-sided limits (taken `1e-9·T0` inside
/// each piece), so no interpolation between samples crosses a breakpoint.
#[derive(Debug, Clone)]
pub struct PathSamples {
    /// Duration of the time-optimal reference, s.
    pub t0: f64,
    /// Number of joints.
    pub dof: usize,
    /// DP steps N_τ.
    pub steps: usize,
    /// The pieces, increasing in τ, covering `[0, T0]`.
    pub pieces: Vec<Piece>,
    /// First piece of each step; `N_τ + 1` entries, the last `pieces.len()`.
    pub step_start: Vec<usize>,
    /// τ each sample was evaluated at, s (one-sided samples lie just inside their piece).
    pub tau: Vec<f64>,
    /// Rows, sample-major: `rows[s * dof + i]` is joint i at sample s.
    pub rows: Vec<JointRow>,
    /// Motor constants per joint.
    pub drives: Vec<JointDrive>,
    /// Limits per joint.
    pub bounds: Vec<JointBounds>,
}

/// How far inside its piece a one-sided sample is taken, relative to T0 (at most a quarter of
/// the piece).
const SIDE: f64 = 1e-9;

/// One end of a piece: its τ, and whether it is a breakpoint (sampled one-sidedly).
#[derive(Debug, Clone, Copy)]
struct End {
    tau: f64,
    is_break: bool,
}

/// The pieces of `layout` on `[0, t0]` as (step, start, end): per step, its boundaries and the
/// breakpoints inside it.
fn piece_ends(t0: f64, layout: &SampleLayout) -> Vec<(usize, End, End)> {
    let steps = layout.steps;
    let delta = t0 / steps as f64;
    let tol = 1e-12 * t0;
    let node = |k: usize| t0 * k as f64 / steps as f64;
    let mut flagged = vec![false; steps + 1];
    let mut inner: Vec<f64> = Vec::new();
    for &b in &layout.breakpoints {
        if !(b.is_finite() && b > tol && b < t0 - tol) {
            continue;
        }
        let k = ((b / delta).round() as usize).min(steps);
        if (b - node(k)).abs() <= tol {
            flagged[k] = true;
        } else {
            inner.push(b);
        }
    }
    inner.sort_by(f64::total_cmp);
    inner.dedup_by(|a, b| (*a - *b).abs() <= tol);
    let mut out = Vec::with_capacity(steps + inner.len());
    let mut next = 0;
    for k in 0..steps {
        let hi = node(k + 1);
        let mut from = End {
            tau: node(k),
            is_break: flagged[k],
        };
        while let Some(&b) = inner.get(next)
            && b < hi - tol
        {
            next += 1;
            if b > from.tau + tol {
                let to = End {
                    tau: b,
                    is_break: true,
                };
                out.push((k, from, to));
                from = to;
            }
        }
        let to = End {
            tau: hi,
            is_break: flagged[k + 1],
        };
        out.push((k, from, to));
    }
    out
}

impl PathSamples {
    /// Samples `[0, t0]` piecewise by `layout` (`steps` ≥ 1, `sub` ≥ 1); `row(tau, rows)` fills
    /// one row per joint.
    pub fn from_fn<E>(
        t0: f64,
        layout: &SampleLayout,
        drives: Vec<JointDrive>,
        bounds: Vec<JointBounds>,
        mut row: impl FnMut(f64, &mut [JointRow]) -> Result<(), E>,
    ) -> Result<PathSamples, E>
    where
        E: From<SampleError>,
    {
        if !(t0.is_finite() && t0 > 0.0) {
            return Err(SampleError::BadDuration(t0).into());
        }
        let dof = drives.len();
        if dof == 0 || bounds.len() != dof {
            return Err(SampleError::BadJoints {
                drives: drives.len(),
                bounds: bounds.len(),
            }
            .into());
        }
        let layout = SampleLayout {
            steps: layout.steps.max(1),
            sub: layout.sub.max(1),
            breakpoints: layout.breakpoints.clone(),
        };
        let cell = t0 / (layout.steps * layout.sub) as f64;
        let mut pieces = Vec::new();
        let mut step_start = Vec::with_capacity(layout.steps + 1);
        let mut taus = Vec::new();
        for (step, from, to) in piece_ends(t0, &layout) {
            let (lo, hi) = (from.tau, to.tau);
            if step_start.len() <= step {
                step_start.push(pieces.len());
            }
            let len = hi - lo;
            let cells = ((len / cell - 1e-9).ceil() as usize).max(1);
            let eps = (SIDE * t0).min(0.25 * len);
            pieces.push(Piece {
                step,
                lo,
                hi,
                first: taus.len(),
                cells,
            });
            for c in 0..=cells {
                let tau = match c {
                    0 if from.is_break => lo + eps,
                    0 => lo,
                    _ if c == cells && to.is_break => hi - eps,
                    _ if c == cells => hi,
                    _ => lo + len * c as f64 / cells as f64,
                };
                taus.push(tau);
            }
        }
        step_start.push(pieces.len());
        let mut rows = vec![JointRow::default(); taus.len() * dof];
        for (&tau, chunk) in taus.iter().zip(rows.chunks_mut(dof)) {
            row(tau, chunk)?;
            for (i, r) in chunk.iter().enumerate() {
                let ok = [r.a, r.b, r.c, r.d, r.dq, r.ddq]
                    .iter()
                    .all(|v| v.is_finite());
                if !ok {
                    return Err(SampleError::NotFinite { tau, joint: i }.into());
                }
            }
        }
        Ok(PathSamples {
            t0,
            dof,
            steps: layout.steps,
            pieces,
            step_start,
            tau: taus,
            rows,
            drives,
            bounds,
        })
    }

    /// Whether pieces, step starts, rows and joint data fit together, as
    /// [`from_fn`](Self::from_fn) builds them (the fields are public).
    pub fn is_consistent(&self) -> bool {
        let n = self.n();
        let pieces_ok = self
            .pieces
            .iter()
            .all(|p| p.cells >= 1 && p.first + p.cells < n && p.hi > p.lo && p.step < self.steps);
        self.rows.len() == n * self.dof
            && self.drives.len() == self.dof
            && self.bounds.len() == self.dof
            && self.step_start.len() == self.steps + 1
            && self.step_start.first() == Some(&0)
            && self.step_start.last() == Some(&self.pieces.len())
            && self.step_start.windows(2).all(|w| w[0] < w[1])
            && pieces_ok
    }

    /// Number of samples.
    pub fn n(&self) -> usize {
        self.tau.len()
    }

    /// The rows of sample `s`.
    pub fn sample(&self, s: usize) -> &[JointRow] {
        &self.rows[s * self.dof..(s + 1) * self.dof]
    }

    /// The pieces of step `k`.
    pub fn step_pieces(&self, k: usize) -> &[Piece] {
        match (self.step_start.get(k), self.step_start.get(k + 1)) {
            (Some(&a), Some(&b)) => &self.pieces[a..b],
            _ => &[],
        }
    }

    /// The sample at step boundary `k` (0..=N_τ): the first of step k, the last one for N_τ.
    pub fn node_sample(&self, k: usize) -> usize {
        match self.step_pieces(k).first() {
            Some(p) => p.first,
            None => self.n().saturating_sub(1),
        }
    }

    /// Limits widened to what the reference itself uses at ν = 1, u = 0: the reference is
    /// time-optimal by definition (an imported CSV or a spline between TOPP-RA grid points may
    /// exceed a limit by a hair), and the DP must at least be able to follow it.
    pub fn effective_bounds(&self) -> Vec<JointBounds> {
        widened(
            self.bounds.clone(),
            (0..self.n()).flat_map(|s| self.sample(s)),
        )
    }
}

/// `bounds` (one per joint) widened to what `rows` (joint-major per sample, as in
/// [`PathSamples::rows`]) use at ν = 1, u = 0, i.e. along the reference itself.
pub(crate) fn widened<'a>(
    mut bounds: Vec<JointBounds>,
    rows: impl IntoIterator<Item = &'a JointRow>,
) -> Vec<JointBounds> {
    let dof = bounds.len().max(1);
    let widen = |lim: &mut f64, v: f64| {
        let v = v.abs() * (1.0 + 1e-9) + 1e-12;
        if v > *lim {
            *lim = v;
        }
    };
    for (k, r) in rows.into_iter().enumerate() {
        if let Some(b) = bounds.get_mut(k % dof) {
            widen(&mut b.velocity, r.dq);
            widen(&mut b.acceleration, r.ddq);
            widen(&mut b.torque, r.b + r.c + r.d);
        }
    }
    bounds
}

/// Motor constants of a robot in the DP's form.
pub fn joint_drives(robot: &RobotModel) -> Vec<JointDrive> {
    robot
        .joints
        .iter()
        .map(|j| {
            let d = &j.drive;
            JointDrive::from_motor(d.resistance, d.torque_constant, d.back_emf, d.gear)
        })
        .collect()
}

/// Scratch of [`project_rows`]: RNEA data and joint buffers, built once per robot.
pub struct RowScratch {
    data: dynamics::Data,
    pc: dynamics::PathCoefficients,
    q: Vec<f64>,
    dq: Vec<f64>,
    ddq: Vec<f64>,
}

impl RowScratch {
    /// Scratch for `robot`.
    pub fn new(robot: &RobotModel) -> RowScratch {
        let dof = robot.dof();
        RowScratch {
            data: dynamics::Data::new(robot),
            pc: dynamics::PathCoefficients::new(dof),
            q: vec![0.0; dof],
            dq: vec![0.0; dof],
            ddq: vec![0.0; dof],
        }
    }
}

/// The path-projected rows of eq. (5) of `reference` on `robot` at `tau` (three RNEA passes),
/// one per joint into `rows`; the one place the DP and the exact solver take them from.
pub fn project_rows(
    robot: &RobotModel,
    reference: &Reference,
    tau: f64,
    w: &mut RowScratch,
    rows: &mut [JointRow],
) {
    reference.eval(tau, &mut w.q, &mut w.dq, &mut w.ddq);
    dynamics::project(robot, &mut w.data, &w.q, &w.dq, &w.ddq, &mut w.pc);
    let at_end = tau >= reference.t0;
    for (i, r) in rows.iter_mut().enumerate() {
        // Coulomb friction acts as soon as the joint moves. At the path's rest ends
        // (q' = 0) take the direction it moves in next to them (q'' at the start, −q''
        // at the end), not sign(0) = 0: otherwise the coefficients interpolated over
        // the first and last sub-step carry less friction than the moving robot has,
        // and at long durations the optimum creeps there (puma.reach at 4.75·T0: 3.7 %
        // below the energy recomputed from its own trajectory).
        let (dq, ddq) = (w.dq[i], w.ddq[i]);
        let coulomb = if dq == 0.0 {
            let dir = if at_end { -ddq } else { ddq };
            let f = robot.joints.get(i).map_or(0.0, |j| j.coulomb);
            if dir > 0.0 {
                f
            } else if dir < 0.0 {
                -f
            } else {
                0.0
            }
        } else {
            w.pc.coulomb[i]
        };
        *r = JointRow {
            a: w.pc.a[i],
            b: w.pc.b[i],
            c: w.pc.c[i],
            d: w.pc.g[i] + coulomb,
            dq,
            ddq,
        };
    }
}

/// Path-projected samples of `reference` on `robot` for `steps` DP steps of `sub` sub-samples,
/// split at the reference's breakpoints ([`Reference::breakpoints`], one-sided samples at
/// each); inverse dynamics (three RNEA passes) once per sample.
pub fn path_samples(
    robot: &RobotModel,
    reference: &Reference,
    steps: usize,
    sub: usize,
) -> Result<PathSamples, SampleError> {
    let mut w = RowScratch::new(robot);
    let layout = SampleLayout {
        steps,
        sub,
        breakpoints: reference.breakpoints(),
    };
    PathSamples::from_fn(
        reference.t0,
        &layout,
        joint_drives(robot),
        robot.joint_bounds(),
        |tau, rows: &mut [JointRow]| -> Result<(), SampleError> {
            project_rows(robot, reference, tau, &mut w, rows);
            Ok(())
        },
    )
}
