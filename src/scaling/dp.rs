//! The forward dynamic program of paper section II (eq. 15–16) on a (t, ν) grid.
//!
//! In: [`PathSamples`] (path-projected coefficients on the smooth pieces of every τ step), a
//! [`DpGrid`] and a [`Regeneration`] model. Out: the least energy `E*(t_f)` for every `t_f` on the grid
//! `T0 + i·dt`, `i = 0..N_t`, `dt = (stretch − 1)·T0 / (N_t − 1)`, from one forward run
//! ([`forward`]), and the optimal ν profile at any `t_f` in range ([`trace_nu`]). One model is
//! one run; the refinement runs near T0 ([`DpGrid::refine`]) are further models on the same
//! samples, combined by [`super::OperationScaling`].
//!
//! Discretisation (see `docs/scaling.md`):
//! - τ steps of uniform length Δ = T0/N_τ; ν = dτ/dt on the grid `ν_j = j/(N_ν − 1)` (0 and 1
//!   included; the refinement runs grade it towards 1: [`NU_GRADING`]); u = d²τ/dt² constant within a step, so a step from ν_k to ν_k+1 lasts
//!   `h = 2Δ/(ν_k + ν_k+1)` (eq. 13–15) and `u = (ν_k+1 − ν_k)/h`.
//! - Time is stored as *lateness* `t − kΔ ≥ 0` after step k, on N_t points spaced dt. Lateness
//!   only grows (ν ≤ 1 gives h ≥ Δ), so the grid's top is exact truncation, and the time-optimal
//!   path (ν ≡ 1) lies on grid point 0 at every step without interpolation.
//! - Each row also keeps its exact least reachable lateness and the value there (its reach
//!   edge, `Edge`); between the edge and the first reachable grid point the row is
//!   interpolated from the edge instead of being unreachable, so paths with ν just below 1 do
//!   not lose up to one dt per step. O(1) work per transition, outside the inner loop.
//! - The transition cost `V_k(ν_k, ν_k+1)` is evaluated once per (k, ν_k, ν_k+1) — the paper's
//!   time invariance — and added to `J_k` interpolated linearly in t at a fixed fractional offset,
//!   the same for every t: the inner loop is a fused shifted axpy + min over contiguous slices.
//! - ν is free at both ends (q0 is at rest there). The first step is exact: for each lateness
//!   grid point and ν_1 the start ν_0 = 2Δ/t_1 − ν_1 is solved for, not interpolated. ν_N = 0
//!   is on the grid, so stopping at the end needs no special case.
//! - Energy per step (eq. 8 over one step): the breakpoints of the reference inside the step
//!   (TOPP-RA grid, spline knots, joint reversals, CSV samples) split it into smooth pieces; the
//!   time at which the exact τ(t) of constant u reaches each piece's end has a closed form, and
//!   each piece is integrated by Gauss–Legendre in time (2 to 4 nodes by its length), with the
//!   coefficients interpolated linearly between the piece's own samples (never across a
//!   breakpoint). There is no 1/ν singularity in time, so ν = 0 at either end of a step is fine;
//!   only ν_k = ν_k+1 = 0 (an infinite stop) is excluded. The costs of a step's transitions into
//!   one ν row are evaluated together, 8 at a time, so the quadrature vectorises.
//! - ν ≤ 1 by the grid; joint velocity, acceleration and torque limits are enforced at both ends
//!   of every transition with that transition's u.

use super::projected::{JointBounds, JointDrive, JointRow, PathSamples};
use crate::model::{DpGrid, Regeneration};

mod arc;
mod linear;

use arc::ArcStep;
pub use arc::SUBSTEPS as ARC_SUBSTEPS;
pub use linear::Linear;

use super::quad::{GL2, GL3, GL4};

/// Cost of an unreachable state; finite so that the inner loop never meets `inf − inf`.
pub(crate) const BIG: Cost = 1e30;
/// Costs at or above this are unreachable (`f · BIG` for any fractional weight f ≥ 1e-5).
pub(crate) const UNREACHABLE: Cost = 1e25;
/// Storage type of the value function J. `f32` halves the memory traffic and doubles the SIMD
/// width of the inner loop; its 6e-8 relative precision is far below the grid's error (step
/// costs are computed in `f64`).
pub(crate) type Cost = f32;
const BIG64: f64 = BIG as f64;
const UNREACHABLE64: f64 = UNREACHABLE as f64;

/// Sub-samples per τ step used for the transition cost: no sample interval is longer than
/// Δ/`DEFAULT_SUB` (the coefficients are interpolated linearly between the samples of a piece).
pub const DEFAULT_SUB: usize = 8;

/// A parameter of the DP grid (or of the model built on it), as named in error messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GridParameter {
    /// `N_τ`, steps along τ.
    NTau,
    /// `N_ν`, grid points along ν.
    NNu,
    /// `N_t`, grid points along t.
    NT,
    /// The longest execution time as a multiple of T0.
    Stretch,
    /// The number of refinement runs.
    Refine,
    /// The grading of the ν grid.
    NuGrading,
    /// Virtual rows per ν gap ([`DpModel::new`]).
    FracRows,
}

impl std::fmt::Display for GridParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            GridParameter::NTau => "N_tau",
            GridParameter::NNu => "N_nu",
            GridParameter::NT => "N_t",
            GridParameter::Stretch => "stretch",
            GridParameter::Refine => "refine",
            GridParameter::NuGrading => "the nu grading",
            GridParameter::FracRows => "fractional rows per gap",
        })
    }
}

/// The values a grid parameter may take: `min..=max`, or `(min, max]` when `min_exclusive`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Allowed {
    /// Lower bound.
    pub min: f64,
    /// Upper bound (included).
    pub max: f64,
    /// Whether `min` itself is excluded.
    pub min_exclusive: bool,
}

impl Allowed {
    /// `min..=max`.
    pub const fn between(min: f64, max: f64) -> Allowed {
        Allowed {
            min,
            max,
            min_exclusive: false,
        }
    }

    /// Whether `value` lies in the range (NaN never does).
    pub fn contains(&self, value: f64) -> bool {
        let above = if self.min_exclusive {
            value > self.min
        } else {
            value >= self.min
        };
        above && value <= self.max
    }
}

impl std::fmt::Display for Allowed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.min_exclusive {
            write!(f, "greater than {} (and at most {})", self.min, self.max)
        } else {
            write!(f, "between {} and {}", self.min, self.max)
        }
    }
}

/// Why the DP cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DpError {
    /// A grid parameter out of its range.
    #[error("invalid DP grid: {parameter} must be {allowed}, got {value}")]
    BadGrid {
        /// Which parameter.
        parameter: GridParameter,
        /// Its value.
        value: f64,
        /// The values it may take.
        allowed: Allowed,
    },
    /// The grid is too large to run: `N_τ · N_ν² · N_t` over [`MAX_WORK`].
    #[error("invalid DP grid: N_tau * N_nu^2 * N_t is too large ({work:e}, at most {max:e})")]
    TooLarge {
        /// `N_τ · N_ν² · N_t`.
        work: f64,
        /// [`MAX_WORK`].
        max: f64,
    },
    /// The grid needs more memory than [`MAX_MEMORY`] ([`grid_memory`]).
    #[error(
        "invalid DP grid: one run would need {:.1} GiB for its value layers, at most {:.0} GiB",
        bytes / GIB,
        max / GIB
    )]
    TooMuchMemory {
        /// [`grid_memory`], bytes.
        bytes: f64,
        /// [`MAX_MEMORY`], bytes.
        max: f64,
    },
    /// The path samples fail [`PathSamples::is_consistent`].
    #[error("invalid DP grid: path samples are inconsistent")]
    InconsistentSamples,
    /// [`trace_nu`] was given the data of a forward run that did not keep its layers.
    #[error("invalid DP grid: trace needs the layers of forward(.., keep = true)")]
    LayersNotKept,
    /// The path samples were laid out for another number of τ steps than `N_τ`.
    #[error("DP needs path samples of {expected} steps, got {found}")]
    SampleCount {
        /// Needed.
        expected: usize,
        /// Given.
        found: usize,
    },
    /// The requested duration is outside `[T0, stretch·T0]`.
    #[error("duration {duration:.4} s is outside the DP range [{min:.4}, {max:.4}] s")]
    OutOfRange {
        /// Requested duration, s.
        duration: f64,
        /// T0, s.
        min: f64,
        /// stretch·T0, s.
        max: f64,
    },
    /// No feasible trajectory reaches the requested duration on this grid.
    #[error("no feasible trajectory of duration {duration:.4} s on the DP grid")]
    Infeasible {
        /// Requested duration, s.
        duration: f64,
    },
}

/// The largest `N_τ · N_ν² · N_t` a grid may have.
pub const MAX_WORK: f64 = 1e12;

const GIB: f64 = 1024.0 * 1024.0 * 1024.0;

/// The most memory one DP run's value layers may take ([`grid_memory`]): 4 GiB, so that a run
/// on each of two cores, the traceback's layers included, fits a machine of 16 GiB.
pub const MAX_MEMORY: f64 = 4.0 * GIB;

/// Bytes of one run's value layers: the source rows (grid and virtual) and the target rows of
/// one step, and the N_τ + 1 layers a traceback keeps, each `N_t` values of 4 bytes.
pub fn grid_memory(grid: &DpGrid) -> f64 {
    let (nt, nn, ntau) = (grid.n_t as f64, grid.n_nu as f64, grid.n_tau as f64);
    let rows = (nn - 1.0) * DEFAULT_FRAC_ROWS as f64 + 1.0 + nn * (ntau + 1.0);
    4.0 * nt * rows
}

