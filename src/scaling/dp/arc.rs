//! Singular-arc transitions: steps along which the clipped power is held at zero.
//!
//! Under `bus` regeneration the energy-optimal motion brakes, wherever it can, with the summed
//! power of the joints held at zero (kinetic energy goes into copper losses, nothing into the
//! brake resistor); under `none`, with one joint's power held at zero. That is a singular arc
//! of the optimal-control problem: u follows the state instead of taking a grid value. A
//! transition with constant u per step reaches it only to first order in the step length (the
//! power swings around zero across the step, and only its positive part is paid), which left
//! the DP up to 2.8 % above the exact optimum (`docs/scaling.md`, "Against the exact optimum").
//!
//! An arc transition into ν_e at node k + 1 (every grid row, and in the traceback the virtual
//! row it reaches) is built backwards from `(τ_k+1, ν_e)` over
//! [`SUBSTEPS`] sub-steps of constant u each, u chosen at each sub-step's midpoint (predictor–
//! corrector) as a root of the clipped power, `P(u) = 0` (eq. 5, 7). The start it reaches lies
//! between virtual rows; the arc is then re-solved with u offset by a constant so that it
//! starts exactly on the virtual row below, and on the one above (a secant iteration on the
//! offset). So an arc leaves a state of the DP, like any other transition: its value there is
//! that row's, and the traceback continues from it. Its cost is the same quadrature as every
//! other step's, over the sub-steps — the true energy of the motion it stands for, not zero —
//! and the traceback exports exactly these sub-steps. Limits are checked at every sub-knot with
//! the u of the sub-step it lies in, at both nodes and at every path sample of the step.
//! Families: under `bus` the two roots of the summed power (a quadratic in u); under `none`, per
//! joint, zero torque (that joint coasts, paying and wasting nothing). The other zero of a
//! joint's power, the torque whose back-emf power cancels its copper loss, was a family too and
//! was never taken on the test paths (dropping it changed no DP value by more than 0.003 %,
//! dropping zero torque up to 0.47 %), so it went. `full` has no clipping and no arcs.
//!
//! Arc geometry depends on k (the coefficients do), so each (k, l) has its own lateness shift;
//! there are at most `2·dof` arcs per target row against ~N_ν ordinary sources, so they add a
//! few percent to the forward pass.

use super::{DpModel, Regeneration, power_at};
use crate::scaling::quad::GL4;

/// Sub-steps of constant u per arc transition.
pub const SUBSTEPS: usize = 16;

/// One arc transition of step k into a grid row.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ArcStep {
    /// ν at the sub-knots `τ_k + jΔ/SUBSTEPS`, j = 0..=SUBSTEPS (the first is the source
    /// row's, the last the target's).
    pub nu: [f64; SUBSTEPS + 1],
    /// Source virtual row.
    pub row: usize,
    /// Duration, s.
    pub h: f64,
    /// Lateness added, grid units: whole and fractional part.
    pub shift: usize,
    pub frac: f64,
    /// Energy of the step, J.
    pub cost: f64,
}

impl DpModel {
    /// Arc families of the model's regeneration (0 under `full`).
    fn arc_families(&self) -> usize {
        match self.regen {
            Regeneration::Full => 0,
            Regeneration::Bus => 2,
            Regeneration::None => self.dof,
        }
    }

    /// Every arc transition, step-major then target row, with the offsets of each (k, l) run
    /// (`(N_τ · N_ν) + 1` entries). Step 0 has none: the first step is solved exactly.
    pub(super) fn build_arcs(&self) -> (Vec<ArcStep>, Vec<u32>) {
        let n_nu = self.nu.len();
        let n_tau = self.grid.n_tau;
        let mut arcs = Vec::new();
        let mut start = Vec::with_capacity(n_tau * n_nu + 1);
        for k in 0..n_tau {
            for l in 0..n_nu {
                start.push(arcs.len() as u32);
                if k > 0 {
                    arcs.extend(self.arcs_to(k, self.nu[l]));
                }
            }
        }
        start.push(arcs.len() as u32);
        (arcs, start)
    }

    /// The arcs of step k (≥ 1) ending at ν = `end`: every family, each from the virtual rows
    /// below and above the start it reaches.
    pub(super) fn arcs_to(&self, k: usize, end: f64) -> Vec<ArcStep> {
        let mut out = Vec::new();
        for f in 0..self.arc_families() {
            let Some(free) = self.arc_backward(k, end, f, 0.0) else {
                continue;
            };
            let r = self
                .vnu
                .partition_point(|&v| v <= free[0])
                .saturating_sub(1);
            for row in [r, r + 1] {
                out.extend(self.arc_from_row(k, end, f, row, &free));
            }
        }
        out
    }