/// The ranges of the grid parameters, in the order [`DpModel::check_grid`] checks them.
const GRID_RANGES: [(GridParameter, Allowed); 6] = [
    (GridParameter::NTau, Allowed::between(1.0, 100_000.0)),
    (GridParameter::NNu, Allowed::between(2.0, 10_000.0)),
    (GridParameter::NT, Allowed::between(2.0, 1_000_000.0)),
    (
        GridParameter::Stretch,
        Allowed {
            min: 1.0,
            max: 1000.0,
            min_exclusive: true,
        },
    ),
    (GridParameter::Refine, Allowed::between(0.0, 8.0)),
    (GridParameter::NuGrading, Allowed::between(1.0, 4.0)),
];

/// Checks one parameter against its range.
fn check_parameter(parameter: GridParameter, value: f64, allowed: Allowed) -> Result<(), DpError> {
    if allowed.contains(value) {
        Ok(())
    } else {
        Err(DpError::BadGrid {
            parameter,
            value,
            allowed,
        })
    }
}

/// One (ν_k, ν_k+1) pair: step duration and τ̈; the same for every k.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Geometry {
    /// Step duration h, s (eq. 13).
    pub h: f64,
    /// τ̈ within the step, 1/s.
    pub u: f64,
    /// ν at the start and the end of the step.
    nu0: f64,
    nu1: f64,
}

impl Geometry {
    /// The pair over a step of length `delta` in τ; `None` when both ν are zero (an infinite
    /// stop).
    pub(crate) fn new(delta: f64, nu0: f64, nu1: f64) -> Option<Geometry> {
        let s = nu0 + nu1;
        if s <= 0.0 {
            return None;
        }
        let h = 2.0 * delta / s; // eq. (13) with u constant
        Some(Geometry {
            h,
            u: (nu1 - nu0) / h,
            nu0,
            nu1,
        })
    }
}

/// Pairs whose step costs are evaluated together ([`DpModel::costs`]).
const LANES: usize = 8;

/// Up to `L` pairs in structure-of-arrays form; unused lanes repeat the first pair.
struct Lanes<const L: usize> {
    nu0: [f64; L],
    nu1: [f64; L],
    u: [f64; L],
    h: [f64; L],
}

impl<const L: usize> Lanes<L> {
    /// The first `L` pairs of `pairs` (an empty slice gives lanes at ν ≡ 1).
    fn new(pairs: &[Geometry]) -> Lanes<L> {
        let first = pairs.first().copied().unwrap_or(Geometry {
            h: 1.0,
            u: 0.0,
            nu0: 1.0,
            nu1: 1.0,
        });
        let mut l = Lanes {
            nu0: [first.nu0; L],
            nu1: [first.nu1; L],
            u: [first.u; L],
            h: [first.h; L],
        };
        for (i, g) in pairs.iter().take(L).enumerate() {
            (l.nu0[i], l.nu1[i], l.u[i], l.h[i]) = (g.nu0, g.nu1, g.u, g.h);
        }
        l
    }

    /// Per lane, the time after the step's start at which τ(t) − τ_k = ν_k t + u t²/2 reaches
    /// the fraction `phi` of the step: `2φΔ / (ν_k + √((1 − φ) ν_k² + φ ν_k+1²))`, the root
    /// without cancellation (ν² at φ is `ν_k² + 2uφΔ`, a convex combination of the ends' ν²).
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // lane loops: one index into several arrays
    fn time_at(&self, phi: f64, delta: f64) -> [f64; L] {
        let mut t = [0.0; L];
        for i in 0..L {
            let (a, b) = (self.nu0[i], self.nu1[i]);
            // > 0 for φ > 0 unless both ν are 0 (no such pair exists).
            let den = a + ((1.0 - phi) * a * a + phi * b * b).sqrt();
            t[i] = 2.0 * phi * delta / den;
        }
        t
    }
}

/// One smooth piece of a step as the quadrature sees it, in fractions φ of the step's τ range.
#[derive(Debug, Clone, Copy)]
struct Span {
    /// Start, φ ∈ [0, 1).
    lo: f64,
    /// End, φ ∈ (lo, 1]; exactly 1 for the step's last piece.
    hi: f64,
    /// Sample intervals per unit φ: `cells / (hi − lo)`.
    scale: f64,
    /// Index of the piece's first sample interval in the cell tables.
    cell: u32,
    /// Sample intervals (≥ 1).
    cells: u32,
    /// Gauss–Legendre nodes on it, 2..=[`super::quad::MAX_NODES`].
    nq: u8,
}

impl Span {
    /// Gauss–Legendre nodes for a piece spanning the fraction `len` of its step in τ. In time
    /// it spans at most √len of the step (reached when ν = 0 at one of its ends): 2 nodes
    /// where that is at most 1/4, 3 where at most 1/2, 4 (a whole step's) beyond. Within a
    /// sample interval the integrand is a polynomial in t (degree 6 under `full`, 8 per joint
    /// under `none`; 4 nodes are exact to degree 7), clipped at 0 under `bus` and `none`; short
    /// pieces make its high-order terms small.
    fn nodes(len: f64) -> u8 {
        if len <= 1.0 / 16.0 {
            2
        } else if len <= 0.25 {
            3
        } else {
            4
        }
    }
}

/// A (ν_j → ν_l) transition, precomputed once for all steps.
#[derive(Debug, Clone, Copy)]
struct Pair {
    geo: Geometry,
    /// Lateness added, in grid units: whole part.
    shift: usize,
    /// Lateness added, fractional part in [0, 1).
    frac: f64,
}

/// The read-only DP model of one operation: grids, coefficient tables, pair geometry.
#[derive(Debug, Clone)]
pub struct DpModel {
    /// Grid sizes and stretch.
    pub grid: DpGrid,
    /// Regeneration model of the energy.
    pub regen: Regeneration,
    /// Duration of the time-optimal reference, s.
    pub t0: f64,
    /// τ step Δ = T0/N_τ, s.
    pub delta: f64,
    /// Lateness (and t_f) grid spacing, s.
    pub dt: f64,
    /// The ν grid, increasing, `nu[0] = 0`, `nu[N_ν−1] = 1`.
    pub nu: Vec<f64>,
    dof: usize,
    /// The smooth pieces of every step, step-major.
    spans: Vec<Span>,
    /// First span of each step; `N_τ + 1` entries.
    step_spans: Vec<u32>,
    /// Per sample interval ("cell") of every piece: 9 summed power-polynomial coefficients and
    /// their slopes over the cell (Full, Bus).
    poly: Vec<[f64; 18]>,
    /// Per cell and joint: a, b, c, d, dq and their slopes (None).
    joint: Vec<[f64; 10]>,
    drives: Vec<JointDrive>,
    bounds: Vec<JointBounds>,
    /// Rows at the step boundaries (nodes 0..=N_τ), for the limit checks.
    node_rows: Vec<JointRow>,
    /// Fractional rows per ν gap (1 = sources on grid points only, as in the paper).
    pub frac_rows: usize,
    /// ν of every virtual row r = 0..R: grid point j is row `j · frac_rows`, the rows between
    /// are linear interpolations of the value function in ν.
    pub vnu: Vec<f64>,
    /// Admissible u interval per (node, virtual row), from all joint limits.
    uint: Vec<(f64, f64)>,
    /// Per step and joint, which limits can bind inside the step (bits: velocity 1,
    /// acceleration 2, torque 4): [`DpModel::inside_masks`].
    inside: Vec<u8>,
    /// Sources of each target grid point l: `sources[l]` lists (virtual row, transition).
    sources: Vec<Vec<(usize, Pair)>>,
    /// Cost of every transition of `sources` per step, J (`INFINITY` where it breaks a limit):
    /// `step_costs[cost_start[k · N_ν + l] + i]` for source i of row l; none for step 0.
    step_costs: Vec<f64>,
    cost_start: Vec<u32>,
    /// The path samples, for the limit checks of arcs built by the traceback.
    samples: std::sync::Arc<PathSamples>,
    /// Linear scaling on the same quadrature ([`linear`]).
    linear: Linear,
    /// Singular-arc transitions ([`arc`]), step-major then target row.
    arcs: Vec<ArcStep>,
    /// First arc of each (k, l): `arc_start[k · N_ν + l]`; `N_τ · N_ν + 1` entries.
    arc_start: Vec<u32>,
}

/// Scratch of [`forward`]: two cost layers, reach indices, optionally every layer.
#[derive(Debug, Clone, Default)]
pub struct DpData {
    /// J_k on every virtual row (R × N_t).
    prev: Vec<Cost>,
    /// J_k+1 on the grid rows (N_ν × N_t).
    next: Vec<Cost>,
    lo: Vec<usize>,
    /// Reach edge of every virtual row of `prev`.
    edge: Vec<Edge>,
    /// Reach edges of the grid rows of `next` (finished layer).
    grid_edge: Vec<Edge>,
    /// Layers J_1..J_N, each `N_ν × N_t`, when kept for tracing.
    layers: Vec<Cost>,
    /// Reach edges of the grid rows of every kept layer (`N_ν` per layer).
    layer_edges: Vec<Edge>,
    kept: bool,
    /// The transitions into one target row whose costs are evaluated together: their index
    /// (source, or lateness point in the first step), pair and cost. Capacity for the largest
    /// batch, so filling them allocates nothing.
    batch_idx: Vec<u32>,
    batch_geo: Vec<Geometry>,
    batch_cost: Vec<f64>,
}

/// The exact reach boundary of one row of a layer: the least reachable lateness `pos` (grid
/// units, in `(lo − 1, lo]`), the value there, and the first reachable grid index `lo`.
/// Between `pos` and `lo` the row is interpolated linearly from `(pos, val)` to `(lo, J[lo])`
/// instead of being unreachable (see `docs/scaling.md`, "Reach edge").
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Edge {
    /// First reachable grid index (`N_t` if none).
    lo: usize,
    /// Least reachable lateness, grid units.
    pos: f64,
    /// Value at `pos`, J.
    val: f64,
}

impl Edge {
    const NONE: Edge = Edge {
        lo: usize::MAX,
        pos: f64::INFINITY,
        val: BIG64,
    };

    /// A grid row's edge from its candidate `cand` (exact least lateness and value).
    fn finish(row: &[Cost], cand: Edge) -> Edge {
        let nt = row.len();
        let lo = row.iter().position(|&v| v < UNREACHABLE).unwrap_or(nt);
        let at = |i: usize| row.get(i).map_or(BIG64, |&v| v as f64);
        Self::sanitize(lo, nt, at(lo), at(lo + 1), cand)
    }

    /// The candidate where it lies strictly inside `(lo − 1, lo)` and is reachable, the grid
    /// point `lo` (value `y_lo`) otherwise: no gain, never optimistic. The row must also be
    /// reachable at `lo + 1` (value `y_next`): only then is it reachable on the whole interval
    /// from its edge to `lo + 1`, which is what a transition out of the edge reads (a row
    /// reachable at isolated points, e.g. ν = 1 after a limit-bound start, has no edge at all:
    /// `val` is then unreachable and the row gives no edge candidate).
    fn sanitize(lo: usize, nt: usize, y_lo: f64, y_next: f64, cand: Edge) -> Edge {
        if lo >= nt {
            return Edge {
                lo: nt,
                ..Edge::NONE
            };
        }
        let tail = lo + 1 >= nt || y_next < UNREACHABLE64;
        let ok = tail
            && cand.val < UNREACHABLE64
            && cand.pos > lo as f64 - 1.0 + 1e-9
            && cand.pos < lo as f64 - 1e-9;
        if ok {
            Edge { lo, ..cand }
        } else {
            Edge {
                lo,
                pos: lo as f64,
                val: if tail { y_lo } else { BIG64 },
            }
        }
    }

    /// Edge of the virtual row `(1 − w)·a + w·b` between grid rows with edges `ea`, `eb`.
    fn virtual_row(a: &[Cost], b: &[Cost], w: Cost, ea: &Edge, eb: &Edge) -> Edge {
        let nt = a.len();
        let lo = ea.lo.max(eb.lo);
        if lo >= nt {
            return Edge {
                lo: nt,
                ..Edge::NONE
            };
        }
        let pos = ea.pos.max(eb.pos);
        let va = eval_row(|i| a[i] as f64, nt, ea, pos);
        let vb = eval_row(|i| b[i] as f64, nt, eb, pos);
        let val = if va < UNREACHABLE64 && vb < UNREACHABLE64 {
            (1.0 - w as f64) * va + w as f64 * vb
        } else {
            BIG64
        };
        let at = |i: usize| {
            if i < nt {
                ((1.0 - w) * a[i] + w * b[i]) as f64
            } else {
                BIG64
            }
        };
        Self::sanitize(lo, nt, at(lo), at(lo + 1), Edge { lo, pos, val })
    }
}

/// Value of a row at lateness `pos` (grid units) given its value accessor and its edge: linear
/// interpolation between grid points from `lo` on, between the edge and `lo` below it,
/// unreachable below the edge.
#[inline]
fn eval_row(at: impl Fn(usize) -> f64, nt: usize, e: &Edge, pos: f64) -> f64 {
    if e.lo >= nt || pos > (nt - 1) as f64 + 1e-9 || pos < e.pos - 1e-9 {
        return BIG64;
    }
    let lo = e.lo as f64;
    if pos < lo - 1e-9 {
        let span = lo - e.pos;
        let th = ((pos - e.pos) / span).clamp(0.0, 1.0);
        let y = at(e.lo);
        return if y < UNREACHABLE64 {
            e.val + th * (y - e.val)
        } else {
            BIG64
        };
    }
    let pos = pos.clamp(lo, (nt - 1) as f64);
    let i0 = pos.floor() as usize;
    let f = pos - i0 as f64;
    if f < 1e-9 || i0 + 1 >= nt {
        let v = at(i0.min(nt - 1));
        return if v < UNREACHABLE64 { v } else { BIG64 };
    }
    let (x, y) = (at(i0), at(i0 + 1));
    if x >= UNREACHABLE64 || y >= UNREACHABLE64 {
        return BIG64;
    }
    (1.0 - f) * x + f * y
}

impl DpData {
    /// Scratch sized for `model`.
    pub fn new(model: &DpModel) -> DpData {
        let n = model.nu.len() * model.grid.n_t;
        let r = model.vnu.len() * model.grid.n_t;
        let m = model.batch_size();
        DpData {
            prev: vec![BIG; r],
            next: vec![BIG; n],
            lo: vec![0; model.vnu.len()],
            edge: vec![Edge::NONE; model.vnu.len()],
            grid_edge: vec![Edge::NONE; model.nu.len()],
            layers: Vec::new(),
            layer_edges: Vec::new(),
            kept: false,
            batch_idx: Vec::with_capacity(m),
            batch_geo: Vec::with_capacity(m),
            batch_cost: Vec::with_capacity(m),
        }
    }

    /// Empties the batch.
    fn clear_batch(&mut self) {
        self.batch_idx.clear();
        self.batch_geo.clear();
    }

    /// Adds transition `idx` with pair `g` to the batch.
    fn push_batch(&mut self, idx: usize, g: Geometry) {
        self.batch_idx.push(idx as u32);
        self.batch_geo.push(g);
    }

    /// Evaluates the costs of step k of the batched transitions into `batch_cost`.
    fn run_batch(&mut self, model: &DpModel, k: usize) {
        self.batch_cost.clear();
        self.batch_cost.resize(self.batch_geo.len(), 0.0);
        model.costs(k, &self.batch_geo, &mut self.batch_cost);
    }
}

/// Admissible u at one τ node with velocity `nu`, from every joint's limits; empty if lo > hi.
fn u_interval(rows: &[JointRow], bounds: &[JointBounds], nu: f64) -> (f64, f64) {
    const EMPTY: (f64, f64) = (1.0, -1.0);
    let mut lo = f64::NEG_INFINITY;
    let mut hi = f64::INFINITY;
    // |k u + rest| <= lim  →  u in an interval.
    let mut clip = |k: f64, rest: f64, lim: f64| -> bool {
        if lim.is_infinite() {
            return true;
        }
        if k == 0.0 {
            return rest.abs() <= lim;
        }
        let u1 = (-lim - rest) / k;
        let u2 = (lim - rest) / k;
        lo = lo.max(u1.min(u2));
        hi = hi.min(u1.max(u2));
        true
    };
    for (r, b) in rows.iter().zip(bounds) {
        if (r.dq * nu).abs() > b.velocity {
            return EMPTY;
        }
        // eq. (4): q̈ = q0' u + q0'' ν²
        if !clip(r.dq, r.ddq * nu * nu, b.acceleration) {
            return EMPTY;
        }
        // eq. (5)
        if !clip(r.a, (r.b * nu + r.c) * nu + r.d, b.torque) {
            return EMPTY;
        }
    }
    (lo, hi)
}

/// Whether `u` keeps joint row `r`'s limits at velocity `nu`: the same test as
/// `admits(u_interval(..), u)` for one joint (with its slack), without the divisions.
#[inline]
fn admits_row(r: &JointRow, b: &JointBounds, nu: f64, u: f64) -> bool {
    let slack = 1e-9 * (1.0 + u.abs());
    let within = |k: f64, rest: f64, lim: f64| {
        lim.is_infinite()
            || (k * u + rest).abs() <= lim + if k == 0.0 { 0.0 } else { slack * k.abs() }
    };
    (r.dq * nu).abs() <= b.velocity
        && within(r.dq, r.ddq * nu * nu, b.acceleration)
        && within(r.a, (r.b * nu + r.c) * nu + r.d, b.torque)
}

/// One joint's limits among those in a mask (bits: velocity 1, acceleration 2, torque 4), the
/// others infinite, for [`admits_row`]'s test at β = ν² (and ν) without branches.
#[derive(Clone, Copy)]
struct InsideLimits {
    vel2: f64,
    acc: f64,
    trq: f64,
}

impl InsideLimits {
    fn new(b: &JointBounds, mask: u8) -> InsideLimits {
        let pick = |bit: u8, v: f64| if mask & bit != 0 { v } else { f64::INFINITY };
        InsideLimits {
            vel2: pick(1, b.velocity * b.velocity),
            acc: pick(2, b.acceleration),
            trq: pick(4, b.torque),
        }
    }

    /// `|q0'|² β ≤ v²`, eq. (4) and eq. (5), with [`admits_row`]'s slack.
    #[inline(always)]
    fn admit(&self, r: &JointRow, beta: f64, nu: f64, u: f64) -> bool {
        let slack = 1e-9 * (1.0 + u.abs());
        let vel = r.dq * r.dq * beta <= self.vel2;
        let acc = (r.dq * u + r.ddq * beta).abs() <= self.acc + slack * r.dq.abs();
        let trq = (r.a * u + r.b * beta + r.c * nu + r.d).abs() <= self.trq + slack * r.a.abs();
        vel & acc & trq
    }
}

/// [`admits_row`] for every joint.
#[inline]
fn admits_rows(rows: &[JointRow], bounds: &[JointBounds], nu: f64, u: f64) -> bool {
    rows.iter()
        .zip(bounds)
        .all(|(r, b)| admits_row(r, b, nu, u))
}

#[inline]
fn admits(iv: (f64, f64), u: f64) -> bool {
    let slack = 1e-9 * (1.0 + u.abs());
    u >= iv.0 - slack && u <= iv.1 + slack
}

/// The 9 coefficients of the total power `Σ_i P_i` (eq. 5, 7) as a polynomial in u and ν:
/// `[u², uν², uν, u, ν⁴, ν³, ν², ν, 1]`.
fn power_poly(rows: &[JointRow], drives: &[JointDrive]) -> [f64; 9] {
    let mut c = [0.0; 9];
    for (r, dr) in rows.iter().zip(drives) {
        let (k, e) = (dr.copper, dr.emf);
        let ep = e * r.dq;
        c[0] += k * r.a * r.a;
        c[1] += 2.0 * k * r.a * r.b;
        c[2] += 2.0 * k * r.a * r.c + ep * r.a;
        c[3] += 2.0 * k * r.a * r.d;
        c[4] += k * r.b * r.b;
        c[5] += 2.0 * k * r.b * r.c + ep * r.b;
        c[6] += k * (r.c * r.c + 2.0 * r.b * r.d) + ep * r.c;
        c[7] += 2.0 * k * r.c * r.d + ep * r.d;
        c[8] += k * r.d * r.d;
    }
    c
}