    /// Whether the sub-steps `nu` of step k keep every limit: at both nodes, and at every path
    /// sample of the step (sub-samples and both sides of every breakpoint), each with the u of
    /// the sub-step it lies in.
    fn arc_keeps_limits(&self, k: usize, nu: &[f64; SUBSTEPS + 1]) -> bool {
        let samples = &*self.samples;
        let m = SUBSTEPS as f64;
        let d = self.delta / m;
        let u = |j: usize| (nu[j + 1] * nu[j + 1] - nu[j] * nu[j]) / (2.0 * d);
        let node = |k: usize| self.rows_at_node(k);
        let ends = super::admits_rows(node(k), &self.bounds, nu[0], u(0))
            && super::admits_rows(node(k + 1), &self.bounds, nu[SUBSTEPS], u(SUBSTEPS - 1));
        ends && samples.step_pieces(k).iter().all(|p| {
            (p.first..=p.first + p.cells).all(|s| {
                let x = ((samples.tau[s] - k as f64 * self.delta) / d).clamp(0.0, m);
                let j = (x as usize).min(SUBSTEPS - 1);
                let (uj, off) = (u(j), (x - j as f64) * d);
                let v = (nu[j] * nu[j] + 2.0 * uj * off).max(0.0).sqrt();
                super::admits_rows(samples.sample(s), &self.bounds, v, uj)
            })
        })
    }

    /// ν at the sub-knots of the arc of family `f` ending at ν = `end` at node k + 1, with u
    /// offset by `offset` from the zero-power root.
    fn arc_backward(
        &self,
        k: usize,
        end: f64,
        f: usize,
        offset: f64,
    ) -> Option<[f64; SUBSTEPS + 1]> {
        let m = SUBSTEPS;
        let d = self.delta / m as f64;
        let mut nu = [0.0; SUBSTEPS + 1];
        nu[m] = end;
        let mut beta = end * end;
        for j in (0..m).rev() {
            let mid = (j as f64 + 0.5) / m as f64;
            let u_p = self.arc_root(k, mid, beta.max(0.0).sqrt(), f)? + offset;
            let b_mid = beta - u_p * d;
            if !(0.0..=1.0).contains(&b_mid) {
                return None;
            }
            let u = self.arc_root(k, mid, b_mid.sqrt(), f)? + offset;
            let b0 = beta - 2.0 * u * d;
            if !(-1e-12..=1.0 + 1e-12).contains(&b0) {
                return None;
            }
            beta = b0.clamp(0.0, 1.0);
            nu[j] = beta.sqrt();
        }
        Some(nu)
    }

    /// The arc of family `f` ending at ν = `end` re-solved to start on virtual row `row` (`free`:
    /// the arc without offset), if it keeps every limit at the sub-knots (`rows`).
    fn arc_from_row(
        &self,
        k: usize,
        end: f64,
        f: usize,
        row: usize,
        free: &[f64; SUBSTEPS + 1],
    ) -> Option<ArcStep> {
        let m = SUBSTEPS;
        let d = self.delta / m as f64;
        let want = self.vnu.get(row).copied()?.powi(2);
        // β at the start falls by 2Δ per unit of offset, to first order: secant steps on it.
        let (mut c0, mut b0) = (0.0, free[0] * free[0]);
        let mut c1 = (b0 - want) / (2.0 * self.delta);
        let mut nu = *free;
        for _ in 0..4 {
            nu = self.arc_backward(k, end, f, c1)?;
            let b1 = nu[0] * nu[0];
            if (b1 - want).abs() <= 1e-10 {
                break;
            }
            let slope = if (c1 - c0).abs() > 0.0 {
                (b1 - b0) / (c1 - c0)
            } else {
                -2.0 * self.delta
            };
            if slope.abs() < 1e-300 {
                return None;
            }
            (c0, b0, c1) = (c1, b1, c1 + (want - b1) / slope);
        }
        if (nu[0] * nu[0] - want).abs() > 1e-9 {
            return None;
        }
        nu[0] = self.vnu[row];
        if !self.arc_keeps_limits(k, &nu) {
            return None;
        }
        let mut h = 0.0;
        for j in 0..m {
            let s = nu[j] + nu[j + 1];
            if s <= 0.0 {
                return None;
            }
            h += 2.0 * d / s;
        }
        let (shift, frac) = super::lateness(h, self.delta, self.dt, self.grid.n_t);
        let cost = (0..m)
            .map(|j| {
                let (pa, pb) = (j as f64 / m as f64, (j + 1) as f64 / m as f64);
                self.segment_cost(k, pa, pb, nu[j], nu[j + 1])
            })
            .sum();
        Some(ArcStep {
            nu,
            row,
            h,
            shift,
            frac,
            cost,
        })
    }

    /// The coefficients' cell and position at fraction `phi` of step k.
    fn cell_at(&self, k: usize, phi: f64) -> (usize, f64) {
        let (a, b) = (self.step_spans[k] as usize, self.step_spans[k + 1] as usize);
        let spans = &self.spans[a..b];
        let i = spans.partition_point(|s| s.hi < phi).min(spans.len() - 1);
        let sp = &spans[i];
        let p = ((phi - sp.lo) * sp.scale).clamp(0.0, sp.cells as f64);
        let c = (p as u32).min(sp.cells - 1);
        ((sp.cell + c) as usize, p - c as f64)
    }