/// The total power (eq. 5, 7) from the coefficients `c` of [`power_poly`] and their slopes over
/// a cell, at fraction `w` of the cell.
#[inline]
fn power_at(c: &[f64; 18], w: f64, u: f64, nu: f64) -> f64 {
    let co = |i: usize| c[i] + w * c[9 + i];
    u * (co(0) * u + co(3) + nu * (co(2) + nu * co(1)))
        + co(8)
        + nu * (co(7) + nu * (co(6) + nu * (co(5) + nu * co(4))))
}

/// The quadrature's view of [`PathSamples`]: spans per step and per-cell coefficient tables.
struct CostTables {
    spans: Vec<Span>,
    step_spans: Vec<u32>,
    poly: Vec<[f64; 18]>,
    joint: Vec<[f64; 10]>,
}

impl CostTables {
    fn new(samples: &PathSamples, drives: &[JointDrive], delta: f64) -> CostTables {
        let n_cells: usize = samples.pieces.iter().map(|p| p.cells).sum();
        let mut t = CostTables {
            spans: Vec::with_capacity(samples.pieces.len()),
            step_spans: Vec::with_capacity(samples.steps + 1),
            poly: Vec::with_capacity(n_cells),
            joint: Vec::with_capacity(n_cells * samples.dof),
        };
        for k in 0..samples.steps {
            t.step_spans.push(t.spans.len() as u32);
            let start = k as f64 * delta;
            let pieces = samples.step_pieces(k);
            for (i, p) in pieces.iter().enumerate() {
                let lo = ((p.lo - start) / delta).clamp(0.0, 1.0);
                let hi = if i + 1 == pieces.len() {
                    1.0
                } else {
                    ((p.hi - start) / delta).clamp(lo, 1.0)
                };
                t.spans.push(Span {
                    lo,
                    hi,
                    scale: p.cells as f64 / (hi - lo).max(f64::MIN_POSITIVE),
                    cell: t.poly.len() as u32,
                    cells: p.cells as u32,
                    nq: Span::nodes(hi - lo),
                });
                for c in 0..p.cells {
                    t.push_cell(
                        samples.sample(p.first + c),
                        samples.sample(p.first + c + 1),
                        drives,
                    );
                }
            }
        }
        t.step_spans.push(t.spans.len() as u32);
        t
    }

    /// The tables of the cell between sample rows `r0` and `r1`.
    fn push_cell(&mut self, r0: &[JointRow], r1: &[JointRow], drives: &[JointDrive]) {
        let (c0, c1) = (power_poly(r0, drives), power_poly(r1, drives));
        let mut p = [0.0; 18];
        p[..9].copy_from_slice(&c0);
        for (slope, (a, b)) in p[9..].iter_mut().zip(c0.iter().zip(&c1)) {
            *slope = b - a;
        }
        self.poly.push(p);
        for (a, b) in r0.iter().zip(r1) {
            self.joint.push([
                a.a,
                a.b,
                a.c,
                a.d,
                a.dq,
                b.a - a.a,
                b.b - a.b,
                b.c - a.c,
                b.d - a.d,
                b.dq - a.dq,
            ]);
        }
    }
}

/// The ν grid: `N_ν` points from 0 to 1, increasing, `1 − (1 − j/(N_ν − 1))^grading`.
pub fn nu_grid(n: usize, grading: f64) -> Vec<f64> {
    let last = (n - 1) as f64;
    (0..n)
        .map(|j| {
            let x = j as f64 / last;
            if j + 1 == n {
                1.0
            } else if grading == 1.0 {
                x
            } else {
                1.0 - (1.0 - x).powf(grading)
            }
        })
        .collect()
}

/// Fractional rows per ν gap used by [`DpModel::new`].
pub const DEFAULT_FRAC_ROWS: usize = 4;

/// The lateness a step of duration `h` adds on a grid of spacing `dt`, in grid units: whole
/// and fractional part; a whole part of `n_t` or more lies past the grid (clamped to `n_t`).
fn lateness(h: f64, delta: f64, dt: f64, n_t: usize) -> (usize, f64) {
    let late = ((h - delta) / dt).max(0.0);
    let mut shift = late.floor();
    let mut frac = late - shift;
    if frac < 1e-9 {
        frac = 0.0;
    } else if frac > 1.0 - 1e-9 {
        frac = 0.0;
        shift += 1.0;
    }
    if shift >= n_t as f64 {
        return (n_t, 0.0);
    }
    (shift as usize, frac)
}

impl Pair {
    /// The lateness shift of a transition on a grid of spacing `dt`; `None` past the grid.
    fn new(geo: Geometry, delta: f64, dt: f64, n_t: usize) -> Option<Pair> {
        let p = Self::unbounded(geo, delta, dt, n_t);
        (p.shift < n_t).then_some(p)
    }

    /// The same, with a shift of `n_t` past the grid (such a transition reaches no grid point).
    fn unbounded(geo: Geometry, delta: f64, dt: f64, n_t: usize) -> Pair {
        let (shift, frac) = lateness(geo.h, delta, dt, n_t);
        Pair { geo, shift, frac }
    }
}

impl DpModel {
    /// Checks a grid before anything is sampled.
    pub fn check_grid(grid: &DpGrid) -> Result<(), DpError> {
        for (parameter, allowed) in GRID_RANGES {
            let value = match parameter {
                GridParameter::NTau => grid.n_tau as f64,
                GridParameter::NNu => grid.n_nu as f64,
                GridParameter::NT => grid.n_t as f64,
                GridParameter::Stretch => grid.stretch,
                GridParameter::Refine => grid.refine as f64,
                GridParameter::NuGrading => grid.nu_grading,
                GridParameter::FracRows => continue,
            };
            check_parameter(parameter, value, allowed)?;
        }
        let work = grid.n_nu as f64 * grid.n_nu as f64 * grid.n_tau as f64 * grid.n_t as f64;
        if work > MAX_WORK {
            return Err(DpError::TooLarge {
                work,
                max: MAX_WORK,
            });
        }
        let bytes = grid_memory(grid);
        if bytes > MAX_MEMORY {
            return Err(DpError::TooMuchMemory {
                bytes,
                max: MAX_MEMORY,
            });
        }
        Ok(())
    }

    /// Builds the model from samples laid out for `N_τ` steps ([`PathSamples::steps`]), with
    /// `frac_rows` virtual rows per ν gap (1 reproduces the paper's grid-to-grid transitions).
    pub fn new(
        samples: &PathSamples,
        grid: DpGrid,
        regen: Regeneration,
        frac_rows: usize,
    ) -> Result<DpModel, DpError> {
        let mut model = Self::without_transitions(samples, grid, regen, frac_rows)?;
        let n_nu = model.nu.len();
        model.inside = model.inside_masks();
        model.sources = (0..n_nu).map(|l| model.sources_of(l * frac_rows)).collect();
        (model.step_costs, model.cost_start) = model.cost_table();
        (model.arcs, model.arc_start) = model.build_arcs();
        Ok(model)
    }

    /// The model up to its transitions (the cost table and the arcs, which [`new`](Self::new)
    /// adds): grids, path tables, admissible u per node, linear scaling.
    fn without_transitions(
        samples: &PathSamples,
        grid: DpGrid,
        regen: Regeneration,
        frac_rows: usize,
    ) -> Result<DpModel, DpError> {
        Self::check_grid(&grid)?;
        check_parameter(
            GridParameter::FracRows,
            frac_rows as f64,
            Allowed::between(1.0, 64.0),
        )?;
        if samples.steps != grid.n_tau {
            return Err(DpError::SampleCount {
                expected: grid.n_tau,
                found: samples.steps,
            });
        }
        if !samples.is_consistent() {
            return Err(DpError::InconsistentSamples);
        }
        let dof = samples.dof;
        let t0 = samples.t0;
        let delta = t0 / grid.n_tau as f64;
        let dt = (grid.stretch - 1.0) * t0 / (grid.n_t - 1) as f64;
        let n_nu = grid.n_nu;
        let nu = nu_grid(n_nu, grid.nu_grading);
        let fr = frac_rows;
        let n_rows = (n_nu - 1) * fr + 1;
        let vnu: Vec<f64> = (0..n_rows)
            .map(|r| {
                let (j, w) = (r / fr, (r % fr) as f64 / fr as f64);
                if w == 0.0 {
                    nu[j]
                } else {
                    (1.0 - w) * nu[j] + w * nu[j + 1]
                }
            })
            .collect();
        let bounds = samples.effective_bounds();
        let drives = samples.drives.clone();

        let tables = CostTables::new(samples, &drives, delta);
        let mut node_rows = Vec::with_capacity((grid.n_tau + 1) * dof);
        for k in 0..=grid.n_tau {
            node_rows.extend_from_slice(samples.sample(samples.node_sample(k)));
        }
        let mut uint = Vec::with_capacity((grid.n_tau + 1) * n_rows);
        for k in 0..=grid.n_tau {
            let rows = &node_rows[k * dof..(k + 1) * dof];
            for &v in &vnu {
                uint.push(u_interval(rows, &bounds, v));
            }
        }
        let linear =
            Linear::from_tables(&tables, samples, node_rows.clone(), bounds.clone(), regen);
        let model = DpModel {
            grid,
            regen,
            t0,
            delta,
            dt,
            nu,
            dof,
            spans: tables.spans,
            step_spans: tables.step_spans,
            poly: tables.poly,
            joint: tables.joint,
            drives,
            bounds,
            node_rows,
            frac_rows: fr,
            vnu,
            uint,
            inside: Vec::new(),
            sources: Vec::new(),
            step_costs: Vec::new(),
            cost_start: Vec::new(),
            samples: std::sync::Arc::new(samples.clone()),
            linear,
            arcs: Vec::new(),
            arc_start: Vec::new(),
        };
        Ok(model)
    }

    /// The transition costs of every step k ≥ 1 into every grid row, evaluated [`LANES`] at a
    /// time ([`costs`](Self::costs)), with their offsets.
    fn cost_table(&self) -> (Vec<f64>, Vec<u32>) {
        let n_nu = self.nu.len();
        let fr = self.frac_rows;
        let mut table = Vec::new();
        let mut start = Vec::with_capacity(self.grid.n_tau * n_nu + 1);
        let (mut geo, mut idx, mut out) = (Vec::new(), Vec::new(), Vec::new());
        let mut ok = Vec::new();
        for k in 0..self.grid.n_tau {
            for l in 0..n_nu {
                start.push(table.len() as u32);
                if k == 0 {
                    continue;
                }
                let base = table.len();
                table.resize(base + self.sources[l].len(), f64::INFINITY);
                geo.clear();
                idx.clear();
                for (i, &(r, p)) in self.sources[l].iter().enumerate() {
                    if p.shift < self.grid.n_t && self.feasible_at_nodes(k, r, l * fr, p.geo.u) {
                        geo.push(p.geo);
                        idx.push(i);
                    }
                }
                self.retain_inside(k, &mut geo, &mut idx, &mut ok);
                out.resize(geo.len(), 0.0);
                self.costs(k, &geo, &mut out);
                for (&i, &c) in idx.iter().zip(&out) {
                    table[base + i] = c;
                }
            }
        }
        start.push(table.len() as u32);
        (table, start)
    }

    /// The same model on another lateness grid (`N_t`, stretch): the ν grid, the path tables,
    /// the transition costs and the arcs are reused, only the lateness shifts are recomputed.
    /// `None` if `grid` differs in anything else.
    pub fn with_lateness(&self, grid: DpGrid) -> Option<DpModel> {
        let same = grid.n_tau == self.grid.n_tau
            && grid.n_nu == self.grid.n_nu
            && grid.nu_grading == self.grid.nu_grading;
        if !same || Self::check_grid(&grid).is_err() {
            return None;
        }
        let mut m = self.clone();
        m.grid = grid;
        m.dt = (grid.stretch - 1.0) * m.t0 / (grid.n_t - 1) as f64;
        let (delta, dt, nt) = (m.delta, m.dt, grid.n_t);
        for (_, p) in m.sources.iter_mut().flatten() {
            *p = Pair::unbounded(p.geo, delta, dt, nt);
        }
        for a in &mut m.arcs {
            (a.shift, a.frac) = lateness(a.h, delta, dt, nt);
        }
        Some(m)
    }

    /// Sources of virtual row `target`: every grid row, and the fractional rows less than one
    /// ν gap away (also those whose lateness lies past the grid: the list depends on the ν grid
    /// only, so the cost table does too).
    fn sources_of(&self, target: usize) -> Vec<(usize, Pair)> {
        let fr = self.frac_rows;
        let v1 = self.vnu[target];
        let mut out = Vec::new();
        for (r, &v0) in self.vnu.iter().enumerate() {
            let on_grid = r % fr == 0;
            if !on_grid && r.abs_diff(target) >= fr {
                continue;
            }
            if let Some(g) = Geometry::new(self.delta, v0, v1) {
                out.push((r, Pair::unbounded(g, self.delta, self.dt, self.grid.n_t)));
            }
        }
        out
    }

    /// The largest batch of transitions [`forward`] evaluates together: the sources of a row, or
    /// the lateness points of the first step.
    fn batch_size(&self) -> usize {
        let m = self.sources.iter().map(Vec::len).max().unwrap_or(0);
        m.max(self.grid.n_t)
    }

    /// The t_f grid: `T0 + i·dt`, i = 0..N_t.
    pub fn durations(&self) -> Vec<f64> {
        (0..self.grid.n_t)
            .map(|i| self.t0 + i as f64 * self.dt)
            .collect()
    }

    fn rows_at_node(&self, k: usize) -> &[JointRow] {
        &self.node_rows[k * self.dof..(k + 1) * self.dof]
    }

    /// Energy of step k (τ from kΔ to (k+1)Δ) for the pair `g`, J (eq. 8 over one step).
    fn cost(&self, k: usize, g: &Geometry) -> f64 {
        self.lane_costs::<1>(k, &Lanes::new(std::slice::from_ref(g)))[0]
    }

    /// Energies of step k for every pair of `pairs` into `out` (as long), J: [`LANES`] pairs at a
    /// time, so that the quadrature vectorises across pairs. The same arithmetic per pair as
    /// [`cost`](Self::cost), so the same values.
    fn costs(&self, k: usize, pairs: &[Geometry], out: &mut [f64]) {
        for (chunk, o) in pairs.chunks(LANES).zip(out.chunks_mut(LANES)) {
            let e = self.lane_costs::<LANES>(k, &Lanes::new(chunk));
            o.copy_from_slice(&e[..o.len()]);
        }
    }

    /// Energies of step k for every lane of `l` under the model's regeneration.
    #[inline(always)]
    fn lane_costs<const L: usize>(&self, k: usize, l: &Lanes<L>) -> [f64; L] {
        match self.regen {
            Regeneration::Full => {
                self.integrate(k, l, |cell, w, nu, u| power_at(&self.poly[cell], w, u, nu))
            }
            Regeneration::Bus => self.integrate(k, l, |cell, w, nu, u| {
                power_at(&self.poly[cell], w, u, nu).max(0.0)
            }),
            Regeneration::None => {
                self.integrate(k, l, |cell, w, nu, u| self.none_power(cell, w, nu, u))
            }
        }
    }

    /// The power paid without regeneration: every joint's power clipped at zero, summed, with
    /// the coefficients of sample interval `cell` at fraction `w` of it, W.
    #[inline(always)]
    fn none_power(&self, cell: usize, w: f64, nu: f64, u: f64) -> f64 {
        let s = cell * self.dof;
        let mut p = 0.0;
        for (c, dr) in self.joint[s..s + self.dof].iter().zip(&self.drives) {
            let a = c[0] + w * c[5];
            let b = c[1] + w * c[6];
            let cc = c[2] + w * c[7];
            let d = c[3] + w * c[8];
            let dq = c[4] + w * c[9];
            let t = a * u + (b * nu + cc) * nu + d; // eq. (5)
            let pi = dr.copper * t * t + dr.emf * t * dq * nu; // eq. (7)
            p += pi.max(0.0);
        }
        p
    }

    /// `∫ power dt` over step k for every lane: per smooth piece, Gauss–Legendre in time
    /// between the times τ(t) reaches the piece's ends. `power(cell, w, ν, u)` is the power with
    /// the coefficients of sample interval `cell` at fraction `w` of it.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // lane loops: one index into several arrays
    fn integrate<const L: usize>(
        &self,
        k: usize,
        l: &Lanes<L>,
        power: impl Fn(usize, f64, f64, f64) -> f64,
    ) -> [f64; L] {
        let (a, b) = (self.step_spans[k] as usize, self.step_spans[k + 1] as usize);
        let spans = self.spans.get(a..b).unwrap_or(&[]);
        let (mut t_lo, mut e) = ([0.0; L], [0.0; L]);
        for sp in spans {
            let t_hi = if sp.hi >= 1.0 {
                l.h
            } else {
                l.time_at(sp.hi, self.delta)
            };
            let mut len = [0.0; L];
            for i in 0..L {
                len[i] = t_hi[i] - t_lo[i];
            }
            let part = match sp.nq {
                2 => self.span_sum(sp, l, &t_lo, &len, &GL2, &power),
                3 => self.span_sum(sp, l, &t_lo, &len, &GL3, &power),
                _ => self.span_sum(sp, l, &t_lo, &len, &GL4, &power),
            };
            for i in 0..L {
                e[i] += part[i] * len[i];
            }
            t_lo = t_hi;
        }
        e
    }

    /// The Gauss–Legendre sums `Σ w_q power(t_q)` of one span for every lane, the span starting
    /// at `t_lo` and `len` long.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // lane loops: one index into several arrays
    fn span_sum<const N: usize, const L: usize>(
        &self,
        sp: &Span,
        l: &Lanes<L>,
        t_lo: &[f64; L],
        len: &[f64; L],
        rule: &([f64; N], [f64; N]),
        power: &impl Fn(usize, f64, f64, f64) -> f64,
    ) -> [f64; L] {
        let half = 0.5 / self.delta;
        let mut part = [0.0; L];
        for q in 0..N {
            let (mut nu, mut pos) = ([0.0; L], [0.0; L]);
            for i in 0..L {
                let t = t_lo[i] + rule.0[q] * len[i];
                nu[i] = (l.nu0[i] + l.u[i] * t).max(0.0);
                // τ − τ_k = t (ν_k + ν)/2: both terms ≥ 0, no cancellation.
                pos[i] = (t * (l.nu0[i] + nu[i]) * half - sp.lo) * sp.scale;
            }
            if sp.cells == 1 {
                let c = sp.cell as usize;
                for i in 0..L {
                    part[i] += rule.1[q] * power(c, pos[i].clamp(0.0, 1.0), nu[i], l.u[i]);
                }
            } else {
                let top = sp.cells as f64;
                for i in 0..L {
                    let p = pos[i].clamp(0.0, top);
                    let c = (p as u32).min(sp.cells - 1);
                    let cell = (sp.cell + c) as usize;
                    part[i] += rule.1[q] * power(cell, p - c as f64, nu[i], l.u[i]);
                }
            }
        }
        part
    }

    /// Energy of step k from ν0 to ν1 (any values in [0, 1]), or `None` if the transition
    /// breaks a limit or is an infinite stop.
    pub fn step_energy(&self, k: usize, nu0: f64, nu1: f64) -> Option<f64> {
        self.transition(k, nu0, nu1).map(|g| self.cost(k, &g))
    }