    /// u with zero power of family `f` at fraction `phi` of step k and velocity `nu`: under
    /// `bus`, the lower (f = 0) or upper (f = 1) root of the summed power; under `none`, joint
    /// f at zero torque.
    fn arc_root(&self, k: usize, phi: f64, nu: f64, f: usize) -> Option<f64> {
        let (cell, w) = self.cell_at(k, phi);
        match self.regen {
            Regeneration::Full => None,
            Regeneration::Bus => {
                let c = &self.poly[cell];
                let co = |i: usize| c[i] + w * c[9 + i];
                let qa = co(0);
                let qb = co(3) + nu * (co(2) + nu * co(1));
                let qc = co(8) + nu * (co(7) + nu * (co(6) + nu * (co(5) + nu * co(4))));
                quadratic_root(qa, qb, qc, f == 1)
            }
            Regeneration::None => {
                // Joint f at zero torque, eq. (5): a u + (b ν + c) ν + d = 0.
                let c = &self.joint[cell * self.dof + f];
                let at = |i: usize| c[i] + w * c[5 + i];
                let (a, b, cc, dd) = (at(0), at(1), at(2), at(3));
                (a.abs() >= 1e-12).then(|| -((b * nu + cc) * nu + dd) / a)
            }
        }
    }

    /// Energy of the constant-u motion from ν = `na` at fraction `pa` of step k to ν = `nb` at
    /// fraction `pb`, J: the quadrature of [`DpModel::integrate`] over the pieces it crosses.
    pub(super) fn segment_cost(&self, k: usize, pa: f64, pb: f64, na: f64, nb: f64) -> f64 {
        let dtau = (pb - pa) * self.delta;
        let s = na + nb;
        if s <= 0.0 || dtau <= 0.0 {
            return 0.0;
        }
        let h = 2.0 * dtau / s;
        let u = (nb - na) / h;
        // Time after the segment's start at which it reaches fraction phi of the step.
        let time_at = |phi: f64| {
            let x = ((phi - pa) / (pb - pa)).clamp(0.0, 1.0);
            if x <= 0.0 {
                0.0
            } else {
                2.0 * x * dtau / (na + ((1.0 - x) * na * na + x * nb * nb).sqrt())
            }
        };
        let (a, b) = (self.step_spans[k] as usize, self.step_spans[k + 1] as usize);
        let mut e = 0.0;
        for sp in &self.spans[a..b] {
            let (lo, hi) = (sp.lo.max(pa), sp.hi.min(pb));
            if hi <= lo {
                continue;
            }
            let t_lo = time_at(lo);
            let t_hi = if hi >= pb { h } else { time_at(hi) };
            let len = t_hi - t_lo;
            let mut part = 0.0;
            for (&x, &wq) in GL4.0.iter().zip(&GL4.1) {
                let t = t_lo + x * len;
                let nu = (na + u * t).max(0.0);
                let phi = pa + t * (na + nu) * 0.5 / self.delta;
                let p = ((phi - sp.lo) * sp.scale).clamp(0.0, sp.cells as f64);
                let c = (p as u32).min(sp.cells - 1);
                part += wq * self.point_power((sp.cell + c) as usize, p - c as f64, nu, u);
            }
            e += part * len;
        }
        e
    }

    /// The power paid at one quadrature point under the model's regeneration, W.
    pub(super) fn point_power(&self, cell: usize, w: f64, nu: f64, u: f64) -> f64 {
        match self.regen {
            Regeneration::Full => power_at(&self.poly[cell], w, u, nu),
            Regeneration::Bus => power_at(&self.poly[cell], w, u, nu).max(0.0),
            Regeneration::None => self.none_power(cell, w, nu, u),
        }
    }
}

/// A real root of `a u² + b u + c` (the upper one with `upper`), or the root of the linear part
/// when `a` vanishes; `None` without a real root.
fn quadratic_root(a: f64, b: f64, c: f64, upper: bool) -> Option<f64> {
    if a.abs() <= 1e-12 * (b.abs() + c.abs()).max(f64::MIN_POSITIVE) {
        return (b != 0.0).then(|| -c / b);
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    // Without cancellation: q = −(b + sign(b)√disc)/2, roots q/a and c/q.
    let sq = disc.sqrt();
    let q = -0.5 * (b + b.signum() * sq);
    let (r1, r2) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
    let (lo, hi) = if r1 <= r2 { (r1, r2) } else { (r2, r1) };
    Some(if upper { hi } else { lo })
}

#[cfg(test)]
mod tests {
    use super::quadratic_root;

    #[test]
    fn quadratic_roots_solve_the_equation() {
        // (u − 2)(u + 3) = u² + u − 6
        assert_eq!(quadratic_root(1.0, 1.0, -6.0, false), Some(-3.0));
        assert_eq!(quadratic_root(1.0, 1.0, -6.0, true), Some(2.0));
        assert_eq!(quadratic_root(1.0, 0.0, 1.0, true), None);
        assert_eq!(quadratic_root(0.0, 2.0, -4.0, true), Some(2.0));
        // Tiny root without cancellation: u² + 1e8 u + 1 → −1e-8.
        let r = quadratic_root(1.0, 1e8, 1.0, true).unwrap();
        assert!((r + 1e-8).abs() < 1e-20, "{r}");
    }
}