    /// The pair of step k from ν0 to ν1, or `None` if it breaks a limit or is an infinite stop.
    fn transition(&self, k: usize, nu0: f64, nu1: f64) -> Option<Geometry> {
        if k >= self.grid.n_tau {
            return None;
        }
        self.transition_to(k, nu0, nu1, self.u_interval_at(k + 1, nu1))
    }

    /// [`transition`](Self::transition) with the admissible u at node k + 1 (`end`) at hand.
    fn transition_to(&self, k: usize, nu0: f64, nu1: f64, end: (f64, f64)) -> Option<Geometry> {
        let g = Geometry::new(self.delta, nu0, nu1)?;
        let start = self.u_interval_at(k, nu0);
        (admits(start, g.u) && admits(end, g.u) && self.keeps_limits_inside(k, nu0, g.u))
            .then_some(g)
    }

    /// The admissible u at node k (0..=N_τ) with velocity ν, from every joint's limits.
    fn u_interval_at(&self, k: usize, nu: f64) -> (f64, f64) {
        u_interval(self.rows_at_node(k), &self.bounds, nu)
    }

    /// Energy of the whole path at constant ν (linear time scaling to duration T0/ν), J;
    /// `INFINITY` if a limit is broken ([`Linear::energy`]).
    pub fn constant_nu_energy(&self, nu: f64) -> f64 {
        self.linear.energy(nu)
    }

    /// [`constant_nu_energy`](Self::constant_nu_energy) at every ν of `nus`
    /// ([`Linear::energies`]).
    pub fn constant_nu_energies(&self, nus: &[f64]) -> Vec<f64> {
        self.linear.energies(nus)
    }

    /// Linear scaling on this model's quadrature.
    pub fn linear(&self) -> &Linear {
        &self.linear
    }

    /// The singular-arc transitions of step k into grid row l.
    fn arcs_into(&self, k: usize, l: usize) -> &[ArcStep] {
        let i = k * self.nu.len() + l;
        match (self.arc_start.get(i), self.arc_start.get(i + 1)) {
            (Some(&a), Some(&b)) => &self.arcs[a as usize..b as usize],
            _ => &[],
        }
    }

    /// Whether step k from virtual row `r0` to virtual row `r1` keeps every limit.
    #[inline]
    fn feasible(&self, k: usize, r0: usize, r1: usize, u: f64) -> bool {
        self.feasible_at_nodes(k, r0, r1, u) && self.keeps_limits_inside(k, self.vnu[r0], u)
    }

    /// [`feasible`](Self::feasible) at the two nodes only.
    fn feasible_at_nodes(&self, k: usize, r0: usize, r1: usize, u: f64) -> bool {
        let n = self.vnu.len();
        admits(self.uint[k * n + r0], u) && admits(self.uint[(k + 1) * n + r1], u)
    }

    /// Keeps the pairs of step k (with their indices `idx`) that keep every limit inside the
    /// step: [`keeps_limits_inside`](Self::keeps_limits_inside) for a whole batch, one sample
    /// and joint at a time across the pairs (a loop the compiler vectorises).
    fn retain_inside(
        &self,
        k: usize,
        geo: &mut Vec<Geometry>,
        idx: &mut Vec<usize>,
        ok: &mut Vec<bool>,
    ) {
        let dof = self.dof;
        let mask = &self.inside[k * dof..(k + 1) * dof];
        if mask.iter().all(|&m| m == 0) || geo.is_empty() {
            return;
        }
        let samples = &*self.samples;
        let tk = k as f64 * self.delta;
        let (b0, u): (Vec<f64>, Vec<f64>) = geo.iter().map(|g| (g.nu0 * g.nu0, g.u)).unzip();
        let (mut beta, mut nu) = (vec![0.0; geo.len()], vec![0.0; geo.len()]);
        ok.clear();
        ok.resize(geo.len(), true);
        for p in samples.step_pieces(k) {
            for s in p.first..=p.first + p.cells {
                let x2 = 2.0 * (samples.tau[s] - tk);
                for (((bt, n), &b), &u) in beta.iter_mut().zip(&mut nu).zip(&b0).zip(&u) {
                    *bt = (b + x2 * u).max(0.0);
                    *n = bt.sqrt();
                }
                let rows = samples.sample(s).iter().zip(&self.bounds).zip(mask);
                for ((r, b), &m) in rows.filter(|(_, m)| **m != 0) {
                    let lim = InsideLimits::new(b, m);
                    let pairs = ok.iter_mut().zip(&beta).zip(&nu).zip(&u);
                    for (((o, &bt), &n), &u) in pairs {
                        *o &= lim.admit(r, bt, n, u);
                    }
                }
            }
        }
        let mut w = 0;
        for i in 0..geo.len() {
            if ok[i] {
                geo[w] = geo[i];
                idx[w] = idx[i];
                w += 1;
            }
        }
        geo.truncate(w);
        idx.truncate(w);
    }

    /// Whether the constant-u motion of step k from ν = `nu0` keeps every limit at the path
    /// samples inside the step (sub-samples and both sides of every breakpoint; the nodes are
    /// checked by the caller): ν² is linear in τ there, `ν_s² = ν0² + 2u(τ_s − τ_k)` (eq. 14).
    fn keeps_limits_inside(&self, k: usize, nu0: f64, u: f64) -> bool {
        let dof = self.dof;
        let Some(mask) = self.inside.get(k * dof..(k + 1) * dof) else {
            return true;
        };
        if mask.iter().all(|&m| m == 0) {
            return true;
        }
        let samples = &*self.samples;
        let (b0, tk) = (nu0 * nu0, k as f64 * self.delta);
        samples.step_pieces(k).iter().all(|p| {
            (p.first..=p.first + p.cells).all(|s| {
                let beta = (b0 + 2.0 * u * (samples.tau[s] - tk)).max(0.0);
                let rows = samples.sample(s).iter().zip(&self.bounds).zip(mask);
                rows.filter(|(_, m)| **m != 0)
                    .all(|((r, b), &m)| InsideLimits::new(b, m).admit(r, beta, beta.sqrt(), u))
            })
        })
    }

    /// Per step and joint, whether any of its limits can bind inside the step
    /// ([`keeps_limits_inside`](Self::keeps_limits_inside) skips the joints that cannot): with
    /// ν ≤ 1 and |u| at most the largest admissible |u| at the step's nodes (never more than
    /// 1/(2Δ), as ν² changes by at most 1 over a step), a limit above `|q0'|`, `|q0'| U +
    /// |q0''|` or `|a| U + |b| + |c| + |d|` at every sample inside the step cannot bind.
    fn inside_masks(&self) -> Vec<u8> {
        let (dof, n) = (self.dof, self.vnu.len());
        let samples = &*self.samples;
        let mut out = vec![0u8; self.grid.n_tau * dof];
        for k in 0..self.grid.n_tau {
            let mut big = 0.5 / self.delta;
            let ends = self.uint[k * n..(k + 2) * n].iter();
            let reach = ends
                .filter(|iv| iv.0 <= iv.1)
                .fold(0.0f64, |m, iv| m.max(iv.0.abs()).max(iv.1.abs()));
            big = big.min(reach);
            for p in samples.step_pieces(k) {
                for s in p.first..=p.first + p.cells {
                    let rows = samples.sample(s).iter().zip(&self.bounds);
                    for (j, (r, b)) in rows.enumerate() {
                        let m = &mut out[k * dof + j];
                        if r.dq.abs() > b.velocity {
                            *m |= 1;
                        }
                        if r.dq.abs() * big + r.ddq.abs() > b.acceleration {
                            *m |= 2;
                        }
                        let t = r.a.abs() * big + r.b.abs() + r.c.abs() + r.d.abs();
                        if t > b.torque {
                            *m |= 4;
                        }
                    }
                }
            }
        }
        out
    }

    /// J_k on virtual row `r` at fractional lateness position `pos` (grid units), from a layer
    /// of grid rows and their reach edges, mirroring the forward pass.
    fn interp(&self, layer: &[Cost], edges: &[Edge], r: usize, pos: f64) -> f64 {
        let nt = self.grid.n_t;
        let fr = self.frac_rows;
        let (j, k) = (r / fr, r % fr);
        let a = &layer[j * nt..(j + 1) * nt];
        if k == 0 {
            return eval_row(|i| a[i] as f64, nt, &edges[j], pos);
        }
        let w = k as Cost / fr as Cost;
        let b = &layer[(j + 1) * nt..(j + 2) * nt];
        let e = Edge::virtual_row(a, b, w, &edges[j], &edges[j + 1]);
        eval_row(|i| ((1.0 - w) * a[i] + w * b[i]) as f64, nt, &e, pos)
    }
}

/// Fills the virtual rows of `ext` (R × N_t) from the grid rows `grid` (N_ν × N_t) with reach
/// edges `gedge`, and finds each row's first reachable index and reach edge.
fn expand(
    model: &DpModel,
    grid: &[Cost],
    gedge: &[Edge],
    ext: &mut [Cost],
    lo: &mut [usize],
    edge: &mut [Edge],
) {
    let nt = model.grid.n_t;
    let fr = model.frac_rows;
    for (r, row) in ext.chunks_mut(nt).enumerate() {
        let (j, k) = (r / fr, r % fr);
        let a = &grid[j * nt..(j + 1) * nt];
        if k == 0 {
            row.copy_from_slice(a);
            edge[r] = gedge[j];
        } else {
            let w = k as Cost / fr as Cost;
            let b = &grid[(j + 1) * nt..(j + 2) * nt];
            for ((o, &x), &y) in row.iter_mut().zip(a).zip(b) {
                *o = (1.0 - w) * x + w * y;
            }
            edge[r] = Edge::virtual_row(a, b, w, &gedge[j], &gedge[j + 1]);
        }
        lo[r] = edge[r].lo.min(nt);
    }
}

/// The first layer J_1, exact from t = 0: for each lateness grid point and ν_1 the start
/// ν_0 = 2Δ/t_1 − ν_1 (eq. 13) is solved for, not interpolated; costs batched per ν_1.
fn first_step(model: &DpModel, data: &mut DpData) {
    let nt = model.grid.n_t;
    let delta = model.delta;
    for (l, &v1) in model.nu.iter().enumerate() {
        data.clear_batch();
        let end = model.u_interval_at(1, v1);
        for i in 0..nt {
            let t1 = delta + i as f64 * model.dt;
            let v0 = 2.0 * delta / t1 - v1; // eq. (13): h = 2Δ/(ν_0 + ν_1)
            if (-1e-12..=1.0 + 1e-12).contains(&v0)
                && let Some(g) = model.transition_to(0, v0.clamp(0.0, 1.0), v1, end)
            {
                data.push_batch(i, g);
            }
        }
        data.run_batch(model, 0);
        let row = &mut data.next[l * nt..(l + 1) * nt];
        row.fill(BIG);
        for (&i, &e) in data.batch_idx.iter().zip(&data.batch_cost) {
            row[i as usize] = e as Cost;
        }
        // Reach edge: the least t_1 is 2Δ/(1 + ν_1), with ν_0 = 1.
        let cand = match model.step_energy(0, 1.0, v1) {
            Some(e) => Edge {
                lo: 0,
                pos: (2.0 * delta / (1.0 + v1) - delta) / model.dt,
                val: e,
            },
            None => Edge::NONE,
        };
        data.grid_edge[l] = Edge::finish(row, cand);
    }
}

/// Runs the DP forward; returns `E*(t_f)` on [`DpModel::durations`] (`INFINITY` where no
/// trajectory reaches). With `keep`, every layer is stored in `data` for [`trace_nu`].
pub fn forward(model: &DpModel, data: &mut DpData, keep: bool) -> Vec<f64> {
    let nt = model.grid.n_t;
    let n_nu = model.nu.len();
    let n_rows = model.vnu.len();
    let n_tau = model.grid.n_tau;
    let layer = n_nu * nt;
    if data.prev.len() != n_rows * nt
        || data.next.len() != layer
        || data.lo.len() != n_rows
        || data.edge.len() != n_rows
        || data.grid_edge.len() != n_nu
        || data.batch_idx.capacity() < model.batch_size()
    {
        *data = DpData::new(model);
    }
    data.kept = keep;
    data.layers.clear();
    data.layer_edges.clear();
    if keep {
        data.layers.reserve(layer * n_tau);
        data.layer_edges.reserve(n_nu * n_tau);
    }

    first_step(model, data);
    if keep {
        data.layers.extend_from_slice(&data.next);
        data.layer_edges.extend_from_slice(&data.grid_edge);
    }

    for k in 1..n_tau {
        expand(
            model,
            &data.next,
            &data.grid_edge,
            &mut data.prev,
            &mut data.lo,
            &mut data.edge,
        );
        data.next.fill(BIG);
        for l in 0..n_nu {
            step_row(model, data, k, l);
        }
        if keep {
            data.layers.extend_from_slice(&data.next);
            data.layer_edges.extend_from_slice(&data.grid_edge);
        }
    }

    // E*(t_f) = min over ν_N of J_N(t_f, ν_N).
    let mut out = vec![f64::INFINITY; nt];
    for l in 0..n_nu {
        for (o, &v) in out.iter_mut().zip(&data.next[l * nt..(l + 1) * nt]) {
            if v < UNREACHABLE && (v as f64) < *o {
                *o = v as f64;
            }
        }
    }
    out
}

/// Row l (grid ν row) of J_k+1 from J_k, eq. (16): the costs of the feasible transitions into
/// it evaluated together, once per (k, ν_k, ν_k+1); one fused [`relax`] per source; the reach
/// edge's grid point and the row's exact least lateness.
fn step_row(model: &DpModel, data: &mut DpData, k: usize, l: usize) {
    let nt = model.grid.n_t;
    let i0 = model.cost_start[k * model.nu.len() + l] as usize;
    let costs = &model.step_costs[i0..i0 + model.sources[l].len()];
    let dst = &mut data.next[l * nt..(l + 1) * nt];
    let mut cand = Edge::NONE;
    for (&(r, p), &v) in model.sources[l].iter().zip(costs) {
        let lo = data.lo[r];
        if lo + p.shift >= nt || v == f64::INFINITY {
            continue;
        }
        let src = &data.prev[r * nt..(r + 1) * nt];
        relax(dst, src, lo, p.shift, p.frac as Cost, v as Cost);
        // Reach edge: grid point lo + shift reads lateness lo − frac, between the source's
        // edge and its first grid point (relax starts one later).
        let e = data.edge[r];
        let back = lo as f64 - p.frac;
        if p.frac > 0.0 && back >= e.pos - 1e-9 {
            let x = eval_row(|i| src[i] as f64, nt, &e, back);
            if x < UNREACHABLE64 {
                let y = (v + x) as Cost;
                let d = &mut dst[lo + p.shift];
                if y < *d {
                    *d = y;
                }
            }
        }
        // The exact least lateness of the target row and its value.
        let pos = e.pos + p.shift as f64 + p.frac;
        let val = v + e.val;
        if e.val < UNREACHABLE64
            && (pos < cand.pos - 1e-9 || (pos <= cand.pos + 1e-9 && val < cand.val))
        {
            cand = Edge { lo: 0, pos, val };
        }
    }
    // Singular arcs (no reach-edge candidates: never optimistic).
    for a in model.arcs_into(k, l) {
        let lo = data.lo[a.row];
        if lo + a.shift < nt {
            let src = &data.prev[a.row * nt..(a.row + 1) * nt];
            relax(dst, src, lo, a.shift, a.frac as Cost, a.cost as Cost);
        }
    }
    data.grid_edge[l] = Edge::finish(dst, cand);
}

/// `dst[n + shift] = min(dst[n + shift], v + J(n − frac))` for every reachable n: the fused
/// shifted interpolation + min of eq. (16), over contiguous slices. On x86-64 CPUs with AVX2
/// the same loop is compiled for 8 lanes instead of SSE2's 4 (chosen at run time; the same
/// operations per element, no fused multiply-add, so the same values on every CPU).
#[inline]
fn relax(dst: &mut [Cost], src: &[Cost], lo: usize, shift: usize, frac: Cost, v: Cost) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above; the body is safe code.
        unsafe { relax_avx2(dst, src, lo, shift, frac, v) };
        return;
    }
    relax_body(dst, src, lo, shift, frac, v);
}

/// [`relax_body`] compiled with AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn relax_avx2(dst: &mut [Cost], src: &[Cost], lo: usize, shift: usize, frac: Cost, v: Cost) {
    relax_body(dst, src, lo, shift, frac, v);
}

#[inline(always)]
fn relax_body(dst: &mut [Cost], src: &[Cost], lo: usize, shift: usize, frac: Cost, v: Cost) {
    let nt = src.len();
    if frac == 0.0 {
        let d = &mut dst[lo + shift..];
        let s = &src[lo..nt - shift];
        for (d, &a) in d.iter_mut().zip(s) {
            let x = v + a;
            *d = if x < *d { x } else { *d };
        }
    } else {
        let start = lo + 1;
        if start + shift >= nt {
            return;
        }
        let g = 1.0 - frac;
        let d = &mut dst[start + shift..];
        let hi = &src[start..nt - shift];
        let below = &src[start - 1..nt - shift - 1];
        for ((d, &a), &b) in d.iter_mut().zip(hi).zip(below) {
            let x = v + g * a + frac * b;
            *d = if x < *d { x } else { *d };
        }
    }
}

/// The optimal ν profile at one duration, traced back through the kept layers: u constant
/// between knots — the step boundaries, and the sub-knots of singular-arc steps ([`arc`]).
#[derive(Debug, Clone, PartialEq)]
pub struct NuProfile {
    /// τ at the knots, s (`k·Δ` at the step boundaries).
    pub tau: Vec<f64>,
    /// ν at the knots.
    pub nu: Vec<f64>,
    /// Time of each knot, s (`t[0] = 0`, the last = duration).
    pub t: Vec<f64>,
    /// τ̈ between knots, 1/s.
    pub u: Vec<f64>,
    /// Duration Σ h, s.
    pub duration: f64,
    /// Time held still at the start pose before the motion, s (0 but where the exact method's
    /// function waits there, the start pose holding cheaper than the end pose).
    pub wait: f64,
    /// E*(t_f) from the DP's value function (interpolated in t), J.
    pub dp_energy: f64,
    /// Sum of the step costs along the traced path, J.
    pub path_energy: f64,
}

impl NuProfile {
    /// The profile as a τ(t) timing.
    pub fn timing(&self) -> super::timing::Timing {
        super::timing::Timing {
            tau: self.tau.clone(),
            nu: self.nu.clone(),
            t: self.t.clone(),
            u: self.u.clone(),
        }
    }
}

/// One traced state: its virtual row and lateness (grid units) at a step boundary, and the arc
/// of the step that leaves it, if that step is one.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    row: usize,
    pos: f64,
    arc: Option<ArcStep>,
}

/// Traces the optimal ν profile at `duration` back through the layers kept by
/// `forward(model, data, true)`.
pub fn trace_nu(model: &DpModel, data: &DpData, duration: f64) -> Result<NuProfile, DpError> {
    let nt = model.grid.n_t;
    let n_nu = model.nu.len();
    let n_tau = model.grid.n_tau;
    let fr = model.frac_rows;
    let layer = n_nu * nt;
    let max = model.t0 + (nt - 1) as f64 * model.dt;
    let in_range = duration.is_finite()
        && duration >= model.t0 * (1.0 - 1e-9)
        && duration <= max * (1.0 + 1e-9);
    if !in_range {
        return Err(DpError::OutOfRange {
            duration,
            min: model.t0,
            max,
        });
    }
    if !data.kept || data.layers.len() != layer * n_tau || data.layer_edges.len() != n_nu * n_tau {
        return Err(DpError::LayersNotKept);
    }
    let tr = Tracer { model, data };
    let pos = ((duration - model.t0) / model.dt).max(0.0);
    let last = tr.layer(n_tau);
    let (mut r, mut best) = (0, BIG64);
    for l in 0..n_nu {
        let v = model.interp(last.0, last.1, l * fr, pos);
        if v < best {
            best = v;
            r = l * fr;
        }
    }
    if best >= UNREACHABLE64 {
        return Err(DpError::Infeasible { duration });
    }
    let mut nodes = vec![Node::default(); n_tau + 1];
    nodes[n_tau] = Node {
        row: r,
        pos,
        arc: None,
    };
    for k in (1..n_tau).rev() {
        let to = nodes[k + 1];
        if let Some((n, _)) = tr.pred(k, &to, false).or_else(|| tr.pred(k, &to, true)) {
            nodes[k] = n;
            continue;
        }
        let (c, n) = tr
            .fallback(k, &nodes)
            .ok_or(DpError::Infeasible { duration })?;
        nodes[k + 1] = c;
        nodes[k] = n;
    }
    profile_from_nodes(model, &nodes, duration, best)
}

/// The kept layers of a forward run, read by the traceback.
struct Tracer<'a> {
    model: &'a DpModel,
    data: &'a DpData,
}

impl Tracer<'_> {
    /// J_k (grid rows) and its reach edges.
    fn layer(&self, k: usize) -> (&[Cost], &[Edge]) {
        let n_nu = self.model.nu.len();
        let layer = n_nu * self.model.grid.n_t;
        (
            &self.data.layers[(k - 1) * layer..k * layer],
            &self.data.layer_edges[(k - 1) * n_nu..k * n_nu],
        )
    }

    /// The best predecessor at node k of state `to` at node k + 1, and its value: an ordinary
    /// transition, or (into a grid row) a singular arc. With `snap`, a source position just
    /// off its row's reachable set (rounding of lateness near the reach boundary) moves to the
    /// nearest grid point of the row.
    fn pred(&self, k: usize, to: &Node, snap: bool) -> Option<(Node, f64)> {
        let m = self.model;
        let (prev, pe) = self.layer(k);
        let mut best: Option<(Node, f64)> = None;
        let mut consider = |row: usize, back: f64, cost: f64, arc: Option<ArcStep>| {
            let mut back = back;
            let mut jv = m.interp(prev, pe, row, back);
            if jv >= UNREACHABLE64 && snap {
                for cand in [back.floor(), back.ceil()] {
                    let v = m.interp(prev, pe, row, cand);
                    if v < jv && (cand - back).abs() < 1.0 {
                        (jv, back) = (v, cand);
                    }
                }
            }
            let v = cost + jv;
            if jv < UNREACHABLE64 && best.is_none_or(|b| v < b.1) {
                let pos = back.max(0.0);
                best = Some((Node { row, pos, arc }, v));
            }
        };
        for (s, p) in m.sources_of(to.row) {
            if m.feasible(k, s, to.row, p.geo.u) {
                let back = to.pos - p.shift as f64 - p.frac;
                consider(s, back, m.cost(k, &p.geo), None);
            }
        }
        // Arcs: the forward pass's into a grid row; into a virtual row (whose value the forward
        // pass interpolated from grid rows that arcs reach), built here the same way.
        let built;
        let arcs = if to.row.is_multiple_of(m.frac_rows) {
            m.arcs_into(k, to.row / m.frac_rows)
        } else {
            built = if k > 0 {
                m.arcs_to(k, m.vnu[to.row])
            } else {
                Vec::new()
            };
            &built
        };
        for a in arcs {
            let back = to.pos - a.shift as f64 - a.frac;
            consider(a.row, back, a.cost, Some(*a));
        }
        best
    }

    /// A state near the reach boundary with no predecessor of its own: the grid rows around it
    /// instead, its lateness re-derived from the ordinary step after it. Returns the new nodes
    /// k + 1 and k.
    fn fallback(&self, k: usize, nodes: &[Node]) -> Option<(Node, Node)> {
        let m = self.model;
        let (fr, n_nu, n_tau) = (m.frac_rows, m.nu.len(), m.grid.n_tau);
        let to = nodes[k + 1];
        if to.arc.is_some() {
            return None;
        }
        let r = to.row;
        let (j, frac_part) = (r / fr, r % fr);
        let mut cands = vec![j * fr];
        if frac_part != 0 {
            cands.push((j + 1) * fr);
        } else {
            if j > 0 {
                cands.push((j - 1) * fr);
            }
            if j + 1 < n_nu {
                cands.push((j + 1) * fr);
            }
        }
        let mut best: Option<(Node, Node, f64)> = None;
        for c in cands {
            let pos_c = if k + 1 == n_tau {
                to.pos
            } else {
                let next = nodes[k + 2];
                let Some(p) = Geometry::new(m.delta, m.vnu[c], m.vnu[next.row])
                    .and_then(|g| Pair::new(g, m.delta, m.dt, m.grid.n_t))
                else {
                    continue;
                };
                if !m.feasible(k + 1, c, next.row, p.geo.u) {
                    continue;
                }
                next.pos - p.shift as f64 - p.frac
            };
            let cn = Node {
                row: c,
                pos: pos_c.max(0.0),
                arc: None,
            };
            if let Some((n, v)) = self.pred(k, &cn, true)
                && best.is_none_or(|b| v < b.2)
            {
                best = Some((cn, n, v));
            }
        }
        best.map(|(c, n, _)| (c, n))
    }
}

/// The profile through the traced nodes (one per step boundary), its first step solved for the
/// exact `duration` (ν_0 = 2Δ/t_1 − ν_1), arc steps expanded into their sub-steps, with the
/// sum of its step costs.
fn profile_from_nodes(
    model: &DpModel,
    nodes: &[Node],
    duration: f64,
    dp_energy: f64,
) -> Result<NuProfile, DpError> {
    let n_tau = model.grid.n_tau;
    let delta = model.delta;
    let nu_at = |k: usize| model.vnu[nodes[k].row];
    let step_h = |k: usize| match nodes[k].arc {
        Some(a) => Some(a.h),
        None => Geometry::new(delta, nu_at(k), nu_at(k + 1)).map(|g| g.h),
    };
    // The first step takes whatever time the others leave: exact duration whenever ν_0 ∈ [0, 1].
    let rest: f64 = (1..n_tau).filter_map(step_h).sum();
    let t1 = (duration - rest).max(1e-300);
    let nu0 = (2.0 * delta / t1 - nu_at(1)).clamp(0.0, 1.0);
    let mut p = NuProfile {
        tau: vec![0.0],
        nu: vec![nu0],
        t: vec![0.0],
        u: Vec::with_capacity(n_tau),
        duration: 0.0,
        wait: 0.0,
        dp_energy,
        path_energy: 0.0,
    };
    let push = |p: &mut NuProfile, tau: f64, nu: f64, g: Geometry| {
        p.duration += g.h;
        p.tau.push(tau);
        p.nu.push(nu);
        p.t.push(p.duration);
        p.u.push(g.u);
    };
    for (k, node) in nodes.iter().enumerate().take(n_tau) {
        let start = if k == 0 { nu0 } else { nu_at(k) };
        match node.arc.filter(|_| k > 0) {
            Some(a) => {
                let d = delta / ARC_SUBSTEPS as f64;
                for j in 0..ARC_SUBSTEPS {
                    let g = Geometry::new(d, a.nu[j], a.nu[j + 1])
                        .ok_or(DpError::Infeasible { duration })?;
                    push(
                        &mut p,
                        k as f64 * delta + (j + 1) as f64 * d,
                        a.nu[j + 1],
                        g,
                    );
                }
                p.path_energy += a.cost;
            }
            None => {
                let g = Geometry::new(delta, start, nu_at(k + 1))
                    .ok_or(DpError::Infeasible { duration })?;
                p.path_energy += model.cost(k, &g);
                push(&mut p, (k + 1) as f64 * delta, nu_at(k + 1), g);
            }
        }
    }
    Ok(p)
}

impl DpModel {
    /// The ν profile of linear scaling to `duration` (constant ν = T0/t_f, u = 0).
    pub fn linear_profile(&self, duration: f64) -> NuProfile {
        self.linear.profile(duration)
    }
}

/// The dynamic energy function on [`DpModel::durations`]: the DP's `E*(t_f)`, or the linear
/// scaling's energy where that is lower — constant ν is one of the DP's own trajectories, only
/// off its grid (near T0 the lateness grid cannot follow ν slightly below 1 exactly).
pub fn energy_function(model: &DpModel, data: &mut DpData, keep: bool) -> Vec<f64> {
    let mut e = forward(model, data, keep);
    let nus: Vec<f64> = model
        .durations()
        .iter()
        .map(|&tf| (model.t0 / tf).min(1.0))
        .collect();
    for (v, lin) in e.iter_mut().zip(model.constant_nu_energies(&nus)) {
        if lin < *v {
            *v = lin;
        }
    }
    e
}

/// The optimal profile at `duration` consistent with [`energy_function`]: the DP's traceback
/// (layers kept by `forward(.., true)`), or linear scaling where that is cheaper or the
/// traceback finds no path.
pub fn best_profile(model: &DpModel, data: &DpData, duration: f64) -> Result<NuProfile, DpError> {
    let lin = model.linear_profile(duration);
    match trace_nu(model, data, duration) {
        Ok(p) if p.path_energy <= lin.path_energy && p.dp_energy <= lin.path_energy => Ok(p),
        Ok(_) | Err(DpError::Infeasible { .. }) if lin.path_energy.is_finite() => Ok(lin),
        Ok(p) => Ok(p),
        Err(e) => Err(e),
    }
}
